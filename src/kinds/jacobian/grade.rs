//! Grading a jacobian answer: the Jacobian (`matrix`) or its determinant (`value`), and the
//! mistakes of a DH table.

use super::Jacobian;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, Results};
use crate::kinds::common::mistakes::{self as m, matrix_at};

impl Graded for Jacobian {
    const MISTAKES: &'static [Mistake] = m::DH_TABLE;
    const ANSWER_FIELDS: &'static [&'static str] = &["jacobian"];

    fn target(r: &Results, key: AnswerKey) -> Result<Vec<Vec<String>>, String> {
        match key {
            AnswerKey::Matrix => matrix_at(r, "jacobian", key.missing(Self::NAME)),
            AnswerKey::Value => r
                .get("determinant")
                .and_then(serde_json::Value::as_str)
                .map(|s| vec![vec![s.to_string()]])
                .ok_or_else(|| format!("a {} problem has no determinant to grade", Self::NAME)),
            _ => m::generic_target(r, key, Self::NAME),
        }
    }

    fn mistaken_results(&self, right: &Results, mistake: Mistake) -> Option<Results> {
        (mistake == m::TRANSPOSED).then(|| m::transposed(right, &["jacobian"]))?
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        m::dh_file(t, mistake)
    }
}
