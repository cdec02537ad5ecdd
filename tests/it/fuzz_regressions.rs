//! Inputs that crashed, hung or exhausted a fuzz target (`fuzz/`, see the guide, Fuzzing), minimised,
//! one line a case. Each is run through the binary (`kinematex check`), so that a stack
//! overflow or an abort fails the case instead of the whole test run: the answer must be a
//! verified result (exit 0) or a located refusal (exit 2), never a failed verification (1), a
//! panic (101) or a signal.
//!
//! A finding that is not fixed yet waits in an ignored test of its own until its fix lands.

use std::os::unix::process::ExitStatusExt;
use std::path::Path;

use crate::common::{run, temp_problem};

/// Which fuzz target found the input, and so how the input becomes a problem file.
#[derive(Clone, Copy)]
enum Target {
    /// An expression: checked as the entry of a 1×1 matrix, multiplied by [1].
    Parse,
    /// A whole problem file (the `load` and `solve` targets).
    File,
}

/// A finding: its name, the target, the input and the exit codes that are right for it.
struct Finding {
    name: &'static str,
    target: Target,
    input: fn() -> String,
    exits: &'static [i32],
}

/// Findings whose fix is in: they must pass.
const FIXED: &[Finding] = &[
    // Number::signum decided by f64, then unwrapped a radical that a rational has not: a panic
    // for a length beyond f64's range. Fixed: a rational has its numerator's sign, exactly.
    Finding {
        name: "ik-planar with a link of 1e320",
        target: Target::File,
        input: || {
            "title = \"t\"\nkind = \"ik-planar\"\n[arm]\nlinks = [\"L1\", \"L2\"]\n\
             [target]\nx = \"1\"\ny = \"0\"\n[values]\nL1 = \"1e40^8\"\nL2 = \"1\"\n"
                .to_string()
        },
        exits: &[0, 2],
    },
    // The parser and the lowering recursed once a term: a stack overflow. Fixed: flat sums.
    Finding {
        name: "sum of 5,000 terms (9,999 bytes)",
        target: Target::Parse,
        input: || format!("{}x", "x+".repeat(4999)),
        exits: &[0, 2],
    },
    // Powers of powers were computed before any bound on the size of a number: minutes of
    // big-integer work. Fixed: a refusal naming the size limit, before the work.
    Finding {
        name: "a power of powers",
        target: Target::Parse,
        input: || "((((2^32)^32)^32)^32)^32".to_string(),
        exits: &[2],
    },
    // A point given in {1} at {2}'s origin: its description in {2} is the zero vector, whose
    // own largest entry (rounding, 1e-15) was the scale its entries were judged by, so the
    // right answer failed the numeric check (exit 1). Found by a grading test, not a fuzzer.
    // Fixed: a result that vanishes whole is held to its neighbours' scale.
    Finding {
        name: "frames-3d point at the other frame's origin",
        target: Target::File,
        input: || {
            "title = \"t\"\nkind = \"frames-3d\"\nstatement = \"s\"\n[frame]\naxes = \"moving\"\n\
             [[frame.motions]]\ntranslate = [\"7\", \"5\", \"7\"]\n\
             [[frame.motions]]\nrotate = \"x\"\nangle = \"60deg\"\n\
             [[points]]\nname = \"P\"\ngiven-in = 1\ncoords = [\"7\", \"5\", \"7\"]\n"
                .to_string()
        },
        exits: &[0],
    },
];

/// The problem file of a finding.
fn file_text(f: &Finding) -> String {
    let input = (f.input)();
    match f.target {
        Target::Parse => {
            let entry = toml::Value::String(input).to_string();
            format!(
                "title = \"t\"\nkind = \"matrix-product\"\n\
                 [[matrices]]\nrows = [[{entry}]]\n[[matrices]]\nrows = [[\"1\"]]\n"
            )
        }
        Target::File => input,
    }
}

/// Runs every finding; returns the ones answered wrongly.
fn failures(findings: &[Finding]) -> Vec<String> {
    let mut bad = Vec::new();
    for f in findings {
        let (_dir, path) = temp_problem("finding.toml", file_text(f).as_bytes());
        let out = run(&["check", path.to_str().unwrap()]);
        let code = out.status.code();
        if !code.is_some_and(|c| f.exits.contains(&c)) {
            let code = code.map_or_else(
                || format!("signal {:?}", out.status.signal()),
                |c| c.to_string(),
            );
            let stderr = String::from_utf8_lossy(&out.stderr);
            let first = stderr.lines().next().unwrap_or("").chars().take(200);
            bad.push(format!(
                "{}: exit {code} (want {:?}): {}",
                f.name,
                f.exits,
                first.collect::<String>()
            ));
        }
        if code == Some(2) {
            let stderr = String::from_utf8_lossy(&out.stderr);
            let file = Path::new(&path).display().to_string();
            if !stderr.contains(&file) {
                bad.push(format!("{}: the refusal does not name the file", f.name));
            }
        }
    }
    bad
}

#[test]
fn fixed_findings_stay_fixed() {
    let bad = failures(FIXED);
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
