//! The `ik-planar` kind: inverse kinematics of a planar arm of two or three links. The schema
//! is fixed (outside tools write it):
//!
//! ```toml
#![doc = include_str!("../../../guide/files/31-ik-planar.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/30-ik-planar.md` describes every key, the results and
//! the refusals.
//!
//! The joint angles are `theta1`, `theta2` (and `theta3`); lengths may not use those names.
//!
//! `derive` solves and checks the arm (`derive::PlanarResult`); `page` writes it up.

pub mod derive;
pub(crate) mod grade;
pub(crate) mod input;
pub(crate) mod page;
pub(crate) mod practice;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    IkPlanar,
    "ik-planar",
    result: derive::PlanarResult,
    may_be_unreachable: true,
    present: with_header,
    capabilities: Capabilities::NONE.graded().practised(),
}
