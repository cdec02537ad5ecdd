//! The `dynamics` kind: every bundled dynamics problem, in its own convention and converted to
//! the other, gives M, C q̇, G and τ (as `solve --format json` prints them, read back) that agree
//! with the independent numeric recursive Newton–Euler of `verify::dynamics` at random states to
//! 1e-12; the four properties are proven and a broken derivation fails them; Craig's closed
//! form of the planar 2R arm with point masses (eq. 6.60) is reproduced exactly; the printed
//! forms are smaller than the plain expansion (SymPy's `count_ops`); bad input is refused and
//! located (exit 2).

use kinematex::algebra::lower::printed_value;
use kinematex::algebra::random::Random;
use kinematex::algebra::symbol::Symbol;
use kinematex::convert::convert;
use kinematex::kinematics::dh::Convention;
use kinematex::kinematics::dynamics::{lagrange, newton_euler, properties};
use kinematex::{Expr, Poly, Problem};
use serde_json::Value;

use crate::common::{root, run, temp_problem, toml_files};
use crate::ops::count_ops;

/// The bundled dynamics files, and the fixtures of `tests/fixtures/dynamics` (a modified table
/// whose standard form needs a base frame, signed and offset joint variables, a fixed link, a
/// tensor with products of inertia): (path, text).
pub(crate) fn dynamics_files() -> Vec<(String, String)> {
    let mut paths = toml_files(&root().join("problems"));
    paths.extend(toml_files(&root().join("tests/fixtures/dynamics")));
    let files: Vec<(String, String)> = paths
        .into_iter()
        .filter_map(|path| {
            let text = std::fs::read_to_string(&path).unwrap();
            let p = kinematex::parse(&path.display().to_string(), &text)
                .unwrap_or_else(|d| panic!("{d}"));
            matches!(p, Problem::Dynamics(_)).then(|| (path.display().to_string(), text))
        })
        .collect();
    assert!(files.len() >= 7, "only {} dynamics files", files.len());
    files
}

fn convention_of(p: &Problem) -> Convention {
    match p {
        Problem::Dynamics(l) => l.problem.arm.chain.convention,
        _ => unreachable!("dynamics files only"),
    }
}

fn other(c: Convention) -> Convention {
    match c {
        Convention::Standard => Convention::Modified,
        Convention::Modified => Convention::Standard,
    }
}

/// Each bundled file and the same file converted to the other convention: (name, problem).
fn both_conventions() -> Vec<(String, Problem)> {
    let mut out = Vec::new();
    let mut seen = std::collections::BTreeSet::new();
    for (name, text) in dynamics_files() {
        let p = kinematex::parse(&name, &text).unwrap_or_else(|d| panic!("{d}"));
        let from = convention_of(&p);
        let there = convert(&name, &text, other(from)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let q = kinematex::parse("converted.toml", &there.text)
            .unwrap_or_else(|d| panic!("{name}: converted: {d}\n{}", there.text));
        assert_eq!(convention_of(&q), other(from), "{name}");
        seen.insert(format!("{from:?}"));
        seen.insert(format!("{:?}", other(from)));
        out.push((name.clone(), p));
        out.push((format!("{name} ({:?})", other(from)), q));
    }
    assert_eq!(seen.len(), 2);
    out
}

/// Values for every symbol of a state, drawn on first use: joint variables and rates in
/// [−π, π), every other symbol (lengths, masses, inertias, g) in [0.5, 2).
struct State {
    rng: Random,
    signed: Vec<String>,
    values: std::cell::RefCell<std::collections::BTreeMap<String, f64>>,
}

impl State {
    fn new(seed: u64, signed: Vec<String>) -> State {
        State {
            rng: Random::new(seed),
            signed,
            values: Default::default(),
        }
    }

    fn get(&mut self, s: &Symbol) -> f64 {
        self.named(s.name())
    }

    fn named(&mut self, name: &str) -> f64 {
        let name = name.to_string();
        if let Some(v) = self.values.borrow().get(&name) {
            return *v;
        }
        let u = self.rng.uniform(0.0, 1.0);
        let v = if self.signed.contains(&name) {
            std::f64::consts::PI * (2.0 * u - 1.0)
        } else {
            0.5 + 1.5 * u
        };
        self.values.borrow_mut().insert(name, v);
        v
    }
}

fn strings(v: &Value) -> Vec<String> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|e| e.as_str().unwrap().to_string())
        .collect()
}

fn read(text: &str) -> Expr {
    printed_value(text).unwrap_or_else(|e| panic!("{text}: {}", e.message))
}

/// |a − b| relative to the size of the quantity (the largest entry of the reference vector,
/// or 1).
fn close(a: f64, b: f64, scale: f64, what: &str) {
    let err = (a - b).abs() / scale.max(1.0);
    assert!(err <= 1e-12, "{what}: {a} against {b} (relative {err:e})");
}

#[test]
fn every_bundled_problem_agrees_with_the_numeric_newton_euler_in_both_conventions() {
    let cases = both_conventions();
    assert!(cases.len() >= 14);
    for (name, p) in &cases {
        let Problem::Dynamics(l) = p else {
            unreachable!()
        };
        let arm = &l.problem.arm;
        let solved = kinematex::solve(p).unwrap_or_else(|e| panic!("{name}: {e}"));
        let r = &solved.results;
        let vars = &r["variables"];
        let (q, qd, qdd) = (
            strings(&vars["q"]),
            strings(&vars["qd"]),
            strings(&vars["qdd"]),
        );
        let n = q.len();
        let mass: Vec<Vec<Expr>> = r["mass_matrix"]
            .as_array()
            .unwrap()
            .iter()
            .map(|row| strings(row).iter().map(|e| read(e)).collect())
            .collect();
        let coriolis: Vec<Vec<Expr>> = r["coriolis"]
            .as_array()
            .unwrap()
            .iter()
            .map(|row| strings(row).iter().map(|e| read(e)).collect())
            .collect();
        let gravity: Vec<Expr> = strings(&r["gravity"]).iter().map(|e| read(e)).collect();
        let torque: Vec<Expr> = strings(&r["torque"]).iter().map(|e| read(e)).collect();
        assert_eq!(
            (mass.len(), coriolis.len(), gravity.len(), torque.len()),
            (n, n, n, n)
        );
        let signed: Vec<String> = q.iter().chain(&qd).chain(&qdd).cloned().collect();
        for sample in 0..100u64 {
            let state = std::cell::RefCell::new(State::new(0xD1A4 + 7919 * sample, signed.clone()));
            let value = |s: &Symbol| state.borrow_mut().get(s);
            let rates: Vec<f64> = qd.iter().map(|s| state.borrow_mut().named(s)).collect();
            let accels: Vec<f64> = qdd.iter().map(|s| state.borrow_mut().named(s)).collect();
            let zero = vec![0.0; n];
            let rne = |qd: &[f64], qdd: &[f64]| {
                kinematex::verify::dynamics::rne(arm, &value, qd, qdd, true)
            };
            let g = rne(&zero, &zero);
            let scale_g = g.amax();
            for k in 0..n {
                close(
                    gravity[k].eval(&value),
                    g[k],
                    scale_g,
                    &format!("{name}: G{} at {sample}", k + 1),
                );
            }
            for j in 0..n {
                let mut e = zero.clone();
                e[j] = 1.0;
                let col = rne(&zero, &e) - &g;
                let scale = col.amax().max(scale_g);
                for k in 0..n {
                    close(
                        mass[k][j].eval(&value),
                        col[k],
                        scale,
                        &format!("{name}: M{}{} at {sample}", k + 1, j + 1),
                    );
                }
            }
            let h = rne(&rates, &zero) - &g;
            let scale = h.amax().max(scale_g);
            for k in 0..n {
                let cqd: f64 = (0..n).map(|j| coriolis[k][j].eval(&value) * rates[j]).sum();
                close(
                    cqd,
                    h[k],
                    scale,
                    &format!("{name}: (C q̇){} at {sample}", k + 1),
                );
            }
            let tau = rne(&rates, &accels);
            let scale = tau.amax().max(scale_g);
            for k in 0..n {
                close(
                    torque[k].eval(&value),
                    tau[k],
                    scale,
                    &format!("{name}: τ{} at {sample}", k + 1),
                );
            }
        }
    }
}

#[test]
fn the_four_properties_are_proven_and_a_broken_derivation_fails_them() {
    for (name, p) in both_conventions() {
        let Problem::Dynamics(l) = &p else {
            unreachable!()
        };
        let arm = &l.problem.arm;
        let lg = lagrange::lagrange(arm).unwrap_or_else(|e| panic!("{name}: {e}"));
        let ne = newton_euler::newton_euler(arm).unwrap_or_else(|e| panic!("{name}: {e}"));
        let proofs = properties::prove(&lg, &ne).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(proofs.entries > 0, "{name}");
        // The page says what was proven: symmetric, positive definite at samples, skew, and
        // the two methods identical.
        let md = kinematex::render::markdown::markdown(
            &kinematex::solve(&p).unwrap(),
            kinematex::Lang::En,
        );
        for said in [
            "**Symmetric.**",
            "**Positive definite.** At each of",
            "**Skew-symmetric.**",
            "**Two methods.**",
        ] {
            assert!(md.contains(said), "{name}: {said}");
        }
        let n = lg.coords.len();
        // A Coriolis matrix off by a term in one entry is no longer skew with Ṁ.
        let rate = Expr::Param(lg.coords[0].qd.clone());
        let plus = |p: &Poly| {
            Expr::Add(vec![Expr::from_poly(p), rate.clone()])
                .expand()
                .unwrap()
        };
        let mut broken = lg.clone();
        broken.coriolis = kinematex::Matrix::from_fn(n, n, |i, j| {
            let c = lg.coriolis.get(i, j);
            if (i, j) == (0, n - 1) {
                plus(c)
            } else {
                c.clone()
            }
        });
        assert!(
            matches!(
                properties::prove(&broken, &ne),
                Err(properties::PropertyFailure::NotSkew { .. })
            ),
            "{name}: a wrong C passed"
        );
        // A torque of Newton–Euler with a term missing differs from Lagrange's.
        let mut wrong = ne.clone();
        wrong.torque[n - 1] = plus(&wrong.torque[n - 1]);
        assert!(
            matches!(
                properties::prove(&lg, &wrong),
                Err(properties::PropertyFailure::Methods { .. })
            ),
            "{name}: a wrong τ passed"
        );
        if n > 1 {
            let mut asym = lg.clone();
            asym.mass = kinematex::Matrix::from_fn(n, n, |i, j| {
                let m = lg.mass.get(i, j);
                if (i, j) == (0, 1) { plus(m) } else { m.clone() }
            });
            assert!(
                matches!(
                    properties::prove(&asym, &ne),
                    Err(properties::PropertyFailure::NotSymmetric { .. })
                ),
                "{name}: a non-symmetric M passed"
            );
        }
    }
}

/// Craig's eq. 6.60, in the file's names.
const CRAIG_6_60: [&str; 2] = [
    "m2*l2^2*(thetaddot1 + thetaddot2) + m2*l1*l2*cos(theta2)*(2*thetaddot1 + thetaddot2) + (m1 + m2)*l1^2*thetaddot1 - m2*l1*l2*sin(theta2)*thetadot2^2 - 2*m2*l1*l2*sin(theta2)*thetadot1*thetadot2 + m2*l2*g*cos(theta1 + theta2) + (m1 + m2)*l1*g*cos(theta1)",
    "m2*l1*l2*cos(theta2)*thetaddot1 + m2*l1*l2*sin(theta2)*thetadot1^2 + m2*l2*g*cos(theta1 + theta2) + m2*l2^2*(thetaddot1 + thetaddot2)",
];

#[test]
fn craigs_two_link_arm_with_point_masses_is_reproduced_exactly() {
    let rel = "problems/dynamics/02-planar-2r-point-masses.toml";
    let text = std::fs::read_to_string(root().join(rel)).unwrap();
    let modified = convert(rel, &text, Convention::Modified).unwrap().text;
    for (what, text) in [("standard", text), ("modified", modified)] {
        let p = kinematex::parse(rel, &text).unwrap();
        let s = kinematex::solve(&p).unwrap_or_else(|e| panic!("{what}: {e}"));
        let torque = strings(&s.results["torque"]);
        for k in 0..2 {
            let want = kinematex::algebra::lower::value(CRAIG_6_60[k])
                .unwrap()
                .expand()
                .unwrap();
            assert_eq!(
                read(&torque[k]).expand().unwrap(),
                want,
                "{what}: τ{}",
                k + 1
            );
        }
        // And a wrong sign of one term is not Craig's.
        let wrong = CRAIG_6_60[1].replacen("+ m2*l1*l2*sin", "- m2*l1*l2*sin", 1);
        let wrong = kinematex::algebra::lower::value(&wrong)
            .unwrap()
            .expand()
            .unwrap();
        assert_ne!(read(&torque[1]).expand().unwrap(), wrong, "{what}");
    }
    // The variables the JSON names.
    let out = run(&["solve", rel, "--format", "json"]);
    assert!(out.status.success());
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        json["variables"],
        serde_json::json!({"q": ["theta1", "theta2"], "qd": ["thetadot1", "thetadot2"], "qdd": ["thetaddot1", "thetaddot2"]})
    );
}

/// SymPy's `count_ops` of a printed text and of its plain expansion (the canonical form in the
/// joint angles written out term by term).
fn printed_and_plain(text: &str) -> (usize, usize) {
    let full = Expr::from_poly(&read(text).expand().unwrap());
    (
        count_ops(text).unwrap(),
        count_ops(&kinematex::print::sympy::sympy(&full)).unwrap(),
    )
}

#[test]
fn the_printed_forms_are_smaller_than_the_plain_expansion() {
    // (file, [τ, M, G] as (printed, plain)), printed for the record.
    let mut rows = Vec::new();
    for (name, text) in dynamics_files() {
        let p = kinematex::parse(&name, &text).unwrap();
        let s = kinematex::solve(&p).unwrap();
        let r = &s.results;
        let sum = |texts: Vec<String>| {
            texts
                .iter()
                .map(|t| printed_and_plain(t))
                .fold((0, 0), |(a, b), (c, d)| (a + c, b + d))
        };
        let mass: Vec<String> = r["mass_matrix"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(strings)
            .collect();
        let counts = [
            sum(strings(&r["torque"])),
            sum(mass),
            sum(strings(&r["gravity"])),
        ];
        for (what, (printed, plain)) in ["τ", "M", "G"].iter().zip(counts) {
            assert!(
                printed <= plain,
                "{name}: {what} printed {printed} > plain {plain}"
            );
        }
        rows.push((name, counts));
    }
    // Every arm of more than one link gains by compaction in τ.
    let gains = rows.iter().filter(|(_, c)| c[0].0 < c[0].1).count();
    assert!(gains >= 5, "{rows:?}");
    for (name, c) in &rows {
        eprintln!(
            "{name}: count_ops printed/plain: τ {}/{}, M {}/{}, G {}/{}",
            c[0].0, c[0].1, c[1].0, c[1].1, c[2].0, c[2].1
        );
    }
}

/// A two-link dynamics file with `link2` for the second link's inertial lines and `gravity` for
/// the gravity table.
fn file(link2: &str, gravity: &str) -> String {
    format!(
        "title = \"t\"\nkind = \"dynamics\"\n[robot]\n[[robot.links]]\njoint = \"revolute\"\na = \"l1\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"theta1\"\nmass = \"m1\"\ncom = [\"0\", \"0\", \"0\"]\ninertia = [\"0\", \"0\", \"0\"]\n[[robot.links]]\njoint = \"revolute\"\na = \"l2\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"theta2\"\n{link2}{gravity}"
    )
}

const LINK2: &str = "mass = \"m2\"\ncom = [\"0\", \"0\", \"0\"]\ninertia = [\"0\", \"0\", \"0\"]\n";
const GRAVITY: &str = "[gravity]\nvector = [\"0\", \"-g\", \"0\"]\n";

#[test]
fn bad_input_is_refused_and_located() {
    // (case, link 2's lines, the gravity table, what the message says, the line it points at)
    let cases: &[(&str, &str, &str, &str, usize)] = &[
        (
            "no mass",
            "com = [\"0\", \"0\", \"0\"]\ninertia = [\"0\", \"0\", \"0\"]\n",
            GRAVITY,
            "link 2 has no `mass`",
            14,
        ),
        (
            "no com",
            "mass = \"m2\"\ninertia = [\"0\", \"0\", \"0\"]\n",
            GRAVITY,
            "link 2 has no `com`",
            14,
        ),
        (
            "no inertia",
            "mass = \"m2\"\ncom = [\"0\", \"0\", \"0\"]\n",
            GRAVITY,
            "link 2 has no `inertia`",
            14,
        ),
        (
            "not symmetric",
            "mass = \"m2\"\ncom = [\"0\", \"0\", \"0\"]\ninertia = [[\"1\", \"0.1\", \"0\"], [\"0.2\", \"1\", \"0\"], [\"0\", \"0\", \"1\"]]\n",
            GRAVITY,
            "is not symmetric: entry (1, 2) differs from entry (2, 1)",
            21,
        ),
        (
            "an indefinite tensor",
            "mass = \"m2\"\ncom = [\"0\", \"0\", \"0\"]\ninertia = [[\"1\", \"2\", \"0\"], [\"2\", \"1\", \"0\"], [\"0\", \"0\", \"1\"]]\n",
            GRAVITY,
            "is not positive semi-definite: it has the eigenvalue -1",
            21,
        ),
        (
            "a negative moment",
            "mass = \"m2\"\ncom = [\"0\", \"0\", \"0\"]\ninertia = [\"Ixx2\", \"Iyy2\", \"-Izz2\"]\n",
            GRAVITY,
            "its diagonal entry 3 is negative",
            21,
        ),
        (
            "no gravity",
            LINK2,
            "",
            "the file has no [gravity] table",
            1,
        ),
        (
            "no gravity vector",
            LINK2,
            "[gravity]\n",
            "[gravity] has no `vector`",
            22,
        ),
        (
            "two entries",
            LINK2,
            "[gravity]\nvector = [\"0\", \"-g\"]\n",
            "`vector` has 2 entries; it takes 3",
            23,
        ),
        (
            "a joint variable in a mass",
            "mass = \"m2*theta1\"\ncom = [\"0\", \"0\", \"0\"]\ninertia = [\"0\", \"0\", \"0\"]\n",
            GRAVITY,
            "`theta1` is a joint variable, but a mass is a constant",
            19,
        ),
        (
            "a rate's name",
            "mass = \"thetadot1\"\ncom = [\"0\", \"0\", \"0\"]\ninertia = [\"0\", \"0\", \"0\"]\n",
            GRAVITY,
            "`thetadot1` is the name of the rate of the joint variable `theta1`",
            19,
        ),
        (
            "a negative mass",
            "mass = \"-2\"\ncom = [\"0\", \"0\", \"0\"]\ninertia = [\"0\", \"0\", \"0\"]\n",
            GRAVITY,
            "the mass of link 2 is negative",
            19,
        ),
        (
            "a massless wrist",
            "mass = \"0\"\ncom = [\"0\", \"0\", \"0\"]\ninertia = [\"0\", \"0\", \"0\"]\n",
            GRAVITY,
            "the mass matrix is not positive definite",
            0,
        ),
    ];
    for (case, link2, gravity, says, line) in cases {
        let (_dir, path) = temp_problem("bad.toml", file(link2, gravity).as_bytes());
        let out = run(&["check", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr).to_string()
            + &String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(2), "{case}: {err}");
        assert!(err.contains(says), "{case}: {err}");
        if *line > 0 {
            assert!(
                err.contains(&format!("bad.toml:{line}:")),
                "{case}: not at line {line}: {err}"
            );
        }
    }
    // The good file is accepted.
    let (_dir, path) = temp_problem("good.toml", file(LINK2, GRAVITY).as_bytes());
    let out = run(&["check", path.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
