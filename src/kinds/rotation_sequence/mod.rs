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
//! (`derive::RotationResult`); `page` writes it up.

pub(crate) mod derive;
pub(crate) mod grade;
pub(crate) mod input;
pub(crate) mod page;
pub(crate) mod practice;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    RotationSequence,
    "rotation-sequence",
    result: derive::RotationResult,
    present: without_header,
    capabilities: Capabilities::NONE.graded().practised(),
}
