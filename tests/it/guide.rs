//! The guide: `guide/` is a book that kinematex builds (into the committed `guide-book/`), so
//! its problem files are solved and its lesson blocks proven by the build. What a build does
//! not run is run here: every `console` block of the guide and of the README is run again and
//! must print what the page says, every `toml` block is a whole file that is run or is the file
//! it names, and every kind of the registry has a page whose example is its schema's example.
//!
//! The blocks a page may hold (any other fenced block fails the test):
//! - ```` ```kinematex ````: a lesson block, derived and proven by the build (not in the README,
//!   which is not built);
//! - ```` ```toml ```` whose first line is `# PATH`: with a `/` in PATH, the file of the
//!   repository at PATH, and the rest of the block must be its text; without one, a file of the
//!   page (`# bad-angle.toml`), the whole block, written beside the page's commands (each such
//!   file must be run by one of them); ```` ```markdown ```` likewise, its first line
//!   `<!-- NAME.md -->` (a lesson of the page);
//! - ```` ```sh ````: commands of other tools (`cargo`, the fuzz script), not run here (a
//!   kinematex command belongs in a console block, with what it prints);
//! - ```` ```console ````: `$ kinematex ARGS` lines, each followed by what it prints (standard
//!   output and standard error as a terminal interleaves them). A line `...` stands for any
//!   lines, `[..]` in a line for any text. A command that exits with another status than 0 is
//!   followed by `$ echo $?` and the status. Commands run in a scratch folder that holds the
//!   page's files and the repository's `guide/` and `problems/` (linked), so a reader can run
//!   them from a clone.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use pulldown_cmark::{CodeBlockKind, Event, Parser, Tag, TagEnd};

use crate::book::{build_into, read_tree};
use crate::common::root;

/// The guide's sources, beside `problems/`.
const GUIDE: &str = "guide";
/// The built guide, committed beside `book/`.
const GUIDE_BOOK: &str = "guide-book";
/// The command that rebuilds the committed guide.
const REBUILD: &str = "cargo run --release -- build --problems guide --out guide-book";

/// A fenced block of a page: its info string's first word, its text, the line it starts on.
#[derive(Debug)]
struct Block {
    info: String,
    text: String,
    line: usize,
}

/// The fenced blocks of a Markdown text, in order.
fn blocks(text: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut open: Option<Block> = None;
    let options = pulldown_cmark::Options::ENABLE_MATH | pulldown_cmark::Options::ENABLE_TABLES;
    for (event, range) in Parser::new_ext(text, options).into_offset_iter() {
        match event {
            Event::Start(Tag::CodeBlock(kind)) => {
                let info = match kind {
                    CodeBlockKind::Fenced(i) => i.split_whitespace().next().unwrap_or("").into(),
                    CodeBlockKind::Indented => "(indented)".into(),
                };
                let line = text[..range.start].matches('\n').count() + 1;
                open = Some(Block {
                    info,
                    text: String::new(),
                    line,
                });
            }
            Event::Text(t) => {
                if let Some(b) = &mut open {
                    b.text.push_str(&t);
                }
            }
            Event::End(TagEnd::CodeBlock) => out.extend(open.take()),
            _ => {}
        }
    }
    out
}

/// The pages whose examples are checked: the README and every Markdown file of the guide, as
/// (path from the crate root, text).
fn pages() -> Vec<(String, String)> {
    let mut out = vec![(
        "README.md".to_string(),
        std::fs::read_to_string(root().join("README.md")).expect("the README"),
    )];
    for (rel, bytes) in read_tree(&root().join(GUIDE)) {
        if rel.ends_with(".md") {
            let text = String::from_utf8(bytes).expect("UTF-8");
            out.push((format!("{GUIDE}/{rel}"), text));
        }
    }
    out
}

/// Whether an expected line matches an actual one: `[..]` stands for any text.
fn line_matches(expected: &str, actual: &str) -> bool {
    let parts: Vec<&str> = expected.split("[..]").collect();
    if parts.len() == 1 {
        return expected == actual;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !actual.starts_with(first) || actual.len() < first.len() + last.len() {
        return false;
    }
    let mut rest = &actual[first.len()..];
    for part in &parts[1..parts.len() - 1] {
        match rest.find(part) {
            Some(at) => rest = &rest[at + part.len()..],
            None => return false,
        }
    }
    rest.ends_with(last)
}

/// Whether expected lines match actual ones: a line `...` stands for any lines (none too).
fn lines_match(expected: &[&str], actual: &[&str]) -> bool {
    match expected.split_first() {
        None => actual.is_empty(),
        Some((&"...", rest)) => (0..=actual.len()).any(|k| lines_match(rest, &actual[k..])),
        Some((e, rest)) => actual
            .split_first()
            .is_some_and(|(a, more)| line_matches(e, a) && lines_match(rest, more)),
    }
}

/// Runs the kinematex binary in `dir`; what it prints (both streams, interleaved as a
/// terminal shows them) and its status.
fn run_in(dir: &Path, args: &[&str]) -> (String, i32) {
    let log = dir.join(".output");
    let file = std::fs::File::create(&log).expect("a log file");
    let status = Command::new(env!("CARGO_BIN_EXE_kinematex"))
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(file.try_clone().expect("a second handle"))
        .stderr(file)
        .status()
        .expect("the binary runs");
    let text = std::fs::read_to_string(&log).expect("UTF-8 output");
    std::fs::remove_file(&log).expect("removed");
    (text, status.code().unwrap_or(-1))
}

/// A scratch folder for a page's commands: its files, and the repository's `guide/` and
/// `problems/` linked in.
fn scratch(files: &BTreeMap<String, String>) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary folder");
    for name in [GUIDE, "problems"] {
        std::os::unix::fs::symlink(root().join(name), dir.path().join(name)).expect("linked");
    }
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).expect("written");
    }
    dir
}

/// Checks one page's blocks; each failure is pushed as `file:line: what`.
fn check_page(file: &str, text: &str, failures: &mut Vec<String>) {
    let blocks = blocks(text);
    let mut files = BTreeMap::new();
    for b in &blocks {
        let at = format!("{file}:{}", b.line);
        match b.info.as_str() {
            "kinematex" if file != "README.md" => {}
            "console" => {}
            "sh" => {
                if let Some(l) = b.text.lines().find(|l| l.trim_start().starts_with("kinematex")) {
                    failures.push(format!(
                        "{at}: `{l}` runs kinematex: show it in a console block, with its output"
                    ));
                }
            }
            "toml" | "markdown" => {
                let (first, rest) = b.text.split_once('\n').unwrap_or((&b.text, ""));
                let name = if b.info == "toml" {
                    first.strip_prefix("# ")
                } else {
                    first.strip_prefix("<!-- ").and_then(|f| f.strip_suffix(" -->"))
                };
                let Some(name) = name.map(str::trim) else {
                    failures.push(format!(
                        "{at}: a {} block starts with its file's name (`# FILE`, `<!-- FILE -->`)",
                        b.info
                    ));
                    continue;
                };
                if name.contains('/') {
                    match std::fs::read_to_string(root().join(name)) {
                        Ok(t) if t == rest => {}
                        Ok(_) => failures.push(format!("{at}: the block is not the text of {name}")),
                        Err(e) => failures.push(format!("{at}: {name}: {e}")),
                    }
                } else if name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
                    && !name.starts_with('.')
                {
                    // The whole block, its name line too, so that lines are counted as shown.
                    if files.insert(name.to_string(), b.text.clone()).is_some() {
                        failures.push(format!("{at}: a second file named {name}"));
                    }
                } else {
                    failures.push(format!("{at}: `{name}` is not a plain file name"));
                }
            }
            other => failures.push(format!(
                "{at}: a `{other}` block is not checked (the guide's blocks are kinematex, console, toml, markdown and sh)"
            )),
        }
    }
    let dir = scratch(&files);
    let mut used: Vec<String> = Vec::new();
    for b in blocks.iter().filter(|b| b.info == "console") {
        // (the command's line, its arguments, the lines it is expected to print)
        let mut commands: Vec<(usize, String, Vec<&str>)> = Vec::new();
        for (k, line) in b.text.lines().enumerate() {
            let here = b.line + 1 + k;
            if let Some(cmd) = line.strip_prefix("$ ") {
                commands.push((here, cmd.to_string(), Vec::new()));
            } else if let Some((_, _, expected)) = commands.last_mut() {
                expected.push(line);
            } else {
                failures.push(format!("{file}:{here}: output before a command"));
            }
        }
        let mut last: Option<(usize, i32)> = None;
        for (line, cmd, expected) in &commands {
            let at = format!("{file}:{line}");
            let expected: Vec<&str> = expected.iter().map(|l| l.trim_end()).collect();
            if cmd == "echo $?" {
                match last.take() {
                    Some((_, status)) if expected == [status.to_string()] => {}
                    Some((_, status)) => {
                        failures.push(format!("{at}: the status is {status}, not {expected:?}"));
                    }
                    None => failures.push(format!("{at}: `echo $?` follows no command")),
                }
                continue;
            }
            if let Some((l, status)) = last.take()
                && status != 0
            {
                failures.push(format!(
                    "{file}:{l}: exits with {status}; say so with `$ echo $?`"
                ));
            }
            let Some(args) = cmd.strip_prefix("kinematex ") else {
                failures.push(format!("{at}: `{cmd}` is not a kinematex command"));
                continue;
            };
            if args.contains(['|', '>', '<', ';', '&', '"', '\'', '`', '$']) {
                failures.push(format!(
                    "{at}: a command is run as its words, without a shell"
                ));
                continue;
            }
            let args: Vec<&str> = args.split_whitespace().collect();
            used.extend(
                args.iter()
                    .filter(|a| files.contains_key(**a))
                    .map(|a| a.to_string()),
            );
            let (output, status) = run_in(dir.path(), &args);
            let actual: Vec<&str> = output.lines().map(str::trim_end).collect();
            if !lines_match(&expected, &actual) {
                failures.push(format!(
                    "{at}: `{cmd}` printed\n{output}\ninstead of\n{}\n",
                    expected.join("\n")
                ));
            }
            last = Some((*line, status));
        }
        if let Some((l, status)) = last
            && status != 0
        {
            failures.push(format!(
                "{file}:{l}: exits with {status}; say so with `$ echo $?`"
            ));
        }
    }
    for name in files.keys().filter(|n| !used.contains(n)) {
        failures.push(format!(
            "{file}: the file {name} is shown but no command runs it"
        ));
    }
}

#[test]
fn every_example_of_the_guide_and_the_readme_runs() {
    let mut failures = Vec::new();
    let pages = pages();
    assert!(pages.len() > 10, "the guide's pages are read");
    for (file, text) in &pages {
        check_page(file, text, &mut failures);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_checker_matches_lines_and_wildcards() {
    // (expected, actual, matches)
    let cases: &[(&[&str], &[&str], bool)] = &[
        (&["a", "b"], &["a", "b"], true),
        (&["a", "b"], &["a", "c"], false),
        (&["a", "..."], &["a", "b", "c"], true),
        (&["...", "c"], &["a", "b", "c"], true),
        (&["a", "...", "c"], &["a", "c"], true),
        (&["a", "...", "d"], &["a", "b", "c"], false),
        (
            &["built [..] in [..] s"],
            &["built guide: 3 pages, in 0.12 s"],
            true,
        ),
        (&["built [..] in [..] s"], &["built guide: 3 pages"], false),
        (&["[..]x"], &["x"], true),
        (&["a"], &[], false),
        (&[], &["a"], false),
    ];
    for (expected, actual, want) in cases {
        assert_eq!(
            lines_match(expected, actual),
            *want,
            "{expected:?} {actual:?}"
        );
    }
    let text = "# T\n\n```console\n$ kinematex --version\n```\n\n```rust\nfn f() {}\n```\n";
    let found = blocks(text);
    assert_eq!(found.len(), 2);
    assert_eq!((found[0].info.as_str(), found[0].line), ("console", 3));
    let mut failures = Vec::new();
    check_page("x.md", text, &mut failures);
    assert_eq!(failures.len(), 2, "{failures:?}");
    assert!(failures[0].contains("`rust` block"), "{failures:?}");
    assert!(failures[1].contains("printed"), "{failures:?}");
}

/// The kinds of the registry, as the `kind` key's choices name them.
fn registered_kinds() -> Vec<String> {
    let d = kinematex::parse("k.toml", "title = \"k\"\nkind = \"none\"\n").unwrap_err();
    let expected = d.expected.expect("the choices");
    let list = expected.strip_prefix("one of: ").expect("a list of kinds");
    list.split(", ").map(str::to_string).collect()
}

#[test]
fn every_kind_has_a_guide_page_whose_example_is_its_schema() {
    let kinds = registered_kinds();
    assert!(kinds.len() >= 8, "{kinds:?}");
    let pages = pages();
    let mut failures = Vec::new();
    for kind in &kinds {
        // The schema's example: the file the kind's module doc includes.
        let module = root().join(format!("src/kinds/{}/mod.rs", kind.replace('-', "_")));
        let doc = std::fs::read_to_string(&module).unwrap_or_default();
        let needle = "include_str!(\"../../../";
        let Some(at) = doc.find(needle) else {
            failures.push(format!(
                "{kind}: {} does not include its example from the guide (#![doc = include_str!(\"../../../guide/…\")])",
                module.display()
            ));
            continue;
        };
        let rel = &doc[at + needle.len()..];
        let rel = &rel[..rel.find('"').expect("a closing quote")];
        if !rel.starts_with(&format!("{GUIDE}/")) {
            failures.push(format!(
                "{kind}: the example {rel} is not a file of the guide"
            ));
            continue;
        }
        // It is a problem of its kind, and it solves.
        let problem = match kinematex::load(&root().join(rel)) {
            Ok(p) => p,
            Err(d) => {
                failures.push(format!("{kind}: {d}"));
                continue;
            }
        };
        if problem.kind() != kind {
            failures.push(format!("{kind}: {rel} is a {} problem", problem.kind()));
        }
        match kinematex::solve(&problem) {
            Ok(s) if matches!(s.outcome, kinematex::Outcome::Verified) => {}
            Ok(_) => failures.push(format!("{kind}: {rel} is not verified")),
            Err(e) => failures.push(format!("{kind}: {rel}: {e}")),
        }
        // The built guide has its page, and a page of the guide shows its text.
        let page = format!(
            "{GUIDE_BOOK}/{}",
            rel[GUIDE.len() + 1..].replace(".toml", ".md")
        );
        if !root().join(&page).is_file() {
            failures.push(format!(
                "{kind}: no page {page} (rebuild the guide: `{REBUILD}`)"
            ));
        }
        let shown = pages.iter().any(|(_, text)| {
            blocks(text)
                .iter()
                .any(|b| b.info == "toml" && b.text.starts_with(&format!("# {rel}\n")))
        });
        if !shown {
            failures.push(format!(
                "{kind}: no page of the guide shows {rel} (a toml block `# {rel}`)"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The Markdown part of a built book (the site in `html/` is not committed).
fn markdown_part(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    read_tree(dir)
        .into_iter()
        .filter(|(k, _)| !k.starts_with("html/"))
        .collect()
}

#[test]
fn committed_guide_is_up_to_date() {
    let tmp = tempfile::tempdir().unwrap();
    let out: PathBuf = tmp.path().join(GUIDE_BOOK);
    build_into(&root().join(GUIDE), &out);
    let fresh = markdown_part(&out);
    let committed = markdown_part(&root().join(GUIDE_BOOK));
    let mut stale = Vec::new();
    for (path, bytes) in &fresh {
        match committed.get(path) {
            None => stale.push(format!("{GUIDE_BOOK}/{path} is missing")),
            Some(old) if old != bytes => stale.push(format!("{GUIDE_BOOK}/{path} differs")),
            Some(_) => {}
        }
    }
    for path in committed.keys().filter(|p| !fresh.contains_key(*p)) {
        stale.push(format!("{GUIDE_BOOK}/{path} is no longer generated"));
    }
    assert!(
        stale.is_empty(),
        "the committed guide is stale:\n  {}\nrefresh it with `{REBUILD}` and commit {GUIDE_BOOK}/",
        stale.join("\n  ")
    );
}

/// The relative links of a Markdown text (no scheme, no bare anchor), without their anchors.
fn relative_links(text: &str) -> Vec<String> {
    Parser::new(text)
        .filter_map(|e| match e {
            Event::Start(Tag::Link { dest_url, .. } | Tag::Image { dest_url, .. }) => {
                Some(dest_url.to_string())
            }
            _ => None,
        })
        .filter(|u| !u.contains(':') && !u.starts_with('#'))
        .map(|u| u.split('#').next().unwrap_or("").to_string())
        .collect()
}

#[test]
fn the_readme_and_the_built_guide_link_to_what_exists() {
    let mut broken = Vec::new();
    let readme = std::fs::read_to_string(root().join("README.md")).expect("the README");
    let mut pages = vec![(root().join("README.md"), readme)];
    for (rel, bytes) in read_tree(&root().join(GUIDE_BOOK)) {
        if rel.ends_with(".md") {
            let text = String::from_utf8(bytes).expect("UTF-8");
            pages.push((root().join(GUIDE_BOOK).join(rel), text));
        }
    }
    assert!(pages.len() > 10, "the built guide's pages are read");
    for (page, text) in &pages {
        let dir = page.parent().expect("a folder");
        for link in relative_links(text) {
            if !dir.join(&link).exists() {
                broken.push(format!("{}: {link}", page.display()));
            }
        }
    }
    assert!(
        broken.is_empty(),
        "links to nothing:\n{}",
        broken.join("\n")
    );
}

/// Open: the LaTeX writer's code blocks (`src/render/latex.rs`) do not compile yet when they
/// hold an empty line (a `\\` with no line to end), a line that starts with `[` (read as the
/// optional argument of the `\\` before it), or ASCII signs such as `$`, `{`, `~` (set in
/// `\ttfamily` from TS1 and OMS fonts, which pdflatex makes as bitmaps). The bundled book has no
/// code blocks; the guide has many. Run with `cargo test -- --ignored` once they are fixed.
#[test]
#[ignore = "the LaTeX writer's code blocks do not compile yet"]
fn the_guide_as_one_latex_document_compiles() {
    use crate::latex_compiles::{compile, pdflatex};
    let Some(exe) = pdflatex() else {
        crate::common::require_or_skip("pdflatex", "the guide's LaTeX book was not compiled");
        return;
    };
    let dir = tempfile::tempdir().expect("a temporary folder");
    let tex = std::fs::read(root().join(GUIDE_BOOK).join("latex/book.tex")).expect("the book");
    std::fs::write(dir.path().join("book.tex"), tex).expect("written");
    if let Err(e) = compile(&exe, dir.path(), "book") {
        panic!("{GUIDE_BOOK}/latex/book.tex does not compile: {e}");
    }
}
