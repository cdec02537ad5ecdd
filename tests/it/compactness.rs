//! Compactness measured the way closed-forms.md measures it: SymPy's `count_ops` of the 12
//! upper entries of `solve --format json`, by the project's shared `ops.py`.
//!
//! Needs Python with SymPy: `KINEMATEX_PYTHON` names the interpreter (CI sets it to a venv),
//! else `python3`. Without SymPy the test says so and is skipped, unless `CI` is set, where
//! it fails.

use std::io::Write;
use std::process::{Command, Stdio};

use crate::common::{root, run};

fn python() -> Option<String> {
    let py = std::env::var("KINEMATEX_PYTHON").unwrap_or_else(|_| "python3".to_string());
    let ok = Command::new(&py)
        .args(["-c", "import sympy"])
        .output()
        .is_ok_and(|o| o.status.success());
    if ok {
        return Some(py);
    }
    if std::env::var_os("CI").is_some() {
        panic!("SymPy is required in CI (set KINEMATEX_PYTHON to a Python with SymPy)");
    }
    eprintln!("SKIPPED: no Python with SymPy ({py}); the compactness figures were not measured");
    None
}

/// SymPy's total count_ops of a problem's closed form.
fn sympy_ops(py: &str, problem: &str) -> usize {
    let ops = root().join("../shared/tools/ops.py");
    assert!(
        ops.exists(),
        "the shared measuring tool {} is missing",
        ops.display()
    );
    let out = run(&["solve", problem, "--format", "json"]);
    assert!(out.status.success());
    let mut child = Command::new(py)
        .arg(&ops)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("python runs");
    child.stdin.take().unwrap().write_all(&out.stdout).unwrap();
    let res = child.wait_with_output().unwrap();
    assert!(res.status.success(), "ops.py failed");
    let text = String::from_utf8(res.stdout).unwrap();
    let total = text
        .lines()
        .last()
        .and_then(|l| l.strip_prefix("total "))
        .expect("a total line");
    total.trim().parse().unwrap()
}

#[test]
fn closed_forms_are_at_least_as_compact_as_published() {
    let Some(py) = python() else { return };
    // (problem, the published form's count from closed-forms.md)
    let cases = [
        ("problems/dh/puma560-craig.toml", 265), // Craig eq. 3.14
        ("problems/dh/stanford.toml", 275),      // Spong
    ];
    for (problem, published) in cases {
        let ops = sympy_ops(&py, problem);
        eprintln!("{problem}: {ops} ops (published {published})");
        assert!(ops <= published, "{problem}: {ops} ops > {published}");
    }
}
