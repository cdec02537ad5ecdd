//! Every derived result is checked twice: exactly (its canonical form equals the canonical form
//! of the product) and numerically, by computing the same quantity independently with nalgebra
//! from the numeric inputs at sampled values, to [`TOLERANCE`] relative.
//!
//! The numeric check scales with the evaluation's condition: the nalgebra chain carries a
//! running bound on its rounding error (norm-wise, linear in the chain's length), which is added
//! to the tolerance; and where the closed form evaluated in f64 disagrees (cancellation in
//! cos(10θ) written in powers of cos θ, or the rounding of a 500-term angle sum), it is
//! evaluated again exactly at the same sampled values ([`eval_exactly`]) before a verdict.
//! Values beyond the f64 range are refused ([`VerifyError::OutOfRange`]), not compared.

use nalgebra::{Matrix4, Rotation3, Translation3, Vector3};

use num_rational::BigRational;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::{Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Forward, Link};

/// The numeric tolerance, relative to the size of the quantity.
pub const TOLERANCE: f64 = 1e-12;
/// How many sampled configurations the numeric check uses.
pub const SAMPLES: usize = 24;

/// The record of a passed verification.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Verification {
    /// How many results were compared exactly, and how many canonical terms that took.
    pub exact_entries: usize,
    pub canonical_terms: usize,
    /// How many sampled configurations were compared numerically, and to what tolerance.
    pub numeric_samples: usize,
    pub tolerance: f64,
    /// How many printed expressions (SymPy text and LaTeX) were read back and proven equal to
    /// the results they show.
    pub printed: usize,
    /// The largest relative difference seen (not printed on pages: it varies by platform).
    #[serde(skip)]
    pub max_error: f64,
}

/// A failed check.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VerifyError {
    #[error(
        "exact check failed: entry ({row}, {col}) of the closed form does not expand to the product"
    )]
    Exact { row: usize, col: usize },
    #[error(
        "numeric check failed: entry ({row}, {col}) differs by {error:.3e} (relative) at sample {sample}"
    )]
    Numeric {
        row: usize,
        col: usize,
        sample: usize,
        error: f64,
    },
    #[error("the closed form is too large to expand for the exact check ({} terms)", .0.terms)]
    TooLarge(TooLarge),
    /// A printed expression is not the result it was printed from.
    #[error("printed {printer} text `{text}` is not the derived result: it {reason}")]
    Printed {
        printer: &'static str,
        text: String,
        reason: String,
    },
    /// A value does not fit in floating point (beyond ±1.8e308): bad input, exit 2.
    #[error(
        "a value is out of range for the numeric check: {what} at sample {sample} is beyond the range of floating point (±1.8e308)"
    )]
    OutOfRange { what: String, sample: usize },
}

/// The unit roundoff of f64.
const U: f64 = f64::EPSILON / 2.0;

/// The value of an expression at sampled values, evaluated exactly: each sample, cosine and
/// sine is rounded once to f64 (angle sums are added exactly first), then the arithmetic is
/// exact. Used where f64 evaluation cannot decide (cancellation in large canonical forms).
pub fn eval_exactly(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> f64 {
    number_at(e, value).map_or(f64::NAN, |n| n.to_f64())
}

/// The value of an expression at sampled values, in f64 where that is accurate, else exactly
/// ([`eval_exactly`]): f64 is kept when the sum of the magnitudes of the terms is within 16
/// times the value (or 1), so that cancellation cannot cost more than a few ulps per operation.
pub fn eval_accurately(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> f64 {
    let (v, mag) = with_magnitude(e, value);
    if v.is_finite() && mag <= 16.0 * v.abs().max(1.0) {
        v
    } else {
        eval_exactly(e, value)
    }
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

/// A bound on the rounding error of an angle evaluated in f64: a few units of roundoff of the
/// sum of the magnitudes of its parts, per part.
fn angle_error(f: &AngleForm, value: &dyn Fn(&Symbol) -> f64) -> f64 {
    let c = f.constant_part().eval(&|_| 0.0);
    let mut mag = c.abs();
    let mut error = if f.is_constant_free() {
        0.0
    } else {
        2.0 * U * mag
    };
    for (s, n) in f.terms() {
        let x = (*n as f64 * value(s)).abs();
        mag += x;
        if *n != 1 && *n != -1 {
            error += U * x;
        }
    }
    // One rounding per addition after the first part.
    let parts = f.terms().len() + usize::from(!f.is_constant_free());
    error + parts.saturating_sub(1) as f64 * U * mag
}

/// The chain's transform computed with nalgebra, with first-order bounds on the rounding error
/// of any rotation entry and of any position entry. The bounds are norm-wise (Frobenius) and
/// grow linearly with the chain's length: R′ = R·R_A adds the error of R_A and the product's
/// rounding; p′ = R·p_A + p adds the rotation error times |p_A| and the rounding.
pub fn numeric_chain_bounded(
    links: &[Link],
    convention: Convention,
    value: &dyn Fn(&Symbol) -> f64,
) -> (Matrix4<f64>, f64, f64) {
    let gamma = |k: f64| k * U / (1.0 - k * U);
    let mut t: Matrix4<f64> = Matrix4::identity();
    let (mut fr, mut fp) = (0.0f64, 0.0f64);
    for l in links {
        let a = numeric_link(l, convention, value);
        let arg = angle_error(&l.theta, value) + angle_error(&l.alpha, value);
        // A link's entries: products of two or three sines and cosines, times a or d.
        let ea_r = 8.0 * U + 2.0 * arg;
        let pa = (a[(0, 3)].powi(2) + a[(1, 3)].powi(2) + a[(2, 3)].powi(2)).sqrt();
        let ea_p = pa * (ea_r + 8.0 * U);
        let p = (t[(0, 3)].powi(2) + t[(1, 3)].powi(2) + t[(2, 3)].powi(2)).sqrt();
        fp += fr * pa + 3f64.sqrt() * ea_p + gamma(4.0) * (3.0 * pa + 2.0 * p);
        fr += 3.0 * ea_r + 3.0 * gamma(3.0);
        t *= a;
    }
    (t, fr, fp)
}

/// Deterministic pseudo-random numbers (SplitMix64), so that checks repeat exactly.
pub struct Sampler(u64);

impl Sampler {
    pub fn new(seed: u64) -> Sampler {
        Sampler(seed)
    }

    /// A uniform number in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * ((z >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// The exact check: each entry of `closed` expands to the same canonical form as `canonical`.
pub fn exact(
    closed: &Matrix<Expr>,
    canonical: &Matrix<Poly>,
) -> Result<(usize, usize), VerifyError> {
    let mut terms = 0;
    for i in 0..closed.rows() {
        for j in 0..closed.cols() {
            let p = closed.get(i, j).expand().map_err(VerifyError::TooLarge)?;
            // A number past its limits keeps no value: two of them must never compare equal.
            canonical
                .get(i, j)
                .check_numbers()
                .map_err(VerifyError::TooLarge)?;
            if &p != canonical.get(i, j) {
                return Err(VerifyError::Exact {
                    row: i + 1,
                    col: j + 1,
                });
            }
            terms += p.len();
        }
    }
    Ok((closed.rows() * closed.cols(), terms))
}

/// Values for every symbol: angles in [−π, π), lengths and other parameters in [0.5, 2).
pub fn sample_values(
    symbols: &[Symbol],
    angles: &[Symbol],
    rng: &mut Sampler,
) -> Vec<(Symbol, f64)> {
    symbols
        .iter()
        .map(|s| {
            let v = if s.name() == "pi" {
                std::f64::consts::PI
            } else if angles.contains(s) {
                rng.uniform(-std::f64::consts::PI, std::f64::consts::PI)
            } else {
                rng.uniform(0.5, 2.0)
            };
            (s.clone(), v)
        })
        .collect()
}

/// Looks a symbol up in sampled values.
pub fn lookup(values: &[(Symbol, f64)]) -> impl Fn(&Symbol) -> f64 + '_ {
    // A map, not a scan: long chains look up hundreds of symbols in every evaluation.
    let map: rustc_hash::FxHashMap<&Symbol, f64> = values.iter().map(|(s, v)| (s, *v)).collect();
    move |s: &Symbol| map.get(s).copied().unwrap_or(f64::NAN)
}

/// One link's transform computed numerically with nalgebra from its table row.
pub fn numeric_link(
    l: &Link,
    convention: Convention,
    value: &dyn Fn(&Symbol) -> f64,
) -> Matrix4<f64> {
    let (a, d) = (l.a.eval(value), l.d.eval(value));
    let (theta, alpha) = (l.theta.eval(value), l.alpha.eval(value));
    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), theta).to_homogeneous();
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), alpha).to_homogeneous();
    let tz = Translation3::new(0.0, 0.0, d).to_homogeneous();
    let tx = Translation3::new(a, 0.0, 0.0).to_homogeneous();
    match convention {
        Convention::Standard => rz * tz * tx * rx,
        Convention::Modified => rx * tx * rz * tz,
    }
}

/// The chain's transform computed numerically with nalgebra, link by link.
pub fn numeric_chain(chain: &Chain, value: &dyn Fn(&Symbol) -> f64) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    for l in &chain.links {
        t *= numeric_link(l, chain.convention, value);
    }
    t
}

/// Every symbol of a chain (sorted), and those that are angles (in α or θ).
pub fn chain_symbols(chain: &Chain) -> (Vec<Symbol>, Vec<Symbol>) {
    let mut symbols: Vec<Symbol> = Vec::new();
    let mut angles: Vec<Symbol> = Vec::new();
    for l in &chain.links {
        symbols.extend(l.a.symbols());
        symbols.extend(l.d.symbols());
        for f in [&l.alpha, &l.theta] {
            for (s, _) in f.terms() {
                symbols.push(s.clone());
                angles.push(s.clone());
            }
        }
    }
    symbols.sort();
    symbols.dedup();
    (symbols, angles)
}

/// The relative difference of an entry: |exact − numeric| over the larger of |numeric| and a
/// floor (a thousandth of the quantity's scale), so that an entry that should vanish is held to
/// the noise of its neighbours; NaN counts as failure (infinite).
pub fn relative_error(exact: f64, numeric: f64, scale: f64) -> f64 {
    let d = (exact - numeric).abs() / numeric.abs().max(1e-3 * scale).max(f64::MIN_POSITIVE);
    if d.is_nan() { f64::INFINITY } else { d }
}

/// The scale of each entry of a homogeneous transform: 1 for the rotation and the last row,
/// the chain's length (Σ|a| + |d| at the sample) for the position.
fn entry_scale(i: usize, j: usize, length: f64) -> f64 {
    if j == 3 && i < 3 { length } else { 1.0 }
}

/// The tolerance as a page states it: `$10^{-12}$`, or the grown tolerance rounded up to one
/// digit (`$3\times 10^{-11}$`).
pub fn tolerance_tex(t: f64) -> String {
    if t <= TOLERANCE {
        return "$10^{-12}$".into();
    }
    let e = t.log10().floor();
    let m = (t / 10f64.powf(e) - 1e-9).ceil();
    let (m, e) = if m >= 10.0 { (1.0, e + 1.0) } else { (m, e) };
    if m == 1.0 {
        format!("$10^{{{e}}}$")
    } else {
        format!("${m}\\times 10^{{{e}}}$")
    }
}

/// The tolerance an entry is held to: [`TOLERANCE`] relative, plus twice the rounding bound of
/// the evaluations relative to the entry's size (the denominator of [`relative_error`]).
pub fn allowed(numeric: f64, scale: f64, bound: f64) -> f64 {
    TOLERANCE + 2.0 * bound / numeric.abs().max(1e-3 * scale).max(f64::MIN_POSITIVE)
}

/// Compares ⁰T (exact, evaluated) with the nalgebra chain of the first `links` links at every
/// sample; returns the largest relative difference and the largest tolerance that was needed
/// beyond [`TOLERANCE`] (or [`TOLERANCE`]).
fn numeric_prefix(
    chain: &Chain,
    links: usize,
    closed: &Matrix<Expr>,
    seed: u64,
) -> Result<(f64, f64), VerifyError> {
    let (symbols, angles) = chain_symbols(chain);
    let mut rng = Sampler::new(seed);
    let mut max_error: f64 = 0.0;
    let mut tolerance = TOLERANCE;
    for sample in 0..SAMPLES {
        let values = sample_values(&symbols, &angles, &mut rng);
        let value = lookup(&values);
        let (num, fr, fp) = numeric_chain_bounded(&chain.links[..links], chain.convention, &value);
        let length: f64 = chain.links[..links]
            .iter()
            .map(|l| l.a.eval(&value).abs() + l.d.eval(&value).abs())
            .sum();
        let out_of_range = |what: String| VerifyError::OutOfRange { what, sample };
        if !length.is_finite() || num.iter().any(|x| !x.is_finite()) {
            return Err(out_of_range("the chain computed with nalgebra".into()));
        }
        for i in 0..4 {
            for j in 0..4 {
                let scale = entry_scale(i, j, length);
                let bound = if j == 3 && i < 3 { fp } else { fr };
                let allow = allowed(num[(i, j)], scale, bound);
                let mut exact = closed.get(i, j).eval(&value);
                let mut error = relative_error(exact, num[(i, j)], scale);
                if error > allow {
                    // f64 cannot decide: the closed form again, exactly at the same values.
                    exact = eval_exactly(closed.get(i, j), &value);
                    error = relative_error(exact, num[(i, j)], scale);
                }
                if !exact.is_finite() {
                    return Err(out_of_range(format!("entry ({}, {})", i + 1, j + 1)));
                }
                if error > allow {
                    return Err(VerifyError::Numeric {
                        row: i + 1,
                        col: j + 1,
                        sample,
                        error,
                    });
                }
                if error > TOLERANCE {
                    tolerance = tolerance.max(allow);
                }
                max_error = max_error.max(error);
            }
        }
    }
    Ok((max_error, tolerance))
}

/// Both checks of a chain's forward kinematics.
pub fn verify_forward(chain: &Chain, fwd: &Forward) -> Result<Verification, VerifyError> {
    let closed = fwd.transform();
    // Compared in the chain's angle basis, where the product is small (see kinematics::basis).
    let in_basis = closed.map(|e| fwd.basis.to_basis(e));
    let (exact_entries, canonical_terms) = exact(&in_basis, &fwd.canonical_basis)?;
    let (max_error, tolerance) =
        numeric_prefix(chain, chain.links.len(), closed, 0x6B69_6E65_6D61_7465)?;
    Ok(Verification {
        exact_entries,
        canonical_terms,
        numeric_samples: SAMPLES,
        printed: 0,
        tolerance,
        max_error,
    })
}

/// Both checks of the matrices a page shows besides ⁰T_n: each A_i in textbook form (exactly
/// against the expanded link matrix, numerically against nalgebra's link) and each partial
/// product ⁰T_i shown (in the basis, and against nalgebra's prefix product). Adds to `v`.
pub fn verify_shown(
    chain: &Chain,
    fwd: &Forward,
    partials: &[(usize, Matrix<Expr>)],
    v: &mut Verification,
) -> Result<(), VerifyError> {
    for (k, (a, link)) in fwd.links.iter().zip(&chain.links).enumerate() {
        let (entries, terms) = exact(
            a,
            &link
                .matrix(chain.convention)
                .expand()
                .map_err(VerifyError::TooLarge)?,
        )?;
        let one = Chain {
            convention: chain.convention,
            links: vec![link.clone()],
        };
        let (e, t) = numeric_prefix(&one, 1, a, 0x6C69_6E6B + k as u64)?;
        v.exact_entries += entries;
        v.canonical_terms += terms;
        v.max_error = v.max_error.max(e);
        v.tolerance = v.tolerance.max(t);
    }
    for (i, m) in partials {
        let in_basis = m.map(|e| fwd.basis.to_basis(e));
        let (entries, terms) = exact(&in_basis, &fwd.partials[i - 1])?;
        let (e, t) = numeric_prefix(chain, *i, m, 0x7061_7274 + *i as u64)?;
        v.exact_entries += entries;
        v.canonical_terms += terms;
        v.max_error = v.max_error.max(e);
        v.tolerance = v.tolerance.max(t);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::{angle, value};
    use crate::kinematics::dh::{Joint, Link};

    fn arm(a1: &str) -> Chain {
        let link = |a: &str, alpha: &str, theta: &str| {
            Link::new(
                Joint::Revolute,
                value(a).unwrap(),
                angle(alpha).unwrap(),
                value("0").unwrap(),
                angle(theta).unwrap(),
            )
            .unwrap()
        };
        Chain {
            convention: Convention::Standard,
            links: vec![link(a1, "90deg", "q1"), link("L2", "0", "q2")],
        }
    }

    #[test]
    fn a_wrong_entry_fails_both_checks() {
        let chain = arm("L1");
        let fwd = chain.forward().unwrap();
        let good = fwd.transform().clone();
        // r11 off by a small multiple of a parameter: neither check may let it through.
        let mut rows = good.to_rows();
        rows[0][0] = Expr::add(vec![
            rows[0][0].clone(),
            Expr::mul(vec![
                Expr::Num(crate::algebra::number::Number::ratio(1, 1_000_000)),
                Expr::param("L2"),
            ]),
        ]);
        let bad = Matrix::from_rows(rows);
        let in_basis = bad.map(|e| fwd.basis.to_basis(e));
        assert_eq!(
            exact(&in_basis, &fwd.canonical_basis),
            Err(VerifyError::Exact { row: 1, col: 1 })
        );
        assert!(matches!(
            numeric_prefix(&chain, 2, &bad, 1),
            Err(VerifyError::Numeric { row: 1, col: 1, .. })
        ));
        assert!(numeric_prefix(&chain, 2, &good, 1).is_ok());
    }

    #[test]
    fn a_large_translation_does_not_hide_a_rotation_error() {
        // With a link of 10^40 the old whole-matrix scale would have passed any rotation.
        let chain = arm("1e40");
        let fwd = chain.forward().unwrap();
        let mut rows = fwd.transform().to_rows();
        rows[1][1] = Expr::add(vec![
            rows[1][1].clone(),
            Expr::Num(crate::algebra::number::Number::ratio(1, 1000)),
        ]);
        let bad = Matrix::from_rows(rows);
        assert!(matches!(
            numeric_prefix(&chain, 2, &bad, 2),
            Err(VerifyError::Numeric { row: 2, col: 2, .. })
        ));
        assert!(verify_forward(&chain, &fwd).is_ok());
    }

    fn planar(n: usize) -> Chain {
        let links = (1..=n)
            .map(|k| {
                Link::new(
                    Joint::Revolute,
                    value(&format!("L{k}")).unwrap(),
                    angle("0").unwrap(),
                    value("0").unwrap(),
                    angle(&format!("t{k}")).unwrap(),
                )
                .unwrap()
            })
            .collect();
        Chain {
            convention: Convention::Standard,
            links,
        }
    }

    #[test]
    fn long_chains_verify_and_still_catch_an_error() {
        // A planar 500R: f64 rounding of the 500-term angle sums and of nalgebra's 500
        // products exceeds 1e-12 relative; the grown tolerance and the exact re-evaluation
        // must let the right result through and still stop a wrong one.
        let chain = planar(360);
        let fwd = chain.forward().unwrap();
        let v = verify_forward(&chain, &fwd).unwrap();
        assert!(
            v.tolerance >= TOLERANCE && v.tolerance < 1e-9,
            "{}",
            v.tolerance
        );
        for (i, j, bad) in [(0, 1, "1/1000000000"), (1, 3, "L7/10000000")] {
            let mut rows = fwd.transform().to_rows();
            rows[i][j] = Expr::add(vec![rows[i][j].clone(), value(bad).unwrap()]);
            let bad = Matrix::from_rows(rows);
            assert!(
                matches!(
                    numeric_prefix(&chain, 360, &bad, 3),
                    Err(VerifyError::Numeric { row, col, .. }) if (row, col) == (i + 1, j + 1)
                ),
                "entry ({i}, {j})"
            );
        }
    }

    #[test]
    fn the_bound_grows_linearly_with_the_chain() {
        let value = |_: &Symbol| 0.7;
        let (_, r10, p10) = numeric_chain_bounded(&planar(10).links, Convention::Standard, &value);
        let (_, r500, p500) =
            numeric_chain_bounded(&planar(500).links, Convention::Standard, &value);
        assert!(
            r10 > 0.0 && r500 < 51.0 * r10 && r500 > 49.0 * r10,
            "{r10} {r500}"
        );
        assert!(p500 > p10 && p500 < 1e-9, "{p10} {p500}");
    }

    #[test]
    fn values_beyond_floating_point_are_refused() {
        let chain = arm("1e40^8");
        let fwd = chain.forward().unwrap();
        assert!(matches!(
            verify_forward(&chain, &fwd),
            Err(VerifyError::OutOfRange { .. })
        ));
        assert_eq!(tolerance_tex(1e-12), "$10^{-12}$");
        assert_eq!(tolerance_tex(2.1e-11), "$3\\times 10^{-11}$");
        assert_eq!(tolerance_tex(1e-10), "$10^{-10}$");
    }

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
