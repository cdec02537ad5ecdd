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

// Velocity and statics on a jacobian problem: J q̇, Jᵀ F and J⁻¹ẋ against the printed
// Jacobian, the refusals, and the ellipses.

/// A small deterministic generator for the configurations of the tests.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A decimal in [-2, 2) with two places, as text.
    fn decimal(&mut self) -> String {
        format!("{:.2}", self.next() * 4.0 - 2.0)
    }
}

/// The JSON of `solve --format json` of a problem text, or the failed output.
fn solve_text(text: &str) -> Result<serde_json::Value, std::process::Output> {
    let (_dir, path) = crate::common::temp_problem("m.toml", text.as_bytes());
    let out = run(&["solve", path.to_str().unwrap(), "--format", "json"]);
    if out.status.success() {
        Ok(serde_json::from_slice(&out.stdout).expect("JSON"))
    } else {
        Err(out)
    }
}

/// A JSON string (SymPy syntax) evaluated with the values of `at`.
fn eval(s: &serde_json::Value, at: &[(String, f64)]) -> f64 {
    let e = value(s.as_str().expect("a string")).unwrap_or_else(|e| panic!("{s}: {e:?}"));
    e.eval(&|sym| {
        at.iter()
            .find(|(n, _)| n == sym.name())
            .map_or(f64::NAN, |(_, v)| *v)
    })
}

fn column(j: &serde_json::Value, key: &str, at: &[(String, f64)]) -> Vec<f64> {
    j[key]
        .as_array()
        .unwrap_or_else(|| panic!("no {key}"))
        .iter()
        .map(|s| eval(s, at))
        .collect()
}

fn close(got: f64, want: f64, what: &str) {
    assert!(
        (got - want).abs() <= 1e-9 * want.abs().max(1.0),
        "{what}: {got} against {want}"
    );
}

#[test]
fn rates_wrench_and_twist_agree_with_the_printed_jacobian_at_random_configurations() {
    // (file, its lengths' symbols, its prismatic joint variables)
    let cases: &[(&str, &[&str], &[&str])] = &[
        (
            "problems/beyond/02-jacobian-planar-2r.toml",
            &["L1", "L2"],
            &[],
        ),
        (
            "problems/beyond/03-jacobian-planar-3r.toml",
            &["L1", "L2", "L3"],
            &[],
        ),
        (
            "problems/beyond/04-jacobian-scara.toml",
            &["L11", "L12", "L2", "L4"],
            &["d3"],
        ),
        (
            "problems/beyond/06-jacobian-stanford.toml",
            &["d2", "d6"],
            &["d3"],
        ),
    ];
    let mut rng = Lcg(0x6a71);
    for (rel, lengths, prismatic) in cases {
        let base = std::fs::read_to_string(root().join(rel)).unwrap();
        let plain = json(rel);
        let vars: Vec<String> = plain["variables"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap().to_string())
            .collect();
        let rows: Vec<usize> = plain["determinant_rows"]
            .as_array()
            .expect("a square block")
            .iter()
            .map(|r| r.as_u64().unwrap() as usize)
            .collect();
        let n = vars.len();
        for round in 0..3 {
            let mut at = String::from("\n[at]\n");
            let mut values: Vec<(String, f64)> = Vec::new();
            for v in &vars {
                if prismatic.contains(&v.as_str()) {
                    let d = format!("{:.2}", 0.3 + rng.next());
                    values.push((v.clone(), d.parse().unwrap()));
                    at.push_str(&format!("{v} = \"{d}\"\n"));
                } else {
                    // Whole degrees off the multiples of 90°, away from the singularities.
                    // The first round at multiples of 15° (exact sines: rates in numbers).
                    let deg = if round == 0 {
                        15 * (1 + (rng.next() * 5.0) as i64)
                    } else {
                        5 + (rng.next() * 80.0) as i64 + 90 * (rng.next() * 4.0) as i64
                    };
                    values.push((v.clone(), (deg as f64).to_radians()));
                    at.push_str(&format!("{v} = \"{deg}deg\"\n"));
                }
            }
            let mut given = String::from("\n[values]\n");
            for l in *lengths {
                let x = format!("{:.2}", 0.5 + rng.next());
                values.push((l.to_string(), x.parse().unwrap()));
                given.push_str(&format!("{l} = \"{x}\"\n"));
            }
            if lengths.is_empty() {
                given.clear();
            }
            let rates: Vec<String> = (0..n).map(|_| rng.decimal()).collect();
            let wrench: Vec<String> = (0..6).map(|_| rng.decimal()).collect();
            let mut twist: Vec<String> = vec!["0".into(); 6];
            for &r in &rows {
                twist[r] = rng.decimal();
            }
            let list = |v: &[String]| {
                v.iter()
                    .map(|x| format!("\"{x}\""))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let text = format!(
                "{base}{given}{at}\n[joint_rates]\nrates = [{}]\n\n[twist]\nlinear = [{}]\nangular = [{}]\n\n[wrench]\nforce = [{}]\nmoment = [{}]\n",
                list(&rates),
                list(&twist[..3]),
                list(&twist[3..]),
                list(&wrench[..3]),
                list(&wrench[3..]),
            );
            let j = solve_text(&text).unwrap_or_else(|o| {
                panic!(
                    "{rel} round {round}: {}",
                    String::from_utf8_lossy(&o.stderr)
                )
            });
            // The printed (symbolic) Jacobian, evaluated.
            let jac: Vec<Vec<f64>> = j["jacobian"]
                .as_array()
                .unwrap()
                .iter()
                .map(|row| {
                    row.as_array()
                        .unwrap()
                        .iter()
                        .map(|s| eval(s, &values))
                        .collect()
                })
                .collect();
            let num = |v: &[String]| -> Vec<f64> { v.iter().map(|x| x.parse().unwrap()).collect() };
            let (q, f, x) = (num(&rates), num(&wrench), num(&twist));
            let v = column(&j, "twist", &values);
            for r in 0..6 {
                let want: f64 = (0..n).map(|c| jac[r][c] * q[c]).sum();
                close(v[r], want, &format!("{rel}: (J q̇)[{r}]"));
            }
            let tau = column(&j, "torques", &values);
            for c in 0..n {
                let want: f64 = (0..6).map(|r| jac[r][c] * f[r]).sum();
                close(tau[c], want, &format!("{rel}: (Jᵀ F)[{c}]"));
            }
            let over = j
                .get("joint_rates_denominator")
                .map_or(1.0, |d| eval(d, &values));
            let back: Vec<f64> = column(&j, "joint_rates", &values)
                .iter()
                .map(|x| x / over)
                .collect();
            for &r in &rows {
                let got: f64 = (0..n).map(|c| jac[r][c] * back[c]).sum();
                close(got, x[r], &format!("{rel}: (J J⁻¹ẋ)[{r}]"));
            }
        }
    }
}

/// A 2R velocity file with one line replaced.
fn velocity_with(from: &str, to: &str) -> String {
    let base = std::fs::read_to_string(root().join("problems/motion/10-velocity-2r.toml")).unwrap();
    assert!(base.contains(from), "{from}");
    base.replacen(from, to, 1)
}

#[test]
fn bad_motion_tables_are_refused_where_they_stand() {
    // (the line replaced, its replacement, words of the message, the line of the error)
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            "theta2 = \"60deg\"",
            "theta2 = \"0deg\"",
            "sin(theta2) = 0 (the elbow",
            "[at]",
        ),
        (
            "theta2 = \"60deg\"",
            "theta2 = \"180deg\"",
            "det J = 0 because sin(theta2)",
            "[at]",
        ),
        (
            "rates = [\"0.5\", \"-0.2\"]",
            "rates = [\"0.5\"]",
            "has 1 entry, not 2",
            "rates =",
        ),
        (
            "rates = [\"0.5\", \"-0.2\"]",
            "rates = [\"0.5\", \"1\", \"2\"]",
            "has 3 entries, not 2",
            "rates =",
        ),
        (
            "linear = [\"-0.49\", \"sqrt(3)/4\", \"0\"]",
            "linear = [\"1\", \"2\"]",
            "the linear velocity has 2 entries, not 3",
            "linear =",
        ),
        (
            "linear = [\"-0.49\", \"sqrt(3)/4\", \"0\"]",
            "linear = [\"1\", \"2\", \"3\"]",
            "cannot move in v_z at all",
            "linear =",
        ),
        (
            "linear = [\"-0.49\", \"sqrt(3)/4\", \"0\"]",
            "linear = [\"1\", \"2\", \"0\"]\nangular = [\"0\", \"0\", \"1\"]",
            "omega_z then follows",
            "angular =",
        ),
        (
            "linear = [\"-0.49\", \"sqrt(3)/4\", \"0\"]",
            "linear = [\"1\", \"2\", \"0\"]\nspeed = \"1\"",
            "unknown field `speed`",
            "speed =",
        ),
        (
            "rates = [\"0.5\", \"-0.2\"]",
            "rates = [\"0.5\", \"nan\"]",
            "not a finite number",
            "rates =",
        ),
        (
            "rates = [\"0.5\", \"-0.2\"]",
            "rates = [\"0.5\", \"inf\"]",
            "not a finite number",
            "rates =",
        ),
        (
            "theta1 = \"30deg\"",
            "theta1 = \"30deg\"\ntheta3 = \"1deg\"",
            "`theta3` is not a joint variable",
            "theta3 =",
        ),
        (
            "theta1 = \"30deg\"",
            "",
            "no value for the joint variable `theta1`",
            "[at]",
        ),
        (
            "theta1 = \"30deg\"",
            "theta1 = \"a + 30deg\"",
            "the value of `theta1` is not a number",
            "theta1 =",
        ),
        (
            "L2 = \"0.8\"",
            "L2 = \"0.8\"\nL3 = \"1\"",
            "`L3` has a value but is not used",
            "L3 =",
        ),
        (
            "L2 = \"0.8\"",
            "L2 = \"0.8\"\ntheta2 = \"1\"",
            "`theta2` is a joint variable, not a length",
            "theta2 = \"1\"",
        ),
    ];
    for (from, to, words, at) in cases {
        let text = velocity_with(from, to);
        let out = solve_text(&text).expect_err(to);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{to}: {err}");
        assert!(err.contains(words), "{to}: {err}");
        let line = text
            .lines()
            .position(|l| l.starts_with(at))
            .unwrap_or_else(|| panic!("{at}"))
            + 1;
        assert!(
            err.contains(&format!("m.toml:{line}:")),
            "{to}: not at line {line}: {err}"
        );
    }
}

#[test]
fn the_ellipses_axes_are_eigenvectors_of_j_jt() {
    let j = json("problems/motion/12-ellipses-2r.toml");
    let at = [
        ("theta1".to_string(), 30f64.to_radians()),
        ("theta2".to_string(), 60f64.to_radians()),
        ("L1".to_string(), 1.0),
        ("L2".to_string(), 0.8),
    ];
    let jac: Vec<Vec<f64>> = j["jacobian"].as_array().unwrap()[..2]
        .iter()
        .map(|row| {
            row.as_array()
                .unwrap()
                .iter()
                .map(|s| eval(s, &at))
                .collect()
        })
        .collect();
    let a = |r: usize, c: usize| (0..2).map(|k| jac[r][k] * jac[c][k]).sum::<f64>();
    let e = &j["ellipses"];
    let f = |v: &serde_json::Value| v.as_f64().unwrap();
    let det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
    close(eval(&e["det_jjt"], &at), det, "det(J Jᵀ)");
    close(f(&e["manipulability"]), det.sqrt(), "w");
    for k in 0..2 {
        let l = f(&e["eigenvalues"][k]);
        let v = [f(&e["eigenvectors"][k][0]), f(&e["eigenvectors"][k][1])];
        for r in 0..2 {
            let av = a(r, 0) * v[0] + a(r, 1) * v[1];
            assert!((av - l * v[r]).abs() < 1e-6, "A v = λ v, axis {k}, row {r}");
        }
        close(v[0].hypot(v[1]), 1.0, "a unit axis");
        close(f(&e["velocity_axes"][k]), l.sqrt(), "√λ");
        close(f(&e["force_axes"][k]), 1.0 / l.sqrt(), "1/√λ");
    }
    assert!(f(&e["eigenvalues"][0]) >= f(&e["eigenvalues"][1]));
}

#[test]
fn a_torque_answer_with_j_for_jt_is_diagnosed() {
    const STATICS: &str = "problems/motion/11-statics-2r.toml";
    // (the answer's torques, the mistake named, or none for the right answer)
    let cases: &[(&[&str], Option<&str>)] = &[
        (&["-2.6 - sqrt(3)/2", "-1.6"], None),
        // J F: the rows v_x, v_y of J times F = (2, -1).
        (&["-1.8", "sqrt(3)"], Some("j-for-jt")),
        (&["-2.6", "-1.6"], Some("")),
    ];
    for (torques, mistake) in cases {
        let list: Vec<String> = torques.iter().map(|t| format!("\"{t}\"")).collect();
        let answer = format!("point = [{}]\n", list.join(", "));
        let (code, v, _) = crate::common::grade_path(STATICS, &answer);
        match mistake {
            None => {
                assert_eq!(code, 0, "{torques:?}: {v}");
                assert_eq!(v["correct"], true, "{v}");
            }
            Some(m) => {
                assert_eq!(code, 1, "{torques:?}: {v}");
                assert_eq!(v["correct"], false, "{v}");
                if m.is_empty() {
                    assert_eq!(v["mistake"], serde_json::Value::Null, "{v}");
                } else {
                    assert_eq!(v["mistake"], *m, "{v}");
                }
            }
        }
    }
}
