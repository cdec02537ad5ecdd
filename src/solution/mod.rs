//! The worked-solution model, one for every problem kind: an ordered list of steps (a heading
//! and blocks of prose, display math, tables and legends), the results in machine form (what
//! JSON carries) and the verification record. Steps carry message keys and values; the words
//! come from a catalog at rendering, so a second language needs no change to a solver.

pub mod figure;
pub(crate) mod present;
pub(crate) mod words;

use crate::print::latex::LegendEntry;
use crate::print::numbers;
use crate::verify::Verification;
pub use words::{Lang, Msg, Words};

/// A worked solution.
#[derive(Clone, Debug)]
pub struct Solution {
    /// The title of the page.
    pub title: String,
    pub(crate) kind: &'static str,
    /// The problem statement, Markdown, as written in the file.
    pub(crate) statement: Option<String>,
    /// The steps of the derivation, in order.
    pub steps: Vec<Step>,
    /// The results in machine form.
    pub results: serde_json::Map<String, serde_json::Value>,
    /// The checks that proved the results.
    pub verification: Verification,
    /// How the problem ended: verified, or verified and out of reach.
    pub outcome: Outcome,
}

impl Solution {
    /// Takes the verification step out of the page (the book moves it to its verification
    /// page). It is the last step of every solution: the registry appends it
    /// ([`crate::kinds`]), after the steps a kind presents.
    pub(crate) fn take_verification_step(&mut self) -> Option<Step> {
        self.steps.pop()
    }

    /// Why the target is out of reach, with the numbers, in English, if it is.
    pub fn unreachable(&self) -> Option<String> {
        match &self.outcome {
            Outcome::Unreachable(u) => Some(u.explain(Lang::En)),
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
    Unreachable(Unreachable),
}

/// A target out of reach of an arm, with the numbers that show it.
#[derive(Clone, Debug, PartialEq)]
pub enum Unreachable {
    /// A planar arm's point outside the annulus it reaches.
    Annulus(Annulus),
    /// A six-joint arm's wrist point out of reach (or no solution on the asked branch).
    Spatial(Spatial),
}

/// A planar arm's point outside the annulus it reaches.
#[derive(Clone, Debug, PartialEq)]
pub struct Annulus {
    /// The point that must be reached is the wrist point (a three-link arm), not the target.
    pub(crate) wrist: bool,
    /// Beyond the outer circle of the reachable annulus or inside the inner one (decided
    /// exactly).
    pub(crate) side: crate::kinematics::ik::Side,
    /// The distance of the point from the base, and the annulus's radii.
    pub(crate) r: f64,
    pub(crate) r_min: f64,
    pub(crate) r_max: f64,
    pub(crate) cos_theta2: f64,
}

/// Why a six-joint arm reaches no solution, with the numbers.
#[derive(Clone, Debug, PartialEq)]
pub enum Spatial {
    /// The wrist point is nearer to axis 1 than the arm's offset from it: A·cos q1 + B·sin q1 =
    /// C has no root (√(A² + B²) < |C|).
    Shoulder {
        /// √(A² + B²).
        rho: f64,
        /// |C|, the offset.
        offset: f64,
    },
    /// The arm point is at distance r from the shoulder, outside [r_min, r_max] (r_max is
    /// infinite for a boom).
    Arm {
        /// The distance of the arm point from the shoulder.
        r: f64,
        /// The least distance the arm reaches.
        r_min: f64,
        /// The greatest distance the arm reaches.
        r_max: f64,
    },
    /// The target is reached, but on none of the branches the file asks for.
    Branch {
        /// The branches the file asks for.
        asked: String,
        /// The names of the branches that reach the target.
        reached: Vec<String>,
    },
}

impl Unreachable {
    /// Why, with the numbers (to six decimals, as a person writes them; a value beyond floating
    /// point is named so).
    pub(crate) fn explain(&self, lang: Lang) -> String {
        let show = |x: f64| {
            if x.is_finite() {
                numbers::trimmed(x, 6)
            } else {
                Words::new(Msg::UnreachableBeyondFloat).say(lang)
            }
        };
        match self {
            Unreachable::Annulus(a) => {
                let msg = match a.side {
                    crate::kinematics::ik::Side::Outer => Msg::UnreachableOuter,
                    crate::kinematics::ik::Side::Inner => Msg::UnreachableInner,
                };
                let point = Words::new(if a.wrist {
                    Msg::UnreachableWrist
                } else {
                    Msg::UnreachableTarget
                });
                Words::new(msg)
                    .with_words("point", point)
                    .with("r", show(a.r))
                    .with("rmin", show(a.r_min))
                    .with("rmax", show(a.r_max))
                    .with("c2", show(a.cos_theta2))
                    .say(lang)
            }
            Unreachable::Spatial(Spatial::Shoulder { rho, offset }) => {
                Words::new(Msg::UnreachableSpatialShoulder)
                    .with("rho", show(*rho))
                    .with("offset", show(*offset))
                    .say(lang)
            }
            Unreachable::Spatial(Spatial::Arm { r, r_min, r_max }) => {
                let w = if r_max.is_finite() {
                    Words::new(Msg::UnreachableSpatialArm).with("rmax", show(*r_max))
                } else {
                    Words::new(Msg::UnreachableSpatialBoom)
                };
                w.with("r", show(*r)).with("rmin", show(*r_min)).say(lang)
            }
            Unreachable::Spatial(Spatial::Branch { asked, reached }) => {
                Words::new(Msg::UnreachableSpatialBranch)
                    .with("asked", asked.clone())
                    .with("reached", reached.join(", "))
                    .say(lang)
            }
        }
    }
}

/// One step of a solution.
#[derive(Clone, Debug)]
pub struct Step {
    pub(crate) heading: Words,
    /// The blocks of the step, in order.
    pub blocks: Vec<Block>,
}

/// A block of a step.
#[derive(Clone, Debug)]
pub enum Block {
    /// A paragraph of prose (Markdown with inline `$…$` math).
    Text(Words),
    /// Display math (LaTeX, without delimiters).
    Math(String),
    /// Display math with words in it: each `{$name}` of the LaTeX is one of the words, said in
    /// the page's language and set as `\text{…}`.
    MathWords {
        /// The LaTeX, with `{$name}` where a word goes.
        tex: String,
        /// The words, by name.
        words: Vec<(&'static str, Words)>,
    },
    /// A table of cells, with a header row.
    Table {
        /// The header row.
        head: Vec<Cell>,
        /// The rows of the body.
        rows: Vec<Vec<Cell>>,
    },
    /// The abbreviations used, each with its definition.
    Legend(Vec<LegendEntry>),
    /// A figure: what to draw (written out as SVG by the renderer), a file stem to save it
    /// under, and its alternative text.
    Figure {
        /// The file stem to save it under.
        name: String,
        /// What to draw.
        figure: figure::Figure,
        /// The alternative text.
        alt: Words,
    },
}

/// The LaTeX of math with words, in a language (see [`Block::MathWords`]).
pub(crate) fn math_words(tex: &str, words: &[(&'static str, Words)], lang: Lang) -> String {
    let mut out = tex.to_string();
    for (name, w) in words {
        out = out.replace(
            &format!("{{${name}}}"),
            &format!("\\text{{{}}}", w.say(lang)),
        );
    }
    out
}

/// A table cell: words, or inline math (LaTeX without delimiters).
#[derive(Clone, Debug)]
pub enum Cell {
    /// Words.
    Words(Words),
    /// Inline math (LaTeX without delimiters).
    Math(String),
}

/// Why a problem could not be solved.
#[derive(Debug, thiserror::Error)]
pub enum SolveError {
    /// A value beyond the range of floating point met by the numeric check (bad input: exit 2,
    /// not a failed check).
    #[error(transparent)]
    OutOfRange(crate::verify::VerifyError),
    /// A derived result failed its check (exit 1).
    #[error(transparent)]
    Verify(crate::verify::VerifyError),
    /// The results could not be written as JSON (a bug).
    #[error("the results cannot be written as JSON: {0}")]
    Results(#[from] serde_json::Error),
    /// A DH chain whose product passes a budget of the exact expansion (bad input: exit 2).
    #[error("{}", chain_too_large(.0))]
    Chain(crate::algebra::matrix::ProductError),
    /// A product of matrices that cannot be formed or expanded within the budgets (bad input:
    /// exit 2).
    #[error(transparent)]
    Product(crate::algebra::matrix::ProductError),
    /// A product whose size, bounded from its factors before multiplying, passes the term
    /// budget (bad input: exit 2).
    #[error(
        "the product {name} is too large to expand exactly: its entries could hold {bound} terms together (Σ|a_ik|·|b_kj| over its factors), over the limit of {} (see the guide, Budgets and limits)",
        crate::algebra::poly::MAX_TERMS
    )]
    ProductBound {
        /// The name of the product.
        name: String,
        /// The bound on its terms.
        bound: usize,
    },
    /// The results of a whole problem, bounded before they are computed, pass the budget of
    /// one problem (bad input: exit 2).
    #[error(
        "{what} could hold {bound} canonical terms together, over the budget of {limit} for one problem (see the guide, Budgets and limits)"
    )]
    Budget {
        /// What is bounded.
        what: String,
        /// The bound on its canonical terms.
        bound: usize,
        /// The budget of one problem.
        limit: usize,
    },
    /// A determinant too large to expand back for its check (bad input: exit 2).
    #[error("the determinant is too large to expand ({} terms)", .0.terms)]
    Determinant(crate::algebra::poly::TooLarge),
    /// Two derivations of the linear part of a Jacobian disagree (exit 1, like a failed check).
    #[error("exact check failed: {0}")]
    Disagree(crate::kinematics::jacobian::Disagreement),
    /// The compacted determinant a page prints does not expand to the exact determinant (exit
    /// 1, like a failed check).
    #[error(
        "exact check failed: the compacted determinant does not expand to the determinant of the Jacobian"
    )]
    DeterminantMismatch,
    /// An operation whose inverse cannot be written exactly (bad input: exit 2).
    #[error("{}", .0.message)]
    Inverse(crate::kinematics::transform2d::InverseError),
    /// A derivation that could not produce what it promises, such as a frame without motions
    /// (a bug, not a failed check; exit 2).
    #[error("the derivation failed: {what} (a bug)")]
    Derivation {
        /// What the derivation could not produce.
        what: &'static str,
    },
    /// The expressions of an inverse-kinematics derivation, too large to expand exactly within
    /// the budgets (bad input: exit 2).
    #[error("{}", expansion_too_large(.0))]
    Expansion(crate::algebra::poly::TooLarge),
    /// The closed form of an arm is not of the shape its inverse solution reads: no two-link
    /// identity (x² + y² free of θ1, linear in cos θ2), the SCARA's height not linear in d3, or
    /// its orientation not an angle in θ4 (exit 1, like a failed check).
    #[error("exact check failed: {0}")]
    IkShape(crate::kinematics::ik::ShapeError),
    /// Two derivations of the dynamics disagree, or a property of the equations of motion
    /// fails (exit 1, like a failed check).
    #[error("{0}")]
    DynamicsCheck(String),
    /// The mass matrix is not positive definite at a sampled configuration: some joint
    /// motion moves no mass (bad input: exit 2).
    #[error(
        "the mass matrix is not positive definite at sampled configuration {sample}: some joint motion moves no mass (a joint whose links carry no mass and no inertia beyond it, or only point masses on its axis); give those links a mass or an inertia"
    )]
    SingularMass {
        /// The index of the sampled configuration.
        sample: usize,
    },
}

impl SolveError {
    /// Whether a derived result failed a check (exit 1), rather than the input being too large
    /// or bad (exit 2).
    pub(crate) fn is_failed_check(&self) -> bool {
        matches!(
            self,
            SolveError::Verify(_)
                | SolveError::Disagree(_)
                | SolveError::DeterminantMismatch
                | SolveError::IkShape(_)
                | SolveError::DynamicsCheck(_)
        )
    }
}

/// The message of a chain too large to expand: the term budget with its cause, the other
/// budgets as the algebra says them.
fn chain_too_large(e: &crate::algebra::matrix::ProductError) -> String {
    use crate::algebra::matrix::ProductError;
    use crate::algebra::poly::Limit;
    match e {
        ProductError::TooLarge(t) if t.limit != Limit::Terms => {
            format!("the chain cannot be expanded exactly: {t} (see the guide, Budgets and limits)")
        }
        ProductError::TooLarge(t) => format!(
            "the chain is too large to expand exactly: its partial product reached {} canonical terms, over the limit of {} (see the guide, Budgets and limits); chains with many revolute joints on twisted axes grow exponentially",
            t.terms,
            crate::kinematics::dh::MAX_CHAIN_TERMS
        ),
        ProductError::Shape(s) => s.to_string(),
    }
}

/// The message of an expansion beyond a budget: the term budget with its size, the other
/// budgets as the algebra says them.
fn expansion_too_large(t: &crate::algebra::poly::TooLarge) -> String {
    if t.limit != crate::algebra::poly::Limit::Terms {
        return format!(
            "the expressions cannot be expanded exactly: {t} (see the guide, Budgets and limits)"
        );
    }
    format!(
        "the expressions are too large to expand exactly (about {} terms)",
        t.terms
    )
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
            crate::verify::VerifyError::OutOfRange { .. } => SolveError::OutOfRange(e),
            e => SolveError::Verify(e),
        }
    }
}

/// The step that lists the abbreviations of a page, if it uses any.
pub(crate) fn legend_step(entries: &[LegendEntry]) -> Option<Step> {
    (!entries.is_empty()).then(|| Step {
        heading: Words::new(Msg::Legend),
        blocks: vec![
            Block::Text(Words::new(Msg::LegendIntro)),
            Block::Legend(entries.to_vec()),
        ],
    })
}

/// The line to set under a formula that defines the abbreviations of sums of angles it uses
/// (`C_{124}`, `S_{12}`) which the page has not defined yet, so that a sign such as the −θ4 in
/// C₁₂₄ is seen where it is first used, not only in the legend at the end. Each one defined is
/// added to `defined`. `None` if the formula uses no new one.
pub(crate) fn sums_where(
    tex: &str,
    entries: &[LegendEntry],
    defined: &mut std::collections::BTreeSet<String>,
) -> Option<Block> {
    let new: Vec<String> = entries
        .iter()
        .filter(|e| e.latex.starts_with("C_{") || e.latex.starts_with("S_{"))
        .filter(|e| tex.contains(&e.latex) && defined.insert(e.latex.clone()))
        .map(|e| format!("${} = {}$", e.latex, e.definition))
        .collect();
    (!new.is_empty()).then(|| Block::Text(Words::new(Msg::SumsWhere).with("list", new.join(", "))))
}

/// A LaTeX bmatrix of rows of LaTeX entries, one row a line: `\begin{bmatrix}` ends its line,
/// each row but the last ends in `\\` at the line's end, `\end{bmatrix}` begins its line (the
/// Markdown rule: a code host's renderer keeps rows that sit one a line).
pub(crate) fn bmatrix(rows: &[Vec<String>]) -> String {
    let body: Vec<String> = rows.iter().map(|r| r.join(" & ")).collect();
    format!(
        "\\begin{{bmatrix}}\n{}\n\\end{{bmatrix}}",
        body.join(" \\\\\n")
    )
}

/// A column vector written inline (in a sentence or a table cell) as a transposed row,
/// `\begin{bmatrix} a & b & c \end{bmatrix}^{T}`: inline math holds no `\\` (the Markdown rule).
pub(crate) fn column_inline(entries: &[String]) -> String {
    format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}^{{T}}",
        entries.join(" & ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_are_defined_where_first_used() {
        let e = crate::algebra::lower::value(
            "cos(t1) + cos(t1 + t2) + sin(t1 + t2 - t4) + cos(t1 + t2 - t4)",
        )
        .unwrap();
        let legend = crate::print::latex::Legend::for_exprs([&e]);
        let entries = legend.entries();
        let mut defined = std::collections::BTreeSet::new();
        let said = |b: Option<Block>| match b {
            Some(Block::Text(w)) => Some(w.say(Lang::En)),
            _ => None,
        };
        // (formula, the line under it): a single angle is not a sum; each sum once.
        let cases = [
            (
                "c_{1} + C_{12}",
                Some("where $C_{12} = \\cos(t_{1}+t_{2})$."),
            ),
            ("C_{12}^{2}", None),
            (
                "S_{124} - C_{12} C_{124}",
                Some(
                    "where $C_{124} = \\cos(t_{1}+t_{2}-t_{4})$, $S_{124} = \\sin(t_{1}+t_{2}-t_{4})$.",
                ),
            ),
            ("c_{1}", None),
        ];
        for (tex, want) in cases {
            assert_eq!(
                said(sums_where(tex, &entries, &mut defined)).as_deref(),
                want,
                "{tex}"
            );
        }
    }
}
