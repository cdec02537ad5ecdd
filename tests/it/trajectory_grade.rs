//! `kinematex grade` of a trajectory answer (`coefficients = ["a0", …]`, one list a segment,
//! or `position = "…"`, q(t) in t, one a segment): a right answer in any equal form accepted
//! (expanded, factored, in other words), the two named mistakes (the boundary conditions
//! swapped, the positions put in in degrees) diagnosed from answers computed by hand and from
//! the mistaken results the crate derives, an unrelated wrong answer named as no mistake, and
//! answer files of the wrong form refused with exit 2.

use serde_json::Value;

use crate::common::{grade_path, temp_problem};

const CUBIC: &str = "problems/motion/01-cubic.toml";
const SYMBOLIC: &str = "problems/motion/02-cubic-symbolic.toml";
const QUINTIC: &str = "problems/motion/03-quintic.toml";
const LSPB: &str = "problems/motion/04-lspb.toml";
const VIA: &str = "problems/motion/05-via-points.toml";

/// 30° to 90° in 2 s given in radians, leaving at 10°/s (π/18 rad/s).
const IN_RADIANS: &str = r#"title = "From 30 to 90 degrees"
kind = "trajectory"
profile = "cubic"
q0 = "pi/6"
qf = "pi/2"
tf = "2"
v0 = "pi/18"
"#;

/// A quintic that starts with an acceleration: q 0 → 1 in 1 s, q̈(0) = 2.
const ACCELERATING: &str = r#"title = "A quintic that starts accelerating"
kind = "trajectory"
profile = "quintic"
q0 = "0"
qf = "1"
tf = "1"
a0 = "2"
"#;

/// A problem file in a temporary folder (kept while the guard lives), or a bundled one.
fn problem(text_or_path: &str) -> (Option<tempfile::TempDir>, String) {
    if text_or_path.starts_with("problems/") {
        return (None, text_or_path.to_string());
    }
    let (dir, path) = temp_problem("problem.toml", text_or_path.as_bytes());
    (Some(dir), path.to_str().expect("UTF-8").to_string())
}

#[test]
fn answers_are_graded_and_mistakes_named() {
    // (the problem, the answer file, its mistake: None right, Some("") wrong by no mistake)
    let cases: &[(&str, &str, Option<&str>)] = &[
        // Craig 7.1: 15 → 75 in 3 s: a2 = 3·60/9 = 20, a3 = −2·60/27 = −40/9.
        (CUBIC, r#"coefficients = ["15", "0", "20", "-40/9"]"#, None),
        (
            CUBIC,
            r#"coefficients = ["15", "0", "20", "-4.4444444"]"#,
            None,
        ),
        (CUBIC, r#"position = "15 + 20*t^2 - 40*t^3/9""#, None),
        (CUBIC, r#"position = "15 + 20*t^2*(1 - 2*t/9)""#, None),
        // Run from 75 back to 15.
        (
            CUBIC,
            r#"coefficients = ["75", "0", "-20", "40/9"]"#,
            Some("boundary-conditions-swapped"),
        ),
        (
            CUBIC,
            r#"position = "75 - 20*t^2*(1 - 2*t/9)""#,
            Some("boundary-conditions-swapped"),
        ),
        (
            CUBIC,
            r#"coefficients = ["15", "0", "20", "40/9"]"#,
            Some(""),
        ),
        // Craig (7.11) through any q0, v0, qf, vf, and with the ends exchanged.
        (
            SYMBOLIC,
            r#"position = "q0 + v0*t + (3*(qf - q0)/tf^2 - (2*v0 + vf)/tf)*t^2 + ((v0 + vf)/tf^2 - 2*(qf - q0)/tf^3)*t^3""#,
            None,
        ),
        (
            SYMBOLIC,
            r#"position = "qf + vf*t + (3*(q0 - qf)/tf^2 - (2*vf + v0)/tf)*t^2 + ((v0 + vf)/tf^2 - 2*(q0 - qf)/tf^3)*t^3""#,
            Some("boundary-conditions-swapped"),
        ),
        // The quintic from rest to rest: a3, a4, a5 = (10, −15, 6)(qf − q0)/tf^(3, 4, 5).
        (
            QUINTIC,
            r#"coefficients = ["q0", "0", "0", "10*(qf - q0)/tf^3", "-15*(qf - q0)/tf^4", "6*(qf - q0)/tf^5"]"#,
            None,
        ),
        (
            QUINTIC,
            r#"coefficients = ["qf", "0", "0", "10*(q0 - qf)/tf^3", "-15*(q0 - qf)/tf^4", "6*(q0 - qf)/tf^5"]"#,
            Some("boundary-conditions-swapped"),
        ),
        // q̈(0) = 2 becomes q̈(tf) = 2 from 1 to 0: a3 = (−20 + 2)/2 = −9, a4 = (30 − 4)/2 = 13,
        // a5 = (−12 + 2)/2 = −5 (q(1) = 1 − 9 + 13 − 5 = 0, q̈(1) = −54 + 156 − 100 = 2).
        (
            ACCELERATING,
            r#"coefficients = ["1", "0", "0", "-9", "13", "-5"]"#,
            Some("boundary-conditions-swapped"),
        ),
        // In radians: a2 = 3(π/3)/4 − (π/9)/2 = 7π/36, a3 = −(π/3)/4 + π/72 = −5π/72.
        (
            IN_RADIANS,
            r#"coefficients = ["pi/6", "pi/18", "7*pi/36", "-5*pi/72"]"#,
            None,
        ),
        (
            IN_RADIANS,
            r#"position = "pi*(12 + 4*t + 14*t^2 - 5*t^3)/72""#,
            None,
        ),
        // The positions in degrees (30, 90), the rate in radians: a2 = 45 − π/18,
        // a3 = −15 + π/72.
        (
            IN_RADIANS,
            r#"coefficients = ["30", "pi/18", "45 - pi/18", "pi/72 - 15"]"#,
            Some("degrees-in-a-polynomial"),
        ),
        (
            IN_RADIANS,
            r#"position = "30 + pi*t/18 + (45 - pi/18)*t^2 + (pi/72 - 15)*t^3""#,
            Some("degrees-in-a-polynomial"),
        ),
        // Swapped: from π/2 with vf = π/18: a2 = −π/4 − π/36 = −5π/18, a3 = π/12 + π/72 = 7π/72.
        (
            IN_RADIANS,
            r#"coefficients = ["pi/2", "0", "-5*pi/18", "7*pi/72"]"#,
            Some("boundary-conditions-swapped"),
        ),
        // Via points: one list a segment, one q(t) a segment (the last written in t − 4: q(4) = 25, q̇(4) = 0).
        (
            VIA,
            r#"coefficients = [["10", "0", "75/4", "-25/4"], ["-15", "60", "-45/2", "5/2"], ["725", "-450", "375/4", "-25/4"]]"#,
            None,
        ),
        (
            VIA,
            r#"position = ["10 + 75*t^2/4 - 25*t^3/4", "5*t^3/2 - 45*t^2/2 + 60*t - 15", "25 + 75/4*(t - 4)^2 - 25/4*(t - 4)^3"]"#,
            None,
        ),
        (
            VIA,
            r#"position = ["10 + 75*t^2/4 - 25*t^3/4", "5*t^3/2 - 45*t^2/2 + 60*t - 15", "-25/4*t^3"]"#,
            Some(""),
        ),
    ];
    for (file, answer, mistake) in cases {
        let (_dir, path) = problem(file);
        let (code, v, err) = grade_path(&path, answer);
        let want_code = if mistake.is_none() { 0 } else { 1 };
        assert_eq!(code, want_code, "{file}: {answer}: {v} {err}");
        let named = v["mistake"].as_str().unwrap_or("");
        assert_eq!(Some(named), mistake.or(Some("")), "{file}: {answer}: {v}");
    }
}

/// The coefficients of a mistaken result, as an answer file.
fn coefficients_answer(v: &Value) -> String {
    let row = |r: &Value| {
        let q: Vec<String> = (r.as_array().expect("a list").iter())
            .map(|e| format!("\"{}\"", e.as_str().expect("text")))
            .collect();
        format!("[{}]", q.join(", "))
    };
    let cs = v["coefficients"].as_array().expect("coefficients");
    if cs.iter().all(Value::is_string) {
        format!("coefficients = {}", row(&v["coefficients"]))
    } else {
        let rows: Vec<String> = cs.iter().map(row).collect();
        format!("coefficients = [{}]", rows.join(", "))
    }
}

#[test]
fn every_mistaken_result_the_crate_derives_is_named_by_its_mistake() {
    let mut named = std::collections::BTreeSet::new();
    for file in [
        CUBIC,
        SYMBOLIC,
        QUINTIC,
        LSPB,
        VIA,
        IN_RADIANS,
        ACCELERATING,
    ] {
        let (_dir, path) = problem(file);
        let p = kinematex::load(std::path::Path::new(&crate::common::root().join(&path)))
            .unwrap_or_else(|d| panic!("{d}"));
        for name in ["boundary-conditions-swapped", "degrees-in-a-polynomial"] {
            let m = kinematex::grade::mistake::Mistake::from_name(name).expect("declared");
            let Some(wrong) = kinematex::grade::mistake::mistaken(&p, m) else {
                continue;
            };
            let answer = coefficients_answer(&wrong);
            let (code, v, err) = grade_path(&path, &answer);
            assert_eq!(
                (code, v["mistake"].as_str()),
                (1, Some(name)),
                "{file}: {answer}: {err}"
            );
            named.insert(name);
        }
    }
    assert_eq!(named.len(), 2, "{named:?}");
}

#[test]
fn answers_of_the_wrong_form_are_refused() {
    // (the problem, the answer file, what the refusal says)
    let cases: &[(&str, &str, &str)] = &[
        (
            CUBIC,
            r#"coefficients = ["15", "0", "20"]"#,
            "the answer is 1×3; the result is 1×4",
        ),
        (
            VIA,
            r#"coefficients = ["10", "0", "75/4", "-25/4"]"#,
            "the answer is 1×4; the result is 3×4",
        ),
        (
            VIA,
            r#"coefficients = [["10", "0", "75/4", "-25/4"], "x"]"#,
            "mix strings and lists",
        ),
        (
            VIA,
            r#"coefficients = [["10", "0"], ["1"]]"#,
            "segment 2 has 1 coefficients",
        ),
        (CUBIC, r#"position = 15"#, "a string or a list of strings"),
        (CUBIC, r#"position = "15 + 20*s^2""#, "unknown symbol `s`"),
        (CUBIC, r#"matrix = [["15"]]"#, "no matrix to grade"),
        (
            CUBIC,
            "coefficients = [\"15\"]\nposition = \"15\"",
            "both `coefficients` and `position`",
        ),
    ];
    for (file, answer, says) in cases {
        let (code, _, err) = grade_path(file, answer);
        assert_eq!(code, 2, "{file}: {answer}: {err}");
        assert!(err.contains(says), "{file}: {answer}: {err}");
    }
}
