//! Grading a rotation-sequence answer: the rotation (`matrix`), and its mistakes. Rᵀ is the
//! rotations reversed with their angles negated, so a transposed answer has a mistaken file
//! too.

use super::RotationSequence;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, PageNames, Results};
use crate::kinds::common::mistakes::{self as m, matrix_at};

impl Graded for RotationSequence {
    const MISTAKES: &'static [Mistake] = &[
        m::TRANSPOSED,
        m::CLOCKWISE,
        m::REVERSED_ORDER,
        m::DEGREES_AS_RADIANS,
    ];
    const ANSWER_FIELDS: &'static [&'static str] = &["rotation"];

    fn target(r: &Results, key: AnswerKey) -> Result<Vec<Vec<String>>, String> {
        match key {
            AnswerKey::Matrix => matrix_at(r, "rotation", key.missing(Self::NAME)),
            _ => m::generic_target(r, key, Self::NAME),
        }
    }

    fn mistaken_results(&self, right: &Results, mistake: Mistake) -> Option<Results> {
        (mistake == m::TRANSPOSED).then(|| m::transposed(right, &["rotation", "rotation_value"]))?
    }

    fn page_names(r: &super::derive::RotationResult) -> PageNames {
        m::page_names(&[], &r.abbreviations)
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        if mistake == m::TRANSPOSED {
            let rs = t.get_mut("rotations")?.as_array_mut()?;
            rs.reverse();
            for r in rs.iter_mut() {
                m::negate_key(r, "angle")?;
            }
        } else if mistake == m::CLOCKWISE {
            for r in m::array(t, "rotations")? {
                m::negate_key(r, "angle")?;
            }
        } else if mistake == m::REVERSED_ORDER {
            m::array(t, "rotations")?.reverse();
        } else if mistake == m::DEGREES_AS_RADIANS {
            m::degrees_in_body(t);
        } else {
            return None;
        }
        Some(())
    }
}
