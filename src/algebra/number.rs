//! Exact numbers: rationals extended by square roots of integers, the field the sines and
//! cosines of multiples of 15° live in (√2, √3, √6), closed under + − × ÷.
//!
//! A number is a sum `Σ q_k √k` over square-free radicands `k` (k = 1 is the rational part),
//! kept sorted by radicand with no zero coefficient, so equal numbers are identical.

use std::cmp::Ordering;
use std::fmt;

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// The largest radicand kept exact; a larger one (after square factors are taken out) is refused.
pub const MAX_RADICAND: u64 = 1_000_000;

/// An exact number `Σ q_k √k`.
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub struct Number {
    /// (square-free radicand, non-zero rational coefficient), sorted by radicand.
    terms: Vec<(u64, BigRational)>,
}

impl Number {
    pub fn zero() -> Self {
        Number { terms: Vec::new() }
    }

    pub fn one() -> Self {
        Number::from_int(1)
    }

    pub fn from_int(n: i64) -> Self {
        Number::rational(BigRational::from_integer(BigInt::from(n)))
    }

    pub fn rational(q: BigRational) -> Self {
        if q.is_zero() {
            Number::zero()
        } else {
            Number {
                terms: vec![(1, q)],
            }
        }
    }

    pub fn ratio(n: i64, d: i64) -> Self {
        Number::rational(BigRational::new(BigInt::from(n), BigInt::from(d)))
    }

    /// `√q` for a non-negative rational, with square factors taken out: √(p/q) = √(pq)/q.
    /// `None` when q is negative or the remaining radicand exceeds [`MAX_RADICAND`].
    pub fn sqrt_of(q: &BigRational) -> Option<Self> {
        if q.is_negative() {
            return None;
        }
        if q.is_zero() {
            return Some(Number::zero());
        }
        let pq = q.numer() * q.denom();
        let pq = pq.to_u128()?;
        let (outside, radicand) = split_square(pq)?;
        let coeff = BigRational::new(BigInt::from(outside), q.denom().clone());
        Some(Number {
            terms: vec![(radicand, coeff)],
        })
    }

    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    pub fn is_one(&self) -> bool {
        self.terms.len() == 1 && self.terms[0].0 == 1 && self.terms[0].1.is_one()
    }

    /// The rational value, if the number has no surd part.
    pub fn as_rational(&self) -> Option<BigRational> {
        match self.terms.as_slice() {
            [] => Some(BigRational::zero()),
            [(1, q)] => Some(q.clone()),
            _ => None,
        }
    }

    /// The value as a machine integer, if it is one.
    pub fn as_i64(&self) -> Option<i64> {
        let q = self.as_rational()?;
        if q.is_integer() {
            q.to_integer().to_i64()
        } else {
            None
        }
    }

    /// Whether the printed form starts with a minus sign (the sign of the first term).
    pub fn looks_negative(&self) -> bool {
        self.terms.first().is_some_and(|(_, q)| q.is_negative())
    }

    /// The parts `q_k √k` each as a number of its own, rational part first: a number with
    /// several parts is a sum, and printers write it as one.
    pub fn parts(&self) -> Vec<Number> {
        self.terms
            .iter()
            .map(|t| Number {
                terms: vec![t.clone()],
            })
            .collect()
    }

    /// Radicand/coefficient pairs, rational part first.
    pub fn terms(&self) -> &[(u64, BigRational)] {
        &self.terms
    }

    pub fn to_f64(&self) -> f64 {
        self.terms
            .iter()
            .map(|(k, q)| q.to_f64().unwrap_or(f64::NAN) * (*k as f64).sqrt())
            .fold(0.0, |a, b| a + b) // not `sum`, which starts at −0.0
    }

    /// Exact sign: the sign of Σ q_k √k, decided by comparing squares where floats are too close.
    pub fn signum(&self) -> Ordering {
        if self.is_zero() {
            return Ordering::Equal;
        }
        // A rational's sign is its numerator's, whatever its size (f64 may overflow).
        if let [(1, q)] = self.terms.as_slice() {
            return q.numer().sign().cmp(&num_bigint::Sign::NoSign);
        }
        // A non-zero element of the field is never 0; f64 decides unless cancellation hides it
        // (or the value is beyond f64, then the squares decide).
        let v = self.to_f64();
        let scale: f64 = self
            .terms
            .iter()
            .map(|(k, q)| q.to_f64().unwrap_or(0.0).abs() * (*k as f64).sqrt())
            .sum();
        if v.is_finite() && scale.is_finite() && v.abs() > scale * 1e-9 {
            return v.partial_cmp(&0.0).unwrap_or(Ordering::Equal);
        }
        // Cancellation: split off one radical and compare squares exactly.
        let p = self
            .some_prime()
            .expect("a non-rational number has a radical");
        let (a, b) = self.split_by(p);
        // self = a + b·√p; sign(a + b√p) from sign(a), sign(b) and a² − p b².
        let sa = a.signum();
        let sb = b.signum();
        if sa == sb || sb == Ordering::Equal {
            return sa;
        }
        if sa == Ordering::Equal {
            return sb;
        }
        let pb2 = &(&b * &b) * &Number::from_int(p as i64);
        let diff = &(&a * &a) - &pb2;
        match diff.signum() {
            Ordering::Greater => sa,
            Ordering::Less => sb,
            Ordering::Equal => Ordering::Equal,
        }
    }

    fn some_prime(&self) -> Option<u64> {
        self.terms
            .iter()
            .find(|(k, _)| *k > 1)
            .map(|(k, _)| smallest_prime_factor(*k))
    }

    /// Writes self = a + b·√p where a and b have no radical divisible by p.
    fn split_by(&self, p: u64) -> (Number, Number) {
        let mut a = Vec::new();
        let mut b = Vec::new();
        for (k, q) in &self.terms {
            if k % p == 0 {
                b.push((k / p, q.clone()));
            } else {
                a.push((*k, q.clone()));
            }
        }
        (Number { terms: a }, Number { terms: b })
    }

    /// The conjugate that flips the sign of every radical divisible by p.
    fn conjugate(&self, p: u64) -> Number {
        Number {
            terms: self
                .terms
                .iter()
                .map(|(k, q)| (*k, if k % p == 0 { -q.clone() } else { q.clone() }))
                .collect(),
        }
    }

    /// The multiplicative inverse, by multiplying with conjugates until the denominator is
    /// rational. `None` for zero.
    pub fn inverse(&self) -> Option<Number> {
        if self.is_zero() {
            return None;
        }
        let mut num = Number::one();
        let mut den = self.clone();
        while let Some(p) = den.some_prime() {
            let c = den.conjugate(p);
            num = &num * &c;
            den = &den * &c;
        }
        let d = den.as_rational()?;
        Some(num.scale(&d.recip()))
    }

    pub fn scale(&self, q: &BigRational) -> Number {
        if q.is_zero() {
            return Number::zero();
        }
        if q.is_one() {
            return self.clone();
        }
        Number {
            terms: self.terms.iter().map(|(k, c)| (*k, c * q)).collect(),
        }
    }

    /// `self^n` for a non-negative integer power.
    pub fn pow(&self, n: u32) -> Number {
        let mut out = Number::one();
        for _ in 0..n {
            out = &out * self;
        }
        out
    }

    fn from_map(mut terms: Vec<(u64, BigRational)>) -> Number {
        terms.sort_by_key(|(k, _)| *k);
        let mut out: Vec<(u64, BigRational)> = Vec::with_capacity(terms.len());
        for (k, q) in terms {
            match out.last_mut() {
                Some((lk, lq)) if *lk == k => *lq += q,
                _ => out.push((k, q)),
            }
        }
        out.retain(|(_, q)| !q.is_zero());
        Number { terms: out }
    }
}

/// Splits n = outside² · radicand with a square-free radicand; `None` if the radicand is too large.
fn split_square(mut n: u128) -> Option<(u128, u64)> {
    let mut outside: u128 = 1;
    let mut radicand: u128 = 1;
    let mut p: u128 = 2;
    while p * p <= n {
        if p > 1_000_000 {
            return None;
        }
        let mut e = 0;
        while n.is_multiple_of(p) {
            n /= p;
            e += 1;
        }
        for _ in 0..e / 2 {
            outside *= p;
        }
        if e % 2 == 1 {
            radicand *= p;
        }
        p += if p == 2 { 1 } else { 2 };
    }
    radicand *= n;
    if radicand > MAX_RADICAND as u128 {
        return None;
    }
    Some((outside, radicand as u64))
}

fn smallest_prime_factor(n: u64) -> u64 {
    let mut p = 2;
    while p * p <= n {
        if n.is_multiple_of(p) {
            return p;
        }
        p += 1;
    }
    n
}

impl std::ops::Add for &Number {
    type Output = Number;
    fn add(self, o: &Number) -> Number {
        let mut t = self.terms.clone();
        t.extend(o.terms.iter().cloned());
        Number::from_map(t)
    }
}

impl std::ops::Sub for &Number {
    type Output = Number;
    fn sub(self, o: &Number) -> Number {
        self + &(-o)
    }
}

impl std::ops::Neg for &Number {
    type Output = Number;
    fn neg(self) -> Number {
        Number {
            terms: self.terms.iter().map(|(k, q)| (*k, -q.clone())).collect(),
        }
    }
}

impl std::ops::Mul for &Number {
    type Output = Number;
    fn mul(self, o: &Number) -> Number {
        if self.terms.len() == 1 && self.terms[0].0 == 1 {
            return o.scale(&self.terms[0].1);
        }
        if o.terms.len() == 1 && o.terms[0].0 == 1 {
            return self.scale(&o.terms[0].1);
        }
        let mut t = Vec::with_capacity(self.terms.len() * o.terms.len());
        for (a, p) in &self.terms {
            for (b, q) in &o.terms {
                // √a·√b = g·√(a/g · b/g) with g = gcd(a, b); both square-free.
                let g = a.gcd(b);
                let k = (a / g) * (b / g);
                let c = p * q * BigRational::from_integer(BigInt::from(g));
                t.push((k, c));
            }
        }
        Number::from_map(t)
    }
}

impl fmt::Display for Number {
    /// Plain text in SymPy syntax, e.g. `sqrt(3)/2`, `-1/2`, `sqrt(6)/4 + sqrt(2)/4`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.terms.is_empty() {
            return write!(f, "0");
        }
        for (i, (k, q)) in self.terms.iter().enumerate() {
            let neg = q.is_negative();
            let a = q.abs();
            if i == 0 {
                if neg {
                    write!(f, "-")?;
                }
            } else {
                write!(f, "{}", if neg { " - " } else { " + " })?;
            }
            let (n, d) = (a.numer(), a.denom());
            if *k == 1 {
                write!(f, "{n}")?;
            } else if n.is_one() {
                write!(f, "sqrt({k})")?;
            } else {
                write!(f, "{n}*sqrt({k})")?;
            }
            if !d.is_one() {
                write!(f, "/{d}")?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sqrt(n: i64) -> Number {
        Number::sqrt_of(&BigRational::from_integer(BigInt::from(n))).unwrap()
    }

    #[test]
    fn surds_multiply_and_reduce() {
        let cases: &[(Number, &str)] = &[
            (&sqrt(2) * &sqrt(3), "sqrt(6)"),
            (&sqrt(2) * &sqrt(6), "2*sqrt(3)"),
            (&sqrt(3) * &sqrt(3), "3"),
            (sqrt(12), "2*sqrt(3)"),
            (
                Number::sqrt_of(&BigRational::new(3.into(), 4.into())).unwrap(),
                "sqrt(3)/2",
            ),
            (
                Number::sqrt_of(&BigRational::new(1.into(), 2.into())).unwrap(),
                "sqrt(2)/2",
            ),
            (
                &(&sqrt(6) + &sqrt(2)) * &Number::ratio(1, 4),
                "sqrt(2)/4 + sqrt(6)/4",
            ),
            (&Number::ratio(4, 5) - &Number::ratio(4, 5), "0"),
            (Number::ratio(-3, 6), "-1/2"),
        ];
        for (got, want) in cases {
            assert_eq!(got.to_string(), *want);
        }
    }

    #[test]
    fn inverse_rationalises() {
        let x = &(&sqrt(6) + &sqrt(2)) * &Number::ratio(1, 4); // cos 15°
        let inv = x.inverse().unwrap();
        assert!((&x * &inv).is_one());
        assert_eq!(inv.to_string(), "-sqrt(2) + sqrt(6)");
        let y = &(&Number::one() + &sqrt(2)) + &sqrt(3);
        assert!((&y * &y.inverse().unwrap()).is_one());
        assert!(Number::zero().inverse().is_none());
    }

    #[test]
    fn exact_sign_under_cancellation() {
        // √2 + √3 − √(5 + 2√6) = 0 is not representable, but 1.414… − 1.41421356 is close.
        let a = &sqrt(2) - &Number::rational(BigRational::new(141421356.into(), 100000000.into()));
        assert_eq!(a.signum(), Ordering::Greater);
        assert_eq!((-&a).signum(), Ordering::Less);
        assert_eq!(Number::zero().signum(), Ordering::Equal);
    }

    #[test]
    fn exact_sign_beyond_f64() {
        // (number, sign): 10^320 overflows f64, and so does its product with √2.
        let big = Number::rational(BigRational::from_integer(BigInt::from(10).pow(320)));
        let cases = [
            (big.clone(), Ordering::Greater),
            (-&big, Ordering::Less),
            (&big * &Number::ratio(1, 3), Ordering::Greater),
            (&(&big * &sqrt(2)) - &big, Ordering::Greater),
            (&big - &(&big * &sqrt(2)), Ordering::Less),
            (&(&big * &sqrt(3)) - &(&big * &sqrt(2)), Ordering::Greater),
        ];
        for (n, want) in cases {
            assert_eq!(n.signum(), want, "{n}");
        }
    }

    #[test]
    fn refuses_huge_radicands_and_negatives() {
        assert!(Number::sqrt_of(&BigRational::from_integer(BigInt::from(-2))).is_none());
        assert!(Number::sqrt_of(&BigRational::from_integer(BigInt::from(1_000_003))).is_none());
    }
}
