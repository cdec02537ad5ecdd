//! What a Jacobian is for, derived and proven: the tool's twist J q̇, the joint rates that give
//! a twist (J⁻¹ẋ on the square block, Jᵀ(JJᵀ)⁻¹ẋ for a redundant arm), the joint torques
//! Jᵀ F of a wrench, the virtual work τ·q̇ = F·v, and for a planar arm the manipulability
//! ellipses of J Jᵀ.
//!
//! Exact: each result is computed from the printed (compacted) Jacobian with the configuration
//! put in, and proven equal to the same product of the canonical Jacobian (identical canonical
//! forms); rates are put back, J q̇ = ẋ (B · adj B ẋ = det B · ẋ in symbols). Numeric: at the
//! configuration (or at sampled values of the symbols left), each result agrees with the
//! product of the Jacobian by central differences of the nalgebra chain, and the rates with
//! nalgebra's own solution (LU, or the SVD pseudo-inverse).

use nalgebra::{DMatrix, Matrix2};

use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::{Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinds::jacobian::problem::Jacobian;
use crate::kinematics::jacobian::{determinant, live_rows, square_rows};
use crate::kinematics::velocity::{Ellipses, ellipses, numeric_jacobian, rates_of};
use crate::solution::SolveError;
use crate::verify::{FD_TOLERANCE, SAMPLES, Sampler, lookup, sample_values};

/// The joint rates of a twist.
#[derive(Clone, Debug)]
pub(crate) struct Rates {
    /// The rows of the twist that set them (0-based).
    pub(crate) rows: Vec<usize>,
    /// More joints than rows: the least-norm rates Jᵀ(JJᵀ)⁻¹ẋ.
    pub(crate) redundant: bool,
    /// The matrix inverted: the block B (square) or B Bᵀ (redundant), at the configuration.
    pub(crate) inverted: Matrix<Expr>,
    /// Its determinant, and its adjugate times the twist's rows.
    pub(crate) det: Expr,
    pub(crate) adj_x: Vec<Expr>,
    /// The rates: exact numbers, or in symbols their numerators (adj·ẋ, over `det`).
    pub(crate) values: Vec<Expr>,
    /// Whether `values` are numbers (else each is `values[k] / det`).
    pub(crate) numbers: bool,
    /// The other live rows of the twist the rates give (J q̇ there), with numbers.
    pub(crate) follows: Vec<(usize, Expr)>,
}

/// The manipulability ellipses of a planar arm.
#[derive(Clone, Debug)]
pub(crate) struct EllipseResult {
    /// A = J Jᵀ of the position rows, exact.
    pub(crate) a: Matrix<Expr>,
    /// det A, exact.
    pub(crate) det: Expr,
    pub(crate) e: Ellipses,
    /// The tool point and the joints' positions in the plane, for the figure.
    pub(crate) points: Vec<(f64, f64)>,
}

/// Everything derived from the motion tables.
#[derive(Clone, Debug, Default)]
pub(crate) struct MotionResult {
    /// J with the configuration and the numbers put in (compacted), if any was given.
    pub(crate) at: Option<Matrix<Expr>>,
    /// The rates and the wrench with the numbers put in.
    pub(crate) rates_in: Option<Vec<Expr>>,
    pub(crate) twist_in: Option<Vec<Expr>>,
    pub(crate) wrench_in: Option<Vec<Expr>>,
    pub(crate) twist: Option<Vec<Expr>>,
    pub(crate) rates: Option<Rates>,
    pub(crate) torques: Option<Vec<Expr>>,
    /// τ·q̇ = F·v, exact, when both rates and a wrench are given.
    pub(crate) power: Option<Expr>,
    pub(crate) ellipses: Option<EllipseResult>,
    /// The numeric check: samples and the largest relative difference.
    pub(crate) samples: usize,
    pub(crate) max_error: f64,
    /// How many results were proven exactly.
    pub(crate) exact: usize,
}

impl MotionResult {
    /// Every expression the motion blocks print, for the page's legend.
    pub(crate) fn shown(&self) -> Vec<Expr> {
        let mut out: Vec<Expr> = Vec::new();
        for v in [&self.twist, &self.torques, &self.rates_in, &self.twist_in, &self.wrench_in]
            .into_iter()
            .flatten()
        {
            out.extend(v.iter().cloned());
        }
        if let Some(m) = &self.at {
            out.extend(m.entries().cloned());
        }
        if let Some(r) = &self.rates {
            out.extend(r.values.iter().cloned());
            out.extend(r.adj_x.iter().cloned());
            out.push(r.det.clone());
            out.extend(r.inverted.entries().cloned());
        }
        out.extend(self.power.iter().cloned());
        out
    }
}

fn too_large(e: TooLarge) -> SolveError {
    SolveError::Expansion(e)
}

fn failed(row: usize, col: usize, sample: usize, error: f64) -> SolveError {
    SolveError::Verify(crate::verify::VerifyError::Numeric {
        row,
        col,
        sample,
        error,
    })
}

/// The product of a matrix of polynomials and a column, row by row.
fn times(m: &Matrix<Poly>, v: &[Poly]) -> Result<Vec<Poly>, TooLarge> {
    (0..m.rows())
        .map(|r| {
            let mut acc = Poly::zero();
            for (c, x) in v.iter().enumerate() {
                acc = acc.add(&m.get(r, c).mul(x)?);
            }
            Ok(acc)
        })
        .collect()
}

/// The adjugate of a square matrix of polynomials: adj(M)_ij = (−1)^(i+j) det M_(j,i).
pub(crate) fn adjugate(m: &Matrix<Poly>) -> Result<Matrix<Poly>, TooLarge> {
    let n = m.rows();
    if n == 1 {
        return Ok(Matrix::from_fn(1, 1, |_, _| Poly::int(1)));
    }
    let mut rows = vec![vec![Poly::zero(); n]; n];
    for (i, row) in rows.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let minor = Matrix::from_fn(n - 1, n - 1, |r, c| {
                let r = if r >= j { r + 1 } else { r };
                let c = if c >= i { c + 1 } else { c };
                m.get(r, c).clone()
            });
            let d = determinant(&minor)?;
            *x = if (i + j) % 2 == 0 { d } else { d.neg() };
        }
    }
    Ok(Matrix::from_rows(rows))
}

/// The rows whose twist entries set the joint rates: the square block's (v_x, v_y for a 2R
/// arm; v_x, v_y, ω_z for a 3R arm; all six for a six-joint arm), else, with more joints than
/// live rows, the live rows (a redundant arm); `None` with fewer joints than live rows.
pub(crate) fn rate_rows(j: &crate::kinematics::jacobian::Jacobian) -> Option<(Vec<usize>, bool)> {
    if let Some(r) = square_rows(j) {
        return Some((r, false));
    }
    let live = live_rows(j);
    (live.len() < j.axes.len()).then_some((live, true))
}

fn numbers_of(ps: &[Poly]) -> Option<Vec<Number>> {
    ps.iter().map(Poly::as_constant).collect()
}

/// Derives and proves the motion results of a jacobian problem from its verified Jacobian.
pub(crate) fn derive(
    p: &Jacobian,
    j: &crate::kinematics::jacobian::Jacobian,
) -> Result<MotionResult, SolveError> {
    let m = &p.motion;
    let mut out = MotionResult::default();
    if !m.asks() && m.numbers.is_empty() {
        return Ok(out);
    }
    let n = j.axes.len();
    let canonical = j.in_joint_angles().map_err(too_large)?;
    // The printed Jacobian and the canonical one, each with the configuration put in.
    let printed = j.compact.try_map(|e| m.put(e).expand()).map_err(too_large)?;
    let exact = canonical
        .try_map(|p| m.put(&Expr::from_poly(p)).expand())
        .map_err(too_large)?;
    if printed.to_rows() != exact.to_rows() {
        return Err(SolveError::DeterminantMismatch);
    }
    let put = |v: &[Expr]| -> Result<Vec<Poly>, SolveError> {
        v.iter().map(|e| m.put(e).expand().map_err(too_large)).collect()
    };
    if m.configured || !m.numbers.is_empty() {
        out.at = Some(printed.map(compact));
    }
    if let Some(q) = &m.rates {
        let q = put(q)?;
        let v = times(&printed, &q).map_err(too_large)?;
        if v != times(&exact, &q).map_err(too_large)? {
            return Err(SolveError::DeterminantMismatch);
        }
        out.exact += 6;
        out.rates_in = Some(q.iter().map(compact).collect());
        out.twist = Some(v.iter().map(compact).collect());
    }
    if let Some(f) = &m.wrench {
        let f = put(f)?;
        let tau = times(&printed.transpose(), &f).map_err(too_large)?;
        if tau != times(&exact.transpose(), &f).map_err(too_large)? {
            return Err(SolveError::DeterminantMismatch);
        }
        out.exact += n;
        // Virtual work: τ·q̇ = F·(J q̇).
        if let Some(q) = &out.rates_in {
            let q: Vec<Poly> = q.iter().map(|e| e.expand()).collect::<Result<_, _>>().map_err(too_large)?;
            let v = times(&printed, &q).map_err(too_large)?;
            let dot = |a: &[Poly], b: &[Poly]| -> Result<Poly, TooLarge> {
                let mut acc = Poly::zero();
                for (x, y) in a.iter().zip(b) {
                    acc = acc.add(&x.mul(y)?);
                }
                Ok(acc)
            };
            let lhs = dot(&tau, &q).map_err(too_large)?;
            if lhs != dot(&f, &v).map_err(too_large)? {
                return Err(SolveError::DeterminantMismatch);
            }
            out.exact += 1;
            out.power = Some(compact(&lhs));
        }
        out.wrench_in = Some(f.iter().map(compact).collect());
        out.torques = Some(tau.iter().map(compact).collect());
    }
    if let Some(t) = &m.twist {
        let x = put(&t.entries)?;
        out.twist_in = Some(x.iter().map(compact).collect());
        let (rows, redundant) = rate_rows(j).ok_or(SolveError::Derivation {
            what: "the rows of the twist (refused when the file is read)",
        })?;
        let b = Matrix::from_fn(rows.len(), n, |r, c| printed.get(rows[r], c).clone());
        let xr: Vec<Poly> = rows.iter().map(|&r| x[r].clone()).collect();
        let inverted = if redundant {
            let bt = b.transpose();
            Matrix::from_fn(rows.len(), rows.len(), |r, c| {
                let mut acc = Poly::zero();
                for k in 0..n {
                    acc = acc.add(&b.get(r, k).mul(bt.get(k, c)).unwrap_or_else(|_| Poly::zero()));
                }
                acc
            })
        } else {
            b.clone()
        };
        let det = determinant(&inverted).map_err(too_large)?;
        if det.is_zero() {
            return Err(SolveError::Derivation {
                what: "rates at a singular configuration (refused when the file is read)",
            });
        }
        let adj = adjugate(&inverted).map_err(too_large)?;
        let y = times(&adj, &xr).map_err(too_large)?;
        // The rates: y / det (square), Bᵀ y / det (redundant).
        let top = if redundant {
            times(&b.transpose(), &y).map_err(too_large)?
        } else {
            y.clone()
        };
        // Put back: B · top = det · ẋ.
        let back = times(&b, &top).map_err(too_large)?;
        for (k, (l, r)) in back.iter().zip(&xr).enumerate() {
            if *l != r.mul(&det).map_err(too_large)? {
                return Err(failed(k + 1, 1, 0, f64::INFINITY));
            }
        }
        let (values, numbers) = match (det.as_constant().and_then(|d| d.inverse()), numbers_of(&top)) {
            (Some(inv), Some(ts)) => {
                let vs: Vec<Number> = ts.iter().map(|t| t * &inv).collect();
                // Put back once more, in numbers: B q̇ = ẋ exactly.
                let q: Vec<Poly> = vs.iter().cloned().map(Poly::constant).collect();
                if times(&b, &q).map_err(too_large)? != xr {
                    return Err(failed(1, 1, 0, f64::INFINITY));
                }
                (vs.into_iter().map(Expr::Num).collect::<Vec<_>>(), true)
            }
            // In symbols (or at angles whose sines are not numbers) the rates are the
            // numerators over det: a negative power of an expression is not written.
            _ => (top.iter().map(compact).collect(), false),
        };
        out.exact += rows.len();
        let mut follows = Vec::new();
        if numbers {
            let q: Vec<Poly> = values
                .iter()
                .map(|e| e.expand())
                .collect::<Result<_, _>>()
                .map_err(too_large)?;
            let v = times(&printed, &q).map_err(too_large)?;
            for r in live_rows(j).into_iter().filter(|r| !rows.contains(r)) {
                follows.push((r, compact(&v[r])));
            }
        }
        out.rates = Some(Rates {
            rows,
            redundant,
            inverted: inverted.map(compact),
            det: compact(&det),
            adj_x: top.iter().map(compact).collect(),
            values,
            numbers,
            follows,
        });
    }
    // The ellipses are the answer of a file that gives only the configuration (a velocity or
    // statics page keeps to its question).
    if m.configured && m.rates.is_none() && m.twist.is_none() && m.wrench.is_none() && is_planar(j) {
        out.ellipses = planar_ellipses(p, &printed)?;
    }
    numeric(p, j, &mut out)?;
    Ok(out)
}

/// A planar arm: every axis a constant z axis, at least two joints, moving in x and y.
pub(crate) fn is_planar(j: &crate::kinematics::jacobian::Jacobian) -> bool {
    j.axes.len() >= 2
        && j.axes
            .iter()
            .all(|a| a.z[0].is_zero() && a.z[1].is_zero() && a.z[2].as_constant().is_some())
        && live_rows(j).starts_with(&[0, 1])
}

/// The ellipses of the planar position block at the configuration, when it is all numbers.
fn planar_ellipses(p: &Jacobian, at: &Matrix<Poly>) -> Result<Option<EllipseResult>, SolveError> {
    let n = at.cols();
    let mut a = vec![vec![Poly::zero(); 2]; 2];
    for (r, row) in a.iter_mut().enumerate() {
        for (c, x) in row.iter_mut().enumerate() {
            for k in 0..n {
                *x = x.add(&at.get(r, k).mul(at.get(c, k)).map_err(too_large)?);
            }
        }
    }
    let a = Matrix::from_rows(a);
    let Some(nums) = numbers_of(&a.entries().cloned().collect::<Vec<_>>()) else {
        return Ok(None);
    };
    let det = determinant(&a).map_err(too_large)?;
    let f = Matrix2::new(nums[0].to_f64(), nums[1].to_f64(), nums[2].to_f64(), nums[3].to_f64());
    let (e, _) = match ellipses(f, FD_TOLERANCE) {
        Ok(e) => e,
        // At a singular configuration there are no ellipses to draw (the force one is
        // unbounded); the page says the arm is singular there.
        Err(_) if det.is_zero() => return Ok(None),
        Err(why) => return Err(SolveError::DynamicsCheck(why)),
    };
    // The joints' positions for the figure, from the nalgebra chain link by link.
    let value = |s: &Symbol| p.motion.float_of(s).unwrap_or(f64::NAN);
    let mut t = nalgebra::Matrix4::identity();
    if let Some(b) = &p.ends.base {
        t = crate::kinematics::dh_float::numeric_frame(b, &value) * t;
    }
    let mut points = vec![(t[(0, 3)], t[(1, 3)])];
    for l in &p.chain.links {
        t *= crate::kinematics::dh_float::numeric_link(l, p.chain.convention, &value);
        points.push((t[(0, 3)], t[(1, 3)]));
    }
    if let Some(f) = &p.ends.tool {
        t *= crate::kinematics::dh_float::numeric_frame(f, &value);
        points.push((t[(0, 3)], t[(1, 3)]));
    }
    points.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12);
    Ok(Some(EllipseResult {
        a: a.map(compact),
        det: compact(&det),
        e,
        points,
    }))
}

/// The numeric checks with nalgebra, at the configuration or at sampled values.
fn numeric(
    p: &Jacobian,
    j: &crate::kinematics::jacobian::Jacobian,
    out: &mut MotionResult,
) -> Result<(), SolveError> {
    let m = &p.motion;
    let vars = p.chain.variables();
    let (mut symbols, mut angles) = crate::verify::chain_symbols(&p.chain);
    let mut exprs: Vec<&Expr> = Vec::new();
    for v in [&out.rates_in, &out.twist_in, &out.wrench_in].into_iter().flatten() {
        exprs.extend(v.iter());
    }
    let (s, a) = crate::verify::symbols_of(exprs.iter().copied());
    symbols.extend(s);
    angles.extend(a);
    symbols.sort();
    symbols.dedup();
    let free: Vec<Symbol> = symbols
        .iter()
        .filter(|s| m.float_of(s).is_none() && s.name() != "pi")
        .cloned()
        .collect();
    let samples = if free.is_empty() { 1 } else { SAMPLES };
    let mut rng = Sampler::new(0x7665_6C6F_6369_7479);
    let mut worst: f64 = 0.0;
    for sample in 0..samples {
        let drawn = sample_values(&free, &angles, &mut rng);
        let look = lookup(&drawn);
        let value = |s: &Symbol| {
            if s.name() == "pi" {
                std::f64::consts::PI
            } else {
                m.float_of(s).unwrap_or_else(|| look(s))
            }
        };
        let jf: DMatrix<f64> = numeric_jacobian(&p.chain, &p.ends, &vars, &value);
        let ev = |v: &[Expr]| -> Vec<f64> { v.iter().map(|e| e.eval(&value)).collect() };
        let mut check = |got: &[f64], want: &[f64], col: usize| -> Result<(), SolveError> {
            let scale = want
                .iter()
                .chain(got)
                .fold(1.0f64, |a, v| a.max(v.abs()));
            for (k, (g, w)) in got.iter().zip(want).enumerate() {
                let e = (g - w).abs() / scale;
                if !e.is_finite() || e > FD_TOLERANCE {
                    return Err(failed(k + 1, col, sample, e));
                }
                worst = worst.max(e);
            }
            Ok(())
        };
        if let (Some(q), Some(v)) = (&out.rates_in, &out.twist) {
            let want = &jf * nalgebra::DVector::from_vec(ev(q));
            check(&ev(v), want.as_slice(), 1)?;
        }
        if let (Some(f), Some(t)) = (&out.wrench_in, &out.torques) {
            let want = jf.transpose() * nalgebra::DVector::from_vec(ev(f));
            check(&ev(t), want.as_slice(), 2)?;
        }
        if let (Some(x), Some(r)) = (&out.twist_in, &out.rates) {
            let x = ev(x);
            let xr: Vec<f64> = r.rows.iter().map(|&k| x[k]).collect();
            let d = if r.numbers { 1.0 } else { r.det.eval(&value) };
            let got: Vec<f64> = ev(&r.values).iter().map(|x| x / d).collect();
            if let Some(want) = rates_of(&jf, &r.rows, &xr) {
                check(&got, want.as_slice(), 3)?;
            }
            // Put back numerically: the rows of J q̇ are the twist's.
            let back = &jf * nalgebra::DVector::from_vec(got);
            let back: Vec<f64> = r.rows.iter().map(|&k| back[k]).collect();
            check(&back, &xr, 4)?;
        }
        if let Some(e) = &out.ellipses {
            // J Jᵀ of the nalgebra Jacobian against the exact one.
            let b = jf.rows(0, 2).into_owned();
            let a = &b * b.transpose();
            let got: Vec<f64> = e.a.entries().map(|x| x.eval(&value)).collect();
            check(&got, a.as_slice(), 5)?;
        }
    }
    let _ = j;
    out.samples = samples;
    out.max_error = worst;
    Ok(())
}

/// Refuses, where the file wrote it, a twist whose rates cannot be found: an arm with fewer
/// joints than the rows it moves in, a twist entry outside the rows that set the rates (a row
/// the arm cannot be told independently), a redundant arm in symbols, or a configuration where
/// the block is singular (naming the factor of the determinant that vanishes there).
pub(crate) fn check_twist(
    p: &Jacobian,
    src: &crate::problem::diag::Source,
) -> Result<(), crate::problem::diag::Diagnostic> {
    const ROW: [&str; 6] = ["v_x", "v_y", "v_z", "omega_x", "omega_y", "omega_z"];
    let m = &p.motion;
    let Some(t) = &m.twist else { return Ok(()) };
    // A chain whose Jacobian cannot be formed is reported by the derivation.
    let Ok(j) = crate::kinematics::jacobian::jacobian_with(&p.chain, &p.ends) else {
        return Ok(());
    };
    let n = j.axes.len();
    let live = live_rows(&j);
    let Some((rows, redundant)) = rate_rows(&j) else {
        return Err(src
            .error(t.span.clone(), format!("the arm has {n} joint(s) and moves in {} rows of the twist: no joint rates give an arbitrary twist", live.len()))
            .field("twist")
            .expected("an arm with at least as many joints as the rows it moves in")
            .hint("use [joint_rates] to find the twist the joints give"));
    };
    let names: Vec<&str> = rows.iter().map(|&r| ROW[r]).collect();
    for (k, e) in t.entries.iter().enumerate() {
        let zero = m.put(e).expand().is_ok_and(|p| p.is_zero());
        if !rows.contains(&k) && !zero {
            let why = if live.contains(&k) {
                format!("with {n} joints the rates are set by {} alone; {} then follows from them", names.join(", "), ROW[k])
            } else {
                format!("the arm cannot move in {} at all (that row of J is zero)", ROW[k])
            };
            return Err(src
                .error(t.spans[k].clone(), format!("the twist's {} cannot be asked of this arm: {why}", ROW[k]))
                .field(if k < 3 { format!("twist.linear[{k}]") } else { format!("twist.angular[{}]", k - 3) })
                .expected(format!("0 here: only {} are given", names.join(", ")))
                .hint("the page gives the other rows of J q̇ that the rates produce"));
        }
    }
    if !m.configured {
        if redundant {
            return Err(src
                .error(t.span.clone(), "the least-norm rates of a redundant arm are found at a configuration")
                .field("twist")
                .expected("an [at] table with a value for each joint")
                .hint("add [at] with the joint values, e.g. theta1 = \"30deg\""));
        }
        return Ok(());
    }
    let printed = match j.compact.try_map(|e| m.put(e).expand()) {
        Ok(x) => x,
        Err(_) => return Ok(()),
    };
    let b = Matrix::from_fn(rows.len(), n, |r, c| printed.get(rows[r], c).clone());
    let inverted = if redundant {
        Matrix::from_fn(rows.len(), rows.len(), |r, c| {
            (0..n).fold(Poly::zero(), |acc, k| {
                acc.add(&b.get(r, k).mul(b.get(c, k)).unwrap_or_else(|_| Poly::zero()))
            })
        })
    } else {
        b
    };
    let Ok(det) = determinant(&inverted) else { return Ok(()) };
    if !det.is_zero() {
        return Ok(());
    }
    // Singular here: which named factor vanishes?
    let mut why = Vec::new();
    if !redundant {
        let named = crate::kinematics::jacobian::square_block(&j, &rows)
            .ok()
            .and_then(|sb| sb.basis.to_joint_angles(&sb.det).ok())
            .and_then(|d| super::singular::name(p, &j, &rows, &d).ok());
        if let Some(nm) = named {
            let skip = usize::from(!nm.sing.constant.is_one());
            for (f, json) in nm.sing.factors.iter().zip(nm.json.iter().skip(skip)) {
                let vanishes = m.put(&Expr::from_poly(&f.poly)).expand().is_ok_and(|p| p.is_zero());
                if vanishes {
                    why.push(format!("{} = 0 ({})", json.factor, json.meaning));
                }
            }
        }
    }
    let det_name = if redundant { "det(J Jᵀ)" } else { "det J" };
    let msg = if why.is_empty() {
        format!("the arm is singular at this configuration: {det_name} = 0, so no joint rates give every twist")
    } else {
        format!(
            "the arm is singular at this configuration: {det_name} = 0 because {}, so J has no inverse here",
            why.join(" and ")
        )
    };
    let at = p.motion.at_span.clone().unwrap_or_else(|| t.span.clone());
    Err(src
        .error(at, msg)
        .field("at")
        .expected(format!("a configuration where {det_name} ≠ 0"))
        .hint("move the joints away from the singular configuration; at it, only the twists in the range of J can be produced (use [joint_rates] to see them)"))
}
