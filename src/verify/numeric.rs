//! Evaluation for the numeric checks: an expression at sampled values in f64 where that is
//! accurate, else in double-double ([`super::rounding`]); and the relative difference an entry
//! is judged by, with the allowance the rounding bounds give it.

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;

use super::rounding::eval_bounded;

pub(super) use super::rounding::U;

/// The value of an expression at sampled values, in f64 where that is accurate, else in
/// double-double ([`eval_bounded`]): f64 is kept when the sum of the magnitudes of the terms is
/// within 16 times the value (or 1), so that cancellation cannot cost more than a few ulps per
/// operation.
pub(crate) fn eval_accurately(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> f64 {
    let (v, mag) = with_magnitude(e, value);
    if v.is_finite() && mag <= 16.0 * v.abs().max(1.0) {
        v
    } else {
        eval_bounded(e, value).value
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

/// The verdict on one entry: its relative difference ([`relative_error`]) and what it is allowed,
/// [`TOLERANCE`] plus twice the two rounding bounds relative to the same denominator, so that
/// the check follows the conditioning of both evaluations; a NaN difference is infinite.
///
/// [`TOLERANCE`]: super::report::TOLERANCE
pub(crate) fn judge(
    exact: f64,
    exact_bound: f64,
    numeric: f64,
    numeric_bound: f64,
    scale: f64,
) -> (f64, f64) {
    let denominator = numeric.abs().max(1e-3 * scale).max(f64::MIN_POSITIVE);
    let error = relative_error(exact, numeric, scale);
    let bounds = [exact_bound, numeric_bound]
        .iter()
        .filter(|b| b.is_finite())
        .sum::<f64>();
    (error, super::report::TOLERANCE + 2.0 * bounds / denominator)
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
