//! Exact numbers: rationals extended by square roots of integers, the field the sines and
//! cosines of multiples of 15° live in (√2, √3, √6), closed under + − × ÷.
//!
//! A number is a sum `Σ q_k √k` over square-free radicands `k` (k = 1 is the rational part),
//! kept sorted by radicand with no zero coefficient, so equal numbers are identical.
//!
//! Every radicand is at most [`MAX_RADICAND`] and every coefficient at most [`MAX_BITS`] bits, so
//! no machine integer here can overflow (the product of two radicands is below 10¹²). An
//! operation whose result would break a limit gives a number that is *out of range*: it carries
//! no value, every later operation keeps it out of range, and [`Number::check`] reports which
//! limit was passed, so the caller refuses the input instead of computing with a wrong value.

use std::cmp::Ordering;
use std::fmt;

use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// The largest radicand kept exact; a larger one (after square factors are taken out) is refused,
/// also when it comes from a product (√999983·√999979).
pub(crate) const MAX_RADICAND: u64 = 1_000_000;

/// The most bits the numerator and the denominator of a coefficient may hold together (about
/// 4,900 decimal digits): `((2^32)^32)^32` is refused instead of computed.
pub(crate) const MAX_BITS: u64 = 16_384;

/// Which limit an out-of-range number passed.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub(crate) enum OutOfRange {
    /// A square-free radicand above [`MAX_RADICAND`].
    Radicand,
    /// A coefficient of more than [`MAX_BITS`] bits.
    Bits,
}

impl fmt::Display for OutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OutOfRange::Radicand => write!(
                f,
                "a square root whose square-free part exceeds {MAX_RADICAND} (the radicand limit; products of square roots count too)"
            ),
            OutOfRange::Bits => write!(
                f,
                "a number of more than {MAX_BITS} bits (the size limit of exact numbers)"
            ),
        }
    }
}

/// An exact number `Σ q_k √k`, or a number out of range (see the module doc).
///
/// Equality is the derived one; the order and the hash are written out (below) to be quick on
/// small coefficients, and are the derived ones' in effect: the order is the same, and equal
/// numbers hash equally.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct Number {
    /// (square-free radicand, non-zero rational coefficient), sorted by radicand.
    terms: Vec<(u64, BigRational)>,
    /// Set when a limit was passed; `terms` is then empty.
    over: Option<OutOfRange>,
}

impl Number {
    pub(crate) fn zero() -> Self {
        Number {
            terms: Vec::new(),
            over: None,
        }
    }

    /// A number that passed a limit.
    pub(crate) fn out_of_range(why: OutOfRange) -> Self {
        Number {
            terms: Vec::new(),
            over: Some(why),
        }
    }

    /// `Err` with the limit passed when the number is out of range.
    pub(crate) fn check(&self) -> Result<(), OutOfRange> {
        match self.over {
            Some(why) => Err(why),
            None => Ok(()),
        }
    }

    /// Whether a limit was passed.
    pub(crate) fn is_out_of_range(&self) -> bool {
        self.over.is_some()
    }

    /// The number of bits of the largest coefficient (numerator and denominator together).
    pub(crate) fn bits(&self) -> u64 {
        self.terms
            .iter()
            .map(|(_, q)| q.numer().bits() + q.denom().bits())
            .max()
            .unwrap_or(0)
    }

    /// The number itself, or out of range if a coefficient is too large.
    fn bounded(self) -> Number {
        if self.over.is_none() && self.bits() > MAX_BITS {
            Number::out_of_range(OutOfRange::Bits)
        } else {
            self
        }
    }

    pub(crate) fn one() -> Self {
        Number::from_int(1)
    }

    pub(crate) fn from_int(n: i64) -> Self {
        Number::rational(BigRational::from_integer(BigInt::from(n)))
    }

    pub(crate) fn rational(q: BigRational) -> Self {
        if q.is_zero() {
            Number::zero()
        } else {
            Number {
                terms: vec![(1, q)],
                over: None,
            }
            .bounded()
        }
    }

    pub(crate) fn ratio(n: i64, d: i64) -> Self {
        Number::rational(BigRational::new(BigInt::from(n), BigInt::from(d)))
    }

    /// `√q` for a non-negative rational, with square factors taken out: √(p/q) = √(pq)/q.
    /// `None` when q is negative or the remaining radicand exceeds [`MAX_RADICAND`].
    pub(crate) fn sqrt_of(q: &BigRational) -> Option<Self> {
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
        Some(
            Number {
                terms: vec![(radicand, coeff)],
                over: None,
            }
            .bounded(),
        )
    }

    /// Zero (an out-of-range number is not zero).
    pub(crate) fn is_zero(&self) -> bool {
        self.terms.is_empty() && self.over.is_none()
    }

    pub(crate) fn is_one(&self) -> bool {
        self.terms.len() == 1 && self.terms[0].0 == 1 && self.terms[0].1.is_one()
    }

    /// The rational value, if the number has no surd part.
    pub(crate) fn as_rational(&self) -> Option<BigRational> {
        if self.over.is_some() {
            return None;
        }
        match self.terms.as_slice() {
            [] => Some(BigRational::zero()),
            [(1, q)] => Some(q.clone()),
            _ => None,
        }
    }

    /// The value as a machine integer, if it is one.
    pub(crate) fn as_i64(&self) -> Option<i64> {
        let q = self.as_rational()?;
        if q.is_integer() {
            q.to_integer().to_i64()
        } else {
            None
        }
    }

    /// Whether the printed form starts with a minus sign (the sign of the first term).
    pub(crate) fn looks_negative(&self) -> bool {
        self.terms.first().is_some_and(|(_, q)| q.is_negative())
    }

    /// The parts `q_k √k` each as a number of its own, rational part first: a number with
    /// several parts is a sum, and printers write it as one.
    pub(crate) fn parts(&self) -> Vec<Number> {
        self.terms
            .iter()
            .map(|t| Number {
                terms: vec![t.clone()],
                over: self.over,
            })
            .collect()
    }

    /// Radicand/coefficient pairs, rational part first.
    pub(crate) fn terms(&self) -> &[(u64, BigRational)] {
        &self.terms
    }

    /// The value in floating point (NaN when out of range).
    pub(crate) fn to_f64(&self) -> f64 {
        if self.over.is_some() {
            return f64::NAN;
        }
        self.terms
            .iter()
            .map(|(k, q)| q.to_f64().unwrap_or(f64::NAN) * (*k as f64).sqrt())
            .fold(0.0, |a, b| a + b) // not `sum`, which starts at −0.0
    }

    /// Exact sign: the sign of Σ q_k √k, for numbers of any size. f64 decides when it can
    /// (finite values, no cancellation); otherwise one radical is split off and squares are
    /// compared exactly. An out-of-range number has no sign: `Equal`, and callers check first.
    pub(crate) fn signum(&self) -> Ordering {
        if self.terms.is_empty() {
            return Ordering::Equal;
        }
        if let [(1, q)] = self.terms.as_slice() {
            return q.numer().sign().cmp(&num_bigint::Sign::NoSign);
        }
        // A non-zero element of the field is never 0; f64 decides unless cancellation hides it
        // or a coefficient is beyond its range.
        let parts: Vec<f64> = self
            .terms
            .iter()
            .map(|(k, q)| q.to_f64().unwrap_or(f64::NAN) * (*k as f64).sqrt())
            .collect();
        let v: f64 = parts.iter().fold(0.0, |a, b| a + b);
        let scale: f64 = parts.iter().map(|x| x.abs()).sum();
        if v.is_finite() && scale.is_finite() && scale > 0.0 && v.abs() > scale * 1e-9 {
            return if v > 0.0 {
                Ordering::Greater
            } else {
                Ordering::Less
            };
        }
        let big: Vec<(BigUint, BigRational)> = self
            .terms
            .iter()
            .map(|(k, q)| (BigUint::from(*k), q.clone()))
            .collect();
        exact_sign(&big)
    }

    /// The multiplicative inverse, by multiplying with conjugates until the denominator is
    /// rational (with radicands of any size on the way, so that only the result is held to
    /// the limits). `None` for zero; out of range for an out-of-range number.
    pub(crate) fn inverse(&self) -> Option<Number> {
        if self.is_zero() {
            return None;
        }
        if self.over.is_some() {
            return Some(self.clone());
        }
        let one = vec![(BigUint::one(), BigRational::one())];
        let mut num = one;
        let mut den: Vec<(BigUint, BigRational)> = self
            .terms
            .iter()
            .map(|(k, q)| (BigUint::from(*k), q.clone()))
            .collect();
        while let Some((k, _)) = den.iter().find(|(k, _)| !k.is_one()) {
            let p = BigUint::from(smallest_prime_factor_big(k));
            let conj: Vec<(BigUint, BigRational)> = den
                .iter()
                .map(|(k, q)| (k.clone(), if (k % &p).is_zero() { -q } else { q.clone() }))
                .collect();
            num = big_mul(&num, &conj);
            den = big_mul(&den, &conj);
            if num
                .iter()
                .chain(&den)
                .any(|(_, q)| q.numer().bits() + q.denom().bits() > 4 * MAX_BITS)
            {
                return Some(Number::out_of_range(OutOfRange::Bits));
            }
        }
        let d = match den.as_slice() {
            [(_, q)] => q.recip(),
            _ => return None, // unreachable: a non-zero number has a non-zero norm
        };
        let mut terms = Vec::with_capacity(num.len());
        for (k, q) in num {
            match k.to_u64() {
                Some(k) if k <= MAX_RADICAND => terms.push((k, q * &d)),
                _ => return Some(Number::out_of_range(OutOfRange::Radicand)),
            }
        }
        Some(Number::from_map(terms))
    }

    pub(crate) fn scale(&self, q: &BigRational) -> Number {
        if q.is_zero() && self.over.is_none() {
            return Number::zero();
        }
        if q.is_one() || self.over.is_some() {
            return self.clone();
        }
        Number {
            terms: self.terms.iter().map(|(k, c)| (*k, q_mul(c, q))).collect(),
            over: None,
        }
        .bounded()
    }

    /// `self^n` for a non-negative integer power; out of range, without the work, when the
    /// result would pass [`MAX_BITS`].
    pub(crate) fn pow(&self, n: u32) -> Number {
        if n >= 2 && self.bits().saturating_sub(2).saturating_mul(u64::from(n)) > MAX_BITS {
            return Number::out_of_range(OutOfRange::Bits);
        }
        // By squaring: about 2·log₂ n products instead of n. Each factor formed is a power
        // self^k with k ≤ n, which the repeated products formed too: as with them, the result
        // is out of range when a power formed on the way is.
        let mut out = Number::one();
        let mut base = self.clone();
        let mut e = n;
        while e > 0 {
            if e & 1 == 1 {
                out = &out * &base;
                if out.over.is_some() {
                    break;
                }
            }
            e >>= 1;
            if e > 0 {
                base = &base * &base;
                if base.over.is_some() {
                    return base;
                }
            }
        }
        out
    }

    fn from_map(mut terms: Vec<(u64, BigRational)>) -> Number {
        terms.sort_by_key(|(k, _)| *k);
        let mut out: Vec<(u64, BigRational)> = Vec::with_capacity(terms.len());
        for (k, q) in terms {
            match out.last_mut() {
                Some((lk, lq)) if *lk == k => *lq = q_add(lq, &q),
                _ => out.push((k, q)),
            }
        }
        out.retain(|(_, q)| !q.is_zero());
        // Products may form radicands up to 10¹² that cancel in the sum; what is left must be
        // within the limit.
        if out.iter().any(|(k, _)| *k > MAX_RADICAND) {
            return Number::out_of_range(OutOfRange::Radicand);
        }
        Number {
            terms: out,
            over: None,
        }
        .bounded()
    }
}

/// A rational's numerator and denominator as machine integers, when both fit in 62 bits (so
/// that sums and products of two of them fit in an `i128`).
fn small(q: &BigRational) -> Option<(i64, i64)> {
    const LIMIT: u64 = 62;
    if q.numer().bits() > LIMIT || q.denom().bits() > LIMIT {
        return None;
    }
    Some((q.numer().to_i64()?, q.denom().to_i64()?))
}

/// n/d in lowest terms (d > 0), as `BigRational::new` would give it, from machine integers.
fn reduced(n: i128, d: i128) -> BigRational {
    let g = n.gcd(&d);
    BigRational::new_raw(BigInt::from(n / g), BigInt::from(d / g))
}

/// a·b: in machine integers when both are small (most coefficients are), else as BigRational
/// multiplies; the same value in the same lowest terms either way.
fn q_mul(a: &BigRational, b: &BigRational) -> BigRational {
    match (small(a), small(b)) {
        (Some((an, ad)), Some((bn, bd))) => reduced(
            i128::from(an) * i128::from(bn),
            i128::from(ad) * i128::from(bd),
        ),
        _ => a * b,
    }
}

/// a + b, as [`q_mul`].
fn q_add(a: &BigRational, b: &BigRational) -> BigRational {
    match (small(a), small(b)) {
        (Some((an, ad)), Some((bn, bd))) => reduced(
            i128::from(an) * i128::from(bd) + i128::from(bn) * i128::from(ad),
            i128::from(ad) * i128::from(bd),
        ),
        _ => a + b,
    }
}

impl Ord for Number {
    /// The derived order: the terms compared in turn, radicand then coefficient (by value),
    /// a prefix first; then the limit passed.
    fn cmp(&self, o: &Self) -> Ordering {
        for ((ka, qa), (kb, qb)) in self.terms.iter().zip(&o.terms) {
            let by = ka.cmp(kb).then_with(|| q_cmp(qa, qb));
            if by != Ordering::Equal {
                return by;
            }
        }
        (self.terms.len().cmp(&o.terms.len())).then_with(|| self.over.cmp(&o.over))
    }
}

impl PartialOrd for Number {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl std::hash::Hash for Number {
    /// Each coefficient by [`hash_rational`].
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        self.terms.len().hash(h);
        for (k, q) in &self.terms {
            k.hash(h);
            hash_rational(q, h);
        }
        self.over.hash(h);
    }
}

/// A rational hashed by its numerator and denominator. A `BigRational` is kept in lowest
/// terms with a positive denominator, so equal values have equal parts; its own hash expands
/// the fraction by repeated division (to hash unreduced values alike), and every monomial is
/// hashed, its coefficient and its constant angles, so that division was much of a product's
/// time.
pub(crate) fn hash_rational<H: std::hash::Hasher>(q: &BigRational, h: &mut H) {
    use std::hash::Hash;
    q.numer().hash(h);
    q.denom().hash(h);
}

/// a against b by value, in machine integers when both are small.
fn q_cmp(a: &BigRational, b: &BigRational) -> Ordering {
    match (small(a), small(b)) {
        (Some((an, ad)), Some((bn, bd))) => {
            (i128::from(an) * i128::from(bd)).cmp(&(i128::from(bn) * i128::from(ad)))
        }
        _ => a.cmp(b),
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

/// The sign of Σ q_k √k with radicands of any size (square-free, with prime factors at most
/// [`MAX_RADICAND`]): with p a prime of some radicand, self = a + b·√p where a and b have no
/// radical divisible by p; the sign follows from the signs of a, b and a² − p·b², each with
/// fewer primes, so the recursion ends.
fn exact_sign(terms: &[(BigUint, BigRational)]) -> Ordering {
    let Some((k, _)) = terms.iter().find(|(k, _)| !k.is_one()) else {
        let total: BigRational = terms.iter().map(|(_, q)| q.clone()).sum();
        return total.numer().sign().cmp(&num_bigint::Sign::NoSign);
    };
    let p = BigUint::from(smallest_prime_factor_big(k));
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for (k, q) in terms {
        if (k % &p).is_zero() {
            b.push((k / &p, q.clone()));
        } else {
            a.push((k.clone(), q.clone()));
        }
    }
    let (sa, sb) = (exact_sign(&a), exact_sign(&b));
    if sa == sb || sb == Ordering::Equal {
        return sa;
    }
    if sa == Ordering::Equal {
        return sb;
    }
    let mut diff = big_mul(&a, &a);
    let pq = BigRational::from_integer(BigInt::from(p));
    for (k, q) in big_mul(&b, &b) {
        diff.push((k, -(q * &pq)));
    }
    match exact_sign(&big_collect(diff)) {
        Ordering::Greater => sa,
        Ordering::Less => sb,
        Ordering::Equal => Ordering::Equal,
    }
}

fn big_mul(
    x: &[(BigUint, BigRational)],
    y: &[(BigUint, BigRational)],
) -> Vec<(BigUint, BigRational)> {
    let mut out = Vec::with_capacity(x.len() * y.len());
    for (a, p) in x {
        for (b, q) in y {
            let g = a.gcd(b);
            let k = (a / &g) * (b / &g);
            out.push((k, p * q * BigRational::from_integer(BigInt::from(g))));
        }
    }
    big_collect(out)
}

fn big_collect(mut terms: Vec<(BigUint, BigRational)>) -> Vec<(BigUint, BigRational)> {
    terms.sort_by(|a, b| a.0.cmp(&b.0));
    let mut out: Vec<(BigUint, BigRational)> = Vec::with_capacity(terms.len());
    for (k, q) in terms {
        match out.last_mut() {
            Some((lk, lq)) if *lk == k => *lq += q,
            _ => out.push((k, q)),
        }
    }
    out.retain(|(_, q)| !q.is_zero());
    out
}

/// The smallest prime factor of a radicand > 1 whose prime factors are all at most
/// [`MAX_RADICAND`] (every radicand is a product of such primes).
fn smallest_prime_factor_big(n: &BigUint) -> u64 {
    let mut p: u64 = 2;
    while p <= MAX_RADICAND {
        if (n % p).is_zero() {
            return p;
        }
        p += if p == 2 { 1 } else { 2 };
    }
    // Not reached for radicands built from numbers within the limits; any factor will do.
    n.to_u64().unwrap_or(2)
}

impl std::ops::Add for &Number {
    type Output = Number;
    fn add(self, o: &Number) -> Number {
        if let Some(why) = self.over.or(o.over) {
            return Number::out_of_range(why);
        }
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
            over: self.over,
        }
    }
}

impl std::ops::Mul for &Number {
    type Output = Number;
    fn mul(self, o: &Number) -> Number {
        if let Some(why) = self.over.or(o.over) {
            return Number::out_of_range(why);
        }
        if self.terms.len() == 1 && self.terms[0].0 == 1 {
            return o.scale(&self.terms[0].1);
        }
        if o.terms.len() == 1 && o.terms[0].0 == 1 {
            return self.scale(&o.terms[0].1);
        }
        let mut t = Vec::with_capacity(self.terms.len() * o.terms.len());
        for (a, p) in &self.terms {
            for (b, q) in &o.terms {
                // √a·√b = g·√(a/g · b/g) with g = gcd(a, b); both square-free and at most
                // MAX_RADICAND, so the product is below 10¹² and cannot overflow; `from_map`
                // refuses what stays above the limit.
                let g = a.gcd(b);
                let k = (a / g) * (b / g);
                let c = q_mul(&q_mul(p, q), &BigRational::from_integer(BigInt::from(g)));
                t.push((k, c));
            }
        }
        Number::from_map(t)
    }
}

impl fmt::Display for Number {
    /// Plain text in SymPy syntax, e.g. `sqrt(3)/2`, `-1/2`, `sqrt(6)/4 + sqrt(2)/4`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.over.is_some() {
            return write!(f, "nan");
        }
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

    fn big(digits: &str) -> Number {
        Number::rational(BigRational::from_integer(digits.parse().unwrap()))
    }

    #[test]
    fn products_of_roots_stay_within_the_radicand_limit() {
        // Before: the u64 product wrapped and printed sqrt(13135968631852328795).
        let four = [999_983, 999_979, 999_961, 999_959]
            .iter()
            .fold(Number::one(), |acc, k| &acc * &sqrt(*k));
        assert_eq!(four.check(), Err(OutOfRange::Radicand));
        let cases: &[(Number, Result<&str, OutOfRange>)] = &[
            (&sqrt(999_983) * &sqrt(999_983), Ok("999983")),
            (&sqrt(999_983) * &sqrt(2), Err(OutOfRange::Radicand)),
            (&sqrt(999_983) * &sqrt(999_979), Err(OutOfRange::Radicand)),
            // Cross terms √(pq) cancel: (√p + √q)(√p − √q) = p − q.
            (
                &(&sqrt(999_983) + &sqrt(999_979)) * &(&sqrt(999_983) - &sqrt(999_979)),
                Ok("4"),
            ),
            (&four + &Number::one(), Err(OutOfRange::Radicand)),
            (&four * &Number::zero(), Err(OutOfRange::Radicand)),
            (-&four, Err(OutOfRange::Radicand)),
            (
                (&sqrt(999_983) + &sqrt(999_979)).inverse().unwrap(),
                Ok("-sqrt(999979)/4 + sqrt(999983)/4"),
            ),
            (
                (&(&Number::one() + &sqrt(999_983)) + &sqrt(999_979))
                    .inverse()
                    .unwrap(),
                Err(OutOfRange::Radicand),
            ),
        ];
        for (i, (got, want)) in cases.iter().enumerate() {
            match want {
                Ok(text) => assert_eq!(got.to_string(), *text, "case {i}"),
                Err(why) => assert_eq!(got.check(), Err(*why), "case {i}"),
            }
        }
        assert!(!four.is_zero() && four.as_rational().is_none() && four.to_f64().is_nan());
    }

    /// Powers by squaring are the repeated products, and out of range exactly when one of the
    /// powers on the way is.
    #[test]
    fn powers_are_the_repeated_products() {
        let bases = [
            Number::ratio(-3, 7),
            &Number::ratio(1, 2) + &sqrt(3),
            &(&sqrt(2) - &sqrt(6)) + &Number::ratio(5, 4),
            // (√p + √q)² holds √(pq), beyond the radicand limit; its odd powers do not.
            &sqrt(999_983) + &sqrt(999_979),
        ];
        for (i, x) in bases.iter().enumerate() {
            let mut product = Number::one();
            for n in 0..=13u32 {
                let by_squares = x.pow(n);
                if i == 3 && n >= 2 {
                    assert_eq!(by_squares.check(), Err(OutOfRange::Radicand), "{i}^{n}");
                } else {
                    assert_eq!(by_squares, product, "base {i} to the {n}");
                }
                product = &product * x;
            }
        }
    }

    #[test]
    fn number_sizes_are_bounded() {
        let two32 = Number::from_int(2).pow(32);
        let cases: &[(Number, bool)] = &[
            (two32.pow(32), true),          // 2^1024
            (two32.pow(32).pow(32), false), // 2^32768: refused before the work
            (two32.pow(32).pow(32).pow(32).pow(32), false),
            (big("10").pow(320), true), // 1e40^8
            (&big("10").pow(4000) * &big("10").pow(4000), false),
        ];
        for (i, (n, ok)) in cases.iter().enumerate() {
            assert_eq!(n.check().is_ok(), *ok, "case {i}: {} bits", n.bits());
        }
        assert_eq!(two32.pow(32).pow(32).check(), Err(OutOfRange::Bits));
    }

    #[test]
    fn signs_of_huge_values_are_exact() {
        // Beyond the f64 range (1e40^8 = 1e320): signum used to panic here.
        let e320 = big("10").pow(320);
        let tiny = Number::rational(BigRational::new(1.into(), BigInt::from(10).pow(320)));
        let approx_sqrt2 = Number::rational(BigRational::new(141421356.into(), 100000000.into()));
        let cases: &[(Number, Ordering)] = &[
            (e320.clone(), Ordering::Greater),
            (-&e320, Ordering::Less),
            (&e320 * &sqrt(2), Ordering::Greater),
            (&(&e320 * &sqrt(2)) - &(&e320 * &sqrt(3)), Ordering::Less),
            (&(&e320 * &sqrt(3)) - &(&e320 * &sqrt(2)), Ordering::Greater),
            // Huge and under cancellation: 1e320·(√2 − 1.41421356) > 0.
            (&e320 * &(&sqrt(2) - &approx_sqrt2), Ordering::Greater),
            (&tiny * &(&sqrt(2) - &approx_sqrt2), Ordering::Greater),
            (&(&tiny * &sqrt(2)) - &(&e320 * &sqrt(3)), Ordering::Less),
            (
                &(&e320 * &sqrt(6)) - &(&(&e320 * &sqrt(2)) * &sqrt(3)),
                Ordering::Equal,
            ),
            // √2 + √3 − √5 − √(10/3)…: several radicals, one of them huge.
            (
                &(&(&sqrt(2) + &sqrt(3)) - &sqrt(5)) + &(&e320 * &sqrt(7)),
                Ordering::Greater,
            ),
        ];
        for (i, (n, want)) in cases.iter().enumerate() {
            assert_eq!(n.signum(), *want, "case {i}: {n}");
        }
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
    fn machine_integer_paths_agree_with_bigrational() {
        // Values about the 62-bit limit of `small`, of both signs, and zero: each pair's
        // product, sum and order as BigRational gives them, in the same lowest terms.
        let near = |e: u32, d: i64| BigInt::from(2).pow(e) + BigInt::from(d);
        let mut values = vec![BigRational::zero(), BigRational::one()];
        for (n, d) in [
            (near(62, -1), BigInt::from(3)),
            (near(62, 0), BigInt::from(1)),
            (near(61, 7), near(62, -1)),
            (BigInt::from(6), BigInt::from(4)),
            (BigInt::from(-15), BigInt::from(2)),
            (near(63, -1), BigInt::from(5)),
            (near(100, 3), near(62, -3)),
        ] {
            values.push(BigRational::new(n.clone(), d.clone()));
            values.push(-BigRational::new(n, d));
        }
        for a in &values {
            for b in &values {
                let (p, s) = (q_mul(a, b), q_add(a, b));
                assert_eq!(p, a * b, "{a} * {b}");
                assert_eq!(s, a + b, "{a} + {b}");
                for q in [&p, &s] {
                    let want = BigRational::new(q.numer().clone(), q.denom().clone());
                    assert_eq!((q.numer(), q.denom()), (want.numer(), want.denom()));
                }
                assert_eq!(q_cmp(a, b), a.cmp(b), "{a} against {b}");
            }
        }
    }

    #[test]
    fn order_and_hash_are_the_derived_ones_in_effect() {
        use std::hash::{BuildHasher, BuildHasherDefault};
        let hash = |n: &Number| BuildHasherDefault::<rustc_hash::FxHasher>::default().hash_one(n);
        // Equal numbers made in different ways hash equally.
        let equal = [
            (Number::ratio(2, 4), Number::ratio(1, 2)),
            (&sqrt(2) * &sqrt(2), Number::from_int(2)),
            (
                &sqrt(6) * &Number::ratio(3, 9),
                &(&sqrt(2) * &sqrt(3)) * &Number::ratio(1, 3),
            ),
        ];
        for (a, b) in &equal {
            assert_eq!(a, b);
            assert_eq!(hash(a), hash(b), "{a}");
        }
        // The order: terms in turn (radicand, then coefficient by value), a prefix first,
        // then the limit passed, as the derived order compared them.
        let reference = |a: &Number, b: &Number| {
            let key = |n: &Number| (n.terms.clone(), n.over);
            key(a).cmp(&key(b))
        };
        let numbers = [
            Number::zero(),
            Number::one(),
            Number::ratio(-1, 2),
            Number::ratio(1, 3),
            sqrt(2),
            -&sqrt(2),
            &sqrt(2) + &Number::one(),
            &sqrt(3) + &Number::ratio(-7, 5),
            &sqrt(2) + &sqrt(3),
            big("123456789012345678901234567890"),
            Number::out_of_range(OutOfRange::Bits),
            Number::out_of_range(OutOfRange::Radicand),
        ];
        for a in &numbers {
            for b in &numbers {
                assert_eq!(a.cmp(b), reference(a, b), "{a} against {b}");
                assert_eq!(a.partial_cmp(b), Some(reference(a, b)));
            }
        }
    }

    #[test]
    fn refuses_huge_radicands_and_negatives() {
        assert!(Number::sqrt_of(&BigRational::from_integer(BigInt::from(-2))).is_none());
        assert!(Number::sqrt_of(&BigRational::from_integer(BigInt::from(1_000_003))).is_none());
    }
}
