//! A value of the inverse solution: exact where the inputs make it exact (a rational, a sum of
//! square roots of rationals), and always in floating point. Every verdict (in reach or not, a
//! degenerate pose or not) is decided from the exact value when there is one, and only else
//! from the floating-point value with a stated tolerance.

use std::cmp::Ordering;

use crate::algebra::angle::AngleVar;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Poly};
use crate::algebra::symbol::Symbol;

/// A value, exactly when known and in floating point.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Val {
    pub(crate) exact: Option<Number>,
    pub(crate) float: f64,
}

fn keep(n: Number) -> Option<Number> {
    (!n.is_out_of_range()).then_some(n)
}

impl Val {
    pub(crate) fn exact(n: Number) -> Val {
        let float = n.to_f64();
        Val {
            exact: keep(n),
            float,
        }
    }

    pub(crate) fn float(f: f64) -> Val {
        Val {
            exact: None,
            float: f,
        }
    }

    pub(crate) fn int(n: i64) -> Val {
        Val::exact(Number::from_int(n))
    }

    pub(crate) fn is_exact(&self) -> bool {
        self.exact.is_some()
    }

    pub(crate) fn add(&self, o: &Val) -> Val {
        Val {
            exact: match (&self.exact, &o.exact) {
                (Some(a), Some(b)) => keep(a + b),
                _ => None,
            },
            float: self.float + o.float,
        }
    }

    pub(crate) fn sub(&self, o: &Val) -> Val {
        self.add(&o.neg())
    }

    pub(crate) fn neg(&self) -> Val {
        Val {
            exact: self.exact.as_ref().map(|a| -a),
            float: -self.float,
        }
    }

    pub(crate) fn mul(&self, o: &Val) -> Val {
        Val {
            exact: match (&self.exact, &o.exact) {
                (Some(a), Some(b)) => keep(a * b),
                _ => None,
            },
            float: self.float * o.float,
        }
    }

    pub(crate) fn square(&self) -> Val {
        self.mul(self)
    }

    /// self / o; exact when both are and o is not zero.
    pub(crate) fn div(&self, o: &Val) -> Val {
        Val {
            exact: match (&self.exact, &o.exact) {
                (Some(a), Some(b)) if !b.is_zero() => b.inverse().and_then(|i| keep(a * &i)),
                _ => None,
            },
            float: self.float / o.float,
        }
    }

    /// √self of a value decided non-negative; exact when the value is a rational whose root
    /// the exact numbers hold. A value that rounds below zero is taken as zero.
    pub(crate) fn sqrt(&self) -> Val {
        let exact = self
            .exact
            .as_ref()
            .and_then(Number::as_rational)
            .and_then(|q| Number::sqrt_of(&q))
            .and_then(keep);
        Val {
            exact,
            float: self.float.max(0.0).sqrt(),
        }
    }

    /// The sign: exact when known, else from floating point with |x| ≤ `tol` counted as zero.
    pub(crate) fn sign(&self, tol: f64) -> Ordering {
        match &self.exact {
            Some(n) => n.signum(),
            None if self.float.abs() <= tol => Ordering::Equal,
            None => self.float.partial_cmp(&0.0).unwrap_or(Ordering::Equal),
        }
    }
}

/// What the atoms of a canonical form stand for while it is evaluated: each symbol's value,
/// and each joint angle's cosine and sine.
#[derive(Clone, Debug, Default)]
pub(crate) struct Env {
    symbols: Vec<(Symbol, Val)>,
    angles: Vec<(Symbol, Val, Val)>,
}

impl Env {
    pub(crate) fn set(&mut self, s: &Symbol, v: Val) {
        self.symbols.retain(|(t, _)| t != s);
        self.symbols.push((s.clone(), v));
    }

    /// The joint angle `q` with cosine `c` and sine `s`.
    pub(crate) fn set_angle(&mut self, q: &Symbol, c: Val, s: Val) {
        self.angles.retain(|(t, _, _)| t != q);
        self.angles.push((q.clone(), c, s));
    }

    pub(crate) fn symbol(&self, s: &Symbol) -> Option<&Val> {
        self.symbols.iter().find(|(t, _)| t == s).map(|(_, v)| v)
    }

    fn angle(&self, q: &Symbol) -> Option<(&Val, &Val)> {
        self.angles
            .iter()
            .find(|(t, _, _)| t == q)
            .map(|(_, c, s)| (c, s))
    }

    /// The floating-point value of a symbol (NaN when it has none).
    pub(crate) fn float_of(&self, s: &Symbol) -> f64 {
        self.symbol(s).map_or(f64::NAN, |v| v.float)
    }

    fn atom(&self, a: &Atom) -> Val {
        match a {
            Atom::Param(s) => self.symbol(s).cloned().unwrap_or(Val::float(f64::NAN)),
            Atom::Cos(AngleVar::Sym(q)) => self
                .angle(q)
                .map_or(Val::float(f64::NAN), |(c, _)| c.clone()),
            Atom::Sin(AngleVar::Sym(q)) => self
                .angle(q)
                .map_or(Val::float(f64::NAN), |(_, s)| s.clone()),
            // A constant angle that is not a multiple of 15° has no exact sine or cosine.
            Atom::Cos(v) => Val::float(v.form().eval(&|_| f64::NAN).cos()),
            Atom::Sin(v) => Val::float(v.form().eval(&|_| f64::NAN).sin()),
        }
    }

    /// The value of a canonical form, term by term.
    pub(crate) fn eval(&self, p: &Poly) -> Val {
        let mut total = Val::int(0);
        for (m, c) in p.terms() {
            let mut t = Val::exact(c.clone());
            for (a, e) in &m.0 {
                let v = self.atom(a);
                let v = if *e < 0 { Val::int(1).div(&v) } else { v };
                for _ in 0..e.unsigned_abs() {
                    t = t.mul(&v);
                }
            }
            total = total.add(&t);
        }
        total
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    #[test]
    fn exact_where_the_inputs_are() {
        let half = Val::exact(Number::ratio(1, 2));
        let r = half.square().add(&Val::exact(Number::ratio(3, 4)));
        assert_eq!(r.exact, Some(Number::one()));
        // √(1/2) is exact, √(irrational) is not.
        assert!(half.sqrt().is_exact());
        assert!(!Val::float(2.0).sqrt().is_exact());
        assert_eq!(Val::float(1e-13).sign(1e-12), Ordering::Equal);
        assert_eq!(
            Val::exact(Number::ratio(-1, 1000)).sign(1.0),
            Ordering::Less
        );
        // A form evaluated with a joint's cosine and sine.
        let p = value("a*cos(q) - b*sin(q)").unwrap().expand().unwrap();
        let mut env = Env::default();
        env.set(&Symbol::new("a"), Val::int(2));
        env.set(&Symbol::new("b"), Val::int(3));
        env.set_angle(
            &Symbol::new("q"),
            Val::exact(Number::ratio(3, 5)),
            Val::exact(Number::ratio(4, 5)),
        );
        assert_eq!(env.eval(&p).exact, Some(Number::ratio(-6, 5)));
    }
}
