//! Numbers as pages and JSON write them, and as a person writes them: no padded zeros
//! (`1.3`, not `1.300000`), no negative zero, and a rational that came from a decimal of the
//! problem written as that decimal (`0.4318`, not `2159/5000`).
//!
//! The book's rule for an exact rational that is not an integer ([`written_decimal`]): it is
//! written as a decimal when its denominator divides a power of ten *and has a factor 5*
//! (tenths, hundredths, fifths, twentieths: 0.4318, 0.0203, 0.8, 1.64), with at most
//! [`MAX_PLACES`] places; otherwise as a fraction. So halves, quarters and eighths stay
//! fractions (½ from cos 60°, ¾), as the notes write them in symbolic matrices, while the
//! lengths and coordinates that a problem gives as decimals are printed as given.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

/// The most decimal places a rational is written with as a decimal: the products of a
/// problem's decimals (a mass times a length squared, 17.4·0.3638² = 2.30290306) stay decimals.
pub(crate) const MAX_PLACES: u32 = 10;

/// A number in fixed precision, without a negative zero (zeros kept: for tables whose columns
/// line up; pages for reading use [`trimmed`]).
pub(crate) fn fixed(v: f64, places: usize) -> String {
    let s = format!("{v:.places$}");
    if s.starts_with('-') && s.chars().all(|c| matches!(c, '-' | '0' | '.')) {
        s[1..].to_string()
    } else {
        s
    }
}

/// A number rounded to `places` decimals as a person writes it: trailing zeros and a bare
/// decimal point dropped, no negative zero (`1.3`, `0`, `-0.5`, `2`, `0.120961`).
pub(crate) fn trimmed(v: f64, places: usize) -> String {
    let s = fixed(v, places);
    if !s.contains('.') {
        return s;
    }
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// The exact decimal of `q` in at most `max_places` places, if its denominator divides a power
/// of ten that small (`3/4` → `0.75`, `-1/8` → `-0.125`), else `None`.
pub(crate) fn exact_decimal(q: &BigRational, max_places: u32) -> Option<String> {
    let ten = BigInt::from(10);
    let places = (0..=max_places).find(|&p| (ten.pow(p) % q.denom()).is_zero())?;
    let scaled = q.numer() * (ten.pow(places) / q.denom());
    let digits = scaled.abs().to_string();
    let p = places as usize;
    let padded = if digits.len() <= p {
        format!("{}{digits}", "0".repeat(p + 1 - digits.len()))
    } else {
        digits
    };
    let (int, frac) = padded.split_at(padded.len() - p);
    let sign = if scaled.is_negative() { "-" } else { "" };
    Some(if frac.is_empty() {
        format!("{sign}{int}")
    } else {
        format!("{sign}{int}.{frac}")
    })
}

/// The book's rule (see the module): the decimal a non-integer rational is written as, if it
/// is one; `None` for an integer or a number written as a fraction.
pub(crate) fn written_decimal(q: &BigRational) -> Option<String> {
    if q.is_integer() || !(q.denom() % BigInt::from(5)).is_zero() {
        return None;
    }
    exact_decimal(q, MAX_PLACES)
}

/// Rounds for JSON: twelve decimals, so the output does not depend on the last bits.
pub(crate) fn round12(v: f64) -> f64 {
    let r = (v * 1e12).round() / 1e12;
    if r == 0.0 { 0.0 } else { r }
}

/// A value at figure precision: at most 3 decimals, trailing zeros dropped, a proper minus.
pub(crate) fn figure(v: f64) -> String {
    figure_at(v, 3)
}

/// A value at most `places` decimals, trailing zeros dropped, a proper minus.
pub(crate) fn figure_at(v: f64, places: usize) -> String {
    let s = format!("{v:.places$}");
    let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    match s.as_str() {
        "-0" | "" => "0".into(),
        _ => s.replacen('-', "−", 1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn trimmed_drops_padding() {
        let cases: &[(f64, usize, &str)] = &[
            (1.3, 6, "1.3"),
            (0.2, 6, "0.2"),
            (1.8, 6, "1.8"),
            (2.0, 6, "2"),
            (0.0, 6, "0"),
            (-0.0, 4, "0"),
            (-1e-9, 6, "0"),
            (-0.5, 3, "-0.5"),
            (1.446462048, 6, "1.446462"),
            (-0.1209607, 6, "-0.120961"),
            (100.0, 2, "100"),
            (10.50, 2, "10.5"),
            (0.05, 6, "0.05"),
            (53.130102, 4, "53.1301"),
            (45.0, 4, "45"),
            (7.0, 0, "7"),
        ];
        for &(v, places, want) in cases {
            assert_eq!(trimmed(v, places), want, "{v} at {places}");
        }
    }

    #[test]
    fn fixed_keeps_places_without_negative_zero() {
        let cases: &[(f64, usize, &str)] =
            &[(1.3, 3, "1.300"), (-0.0001, 3, "0.000"), (-1.26, 1, "-1.3")];
        for &(v, places, want) in cases {
            assert_eq!(fixed(v, places), want, "{v} at {places}");
        }
    }

    #[test]
    fn decimals_by_the_rule() {
        // (numerator, denominator, the exact decimal in ten places, the book's rule)
        let cases: &[(i64, i64, Option<&str>, Option<&str>)] = &[
            (2159, 5000, Some("0.4318"), Some("0.4318")),
            (203, 10000, Some("0.0203"), Some("0.0203")),
            (3001, 20000, Some("0.15005"), Some("0.15005")),
            (-4, 5, Some("-0.8"), Some("-0.8")),
            (41, 25, Some("1.64"), Some("1.64")),
            (1, 2, Some("0.5"), None),
            (3, 4, Some("0.75"), None),
            (-1, 8, Some("-0.125"), None),
            (1, 3, None, None),
            (1, 3_200_000, Some("0.0000003125"), Some("0.0000003125")),
            (1, 1_000_000, Some("0.000001"), Some("0.000001")),
            (1, 10_000_000, Some("0.0000001"), Some("0.0000001")),
            (1, 100_000_000_000, None, None),
            (
                42_774_911,
                31_250_000,
                Some("1.368797152"),
                Some("1.368797152"),
            ),
            (7, 1, Some("7"), None),
            (-12, 5, Some("-2.4"), Some("-2.4")),
        ];
        for &(n, d, exact, rule) in cases {
            assert_eq!(
                exact_decimal(&q(n, d), MAX_PLACES).as_deref(),
                exact,
                "{n}/{d}"
            );
            assert_eq!(written_decimal(&q(n, d)).as_deref(), rule, "{n}/{d}");
        }
    }

    #[test]
    fn round12_has_no_negative_zero() {
        assert_eq!(round12(-1e-14).to_bits(), 0f64.to_bits());
        assert_eq!(round12(0.1 + 0.2), 0.3);
    }
}
