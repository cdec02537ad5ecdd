//! The library's front page (`src/lib.rs`) shows one example. rustdoc's doctests are off
//! (`doctest = false` in Cargo.toml): compiling that one example took every `cargo test` about
//! 2.5 s, warm or cold. It runs here instead, and the front page is checked to show exactly the
//! code that runs.

#[test]
fn the_front_page_example_runs() {
    // The example: from here to its end, the front page's code block, line by line.
    // The two-link planar arm: its closed form, verified exactly and numerically.
    let file = r#"
title = "Two-link arm"
kind = "dh-forward"
[robot]
[[robot.links]]
joint = "revolute"
a = "L1"
alpha = "0"
d = "0"
theta = "theta1"
[[robot.links]]
joint = "revolute"
a = "L2"
alpha = "0"
d = "0"
theta = "theta2"
"#;
    let problem = kinematex::parse("arm.toml", file).unwrap();
    let solution = kinematex::solve(&problem).unwrap();
    let x = &solution.results["transform"][0][3];
    assert_eq!(x, "L1*cos(theta1) + L2*cos(theta1 + theta2)");
    let page = kinematex::render::markdown::markdown(&solution, kinematex::Lang::En);
    assert!(page.contains("C_{12}"));

    // A unit-less angle is refused, with the place and a hint.
    let bad = file.replacen(r#"alpha = "0""#, r#"alpha = "90""#, 1);
    let err = kinematex::parse("arm.toml", &bad).unwrap_err();
    assert_eq!(
        err.hint.as_deref(),
        Some("write `90deg` for degrees or `90rad` for radians")
    );
    // The end of the example.
}

#[test]
fn the_front_page_shows_the_example_that_runs() {
    let lib = std::fs::read_to_string(crate::common::root().join("src/lib.rs")).unwrap();
    let mut blocks = lib.split("//! ```\n");
    blocks.next();
    let shown: Vec<&str> = (blocks.next().expect("the front page has a code block"))
        .lines()
        .map(|l| {
            l.strip_prefix("//! ")
                .unwrap_or(l.trim_start_matches("//!"))
        })
        .collect();
    let me = include_str!("front_page.rs");
    let from = me.find("line by line.\n").expect("the start") + "line by line.\n".len();
    let to = me.find("    // The end of the example.").expect("the end");
    let run: Vec<&str> = me[from..to]
        .lines()
        .map(|l| l.strip_prefix("    ").unwrap_or(l))
        .collect();
    assert!(run.len() > 20, "{run:?}");
    assert_eq!(
        shown, run,
        "src/lib.rs's example is not the one this test runs"
    );
}
