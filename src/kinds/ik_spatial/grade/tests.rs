use super::super::mistakes::{BRANCHES_MIXED, WRIST_CENTRE_OFFSET, WRONG_EULER_SET};
use super::*;
use crate::grade::mistake::mistaken;
use crate::grade::{GradeError, Verdict, grade};
use crate::kinds::Problem;
use crate::kinds::common::mistakes as common;
use crate::kinds::common::rng::Rng;
use crate::kinematics::dh_float::numeric_link;
use nalgebra::{Matrix3, Matrix4, Rotation3, Vector3};
use serde_json::Value;

fn bundled(name: &str) -> (Problem, String) {
    let path = format!("{}/problems/ik-spatial/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    (crate::kinds::parse(&path, &text).unwrap(), text)
}

/// A practice question's problem: a PUMA-like arm with a tool offset.
fn drawn(seed: u64) -> (Problem, String) {
    let text = super::super::practice::ik_6r(&mut Rng::for_question(seed, 0)).toml();
    (crate::kinds::parse("q.toml", &text).unwrap(), text)
}

fn run(p: &Problem, answer: &str) -> Result<Verdict, GradeError> {
    grade(p, "p.toml", "a.toml", answer)
}

/// An answer file of joint values (radians, written to 12 decimals) and a branch.
fn answer(joints: &Value, branch: Option<&str>) -> String {
    let parts: Vec<String> = (joints.as_object().unwrap().iter())
        .map(|(k, v)| format!("{k} = \"{}\"", v.as_f64().unwrap()))
        .collect();
    let mut s = format!("angles = {{ {} }}\n", parts.join(", "));
    if let Some(b) = branch {
        s.push_str(&format!("branch = \"{b}\"\n"));
    }
    s
}

fn results(p: &Problem) -> serde_json::Map<String, Value> {
    crate::grade::mistake::results(p).unwrap()
}

fn the_problem(p: &Problem) -> &IkSpatial {
    match p {
        Problem::IkSpatial(l) => &l.problem,
        _ => panic!("an ik-spatial problem"),
    }
}

fn floats(joints: &Value) -> Vec<f64> {
    (joints.as_object().unwrap().values())
        .map(|v| v.as_f64().unwrap())
        .collect()
}

/// ⁰T_k of a problem's chain at joint values `q`, in floating point.
fn frame(p: &IkSpatial, q: &[f64], k: usize) -> Matrix4<f64> {
    let value = |s: &crate::algebra::symbol::Symbol| match p.arm.joints.iter().position(|x| x == s)
    {
        Some(i) => q[i],
        None => p.values.float_of(s),
    };
    let mut t = Matrix4::identity();
    for l in &p.chain.links[..k] {
        t *= numeric_link(l, p.chain.convention, &value);
    }
    t
}

fn target(p: &IkSpatial) -> Matrix4<f64> {
    numeric_frame(&p.target, &|s| p.values.float_of(s))
}

#[test]
fn the_exact_joints_are_proven_and_a_branch_is_checked() {
    let (p, _) = bundled("10-puma560-standard.toml");
    let exact = "angles = { q1 = \"60deg\", q2 = \"pi/6\", q3 = \"-30deg\", q4 = \"30deg\", q5 = \"60deg\", q6 = \"0\" }\n";
    let v = run(&p, exact).unwrap();
    assert!(v.correct && v.exact, "{v:?}");
    assert_eq!(
        v.branch.as_deref(),
        Some("shoulder-right/elbow-down/no-flip")
    );
    // Mod 2π: q4 + 360° is the same joint value.
    let turned = exact.replace("q4 = \"30deg\"", "q4 = \"390deg\"");
    assert!(run(&p, &turned).unwrap().correct);
    // Off by a degree: no exact proof, and wrong.
    let off = exact.replace("q5 = \"60deg\"", "q5 = \"61deg\"");
    let v = run(&p, &off).unwrap();
    assert!(!v.correct && v.mistake.is_none(), "{v:?}");
    // The right values under another branch's name: wrong, no mistake named.
    let named = format!("{exact}branch = \"shoulder-right/elbow-down/flip\"\n");
    let v = run(&p, &named).unwrap();
    assert!(!v.correct && v.mistake.is_none(), "{v:?}");
    assert!(v.explanation.contains("They are the shoulder-right/elbow-down/no-flip solution"));
    // Every solution of the results, written in decimals, is right on its branch.
    let r = results(&p);
    for s in r["solutions"].as_array().unwrap() {
        let b = s["branch"].as_str().unwrap();
        let v = run(&p, &answer(&s["joints"], Some(b))).unwrap();
        assert!(v.correct && !v.exact, "{b}: {v:?}");
    }
}

#[test]
fn the_forward_kinematics_decides_exactly_and_numerically() {
    let (p, _) = bundled("10-puma560-standard.toml");
    let k = the_problem(&p);
    let deg = |d: i64| {
        let (c, s) = crate::algebra::poly::exact_fifteens(d / 15);
        GivenJoint::Angle {
            rad: (d as f64).to_radians(),
            cos_sin: Some((c, s)),
        }
    };
    let names = ["q1", "q2", "q3", "q4", "q5", "q6"].map(String::from);
    let at = |ds: [i64; 6]| -> Vec<(String, GivenJoint)> {
        names.iter().cloned().zip(ds.map(deg)).collect()
    };
    let r = reach(k, &at([60, 30, -30, 30, 60, 0])).unwrap();
    assert_eq!(r.exact, Some(true));
    assert!(r.error < 1e-12, "{r:?}");
    let r = reach(k, &at([60, 30, -30, 30, 60, 15])).unwrap();
    assert_eq!(r.exact, Some(false));
    assert!(r.error > 1e-3, "{r:?}");
    // A value with no exact form: numerically only.
    let mut given = at([60, 30, -30, 30, 60, 0]);
    given[5].1 = GivenJoint::Angle {
        rad: 1e-13,
        cos_sin: None,
    };
    let r = reach(k, &given).unwrap();
    assert_eq!(r.exact, None);
    assert!(r.error < 1e-9, "{r:?}");
}

#[test]
fn a_target_out_of_reach_has_no_angles_to_grade() {
    let (_, text) = bundled("10-puma560-standard.toml");
    let far = text.replace("\"6477/10000\"", "\"5\"");
    let p = crate::kinds::parse("far.toml", &far).unwrap();
    let a = "angles = { q1 = \"0\", q2 = \"0\", q3 = \"0\", q4 = \"0\", q5 = \"0\", q6 = \"0\" }\n";
    let Err(GradeError::Input(d)) = run(&p, a) else {
        panic!("refused")
    };
    assert!(d.message.contains("out of reach"), "{d}");
}

/// The first vector of a mistake on a drawn problem, with the branch the file asks for.
fn first_mistaken(p: &Problem, m: Mistake) -> Option<(Vec<f64>, String)> {
    let v = mistaken(p, m)?;
    let first = &v["solutions"][0];
    let ans = answer(&first["joints"], first["branch"].as_str());
    Some((floats(&first["joints"]), ans))
}

#[test]
fn each_mistake_is_what_its_slip_gives() {
    let mut seen = [0; 4];
    for seed in 1..=12 {
        let (p, _) = drawn(seed);
        let k = the_problem(&p);
        let t = target(k);
        let mut every = k.clone();
        every.branch = None;
        let all = serde_json::to_value(&super::super::derive::derive(&every).unwrap().result)
            .unwrap();
        let sols: Vec<Vec<f64>> = (all["solutions"].as_array().unwrap().iter())
            .map(|s| floats(&s["joints"]))
            .collect();
        assert_eq!(sols.len(), 8, "seed {seed}");
        // atan for atan2: the joints of a solution whose cosine is negative off by π, the
        // others kept.
        if let Some((q, _)) = first_mistaken(&p, common::ATAN_QUADRANT) {
            seen[0] += 1;
            let of = |s: &Vec<f64>| {
                q.iter().zip(s).all(|(a, b)| {
                    let d = common::wrap(a - b).abs();
                    d < 1e-9 || (b.cos() < 0.0 && (d - std::f64::consts::PI).abs() < 1e-9)
                })
            };
            assert!(sols.iter().any(of), "seed {seed}: {q:?}");
        }
        // The wrong wrist centre: the mistaken joints put frame 4 (the wrist centre) at
        // p − d6·x (or p + d6·z) of the target.
        if let Some((q, _)) = first_mistaken(&p, WRIST_CENTRE_OFFSET) {
            seen[1] += 1;
            let d6 = k.values.float_of(&crate::algebra::symbol::Symbol::new("d6"));
            let d6 = if d6.is_nan() {
                k.chain.links[5].d.eval(&|_| f64::NAN)
            } else {
                d6
            };
            let col = |j: usize| Vector3::new(t[(0, j)], t[(1, j)], t[(2, j)]);
            let wc = col(3) - col(0) * d6;
            let got = frame(k, &q, 4);
            let at = Vector3::new(got[(0, 3)], got[(1, 3)], got[(2, 3)]);
            let other = col(3) + col(2) * d6;
            assert!(
                (at - wc).norm() < 1e-9 || (at - other).norm() < 1e-9,
                "seed {seed}: {at:?} {wc:?}"
            );
        }
        // The wrong Euler set: the last three joints are the roll, pitch and yaw of ³R₆.
        if let Some((q, _)) = first_mistaken(&p, WRONG_EULER_SET) {
            seen[2] += 1;
            assert!(sols.iter().any(|s| s[..3] == q[..3]), "seed {seed}");
            let r03: Matrix3<f64> = frame(k, &q, 3).fixed_view::<3, 3>(0, 0).into();
            let r36 = r03.transpose() * t.fixed_view::<3, 3>(0, 0);
            let rpy = Rotation3::from_axis_angle(&Vector3::z_axis(), q[3])
                * Rotation3::from_axis_angle(&Vector3::y_axis(), q[4])
                * Rotation3::from_axis_angle(&Vector3::x_axis(), q[5]);
            assert!((rpy.matrix() - r36).abs().max() < 1e-9, "seed {seed}");
        }
        // Mixed branches: each joint from a solution, the pose not reached.
        if let Some((q, _)) = first_mistaken(&p, BRANCHES_MIXED) {
            seen[3] += 1;
            for (i, x) in q.iter().enumerate() {
                assert!(
                    sols.iter().any(|s| common::wrap(s[i] - x).abs() < 1e-9),
                    "seed {seed}: joint {i}"
                );
            }
            let got = frame(k, &q, 6);
            assert!((got - t).abs().max() > 1e-3, "seed {seed}: the pose is reached");
        }
    }
    assert!(seen.iter().all(|n| *n >= 6), "{seen:?}");
}

#[test]
fn each_mistaken_answer_is_named_by_its_mistake_and_the_right_one_passes() {
    let mut named = [0; 4];
    for seed in 1..=12 {
        let (p, _) = drawn(seed);
        let r = results(&p);
        let first = &r["solutions"][0];
        let branch = first["branch"].as_str().unwrap();
        let v = run(&p, &answer(&first["joints"], Some(branch))).unwrap();
        assert!(v.correct, "seed {seed}: {v:?}");
        for (i, m) in MISTAKES.iter().enumerate() {
            let Some((_, ans)) = first_mistaken(&p, *m) else {
                continue;
            };
            let v = run(&p, &ans).unwrap();
            assert!(!v.correct, "seed {seed} {}", m.id);
            assert_eq!(v.mistake, Some(*m), "seed {seed} {}: {}", m.id, v.explanation);
            assert!(v.explanation.ends_with(m.explanation), "{}", v.explanation);
            named[i] += 1;
        }
    }
    assert!(named.iter().all(|n| *n >= 6), "{named:?}");
}

#[test]
fn a_mistake_that_does_not_apply_is_none() {
    // The PUMA's table ends at the wrist centre (d6 = 0): no offset to take wrongly.
    let (p, _) = bundled("10-puma560-standard.toml");
    assert!(mistaken(&p, WRIST_CENTRE_OFFSET).is_none());
    assert!(mistaken(&p, WRONG_EULER_SET).is_some());
    // The UR5 has no spherical wrist: no Euler set.
    let (u, _) = bundled("40-ur5.toml");
    assert!(mistaken(&u, WRONG_EULER_SET).is_none());
    assert!(mistaken(&u, BRANCHES_MIXED).is_some());
}
