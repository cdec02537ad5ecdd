//! The `ik-scara` kind: inverse kinematics of the notes' SCARA, whose DH table (a, α, d, θ) is
//! (L11, 0, L12, θ1), (L2, 0, 0, θ2), (0, 180°, d3, 0), (0, 0, L4, θ4).
//!
//! ```toml
//! title = "SCARA: reach a pose"
//! kind = "ik-scara"
//! [arm]            # the four lengths, numbers or symbols with [values]
//! L11 = "0.35"     # first arm (a1)
//! L12 = "0.4"      # height of the first arm above the base (d1)
//! L2 = "0.3"       # second arm (a2)
//! L4 = "0.1"       # tool length below the quill (d4)
//! [target]
//! x = "0.4"
//! y = "0.25"
//! z = "0.2"
//! phi = "30deg"    # direction of the tool's x axis in the base xy plane
//! [values]         # optional
//! ```
//!
//! `derive` solves and checks the SCARA ([`derive::ScaraResult`]); `page` writes it up.

pub(crate) mod derive;
pub(crate) mod input;
pub(crate) mod page;

pub(crate) use input::*;

use crate::kinds::kind::{Derivation, Kind};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::{SolveError, Step};

impl Kind for IkScara {
    const NAME: &'static str = "ik-scara";
    const MAY_BE_UNREACHABLE: bool = true;
    type Input = input::Input;
    type Result = derive::ScaraResult;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<Self::Result>, SolveError> {
        derive::derive(self)
    }

    fn present(&self, header: &Header, d: &Derivation<Self::Result>) -> Vec<Step> {
        page::present(self, header, d)
    }
}
