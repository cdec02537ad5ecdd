//! The HTML site: internal links resolve, nothing points outside it, every formula is MathML,
//! and the templates can be overridden file by file.

use std::collections::BTreeMap;
use std::path::Path;

use pulldown_cmark::{Event, Options, Parser};

use super::{bundled, copy_problems, read_tree};
use crate::common::{root, run};

/// Every file of the bundled book's site, by its path under html/.
fn site() -> BTreeMap<String, Vec<u8>> {
    (bundled().tree.iter())
        .filter_map(|(p, b)| Some((p.strip_prefix("html/")?.to_string(), b.clone())))
        .collect()
}

/// The values of `attr="…"` in an HTML text.
fn attributes<'a>(html: &'a str, attr: &str) -> Vec<&'a str> {
    let pat = format!(" {attr}=\"");
    html.match_indices(&pat)
        .map(|(i, _)| {
            let v = &html[i + pat.len()..];
            &v[..v.find('"').expect("a closed attribute")]
        })
        .collect()
}

/// The targets of `url(…)` in CSS.
fn css_urls(css: &str) -> Vec<&str> {
    css.match_indices("url(")
        .map(|(i, _)| {
            let v = &css[i + 4..];
            v[..v.find(')').expect("closed")].trim_matches(|c| c == '"' || c == '\'')
        })
        .collect()
}

/// Resolves a relative reference from a file of the site; `None` if it leaves the site.
fn resolve(from: &str, target: &str) -> Option<String> {
    let mut parts: Vec<&str> = from.split('/').collect();
    parts.pop();
    for seg in target.split('/') {
        match seg {
            "." | "" => {}
            ".." => {
                parts.pop()?;
            }
            s => parts.push(s),
        }
    }
    Some(parts.join("/"))
}

#[test]
fn every_internal_link_resolves_and_none_leaves_the_site() {
    let all = site();
    let site: BTreeMap<&String, String> = all
        .iter()
        .filter(|(p, _)| p.ends_with(".html") || p.ends_with(".css"))
        .map(|(p, b)| (p, String::from_utf8(b.clone()).expect("UTF-8")))
        .collect();
    let mut checked = 0;
    for (path, text) in &site {
        let mut refs: Vec<&str> = Vec::new();
        if path.ends_with(".css") {
            refs.extend(css_urls(text));
            assert!(!text.contains("@import"), "{path}: @import");
        } else {
            for attr in ["href", "src", "srcset", "action", "data", "poster"] {
                refs.extend(attributes(text, attr));
            }
            for style in text.split("<style>").skip(1) {
                refs.extend(css_urls(style));
            }
        }
        for r in refs {
            let lower = r.to_ascii_lowercase();
            assert!(
                !lower.contains(':') && !lower.starts_with("//") && !lower.starts_with('/'),
                "{path}: `{r}` refers outside the site"
            );
            let file = r.split('#').next().unwrap();
            if file.is_empty() {
                continue;
            }
            let target =
                resolve(path, file).unwrap_or_else(|| panic!("{path}: `{r}` leaves the site"));
            assert!(
                all.contains_key(&target),
                "{path}: `{r}` ({target}) does not exist"
            );
            checked += 1;
        }
    }
    // 8 pages × (stylesheet, book title, 8 sidebar entries, prev/next) at least.
    assert!(checked > 80, "only {checked} links checked");
}

/// The math spans of a Markdown page, as pulldown-cmark reads them, and its matrices.
fn math_in_markdown(md: &str) -> (usize, usize) {
    let mut spans = 0;
    let mut matrices = 0;
    for e in Parser::new_ext(md, Options::ENABLE_MATH | Options::ENABLE_TABLES) {
        if let Event::InlineMath(m) | Event::DisplayMath(m) = e {
            spans += 1;
            matrices += m.matches("\\begin{bmatrix}").count();
        }
    }
    (spans, matrices)
}

#[test]
fn every_formula_became_mathml() {
    let book = &bundled().book;
    let mut pages = 0;
    for (md_path, bytes) in book
        .files
        .iter()
        .filter(|(p, _)| p.ends_with(".md") && *p != "SUMMARY.md")
    {
        let md = String::from_utf8(bytes.clone()).unwrap();
        let html_path = format!("html/{}", kinematex::render::site::html_path(md_path));
        let html = String::from_utf8(book.files[&html_path].clone()).unwrap();
        let main = &html[html.find("<main").expect("main")..html.find("</main>").expect("/main")];
        let (spans, matrices) = math_in_markdown(&md);
        assert!(spans > 0, "{md_path}: no math at all?");
        // The math of a stacked table's labels (copies of its header) and the second and later
        // formulas of a display set side by side (typeset apart) are not formulas of their own.
        let between = |open: &str, close: &str| -> usize {
            main.split(open)
                .skip(1)
                .map(|rest| {
                    rest[..rest.find(close).expect("closed")]
                        .matches("<math")
                        .count()
                })
                .sum()
        };
        let labels = between("<span class=\"cell-label\">", "<span class=\"cell-value\">");
        let rows = main.matches("<span class=\"math-row\">").count();
        let apart = between("<span class=\"math-row\">", "</span>") - rows;
        // Besides the formulas, prose notation (⁰T₄) is typeset as math, marked as such.
        assert_eq!(
            main.matches("<math").count()
                - main
                    .matches("<math display=\"inline\" class=\"notation\">")
                    .count()
                - labels
                - apart,
            spans,
            "{md_path}: a formula was not typeset"
        );
        // A bmatrix is a table between stretchy brackets in MathML.
        let tables = main
            .matches("<mrow><mo stretchy=\"true\">[</mo><mtable")
            .count();
        assert_eq!(tables, matrices, "{md_path}: a matrix is not a matrix");
        // Code blocks (a practice question's problem file) keep their text as written.
        let mut prose = html.clone();
        while let Some(start) = prose.find("<pre") {
            let end = prose[start..]
                .find("</pre>")
                .map_or(prose.len(), |e| start + e + 6);
            prose.replace_range(start..end, "");
        }
        for bad in [
            "$", "\\begin", "\\end", "\\frac", "\\theta", "\\\\", "<merror",
        ] {
            assert!(
                !prose.contains(bad),
                "{md_path}: `{bad}` left in {html_path}"
            );
        }
        // No backslash command at all survives outside code, inside or outside <math>.
        assert!(!prose.contains('\\'), "{html_path}: a backslash is left");
        pages += 1;
    }
    let problems = read_tree(&root().join("problems"));
    assert_eq!(
        pages,
        problems
            .keys()
            .filter(|k| k.contains('/') && (k.ends_with(".toml") || k.ends_with(".md")))
            .count()
            + 2 // the introduction and the verification page
            // and the practice chapter's pages, generated (a set a topic, an answer a question)
            + std::fs::read_dir(root().join("book/practice")).map_or(0, |rd| rd
                .flatten()
                .filter(|e| e.path().extension().is_some_and(|x| x == "md"))
                .count())
    );
}

/// The `<math>…</math>` elements of an HTML page.
fn math_elements(html: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(start) = rest.find("<math") {
        let end = rest[start..].find("</math>").expect("a closed <math>") + start + 7;
        out.push(&rest[start..end]);
        rest = &rest[end..];
    }
    out
}

#[test]
fn mathml_holds_no_entity_escape_or_signed_identifier() {
    let site = site();
    let mut elements = 0;
    for (path, bytes) in site.iter().filter(|(p, _)| p.ends_with(".html")) {
        let html = std::str::from_utf8(bytes).unwrap();
        for math in math_elements(html) {
            elements += 1;
            // An entity shown as text (`\ ` became `&amp;nbsp;`), an entity at all, or a LaTeX
            // command that reached the page as text.
            for bad in ["&amp;", "&nbsp;", "\\"] {
                assert!(!math.contains(bad), "{path}: `{bad}` in {math}");
            }
            // A sign is an operator, never an identifier.
            for sign in ["−", "+", "±", "-"] {
                let mi = format!("<mi>{sign}</mi>");
                assert!(!math.contains(&mi), "{path}: `{mi}` in {math}");
            }
            // A control space is a space, not text.
            assert!(!math.contains("<mtext>\u{a0}</mtext>"), "{path}: {math}");
        }
    }
    assert!(elements > 2000, "only {elements} <math> elements?");
}

#[test]
fn solve_html_is_one_standalone_page() {
    let o = run(&["solve", "problems/dh/scara.toml", "--format", "html"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = String::from_utf8(o.stdout).unwrap();
    assert!(
        html.starts_with("<!DOCTYPE html>\n<html lang=\"en\">"),
        "{html}"
    );
    assert!(html.contains("<title>SCARA robot: forward kinematics</title>"));
    assert!(
        html.contains("<style>") && html.contains(".math-display"),
        "the stylesheet is inline"
    );
    assert!(!html.contains("class=\"sidebar\"") && !html.contains("class=\"prevnext\""));
    assert!(html.contains("<mtable") && !html.contains('$'));
    assert!(
        attributes(&html, "href").is_empty(),
        "a standalone page links nowhere"
    );
}

/// Writes override templates into a fresh folder.
fn templates(files: &[(&str, &str)]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    dir
}

#[test]
fn templates_override_file_by_file() {
    // A page.md that says what the built-in says gives the same pages, byte for byte.
    let same = templates(&[(
        "page.md",
        "# {{ title }}\n\n{{ statement }}\n\n{{ steps }}\n",
    )]);
    for file in [
        "problems/dh/scara.toml",
        "problems/dh/dh-planar-2r.toml",
        "problems/robots/30-stanford-arm.toml",
    ] {
        let stem = file;
        let builtin = run(&["solve", file]);
        let custom = run(&["solve", file, "--templates", same.path().to_str().unwrap()]);
        assert!(
            custom.status.success(),
            "{}",
            String::from_utf8_lossy(&custom.stderr)
        );
        assert_eq!(
            String::from_utf8_lossy(&custom.stdout),
            String::from_utf8_lossy(&builtin.stdout),
            "{stem}"
        );
    }

    let custom = templates(&[
        ("page.md", "# {{ title }}\n\nCUSTOM PAGE\n\n{{ steps }}\n"),
        (
            "fragment.tex",
            "% CUSTOM TEX\n\\section{ {{ title }} }\n{{ steps }}\n",
        ),
        (
            "layout.html",
            "<!DOCTYPE html>\n<html lang=\"{{ lang }}\"><head><title>{{ title }} | {{ book_title }}</title>{{ style }}</head>\n<body>{{ sidebar }}<main>{{ content }}{{ prevnext }}</main><footer>CUSTOM LAYOUT</footer></body></html>\n",
        ),
        ("book.css", "body { color: rebeccapurple; }\n"),
    ]);
    let dir = custom.path().to_str().unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    let o = run(&["build", "--out", out.to_str().unwrap(), "--templates", dir]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let page = std::fs::read_to_string(out.join("dh/scara.md")).unwrap();
    assert!(
        page.starts_with("# SCARA robot: forward kinematics\n\nCUSTOM PAGE\n\n## DH parameters"),
        "{page}"
    );
    let html = std::fs::read_to_string(out.join("html/dh/scara.html")).unwrap();
    assert!(html.contains(
        "<title>SCARA robot: forward kinematics | Robot kinematics, worked and verified</title>"
    ));
    assert!(
        html.contains("<link rel=\"stylesheet\" href=\"../book.css\">")
            && html.contains("CUSTOM LAYOUT")
    );
    assert!(
        html.contains("class=\"sidebar\"")
            && html.contains("rel=\"next\"")
            && html.contains("<mtable")
    );
    assert_eq!(
        std::fs::read_to_string(out.join("html/book.css")).unwrap(),
        "body { color: rebeccapurple; }\n"
    );
    let tex = run(&[
        "solve",
        "problems/dh/scara.toml",
        "--format",
        "latex",
        "--templates",
        dir,
    ]);
    let tex = String::from_utf8_lossy(&tex.stdout);
    assert!(tex.starts_with("% CUSTOM TEX\n\\section{ SCARA robot: forward kinematics }\n\\subsection*{DH parameters}"), "{tex}");
    let solo = run(&[
        "solve",
        "problems/dh/scara.toml",
        "--format",
        "html",
        "--templates",
        dir,
    ]);
    let solo = String::from_utf8_lossy(&solo.stdout);
    assert!(
        solo.contains("CUSTOM LAYOUT") && solo.contains("<style>\nbody { color: rebeccapurple; }"),
        "{solo}"
    );
}

#[test]
fn bad_templates_are_located_errors() {
    // (file, text, what stderr must say)
    let cases: &[(&str, &str, &[&str])] = &[
        (
            "page.md",
            "# {{ titel }}\n",
            &[
                "page.md:1:3",
                "unknown slot `titel`",
                "did you mean `title`?",
            ],
        ),
        (
            "layout.html",
            "<html>\n{% for x in y %}",
            &["layout.html:2:1", "not supported"],
        ),
        (
            "fragment.tex",
            "{{ title }\n",
            &["fragment.tex:1:1", "not closed"],
        ),
        (
            "page.html",
            "x",
            &["page.html", "not a template that kinematex uses", "page.md"],
        ),
    ];
    for (name, text, says) in cases {
        let dir = templates(&[(name, text)]);
        let problems = copy_problems();
        let (_outside, out) = crate::common::out_folder();
        for args in [
            vec![
                "build",
                "--problems",
                problems.path().to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ],
            vec!["solve", "problems/dh/scara.toml"],
        ] {
            let mut args = args.clone();
            args.extend(["--templates", dir.path().to_str().unwrap()]);
            let o = run(&args);
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{name}: {err}");
            for s in *says {
                assert!(err.contains(s), "{name}: missing {s:?} in\n{err}");
            }
        }
        assert!(!Path::new(&out).exists());
    }
}

/// Whether the site's Devanagari font is the one for `c`: the `unicode-range` of its
/// `@font-face` in the stylesheet, less the shaping helpers (joiners, dotted circle).
fn is_devanagari(c: char) -> bool {
    matches!(c, '\u{0900}'..='\u{097F}' | '\u{1CD0}'..='\u{1CFF}' | '\u{A8E0}'..='\u{A8FF}')
}

#[test]
fn the_devanagari_font_covers_every_character_of_the_site_and_keeps_its_shaping() {
    let committed = std::fs::read(root().join("assets/fonts/devanagari-subset.ttf")).unwrap();
    let all = site();
    assert_eq!(
        all.get("fonts/devanagari-subset.ttf"),
        Some(&committed),
        "the site ships the committed font"
    );
    let licence = String::from_utf8(all["fonts/LICENSE-devanagari.txt"].clone()).unwrap();
    assert!(
        licence.contains("SIL OPEN FONT LICENSE Version 1.1"),
        "{licence}"
    );
    let css = String::from_utf8(all["book.css"].clone()).unwrap();
    assert!(
        css.contains("url(\"fonts/devanagari-subset.ttf\")")
            && css.contains(
                "unicode-range: U+0900-097F, U+1CD0-1CFF, U+200C-200D, U+25CC, U+A8E0-A8FF;"
            ),
        "the stylesheet's @font-face"
    );

    let face = ttf_parser::Face::parse(&committed, 0).expect("a font");
    // Devanagari does not shape without its layout tables (conjuncts, matras, reph).
    let tables = face.tables();
    assert!(
        tables.gsub.is_some() && tables.gpos.is_some() && tables.gdef.is_some(),
        "the subset lost GSUB, GPOS or GDEF"
    );
    let mut used = std::collections::BTreeSet::new();
    let mut hindi = 0;
    for (path, bytes) in all.iter().filter(|(p, _)| p.ends_with(".html")) {
        let text = String::from_utf8_lossy(bytes);
        hindi += text.matches("<span lang=\"hi\">").count();
        for c in text.chars().filter(|&c| is_devanagari(c)) {
            if used.insert(c) {
                assert!(
                    face.glyph_index(c).is_some(),
                    "{path}: U+{:04X} {c} is not in assets/fonts/devanagari-subset.ttf; \
                     run assets/fonts/subset-devanagari.py",
                    c as u32
                );
            }
        }
    }
    assert!(used.len() >= 30 && hindi >= 10, "{used:?}, {hindi} spans");
    for c in ['\u{200C}', '\u{200D}', '\u{25CC}'] {
        assert!(face.glyph_index(c).is_some(), "U+{:04X}", c as u32);
    }
}
