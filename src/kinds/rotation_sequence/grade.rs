//! Grading a rotation-sequence answer: the rotation (`matrix`), and its mistakes. Rᵀ is the
//! rotations reversed with their angles negated, so a transposed answer has a mistaken file
//! too.

use super::RotationSequence;
use super::derive::RotationResult;
use crate::kinds::common::mistakes as m;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, PageNames, Rows};

impl Graded for RotationSequence {
    const MISTAKES: &'static [Mistake] = &[
        m::TRANSPOSED,
        m::CLOCKWISE,
        m::REVERSED_ORDER,
        m::DEGREES_AS_RADIANS,
    ];

    fn target(r: &RotationResult, key: AnswerKey) -> Result<Rows, String> {
        match key {
            AnswerKey::Matrix => m::strings(&r.rotation).ok_or_else(|| key.missing(Self::NAME)),
            _ => Err(key.missing(Self::NAME)),
        }
    }

    fn answer_changed(right: &RotationResult, wrong: &RotationResult) -> bool {
        right.rotation != wrong.rotation
    }

    fn mistaken_results(&self, right: &RotationResult, mistake: Mistake) -> Option<RotationResult> {
        if mistake != m::TRANSPOSED {
            return None;
        }
        let mut wrong = right.clone();
        wrong.rotation = m::transpose_json(&right.rotation)?;
        wrong.rotation_value = m::transpose_json(&right.rotation_value)?;
        Some(wrong)
    }

    fn page_names(r: &RotationResult) -> PageNames {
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
