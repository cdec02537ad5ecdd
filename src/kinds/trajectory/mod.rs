//! The `trajectory` kind: how one joint moves from q0 to qf in time tf, derived from the
//! boundary conditions and proven exactly.
//!
//! ```toml
//! title = "A cubic from rest to rest"
//! kind = "trajectory"
//! profile = "cubic"       # "cubic", "quintic" or "lspb"
//! joint = "theta1"        # the joint's name on the page (default q)
//! q0 = "15"               # numbers or expressions in symbols (not t, the time)
//! qf = "75"
//! tf = "3"                # a positive number, or a positive multiple of one symbol
//! v0 = "0"                # cubic and quintic; 0 when left out
//! vf = "0"
//! # a0 = "0"              # quintic only: the accelerations at the ends
//! # af = "0"
//! # cruise = "15"         # lspb only: the velocity of the linear segment (numbers only)
//! # [[via]]               # cubic only: via points, times increasing inside (0, tf)
//! # t = "1"
//! # q = "40"
//! # v = "10"              # optional with numbers: Craig's rule (0 where the slopes change
//! #                       # sign, else their average)
//! ```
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
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

impl Kind for Trajectory {
    const NAME: &'static str = "trajectory";
    type Input = input::Input;
    type Result = derive::TrajectoryResult;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<Self::Result>, SolveError> {
        derive::derive(self)
    }

    fn present(&self, _header: &Header, d: &Derivation<Self::Result>) -> Presented {
        page::present(self, d)
    }
}
