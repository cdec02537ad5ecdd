//! The `transform-2d` kind: a shape (points or a polygon) taken through a sequence of 2D
//! operations, each applied after the one before.
//!
//! ```toml
#![doc = include_str!("../../../guide/files/13-transform-2d.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/12-transform-2d.md` describes every key, the results and
//! the refusals.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod ops_input;
pub(crate) mod ops_page;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

impl Kind for Transform2d {
    const NAME: &'static str = "transform-2d";
    type Input = input::Input;
    type Result = derive::Transformed;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<derive::Transformed>, SolveError> {
        derive::derive(self)
    }

    fn present(&self, _header: &Header, d: &Derivation<derive::Transformed>) -> Presented {
        page::present(self, d)
    }
}
