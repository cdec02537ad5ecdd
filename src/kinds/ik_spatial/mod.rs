//! The `ik-spatial` kind: closed-form inverse kinematics of a six-joint arm, derived in the
//! table's symbols by the method the table allows (a spherical wrist: Pieper's decoupling; three
//! parallel axes: the UR family), every branch named and put back through the forward
//! kinematics, the degenerate poses and a target out of reach explained.
//!
//! ```toml
//! title = "PUMA 560: reach a pose"
//! kind = "ik-spatial"
//! expect = "unreachable"     # optional: a target out of reach on purpose
//! [robot]                    # exactly as dh-forward: convention, base, tool, links
//! name = "PUMA 560"
//! convention = "modified"
//! [[robot.links]]
//! joint = "revolute"
//! a = "0"
//! alpha = "0"
//! d = "0"
//! theta = "theta1"
//! # … six links in all
//! [target]                   # the pose of the tool frame in the world frame
//! matrix = [["0", "0", "1", "0.6"], ["0", "-1", "0", "0.15"], ["1", "0", "0", "0.3"]]
//! # or: xyz = ["0.6", "0.15", "0.3"] and rpy = ["0", "90deg", "0"]; the last row may be left out
//! branch = "shoulder-right/elbow-up/no-flip"   # optional: any of the three parts
//! [values]                   # numbers for the table's symbols
//! a2 = "0.4318"
//! ```
//!
//! The table's twists and angle offsets must be numbers; its lengths may be symbols with
//! values. The results ([`derive::SpatialResult`]) are the method, the wrist point, and
//! `solutions`: `[{"branch": "shoulder-right/elbow-up/no-flip", "shoulder": …, "elbow": …,
//! "wrist": …, "exact": true, "joints": {"q1": 0.5, …}}]`, each joint in radians (a length for a
//! prismatic joint), a free joint of a degenerate pose `"arbitrary"` and one that follows it an
//! expression in it; `degenerate` lists the degenerate cases met, `unreachable` the reason when
//! there is no solution.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind, Presented};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::SolveError;

impl Kind for IkSpatial {
    const NAME: &'static str = "ik-spatial";
    const MAY_BE_UNREACHABLE: bool = true;
    type Input = input::Input;
    type Result = derive::SpatialResult;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<Self::Result>, SolveError> {
        derive::derive(self)
    }

    fn present(&self, header: &Header, d: &Derivation<Self::Result>) -> Presented {
        page::present(self, header, d)
    }
}
