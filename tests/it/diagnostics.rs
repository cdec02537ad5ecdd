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
#[rustfmt::skip]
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
        // A keyword field gets its choices, never a hint about expressions.
        ("convention_as_number", one("L1", "0", "0", "q1").replace("convention = \"standard\"", "convention = 3").into_bytes(), "`convention` takes a string", Some(":4:14")),
        ("joint_as_number", one("L1", "0", "0", "q1").replace("joint = \"revolute\"", "joint = 5").into_bytes(), "`joint` takes a string", Some(":6:9")),
        ("robot_as_number", b"title = \"t\"\nkind = \"dh-forward\"\nrobot = 3\n".to_vec(), "`robot` takes a table", Some(":3:9")),
        ("given_in_as_string", FRAMES.replace("given-in = 2", "given-in = \"2\"").into_bytes(), "`given-in` takes a whole number", Some(":8:12")),
        ("link_key_typo", one("L1", "0", "0", "q1").replace("theta =", "thetta =").into_bytes(), "did you mean `theta`?", Some(":10:1")),
        // Accurate nouns: a matrix has a name, not a point label.
        ("matrix_name_invalid", b"title = \"t\"\nkind = \"matrix-product\"\n[[matrices]]\nname = \"A b\"\nrows = [[\"1\"]]\n[[matrices]]\nrows = [[\"1\"]]\n".to_vec(), "not a valid matrix name", Some(":4:8")),
        ("angle_with_space", one("L1", "90 deg", "0", "q1").into_bytes(), "write `90deg`", Some(":8:10")),
        // Snippets: long lines cut to 200 characters, control characters escaped.
        ("long_line", one(&format!("{}%", "L1+".repeat(1700)), "0", "0", "q1").into_bytes(), "unexpected character `%`", Some(":7:5106")),
        ("long_line_middle", one(&format!("{}%{}", "L1+".repeat(700), "+L1".repeat(900)), "0", "0", "q1").into_bytes(), "unexpected character `%`", Some(":7:2106")),
        ("control_character_raw", one("L1 + \u{1b}[31mred", "0", "0", "q1").into_bytes(), "", Some(":7:")),
        ("control_character_escaped", one("L1", "0", "0", "q1").replace("joint = \"revolute\"", "joint = \"\\u001b[31mrotary\\u202e\"").into_bytes(), "unknown joint type `\\u{1b}[31mrotary\\u{202e}`", Some(":6:9")),
        // Look-alike letters are refused where they stand.
        ("cyrillic_letter", one("\u{430} + a", "0", "0", "q1").into_bytes(), "`\u{430}` (U+0430) is not a letter", Some(":7:6")),
        ("greek_look_alike", one("\u{3bd}1", "0", "0", "q1").into_bytes(), "write the Greek letter by its name: `nu`", Some(":7:6")),
        ("superscript", one("L\u{b2}", "0", "0", "q1").into_bytes(), "superscript", Some(":7:7")),
        ("values_key_cyrillic", "title = \"t\"\nkind = \"ik-planar\"\n[arm]\nlinks = [\"1\", \"1\"]\n[target]\nx = \"1\"\ny = \"0\"\n[values]\n\"\u{430}\" = \"1\"\n".as_bytes().to_vec(), "(U+0430) is not a letter", Some(":9:7")),
    ]
}

const FRAMES: &str = "title = \"t\"\nkind = \"frames-3d\"\n[frame]\n[[frame.motions]]\nrotate = \"x\"\nangle = \"60deg\"\n[[points]]\ngiven-in = 2\ncoords = [\"1\", \"2\", \"3\"]\n";

/// Fields that are not expressions: their messages never speak of expressions.
const KEYWORD_FIELDS: &[&str] = &[
    "convention_as_number",
    "joint_as_number",
    "robot_as_number",
    "given_in_as_string",
    "matrix_name_invalid",
    "unknown_joint",
    "unknown_convention",
    "unknown_kind",
    "control_character_escaped",
];

/// Errors that are not about one field (the file as a whole, TOML syntax, the chain's size).
const NOT_A_FIELD: &[&str] = &[
    "malformed_toml",
    "empty_file",
    "not_utf8",
    "chain_too_large",
    "control_character_raw",
];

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
        if !NOT_A_FIELD.contains(&name) {
            for part in ["= field: ", "= expected: "] {
                assert!(err.contains(part), "{name}: no {part:?} in\n{err}");
            }
        }
        if KEYWORD_FIELDS.contains(&name) {
            assert!(
                !err.contains("xpression"),
                "{name}: speaks of expressions\n{err}"
            );
        }
        for line in err.lines() {
            // A source line: `7 | ...`, cut to 200 columns (and the `...` marks); ASCII here.
            let source = line.starts_with(|c: char| c.is_ascii_digit());
            assert!(
                !source || line.chars().count() <= 210,
                "{name}: a line of {} characters",
                line.chars().count()
            );
            assert!(!line.chars().any(char::is_control), "{name}: {line:?}");
        }
        insta::assert_snapshot!(format!("diag_{name}"), err);
    }
}

#[test]
fn compatibility_spellings_are_one_symbol() {
    // Full-width letters and digits, ligatures and subscripts are NFKC-normalised: the same
    // symbol as their ASCII spelling, not a second one that looks alike.
    let cases = [
        ("\u{ff2c}1 + L1", "2*L1"),
        ("\u{ff2c}\u{ff11} - L1", "0"),
        ("\u{fb01} + fi", "2*fi"),
    ];
    for (a, want) in cases {
        let text = one(a, "0", "0", "theta\u{2081}");
        let (_dir, path) = temp_problem("ok.toml", text.as_bytes());
        let out = run(&["solve", path.to_str().unwrap(), "--format", "json"]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{a}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
        assert_eq!(v["variables"][0], "theta1", "{a}");
        let x = v["transform"][0][3].as_str().unwrap();
        assert_eq!(
            x,
            if want == "0" {
                "0".to_string()
            } else {
                format!("{want}*cos(theta1)")
            },
            "{a}"
        );
    }
}
