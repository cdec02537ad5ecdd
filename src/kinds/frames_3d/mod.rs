//! The `frames-3d` kind: frame {2} described in frame {1} by translations and principal
//! rotations; points (w = 1) and free vectors (w = 0) mapped between the frames.
//!
//! ```toml
#![doc = include_str!("../../../guide/files/15-frames-3d.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/14-frames-3d.md` describes every key, the results and
//! the refusals.

pub(crate) mod derive;
pub(crate) mod dot_products;
pub(crate) mod input;
pub(crate) mod page;
pub(crate) mod points;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

impl Kind for Frames3d {
    const NAME: &'static str = "frames-3d";
    type Input = input::Input;
    type Result = derive::Framed;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<derive::Framed>, SolveError> {
        derive::derive(self)
    }

    fn present(&self, _header: &Header, d: &Derivation<derive::Framed>) -> Presented {
        page::present(self, d)
    }
}
