//! dh-forward end to end: the bundled robots' closed forms.

use crate::common::{run, solve_bundled};

#[test]
fn scara_matches_the_notes() {
    let out = run(&["solve", "problems/dh/scara.toml", "--format", "json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let t = &v["transform"];
    let want = [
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
        ["0", "0", "-1", "L12 + d3 - L4"],
        ["0", "0", "0", "1"],
    ];
    for (i, row) in want.iter().enumerate() {
        for (j, w) in row.iter().enumerate() {
            assert_eq!(t[i][j], *w, "entry ({i}, {j})");
        }
    }
    assert_eq!(v["abbreviations"]["C124"], "cos(theta1 + theta2 - theta4)");
    assert_eq!(v["abbreviations"]["S124"], "sin(theta1 + theta2 - theta4)");
    let _ = solve_bundled("problems/dh/scara.toml");
}
