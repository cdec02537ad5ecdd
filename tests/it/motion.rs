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

/// The value of a SymPy expression at t and the symbols' values.
fn at(s: &str, t: f64, vals: &[(&str, f64)]) -> f64 {
    poly(s).eval(&|x| {
        if x.name() == "t" {
            t
        } else {
            vals.iter()
                .find(|(n, _)| *n == x.name())
                .map_or_else(|| panic!("{}", x.name()), |(_, v)| *v)
        }
    })
}

fn strings(v: &serde_json::Value) -> Vec<String> {
    match v {
        serde_json::Value::String(s) => vec![s.clone()],
        serde_json::Value::Array(a) => a.iter().map(|x| x.as_str().unwrap().to_string()).collect(),
        _ => panic!("{v}"),
    }
}

#[test]
#[allow(clippy::needless_range_loop)] // a segment's index reaches into three lists
fn trajectories_meet_their_conditions_and_join() {
    let vals = [
        ("q0", 0.3),
        ("qf", 1.7),
        ("tf", 2.5),
        ("v0", -0.4),
        ("vf", 0.9),
    ];
    // (file, [(segment, order, t, value)], the segments' ends, orders continuous at them)
    type Case<'a> = (&'a str, Vec<(usize, usize, f64, f64)>, Vec<f64>, usize);
    let cases: Vec<Case> = vec![
        (
            "problems/motion/01-cubic.toml",
            vec![
                (0, 0, 0.0, 15.0),
                (0, 1, 0.0, 0.0),
                (0, 0, 3.0, 75.0),
                (0, 1, 3.0, 0.0),
            ],
            vec![],
            0,
        ),
        (
            "problems/motion/02-cubic-symbolic.toml",
            vec![
                (0, 0, 0.0, 0.3),
                (0, 1, 0.0, -0.4),
                (0, 0, 2.5, 1.7),
                (0, 1, 2.5, 0.9),
            ],
            vec![],
            0,
        ),
        (
            "problems/motion/03-quintic.toml",
            vec![
                (0, 0, 0.0, 0.3),
                (0, 1, 0.0, 0.0),
                (0, 2, 0.0, 0.0),
                (0, 0, 2.5, 1.7),
                (0, 1, 2.5, 0.0),
                (0, 2, 2.5, 0.0),
            ],
            vec![],
            0,
        ),
        (
            "problems/motion/04-lspb.toml",
            vec![
                (0, 0, 0.0, 0.0),
                (0, 1, 0.0, 0.0),
                (2, 0, 4.0, 40.0),
                (2, 1, 4.0, 0.0),
                (1, 1, 2.0, 15.0),
            ],
            vec![4.0 / 3.0, 4.0 - 4.0 / 3.0],
            2,
        ),
        (
            "problems/motion/05-via-points.toml",
            vec![
                (0, 0, 0.0, 10.0),
                (0, 1, 0.0, 0.0),
                (0, 0, 2.0, 35.0),
                (1, 0, 4.0, 25.0),
                (2, 0, 6.0, 50.0),
                (2, 1, 6.0, 0.0),
                // The motion reverses at t = 2 and at t = 4: Craig's rule gives 0 there.
                (0, 1, 2.0, 0.0),
                (1, 1, 4.0, 0.0),
            ],
            vec![2.0, 4.0],
            2,
        ),
    ];
    for (rel, conds, joins, orders) in cases {
        let j = json(rel);
        let curves = [
            strings(&j["position"]),
            strings(&j["velocity"]),
            strings(&j["acceleration"]),
        ];
        for (seg, order, t, want) in conds {
            let got = at(&curves[order][seg], t, &vals);
            assert!(
                (got - want).abs() < 1e-9,
                "{rel}: order {order} at {t}: {got} ≠ {want}"
            );
        }
        for (k, t) in joins.iter().enumerate() {
            for (o, curve) in curves.iter().enumerate().take(orders) {
                let (a, b) = (at(&curve[k], *t, &vals), at(&curve[k + 1], *t, &vals));
                assert!(
                    (a - b).abs() < 1e-9,
                    "{rel}: order {o} jumps at {t}: {a} ≠ {b}"
                );
            }
        }
        // The velocity is the derivative of the position, the acceleration of the velocity.
        for s in 0..curves[0].len() {
            for o in 0..2 {
                let h = 1e-6;
                let t = 0.37;
                let fd =
                    (at(&curves[o][s], t + h, &vals) - at(&curves[o][s], t - h, &vals)) / (2.0 * h);
                let d = at(&curves[o + 1][s], t, &vals);
                assert!(
                    (fd - d).abs() < 1e-5 * d.abs().max(1.0),
                    "{rel}: segment {s}, order {o}"
                );
            }
        }
        // The coefficients are those of the position.
        let coefs: Vec<Vec<String>> = match &j["coefficients"][0] {
            serde_json::Value::String(_) => vec![strings(&j["coefficients"])],
            _ => j["coefficients"]
                .as_array()
                .unwrap()
                .iter()
                .map(strings)
                .collect(),
        };
        for (s, cs) in coefs.iter().enumerate() {
            let sum: Vec<String> = cs
                .iter()
                .enumerate()
                .map(|(k, c)| format!("({c})*t**{k}"))
                .collect();
            assert_eq!(
                poly(&sum.join(" + ")),
                poly(&curves[0][s]),
                "{rel}: segment {s}"
            );
        }
    }
}

#[test]
fn an_impossible_lspb_is_refused_with_its_bounds() {
    let file = |cruise: &str| {
        format!(
            "title = \"t\"\nkind = \"trajectory\"\nprofile = \"lspb\"\nq0 = \"0\"\nqf = \"40\"\ntf = \"4\"\ncruise = \"{cruise}\"\n"
        )
    };
    for (cruise, what) in [
        ("10", "too low"),
        ("20.5", "too high"),
        ("-15", "points away"),
    ] {
        let (_d, path) = crate::common::temp_problem("l.toml", file(cruise).as_bytes());
        let out = run(&["check", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr).to_string()
            + &String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(2), "{cruise}: {err}");
        assert!(err.contains(what), "{cruise}: {err}");
        assert!(err.contains("10 < |cruise| ≤ 20"), "{cruise}: {err}");
        assert!(
            err.contains(":7:"),
            "{cruise}: located at the line of cruise: {err}"
        );
    }
    let (_d, path) = crate::common::temp_problem("l.toml", file("20").as_bytes());
    assert_eq!(
        run(&["check", path.to_str().unwrap()]).status.code(),
        Some(0)
    );
}
