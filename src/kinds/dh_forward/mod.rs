//! The `dh-forward` kind: forward kinematics of a DH chain.
//!
//! ```toml
#![doc = include_str!("../../../guide/files/21-dh-forward.toml")]
//! ```
//!
//! With a base and a tool frame:
//!
//! ```toml
#![doc = include_str!("../../../guide/files/23-base-and-tool.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/20-dh-forward.md` describes every key, the results and
//! the refusals.
//!
//! `derive` expands and verifies the chain and the whole transform T = base·⁰T_n·tool
//! ([`derive::ForwardResult`]); `page` writes it up.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

impl Kind for DhForward {
    const NAME: &'static str = "dh-forward";
    type Input = input::Input;
    type Result = derive::ForwardResult;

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
