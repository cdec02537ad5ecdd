//! One page's verdict, as `check`, `solve` and `build` give it: a problem loaded, solved,
//! verified, its page written and typeset, its TeX and links checked; a lesson derived and
//! proven.

use std::path::Path;

use super::chapters::{lower_case_md, lower_case_toml};
use super::error::BuildError;
use super::verification;
use crate::kinds::Problem;
use crate::problem;
use crate::problem::diag::{Diagnostic, Source};
use crate::render::html::{leaves_site, link_targets, markdown_to_html};
use crate::render::site::MAX_PAGE_BYTES;
use crate::render::templates::Templates;
use crate::solution::{Block, Lang, Solution, SolveError};

/// A problem file read, solved, written as its Markdown page and typeset as the book would:
/// the one verdict that `check`, `solve` (every format) and `build` share.
pub struct Checked {
    /// The verified solution.
    pub solution: Solution,
    /// The page, with figure names as given (prefixed in the book).
    pub markdown: String,
    /// The page's Markdown typeset to HTML with MathML.
    pub(crate) typeset: String,
    /// Why the file is refused although its page could be written: an unreachable target that
    /// the file does not expect. `solve` prints the page, then this.
    pub(crate) refusal: Option<BuildError>,
    /// In the book: the page's verification step, moved to the verification page.
    pub(crate) details: Option<verification::Details>,
}

impl Checked {
    /// The verdict: the solution, or the refusal.
    pub fn verdict(self) -> Result<Checked, BuildError> {
        match self.refusal {
            Some(e) => Err(e),
            None => Ok(self),
        }
    }
}

/// Loads, solves, writes and typesets one problem file. `figure_prefix` renames the figures
/// (`<prefix>-<name>`), as the book stores them beside the page. Bad LaTeX or a link that
/// leaves the site is located in the problem file.
pub fn check_file(
    path: &Path,
    templates: &Templates,
    lang: Lang,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
    figure_prefix: Option<&str>,
) -> Result<Checked, BuildError> {
    lower_case_toml(path)?;
    let text = problem::read_problem(path)?;
    check_text(path, &text, templates, lang, solve, figure_prefix, &|_| {})
}

/// [`check_file`] of a problem file's text; `path` names it (in errors, and for the page's
/// place in the book). `adjust` changes the solution before its page is written (a practice
/// answer page puts the answer after the statement).
pub(crate) fn check_text(
    path: &Path,
    text: &str,
    templates: &Templates,
    lang: Lang,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
    figure_prefix: Option<&str>,
    adjust: &dyn Fn(&mut Solution),
) -> Result<Checked, BuildError> {
    let file = path.display().to_string();
    let problem = crate::kinds::parse(&file, text)?;
    let mut solution = solve(&problem).map_err(|error| BuildError::Solve {
        file: file.clone(),
        error,
    })?;
    let src = Source { file: &file, text };
    let unreachable = match &solution.outcome {
        crate::solution::Outcome::Unreachable(u) => Some(u.explain(lang)),
        crate::solution::Outcome::Verified => None,
    };
    let refusal = match (unreachable, problem.header().expect_unreachable.clone()) {
        (Some(why), None) => Some(BuildError::Unreachable {
            file: file.clone(),
            why,
        }),
        (None, Some(span)) => {
            return Err(src
                .error(
                    span,
                    "the target is within reach, but the file expects it out of reach",
                )
                .field("expect")
                .expected("expect = \"unreachable\" only for a target out of reach")
                .hint("remove the line")
                .into());
        }
        _ => None,
    };
    adjust(&mut solution);
    if let Some(prefix) = figure_prefix {
        // Pages of one kind draw figures of the same name, and a chapter folder holds them all.
        for block in solution.steps.iter_mut().flat_map(|s| &mut s.blocks) {
            if let Block::Figure { name, .. } = block {
                *name = format!("{prefix}-{name}");
            }
        }
    }
    let (markdown, details) =
        verification::page_markdown(templates, &mut solution, lang, figure_prefix.map(|_| path));
    let typeset = page_checks(&src, &markdown, 1)?;
    Ok(Checked {
        solution,
        markdown,
        typeset,
        refusal,
        details,
    })
}

/// What the book checks of a page's Markdown, located in `src` (the file it came from): its
/// size, its links and images (none may leave the site; `depth`: folders below the top) and
/// its math (typeset as the site typesets it). Returns the typeset HTML.
pub(crate) fn page_checks(
    src: &Source,
    markdown: &str,
    depth: usize,
) -> Result<String, Diagnostic> {
    if markdown.len() > MAX_PAGE_BYTES {
        return Err(Diagnostic::file(
            src.file,
            format!(
                "the page is {} bytes; pages are at most {MAX_PAGE_BYTES}",
                markdown.len()
            ),
        )
        .hint("split the problem into smaller ones"));
    }
    if let Some(url) = link_targets(markdown)
        .into_iter()
        .find(|u| leaves_site(u, depth))
    {
        return Err(locate(src, &url, format!("the link `{url}` leads outside the book"))
            .expected("a relative link or image inside the book, such as ../dh/scara.md")
            .hint("the book makes no request outside its folder: remove the link, or copy the image into the chapter folder"));
    }
    // Math reaches LaTeX only through the allowlist: a formula it refuses is refused here, so
    // that check, solve and build agree (the LaTeX writer would neutralise it).
    if let Some((formula, refusal)) = crate::render::latex::refused_math(markdown) {
        return Err(locate_tex(src, &formula, &refusal));
    }
    markdown_to_html(markdown).map_err(|e| {
        locate(src, &e.latex, e.to_string())
            .expected("LaTeX that the book can typeset: `$\\frac{1}{2}$`, `$\\theta_1$`")
            .hint("check the braces and the command names of the formula")
    })
}

/// A formula the TeX allowlist refuses, located at the refused part in the source: in the
/// formula where it is written (as is, or with the backslashes doubled, as a TOML basic string
/// writes them), else where the refused part alone is (if it is more than a character), else
/// about the whole file.
pub(super) fn locate_tex(
    src: &Source,
    formula: &str,
    refusal: &crate::render::tex::Refusal,
) -> Diagnostic {
    let at = refusal.at.clone();
    let part = &formula[at.clone()];
    let doubled = |s: &str| s.replace('\\', "\\\\");
    let as_written = [
        (formula.to_string(), at.start, part.len()),
        (
            doubled(formula),
            at.start + formula[..at.start].matches('\\').count(),
            doubled(part).len(),
        ),
    ];
    let alone = [
        (part.to_string(), 0, part.len()),
        (doubled(part), 0, doubled(part).len()),
    ];
    let found = (as_written.iter())
        .filter(|(n, _, _)| !n.trim().is_empty())
        .chain(alone.iter().filter(|(n, _, _)| n.chars().count() > 1))
        .find_map(|(n, off, len)| src.text.find(n.as_str()).map(|k| k + off..k + off + len));
    let message = refusal.message.clone();
    let d = match found {
        Some(span) => src.error(span, message),
        None => Diagnostic::file(src.file, format!("{message}, in `{formula}`")),
    };
    d.expected(crate::render::tex::EXPECTED)
        .hint(refusal.hint.clone())
}

/// A diagnostic at the first place where `needle` is written in the source (as is, or with the
/// backslashes doubled, as a TOML basic string writes them), else about the whole file.
pub(super) fn locate(src: &Source, needle: &str, message: String) -> Diagnostic {
    let doubled = needle.replace('\\', "\\\\");
    let found = [needle, doubled.as_str()]
        .into_iter()
        .filter(|n| !n.is_empty())
        .find_map(|n| src.text.find(n).map(|at| at..at + n.len()));
    match found {
        Some(span) => src.error(span, message),
        None => Diagnostic::file(src.file, message),
    }
}

/// A lesson read, derived, proven and written, and its page typeset as the book would: what
/// `check` and `build` share.
pub struct CheckedLesson {
    /// The lesson, its blocks derived and proven.
    pub lesson: crate::lesson::Lesson,
    /// The page's Markdown typeset to HTML with MathML.
    pub(crate) typeset: String,
}

/// Reads, derives, proves and typesets one lesson; its images are read from its folder. Bad
/// LaTeX or a link that leaves the site is located in the lesson.
pub fn check_lesson(path: &Path, lang: Lang) -> Result<CheckedLesson, BuildError> {
    let file = path.display().to_string();
    lower_case_md(path)?;
    let bytes = problem::read_bounded(path, problem::MAX_FILE_BYTES, "lesson files")?;
    let text = String::from_utf8(bytes).map_err(|_| {
        Diagnostic::file(&file, "the file is not valid UTF-8").hint("save the file as UTF-8")
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let lesson = crate::lesson::lesson(&file, &text, dir, lang)?;
    let src = Source {
        file: &file,
        text: &text,
    };
    let typeset = page_checks(&src, &lesson.markdown, 1)?;
    Ok(CheckedLesson { lesson, typeset })
}
