//! `kinematex convert`: every bundled dh-forward and jacobian file (whatever folders of
//! problems/ hold them) converted to the other DH convention and back gives the same
//! end-effector transform, exactly, and the same Jacobian; the converted files load and solve;
//! refusals are located (exit 2).

use std::path::PathBuf;

use kinematex::algebra::lower::value;
use kinematex::convert::{convert, end_effector};
use kinematex::kinematics::dh::Convention;
use kinematex::{Poly, Problem};

use crate::common::{root, run, temp_problem, toml_files};

/// The bundled files with a DH table: (path, text, problem).
fn dh_files() -> Vec<(PathBuf, String, Problem)> {
    toml_files(&root().join("problems"))
        .into_iter()
        .filter_map(|path| {
            let text = std::fs::read_to_string(&path).unwrap();
            let p = kinematex::parse(&path.display().to_string(), &text)
                .unwrap_or_else(|d| panic!("{d}"));
            matches!(p, Problem::DhForward(_) | Problem::Jacobian(_)).then_some((path, text, p))
        })
        .collect()
}

fn convention(p: &Problem) -> Convention {
    match p {
        Problem::DhForward(p) => p.problem.chain.convention,
        Problem::Jacobian(p) => p.problem.chain.convention,
        _ => unreachable!("DH files only"),
    }
}

fn other(c: Convention) -> Convention {
    match c {
        Convention::Standard => Convention::Modified,
        Convention::Modified => Convention::Standard,
    }
}

/// The Jacobian of a solved jacobian file, each entry in canonical form.
fn jacobian(p: &Problem) -> Vec<Vec<Poly>> {
    let s = kinematex::solve(p).unwrap_or_else(|e| panic!("{e}"));
    s.results["jacobian"]
        .as_array()
        .unwrap()
        .iter()
        .map(|row| {
            row.as_array()
                .unwrap()
                .iter()
                .map(|e| value(e.as_str().unwrap()).unwrap().expand().unwrap())
                .collect()
        })
        .collect()
}

#[test]
fn every_bundled_chain_round_trips_with_the_same_end_effector() {
    let files = dh_files();
    assert!(
        files.len() >= 12,
        "only {} DH files under problems/",
        files.len()
    );
    let mut conventions = std::collections::BTreeSet::new();
    for (path, text, original) in &files {
        let name = path.display().to_string();
        let from = convention(original);
        conventions.insert(format!("{from:?}"));
        let there = convert(&name, text, other(from)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let converted = kinematex::parse("converted.toml", &there.text).unwrap_or_else(|d| {
            panic!(
                "{name}: the converted file does not load: {d}\n{}",
                there.text
            )
        });
        assert_eq!(convention(&converted), other(from), "{name}");
        let back = convert("converted.toml", &there.text, from)
            .unwrap_or_else(|e| panic!("{name}: back: {e}"));
        let round = kinematex::parse("back.toml", &back.text).unwrap_or_else(|d| panic!("{d}"));
        assert_eq!(convention(&round), from);
        // The title names one convention, the last: a round trip does not stack them.
        let title = |t: &str| {
            let line = t.lines().find(|l| l.starts_with("title")).expect("a title");
            line.matches(" DH)").count()
        };
        assert_eq!(title(&back.text), title(text) + 1, "{name}: {}", back.text);
        // The same end effector, exactly, as canonical forms in the joint angles.
        let t = |p: &Problem| end_effector(p).expect("a DH file").expect("small");
        let t0 = t(original);
        assert_eq!(t0, t(&converted), "{name}: converted");
        assert_eq!(t0, t(&round), "{name}: round trip");
        // The converted file solves and verifies; a jacobian file keeps its Jacobian.
        let solved = kinematex::solve(&converted).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(!solved.steps.is_empty());
        if matches!(original, Problem::Jacobian(_)) {
            let j0 = jacobian(original);
            assert_eq!(j0, jacobian(&converted), "{name}: Jacobian, converted");
            assert_eq!(j0, jacobian(&round), "{name}: Jacobian, round trip");
        }
        // Deterministic, and said in the statement.
        assert_eq!(there.text, convert(&name, text, other(from)).unwrap().text);
        assert!(
            there.text.contains("by `kinematex convert`"),
            "{}",
            there.text
        );
    }
    assert_eq!(
        conventions.len(),
        2,
        "both conventions among the bundled files"
    );
}

#[test]
fn the_ends_absorb_the_leftovers() {
    // Corke's PUMA ends with a = α = 0 (nothing to absorb); Craig's starts with α0 = a0 = 0.
    // A standard table whose last link is twisted hands Tx(a)·Rx(α) to the tool, and a
    // modified table whose first link is twisted hands Rx(α0)·Tx(a0) to the base.
    let standard = "title = \"t\"\nkind = \"dh-forward\"\n[robot]\n[[robot.links]]\njoint = \"revolute\"\na = \"L1\"\nalpha = \"90deg\"\nd = \"0\"\ntheta = \"q1\"\n";
    let c = convert("s.toml", standard, Convention::Modified).unwrap();
    assert_eq!(c.absorbed.as_deref(), Some("Tx(L1)·Rx(90deg)"));
    assert!(
        c.text.contains(
            "[robot.tool]\nxyz = [\"L1\", \"0\", \"0\"]\nrpy = [\"90deg\", \"0\", \"0\"]"
        ),
        "{}",
        c.text
    );
    assert!(c.text.contains("The tool frame absorbs"), "{}", c.text);
    let modified = standard.replace("[robot]\n", "[robot]\nconvention = \"modified\"\n");
    let c = convert("m.toml", &modified, Convention::Standard).unwrap();
    assert_eq!(c.absorbed.as_deref(), Some("Rx(90deg)·Tx(L1)"));
    assert!(
        c.text.contains(
            "[robot.base]\nxyz = [\"L1\", \"0\", \"0\"]\nrpy = [\"90deg\", \"0\", \"0\"]"
        ),
        "{}",
        c.text
    );
    assert!(c.text.contains("The base frame absorbs"), "{}", c.text);
}

#[test]
fn the_command_writes_a_file_that_checks() {
    let dir = tempfile::tempdir().unwrap();
    let out_path = dir.path().join("craig.toml");
    let out = run(&[
        "convert",
        "problems/beyond/06-jacobian-stanford.toml",
        "--to",
        "modified",
        "-o",
        out_path.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.is_empty());
    let check = run(&["check", out_path.to_str().unwrap()]);
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stdout)
    );
    // To standard output, the same text.
    let printed = run(&[
        "convert",
        "problems/beyond/06-jacobian-stanford.toml",
        "--to",
        "modified",
    ]);
    assert!(printed.status.success());
    assert_eq!(printed.stdout, std::fs::read(&out_path).unwrap());
}

#[test]
fn refusals_are_located_and_explained() {
    let (_d, lesson) = temp_problem("a.md", b"# A lesson\n");
    let (_e, same) = temp_problem(
        "same.toml",
        &std::fs::read(root().join("problems/dh/scara.toml")).unwrap(),
    );
    // (arguments, the exit code, what the message says)
    let same_path = same.to_str().unwrap().to_string();
    let cases: Vec<(Vec<&str>, i32, &str)> = vec![
        (
            vec![
                "convert",
                "problems/beyond/01-scara-ik.toml",
                "--to",
                "modified",
            ],
            2,
            "01-scara-ik.toml:2:8",
        ),
        (
            vec![
                "convert",
                "problems/beyond/01-scara-ik.toml",
                "--to",
                "modified",
            ],
            2,
            "has no DH table to convert",
        ),
        (
            vec!["convert", "problems/dh/scara.toml", "--to", "standard"],
            2,
            "already in the standard convention: nothing needs converting",
        ),
        (
            vec![
                "convert",
                "problems/beyond/05-jacobian-puma560-craig.toml",
                "--to",
                "modified",
            ],
            2,
            "05-jacobian-puma560-craig.toml:7:14",
        ),
        (
            vec!["convert", lesson.to_str().unwrap(), "--to", "modified"],
            2,
            "error",
        ),
        (
            vec!["convert", "problems/no-such-file.toml", "--to", "modified"],
            2,
            "no-such-file.toml",
        ),
        (
            vec!["convert", "problems/dh/scara.toml", "--to", "craig"],
            2,
            "invalid value",
        ),
        (
            vec!["convert", &same_path, "--to", "modified", "-o", &same_path],
            2,
            "would overwrite the file it is converted from",
        ),
    ];
    for (args, code, says) in cases {
        let out = run(&args);
        assert_eq!(out.status.code(), Some(code), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
    // A standard file without `convention` is located at its [robot] table.
    let d = convert("s.toml", "title = \"t\"\nkind = \"dh-forward\"\n[robot]\n[[robot.links]]\njoint = \"revolute\"\na = \"L1\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"q1\"\n", Convention::Standard).unwrap_err();
    assert_eq!(d.exit_code(), 2);
    assert!(d.to_string().contains("s.toml:"), "{d}");
    assert!(d.to_string().contains("field: robot.convention"), "{d}");
}

#[test]
fn a_jacobian_keeps_its_point_when_the_ends_absorb() {
    // A twisted arm whose last link is twisted and long (standard → the tool absorbs Tx·Rx) and
    // whose first modified link is twisted and offset (modified → the base absorbs Rx·Tx), with
    // frames already given: the Jacobian of the tool origin in the world frame is the same,
    // and each converted file verifies against central differences of its own chain.
    let links = "[[robot.links]]\njoint = \"revolute\"\na = \"L1\"\nalpha = \"90deg\"\nd = \"h\"\ntheta = \"q1\"\n[[robot.links]]\njoint = \"prismatic\"\na = \"0\"\nalpha = \"-90deg\"\nd = \"d2\"\ntheta = \"30deg\"\n[[robot.links]]\njoint = \"revolute\"\na = \"L3\"\nalpha = \"45deg\"\nd = \"0\"\ntheta = \"q3\"\n";
    let frames = "[robot.base]\nxyz = [\"1\", \"0\", \"0.5\"]\nrpy = [\"0\", \"20deg\", \"0\"]\n[robot.tool]\nxyz = [\"0\", \"0.1\", \"0.2\"]\nrpy = [\"0\", \"0\", \"60deg\"]\n";
    for name in ["standard", "modified"] {
        let text = format!(
            "title = \"t\"\nkind = \"jacobian\"\n[robot]\nconvention = \"{name}\"\n{frames}{links}"
        );
        let original = kinematex::parse("t.toml", &text).unwrap_or_else(|d| panic!("{d}"));
        let to = other(convention(&original));
        let c = convert("t.toml", &text, to).unwrap_or_else(|e| panic!("{e}"));
        assert!(c.absorbed.is_some(), "{name}");
        let converted =
            kinematex::parse("c.toml", &c.text).unwrap_or_else(|d| panic!("{d}\n{}", c.text));
        assert_eq!(
            jacobian(&original),
            jacobian(&converted),
            "{name}\n{}",
            c.text
        );
        let t = |p: &Problem| end_effector(p).unwrap().unwrap();
        assert_eq!(t(&original), t(&converted), "{name}");
    }
}
