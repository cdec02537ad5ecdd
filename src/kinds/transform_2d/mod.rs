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
pub(crate) mod grade;
pub(crate) mod input;
pub(crate) mod ops_input;
pub(crate) mod ops_page;
pub(crate) mod page;
pub(crate) mod practice;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    Transform2d,
    "transform-2d",
    result: derive::Transformed,
    present: without_header,
    capabilities: Capabilities::NONE.graded().practised(),
}
