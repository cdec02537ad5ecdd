//! What the six-joint solution is made of: the branch of each choice (shoulder, elbow, wrist),
//! a joint value, the families and solutions, the steps of the derivation and the pose.

use super::super::position::{QuadraticRoots, SinusoidRoots};
use super::super::value::{Env, Val};
use crate::algebra::symbol::Symbol;

/// The shoulder branch: the two roots of joint 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Shoulder {
    Left,
    Right,
    Front,
    Back,
    /// The two roots coincide (D = 0).
    Single,
    /// The wrist centre is on axis 1: every q1 is a solution (shown at q1 = 0).
    Free,
}

/// The elbow branch: the two roots of joint 3.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Elbow {
    Up,
    Down,
    /// One root, the point at the largest distance: the arm stretched out.
    Stretched,
    /// One root, the point at the smallest distance: the arm folded back.
    Folded,
    /// A prismatic joint out (d > 0) or reversed (d < 0); one root `BoomSingle`.
    BoomOut,
    BoomReversed,
    BoomSingle,
}

/// The wrist branch.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Wrist {
    NoFlip,
    Flip,
    /// The wrist lined up (sin θ5 = 0 for ZYZ): only a combination of the outer joints is
    /// fixed, a one-parameter family.
    Lined,
}

impl Shoulder {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Shoulder::Left => "shoulder-left",
            Shoulder::Right => "shoulder-right",
            Shoulder::Front => "shoulder-front",
            Shoulder::Back => "shoulder-back",
            Shoulder::Single => "shoulder-single",
            Shoulder::Free => "shoulder-free",
        }
    }
}

impl Elbow {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Elbow::Up => "elbow-up",
            Elbow::Down => "elbow-down",
            Elbow::Stretched => "elbow-stretched",
            Elbow::Folded => "elbow-folded",
            Elbow::BoomOut => "boom-out",
            Elbow::BoomReversed => "boom-reversed",
            Elbow::BoomSingle => "boom-single",
        }
    }
}

impl Wrist {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Wrist::NoFlip => "no-flip",
            Wrist::Flip => "flip",
            Wrist::Lined => "wrist-lined-up",
        }
    }
}

/// A branch: shoulder, elbow, wrist.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Branch {
    pub shoulder: Shoulder,
    pub elbow: Elbow,
    pub wrist: Wrist,
}

impl Branch {
    /// `shoulder-right/elbow-up/no-flip`.
    pub(crate) fn name(&self) -> String {
        format!(
            "{}/{}/{}",
            self.shoulder.name(),
            self.elbow.name(),
            self.wrist.name()
        )
    }
}

/// A joint's value in a solution: an angle by its cosine and sine (and in radians), or a
/// length.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum JointValue {
    Angle { c: Val, s: Val, rad: f64 },
    Length(Val),
}

impl JointValue {
    /// The angle of a cosine and sine, in (−π, π] (atan2 of −0 gives −π, written π here).
    pub(super) fn angle(c: Val, s: Val) -> JointValue {
        let mut rad = s.float.atan2(c.float);
        if rad == -std::f64::consts::PI {
            rad = std::f64::consts::PI;
        }
        if rad == 0.0 {
            rad = 0.0;
        }
        JointValue::Angle { c, s, rad }
    }

    pub(super) fn zero_angle() -> JointValue {
        JointValue::angle(Val::int(1), Val::int(0))
    }

    /// The value in floating point: radians or the length.
    pub(crate) fn float(&self) -> f64 {
        match self {
            JointValue::Angle { rad, .. } => *rad,
            JointValue::Length(v) => v.float,
        }
    }

    pub(super) fn set(&self, env: &mut Env, q: &Symbol) {
        match self {
            JointValue::Angle { c, s, .. } => env.set_angle(q, c.clone(), s.clone()),
            JointValue::Length(v) => env.set(q, v.clone()),
        }
    }
}

/// A family of solutions: a joint that may take any value (shown at 0), and, for the wrist
/// lined up, the joint that follows it: q_follow = base + k·q_free.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Family {
    pub(crate) free: usize,
    pub(crate) follows: Option<(usize, f64, i64)>,
}

/// One solution (a representative for a family).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Solution {
    pub(crate) branch: Branch,
    pub(crate) joints: Vec<JointValue>,
    pub(crate) families: Vec<Family>,
}

/// The arm's reach problem at one root of joint 1: |point|² = N against the norm's reading.
#[derive(Clone, Debug)]
pub(crate) struct ReachStep {
    /// The point in frame 1 at these numbers, and N = its squared distance from the centre
    /// (frame 1's origin, or a point of axis 2).
    pub(crate) point: [Val; 3],
    pub(crate) n: Val,
    /// K0, K1, K2 at the numbers.
    pub(crate) k: [Val; 3],
    pub(crate) roots: ReachRoots,
}

#[derive(Clone, Debug)]
pub(crate) enum ReachRoots {
    Revolute(SinusoidRoots),
    Prismatic(QuadraticRoots),
}

/// The second arm joint from the linear system at one root of the third: the right-hand
/// sides u_i − R_i, the coefficients P_i, Q_i and the value (or free when singular).
#[derive(Clone, Debug)]
pub(crate) struct LinearStep {
    pub(crate) rhs: [Val; 2],
    pub(crate) p: [Val; 2],
    pub(crate) q: [Val; 2],
    pub(crate) value: JointValue,
    pub(crate) free: bool,
}

/// The wrist at one position: the matrix it must make (³R₆, or the row of ¹R₆) and u² (the
/// squared outer function of the middle joint).
#[derive(Clone, Debug)]
pub(crate) struct WristStep {
    pub(crate) matrix: Vec<Vec<Val>>,
    pub(crate) lined: bool,
    /// (wrist branch, the joints it gives as (joint index, value), in joint order).
    pub(crate) branches: Vec<(Wrist, Vec<(usize, JointValue)>)>,
    /// Where lined up: the angle F the outer joints turn together by, and its form.
    pub(crate) together: Option<(f64, crate::algebra::angle::AngleForm)>,
}

/// One position branch of the spherical method: q1, then q3 and q2, then the wrist.
#[derive(Clone, Debug)]
pub(crate) struct ArmStep {
    pub(crate) shoulder: Shoulder,
    pub(crate) q1: JointValue,
    pub(crate) reach: ReachStep,
    pub(crate) elbows: Vec<(Elbow, JointValue, LinearStep, WristStep)>,
}

/// One branch of the parallel-axes method after q1: q5, q6, then the planar problem.
#[derive(Clone, Debug)]
pub(crate) struct PlanarStep {
    pub(crate) wrist: Wrist,
    pub(crate) q5: JointValue,
    pub(crate) q6: JointValue,
    pub(crate) q6_free: bool,
    pub(crate) reach: ReachStep,
    /// (elbow, q3, the linear step of q2, q4).
    pub(crate) elbows: Vec<(Elbow, JointValue, LinearStep, JointValue)>,
}

#[derive(Clone, Debug)]
pub(crate) struct ShoulderParallel {
    pub(crate) shoulder: Shoulder,
    pub(crate) q1: JointValue,
    /// Row k of (⁰R₁)ᵀ·R at the numbers.
    pub(crate) row: [Val; 3],
    pub(crate) planar: Vec<PlanarStep>,
}

#[derive(Clone, Debug)]
pub(crate) enum Steps {
    Spherical(Vec<ArmStep>),
    Parallel(Vec<ShoulderParallel>),
}

/// Why the target is out of reach, with the numbers.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Beyond {
    /// A·cos q1 + B·sin q1 = C has no root: √(A² + B²) < |C|, the wrist point nearer to
    /// axis 1 than the arm's offset from it.
    Shoulder { rho: f64, offset: f64 },
    /// The arm point at distance r from frame 1's origin, outside [r_min, r_max], at every root
    /// of joint 1.
    Arm { r: f64, r_min: f64, r_max: f64 },
}

/// Everything evaluated at one target.
#[derive(Clone, Debug)]
pub(crate) struct Solved {
    /// The wrist point ⁰p (the wrist centre, or the origin of frame 5).
    pub(crate) point: [Val; 3],
    pub(crate) shoulder: SinusoidRoots,
    pub(crate) steps: Steps,
    pub(crate) solutions: Vec<Solution>,
    pub(crate) beyond: Option<Beyond>,
}

/// The pose the chain must reach (⁰T₆, 3×4 at least) and the values of the table's symbols.
pub(crate) struct Pose<'a> {
    pub(crate) t: &'a [[Val; 4]; 3],
    pub(crate) params: &'a Env,
    /// The arm's size (Σ|a| + |d|), for the floating-point tolerances.
    pub(crate) scale: f64,
}
