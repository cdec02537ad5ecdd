//! Why a book could not be built, and its exit code.

use crate::problem::diag::Diagnostic;
use crate::render::site::PageError;
use crate::solution::SolveError;

/// Why a book could not be built.
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    /// A problem file, `book.toml` or a template is wrong (exit 2).
    #[error("{0}")]
    Input(Diagnostic),
    /// A problem could not be solved: a failed verification (exit 1) or too large (exit 2).
    #[error("{}", Diagnostic::file(.file, .error.to_string()))]
    Solve {
        /// The problem file.
        file: String,
        /// Why it could not be solved.
        error: SolveError,
    },
    /// A page's math could not be typeset, or a page is too large (exit 2).
    #[error("{0}")]
    Page(PageError),
    /// A formula of a lesson does not hold (exit 1).
    #[error("{0}")]
    Lesson(Diagnostic),
    /// An inverse-kinematics target is out of reach and the file does not say
    /// `expect = "unreachable"` (exit 2; `solve` still prints the page that explains why).
    #[error("{}", Diagnostic::file(.file, .why.as_str())
        .hint("to keep the page, add expect = \"unreachable\" at the top of the file"))]
    Unreachable {
        /// The problem file.
        file: String,
        /// Why the target is out of reach.
        why: String,
    },
    /// The output could not be written (exit 2).
    #[error("{}", Diagnostic::file(.path, format!("cannot write the book: {}", .error)))]
    Io {
        /// The path that could not be written.
        path: String,
        /// The error of the file system.
        error: std::io::Error,
    },
}

impl BuildError {
    /// The process exit code: 1 for a failed verification, 2 for everything else.
    pub fn exit_code(&self) -> u8 {
        match self {
            BuildError::Solve { error, .. } if error.is_failed_check() => 1,
            BuildError::Lesson(_) => 1,
            _ => 2,
        }
    }
}

impl From<crate::lesson::LessonError> for BuildError {
    fn from(e: crate::lesson::LessonError) -> Self {
        match e {
            crate::lesson::LessonError::Input(d) => BuildError::Input(d),
            crate::lesson::LessonError::False(d) => BuildError::Lesson(d),
        }
    }
}

impl From<Diagnostic> for BuildError {
    fn from(d: Diagnostic) -> Self {
        BuildError::Input(d)
    }
}
