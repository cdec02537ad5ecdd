//! Grading a dh-forward answer: the transform (`matrix`) or the end point (`point`), and the
//! mistakes of a DH table.

use super::DhForward;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, PageNames, Results};
use crate::kinds::common::mistakes::{self as m, matrix_at};

impl Graded for DhForward {
    const MISTAKES: &'static [Mistake] = m::DH_TABLE;
    const ANSWER_FIELDS: &'static [&'static str] = &["transform"];

    fn target(r: &Results, key: AnswerKey) -> Result<Vec<Vec<String>>, String> {
        match key {
            AnswerKey::Matrix => matrix_at(r, "transform", key.missing(Self::NAME)),
            AnswerKey::Point => r
                .get("transform")
                .and_then(m::strings)
                .map(|t| t.iter().take(3).map(|row| vec![row[3].clone()]).collect())
                .ok_or_else(|| key.missing(Self::NAME)),
            _ => m::generic_target(r, key, Self::NAME),
        }
    }

    fn mistaken_results(&self, right: &Results, mistake: Mistake) -> Option<Results> {
        (mistake == m::TRANSPOSED).then(|| m::transposed_homogeneous(right, &["transform"]))?
    }

    fn page_names(r: &super::derive::ForwardResult) -> PageNames {
        m::page_names(&r.variables, &r.abbreviations)
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        m::dh_file(t, mistake)
    }
}
