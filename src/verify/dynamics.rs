//! The independent side of the dynamics checks: a numeric recursive Newton–Euler written with
//! nalgebra from the table's numbers (each link's transform built from its row by
//! `numeric_link`, the inertial data evaluated), in a form of its own: every vector in the
//! world frame, the accelerations carried from one joint axis to the next (not the symbolic
//! recursion's link frames), so that it shares no code path with the derivation it checks.
//!
//! From it: G = RNE(q, 0, 0), column j of M = RNE(q, 0, e_j) − G, C q̇ = RNE(q, q̇, 0) − G and
//! τ = RNE(q, q̇, q̈), compared with the derived forms at sampled states (`verify_dynamics`);
//! and M positive definite at the sampled configurations, by a Cholesky factorisation
//! (`positive_definite`).

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Vector3};

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Convention, Joint};
use crate::kinematics::dh_float::{numeric_frame, numeric_link};
use crate::kinematics::dynamics::{Arm, Coordinate};

use super::models::{Approx, bounded, bounded_point};
use super::numeric::eval_accurately;
use super::report::{Values, Verification, VerifyError};
use super::sample::{Sampler, lookup, sample_values};
use super::tally::{Pairs, Tally};

fn translation(t: &Matrix4<f64>) -> Vector3<f64> {
    Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)])
}

fn axis_z(t: &Matrix4<f64>) -> Vector3<f64> {
    Vector3::new(t[(0, 2)], t[(1, 2)], t[(2, 2)])
}

fn rotation(t: &Matrix4<f64>) -> Matrix3<f64> {
    t.fixed_view::<3, 3>(0, 0).into_owned()
}

/// The joint torques of the arm at the joint values `value` gives (with every other symbol of
/// the arm), joint rates `qd` and accelerations `qdd` (one a joint variable, in link order),
/// with gravity or without, by the recursive Newton–Euler algorithm in the world frame.
pub fn rne(arm: &Arm, value: Values, qd: &[f64], qdd: &[f64], gravity: bool) -> DVector<f64> {
    let chain = &arm.chain;
    let n = chain.links.len();
    let base = match &arm.ends.base {
        Some(f) => numeric_frame(f, value),
        None => Matrix4::identity(),
    };
    let mut frames = vec![base];
    for l in &chain.links {
        let next = frames[frames.len() - 1] * numeric_link(l, chain.convention, value);
        frames.push(next);
    }
    // Each link's joint: (index of its rate, the rate's factor ∂θ/∂q or ∂d/∂q).
    let mut joints: Vec<Option<(usize, f64)>> = Vec::with_capacity(n);
    let mut k = 0;
    for l in &chain.links {
        joints.push(l.variable.as_ref().map(|v| {
            let s = match l.joint {
                Joint::Prismatic => {
                    // d is linear in its variable: its change over a unit step.
                    let up = |x: &Symbol| if x == v { value(x) + 1.0 } else { value(x) };
                    l.d.eval(&up) - l.d.eval(value)
                }
                _ => l.theta.coefficient(v) as f64,
            };
            k += 1;
            (k - 1, s)
        }));
    }
    let g = if gravity {
        Vector3::new(
            arm.gravity[0].eval(value),
            arm.gravity[1].eval(value),
            arm.gravity[2].eval(value),
        )
    } else {
        Vector3::zeros()
    };
    // Outward: the angular velocity and acceleration of each body, and the acceleration of a
    // reference point of it (a point of its joint's axis).
    let (mut w, mut alpha) = (Vector3::zeros(), Vector3::zeros());
    let mut reference = translation(&frames[0]);
    let mut a_ref = -g;
    // Per body: (axis point, axis, F, N, centre of mass), all in the world frame.
    let mut bodies = Vec::with_capacity(n);
    for (i, l) in chain.links.iter().enumerate() {
        let axis_frame = match chain.convention {
            Convention::Standard => &frames[i],
            Convention::Modified => &frames[i + 1],
        };
        let (z, p) = (axis_z(axis_frame), translation(axis_frame));
        // The point of the previous body at p.
        let r = p - reference;
        let a_p = a_ref + alpha.cross(&r) + w.cross(&w.cross(&r));
        let (rate, accel) = match joints[i] {
            Some((j, s)) => (s * qd[j], s * qdd[j]),
            None => (0.0, 0.0),
        };
        match l.joint {
            Joint::Revolute => {
                let spin = z * rate;
                alpha += z * accel + w.cross(&spin);
                w += spin;
                a_ref = a_p;
            }
            Joint::Prismatic => {
                a_ref = a_p + z * accel + 2.0 * w.cross(&(z * rate));
            }
            Joint::Fixed => a_ref = a_p,
        }
        reference = p;
        let body = &arm.bodies[i];
        let t = &frames[i + 1];
        let com_local = Vector3::new(
            body.com[0].eval(value),
            body.com[1].eval(value),
            body.com[2].eval(value),
        );
        let c = (t * com_local.push(1.0)).xyz();
        let rc = c - reference;
        let a_c = a_ref + alpha.cross(&rc) + w.cross(&w.cross(&rc));
        let m = body.mass.eval(value);
        let inertia = Matrix3::from_fn(|r, k| body.inertia[r][k].eval(value));
        let rot = rotation(t);
        let iw = rot * inertia * rot.transpose();
        let force = a_c * m;
        let moment = iw * alpha + w.cross(&(iw * w));
        bodies.push((p, z, force, moment, c));
    }
    // Inward: the force and the moment about the axis point that each body's predecessor exerts.
    let mut tau = DVector::zeros(k);
    let (mut f_next, mut n_next) = (Vector3::zeros(), Vector3::zeros());
    let mut p_next = Vector3::zeros();
    for i in (0..n).rev() {
        let (p, z, force, moment, c) = bodies[i];
        let f = force + f_next;
        let nm = moment + (c - p).cross(&force) + n_next + (p_next - p).cross(&f_next);
        if let Some((j, s)) = joints[i] {
            tau[j] = s * match chain.links[i].joint {
                Joint::Prismatic => z.dot(&f),
                _ => z.dot(&nm),
            };
        }
        f_next = f;
        n_next = nm;
        p_next = p;
    }
    tau
}

/// The derived forms the numeric check compares: M, C q̇, G and τ, in textbook form.
pub(crate) struct Forms<'a> {
    pub(crate) mass: &'a Matrix<Expr>,
    pub(crate) velocity: &'a [Expr],
    pub(crate) gravity: &'a [Expr],
    pub(crate) torque: &'a [Expr],
}

/// The symbols to sample for an arm's check: every symbol of its chain, bodies, gravity and
/// base frame, the joint rates and accelerations; and those sampled over [−π, π) (the angles,
/// and the rates and accelerations, so that they take both signs).
pub(crate) fn dynamics_symbols(arm: &Arm, coords: &[Coordinate]) -> (Vec<Symbol>, Vec<Symbol>) {
    let (mut symbols, mut angles) = super::sample::chain_symbols(&arm.chain);
    let (es, ea) = arm.ends.symbols();
    symbols.extend(es);
    angles.extend(ea);
    for b in &arm.bodies {
        for e in b.exprs() {
            symbols.extend(e.symbols());
        }
    }
    for e in &arm.gravity {
        symbols.extend(e.symbols());
    }
    for c in coords {
        for s in [&c.qd, &c.qdd] {
            symbols.push(s.clone());
            angles.push(s.clone());
        }
    }
    for v in [&mut symbols, &mut angles] {
        v.sort();
        v.dedup();
    }
    (symbols, angles)
}

fn column(v: &[f64]) -> DMatrix<f64> {
    DMatrix::from_column_slice(v.len(), 1, v)
}

/// The numeric check of the dynamics: at sampled states (the joint values, rates and
/// accelerations and every other symbol), M, C q̇, G and τ evaluated from the derived forms agree
/// with the numeric recursive Newton–Euler ([`rne`]) to the tolerance, relative.
pub(crate) fn verify_dynamics(
    arm: &Arm,
    coords: &[Coordinate],
    forms: &Forms,
    tally: Tally,
) -> Result<Verification, VerifyError> {
    let (symbols, angles) = dynamics_symbols(arm, coords);
    let n = coords.len();
    let pairs = |value: Values| -> Pairs {
        let qd: Vec<f64> = coords.iter().map(|c| value(&c.qd)).collect();
        let qdd: Vec<f64> = coords.iter().map(|c| value(&c.qdd)).collect();
        let zero = vec![0.0; n];
        let g = rne(arm, value, &zero, &zero, true);
        let mut m = DMatrix::zeros(n, n);
        for j in 0..n {
            let mut e = zero.clone();
            e[j] = 1.0;
            // Without gravity, not τ − G: the difference would leave G's rounding in M.
            let col = rne(arm, value, &zero, &e, false);
            m.set_column(j, &col);
        }
        let h = rne(arm, value, &qd, &zero, false);
        let tau = rne(arm, value, &qd, &qdd, true);
        // The derived forms with the bound on each entry's rounding ([`bounded`]). The numeric
        // Newton–Euler has no bound of its own: its sums of forces and moments cancel, so an
        // entry can be far smaller than what it was summed from. Its rounding is taken as
        // 64·n ulps of the largest quantity at the state (M, C q̇, G, τ), on every entry.
        let largest = (m.iter().chain(h.iter()).chain(g.iter()).chain(tau.iter()))
            .fold(0.0f64, |a, x| a.max(x.abs()));
        let ulps = 64.0 * n as f64 * (f64::EPSILON / 2.0) * largest;
        let with_bound = |value: DMatrix<f64>| Approx {
            error: DMatrix::from_element(value.nrows(), value.ncols(), ulps),
            value,
        };
        let vec_of = |v: &[Expr]| bounded_point(v, None, value);
        let rne = |v: &[f64]| with_bound(column(v));
        vec![
            (bounded(forms.mass, value), with_bound(m)),
            (vec_of(forms.velocity), rne(h.as_slice())),
            (vec_of(forms.gravity), rne(g.as_slice())),
            (vec_of(forms.torque), rne(tau.as_slice())),
        ]
    };
    tally.numeric(&symbols, &angles, &pairs)
}

/// What the positive-definiteness check found: the configurations where M was factored, and
/// those skipped because the sampled parameters were not physical (a negative mass, or an
/// inertia with symbols sampled to a tensor that is not positive semi-definite).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Definite {
    pub(crate) factored: usize,
    pub(crate) skipped: usize,
}

/// M is positive definite at the sampled configurations: its Cholesky factorisation (nalgebra)
/// exists at each. `Err` with the sample where it does not.
pub(crate) fn positive_definite(
    arm: &Arm,
    coords: &[Coordinate],
    mass: &Matrix<Expr>,
) -> Result<Definite, usize> {
    let (symbols, angles) = dynamics_symbols(arm, coords);
    let samples = super::sample::sample_count(&symbols);
    let mut rng = Sampler::new(0x6d61_7373_6d61_7472);
    let n = coords.len();
    let mut out = Definite {
        factored: 0,
        skipped: 0,
    };
    for sample in 0..samples {
        let values = sample_values(&symbols, &angles, &mut rng);
        let value = lookup(&values);
        let physical = arm.bodies.iter().all(|b| {
            let m = b.mass.eval(&value);
            let i = Matrix3::from_fn(|r, k| b.inertia[r][k].eval(&value));
            let least = i.symmetric_eigenvalues().min();
            m >= 0.0 && least >= -1e-12 * i.norm().max(1.0)
        });
        if !physical {
            out.skipped += 1;
            continue;
        }
        let m = DMatrix::from_fn(n, n, |i, j| eval_accurately(mass.get(i, j), &value));
        if nalgebra::Cholesky::new(m).is_none() {
            return Err(sample);
        }
        out.factored += 1;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::dynamics::tests::{CRAIG_6_60, craig_2r};

    /// The numeric check of Craig's two-link arm (M, C q̇ and G written out by hand, τ his
    /// eq. 6.60), with `delta` added to one entry of one form.
    fn check(delta: Option<(&str, usize, &str)>) -> Result<Verification, VerifyError> {
        let v = |e: &str| crate::algebra::lower::value(e).unwrap();
        let mut mass = [
            "m2*l2^2 + 2*m2*l1*l2*cos(theta2) + (m1 + m2)*l1^2",
            "m2*l2^2 + m2*l1*l2*cos(theta2)",
            "m2*l2^2 + m2*l1*l2*cos(theta2)",
            "m2*l2^2",
        ]
        .map(v);
        let mut velocity = [
            "-m2*l1*l2*sin(theta2)*thetadot2^2 - 2*m2*l1*l2*sin(theta2)*thetadot1*thetadot2",
            "m2*l1*l2*sin(theta2)*thetadot1^2",
        ]
        .map(v);
        let mut gravity = [
            "m2*l2*g*cos(theta1 + theta2) + (m1 + m2)*l1*g*cos(theta1)",
            "m2*l2*g*cos(theta1 + theta2)",
        ]
        .map(v);
        let mut torque = CRAIG_6_60.map(v);
        if let Some((form, k, d)) = delta {
            let e = match form {
                "M" => &mut mass[k],
                "C" => &mut velocity[k],
                "G" => &mut gravity[k],
                _ => &mut torque[k],
            };
            *e = Expr::add(vec![e.clone(), v(d)]);
        }
        let [m11, m12, m21, m22] = mass;
        let mass = Matrix::from_rows(vec![vec![m11, m12], vec![m21, m22]]);
        let arm = craig_2r(Convention::Standard);
        let coords = arm.coordinates().unwrap();
        let forms = Forms {
            mass: &mass,
            velocity: &velocity,
            gravity: &gravity,
            torque: &torque,
        };
        verify_dynamics(&arm, &coords, &forms, Tally::default())
    }

    #[test]
    fn the_forms_pass_and_a_wrong_entry_fails() {
        let v = check(None).unwrap();
        assert!(v.max_error < 1e-12, "{}", v.max_error);
        for (form, k, d) in [
            ("M", 1, "m2*l2^2/1000000000"),
            ("C", 0, "thetadot1/1000000000"),
            ("G", 1, "g*l1/1000000000"),
            ("tau", 0, "m1/1000000000"),
        ] {
            assert!(
                matches!(check(Some((form, k, d))), Err(VerifyError::Numeric { .. })),
                "{form}[{k}] off by {d}"
            );
        }
    }

    #[test]
    fn the_numeric_recursion_gives_craigs_two_link_arm() {
        for convention in [Convention::Standard, Convention::Modified] {
            let arm = craig_2r(convention);
            let vals = [
                ("theta1", 0.3),
                ("theta2", -1.1),
                ("l1", 1.2),
                ("l2", 0.7),
                ("m1", 2.0),
                ("m2", 1.5),
                ("g", 9.81),
                ("thetadot1", 0.4),
                ("thetadot2", -0.9),
                ("thetaddot1", 1.3),
                ("thetaddot2", 0.2),
            ];
            let value = |s: &Symbol| {
                vals.iter()
                    .find(|(n, _)| *n == s.name())
                    .map_or(f64::NAN, |(_, v)| *v)
            };
            let tau = rne(&arm, &value, &[0.4, -0.9], &[1.3, 0.2], true);
            for k in 0..2 {
                let want = crate::algebra::lower::value(CRAIG_6_60[k])
                    .unwrap()
                    .eval(&value);
                assert!(
                    (tau[k] - want).abs() < 1e-12 * want.abs().max(1.0),
                    "{convention:?} τ{k}"
                );
            }
        }
    }
}
