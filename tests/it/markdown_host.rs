//! Markdown a code host renders: the book's pages keep the rule of the guide ("Math on a code
//! host"). A code host's Markdown reads a backslash before ASCII punctuation as an escape before
//! its math renderer sees the formula, so inline math holds no `\\`, `\{`, `\,`, `\;` (nor any
//! other backslash before punctuation), and display math has one matrix row a line.
//!
//! The scan runs over the committed book (the files in the repository) and over a fresh build.

use std::path::Path;

use pulldown_cmark::{Event, Options, Parser};

use crate::book::{bundled, read_tree};
use crate::common::root;

/// The environments whose rows end in `\\`.
const ROWS: [&str; 7] = [
    "bmatrix", "pmatrix", "vmatrix", "matrix", "aligned", "cases", "gathered",
];

/// Every break of the rule in one Markdown page, as `file:line: what`.
fn scan(file: &str, md: &str) -> Vec<String> {
    let line_of = |offset: usize| md[..offset].matches('\n').count() + 1;
    let mut found = Vec::new();
    let opts = Options::ENABLE_MATH | Options::ENABLE_TABLES;
    for (event, range) in Parser::new_ext(md, opts).into_offset_iter() {
        match event {
            Event::InlineMath(tex) => {
                if let Some(bad) = escaped_punctuation(&tex) {
                    found.push(format!(
                        "{file}:{}: inline math holds `{bad}`, which the host's Markdown reads as an escape: ${tex}$",
                        line_of(range.start)
                    ));
                }
            }
            Event::DisplayMath(tex) => {
                // The formula's own lines: the text between the `$$` delimiters.
                let start = range.start + md[range.start..].find("$$").unwrap_or(0) + 2;
                let first_line = line_of(start);
                for problem in row_layout(&tex) {
                    let (k, what) = problem;
                    found.push(format!("{file}:{}: display math: {what}", first_line + k));
                }
            }
            _ => {}
        }
    }
    found
}

/// The first backslash followed by ASCII punctuation in inline math, e.g. `\{` or `\\`.
fn escaped_punctuation(tex: &str) -> Option<String> {
    let mut chars = tex.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\\' {
            match chars.next() {
                Some(p) if p.is_ascii_punctuation() => return Some(format!("\\{p}")),
                _ => {}
            }
        }
    }
    None
}

/// Where display math breaks the one-row-a-line layout: (line within the formula, what).
fn row_layout(tex: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (k, line) in tex.split('\n').enumerate() {
        let mut rest = line;
        while let Some(at) = rest.find("\\\\") {
            let after = &rest[at + 2..];
            if !after.trim().is_empty() {
                out.push((
                    k,
                    format!("a row ends mid-line (`\\\\` before `{}`)", short(after)),
                ));
                break;
            }
            rest = after;
        }
        for env in ROWS {
            let begin = format!("\\begin{{{env}}}");
            for (at, _) in line.match_indices(&begin) {
                if !line[at + begin.len()..].trim().is_empty() {
                    out.push((k, format!("`{begin}` does not end its line")));
                }
            }
            let end = format!("\\end{{{env}}}");
            for (at, _) in line.match_indices(&end) {
                if !line[..at].trim().is_empty() {
                    out.push((k, format!("`{end}` does not begin its line")));
                }
            }
        }
    }
    out
}

fn short(s: &str) -> String {
    s.trim().chars().take(24).collect()
}

/// Every break of the rule in the `*.md` files under `dir`.
fn scan_tree(dir: &Path) -> (usize, Vec<String>) {
    let mut pages = 0;
    let mut found = Vec::new();
    for (rel, bytes) in read_tree(dir) {
        if !rel.ends_with(".md") || rel.starts_with("html/") {
            continue;
        }
        pages += 1;
        let md = String::from_utf8(bytes).unwrap_or_else(|e| panic!("{rel}: {e}"));
        found.extend(scan(&format!("book/{rel}"), &md));
    }
    (pages, found)
}

fn assert_clean(what: &str, (pages, found): (usize, Vec<String>)) {
    assert!(pages > 40, "{what}: only {pages} Markdown pages found");
    assert!(
        found.is_empty(),
        "{what}: {} places break the Markdown rule:\n{}",
        found.len(),
        found.join("\n")
    );
}

#[test]
fn the_committed_book_renders_on_a_code_host() {
    assert_clean("the committed book", scan_tree(&root().join("book")));
}

#[test]
fn a_fresh_build_renders_on_a_code_host() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    bundled().write_to(&out);
    assert_clean("a fresh build", scan_tree(&out));
}

#[test]
fn the_scan_finds_each_construct() {
    let md = "# T\n\nFrame $\\{1\\}$ and $A\\,B$ and $a\\;b$.\n\n| $\\begin{bmatrix} 1 \\\\ 2 \\end{bmatrix}$ | x |\n|---|---|\n\n$$\nT = \\begin{bmatrix} a & b \\\\ c & d \\end{bmatrix}\n$$\n\n$$\nT = \\begin{bmatrix}\na & b \\\\\nc & d\n\\end{bmatrix}\n$$\n\n```\n$\\{ code \\}$\n```\n\nFine: $\\lbrace 1 \\rbrace$, $A\\thinspace B$, $\\begin{bmatrix} 1 & 2 \\end{bmatrix}^{T}$, $a\\ b$.\n";
    let found = scan("p.md", md);
    let lines: Vec<&str> = found
        .iter()
        .map(|f| f.split(": ").next().unwrap())
        .collect();
    assert_eq!(
        lines,
        [
            "p.md:3", "p.md:3", "p.md:3", "p.md:5", "p.md:9", "p.md:9", "p.md:9"
        ],
        "{found:#?}"
    );
    assert!(found[0].contains("`\\{`"), "{}", found[0]);
    assert!(found[1].contains("`\\,`"), "{}", found[1]);
    assert!(found[2].contains("`\\;`"), "{}", found[2]);
    assert!(found[3].contains("`\\\\`"), "{}", found[3]);
}
