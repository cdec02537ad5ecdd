//! Grading a frames-3d answer: the transform (`matrix`), its inverse (`inverse`) or the one
//! point mapped (`point`), and the mistakes of frame motions, with the kind's own: the inverse
//! with R where it needs Rᵀ.

use serde_json::Value;

use super::Frames3d;
use crate::algebra::compact::compact;
use crate::algebra::poly::Poly;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, Results};
use crate::kinds::common::mistakes::{self as m, matrix_at};
use crate::print::sympy::sympy;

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
    const ANSWER_FIELDS: &'static [&'static str] = &["transform", "inverse"];

    fn target(r: &Results, key: AnswerKey) -> Result<Vec<Vec<String>>, String> {
        match key {
            AnswerKey::Matrix => matrix_at(r, "transform", key.missing(Self::NAME)),
            AnswerKey::Point => {
                let mut all = Vec::new();
                for k in ["points", "vectors"] {
                    if let Some(a) = r.get(k).and_then(Value::as_array) {
                        all.extend(a.iter());
                    }
                }
                match all.as_slice() {
                    [one] => one
                        .get("mapped")
                        .and_then(|m| m.get("coords"))
                        .and_then(m::column),
                    _ => None,
                }
                .ok_or_else(|| "the problem does not map exactly one point".into())
            }
            _ => m::generic_target(r, key, Self::NAME),
        }
    }

    fn mistaken_results(&self, right: &Results, mistake: Mistake) -> Option<Results> {
        if mistake == m::TRANSPOSED {
            m::transposed_homogeneous(right, &["transform", "transform_value"])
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

fn inverse_without_transpose(right: &Results) -> Option<Results> {
    let t = m::read_matrix(right.get("transform")?)?;
    let inv = right.get("inverse")?.as_array()?;
    if t.len() != 4 || inv.len() != 4 {
        return None;
    }
    let mut rows: Vec<Value> = inv.to_vec();
    for (i, row) in rows.iter_mut().enumerate().take(3) {
        // −(R·d)_i instead of −(Rᵀ·d)_i.
        let mut sum = Poly::zero();
        for (k, tk) in t.iter().enumerate().take(3) {
            sum = sum.add(&t[i][k].mul(&tk[3]).ok()?);
        }
        let entry = sympy(&compact(&sum.neg()));
        row.as_array_mut()?[3] = Value::String(entry);
    }
    let mut wrong = right.clone();
    let inverse = m::read_matrix(&Value::Array(rows.clone()))?;
    wrong.insert("inverse".into(), Value::Array(rows));
    // The points and vectors given in {1}, mapped into {2} by that inverse.
    for (key, w) in [("points", true), ("vectors", false)] {
        let Some(items) = right.get(key).and_then(Value::as_array) else {
            continue;
        };
        let mut out = items.clone();
        for item in out.iter_mut() {
            if item.get("given_in").and_then(Value::as_u64) != Some(1) {
                continue;
            }
            let given = [item.get("given")?.clone()];
            let mapped = [item.get("mapped")?.clone()];
            let m = m::mapped_by(
                &inverse,
                &given,
                &mapped,
                |p| p.get("coords"),
                |p| p.get("label"),
                w,
            )?;
            item.as_object_mut()?
                .insert("mapped".into(), m.into_iter().next()?);
        }
        wrong.insert(key.into(), Value::Array(out));
    }
    Some(wrong)
}

