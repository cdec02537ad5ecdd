//! kinematex derives robot kinematics and 2D/3D transformations symbolically, proves every
//! result exactly and numerically, and writes worked solutions as the pages of a study book.
//!
//! The pipeline: [`problem`] reads a file and its shared header, [`kinds`] loads, derives
//! (with the exact [`algebra`]), verifies ([`verify`]) and presents it as a [`Solution`] (the
//! page model of [`solution`]), [`render`] writes Markdown, LaTeX, JSON or HTML, and [`book`]
//! assembles the pages into a book and a site.
//!
//! # The public face
//!
//! What the command line, the tests and the benches use, and nothing else, is public:
//! - [`parse`], [`load`], [`solve`], [`build`]: a problem from text or a file, its verified
//!   solution, the book; [`Problem`], [`Solution`], [`Outcome`], [`SolveError`],
//!   [`Diagnostic`], [`Book`], [`BuildOptions`], [`BuildError`].
//! - `kinds::Kind`: what a problem kind is (the registry in [`kinds`] lists them).
//! - [`lesson`]: Markdown lessons whose `kinematex` blocks are derived, proven and typeset
//!   ([`lesson::lesson`], [`lesson::has_blocks`]), and [`book::check_lesson`].
//! - [`render`]: [`render::markdown::markdown`], [`render::json::json`], the templates.
//! - [`output`]: the files `-o` writes, whole and never the input ([`output::write_whole`],
//!   [`output::not_the_input`]).
//! - [`grade`]: a student's answer graded against a problem ([`grade::grade`],
//!   [`grade::grade_files`]), and the named mistakes ([`grade::mistake`]).
//! - The engine, for checks from outside: [`Expr`], [`Poly`], [`Matrix`], [`compact`],
//!   [`algebra::lower::value`] and [`algebra::lower::angle`] (the input syntax),
//!   [`kinematics::dh::Chain`], [`print::sympy::sympy`], [`print::latex::latex`], and the
//!   checks of [`verify`].
//!
//! Everything else is `pub(crate)`: modules are public so that these paths exist, their other
//! items are not.
//!
//! ```
//! // The two-link planar arm: its closed form, verified exactly and numerically.
//! let file = r#"
//! title = "Two-link arm"
//! kind = "dh-forward"
//! [robot]
//! [[robot.links]]
//! joint = "revolute"
//! a = "L1"
//! alpha = "0"
//! d = "0"
//! theta = "theta1"
//! [[robot.links]]
//! joint = "revolute"
//! a = "L2"
//! alpha = "0"
//! d = "0"
//! theta = "theta2"
//! "#;
//! let problem = kinematex::parse("arm.toml", file).unwrap();
//! let solution = kinematex::solve(&problem).unwrap();
//! let x = &solution.results["transform"][0][3];
//! assert_eq!(x, "L1*cos(theta1) + L2*cos(theta1 + theta2)");
//! let page = kinematex::render::markdown::markdown(&solution, kinematex::Lang::En);
//! assert!(page.contains("C_{12}"));
//!
//! // A unit-less angle is refused, with the place and a hint.
//! let bad = file.replacen(r#"alpha = "0""#, r#"alpha = "90""#, 1);
//! let err = kinematex::parse("arm.toml", &bad).unwrap_err();
//! assert_eq!(
//!     err.hint.as_deref(),
//!     Some("write `90deg` for degrees or `90rad` for radians")
//! );
//! ```

// Diagnostics are large but rare; boxing them would only add noise at every `?`.
#![allow(clippy::result_large_err)]
#![warn(missing_docs, unreachable_pub)]

pub mod algebra;
pub mod book;
pub mod codegen;
pub mod convert;
pub mod grade;
pub mod kinds;
pub mod kinematics;
pub mod lesson;
pub mod output;
pub mod practice;
pub mod print;
pub mod problem;
pub mod render;
pub mod solution;
pub mod verify;

pub use algebra::compact::compact;
pub use algebra::expr::Expr;
pub use algebra::matrix::Matrix;
pub use algebra::poly::Poly;
pub use book::{Book, BuildError, BuildOptions, build};
pub use kinds::{Problem, load_file as load, parse, solve};
pub use problem::Diagnostic;
pub use solution::{Lang, Outcome, Solution, SolveError};
