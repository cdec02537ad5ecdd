//! Grading a frames-3d answer: the transform (`matrix`), its inverse (`inverse`) or the one
//! point mapped (`point`), and the mistakes of frame motions, with the kind's own: the inverse
//! with R where it needs Rᵀ.

use super::Frames3d;
use super::derive::Framed;
use crate::algebra::compact::compact;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::kinds::common::mistakes as m;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, Rows};

/// The inverse of a transform with R in place of Rᵀ in its translation: −R·d for −Rᵀ·d.
pub(crate) const INVERSE_WITHOUT_TRANSPOSE: Mistake = Mistake {
    id: "inverse-without-transpose",
    rank: 5,
    on_answer: true,
    explanation: "Your inverse uses R where it needs Rᵀ: the inverse of [R d; 0 1] is [Rᵀ −Rᵀd; 0 1], not −R·d.",
};

impl Graded for Frames3d {
    const MISTAKES: &'static [Mistake] = &[
        m::TRANSPOSED,
        m::CLOCKWISE,
        m::REVERSED_ORDER,
        m::DEGREES_AS_RADIANS,
        m::ROTATE_THEN_TRANSLATE,
        INVERSE_WITHOUT_TRANSPOSE,
    ];

    fn target(r: &Framed, key: AnswerKey) -> Result<Rows, String> {
        match key {
            AnswerKey::Matrix => Ok(m::printed(&r.transform)),
            AnswerKey::Inverse => Ok(m::printed(&r.inverse)),
            // One point mapped (a vector is no point to answer).
            AnswerKey::Point => match (r.points.as_slice(), r.vectors.len()) {
                ([one], 0) => Ok(m::point_column(&one.mapped)),
                _ => Err("the problem does not map exactly one point".into()),
            },
            _ => Err(key.missing(Self::NAME)),
        }
    }

    fn answer_changed(right: &Framed, wrong: &Framed) -> bool {
        m::printed(&right.transform) != m::printed(&wrong.transform)
            || m::printed(&right.inverse) != m::printed(&wrong.inverse)
    }

    fn mistaken_results(&self, right: &Framed, mistake: Mistake) -> Option<Framed> {
        if mistake == m::TRANSPOSED {
            let mut wrong = right.clone();
            wrong.transform = m::transposed_homogeneous_matrix(&right.transform)?;
            wrong.transform_value = m::transposed_homogeneous_matrix(&right.transform_value)?;
            Some(wrong)
        } else if mistake == INVERSE_WITHOUT_TRANSPOSE {
            inverse_without_transpose(right)
        } else {
            None
        }
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        if mistake == m::CLOCKWISE {
            for mo in m::frame_motions(t)? {
                if mo.get("rotate").is_some() {
                    m::negate_key(mo, "angle")?;
                }
            }
        } else if mistake == m::REVERSED_ORDER {
            m::frame_motions(t)?.reverse();
        } else if mistake == m::DEGREES_AS_RADIANS {
            m::degrees_in_body(t);
        } else if mistake == m::ROTATE_THEN_TRANSLATE {
            let motions = m::frame_motions(t)?;
            let key = |v: &toml::Value| {
                if v.get("rotate").is_some() {
                    Some("rotate".to_string())
                } else if v.get("translate").is_some() {
                    Some("translate".to_string())
                } else {
                    None
                }
            };
            m::swap_pairs(motions, key, "translate", "rotate");
        } else {
            return None;
        }
        Some(())
    }

    fn tidy_mistaken(t: &mut toml::Table) {
        // The notes' answers are the right ones: the mistaken problem has none to compare with.
        for key in ["points", "vectors"] {
            if let Some(items) = t.get_mut(key).and_then(toml::Value::as_array_mut) {
                for item in items.iter_mut().filter_map(toml::Value::as_table_mut) {
                    item.remove("notes");
                    item.remove("notes-w");
                }
            }
        }
    }
}

fn inverse_without_transpose(right: &Framed) -> Option<Framed> {
    let t = m::expanded(&right.transform)?;
    let mut rows = right.inverse.to_rows();
    if t.len() != 4 || rows.len() != 4 {
        return None;
    }
    for (i, row) in rows.iter_mut().enumerate().take(3) {
        // −(R·d)_i instead of −(Rᵀ·d)_i.
        let mut sum = Poly::zero();
        for (k, tk) in t.iter().enumerate().take(3) {
            sum = sum.add(&t[i][k].mul(&tk[3]).ok()?);
        }
        *row.get_mut(3)? = compact(&sum.neg());
    }
    let mut wrong = right.clone();
    wrong.inverse = Matrix::from_rows(rows);
    let inverse = m::expanded(&wrong.inverse)?;
    // The points given in {1}, mapped into {2} by that inverse (a vector given in {1} has no
    // mapped point to put the slip in: the mistake does not apply).
    if right.vectors.iter().any(|v| v.given_in == 1) {
        return None;
    }
    for item in wrong.points.iter_mut().filter(|p| p.given_in == 1) {
        let mapped = m::mapped_by(
            &inverse,
            std::slice::from_ref(&item.given),
            std::slice::from_ref(&item.mapped),
            true,
        )?;
        item.mapped = mapped.into_iter().next()?;
    }
    Some(wrong)
}
