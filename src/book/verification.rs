//! Verification, said once a page and detailed on a page of its own. In the book every problem
//! page ends with one footer line (what was proven exactly, numerically and by reading the
//! printed formulas back, with the counts and the tolerance) and a link to its section of
//! `verification.md`, which holds the page's "Verification" step, unchanged, under a stable
//! anchor made of the chapter folder and the file name (`#dh-scara`). `solve FILE` prints a
//! single page with nothing to link to, so there the step stays on the page, as the last
//! section.
//!
//! The footer follows the page as its template wrote it (a `page.md` override too).
//!
//! The anchors are set as `<a id="…"></a>` before each section of the Markdown (read by mdBook
//! and by code hosts) and as the `id` of the section's heading in the site (whose Markdown
//! escapes raw HTML).

use std::path::Path;

use crate::render::html::{MathError, markdown_to_html};
use crate::render::markdown::{block, md_text};
use crate::render::site::SitePage;
use crate::render::templates::Templates;
use crate::solution::{Lang, Msg, Solution, Step, Words};

/// The verification page's path in the book.
pub(crate) const PAGE: &str = "verification.md";

/// The verification step of one problem page, taken out of it for the verification page.
#[derive(Clone, Debug)]
pub(crate) struct Details {
    /// The anchor of its section: `dh-scara`.
    anchor: String,
    /// The chapter folder and the page: `dh`, `dh/scara.md`.
    folder: String,
    md_path: String,
    title: String,
    step: Step,
}

/// The Markdown page of a solution. For a page of the book (`in_book`: the problem file, in
/// its chapter folder), the verification step is replaced by the footer line and returned;
/// otherwise the page is written whole.
pub(crate) fn page_markdown(
    templates: &Templates,
    solution: &mut Solution,
    lang: Lang,
    in_book: Option<&Path>,
) -> (String, Option<Details>) {
    let Some(path) = in_book else {
        return (templates.markdown(solution, lang), None);
    };
    let Some(step) = solution.take_verification_step() else {
        return (templates.markdown(solution, lang), None);
    };
    let name = |p: Option<&std::ffi::OsStr>| p.and_then(|s| s.to_str()).unwrap_or("").to_string();
    let folder = name(path.parent().and_then(Path::file_name));
    let stem = name(path.file_stem());
    let details = Details {
        anchor: format!("{folder}-{stem}"),
        md_path: format!("{folder}/{stem}.md"),
        folder,
        title: solution.title.clone(),
        step,
    };
    let mut markdown = templates.markdown(solution, lang);
    let link = format!("../{PAGE}#{}", details.anchor);
    markdown.push_str(&format!("\n---\n\n{}\n", footer(solution, &link).say(lang)));
    (markdown, Some(details))
}

/// The footer line of a page: the counts of its verification, and the link to the details.
fn footer(s: &Solution, link: &str) -> Words {
    let v = &s.verification;
    let msg = if v.numeric_samples == 0 {
        Msg::VerifiedFooterExact
    } else {
        Msg::VerifiedFooter
    };
    Words::new(msg)
        .with_words(
            "entries",
            Words::counted(Msg::CountEntries, v.exact_entries),
        )
        .with_words(
            "samples",
            Words::counted(Msg::CountSamples, v.numeric_samples),
        )
        .with("tolerance", crate::verify::tolerance_tex(v.tolerance))
        .with_words("printed", Words::counted(Msg::CountPrinted, v.printed))
        .with("link", link)
}

/// The verification page: a section for each problem page, by chapter (`chapters`: folder
/// and title, in the book's order), typeset for the site with each section's anchor.
pub(crate) fn page(
    chapters: &[(&str, &str)],
    details: &[Details],
    lang: Lang,
) -> Result<SitePage, MathError> {
    let title = Words::new(Msg::VerificationPageTitle).say(lang);
    let mut md = format!(
        "# {}\n\n{}\n",
        md_text(&title),
        Words::new(Msg::VerificationPageIntro).say(lang)
    );
    let mut site_md = md.clone();
    let mut anchors = Vec::new();
    for (folder, chapter) in chapters {
        let mine: Vec<&Details> = details.iter().filter(|d| d.folder == *folder).collect();
        if mine.is_empty() {
            continue;
        }
        let heading = format!("\n## {}\n", md_text(chapter));
        md.push_str(&heading);
        site_md.push_str(&heading);
        for d in mine {
            let mut section = format!("\n### [{}]({})\n", md_text(&d.title), d.md_path);
            for b in &d.step.blocks {
                section.push('\n');
                section.push_str(&block(b, lang));
                section.push('\n');
            }
            md.push_str(&format!("\n<a id=\"{}\"></a>\n", d.anchor));
            md.push_str(&section);
            site_md.push_str(&section);
            anchors.push(d.anchor.as_str());
        }
    }
    let html = with_ids(&markdown_to_html(&site_md)?, &anchors);
    Ok(SitePage {
        md_path: PAGE.to_string(),
        source: PAGE.to_string(),
        title,
        markdown: md,
        figures: Vec::new(),
        typeset: Some(html),
    })
}

/// The `<h3>` headings of the typeset page, in order, given the anchors as ids (the page's
/// titles are escaped text, so every `<h3>` is a section's heading).
fn with_ids(html: &str, anchors: &[&str]) -> String {
    let mut out = String::with_capacity(html.len() + anchors.len() * 24);
    let mut rest = html;
    for a in anchors {
        let Some(at) = rest.find("<h3>") else { break };
        out.push_str(&rest[..at]);
        out.push_str(&format!("<h3 id=\"{a}\">"));
        rest = &rest[at + 4..];
    }
    out.push_str(rest);
    out
}

/// The verification page's line in `SUMMARY.md`: after the numbered chapters, as mdBook's
/// suffix chapters are written.
pub(crate) fn summary_line(page: &SitePage) -> String {
    format!("\n---\n\n[{}]({})\n", md_text(&page.title), page.md_path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_book_page_gets_the_footer_and_a_single_page_keeps_its_section() {
        let text = "title = \"t\"\nkind = \"dh-forward\"\n[robot]\nname = \"R\"\n[[robot.links]]\njoint = \"revolute\"\na = \"L1\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"theta1\"\n";
        let p = crate::kinds::parse("t.toml", text).expect("loads");
        let solved = crate::kinds::solve(&p).expect("solves");
        let t = Templates::builtin();

        let mut single = solved.clone();
        let (md, details) = page_markdown(&t, &mut single, Lang::En, None);
        assert!(
            details.is_none() && md.contains("## Verification\n"),
            "{md}"
        );
        assert!(!md.contains("**Verified**"), "{md}");

        let mut in_book = solved.clone();
        let path = Path::new("problems/dh/one.toml");
        let (md, details) = page_markdown(&t, &mut in_book, Lang::En, Some(path));
        let d = details.expect("the details");
        assert!(!md.contains("## Verification"), "{md}");
        let v = &solved.verification;
        let footer = format!(
            "\n\n---\n\n**Verified** exactly ({} entries) and numerically ({} samples, to within $10^{{-12}}$); every formula on the page read back and proven ({} printed forms). [Details](../verification.md#dh-one)\n",
            v.exact_entries, v.numeric_samples, v.printed
        );
        assert!(md.ends_with(&footer), "{md}");
        assert_eq!(
            (d.anchor.as_str(), d.md_path.as_str()),
            ("dh-one", "dh/one.md")
        );
        assert_eq!(d.step.heading.msg, Msg::Verification);
        assert_eq!(in_book.steps.len() + 1, solved.steps.len());
    }

    #[test]
    fn headings_get_the_anchors_in_order() {
        let html = "<h2>c</h2><h3>a</h3><p>x</p><h3>b</h3>";
        assert_eq!(
            with_ids(html, &["dh-a", "dh-b"]),
            "<h2>c</h2><h3 id=\"dh-a\">a</h3><p>x</p><h3 id=\"dh-b\">b</h3>"
        );
    }
}
