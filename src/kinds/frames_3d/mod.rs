//! The `frames-3d` kind: frame {2} described in frame {1} by translations and principal
//! rotations; points (w = 1) and free vectors (w = 0) mapped between the frames.
//!
//! ```toml
//! title = "Rotation and translation combined"
//! kind = "frames-3d"
//!
//! [frame]
//! axes = "fixed"                 # fixed | moving; needed when there are two or more motions
//! derive-rotation = false        # optional: derive ¹R₂ from the dot products of unit vectors
//! [[frame.motions]]
//! rotate = "x"                   # a principal rotation: x | y | z, with its angle
//! angle = "60deg"
//! [[frame.motions]]
//! translate = ["7", "5", "7"]    # or a translation
//!
//! [[points]]                     # optional, any number; [[vectors]] likewise (free vectors)
//! name = "P"
//! given-in = 2                   # the frame the coordinates are given in: 1 or 2
//! coords = ["2", "4", "6"]
//! notes = ["9", "1.804", "13.467"]   # optional: the answer the notes give, checked
//! notes-w = "1"                  # optional: the homogeneous coordinate the notes write
//! ```

pub(crate) mod derive;
pub(crate) mod dot_products;
pub(crate) mod input;
pub(crate) mod page;
pub(crate) mod points;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::{SolveError, Step};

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

    fn present(&self, _header: &Header, d: &Derivation<derive::Framed>) -> Vec<Step> {
        page::present(self, d)
    }
}
