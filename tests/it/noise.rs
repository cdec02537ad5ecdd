//! Less noise: no page of the built book says what a generator says and a person does not. Over
//! every Markdown page of the book built from `problems/`:
//! - no "(s)" plural, no "has 1 link", no count of one with a plural noun ("1 links",
//!   "1 motions") and no "the 1 joint";
//! - no self-evident display equation: two neighbouring sides of an `=` that are the same text
//!   (`{}^{0}T_{1} = {}^{0}T_{1}`);
//! - no number with padded zeros: a decimal whose last digit after the point is a zero
//!   (`1.300000`, `0.0000`, `2.50`), in the page's math and words alike.
//!
//! Each detector is tested on its own first, on text it must find and text it must pass.

use pulldown_cmark::{Event, Options, Parser};

use crate::book::bundled;
use crate::common::root;

/// Nouns that a count says; "1" before one of them in the plural is a wrong plural.
const NOUNS: &[&str] = &[
    "links",
    "joints",
    "motions",
    "entries",
    "samples",
    "forms",
    "pages",
    "problems",
    "chapters",
    "files",
    "terms",
    "identities",
    "branches",
    "solutions",
    "rows",
    "columns",
    "values",
    "points",
    "rotations",
    "operations",
    "statements",
    "frames",
    "angles",
    "configurations",
    "degrees",
    "radians",
];

/// The wrong plurals of a text: "(s)", "has 1 link" and "1 <plural noun>".
fn plural_noise(text: &str) -> Vec<String> {
    let mut found = Vec::new();
    for bad in ["(s)", "has 1 link"] {
        if text.contains(bad) {
            found.push(bad.to_string());
        }
    }
    let words: Vec<&str> = text.split_whitespace().collect();
    for (i, pair) in words.windows(2).enumerate() {
        let noun = pair[1].trim_end_matches(|c: char| !c.is_alphanumeric());
        let count = pair[0].trim_start_matches(['(', '$', '*']);
        // "n + 1 frames" is a count of n + 1, not of one.
        let term = i > 0 && matches!(words[i - 1], "+" | "-" | "−");
        if count == "1" && NOUNS.contains(&noun) && !term {
            found.push(format!("{} {}", pair[0], pair[1]));
        }
    }
    // "the 1 joint": a count of one said as a number before its noun.
    for triple in words.windows(3) {
        let noun = triple[2].chars().next().is_some_and(char::is_alphabetic);
        if triple[0].eq_ignore_ascii_case("the") && triple[1] == "1" && noun {
            found.push(triple.join(" "));
        }
    }
    found
}

/// The decimals with padded zeros in a text: a run of digits and one point, with digits on
/// both sides, whose last digit is 0.
fn padded_zeros(text: &str) -> Vec<String> {
    let mut found = Vec::new();
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        if !chars[i].is_ascii_digit() {
            i += 1;
            continue;
        }
        let start = i;
        while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
            i += 1;
        }
        let token: String = chars[start..i].iter().collect();
        let token = token.trim_end_matches('.');
        let word_before =
            start > 0 && (chars[start - 1].is_alphabetic() || chars[start - 1] == '_');
        // An equation's or a section's number (Craig's eq. 6.60, §3.30) is not a decimal.
        let before: String = chars[start.saturating_sub(9)..start].iter().collect();
        let reference = ["eq. ", "eqs. ", "equation ", "§"]
            .iter()
            .any(|r| before.ends_with(r));
        if let Some((int, frac)) = token.split_once('.')
            && !int.is_empty()
            && !frac.is_empty()
            && !frac.contains('.')
            && frac.ends_with('0')
            && !word_before
            && !reference
        {
            found.push(token.to_string());
        }
    }
    found
}

/// Splits `s` at `sep` where it stands outside braces and outside `\begin…\end` environments.
fn split_top(s: &str, sep: &str) -> Vec<String> {
    let mut parts = Vec::new();
    let (mut braces, mut envs) = (0i32, 0i32);
    let mut cur = String::new();
    let mut rest = s;
    while let Some(c) = rest.chars().next() {
        if braces == 0 && envs == 0 && rest.starts_with(sep) {
            parts.push(std::mem::take(&mut cur));
            rest = &rest[sep.len()..];
            continue;
        }
        if rest.starts_with("\\begin{") {
            envs += 1;
        } else if rest.starts_with("\\end{") {
            envs -= 1;
        } else if rest.starts_with("\\{") || rest.starts_with("\\}") {
            // An escaped brace is text: take both characters.
            cur.push_str(&rest[..2]);
            rest = &rest[2..];
            continue;
        } else if c == '{' {
            braces += 1;
        } else if c == '}' {
            braces -= 1;
        }
        cur.push(c);
        rest = &rest[c.len_utf8()..];
    }
    parts.push(cur);
    parts
}

/// A side of an equation as compared: spacing commands and blanks dropped.
fn normal(side: &str) -> String {
    side.replace("\\,", "")
        .replace("\\;", "")
        .replace("\\quad", "")
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect()
}

/// The self-evident equations of a display formula: each line (of an `aligned` block, or the
/// formula) whose neighbouring sides of an `=` are the same text.
fn self_evident(tex: &str) -> Vec<String> {
    let tex = tex.trim();
    let lines = match tex
        .strip_prefix("\\begin{aligned}")
        .and_then(|t| t.strip_suffix("\\end{aligned}"))
    {
        Some(body) => split_top(body, "\\\\"),
        None => vec![tex.to_string()],
    };
    let mut found = Vec::new();
    for line in lines {
        let line = line.replace('&', "");
        let sides: Vec<String> = split_top(&line, "=").iter().map(|s| normal(s)).collect();
        for pair in sides.windows(2) {
            if !pair[0].is_empty() && pair[0] == pair[1] {
                found.push(format!("{} = {}", pair[0], pair[1]));
            }
        }
    }
    found
}

/// Every piece of noise on a Markdown page, each as `what: text`.
fn noise(md: &str) -> Vec<String> {
    let mut found: Vec<String> = Vec::new();
    found.extend(plural_noise(md).into_iter().map(|t| format!("plural: {t}")));
    found.extend(
        padded_zeros(md)
            .into_iter()
            .map(|t| format!("padded zeros: {t}")),
    );
    for e in Parser::new_ext(md, Options::ENABLE_MATH | Options::ENABLE_TABLES) {
        if let Event::DisplayMath(tex) = e {
            found.extend(
                self_evident(&tex)
                    .into_iter()
                    .map(|t| format!("self-evident: {t}")),
            );
        }
    }
    found
}

#[test]
fn the_detectors_find_noise_and_pass_plain_text() {
    // (text, what it holds)
    let cases: &[(&str, &[&str])] = &[
        ("The frame makes 1 motion(s).", &["plural: (s)"]),
        (
            "The robot has 1 links.",
            &["plural: has 1 link", "plural: 1 links."],
        ),
        ("It has 1 link, given by", &["plural: has 1 link"]),
        ("after (1 motions)", &["plural: (1 motions)"]),
        ("The SCARA has 4 links and 1 joint.", &[]),
        ("The 1 principal rotation", &["plural: The 1 principal"]),
        ("the 1 × 1 block, the 2 joints", &[]),
        ("## n joints, n + 1 frames; 1 frames", &["plural: 1 frames"]),
        (
            "$$\n{}^{0}T_{1} = {}^{0}T_{1}\n$$",
            &["self-evident: {}^{0}T_{1} = {}^{0}T_{1}"],
        ),
        ("$$\nA = B \\, C = B\\,C\n$$", &["self-evident: BC = BC"]),
        (
            "$$\n\\begin{aligned} x &= y \\\\ c_{2} &= c_{2} \\end{aligned}\n$$",
            &["self-evident: c_{2} = c_{2}"],
        ),
        ("$$\n{}^{0}T_{4} = {}^{0}T_{1}\\,{}^{1}T_{2}\n$$", &[]),
        ("$$\nM = \\begin{bmatrix} a = a \\end{bmatrix}\n$$", &[]),
        (
            "$r = 1.300000$ and 0.0000 and 2.50",
            &[
                "padded zeros: 1.300000",
                "padded zeros: 0.0000",
                "padded zeros: 2.50",
            ],
        ),
        ("$r = 1.3$, 0.4318, 10, 100.5, 0.05, q10.5", &[]),
        (
            "Craig's eq. 6.60 and equation 3.10, §2.30; then 6.60",
            &["padded zeros: 6.60"],
        ),
    ];
    for (text, want) in cases {
        assert_eq!(noise(text), *want, "{text}");
    }
}

#[test]
fn no_page_of_the_book_is_noisy() {
    let book = &bundled().book;
    let mut pages = 0;
    let mut noisy = Vec::new();
    for (path, bytes) in book.files.iter().filter(|(p, _)| p.ends_with(".md")) {
        let md = String::from_utf8(bytes.clone()).unwrap();
        pages += 1;
        for n in noise(&md) {
            noisy.push(format!("{path}: {n}"));
        }
    }
    assert!(pages > 40, "only {pages} pages read");
    assert!(
        noisy.is_empty(),
        "noise on the pages:\n{}",
        noisy.join("\n")
    );
}

/// The verification section a page had is now one footer line linked to its details: every
/// problem page ends with the line, its link resolves to a section of the verification page
/// (an anchor in the Markdown and an id in the site), and that section says what `solve FILE`
/// says under "Verification" for the same file, word for word.
#[test]
fn every_page_has_a_footer_linked_to_its_verification() {
    let book = &bundled().book;
    let text = |p: &str| String::from_utf8(book.files[p].clone()).unwrap();
    let details = text("verification.md");
    let site = text("html/verification.html");
    assert!(text("SUMMARY.md").contains("\n---\n\n[Verification](verification.md)\n"));
    assert!(text("html/index.html").contains("href=\"verification.html\""));
    let mut pages = 0;
    // The pages of problem files (a lesson has no verification section to move).
    let problems = root().join("problems");
    for (path, _) in book.files.iter().filter(|(p, _)| {
        p.strip_suffix(".md")
            .is_some_and(|stem| problems.join(format!("{stem}.toml")).is_file())
    }) {
        let md = text(path);
        let last = md.trim_end().lines().last().unwrap();
        let (folder, file) = path.split_once('/').unwrap();
        let anchor = format!("{folder}-{}", file.strip_suffix(".md").unwrap());
        assert!(
            last.starts_with("**Verified** exactly (")
                && last.ends_with(&format!("[Details](../verification.md#{anchor})")),
            "{path}: {last}"
        );
        assert!(!md.contains("## Verification"), "{path}");
        assert!(
            details.contains(&format!("<a id=\"{anchor}\"></a>\n\n### [")),
            "{path}"
        );
        assert!(site.contains(&format!("<h3 id=\"{anchor}\">")), "{path}");
        pages += 1;
    }
    assert!(pages >= 40, "only {pages} pages");

    let solved = crate::common::run(&["solve", "problems/dh/scara.toml"]);
    assert!(solved.status.success());
    let solved = String::from_utf8(solved.stdout).unwrap();
    let on_page = solved
        .split("## Verification\n")
        .nth(1)
        .expect("a section")
        .trim();
    let section = details
        .split("<a id=\"dh-scara\"></a>\n")
        .nth(1)
        .and_then(|s| s.split("\n<a id=").next())
        .unwrap();
    let section = section.split_once("\n\n").unwrap().1.trim();
    assert!(section.starts_with("**Exact.**"), "{section}");
    assert_eq!(section.split("\n## ").next().unwrap().trim(), on_page);
}
