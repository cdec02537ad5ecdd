//! The `dynamics` kind: the equations of motion τ = M(q) q̈ + C(q, q̇) q̇ + G(q) of a serial
//! arm, by Euler–Lagrange step by step and by the recursive Newton–Euler algorithm, with the
//! properties proven. The `[robot]` table is dh-forward's (either convention, base and tool
//! frames included), each link also carrying its inertial data in its own DH frame {i}:
//!
//! ```toml
#![doc = include_str!("../../../guide/files/51-dynamics.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/50-dynamics.md` describes every key, the results and
//! the refusals.
//!
//! Every link needs `mass`, `com` and `inertia`; a tensor must be symmetric and positive
//! semi-definite (checked by its eigenvalues when numeric; with symbols, as far as its form
//! shows, the rest stated on the page as an assumption). The gravity vector is in the world
//! frame: frame {0}, or with a `[robot.base]` the world frame of the base (frame {0} sees
//! R_baseᵀ g). A tool frame carries no mass and does not enter the dynamics.
//!
//! The joint rates and accelerations are named after the joint variables: `theta1` gives
//! `thetadot1` and `thetaddot1` (θ̇₁, θ̈₁), `d3` gives `ddot3` and `dddot3` (ḋ₃, d̈₃); the JSON's
//! `variables` lists them (`q`, `qd`, `qdd`), and `mass_matrix`, `coriolis` (C q̇ are the
//! velocity torques), `gravity` and `torque` are in SymPy syntax.
//!
//! `derive` builds both derivations, proves the properties and checks the forms against an
//! independent numeric recursive Newton–Euler (`derive::DynamicsResult`); `page` writes it
//! up.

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
    Dynamics,
    "dynamics",
    result: derive::DynamicsResult,
    present: without_header,
    capabilities: Capabilities::NONE.graded().practised().converted().exported(),
}
