//! The `dynamics` kind: the equations of motion τ = M(q) q̈ + C(q, q̇) q̇ + G(q) of a serial
//! arm, by Euler–Lagrange step by step and by the recursive Newton–Euler algorithm, with the
//! properties proven. The `[robot]` table is dh-forward's (either convention, base and tool
//! frames included), each link also carrying its inertial data in its own DH frame {i}:
//!
//! ```toml
//! title = "Two-link planar arm with point masses: equations of motion"
//! kind = "dynamics"
//! [robot]
//! convention = "standard"       # or "modified" (Craig)
//! [[robot.links]]
//! joint = "revolute"
//! a = "l1"
//! alpha = "0"
//! d = "0"
//! theta = "theta1"
//! mass = "m1"                   # a number or an expression; "0" for a link without mass
//! com = ["0", "0", "0"]         # the centre of mass in frame {1} (standard: at the link's end)
//! inertia = ["0", "0", "0"]     # about the centre of mass, in frame {1}'s axes: the diagonal
//!                               # [Ixx, Iyy, Izz], or three rows of three (symmetric)
//! [[robot.links]]
//! joint = "revolute"
//! a = "l2"
//! alpha = "0"
//! d = "0"
//! theta = "theta2"
//! mass = "m2"
//! com = ["0", "0", "0"]
//! inertia = ["0", "0", "0"]
//! [gravity]
//! vector = ["0", "-g", "0"]     # the gravitational acceleration in the base frame
//! ```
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
//! independent numeric recursive Newton–Euler ([`derive::DynamicsResult`]); `page` writes it
//! up.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

impl Kind for Dynamics {
    const NAME: &'static str = "dynamics";
    type Input = input::Input;
    type Result = derive::DynamicsResult;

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
