//! Practice: the `matrix-product` topic (matrix product).

use serde_json::Value;

use super::MatrixProduct;
use crate::kinds::kind::Kind;
use super::derive::ProductResult;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::solution::Msg;

impl Practised for MatrixProduct {
    const TOPICS: &'static [KindTopic<Self>] = &[KindTopic {
        key: matrix_product_key,
        topic: TopicDef {
            name: "matrix-product",
            rank: 0,
            title: Msg::PracticeTopicMatrixProduct,
            subject: Msg::PracticeSubjectMatrixProduct,
            draw: matrix_product,
            shown: Shown::Matrix,
            answer: "matrix",
            multiple_choice: true,
            html_bytes: 13_000,
        },
    }];
}

/// What a student writes down for `matrix-product`.
fn matrix_product_key(r: &ProductResult) -> Value {
    r.product.clone()
}

pub(crate) fn matrix_product(r: &mut Rng) -> Draft {
    const SHAPES: &[(usize, usize, usize)] =
        &[(2, 2, 2), (2, 3, 2), (3, 3, 1), (2, 2, 1), (3, 2, 2)];
    const ENTRIES: &[i32] = &[-3, -2, -1, 0, 1, 2, 3, 4, 5];
    let (m, k, n) = r.pick(SHAPES);
    let mut draw = |rows: usize, cols: usize| -> Vec<Vec<String>> {
        (0..rows)
            .map(|_| (0..cols).map(|_| r.pick(ENTRIES).to_string()).collect())
            .collect()
    };
    let a = draw(m, k);
    let b = draw(k, n);
    let statement = format!(
        "Find the product $AB$ ({m}×{k} times {k}×{n}) of\n\n{}\n\nand\n\n{}",
        matrix_tex(Some("A"), &a),
        matrix_tex(Some("B"), &b)
    );
    let rows = |x: &[Vec<String>]| {
        let lines: Vec<String> = x.iter().map(|r| format!("    {},", toml_list(r))).collect();
        format!("[\n{}\n]", lines.join("\n"))
    };
    let body = format!(
        "[[matrices]]\nname = \"A\"\nrows = {}\n\n[[matrices]]\nname = \"B\"\nrows = {}\n",
        rows(&a),
        rows(&b)
    );
    Draft {
        title: "Practice: a matrix product".into(),
        kind: <MatrixProduct as Kind>::NAME,
        statement,
        body,
    }
}
