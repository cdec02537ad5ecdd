//! The `ik-planar` kind.

pub mod input;
pub mod page;

pub use input::*;

use crate::kinds::kind::{Derivation, Kind, Worked};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::{SolveError, Step};

impl Kind for IkPlanar {
    const NAME: &'static str = "ik-planar";
    const MAY_BE_UNREACHABLE: bool = true;
    type Input = input::Input;
    type Result = Worked;

    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic> {
        input::load(input, src)
    }

    fn derive(&self) -> Result<Derivation<Worked>, SolveError> {
        page::solve(self).map(Worked::derivation)
    }

    fn present(&self, header: &Header, d: &Derivation<Worked>) -> Vec<Step> {
        d.result.steps(header)
    }
}
