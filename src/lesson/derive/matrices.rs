//! The exact matrix operations of a statement: products, quotients, determinants, inverses,
//! each within the canonical form's budgets.

use super::*;

pub(super) fn lift_poly(r: &Matrix<Poly>) -> Matrix<Poly> {
    let n = r.rows();
    Matrix::from_fn(n + 1, n + 1, |i, j| {
        if i < n && j < n {
            r.get(i, j).clone()
        } else {
            Poly::int((i == j) as i64)
        }
    })
}

impl Deriver<'_> {
    /// The exact product of two canonical matrices, bounded before the work.
    pub(super) fn product(
        &self,
        a: &Matrix<Poly>,
        b: &Matrix<Poly>,
        span: &Range<usize>,
    ) -> Result<Matrix<Poly>, Diagnostic> {
        let bound = a.product_pairs(b);
        if bound > MAX_TERMS {
            return Err(too_large(
                self.src,
                span,
                &format!(
                    "its entries could hold {bound} terms together, over the limit of {MAX_TERMS}"
                ),
            ));
        }
        let m = a.mul(b).map_err(|e| match e {
            ProductError::TooLarge(t) => too_large(self.src, span, &t.to_string()),
            ProductError::Shape(s) => self.src.error(span.clone(), s.to_string()),
        })?;
        self.guard(m, span)
    }

    /// A value whose entries together hold at most [`MAX_CHAIN_TERMS`] terms: what a page can
    /// show, and the bound of every running product, so that growth is refused early.
    pub(super) fn guard(
        &self,
        m: Matrix<Poly>,
        span: &Range<usize>,
    ) -> Result<Matrix<Poly>, Diagnostic> {
        let terms: usize = m.entries().map(Poly::len).sum();
        if terms > MAX_CHAIN_TERMS {
            return Err(too_large(
                self.src,
                span,
                &format!(
                    "its entries hold {terms} terms together, over the limit of {MAX_CHAIN_TERMS} for a formula of a page"
                ),
            ));
        }
        Ok(m)
    }

    pub(super) fn multiply(
        &self,
        left: Value,
        right: Value,
        at: &Ast,
    ) -> Result<Value, Diagnostic> {
        let src = self.src;
        if left.scalar || right.scalar {
            let (k, m, scalar) = if left.scalar {
                (left.exact.get(0, 0).clone(), right.exact, right.scalar)
            } else {
                (right.exact.get(0, 0).clone(), left.exact, false)
            };
            let mut total = 0;
            let out = m.try_map(|p| {
                let q = p.mul(&k)?;
                Ok::<Poly, TooLarge>(q)
            });
            let out = out.map_err(|t| too_large(src, &at.span, &t.to_string()))?;
            for p in out.entries() {
                total += p.len();
            }
            if total > MAX_TERMS {
                return Err(too_large(
                    src,
                    &at.span,
                    &TooLarge::terms(total).to_string(),
                ));
            }
            return Ok(Value::of_exact(out, scalar));
        }
        let (mut a, mut b) = (left.exact, right.exact);
        // A rotation times a homogeneous transform: the rotation is lifted.
        if a.shape() == (3, 3) && b.rows() == 4 {
            a = lift_poly(&a);
        } else if b.shape() == (3, 3) && a.cols() == 4 {
            b = lift_poly(&b);
        }
        if a.cols() != b.rows() {
            return Err(src
                .error(
                    at.span.clone(),
                    format!(
                        "cannot multiply a {}×{} matrix by a {}×{} matrix: the first has {} columns but the second has {} rows",
                        a.rows(),
                        a.cols(),
                        b.rows(),
                        b.cols(),
                        a.cols(),
                        b.rows()
                    ),
                )
                .expected(format!("a matrix with {} rows", a.cols()))
                .hint("check the order of the factors; a 3×3 rotation is lifted to 4×4 only next to a 4×4 matrix"));
        }
        let m = self.product(&a, &b, &at.span)?;
        Ok(Value::of_exact(m, false))
    }

    pub(super) fn divide(&self, left: Value, right: Value, at: &Ast) -> Result<Value, Diagnostic> {
        if !right.scalar {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    format!("cannot divide by {}", right.describe()),
                )
                .expected("a number or a symbol")
                .hint("write inv(A) for the inverse"));
        }
        let d = compact(right.exact.get(0, 0));
        if d.is_zero() {
            return Err(self.src.error(at.span.clone(), "division by zero"));
        }
        let Some(r) = reciprocal(&d) else {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    "division by an expression that is not a number or a product of symbols",
                )
                .hint("divide by numbers or by symbols"));
        };
        let r = Value::of_shown(Matrix::from_rows(vec![vec![r]]), true, &at.span, self.src)?;
        self.multiply(left, r, at)
    }

    pub(super) fn det(&self, m: &Matrix<Poly>, span: &Range<usize>) -> Result<Poly, Diagnostic> {
        let n = m.rows();
        if n == 1 {
            return Ok(m.get(0, 0).clone());
        }
        let mut total = Poly::zero();
        for j in 0..n {
            if m.get(0, j).is_zero() {
                continue;
            }
            let minor = Matrix::from_fn(n - 1, n - 1, |r, c| {
                m.get(r + 1, if c < j { c } else { c + 1 }).clone()
            });
            let t = m
                .get(0, j)
                .mul(&self.det(&minor, span)?)
                .map_err(|t| too_large(self.src, span, &t.to_string()))?;
            total.add_assign(&t, j % 2 == 1);
            if total.len() > MAX_TERMS {
                return Err(too_large(
                    self.src,
                    span,
                    &TooLarge::terms(total.len()).to_string(),
                ));
            }
        }
        Ok(total)
    }

    pub(super) fn square(&self, v: &Value, at: &Ast, what: &str) -> Result<usize, Diagnostic> {
        let (r, c) = v.shape();
        if v.scalar || r != c {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    format!("{what} of {}, which is not a square matrix", v.describe()),
                )
                .expected("a square matrix"));
        }
        if r > MAX_DET && what == "the determinant" {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    format!("determinants are expanded for matrices up to {MAX_DET}×{MAX_DET}"),
                )
                .hint("split the matrix"));
        }
        Ok(r)
    }

    /// Whether the leading block of a square matrix is orthonormal (RᵀR = I), and the rest of a
    /// homogeneous transform: `Some(true)` for [R d; 0 1], `Some(false)` for R alone.
    pub(super) fn orthonormal(
        &self,
        m: &Matrix<Poly>,
        span: &Range<usize>,
    ) -> Result<Option<bool>, Diagnostic> {
        let n = m.rows();
        let check = |k: usize| -> Result<bool, Diagnostic> {
            let r = Matrix::from_fn(k, k, |i, j| m.get(i, j).clone());
            let rtr = self.product(&r.transpose(), &r, span)?;
            Ok(rtr == Matrix::<Poly>::identity(k))
        };
        let homogeneous =
            n >= 2 && (0..n).all(|j| *m.get(n - 1, j) == Poly::int((j == n - 1) as i64));
        if homogeneous && check(n - 1)? {
            return Ok(Some(true));
        }
        if check(n)? {
            return Ok(Some(false));
        }
        Ok(None)
    }

    pub(super) fn inverse(&self, v: Value, at: &Ast) -> Result<Value, Diagnostic> {
        let n = self.square(&v, at, "the inverse")?;
        let m = &v.exact;
        match self.orthonormal(m, &at.span)? {
            Some(true) => {
                // [Rᵀ −Rᵀd; 0 1].
                let k = n - 1;
                let mut rows = Vec::new();
                for i in 0..k {
                    let mut row: Vec<Poly> = (0..k).map(|j| m.get(j, i).clone()).collect();
                    let mut t = Poly::zero();
                    for l in 0..k {
                        t = t.sub(
                            &m.get(l, i)
                                .mul(m.get(l, k))
                                .map_err(|t| too_large(self.src, &at.span, &t.to_string()))?,
                        );
                    }
                    row.push(t);
                    rows.push(row);
                }
                rows.push((0..n).map(|j| Poly::int((j == k) as i64)).collect());
                return Ok(Value::of_exact(Matrix::from_rows(rows), false));
            }
            Some(false) => return Ok(Value::of_exact(m.transpose(), false)),
            None => {}
        }
        if n > MAX_DET {
            return Err(self
                .src
                .error(at.span.clone(), format!("the inverse of a {n}×{n} matrix that is neither a rotation nor a homogeneous transform"))
                .expected(format!("a rotation, a homogeneous transform [R d; 0 1], or a matrix up to {MAX_DET}×{MAX_DET}")));
        }
        let det = self.det(m, &at.span)?;
        let d = compact(&det);
        if d.is_zero() {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    "the matrix has no inverse: its determinant is 0",
                )
                .expected("a matrix whose determinant is not zero"));
        }
        let Some(r) = reciprocal(&d) else {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    format!("the inverse cannot be written exactly: its determinant {} is not a number or a product of symbols", sympy(&d)),
                )
                .hint("the inverse is computed exactly for rotations, homogeneous transforms and matrices whose determinant is a number"));
        };
        let r = r
            .expand()
            .map_err(|t| too_large(self.src, &at.span, &t.to_string()))?;
        let mut rows = Vec::new();
        for i in 0..n {
            let mut row = Vec::new();
            for j in 0..n {
                // The adjugate: the cofactor of (j, i).
                let c = if n == 1 {
                    Poly::int(1)
                } else {
                    let minor = Matrix::from_fn(n - 1, n - 1, |a, b| {
                        m.get(if a < j { a } else { a + 1 }, if b < i { b } else { b + 1 })
                            .clone()
                    });
                    let c = self.det(&minor, &at.span)?;
                    if (i + j) % 2 == 1 { c.neg() } else { c }
                };
                row.push(
                    c.mul(&r)
                        .map_err(|t| too_large(self.src, &at.span, &t.to_string()))?,
                );
            }
            rows.push(row);
        }
        let m = self.guard(Matrix::from_rows(rows), &at.span)?;
        Ok(Value::of_exact(m, false))
    }
}
