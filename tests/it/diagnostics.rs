//! Bad input: every case is refused with exit code 2 and a message that names the file, the
//! line and column, the field and what was expected, never a panic. One snapshot a case.

use crate::common::{run, temp_problem};

const HEAD: &str = "title = \"t\"\nkind = \"dh-forward\"\n[robot]\nconvention = \"standard\"\n";

fn link(a: &str, alpha: &str, d: &str, theta: &str, joint: &str) -> String {
    format!(
        "[[robot.links]]\njoint = \"{joint}\"\na = \"{a}\"\nalpha = \"{alpha}\"\nd = \"{d}\"\ntheta = \"{theta}\"\n"
    )
}

fn one(a: &str, alpha: &str, d: &str, theta: &str) -> String {
    format!("{HEAD}{}", link(a, alpha, d, theta, "revolute"))
}

fn planar(n: usize) -> String {
    let mut s = HEAD.to_string();
    for i in 1..=n {
        s.push_str(&link(
            &format!("L{i}"),
            "0",
            "0",
            &format!("theta{i}"),
            "revolute",
        ));
    }
    s
}

/// Revolute joints on twisted axes: the product grows exponentially.
fn twisted(n: usize) -> String {
    let mut s = HEAD.to_string();
    for i in 1..=n {
        let alpha = if i % 2 == 1 { "90deg" } else { "45deg" };
        s.push_str(&link(
            &format!("a{i}"),
            alpha,
            &format!("d{i}"),
            &format!("theta{i}"),
            "revolute",
        ));
    }
    s
}

/// (case name, file contents, what the message must say, the line:column it must point at)
fn cases() -> Vec<(&'static str, Vec<u8>, &'static str, Option<&'static str>)> {
    vec![
        ("malformed_toml", b"title = \"t\nkind = 1".to_vec(), "", Some(":1:")),
        ("unknown_top_key", format!("colour = \"red\"\n{}", one("L1", "0", "0", "q1")).into_bytes(), "unknown field `colour`", Some(":1:1")),
        ("unknown_link_key", format!("{HEAD}[[robot.links]]\njoint = \"revolute\"\na = \"1\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"q1\"\noffset = \"0\"\n").into_bytes(), "unknown field `offset`", Some(":11:")),
        ("missing_key", format!("{HEAD}[[robot.links]]\njoint = \"revolute\"\na = \"1\"\nalpha = \"0\"\nd = \"0\"\n").into_bytes(), "missing field `theta`", None),
        ("alpha_without_unit", one("L1", "90", "0", "q1").into_bytes(), "has no unit", Some(":8:10")),
        ("alpha_as_number", format!("{HEAD}[[robot.links]]\njoint = \"revolute\"\na = \"1\"\nalpha = 90\nd = \"0\"\ntheta = \"q1\"\n").into_bytes(), "string", Some(":8:")),
        ("revolute_without_variable", one("L1", "0", "0", "30deg").into_bytes(), "has no symbol", Some(":10:")),
        ("revolute_with_two_variables", one("L1", "0", "0", "q1 + q2").into_bytes(), "theta has 2", Some(":10:")),
        ("theta_not_linear", one("L1", "0", "0", "q1^2").into_bytes(), "not linear", Some(":10:10")),
        ("unknown_function", one("tan(L1)", "0", "0", "q1").into_bytes(), "unknown function `tan`", Some(":7:6")),
        ("unbalanced_parenthesis", one("(L1 + 2", "0", "0", "q1").into_bytes(), "unbalanced parenthesis", Some(":7:6")),
        ("division_by_zero", one("L1/0", "0", "0", "q1").into_bytes(), "division by zero", Some(":7:9")),
        ("nan", one("nan", "0", "0", "q1").into_bytes(), "not a finite number", Some(":7:6")),
        ("overflowing_number", one("1e999", "0", "0", "q1").into_bytes(), "out of range", Some(":7:6")),
        ("exponent_too_large", one("L1^100", "0", "0", "q1").into_bytes(), "too large", Some(":7:9")),
        ("nesting_too_deep", one(&format!("{}L1{}", "(".repeat(100), ")".repeat(100)), "0", "0", "q1").into_bytes(), "nests deeper", Some(":7:")),
        ("unknown_kind", b"title = \"t\"\nkind = \"dh-forwards\"\n".to_vec(), "unknown kind `dh-forwards`", Some(":2:8")),
        ("unknown_convention", one("L1", "0", "0", "q1").replace("\"standard\"", "\"craig2\"").into_bytes(), "unknown convention", Some(":4:14")),
        ("unknown_joint", one("L1", "0", "0", "q1").replace("revolute", "rotary").into_bytes(), "unknown joint type", Some(":6:9")),
        ("empty_file", b"  \n".to_vec(), "the file is empty", None),
        ("not_utf8", b"title = \"t\xff\"\n".to_vec(), "not valid UTF-8", Some(":1:11")),
        ("repeated_variable", format!("{HEAD}{}{}", link("1", "0", "0", "q1", "revolute"), link("1", "0", "0", "q1", "revolute")).into_bytes(), "already the variable of link 1", Some(":16:")),
        ("chain_too_large", twisted(14).into_bytes(), "too large to expand", None),
        ("too_many_links", planar(501).into_bytes(), "at most 500", None),
    ]
}

#[test]
fn bad_input_is_refused_with_a_located_message() {
    for (name, text, says, at) in cases() {
        let (_dir, path) = temp_problem("bad.toml", &text);
        let out = run(&["solve", path.to_str().unwrap(), "--format", "json"]);
        let err = String::from_utf8_lossy(&out.stderr).replace(path.to_str().unwrap(), "bad.toml");
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert!(out.stdout.is_empty(), "{name}: printed a result");
        assert!(!err.contains("panicked"), "{name}: {err}");
        assert!(err.contains(says), "{name}: expected {says:?} in\n{err}");
        assert!(
            err.contains("bad.toml"),
            "{name}: the file is not named\n{err}"
        );
        if let Some(at) = at {
            assert!(
                err.contains(&format!("bad.toml{at}")),
                "{name}: expected position {at} in\n{err}"
            );
        }
        insta::assert_snapshot!(format!("diag_{name}"), err);
    }
}
