//! Symbolic differentiation with respect to one symbol, of canonical polynomials and of
//! expression trees: d c_x/dx = −s_x, d s_x/dx = c_x, the power rule for parameters, and the
//! chain rule through angle forms with integer coefficients (d cos(x + 2y)/dy = −2 sin(x + 2y)).

use crate::algebra::angle::AngleVar;
#[cfg(test)]
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Monomial, Poly, TooLarge};
use crate::algebra::symbol::Symbol;

/// ∂p/∂x of a canonical polynomial, in canonical form.
///
/// `x` may be a parameter (power rule, negative exponents included) or an angle variable
/// (its cosine and sine atoms). Products are rebuilt with [`Poly::mul`], so s·s becomes 1 − c².
pub(crate) fn diff_poly(p: &Poly, x: &Symbol) -> Result<Poly, TooLarge> {
    let mut out = Poly::zero();
    for (m, c) in p.terms() {
        for (k, (atom, e)) in m.0.iter().enumerate() {
            let Some(d_atom) = atom_derivative(atom, *e, x) else {
                continue;
            };
            let rest: Vec<(Atom, i32)> =
                m.0.iter()
                    .enumerate()
                    .filter(|(j, _)| *j != k)
                    .map(|(_, a)| a.clone())
                    .collect();
            let rest = Poly::from_terms([(Monomial(rest), c.clone())]);
            // In place: one sum grows, instead of a copy a term.
            out.add_assign(&rest.mul(&d_atom)?, false);
        }
    }
    out.within_budget()
}

/// The derivative of `atom^e`, or `None` when the atom does not depend on `x`.
fn atom_derivative(atom: &Atom, e: i32, x: &Symbol) -> Option<Poly> {
    let power = |a: Atom, n: i32| Poly::from_terms([(monomial(a, n), Number::from_int(e as i64))]);
    match atom {
        Atom::Param(s) if s == x => Some(power(atom.clone(), e - 1)),
        Atom::Cos(AngleVar::Sym(s)) if s == x => {
            // d(c^e) = e·c^(e−1)·(−s)
            let sin = Poly::atom(Atom::Sin(AngleVar::Sym(s.clone())));
            power(atom.clone(), e - 1).mul(&sin.neg()).ok()
        }
        Atom::Sin(AngleVar::Sym(s)) if s == x => {
            // Sines have exponent 1 in the canonical form; keep the general rule anyway.
            let cos = Poly::atom(Atom::Cos(AngleVar::Sym(s.clone())));
            let lower = power(atom.clone(), e - 1);
            lower.mul(&cos).ok()
        }
        _ => None,
    }
}

fn monomial(a: Atom, n: i32) -> Monomial {
    if n == 0 {
        Monomial::one()
    } else {
        Monomial(vec![(a, n)])
    }
}

/// ∂e/∂x of an expression tree, as a tree (product and chain rules, no expansion).
#[cfg(test)]
pub(crate) fn diff_expr(e: &Expr, x: &Symbol) -> Expr {
    match e {
        Expr::Num(_) => Expr::int(0),
        Expr::Param(s) => Expr::int((s == x) as i64),
        Expr::Cos(f) => {
            let k = f.coefficient(x);
            if k == 0 {
                Expr::int(0)
            } else {
                Expr::mul(vec![Expr::int(-k), Expr::Sin(f.clone())])
            }
        }
        Expr::Sin(f) => {
            let k = f.coefficient(x);
            if k == 0 {
                Expr::int(0)
            } else {
                Expr::mul(vec![Expr::int(k), Expr::Cos(f.clone())])
            }
        }
        Expr::Pow(b, n) => {
            let db = diff_expr(b, x);
            if db.is_zero() {
                return Expr::int(0);
            }
            let lower = match n - 1 {
                0 => Expr::int(1),
                1 => b.as_ref().clone(),
                k => Expr::Pow(b.clone(), k),
            };
            Expr::mul(vec![Expr::int(*n as i64), lower, db])
        }
        Expr::Mul(fs) => {
            let mut terms = Vec::new();
            for (k, f) in fs.iter().enumerate() {
                let df = diff_expr(f, x);
                if df.is_zero() {
                    continue;
                }
                let mut factors: Vec<Expr> = Vec::with_capacity(fs.len());
                for (j, g) in fs.iter().enumerate() {
                    factors.push(if j == k { df.clone() } else { g.clone() });
                }
                terms.push(Expr::mul(factors));
            }
            Expr::add(terms)
        }
        Expr::Add(ts) => Expr::add(ts.iter().map(|t| diff_expr(t, x)).collect()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn poly(s: &str) -> Poly {
        value(s).unwrap().expand().unwrap()
    }

    #[test]
    fn table_of_derivatives() {
        let cases = [
            ("cos(t1)", "t1", "-sin(t1)"),
            ("sin(t1)", "t1", "cos(t1)"),
            (
                "L1*cos(t1) + L2*cos(t1 + t2)",
                "t1",
                "-L1*sin(t1) - L2*sin(t1 + t2)",
            ),
            ("L1*cos(t1) + L2*cos(t1 + t2)", "t2", "-L2*sin(t1 + t2)"),
            ("cos(t1 + 2*t2 - 30deg)", "t2", "-2*sin(t1 + 2*t2 - 30deg)"),
            ("sin(t1)*cos(t1)", "t1", "cos(t1)^2 - sin(t1)^2"),
            ("a^3 + a^(-2)*b", "a", "3*a^2 - 2*a^(-3)*b"),
            ("d3*sin(t2)", "d3", "sin(t2)"),
            ("L1^2 + L2^2", "t1", "0"),
        ];
        for (src, x, want) in cases {
            let x = Symbol::new(x);
            let by_poly = diff_poly(&poly(src), &x).unwrap();
            let by_tree = diff_expr(&value(src).unwrap(), &x).expand().unwrap();
            assert_eq!(by_poly, poly(want), "∂({src})/∂{x} on the canonical form");
            assert_eq!(by_tree, poly(want), "∂({src})/∂{x} on the tree");
        }
    }

    #[test]
    fn derivative_matches_finite_differences() {
        let e = value("L1*cos(t1)*sin(t1 - t2) + L2^2*cos(t2)^3 + 3*sin(2*t1)").unwrap();
        let x = Symbol::new("t1");
        let d = diff_poly(&e.expand().unwrap(), &x).unwrap();
        let at = |t1: f64| {
            move |s: &Symbol| match s.name() {
                "t1" => t1,
                "t2" => 0.7,
                "L1" => 1.3,
                _ => 0.9,
            }
        };
        let h = 1e-6;
        let fd = (e.eval(&at(0.4 + h)) - e.eval(&at(0.4 - h))) / (2.0 * h);
        assert!((d.eval(&at(0.4)) - fd).abs() < 1e-8);
    }
}
