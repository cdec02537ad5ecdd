//! LaTeX that compiles: every bundled page's `solve --format latex --standalone` (problems and
//! lessons) and the whole book, `book/latex/book.tex`, go through pdflatex in a temporary folder;
//! and the book through LuaLaTeX, the engine it is printed with, as a PDF worth printing: no
//! line more than 20 pt too wide, no character printed as its code point or left out, the Hindi
//! in Devanagari.
//!
//! The pages that share a preamble (all the bundled ones) are compiled as one document a core,
//! each body in a group of its own from a new page, so that pdflatex loads its format twice
//! rather than a hundred times; a page whose body defines anything is compiled alone, and a
//! document that fails is compiled again page by page, each as its own file, to name the page.
//! The book's first pdflatex pass is run once, for both tests.
//!
//! Without pdflatex (LuaLaTeX) the test says so and is skipped; with the environment variable
//! `CI` set, a missing engine fails it (CI installs them: see `.ci/run`).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::book::read_tree;
use crate::common::{on_every_core, require_or_skip, root, run};

/// pdflatex, if installed.
pub(crate) fn pdflatex() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("pdflatex"))
        .find(|p| p.is_file())
}

/// LuaLaTeX with the Devanagari font the book is printed with, if installed.
pub(crate) fn lualatex() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    let exe = std::env::split_paths(&path)
        .map(|d| d.join("lualatex"))
        .find(|p| p.is_file())?;
    let font = Command::new("fc-list")
        .arg("Lohit Devanagari")
        .output()
        .is_ok_and(|o| !o.stdout.is_empty());
    let luaotfload = Command::new("kpsewhich")
        .arg("luaotfload.sty")
        .output()
        .is_ok_and(|o| o.status.success());
    (font && luaotfload).then_some(exe)
}

/// Compiles `name.tex` in `dir` once; the first error of the log on failure.
pub fn compile(exe: &Path, dir: &Path, name: &str) -> Result<(), String> {
    let out = Command::new(exe)
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            &format!("{name}.tex"),
        ])
        .current_dir(dir)
        .output()
        .expect("pdflatex runs");
    let log = std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap_or_default();
    if out.status.success() && dir.join(format!("{name}.pdf")).is_file() {
        // Only the Type 1 fonts of the distribution: no glyph made as a bitmap (a `.pk` font,
        // the sign of a font encoding or symbol outside the preamble's fonts).
        return match log.lines().find(|l| l.contains("pk>")) {
            Some(l) => Err(format!("{name}.tex needed a bitmap font: {l}")),
            None => Ok(()),
        };
    }
    // pdflatex's error lines start with `!`; the lines after name the place.
    let first: Vec<&str> = log
        .lines()
        .skip_while(|l| !l.starts_with('!'))
        .take(6)
        .collect();
    Err(format!("{name}.tex: {}", first.join("\n    ")))
}

/// The bundled pages: every problem file and every lesson in the book's chapter folders.
fn bundled_pages() -> Vec<String> {
    let mut pages: Vec<String> = read_tree(&root().join("problems"))
        .into_keys()
        .filter(|rel| rel.contains('/'))
        .filter(|rel| rel.ends_with(".toml") || rel.ends_with(".md"))
        .map(|rel| format!("problems/{rel}"))
        .collect();
    pages.sort();
    pages
}

/// A page's `solve --format latex --standalone`: its preamble (to `\begin{document}`) and its
/// body (to `\end{document}`).
struct Standalone {
    page: String,
    tex: String,
    body_at: usize,
    body_end: usize,
}

impl Standalone {
    fn of(page: &str) -> Standalone {
        let o = run(&["solve", "--format", "latex", "--standalone", page]);
        let tex = String::from_utf8(o.stdout).expect("UTF-8");
        let begin = "\\begin{document}";
        let (at, end) = (tex.find(begin), tex.rfind("\\end{document}"));
        assert!(
            tex.starts_with("\\documentclass")
                && at.is_some()
                && end.is_some_and(|e| tex[e..].trim_end() == "\\end{document}"),
            "{page}: not a whole document (status {:?}): {}",
            o.status.code(),
            String::from_utf8_lossy(&o.stderr)
        );
        Standalone {
            page: page.to_string(),
            body_at: at.unwrap() + begin.len(),
            body_end: end.unwrap(),
            tex,
        }
    }

    fn preamble(&self) -> &str {
        &self.tex[..self.body_at]
    }

    fn body(&self) -> &str {
        &self.tex[self.body_at..self.body_end]
    }

    /// Whether the body defines or sets anything a group would not keep to itself (or that
    /// another page could use): such a page is compiled alone.
    fn defines(&self) -> bool {
        let body = self.body();
        [
            "\\def",
            "\\gdef",
            "\\edef",
            "\\xdef",
            "\\let",
            "\\global",
            "\\new",
            "\\renew",
            "\\provide",
            "\\DeclareRobustCommand",
            "\\setcounter",
            "\\addtocounter",
            "\\stepcounter",
            "\\catcode",
            "\\makeat",
            "\\usepackage",
            "\\begin{document}",
        ]
        .iter()
        .any(|d| body.contains(d))
    }
}

/// Compiles the pages, which share one preamble, in `dir` as one document named `name`: each
/// body in a group of its own, from a new page. Where that fails, each page is compiled alone,
/// as its file is, to name the pages that fail. What pdflatex said of each failing page.
fn compile_together(exe: &Path, dir: &Path, name: &str, pages: &[&Standalone]) -> Vec<String> {
    let mut tex = pages[0].preamble().to_string();
    for p in pages {
        assert_eq!(p.preamble(), pages[0].preamble(), "{}", p.page);
        tex.push_str(&format!(
            "\n% {}\n\\begingroup{}\\endgroup\n\\clearpage\n",
            p.page,
            p.body()
        ));
    }
    tex.push_str("\\end{document}\n");
    std::fs::write(dir.join(format!("{name}.tex")), tex).unwrap();
    if compile(exe, dir, name).is_ok() {
        return Vec::new();
    }
    (pages.iter().enumerate())
        .filter_map(|(k, p)| {
            let alone = format!("{name}-{k:02}");
            std::fs::write(dir.join(format!("{alone}.tex")), &p.tex).unwrap();
            let failed = compile(exe, dir, &alone).err();
            failed.map(|e| format!("{} ({e})", p.page))
        })
        .collect()
}

/// What the first pdflatex pass on `book/latex/book.tex` wrote for the next: its `.aux` and its
/// `.toc` (the contents the next pass prints).
struct FirstPass {
    aux: Vec<u8>,
    toc: Vec<u8>,
}

/// The first pdflatex pass on the book, run once for the tests that need it (in a folder of its
/// own, removed after), or what pdflatex said.
fn first_book_pass(exe: &Path) -> Result<&'static FirstPass, String> {
    static PASS: std::sync::OnceLock<Result<FirstPass, String>> = std::sync::OnceLock::new();
    let pass = PASS.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let book = std::fs::read(root().join("book/latex/book.tex")).expect("book/latex/book.tex");
        std::fs::write(dir.path().join("book.tex"), book).unwrap();
        compile(exe, dir.path(), "book")?;
        let read =
            |f: &str| std::fs::read(dir.path().join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        Ok(FirstPass {
            aux: read("book.aux"),
            toc: read("book.toc"),
        })
    });
    pass.as_ref().map_err(String::clone)
}

/// The book in `to`, with what its first pass wrote, for the next pass there.
fn after_first_pass(first: &FirstPass, to: &Path) {
    let book = std::fs::read(root().join("book/latex/book.tex")).expect("book/latex/book.tex");
    std::fs::write(to.join("book.tex"), book).unwrap();
    std::fs::write(to.join("book.aux"), &first.aux).unwrap();
    std::fs::write(to.join("book.toc"), &first.toc).unwrap();
}

#[test]
fn every_page_and_the_book_compile_with_pdflatex() {
    let Some(exe) = pdflatex() else {
        require_or_skip(
            "pdflatex",
            "every page's LaTeX and book/latex/book.tex were not compiled",
        );
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let pages = bundled_pages();
    assert!(pages.len() > 50, "only {} bundled pages", pages.len());
    // Each page's standalone LaTeX, on every core.
    let made = on_every_core(&pages, |page| Standalone::of(page));
    // The pages of one preamble (the bundled pages have one) compile as one document a core:
    // pdflatex loads its format once a document, a good half of its time on a page, where
    // each page alone would load it a hundred times. A body that defines nothing and compiles
    // among the others, in a group of its own, compiles alone after the same preamble; a page
    // whose body defines anything is compiled alone.
    let mut by_preamble: std::collections::BTreeMap<&str, Vec<&Standalone>> = Default::default();
    let mut batches: Vec<Vec<&Standalone>> = Vec::new();
    for s in &made {
        if s.defines() {
            batches.push(vec![s]);
        } else {
            by_preamble.entry(s.preamble()).or_default().push(s);
        }
    }
    let alone = batches.len();
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get());
    for same in by_preamble.values() {
        let size = same.len().div_ceil(workers);
        batches.extend(same.chunks(size).map(<[&Standalone]>::to_vec));
    }
    eprintln!(
        "{} pages: {} alone, the rest in {} documents",
        pages.len(),
        alone,
        batches.len() - alone
    );
    let numbered: Vec<(usize, &Vec<&Standalone>)> = batches.iter().enumerate().collect();
    let mut failed: Vec<String> = on_every_core(&numbered, |(b, batch)| {
        compile_together(&exe, tmp.path(), &format!("pages-{b}"), batch)
    })
    .concat();
    let lessons = pages.iter().filter(|p| p.ends_with(".md")).count();
    let problems = pages.len() - lessons;
    assert!(
        lessons > 10 && problems > 30,
        "{lessons} lessons, {problems} problems"
    );

    // The whole book, twice: the second run writes the table of contents the first collected.
    match first_book_pass(&exe) {
        Err(e) => failed.push(format!("book/latex/book.tex, pass 1 ({e})")),
        Ok(first) => {
            after_first_pass(first, tmp.path());
            if let Err(e) = compile(&exe, tmp.path(), "book") {
                failed.push(format!("book/latex/book.tex, pass 2 ({e})"));
            }
        }
    }
    assert!(
        failed.is_empty(),
        "pdflatex failed on:\n{}",
        failed.join("\n")
    );
    let toc = std::fs::read_to_string(tmp.path().join("book.toc")).expect("a table of contents");
    let entries = toc.matches("\\contentsline {section}").count();
    assert!(
        entries >= problems + lessons,
        "the table of contents lists {entries} pages, the book has {}",
        problems + lessons
    );
    let log = std::fs::read_to_string(tmp.path().join("book.log")).unwrap();
    assert!(
        !log.contains("There were undefined references") && !log.contains("Rerun to get"),
        "the book's cross-references did not settle"
    );
}

/// The lines of a log more than 20 pt too wide: how wide, and where.
fn overfull(log: &str) -> Vec<(f64, String)> {
    (log.lines())
        .filter_map(|l| {
            let rest = l.strip_prefix("Overfull \\hbox (")?;
            let (pt, place) = rest.split_once("pt too wide)")?;
            Some((pt.parse::<f64>().ok()?, place.trim().to_string()))
        })
        .filter(|(pt, _)| *pt > 20.0)
        .collect()
}

/// The book as LuaLaTeX prints it: it compiles (once, with the contents a first pass
/// collected), no box is more than
/// 20 pt too wide, no character is missing from the fonts or printed as its code point
/// (`[U+…]`), no Hindi as the note pdflatex prints, and the notes' Devanagari is in the PDF's
/// text as the book writes it.
#[test]
fn the_book_prints_with_lualatex() {
    let Some(exe) = lualatex() else {
        require_or_skip("LuaLaTeX", "book/latex/book.tex was not printed");
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let book = std::fs::read_to_string(root().join("book/latex/book.tex")).expect("the book");
    // The table of contents a first pass collects, from pdflatex (a quarter of LuaLaTeX's
    // time, and the pdflatex test's first pass too), so that one pass of LuaLaTeX prints the
    // whole book, its contents too; without pdflatex, LuaLaTeX runs twice.
    let first = match pdflatex() {
        Some(pdf) => first_book_pass(&pdf).map(|first| after_first_pass(first, tmp.path())),
        None => {
            std::fs::write(tmp.path().join("book.tex"), &book).unwrap();
            compile(&exe, tmp.path(), "book")
        }
    };
    if let Err(e) = first {
        panic!("the first pass failed on book/latex/book.tex: {e}");
    }
    let toc = std::fs::read_to_string(tmp.path().join("book.toc")).expect("the contents");
    assert!(toc.contains("\\contentsline"), "no contents collected");
    if let Err(e) = compile(&exe, tmp.path(), "book") {
        panic!("LuaLaTeX failed on book/latex/book.tex: {e}");
    }
    let log = std::fs::read_to_string(tmp.path().join("book.log")).unwrap();
    let wide = overfull(&log);
    assert!(
        wide.is_empty(),
        "{} boxes more than 20 pt too wide, the widest {:?}",
        wide.len(),
        wide.iter().max_by(|a, b| a.0.total_cmp(&b.0))
    );
    let missing: Vec<&str> = log
        .lines()
        .filter(|l| l.starts_with("Missing character"))
        .collect();
    assert!(missing.is_empty(), "{}", missing.join("\n"));
    let pdf = tmp.path().join("book.pdf");
    let o = Command::new("pdftotext")
        .arg(&pdf)
        .arg("-")
        .output()
        .expect("pdftotext runs (CI installs poppler-utils)");
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    for shown in ["[U+", "[Hindi]"] {
        let at = text
            .find(shown)
            .map(|i| &text[i.saturating_sub(80)..(i + 40).min(text.len())]);
        assert!(at.is_none(), "the PDF prints {shown}: {at:?}");
    }
    // Every run of Devanagari the book writes (`\hindi{…}`), each word in the PDF's text.
    let runs: Vec<&str> = (book.split("\\hindi{").skip(1))
        .filter_map(|r| r.split_once('}').map(|(run, _)| run))
        .collect();
    assert!(
        runs.len() > 20,
        "only {} Hindi runs in the book",
        runs.len()
    );
    let words: std::collections::BTreeSet<&str> = runs.iter().flat_map(|r| r.split(' ')).collect();
    // pdftotext puts a space inside a word after some shaped clusters (`फ्रे म` for फ्रेम): a
    // space between two Devanagari letters is no word break there.
    let deva = |c: char| ('\u{900}'..='\u{97f}').contains(&c);
    let chars: Vec<char> = text.chars().collect();
    let squeezed: String = (0..chars.len())
        .filter(|&i| {
            !(chars[i] == ' '
                && i > 0
                && deva(chars[i - 1])
                && chars.get(i + 1).is_some_and(|&c| deva(c)))
        })
        .map(|i| chars[i])
        .collect();
    let absent: Vec<&&str> = words.iter().filter(|w| !squeezed.contains(**w)).collect();
    assert!(
        absent.is_empty(),
        "Devanagari not in the PDF's text: {absent:?}"
    );
}

#[test]
fn standalone_is_for_latex_and_a_fragment_is_no_document() {
    let o = run(&[
        "solve",
        "--format",
        "markdown",
        "--standalone",
        "problems/dh/scara.toml",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("--format latex"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    for page in [
        "problems/dh/scara.toml",
        "problems/matrices/00-the-row-by-column-rule.md",
        "problems/reference/02-glossary.md",
    ] {
        let o = run(&["solve", "--format", "latex", page]);
        assert!(o.status.success(), "{page}");
        let tex = String::from_utf8(o.stdout).unwrap();
        assert!(
            tex.starts_with("% ") || tex.starts_with("\\section*"),
            "{page}: {tex}"
        );
        assert!(!tex.contains("\\documentclass") && !tex.contains("\\begin{document}"));
        // Nothing pdflatex cannot read is left: the prose's Unicode is written as LaTeX
        // (Devanagari only inside \hindi{…}, which prints a note).
        let mut pieces = tex.split("\\hindi{");
        let mut outside: String = pieces.next().unwrap_or("").to_string();
        for p in pieces {
            outside.push_str(p.split_once('}').map_or("", |(_, rest)| rest));
        }
        let readable = |c: char| c.is_ascii() || "–—‘’“”".contains(c) || ('À'..='ÿ').contains(&c);
        let bad: String = outside.chars().filter(|&c| !readable(c)).collect();
        assert!(bad.is_empty(), "{page}: characters left as they are: {bad}");
    }
}
