//! The `ik-planar` kind: inverse kinematics of a planar arm of two or three links. The schema
//! is fixed (outside tools write it):
//!
//! ```toml
#![doc = include_str!("../../../guide/files/31-ik-planar.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/30-ik-planar.md` describes every key, the results and
//! the refusals.
//!
//! The joint angles are `theta1`, `theta2` (and `theta3`); lengths may not use those names.
//!
//! `derive` solves and checks the arm ([`derive::PlanarResult`]); `page` writes it up.

pub mod derive;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

impl Kind for IkPlanar {
    const NAME: &'static str = "ik-planar";
    const MAY_BE_UNREACHABLE: bool = true;
    type Input = input::Input;
    type Result = derive::PlanarResult;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<Self::Result>, SolveError> {
        derive::derive(self)
    }

    fn present(&self, header: &Header, d: &Derivation<Self::Result>) -> Presented {
        page::present(self, header, d)
    }
}
