//! `kinematex grade PROBLEM ANSWER`: equivalent forms proven right, each named mistake
//! diagnosed from an answer built by hand, wrong entries named, bad input located (exit 2).

use serde_json::Value;

use crate::common::{grade_path, run, temp_problem};

const SCARA: &str = "problems/dh/scara.toml";
const IK_2R: &str = "problems/kinematics/02-ik-2r-notes.toml";

/// Grades against a problem given as text.
fn grade_text(problem: &str, answer: &str) -> (i32, Value, String) {
    let (_pdir, p) = temp_problem("problem.toml", problem.as_bytes());
    grade_path(p.to_str().expect("a UTF-8 path"), answer)
}

fn matrix(rows: &[[&str; 4]]) -> String {
    let rows: Vec<String> = rows
        .iter()
        .map(|r| {
            let q: Vec<String> = r.iter().map(|e| format!("\"{e}\"")).collect();
            format!("[{}]", q.join(", "))
        })
        .collect();
    format!("matrix = [\n  {},\n]\n", rows.join(",\n  "))
}

fn right(label: &str, (code, json, err): &(i32, Value, String)) {
    assert_eq!(*code, 0, "{label}: {json} {err}");
    assert_eq!(json["correct"], true, "{label}: {json}");
    assert_eq!(json["mistake"], Value::Null, "{label}");
    assert_eq!(json["wrong_entries"], serde_json::json!([]), "{label}");
}

#[test]
fn five_forms_of_the_scara_transform_are_right() {
    let last = ["0", "0", "0", "1"];
    let z = ["0", "0", "-1", "L12 + d3 - L4"];
    let cases: &[(&str, [[&str; 4]; 4])] = &[
        (
            "the page's compact form",
            [
                ["C124", "S124", "0", "L11*c1 + L2*C12"],
                ["S124", "-C124", "0", "L11*s1 + L2*S12"],
                z,
                last,
            ],
        ),
        (
            "cos(theta1 + theta2 - theta4) written out",
            [
                [
                    "cos(theta1 + theta2 - theta4)",
                    "sin(theta1 + theta2 - theta4)",
                    "0",
                    "L11*cos(theta1) + L2*cos(theta1 + theta2)",
                ],
                [
                    "sin(theta1 + theta2 - theta4)",
                    "-cos(theta1 + theta2 - theta4)",
                    "0",
                    "L11*sin(theta1) + L2*sin(theta1 + theta2)",
                ],
                z,
                last,
            ],
        ),
        (
            "expanded into single angles",
            [
                [
                    "cos(theta1)*cos(theta2)*cos(theta4) - sin(theta1)*sin(theta2)*cos(theta4) + sin(theta1)*cos(theta2)*sin(theta4) + cos(theta1)*sin(theta2)*sin(theta4)",
                    "sin(theta1)*cos(theta2)*cos(theta4) + cos(theta1)*sin(theta2)*cos(theta4) - cos(theta1)*cos(theta2)*sin(theta4) + sin(theta1)*sin(theta2)*sin(theta4)",
                    "0",
                    "L11*cos(theta1) + L2*cos(theta1)*cos(theta2) - L2*sin(theta1)*sin(theta2)",
                ],
                [
                    "sin(theta1)*cos(theta2)*cos(theta4) + cos(theta1)*sin(theta2)*cos(theta4) - cos(theta1)*cos(theta2)*sin(theta4) + sin(theta1)*sin(theta2)*sin(theta4)",
                    "-cos(theta1)*cos(theta2)*cos(theta4) + sin(theta1)*sin(theta2)*cos(theta4) - sin(theta1)*cos(theta2)*sin(theta4) - cos(theta1)*sin(theta2)*sin(theta4)",
                    "0",
                    "L11*sin(theta1) + L2*sin(theta1)*cos(theta2) + L2*cos(theta1)*sin(theta2)",
                ],
                z,
                last,
            ],
        ),
        (
            "c1*c2 - s1*s2 for C12, with the single-angle abbreviations",
            [
                [
                    "(c1*c2 - s1*s2)*c4 + (s1*c2 + c1*s2)*s4",
                    "(s1*c2 + c1*s2)*c4 - (c1*c2 - s1*s2)*s4",
                    "0",
                    "L11*c1 + L2*(c1*c2 - s1*s2)",
                ],
                [
                    "(s1*c2 + c1*s2)*c4 - (c1*c2 - s1*s2)*s4",
                    "-((c1*c2 - s1*s2)*c4 + (s1*c2 + c1*s2)*s4)",
                    "0",
                    "L11*s1 + L2*(s1*c2 + c1*s2)",
                ],
                z,
                last,
            ],
        ),
        (
            "mixed and rearranged",
            [
                [
                    "c4*C12 + S12*s4",
                    "S12*c4 - s4*cos(theta1 + theta2)",
                    "0*L11",
                    "C12*L2 + cos(theta1)*L11",
                ],
                [
                    "sin(theta2 + theta1 - theta4)",
                    "-(c4*C12 + s4*S12)",
                    "sin(theta1)^2 + cos(theta1)^2 - 1",
                    "L2*S12 + L11*s1",
                ],
                ["0", "0", "-(s4^2 + c4^2)", "d3 + L12 - L4"],
                last,
            ],
        ),
    ];
    for (label, rows) in cases {
        right(label, &grade_path(SCARA, &matrix(rows)));
    }
}

#[test]
fn five_forms_of_a_2r_inverse_solution_are_right() {
    // Exact forms are proven exactly (forward kinematics reaches the target in exact
    // arithmetic); decimals are judged by their places and are not called exact.
    let cases: &[(&str, &str, &str, bool)] = &[
        (
            "degrees, rounded",
            r#"angles = { theta1 = "60.578deg", theta2 = "-88.209deg" }"#,
            "elbow-up",
            false,
        ),
        (
            "radians, rounded",
            r#"angles = { theta1 = "1.0573", theta2 = "-1.5395" }"#,
            "elbow-up",
            false,
        ),
        (
            "atan2 form through theta2",
            r#"angles = { theta1 = "atan2(0.5, 1.2) - atan2(0.8*sin(theta2), 1 + 0.8*cos(theta2))", theta2 = "-acos(1/32)" }"#,
            "elbow-up",
            true,
        ),
        (
            "acos form with numbers",
            r#"angles = { theta1 = "atan2(0.5, 1.2) + acos((1.2^2 + 0.5^2 + 1 - 0.64)/(2*1.3))", theta2 = "-acos(1/32)" }"#,
            "elbow-up",
            true,
        ),
        (
            "the other branch, with the link names",
            r#"angles = { theta1 = "atan2(0.5, 1.2) - atan2(L2*sin(theta2), L1 + L2*cos(theta2))", theta2 = "acos((1.2^2 + 0.5^2 - L1^2 - L2^2)/(2*L1*L2))" }"#,
            "elbow-down",
            true,
        ),
    ];
    for (label, answer, branch, exact) in cases {
        let r = grade_path(IK_2R, answer);
        right(label, &r);
        assert_eq!(r.1["branch"], *branch, "{label}");
        assert_eq!(r.1["exact"], *exact, "{label}: {}", r.1);
    }
}

#[test]
fn a_rounded_value_beyond_the_tolerance_is_wrong() {
    // θ1 = 1.05731…: 1.057 and 1.06 are it rounded to their places, 1.058 is not.
    let (code, json, _) = grade_path(
        IK_2R,
        r#"angles = { theta1 = "1.058", theta2 = "-1.5395" }"#,
    );
    assert_eq!(code, 1, "{json}");
    assert_eq!(json["wrong_entries"], serde_json::json!([[1, 1]]));
    assert_eq!(json["mistake"], Value::Null);
    for theta1 in ["1.057", "1.06", "60.58deg"] {
        let answer = format!(r#"angles = {{ theta1 = "{theta1}", theta2 = "-1.5395" }}"#);
        right(theta1, &grade_path(IK_2R, &answer));
    }
    let (code, json, _) = grade_path(
        IK_2R,
        r#"angles = { theta1 = "60.59deg", theta2 = "-1.5395" }"#,
    );
    assert_eq!(code, 1, "{json}");
}

/// Forms in half angles are proven equal like any other (cos θ = 1 − 2 sin²(θ/2),
/// sin θ = 2 sin(θ/2) cos(θ/2)), and a half-angle form that is not the result is wrong, with
/// the named mistake where one explains it.
#[test]
fn half_angle_forms_are_proven_right() {
    const PLANAR_2R: &str = "problems/dh/dh-planar-2r.toml";
    let rows = |x: &str, y: &str, r11: &str, r21: &str| {
        matrix(&[
            [r11, "-sin(theta1 + theta2)", "0", x],
            [r21, "cos(theta1 + theta2)", "0", y],
            ["0", "0", "1", "0"],
            ["0", "0", "0", "1"],
        ])
    };
    let c12 = "cos(theta1 + theta2)";
    let s12 = "sin(theta1 + theta2)";
    // (label, answer, right)
    let cases: Vec<(&str, String, bool)> = vec![
        (
            "cos as one minus twice the half sine squared",
            rows(
                "L1*(1 - 2*sin(theta1/2)^2) + L2*C12",
                "L1*s1 + L2*S12",
                c12,
                s12,
            ),
            true,
        ),
        (
            "sin as twice the half sine and cosine",
            rows(
                "L1*c1 + L2*C12",
                "2*L1*sin(theta1/2)*cos(theta1/2) + L2*S12",
                c12,
                s12,
            ),
            true,
        ),
        (
            "the sum's half angle",
            rows(
                "L1*c1 + L2*C12",
                "L1*s1 + L2*S12",
                "2*cos((theta1 + theta2)/2)^2 - 1",
                s12,
            ),
            true,
        ),
        (
            "the half cosine squared without the minus one",
            rows("L1*2*cos(theta1/2)^2 + L2*C12", "L1*s1 + L2*S12", c12, s12),
            false,
        ),
    ];
    for (label, answer, ok) in &cases {
        let r = grade_path(PLANAR_2R, answer);
        if *ok {
            right(label, &r);
            assert_eq!(r.1["exact"], true, "{label}");
        } else {
            assert_eq!(r.0, 1, "{label}: {} {}", r.1, r.2);
            assert_eq!(r.1["wrong_entries"], serde_json::json!([[1, 4]]), "{label}");
        }
    }
    // The transposed matrix, written in half angles, is still the named mistake.
    let transposed = matrix(&[
        ["1 - 2*sin((theta1 + theta2)/2)^2", s12, "0", "0"],
        ["-sin(theta1 + theta2)", c12, "0", "0"],
        ["0", "0", "1", "0"],
        ["L1*c1 + L2*C12", "L1*s1 + L2*S12", "0", "1"],
    ]);
    let (code, json, _) = grade_path(PLANAR_2R, &transposed);
    assert_eq!(code, 1, "{json}");
    assert_eq!(json["mistake"], "transposed", "{json}");
    // An eighth of an angle is refused where it stands, located.
    let (code, _, err) = grade_path(
        PLANAR_2R,
        &rows(
            "L1*c1 + L2*C12",
            "L1*s1 + L2*S12",
            "cos(theta1/8 + theta2)",
            s12,
        ),
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("coefficient 1/8"), "{err}");
}

/// A decimal is judged by the places it gives: the result rounded to them is right (√3/2 is
/// 0.866, 0.87, 0.8660), anything else wrong however near (0.867, 0.8661), and the verdict
/// says what the rounded result is.
#[test]
fn a_decimal_is_judged_by_the_places_it_gives() {
    const ROTATION: &str = "problems/rotations/02-pure-rotation.toml";
    // (the entry given for √3/2 at [1, 1], right)
    let cases: &[(&str, bool)] = &[
        ("0.866", true),
        ("0.87", true),
        ("0.8660", true),
        ("0.86603", true),
        ("0.867", false),
        ("0.8661", false),
        ("0.8", false),
    ];
    for (entry, ok) in cases {
        let answer = matrix(&[
            [entry, "-0.5", "0", "0"],
            ["0.5", "sqrt(3)/2", "0", "0"],
            ["0", "0", "1", "0"],
            ["0", "0", "0", "1"],
        ]);
        let r = grade_path(ROTATION, &answer);
        if *ok {
            right(entry, &r);
            assert_eq!(r.1["exact"], false, "{entry}");
        } else {
            assert_eq!(r.0, 1, "{entry}: {}", r.1);
            assert_eq!(r.1["wrong_entries"], serde_json::json!([[1, 1]]), "{entry}");
            let places = entry.len() - 2;
            let rounded = format!("{:.places$}", 3f64.sqrt() / 2.0);
            let said = r.1["explanation"].as_str().unwrap_or_default();
            assert!(
                said.contains(&format!(
                    "{entry} is not the result rounded to the {places} place"
                )),
                "{said}"
            );
            assert!(said.contains(&format!("({rounded})")), "{said}");
        }
    }
}

/// Each named mistake, made by hand in an answer, gets that diagnosis.
/// The ik-6r practice topic's arm of seed 1 (its statement left out).
const IK_6R: &str = r#"title = "t"
kind = "ik-spatial"

[robot]
convention = "standard"

[[robot.links]]
joint = "revolute"
a = "0"
alpha = "90deg"
d = "0"
theta = "theta1"

[[robot.links]]
joint = "revolute"
a = "3"
alpha = "0deg"
d = "0.5"
theta = "theta2"

[[robot.links]]
joint = "revolute"
a = "0"
alpha = "90deg"
d = "0"
theta = "theta3"

[[robot.links]]
joint = "revolute"
a = "0"
alpha = "-90deg"
d = "2"
theta = "theta4"

[[robot.links]]
joint = "revolute"
a = "0"
alpha = "90deg"
d = "0"
theta = "theta5"

[[robot.links]]
joint = "revolute"
a = "0"
alpha = "0deg"
d = "1"
theta = "theta6"

[target]
matrix = [["-3/8 - 3*sqrt(3)/16", "9/16 - sqrt(3)/8", "-5/8", "-17/8 + sqrt(3)"], ["3/8 - sqrt(3)/4", "-1/4 - 3*sqrt(3)/8", "-sqrt(3)/4", "-1/2 - sqrt(3)/4"], ["-1/16 - 3*sqrt(3)/8", "-3/8 + sqrt(3)/16", "3*sqrt(3)/8", "-1 + 15*sqrt(3)/8"]]
branch = "shoulder-left/elbow-down/no-flip"
"#;

/// A choice answered by its letter is graded as its answer table written out: the same
/// verdict, the same named mistake.
#[test]
fn a_choice_is_graded_by_its_letter_as_written_out() {
    const GATE_2016: &str = "problems/transform-2d/02-gate-2016-rotation-about-a-point.toml";
    let right = r#"{ matrix = [["4/5", "3/5", "-8/5"], ["-3/5", "4/5", "6/5"], ["0", "0", "1"]] }"#;
    // The homogeneous matrix transposed as a student does: Rᵀ, the translation kept.
    let transposed =
        r#"{ matrix = [["4/5", "-3/5", "-8/5"], ["3/5", "4/5", "6/5"], ["0", "0", "1"]] }"#;
    // The whole matrix transposed is the same slip.
    let whole = r#"{ matrix = [["4/5", "-3/5", "0"], ["3/5", "4/5", "0"], ["-8/5", "6/5", "1"]] }"#;
    let choices = format!("choices = [\n  {transposed},\n  {right},\n  {whole},\n]\n");
    for (letter, table, mistake) in [
        ("a", transposed, Value::from("transposed")),
        ("b", right, Value::Null),
        ("c", whole, Value::from("transposed")),
    ] {
        let by_letter = grade_path(GATE_2016, &format!("{choices}choice = \"{letter}\"\n"));
        let written = table
            .trim_start_matches("{ ")
            .trim_end_matches(" }")
            .to_string();
        let out = grade_path(GATE_2016, &written);
        assert_eq!(by_letter.1, out.1, "({letter}): {}", by_letter.2);
        assert_eq!(by_letter.0, out.0, "({letter})");
        assert_eq!(out.1["mistake"], mistake, "({letter}): {}", out.1);
        assert_eq!(out.0, if mistake.is_null() { 0 } else { 1 }, "({letter})");
    }
}

#[test]
fn each_named_mistake_is_diagnosed() {
    const GATE_2016: &str = "problems/transform-2d/02-gate-2016-rotation-about-a-point.toml";
    const FRAMES: &str = "problems/rotations/04-rotation-and-translation.toml";
    const X_THEN_Y: &str = "problems/rotations/05-sequence-about-x-then-y.toml";
    const PLANAR_2R: &str = "problems/dh/dh-planar-2r.toml";
    let statics_with_moment =
        &std::fs::read_to_string(crate::common::root().join("problems/motion/11-statics-2r.toml"))
            .unwrap()
            .replace(
                "force = [\"2\", \"-1\", \"0\"]",
                "force = [\"2\", \"-1\", \"0\"]\nmoment = [\"0\", \"0\", \"0.5\"]",
            );
    const DYN_2R: &str = "problems/dynamics/02-planar-2r-point-masses.toml";
    let left_ik = "title = \"t\"\nkind = \"ik-planar\"\n[arm]\nlinks = [\"1\", \"0.8\"]\n[target]\nx = \"-1.2\"\ny = \"0.5\"\n";
    let cases: Vec<(&str, String, Option<&str>, &str, Value)> = vec![
        (
            "transposed",
            matrix(&[
                ["C124", "S124", "0", "0"],
                ["S124", "-C124", "0", "0"],
                ["0", "0", "-1", "0"],
                ["L11*c1 + L2*C12", "L11*s1 + L2*S12", "L12 + d3 - L4", "1"],
            ]),
            Some(SCARA),
            "",
            serde_json::json!([[1, 4], [2, 4], [3, 4], [4, 1], [4, 2], [4, 3]]),
        ),
        (
            // Anticlockwise where the problem says clockwise: T(p)·R(+θ)·T(−p).
            "clockwise",
            "matrix = [[\"4/5\", \"-3/5\", \"2\"], [\"3/5\", \"4/5\", \"0\"], [\"0\", \"0\", \"1\"]]".into(),
            Some(GATE_2016),
            "",
            serde_json::json!([[1, 2], [1, 3], [2, 1], [2, 3]]),
        ),
        (
            // The point itself, rotated the other way: (11/5, 32/5).
            "clockwise",
            "point = [\"11/5\", \"32/5\"]".into(),
            Some(GATE_2016),
            "",
            serde_json::json!([[1, 1], [2, 1]]),
        ),
        (
            // About the fixed axes, x then y is Ry·Rx; Rx·Ry is the reverse order.
            "reversed-order",
            "matrix = [[\"c2\", \"0\", \"s2\"], [\"s1*s2\", \"c1\", \"-s1*c2\"], [\"-c1*s2\", \"s1\", \"c1*c2\"]]".into(),
            Some(X_THEN_Y),
            "",
            serde_json::json!([[1, 2], [1, 3], [2, 1], [2, 3], [3, 1], [3, 2]]),
        ),
        (
            "degrees-as-radians",
            matrix(&[
                ["1", "0", "0", "7"],
                ["0", "cos(60rad)", "-sin(60rad)", "5"],
                ["0", "sin(60rad)", "cos(60rad)", "7"],
                ["0", "0", "0", "1"],
            ]),
            Some(FRAMES),
            "",
            serde_json::json!([[2, 2], [2, 3], [3, 2], [3, 3]]),
        ),
        (
            // T(−p)·R·T(p) for a rotation about p.
            "rotate-then-translate",
            "matrix = [[\"4/5\", \"3/5\", \"8/5\"], [\"-3/5\", \"4/5\", \"-6/5\"], [\"0\", \"0\", \"1\"]]".into(),
            Some(GATE_2016),
            "",
            serde_json::json!([[1, 3], [2, 3]]),
        ),
        (
            // −R·d where the inverse needs −Rᵀ·d.
            "inverse-without-transpose",
            "inverse = [[\"1\", \"0\", \"0\", \"-7\"], [\"0\", \"1/2\", \"sqrt(3)/2\", \"-5/2 + 7*sqrt(3)/2\"], [\"0\", \"-sqrt(3)/2\", \"1/2\", \"-7/2 - 5*sqrt(3)/2\"], [\"0\", \"0\", \"0\", \"1\"]]".into(),
            Some(FRAMES),
            "",
            serde_json::json!([[2, 4], [3, 4]]),
        ),
        (
            // The table read as Craig's: Tx(L1)·Rz(θ1)·Tx(L2)·Rz(θ2).
            "dh-convention",
            matrix(&[
                ["C12", "-S12", "0", "L1 + L2*c1"],
                ["S12", "C12", "0", "L2*s1"],
                ["0", "0", "1", "0"],
                ["0", "0", "0", "1"],
            ]),
            Some(PLANAR_2R),
            "",
            serde_json::json!([[1, 4], [2, 4]]),
        ),
        (
            "other-elbow",
            "angles = { theta1 = \"atan2(0.5, 1.2) - atan2(0.8*sin(theta2), 1 + 0.8*cos(theta2))\", theta2 = \"acos(1/32)\" }\nbranch = \"elbow-up\"\n".into(),
            Some(IK_2R),
            "",
            serde_json::json!([[1, 1], [2, 1]]),
        ),
        (
            // The target at x < 0: atan(y/x) lands in the fourth quadrant.
            "atan-quadrant",
            "angles = { theta1 = \"atan(0.5/(-1.2)) + atan(0.8*sqrt(1023)/32/(1 + 0.8/32))\", theta2 = \"-acos(1/32)\" }".into(),
            None,
            left_ik,
            serde_json::json!([[1, 1]]),
        ),
        (
            // A PUMA-like arm with a tool offset (the ik-6r topic's, seed 1): the wrist centre
            // taken as p − d6·x, the arm solved for it.
            "wrist-centre-offset",
            "angles = { theta1 = \"1.338507280933rad\", theta2 = \"2.501044515407rad\", theta3 = \"-0.30739536814rad\", theta4 = \"-0.535389141661rad\", theta5 = \"1.651097881112rad\", theta6 = \"-0.934816496877rad\" }\nbranch = \"shoulder-left/elbow-down/no-flip\"\n".into(),
            None,
            IK_6R,
            serde_json::json!([[1, 1], [2, 1], [3, 1], [4, 1], [5, 1], [6, 1]]),
        ),
        (
            // ³R₆ read as roll, pitch and yaw where the wrist is ZYZ.
            "wrong-euler-set",
            "angles = { theta1 = \"0.86903750505rad\", theta2 = \"2.38279212814rad\", theta3 = \"-1.047197551197rad\", theta4 = \"-2.59018678294rad\", theta5 = \"0.321992347292rad\", theta6 = \"-2.719423050629rad\" }\nbranch = \"shoulder-left/elbow-down/no-flip\"\n".into(),
            None,
            IK_6R,
            serde_json::json!([[4, 1], [5, 1], [6, 1]]),
        ),
        (
            // The elbow-down arm with the wrist of the elbow-up solution, by hand.
            "branches-mixed",
            "angles = { theta1 = \"0.86903750505rad\", theta2 = \"2.38279212814rad\", theta3 = \"-1.047197551197rad\", theta4 = \"-2.931956141625rad\", theta5 = \"1.254497019928rad\", theta6 = \"2.543836280748rad\" }\nbranch = \"shoulder-left/elbow-down/no-flip\"\n".into(),
            None,
            IK_6R,
            serde_json::json!([[4, 1], [5, 1], [6, 1]]),
        ),
        (
            // Craig's 2R arm with point masses, T without its ½: M doubled.
            "kinetic-energy-half",
            "matrix = [[\"2*((m1 + m2)*l1^2 + m2*l2^2 + 2*m2*l1*l2*c2)\", \"2*m2*(l2^2 + l1*l2*c2)\"], [\"2*m2*(l2^2 + l1*l2*c2)\", \"2*m2*l2^2\"]]".into(),
            Some(DYN_2R),
            "",
            serde_json::json!([[1, 1], [1, 2], [2, 1], [2, 2]]),
        ),
        (
            // The rods' M11 without m1 l1²/4 + m2 l2²/4, M12 without m2 l2²/4, M22 without m2 l2²/4.
            "parallel-axis",
            "matrix = [[\"m1*l1^2/12 + m2*(l1^2 + l2^2/12 + l1*l2*c2)\", \"m2*(l2^2/12 + l1*l2*c2/2)\"], [\"m2*(l2^2/12 + l1*l2*c2/2)\", \"m2*l2^2/12\"]]".into(),
            Some("problems/dynamics/03-planar-2r-rods.toml"),
            "",
            serde_json::json!([[1, 1], [1, 2], [2, 1], [2, 2]]),
        ),
        (
            "gravity-sign",
            "gravity = [\"-m2*l2*g*C12 - (m1 + m2)*l1*g*c1\", \"-m2*l2*g*C12\"]".into(),
            Some(DYN_2R),
            "",
            serde_json::json!([[1, 1], [2, 1]]),
        ),
        (
            // −m2 l1 l2 s2 θ̇1θ̇2 where Craig has −2 m2 l1 l2 s2 θ̇1θ̇2.
            "coriolis-once",
            "torque = [\"(m1 + m2)*l1^2*thetaddot1 + m2*l2^2*(thetaddot1 + thetaddot2) + m2*l1*l2*c2*(2*thetaddot1 + thetaddot2) - m2*l1*l2*s2*thetadot2^2 - m2*l1*l2*s2*thetadot1*thetadot2 + m2*l2*g*C12 + (m1 + m2)*l1*g*c1\", \"m2*(l2^2 + l1*l2*c2)*thetaddot1 + m2*l2^2*thetaddot2 + m2*l1*l2*s2*thetadot1^2 + m2*l2*g*C12\"]".into(),
            Some(DYN_2R),
            "",
            serde_json::json!([[1, 1]]),
        ),
        (
            // J F for Jᵀ F: the rows v_x, v_y of J at 30°, 60° times F = (2, -1).
            "j-for-jt",
            "point = [\"-1.8\", \"sqrt(3)\"]".into(),
            Some("problems/motion/11-statics-2r.toml"),
            "",
            serde_json::json!([[1, 1], [2, 1]]),
        ),
        (
            // The moment M_z = 0.5 left out of the torques.
            "angular-rows-left-out",
            "point = [\"-2.6 - sqrt(3)/2\", \"-1.6\"]".into(),
            None,
            statics_with_moment,
            serde_json::json!([[1, 1], [2, 1]]),
        ),
        (
            // Craig's cubic 15 → 75 in 3 s run from 75 back to 15.
            "boundary-conditions-swapped",
            "coefficients = [\"75\", \"0\", \"-20\", \"40/9\"]".into(),
            Some("problems/motion/01-cubic.toml"),
            "",
            serde_json::json!([[1, 1], [1, 3], [1, 4]]),
        ),
        (
            // π/6 → π/2 in 2 s with v0 = π/18, the positions put in as 30 and 90.
            "degrees-in-a-polynomial",
            "coefficients = [\"30\", \"pi/18\", \"45 - pi/18\", \"pi/72 - 15\"]".into(),
            None,
            "title = \"t\"\nkind = \"trajectory\"\nprofile = \"cubic\"\nq0 = \"pi/6\"\nqf = \"pi/2\"\ntf = \"2\"\nv0 = \"pi/18\"\n",
            serde_json::json!([[1, 1], [1, 3], [1, 4]]),
        ),
    ];
    // A transposed answer of another shape (the 2×6 of a 6×2 Jacobian) is the mistake too, not
    // bad input; its wrong entries are those not the result's at their place.
    let (code, json, err) = grade_path(
        "problems/beyond/02-jacobian-planar-2r.toml",
        r#"matrix = [["-L1*s1 - L2*S12", "L1*c1 + L2*C12", "0", "0", "0", "1"], ["-L2*S12", "L2*C12", "0", "0", "0", "1"]]"#,
    );
    assert_eq!(code, 1, "{err}");
    assert_eq!(json["mistake"], "transposed", "{json}");
    assert_eq!(
        json["wrong_entries"],
        serde_json::json!([
            [1, 2],
            [1, 3],
            [1, 4],
            [1, 5],
            [1, 6],
            [2, 1],
            [2, 3],
            [2, 4],
            [2, 5],
            [2, 6]
        ])
    );
    let mut named = std::collections::BTreeSet::new();
    for (mistake, answer, problem, text, wrong) in &cases {
        let (code, json, err) = match problem {
            Some(p) => grade_path(p, answer),
            None => grade_text(text, answer),
        };
        assert_eq!(code, 1, "{mistake}: {json} {err}");
        assert_eq!(json["correct"], false, "{mistake}");
        assert_eq!(json["mistake"], *mistake, "{mistake}: {json}");
        assert_eq!(json["wrong_entries"], *wrong, "{mistake}: {json}");
        assert!(
            json["explanation"].as_str().is_some_and(|e| e.len() > 40),
            "{mistake}"
        );
        named.insert(mistake.to_string());
    }
    let all: std::collections::BTreeSet<String> = kinematex::grade::mistake::Mistake::all()
        .iter()
        .map(|m| m.name().to_string())
        .collect();
    assert_eq!(named, all, "a test answer for every named mistake");
}

#[test]
fn wrong_answers_without_a_named_mistake() {
    let cases: &[(&str, &str, Value)] = &[
        (
            SCARA,
            // θ4 added where it is subtracted, in the rotation only.
            r#"matrix = [
  ["cos(theta1 + theta2 + theta4)", "S124", "0", "L11*c1 + L2*C12"],
  ["S124", "-C124", "0", "L11*s1 + L2*S12"],
  ["0", "0", "-1", "L12 + d3 - L4"],
  ["0", "0", "0", "1"],
]"#,
            serde_json::json!([[1, 1]]),
        ),
        (
            SCARA,
            r#"point = ["L11*c1 + L2*C12", "L11*s1 + L2*S12", "L12 + d3 + L4"]"#,
            serde_json::json!([[3, 1]]),
        ),
        (
            "problems/beyond/02-jacobian-planar-2r.toml",
            r#"value = "L1*L2*cos(theta2)""#,
            serde_json::json!([[1, 1]]),
        ),
    ];
    for (problem, answer, wrong) in cases {
        let (code, json, err) = grade_path(problem, answer);
        assert_eq!(code, 1, "{answer}: {json} {err}");
        assert_eq!(json["mistake"], Value::Null, "{answer}: {json}");
        assert_eq!(json["wrong_entries"], *wrong, "{answer}: {json}");
        assert!(
            json["explanation"]
                .as_str()
                .is_some_and(|e| e.contains("No named mistake"))
        );
    }
    // And right ones of the same kinds.
    let (code, json, _) = grade_path(
        "problems/beyond/02-jacobian-planar-2r.toml",
        r#"value = "L1*L2*s2""#,
    );
    assert_eq!(code, 0, "{json}");
}

#[test]
fn bad_input_is_located_and_exits_2() {
    // (answer, what stderr must contain: the place, the field, the message)
    let cases: &[(&str, &str, &[&str])] = &[
        (
            SCARA,
            "matrix = [[\"C124\", \"S124\", \"0\", \"L11*c1 + \"], [\"0\",\"0\",\"0\",\"0\"], [\"0\",\"0\",\"0\",\"0\"], [\"0\",\"0\",\"0\",\"1\"]]",
            &["answer.toml:1:", "field: matrix[1][4]"],
        ),
        (
            SCARA,
            "matrix = [[\"C124\", \"S124\"], [\"1\", \"2\"]]",
            &["answer.toml:1:", "the answer is 2×2; the result is 4×4"],
        ),
        (SCARA, "matrx = [[\"1\"]]", &["answer.toml:1:1", "matrx"]),
        (
            "problems/beyond/02-jacobian-planar-2r.toml",
            "\n\nvalue = \"L1*L2*s2 + L3\"",
            &["answer.toml:3:21", "unknown symbol `L3`", "field: value"],
        ),
        (
            SCARA,
            "value = \"L11\"",
            &["answer.toml:1:9", "no scalar result"],
        ),
        (
            IK_2R,
            "angles = { theta1 = \"30deg\", theta2 = \"atan2(1)\" }",
            &[
                "answer.toml:1:40",
                "field: angles.theta2",
                "takes 2 arguments",
            ],
        ),
        (
            IK_2R,
            "matrix = [[\"1\"]]",
            &["answer.toml:1:1", "not answered with `matrix`"],
        ),
        (
            IK_2R,
            "angles = { theta1 = \"30deg\" }",
            &["answer.toml:1:10", "no value for `theta2`"],
        ),
        (SCARA, "", &["answer.toml", "the answer gives no result"]),
        (
            SCARA,
            "matrix = [[\"C124\", \"S124\", \"0\", \"0\"], [\"0\"]]",
            &["answer.toml:1:", "row 2 has 1 entries"],
        ),
        // A symbol the problem has not is found as written, though it cancels.
        (
            "problems/dh/dh-planar-2r.toml",
            "point = [\"L1*c1 + L2*C12 + 0*theta3\", \"L1*s1 + L2*S12\", \"0\"]",
            &[
                "answer.toml:1:30",
                "unknown symbol `theta3`",
                "field: point[1]",
                "did you mean `theta1`?",
            ],
        ),
        (
            "problems/dh/dh-planar-2r.toml",
            "point = [\"L1*c1 + L2*C12\", \"L1*s1 + L2*S12 + q1 - q1\", \"0\"]",
            &["answer.toml:1:46", "unknown symbol `q1`", "field: point[2]"],
        ),
        // The angles of an inverse-kinematics answer have the limit of every expression.
        (
            IK_2R,
            &format!(
                "angles = {{ theta1 = \"{}\", theta2 = \"0\" }}",
                vec!["0"; 5001].join("+")
            ),
            &[
                "answer.toml:1:22",
                "field: angles.theta1",
                "10001 bytes long; at most 10000",
            ],
        ),
    ];
    // A multiple-choice answer by its letter: the letter without the question's `choices`, a
    // letter that is no choice, a letter beside a value written out.
    let choices = "choices = [\n  { value = \"1\" },\n  { value = \"2\" },\n]\n";
    let by_letter = [
        (
            "choice = \"a\"".to_string(),
            vec![
                "answer.toml:1:10",
                "field: choice",
                "the file lists no `choices`",
            ],
        ),
        (
            format!("{choices}choice = \"c\""),
            vec![
                "answer.toml:5:10",
                "field: choice",
                "there is no choice `c`",
                "expected: one of `a`, `b` (the file lists 2 choices)",
                "hint:",
            ],
        ),
        (
            format!("{choices}choice = \"B\""),
            vec!["answer.toml:5:10", "letters are written in lower case: `b`"],
        ),
        (
            format!("{choices}choice = \"a\"\nvalue = \"1\""),
            vec![
                "answer.toml:6:9",
                "field: value",
                "both `choice` and `value`",
            ],
        ),
    ];
    let cases: Vec<(&str, &str, Vec<&str>)> = cases
        .iter()
        .map(|(p, a, w)| (*p, *a, w.to_vec()))
        .chain(
            by_letter
                .iter()
                .map(|(a, w)| (SCARA, a.as_str(), w.clone())),
        )
        .collect();
    for (problem, answer, wants) in &cases {
        let (code, json, err) = grade_path(problem, answer);
        assert_eq!(code, 2, "{answer}: {json} {err}");
        for w in wants {
            assert!(err.contains(w), "{answer}: wants {w:?} in\n{err}");
        }
    }
    // An entry whose canonical form passes the engine's budget is refused, not misjudged.
    let (code, _, err) = grade_path(
        "problems/beyond/02-jacobian-planar-2r.toml",
        r#"value = "(c1 + s1 + c2 + s2 + L1 + L2 + theta1 + theta2)^32""#,
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("too large to compare exactly"), "{err}");
    // A problem that does not load is bad input too, located in the problem file.
    let (code, _, err) = grade_text("title = \"t\"\nkind = \"dh-fwd\"\n", "value = \"1\"");
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("problem.toml:2:"), "{err}");
}

#[test]
fn text_format_is_a_short_verdict() {
    let (_dir, path) = temp_problem(
        "answer.toml",
        br#"angles = { theta1 = "atan2(0.5, 1.2) - atan2(0.8*sin(theta2), 1 + 0.8*cos(theta2))", theta2 = "acos(1/32)" }
branch = "elbow-up"
"#,
    );
    let out = run(&["grade", IK_2R, path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.starts_with("wrong: "), "{text}");
    assert!(text.contains("mistake: other-elbow"), "{text}");
}

#[test]
fn other_kinds_and_abbreviations() {
    // (problem, answer, exact)
    let cases: &[(&str, &str, bool)] = &[
        // The PUMA's C23, S23 of its legend, and c23, s23 written in lower case.
        (
            "problems/robots/41-puma560-modified.toml",
            r#"point = ["c1*(a2*c2 + a3*C23 - d4*S23) - d3*s1", "d3*c1 + s1*(a2*c2 + a3*C23 - d4*S23)", "-a2*s2 - d4*C23 - a3*S23"]"#,
            true,
        ),
        (
            "problems/robots/41-puma560-modified.toml",
            r#"point = ["c1*(a2*c2 + a3*c23 - d4*s23) - d3*s1", "d3*c1 + s1*(a2*c2 + a3*c23 - d4*s23)", "-a2*s2 - d4*c23 - a3*s23"]"#,
            true,
        ),
        // The SCARA's inverse kinematics: θ4 through θ1 and θ2, proven by exact forward
        // kinematics (√89 and √440 in the numbers).
        (
            "problems/beyond/01-scara-ik.toml",
            r#"angles = { theta1 = "atan2(0.25, 0.4) - atan2(L2*sin(theta2), L11 + L2*cos(theta2))", theta2 = "-acos(1/21)", d3 = "0.15", theta4 = "theta1 + theta2 - 30deg" }"#,
            true,
        ),
        // A mapped point with a rounded coordinate (the notes' 1.804).
        (
            "problems/rotations/04-rotation-and-translation.toml",
            r#"point = ["9", "1.804", "10 + 2*sqrt(3)"]"#,
            false,
        ),
        (
            "problems/transform-2d/02-gate-2016-rotation-about-a-point.toml",
            r#"point = ["4.6", "2.8"]"#,
            true,
        ),
    ];
    for (problem, answer, exact) in cases {
        let r = grade_path(problem, answer);
        right(answer, &r);
        assert_eq!(r.1["exact"], *exact, "{answer}: {}", r.1);
    }
    // The 3R arm: the wrist point's numbers have no exact form the engine holds (a square root
    // of a number with √3 in it), so the formula is checked to 1e-9, not called exact; the same
    // formula off by 0.0001 rad is wrong (a formula is not a rounded value).
    let theta = r#"theta2 = "-acos(((1.2 - 0.3*cos(30deg))^2 + (0.9 - 0.3*sin(30deg))^2 - 1 - 0.64)/1.6)", theta1 = "atan2(0.9 - 0.3*sin(30deg), 1.2 - 0.3*cos(30deg)) - atan2(0.8*sin(theta2), 1 + 0.8*cos(theta2))""#;
    let r = grade_path(
        "problems/kinematics/06-ik-3r-notes.toml",
        &format!("angles = {{ {theta}, theta3 = \"30deg - theta1 - theta2\" }}"),
    );
    right("3R", &r);
    assert_eq!(r.1["exact"], false);
    let (code, json, _) = grade_path(
        "problems/kinematics/06-ik-3r-notes.toml",
        &format!("angles = {{ {theta}, theta3 = \"30deg - theta1 - theta2 + 0.0001\" }}"),
    );
    assert_eq!(code, 1, "{json}");
    assert_eq!(json["wrong_entries"], serde_json::json!([[3, 1]]));
    // An exact form near the answer but not it is wrong, however near: 1.2001 for 1.2.
    let (code, json, _) = grade_path(
        IK_2R,
        r#"angles = { theta1 = "atan2(0.5, 1.2001) - atan2(0.8*sin(theta2), 1 + 0.8*cos(theta2))", theta2 = "-acos(1/32)" }"#,
    );
    assert_eq!(code, 1, "{json}");
    assert_eq!(json["wrong_entries"], serde_json::json!([[1, 1]]));
    // θ1's formula through a rounded θ2 inherits its tolerance.
    let r = grade_path(
        IK_2R,
        r#"angles = { theta1 = "atan2(0.5, 1.2) - atan2(0.8*sin(theta2), 1 + 0.8*cos(theta2))", theta2 = "-1.5395" }"#,
    );
    right("through a rounded theta2", &r);
    assert_eq!(r.1["exact"], false);
    // 30 rad where the tool angle is 30°.
    let (code, json, _) = grade_path(
        "problems/beyond/01-scara-ik.toml",
        r#"angles = { theta1 = "atan2(0.25, 0.4) - atan2(L2*sin(theta2), L11 + L2*cos(theta2))", theta2 = "-acos(1/21)", d3 = "0.15", theta4 = "theta1 + theta2 - 30rad" }"#,
    );
    assert_eq!(code, 1);
    assert_eq!(json["mistake"], "degrees-as-radians", "{json}");
    assert_eq!(json["wrong_entries"], serde_json::json!([[4, 1]]));
}
