//! `kinematex grade` of a dynamics answer (`torque = […]`, `matrix = [[…]]` for the mass matrix,
//! `gravity = […]`): the named mistakes of the Euler–Lagrange derivation (the ½ of the kinetic
//! energy dropped, the parallel-axis term left out, gravity's sign, the Coriolis terms counted
//! once) diagnosed from answers written by hand (Craig's 2R arm with point masses, a rod
//! pendulum) and from the mistaken results the crate derives for every small bundled problem;
//! the right answer accepted; an unrelated wrong answer named as no mistake.

use serde_json::Value;

use crate::common::temp_problem;

const POINT_MASSES: &str = "problems/dynamics/02-planar-2r-point-masses.toml";

/// A rod of length l about its end, frame {1} at its tip (standard DH): M = m l²/3.
const ROD: &str = r#"title = "A rod pendulum"
kind = "dynamics"

[robot]
convention = "standard"

[[robot.links]]
joint = "revolute"
a = "l"
alpha = "0"
d = "0"
theta = "theta1"
mass = "m"
com = ["-l/2", "0", "0"]
inertia = ["0", "m*l^2/12", "m*l^2/12"]

[gravity]
vector = ["g", "0", "0"]
"#;

/// Grades an answer against a problem file: exit code, JSON verdict (a verdict there must be).
fn grade(problem: &str, answer: &str) -> (i32, Value) {
    let (code, json, err) = crate::common::grade_path(problem, answer);
    assert!(!json.is_null(), "{problem}: {answer}: {err}");
    (code, json)
}

fn list(v: &[String]) -> String {
    let q: Vec<String> = v.iter().map(|e| format!("\"{e}\"")).collect();
    format!("[{}]", q.join(", "))
}

/// The answer file of one result field: `torque` and `gravity` are lists, `mass_matrix` is
/// answered as `matrix`.
fn answer(field: &str, v: &Value) -> String {
    let strings = |v: &Value| -> Vec<String> {
        (v.as_array().unwrap().iter())
            .map(|e| e.as_str().unwrap().to_string())
            .collect()
    };
    match field {
        "mass_matrix" => {
            let rows: Vec<String> = (v.as_array().unwrap().iter())
                .map(|r| list(&strings(r)))
                .collect();
            format!("matrix = [{}]\n", rows.join(", "))
        }
        _ => format!("{field} = {}\n", list(&strings(v))),
    }
}

#[test]
fn each_named_mistake_is_diagnosed_from_a_hand_answer() {
    let (_d, rod) = temp_problem("rod.toml", ROD.as_bytes());
    let rod = rod.to_str().unwrap().to_string();
    let t2 = "m2*(l2^2 + l1*l2*c2)*thetaddot1 + l2^2*m2*thetaddot2 + l1*l2*m2*s2*thetadot1^2 + g*l2*m2*C12";
    // (problem, answer, the mistake it shows); Craig's eq. 6.60 with the slip in it.
    let cases: &[(&str, String, &str)] = &[
        (
            POINT_MASSES,
            format!(
                "torque = [\"(m1 + m2)*l1^2*thetaddot1 + m2*l2^2*(thetaddot1 + thetaddot2) + m2*l1*l2*c2*(2*thetaddot1 + thetaddot2) - m2*l1*l2*s2*thetadot2^2 - m2*l1*l2*s2*thetadot1*thetadot2 + m2*l2*g*C12 + (m1 + m2)*l1*g*c1\", \"{t2}\"]\n"
            ),
            "coriolis-once",
        ),
        (
            POINT_MASSES,
            "gravity = [\"-m2*l2*g*C12 - (m1 + m2)*l1*g*c1\", \"-m2*l2*g*C12\"]\n".into(),
            "gravity-sign",
        ),
        (
            POINT_MASSES,
            "matrix = [[\"2*((m1 + m2)*l1^2 + m2*l2^2 + 2*m2*l1*l2*c2)\", \"2*m2*(l2^2 + l1*l2*c2)\"], [\"2*m2*(l2^2 + l1*l2*c2)\", \"2*m2*l2^2\"]]\n".into(),
            "kinetic-energy-half",
        ),
        (&rod, "matrix = [[\"m*l^2/12\"]]\n".into(), "parallel-axis"),
        (
            &rod,
            "torque = [\"m*l^2/12*thetaddot1 + m*g*l/2*sin(theta1)\"]\n".into(),
            "parallel-axis",
        ),
        (
            &rod,
            "torque = [\"2*m*l^2/3*thetaddot1 + m*g*l/2*sin(theta1)\"]\n".into(),
            "kinetic-energy-half",
        ),
        (
            &rod,
            "torque = [\"m*l^2/3*thetaddot1 - m*g*l/2*sin(theta1)\"]\n".into(),
            "gravity-sign",
        ),
    ];
    for (problem, text, want) in cases {
        let (code, v) = grade(problem, text);
        assert_eq!(code, 1, "{want}: {v}");
        assert_eq!(v["correct"], false, "{want}: {v}");
        assert_eq!(v["mistake"], *want, "{want}: {v}");
    }
    // The right answers, in the page's and in other forms.
    let rights: &[(&str, String)] = &[
        (
            POINT_MASSES,
            format!(
                "torque = [\"(m1 + m2)*l1^2*thetaddot1 + m2*l2^2*(thetaddot1 + thetaddot2) + m2*l1*l2*c2*(2*thetaddot1 + thetaddot2) - m2*l1*l2*s2*thetadot2^2 - 2*m2*l1*l2*s2*thetadot1*thetadot2 + m2*l2*g*cos(theta1 + theta2) + (m1 + m2)*l1*g*c1\", \"{t2}\"]\n"
            ),
        ),
        (&rod, "matrix = [[\"m*l^2/12 + m*(l/2)^2\"]]\n".into()),
        (&rod, "gravity = [\"m*g*l*sin(theta1)/2\"]\n".into()),
    ];
    for (problem, text) in rights {
        let (code, v) = grade(problem, text);
        assert_eq!(
            (code, &v["correct"]),
            (0, &Value::Bool(true)),
            "{text}: {v}"
        );
        assert_eq!(v["mistake"], Value::Null);
    }
}

#[test]
fn the_mistaken_results_of_every_small_bundled_problem_are_diagnosed() {
    // The pendulum, the 2R arms, the RP arm and the rod: each mistake that changes an answer
    // is made (derived by the crate), written as the answer, and named.
    let (_d, rod) = temp_problem("rod.toml", ROD.as_bytes());
    let rod = rod.to_str().unwrap().to_string();
    let problems = [
        "problems/dynamics/01-pendulum.toml",
        POINT_MASSES,
        "problems/dynamics/03-planar-2r-rods.toml",
        "problems/dynamics/04-rp-arm.toml",
        rod.as_str(),
    ];
    let mistakes = [
        "kinetic-energy-half",
        "parallel-axis",
        "gravity-sign",
        "coriolis-once",
    ];
    let mut made = std::collections::BTreeMap::new();
    for file in problems {
        let path = if file.starts_with('/') {
            std::path::PathBuf::from(file)
        } else {
            crate::common::root().join(file)
        };
        let p = kinematex::load(&path).unwrap_or_else(|d| panic!("{d}"));
        let right = kinematex::grade::mistake::results(&p).expect("derives");
        for field in ["torque", "mass_matrix", "gravity"] {
            let (code, v) = grade(file, &answer(field, &right[field]));
            assert_eq!(code, 0, "{file} {field}: {v}");
            for name in mistakes {
                let m = kinematex::grade::mistake::Mistake::from_name(name).expect("declared");
                let Some(wrong) = kinematex::grade::mistake::mistaken(&p, m) else {
                    continue;
                };
                if wrong[field] == right[field] {
                    continue;
                }
                let (code, v) = grade(file, &answer(field, &wrong[field]));
                assert_eq!(code, 1, "{file} {field} {name}: {v}");
                assert_eq!(v["mistake"], name, "{file} {field} {name}: {v}");
                *made.entry(name).or_insert(0) += 1;
            }
        }
        // An unrelated wrong answer: the last torque three times the right one.
        let mut t = right["torque"].clone();
        let last = t.as_array_mut().unwrap().last_mut().unwrap();
        *last = Value::String(format!("3*({})", last.as_str().unwrap()));
        let (code, v) = grade(file, &answer("torque", &t));
        assert_eq!(code, 1, "{file}: {v}");
        assert_eq!(v["mistake"], Value::Null, "{file}: {v}");
    }
    // Every mistake is made somewhere: on τ, M and G for the half (M), gravity and the axis.
    for name in mistakes {
        assert!(made.get(name).is_some_and(|k| *k >= 2), "{name}: {made:?}");
    }
}
