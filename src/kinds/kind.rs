//! What a problem kind is: its name, its strict input, how it is loaded, derived (and
//! verified) and presented. The registry in [`crate::kinds`] lists the kinds; everything else
//! (the `kind` key's choices, loading, solving, JSON) is generated from that list.

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::{Block, Outcome, SolveError, Step};
use crate::verify::Verification;

/// A problem kind. The type is the loaded problem; the header (`title`, `statement`) is read
/// once for every kind and handed to [`Kind::present`].
pub(crate) trait Kind: Clone + std::fmt::Debug + Sized + 'static {
    /// The `kind` key of its files.
    const NAME: &'static str;
    /// Whether its files may say `expect = "unreachable"` (a target out of reach on purpose).
    const MAY_BE_UNREACHABLE: bool = false;
    /// The kind's own keys of a file, strict (unknown keys refused); the header's keys are
    /// not seen here.
    type Input: DeserializeOwned;
    /// The derived and verified result; its serialization is the `results` of the JSON.
    type Result: Serialize;
    /// Checks the input and builds the problem; errors are located in `src`.
    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic>;
    /// Derives the result and verifies it, exactly and numerically.
    fn derive(&self) -> Result<Derivation<Self::Result>, SolveError>;
    /// The worked solution of a derivation: its steps, and what its verification says (the
    /// registry appends that as the page's last step, so a kind cannot forget it or put it
    /// elsewhere).
    fn present(&self, header: &Header, d: &Derivation<Self::Result>) -> Presented;
}

/// A kind's worked solution: the steps of the derivation, and the blocks of the verification
/// step, which [`crate::kinds`] appends under its heading as the last step of the page.
#[derive(Clone, Debug)]
pub(crate) struct Presented {
    pub(crate) steps: Vec<Step>,
    pub(crate) verification: Vec<Block>,
}

/// A derived, verified result with what was checked and how it ended.
#[derive(Clone, Debug)]
pub(crate) struct Derivation<R> {
    pub(crate) result: R,
    pub(crate) verification: Verification,
    pub(crate) outcome: Outcome,
}

impl<R> Derivation<R> {
    /// A verified result.
    pub(crate) fn verified(result: R, verification: Verification) -> Derivation<R> {
        Derivation {
            result,
            verification,
            outcome: Outcome::Verified,
        }
    }
}
