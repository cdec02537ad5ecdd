//! Grading a transform-2d answer: the composite (`matrix`) or the image of the one point
//! (`point`), and the mistakes of a sequence of 2D operations.

use serde_json::Value;

use super::Transform2d;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, Results};
use crate::kinds::common::mistakes::{self as m, matrix_at};

impl Graded for Transform2d {
    const MISTAKES: &'static [Mistake] = &[
        m::TRANSPOSED,
        m::CLOCKWISE,
        m::REVERSED_ORDER,
        m::DEGREES_AS_RADIANS,
        m::ROTATE_THEN_TRANSLATE,
    ];
    const ANSWER_FIELDS: &'static [&'static str] = &["composite", "images"];

    fn target(r: &Results, key: AnswerKey) -> Result<Vec<Vec<String>>, String> {
        match key {
            AnswerKey::Matrix => matrix_at(r, "composite", key.missing(Self::NAME)),
            AnswerKey::Point => {
                let images = r.get("images").and_then(Value::as_array);
                match images.map(Vec::as_slice) {
                    Some([one]) => one.get("coords").and_then(m::column),
                    _ => None,
                }
                .ok_or_else(|| "the problem maps more than one point: answer with `matrix`".into())
            }
            _ => m::generic_target(r, key, Self::NAME),
        }
    }

    fn mistaken_results(&self, right: &Results, mistake: Mistake) -> Option<Results> {
        if mistake != m::TRANSPOSED {
            return None;
        }
        let mut wrong = m::transposed_homogeneous(right, &["composite", "composite_value"])?;
        // The images of the shape, mapped by the transposed matrix, as the student maps them.
        if let Some(images) = m::mapped_by(
            &m::read_matrix(wrong.get("composite")?)?,
            right.get("shape")?.get("points")?.as_array()?,
            right.get("images")?.as_array()?,
            |p| p.get("coords"),
            |i| i.get("label"),
            true,
        ) {
            wrong.insert("images".into(), Value::Array(images));
        }
        Some(wrong)
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        if mistake == m::CLOCKWISE {
            for op in m::array(t, "operations")? {
                let tbl = op.as_table_mut()?;
                if tbl.get("op").and_then(|v| v.as_str()) == Some("rotate") {
                    let cw = tbl.get("direction").and_then(|v| v.as_str()) == Some("clockwise");
                    let sense = if cw { "anticlockwise" } else { "clockwise" };
                    tbl.insert("direction".into(), sense.into());
                }
            }
        } else if mistake == m::REVERSED_ORDER {
            m::array(t, "operations")?.reverse();
        } else if mistake == m::DEGREES_AS_RADIANS {
            m::degrees_in_body(t);
        } else if mistake == m::ROTATE_THEN_TRANSLATE {
            let ops = m::array(t, "operations")?;
            for op in ops.iter_mut() {
                let tbl = op.as_table_mut()?;
                if tbl.get("op").and_then(|v| v.as_str()) == Some("rotate")
                    && let Some(about) = tbl.get_mut("about")
                {
                    for c in about.as_array_mut()? {
                        *c = m::negated(c.as_str()?).into();
                    }
                }
            }
            m::swap_pairs(
                ops,
                |v| v.get("op")?.as_str().map(str::to_string),
                "translate",
                "rotate",
            );
        } else {
            return None;
        }
        Some(())
    }
}
