//! Joint trajectories in time, exactly: cubic and quintic polynomials from their boundary
//! conditions (the linear system M a = b solved by Cramer's rule, where det M is a monomial in
//! the durations and so has an exact inverse), cubic segments through via points, and the
//! linear segment with parabolic blends (LSPB). Every boundary condition and every junction is
//! proven by evaluating the derived polynomials exactly.

use crate::algebra::diff::diff_poly;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Monomial, Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::jacobian::determinant;

/// A profile's shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum Profile {
    Cubic,
    Quintic,
    Lspb,
}

/// What a boundary condition fixes: the position, the velocity or the acceleration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Order {
    Position,
    Velocity,
    Acceleration,
}

impl Order {
    pub(crate) fn index(self) -> usize {
        match self {
            Order::Position => 0,
            Order::Velocity => 1,
            Order::Acceleration => 2,
        }
    }
}

/// A condition q^(k)(at) = value on one segment.
#[derive(Clone, Debug)]
pub(crate) struct Condition {
    pub(crate) order: Order,
    pub(crate) at: Poly,
    pub(crate) value: Poly,
}

/// One polynomial piece, in the absolute time t, on [start, end].
#[derive(Clone, Debug)]
pub(crate) struct Segment {
    pub(crate) start: Poly,
    pub(crate) end: Poly,
    /// a_0, a_1, … of q(t) = Σ a_k t^k.
    pub(crate) coefficients: Vec<Poly>,
    /// The conditions it was solved from (empty for LSPB's pieces, written in closed form).
    pub(crate) conditions: Vec<Condition>,
    /// The system M a = b of those conditions, and det M.
    pub(crate) system: Option<(Matrix<Poly>, Vec<Poly>, Poly)>,
}

/// A proven equality: what it says and both sides.
#[derive(Clone, Debug)]
pub(crate) struct Check {
    /// Which segment(s): the one the condition is on, or (k, k + 1) at a junction.
    pub(crate) segments: (usize, usize),
    pub(crate) order: Order,
    pub(crate) at: Poly,
    pub(crate) left: Poly,
    pub(crate) right: Poly,
}

/// A derived trajectory.
#[derive(Clone, Debug)]
pub(crate) struct Trajectory {
    pub(crate) segments: Vec<Segment>,
    /// Every boundary condition and junction, each proven (left == right).
    pub(crate) checks: Vec<Check>,
    /// LSPB: the blend time and the blend acceleration.
    pub(crate) blend: Option<(Poly, Poly)>,
}

/// Why a trajectory cannot be derived.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub(crate) enum TrajectoryError {
    #[error(
        "the system's determinant {0} has no exact inverse (a duration must be a number or one symbol)"
    )]
    Singular(String),
    #[error("{0}")]
    TooLarge(String),
    #[error("a derived condition does not hold (a bug)")]
    Check,
}

impl From<TooLarge> for TrajectoryError {
    fn from(e: TooLarge) -> Self {
        TrajectoryError::TooLarge(e.to_string())
    }
}

/// The exact inverse of a monomial in parameters with a non-zero coefficient.
pub(crate) fn invert_monomial(p: &Poly) -> Option<Poly> {
    if p.len() != 1 {
        return None;
    }
    let (m, c) = p.terms().next()?;
    if m.0.iter().any(|(a, _)| !matches!(a, Atom::Param(_))) {
        return None;
    }
    let inv = c.inverse()?;
    let atoms = m.0.iter().map(|(a, e)| (a.clone(), -e)).collect();
    Some(Poly::from_terms([(Monomial(atoms), inv)]))
}

/// t^k as a polynomial.
fn power(t: &Poly, k: usize) -> Result<Poly, TooLarge> {
    t.pow(k as u32)
}

/// The row of the k-th derivative of [1, t, t², …, t^(n−1)] at `at`.
fn row(order: Order, at: &Poly, n: usize) -> Result<Vec<Poly>, TooLarge> {
    let d = order.index();
    (0..n)
        .map(|j| {
            if j < d {
                return Ok(Poly::zero());
            }
            // d^d/dt^d t^j = j!/(j−d)! t^(j−d)
            let falling: i64 = (0..d).map(|i| (j - i) as i64).product();
            Ok(power(at, j - d)?.scale(&Number::from_int(falling)))
        })
        .collect()
}

/// Solves the polynomial of degree conditions − 1 that meets the conditions.
pub(crate) fn solve(
    conditions: Vec<Condition>,
    start: Poly,
    end: Poly,
) -> Result<Segment, TrajectoryError> {
    let n = conditions.len();
    let mut rows = Vec::with_capacity(n);
    for c in &conditions {
        rows.push(row(c.order, &c.at, n)?);
    }
    let m = Matrix::from_rows(rows);
    let b: Vec<Poly> = conditions.iter().map(|c| c.value.clone()).collect();
    let det = determinant(&m)?;
    let inv = invert_monomial(&det).ok_or_else(|| TrajectoryError::Singular(format!("{det:?}")))?;
    let mut coefficients = Vec::with_capacity(n);
    for i in 0..n {
        let mi = Matrix::from_fn(n, n, |r, c| {
            if c == i {
                b[r].clone()
            } else {
                m.get(r, c).clone()
            }
        });
        coefficients.push(determinant(&mi)?.mul(&inv)?);
    }
    Ok(Segment {
        start,
        end,
        coefficients,
        conditions,
        system: Some((m, b, det)),
    })
}

impl Segment {
    /// q(t), q̇(t) or q̈(t) as a polynomial in t.
    pub(crate) fn derivative(&self, t: &Symbol, order: Order) -> Result<Poly, TooLarge> {
        let tp = Poly::param(t.clone());
        let mut q = Poly::zero();
        for (k, a) in self.coefficients.iter().enumerate() {
            q = q.add(&a.mul(&power(&tp, k)?)?);
        }
        for _ in 0..order.index() {
            q = diff_poly(&q, t)?;
        }
        Ok(q)
    }

    /// The k-th derivative's value at a time, exactly.
    pub(crate) fn value_at(&self, order: Order, at: &Poly) -> Result<Poly, TooLarge> {
        let r = row(order, at, self.coefficients.len())?;
        let mut out = Poly::zero();
        for (a, x) in self.coefficients.iter().zip(&r) {
            out = out.add(&a.mul(x)?);
        }
        Ok(out)
    }
}

/// The given boundary values of one profile.
#[derive(Clone, Debug)]
pub(crate) struct Bounds {
    pub(crate) q0: Poly,
    pub(crate) qf: Poly,
    pub(crate) tf: Poly,
    pub(crate) v0: Poly,
    pub(crate) vf: Poly,
    pub(crate) a0: Poly,
    pub(crate) af: Poly,
}

/// A cubic (or, with accelerations, quintic) on [0, tf].
pub(crate) fn polynomial(
    profile: Profile,
    b: &Bounds,
    t: &Symbol,
) -> Result<Trajectory, TrajectoryError> {
    let zero = Poly::zero();
    let c = |order, at: &Poly, value: &Poly| Condition {
        order,
        at: at.clone(),
        value: value.clone(),
    };
    let mut conds = vec![
        c(Order::Position, &zero, &b.q0),
        c(Order::Velocity, &zero, &b.v0),
    ];
    if profile == Profile::Quintic {
        conds.push(c(Order::Acceleration, &zero, &b.a0));
    }
    conds.push(c(Order::Position, &b.tf, &b.qf));
    conds.push(c(Order::Velocity, &b.tf, &b.vf));
    if profile == Profile::Quintic {
        conds.push(c(Order::Acceleration, &b.tf, &b.af));
    }
    let seg = solve(conds, zero, b.tf.clone())?;
    finish(profile, t, vec![seg], None, &[])
}

/// Cubic segments through knots (t_k, q_k, v_k): each segment meets the position and velocity
/// at both of its ends.
pub(crate) fn via_cubic(
    knots: &[(Poly, Poly, Poly)],
    t: &Symbol,
) -> Result<Trajectory, TrajectoryError> {
    let mut segs = Vec::new();
    for w in knots.windows(2) {
        let ((t0, q0, v0), (t1, q1, v1)) = (&w[0], &w[1]);
        let conds = vec![
            Condition {
                order: Order::Position,
                at: t0.clone(),
                value: q0.clone(),
            },
            Condition {
                order: Order::Velocity,
                at: t0.clone(),
                value: v0.clone(),
            },
            Condition {
                order: Order::Position,
                at: t1.clone(),
                value: q1.clone(),
            },
            Condition {
                order: Order::Velocity,
                at: t1.clone(),
                value: v1.clone(),
            },
        ];
        segs.push(solve(conds, t0.clone(), t1.clone())?);
    }
    finish(
        Profile::Cubic,
        t,
        segs,
        None,
        &[Order::Position, Order::Velocity],
    )
}

/// Craig's rule for the velocity at a via point: zero where the slopes of the neighbouring
/// segments change sign, else their average; `None` unless the values are numbers.
pub(crate) fn via_velocity(
    prev: (&Poly, &Poly),
    here: (&Poly, &Poly),
    next: (&Poly, &Poly),
) -> Option<Poly> {
    let num = |p: &Poly| p.as_constant();
    let slope = |a: (&Poly, &Poly), b: (&Poly, &Poly)| -> Option<Number> {
        let dq = &num(b.1)? - &num(a.1)?;
        let dt = &num(b.0)? - &num(a.0)?;
        Some(&dq * &dt.inverse()?)
    };
    let (d1, d2) = (slope(prev, here)?, slope(here, next)?);
    use std::cmp::Ordering::*;
    let v = match (d1.signum(), d2.signum()) {
        (Greater, Greater) | (Less, Less) => &(&d1 + &d2) * &Number::ratio(1, 2),
        _ => Number::zero(),
    };
    Some(Poly::constant(v))
}

/// LSPB from q0 to qf in tf with cruise velocity v (numbers, checked by the caller): the blend
/// time t_b = (q0 − qf + v·tf)/v and acceleration a = v/t_b, three pieces.
pub(crate) fn lspb(
    q0: &Number,
    qf: &Number,
    tf: &Number,
    v: &Number,
    t: &Symbol,
) -> Result<Trajectory, TrajectoryError> {
    let inv_v = v.inverse().ok_or(TrajectoryError::Check)?;
    let tb = &(&(q0 - qf) + &(v * tf)) * &inv_v;
    let a = v * &tb.inverse().ok_or(TrajectoryError::Check)?;
    let half = Number::ratio(1, 2);
    let k = |n: Number| Poly::constant(n);
    let piece = |start: Number, end: Number, c: Vec<Number>| Segment {
        start: k(start),
        end: k(end),
        coefficients: c.into_iter().map(k).collect(),
        conditions: Vec::new(),
        system: None,
    };
    let t2 = tf - &tb;
    let segs = vec![
        piece(
            Number::zero(),
            tb.clone(),
            vec![q0.clone(), Number::zero(), &a * &half],
        ),
        piece(
            tb.clone(),
            t2.clone(),
            vec![&(&(qf + q0) - &(v * tf)) * &half, v.clone()],
        ),
        piece(
            t2,
            tf.clone(),
            vec![qf - &(&(&a * &half) * &(tf * tf)), &a * tf, -&(&a * &half)],
        ),
    ];
    let bounds = [
        (0usize, Order::Position, Poly::zero(), k(q0.clone())),
        (0, Order::Velocity, Poly::zero(), Poly::zero()),
        (2, Order::Position, k(tf.clone()), k(qf.clone())),
        (2, Order::Velocity, k(tf.clone()), Poly::zero()),
        (1, Order::Velocity, k(tb.clone()), k(v.clone())),
    ];
    let mut tr = finish(
        Profile::Lspb,
        t,
        segs,
        Some((k(tb), k(a))),
        &[Order::Position, Order::Velocity],
    )?;
    for (s, order, at, want) in bounds {
        let got = tr.segments[s].value_at(order, &at)?;
        tr.checks.push(Check {
            segments: (s, s),
            order,
            at,
            left: got,
            right: want,
        });
    }
    prove(&tr)?;
    Ok(tr)
}

/// The checks of every condition and junction, proven.
fn finish(
    profile: Profile,
    t: &Symbol,
    segments: Vec<Segment>,
    blend: Option<(Poly, Poly)>,
    continuity: &[Order],
) -> Result<Trajectory, TrajectoryError> {
    let mut checks = Vec::new();
    for (k, s) in segments.iter().enumerate() {
        for c in &s.conditions {
            checks.push(Check {
                segments: (k, k),
                order: c.order,
                at: c.at.clone(),
                left: s.value_at(c.order, &c.at)?,
                right: c.value.clone(),
            });
        }
    }
    for k in 1..segments.len() {
        let (a, b) = (&segments[k - 1], &segments[k]);
        for &order in continuity {
            checks.push(Check {
                segments: (k - 1, k),
                order,
                at: a.end.clone(),
                left: a.value_at(order, &a.end)?,
                right: b.value_at(order, &b.start)?,
            });
        }
    }
    let _ = (profile, t);
    let tr = Trajectory {
        segments,
        checks,
        blend,
    };
    prove(&tr)?;
    Ok(tr)
}

fn prove(tr: &Trajectory) -> Result<(), TrajectoryError> {
    if tr.checks.iter().all(|c| c.left == c.right) {
        Ok(())
    } else {
        Err(TrajectoryError::Check)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn e(s: &str) -> Poly {
        value(s).unwrap().expand().unwrap()
    }

    fn bounds(q0: &str, qf: &str, tf: &str, v0: &str, vf: &str, a0: &str, af: &str) -> Bounds {
        Bounds {
            q0: e(q0),
            qf: e(qf),
            tf: e(tf),
            v0: e(v0),
            vf: e(vf),
            a0: e(a0),
            af: e(af),
        }
    }

    #[test]
    fn cubic_and_quintic_meet_their_conditions() {
        let t = Symbol::new("t");
        // Craig's example 7.1: 15° to 75° in 3 s at rest: a2 = 20, a3 = −4.44….
        let c = polynomial(
            Profile::Cubic,
            &bounds("15", "75", "3", "0", "0", "0", "0"),
            &t,
        )
        .unwrap();
        let a = &c.segments[0].coefficients;
        assert_eq!(a[0], e("15"));
        assert_eq!(a[1], e("0"));
        assert_eq!(a[2], e("20"));
        assert_eq!(a[3], e("-40/9"));
        // Symbolic: a2 = 3(qf − q0)/tf² − (2v0 + vf)/tf, a3 = −2(qf − q0)/tf³ + (v0 + vf)/tf².
        let s = polynomial(
            Profile::Cubic,
            &bounds("q0", "qf", "tf", "v0", "vf", "0", "0"),
            &t,
        )
        .unwrap();
        let a = &s.segments[0].coefficients;
        assert_eq!(a[2], e("3*(qf - q0)/tf^2 - (2*v0 + vf)/tf"));
        assert_eq!(a[3], e("-2*(qf - q0)/tf^3 + (v0 + vf)/tf^2"));
        assert_eq!(s.checks.len(), 4);
        let q = polynomial(
            Profile::Quintic,
            &bounds("q0", "qf", "tf", "0", "0", "0", "0"),
            &t,
        )
        .unwrap();
        let a = &q.segments[0].coefficients;
        assert_eq!(a[3], e("10*(qf - q0)/tf^3"));
        assert_eq!(a[4], e("-15*(qf - q0)/tf^4"));
        assert_eq!(a[5], e("6*(qf - q0)/tf^5"));
        assert_eq!(q.checks.len(), 6);
    }

    #[test]
    fn a_duration_that_is_a_sum_is_refused() {
        let t = Symbol::new("t");
        let r = polynomial(
            Profile::Cubic,
            &bounds("0", "1", "T1 + T2", "0", "0", "0", "0"),
            &t,
        );
        assert!(matches!(r, Err(TrajectoryError::Singular(_))));
    }

    #[test]
    fn lspb_blends_continuously() {
        let t = Symbol::new("t");
        let n = |s: &str| e(s).as_constant().unwrap();
        // 0 to 40 in 4 s at 15/s: t_b = (0 − 40 + 60)/15 = 4/3, a = 45/4.
        let tr = lspb(&n("0"), &n("40"), &n("4"), &n("15"), &t).unwrap();
        let (tb, a) = tr.blend.clone().unwrap();
        assert_eq!(tb, e("4/3"));
        assert_eq!(a, e("45/4"));
        assert!(tr.checks.iter().all(|c| c.left == c.right));
        assert_eq!(tr.segments.len(), 3);
    }

    #[test]
    fn via_points_join_in_position_and_velocity() {
        let t = Symbol::new("t");
        let k = |a: &str, b: &str, c: &str| (e(a), e(b), e(c));
        let knots = [k("0", "0", "0"), k("1", "20", "15"), k("3", "50", "0")];
        let tr = via_cubic(&knots, &t).unwrap();
        assert_eq!(tr.segments.len(), 2);
        // 2 × 4 conditions and 2 junction checks.
        assert_eq!(tr.checks.len(), 10);
        let v = via_velocity((&e("0"), &e("0")), (&e("1"), &e("20")), (&e("3"), &e("50"))).unwrap();
        assert_eq!(v, e("35/2"));
        let v = via_velocity((&e("0"), &e("0")), (&e("1"), &e("20")), (&e("3"), &e("10"))).unwrap();
        assert!(v.is_zero());
    }
}
