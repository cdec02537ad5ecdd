//! The `rotation-sequence` kind: principal rotations one after another, about the fixed axes
//! of the first frame or about the moving axes of the rotated frame.
//!
//! ```toml
#![doc = include_str!("../../../guide/files/17-rotation-sequence.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/16-rotation-sequence.md` describes every key, the results and
//! the refusals.
//!
//! `derive` multiplies and verifies the rotations and extracts the angles of a numeric result
//! ([`derive::RotationResult`]); `page` writes it up.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

impl Kind for RotationSequence {
    const NAME: &'static str = "rotation-sequence";
    type Input = input::Input;
    type Result = derive::RotationResult;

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
