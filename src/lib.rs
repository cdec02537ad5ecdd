//! kinematex derives robot kinematics and 2D/3D transformations symbolically, proves every
//! result exactly and numerically, and writes worked solutions as the pages of a study book.
//!
//! The pipeline: [`problem`] loads a file, [`solution`] derives and verifies it (with the
//! exact [`algebra`] and the numeric [`verify`]), [`render`] writes Markdown, LaTeX, JSON or HTML.

// Diagnostics are large but rare; boxing them would only add noise at every `?`.
#![allow(clippy::result_large_err)]

pub mod algebra;
pub mod kinematics;
pub mod print;
pub mod problem;
pub mod render;
pub mod solution;
pub mod verify;

pub use algebra::compact::compact;
pub use algebra::expr::Expr;
pub use algebra::matrix::Matrix;
pub use algebra::poly::Poly;
pub use problem::{Diagnostic, Problem, load};
pub use solution::{Lang, Solution, SolveError};

/// Solves a loaded problem: derives, verifies and writes up the steps.
pub fn solve(p: &Problem) -> Result<Solution, SolveError> {
    match p {
        Problem::DhForward(d) => solution::dh_forward::solve(d),
    }
}
