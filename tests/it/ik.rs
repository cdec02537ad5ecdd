//! Inverse kinematics and Jacobians: the closed forms against forward kinematics, the Jacobian
//! against finite differences, the numeric solver on the bundled robots, and the diagnostics.

use kinematex::algebra::lower::value;
use kinematex::algebra::symbol::Symbol;
use kinematex::kinds::ik_planar::derive::planar_chain;
use kinematex::kinematics::dh::Chain;
use kinematex::kinematics::dh_float::numeric_chain;
use kinematex::kinematics::ik::{Reach, planar_ik};
use kinematex::kinematics::jacobian::{jacobian, square_block, square_rows};
use kinematex::kinematics::numeric_ik::{self, Options, pose_error};
use kinematex::render::{json, markdown, svg};
use kinematex::verify::Sampler;
use kinematex::{Lang, Solution, solve};
use kinematex::{Problem, parse};
use nalgebra::Matrix4;

use crate::common::{root, run, solve_bundled, temp_problem};

fn chain_of(rel: &str) -> Chain {
    match kinematex::load(&root().join(rel)).unwrap_or_else(|d| panic!("{d}")) {
        Problem::DhForward(p) => p.problem.chain,
        Problem::Jacobian(p) => p.problem.chain,
        _ => panic!("{rel} is not a chain"),
    }
}

fn results(s: &Solution) -> serde_json::Value {
    serde_json::from_str(&json::json(s)).expect("valid JSON")
}

/// The end of a planar arm by the independent nalgebra chain.
fn planar_fk(lengths: &[f64], q: &[f64]) -> Matrix4<f64> {
    let syms: Vec<_> = (1..=lengths.len())
        .map(|i| kinematex::Expr::param(&format!("L{i}")))
        .collect();
    let chain = planar_chain(&syms);
    numeric_chain(&chain, &|s: &Symbol| {
        let (stem, digits) = s.split();
        let i: usize = digits.parse::<usize>().unwrap() - 1;
        if stem == "L" { lengths[i] } else { q[i] }
    })
}

#[test]
fn random_targets_are_reached_by_every_branch() {
    let mut rng = Sampler::new(2024);
    let (mut branches, mut unreachable) = (0, 0);
    for case in 0..2000 {
        let n = 2 + case % 2;
        let lengths: Vec<f64> = (0..n).map(|_| rng.uniform(0.1, 2.0)).collect();
        let (l1, l2) = (lengths[0], lengths[1]);
        let (lo, hi) = ((l1 - l2).abs(), l1 + l2);
        let phi = (n == 3).then(|| rng.uniform(-3.1, 3.1));
        // Wrist radius: inside, on either boundary, or outside the annulus.
        let kind = case % 10;
        let r = match kind {
            0 => hi,
            1 => lo,
            2 => hi * rng.uniform(1.01, 3.0),
            3 if lo > 1e-3 => lo * rng.uniform(0.0, 0.99),
            _ => rng.uniform(lo, hi),
        };
        let a = rng.uniform(-3.1, 3.1);
        let (mut x, mut y) = (r * a.cos(), r * a.sin());
        if let (Some(p), Some(l3)) = (phi, lengths.get(2)) {
            x += l3 * p.cos();
            y += l3 * p.sin();
        }
        let ik = planar_ik(&lengths, x, y, phi);
        assert!(
            ik.r.is_finite() && ik.cos_theta2.is_finite(),
            "case {case}: NaN"
        );
        for (_, q) in &ik.solutions {
            assert!(q.iter().all(|v| v.is_finite()), "case {case}: {q:?}");
        }
        if ik.reach == Reach::Outside {
            assert!(
                kind == 2 || kind == 3,
                "case {case}: a reachable target refused"
            );
            assert!(ik.solutions.is_empty());
            unreachable += 1;
            continue;
        }
        assert!(
            kind != 2 && kind != 3,
            "case {case}: an unreachable target solved"
        );
        assert!(!ik.solutions.is_empty());
        for (b, q) in &ik.solutions {
            let t = planar_fk(&lengths, q);
            let err = (t[(0, 3)] - x).abs().max((t[(1, 3)] - y).abs());
            assert!(err <= 1e-9, "case {case} {b:?}: off by {err:e}");
            if let Some(p) = phi {
                let got = t[(1, 0)].atan2(t[(0, 0)]);
                assert!(
                    kinematex::kinematics::ik::wrap(got - p).abs() <= 1e-9,
                    "case {case}"
                );
            }
            branches += 1;
        }
    }
    assert!(
        branches > 2500 && unreachable > 300,
        "{branches} {unreachable}"
    );
}

#[test]
fn solved_problems_match_forward_kinematics() {
    // Through the problem files: random exact targets, exact reachability, JSON joints.
    let mut rng = Sampler::new(7);
    for case in 0..60 {
        let (l1, l2) = (rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5));
        let (q1, q2) = (rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
        let x = format!("{:.4}", l1 * q1.cos() + l2 * (q1 + q2).cos());
        let y = format!("{:.4}", l1 * q1.sin() + l2 * (q1 + q2).sin());
        let text = format!(
            "title = \"case {case}\"\nkind = \"ik-planar\"\n[arm]\nlinks = [\"L1\", \"L2\"]\n[target]\nx = \"{x}\"\ny = \"{y}\"\n[values]\nL1 = \"{l1:.4}\"\nL2 = \"{l2:.4}\"\n"
        );
        let p = parse("case.toml", &text).unwrap_or_else(|d| panic!("{d}"));
        let s = solve(&p).unwrap_or_else(|e| panic!("case {case}: {e}"));
        let v = results(&s);
        let lengths = [
            format!("{l1:.4}").parse().unwrap(),
            format!("{l2:.4}").parse().unwrap(),
        ];
        let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
        for sol in v["solutions"].as_array().unwrap() {
            let q = [
                sol["joints"]["theta1"].as_f64().unwrap(),
                sol["joints"]["theta2"].as_f64().unwrap(),
            ];
            let t = planar_fk(&lengths, &q);
            assert!(
                (t[(0, 3)] - x).abs() < 1e-9 && (t[(1, 3)] - y).abs() < 1e-9,
                "case {case}"
            );
        }
    }
}

#[test]
fn the_notes_two_link_arm() {
    let s = solve_bundled("problems/kinematics/02-ik-2r-notes.toml");
    let v = results(&s);
    assert_eq!(v["reachable"], true);
    let identity = v["identity"].as_str().unwrap();
    let rhs = identity
        .strip_prefix("x**2 + y**2 = ")
        .unwrap()
        .replace("**", "^");
    assert_eq!(
        value(&rhs).unwrap().expand().unwrap(),
        value("L1^2 + L2^2 + 2*L1*L2*cos(theta2)")
            .unwrap()
            .expand()
            .unwrap(),
        "{identity}"
    );
    assert_eq!(v["cos_theta2_exact"], "1/32");
    let branches: Vec<(&str, &str)> = v["solutions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| (s["branch"].as_str().unwrap(), s["val"].as_str().unwrap()))
        .collect();
    assert_eq!(branches, [("elbow-up", "ABOVE"), ("elbow-down", "BELOW")]);
    let md = markdown::markdown(&s, Lang::En);
    for want in ["L_{1}^{2}", "\\beta - \\alpha", "ABOVE", "atan2"] {
        assert!(md.contains(want), "page lacks {want}");
    }
    // Deterministic: the same page, figure included, every time.
    let arm = |s: &kinematex::solution::Solution| {
        s.steps
            .iter()
            .flat_map(|st| &st.blocks)
            .find_map(|b| match b {
                kinematex::solution::Block::Figure { name, figure, .. } if name == "arm" => {
                    Some(svg::svg(figure, Lang::En))
                }
                _ => None,
            })
            .expect("an arm figure")
    };
    let again = solve_bundled("problems/kinematics/02-ik-2r-notes.toml");
    assert_eq!(md, markdown::markdown(&again, Lang::En));
    let figure = arm(&s);
    assert_eq!(figure, arm(&again));
    // The figure carries the page's title and a key of both branches.
    let title = format!("<title>{}</title>", svg::text::escape(&s.title));
    assert!(!s.title.is_empty() && figure.contains(&title), "{figure}");
    assert_eq!(figure.matches("<polyline").count(), 2, "{figure}");
    for key in [">ABOVE: θ₂ &lt; 0</text>", ">BELOW: θ₂ &gt; 0</text>"] {
        assert!(figure.contains(key), "{figure}");
    }
}

#[test]
fn reach_cases() {
    // file => (reachable, number of solutions, first branch)
    let cases = [
        ("kinematics/02-ik-2r-notes.toml", true, 2, "elbow-up"),
        ("kinematics/03-ik-2r-boundary.toml", true, 1, "stretched"),
        ("kinematics/04-ik-2r-unreachable.toml", false, 0, ""),
        ("kinematics/06-ik-3r-notes.toml", true, 2, "elbow-up"),
        ("beyond/01-scara-ik.toml", true, 2, "elbow-up"),
    ];
    for (file, reachable, count, first) in cases {
        let s = solve_bundled(&format!("problems/{file}"));
        let v = results(&s);
        let sols = v["solutions"].as_array().unwrap();
        assert_eq!(
            (v["reachable"].as_bool().unwrap(), sols.len()),
            (reachable, count),
            "{file}"
        );
        if count > 0 {
            assert_eq!(sols[0]["branch"], first, "{file}");
        }
        assert_eq!(s.unreachable().is_some(), !reachable, "{file}");
        // serde_json would write a NaN as null: every number must be a number.
        assert!(v["cos_theta2"].is_f64(), "{file}");
        if !reachable {
            for k in ["r", "r_min", "r_max", "cos_theta2"] {
                assert!(v["unreachable"][k].is_f64(), "{file}: {k}");
            }
        }
    }
    let s = solve_bundled("problems/kinematics/04-ik-2r-unreachable.toml");
    let why = s.unreachable().unwrap();
    assert!(
        why.contains("r = 1.920937") && why.contains("0.2 <= r <= 1.8"),
        "{why}"
    );
    let md = markdown::markdown(&s, Lang::En);
    assert!(md.contains("cannot be reached") && md.contains("beyond the outer circle"));
}

#[test]
fn scara_solutions_reproduce_the_pose() {
    let s = solve_bundled("problems/beyond/01-scara-ik.toml");
    let v = results(&s);
    let chain = chain_of("problems/dh/scara.toml");
    let lengths = [("L11", 0.35), ("L12", 0.4), ("L2", 0.3), ("L4", 0.1)];
    for sol in v["solutions"].as_array().unwrap() {
        let j = &sol["joints"];
        let t = numeric_chain(&chain, &|s: &Symbol| match s.name() {
            "theta1" | "theta2" | "d3" | "theta4" => j[s.name()].as_f64().unwrap(),
            n => lengths.iter().find(|(k, _)| *k == n).unwrap().1,
        });
        let phi = 30f64.to_radians();
        let want = [
            (0, 3, 0.4),
            (1, 3, 0.25),
            (2, 3, 0.45),
            (0, 0, phi.cos()),
            (1, 0, phi.sin()),
        ];
        for (r, c, w) in want {
            assert!(
                (t[(r, c)] - w).abs() < 1e-9,
                "entry ({r}, {c}): {} vs {w}",
                t[(r, c)]
            );
        }
    }
}

#[test]
fn two_link_jacobian_determinant() {
    let s = solve_bundled("problems/beyond/02-jacobian-planar-2r.toml");
    let v = results(&s);
    assert_eq!(v["determinant"], "L1*L2*sin(theta2)");
    assert_eq!(v["determinant_rows"], serde_json::json!([0, 1]));
    let j = jacobian(&chain_of("problems/dh/dh-planar-2r.toml")).unwrap();
    let b = square_block(&j, &square_rows(&j).unwrap()).unwrap();
    assert_eq!(
        b.determinant().unwrap(),
        value("L1*L2*sin(theta2)").unwrap().expand().unwrap()
    );
    let md = markdown::markdown(&s, Lang::En);
    assert!(
        md.contains("**Links 1 and 2 in line.** $s_{2} = 0$"),
        "{md}"
    );
}

#[test]
fn puma_craig_jacobian_matches_finite_differences() {
    let chain = chain_of("problems/robots/41-puma560-modified.toml");
    let j = jacobian(&chain).unwrap();
    let params = [
        ("a2", 0.4318),
        ("a3", 0.0203),
        ("d3", 0.15005),
        ("d4", 0.4318),
    ];
    let mut rng = Sampler::new(560);
    for _ in 0..8 {
        let q: Vec<f64> = (0..6).map(|_| rng.uniform(-3.0, 3.0)).collect();
        let at = |q: &[f64]| {
            let q = q.to_vec();
            move |s: &Symbol| match params.iter().find(|(k, _)| *k == s.name()) {
                Some((_, v)) => *v,
                None => q[s.split().1.parse::<usize>().unwrap() - 1],
            }
        };
        let h = 1e-6;
        let r = numeric_chain(&chain, &at(&q));
        for c in 0..6 {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[c] += h;
            qm[c] -= h;
            let d = (numeric_chain(&chain, &at(&qp)) - numeric_chain(&chain, &at(&qm))) / (2.0 * h);
            let w = d.fixed_view::<3, 3>(0, 0) * r.fixed_view::<3, 3>(0, 0).transpose();
            let fd = [
                d[(0, 3)],
                d[(1, 3)],
                d[(2, 3)],
                w[(2, 1)],
                w[(0, 2)],
                w[(1, 0)],
            ];
            for (row, want) in fd.iter().enumerate() {
                let got = j.compact.get(row, c).eval(&at(&q));
                assert!(
                    (got - want).abs() < 1e-7,
                    "J[{row}][{c}] = {got}, differences give {want}"
                );
            }
        }
    }
    // The page derives it end to end, with both derivations of the linear part agreeing.
    let s = solve_bundled("problems/beyond/05-jacobian-puma560-craig.toml");
    assert_eq!(s.verification.exact_entries, 36 + 18);
}

#[test]
fn numeric_ik_on_the_bundled_robots() {
    // robot => constant parameters, and a position out of reach (with R = I) when moving the
    // reached pose 10 m away is not (the Stanford arm's boom has no limit, but its wrist centre
    // stays d2 away from the z0 axis). Starts: the goal perturbed by up to ±0.3 in each joint.
    type Case<'a> = (&'a str, &'a [(&'a str, f64)], Option<[f64; 3]>);
    let cases: &[Case] = &[
        (
            "problems/robots/41-puma560-modified.toml",
            &[
                ("a2", 0.4318),
                ("a3", 0.0203),
                ("d3", 0.15005),
                ("d4", 0.4318),
            ],
            None,
        ),
        ("problems/robots/40-puma560-standard.toml", &[], None),
        (
            "problems/robots/30-stanford-arm.toml",
            &[("d2", 0.154), ("d6", 0.263)],
            Some([0.0, 0.0, 0.5]),
        ),
    ];
    for (file, params, out_of_reach) in cases {
        let chain = chain_of(file);
        let vars = chain.variables();
        let param = |s: &Symbol| {
            params
                .iter()
                .find(|(k, _)| *k == s.name())
                .map_or(f64::NAN, |(_, v)| *v)
        };
        let fk = |q: &[f64]| {
            numeric_chain(
                &chain,
                &|s: &Symbol| match vars.iter().position(|v| v == s) {
                    Some(i) => q[i],
                    None => param(s),
                },
            )
        };
        let mut rng = Sampler::new(6);
        let mut converged = 0;
        for _ in 0..40 {
            let goal: Vec<f64> = vars
                .iter()
                .map(|v| {
                    if v.name() == "d3" {
                        rng.uniform(0.3, 0.8)
                    } else {
                        rng.uniform(-2.5, 2.5)
                    }
                })
                .collect();
            let target = fk(&goal);
            let start: Vec<f64> = goal.iter().map(|g| g + rng.uniform(-0.3, 0.3)).collect();
            let out = numeric_ik::solve(&chain, &param, &target, &start, Options::default());
            let e = pose_error(&fk(&out.joints), &target);
            let residual = e.iter().map(|v| v * v).sum::<f64>().sqrt();
            assert!(
                (residual - out.residual).abs() < 1e-12,
                "{file}: residual misreported"
            );
            if out.converged {
                assert!(
                    residual <= 1e-10,
                    "{file}: claimed a solution with residual {residual:e}"
                );
                converged += 1;
            }
        }
        assert!(converged >= 38, "{file}: only {converged} of 40 converged");
        // Out of reach: reported as a failure, never as a solution.
        let mut far = fk(&vec![0.1; vars.len()]);
        far[(0, 3)] += 10.0;
        if let Some(p) = out_of_reach {
            far = Matrix4::new_translation(&nalgebra::Vector3::from(*p));
        }
        let out = numeric_ik::solve(
            &chain,
            &param,
            &far,
            &vec![0.1; vars.len()],
            Options::default(),
        );
        assert!(
            !out.converged && out.residual.is_finite() && out.residual > 1e-3,
            "{file}: {out:?}"
        );
    }
}

const ARM: &str = "title = \"t\"\nkind = \"ik-planar\"\n";

#[test]
fn bad_input_is_located() {
    // case => file text; each snapshot is the printed diagnostic.
    let cases = [
        (
            "one_link",
            format!(
                "{ARM}[arm]\nlinks = [\"L1\"]\n[target]\nx = \"1\"\ny = \"0\"\n[values]\nL1 = \"1\"\n"
            ),
        ),
        (
            "four_links",
            format!(
                "{ARM}[arm]\nlinks = [\"1\", \"1\", \"1\", \"1\"]\n[target]\nx = \"1\"\ny = \"0\"\nphi = \"0deg\"\n"
            ),
        ),
        (
            "zero_length",
            format!("{ARM}[arm]\nlinks = [\"1\", \"0\"]\n[target]\nx = \"1\"\ny = \"0\"\n"),
        ),
        (
            "negative_length",
            format!(
                "{ARM}[arm]\nlinks = [\"L1\", \"L2\"]\n[target]\nx = \"1\"\ny = \"0\"\n[values]\nL1 = \"1\"\nL2 = \"-0.8\"\n"
            ),
        ),
        (
            "missing_value",
            format!(
                "{ARM}[arm]\nlinks = [\"L1\", \"L2\"]\n[target]\nx = \"1.2\"\ny = \"0.5\"\n[values]\nL1 = \"1\"\n"
            ),
        ),
        (
            "phi_with_two_links",
            format!(
                "{ARM}[arm]\nlinks = [\"1\", \"0.8\"]\n[target]\nx = \"1\"\ny = \"0\"\nphi = \"30deg\"\n"
            ),
        ),
        (
            "three_links_without_phi",
            format!(
                "{ARM}[arm]\nlinks = [\"1\", \"0.8\", \"0.3\"]\n[target]\nx = \"1\"\ny = \"0\"\n"
            ),
        ),
        (
            "unknown_key",
            format!(
                "{ARM}[arm]\nlinks = [\"1\", \"0.8\"]\n[target]\nx = \"1\"\ny = \"0\"\nz = \"0\"\n"
            ),
        ),
    ];
    for (name, text) in &cases {
        let d = parse("bad.toml", text).expect_err(name);
        let shown = d.to_string();
        assert!(
            shown.contains("--> bad.toml:"),
            "{name}: not located: {shown}"
        );
        insta::assert_snapshot!(format!("ik_{name}"), shown);
    }
    // The command line refuses them with exit status 2.
    let (_dir, path) = temp_problem("bad.toml", cases[0].1.as_bytes());
    let out = run(&["solve", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("ik-planar solves two or three"));
}

#[test]
fn all_bundled_kinematics_problems_solve() {
    let mut files: Vec<_> = ["problems/kinematics", "problems/beyond"]
        .iter()
        .flat_map(|d| {
            std::fs::read_dir(root().join(d))
                .unwrap()
                .flatten()
                .map(|e| e.path())
        })
        .collect();
    files.sort();
    for f in files.iter().filter(|f| {
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        name.contains("ik-") || name.contains("jacobian-")
    }) {
        let p = kinematex::load(f).unwrap_or_else(|d| panic!("{d}"));
        solve(&p).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
    }
}

#[test]
fn solve_exits_2_with_the_numbers_for_an_unreachable_target() {
    // The bundled page says `expect = "unreachable"`; this copy does not.
    let out = run(&[
        "solve",
        "tests/fixtures/verdict/unreachable.toml",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("out of reach") && err.contains("r = ") && err.contains("<= r <="),
        "{err}"
    );
    assert!(err.contains("verdict/unreachable.toml"), "{err}");
    // The page that explains why is still written, with no NaN in it.
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("the JSON page");
    assert_eq!(v["reachable"], false);
    assert!(!String::from_utf8_lossy(&out.stdout).contains("NaN"));
    let reachable = run(&[
        "solve",
        "problems/kinematics/02-ik-2r-notes.toml",
        "--format",
        "json",
    ]);
    assert_eq!(reachable.status.code(), Some(0));
}

/// An ik-planar problem with two lengths and a target, as file text.
fn planar_file(links: [&str; 2], x: &str, y: &str) -> String {
    format!(
        "title = \"t\"\nkind = \"ik-planar\"\n[arm]\nlinks = [\"{}\", \"{}\"]\n[target]\nx = \"{x}\"\ny = \"{y}\"\n",
        links[0], links[1]
    )
}

/// An ik-scara problem with arms L11, L2 and a target (x, y).
fn scara_file(l11: &str, l2: &str, x: &str, y: &str) -> String {
    format!(
        "title = \"t\"\nkind = \"ik-scara\"\n[arm]\nL11 = \"{l11}\"\nL12 = \"0.4\"\nL2 = \"{l2}\"\nL4 = \"0.1\"\n[target]\nx = \"{x}\"\ny = \"{y}\"\nz = \"0.2\"\nphi = \"30deg\"\n"
    )
}

#[test]
fn the_side_of_the_annulus_is_decided_exactly() {
    // Targets on the circles, and 1e-15 (relative) beyond or inside them, as exact decimals:
    // rounded to twelve places r equals the radius, so only the exact numbers tell the side.
    // (case, file, reach, side, solutions, exit code)
    let cases = [
        (
            "planar_on_outer",
            planar_file(["1", "0.8"], "1.8", "0"),
            "boundary",
            "outer",
            1,
            0,
        ),
        (
            "planar_beyond_outer",
            planar_file(["1", "0.8"], "1.8000000000000018", "0"),
            "outside",
            "outer",
            0,
            2,
        ),
        (
            "planar_on_inner",
            planar_file(["1", "0.8"], "0", "0.2"),
            "boundary",
            "inner",
            1,
            0,
        ),
        (
            "planar_inside_inner",
            planar_file(["1", "0.8"], "0", "0.1999999999999998"),
            "outside",
            "inner",
            0,
            2,
        ),
        (
            "scara_on_outer",
            scara_file("0.35", "0.3", "0.65", "0"),
            "boundary",
            "outer",
            1,
            0,
        ),
        (
            "scara_beyond_outer",
            scara_file("0.35", "0.3", "0.65000000000000065", "0"),
            "outside",
            "outer",
            0,
            2,
        ),
        (
            "scara_on_inner",
            scara_file("0.35", "0.3", "-0.05", "0"),
            "boundary",
            "inner",
            1,
            0,
        ),
        (
            "scara_inside_inner",
            scara_file("0.35", "0.3", "-0.04999999999999995", "0"),
            "outside",
            "inner",
            0,
            2,
        ),
    ];
    for (name, text, reach, side, count, code) in cases {
        let p = parse(&format!("{name}.toml"), &text).unwrap_or_else(|d| panic!("{d}"));
        let s = solve(&p).unwrap_or_else(|e| panic!("{name}: {e}"));
        let v = results(&s);
        assert_eq!(v["reach"], reach, "{name}");
        assert_eq!(v["side"], side, "{name}");
        assert_eq!(v["solutions"].as_array().unwrap().len(), count, "{name}");
        assert!(v.get("infinitely_many").is_none(), "{name}");
        let md = markdown::markdown(&s, Lang::En);
        let (circle, phrase) = match (reach, side) {
            ("outside", "outer") => ("beyond the outer circle", "beyond the outer circle"),
            ("outside", _) => ("inside the inner circle", "inside the inner circle"),
            ("boundary", "outer") => ("on the outer circle", ""),
            _ => ("on the inner circle", ""),
        };
        assert!(
            md.contains(circle),
            "{name}: the page does not say {circle:?}"
        );
        match s.unreachable() {
            Some(why) => assert!(why.contains(phrase), "{name}: {why}"),
            None => assert_eq!(reach, "boundary", "{name}"),
        }
        let (_dir, path) = temp_problem(&format!("{name}.toml"), text.as_bytes());
        let out = run(&["solve", path.to_str().unwrap(), "--format", "json"]);
        assert_eq!(out.status.code(), Some(code), "{name}");
        if code == 2 {
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(err.contains(phrase), "{name}: {err}");
        }
    }
}

#[test]
fn a_target_at_the_base_with_equal_links_has_a_free_shoulder() {
    // (case, file, the joint that follows θ1 and how it reads)
    let three = "title = \"t\"\nkind = \"ik-planar\"\n[arm]\nlinks = [\"1\", \"1\", \"0.5\"]\n[target]\nx = \"0.5\"\ny = \"0\"\nphi = \"0\"\n";
    let cases = [
        (
            "planar_2r",
            planar_file(["L1", "L2"], "0", "0")
                .replace("[target]", "[values]\nL1 = \"0.7\"\nL2 = \"0.7\"\n[target]"),
            None,
        ),
        (
            "planar_3r_wrist_at_base",
            three.to_string(),
            Some(("theta3", "3.14159265359 - theta1")),
        ),
        (
            "scara",
            scara_file("0.3", "0.3", "0", "0"),
            Some(("theta4", "2.617993877991 + theta1")),
        ),
    ];
    for (name, text, follows) in cases {
        let p = parse(&format!("{name}.toml"), &text).unwrap_or_else(|d| panic!("{d}"));
        let s = solve(&p).unwrap_or_else(|e| panic!("{name}: {e}"));
        let v = results(&s);
        assert_eq!(v["infinitely_many"], true, "{name}");
        assert_eq!(
            (v["reach"].as_str(), v["side"].as_str()),
            (Some("boundary"), Some("inner")),
            "{name}"
        );
        let sols = v["solutions"].as_array().unwrap();
        assert_eq!(sols.len(), 1, "{name}");
        let joints = &sols[0]["joints"];
        assert_eq!(joints["theta1"], "arbitrary", "{name}");
        assert!(
            (joints["theta2"].as_f64().unwrap() - std::f64::consts::PI).abs() < 1e-11,
            "{name}"
        );
        if let Some((joint, reads)) = follows {
            assert_eq!(joints[joint], reads, "{name}");
        }
        if name == "planar_3r_wrist_at_base" {
            // Every θ1, with θ3 as the JSON says, reaches the target: (0.5, 0) at φ = 0.
            let theta3 = value(joints["theta3"].as_str().unwrap()).unwrap();
            for t in [-2.0, 0.0, 0.7, 3.0] {
                let q3 = theta3.eval(&|_: &Symbol| t);
                let m = planar_fk(&[1.0, 1.0, 0.5], &[t, std::f64::consts::PI, q3]);
                let off = (m[(0, 3)] - 0.5).abs() + m[(1, 3)].abs() + m[(1, 0)].abs();
                assert!(off < 1e-9 && m[(0, 0)] > 0.0, "θ1 = {t}: off by {off:e}");
            }
        }
        let md = markdown::markdown(&s, Lang::En);
        assert!(md.contains("infinitely many solutions"), "{name}");
        assert!(
            md.contains("| arbitrary |"),
            "{name}: θ1 is not marked arbitrary in the table"
        );
        let (_dir, path) = temp_problem(&format!("{name}.toml"), text.as_bytes());
        let file = path.to_str().unwrap();
        for args in [vec!["check", file], vec!["solve", file, "--format", "json"]] {
            assert_eq!(run(&args).status.code(), Some(0), "{name}: {args:?}");
        }
    }
    // Equal links but a target elsewhere, or the base with unequal links: no free shoulder.
    for text in [
        planar_file(["1", "1"], "0.5", "0"),
        planar_file(["1", "0.8"], "0", "0"),
    ] {
        let s = solve(&parse("t.toml", &text).unwrap()).unwrap();
        assert!(results(&s).get("infinitely_many").is_none(), "{text}");
    }
}

#[test]
fn an_inexact_input_states_the_tolerances_it_was_held_to() {
    // φ = 10° has no exact cosine here: the reach is decided in floating point, and the page
    // says to within what, as it says the forward-kinematics tolerance of the solutions.
    let text = "title = \"t\"\nkind = \"ik-planar\"\n[arm]\nlinks = [\"1\", \"0.8\", \"0.3\"]\n[target]\nx = \"1.2\"\ny = \"0.5\"\nphi = \"10deg\"\n";
    let s = solve(&parse("t.toml", text).unwrap()).unwrap();
    let md = markdown::markdown(&s, Lang::En);
    for said in [
        "decided in floating point, with $|c_2| = 1$ within $10^{-12}$ counted as the boundary.",
        "reaches the target to within $10^{-9}$, relative.",
    ] {
        assert!(md.contains(said), "{said}\n{md}");
    }
}

#[test]
fn the_inverse_kinematics_pages_before_the_dh_chapter_do_not_rely_on_it() {
    // The kinematics chapter comes before the DH chapter: its worked pages derive the arm's
    // position by forward kinematics, not from a DH table the reader has not met yet.
    let dir = root().join("problems/kinematics");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap().flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if !name.ends_with(".toml") {
            continue;
        }
        seen += 1;
        let md = markdown::markdown(
            &solve_bundled(&format!("problems/kinematics/{name}")),
            Lang::En,
        );
        assert!(!md.contains("DH"), "{name} speaks of DH before its chapter");
        assert!(md.contains("forward kinematics"), "{name}");
    }
    assert!(seen >= 4, "{seen} pages");
}

#[test]
fn the_command_line_writes_numbers_without_padded_zeros() {
    // A length known only in floating point (2.1415926 − π ≈ −1.0000001), and a target out of reach: every number of the
    // messages as a person writes it (-1, not -1.000000; 1.920937, 0.2, 1.8).
    let (_dir, path) = temp_problem(
        "short.toml",
        b"title = \"t\"\nkind = \"ik-planar\"\n[arm]\nlinks = [\"L1 - pi\", \"L2\"]\n\
          [target]\nx = \"0.5\"\ny = \"0.5\"\n[values]\nL1 = \"2.1415926\"\nL2 = \"1\"\n",
    );
    let short = run(&["check", path.to_str().unwrap()]);
    let far = run(&["solve", "tests/fixtures/verdict/unreachable.toml"]);
    for (out, what) in [(&short, "the length is -1;"), (&far, "r = 1.920937")] {
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(what), "{err}");
        let padded = err
            .split(|c: char| !(c.is_ascii_digit() || c == '.'))
            .filter(|w| w.contains('.') && w.chars().any(|c| c.is_ascii_digit()))
            .find(|w| w.ends_with('0'));
        assert_eq!(padded, None, "{err}");
    }
}
