//! Helpers shared by the integration tests: running the binary and loading bundled problems.

use std::path::PathBuf;
use std::process::{Command, Output};

/// The crate root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the kinematex binary with arguments, from the crate root.
pub fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kinematex"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the binary runs")
}

/// Writes a problem file into a fresh temporary folder and returns its path (and the folder).
pub fn temp_problem(name: &str, text: &[u8]) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join(name);
    std::fs::write(&path, text).expect("written");
    (dir, path)
}

/// Loads and solves a bundled problem.
pub fn solve_bundled(rel: &str) -> kinematex::Solution {
    let p = kinematex::load(&root().join(rel)).unwrap_or_else(|d| panic!("{d}"));
    kinematex::solve(&p).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// A test whose tool (SymPy, Chromium) is missing: skipped with the reason printed, except where
/// the environment variable `CI` is set, where the missing tool fails the test.
pub fn require_or_skip(tool: &str, reason: &str) {
    if std::env::var_os("CI").is_some() {
        panic!("CI is set but {tool} is missing: {reason}");
    }
    eprintln!("SKIPPED ({tool} missing): {reason}");
}

/// The names of the entries of a folder, sorted.
pub fn names_in(dir: &std::path::Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("a folder")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Every `*.toml` under a folder but `book.toml`, at any depth, each folder in name order.
pub fn toml_files(dir: &std::path::Path) -> Vec<PathBuf> {
    fn walk(dir: &std::path::Path, out: &mut Vec<PathBuf>) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .expect("a folder")
            .flatten()
            .map(|e| e.path())
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|e| e == "toml")
                && p.file_name().is_some_and(|n| n != "book.toml")
            {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, &mut out);
    out
}

/// A folder for a book built from a test's problems, outside them (a build refuses an output
/// inside its problems folder): `out` in a temporary folder, removed with the guard.
pub fn out_folder() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = dir.path().join("out");
    (dir, out)
}
