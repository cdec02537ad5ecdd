//! `kinematex convert` of the bundled six-joint arms (problems/ik-spatial/): each file converted
//! to the other DH convention keeps its target and values, and the two files, solved through the
//! CLI, give the same solution sets: the same count, and each joint vector of one matched by
//! one of the other, revolute joints mod 2π, to 10⁻⁹.
//!
//! Two arms are refused: the KUKA KR5 and the ABB IRB 140 have a shoulder offset a1, which the
//! modified table puts after frame 1, and the method measures the wrist centre's distance from
//! frame 1's origin, which then depends on θ2 (the converted file is refused with the method's
//! reason; the conversion itself is proven, only its solution is not derived).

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
    let refused = ["30-kuka-kr5.toml", "31-abb-irb140.toml"];
    for path in &files {
        let text = std::fs::read_to_string(path).expect("read");
        let modified = text.contains("convention = \"modified\"");
        standard += usize::from(!modified);
        let to = if modified { "standard" } else { "modified" };
        let out = dir.path().join(path.file_name().expect("a name"));
        let (p, o) = (path.to_str().expect("UTF-8"), out.to_str().expect("UTF-8"));
        let c = run(&["convert", p, "--to", to, "-o", o]);
        if refused.iter().any(|r| p.ends_with(r)) {
            let err = String::from_utf8_lossy(&c.stderr);
            assert_ne!(c.status.code(), Some(0), "{p}");
            assert!(err.contains("has no closed form here"), "{p}: {err}");
            continue;
        }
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
