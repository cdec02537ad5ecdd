//! The book: `build` output is committed and current, deterministic, self-contained, escaped,
//! and a failed build leaves the previous book as it was. Browser checks are in `browser`, and
//! in `hostile` for drawings that look like attacks and for the Content-Security-Policy.

pub(crate) mod browser;
mod config;
mod devtools;
mod hostile;
mod site;

use std::collections::BTreeMap;
use std::path::Path;

use kinematex::book::{BuildOptions, build_with};
use kinematex::render::templates::Templates;
use kinematex::{Lang, SolveError};

use crate::common::{root, run};

/// Every file under `dir`, by its path relative to `dir` with `/`, sorted.
pub fn read_tree(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.expect("an entry").path())
            .collect();
        entries.sort();
        for path in entries {
            if path.is_dir() {
                walk(base, &path, out);
            } else {
                let rel = path.strip_prefix(base).expect("inside");
                let rel = rel.to_str().expect("UTF-8").replace('\\', "/");
                out.insert(rel, std::fs::read(&path).expect("readable"));
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Builds the bundled book (or the book of `problems`) into `out` with the built-in templates.
pub fn build_into(problems: &Path, out: &Path) -> kinematex::Book {
    let opts = BuildOptions {
        problems,
        out,
        templates: &Templates::builtin(),
        lang: Lang::En,
    };
    kinematex::build(&opts).unwrap_or_else(|e| panic!("{e}"))
}

/// The bundled book, built once a run with the built-in templates: what the build returned and
/// every file it wrote (read back from the folder it was built in, which is then removed).
pub struct Bundled {
    pub book: kinematex::Book,
    pub tree: BTreeMap<String, Vec<u8>>,
}

/// The bundled book, built by the first test that asks for it and shared by every test that
/// only reads it (building it takes the longest part of a debug build's minute). A test that
/// needs it on disk writes its own copy ([`Bundled::write_to`]), to change as it likes.
pub fn bundled() -> &'static Bundled {
    static BUILT: std::sync::OnceLock<Bundled> = std::sync::OnceLock::new();
    BUILT.get_or_init(|| {
        let tmp = tempfile::tempdir().expect("a temporary folder");
        let out = tmp.path().join("book");
        let book = build_into(&root().join("problems"), &out);
        let tree = read_tree(&out);
        Bundled { book, tree }
    })
}

impl Bundled {
    /// Writes the book's files into `out` (created), as the build wrote them.
    pub fn write_to(&self, out: &Path) {
        for (rel, bytes) in &self.tree {
            let path = out.join(rel);
            std::fs::create_dir_all(path.parent().expect("a parent")).expect("created");
            std::fs::write(path, bytes).expect("written");
        }
    }
}

/// A small book of the bundled problems in a temporary folder, to break in a test of how a book
/// is built: the bundled book's title, a short introduction, its chapters `matrices` and `dh`
/// (their problems, lessons and drawings) and a practice chapter of one question, in their
/// places in `book.toml`. It builds in a few hundredths of a second where the whole book takes
/// more than a second, and a test that builds several times builds this.
pub fn copy_problems() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let src = root().join("problems");
    for (rel, bytes) in read_tree(&src) {
        if !(rel.starts_with("matrices/") || rel.starts_with("dh/")) {
            continue;
        }
        let path = dir.path().join(&rel);
        std::fs::create_dir_all(path.parent().expect("a parent")).expect("created");
        std::fs::write(path, bytes).expect("written");
    }
    let book = std::fs::read_to_string(src.join("book.toml")).expect("book.toml");
    // The book's title and introduction, then the chapters kept.
    let mut parts = book.split("\n[[chapter]]\n");
    let mut small = parts.next().expect("the book's head").to_string();
    for chapter in parts {
        let kept = [
            "folder = \"matrices\"",
            "folder = \"dh\"",
            "folder = \"practice\"",
        ];
        if kept.iter().any(|k| chapter.starts_with(k)) {
            let chapter = match chapter.find("practice = {") {
                Some(at) => format!(
                    "{}practice = {{ seed = 1, questions = 1, topics = [\"matrix-product\"] }}\n",
                    &chapter[..at]
                ),
                None => chapter.to_string(),
            };
            small.push_str("\n[[chapter]]\n");
            small.push_str(&chapter);
        }
    }
    assert_eq!(small.matches("[[chapter]]").count(), 3, "{small}");
    std::fs::write(dir.path().join("book.toml"), small).expect("written");
    std::fs::write(
        dir.path().join("introduction.md"),
        "# Introduction\n\nSome of the bundled problems.\n",
    )
    .expect("written");
    dir
}

/// The Markdown part of a book (everything but the ignored `html/`).
fn markdown_part(files: BTreeMap<String, Vec<u8>>) -> BTreeMap<String, Vec<u8>> {
    files
        .into_iter()
        .filter(|(k, _)| !k.starts_with("html/"))
        .collect()
}

#[test]
fn committed_book_is_up_to_date() {
    let fresh = markdown_part(bundled().tree.clone());
    let committed = markdown_part(read_tree(&root().join("book")));
    let mut problems = Vec::new();
    for (path, bytes) in &fresh {
        match committed.get(path) {
            None => problems.push(format!("book/{path} is missing")),
            Some(old) if old != bytes => problems.push(format!("book/{path} differs")),
            Some(_) => {}
        }
    }
    for path in committed.keys().filter(|p| !fresh.contains_key(*p)) {
        problems.push(format!("book/{path} is no longer generated"));
    }
    assert!(
        problems.is_empty(),
        "the committed book is stale:\n  {}\nrefresh it with `cargo run --release -- build` and commit book/",
        problems.join("\n  ")
    );
}

#[test]
fn two_builds_are_byte_identical() {
    // The shared build is the first; this one, into another folder, the second.
    let tmp = tempfile::tempdir().unwrap();
    let b = tmp.path().join("b");
    let Bundled {
        book: built,
        tree: ta,
    } = bundled();
    build_into(&root().join("problems"), &b);
    let tb = read_tree(&b);
    assert!(ta.keys().any(|k| k.starts_with("html/")), "no site built");
    assert_eq!(ta.keys().collect::<Vec<_>>(), tb.keys().collect::<Vec<_>>());
    for (path, bytes) in ta {
        assert!(tb[path] == *bytes, "{path} differs between two builds");
    }
    // What is on disk is exactly what was assembled: nothing else, nothing missing.
    assert_eq!(*ta, built.files);
}

#[test]
fn every_bundled_problem_has_a_page() {
    let files = &bundled().tree;
    let summary = String::from_utf8(files["SUMMARY.md"].clone()).unwrap();
    let index = String::from_utf8(files["html/index.html"].clone()).unwrap();
    let mut n = 0;
    for (rel, _) in read_tree(&root().join("problems")) {
        let Some(stem) = rel.strip_suffix(".toml") else {
            continue;
        };
        if rel == "book.toml" {
            continue;
        }
        n += 1;
        assert!(
            files.contains_key(&format!("{stem}.md")),
            "no page for {rel}"
        );
        assert!(
            files.contains_key(&format!("html/{stem}.html")),
            "no HTML page for {rel}"
        );
        assert!(
            summary.contains(&format!("]({stem}.md)")),
            "{rel} not in SUMMARY.md"
        );
        assert!(
            index.contains(&format!("href=\"{stem}.html\"")),
            "{rel} not in the sidebar"
        );
    }
    assert!(n >= 7, "only {n} bundled problems found");
}

#[test]
fn failed_verification_fails_the_build_and_keeps_the_book() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    bundled().write_to(&out);
    let before = read_tree(&out);
    // A solver that reports a failed check for one problem, as a broken derivation would.
    let solver = |p: &kinematex::Problem| {
        if p.title().starts_with("SCARA robot: forward") {
            Err(SolveError::Verify(kinematex::verify::VerifyError::Exact {
                row: 0,
                col: 3,
            }))
        } else {
            kinematex::solve(p)
        }
    };
    let opts = BuildOptions {
        problems: &root().join("problems"),
        out: &out,
        templates: &Templates::builtin(),
        lang: Lang::En,
    };
    let err = build_with(&opts, &solver).expect_err("the build must fail");
    assert_eq!(err.exit_code(), 1, "{err}");
    let shown = err.to_string();
    assert!(
        shown.contains("exact check failed") && shown.contains("scara.toml"),
        "{shown}"
    );
    assert_eq!(read_tree(&out), before, "the previous book was changed");
    // The book and its lock file (which stays, see the guide, The book; the previous book is a
    // copy here, so whether the failed build took the lock is not the question): nothing else.
    let mut left = crate::common::names_in(tmp.path());
    left.retain(|name| name != ".book.lock");
    assert_eq!(left, ["book"], "temporary folders left behind");
}

#[test]
fn bad_problem_exits_2_and_keeps_the_book() {
    let problems = copy_problems();
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    let args = |o: &Path| {
        vec![
            "build".to_string(),
            "--problems".to_string(),
            problems.path().display().to_string(),
            "--out".to_string(),
            o.display().to_string(),
        ]
    };
    let run_build = |o: &Path| {
        let a = args(o);
        run(&a.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let first = run_build(&out);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let line = String::from_utf8_lossy(&first.stdout);
    let pages = read_tree(problems.path())
        .keys()
        .filter(|k| k.contains('/') && (k.ends_with(".toml") || k.ends_with(".md")))
        .count()
        + 2 // the introduction and the verification page
        // and the practice chapter's pages, generated (a set a topic, an answer a question)
        + std::fs::read_dir(out.join("practice"))
            .map_or(0, |rd| rd.flatten().filter(|e| e.path().extension().is_some_and(|x| x == "md")).count());
    assert!(
        line.contains(&format!(" {pages} pages")) && line.trim_end().ends_with(" s"),
        "{line}"
    );
    let before = read_tree(&out);

    let scara = std::fs::read_to_string(problems.path().join("dh/scara.toml")).unwrap();
    let bad = scara.replacen("alpha = \"180deg\"", "alpha = \"180\"", 1);
    assert_ne!(bad, scara);
    std::fs::write(problems.path().join("dh/zz-bad.toml"), &bad).unwrap();
    let second = run_build(&out);
    let err = String::from_utf8_lossy(&second.stderr);
    assert_eq!(second.status.code(), Some(2), "{err}");
    let line = 1 + bad[..bad.find("alpha = \"180\"").unwrap()]
        .matches('\n')
        .count();
    let at = format!("zz-bad.toml:{line}:10");
    assert!(err.contains(&at) && err.contains("180deg"), "{at}: {err}");
    assert!(err.contains("was left as it was"), "{err}");
    assert_eq!(read_tree(&out), before, "the previous book was changed");

    // A good build replaces the old book whole: a stray file does not survive.
    std::fs::remove_file(problems.path().join("dh/zz-bad.toml")).unwrap();
    std::fs::write(out.join("stray.md"), "old").unwrap();
    assert!(run_build(&out).status.success());
    assert_eq!(read_tree(&out), before);
}

#[test]
fn problem_text_is_escaped() {
    let problems = copy_problems();
    let evil = "<script>alert(1)</script>";
    let book = std::fs::read_to_string(problems.path().join("book.toml")).unwrap();
    let book = book
        .replace("title = \"DH notation\"", &format!("title = \"DH {evil}\""))
        .replacen("title = \"Robot", &format!("title = \"{evil} Robot"), 1);
    std::fs::write(problems.path().join("book.toml"), book).unwrap();
    let scara = std::fs::read_to_string(problems.path().join("dh/scara.toml")).unwrap();
    let scara = scara
        .replacen(
            "title = \"SCARA robot: forward kinematics\"",
            &format!("title = '{evil}'"),
            1,
        )
        .replacen(
            "statement = \"\"\"\n",
            "statement = \"\"\"\n<img src=x onerror=alert(2)> $x$ ",
            1,
        );
    std::fs::write(problems.path().join("dh/scara.toml"), &scara).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    let built = build_into(problems.path(), &out);
    let escaped = "&lt;script&gt;alert(1)&lt;/script&gt;";
    for (path, bytes) in &built.files {
        if !path.ends_with(".html") {
            continue;
        }
        // askama writes `&#60;`, pulldown-cmark `&lt;`: both are text, not markup.
        let html = String::from_utf8(bytes.clone())
            .unwrap()
            .replace("&#60;", "&lt;")
            .replace("&#62;", "&gt;");
        assert!(
            !html.contains("<script") && !html.contains("<img"),
            "{path}: raw HTML got through"
        );
        assert!(
            html.contains(&format!("<title>{escaped}"))
                || html.contains(&format!("— {escaped} Robot")),
            "{path}"
        );
        assert!(
            html.contains(&format!("DH {escaped}")),
            "{path}: chapter title"
        );
    }
    let page = String::from_utf8(built.files["html/dh/scara.html"].clone())
        .unwrap()
        .replace("&#60;", "&lt;")
        .replace("&#62;", "&gt;");
    assert!(
        page.contains(&format!("<title>{escaped} — {escaped} Robot")),
        "{page}"
    );
    assert!(page.contains(&format!("<h1>{escaped}</h1>")), "{page}");
    assert!(
        page.contains(&format!("aria-current=\"page\">{escaped}</a>")),
        "{page}"
    );
    assert!(
        page.contains("&lt;img src=x onerror=alert(2)&gt;"),
        "{page}"
    );
    let summary = String::from_utf8(built.files["SUMMARY.md"].clone()).unwrap();
    assert!(
        summary.contains("[\\<script\\>alert(1)\\</script\\>](dh/scara.md)"),
        "{summary}"
    );

    let o = run(&[
        "solve",
        problems.path().join("dh/scara.toml").to_str().unwrap(),
        "--format",
        "html",
    ]);
    let html = String::from_utf8_lossy(&o.stdout)
        .replace("&#60;", "&lt;")
        .replace("&#62;", "&gt;");
    assert!(
        o.status.success()
            && !html.contains("<script")
            && html.contains(&format!("<title>{escaped}</title>")),
        "{html}"
    );
}
