//! The `ik-spatial` kind: closed-form inverse kinematics of a six-joint arm, derived in the
//! table's symbols by the method the table allows (a spherical wrist: Pieper's decoupling; three
//! parallel axes: the UR family), every branch named and put back through the forward
//! kinematics, the degenerate poses and a target out of reach explained.
//!
//! ```toml
#![doc = include_str!("../../../guide/files/35-ik-spatial.toml")]
//! ```
//!
//! The example is the guide's own file, solved when the guide is built and by
//! `tests/it/guide.rs`; `guide/files/34-ik-spatial.md` describes every key, the results and
//! the refusals.
//!
//! The table's twists and angle offsets must be numbers; its lengths may be symbols with
//! values. The results (`derive::SpatialResult`) are the method, the wrist point, and
//! `solutions`: `[{"branch": "shoulder-right/elbow-up/no-flip", "shoulder": …, "elbow": …,
//! "wrist": …, "exact": true, "joints": {"q1": 0.5, …}}]`, each joint in radians (a length for a
//! prismatic joint), a free joint of a degenerate pose `"arbitrary"` and one that follows it an
//! expression in it; `degenerate` lists the degenerate cases met, `unreachable` the reason when
//! there is no solution.
//!
//! Grading (`grade.rs`, the mistakes in `mistakes.rs`): a student answers with the joint
//! values of one solution, `angles = { q1 = "…", … }` by the joint names of the results, with
//! an optional `branch` naming one of the results' branches
//! (`shoulder-left/elbow-up/no-flip`). Not the wrist centre: it is a step on the way, and every
//! slip in it shows in the joints (`wrist-centre-offset`). The values are right when they put
//! the arm at the target through the forward kinematics (exactly where every value and the pose
//! are exact, else to 10⁻⁹) and are one of the solutions mod 2π (the branch given, if one is).
//! The named mistakes: `atan-quadrant`, `wrist-centre-offset`, `wrong-euler-set`,
//! `branches-mixed`. A target out of reach has no angles to grade (as for the planar kinds).
//!
//! Practice (`practice.rs`): the `ik-6r` topic, a PUMA-like arm with a tool offset at a pose
//! drawn by forward kinematics, asking for one branch's joints. Conversion (`convert.rs`): the
//! table to the other convention, the target and values kept.
//!
//! Code export (`code.rs`, its steps in `code_arm.rs` and `code_wrist.rs`) writes the solver of
//! the arm, `PREFIX_ik(T)`: every joint vector of a pose, by the same formulas
//! (guide/code/01-code-export.md).

pub(crate) mod code;
mod code_arm;
mod code_wrist;
mod convert;
pub(crate) mod derive;
pub(crate) mod grade;
pub(crate) mod input;
mod mistakes;
pub(crate) mod page;
pub(crate) mod practice;

pub(crate) use input::*;

use crate::kinds::kind::kind_in_folder;


kind_in_folder! {
    IkSpatial,
    "ik-spatial",
    result: derive::SpatialResult,
    may_be_unreachable: true,
    present: with_header,
    capabilities: Capabilities::NONE.graded().practised().exported().converted(),
}
