//! The `matrix-product` kind: the product of two or more conforming matrices of expressions,
//! multiplied left to right.
//!
//! ```toml
//! title = "The multiplication trick: a 4×3 by a 3×2 product"
//! kind = "matrix-product"
//!
//! [[matrices]]
//! name = "A"                     # optional: A, B, C, … by default; a letter, then letters or digits
//! rows = [["a1", "b1", "c1"], ["a2", "b2", "c2"]]
//!
//! [[matrices]]
//! rows = [["m1", "m2"], ["n1", "n2"], ["p1", "p2"]]
//! ```

//!
//! `derive` multiplies and verifies the chain of products ([`derive::ProductResult`]); `page`
//! writes the row-by-column trick out.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::{SolveError, Step};

impl Kind for MatrixProduct {
    const NAME: &'static str = "matrix-product";
    type Input = input::Input;
    type Result = derive::ProductResult;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<Self::Result>, SolveError> {
        derive::derive(self)
    }

    fn present(&self, _header: &Header, d: &Derivation<Self::Result>) -> Vec<Step> {
        page::present(self, d)
    }
}
