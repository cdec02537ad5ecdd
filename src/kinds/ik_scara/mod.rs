//! The `ik-scara` kind: inverse kinematics of the notes' SCARA, whose DH table (a, α, d, θ) is
//! (L11, 0, L12, θ1), (L2, 0, 0, θ2), (0, 180°, d3, 0), (0, 0, L4, θ4).
//!
//! ```toml
#![doc = include_str!("../../../guide/files/33-ik-scara.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/32-ik-scara.md` describes every key, the results and
//! the refusals.
//!
//! `derive` solves and checks the SCARA (`derive::ScaraResult`); `page` writes it up.

pub(crate) mod derive;
pub(crate) mod grade;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    IkScara,
    "ik-scara",
    result: derive::ScaraResult,
    may_be_unreachable: true,
    present: with_header,
    capabilities: Capabilities::NONE.graded(),
}
