//! Every derived result is checked twice: exactly (its canonical form equals the canonical form
//! of the product) and numerically, by computing the same quantity independently with nalgebra
//! from the numeric inputs at sampled values, to [`TOLERANCE`] relative.

use nalgebra::{Matrix4, Rotation3, Translation3, Vector3};

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::{Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Forward};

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

/// The chain's transform computed numerically with nalgebra, link by link.
pub fn numeric_chain(chain: &Chain, value: &dyn Fn(&Symbol) -> f64) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    for l in &chain.links {
        let (a, d) = (l.a.eval(value), l.d.eval(value));
        let (theta, alpha) = (l.theta.eval(value), l.alpha.eval(value));
        let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), theta).to_homogeneous();
        let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), alpha).to_homogeneous();
        let tz = Translation3::new(0.0, 0.0, d).to_homogeneous();
        let tx = Translation3::new(a, 0.0, 0.0).to_homogeneous();
        let link = match chain.convention {
            Convention::Standard => rz * tz * tx * rx,
            Convention::Modified => rx * tx * rz * tz,
        };
        t *= link;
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

/// Both checks of a chain's forward kinematics.
pub fn verify_forward(chain: &Chain, fwd: &Forward) -> Result<Verification, VerifyError> {
    let closed = fwd.transform();
    // Compared in the chain's angle basis, where the product is small (see kinematics::basis).
    let in_basis = closed.map(|e| fwd.basis.to_basis(e));
    let (exact_entries, canonical_terms) = exact(&in_basis, &fwd.canonical_basis)?;
    let (symbols, angles) = chain_symbols(chain);
    let mut rng = Sampler::new(0x6B69_6E65_6D61_7465);
    let mut max_error: f64 = 0.0;
    for sample in 0..SAMPLES {
        let values = sample_values(&symbols, &angles, &mut rng);
        let value = lookup(&values);
        let num = numeric_chain(chain, &value);
        let scale = 1.0f64.max(num.abs().max());
        for i in 0..4 {
            for j in 0..4 {
                let sym = closed.get(i, j).eval(&value);
                let error = (sym - num[(i, j)]).abs() / scale;
                if error.is_nan() || error > TOLERANCE {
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
    Ok(Verification {
        exact_entries,
        canonical_terms,
        numeric_samples: SAMPLES,
        tolerance: TOLERANCE,
        max_error,
    })
}
