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
pub(crate) mod figure;
pub(crate) mod grade;
pub(crate) mod input;
pub(crate) mod page;
pub(crate) mod points;
pub(crate) mod practice;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    Frames3d,
    "frames-3d",
    result: derive::Framed,
    present: without_header,
    capabilities: Capabilities::NONE.graded().practised(),
}
