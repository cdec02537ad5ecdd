//! The strict input of a matrix-product file and its checks: names, shapes that conform.

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ShapeError};
use crate::problem::coords::label;
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::value_field;

/// The most matrices a product may have, and the largest side of one.
pub(crate) const MAX_MATRICES: usize = 8;
pub(crate) const MAX_SIDE: usize = 12;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    matrices: Spanned<Vec<MatrixRow>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MatrixRow {
    name: Option<Spanned<String>>,
    rows: Spanned<Vec<Spanned<Vec<Spanned<String>>>>>,
}

/// A loaded matrix-product problem.
#[derive(Clone, Debug)]
pub struct MatrixProduct {
    /// The factors with their names, in order.
    pub(crate) matrices: Vec<(String, Matrix<Expr>)>,
}

pub(crate) fn load(f: Input, src: &Source) -> Result<MatrixProduct, Diagnostic> {
    let list = f.matrices.get_ref();
    if list.len() < 2 || list.len() > MAX_MATRICES {
        return Err(src
            .error(
                f.matrices.span(),
                format!("the problem lists {} matrices", list.len()),
            )
            .field("matrices")
            .expected(format!(
                "2 to {MAX_MATRICES} [[matrices]] tables, multiplied in order"
            )));
    }
    let mut matrices: Vec<(String, Matrix<Expr>)> = Vec::with_capacity(list.len());
    // The shape of the product so far, which the next factor must conform to.
    let mut running: Option<(usize, usize)> = None;
    for (k, m) in list.iter().enumerate() {
        let path = format!("matrices[{}]", k + 1);
        let name = match &m.name {
            Some(n) => label(src, n, &format!("{path}.name"), "matrix name")?,
            None => ((b'A' + k as u8) as char).to_string(),
        };
        if let Some(n) = &m.name
            && matrices.iter().any(|(o, _)| *o == name)
        {
            return Err(src
                .error(n.span(), format!("two matrices are named `{name}`"))
                .field(format!("{path}.name"))
                .expected("a name of its own for each matrix")
                .hint("give each matrix a name of its own"));
        }
        let rows = m.rows.get_ref();
        let cols = rows.first().map_or(0, |r| r.get_ref().len());
        if rows.is_empty() || cols == 0 || rows.len() > MAX_SIDE || cols > MAX_SIDE {
            return Err(src
                .error(m.rows.span(), format!("a {}×{cols} matrix", rows.len()))
                .field(format!("{path}.rows"))
                .expected(format!("1 to {MAX_SIDE} rows of 1 to {MAX_SIDE} entries")));
        }
        let mut entries = Vec::with_capacity(rows.len());
        for (i, r) in rows.iter().enumerate() {
            if r.get_ref().len() != cols {
                return Err(src
                    .error(
                        r.span(),
                        format!(
                            "row {} has {} entries, but row 1 has {cols}",
                            i + 1,
                            r.get_ref().len()
                        ),
                    )
                    .field(format!("{path}.rows[{}]", i + 1))
                    .expected(format!("{cols} entries in every row")));
            }
            let mut row = Vec::with_capacity(cols);
            for (j, e) in r.get_ref().iter().enumerate() {
                row.push(value_field(
                    src,
                    e,
                    &format!("{path}.rows[{}][{}]", i + 1, j + 1),
                )?);
            }
            entries.push(row);
        }
        let matrix = Matrix::from_rows(entries);
        if let Some(left) = running
            && left.1 != matrix.rows()
        {
            let e = ShapeError {
                left,
                right: matrix.shape(),
            };
            let what = if matrices.len() == 1 {
                matrices[0].0.clone()
            } else {
                "the product so far".to_string()
            };
            return Err(src
                .error(m.rows.span(), e.to_string())
                .field(format!("{path}.rows"))
                .expected(format!(
                    "a matrix with {} rows, to multiply {what} ({}×{}) by {name}",
                    left.1, left.0, left.1
                ))
                .hint("a product A·B needs as many columns in A as rows in B"));
        }
        running = Some(match running {
            Some((r, _)) => (r, matrix.cols()),
            None => matrix.shape(),
        });
        matrices.push((name, matrix));
    }
    Ok(MatrixProduct {
        matrices,
    })
}
