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

/// An optional tool: its name, whether it is found, and how to install it.
pub type OptionalTool = (&'static str, fn() -> bool, &'static str);

/// The optional tools, how a test finds each, and how to install it. A check that needs one of
/// them runs where it is found; without it the check is skipped and says so (see
/// [`require_or_skip`]), except where the environment variable `CI` is set (`.ci/run` installs
/// every one of them), where a missing tool fails.
pub const OPTIONAL_TOOLS: &[OptionalTool] = &[
    (
        "Python",
        || runs(&python(), &["--version"]),
        "apt-get install python3",
    ),
    (
        "SymPy",
        || runs(&python(), &["-c", "import sympy"]),
        "pip install sympy, or set KINEMATEX_PYTHON to a Python that has it",
    ),
    (
        "NumPy",
        || runs(&python(), &["-c", "import numpy"]),
        "pip install numpy, or set KINEMATEX_PYTHON to a Python that has it",
    ),
    ("cc", || runs("cc", &["--version"]), "apt-get install gcc"),
    (
        "rustc",
        || runs("rustc", &["--version"]),
        "rustup, https://rustup.rs",
    ),
    (
        "Chromium",
        || crate::book::browser::chromium().is_some(),
        "apt-get install chromium",
    ),
    (
        "pdflatex",
        || crate::latex_compiles::pdflatex().is_some(),
        "apt-get install --no-install-recommends texlive-latex-base",
    ),
    (
        "LuaLaTeX",
        || crate::latex_compiles::lualatex().is_some(),
        "apt-get install --no-install-recommends texlive-luatex fonts-lohit-deva",
    ),
    (
        "pdftotext",
        || runs("pdftotext", &["-v"]),
        "apt-get install poppler-utils",
    ),
];

/// The Python the tests run: `KINEMATEX_PYTHON`, else `python3`.
pub fn python() -> String {
    std::env::var("KINEMATEX_PYTHON").unwrap_or_else(|_| "python3".to_string())
}

/// Whether `program args` runs and exits 0.
pub fn runs(program: &str, args: &[&str]) -> bool {
    Command::new(program)
        .args(args)
        .output()
        .is_ok_and(|o| o.status.success())
}

/// A check whose tool (one of [`OPTIONAL_TOOLS`]) is missing: skipped with the reason and how to
/// install the tool, written where a plain `cargo test` shows it (see [`say_skipped`]), except
/// where the environment variable `CI` is set, where the missing tool fails the test.
pub fn require_or_skip(tool: &str, reason: &str) {
    let install = OPTIONAL_TOOLS
        .iter()
        .find(|(name, _, _)| *name == tool)
        .map(|(_, _, install)| *install)
        .unwrap_or_else(|| {
            panic!("{tool} is not among the optional tools (common::OPTIONAL_TOOLS)")
        });
    if std::env::var_os("CI").is_some() {
        panic!("CI is set but {tool} is missing: {reason}");
    }
    say_skipped(&format!("{reason}: {tool} is missing (install: {install})"));
}

/// Says that a check was skipped, on the process's standard error itself: the test harness
/// captures what `eprintln!` writes and shows it only for a failing test (or with
/// `--nocapture`), which would hide the skip from the developer it concerns.
pub fn say_skipped(what: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr().lock(), "skipped: {what}");
}

/// Every optional tool is found, or the run says which are missing and how to install them (in
/// one line a plain `cargo test` shows); where `CI` is set every one must be found.
#[test]
fn optional_tools_present_or_reported() {
    let missing: Vec<String> = OPTIONAL_TOOLS
        .iter()
        .filter(|(_, found, _)| !found())
        .map(|(name, _, install)| format!("{name} (install: {install})"))
        .collect();
    if missing.is_empty() {
        return;
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "CI is set but optional tools are missing: {}",
        missing.join("; ")
    );
    say_skipped(&format!(
        "every check that needs one of these missing tools (each such check says so in a \
         line like this one): {}",
        missing.join("; ")
    ));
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

/// A fixed seed of a name (FNV-1a of its bytes): each case its own.
pub fn seed_of(name: &str) -> u64 {
    name.bytes().fold(0xCBF2_9CE4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01B3)
    })
}

/// Numbers as a source text's list, each exactly as Rust prints it (`0.1, -2.0`).
pub fn f64_list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The standard output of a tool that had to succeed (a compiler, a driver); its output in
/// the failure otherwise.
pub fn succeeded(what: &str, out: Output) -> String {
    assert!(
        out.status.success(),
        "{what} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

/// `kinematex grade PROBLEM ANSWER --format json`, with `answer` the text of the answer file
/// (written to a temporary file): the exit code, the JSON verdict (`Null` when there is none)
/// and standard error.
pub fn grade_path(problem: &str, answer: &str) -> (i32, serde_json::Value, String) {
    let (_dir, path) = temp_problem("answer.toml", answer.as_bytes());
    let out = run(&[
        "grade",
        problem,
        path.to_str().expect("a UTF-8 path"),
        "--format",
        "json",
    ]);
    let code = out.status.code().expect("an exit code");
    let json = serde_json::from_slice(&out.stdout).unwrap_or(serde_json::Value::Null);
    (
        code,
        json,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `f` of every item, on every core (each core takes the next item), in the items' order. A
/// panic in `f` fails the caller with its own message.
pub fn on_every_core<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get());
    let mut done: Vec<(usize, R)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..workers.min(items.len()))
            .map(|_| {
                scope.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(item) = items.get(i) else {
                            return done;
                        };
                        done.push((i, f(item)));
                    }
                })
            })
            .collect();
        (handles.into_iter())
            .flat_map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    });
    done.sort_by_key(|(i, _)| *i);
    done.into_iter().map(|(_, r)| r).collect()
}
