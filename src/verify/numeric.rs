//! Evaluation for the numeric checks: an expression at sampled values in f64 where that is
//! accurate, else exactly; and the relative difference an entry is judged by.

use num_rational::BigRational;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::symbol::Symbol;

/// The unit roundoff of f64.
pub(super) const U: f64 = f64::EPSILON / 2.0;

/// The value of an expression at sampled values, evaluated exactly: each sample, cosine and
/// sine is rounded once to f64 (angle sums are added exactly first), then the arithmetic is
/// exact. Used where f64 evaluation cannot decide (cancellation in large canonical forms).
pub(crate) fn eval_exactly(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> f64 {
    number_at(e, value).map_or(f64::NAN, |n| n.to_f64())
}

/// The value of an expression at sampled values, in f64 where that is accurate, else exactly
/// ([`eval_exactly`]): f64 is kept when the sum of the magnitudes of the terms is within 16
/// times the value (or 1), so that cancellation cannot cost more than a few ulps per operation.
pub(crate) fn eval_accurately(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> f64 {
    let (v, mag) = with_magnitude(e, value);
    if v.is_finite() && mag <= 16.0 * v.abs().max(1.0) {
        v
    } else {
        eval_exactly(e, value)
    }
}

/// The value of an expression with every term taken positive: the scale of the rounding of
/// its f64 evaluation.
pub(crate) fn magnitude(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> f64 {
    with_magnitude(e, value).1
}

/// The f64 value and the value with every term taken positive (the scale of the rounding).
fn with_magnitude(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> (f64, f64) {
    match e {
        Expr::Num(n) => {
            let v = n.to_f64();
            (v, v.abs())
        }
        Expr::Param(s) => {
            let v = value(s);
            (v, v.abs())
        }
        Expr::Cos(_) | Expr::Sin(_) => {
            let v = e.eval(value);
            (v, 1.0)
        }
        Expr::Pow(b, k) => {
            let (v, m) = with_magnitude(b, value);
            (v.powi(*k), m.powi(*k).max(v.abs().powi(*k)))
        }
        Expr::Mul(xs) => xs.iter().fold((1.0, 1.0), |(v, m), x| {
            let (a, b) = with_magnitude(x, value);
            (v * a, m * b)
        }),
        Expr::Add(xs) => xs.iter().fold((0.0, 0.0), |(v, m), x| {
            let (a, b) = with_magnitude(x, value);
            (v + a, m + b)
        }),
    }
}

fn float(v: f64) -> Option<Number> {
    BigRational::from_float(v).map(Number::rational)
}

fn number_at(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> Option<Number> {
    Some(match e {
        Expr::Num(n) => n.clone(),
        Expr::Param(s) => float(value(s))?,
        Expr::Cos(f) => float(angle_at(f, value)?.cos())?,
        Expr::Sin(f) => float(angle_at(f, value)?.sin())?,
        Expr::Pow(b, k) => {
            let x = number_at(b, value)?;
            if *k >= 0 {
                x.pow(*k as u32)
            } else {
                x.inverse()?.pow(k.unsigned_abs())
            }
        }
        Expr::Mul(v) => {
            let mut p = Number::one();
            for x in v {
                p = &p * &number_at(x, value)?;
            }
            p
        }
        Expr::Add(v) => {
            let mut t = Number::zero();
            for x in v {
                t = &t + &number_at(x, value)?;
            }
            t
        }
    })
}

/// An angle at sampled values, summed with compensation (Neumaier), so that a sum of 500
/// angles is as accurate as its last rounding.
fn angle_at(f: &AngleForm, value: &dyn Fn(&Symbol) -> f64) -> Option<f64> {
    let (mut sum, mut comp) = (f.constant_part().eval(&|_| 0.0), 0.0f64);
    for (s, n) in f.terms() {
        let x = *n as f64 * value(s);
        let t = sum + x;
        comp += if sum.abs() >= x.abs() {
            (sum - t) + x
        } else {
            (x - t) + sum
        };
        sum = t;
    }
    let v = sum + comp;
    v.is_finite().then_some(v)
}

/// The relative difference of an entry: |exact − numeric| over the larger of |numeric| and a
/// floor (a thousandth of the quantity's scale), so that an entry that should vanish is held to
/// the noise of its neighbours; NaN counts as failure (infinite).
pub(crate) fn relative_error(exact: f64, numeric: f64, scale: f64) -> f64 {
    let d = (exact - numeric).abs() / numeric.abs().max(1e-3 * scale).max(f64::MIN_POSITIVE);
    if d.is_nan() { f64::INFINITY } else { d }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;
    use crate::verify::TOLERANCE;

    #[test]
    fn exact_evaluation_has_no_cancellation() {
        // cos(16t)² in powers of cos t has coefficients up to 2^30.
        let e = value("cos(16*t)^2 + sin(10*t)").unwrap();
        let expanded = Expr::from_poly(&e.expand().unwrap());
        for t in [0.3f64, 1.1, -2.9, 3.1] {
            let v = |_: &Symbol| t;
            let want = (16.0 * t).cos().powi(2) + (10.0 * t).sin();
            assert!(
                (eval_exactly(&expanded, &v) - want).abs() < 1e-13,
                "t = {t}"
            );
            assert!(
                (eval_accurately(&expanded, &v) - want).abs() < 1e-13,
                "t = {t}"
            );
            // A well-conditioned form stays in f64, to the bit.
            assert_eq!(eval_accurately(&e, &v), e.eval(&v));
        }
    }

    #[test]
    fn relative_errors_table() {
        // (exact, numeric, scale, passes at 1e-12)
        let cases = [
            (1.0, 1.0 + 1e-15, 1.0, true),
            (1e-20, 2e-20, 1.0, true), // below a thousandth of the scale: held to the noise floor
            (1e-20, 2e-20, 1e-20, false),
            (f64::NAN, 1.0, 1.0, false),
            (1.0, f64::INFINITY, 1.0, false),
            (0.0, 1e-17, 1.0, true),
            (0.0, 1e-9, 1.0, false),
        ];
        for (e, n, s, ok) in cases {
            assert_eq!(
                relative_error(e, n, s) <= TOLERANCE,
                ok,
                "{e} vs {n} at scale {s}"
            );
        }
    }
}
