//! The worked solution of a matrix-product problem: the shapes, the notes' row-by-column
//! "trick" written out entry by entry (each pair, then the sum), and the product.

use crate::kinds::kind::Presented;
use crate::algebra::expr::Expr;
use crate::kinds::kind::Derivation;
use crate::kinds::matrix_product::input::MatrixProduct;
use crate::kinds::matrix_product::derive::{Product, ProductResult};
use crate::print::latex::Legend;
use crate::solution::present::{matrix, tex, verification_blocks};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Step};

/// A product of this many entries or more is listed entry by entry without its pairs.
const SHOW_PAIRS: usize = 64;

/// One factor of a row-by-column pair, bracketed when it is a sum or negative.
fn factor(e: &Expr, legend: &Legend) -> String {
    let t = tex(e, legend);
    if matches!(e, Expr::Add(_)) || e.looks_negative() {
        format!("\\left({t}\\right)")
    } else {
        t
    }
}

fn pair(a: &Expr, b: &Expr, legend: &Legend) -> String {
    let sep = if matches!(a, Expr::Num(_)) || matches!(b, Expr::Num(_)) {
        " \\cdot "
    } else {
        " "
    };
    format!("{}{sep}{}", factor(a, legend), factor(b, legend))
}

/// The steps of a derived matrix-product problem.
pub(crate) fn present(p: &MatrixProduct, d: &Derivation<ProductResult>) -> Presented {
    let (products, result) = (&d.result.products, &d.result.result);
    let mut all: Vec<&Expr> = Vec::new();
    for (_, m) in &p.matrices {
        all.extend(m.entries());
    }
    let legend_exprs: Vec<&Expr> = all.iter().copied().chain(result.entries()).collect();
    let legend = Legend::for_exprs(legend_exprs);
    let mut steps = Vec::new();

    // 1. The matrices.
    let mut blocks = vec![Block::Text(
        Words::new(Msg::MpGiven).count("n", p.matrices.len()),
    )];
    for (n, m) in &p.matrices {
        blocks.push(Block::Math(format!("{n} = {}", matrix(m, &legend))));
    }
    for Product {
        left: l,
        right: r,
        left_shape: ls,
        right_shape: rs,
        ..
    } in products
    {
        blocks.push(Block::Text(
            Words::new(Msg::MpConforms)
                .with("left", l.as_str())
                .with("right", r.as_str())
                .with("ls", format!("{}\\times{}", ls.0, ls.1))
                .with("rs", format!("{}\\times{}", rs.0, rs.1))
                .count("k", ls.1)
                .with("shape", format!("{}\\times{}", ls.0, rs.1)),
        ));
    }
    steps.push(Step {
        heading: Words::new(Msg::MpMatrices),
        blocks,
    });

    // 2. The trick, for each product.
    for Product {
        left: l,
        right: r,
        name: pn,
        left_shape: ls,
        right_shape: rs,
        pairs,
        result: res,
    } in products
    {
        let mut blocks = vec![Block::Text(
            Words::new(Msg::MpTrickRule)
                .with("left", l.as_str())
                .with("right", r.as_str())
                .count("times", rs.1),
        )];
        let entries = ls.0 * rs.1;
        let mut lines = Vec::new();
        for i in 0..ls.0 {
            for j in 0..rs.1 {
                let terms: Vec<String> = pairs
                    .get(i, j)
                    .iter()
                    .map(|(a, b)| pair(a, b, &legend))
                    .collect();
                let sum = terms.join(" + ");
                let value = tex(res.get(i, j), &legend);
                let sep = if ls.0 > 9 || rs.1 > 9 { "," } else { "" };
                let entry = format!("({pn})_{{{}{sep}{}}}", i + 1, j + 1);
                if entries >= SHOW_PAIRS || sum == value {
                    lines.push(format!("{entry} &= {value}"));
                } else {
                    lines.push(format!("{entry} &= {sum} = {value}"));
                }
            }
        }
        blocks.push(Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )));
        steps.push(Step {
            heading: Words::new(Msg::MpTrick).with("product", pn.as_str()),
            blocks,
        });
    }

    // 3. The product.
    let chain: Vec<&str> = p.matrices.iter().map(|(n, _)| n.as_str()).collect();
    steps.push(Step {
        heading: Words::new(Msg::MpProduct),
        blocks: vec![
            Block::Text(Words::new(Msg::MpProductIntro).with(
                "shape",
                format!("{}\\times{}", result.rows(), result.cols()),
            )),
            Block::Math(format!("{} = {}", chain.join(""), matrix(result, &legend))),
        ],
    });

    Presented {
        steps,
        verification: verification_blocks(
            &d.verification,
            Msg::MpVerifiedExact,
            Msg::MpVerifiedNumeric,
        ),
    }
}

#[cfg(test)]
mod tests {
    use crate::solution::Block;
    use crate::solution::words::Lang;

    /// Every paragraph of the page of a product of a column by a row and of that row by the
    /// column.
    fn paragraphs(first: &str, second: &str) -> Vec<String> {
        let text = format!(
            "title = \"t\"\nkind = \"matrix-product\"\n[[matrices]]\nrows = {first}\n[[matrices]]\nrows = {second}\n"
        );
        let p = crate::kinds::parse("t.toml", &text).expect("loads");
        let s = crate::kinds::solve(&p).expect("solves");
        s.steps
            .iter()
            .flat_map(|st| &st.blocks)
            .filter_map(|b| match b {
                Block::Text(w) => Some(w.say(Lang::En)),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn one_column_and_one_row_are_said_in_the_singular() {
        let ps = paragraphs("[[\"a\"], [\"b\"]]", "[[\"c\", \"d\"]]");
        assert!(
            ps.iter()
                .any(|p| p.contains("$A$ has 1 column and $B$ has 1 row, so the product")),
            "{ps:#?}"
        );
        let ps = paragraphs("[[\"a\", \"b\"]]", "[[\"c\"], [\"d\"]]");
        assert!(
            ps.iter()
                .any(|p| p.starts_with("Step ①: write each row of $A$ once, for the one column of $B$.")),
            "{ps:#?}"
        );
        assert!(
            ps.iter()
                .any(|p| p.contains("$A$ has 2 columns and $B$ has 2 rows, so the product")),
            "{ps:#?}"
        );
    }
}
