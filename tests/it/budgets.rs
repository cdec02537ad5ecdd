//! Budgets and exact arithmetic: inputs that used to wrap, panic, overflow the stack, hang or
//! grow without bound are answered (exit 0) or refused with a message that names the limit
//! (exit 2). Each case runs `kinematex check` on a small file in a temporary folder, in a child
//! process limited to 600 MB of address space, so that runaway memory is a failed case and not
//! a stalled test run. The budgets of a whole file too: an answer's entries, a lesson's
//! statements, a practice page's questions, each within its own limits, refused together
//! (located, exit 2) where the file's total runs out.

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::common::{root, temp_problem};

/// A matrix-product problem whose first factor is the 1×1 matrix [entry].
fn entry(e: &str) -> String {
    format!(
        "title = \"t\"\nkind = \"matrix-product\"\n[[matrices]]\nrows = [[\"{e}\"]]\n[[matrices]]\nrows = [[\"1\"]]\n"
    )
}

/// A two-link ik-planar problem.
fn ik(l1: &str, l2: &str, x: &str, y: &str) -> String {
    format!(
        "title = \"t\"\nkind = \"ik-planar\"\n[arm]\nlinks = [\"L1\", \"L2\"]\n[target]\nx = \"{x}\"\ny = \"{y}\"\n[values]\nL1 = \"{l1}\"\nL2 = \"{l2}\"\n"
    )
}

/// `count` symbolic n×n matrices, every entry a symbol of its own.
fn symbolic_matrices(count: usize, n: usize) -> String {
    let mut s = "title = \"t\"\nkind = \"matrix-product\"\n".to_string();
    for k in 0..count {
        s.push_str("[[matrices]]\nrows = [\n");
        for i in 0..n {
            let row: Vec<String> = (0..n).map(|j| format!("\"m{k}_{i}_{j}\"")).collect();
            s.push_str(&format!("  [{}],\n", row.join(", ")));
        }
        s.push_str("]\n");
    }
    s
}

/// A DH chain of n revolute joints with every parameter symbolic, twists included.
fn symbolic_chain(n: usize) -> String {
    let mut s = "title = \"t\"\nkind = \"dh-forward\"\n[robot]\nname = \"r\"\n".to_string();
    for i in 1..=n {
        s.push_str(&format!(
            "[[robot.links]]\njoint = \"revolute\"\na = \"a{i}\"\nalpha = \"al{i}\"\nd = \"d{i}\"\ntheta = \"theta{i}\"\n"
        ));
    }
    s
}

/// The benchmark's 30-link chain: five modules of a revolute joint on a 90° twist, a prismatic
/// stage, a fixed link at −90°, a revolute joint on a parallel axis and two fixed links.
fn mixed_chain() -> String {
    let mut s = "title = \"t\"\nkind = \"dh-forward\"\n[robot]\nname = \"r\"\n".to_string();
    let mut link = |joint: &str, a: String, alpha: &str, d: String, theta: String| {
        s.push_str(&format!(
            "[[robot.links]]\njoint = \"{joint}\"\na = \"{a}\"\nalpha = \"{alpha}\"\nd = \"{d}\"\ntheta = \"{theta}\"\n"
        ));
    };
    for m in 0..5 {
        let k = |j: usize| 6 * m + j;
        link(
            "revolute",
            format!("a{}", k(1)),
            "90deg",
            "0".into(),
            format!("q{}", k(1)),
        );
        link(
            "prismatic",
            "0".into(),
            "0",
            format!("q{}", k(2)),
            "0".into(),
        );
        link(
            "fixed",
            format!("a{}", k(3)),
            "-90deg",
            format!("d{}", k(3)),
            "0".into(),
        );
        link(
            "revolute",
            format!("a{}", k(4)),
            "0",
            "0".into(),
            format!("q{}", k(4)),
        );
        link("fixed", "0".into(), "0", format!("d{}", k(5)), "0".into());
        link("fixed", format!("a{}", k(6)), "0", "0".into(), "0".into());
    }
    s
}

fn one_link(a: &str, theta: &str) -> String {
    format!(
        "title = \"t\"\nkind = \"dh-forward\"\n[robot]\nname = \"r\"\n[[robot.links]]\njoint = \"revolute\"\na = \"{a}\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"{theta}\"\n"
    )
}

fn sum_of(names: impl Iterator<Item = String>) -> String {
    names.collect::<Vec<_>>().join(" + ")
}

/// What a case must give.
enum Want {
    /// Exit 0.
    Answer,
    /// Exit 2, the message naming the limit (and pointing at `line:` when given).
    Refusal(&'static str, Option<&'static str>),
    /// Not a crash (exit 0, 1 or 2): the numeric check of values beyond the f64 range is
    /// decided elsewhere; here only the exact sign must not panic.
    NoCrash,
}

fn cases() -> Vec<(&'static str, String, Want)> {
    use Want::*;
    let flat_sum = vec!["x"; 5000].join("+");
    let flat_product = vec!["x"; 5000].join("*");
    let flat_angle = format!("q1{}", "+q1-q1".repeat(1000));
    vec![
        // Radicands: the u64 product wrapped and was "verified" as sqrt(13135968631852328795).
        (
            "four_roots",
            entry("sqrt(999983)*sqrt(999979)*sqrt(999961)*sqrt(999959)"),
            Refusal("at most 1000000", Some(":4:")),
        ),
        (
            "two_roots",
            entry("2*sqrt(999983)*sqrt(999979)"),
            Refusal("radicand limit", Some(":4:")),
        ),
        (
            "roots_that_cancel",
            entry("(sqrt(999983) + sqrt(999979))*(sqrt(999983) - sqrt(999979))"),
            Answer,
        ),
        // A reachable target with such links used to be declared out of reach.
        (
            "ik_with_large_roots",
            ik("sqrt(999983)", "sqrt(999979)", "1000", "500"),
            Answer,
        ),
        (
            "ik_with_large_root_target",
            ik(
                "sqrt(999983)",
                "sqrt(999979)",
                "sqrt(999961)",
                "sqrt(999959)",
            ),
            Answer,
        ),
        // Number::signum panicked beyond the f64 range.
        (
            "ik_beyond_f64",
            ik("1e40^8", "1e40^8", "1.2", "0.5"),
            NoCrash,
        ),
        // Flat sums and products of 5,000 terms (9,999 bytes) overflowed the stack.
        ("flat_sum", entry(&flat_sum), Answer),
        (
            "flat_product",
            entry(&flat_product),
            Refusal("degree limit of 1000", None),
        ),
        ("flat_angle", one_link("L1", &flat_angle), Answer),
        // Powers of powers: 66 s before.
        (
            "nested_number_powers",
            entry("((((2^32)^32)^32)^32)^32"),
            Refusal("16384 bits", Some(":4:")),
        ),
        (
            "nested_symbol_powers",
            entry("((((x^32)^32)^32)^32)^32"),
            Refusal("at most 1000", Some(":4:")),
        ),
        ("power_within_limits", entry("(2^32)^8 * (x^10)^10"), Answer),
        // Term budgets: a canonical form, a power, a matrix product.
        (
            "power_of_a_sum",
            entry("(a+b+c+d+e+f+g+h)^20"),
            Refusal("200000 terms", None),
        ),
        (
            "product_of_sums",
            entry(&format!(
                "({})*({})",
                sum_of((1..=500).map(|i| format!("a{i}"))),
                sum_of((1..=500).map(|i| format!("b{i}")))
            )),
            Refusal("200000 terms", None),
        ),
        (
            "eight_symbolic_12x12",
            symbolic_matrices(8, 12),
            Refusal("could hold 248832 terms together", None),
        ),
        ("three_symbolic_12x12", symbolic_matrices(3, 12), Answer),
        // A 10-link chain with symbolic twists: 87 s before.
        (
            "ten_symbolic_links",
            symbolic_chain(10),
            Refusal("over the limit of 12000", None),
        ),
        ("five_symbolic_links", symbolic_chain(5), Answer),
        ("thirty_mixed_links", mixed_chain(), Answer),
    ]
}

/// Runs `kinematex check FILE` under a 600 MB address-space limit; (exit code, stderr + stdout).
/// A run that does not end within a minute is killed and reported as a hang.
fn check_limited(path: &std::path::Path) -> (Option<i32>, String) {
    limited(&["check".as_ref(), path.as_os_str()])
}

/// Runs `kinematex ARGS…` under a 600 MB address-space limit, killed after a minute.
fn limited(args: &[&std::ffi::OsStr]) -> (Option<i32>, String) {
    let mut child = Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 600000; exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_kinematex"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("waits") {
            break Some(s);
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut text = String::new();
    if let Some(mut e) = child.stderr.take() {
        let _ = e.read_to_string(&mut text);
    }
    if let Some(mut o) = child.stdout.take() {
        let _ = o.read_to_string(&mut text);
    }
    match status {
        Some(s) => (s.code(), text),
        None => (None, format!("did not finish within a minute\n{text}")),
    }
}

#[test]
fn every_case_is_answered_or_refused_within_the_budgets() {
    let mut failures = Vec::new();
    for (name, text, want) in cases() {
        let (_dir, path) = temp_problem("case.toml", text.as_bytes());
        let (code, out) = check_limited(&path);
        let ok = !out.contains("panicked")
            && match &want {
                Want::Answer => code == Some(0),
                Want::Refusal(says, at) => {
                    code == Some(2)
                        && out.contains(says)
                        && out.contains("case.toml")
                        && at.is_none_or(|at| out.contains(&format!("case.toml{at}")))
                }
                Want::NoCrash => matches!(code, Some(0..=2)),
            };
        if !ok {
            failures.push(format!("{name}: exit {code:?}\n{out}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n---\n"));
}

/// The PUMA 560 of the robot library: six joints `q1`…`q6`, ⁰T₆ a 4×4.
const PUMA: &str = "problems/robots/40-puma560-standard.toml";

/// An entry whose canonical form takes some 74,000 pairs of terms to build (the power of a
/// sum of the six joints: 6,188 terms), well within the limits of one expression.
const HEAVY: &str = "(q1 + q2 + q3 + q4 + q5 + q6)^12";

/// A `matrix` answer of `rows`×`cols` entries, `heavy` of them [`HEAVY`] and the rest 0.
fn answer(rows: usize, cols: usize, heavy: usize) -> String {
    let rows: Vec<String> = (0..rows)
        .map(|i| {
            let row: Vec<String> = (0..cols)
                .map(|j| format!("\"{}\"", if i * cols + j < heavy { HEAVY } else { "0" }))
                .collect();
            format!("[{}]", row.join(", "))
        })
        .collect();
    format!("matrix = [\n{}\n]\n", rows.join(",\n"))
}

/// `kinematex grade PUMA ANSWER` under the limits of [`limited`].
fn grade_limited(answer: &str) -> (Option<i32>, String) {
    let (_dir, path) = temp_problem("answer.toml", answer.as_bytes());
    let problem = root().join(PUMA);
    limited(&["grade".as_ref(), problem.as_os_str(), path.as_os_str()])
}

#[test]
fn an_answer_has_one_budget_for_all_its_entries() {
    // One heavy entry is graded (wrong, exit 1): it fits in the answer's budget.
    let (code, out) = grade_limited(&answer(4, 4, 1));
    assert_eq!(code, Some(1), "{out}");
    // Sixteen (sixteen times the work, 1.2 million pairs; before the budget each was expanded
    // again for every comparison, minutes in a debug build) are refused where the budget runs
    // out: the third entry, before its work, located at it.
    let (code, out) = grade_limited(&answer(4, 4, 16));
    assert_eq!(code, Some(2), "{out}");
    assert!(out.contains("work budget of 200000"), "{out}");
    assert!(out.contains("answer.toml:2:74"), "{out}");
    assert!(out.contains("field: matrix[1][3]"), "{out}");
    assert!(
        out.contains("expected: entries that together take at most 200000"),
        "{out}"
    );
    assert!(
        out.contains("all the entries of the answer together"),
        "{out}"
    );
}

#[test]
fn a_wrong_shape_is_refused_before_an_entry_is_read() {
    // 10,000 heavy entries: refused for the shape, read from the file alone.
    let (code, out) = grade_limited(&answer(100, 100, 10_000));
    assert_eq!(code, Some(2), "{out}");
    assert!(
        out.contains("the answer is 100×100; the result is 4×4"),
        "{out}"
    );
    assert!(out.contains("answer.toml:1:10"), "{out}");
    assert!(out.contains("expected: 4 rows of 4 entries"), "{out}");
}

/// A lesson of the statements, one a line, in one block.
fn lesson(statements: &[String]) -> String {
    format!("# Powers\n\n```kinematex\n{}\n```\n", statements.join("\n"))
}

#[test]
fn a_lesson_has_one_budget_for_all_its_statements() {
    // A power of a sum of four symbols, 455 terms: within every limit of one statement, and
    // proven on its own.
    let power = |i: usize| format!("(a{i} + b + c + d)^12");
    let (_dir, one) = temp_problem("one.md", lesson(&[power(0)]).as_bytes());
    let (code, out) = check_limited(&one);
    assert_eq!(code, Some(0), "{out}");
    // 200 of them (4.3 KB; minutes in a debug build without the budget) are refused where the
    // page's budget runs out, at the second, before its numeric check.
    let all: Vec<String> = (0..200).map(power).collect();
    let (_dir, path) = temp_problem("many.md", lesson(&all).as_bytes());
    let (code, out) = check_limited(&path);
    assert_eq!(code, Some(2), "{out}");
    assert!(out.contains("work budget of 2000000"), "{out}");
    assert!(out.contains("many.md:5:1"), "{out}");
    assert!(out.contains("the whole page have budgets"), "{out}");
}

#[test]
fn a_practice_page_too_large_is_refused_before_a_question_is_made() {
    // 2,000 questions as one HTML page (73 s before, refused at the end): refused at once,
    // with the largest count that fits.
    let (code, out) = limited(&[
        "practice".as_ref(),
        "--count".as_ref(),
        "2000".as_ref(),
        "--format".as_ref(),
        "html".as_ref(),
    ]);
    assert_eq!(code, Some(2), "{out}");
    assert!(out.contains("--count 2000"), "{out}");
    assert!(
        out.contains("at most 122 questions with --format html"),
        "{out}"
    );
    assert!(out.contains("--format markdown"), "{out}");
    // The stated count is the largest that fits.
    assert!(kinematex::practice::html_fits(&[], 122).is_ok());
    assert!(kinematex::practice::html_fits(&[], 123).is_err());
}
