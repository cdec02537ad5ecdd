//! The worked solution of a matrix-product problem: the shapes, the notes' row-by-column
//! "trick" written out entry by entry (each pair, then the sum), and the product.

use serde_json::{Value, json};

use crate::kinds::kind::Worked;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::MAX_TERMS;
use crate::print::latex::Legend;
use crate::print::sympy::sympy;
use crate::kinds::matrix_product::input::MatrixProduct;
use crate::solution::present::{matrix, matrix_json, matrix_values, tex, verification_step};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, SolveError, Step};
use crate::verify::{Tally, symbols_of};

/// A product of this many entries or more is listed entry by entry without its pairs.
const SHOW_PAIRS: usize = 64;

fn too_large(e: ProductError) -> SolveError {
    SolveError::TooLarge(e.to_string())
}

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

/// Derives, verifies and writes up a matrix-product problem.
pub fn solve(p: &MatrixProduct) -> Result<Worked, SolveError> {
    let (first_name, first) = &p.matrices[0];
    let mut all: Vec<&Expr> = Vec::new();
    for (_, m) in &p.matrices {
        all.extend(m.entries());
    }
    let (symbols, angles) = symbols_of(all.iter().copied());

    // Each product of the chain: its name, its pairs and its textbook result.
    let mut name = first_name.clone();
    let mut left = first.clone();
    let mut canonical = first.expand().map_err(|e| too_large(e.into()))?;
    let mut tally = Tally::default();
    let mut products = Vec::new();
    for (right_name, right) in &p.matrices[1..] {
        let pairs = left
            .product_expansion(right)
            .map_err(|e| too_large(e.into()))?;
        let right_canonical = right.expand().map_err(|e| too_large(e.into()))?;
        // The size of the product, bounded from the factors before multiplying.
        let bound = canonical.product_pairs(&right_canonical);
        if bound > MAX_TERMS {
            return Err(SolveError::TooLarge(format!(
                "the product {name}{right_name} is too large to expand exactly: its entries could hold {bound} terms together (Σ|a_ik|·|b_kj| over its factors), over the limit of {MAX_TERMS} (see README, Limits)"
            )));
        }
        canonical = canonical.mul(&right_canonical).map_err(too_large)?;
        let result = canonical.compact();
        tally.closed(&result, &canonical)?;
        // The sum of the pairs, expanded on its own, is the same product.
        let summed = pairs.try_map(|ps| {
            Expr::add(
                ps.iter()
                    .map(|(a, b)| Expr::mul(vec![a.clone(), b.clone()]))
                    .collect(),
            )
            .expand()
        });
        tally.same(&summed.map_err(|e| too_large(e.into()))?, &canonical)?;
        let product_name = format!("{name}{right_name}");
        products.push((
            name.clone(),
            right_name.clone(),
            product_name.clone(),
            left.shape(),
            right.shape(),
            pairs,
            result.clone(),
        ));
        name = product_name;
        left = result;
    }
    let result = left;

    let legend_exprs: Vec<&Expr> = all.iter().copied().chain(result.entries()).collect();
    let legend = Legend::for_exprs(legend_exprs);
    let mut steps = Vec::new();

    // 1. The matrices.
    let mut blocks = vec![Block::Text(
        Words::new(Msg::MpGiven).with("n", p.matrices.len().to_string()),
    )];
    for (n, m) in &p.matrices {
        blocks.push(Block::Math(format!("{n} = {}", matrix(m, &legend))));
    }
    for (l, r, _, ls, rs, _, _) in &products {
        blocks.push(Block::Text(
            Words::new(Msg::MpConforms)
                .with("left", l.as_str())
                .with("right", r.as_str())
                .with("ls", format!("{}\\times{}", ls.0, ls.1))
                .with("rs", format!("{}\\times{}", rs.0, rs.1))
                .with("k", ls.1.to_string())
                .with("shape", format!("{}\\times{}", ls.0, rs.1)),
        ));
    }
    steps.push(Step {
        heading: Words::new(Msg::MpMatrices),
        blocks,
    });

    // 2. The trick, for each product.
    for (l, r, pn, ls, rs, pairs, res) in &products {
        let mut blocks = vec![Block::Text(
            Words::new(Msg::MpTrickRule)
                .with("left", l.as_str())
                .with("right", r.as_str())
                .with("times", rs.1.to_string()),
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
            Block::Math(format!("{} = {}", chain.join(""), matrix(&result, &legend))),
        ],
    });

    // 4. The verification.
    let matrices: Vec<Matrix<Expr>> = p.matrices.iter().map(|(_, m)| m.clone()).collect();
    let verification = tally.numeric(&symbols, &angles, &|value| {
        let mut num = crate::verify::models::dmatrix(&matrices[0], value);
        for m in &matrices[1..] {
            num *= crate::verify::models::dmatrix(m, value);
        }
        vec![(crate::verify::models::dmatrix(&result, value), num)]
    })?;
    steps.push(verification_step(
        &verification,
        Msg::MpVerifiedExact,
        Msg::MpVerifiedNumeric,
    ));

    let mut results = serde_json::Map::new();
    results.insert(
        "factors".into(),
        Value::Array(
            p.matrices
                .iter()
                .map(|(n, m)| json!({"name": n, "shape": [m.rows(), m.cols()], "rows": matrix_json(m)}))
                .collect(),
        ),
    );
    results.insert("shape".into(), json!([result.rows(), result.cols()]));
    results.insert("product".into(), matrix_json(&result));
    results.insert("product_value".into(), matrix_values(&result));
    if let Some((_, _, _, _, _, pairs, _)) = products.last() {
        let expansion: Vec<Value> = pairs
            .to_rows()
            .iter()
            .map(|row| {
                Value::Array(
                    row.iter()
                        .map(|ps| {
                            json!(
                                ps.iter()
                                    .map(|(a, b)| sympy(&Expr::mul(vec![a.clone(), b.clone()])))
                                    .collect::<Vec<_>>()
                            )
                        })
                        .collect(),
                )
            })
            .collect();
        results.insert("expansion".into(), Value::Array(expansion));
    }

    Ok(Worked {
        steps,
        results,
        verification,
        outcome: crate::solution::Outcome::Verified,
    })
}
