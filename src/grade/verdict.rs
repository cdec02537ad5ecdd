//! What grading says: the verdict (right, wrong with the entries that differ and the named
//! mistake, or refused), its text and JSON and exit code, and the answer file's form.

use super::mistake::Mistake;
use crate::problem::diag::Diagnostic;
use crate::solution::SolveError;
use serde::Deserialize;
use serde_json::json;
use std::collections::BTreeMap;
use std::ops::Range;
use toml::Spanned;

/// The tolerance of a joint's formula through a rounded joint (θ1 written through a decimal
/// θ2): 0.001 rad, about 0.06°. A decimal itself is judged by the places it gives: the result
/// rounded to them.
pub const DECIMAL_TOLERANCE: f64 = 1e-3;

/// Why an answer could not be graded: bad input (exit 2).
#[derive(Debug, thiserror::Error)]
pub enum GradeError {
    /// The problem or the answer file is wrong.
    #[error("{0}")]
    Input(#[from] Diagnostic),
    /// The problem could not be solved.
    #[error("{}", Diagnostic::file(.file, format!("the problem does not solve: {}", .error)))]
    Problem {
        /// The problem file.
        file: String,
        /// Why it could not be solved.
        error: SolveError,
    },
}

/// The verdict on an answer.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    /// Whether the answer is right (exactly, or as a decimal rounded to the places it gives).
    pub correct: bool,
    /// Proven exactly (false when accepted as a decimal rounded to its places, or only
    /// numerically where the value has no exact form, or wrong).
    pub exact: bool,
    /// The entries that differ, [row, column] from 1 (a point's or a joint's: [i, 1]).
    pub wrong_entries: Vec<[usize; 2]>,
    /// The named mistake the answer makes, if one is recognised.
    pub mistake: Option<Mistake>,
    /// The verdict explained, in words.
    pub explanation: String,
    /// Inverse kinematics: the branch the angles are (`elbow-up`, `elbow-down`).
    pub branch: Option<String>,
}

impl Verdict {
    /// A wrong answer: its entries that differ, and what differs said with the named mistake
    /// that explains them, or that none does.
    pub(super) fn wrong(
        wrong_entries: Vec<[usize; 2]>,
        mistake: Option<Mistake>,
        mut explanation: String,
        branch: Option<String>,
    ) -> Verdict {
        match mistake {
            Some(m) => {
                explanation.push(' ');
                explanation.push_str(m.explanation());
            }
            None => explanation.push_str(" No named mistake explains them."),
        }
        Verdict {
            correct: false,
            exact: false,
            wrong_entries,
            mistake,
            explanation,
            branch,
        }
    }

    /// 0 right, 1 wrong.
    pub fn exit_code(&self) -> u8 {
        if self.correct { 0 } else { 1 }
    }

    /// `{"correct", "wrong_entries", "mistake", "explanation", "exact", "branch"}`.
    pub fn json(&self) -> String {
        let v = json!({
            "correct": self.correct,
            "wrong_entries": self.wrong_entries,
            "mistake": self.mistake.map(Mistake::name),
            "explanation": self.explanation,
            "exact": self.exact,
            "branch": self.branch,
        });
        let mut s = serde_json::to_string_pretty(&v).expect("JSON serialises");
        s.push('\n');
        s
    }

    /// A short verdict for a person.
    pub fn text(&self) -> String {
        let mut s = String::from(if self.correct { "right: " } else { "wrong: " });
        s.push_str(&self.explanation);
        s.push('\n');
        if let Some(m) = self.mistake {
            s.push_str(&format!("mistake: {}\n", m.name()));
        }
        s
    }
}

/// One value of the answer file: its text, where it is, its field and its place.
pub(super) struct Entry {
    pub(super) text: String,
    pub(super) span: Range<usize>,
    pub(super) field: String,
    pub(super) at: [usize; 2],
}

pub(super) type Rows = Spanned<Vec<Spanned<Vec<Spanned<String>>>>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct AnswerFile {
    pub(super) matrix: Option<Rows>,
    pub(super) inverse: Option<Rows>,
    pub(super) value: Option<Spanned<String>>,
    pub(super) point: Option<Spanned<Vec<Spanned<String>>>>,
    /// The joint torques of a dynamics problem.
    pub(super) torque: Option<Spanned<Vec<Spanned<String>>>>,
    /// The gravity vector of a dynamics problem.
    pub(super) gravity: Option<Spanned<Vec<Spanned<String>>>>,
    pub(super) angles: Option<Spanned<BTreeMap<Spanned<String>, Spanned<String>>>>,
    pub(super) branch: Option<Spanned<String>>,
    /// A trajectory's coefficients a0, a1, …: one list, or one list a segment.
    pub(super) coefficients: Option<Spanned<Vec<Spanned<OneOrList>>>>,
    /// A trajectory's q(t): one expression, or one a segment.
    pub(super) position: Option<Spanned<OneOrList>>,
    /// The choices of a multiple-choice question, in letter order (a, b, c, …), each an
    /// answer table as this file's (`{ point = ["…", "…"] }`), as practice writes them.
    pub(super) choices: Option<Spanned<Vec<Spanned<AnswerFile>>>>,
    /// The letter of the choice answered (`"b"`): graded as its answer table written out.
    pub(super) choice: Option<Spanned<String>>,
}

/// The answer keys (and `branch`) a file gives, with their places.
pub(super) fn given_keys(a: &AnswerFile) -> Vec<(&'static str, std::ops::Range<usize>)> {
    [
        a.matrix.as_ref().map(|m| ("matrix", m.span())),
        a.inverse.as_ref().map(|m| ("inverse", m.span())),
        a.value.as_ref().map(|m| ("value", m.span())),
        a.point.as_ref().map(|m| ("point", m.span())),
        a.torque.as_ref().map(|m| ("torque", m.span())),
        a.gravity.as_ref().map(|m| ("gravity", m.span())),
        a.angles.as_ref().map(|m| ("angles", m.span())),
        a.branch.as_ref().map(|m| ("branch", m.span())),
        a.coefficients.as_ref().map(|m| ("coefficients", m.span())),
        a.position.as_ref().map(|m| ("position", m.span())),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// A string, or a list of strings.
pub(super) enum OneOrList {
    One(String),
    List(Vec<Spanned<String>>),
}

impl<'de> Deserialize<'de> for OneOrList {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = OneOrList;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a string or a list of strings")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<OneOrList, E> {
                Ok(OneOrList::One(s.to_string()))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<OneOrList, A::Error> {
                let mut out = Vec::new();
                while let Some(x) = seq.next_element::<Spanned<String>>()? {
                    out.push(x);
                }
                Ok(OneOrList::List(out))
            }
        }
        d.deserialize_any(V)
    }
}

pub(super) const ANSWER_KEYS: &[&str] = &[
    "matrix",
    "inverse",
    "value",
    "point",
    "torque",
    "gravity",
    "angles",
    "coefficients",
    "position",
];
