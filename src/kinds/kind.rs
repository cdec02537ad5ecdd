//! What a problem kind is: its name, its strict input, how it is loaded, derived (and
//! verified) and presented. The registry in [`crate::kinds`] lists the kinds; everything else
//! (the `kind` key's choices, loading, solving, JSON) is generated from that list.

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::kinds::capability::Capabilities;
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::{Outcome, SolveError, Step};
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
    /// The steps of the worked solution of a derivation.
    fn present(&self, header: &Header, d: &Derivation<Self::Result>) -> Vec<Step>;
    /// What else the kind can do (grading, practice, code export, conversion); one line of
    /// its `impl Kind`: `Capabilities::NONE.graded().practised()`.
    fn capabilities() -> Capabilities<Self> {
        Capabilities::NONE
    }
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

/// The `impl Kind` of a kind whose folder has the usual parts: `input::Input` read by
/// `input::load`, `derive::derive`, and `page::present` (given the header where the kind's
/// page uses it: `present: with_header`). A kind whose parts differ writes its `impl Kind`.
///
/// ```ignore
/// kind_in_folder! {
///     DhForward, "dh-forward", result: derive::ForwardResult,
///     present: without_header,
///     capabilities: Capabilities::NONE.graded().practised(),
/// }
/// ```
macro_rules! kind_in_folder {
    (
        $ty:ty, $name:literal, result: $result:ty,
        $(may_be_unreachable: $unreachable:literal,)?
        present: $present:ident,
        capabilities: $caps:expr $(,)?
    ) => {
        impl $crate::kinds::Kind for $ty {
            const NAME: &'static str = $name;
            $(const MAY_BE_UNREACHABLE: bool = $unreachable;)?
            type Input = input::Input;
            type Result = $result;

            fn load(
                input: Self::Input,
                src: &$crate::problem::diag::Source,
            ) -> Result<Self, $crate::problem::diag::Diagnostic> {
                input::load(input, src)
            }

            fn derive(
                &self,
            ) -> Result<$crate::kinds::kind::Derivation<Self::Result>, $crate::solution::SolveError>
            {
                derive::derive(self)
            }

            fn present(
                &self,
                header: &$crate::problem::header::Header,
                d: &$crate::kinds::kind::Derivation<Self::Result>,
            ) -> Vec<$crate::solution::Step> {
                kind_in_folder!(@present $present, self, header, d)
            }

            fn capabilities() -> $crate::kinds::capability::Capabilities<Self> {
                use $crate::kinds::capability::Capabilities;
                $caps
            }
        }
    };
    (@present with_header, $s:expr, $h:expr, $d:expr) => {
        page::present($s, $h, $d)
    };
    (@present without_header, $s:expr, $h:expr, $d:expr) => {{
        let _ = $h;
        page::present($s, $d)
    }};
}
pub(crate) use kind_in_folder;
