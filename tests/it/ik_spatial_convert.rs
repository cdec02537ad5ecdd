//! `kinematex convert` of the bundled six-joint arms (problems/ik-spatial/): each file converted
//! to the other DH convention keeps its target and values, and the two files, solved through the
//! CLI, give the same solution sets: the same count, and each joint vector of one matched by
//! one of the other, revolute joints mod 2π, to 10⁻⁹.
//! The KUKA KR5 and the ABB IRB 140 have a shoulder offset a1, which the modified table puts in
//! the row of joint 2, off frame 1's origin: their reach is measured from the origin of frame 2
//! there. A table whose converted form the method does not cover (axes 1 and 2 at 60°, in the
//! modified convention along no axis of frame 1) is refused, exit 2, located at `[robot]`, and
//! nothing is written.

use serde_json::Value;

use crate::common::{root, run, toml_files};

/// The solutions of a file solved by the CLI: (branch, joints by name).
fn solutions(path: &str) -> Vec<(String, Vec<(String, Value)>)> {
    let o = run(&["solve", path, "--format", "json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{path}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    (v["solutions"].as_array().expect("solutions").iter())
        .map(|s| {
            let joints = (s["joints"].as_object().expect("joints").iter())
                .map(|(k, x)| (k.clone(), x.clone()))
                .collect();
            (s["branch"].as_str().expect("a branch").to_string(), joints)
        })
        .collect()
}

/// Two joint values the same: numbers mod 2π (a length as it is), a free joint's text as
/// written.
fn same(name: &str, a: &Value, b: &Value) -> bool {
    match (a.as_f64(), b.as_f64()) {
        (Some(x), Some(y)) if name.starts_with('d') => (x - y).abs() <= 1e-9,
        (Some(x), Some(y)) => {
            let d = (x - y).rem_euclid(std::f64::consts::TAU);
            d.min(std::f64::consts::TAU - d) <= 1e-9
        }
        _ => a == b,
    }
}

#[test]
fn every_bundled_arm_converted_has_the_same_solutions() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let files = toml_files(&root().join("problems/ik-spatial"));
    let mut standard = 0;
    for path in &files {
        let text = std::fs::read_to_string(path).expect("read");
        let modified = text.contains("convention = \"modified\"");
        standard += usize::from(!modified);
        let to = if modified { "standard" } else { "modified" };
        let out = dir.path().join(path.file_name().expect("a name"));
        let (p, o) = (path.to_str().expect("UTF-8"), out.to_str().expect("UTF-8"));
        let c = run(&["convert", p, "--to", to, "-o", o]);
        assert_eq!(
            c.status.code(),
            Some(0),
            "{p}: {}",
            String::from_utf8_lossy(&c.stderr)
        );
        let converted = std::fs::read_to_string(&out).expect("written");
        assert!(
            converted.contains(&format!("convention = \"{to}\"")),
            "{converted}"
        );
        assert!(converted.contains("[target]"), "{converted}");
        let (a, b) = (solutions(p), solutions(o));
        assert!(!a.is_empty(), "{p}");
        assert_eq!(a.len(), b.len(), "{p}: the number of solutions");
        for (branch, joints) in &a {
            let matched = b.iter().any(|(_, other)| {
                joints.len() == other.len()
                    && joints
                        .iter()
                        .zip(other)
                        .all(|((n, x), (m, y))| n == m && same(n, x, y))
            });
            assert!(matched, "{p}: {branch} {joints:?} has no match in {b:?}");
        }
    }
    assert!(standard >= 5, "{standard} standard files");
}

#[test]
fn a_table_the_method_does_not_cover_after_converting_is_refused_and_located() {
    // The KR5 with axes 1 and 2 at 60°: its standard table is solved (the component of the
    // wrist centre along axis 2 is frame 1's z), its modified one is not.
    let text =
        std::fs::read_to_string(root().join("problems/ik-spatial/30-kuka-kr5.toml")).expect("read");
    let skew = text.replacen(
        "alpha = \"-pi/2\"\nd = \"0.4\"",
        "alpha = \"-60deg\"\nd = \"0.4\"",
        1,
    );
    assert_ne!(skew, text);
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("skew.toml");
    std::fs::write(&path, &skew).expect("written");
    let p = path.to_str().expect("UTF-8");
    let c = run(&["check", p]);
    assert_eq!(
        c.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&c.stderr)
    );
    let out = dir.path().join("out.toml");
    let c = run(&[
        "convert",
        p,
        "--to",
        "modified",
        "-o",
        out.to_str().expect("UTF-8"),
    ]);
    let err = String::from_utf8_lossy(&c.stderr);
    assert_eq!(c.status.code(), Some(2), "{err}");
    for says in [
        "skew.toml:9:1",
        "= field: robot\n",
        "a file of kind `ik-spatial` with that table is refused",
        "no component of the wrist centre in frame 1 is free of theta2 and theta3",
        "a multiple of 90°",
        "keep the standard table, or convert the [robot] table alone in a dh-forward file",
    ] {
        assert!(err.contains(says), "{says}: {err}");
    }
    assert!(!out.exists(), "a refused conversion writes nothing");
}
