//! The solutions at a target: each formula of the method evaluated (exactly where the numbers
//! are exact), every branch named as a student names it, the degenerate poses handled (the
//! wrist lined up, the wrist centre on axis 1, the stretched or folded elbow) and a target out
//! of reach explained with its numbers.
//!
//! Branch names: the two roots of the first joint are the shoulder **left** or **right** (the
//! arm's plane, offset from axis 1, lies left or right of the wrist seen from above along
//! axis 1: VAL's LEFTY and RIGHTY), or **front** and **back** for an arm whose plane holds
//! axis 1 (the wrist ahead of axis 1 along the shoulder's offset x₁, or behind it); the two
//! roots of the elbow are **up** and **down** (the elbow above or below the line from the
//! shoulder to the wrist, in the base's z direction: VAL's ABOVE and BELOW), a prismatic
//! joint's two roots the boom **out** or **reversed** (d > 0 or d < 0); the two wrists are
//! **no flip** and **flip** (the middle wrist joint with sin θ5 > 0 or < 0 for a ZYZ wrist,
//! cos θ5 for a ZYX one: VAL's NOFLIP and FLIP).

use std::cmp::Ordering;

use nalgebra::{Matrix4, Vector3};

use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::Convention;

use super::classify::{Arm, WristPart};
use super::orientation::{Euler, Lined, Trig, middle, outer};
use super::position::{Norm, SinusoidRoots, linear_pair, quadratic, sinusoid};
use super::value::{Env, Val};
use super::{point_symbols, rotation_symbols, wrist_names};

mod solved;

pub(crate) use solved::{
    ArmStep, Family, JointValue, LinearStep, PlanarStep, Pose, ReachRoots, ReachStep,
    ShoulderParallel, Solution, Solved, Steps, WristStep,
};
pub(crate) use solved::{Beyond, Branch, Elbow, Shoulder, Wrist};

fn env_with_target(pose: &Pose) -> Env {
    let mut env = pose.params.clone();
    let r = rotation_symbols();
    let p = point_symbols();
    for (i, row) in pose.t.iter().enumerate() {
        for (j, v) in row.iter().take(3).enumerate() {
            env.set(&r[i][j], v.clone());
        }
        env.set(&p[i], row[3].clone());
    }
    env
}

fn eval3(env: &Env, v: &[Poly; 3]) -> [Val; 3] {
    [env.eval(&v[0]), env.eval(&v[1]), env.eval(&v[2])]
}

fn eval_matrix(env: &Env, m: &Matrix<Poly>) -> Vec<Vec<Val>> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| env.eval(m.get(i, j))).collect())
        .collect()
}

fn float4(m: &[Vec<Val>]) -> Matrix4<f64> {
    Matrix4::from_fn(|i, j| m[i][j].float)
}

/// The transforms ⁰T_i (i = 1 … upto) at the joint values set in `env`, in floating point.
fn frames(arm: &Arm, env: &Env, upto: usize) -> Vec<Matrix4<f64>> {
    let mut t = Matrix4::identity();
    let mut out = vec![t];
    for l in &arm.links[..upto] {
        t *= float4(&eval_matrix(env, l));
        out.push(t);
    }
    out
}

fn column(m: &Matrix4<f64>, j: usize) -> Vector3<f64> {
    Vector3::new(m[(0, j)], m[(1, j)], m[(2, j)])
}

/// The frames on the axes of joints 2 and 3 (standard: 1 and 2; modified: 2 and 3).
fn axis_frames(arm: &Arm) -> (usize, usize) {
    match arm.convention {
        Convention::Standard => (1, 2),
        Convention::Modified => (2, 3),
    }
}

/// Left or right (or front or back) for a root of joint 1: the offset of the arm's plane from
/// axis 1 against the direction of the wrist point seen from above.
fn shoulder_side(arm: &Arm, env: &Env, point: &Vector3<f64>, offset: f64, scale: f64) -> Shoulder {
    let fs = frames(arm, env, 1);
    let z0 = Vector3::z();
    let h = point - z0 * point.dot(&z0);
    let t1 = &fs[1];
    let k = arm.shoulder.k;
    if offset.abs() > 1e-9 * scale {
        let u = column(t1, k) * offset;
        let side = h.cross(&u).dot(&z0);
        if side > 0.0 {
            Shoulder::Left
        } else {
            Shoulder::Right
        }
    } else {
        // No offset: ahead of axis 1 along the shoulder's x₁ (its sense by the offset a₁).
        let a1 = match arm.convention {
            Convention::Standard => env.eval(&arm.a_s[0]).float,
            Convention::Modified => env.eval(&arm.a_s[1]).float,
        };
        let x1 = column(t1, 0) * if a1 < 0.0 { -1.0 } else { 1.0 };
        if h.dot(&x1) >= 0.0 {
            Shoulder::Front
        } else {
            Shoulder::Back
        }
    }
}

/// Up or down: the elbow (on axis 3) above or below the line from the shoulder (on axis 2) to
/// the point, in the plane of the arm, by the base's z direction.
fn elbow_side(arm: &Arm, env: &Env, point: &Vector3<f64>, plus: bool) -> Elbow {
    let (fa, fb) = axis_frames(arm);
    let fs = frames(arm, env, fb);
    let n = column(&fs[fa], 2);
    let flat = |v: Vector3<f64>| v - n * v.dot(&n);
    let s = flat(column(&fs[fa], 3));
    let e = flat(column(&fs[fb], 3));
    let w = flat(*point);
    let u = w - s;
    let el = e - s;
    let perp = if u.norm() > 0.0 {
        let uh = u / u.norm();
        el - uh * el.dot(&uh)
    } else {
        el
    };
    let up = perp.dot(&Vector3::z());
    if up.abs() <= 1e-9 * el.norm().max(f64::MIN_POSITIVE) {
        return if plus { Elbow::Up } else { Elbow::Down };
    }
    if up > 0.0 { Elbow::Up } else { Elbow::Down }
}

fn float3(v: &[Val; 3]) -> Vector3<f64> {
    Vector3::new(v[0].float, v[1].float, v[2].float)
}

/// The roots of joint 1 (or the free shoulder), each with its side; the offset is the
/// constant component's distance from axis 1.
fn shoulder_roots(
    arm: &Arm,
    env: &Env,
    pose: &Pose,
    point: &[Val; 3],
) -> (SinusoidRoots, Vec<(Shoulder, JointValue)>) {
    let sh = &arm.shoulder;
    let e = env.clone();
    let roots = sinusoid(e.eval(&sh.a), e.eval(&sh.b), e.eval(&sh.c), pose.scale);
    let q1 = &arm.joints[0];
    if roots.degenerate {
        return if roots.reach == Ordering::Equal {
            let j = JointValue::zero_angle();
            (roots, vec![(Shoulder::Free, j)])
        } else {
            (roots, Vec::new())
        };
    }
    // The offset of the arm's plane from axis 1 along the constant direction: the constant
    // component minus its value on axis 1 (the base origin seen from frame 1).
    let p = point_vec(point);
    let single = roots.roots.len() == 1;
    let mut out = Vec::new();
    for (_, c, s) in &roots.roots {
        let j = JointValue::angle(c.clone(), s.clone());
        let mut at = e.clone();
        j.set(&mut at, q1);
        let fs = frames(arm, &at, 1);
        let inv = fs[1].try_inverse().unwrap_or_else(Matrix4::identity);
        let k = sh.k;
        let on_axis = inv[(k, 3)];
        let offset = at.eval(&sh.rhs[k]).float - on_axis;
        let side = if single {
            Shoulder::Single
        } else {
            shoulder_side(arm, &at, &p, offset, pose.scale)
        };
        out.push((side, j));
    }
    (roots, out)
}

fn point_vec(p: &[Val; 3]) -> Vector3<f64> {
    float3(p)
}

/// The reach problem of the two arm joints at the point `u` (in frame 1): N, its squared
/// distance from the centre on axis 2.
fn reach_step(arm: &Arm, env: &Env, u: [Val; 3], scale: f64) -> ReachStep {
    let two = &arm.two;
    let n = two.distance_squared(&u, env);
    let k = two.norm_coefficients(env);
    let roots = match &two.reading {
        Norm::Revolute { .. } => {
            let c = n.sub(&k[0]);
            ReachRoots::Revolute(sinusoid(k[1].clone(), k[2].clone(), c, scale * scale))
        }
        Norm::Prismatic { .. } => ReachRoots::Prismatic(quadratic(&k, &n, scale)),
    };
    ReachStep {
        point: u,
        n,
        k,
        roots,
    }
}

/// Each root of the third joint with its elbow name (up/down by the geometry at the solved
/// second joint, filled in later), as (σ, value).
fn third_roots(step: &ReachStep) -> Vec<(i64, JointValue)> {
    match &step.roots {
        ReachRoots::Revolute(r) => r
            .roots
            .iter()
            .map(|(s, c, sn)| (*s, JointValue::angle(c.clone(), sn.clone())))
            .collect(),
        ReachRoots::Prismatic(r) => r
            .roots
            .iter()
            .map(|(s, d)| (*s, JointValue::Length(d.clone())))
            .collect(),
    }
}

/// q2 from the linear system at the point `u` with q3 set in `env`.
fn linear_step(arm: &Arm, env: &Env, u: &[Val; 3], scale: f64) -> LinearStep {
    let two = &arm.two;
    let row = |r: usize| {
        let (p, q, rest) = &two.linear[r];
        (
            env.eval(p),
            env.eval(q),
            u[two.rows[r]].sub(&env.eval(rest)),
        )
    };
    let (p0, q0, r0) = row(0);
    let (p1, q1, r1) = row(1);
    match linear_pair([&p0, &p1], [&q0, &q1], [&r0, &r1], scale) {
        Some((c, s, _)) => LinearStep {
            rhs: [r0, r1],
            p: [p0, p1],
            q: [q0, q1],
            value: JointValue::angle(c, s),
            free: false,
        },
        None => LinearStep {
            rhs: [r0, r1],
            p: [p0, p1],
            q: [q0, q1],
            value: JointValue::zero_angle(),
            free: true,
        },
    }
}

fn elbow_name(
    arm: &Arm,
    env: &Env,
    step: &ReachStep,
    sigma: i64,
    j3: &JointValue,
    point: &Vector3<f64>,
) -> Elbow {
    let count = match &step.roots {
        ReachRoots::Revolute(r) => r.roots.len(),
        ReachRoots::Prismatic(r) => r.roots.len(),
    };
    match (&step.roots, count) {
        (ReachRoots::Prismatic(_), 1) => Elbow::BoomSingle,
        (ReachRoots::Prismatic(_), _) => {
            // The prismatic link's d at the root.
            let _ = j3;
            if env.eval(&arm.ds[2]).float >= 0.0 {
                Elbow::BoomOut
            } else {
                Elbow::BoomReversed
            }
        }
        (ReachRoots::Revolute(r), 1) => {
            if r.c.sign(0.0) == Ordering::Less {
                Elbow::Folded
            } else {
                Elbow::Stretched
            }
        }
        (ReachRoots::Revolute(_), _) => elbow_side(arm, env, point, sigma > 0),
    }
}

/// The wrist joints from an Euler pattern at the numbers `m` (a matrix, or one row), for
/// both signs of u; lined up, the family instead (its free joint shown at 0).
fn wrist_from(arm: &Arm, e: &Euler, lined: &[Lined], m: &[Vec<Val>], tol: f64) -> WristStep {
    let row_of = |i: usize| if e.col.is_some() { i } else { 0 };
    let at = |i: usize, j: usize| m[row_of(i)][j].clone();
    let (i, j) = e.at;
    let others: Vec<usize> = (0..3).filter(|c| *c != j).collect();
    let (o0, o1) = (at(i, others[0]), at(i, others[1]));
    let u2 = o0.square().add(&o1.square());
    let entry = at(i, j);
    let idx = |q: &Symbol| arm.joints.iter().position(|t| t == q).expect("a joint");
    let (im, ir) = (idx(&e.middle), idx(&e.row.joint));
    let lined_up = super::orientation::lined_up(&u2, tol);
    let mut branches = Vec::new();
    let mut together = None;
    if !lined_up {
        for (sigma, w) in [(1, Wrist::NoFlip), (-1, Wrist::Flip)] {
            let (cm, sm, u) = middle(e, &entry, [&o0, &o1], sigma);
            let (cr, sr) = outer(&e.row, &|c| at(i, c), &u);
            let mut js = vec![
                (im, JointValue::angle(cm, sm)),
                (ir, JointValue::angle(cr, sr)),
            ];
            if let Some(col) = &e.col {
                let (cc, sc) = outer(col, &|r| m[r][j].clone(), &u);
                js.push((idx(&col.joint), JointValue::angle(cc, sc)));
            }
            js.sort_by_key(|(k, _)| *k);
            branches.push((w, js));
        }
    } else {
        // trig(qm) = sign·entry = τ = ±1, u = 0.
        let t = if e.sign < 0 {
            entry.neg()
        } else {
            entry.clone()
        };
        let tau = if t.float >= 0.0 { 1 } else { -1 };
        let (cm, sm) = match e.trig {
            Trig::Cos => (Val::int(tau), Val::int(0)),
            Trig::Sin => (Val::int(0), Val::int(tau)),
        };
        let mut js = vec![(im, JointValue::angle(cm, sm))];
        match (&e.col, lined.iter().find(|l| l.tau == tau)) {
            (Some(col), Some(l)) => {
                let sv = |(r, c, s): (usize, usize, i64)| {
                    let v = m[r][c].clone();
                    if s < 0 { v.neg() } else { v }
                };
                let (cf, sf) = (sv(l.cos_at), sv(l.sin_at));
                let f = sf.float.atan2(cf.float);
                together = Some((f, l.form.clone()));
                // F = na·qa + nb·qb + const with qa shown at 0: qb = (F − const)/nb.
                let (qa, qb) = (idx(&col.joint), ir);
                let nb = l.form.coefficient(&arm.joints[qb]);
                let constant = l.form.constant_part().eval(&|_| 0.0);
                let vb = (f - constant) / nb as f64;
                js.push((qa, JointValue::zero_angle()));
                js.push((
                    qb,
                    JointValue::angle(Val::float(vb.cos()), Val::float(vb.sin())),
                ));
            }
            _ => {
                // One outer joint only (a row), or no block found: it is free, shown at 0.
                js.push((ir, JointValue::zero_angle()));
                if let Some(col) = &e.col {
                    js.push((idx(&col.joint), JointValue::zero_angle()));
                }
            }
        }
        js.sort_by_key(|(k, _)| *k);
        branches.push((Wrist::Lined, js));
    }
    WristStep {
        matrix: m.to_vec(),
        lined: lined_up,
        branches,
        together,
    }
}

/// The value given for joint `k` by a wrist branch.
fn joint_of(js: &[(usize, JointValue)], k: usize) -> JointValue {
    js.iter()
        .find(|(i, _)| *i == k)
        .map_or_else(JointValue::zero_angle, |(_, v)| v.clone())
}

/// Solves the arm at the pose.
pub(crate) fn solve(arm: &Arm, pose: &Pose) -> Solved {
    let mut env = env_with_target(pose);
    let point = eval3(&env, &super::world_point(&arm.point.in_last));
    for (w, v) in wrist_names().iter().zip(&point) {
        env.set(w, v.clone());
    }
    let (shoulder, roots) = shoulder_roots(arm, &env, pose, &point);
    let scale = pose.scale;
    let mut solutions = Vec::new();
    let mut beyond = None;
    if roots.is_empty() {
        let rho = shoulder.a.square().add(&shoulder.b.square()).float.sqrt();
        beyond = Some(Beyond::Shoulder {
            rho,
            offset: shoulder.c.float.abs(),
        });
    }
    let mut arm_beyond: Option<Beyond> = None;
    let steps = match &arm.wrist {
        WristPart::Spherical { euler, lined, .. } => {
            let mut steps = Vec::new();
            for (side, q1) in roots {
                let mut at = env.clone();
                q1.set(&mut at, &arm.joints[0]);
                let u = eval3(&at, &arm.shoulder.lhs);
                let reach = reach_step(arm, &at, u.clone(), scale);
                let mut elbows = Vec::new();
                if third_roots(&reach).is_empty() {
                    arm_beyond = arm_beyond.or_else(|| Some(arm_reach(&reach)));
                }
                for (sigma, q3) in third_roots(&reach) {
                    let mut at3 = at.clone();
                    q3.set(&mut at3, &arm.joints[2]);
                    let lin = linear_step(arm, &at3, &u, scale);
                    lin.value.set(&mut at3, &arm.joints[1]);
                    let elbow = elbow_name(arm, &at3, &reach, sigma, &q3, &float3(&point));
                    // ³R₆ = (⁰R₃)ᵀ·R at these numbers.
                    let t03 = {
                        let mut t = Matrix::<Poly>::identity(4);
                        for l in &arm.links[..3] {
                            t = t.mul(l).expect("small");
                        }
                        eval_matrix(&at3, &t)
                    };
                    let m: Vec<Vec<Val>> = (0..3)
                        .map(|i| {
                            (0..3)
                                .map(|j| {
                                    let mut v = Val::int(0);
                                    for (l, t03l) in t03.iter().enumerate().take(3) {
                                        v = v.add(&t03l[i].mul(&pose.t[l][j]));
                                    }
                                    v
                                })
                                .collect()
                        })
                        .collect();
                    let ws = wrist_from(arm, euler, lined, &m, 1e-12);
                    for (wb, wj) in &ws.branches {
                        let joints = vec![
                            q1.clone(),
                            lin.value.clone(),
                            q3.clone(),
                            joint_of(wj, 3),
                            joint_of(wj, 4),
                            joint_of(wj, 5),
                        ];
                        let mut families = Vec::new();
                        if side == Shoulder::Free {
                            families.push(Family {
                                free: 0,
                                follows: None,
                            });
                        }
                        if lin.free {
                            families.push(Family {
                                free: 1,
                                follows: None,
                            });
                        }
                        if *wb == Wrist::Lined {
                            families.push(lined_family(arm, euler, &ws));
                        }
                        solutions.push(Solution {
                            branch: Branch {
                                shoulder: side,
                                elbow,
                                wrist: *wb,
                            },
                            joints,
                            families,
                        });
                    }
                    elbows.push((elbow, q3, lin, ws));
                }
                steps.push(ArmStep {
                    shoulder: side,
                    q1,
                    reach,
                    elbows,
                });
            }
            Steps::Spherical(steps)
        }
        WristPart::Parallel {
            lhs,
            pattern,
            point: v4,
            single,
            ..
        } => {
            let mut steps = Vec::new();
            for (side, q1) in roots {
                let mut at = env.clone();
                q1.set(&mut at, &arm.joints[0]);
                let row = eval3(&at, lhs);
                let m = vec![row.to_vec()];
                let ws = wrist_from(arm, pattern, &[], &m, 1e-12);
                let mut planar = Vec::new();
                for (wb, wj) in &ws.branches {
                    let (q5, q6) = (joint_of(wj, 4), joint_of(wj, 5));
                    let mut at56 = at.clone();
                    q5.set(&mut at56, &arm.joints[4]);
                    q6.set(&mut at56, &arm.joints[5]);
                    // ¹T₄ = (⁰T₁)⁻¹·⁰T₆·(⁴T₆)⁻¹.
                    let a1 = float4(&eval_matrix(&at56, &arm.links[0]));
                    let t46 = float4(&eval_matrix(&at56, &arm.links[4]))
                        * float4(&eval_matrix(&at56, &arm.links[5]));
                    let target = Matrix4::from_fn(|i, j| {
                        if i < 3 {
                            pose.t[i][j].float
                        } else {
                            f64::from(u8::from(j == 3))
                        }
                    });
                    let inv = |m: Matrix4<f64>| rigid_inverse(&m);
                    let t14f = inv(a1) * target * inv(t46);
                    let t14: Vec<Vec<Val>> = (0..4)
                        .map(|i| (0..4).map(|j| Val::float(t14f[(i, j)])).collect())
                        .collect();
                    let vloc = eval3(&at56, v4);
                    let u: [Val; 3] = [0, 1, 2].map(|i| {
                        let mut s = t14[i][3].clone();
                        for (j, vj) in vloc.iter().enumerate() {
                            s = s.add(&t14[i][j].mul(vj));
                        }
                        s
                    });
                    let reach = reach_step(arm, &at56, u.clone(), scale);
                    if third_roots(&reach).is_empty() {
                        arm_beyond = arm_beyond.or_else(|| Some(arm_reach(&reach)));
                    }
                    let mut elbows = Vec::new();
                    let pw = a1 * nalgebra::Vector4::new(u[0].float, u[1].float, u[2].float, 1.0);
                    let pworld = Vector3::new(pw[0], pw[1], pw[2]);
                    for (sigma, q3) in third_roots(&reach) {
                        let mut at3 = at56.clone();
                        q3.set(&mut at3, &arm.joints[2]);
                        let lin = linear_step(arm, &at3, &u, scale);
                        lin.value.set(&mut at3, &arm.joints[1]);
                        let elbow = elbow_name(arm, &at3, &reach, sigma, &q3, &pworld);
                        // ³T₄ = (¹T₃)⁻¹·¹T₄, and q4 off its entries.
                        let t13 = float4(&eval_matrix(&at3, &arm.links[1]))
                            * float4(&eval_matrix(&at3, &arm.links[2]));
                        let t34 = rigid_inverse(&t13) * t14f;
                        let pick =
                            |(i, j, s): (usize, usize, i64)| Val::float(t34[(i, j)] * s as f64);
                        let q4 = JointValue::angle(pick(single.cos_at), pick(single.sin_at));
                        let joints = vec![
                            q1.clone(),
                            lin.value.clone(),
                            q3.clone(),
                            q4.clone(),
                            q5.clone(),
                            q6.clone(),
                        ];
                        let mut families = Vec::new();
                        if side == Shoulder::Free {
                            families.push(Family {
                                free: 0,
                                follows: None,
                            });
                        }
                        if *wb == Wrist::Lined {
                            families.push(Family {
                                free: 5,
                                follows: None,
                            });
                        }
                        solutions.push(Solution {
                            branch: Branch {
                                shoulder: side,
                                elbow,
                                wrist: *wb,
                            },
                            joints,
                            families,
                        });
                        elbows.push((elbow, q3, lin, q4));
                    }
                    planar.push(PlanarStep {
                        wrist: *wb,
                        q5,
                        q6,
                        q6_free: *wb == Wrist::Lined,
                        reach,
                        elbows,
                    });
                }
                steps.push(ShoulderParallel {
                    shoulder: side,
                    q1,
                    row,
                    planar,
                });
            }
            Steps::Parallel(steps)
        }
    };
    if beyond.is_none() && solutions.is_empty() {
        beyond = arm_beyond;
    }
    Solved {
        point,
        shoulder,
        steps,
        solutions,
        beyond,
    }
}

fn rigid_inverse(m: &Matrix4<f64>) -> Matrix4<f64> {
    let r = m.fixed_view::<3, 3>(0, 0).transpose();
    let p = -(r * m.fixed_view::<3, 1>(0, 3));
    let mut out = Matrix4::identity();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    out.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
    out
}

/// The numbers of an arm out of reach at one root of joint 1.
fn arm_reach(step: &ReachStep) -> Beyond {
    let r = step.n.float.max(0.0).sqrt();
    let [k0, k1, k2] = [step.k[0].float, step.k[1].float, step.k[2].float];
    match &step.roots {
        ReachRoots::Revolute(_) => {
            let rho = (k1 * k1 + k2 * k2).sqrt();
            Beyond::Arm {
                r,
                r_min: (k0 - rho).max(0.0).sqrt(),
                r_max: (k0 + rho).max(0.0).sqrt(),
            }
        }
        ReachRoots::Prismatic(_) => {
            // K2·d² + K1·d + K0 has its least value at d = −K1/(2K2).
            let least = if k2 != 0.0 {
                k0 - k1 * k1 / (4.0 * k2)
            } else {
                k0
            };
            Beyond::Arm {
                r,
                r_min: least.max(0.0).sqrt(),
                r_max: f64::INFINITY,
            }
        }
    }
}

/// The family of a lined-up wrist: the row joint follows the column joint.
fn lined_family(arm: &Arm, e: &Euler, ws: &WristStep) -> Family {
    let idx = |q: &Symbol| arm.joints.iter().position(|t| t == q).expect("a joint");
    let (Some(col), Some((f, form))) = (&e.col, &ws.together) else {
        return Family {
            free: idx(&e.row.joint),
            follows: None,
        };
    };
    let qa = idx(&col.joint);
    let qb = idx(&e.row.joint);
    let nb = form.coefficient(&arm.joints[qb]);
    let na = form.coefficient(&arm.joints[qa]);
    let constant = form.constant_part().eval(&|_| 0.0);
    // na·qa + nb·qb + const = F  ⇒  qb = (F − const)/nb − (na/nb)·qa.
    let base = (f - constant) / nb as f64;
    Family {
        free: qa,
        follows: Some((qb, base, -na * nb)),
    }
}
