//! The `jacobian` kind: the geometric Jacobian of a DH chain, with the `[robot]` table of
//! dh-forward unchanged (base and tool frames included: J is then the Jacobian of the tool
//! frame's origin in the world frame).
//!
//! ```toml
#![doc = include_str!("../../../guide/files/41-jacobian.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/40-jacobian.md` describes every key, the results and
//! the refusals.
//!
//! `derive` builds and verifies the Jacobian, its determinant and where it vanishes
//! (`derive::JacobianResult`); `page` writes it up.

pub(crate) mod code;
pub(crate) mod convert;
pub(crate) mod cross;
pub(crate) mod derive;
pub(crate) mod grade;
pub(crate) mod input;
pub(crate) mod motion;
pub(crate) mod page;
pub(crate) mod practice;
pub(crate) mod problem;
pub(crate) mod singular;
pub(crate) mod velocity;
pub(crate) mod velocity_page;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    Jacobian,
    "jacobian",
    result: derive::JacobianResult,
    present: without_header,
    capabilities: Capabilities::NONE.graded().practised().exported().converted(),
}
