//! The `trajectory` kind: how one joint moves from q0 to qf in time tf, derived from the
//! boundary conditions and proven exactly.
//!
//! ```toml
#![doc = include_str!("../../../guide/files/61-trajectory.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/60-trajectory.md` describes every key, the results and
//! the refusals.
//!
//! A cubic meets q and q̇ at both ends (4 conditions), a quintic q, q̇ and q̈ (6); each
//! polynomial's coefficients solve the linear system M a = b (Cramer's rule, det M a monomial
//! in tf). Via points join cubic segments in position and velocity. An LSPB (linear segment
//! with parabolic blends) starts and ends at rest with the blend time
//! t_b = (q0 − qf + V tf)/V; a cruise velocity outside |qf − q0|/tf < |V| ≤ 2|qf − q0|/tf is
//! refused with the bounds. Values are in the joint's own units (degrees or radians as given).
//!
//! The JSON: `position`, `velocity`, `acceleration` (in `t`) and `coefficients` (a0, a1, …),
//! one a segment (a list) for via points and LSPB, with `segments` giving each one's times.

pub(crate) mod derive;
pub(crate) mod grade;
pub(crate) mod input;
pub(crate) mod page;
pub(crate) mod practice;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    Trajectory,
    "trajectory",
    result: derive::TrajectoryResult,
    present: without_header,
    capabilities: Capabilities::NONE.graded().practised(),
}
