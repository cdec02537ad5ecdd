//! Factoring canonical polynomials (parameters and sines and cosines of angle variables, with
//! s² = 1 − c²) as far as three exact rules go:
//!
//! - the constant content: the rational gcd of the coefficients, with the sign that makes the
//!   first term (in canonical order) positive;
//! - the monomial content: a parameter or a cosine (sine) that divides every term, to the
//!   lowest power it has in them;
//! - a sine factor: written P = A(c) + s·B(c) in one angle, s divides P exactly when A(c) is
//!   divisible by 1 − c² (P vanishes at θ = 0 and θ = π), and then P = s·(s·A/(1 − c²) + B).
//!
//! Every rule divides exactly, so the product of the factors is the polynomial; callers prove
//! it again by multiplying ([`Factors::product`]).

use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::algebra::angle::AngleVar;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Monomial, Poly, TooLarge};

/// A polynomial as a constant times powers of non-constant factors, each with a positive
/// first term.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Factors {
    pub(crate) constant: Number,
    pub(crate) factors: Vec<(Poly, u32)>,
}

impl Factors {
    /// The product, constant included.
    pub(crate) fn product(&self) -> Result<Poly, TooLarge> {
        let mut out = Poly::constant(self.constant.clone());
        for (f, e) in &self.factors {
            out = out.mul(&f.pow(*e)?)?;
        }
        Ok(out)
    }

    fn push(&mut self, f: Poly, e: u32) {
        if let Some(c) = f.as_constant() {
            self.constant = &self.constant * &c.pow(e);
            return;
        }
        match self.factors.iter_mut().find(|(g, _)| *g == f) {
            Some((_, k)) => *k += e,
            None => self.factors.push((f, e)),
        }
    }
}

/// The factors of `p` by the three rules, applied until none applies.
pub(crate) fn factor(p: &Poly) -> Factors {
    let mut out = Factors {
        constant: Number::one(),
        factors: Vec::new(),
    };
    if p.is_zero() {
        out.constant = Number::zero();
        return out;
    }
    let mut rest = p.clone();
    loop {
        let (k, q) = content(&rest);
        out.constant = &out.constant * &k;
        rest = q;
        let (atoms, q) = monomial_content(&rest);
        for (a, e) in atoms {
            out.push(Poly::atom(a), e as u32);
        }
        rest = q;
        let sines: Vec<AngleVar> = sin_vars(&rest);
        let mut divided = false;
        for v in sines {
            if let Some(q) = divide_sin(&rest, &v) {
                out.push(Poly::atom(Atom::Sin(v)), 1);
                rest = q;
                divided = true;
                break;
            }
        }
        if !divided {
            break;
        }
    }
    let (k, rest) = content(&rest);
    out.constant = &out.constant * &k;
    out.push(rest, 1);
    out.factors.sort_by_key(|(f, _)| order_key(f));
    out
}

/// Factors first in the order a reader expects: parameters, then single sines and cosines,
/// then longer factors by size.
fn order_key(f: &Poly) -> (usize, usize, String) {
    let kind = match f.terms().next() {
        Some((m, _)) if f.len() == 1 && m.0.len() == 1 => match &m.0[0].0 {
            Atom::Param(_) => 0,
            _ => 1,
        },
        _ => 2,
    };
    (kind, f.len(), format!("{:?}", f.terms().next()))
}

/// The constant content: (k, p / k) with k the rational gcd of the coefficients (1 when one is
/// irrational) and the sign of the first term.
pub(crate) fn content(p: &Poly) -> (Number, Poly) {
    let mut g: Option<BigRational> = None;
    let mut all_rational = true;
    for (_, c) in p.terms() {
        match c.as_rational() {
            Some(q) => {
                g = Some(match g {
                    None => q.abs(),
                    Some(g) => rational_gcd(&g, &q),
                })
            }
            None => all_rational = false,
        }
    }
    let mut k = match (all_rational, g) {
        (true, Some(g)) if !g.is_zero() => g,
        _ => BigRational::one(),
    };
    if p.terms().next().is_some_and(|(_, c)| c.looks_negative()) {
        k = -k;
    }
    if k.is_one() {
        return (Number::one(), p.clone());
    }
    let inv = Number::rational(BigRational::one() / &k);
    (Number::rational(k), p.scale(&inv))
}

fn rational_gcd(a: &BigRational, b: &BigRational) -> BigRational {
    // gcd(p/q, r/s) = gcd(p·s, r·q) / (q·s), reduced.
    let num = (a.numer() * b.denom()).gcd(&(b.numer() * a.denom()));
    let den = a.denom() * b.denom();
    BigRational::new(num.abs(), den)
}

/// The atoms that divide every term (parameters and cosines to their lowest positive power, a
/// sine when every term has it), and the quotient.
pub(crate) fn monomial_content(p: &Poly) -> (Vec<(Atom, i32)>, Poly) {
    let mut terms = p.terms();
    let Some((first, _)) = terms.next() else {
        return (Vec::new(), p.clone());
    };
    let mut common: Vec<(Atom, i32)> = first.0.iter().filter(|(_, e)| *e > 0).cloned().collect();
    for (m, _) in terms {
        common = common
            .into_iter()
            .filter_map(|(a, e)| {
                let d = m.degree_of(&a);
                (d > 0).then(|| (a, e.min(d)))
            })
            .collect();
        if common.is_empty() {
            return (common, p.clone());
        }
    }
    if common.is_empty() {
        return (common, p.clone());
    }
    let q = Poly::from_terms(p.terms().map(|(m, c)| {
        let mut atoms = m.0.clone();
        for (a, e) in &common {
            if let Some(x) = atoms.iter_mut().find(|(b, _)| b == a) {
                x.1 -= e;
            }
        }
        atoms.retain(|(_, e)| *e != 0);
        (Monomial(atoms), c.clone())
    }));
    (common, q)
}

/// The angle variables whose sine appears in `p`.
fn sin_vars(p: &Poly) -> Vec<AngleVar> {
    let mut out: Vec<AngleVar> = Vec::new();
    for (m, _) in p.terms() {
        for (a, _) in &m.0 {
            if let Atom::Sin(v) = a
                && !out.contains(v)
            {
                out.push(v.clone());
            }
        }
    }
    out.sort();
    out
}

/// A monomial with the exponent of one atom set (0 removes it), kept sorted.
fn with_atom(m: &Monomial, a: &Atom, e: i32) -> Monomial {
    let mut atoms: Vec<(Atom, i32)> = m.0.iter().filter(|(b, _)| b != a).cloned().collect();
    if e != 0 {
        atoms.push((a.clone(), e));
        atoms.sort_by(|x, y| x.0.cmp(&y.0));
    }
    Monomial(atoms)
}

/// p / sin v when sin v divides p exactly: with p = A(c) + s·B(c), A must be divisible by
/// 1 − c², and then p / s = s·A/(1 − c²) + B. `None` when it does not divide.
pub(crate) fn divide_sin(p: &Poly, v: &AngleVar) -> Option<Poly> {
    let (s, c) = (Atom::Sin(v.clone()), Atom::Cos(v.clone()));
    // A by powers of c: rest monomial (without c) → coefficient, per power.
    let mut a_by_power: std::collections::BTreeMap<i32, Vec<(Monomial, Number)>> =
        Default::default();
    let mut b_terms: Vec<(Monomial, Number)> = Vec::new();
    for (m, k) in p.terms() {
        if m.degree_of(&s) > 0 {
            b_terms.push((with_atom(m, &s, 0), k.clone()));
        } else {
            let e = m.degree_of(&c);
            a_by_power
                .entry(e)
                .or_default()
                .push((with_atom(m, &c, 0), k.clone()));
        }
    }
    // A = Q·(c² − 1) by long division from the top power: a_k c^k = a_k c^{k−2}(c² − 1) +
    // a_k c^{k−2}.
    let top = a_by_power.keys().next_back().copied().unwrap_or(0);
    let mut coef: Vec<Poly> = (0..=top)
        .map(|k| Poly::from_terms(a_by_power.get(&k).cloned().unwrap_or_default()))
        .collect();
    let mut q: Vec<Poly> = vec![Poly::zero(); coef.len()];
    for k in (2..coef.len()).rev() {
        let ak = std::mem::take(&mut coef[k]);
        if ak.is_zero() {
            continue;
        }
        coef[k - 2] = coef[k - 2].add(&ak);
        q[k - 2] = ak;
    }
    if coef.iter().take(2).any(|r| !r.is_zero()) {
        return None;
    }
    // p / s = s·(−Q) + B.
    let mut terms: Vec<(Monomial, Number)> = b_terms;
    for (k, qk) in q.iter().enumerate() {
        for (m, x) in qk.terms() {
            let m = with_atom(m, &c, k as i32);
            terms.push((with_atom(&m, &s, 1), -x));
        }
    }
    Some(Poly::from_terms(terms))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn e(s: &str) -> Poly {
        value(s).unwrap().expand().unwrap()
    }

    #[test]
    fn factors_multiply_back_table() {
        // (polynomial, the number of non-constant factors it must split into)
        let cases: &[(&str, usize)] = &[
            ("L1*L2*sin(t2)", 3),
            ("-2*L1*L2*sin(t2)", 3),
            ("6*a^2*b*sin(x)*cos(y)^2", 4),
            ("sin(x)*(a*cos(y) + b*sin(y))", 2),
            ("1 - cos(x)^2", 1),
            ("sin(x)*sin(y)*(1 + cos(x))", 3),
            ("(a*cos(y) + b)*cos(x)*sin(x)*4/3", 3),
            ("a + b", 1),
            ("sin(t2 + t3)*sin(t5)", 2),
        ];
        for (src, n) in cases {
            let p = e(src);
            let f = factor(&p);
            assert_eq!(f.product().unwrap(), p, "{src}");
            let nonconst = f.factors.len();
            assert_eq!(nonconst, *n, "{src}: {:?}", f.factors);
            for (g, _) in &f.factors {
                assert!(!g.terms().next().unwrap().1.looks_negative(), "{src}");
            }
        }
    }

    #[test]
    fn sine_division_is_exact_or_refused() {
        let s = AngleVar::Sym(crate::algebra::symbol::Symbol::new("x"));
        // s·(a c² + b) = a c² s + b s.
        let p = e("sin(x)*(a*cos(x)^2 + b)");
        let q = divide_sin(&p, &s).unwrap();
        assert_eq!(q, e("a*cos(x)^2 + b"));
        // A vanishing at 0 and π: 1 − c² = s·s.
        assert_eq!(divide_sin(&e("1 - cos(x)^2"), &s).unwrap(), e("sin(x)"));
        // cos x does not vanish at 0: refused.
        assert!(divide_sin(&e("cos(x) + sin(x)"), &s).is_none());
        assert!(divide_sin(&e("1 - cos(x)"), &s).is_none());
    }

    #[test]
    fn content_keeps_surds_and_signs() {
        let (k, q) = content(&e("-4*a/6 + 2*b"));
        assert_eq!(k, Number::ratio(-2, 3));
        assert_eq!(q, e("a - 3*b"));
        let (k, _) = content(&e("sqrt(2)*a + b"));
        assert!(k.is_one() || k == Number::from_int(-1));
    }
}
