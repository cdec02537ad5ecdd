//! Code export of the dynamics: for every bundled dynamics problem (and the fixtures of
//! `tests/fixtures/dynamics`), in its own convention and converted to the other, `kinematex
//! codegen` writes τ(q, q̇, q̈), M(q), C(q, q̇) and G(q) in Python, C and Rust; each language is
//! compiled (C99 with `-Wall -Wextra -Werror -pedantic`, Rust with `-D warnings`) or imported
//! once for all problems, and at 100 random states a problem τ, M, C q̇ and G agree with the
//! crate's independent numeric recursive Newton–Euler (`verify::dynamics::rne`, nalgebra, from
//! the DH table and the inertial data) to 1e-12, relative to the largest entry of the reference
//! (at least 1). A missing compiler or Python skips that language with a message, or fails the
//! test where `CI` is set.

use std::collections::BTreeMap;
use std::process::Command;

use kinematex::Problem;
use kinematex::algebra::random::Random;
use kinematex::algebra::symbol::Symbol;
use kinematex::codegen::{InputKind, Signature};
use kinematex::convert::convert;
use kinematex::kinematics::dh::Convention;

use crate::common::{python, require_or_skip, run, runs};

const SAMPLES: usize = 100;
const TOLERANCE: f64 = 1e-12;

/// The four functions: (suffix, tag of the driver's lines).
const FUNCTIONS: &[(&str, &str)] = &[
    ("torque", "tau"),
    ("mass_matrix", "M"),
    ("coriolis", "C"),
    ("gravity", "G"),
];

/// One state: the joint values, rates, accelerations and the scalar parameters, in the
/// signature's order.
struct State {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    p: Vec<f64>,
}

/// One problem in one convention: its file, inputs, states and the reference values of each.
struct Case {
    name: String,
    path: String,
    signature: Signature,
    states: Vec<State>,
    /// Each state's τ, M (row-major), C q̇ and G by the numeric Newton–Euler.
    want: Vec<[Vec<f64>; 4]>,
    /// The converted file lives as long as the case.
    _dir: Option<tempfile::TempDir>,
}

/// The case of a problem file: its signature, states drawn from the crate's generator (joint
/// values, rates, accelerations and angles in [−π, π), every other constant in [0.5, 2)) and
/// their references.
fn case(name: String, path: String, dir: Option<tempfile::TempDir>) -> Case {
    let p = kinematex::load(std::path::Path::new(&path)).unwrap_or_else(|d| panic!("{d}"));
    let Problem::Dynamics(l) = &p else {
        unreachable!("dynamics files only")
    };
    let arm = &l.problem.arm;
    let signature = kinematex::codegen::inputs(&p).expect("dynamics is exported");
    assert!(
        kinematex::codegen::signature(&p).is_none(),
        "{name}: no transform"
    );
    let n = signature.joints.len();
    assert_eq!((signature.rates.len(), signature.accels.len()), (n, n));
    let mut rng = Random::new(crate::common::seed_of(&name));
    let mut states = Vec::new();
    let mut want = Vec::new();
    use std::f64::consts::PI;
    for _ in 0..SAMPLES {
        let mut signed = || rng.uniform(-PI, PI);
        let q: Vec<f64> = (0..n).map(|_| signed()).collect();
        let qd: Vec<f64> = (0..n).map(|_| signed()).collect();
        let qdd: Vec<f64> = (0..n).map(|_| signed()).collect();
        let mut p: Vec<f64> = (signature.params.iter())
            .map(|i| match i.kind {
                InputKind::Angle => rng.uniform(-PI, PI),
                _ => rng.uniform(0.5, 2.0),
            })
            .collect();
        p.extend(signature.constants.iter().map(|_| rng.uniform(0.5, 2.0)));
        let names: BTreeMap<&str, f64> = (signature.joints.iter().zip(&q))
            .chain(signature.params.iter().zip(&p))
            .map(|(i, v)| (i.name.as_str(), *v))
            .chain(
                (signature.constants.iter().zip(&p[signature.params.len()..]))
                    .map(|(c, v)| (c.name.as_str(), *v)),
            )
            .collect();
        let value = |s: &Symbol| {
            *names
                .get(s.name())
                .unwrap_or_else(|| panic!("{name}: no value for {s}"))
        };
        let rne = |qd: &[f64], qdd: &[f64], g: bool| {
            kinematex::verify::dynamics::rne(arm, &value, qd, qdd, g)
        };
        let zero = vec![0.0; n];
        let tau = rne(&qd, &qdd, true);
        let mut mass = vec![0.0; n * n];
        for j in 0..n {
            let mut e = zero.clone();
            e[j] = 1.0;
            let col = rne(&zero, &e, false);
            for i in 0..n {
                mass[i * n + j] = col[i];
            }
        }
        let cqd = rne(&qd, &zero, false);
        let g = rne(&zero, &zero, true);
        want.push([
            tau.iter().copied().collect(),
            mass,
            cqd.iter().copied().collect(),
            g.iter().copied().collect(),
        ]);
        states.push(State { q, qd, qdd, p });
    }
    Case {
        name,
        path,
        signature,
        states,
        want,
        _dir: dir,
    }
}

/// Every bundled dynamics problem in its own convention and converted to the other.
fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for (path, text) in crate::dynamics::dynamics_files() {
        let p = kinematex::parse(&path, &text).unwrap_or_else(|d| panic!("{d}"));
        let Problem::Dynamics(l) = &p else {
            unreachable!()
        };
        let to = match l.problem.arm.chain.convention {
            Convention::Standard => Convention::Modified,
            Convention::Modified => Convention::Standard,
        };
        let there = convert(&path, &text, to).unwrap_or_else(|e| panic!("{path}: {e}"));
        let dir = tempfile::tempdir().expect("a folder");
        let converted = dir.path().join("converted.toml");
        std::fs::write(&converted, &there.text).unwrap();
        let rel = path.clone();
        out.push(case(rel.clone(), path, None));
        out.push(case(
            format!("{rel} ({to:?})"),
            converted.display().to_string(),
            Some(dir),
        ));
    }
    out
}

/// The code of every case in a language, the functions of case k prefixed `k{k}`.
fn generate(cases: &[Case], lang: &str) -> Vec<String> {
    (cases.iter().enumerate())
        .map(|(k, c)| {
            let name = format!("k{k}");
            let out = run(&["codegen", &c.path, "--lang", lang, "--name", &name]);
            assert!(
                out.status.success(),
                "{} ({lang}): {}",
                c.name,
                String::from_utf8_lossy(&out.stderr)
            );
            String::from_utf8(out.stdout).expect("UTF-8 code")
        })
        .collect()
}

/// Compares the driver's lines `k tag s v…` against the references: C q̇ from the printed C
/// and the state's q̇. Every line of every case must be there; returns the largest error.
fn compare(lang: &str, cases: &[Case], output: &str) -> f64 {
    let mut seen = vec![[0usize; 4]; cases.len()];
    let mut worst: f64 = 0.0;
    for line in output.lines() {
        let mut parts = line.split_whitespace();
        let (Some(k), Some(tag), Some(s)) = (parts.next(), parts.next(), parts.next()) else {
            continue;
        };
        let (Ok(k), Ok(s)) = (k.parse::<usize>(), s.parse::<usize>()) else {
            continue;
        };
        let got: Vec<f64> = parts
            .map(|v| v.parse::<f64>().unwrap_or(f64::NAN))
            .collect();
        let case = &cases[k];
        let n = case.signature.joints.len();
        let slot = (FUNCTIONS.iter().position(|(_, t)| *t == tag))
            .unwrap_or_else(|| panic!("{lang}: unexpected line {tag}"));
        seen[k][slot] += 1;
        let got = if tag == "C" {
            assert_eq!(got.len(), n * n, "{lang} {}: C", case.name);
            let qd = &case.states[s].qd;
            (0..n)
                .map(|i| (0..n).map(|j| got[i * n + j] * qd[j]).sum())
                .collect()
        } else {
            got
        };
        let want = &case.want[s][slot];
        assert_eq!(got.len(), want.len(), "{lang} {}: {tag}", case.name);
        let scale = want.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            let e = (g - w).abs() / scale;
            assert!(
                e <= TOLERANCE,
                "{lang} {} state {s}, {tag} entry {i}: got {g:e}, Newton–Euler {w:e} (error {e:e})",
                case.name
            );
            worst = worst.max(e);
        }
    }
    for (k, c) in cases.iter().enumerate() {
        assert_eq!(seen[k], [SAMPLES; 4], "{lang} {}: lines printed", c.name);
    }
    worst
}

/// The arguments of a function in a language's call, before the scalars.
fn arrays(what: &str) -> &'static [&'static str] {
    match what {
        "torque" => &["q", "qd", "qdd"],
        "coriolis" => &["q", "qd"],
        _ => &["q"],
    }
}

fn run_c(cases: &[Case], code: &[String]) -> String {
    let dir = tempfile::tempdir().expect("a folder");
    let mut main = String::from("#include <stdio.h>\n");
    for (k, c) in code.iter().enumerate() {
        std::fs::write(dir.path().join(format!("k{k}.c")), c).unwrap();
        main.push_str(&format!("#include \"k{k}.c\"\n"));
    }
    main.push_str("\nstatic void show(int k, const char *what, int s, const double *v, int n)\n{\n    int i;\n    printf(\"%d %s %d\", k, what, s);\n    for (i = 0; i < n; i++) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n}\n\nint main(void)\n{\n    int s;\n");
    for (k, c) in cases.iter().enumerate() {
        let n = c.signature.joints.len();
        let m = c.signature.params.len() + c.signature.constants.len();
        main.push_str("    {\n");
        let table = |name: &str, width: usize, of: &dyn Fn(&State) -> &Vec<f64>| {
            let rows: Vec<String> = (c.states.iter())
                .map(|s| format!("{{{}}}", crate::common::f64_list(of(s))))
                .collect();
            format!(
                "        static const double {name}[{SAMPLES}][{width}] = {{{}}};\n",
                rows.join(", ")
            )
        };
        main.push_str(&table("q", n, &|s| &s.q));
        main.push_str(&table("qd", n, &|s| &s.qd));
        main.push_str(&table("qdd", n, &|s| &s.qdd));
        if m > 0 {
            main.push_str(&table("p", m, &|s| &s.p));
        }
        main.push_str(&format!("        for (s = 0; s < {SAMPLES}; s++) {{\n"));
        for (what, tag) in FUNCTIONS {
            let size = if matches!(*tag, "M" | "C") { n * n } else { n };
            let mut args: Vec<String> = arrays(what).iter().map(|a| format!("{a}[s]")).collect();
            if m > 0 {
                args.push("p[s]".into());
            }
            args.push("out".into());
            main.push_str(&format!(
                "            {{\n                double out[{size}];\n                k{k}_{what}({});\n                show({k}, \"{tag}\", s, out, {size});\n            }}\n",
                args.join(", ")
            ));
        }
        main.push_str("        }\n    }\n");
    }
    main.push_str("    return 0;\n}\n");
    std::fs::write(dir.path().join("main.c"), main).unwrap();
    let exe = dir.path().join("driver");
    crate::common::succeeded(
        "cc",
        Command::new("cc")
            .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-o"])
            .arg(&exe)
            .arg(dir.path().join("main.c"))
            .arg("-lm")
            .output()
            .expect("cc runs"),
    );
    crate::common::succeeded("the C driver", Command::new(&exe).output().expect("runs"))
}

fn run_rust(cases: &[Case], code: &[String]) -> String {
    let dir = tempfile::tempdir().expect("a folder");
    let mut main = String::new();
    for (k, c) in code.iter().enumerate() {
        main.push_str(&format!("mod k{k} {{\n{c}}}\n\n"));
    }
    main.push_str("fn show(k: usize, what: &str, s: usize, v: &[f64]) {\n    let mut line = format!(\"{k} {what} {s}\");\n    for x in v {\n        line.push_str(&format!(\" {x:?}\"));\n    }\n    println!(\"{line}\");\n}\n\nfn main() {\n");
    for (k, c) in cases.iter().enumerate() {
        let n = c.signature.joints.len();
        let m = c.signature.params.len() + c.signature.constants.len();
        let table = |name: &str, width: usize, of: &dyn Fn(&State) -> &Vec<f64>| {
            let rows: Vec<String> = (c.states.iter())
                .map(|s| format!("[{}]", crate::common::f64_list(of(s))))
                .collect();
            format!(
                "    let {name}: [[f64; {width}]; {SAMPLES}] = [{}];\n",
                rows.join(", ")
            )
        };
        main.push_str("    {\n");
        main.push_str(&table("q", n, &|s| &s.q));
        main.push_str(&table("qd", n, &|s| &s.qd));
        main.push_str(&table("qdd", n, &|s| &s.qdd));
        main.push_str(&table("p", m, &|s| &s.p));
        main.push_str(&format!(
            "    for s in 0..{SAMPLES} {{\n        let _ = &p;\n"
        ));
        let scalars: String = (0..m).map(|i| format!(", p[s][{i}]")).collect();
        for (what, tag) in FUNCTIONS {
            let args: Vec<String> = arrays(what).iter().map(|a| format!("{a}[s]")).collect();
            let flat = if matches!(*tag, "M" | "C") {
                "v.as_flattened()"
            } else {
                "&v"
            };
            main.push_str(&format!(
                "        let v = k{k}::k{k}_{what}({}{scalars});\n        show({k}, \"{tag}\", s, {flat});\n",
                args.join(", ")
            ));
        }
        main.push_str("    }\n    }\n");
    }
    main.push_str("}\n");
    let src = dir.path().join("main.rs");
    std::fs::write(&src, main).unwrap();
    let exe = dir.path().join("driver");
    crate::common::succeeded(
        "rustc",
        Command::new("rustc")
            .args(["--edition", "2021", "-D", "warnings", "-o"])
            .arg(&exe)
            .arg(&src)
            .output()
            .expect("rustc runs"),
    );
    crate::common::succeeded(
        "the Rust driver",
        Command::new(&exe).output().expect("runs"),
    )
}

fn run_python(py: &str, cases: &[Case], code: &[String]) -> String {
    let dir = tempfile::tempdir().expect("a folder");
    let mut main = String::from(
        "def show(k, what, s, v):\n    flat = [x for row in v for x in row] if isinstance(v[0], list) else v\n    print(k, what, s, \" \".join(repr(float(x)) for x in flat))\n\n\n",
    );
    for (k, c) in code.iter().enumerate() {
        std::fs::write(dir.path().join(format!("k{k}.py")), c).unwrap();
        main.push_str(&format!("import k{k}\n"));
    }
    for (k, c) in cases.iter().enumerate() {
        let table = |of: &dyn Fn(&State) -> &Vec<f64>| -> String {
            let rows: Vec<String> = (c.states.iter())
                .map(|s| format!("[{}]", crate::common::f64_list(of(s))))
                .collect();
            format!("[{}]", rows.join(", "))
        };
        main.push_str(&format!(
            "q = {}\nqd = {}\nqdd = {}\np = {}\nfor s in range({SAMPLES}):\n",
            table(&|s| &s.q),
            table(&|s| &s.qd),
            table(&|s| &s.qdd),
            table(&|s| &s.p)
        ));
        for (what, tag) in FUNCTIONS {
            let args: Vec<String> = arrays(what).iter().map(|a| format!("{a}[s]")).collect();
            main.push_str(&format!(
                "    show({k}, \"{tag}\", s, k{k}.k{k}_{what}({}, *p[s]))\n",
                args.join(", ")
            ));
        }
    }
    let src = dir.path().join("driver.py");
    std::fs::write(&src, main).unwrap();
    crate::common::succeeded(
        "the Python driver",
        Command::new(py)
            .arg(&src)
            .current_dir(dir.path())
            .output()
            .expect("python runs"),
    )
}

#[test]
fn generated_dynamics_agree_with_the_numeric_newton_euler_in_three_languages() {
    let cases = cases();
    assert!(cases.len() >= 14, "{} cases", cases.len());
    let mut checked = Vec::new();
    if runs("cc", &["--version"]) {
        let worst = compare("C", &cases, &run_c(&cases, &generate(&cases, "c")));
        checked.push(format!("C {worst:.1e}"));
    } else {
        require_or_skip("cc", "the generated C of the dynamics was not compiled");
    }
    if runs("rustc", &["--version"]) {
        let worst = compare("Rust", &cases, &run_rust(&cases, &generate(&cases, "rust")));
        checked.push(format!("Rust {worst:.1e}"));
    } else {
        require_or_skip(
            "rustc",
            "the generated Rust of the dynamics was not compiled",
        );
    }
    let py = python();
    if runs(&py, &["--version"]) {
        let worst = compare(
            "Python",
            &cases,
            &run_python(&py, &cases, &generate(&cases, "python")),
        );
        checked.push(format!("Python {worst:.1e}"));
    } else {
        require_or_skip("Python", "the generated Python of the dynamics was not run");
    }
    eprintln!(
        "dynamics code: {} cases, {SAMPLES} states each; largest errors: {}",
        cases.len(),
        checked.join(", ")
    );
}

#[test]
fn the_code_takes_what_each_function_needs_and_returns_vectors_and_matrices() {
    let rel = "problems/dynamics/04-rp-arm.toml";
    // (language, what the code must say)
    let cases: &[(&str, &[&str])] = &[
        (
            "c",
            &[
                "void rp_arm_torque(const double q[2], const double qd[2], const double qdd[2], const double p[5], double tau[2])",
                "void rp_arm_mass_matrix(const double q[2], const double p[5], double M[4])",
                "void rp_arm_coriolis(const double q[2], const double qd[2], const double p[5], double C[4])",
                "void rp_arm_gravity(const double q[2], const double p[5], double G[2])",
                "qd[1] = ddot2, qdd[1] = dddot2",
                "m1 (mass)",
            ],
        ),
        (
            "rust",
            &[
                "pub fn rp_arm_torque(q: [f64; 2], qd: [f64; 2], qdd: [f64; 2], I1: f64, g: f64, m1: f64, m2: f64, r1: f64) -> [f64; 2]",
                "-> [[f64; 2]; 2]",
            ],
        ),
        (
            "python",
            &[
                "def rp_arm_torque(q, qd, qdd, I1, g, m1, m2, r1, as_array=False):",
                "def rp_arm_gravity(q, I1, g, m1, m2, r1, as_array=False):",
                "thetadot1, ddot2 = qd",
            ],
        ),
    ];
    for (lang, wants) in cases {
        let out = run(&["codegen", rel, "--lang", lang]);
        assert!(out.status.success(), "{lang}");
        let code = String::from_utf8(out.stdout).unwrap();
        for want in *wants {
            assert!(code.contains(want), "{lang}: {want}\n{code}");
        }
    }
}
