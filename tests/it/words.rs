//! The words of the committed book, read as a student reads them: a table is headed as its rows
//! are filled, and a sentence about the notes is true of the notes. The committed book is the
//! build's output (`book::committed_book_is_up_to_date` holds it to the sources), so these tests
//! read it as it is.

use crate::common::root;
use std::path::{Path, PathBuf};

/// The decimal numbers the notes write (every one of them, as the handwritten notes have them);
/// a sentence that speaks of the notes may use these and no other decimal, unless it says the
/// numbers are the book's own.
const NOTES_DECIMALS: &[&str] = &[
    "0.2", "0.5", "0.6", "0.8", "0.866", "1.6", "1.8", "1.80", "1.804", "13.467", "2.6", "2.8",
    "3.2", "3.5", "3.6", "4.6",
];

/// Every Markdown page of the committed book but the LaTeX copy.
fn pages() -> Vec<(PathBuf, String)> {
    fn walk(dir: &Path, out: &mut Vec<(PathBuf, String)>) {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .expect("the book's folder")
            .map(|e| e.expect("an entry").path())
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                if p.file_name().is_some_and(|n| n != "latex" && n != "html") {
                    walk(&p, out);
                }
            } else if p.extension().is_some_and(|e| e == "md") {
                let text = std::fs::read_to_string(&p).expect("UTF-8");
                out.push((p, text));
            }
        }
    }
    let mut out = Vec::new();
    walk(&root().join("book"), &mut out);
    assert!(out.len() > 100, "only {} pages in the book", out.len());
    out
}

/// The sentences of a page's prose (math and code blocks left out), a paragraph's lines joined.
fn sentences(text: &str) -> Vec<String> {
    let mut prose = String::new();
    let mut fence: Option<&str> = None;
    for line in text.lines() {
        let t = line.trim();
        match fence {
            Some(f) if t.starts_with(f) => fence = None,
            Some(_) => {}
            None if t.starts_with("```") => fence = Some("```"),
            None if t == "$$" => fence = Some("$$"),
            // A table's row is not a sentence (its cells are about other rows' sources).
            None if t.starts_with('|') => {}
            None => {
                prose.push_str(line);
                prose.push('\n');
                continue;
            }
        }
        prose.push('\n');
    }
    let mut out = Vec::new();
    for para in prose.split("\n\n") {
        let joined = para.trim().replace('\n', " ");
        let mut rest = joined.as_str();
        while let Some(i) = rest.find(". ") {
            out.push(rest[..=i].to_string());
            rest = &rest[i + 2..];
        }
        if !rest.is_empty() {
            out.push(rest.to_string());
        }
    }
    out
}

/// The decimals written in a sentence (`0.8`, `1.2`), as text.
fn decimals(s: &str) -> Vec<String> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit()
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'))
        {
            let start = i;
            while i < b.len() && b[i].is_ascii_digit() {
                i += 1;
            }
            if i + 1 < b.len() && b[i] == b'.' && b[i + 1].is_ascii_digit() {
                i += 1;
                while i < b.len() && b[i].is_ascii_digit() {
                    i += 1;
                }
                out.push(s[start..i].to_string());
            }
        } else {
            i += 1;
        }
    }
    out
}

/// A sentence that speaks of the notes and gives a decimal the notes do not write, unless it says
/// the numbers are the book's own.
fn notes_number_claims(text: &str) -> Vec<String> {
    sentences(text)
        .into_iter()
        .filter(|s| s.contains("the notes") || s.contains("notes'"))
        // Said to be the book's own, or a slip of the notes corrected.
        .filter(|s| !s.contains("book's") && !s.contains("chosen for") && !s.contains("slip"))
        .filter(|s| {
            decimals(s)
                .iter()
                .any(|d| !NOTES_DECIMALS.contains(&d.as_str()))
        })
        .collect()
}

#[test]
fn a_sentence_about_the_notes_gives_only_the_notes_numbers() {
    let mut wrong = Vec::new();
    for (path, text) in pages() {
        for s in notes_number_claims(&text) {
            wrong.push(format!("{}: {s}", path.display()));
        }
    }
    assert!(
        wrong.is_empty(),
        "sentences that call numbers the notes' although the notes do not have them:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn the_claim_finder_finds_what_it_should() {
    let cases = [
        (
            "With the notes' numbers, $L_1 = 1$, $L_2 = 0.8$ and the point $(1.2, 0.5)$:",
            1,
        ),
        (
            "The RR arm of the notes, with $L_1 = 1$ and $L_2 = 0.75$.",
            1,
        ),
        (
            "The notes' example, $\\cos\\theta = 0.8$, $\\sin\\theta = 0.6$.",
            0,
        ),
        (
            "The arm of the notes, here with this book's lengths, $L_2 = 0.75$.",
            0,
        ),
        ("An arm with $L_2 = 0.75$.", 0),
        ("The notes' ${}^{1}D_{2} = (7, 5, 7)$ and $\\theta_1$.", 0),
        (
            "The notes write $13.467$; the right value is $13.464$ (a slip in the notes).",
            0,
        ),
        (
            "The SCARA of the notes, with lengths chosen for this question: $L_2 = 0.4$ m.",
            0,
        ),
        ("| [SCARA of the notes](x.md) | the notes | 0.35 |", 0),
    ];
    for (text, n) in cases {
        assert_eq!(notes_number_claims(text).len(), n, "{text}");
    }
}

/// The header row of every table on a page (the line above a rule of `|`, `-` and `:`).
fn table_heads(text: &str) -> Vec<String> {
    let rule = |l: &str| l.starts_with('|') && l.chars().all(|c| "|-: ".contains(c));
    let lines: Vec<&str> = text.lines().collect();
    lines
        .windows(2)
        .filter(|w| w[0].starts_with('|') && rule(w[1]))
        .map(|w| w[0].to_string())
        .collect()
}

#[test]
fn modified_tables_are_headed_with_i_minus_one() {
    let mut modified = 0;
    let mut wrong = Vec::new();
    for (path, text) in pages() {
        if !text.contains("in the modified (Craig) convention")
            && !text.contains("In the modified (Craig) convention")
        {
            continue;
        }
        modified += 1;
        for head in table_heads(&text).iter().filter(|h| h.contains("d_i")) {
            if head.contains("$a_i$") || head.contains("$\\alpha_i$") || !head.contains("a_{i-1}") {
                wrong.push(format!("{}: {head}", path.display()));
            }
        }
        if text.contains("the link length $a_i$") {
            wrong.push(format!("{}: \"the link length $a_i$\"", path.display()));
        }
        if text.contains("the twist and length of the row before") {
            wrong.push(format!("{}: \"of the row before\"", path.display()));
        }
    }
    assert!(modified >= 3, "only {modified} modified-DH pages");
    assert!(
        wrong.is_empty(),
        "modified-DH tables headed as standard:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn standard_tables_keep_i() {
    let page = std::fs::read_to_string(root().join("book/dh/scara.md")).expect("the SCARA page");
    let heads = table_heads(&page);
    assert!(
        heads
            .iter()
            .any(|h| h.contains("$a_i$") && h.contains("$\\alpha_i$")),
        "{heads:?}"
    );
}

/// The chapters that go past the lecture notes (six-joint inverse kinematics, motion, dynamics):
/// their lessons say so at the start, and every sentence of them that speaks of the notes says
/// where the notes end or that the page goes beyond them, never that the notes teach it.
#[test]
fn lessons_past_the_notes_say_so() {
    let mut lessons = 0;
    let mut wrong = Vec::new();
    for (path, text) in pages() {
        let chapter = path
            .parent()
            .and_then(|p| p.file_name())
            .and_then(|n| n.to_str());
        if !matches!(chapter, Some("ik-spatial" | "motion" | "dynamics"))
            || !text.contains("Every formula on this page is proven")
        {
            continue;
        }
        lessons += 1;
        let opening = sentences(&text)
            .into_iter()
            .skip(1)
            .take(2)
            .collect::<String>();
        if !opening.to_lowercase().contains("beyond the notes") {
            wrong.push(format!(
                "{}: does not open by going beyond the notes",
                path.display()
            ));
        }
        for s in sentences(&text).iter().filter(|s| s.contains("notes")) {
            let l = s.to_lowercase();
            if !l.contains("beyond the notes") && !l.contains("notes end") {
                wrong.push(format!("{}: {s}", path.display()));
            }
        }
    }
    assert!(
        lessons >= 6,
        "only {lessons} lessons in the chapters past the notes"
    );
    assert!(
        wrong.is_empty(),
        "lessons past the notes that speak of the notes otherwise:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn the_first_page_starts_a_student_off_and_its_links_lead_to_pages() {
    // The book's first page opens with the way through it for a student: where to start, the
    // practice with its grading, the traps, the formula sheet, the glossary; each link a page
    // of the book.
    let book = root().join("book");
    let first = std::fs::read_to_string(book.join("README.md")).expect("the first page");
    let start = first
        .split("\n## ")
        .find(|s| s.starts_with("Start here"))
        .expect("a 'Start here' section on the first page");
    assert!(
        first.find("## Start here") < first.find("## How the book is made"),
        "'Start here' comes first"
    );
    let links: Vec<&str> = start
        .split("](")
        .skip(1)
        .filter_map(|s| s.split(')').next())
        .collect();
    for wanted in [
        "matrices/",
        "practice/",
        "reference/00-exam-traps.md",
        "reference/01-formula-sheet.md",
        "reference/02-glossary.md",
    ] {
        assert!(
            links.iter().any(|l| l.starts_with(wanted)),
            "no link to {wanted} in: {links:?}"
        );
    }
    for l in &links {
        assert!(book.join(l).is_file(), "{l} is no page of the book");
    }
    assert!(start.contains("kinematex grade"), "{start}");
}
