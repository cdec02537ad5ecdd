//! The `jacobian` kind: the geometric Jacobian of a DH chain, with the `[robot]` table of
//! dh-forward unchanged (base and tool frames included: J is then the Jacobian of the tool
//! frame's origin in the world frame).
//!
//! ```toml
#![doc = include_str!("../../../guide/files/41-jacobian.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/40-jacobian.md` describes every key, the results and
//! the refusals.
//!
//! `derive` builds and verifies the Jacobian, its determinant and where it vanishes
//! ([`derive::JacobianResult`]); `page` writes it up.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod page;
pub(crate) mod singular;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

impl Kind for Jacobian {
    const NAME: &'static str = "jacobian";
    type Input = input::Input;
    type Result = derive::JacobianResult;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<Self::Result>, SolveError> {
        derive::derive(self)
    }

    fn present(&self, _header: &Header, d: &Derivation<Self::Result>) -> Presented {
        page::present(self, d)
    }
}
