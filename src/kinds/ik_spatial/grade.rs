//! Grading an ik-spatial answer: the joint values (`angles`, an optional `branch`) put back
//! through the forward kinematics of the arm, and the named mistakes of six-joint inverse
//! kinematics (`mistakes.rs` declares and makes them).

use super::IkSpatial;
use super::derive::{SpatialResult, proven_exactly, setup};
use super::mistakes::{self, MISTAKES};
use crate::kinematics::dh_float::{numeric_frame, numeric_world};
use crate::kinematics::ik_spatial::branches::JointValue as Joint;
use crate::kinematics::ik_spatial::value::Val;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{
    AnswerKey, GivenJoint, Graded, IkBranch, IkSolutions, Mistake, Reach, Rows,
};

impl Graded for IkSpatial {
    const MISTAKES: &'static [Mistake] = MISTAKES;
    const ANGLES: bool = true;

    fn target(_r: &SpatialResult, key: AnswerKey) -> Result<Rows, String> {
        Err(key.missing(Self::NAME))
    }

    fn answer_changed(right: &SpatialResult, wrong: &SpatialResult) -> bool {
        right.solutions != wrong.solutions
    }

    fn mistaken_results(&self, right: &SpatialResult, m: Mistake) -> Option<SpatialResult> {
        mistakes::mistaken(self, right, m)
    }

    fn ik_solutions(r: &SpatialResult) -> Option<IkSolutions> {
        Some(IkSolutions {
            reachable: r.reachable,
            branches: (r.solutions.iter())
                .map(|s| IkBranch {
                    name: s.branch.clone(),
                    joints: s.joints.clone(),
                })
                .collect(),
        })
    }

    fn reach(&self, joints: &[(String, GivenJoint)]) -> Option<Reach> {
        reach(self, joints)
    }
}

/// The forward kinematics of an answer's joint values against the target: exactly where every
/// value and the pose are exact (the closed form ⁰T₆ at the exact values), and in floating
/// point (the world transform base·⁰T₆·tool against T, the position's difference relative to
/// the arm's size).
fn reach(p: &IkSpatial, given: &[(String, GivenJoint)]) -> Option<Reach> {
    let set = setup(p);
    let arm = &p.arm;
    let mut joints = Vec::with_capacity(arm.joints.len());
    let mut floats = Vec::with_capacity(arm.joints.len());
    let mut all_exact = true;
    for (k, q) in arm.joints.iter().enumerate() {
        let (_, g) = given.iter().find(|(n, _)| n == q.name())?;
        let (float, joint) = match (g, arm.prismatic[k]) {
            (GivenJoint::Angle { rad, cos_sin }, false) => {
                let (c, s) = match cos_sin {
                    Some((c, s)) => (Val::exact(c.clone()), Val::exact(s.clone())),
                    None => {
                        all_exact = false;
                        (Val::float(rad.cos()), Val::float(rad.sin()))
                    }
                };
                (*rad, Joint::Angle { c, s, rad: *rad })
            }
            (GivenJoint::Length { value, exact }, true) => {
                all_exact &= exact.is_some();
                let v = match exact {
                    Some(n) => Val::exact(n.clone()),
                    None => Val::float(*value),
                };
                (*value, Joint::Length(v))
            }
            // A value of the other sort (a length for an angle): radians, or metres.
            (GivenJoint::Angle { rad: x, .. }, true) | (GivenJoint::Length { value: x, .. }, false) => {
                all_exact = false;
                let v = if arm.prismatic[k] {
                    Joint::Length(Val::float(*x))
                } else {
                    Joint::Angle {
                        c: Val::float(x.cos()),
                        s: Val::float(x.sin()),
                        rad: *x,
                    }
                };
                (*x, v)
            }
        };
        floats.push(float);
        joints.push(joint);
    }
    let pose_exact = set.pose.iter().flatten().all(Val::is_exact);
    let exact = (all_exact && pose_exact).then(|| proven_exactly(p, &set.env, &set.pose, &joints));
    let value = |s: &crate::algebra::symbol::Symbol| match arm.joints.iter().position(|v| v == s) {
        Some(i) => floats[i],
        None => p.values.float_of(s),
    };
    let got = numeric_world(&p.chain, &p.ends, &value);
    let want = numeric_frame(&p.target, &|s| p.values.float_of(s));
    let mut error: f64 = 0.0;
    for i in 0..3 {
        for j in 0..4 {
            let d = (got[(i, j)] - want[(i, j)]).abs();
            let d = if j == 3 { d / set.scale.max(1.0) } else { d };
            error = if d.is_nan() { f64::INFINITY } else { error.max(d) };
        }
    }
    Some(Reach { exact, error })
}

#[cfg(test)]
mod tests;
