//! Motion: the singular configurations of a Jacobian with named factors (their product, the
//! constant included, is the printed determinant exactly), velocity and statics on a jacobian
//! problem, and trajectories.

use kinematex::Poly;
use kinematex::algebra::lower::value;

use crate::common::{root, run};

fn poly(s: &str) -> Poly {
    value(s)
        .unwrap_or_else(|e| panic!("{s}: {e:?}"))
        .expand()
        .unwrap()
}

/// The JSON of `solve --format json` of a bundled file.
fn json(rel: &str) -> serde_json::Value {
    let out = run(&["solve", rel, "--format", "json"]);
    assert!(
        out.status.success(),
        "{rel}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

#[test]
fn singular_factors_multiply_to_the_determinant() {
    // (file, the joint variables, the least number of named factors that depend on them)
    let cases: &[(&str, &[&str], usize)] = &[
        (
            "problems/beyond/05-jacobian-puma560-craig.toml",
            &["theta"],
            3,
        ),
        (
            "problems/beyond/06-jacobian-stanford.toml",
            &["theta", "d3"],
            3,
        ),
        ("problems/motion/20-singular-ur5.toml", &["theta"], 3),
        ("problems/beyond/02-jacobian-planar-2r.toml", &["theta"], 1),
    ];
    for (rel, vars, least) in cases {
        assert!(root().join(rel).exists(), "{rel}");
        let j = json(rel);
        let det = j["determinant"].as_str().expect("a determinant");
        let factors = j["singularities"].as_array().expect("singularities");
        let product: Vec<String> = factors
            .iter()
            .map(|f| format!("({})", f["factor"].as_str().unwrap()))
            .collect();
        assert_eq!(
            poly(&product.join("*")),
            poly(det),
            "{rel}: the factors do not multiply to the determinant"
        );
        let on_joints = factors
            .iter()
            .filter(|f| {
                let s = f["factor"].as_str().unwrap();
                vars.iter().any(|v| s.contains(v))
            })
            .count();
        assert!(on_joints >= *least, "{rel}: {factors:#?}");
        for f in factors {
            assert!(!f["meaning"].as_str().unwrap().is_empty(), "{rel}");
        }
    }
}

#[test]
fn the_puma_and_the_ur5_name_wrist_elbow_and_shoulder() {
    let meanings = |rel: &str| -> Vec<(String, String)> {
        json(rel)["singularities"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| {
                (
                    f["factor"].as_str().unwrap().to_string(),
                    f["meaning"].as_str().unwrap().to_string(),
                )
            })
            .collect()
    };
    let puma = meanings("problems/beyond/05-jacobian-puma560-craig.toml");
    let find = |ms: &[(String, String)], word: &str| {
        ms.iter()
            .find(|(_, m)| m.starts_with(word))
            .map(|(f, _)| f.clone())
            .unwrap_or_else(|| panic!("no {word} in {ms:#?}"))
    };
    assert_eq!(poly(&find(&puma, "the wrist")), poly("sin(theta5)"));
    assert_eq!(
        poly(&find(&puma, "the shoulder")),
        poly("a2*cos(theta2) + a3*cos(theta2 + theta3) - d4*sin(theta2 + theta3)")
    );
    assert_eq!(
        poly(&find(&puma, "the elbow")),
        poly("d4*cos(theta3) + a3*sin(theta3)")
    );
    let ur5 = meanings("problems/motion/20-singular-ur5.toml");
    assert_eq!(poly(&find(&ur5, "the elbow")), poly("sin(theta3)"));
    assert_eq!(poly(&find(&ur5, "the wrist")), poly("sin(theta5)"));
    assert_eq!(
        poly(&find(&ur5, "the remaining factor")),
        poly("a2*cos(theta2) + a3*cos(theta2 + theta3) + d5*sin(theta2 + theta3 + theta4)")
    );
}
