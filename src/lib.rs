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
pub use render::book::{Book, BuildError, BuildOptions, build};
pub use solution::ik_steps::unreachable;
pub use solution::{Lang, Solution, SolveError};

/// Solves a loaded problem: derives, verifies and writes up the steps.
pub fn solve(p: &Problem) -> Result<Solution, SolveError> {
    match p {
        Problem::DhForward(d) => solution::dh_forward::solve(d),
        Problem::IkPlanar(p) => solution::ik_planar::solve(p),
        Problem::IkScara(p) => solution::ik_scara::solve(p),
        Problem::Jacobian(p) => solution::jacobian::solve(p),
        Problem::MatrixProduct(p) => solution::matrix_product::solve(p),
        Problem::Transform2d(p) => solution::transform_2d::solve(p),
        Problem::Frames3d(p) => solution::frames_3d::solve(p),
        Problem::RotationSequence(p) => solution::rotation_sequence::solve(p),
    }
}
