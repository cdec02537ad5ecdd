//! Grading a matrix-product answer: the product (`matrix`, or `value` for a 1×1 product), and
//! its mistakes: the product transposed ((AB)ᵀ = BᵀAᵀ, so also a mistaken file) or in the
//! reverse order.

use super::MatrixProduct;
use super::derive::ProductResult;
use crate::kinds::common::mistakes as m;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, Rows};

impl Graded for MatrixProduct {
    const MISTAKES: &'static [Mistake] = &[m::TRANSPOSED, m::REVERSED_ORDER];

    fn target(r: &ProductResult, key: AnswerKey) -> Result<Rows, String> {
        match key {
            AnswerKey::Matrix => m::strings(&r.product).ok_or_else(|| key.missing(Self::NAME)),
            AnswerKey::Value => m::strings(&r.product)
                .filter(|p| p.len() == 1 && p[0].len() == 1)
                .ok_or_else(|| "the product is a matrix: answer with `matrix`".to_string()),
            _ => Err(key.missing(Self::NAME)),
        }
    }

    fn answer_changed(right: &ProductResult, wrong: &ProductResult) -> bool {
        right.product != wrong.product
    }

    fn mistaken_results(&self, right: &ProductResult, mistake: Mistake) -> Option<ProductResult> {
        if mistake != m::TRANSPOSED {
            return None;
        }
        let mut wrong = right.clone();
        wrong.product = m::transpose_json(&right.product)?;
        wrong.product_value = m::transpose_json(&right.product_value)?;
        Some(wrong)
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
