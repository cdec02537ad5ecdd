//! The derivation of a matrix-product problem: each product of the chain, left to right, with
//! each entry's row-by-column pairs, checked exactly (the pairs summed, the product of the
//! canonical factors) and numerically.

use serde::Serialize;
use serde_json::Value;

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::MAX_TERMS;
use crate::kinds::kind::Derivation;
use crate::kinds::matrix_product::input::MatrixProduct;
use crate::print::sympy::sympy;
use crate::solution::SolveError;
use crate::solution::present::{matrix_json, matrix_values};
use crate::verify::models::bounded;
use crate::verify::{Tally, symbols_of};

/// The most canonical terms the entries of one product of the chain may hold together, counted
/// before they are compacted: each entry is compacted, checked, printed and read back, some
/// 5,000 terms a second where sines and cosines of high multiples fill them (three symbolic
/// 12×12 matrices, 20,736 terms of single symbols, take well under that).
pub(crate) const MAX_PRODUCT_TERMS: usize = 50_000;

/// The derived product; its JSON is the `results` of the page.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct ProductResult {
    /// The factors as given.
    pub(crate) factors: Vec<Factor>,
    /// The shape of the product, rows and columns.
    pub(crate) shape: [usize; 2],
    /// The product in SymPy syntax, and its values when it has no symbol.
    pub(crate) product: Value,
    pub(crate) product_value: Value,
    /// The row-by-column pairs of each entry of the last product, in SymPy syntax.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) expansion: Option<Vec<Vec<Vec<String>>>>,
    /// Each product of the chain, for the page.
    #[serde(skip)]
    pub(crate) products: Vec<Product>,
    /// The product, in textbook form.
    #[serde(skip)]
    pub(crate) result: Matrix<Expr>,
}

/// A factor of the chain.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct Factor {
    pub(crate) name: String,
    pub(crate) shape: [usize; 2],
    pub(crate) rows: Value,
}

/// One product of the chain: the product so far times the next factor.
#[derive(Clone, Debug)]
pub(crate) struct Product {
    pub(crate) left: String,
    pub(crate) right: String,
    /// The name of the product (the names of its factors one after another).
    pub(crate) name: String,
    pub(crate) left_shape: (usize, usize),
    pub(crate) right_shape: (usize, usize),
    /// Each entry's row-by-column pairs.
    pub(crate) pairs: Matrix<Vec<(Expr, Expr)>>,
    /// The product in textbook form.
    pub(crate) result: Matrix<Expr>,
}

/// Derives and verifies a matrix-product problem.
pub(crate) fn derive(p: &MatrixProduct) -> Result<Derivation<ProductResult>, SolveError> {
    let (first_name, first) = &p.matrices[0];
    let mut all: Vec<&Expr> = Vec::new();
    for (_, m) in &p.matrices {
        all.extend(m.entries());
    }
    let (symbols, angles) = symbols_of(all.iter().copied());

    // Each product of the chain: its name, its pairs and its textbook result.
    let mut name = first_name.clone();
    let mut left = first.clone();
    let mut canonical = first
        .expand()
        .map_err(|e| SolveError::Product(e.into()))?;
    let mut tally = Tally::default();
    let mut products = Vec::new();
    for (right_name, right) in &p.matrices[1..] {
        let pairs = left
            .product_expansion(right)
            .map_err(|e| SolveError::Product(e.into()))?;
        let right_canonical = right
            .expand()
            .map_err(|e| SolveError::Product(e.into()))?;
        // The size of the product, bounded from the factors before multiplying.
        let bound = canonical.product_pairs(&right_canonical);
        if bound > MAX_TERMS {
            return Err(SolveError::ProductBound {
                name: format!("{name}{right_name}"),
                bound,
            });
        }
        canonical = canonical
            .mul(&right_canonical)
            .map_err(SolveError::Product)?;
        // What is compacted, checked, printed and read back: refused before that work when
        // the product's entries hold more than the budget of one problem.
        let held: usize = canonical.entries().map(|e| e.len()).sum();
        if held > MAX_PRODUCT_TERMS {
            return Err(SolveError::Budget {
                what: format!("the product {name}{right_name}"),
                bound: held,
                limit: MAX_PRODUCT_TERMS,
            });
        }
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
        tally.same(
            &summed.map_err(|e| SolveError::Product(e.into()))?,
            &canonical,
        )?;
        let product_name = format!("{name}{right_name}");
        products.push(Product {
            left: name.clone(),
            right: right_name.clone(),
            name: product_name.clone(),
            left_shape: left.shape(),
            right_shape: right.shape(),
            pairs,
            result: result.clone(),
        });
        name = product_name;
        left = result;
    }
    let result = left;

    let matrices: Vec<Matrix<Expr>> = p.matrices.iter().map(|(_, m)| m.clone()).collect();
    let verification = tally.numeric(&symbols, &angles, &|value| {
        let mut num = bounded(&matrices[0], value);
        for m in &matrices[1..] {
            num = num.mul(&bounded(m, value));
        }
        vec![(bounded(&result, value), num)]
    })?;

    let expansion = products.last().map(|last| {
        last.pairs
            .to_rows()
            .iter()
            .map(|row| {
                row.iter()
                    .map(|ps| {
                        ps.iter()
                            .map(|(a, b)| sympy(&Expr::mul(vec![a.clone(), b.clone()])))
                            .collect()
                    })
                    .collect()
            })
            .collect()
    });
    let out = ProductResult {
        factors: p
            .matrices
            .iter()
            .map(|(n, m)| Factor {
                name: n.clone(),
                shape: [m.rows(), m.cols()],
                rows: matrix_json(m),
            })
            .collect(),
        shape: [result.rows(), result.cols()],
        product: matrix_json(&result),
        product_value: matrix_values(&result),
        expansion,
        products,
        result,
    };
    Ok(Derivation::verified(out, verification))
}
