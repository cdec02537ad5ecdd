//! Grading a transform-2d answer: the composite (`matrix`) or the image of the one point
//! (`point`), and the mistakes of a sequence of 2D operations.

use super::Transform2d;
use super::derive::Transformed;
use crate::kinds::common::mistakes as m;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, Rows};

impl Graded for Transform2d {
    const MISTAKES: &'static [Mistake] = &[
        m::TRANSPOSED,
        m::CLOCKWISE,
        m::REVERSED_ORDER,
        m::DEGREES_AS_RADIANS,
        m::ROTATE_THEN_TRANSLATE,
    ];

    fn target(r: &Transformed, key: AnswerKey) -> Result<Rows, String> {
        match key {
            AnswerKey::Matrix => Ok(m::printed(&r.composite)),
            AnswerKey::Point => match r.images.as_slice() {
                [one] => Ok(m::point_column(one)),
                _ => Err("the problem maps more than one point: answer with `matrix`".into()),
            },
            AnswerKey::Inverse => (r.inverse.as_ref())
                .map(m::printed)
                .ok_or_else(|| key.missing(Self::NAME)),
            _ => Err(key.missing(Self::NAME)),
        }
    }

    fn answer_changed(right: &Transformed, wrong: &Transformed) -> bool {
        m::printed(&right.composite) != m::printed(&wrong.composite)
            || m::printed_points(&right.images) != m::printed_points(&wrong.images)
    }

    fn mistaken_results(&self, right: &Transformed, mistake: Mistake) -> Option<Transformed> {
        if mistake != m::TRANSPOSED {
            return None;
        }
        let mut wrong = right.clone();
        wrong.composite = m::transposed_homogeneous_matrix(&right.composite)?;
        wrong.composite_value = m::transposed_homogeneous_matrix(&right.composite_value)?;
        // The images of the shape, mapped by the transposed matrix, as the student maps them.
        if let Some(images) = m::mapped_by(
            &m::expanded(&wrong.composite)?,
            &right.shape.points,
            &right.images,
            true,
        ) {
            wrong.images = images;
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
