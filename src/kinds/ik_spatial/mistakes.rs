//! The named mistakes of an ik-spatial answer, each computed from the problem: every branch
//! solved (whatever branch the file asks for), and the joint vectors a student gets by the slip.
//!
//! - `atan-quadrant`: each joint whose cosine is negative is off by π (atan(s/c) for
//!   atan2(s, c)): all of them at once, then each alone.
//! - `wrist-centre-offset`: the wrist centre taken as p − d6·x (the wrong axis) or p + d6·z (the
//!   wrong sign) instead of p − d6·z, and the arm solved for it with the target's orientation
//!   (the pose whose true wrist centre is the mistaken one, solved by the same formulas).
//! - `wrong-euler-set`: ³R₆ at a solution's first three joints read with the textbook formulas
//!   of the other Euler set (ZYX for a ZYZ wrist, ZYZ for a ZYX one), the wrist's sign kept.
//! - `branches-mixed`: every joint vector whose values each belong to a solution but that is no
//!   solution; first each solution's arm with the wrist of its other elbow.
//!
//! A vector within the decimal tolerance of a solution, or of a vector of a mistake tried
//! earlier, is left out: each mistake names only what no earlier one explains. Every vector is
//! shown under the branch the file asks for (its first solution), so a choice does not give
//! itself away by its name.

use std::f64::consts::PI;

use nalgebra::Matrix3;
use super::IkSpatial;
#[cfg(test)]
use super::derive::derive;
use super::derive::{SolutionResult, SpatialResult, setup, solution_result, solve_at};
use crate::kinematics::dh_float::numeric_link;
use crate::kinematics::ik_spatial::branches::Wrist;
use crate::kinematics::ik_spatial::classify::WristPart;
use crate::kinematics::ik_spatial::value::Val;
use crate::kinds::common::mistakes::{ATAN_QUADRANT, wrap};
use crate::kinds::ik_steps::JointValue;
use crate::kinds::kind::Mistake;
use crate::print::numbers::round12;

/// The wrist centre taken along the wrong axis of the tool, or on the wrong side of it.
pub(crate) const WRIST_CENTRE_OFFSET: Mistake = Mistake {
    id: "wrist-centre-offset",
    rank: 40,
    on_answer: true,
    explanation: "You placed the wrist centre with the tool's offset along the wrong axis or with the wrong sign: it is p − d6·z, back along the tool's approach axis z, not p − d6·x or p + d6·z.",
};

/// The wrist angles read off ³R₆ with the formulas of the other Euler set.
pub(crate) const WRONG_EULER_SET: Mistake = Mistake {
    id: "wrong-euler-set",
    rank: 41,
    on_answer: true,
    explanation: "You read the wrist angles off ³R₆ with the formulas of another Euler set (ZYX for this arm's ZYZ wrist, or ZYZ for a ZYX one), so the last three joints are angles of the wrong set.",
};

/// Joint values each from a solution, but not all from the same one.
pub(crate) const BRANCHES_MIXED: Mistake = Mistake {
    id: "branches-mixed",
    rank: 42,
    on_answer: true,
    explanation: "You mixed up the branches: each joint value belongs to one of the solutions, but not all to the same one, so together they do not reach the pose.",
};

/// The mistakes of an ik-spatial answer, in the order a diagnosis tries them (each explains
/// only the answers an earlier one does not).
pub(crate) const MISTAKES: &[Mistake] = &[
    ATAN_QUADRANT,
    WRIST_CENTRE_OFFSET,
    WRONG_EULER_SET,
    BRANCHES_MIXED,
];

/// Joint values closer than this are one value.
const SAME: f64 = 1e-9;
/// A mistaken vector this near a solution, or a vector of an earlier mistake, is left out: the
/// tolerance grading allows a rounded answer (`crate::grade::DECIMAL_TOLERANCE`, a layer above).
const NEAR: f64 = 1e-3;
/// The most vectors of mixed branches listed.
const MOST_MIXED: usize = 20_000;

/// Every solution of the problem, in floating point, the ones the file asks for first.
struct Every {
    sols: Vec<SolutionResult>,
    floats: Vec<Vec<f64>>,
    prismatic: Vec<bool>,
    /// The solutions' indices, those of the branch asked for first.
    order: Vec<usize>,
}

/// Every solution of `right`'s problem `p`, from the work its derivation kept: `right` was derived
/// for every branch (the branch asked for only chooses among them), so no second derivation is
/// needed. [`every_derived`] is the same by a second derivation without the branch, for the
/// tests.
fn every(p: &IkSpatial, right: &SpatialResult) -> Option<Every> {
    let w = &right.work;
    let names: Vec<String> = p.arm.joints.iter().map(|q| q.name().to_string()).collect();
    let sols: Vec<SolutionResult> = (w.solved.solutions.iter().zip(&w.exact))
        .map(|(s, e)| solution_result(s, *e, &names))
        .collect();
    if sols.is_empty() || right.infinitely_many {
        return None;
    }
    every_of(p, right, sols)
}

/// [`every`] by deriving the problem again for every branch.
#[cfg(test)]
fn every_derived(p: &IkSpatial, right: &SpatialResult) -> Option<Every> {
    let mut q = p.clone();
    q.branch = None;
    let d = derive(&q).ok()?;
    if d.result.solutions.is_empty() || d.result.infinitely_many {
        return None;
    }
    every_of(p, right, d.result.solutions)
}

/// The solutions `sols` in floating point, the branch `right` asked for first.
fn every_of(p: &IkSpatial, right: &SpatialResult, sols: Vec<SolutionResult>) -> Option<Every> {
    let floats = sols
        .iter()
        .map(|s| {
            s.joints
                .iter()
                .map(|(_, j)| match j {
                    JointValue::Value(x) => Some(*x),
                    _ => None,
                })
                .collect::<Option<Vec<f64>>>()
        })
        .collect::<Option<Vec<_>>>()?;
    let asked: Vec<&str> = right.solutions.iter().map(|s| s.branch.as_str()).collect();
    let mut order: Vec<usize> = (0..sols.len())
        .filter(|i| asked.contains(&sols[*i].branch.as_str()))
        .collect();
    order.extend((0..sols.len()).filter(|i| !asked.contains(&sols[*i].branch.as_str())));
    Some(Every {
        sols,
        floats,
        prismatic: p.arm.prismatic.clone(),
        order,
    })
}

/// Whether two joint vectors are within `tol` (revolute joints mod 2π).
fn near(prismatic: &[bool], a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter().zip(b).zip(prismatic).all(|((x, y), pr)| {
        if *pr {
            (x - y).abs() <= tol * x.abs().max(1.0)
        } else {
            wrap(x - y).abs() <= tol
        }
    })
}

/// The results with mistake `m` made: its joint vectors as the `solutions`.
pub(crate) fn mistaken(p: &IkSpatial, right: &SpatialResult, m: Mistake) -> Option<SpatialResult> {
    let k = MISTAKES.iter().position(|x| *x == m)?;
    let e = every(p, right)?;
    let mut earlier: Vec<Vec<f64>> = e.floats.clone();
    let mut mine = Vec::new();
    for (i, x) in MISTAKES.iter().enumerate().take(k + 1) {
        let kept: Vec<Vec<f64>> = made_by(p, &e, *x)
            .into_iter()
            .filter(|v| !earlier.iter().any(|w| near(&e.prismatic, w, v, NEAR)))
            .collect();
        if i == k {
            mine = kept;
        } else {
            earlier.extend(kept);
        }
    }
    if mine.is_empty() {
        return None;
    }
    let template = &e.sols[e.order[0]];
    let names: Vec<String> = e.sols[0].joints.iter().map(|(n, _)| n.clone()).collect();
    let solutions = mine
        .iter()
        .map(|v| {
            let mut s = template.clone();
            s.joints = names
                .iter()
                .zip(v)
                .map(|(n, x)| {
                    let x = round12(*x);
                    (n.clone(), JointValue::Value(if x == 0.0 { 0.0 } else { x }))
                })
                .collect();
            s.exact = false;
            s
        })
        .collect();
    let mut out = right.clone();
    out.solutions = solutions;
    Some(out)
}

/// The joint vectors mistake `m` gives, before any is left out.
fn made_by(p: &IkSpatial, e: &Every, m: Mistake) -> Vec<Vec<f64>> {
    if m == ATAN_QUADRANT {
        atan(e)
    } else if m == WRIST_CENTRE_OFFSET {
        wrist_centre(p, e)
    } else if m == WRONG_EULER_SET {
        euler_set(p, e)
    } else if m == BRANCHES_MIXED {
        mixed(e)
    } else {
        Vec::new()
    }
}

fn atan(e: &Every) -> Vec<Vec<f64>> {
    let mut out = Vec::new();
    for &i in &e.order {
        let v = &e.floats[i];
        let negative: Vec<usize> = (0..v.len())
            .filter(|&k| !e.prismatic[k] && v[k].cos() < -SAME)
            .collect();
        let shifted = |ks: &[usize]| {
            let mut w = v.clone();
            for &k in ks {
                w[k] = wrap(w[k] + PI);
            }
            w
        };
        if negative.is_empty() {
            continue;
        }
        out.push(shifted(&negative));
        if negative.len() > 1 {
            out.extend(negative.iter().map(|k| shifted(&[*k])));
        }
    }
    out
}

fn wrist_centre(p: &IkSpatial, e: &Every) -> Vec<Vec<f64>> {
    let set = setup(p);
    let c: Vec<Val> = p.arm.point.in_last.iter().map(|x| set.env.eval(x)).collect();
    let tiny = 1e-12 * set.scale.max(1.0);
    // The offset along the tool's z only: c = (0, 0, −d6).
    if c[0].float.abs() > tiny || c[1].float.abs() > tiny || c[2].float.abs() <= tiny {
        return Vec::new();
    }
    let z = c[2].clone();
    // c' − c: the offset along x (p − d6·x), and on the other side (p + d6·z).
    let deltas = [
        [z.clone(), Val::int(0), z.neg()],
        [Val::int(0), Val::int(0), z.add(&z).neg()],
    ];
    let mut out = Vec::new();
    for delta in &deltas {
        let mut pose = set.pose.clone();
        for (i, row) in pose.iter_mut().enumerate() {
            let mut v = row[3].clone();
            for (j, d) in delta.iter().enumerate() {
                v = v.add(&set.pose[i][j].mul(d));
            }
            row[3] = v;
        }
        let solved = solve_at(p, &set, &pose);
        for &i in &e.order {
            let found = solved
                .solutions
                .iter()
                .find(|s| s.branch.name() == e.sols[i].branch && s.families.is_empty());
            if let Some(s) = found {
                out.push(s.joints.iter().map(|j| j.float()).collect());
            }
        }
    }
    out
}

fn euler_set(p: &IkSpatial, e: &Every) -> Vec<Vec<f64>> {
    let WristPart::Spherical { euler, .. } = &p.arm.wrist else {
        return Vec::new();
    };
    let zyz = euler.name() == "ZYZ";
    let set = setup(p);
    let r = Matrix3::from_fn(|i, j| set.pose[i][j].float);
    let mut out = Vec::new();
    for &i in &e.order {
        let sigma = match e.sols[i].wrist {
            Wrist::NoFlip => 1.0,
            Wrist::Flip => -1.0,
            Wrist::Lined => continue,
        };
        let v = &e.floats[i];
        let value = |s: &crate::algebra::symbol::Symbol| match p.arm.joints.iter().position(|q| q == s)
        {
            Some(k) => v[k],
            None => p.values.float_of(s),
        };
        let mut t03 = nalgebra::Matrix4::identity();
        for l in &p.chain.links[..3] {
            t03 *= numeric_link(l, p.chain.convention, &value);
        }
        let r03: Matrix3<f64> = t03.fixed_view::<3, 3>(0, 0).into();
        let m = r03.transpose() * r;
        let (q4, q5, q6) = if zyz {
            // Roll–pitch–yaw: R = Rz(φ)·Ry(θ)·Rx(ψ).
            (
                (sigma * m[(1, 0)]).atan2(sigma * m[(0, 0)]),
                (-m[(2, 0)]).atan2(sigma * m[(0, 0)].hypot(m[(1, 0)])),
                (sigma * m[(2, 1)]).atan2(sigma * m[(2, 2)]),
            )
        } else {
            // Z–Y–Z: R = Rz(φ)·Ry(θ)·Rz(ψ).
            (
                (sigma * m[(1, 2)]).atan2(sigma * m[(0, 2)]),
                (sigma * m[(0, 2)].hypot(m[(1, 2)])).atan2(m[(2, 2)]),
                (sigma * m[(2, 1)]).atan2(-sigma * m[(2, 0)]),
            )
        };
        let mut w = v.clone();
        w[3] = q4;
        w[4] = q5;
        w[5] = q6;
        out.push(w);
    }
    out
}

fn mixed(e: &Every) -> Vec<Vec<f64>> {
    let n = e.prismatic.len();
    let mut out = Vec::new();
    // Each solution's arm with the wrist of the other elbow (same shoulder, same wrist).
    for &i in &e.order {
        let s = &e.sols[i];
        let other = (0..e.sols.len()).find(|&j| {
            let t = &e.sols[j];
            t.shoulder == s.shoulder && t.wrist == s.wrist && t.elbow != s.elbow
        });
        if let Some(j) = other {
            let mut w = e.floats[i].clone();
            w[3..].copy_from_slice(&e.floats[j][3..]);
            out.push(w);
        }
    }
    // Then every other combination of the joints' values.
    let values: Vec<Vec<f64>> = (0..n)
        .map(|k| {
            let mut vs: Vec<f64> = Vec::new();
            for &i in &e.order {
                let x = e.floats[i][k];
                if !vs.iter().any(|y| near(&e.prismatic[k..=k], &[x], &[*y], SAME)) {
                    vs.push(x);
                }
            }
            vs
        })
        .collect();
    let mut at = vec![0usize; n];
    'all: loop {
        if out.len() >= MOST_MIXED {
            break;
        }
        out.push((0..n).map(|k| values[k][at[k]]).collect());
        for k in (0..n).rev() {
            at[k] += 1;
            if at[k] < values[k].len() {
                continue 'all;
            }
            at[k] = 0;
        }
        break;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinds::Problem;
    use crate::kinds::common::rng::Rng;

    fn spatial(path: &str, text: &str) -> IkSpatial {
        match crate::kinds::parse(path, text).unwrap() {
            Problem::IkSpatial(l) => l.problem,
            _ => panic!("{path}: an ik-spatial problem"),
        }
    }

    /// The solutions taken from the answer's own derivation are those a second derivation
    /// without the branch gives, in the same order, for every bundled arm and practice draws,
    /// each with no branch and with the branch of each of its solutions asked for.
    #[test]
    fn every_solution_from_the_work_is_the_one_derived_again() {
        let dir = format!("{}/problems/ik-spatial", env!("CARGO_MANIFEST_DIR"));
        let mut problems: Vec<IkSpatial> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|f| f.unwrap().path())
            .filter(|f| f.extension().is_some_and(|e| e == "toml"))
            .map(|f| spatial(f.to_str().unwrap(), &std::fs::read_to_string(&f).unwrap()))
            .collect();
        for seed in 0..4 {
            let text = super::super::practice::ik_6r(&mut Rng::for_question(seed, 0)).toml();
            problems.push(spatial("q.toml", &text));
        }
        let mut compared = 0;
        for p in &problems {
            let mut free = p.clone();
            free.branch = None;
            let all = derive(&free).unwrap().result;
            let mut asks = vec![None];
            asks.extend(all.solutions.iter().map(|s| {
                let words: Vec<String> = s.branch.split('/').map(String::from).collect();
                Some((words, 0..0))
            }));
            for branch in asks {
                let mut q = p.clone();
                q.branch = branch;
                let right = derive(&q).unwrap().result;
                let (a, b) = (every(&q, &right), every_derived(&q, &right));
                assert_eq!(a.is_some(), b.is_some(), "{:?}", q.branch);
                if let (Some(a), Some(b)) = (a, b) {
                    assert_eq!(a.sols, b.sols, "{:?}", q.branch);
                    assert_eq!(a.floats, b.floats, "{:?}", q.branch);
                    assert_eq!(a.order, b.order, "{:?}", q.branch);
                    assert_eq!(a.prismatic, b.prismatic);
                    compared += 1;
                }
            }
        }
        assert!(compared > 30, "{compared}");
    }
}
