//! The worked-solution model, one for every problem kind: an ordered list of steps (a heading
//! and blocks of prose, display math, tables and legends), the results in machine form (what
//! JSON carries) and the verification record. Steps carry message keys and values; the words
//! come from a catalog at rendering, so a second language needs no change to a solver.

pub mod present;
pub mod words;

use crate::print::latex::LegendEntry;
use crate::verify::Verification;
pub use words::{Lang, Msg, Words};

/// A worked solution.
#[derive(Clone, Debug)]
pub struct Solution {
    pub title: String,
    pub kind: &'static str,
    /// The problem statement, Markdown, as written in the file.
    pub statement: Option<String>,
    pub steps: Vec<Step>,
    /// The results in machine form.
    pub results: serde_json::Map<String, serde_json::Value>,
    pub verification: Verification,
    /// How the problem ended: verified, or verified and out of reach.
    pub outcome: Outcome,
}

impl Solution {
    /// Why the target is out of reach, with the numbers, if it is.
    pub fn unreachable(&self) -> Option<&str> {
        match &self.outcome {
            Outcome::Unreachable(why) => Some(why),
            Outcome::Verified => None,
        }
    }
}

/// How a solved problem ended. `check`, `solve` and `build` all read this one verdict.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Derived and verified.
    Verified,
    /// Verified, and the target is out of reach: the page explains why; the file is refused
    /// unless it says `expect = "unreachable"`.
    Unreachable(String),
}

/// One step of a solution.
#[derive(Clone, Debug)]
pub struct Step {
    pub heading: Words,
    pub blocks: Vec<Block>,
}

/// A block of a step.
#[derive(Clone, Debug)]
pub enum Block {
    /// A paragraph of prose (Markdown with inline `$…$` math).
    Text(Words),
    /// Display math (LaTeX, without delimiters).
    Math(String),
    /// A table of cells, with a header row.
    Table {
        head: Vec<Cell>,
        rows: Vec<Vec<Cell>>,
    },
    /// The abbreviations used, each with its definition.
    Legend(Vec<LegendEntry>),
    /// A figure: an SVG document, a file stem to save it under, and its alternative text.
    Figure {
        name: String,
        svg: String,
        alt: Words,
    },
}

/// A table cell: words, or inline math (LaTeX without delimiters).
#[derive(Clone, Debug)]
pub enum Cell {
    Words(Words),
    Math(String),
}

/// Why a problem could not be solved.
#[derive(Debug, thiserror::Error)]
pub enum SolveError {
    /// Too large to derive within the documented budget (bad input: exit 2).
    #[error("{0}")]
    TooLarge(String),
    /// A derived result failed its check (exit 1).
    #[error(transparent)]
    Verify(crate::verify::VerifyError),
    /// The results could not be written as JSON (a bug).
    #[error("the results cannot be written as JSON: {0}")]
    Results(String),
    /// A matrix product too large to expand within the documented budget (bad input: exit 2),
    /// or of shapes that do not fit (a bug; exit 2).
    #[error(transparent)]
    Product(crate::algebra::matrix::ProductError),
    /// An operation whose inverse cannot be written exactly (bad input: exit 2).
    #[error("{}", .0.message)]
    Inverse(crate::kinematics::transform2d::InverseError),
    /// A derivation that could not produce what it promises, such as a frame without motions
    /// (a bug, not a failed check; exit 2).
    #[error("the derivation failed: {what} (a bug)")]
    Derivation { what: &'static str },
}

impl From<crate::algebra::matrix::ProductError> for SolveError {
    fn from(e: crate::algebra::matrix::ProductError) -> Self {
        SolveError::Product(e)
    }
}

impl From<crate::algebra::poly::TooLarge> for SolveError {
    /// An expansion beyond the budget, reported as the product it was part of.
    fn from(e: crate::algebra::poly::TooLarge) -> Self {
        SolveError::Product(e.into())
    }
}

impl From<crate::verify::VerifyError> for SolveError {
    /// A value beyond the range of floating point is bad input (exit 2), not a failed check.
    fn from(e: crate::verify::VerifyError) -> Self {
        match e {
            crate::verify::VerifyError::OutOfRange { .. } => SolveError::TooLarge(e.to_string()),
            e => SolveError::Verify(e),
        }
    }
}

/// The step that lists the abbreviations of a page, if it uses any.
pub fn legend_step(entries: &[LegendEntry]) -> Option<Step> {
    (!entries.is_empty()).then(|| Step {
        heading: Words::new(Msg::Legend),
        blocks: vec![
            Block::Text(Words::new(Msg::LegendIntro)),
            Block::Legend(entries.to_vec()),
        ],
    })
}

/// A LaTeX bmatrix of rows of LaTeX entries.
pub fn bmatrix(rows: &[Vec<String>]) -> String {
    let body: Vec<String> = rows.iter().map(|r| r.join(" & ")).collect();
    format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
        body.join(" \\\\ ")
    )
}
