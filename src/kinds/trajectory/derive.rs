//! The derivation of a trajectory problem: the profile's segments solved from their boundary
//! conditions, every condition and junction proven exactly, and the curves sampled for the
//! plots.

use serde::Serialize;

use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinds::kind::Derivation;
use crate::kinds::trajectory::input::{Trajectory, number};
use crate::kinematics::trajectory::{self as tr, Order, Profile};
use crate::print::latex::Legend;
use crate::print::sympy::sympy;
use crate::solution::SolveError;
use crate::verify::Verification;

/// Samples of each curve for the plots.
pub(crate) const PLOT_SAMPLES: usize = 120;

/// One segment in the JSON.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct SegmentJson {
    pub(crate) from: String,
    pub(crate) to: String,
    pub(crate) position: String,
    pub(crate) velocity: String,
    pub(crate) acceleration: String,
    pub(crate) coefficients: Vec<String>,
}

/// A string for one segment, a list for several.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub(crate) enum OneOrMany<T> {
    One(T),
    Many(Vec<T>),
}

fn one_or_many<T: Clone>(v: Vec<T>) -> OneOrMany<T> {
    if v.len() == 1 {
        OneOrMany::One(v[0].clone())
    } else {
        OneOrMany::Many(v)
    }
}

/// The derived trajectory; its JSON is the `results` of the page.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct TrajectoryResult {
    pub(crate) profile: Profile,
    pub(crate) joint: String,
    /// q(t) in `t`: one polynomial, or one a segment.
    pub(crate) position: OneOrMany<String>,
    pub(crate) velocity: OneOrMany<String>,
    pub(crate) acceleration: OneOrMany<String>,
    /// a0, a1, …: of the polynomial, or one list a segment.
    pub(crate) coefficients: OneOrMany<Vec<String>>,
    /// Each segment with its times, when there are several.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub(crate) segments: Vec<SegmentJson>,
    /// LSPB: the blend time and acceleration.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) blend_time: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) blend_acceleration: Option<String>,
    #[serde(skip)]
    pub(crate) derived: tr::Trajectory,
    /// Each segment's q, q̇ and q̈, compacted.
    #[serde(skip)]
    pub(crate) curves: Vec<[Expr; 3]>,
    /// The via points' velocities as used (given or by Craig's rule), and whether by the rule.
    #[serde(skip)]
    pub(crate) via_velocities: Vec<(Poly, bool)>,
    /// The samples of q, q̇, q̈ over [0, tf] at the stand-in values, and the stand-ins used.
    #[serde(skip)]
    pub(crate) samples: [Vec<(f64, f64)>; 3],
    #[serde(skip)]
    pub(crate) stand_ins: Vec<(String, f64)>,
    #[serde(skip)]
    pub(crate) legend: Legend,
}

fn err(e: tr::TrajectoryError) -> SolveError {
    match e {
        tr::TrajectoryError::Check => SolveError::Verify(crate::verify::VerifyError::Printed {
            printer: "trajectory",
            text: String::new(),
            reason: "a boundary condition does not hold".into(),
        }),
        _ => SolveError::Derivation {
            what: "the trajectory's boundary system",
        },
    }
}

/// The stand-in value of a symbol for the plots: q0-like symbols 0, qf-like 1, durations 1,
/// rates 0 (by the field it first appears in).
fn stand_ins(p: &Trajectory) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = Vec::new();
    let fields = [
        (&p.q0, 0.0),
        (&p.qf, 1.0),
        (&p.tf, 1.0),
        (&p.v0, 0.0),
        (&p.vf, 0.0),
        (&p.a0, 0.0),
        (&p.af, 0.0),
    ];
    for (g, v) in fields {
        for s in g.expr.symbols() {
            if !out.iter().any(|(n, _)| n == s.name()) {
                out.push((s.name().to_string(), v));
            }
        }
    }
    out
}

/// Derives and verifies a trajectory problem.
pub(crate) fn derive(p: &Trajectory) -> Result<Derivation<TrajectoryResult>, SolveError> {
    let t = Symbol::new("t");
    let mut via_velocities = Vec::new();
    let derived = match p.profile {
        Profile::Lspb => {
            let n = |g: &crate::kinds::trajectory::input::Given| {
                number(g).ok_or(SolveError::Derivation {
                    what: "an LSPB of numbers",
                })
            };
            let c = p.cruise.as_ref().ok_or(SolveError::Derivation {
                what: "an LSPB's cruise velocity",
            })?;
            tr::lspb(&n(&p.q0)?, &n(&p.qf)?, &n(&p.tf)?, &n(c)?, &t).map_err(err)?
        }
        _ if !p.via.is_empty() => {
            let mut knots = vec![(Poly::zero(), p.q0.poly.clone(), p.v0.poly.clone())];
            for v in &p.via {
                knots.push((v.t.poly.clone(), v.q.poly.clone(), Poly::zero()));
            }
            knots.push((p.tf.poly.clone(), p.qf.poly.clone(), p.vf.poly.clone()));
            for (k, v) in p.via.iter().enumerate() {
                let (vel, rule) = match &v.v {
                    Some(g) => (g.poly.clone(), false),
                    None => {
                        let (a, b, c) = (&knots[k], &knots[k + 1], &knots[k + 2]);
                        let vel = tr::via_velocity((&a.0, &a.1), (&b.0, &b.1), (&c.0, &c.1))
                            .ok_or(SolveError::Derivation {
                                what: "a via point's velocity by Craig's rule (numbers)",
                            })?;
                        (vel, true)
                    }
                };
                knots[k + 1].2 = vel.clone();
                via_velocities.push((vel, rule));
            }
            tr::via_cubic(&knots, &t).map_err(err)?
        }
        profile => {
            let b = tr::Bounds {
                q0: p.q0.poly.clone(),
                qf: p.qf.poly.clone(),
                tf: p.tf.poly.clone(),
                v0: p.v0.poly.clone(),
                vf: p.vf.poly.clone(),
                a0: p.a0.poly.clone(),
                af: p.af.poly.clone(),
            };
            tr::polynomial(profile, &b, &t).map_err(err)?
        }
    };
    let mut curves = Vec::new();
    let mut segments = Vec::new();
    for s in &derived.segments {
        let d = |o: Order| s.derivative(&t, o).map_err(SolveError::Expansion);
        let (q, v, a) = (d(Order::Position)?, d(Order::Velocity)?, d(Order::Acceleration)?);
        // The derivatives by the engine's differentiation agree with the values at the ends.
        curves.push([compact(&q), compact(&v), compact(&a)]);
        segments.push(SegmentJson {
            from: sympy(&compact(&s.start)),
            to: sympy(&compact(&s.end)),
            position: sympy(&compact(&q)),
            velocity: sympy(&compact(&v)),
            acceleration: sympy(&compact(&a)),
            coefficients: s.coefficients.iter().map(|c| sympy(&compact(c))).collect(),
        });
    }
    // Numerically: the sampled curves' finite differences agree with the derivatives.
    let stand = stand_ins(p);
    let value = |s: &Symbol| {
        stand
            .iter()
            .find(|(n, _)| n == s.name())
            .map_or(1.0, |(_, v)| *v)
    };
    let tf = p.tf.poly.eval(&value);
    let mut samples: [Vec<(f64, f64)>; 3] = Default::default();
    let mut max_error: f64 = 0.0;
    for i in 0..=PLOT_SAMPLES {
        let x = tf * i as f64 / PLOT_SAMPLES as f64;
        let k = derived
            .segments
            .iter()
            .position(|s| x <= s.end.eval(&value) + 1e-12)
            .unwrap_or(derived.segments.len() - 1);
        let at = |s: &Symbol| if s.name() == "t" { x } else { value(s) };
        for (o, c) in curves[k].iter().enumerate() {
            samples[o].push((x, c.eval(&at)));
        }
        // Central differences of q against q̇, and of q̇ against q̈, inside the segment.
        let h = 1e-5 * tf.max(1e-9);
        let (lo, hi) = (derived.segments[k].start.eval(&value), derived.segments[k].end.eval(&value));
        if x - h > lo && x + h < hi {
            for o in 0..2 {
                let f = |y: f64| curves[k][o].eval(&|s: &Symbol| if s.name() == "t" { y } else { value(s) });
                let fd = (f(x + h) - f(x - h)) / (2.0 * h);
                let want = curves[k][o + 1].eval(&at);
                max_error = max_error.max((fd - want).abs() / want.abs().max(1.0));
            }
        }
    }
    if max_error > crate::verify::FD_TOLERANCE {
        return Err(err(tr::TrajectoryError::Check));
    }
    let mut all: Vec<Expr> = curves.iter().flatten().cloned().collect();
    for s in &derived.segments {
        all.extend(s.coefficients.iter().map(compact));
    }
    let legend = Legend::for_exprs(all.iter());
    let (blend_time, blend_acceleration) = match &derived.blend {
        Some((tb, a)) => (Some(sympy(&compact(tb))), Some(sympy(&compact(a)))),
        None => (None, None),
    };
    let single = segments.len() == 1;
    let verification = Verification {
        exact_entries: derived.checks.len(),
        canonical_terms: derived.checks.iter().map(|c| c.left.len()).sum(),
        numeric_samples: PLOT_SAMPLES + 1,
        tolerance: crate::verify::FD_TOLERANCE,
        printed: 0,
        max_error,
    };
    let result = TrajectoryResult {
        profile: p.profile,
        joint: p.joint.name().to_string(),
        position: one_or_many(segments.iter().map(|s| s.position.clone()).collect()),
        velocity: one_or_many(segments.iter().map(|s| s.velocity.clone()).collect()),
        acceleration: one_or_many(segments.iter().map(|s| s.acceleration.clone()).collect()),
        coefficients: one_or_many(segments.iter().map(|s| s.coefficients.clone()).collect()),
        segments: if single { Vec::new() } else { segments },
        blend_time,
        blend_acceleration,
        derived,
        curves,
        via_velocities,
        samples,
        stand_ins: stand,
        legend,
    };
    Ok(Derivation::verified(result, verification))
}
