//! Six-joint inverse kinematics (`ik-spatial`): on every bundled arm the methods cover, 200
//! poses made by the forward kinematics of random joint vectors are solved through the
//! library's own entry points (the file parsed, derived and verified); every solution must
//! reproduce the pose (by the nalgebra chain of the table, independently of the solver), the
//! joint vector the pose was made from must be among them, and their number must be the arm's,
//! checked against a numeric multi-start search. Both DH conventions give the same solutions;
//! arms outside the methods and targets out of reach are refused and located; the degenerate
//! poses (the wrist lined up, the wrist centre on axis 1, the stretched elbow) are solved.

use kinematex::algebra::symbol::Symbol;
use kinematex::kinematics::dh::{Chain, Convention};
use kinematex::kinematics::dh_float::numeric_chain;
use kinematex::kinematics::numeric_ik::{self, Options};
use kinematex::verify::Sampler;
use kinematex::{Problem, parse};
use nalgebra::{Matrix4, Rotation3};
use serde_json::Value;

use crate::common::{root, run, temp_problem};

/// A covered arm: its file, the values of its symbols, the joint that is prismatic (by name),
/// and the numbers of solutions a pose may have.
struct Arm {
    file: &'static str,
    values: &'static [(&'static str, &'static str)],
    counts: &'static [usize],
    /// Solved in its table converted to the modified convention (`kinematex convert`); the
    /// poses are made, and the solutions checked, by the file's own (standard) chain.
    modified: bool,
}

const PUMA_CRAIG: &[(&str, &str)] = &[
    ("a2", "0.4318"),
    ("a3", "0.0203"),
    ("d3", "0.15005"),
    ("d4", "0.4318"),
];

/// The PUMA and the Stanford arm reach every pose in reach in 8 ways; an arm with its shoulder
/// offset along the reach (the KR5, the IRB 140) loses the 4 of the back shoulder where that
/// shoulder is too far from the wrist; a UR loses the two elbows of each (shoulder, wrist) pair
/// whose planar arm cannot reach.
const ARMS: &[Arm] = &[
    Arm {
        file: "40-puma560-standard.toml",
        values: &[],
        counts: &[8],
        modified: false,
    },
    Arm {
        file: "41-puma560-modified.toml",
        values: PUMA_CRAIG,
        counts: &[8],
        modified: false,
    },
    Arm {
        file: "30-stanford-arm.toml",
        values: &[("d2", "0.154"), ("d6", "0.263")],
        counts: &[8],
        modified: false,
    },
    Arm {
        file: "60-kuka-kr5.toml",
        values: &[],
        counts: &[8, 4],
        modified: false,
    },
    Arm {
        file: "61-abb-irb140.toml",
        values: &[],
        counts: &[8, 4],
        modified: false,
    },
    Arm {
        file: "50-ur3.toml",
        values: &[],
        counts: &[8, 6, 4, 2],
        modified: false,
    },
    Arm {
        file: "51-ur5.toml",
        values: &[],
        counts: &[8, 6, 4, 2],
        modified: false,
    },
    Arm {
        file: "52-ur10.toml",
        values: &[],
        counts: &[8, 6, 4, 2],
        modified: false,
    },
    // The shoulder offset a1 in the row of joint 2.
    Arm {
        file: "60-kuka-kr5.toml",
        values: &[],
        counts: &[8, 4],
        modified: true,
    },
    Arm {
        file: "61-abb-irb140.toml",
        values: &[],
        counts: &[8, 4],
        modified: true,
    },
];

fn robot_text(file: &str) -> String {
    let text = std::fs::read_to_string(root().join("problems/robots").join(file)).unwrap();
    text[text.find("[robot]").expect("a [robot] table")..].to_string()
}

/// The `[robot]` table (with the tool frame that absorbs the leftover) of a robot file
/// converted to the modified convention.
fn modified_robot_text(file: &str) -> String {
    let path = root().join("problems/robots").join(file);
    let c = kinematex::convert::convert_file(&path, Convention::Modified)
        .unwrap_or_else(|e| panic!("{file}: {e}"));
    assert!(c.text.contains("convention = \"modified\""), "{}", c.text);
    c.text[c.text.find("[robot]").expect("a [robot] table")..].to_string()
}

fn chain_of(file: &str) -> Chain {
    let p = kinematex::load(&root().join("problems/robots").join(file)).unwrap();
    match p {
        Problem::DhForward(l) => l.problem.chain,
        _ => panic!("{file} is not dh-forward"),
    }
}

fn values_text(values: &[(&str, &str)]) -> String {
    if values.is_empty() {
        return String::new();
    }
    let mut s = String::from("\n[values]\n");
    for (k, v) in values {
        s.push_str(&format!("{k} = \"{v}\"\n"));
    }
    s
}

/// A problem file of the robot `robot` (its `[robot]` table's text) reaching the pose `t`,
/// given by xyz and roll–pitch–yaw in radians to 17 digits.
fn problem_text(robot: &str, t: &Matrix4<f64>, values: &[(&str, &str)], extra: &str) -> String {
    let r = Rotation3::from_matrix(&t.fixed_view::<3, 3>(0, 0).into_owned());
    let (roll, pitch, yaw) = r.euler_angles();
    format!(
        "title = \"pose\"\nkind = \"ik-spatial\"\n{extra}{robot}\n[target]\nxyz = [\"{:.17}\", \"{:.17}\", \"{:.17}\"]\nrpy = [\"{roll:.17}rad\", \"{pitch:.17}rad\", \"{yaw:.17}rad\"]\n{}",
        t[(0, 3)],
        t[(1, 3)],
        t[(2, 3)],
        values_text(values)
    )
}

fn value_of(values: &[(&str, &str)], s: &Symbol) -> f64 {
    values
        .iter()
        .find(|(k, _)| *k == s.name())
        .map_or(f64::NAN, |(_, v)| v.parse().unwrap())
}

/// The pose at joint values `q`, by the nalgebra chain of the table.
fn fk(chain: &Chain, values: &[(&str, &str)], q: &[f64]) -> Matrix4<f64> {
    let vars = chain.variables();
    numeric_chain(
        chain,
        &|s: &Symbol| match vars.iter().position(|v| v == s) {
            Some(i) => q[i],
            None => value_of(values, s),
        },
    )
}

fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f64::consts::PI { r - t } else { r }
}

fn is_length(name: &str) -> bool {
    name.starts_with('d')
}

/// The joint vectors of the results' solutions, in joint order.
fn solutions(results: &serde_json::Map<String, Value>, names: &[String]) -> Vec<Vec<f64>> {
    results["solutions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            names
                .iter()
                .map(|n| {
                    s["joints"][n]
                        .as_f64()
                        .unwrap_or_else(|| panic!("{n}: {s}"))
                })
                .collect()
        })
        .collect()
}

fn same(a: &[f64], b: &[f64], names: &[String], tol: f64) -> bool {
    a.iter().zip(b).zip(names).all(|((x, y), n)| {
        if is_length(n) {
            (x - y).abs() < tol
        } else {
            wrap(x - y).abs() < tol
        }
    })
}

/// The distinct solutions a damped least-squares search finds from `starts` random starts.
fn searched(
    chain: &Chain,
    values: &[(&str, &str)],
    t: &Matrix4<f64>,
    starts: usize,
) -> Vec<Vec<f64>> {
    let vars = chain.variables();
    let names: Vec<String> = vars.iter().map(|v| v.name().to_string()).collect();
    let mut rng = Sampler::new(99);
    let mut found: Vec<Vec<f64>> = Vec::new();
    for _ in 0..starts {
        let start: Vec<f64> = names
            .iter()
            .map(|n| {
                if is_length(n) {
                    rng.uniform(-1.0, 1.0)
                } else {
                    rng.uniform(-3.1, 3.1)
                }
            })
            .collect();
        let out = numeric_ik::solve(
            chain,
            &|s: &Symbol| value_of(values, s),
            t,
            &start,
            Options::default(),
        );
        if !out.converged {
            continue;
        }
        if !found.iter().any(|f| same(f, &out.joints, &names, 1e-6)) {
            found.push(out.joints);
        }
    }
    found
}

/// A random joint vector away from the singularities: the middle wrist joint at least 0.15 rad
/// from 0 and ±π, the boom between 0.3 and 0.8.
fn joint_vector(rng: &mut Sampler, names: &[String]) -> Vec<f64> {
    loop {
        let q: Vec<f64> = names
            .iter()
            .map(|n| {
                if is_length(n) {
                    rng.uniform(0.3, 0.8)
                } else {
                    rng.uniform(-3.0, 3.0)
                }
            })
            .collect();
        if q[4].sin().abs() > 0.15 {
            return q;
        }
    }
}

#[test]
fn every_covered_arm_solves_200_random_poses_completely() {
    // The arms are independent: each core takes the next arm (the test is the longest of the
    // suite, and alone on one core it would be the last to finish).
    crate::common::on_every_core(ARMS, every_pose_of);
}

/// 200 random poses of one arm, solved completely (see the test above).
fn every_pose_of(arm: &Arm) {
    let chain = chain_of(arm.file);
    let robot = if arm.modified {
        modified_robot_text(arm.file)
    } else {
        robot_text(arm.file)
    };
    let label = format!(
        "{}{}",
        arm.file,
        if arm.modified { " (modified)" } else { "" }
    );
    let names: Vec<String> = chain
        .variables()
        .iter()
        .map(|v| v.name().to_string())
        .collect();
    let mut rng = Sampler::new(22);
    let mut tally = std::collections::BTreeMap::new();
    let mut searched_poses = 0;
    for pose in 0..200 {
        let q = joint_vector(&mut rng, &names);
        let t = fk(&chain, arm.values, &q);
        let text = problem_text(&robot, &t, arm.values, "");
        let p = parse("pose.toml", &text).unwrap_or_else(|d| panic!("{d}"));
        let r = kinematex::grade::mistake::results(&p)
            .unwrap_or_else(|| panic!("{}: pose {pose} does not derive", label));
        let sols = solutions(&r, &names);
        for s in &sols {
            let err = (fk(&chain, arm.values, s) - t).abs().max();
            assert!(
                err < 1e-9,
                "{}: pose {pose}: a solution misses by {err:e}",
                label
            );
        }
        assert!(
            sols.iter().any(|s| same(s, &q, &names, 1e-9)),
            "{}: pose {pose}: {q:?} is not among {sols:?}",
            label
        );
        assert_eq!(r["count"].as_u64(), Some(sols.len() as u64));
        assert!(
            arm.counts.contains(&sols.len()),
            "{}: pose {pose} has {} solutions",
            label,
            sols.len()
        );
        *tally.entry(sols.len()).or_insert(0) += 1;
        // Completeness, independently: a numeric search from many starts finds the same
        // solutions, on the first pose of each count (the search is slow).
        if tally[&sols.len()] == 1 {
            searched_poses += 1;
            let found = searched(&chain, arm.values, &t, 120);
            assert_eq!(
                found.len(),
                sols.len(),
                "{}: pose {pose}: the search finds {found:?}, the closed form {sols:?}",
                label
            );
            for f in &found {
                assert!(
                    sols.iter().any(|s| same(s, f, &names, 1e-6)),
                    "{}: {f:?} missed",
                    label
                );
            }
        }
    }
    // Most poses have all 8.
    assert!(
        tally.get(&8).copied().unwrap_or(0) > 100,
        "{}: {tally:?}",
        label
    );
    eprintln!(
        "{}: solutions per pose {tally:?}, {searched_poses} searched",
        label
    );
}

/// The solutions of a problem text as (branch, joints) sorted by branch.
fn solved(text: &str, names: &[String]) -> Vec<(String, Vec<f64>)> {
    let p = parse("pose.toml", text).unwrap_or_else(|d| panic!("{d}"));
    let r = kinematex::grade::mistake::results(&p).unwrap();
    let mut out: Vec<(String, Vec<f64>)> = r["solutions"]
        .as_array()
        .unwrap()
        .iter()
        .zip(solutions(&r, names))
        .map(|(s, q)| (s["branch"].as_str().unwrap().to_string(), q))
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

#[test]
fn both_conventions_give_the_same_solutions() {
    // The PUMA 560 standard table and `kinematex convert` of it to the modified convention.
    let dir = tempfile::tempdir().unwrap();
    let converted = dir.path().join("puma-modified.toml");
    let out = run(&[
        "convert",
        "problems/robots/40-puma560-standard.toml",
        "--to",
        "modified",
        "-o",
        converted.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&converted).unwrap();
    assert!(text.contains("convention = \"modified\""));
    let modified = text[text.find("[robot]").unwrap()..].to_string();
    let standard = robot_text("40-puma560-standard.toml");
    let chain = chain_of("40-puma560-standard.toml");
    let names: Vec<String> = chain
        .variables()
        .iter()
        .map(|v| v.name().to_string())
        .collect();
    let mut rng = Sampler::new(5);
    for _ in 0..20 {
        let q = joint_vector(&mut rng, &names);
        let t = fk(&chain, &[], &q);
        let a = solved(&problem_text(&standard, &t, &[], ""), &names);
        let b = solved(&problem_text(&modified, &t, &[], ""), &names);
        assert_eq!(a.len(), 8);
        assert_eq!(
            a.iter().map(|x| &x.0).collect::<Vec<_>>(),
            b.iter().map(|x| &x.0).collect::<Vec<_>>(),
            "the branches differ"
        );
        for ((na, qa), (_, qb)) in a.iter().zip(&b) {
            assert!(same(qa, qb, &names, 1e-9), "{na}: {qa:?} against {qb:?}");
        }
    }
}

/// Runs `check` on a problem text, and returns the exit code and the error text.
fn check(name: &str, text: &str) -> (i32, String) {
    let (_dir, path) = temp_problem(name, text.as_bytes());
    let out = run(&["check", path.to_str().unwrap()]);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn arms_outside_the_methods_and_targets_out_of_reach_are_refused_and_located() {
    let pose = "[target]\nxyz = [\"0.4\", \"0.1\", \"0.3\"]\n";
    // (robot file, what the message says, the field it points at)
    let cases = [
        (
            "70-kinova-jaco.toml",
            "the axes of joints 4, 5 and 6 do not meet in one point",
            "robot.links[5].d",
        ),
        (
            "71-kinova-mico.toml",
            "the axis of joint 4 is not parallel to those of joints 2 and 3",
            "robot.links[5].d",
        ),
        (
            "80-franka-panda.toml",
            "the arm has 7 joints",
            "robot.links",
        ),
        ("81-kuka-lwr4.toml", "the arm has 7 joints", "robot.links"),
        ("20-scara-spong.toml", "the arm has 4 joints", "robot.links"),
        ("13-articulated.toml", "the arm has 3 joints", "robot.links"),
    ];
    for (file, says, field) in cases {
        let text = format!(
            "title = \"t\"\nkind = \"ik-spatial\"\n{}\n{pose}",
            robot_text(file)
        );
        let (code, err) = check("arm.toml", &text);
        assert_eq!(code, 2, "{file}: {err}");
        assert!(err.contains(says), "{file}: {err}");
        assert!(
            err.contains(&format!("= field: {field}\n")),
            "{file}: {err}"
        );
        assert!(err.contains("arm.toml:"), "{file}: not located: {err}");
    }
    // Out of reach: beyond the arm, and nearer to axis 1 than the shoulder offset; exit 2,
    // or 0 where the file expects it.
    let robot = robot_text("40-puma560-standard.toml");
    for (xyz, says) in [
        (
            "[\"2\", \"0\", \"0.3\"]",
            "the wrist point is at distance r = 2.022375 from the shoulder",
        ),
        (
            "[\"0.05\", \"0.02\", \"0.3\"]",
            "the wrist point is at distance 0.053852 from axis 1, nearer than the arm's offset 0.15005",
        ),
    ] {
        let text =
            format!("title = \"t\"\nkind = \"ik-spatial\"\n{robot}\n[target]\nxyz = {xyz}\n");
        let (code, err) = check("far.toml", &text);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(says), "{err}");
        let expected = text.replace(
            "kind = \"ik-spatial\"\n",
            "kind = \"ik-spatial\"\nexpect = \"unreachable\"\n",
        );
        let (code, err) = check("far.toml", &expected);
        assert_eq!(code, 0, "{err}");
        let p = parse("far.toml", &expected).unwrap();
        let s = kinematex::solve(&p).unwrap();
        assert!(s.unreachable().unwrap().contains(says));
        assert_eq!(s.results["reachable"], false);
        assert_eq!(s.results["solutions"], serde_json::json!([]));
    }
}

#[test]
fn bad_targets_are_located() {
    let robot = robot_text("40-puma560-standard.toml");
    // (the [target] table, what the message says, the field)
    let cases = [
        (
            "[target]\nmatrix = [[\"1\", \"0\", \"0\", \"0.4\"], [\"0\", \"1\", \"0\", \"0\"]]\n",
            "the matrix has 2 rows; it takes 3 or 4",
            "target.matrix",
        ),
        (
            "[target]\nmatrix = [[\"0.7071\", \"-0.7071\", \"0\", \"0.4\"], [\"0.7071\", \"0.7071\", \"0\", \"0\"], [\"0\", \"0\", \"1\", \"0.3\"]]\n",
            "the matrix is not a rigid motion",
            "target.matrix",
        ),
        (
            "[target]\nxyz = [\"0.4\", \"0\", \"q1\"]\n",
            "`q1` is a joint variable",
            "target.xyz[3]",
        ),
        (
            "[target]\nxyz = [\"0.4\", \"0\", \"h\"]\n",
            "no value for `h`",
            "target",
        ),
        (
            "[target]\nxyz = [\"0.4\", \"0.2\", \"0.3\"]\nbranch = \"elbow-upp\"\n",
            "`elbow-upp` is not a branch",
            "target.branch",
        ),
        (
            "[target]\nxyz = [\"0.4\", \"0.2\", \"0.3\"]\nbranch = \"boom-out\"\n",
            "`boom-out` is no branch of this arm",
            "target.branch",
        ),
        (
            "[target]\nxyz = [\"0.4\", \"0.2\", \"0.3\"]\n\n[values]\nL9 = \"1\"\n",
            "`L9` has a value but is not used",
            "values.L9",
        ),
    ];
    for (target, says, field) in cases {
        let text = format!("title = \"t\"\nkind = \"ik-spatial\"\n{robot}\n{target}");
        let (code, err) = check("bad.toml", &text);
        assert_eq!(code, 2, "{target}: {err}");
        assert!(err.contains(says), "{target}: {err}");
        assert!(
            err.contains(&format!("= field: {field}\n")),
            "{target}: {err}"
        );
    }
}

fn results_of(text: &str) -> serde_json::Map<String, Value> {
    let p = parse("pose.toml", text).unwrap_or_else(|d| panic!("{d}"));
    let s = kinematex::solve(&p).unwrap_or_else(|e| panic!("{e}"));
    s.results
}

#[test]
fn the_wrist_lined_up_gives_a_family_proven_exactly() {
    // Corke's PUMA at q = 0: θ5 = 0, the axes of joints 4 and 6 on one line.
    let text = format!(
        "title = \"t\"\nkind = \"ik-spatial\"\n{}\n[target]\nmatrix = [[\"1\", \"0\", \"0\", \"0.4521\"], [\"0\", \"1\", \"0\", \"-0.15005\"], [\"0\", \"0\", \"1\", \"0.4318\"]]\n",
        robot_text("40-puma560-standard.toml")
    );
    let r = results_of(&text);
    assert_eq!(r["infinitely_many"], true);
    let lined: Vec<&Value> = r["solutions"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["wrist"] == "lined")
        .collect();
    assert_eq!(lined.len(), 1, "{r:?}");
    let s = lined[0];
    assert_eq!(s["exact"], true);
    assert_eq!(s["joints"]["q4"], "arbitrary");
    assert_eq!(s["joints"]["q6"], "-q4");
    assert_eq!(s["joints"]["q5"], 0.0);
    assert_eq!(
        r["degenerate"],
        serde_json::json!([{"case": "wrist-lined-up", "free": "q4", "combination": "q4 + q6", "value": 0.0}])
    );
    // Every member of the family reaches the pose.
    let chain = chain_of("40-puma560-standard.toml");
    for q4 in [-2.0, 0.3, 1.7] {
        let q = [0.0, 0.0, 0.0, q4, 0.0, -q4];
        let t = fk(&chain, &[], &q);
        let want = Matrix4::new(
            1.0, 0.0, 0.0, 0.4521, 0.0, 1.0, 0.0, -0.15005, 0.0, 0.0, 1.0, 0.4318, 0.0, 0.0, 0.0,
            1.0,
        );
        assert!((t - want).abs().max() < 1e-12);
    }
    // The other branches of this pose have the wrist away from the line: 7 in all.
    assert_eq!(r["count"], 7);
}

#[test]
fn the_wrist_centre_on_axis_1_frees_joint_1() {
    // The KR5 with its wrist centre straight above the base: every θ1 is a solution.
    let text = format!(
        "title = \"t\"\nkind = \"ik-spatial\"\n{}\n[target]\nxyz = [\"0\", \"0\", \"1.2\"]\n",
        robot_text("60-kuka-kr5.toml")
    );
    let r = results_of(&text);
    assert_eq!(r["infinitely_many"], true);
    assert_eq!(
        r["degenerate"],
        serde_json::json!([{"case": "wrist-point-on-axis-1", "free": "theta1"}])
    );
    let chain = chain_of("60-kuka-kr5.toml");
    let names: Vec<String> = chain
        .variables()
        .iter()
        .map(|v| v.name().to_string())
        .collect();
    let sols = solutions(&r, &names);
    assert_eq!(sols.len(), 4);
    let t = Matrix4::new_translation(&nalgebra::Vector3::new(0.0, 0.0, 1.2));
    for (s, v) in sols.iter().zip(r["solutions"].as_array().unwrap()) {
        assert_eq!(v["shoulder"], "free");
        assert_eq!(v["free"], serde_json::json!(["theta1"]));
        assert_eq!(s[0], 0.0);
        assert!((fk(&chain, &[], s) - t).abs().max() < 1e-12);
        // Turning joint 1 alone keeps the point (on axis 1) but turns the tool: the wrist joints
        // differ from one member of the family to the next.
        let mut turned = s.clone();
        turned[0] = 1.0;
        let moved = fk(&chain, &[], &turned);
        assert!((moved.fixed_view::<3, 1>(0, 3) - t.fixed_view::<3, 1>(0, 3)).norm() < 1e-12);
        assert!((moved.fixed_view::<3, 3>(0, 0) - t.fixed_view::<3, 3>(0, 0)).norm() > 0.1);
    }
}

#[test]
fn the_stretched_elbow_has_one_root() {
    // Corke's PUMA with the forearm in line with the upper arm: q3 = atan2(−d4, a3).
    let chain = chain_of("40-puma560-standard.toml");
    let q3 = (-0.4318f64).atan2(0.0203);
    let q = [0.4, 0.3, q3, 0.2, 0.9, -0.5];
    let t = fk(&chain, &[], &q);
    let text = problem_text(&robot_text("40-puma560-standard.toml"), &t, &[], "");
    let r = results_of(&text);
    let names: Vec<String> = chain
        .variables()
        .iter()
        .map(|v| v.name().to_string())
        .collect();
    let sols = solutions(&r, &names);
    assert_eq!(sols.len(), 4, "{r:?}");
    assert!(sols.iter().any(|s| same(s, &q, &names, 1e-6)));
    for v in r["solutions"].as_array().unwrap() {
        assert_eq!(v["elbow"], "stretched");
    }
    assert!(
        r["degenerate"]
            .as_array()
            .unwrap()
            .iter()
            .any(|d| d["case"] == "elbow-stretched")
    );
}

#[test]
fn a_branch_chooses_the_solutions_and_names_follow_the_geometry() {
    let chain = chain_of("40-puma560-standard.toml");
    // Corke's PUMA at q = (0, 0, 0, 0, 0.5, 0): the upper arm forward, the forearm up, so the
    // elbow is below the line from the shoulder to the wrist; the shoulder offset d3 is to the
    // right seen from above (−y with the arm along +x): VAL's RIGHTY, BELOW, NOFLIP.
    let q = [0.0, 0.0, 0.0, 0.0, 0.5, 0.0];
    let t = fk(&chain, &[], &q);
    let text = problem_text(&robot_text("40-puma560-standard.toml"), &t, &[], "").replace(
        "rad\"]\n",
        "rad\"]\nbranch = \"shoulder-right/elbow-down/no-flip\"\n",
    );
    let r = results_of(&text);
    let names: Vec<String> = chain
        .variables()
        .iter()
        .map(|v| v.name().to_string())
        .collect();
    let sols = solutions(&r, &names);
    assert_eq!(r["count"], 8);
    assert_eq!(sols.len(), 1, "{r:?}");
    assert!(same(&sols[0], &q, &names, 1e-9));
    assert_eq!(
        r["solutions"][0]["branch"],
        "shoulder-right/elbow-down/no-flip"
    );
    // A part of a branch chooses every solution that has it.
    let text = text.replace(
        "branch = \"shoulder-right/elbow-down/no-flip\"",
        "branch = \"flip\"",
    );
    let r = results_of(&text);
    assert_eq!(r["solutions"].as_array().unwrap().len(), 4);
}

#[test]
fn the_json_results_name_the_method_the_branches_and_the_joints() {
    let text = format!(
        "title = \"t\"\nkind = \"ik-spatial\"\n{}\n[target]\nxyz = [\"0.5\", \"0.2\", \"0.3\"]\nrpy = [\"0.3rad\", \"0.6rad\", \"-0.4rad\"]\n",
        robot_text("51-ur5.toml")
    );
    let r = results_of(&text);
    assert_eq!(r["method"], "parallel-axes");
    assert!(r.get("euler").is_none());
    let s = &r["solutions"][0];
    let keys: Vec<&String> = s.as_object().unwrap().keys().collect();
    assert_eq!(
        keys,
        ["branch", "shoulder", "elbow", "wrist", "exact", "joints"]
    );
    let joints: Vec<&String> = s["joints"].as_object().unwrap().keys().collect();
    assert_eq!(
        joints,
        ["theta1", "theta2", "theta3", "theta4", "theta5", "theta6"]
    );
    let puma = format!(
        "title = \"t\"\nkind = \"ik-spatial\"\n{}\n[target]\nxyz = [\"0.5\", \"0.2\", \"0.3\"]\n",
        robot_text("40-puma560-standard.toml")
    );
    let r = results_of(&puma);
    assert_eq!(
        (&r["method"], &r["euler"]),
        (&Value::from("spherical-wrist"), &Value::from("ZYZ"))
    );
    assert_eq!(r["wrist_point"], serde_json::json!([0.5, 0.2, 0.3]));
}

#[test]
fn the_base_and_tool_frames_are_taken_off_the_target() {
    // The PUMA on its pedestal (Corke's 0.67183 m, turned 30°) with a 0.2 m tool: the chain must
    // reach base⁻¹·T·tool⁻¹, and every solution, put back with the frames, reaches T.
    let robot = robot_text("40-puma560-standard.toml").replacen(
        "\n[[robot.links]]",
        "\n[robot.base]\nxyz = [\"0\", \"0\", \"0.67183\"]\nrpy = [\"0\", \"0\", \"30deg\"]\n[robot.tool]\nxyz = [\"0\", \"0\", \"0.2\"]\n\n[[robot.links]]",
        1,
    );
    let chain = chain_of("40-puma560-standard.toml");
    let names: Vec<String> = chain
        .variables()
        .iter()
        .map(|v| v.name().to_string())
        .collect();
    let base = Matrix4::new_translation(&nalgebra::Vector3::new(0.0, 0.0, 0.67183))
        * Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), 30f64.to_radians())
            .to_homogeneous();
    let tool = Matrix4::new_translation(&nalgebra::Vector3::new(0.0, 0.0, 0.2));
    let mut rng = Sampler::new(11);
    for _ in 0..10 {
        let q = joint_vector(&mut rng, &names);
        let t = base * fk(&chain, &[], &q) * tool;
        let r = results_of(&problem_text(&robot, &t, &[], ""));
        let sols = solutions(&r, &names);
        assert_eq!(sols.len(), 8);
        assert!(sols.iter().any(|s| same(s, &q, &names, 1e-9)));
        for s in &sols {
            assert!((base * fk(&chain, &[], s) * tool - t).abs().max() < 1e-9);
        }
    }
}

#[test]
fn an_arm_without_a_sideways_offset_has_its_shoulder_front_or_back() {
    // The KR5 at q1 = 0 with its wrist centre ahead of axis 1 (x > 0, the side of the shoulder's
    // offset a1 = 0.18 along x1): the shoulder faces the wrist. The other root of q1, turned by
    // 180°, reaches over backwards.
    let chain = chain_of("60-kuka-kr5.toml");
    let names: Vec<String> = chain
        .variables()
        .iter()
        .map(|v| v.name().to_string())
        .collect();
    let q = [0.0, -0.5, 0.3, 0.2, 0.8, 0.1];
    let r = results_of(&problem_text(
        &robot_text("60-kuka-kr5.toml"),
        &fk(&chain, &[], &q),
        &[],
        "",
    ));
    assert!(r["wrist_point"][0].as_f64().unwrap() > 0.0);
    let sols = solutions(&r, &names);
    let k = sols.iter().position(|s| same(s, &q, &names, 1e-9)).unwrap();
    assert_eq!(r["solutions"][k]["shoulder"], "front");
    for (s, v) in sols.iter().zip(r["solutions"].as_array().unwrap()) {
        let back = wrap(s[0] - std::f64::consts::PI).abs() < 1e-9;
        assert_eq!(v["shoulder"] == "back", back, "{v}");
    }
}

#[test]
fn the_bundled_pages_find_their_joint_vector_exactly() {
    // (page, the joint vector its pose was made from, in degrees, the boom in metres; the count)
    let pages: &[(&str, [f64; 6], usize)] = &[
        (
            "10-puma560-standard.toml",
            [60.0, 30.0, -30.0, 30.0, 60.0, 0.0],
            8,
        ),
        (
            "11-puma560-modified.toml",
            [60.0, 30.0, -30.0, 30.0, 60.0, 0.0],
            8,
        ),
        (
            "20-stanford-arm.toml",
            [30.0, 60.0, 0.5, 30.0, 60.0, 0.0],
            8,
        ),
        ("30-kuka-kr5.toml", [30.0, -45.0, 45.0, 30.0, 60.0, 0.0], 8),
        (
            "31-abb-irb140.toml",
            [30.0, -45.0, 45.0, 30.0, 60.0, 0.0],
            8,
        ),
        ("40-ur5.toml", [30.0, -60.0, 90.0, -30.0, 60.0, 0.0], 8),
        ("50-puma560-wrist-lined-up.toml", [0.0; 6], 7),
    ];
    for (page, q, count) in pages {
        let s = crate::common::solve_bundled(&format!("problems/ik-spatial/{page}"));
        let r = &s.results;
        assert_eq!(r["count"], *count, "{page}");
        let names: Vec<String> = r["solutions"][0]["joints"]
            .as_object()
            .unwrap()
            .keys()
            .cloned()
            .collect();
        let q: Vec<f64> = q
            .iter()
            .zip(&names)
            .map(|(v, n)| if is_length(n) { *v } else { v.to_radians() })
            .collect();
        let hit = r["solutions"].as_array().unwrap().iter().find(|v| {
            let js: Vec<f64> = names
                .iter()
                .map(|n| v["joints"][n].as_f64().unwrap_or(0.0))
                .collect();
            same(&js, &q, &names, 1e-9)
        });
        let hit = hit.unwrap_or_else(|| panic!("{page}: {q:?} is not among the solutions"));
        assert_eq!(hit["exact"], true, "{page}: {hit}");
        assert!(s.verification.exact_entries > 12, "{page}");
    }
}
