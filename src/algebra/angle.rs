//! Angle forms: integer combinations of angle symbols plus an exact constant, such as
//! θ1 + θ2 − θ4 or q2 − 90°. Sines and cosines take angle forms as their arguments.
//!
//! The constant has a part in degrees (every rational multiple of π is a rational number of
//! degrees) and a part in radians that is not a known multiple of π (`1.2rad`).

use std::cmp::Ordering;
use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::algebra::symbol::Symbol;

/// Σ n_i·x_i + deg° + rad, with integer n_i ≠ 0 sorted by symbol.
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub struct AngleForm {
    terms: Vec<(Symbol, i64)>,
    deg: BigRational,
    rad: BigRational,
}

/// The variable of a trigonometric atom in the canonical form: a symbol, or a constant angle
/// that is not a multiple of 15° (kept exact as an atom, reduced to (0°, 7.5°]), or a constant
/// number of radians (> 0).
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub enum AngleVar {
    Sym(Symbol),
    Deg(BigRational),
    Rad(BigRational),
}

impl AngleVar {
    pub fn form(&self) -> AngleForm {
        match self {
            AngleVar::Sym(s) => AngleForm::symbol(s.clone()),
            AngleVar::Deg(d) => AngleForm::degrees(d.clone()),
            AngleVar::Rad(r) => AngleForm::radians(r.clone()),
        }
    }
}

impl AngleForm {
    pub fn zero() -> Self {
        AngleForm {
            terms: Vec::new(),
            deg: BigRational::zero(),
            rad: BigRational::zero(),
        }
    }

    pub fn symbol(s: Symbol) -> Self {
        AngleForm {
            terms: vec![(s, 1)],
            ..AngleForm::zero()
        }
    }

    pub fn degrees(d: BigRational) -> Self {
        AngleForm {
            deg: d,
            ..AngleForm::zero()
        }
    }

    pub fn radians(r: BigRational) -> Self {
        AngleForm {
            rad: r,
            ..AngleForm::zero()
        }
    }

    pub fn terms(&self) -> &[(Symbol, i64)] {
        &self.terms
    }

    pub fn deg(&self) -> &BigRational {
        &self.deg
    }

    pub fn rad(&self) -> &BigRational {
        &self.rad
    }

    pub fn is_zero(&self) -> bool {
        self.terms.is_empty() && self.deg.is_zero() && self.rad.is_zero()
    }

    /// The form has no symbol: a constant angle.
    pub fn is_constant(&self) -> bool {
        self.terms.is_empty()
    }

    /// The form has no constant part.
    pub fn is_constant_free(&self) -> bool {
        self.deg.is_zero() && self.rad.is_zero()
    }

    /// The coefficient of a symbol (0 if absent).
    pub fn coefficient(&self, s: &Symbol) -> i64 {
        self.terms
            .iter()
            .find(|(t, _)| t == s)
            .map_or(0, |(_, n)| *n)
    }

    /// `self + k·other`; `None` if an integer coefficient would overflow.
    pub fn add_scaled(&self, other: &AngleForm, k: i64) -> Option<AngleForm> {
        let mut map: BTreeMap<Symbol, i64> = self.terms.iter().cloned().collect();
        for (s, n) in &other.terms {
            let e = map.entry(s.clone()).or_insert(0);
            *e = e.checked_add(n.checked_mul(k)?)?;
        }
        let kq = BigRational::from_integer(BigInt::from(k));
        Some(AngleForm {
            terms: map.into_iter().filter(|(_, n)| *n != 0).collect(),
            deg: &self.deg + &other.deg * &kq,
            rad: &self.rad + &other.rad * &kq,
        })
    }

    pub fn neg(&self) -> AngleForm {
        AngleForm {
            terms: self.terms.iter().map(|(s, n)| (s.clone(), -n)).collect(),
            deg: -self.deg.clone(),
            rad: -self.rad.clone(),
        }
    }

    /// Whether the form reads negative: its first symbol's coefficient (or, with no symbol, its
    /// constant) is negative. cos(−x) = cos x and sin(−x) = −sin x use it to normalise.
    pub fn is_negative(&self) -> bool {
        match self.terms.first() {
            Some((_, n)) => *n < 0,
            None => match self.deg.cmp(&BigRational::zero()) {
                Ordering::Less => true,
                Ordering::Greater => false,
                Ordering::Equal => self.rad.is_negative(),
            },
        }
    }

    /// The form with its sign chosen to read positive, and whether it was flipped.
    pub fn normalised(&self) -> (AngleForm, bool) {
        if self.is_negative() {
            (self.neg(), true)
        } else {
            (self.clone(), false)
        }
    }

    /// The value in radians for given symbol values.
    pub fn eval(&self, value: &dyn Fn(&Symbol) -> f64) -> f64 {
        // Degrees beyond a few turns are reduced exactly into [0°, 360°) first, so that huge
        // constants stay accurate (constants below 4096° skip the big-number arithmetic).
        let deg = if self.deg.is_zero() {
            0.0
        } else if self.deg.numer().bits() <= 12 && self.deg.denom().bits() <= 32 {
            self.deg.to_f64().unwrap_or(f64::NAN)
        } else {
            let turn = BigRational::from_integer(BigInt::from(360));
            (&self.deg - (&self.deg / &turn).floor() * &turn)
                .to_f64()
                .unwrap_or(f64::NAN)
        };
        let rad = if self.rad.is_zero() {
            0.0
        } else {
            self.rad.to_f64().unwrap_or(f64::NAN)
        };
        let mut v = deg.to_radians() + rad;
        for (s, n) in &self.terms {
            v += *n as f64 * value(s);
        }
        v
    }

    /// The constant part in degrees as an integer multiple k of 15°, if it is one.
    /// Only k mod 24 is returned (24·15° = 360°), so any size of constant fits.
    pub fn deg_in_fifteens(&self) -> Option<i64> {
        let k = &self.deg / BigRational::from_integer(BigInt::from(15));
        if k.is_integer() {
            (k.to_integer() % BigInt::from(24))
                .to_i64()
                .map(|r| r.rem_euclid(24))
        } else {
            None
        }
    }

    /// SymPy syntax: `theta1 + theta2 - theta4`, `q2 - pi/2`, `6/5`.
    pub fn sympy(&self) -> String {
        let mut parts: Vec<(bool, String)> = Vec::new();
        for (s, n) in &self.terms {
            let a = n.unsigned_abs();
            let body = if a == 1 {
                s.name().to_string()
            } else {
                format!("{a}*{}", s.name())
            };
            parts.push((*n < 0, body));
        }
        if !self.deg.is_zero() {
            // deg° = (deg/180)·π
            let q = &self.deg / BigRational::from_integer(BigInt::from(180));
            let (n, d) = (q.numer().abs(), q.denom().clone());
            let mut body = if n.is_one() {
                "pi".to_string()
            } else {
                format!("{n}*pi")
            };
            if !d.is_one() {
                body = format!("{body}/{d}");
            }
            parts.push((q.is_negative(), body));
        }
        if !self.rad.is_zero() {
            let a = self.rad.abs();
            parts.push((self.rad.is_negative(), a.to_string()));
        }
        join_signed(parts, "0")
    }

    /// LaTeX in full: `\theta_{1}+\theta_{2}-\theta_{4}`, constants in degrees (`-90^{\circ}`).
    pub fn latex(&self) -> String {
        let mut parts: Vec<(bool, String)> = Vec::new();
        for (s, n) in &self.terms {
            let a = n.unsigned_abs();
            let body = if a == 1 {
                s.latex()
            } else {
                format!("{a}{}", s.latex())
            };
            parts.push((*n < 0, body));
        }
        if !self.deg.is_zero() {
            parts.push((
                self.deg.is_negative(),
                format!("{}^{{\\circ}}", latex_rational(&self.deg.abs())),
            ));
        }
        if !self.rad.is_zero() {
            parts.push((
                self.rad.is_negative(),
                format!("{}\\,\\mathrm{{rad}}", latex_rational(&self.rad.abs())),
            ));
        }
        let s = join_signed(parts, "0");
        s.replace(" + ", "+").replace(" - ", "-")
    }
}

/// A non-negative rational in LaTeX: `3`, `\tfrac{1}{2}`, or as a decimal when exact and short.
pub fn latex_rational(q: &BigRational) -> String {
    if q.is_integer() {
        q.to_integer().to_string()
    } else if let Some(dec) = short_decimal(q) {
        dec
    } else {
        format!("\\tfrac{{{}}}{{{}}}", q.numer(), q.denom())
    }
}

/// The exact decimal of q if its denominator divides 10^6 (1.2, 0.75), else `None`.
pub fn short_decimal(q: &BigRational) -> Option<String> {
    let mut d = q.denom().clone();
    let mut places = 0u32;
    let ten = BigInt::from(10);
    while places <= 6 {
        if (&BigInt::from(10u32).pow(places) % q.denom()).is_zero() {
            break;
        }
        places += 1;
    }
    if places > 6 {
        return None;
    }
    d = ten.pow(places) / d;
    let scaled = q.numer() * d;
    let neg = scaled.is_negative();
    let digits = scaled.abs().to_string();
    let p = places as usize;
    let padded = if digits.len() <= p {
        format!("{}{}", "0".repeat(p + 1 - digits.len()), digits)
    } else {
        digits
    };
    let (int, frac) = padded.split_at(padded.len() - p);
    let mut out = String::new();
    if neg {
        out.push('-');
    }
    out.push_str(int);
    if !frac.is_empty() {
        out.push('.');
        out.push_str(frac);
    }
    Some(out)
}

/// Joins signed parts as `a + b - c`, a leading minus as `-a`.
fn join_signed(parts: Vec<(bool, String)>, empty: &str) -> String {
    if parts.is_empty() {
        return empty.to_string();
    }
    let mut out = String::new();
    for (i, (neg, body)) in parts.into_iter().enumerate() {
        if i == 0 {
            if neg {
                out.push('-');
            }
        } else {
            out.push_str(if neg { " - " } else { " + " });
        }
        out.push_str(&body);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sym(s: &str) -> AngleForm {
        AngleForm::symbol(Symbol::new(s))
    }

    #[test]
    fn forms_add_and_print() {
        let f = sym("theta1")
            .add_scaled(&sym("theta2"), 1)
            .unwrap()
            .add_scaled(&sym("theta4"), -1)
            .unwrap();
        assert_eq!(f.sympy(), "theta1 + theta2 - theta4");
        assert_eq!(f.latex(), "\\theta_{1}+\\theta_{2}-\\theta_{4}");
        let g = sym("q2")
            .add_scaled(
                &AngleForm::degrees(BigRational::from_integer(90.into())),
                -1,
            )
            .unwrap();
        assert_eq!(g.sympy(), "q2 - pi/2");
        assert_eq!(g.latex(), "q_{2}-90^{\\circ}");
        let zero = f.add_scaled(&f, -1).unwrap();
        assert!(zero.is_zero());
    }

    #[test]
    fn sign_normalisation() {
        let f = sym("theta2").add_scaled(&sym("theta1"), -1).unwrap();
        assert!(f.is_negative()); // θ1 comes first: −θ1 + θ2
        assert_eq!(f.normalised().0.sympy(), "theta1 - theta2");
    }

    #[test]
    fn decimals() {
        let cases = [
            ((6, 5), Some("1.2")),
            ((1, 3), None),
            ((-3, 4), Some("-0.75")),
            ((1, 20), Some("0.05")),
        ];
        for ((n, d), want) in cases {
            let q = BigRational::new(n.into(), d.into());
            assert_eq!(short_decimal(&q).as_deref(), want);
        }
    }
}
