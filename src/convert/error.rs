//! Why a conversion failed.

use crate::problem::diag::Diagnostic;

/// Why a conversion failed: bad input (exit 2) or a converted file that does not give the
/// original's transform (a failed proof, exit 1; a bug if it ever happens).
#[derive(Debug, thiserror::Error)]
pub enum ConvertError {
    /// Bad input: the file, or one that cannot be converted (exit 2).
    #[error("{0}")]
    Input(Box<Diagnostic>),
    /// The converted file does not load back, or does not give the original's result (exit 1).
    #[error("{}", Diagnostic::file(.file, format!("the converted file does not give the same {}: {}", .what, .detail)))]
    Disproved {
        /// The problem file.
        file: String,
        /// What the converted file does not give.
        what: &'static str,
        /// How it differs.
        detail: String,
    },
    /// The proof needs a product beyond the limits of the canonical form (exit 2, as for a
    /// chain too large to solve).
    #[error("{}", Diagnostic::file(.file, format!("the conversion cannot be proven: {}", .detail))
        .hint("see the guide, Budgets and limits"))]
    TooLarge {
        /// The problem file.
        file: String,
        /// Which limit the proof passes.
        detail: String,
    },
}

impl ConvertError {
    /// The exit code: 2 for bad input, 1 for a failed proof.
    pub fn exit_code(&self) -> u8 {
        match self {
            ConvertError::Input(_) | ConvertError::TooLarge { .. } => 2,
            ConvertError::Disproved { .. } => 1,
        }
    }
}

impl From<Diagnostic> for ConvertError {
    fn from(d: Diagnostic) -> Self {
        ConvertError::Input(Box::new(d))
    }
}
