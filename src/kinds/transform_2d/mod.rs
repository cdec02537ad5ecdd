//! The `transform-2d` kind: a shape (points or a polygon) taken through a sequence of 2D
//! operations, each applied after the one before.
//!
//! ```toml
//! title = "GATE 2016: rotating a point about another point"
//! kind = "transform-2d"
//! inverse = false                # optional: also derive the inverse transformation
//!
//! [shape]                        # `points` or `polygon` (joined in order), not both
//! points = [["4", "5"]]
//! labels = ["Q"]                 # optional; default P (or P1, P2, …; A, B, … for a polygon)
//!
//! [[operations]]
//! op = "rotate"                  # translate | rotate | scale | shear | reflect
//! cos = "0.8"                    # or angle = "90deg" (cos and sin must give c² + s² = 1)
//! sin = "0.6"
//! direction = "clockwise"        # optional; anticlockwise by default
//! about = ["1", "3"]             # optional pivot; the origin by default
//!
//! # op = "translate": by = ["dx", "dy"]
//! # op = "scale":     factors = ["Sx", "Sy"] or factor = "k"; about = [x, y] (optional)
//! # op = "shear":     x = "a" (x' = x + a·y) and/or y = "b" (y' = y + b·x)
//! # op = "reflect":   mirror = "x-axis" | "y-axis" | "origin" | "y = x" | "y = -x",
//! #                   or line = ["a", "b", "c"] for the line a·x + b·y + c = 0
//!
//! [figure]                       # optional: numbers for the symbols, to draw a symbolic problem
//! values = { theta = "60deg" }
//! ```

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod ops_input;
pub(crate) mod ops_page;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::{SolveError, Step};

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

    fn present(&self, _header: &Header, d: &Derivation<derive::Transformed>) -> Vec<Step> {
        page::present(self, d)
    }
}
