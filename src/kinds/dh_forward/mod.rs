//! The `dh-forward` kind: forward kinematics of a DH chain.
//!
//! ```toml
#![doc = include_str!("../../../guide/files/21-dh-forward.toml")]
//! ```
//!
//! With a base and a tool frame:
//!
//! ```toml
#![doc = include_str!("../../../guide/files/23-base-and-tool.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/20-dh-forward.md` describes every key, the results and
//! the refusals.
//!
//! `derive` expands and verifies the chain and the whole transform T = base·⁰T_n·tool
//! (`derive::ForwardResult`); `page` writes it up.

pub(crate) mod code;
pub(crate) mod convert;
pub(crate) mod derive;
pub(crate) mod grade;
pub(crate) mod input;
pub(crate) mod page;
pub(crate) mod practice;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    DhForward,
    "dh-forward",
    result: derive::ForwardResult,
    present: without_header,
    capabilities: Capabilities::NONE.graded().practised().exported().converted(),
}
