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
//! `derive` multiplies and verifies the chain of products (`derive::ProductResult`); `page`
//! writes the row-by-column trick out.

pub(crate) mod derive;
pub(crate) mod grade;
pub(crate) mod input;
pub(crate) mod page;
pub(crate) mod practice;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    MatrixProduct,
    "matrix-product",
    result: derive::ProductResult,
    present: without_header,
    capabilities: Capabilities::NONE.graded().practised(),
}
