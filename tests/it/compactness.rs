//! Compactness measured the way closed-forms.md measures it: SymPy's `count_ops` of the 12
//! upper entries of `solve --format json`, each string parsed unevaluated, summed. The printed
//! form is the shared one (`shared.transform`, each named subexpression's definition counted
//! once); the plain `transform` is measured beside it, over every dh-forward file under
//! problems/ (the bundled robots).
//!
//! The count is `ops::count_ops`, in Rust, so the test needs nothing outside the repository.
//! Where SymPy is installed (`KINEMATEX_PYTHON` names the interpreter, CI sets it to a venv;
//! else `python3`), the same strings are counted by SymPy too and the two counts must agree:
//! a table of expressions and every expression the bundled problems print. Without SymPy that
//! cross-check says it is skipped, unless `CI` is set, where it fails.

use std::io::Write;
use std::process::{Command, Stdio};

use serde_json::Value;

use crate::common::{require_or_skip, root, run, runs, toml_files};
use crate::ops::count_ops;

/// SymPy's count of each string (one line each), read from a JSON list on standard input.
const SYMPY_COUNT: &str = "
import json, sys
from sympy import count_ops
from sympy.parsing.sympy_parser import parse_expr
for s in json.load(sys.stdin):
    print(count_ops(parse_expr(s, evaluate=False)))
";

/// A Python with SymPy, if there is one (see the module doc).
fn python() -> Option<String> {
    let py = crate::common::python();
    if runs(&py, &["-c", "import sympy"]) {
        return Some(py);
    }
    require_or_skip(
        "SymPy",
        &format!("no Python with SymPy ({py}); the Rust count was not cross-checked"),
    );
    None
}

/// SymPy's counts of the strings.
fn sympy_counts(py: &str, texts: &[String]) -> Vec<usize> {
    let mut child = Command::new(py)
        .args(["-c", SYMPY_COUNT])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("python runs");
    let input = serde_json::to_vec(texts).unwrap();
    child.stdin.take().unwrap().write_all(&input).unwrap();
    let res = child.wait_with_output().unwrap();
    assert!(res.status.success(), "SymPy's count failed");
    let counts: Vec<usize> = String::from_utf8(res.stdout)
        .unwrap()
        .lines()
        .map(|l| l.trim().parse().expect("a count"))
        .collect();
    assert_eq!(counts.len(), texts.len());
    counts
}

/// The JSON solution of a bundled problem.
fn solve_json(problem: &str) -> Value {
    let out = run(&["solve", problem, "--format", "json"]);
    assert!(out.status.success(), "{problem}: solve failed");
    serde_json::from_slice(&out.stdout).expect("JSON")
}

/// The 12 upper entries of a dh-forward solution's matrix `rows`.
fn upper_entries(rows: &Value) -> Vec<String> {
    let rows = rows.as_array().expect("a transform");
    rows[..3]
        .iter()
        .flat_map(|r| r.as_array().unwrap().iter())
        .map(|e| e.as_str().unwrap().to_string())
        .collect()
}

/// The texts of a dh-forward solution's plain closed form (the 12 upper entries of
/// `transform`) and of its printed, shared form (the 12 upper entries of `shared.transform`
/// and each definition's value once).
fn closed_form_texts(json: &Value) -> (Vec<String>, Vec<String>) {
    let results = json;
    let plain = upper_entries(&results["transform"]);
    let shared = &results["shared"];
    let mut printed = upper_entries(&shared["transform"]);
    for d in shared["definitions"].as_array().expect("definitions") {
        printed.push(d["value"].as_str().expect("a value").to_string());
    }
    (plain, printed)
}

/// The total count of texts.
fn total_ops(problem: &str, texts: &[String]) -> usize {
    texts
        .iter()
        .map(|e| count_ops(e).unwrap_or_else(|err| panic!("{problem}: {e}: {err}")))
        .sum()
}

/// One measured problem: its path, the plain and the shared count, every text counted, and
/// its robot's name and convention.
type Measured = (String, usize, usize, Vec<String>, (String, String));

/// Today's plain closed form and the printed shared form of every dh-forward file under
/// problems/, by SymPy's `count_ops`.
fn measured() -> Vec<Measured> {
    let mut rows = Vec::new();
    for f in toml_files(&root().join("problems")) {
        let text = std::fs::read_to_string(&f).unwrap();
        let dh_forward = text
            .lines()
            .any(|l| l.split('#').next().unwrap().replace(' ', "") == "kind=\"dh-forward\"");
        if !dh_forward {
            continue;
        }
        let rel = f.strip_prefix(root()).unwrap().display().to_string();
        let json = solve_json(f.to_str().unwrap());
        let (plain, printed) = closed_form_texts(&json);
        let (p, s) = (total_ops(&rel, &plain), total_ops(&rel, &printed));
        let mut texts = plain;
        texts.extend(printed);
        let robot = (
            json["robot"].as_str().unwrap_or_default().to_string(),
            json["convention"].as_str().unwrap_or_default().to_string(),
        );
        rows.push((rel, p, s, texts, robot));
    }
    rows
}

#[test]
fn closed_forms_are_at_least_as_compact_as_published() {
    let rows = measured();
    eprintln!("| problem | plain | shared | shared/plain |\n|---|---:|---:|---:|");
    for (rel, p, s, _, _) in &rows {
        eprintln!(
            "| {rel} | {p} | {s} | {:.0}% |",
            100.0 * *s as f64 / *p as f64
        );
    }
    let plain: usize = rows.iter().map(|r| r.1).sum();
    let shared: usize = rows.iter().map(|r| r.2).sum();
    eprintln!(
        "| total ({} problems) | {plain} | {shared} | {:.1}% |",
        rows.len(),
        100.0 * shared as f64 / plain as f64
    );
    assert!(rows.len() >= 8, "only {} dh-forward problems", rows.len());
    // Sharing never lengthens a form, and over the bundled robots it cuts a quarter at least.
    for (rel, p, s, _, _) in &rows {
        assert!(s <= p, "{rel}: shared {s} > plain {p}");
    }
    assert!(
        4 * shared <= 3 * plain,
        "shared {shared} ops > 75% of plain {plain}"
    );
    // (robot, convention, the published form's count, ours plain and shared as the guide
    // gives them)
    let cases = [
        ("PUMA 560", "modified", 265, 261, 167),     // Craig eq. 3.14
        ("Stanford arm", "standard", 275, 257, 159), // Spong
        ("SCARA", "standard", 28, 28, 28),           // the notes' form
    ];
    for (robot, convention, published, ours_plain, ours) in cases {
        let found: Vec<&Measured> = rows
            .iter()
            .filter(|r| r.4 == (robot.to_string(), convention.to_string()))
            .collect();
        let [(problem, p, s, _, _)] = found.as_slice() else {
            panic!("{robot} ({convention}) is measured {} times", found.len())
        };
        assert!(*s <= published, "{problem}: {s} ops > {published}");
        assert_eq!(
            (*p, *s),
            (ours_plain, ours),
            "{problem}: {p} ops plain, {s} shared; the guide says {ours_plain} and {ours} \
             (update it if the form changed)"
        );
    }
    // The same texts counted by SymPy itself, where it is installed.
    let Some(py) = python() else { return };
    let texts: Vec<String> = rows.iter().flat_map(|r| r.3.iter().cloned()).collect();
    let ours: Vec<usize> = texts.iter().map(|t| count_ops(t).unwrap()).collect();
    assert_eq!(
        sympy_counts(&py, &texts),
        ours,
        "SymPy counts the forms differently"
    );
    eprintln!("{} texts counted alike by SymPy", texts.len());
}

/// Expression strings of a solution's JSON: the values under the keys that hold expressions.
fn expressions(v: &Value, key: &str, out: &mut Vec<String>) {
    const PROSE: &[&str] = &[
        "title",
        "kind",
        "robot",
        "convention",
        "name",
        "label",
        "part",
        "op",
        "axes",
        "branch",
        "reach",
        "method",
        "shoulder",
        "elbow",
        "wrist",
        "euler",
        "case",
        "reason",
        "val",
        "identity",
        "variables",
        "rows",
        "meaning",
        "vanishes",
        "profile",
    ];
    match v {
        Value::String(s) if !PROSE.contains(&key) => out.push(s.clone()),
        Value::Array(a) => a.iter().for_each(|x| expressions(x, key, out)),
        Value::Object(m) => m.iter().for_each(|(k, x)| expressions(x, k, out)),
        _ => {}
    }
}

#[test]
fn the_rust_count_is_sympys() {
    let mut texts: Vec<String> = crate::ops::CASES
        .iter()
        .map(|(t, _)| t.to_string())
        .collect();
    let dir = root().join("problems");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flat_map(|d| std::fs::read_dir(d.unwrap().path()).into_iter().flatten())
        .map(|f| f.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    for f in &files {
        let out = run(&["solve", f.to_str().unwrap(), "--format", "json"]);
        // A problem whose page explains a refusal (an unreachable target) prints no JSON.
        if let Ok(json) = serde_json::from_slice::<Value>(&out.stdout) {
            expressions(&json, "", &mut texts);
        }
    }
    let bundled = texts.len();
    texts.extend(generated());
    texts.sort();
    texts.dedup();
    assert!(
        bundled >= 250,
        "only {bundled} expressions in the bundled solutions"
    );
    let ours: Vec<usize> = texts
        .iter()
        .map(|t| count_ops(t).unwrap_or_else(|e| panic!("{t}: {e}")))
        .collect();
    let Some(py) = python() else { return };
    let theirs = sympy_counts(&py, &texts);
    let differ: Vec<String> = texts
        .iter()
        .zip(ours.iter().zip(&theirs))
        .filter(|(_, (a, b))| a != b)
        .map(|(t, (a, b))| format!("{t}: ours {a}, SymPy {b}"))
        .collect();
    assert!(differ.is_empty(), "counts differ:\n{}", differ.join("\n"));
    eprintln!(
        "{} expressions counted alike by SymPy and Rust",
        texts.len()
    );
}

/// Printed forms of generated expressions: numbers with several square-root parts, negated
/// sums, powers and quotients, in every position (a deterministic generator, no seed to pass).
fn generated() -> Vec<String> {
    const ATOMS: &[&str] = &[
        "L1",
        "a2",
        "d3",
        "cos(theta1)",
        "sin(theta1 + theta2)",
        "cos(q2 - 90deg)",
        "2",
        "3/4",
        "sqrt(2)",
        "sqrt(6)/4",
        "(sqrt(6) + sqrt(2))/4",
        "(3*sqrt(2) - sqrt(6))/16",
        "pi",
        "cos(pi/12)",
        "sin(7.5deg)",
        "0.8",
    ];
    const OPS: &[&str] = &[" + ", " - ", "*", "/", "^2*", "^-1*"];
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = |n: usize| {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 33) as usize % n
    };
    let mut out = Vec::new();
    for _ in 0..400 {
        let mut s = String::new();
        for k in 0..1 + next(4) {
            if k > 0 {
                s.push_str(OPS[next(OPS.len())]);
            }
            let atom = ATOMS[next(ATOMS.len())];
            match next(4) {
                0 => s.push_str(&format!("-({atom})")),
                1 => s.push_str(&format!("(-{atom} + {})", ATOMS[next(ATOMS.len())])),
                _ => s.push_str(atom),
            }
        }
        if let Ok(e) = kinematex::algebra::lower::value(&s) {
            out.push(kinematex::print::sympy::sympy(&e));
        }
    }
    out
}

/// SymPy substitutes each robot's definitions into its shared entries and expands the
/// difference with the plain entry: every one is 0 (prints one line per entry).
const SYMPY_SUBSTITUTE: &str = "
import json, sys
from sympy import expand, expand_trig, Symbol
from sympy.parsing.sympy_parser import parse_expr
for case in json.load(sys.stdin):
    names = {}
    for d in case['definitions']:
        names[Symbol(d['name'])] = parse_expr(d['value']).subs(names)
    for s, p in zip(case['shared'], case['plain']):
        diff = parse_expr(s).subs(names) - parse_expr(p)
        print(expand(expand_trig(diff)))
";

#[test]
fn the_shared_forms_are_the_plain_ones_for_sympy_too() {
    let mut cases = Vec::new();
    let mut entries = 0;
    for rel in [
        "problems/robots/41-puma560-modified.toml",
        "problems/robots/30-stanford-arm.toml",
        "problems/dh/scara.toml",
    ] {
        let json = solve_json(root().join(rel).to_str().unwrap());
        let (plain, _) = closed_form_texts(&json);
        let shared = upper_entries(&json["shared"]["transform"]);
        entries += plain.len();
        cases.push(serde_json::json!({
            "definitions": json["shared"]["definitions"],
            "shared": shared,
            "plain": plain,
        }));
    }
    assert!(
        !cases[0]["definitions"].as_array().unwrap().is_empty(),
        "the PUMA names nothing"
    );
    let Some(py) = python() else { return };
    let mut child = Command::new(&py)
        .args(["-c", SYMPY_SUBSTITUTE])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("python runs");
    let input = serde_json::to_vec(&cases).unwrap();
    child.stdin.take().unwrap().write_all(&input).unwrap();
    let res = child.wait_with_output().unwrap();
    assert!(res.status.success(), "SymPy's substitution failed");
    let out = String::from_utf8(res.stdout).unwrap();
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), entries);
    assert!(lines.iter().all(|l| l.trim() == "0"), "{out}");
}

#[test]
fn the_puma_page_shows_the_shared_form_and_its_definitions() {
    let out = run(&[
        "solve",
        root()
            .join("problems/robots/41-puma560-modified.toml")
            .to_str()
            .unwrap(),
        "--format",
        "markdown",
    ]);
    assert!(out.status.success());
    let md = String::from_utf8(out.stdout).unwrap();
    let closed = &md[md.find("## Closed form").expect("a closed form")..];
    let closed = &closed[..closed.find("\n## ").unwrap()];
    assert!(closed.contains("u_{1} &= "), "{closed}");
    assert!(
        closed.contains("{}^{0}T_{6} = \\begin{bmatrix}"),
        "{closed}"
    );
    // The matrix uses names; the plain form of r11 (the wrist term in full twice) is not there.
    let matrix = &closed[..closed.find("\\end{bmatrix}").unwrap()];
    assert!(matrix.contains("u_{"), "{matrix}");
    assert!(!matrix.contains("c_{4} c_{5} c_{6}"), "{matrix}");
    assert!(
        md.contains("**Names.**"),
        "the verification says what was proven"
    );
}
