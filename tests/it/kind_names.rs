//! A kind is named in its own folder only: no string literal of `src/` outside `src/kinds/` is
//! the name of a registered kind. The commands and drivers (grade, practice, codegen, convert,
//! the diagnostics) reach a kind through what its folder declares (`Kind::capabilities`), so a
//! new kind is one folder and one registry line.
//!
//! Comments (doc comments too) are not read; string literals (plain, raw, byte) are read with
//! their escapes, and one whose text is a kind's name fails the test. A problem file written
//! in a literal (`kind = "dh-forward"` inside it) is no name: its text is the whole file.

use crate::common::root;

/// The string literals of Rust source: (line, text), comments skipped, escapes read.
fn literals(src: &str) -> Vec<(usize, String)> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    let at = |i: usize| c.get(i).copied().unwrap_or('\0');
    while i < c.len() {
        let ch = c[i];
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch == '/' && at(i + 1) == '/' {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    line += usize::from(c[i] == '\n');
                    i += 1;
                }
            }
        } else if (ch == 'r' || (ch == 'b' && at(i + 1) == 'r'))
            && !is_ident(at(i.wrapping_sub(1)))
            && {
                let mut j = i + if ch == 'b' { 2 } else { 1 };
                while at(j) == '#' {
                    j += 1;
                }
                at(j) == '"'
            }
        {
            // A raw string: r"…", r#"…"#, br"…".
            let mut j = i + if ch == 'b' { 2 } else { 1 };
            let mut hashes = 0;
            while at(j) == '#' {
                hashes += 1;
                j += 1;
            }
            j += 1;
            let start_line = line;
            let mut text = String::new();
            while j < c.len() {
                if c[j] == '"' && (1..=hashes).all(|k| at(j + k) == '#') {
                    j += 1 + hashes;
                    break;
                }
                line += usize::from(c[j] == '\n');
                text.push(c[j]);
                j += 1;
            }
            out.push((start_line, text));
            i = j;
        } else if ch == '"' {
            let start_line = line;
            let mut text = String::new();
            let mut j = i + 1;
            while j < c.len() && c[j] != '"' {
                if c[j] == '\\' {
                    match at(j + 1) {
                        'n' => text.push('\n'),
                        't' => text.push('\t'),
                        '\n' => {
                            // A line continuation: the next line's leading spaces are skipped.
                            line += 1;
                            j += 2;
                            while at(j).is_whitespace() {
                                line += usize::from(at(j) == '\n');
                                j += 1;
                            }
                            continue;
                        }
                        e => text.push(e),
                    }
                    j += 2;
                } else {
                    line += usize::from(c[j] == '\n');
                    text.push(c[j]);
                    j += 1;
                }
            }
            out.push((start_line, text));
            i = j + 1;
        } else if ch == '\'' {
            // A character literal ('"', '\''), or a lifetime ('a).
            if at(i + 1) == '\\' {
                i += 2;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if at(i + 2) == '\'' {
                i += 3;
            } else {
                i += 1;
            }
        } else {
            i += 1;
        }
    }
    out
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

fn rust_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("a readable folder")
        .map(|e| e.expect("an entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The places outside `src/kinds/` where a literal is a kind's name.
fn kind_names_outside(src: &std::path::Path) -> Vec<String> {
    let kinds = kinematex::kinds::names();
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut found = Vec::new();
    for f in files {
        let rel = f.strip_prefix(src).expect("under src/");
        if rel.starts_with("kinds") {
            continue;
        }
        let text = std::fs::read_to_string(&f).expect("a UTF-8 file");
        for (line, lit) in literals(&text) {
            if kinds.contains(&lit.as_str()) {
                found.push(format!("src/{}:{line}: \"{lit}\"", rel.display()));
            }
        }
    }
    found
}

#[test]
fn the_scanner_reads_literals_not_comments() {
    // (source, the literals it holds)
    let cases: &[(&str, &[&str])] = &[
        (r#"let k = "jacobian";"#, &["jacobian"]),
        ("// \"jacobian\"\n/* \"x\" /* \"y\" */ */ let a = 1;", &[]),
        ("/// kind = \"dh-forward\"\nfn f() {}", &[]),
        (
            r##"let t = r#"kind = "dh-forward""#;"##,
            &["kind = \"dh-forward\""],
        ),
        (
            r#"let t = "kind = \"ik-planar\"\n";"#,
            &["kind = \"ik-planar\"\n"],
        ),
        (r#"let q = '"'; let s = "a";"#, &["a"]),
        (r#"fn f<'a>(x: &'a str) -> &'a str { "b" }"#, &["b"]),
        (r#"let b = br"c"; let r = ar; let s = "d";"#, &["c", "d"]),
        ("let s = \"one \\\n    two\";", &["one two"]),
    ];
    for (src, want) in cases {
        let got: Vec<String> = literals(src).into_iter().map(|(_, t)| t).collect();
        assert_eq!(got, *want, "{src}");
    }
    assert_eq!(literals("\n\n  \"x\"")[0].0, 3);
}

#[test]
fn no_kind_name_is_a_string_outside_the_kinds() {
    let found = kind_names_outside(&root().join("src"));
    assert!(
        found.is_empty(),
        "kind names outside src/kinds/ (declare what the kind can do in its folder, through \
         Kind::capabilities):\n{}",
        found.join("\n")
    );
}
