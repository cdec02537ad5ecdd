//! The exact value of an expression of a statement: its scalar parts read by the problem files'
//! parser, names and `with` values resolved, to canonical forms.

use super::*;

impl Deriver<'_> {
    /// Whether a part is written in the scalar syntax alone (no matrix, no `let` name).
    pub(crate) fn pure(&self, a: &Ast) -> bool {
        match &a.node {
            Node::Num => true,
            Node::Name(n) => self.get_let(n).is_none() && !IDENTITIES.contains(&n.as_str()),
            Node::Call { name, args, .. } => {
                matches!(name.as_str(), "sin" | "cos" | "sqrt")
                    && args.len() == 1
                    && args[0].name.is_none()
                    && self.pure(&args[0].value)
            }
            Node::Neg(x) | Node::Group(x) => self.pure(x),
            Node::Sum(v) | Node::Product(v) => v.iter().all(|(_, x)| self.pure(x)),
            Node::Pow(x, y) => self.pure(x) && self.pure(y),
            Node::Matrix(_) | Node::Transpose(_) => false,
        }
    }

    /// A part in the scalar syntax, read by the problem files' parser, with the `with` values
    /// substituted (when `substituted`).
    pub(super) fn scalar_ast(&self, a: &Ast, substituted: bool) -> Result<scalar::Ast, Diagnostic> {
        let text = &self.text[a.span.clone()];
        let mut ast = scalar::parse(text).map_err(|e| expr_error(self.src, e, a.span.start))?;
        shift(&mut ast, a.span.start);
        if substituted {
            substitute(&mut ast, &self.subs);
        }
        Ok(ast)
    }

    pub(super) fn scalar_ast_with(&self, a: &Ast, subs: &Subs) -> Result<scalar::Ast, Diagnostic> {
        let text = &self.text[a.span.clone()];
        let mut ast = scalar::parse(text).map_err(|e| expr_error(self.src, e, a.span.start))?;
        shift(&mut ast, a.span.start);
        substitute(&mut ast, subs);
        Ok(ast)
    }

    /// A scalar part as an expression (as written where it is in the scalar syntax).
    pub(super) fn scalar_expr(&mut self, a: &Ast) -> Result<Expr, Diagnostic> {
        if self.pure(a) {
            let e =
                lower_value(&self.scalar_ast(a, true)?).map_err(|e| expr_error(self.src, e, 0))?;
            self.leaves.push(e.clone());
            return Ok(e);
        }
        let v = self.exact(a)?;
        if !v.scalar {
            return Err(self
                .src
                .error(
                    a.span.clone(),
                    format!("expected a scalar here, but this is {}", v.describe()),
                )
                .expected("a number or a scalar expression"));
        }
        Ok(v.shown().get(0, 0).clone())
    }

    /// An angle argument.
    pub(super) fn angle(&mut self, a: &Ast) -> Result<AngleForm, Diagnostic> {
        if !self.pure(a) {
            return Err(self
                .src
                .error(a.span.clone(), "an angle is written in the scalar syntax")
                .expected("an angle: theta1, theta1 + theta2, 30deg, pi/2")
                .hint("a `let` name or a matrix cannot be an angle"));
        }
        let f = lower_angle(&self.scalar_ast(a, true)?).map_err(|e| expr_error(self.src, e, 0))?;
        self.leaves.push(Expr::Cos(f.clone()));
        Ok(f)
    }

    /// The exact value of an expression.
    pub(crate) fn exact(&mut self, a: &Ast) -> Result<Value, Diagnostic> {
        let src = self.src;
        let span = &a.span;
        if self.pure(a) {
            let e = self.scalar_expr(a)?;
            return Value::of_shown(Matrix::from_rows(vec![vec![e]]), true, span, src);
        }
        match &a.node {
            Node::Num | Node::Name(_) if !matches!(&a.node, Node::Name(n) if self.get_let(n).is_some() || IDENTITIES.contains(&n.as_str())) =>
            {
                unreachable!("pure")
            }
            Node::Name(n) => {
                let lets = std::rc::Rc::clone(&self.lets);
                if let Some(d) = lets.get(n).filter(|d| d.order < self.horizon) {
                    if !self.touches(d) {
                        self.leaves.extend(d.leaves.iter().cloned());
                        return Ok(d.value.clone());
                    }
                    // Evaluated again with the values of the `with` in force.
                    let subs = merged(&d.subs, &self.subs);
                    let key = fingerprint(n, &subs);
                    if let Some((v, leaves)) = self.memo.get(&key) {
                        let v = v.clone();
                        self.leaves.extend(leaves.iter().cloned());
                        return Ok(v);
                    }
                    let (ast, order) = (d.ast.clone(), d.order);
                    let mut sub = self.scoped(order, subs);
                    sub.memo = std::mem::take(&mut self.memo);
                    let v = sub.exact(&ast);
                    self.memo = std::mem::take(&mut sub.memo);
                    let v = v?;
                    self.leaves.extend(sub.leaves.iter().cloned());
                    self.memo.insert(key, (v.clone(), sub.leaves));
                    return Ok(v);
                }
                let k: usize = n[1..].parse().unwrap_or(3);
                Value::of_shown(Matrix::<Expr>::identity(k), false, span, src)
            }
            Node::Num => unreachable!("pure"),
            Node::Group(x) => self.exact(x),
            Node::Neg(x) => {
                let v = self.exact(x)?;
                Ok(Value::of_exact(v.exact.map(Poly::neg), v.scalar))
            }
            Node::Transpose(x) => {
                let v = self.exact(x)?;
                Ok(Value {
                    scalar: v.scalar,
                    shown: v.shown.as_ref().map(Matrix::transpose),
                    exact: v.exact.transpose(),
                })
            }
            Node::Sum(terms) => {
                let mut acc: Option<(Value, &Ast)> = None;
                for (minus, t) in terms {
                    let v = self.exact(t)?;
                    let v = if *minus {
                        Value::of_exact(v.exact.map(Poly::neg), v.scalar)
                    } else {
                        v
                    };
                    acc = Some(match acc {
                        None => (v, t),
                        Some((left, lt)) => {
                            if left.shape() != v.shape() || left.scalar != v.scalar {
                                return Err(src
                                    .error(
                                        t.span.clone(),
                                        format!(
                                            "cannot add {} to {}",
                                            v.describe(),
                                            left.describe()
                                        ),
                                    )
                                    .expected(format!(
                                        "{} like `{}`",
                                        left.describe(),
                                        self.written(lt)
                                    ))
                                    .hint("sums are of values of the same shape"));
                            }
                            let mut total = 0;
                            let mut out = Vec::new();
                            for (x, y) in left.exact.entries().zip(v.exact.entries()) {
                                let s = x.add(y);
                                total += s.len();
                                out.push(s);
                            }
                            if total > MAX_TERMS {
                                return Err(too_large(
                                    src,
                                    span,
                                    &TooLarge::terms(total).to_string(),
                                ));
                            }
                            let (r, c) = left.shape();
                            let m = Matrix::from_fn(r, c, |i, j| out[i * c + j].clone());
                            let m = self.guard(m, span)?;
                            (Value::of_exact(m, left.scalar), lt)
                        }
                    });
                }
                Ok(acc.expect("a sum has terms").0)
            }
            Node::Product(factors) => {
                let mut acc: Option<Value> = None;
                for (divides, f) in factors {
                    let v = self.exact(f)?;
                    acc = Some(match acc {
                        None => {
                            if *divides {
                                unreachable!("the first factor does not divide")
                            }
                            v
                        }
                        Some(left) if *divides => self.divide(left, v, f)?,
                        Some(left) => self.multiply(left, v, f)?,
                    });
                }
                Ok(acc.expect("a product has factors"))
            }
            Node::Pow(b, e) => {
                let base = self.exact(b)?;
                let n = self.integer(e)?;
                if base.scalar {
                    if n < 0 {
                        return Err(src
                            .error(
                                e.span.clone(),
                                "a negative power of a scalar that is not in the scalar syntax",
                            )
                            .hint("write the power inside the scalar expression"));
                    }
                    let p = base
                        .exact
                        .get(0, 0)
                        .pow(n as u32)
                        .map_err(|t| too_large(src, span, &t.to_string()))?;
                    let p = self.guard(Matrix::from_rows(vec![vec![p]]), span)?;
                    return Ok(Value::of_exact(p, true));
                }
                let (r, c) = base.shape();
                if r != c {
                    return Err(src
                        .error(
                            b.span.clone(),
                            format!("a power of {}, which is not square", base.describe()),
                        )
                        .expected("a square matrix"));
                }
                if n == -1 {
                    return self.inverse(base, b);
                }
                if n < 0 {
                    return Err(src
                        .error(
                            e.span.clone(),
                            "a matrix power is 0 or more, or -1 for the inverse",
                        )
                        .hint("write inv(A)^n"));
                }
                let mut m = Matrix::<Poly>::identity(r);
                for _ in 0..n {
                    m = self.product(&m, &base.exact, span)?;
                }
                Ok(Value::of_exact(m, false))
            }
            Node::Matrix(rows) => {
                let mut out = Vec::new();
                for row in rows {
                    let mut r = Vec::new();
                    for e in row {
                        r.push(self.scalar_expr(e)?);
                    }
                    out.push(r);
                }
                Value::of_shown(Matrix::from_rows(out), false, span, src)
            }
            Node::Call { name, args, .. } => self.call(a, name, args),
        }
    }

    pub(super) fn integer(&mut self, e: &Ast) -> Result<i64, Diagnostic> {
        let v = self.exact(e)?;
        let n = v
            .scalar
            .then(|| v.exact.get(0, 0).as_constant())
            .flatten()
            .and_then(|n| n.as_i64());
        match n {
            Some(n) if n.abs() <= MAX_POWER => Ok(n),
            Some(_) => Err(self
                .src
                .error(
                    e.span.clone(),
                    format!("the exponent is larger than {MAX_POWER}"),
                )
                .expected(format!("a whole number from -{MAX_POWER} to {MAX_POWER}"))),
            None => Err(self
                .src
                .error(e.span.clone(), "the exponent is not a whole number")
                .expected("a whole number, or T for the transpose")),
        }
    }
}
