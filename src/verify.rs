//! Every derived result is checked twice: exactly (its canonical form equals the canonical form
//! of the product) and numerically, by computing the same quantity independently with nalgebra
//! from the numeric inputs at sampled values, to [`TOLERANCE`] relative.

use nalgebra::{Matrix4, Rotation3, Translation3, Vector3};

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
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
    move |s: &Symbol| {
        values
            .iter()
            .find(|(t, _)| t == s)
            .map_or(f64::NAN, |(_, v)| *v)
    }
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

/// Compares ⁰T (exact, evaluated) with the nalgebra chain of the first `links` links at every
/// sample; returns the largest relative difference.
fn numeric_prefix(
    chain: &Chain,
    links: usize,
    closed: &Matrix<Expr>,
    seed: u64,
) -> Result<f64, VerifyError> {
    let prefix = Chain {
        convention: chain.convention,
        links: chain.links[..links].to_vec(),
    };
    let (symbols, angles) = chain_symbols(chain);
    let mut rng = Sampler::new(seed);
    let mut max_error: f64 = 0.0;
    for sample in 0..SAMPLES {
        let values = sample_values(&symbols, &angles, &mut rng);
        let value = lookup(&values);
        let num = numeric_chain(&prefix, &value);
        let length: f64 = prefix
            .links
            .iter()
            .map(|l| l.a.eval(&value).abs() + l.d.eval(&value).abs())
            .sum();
        for i in 0..4 {
            for j in 0..4 {
                let error = relative_error(
                    closed.get(i, j).eval(&value),
                    num[(i, j)],
                    entry_scale(i, j, length),
                );
                if error > TOLERANCE {
                    return Err(VerifyError::Numeric {
                        row: i + 1,
                        col: j + 1,
                        sample,
                        error,
                    });
                }
                max_error = max_error.max(error);
            }
        }
    }
    Ok(max_error)
}

/// Both checks of a chain's forward kinematics.
pub fn verify_forward(chain: &Chain, fwd: &Forward) -> Result<Verification, VerifyError> {
    let closed = fwd.transform();
    // Compared in the chain's angle basis, where the product is small (see kinematics::basis).
    let in_basis = closed.map(|e| fwd.basis.to_basis(e));
    let (exact_entries, canonical_terms) = exact(&in_basis, &fwd.canonical_basis)?;
    let max_error = numeric_prefix(chain, chain.links.len(), closed, 0x6B69_6E65_6D61_7465)?;
    Ok(Verification {
        exact_entries,
        canonical_terms,
        numeric_samples: SAMPLES,
        tolerance: TOLERANCE,
        printed: 0,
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
        let e = numeric_prefix(&one, 1, a, 0x6C69_6E6B + k as u64)?;
        v.exact_entries += entries;
        v.canonical_terms += terms;
        v.max_error = v.max_error.max(e);
    }
    for (i, m) in partials {
        let in_basis = m.map(|e| fwd.basis.to_basis(e));
        let (entries, terms) = exact(&in_basis, &fwd.partials[i - 1])?;
        let e = numeric_prefix(chain, *i, m, 0x7061_7274 + *i as u64)?;
        v.exact_entries += entries;
        v.canonical_terms += terms;
        v.max_error = v.max_error.max(e);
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
