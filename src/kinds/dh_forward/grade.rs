//! Grading a dh-forward answer: the transform (`matrix`) or the end point (`point`), and the
//! mistakes of a DH table.

use super::DhForward;
use super::derive::ForwardResult;
use crate::kinds::common::mistakes as m;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, PageNames, Rows};

impl Graded for DhForward {
    const MISTAKES: &'static [Mistake] = m::DH_TABLE;

    fn target(r: &ForwardResult, key: AnswerKey) -> Result<Rows, String> {
        match key {
            AnswerKey::Matrix => Ok(r.transform.clone()),
            AnswerKey::Point => Ok((r.transform.iter().take(3))
                .map(|row| vec![row[3].clone()])
                .collect()),
            _ => Err(key.missing(Self::NAME)),
        }
    }

    fn answer_changed(right: &ForwardResult, wrong: &ForwardResult) -> bool {
        right.transform != wrong.transform
    }

    fn mistaken_results(&self, right: &ForwardResult, mistake: Mistake) -> Option<ForwardResult> {
        if mistake != m::TRANSPOSED {
            return None;
        }
        // The shared form (named subexpressions) transposes with the transform.
        let mut wrong = right.clone();
        wrong.transform = m::transposed_homogeneous(&right.transform)?;
        wrong.shared.transform = m::transposed_homogeneous(&right.shared.transform)?;
        Some(wrong)
    }

    fn page_names(r: &ForwardResult) -> PageNames {
        m::page_names(&r.variables, &r.abbreviations)
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        m::dh_file(t, mistake)
    }
}
