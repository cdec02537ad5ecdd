//! The `matrix-product` kind: the product of two or more conforming matrices of expressions,
//! multiplied left to right.
//!
//! ```toml
#![doc = include_str!("../../../guide/files/11-matrix-product.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/10-matrix-product.md` describes every key, the results and
//! the refusals.
//!
//! `derive` multiplies and verifies the chain of products ([`derive::ProductResult`]); `page`
//! writes the row-by-column trick out.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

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

    fn present(&self, _header: &Header, d: &Derivation<Self::Result>) -> Presented {
        page::present(self, d)
    }
}
