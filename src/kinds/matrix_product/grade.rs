//! Grading a matrix-product answer: the product (`matrix`, or `value` for a 1×1 product), and
//! its mistakes: the product transposed ((AB)ᵀ = BᵀAᵀ, so also a mistaken file) or in the
//! reverse order.

use super::MatrixProduct;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, Results};
use crate::kinds::common::mistakes::{self as m, matrix_at};

impl Graded for MatrixProduct {
    const MISTAKES: &'static [Mistake] = &[m::TRANSPOSED, m::REVERSED_ORDER];
    const ANSWER_FIELDS: &'static [&'static str] = &["product"];

    fn target(r: &Results, key: AnswerKey) -> Result<Vec<Vec<String>>, String> {
        match key {
            AnswerKey::Matrix => matrix_at(r, "product", key.missing(Self::NAME)),
            AnswerKey::Value => r
                .get("product")
                .and_then(m::strings)
                .filter(|p| p.len() == 1 && p[0].len() == 1)
                .ok_or_else(|| "the product is a matrix: answer with `matrix`".to_string()),
            _ => m::generic_target(r, key, Self::NAME),
        }
    }

    fn mistaken_results(&self, right: &Results, mistake: Mistake) -> Option<Results> {
        (mistake == m::TRANSPOSED).then(|| m::transposed(right, &["product", "product_value"]))?
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        if mistake == m::TRANSPOSED {
            let ms = t.get_mut("matrices")?.as_array_mut()?;
            ms.reverse();
            for mat in ms.iter_mut() {
                let rows = mat.get_mut("rows")?;
                *rows = m::transpose_value(rows)?;
            }
        } else if mistake == m::REVERSED_ORDER {
            m::array(t, "matrices")?.reverse();
        } else {
            return None;
        }
        Some(())
    }
}
