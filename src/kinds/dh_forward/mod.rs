//! The `dh-forward` kind: forward kinematics of a DH chain, in the schema DESIGN fixes.
//!
//! ```toml
//! title = "SCARA robot: forward kinematics"
//! kind = "dh-forward"
//! [robot]
//! name = "SCARA"
//! convention = "standard"   # or "modified" (Craig); optional, standard by default
//! [[robot.links]]
//! joint = "revolute"        # revolute | prismatic | fixed
//! a = "L11"
//! alpha = "0"
//! d = "L12"
//! theta = "theta1"
//! ```

//!
//! `derive` expands and verifies the chain ([`derive::ForwardResult`]); `page` writes it up.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::{SolveError, Step};

impl Kind for DhForward {
    const NAME: &'static str = "dh-forward";
    type Input = input::Input;
    type Result = derive::ForwardResult;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<Self::Result>, SolveError> {
        derive::derive(self)
    }

    fn present(&self, _header: &Header, d: &Derivation<Self::Result>) -> Vec<Step> {
        page::present(self, d)
    }
}
