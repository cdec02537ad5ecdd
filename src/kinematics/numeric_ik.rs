//! Numeric inverse kinematics for any DH chain, for the chains that have no closed form here:
//! damped least squares (Levenberg–Marquardt damping) on the pose error, with the geometric
//! Jacobian computed numerically from the frames. It reports convergence, the iterations and
//! the residual honestly, and only claims a solution that the independent forward kinematics
//! ([`numeric_chain`]) confirms.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Rotation3, Vector3};

use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Ends, Joint};
use crate::kinematics::dh_float::{numeric_chain, numeric_frame, numeric_link};

/// Settings of the solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// The most iterations (accepted or rejected steps).
    pub(crate) max_iterations: usize,
    /// Converged when the residual is at most this.
    pub(crate) tolerance: f64,
    /// The initial damping λ; it shrinks after a good step and grows after a bad one.
    pub(crate) damping: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            max_iterations: 500,
            tolerance: 1e-10,
            damping: 1e-2,
        }
    }
}

/// The outcome: the joint values reached, and whether they solve the problem.
#[derive(Clone, Debug, PartialEq)]
pub struct NumericIk {
    /// True only when forward kinematics confirms the residual is within the tolerance.
    pub converged: bool,
    pub(crate) iterations: usize,
    /// ‖(position error, orientation error)‖ at `joints`, recomputed by forward kinematics.
    pub residual: f64,
    /// The joint values found, one a joint.
    pub joints: Vec<f64>,
}

/// The pose error of `t` against `target`: position difference and the rotation vector of
/// R_target·Rᵀ, both in the base frame.
pub fn pose_error(t: &Matrix4<f64>, target: &Matrix4<f64>) -> [f64; 6] {
    let dp = target.fixed_view::<3, 1>(0, 3) - t.fixed_view::<3, 1>(0, 3);
    let r: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into_owned();
    let rt: Matrix3<f64> = target.fixed_view::<3, 3>(0, 0).into_owned();
    let w = Rotation3::from_matrix(&(rt * r.transpose())).scaled_axis();
    [dp[0], dp[1], dp[2], w[0], w[1], w[2]]
}

fn norm(e: &[f64; 6]) -> f64 {
    e.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The value of every symbol: joint variables from `q` (in link order), others from `params`.
fn values<'a>(
    vars: &'a [Symbol],
    q: &'a [f64],
    params: &'a dyn Fn(&Symbol) -> f64,
) -> impl Fn(&Symbol) -> f64 + 'a {
    move |s: &Symbol| match vars.iter().position(|v| v == s) {
        Some(i) => q[i],
        None => params(s),
    }
}

/// The frames 0 … n of the chain, numerically.
fn frames(chain: &Chain, value: &dyn Fn(&Symbol) -> f64) -> Vec<Matrix4<f64>> {
    let mut out = vec![Matrix4::identity()];
    for l in &chain.links {
        let next = out.last().expect("frame 0") * numeric_link(l, chain.convention, value);
        out.push(next);
    }
    out
}

/// The 6×n geometric Jacobian at a configuration, from the numeric frames.
pub fn numeric_jacobian(chain: &Chain, value: &dyn Fn(&Symbol) -> f64) -> DMatrix<f64> {
    numeric_jacobian_world(chain, &Ends::default(), value)
}

/// The 6×n geometric Jacobian of the tool frame's origin in the world frame (base·⁰T_n·tool),
/// from the numeric frames: each joint's axis and origin carried by the base, the point moved
/// by the tool's offset.
pub fn numeric_jacobian_world(
    chain: &Chain,
    ends: &Ends,
    value: &dyn Fn(&Symbol) -> f64,
) -> DMatrix<f64> {
    let base = ends
        .base
        .as_ref()
        .map_or_else(Matrix4::identity, |b| numeric_frame(b, value));
    let mut fs = frames(chain, value);
    for f in &mut fs {
        *f = base * *f;
    }
    let mut last = *fs.last().expect("frame n");
    if let Some(t) = &ends.tool {
        last *= numeric_frame(t, value);
    }
    let end: Vector3<f64> = last.fixed_view::<3, 1>(0, 3).into_owned();
    let joints: Vec<(usize, &crate::kinematics::dh::Link)> = chain
        .links
        .iter()
        .enumerate()
        .filter(|(_, l)| l.variable.is_some())
        .collect();
    let mut j = DMatrix::zeros(6, joints.len());
    for (c, (i, l)) in joints.iter().enumerate() {
        let f = match chain.convention {
            Convention::Standard => &fs[*i],
            Convention::Modified => &fs[i + 1],
        };
        let z: Vector3<f64> = f.fixed_view::<3, 1>(0, 2).into_owned();
        let o: Vector3<f64> = f.fixed_view::<3, 1>(0, 3).into_owned();
        let var = l.variable.as_ref().expect("a joint");
        let (lin, ang) = if l.joint == Joint::Prismatic {
            // ∂d/∂q by a central difference: d is linear in q, so this is exact up to rounding.
            let at = |h: f64| move |s: &Symbol| if s == var { value(s) + h } else { value(s) };
            let rate = (l.d.eval(&at(0.5)) - l.d.eval(&at(-0.5))) / 1.0;
            (z * rate, Vector3::zeros())
        } else {
            let rate = l.theta.coefficient(var) as f64;
            (z.cross(&(end - o)) * rate, z * rate)
        };
        for r in 0..3 {
            j[(r, c)] = lin[r];
            j[(r + 3, c)] = ang[r];
        }
    }
    j
}

/// Solves for joint values (in link order of the chain's variables) that put the last frame
/// at `target`, starting from `start`; `params` gives the constant parameters.
pub fn solve(
    chain: &Chain,
    params: &dyn Fn(&Symbol) -> f64,
    target: &Matrix4<f64>,
    start: &[f64],
    options: Options,
) -> NumericIk {
    let vars = chain.variables();
    let n = vars.len();
    let mut q: Vec<f64> = start.iter().copied().take(n).collect();
    q.resize(n, 0.0);
    let residual_at = |q: &[f64]| {
        let v = values(&vars, q, params);
        norm(&pose_error(&numeric_chain(chain, &v), target))
    };
    let mut err = {
        let v = values(&vars, &q, params);
        pose_error(&numeric_chain(chain, &v), target)
    };
    let mut res = norm(&err);
    let mut lambda = options.damping;
    let mut iterations = 0;
    while iterations < options.max_iterations && res > options.tolerance && res.is_finite() {
        iterations += 1;
        let j = numeric_jacobian(chain, &values(&vars, &q, params));
        let e = DVector::from_row_slice(&err);
        // Δq = (JᵀJ + λ² I)⁻¹ Jᵀ e, the joint-space form of Jᵀ (J Jᵀ + λ² I)⁻¹ e.
        let jt = j.transpose();
        let normal = &jt * &j + DMatrix::identity(n, n) * (lambda * lambda);
        let Some(dq) = normal.lu().solve(&(&jt * e)) else {
            lambda *= 10.0;
            continue;
        };
        let trial: Vec<f64> = q.iter().zip(dq.iter()).map(|(a, b)| a + b).collect();
        let terr = pose_error(
            &numeric_chain(chain, &values(&vars, &trial, params)),
            target,
        );
        let tres = norm(&terr);
        if tres.is_finite() && tres < res {
            q = trial;
            err = terr;
            res = tres;
            lambda = (lambda / 10.0).max(1e-9);
        } else {
            lambda = (lambda * 10.0).min(1e6);
            if lambda >= 1e6 && tres >= res {
                break; // stuck: no step improves the residual
            }
        }
    }
    // Recompute with the independent forward kinematics before claiming anything.
    let residual = residual_at(&q);
    NumericIk {
        converged: residual.is_finite() && residual <= options.tolerance,
        iterations,
        residual,
        joints: q,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::{angle, value};
    use crate::kinematics::dh::Link;

    #[test]
    fn planar_arm_reaches_a_pose() {
        let rows = [("1", "theta1"), ("0.8", "theta2"), ("0.5", "theta3")];
        let links = rows
            .iter()
            .map(|(a, t)| {
                Link::new(
                    Joint::Revolute,
                    value(a).unwrap(),
                    angle("0").unwrap(),
                    value("0").unwrap(),
                    angle(t).unwrap(),
                )
                .unwrap()
            })
            .collect();
        let chain = Chain {
            convention: Convention::Standard,
            links,
        };
        let vars = chain.variables();
        let goal = [0.3, -0.7, 1.1];
        let none = |_: &Symbol| f64::NAN;
        let target = numeric_chain(&chain, &values(&vars, &goal, &none));
        let out = solve(&chain, &none, &target, &[0.0, 0.5, 0.0], Options::default());
        assert!(out.converged, "{out:?}");
        assert!(out.residual <= 1e-10);
        // A pose out of reach is reported as a failure with a finite residual.
        let mut far = target;
        far[(0, 3)] = 10.0;
        let out = solve(&chain, &none, &far, &[0.0, 0.5, 0.0], Options::default());
        assert!(!out.converged && out.residual.is_finite());
    }
}
