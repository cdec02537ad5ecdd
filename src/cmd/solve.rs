//! `kinematex solve`: one problem or lesson, as Markdown, LaTeX, JSON or one HTML page.

use std::path::Path;
use std::process::ExitCode;

use kinematex::Lang;
use kinematex::book;
use kinematex::render::json;
use kinematex::render::latex;
use kinematex::render::site;
use kinematex::render::templates::Templates;

use super::{err, file_error, is_lesson, out, templates};
use crate::Format;

pub(crate) fn run(
    file: &Path,
    format: Format,
    standalone: bool,
    dir: Option<&Path>,
    lang: Lang,
) -> ExitCode {
    let templates = match templates(dir) {
        Ok(t) => t,
        Err(code) => return code,
    };
    if is_lesson(file) {
        return solve_lesson(file, format, standalone, &templates, lang);
    }
    // The book's verdict: loaded, solved, verified, its page typeset and its links checked.
    let checked = match book::check_file(file, &templates, lang, &kinematex::solve, None) {
        Ok(c) => c,
        Err(e) => {
            err(&e.to_string());
            return ExitCode::from(e.exit_code());
        }
    };
    let s = &checked.solution;
    let text = match format {
        Format::Markdown => checked.markdown.clone(),
        Format::Latex => match templates.latex(s, lang) {
            Ok(body) if standalone => latex::standalone(&body, lang),
            Ok(body) => body,
            Err(e) => {
                file_error(file, &e);
                return ExitCode::from(2);
            }
        },
        Format::Json => json::json(s),
        Format::Html => match site::solution_page(s, &templates, lang) {
            Ok(page) => page,
            Err(e) => {
                file_error(file, &e.message);
                return ExitCode::from(2);
            }
        },
    };
    if text.len() > book::MAX_PAGE_BYTES {
        file_error(
            file,
            format!(
                "the page is {} bytes; pages are at most {}",
                text.len(),
                book::MAX_PAGE_BYTES
            ),
        );
        return ExitCode::from(2);
    }
    if let Err(code) = out(&text) {
        return code;
    }
    // An unreachable target still has a page that explains why, but it is bad input.
    match checked.verdict() {
        Ok(_) => ExitCode::SUCCESS,
        Err(e) => {
            err(&e.to_string());
            ExitCode::from(e.exit_code())
        }
    }
}

/// A lesson's page: its Markdown, its LaTeX, or one standalone HTML page.
fn solve_lesson(
    file: &Path,
    format: Format,
    standalone: bool,
    templates: &Templates,
    lang: Lang,
) -> ExitCode {
    let checked = match book::check_lesson(file, lang) {
        Ok(c) => c,
        Err(e) => {
            err(&e.to_string());
            return ExitCode::from(e.exit_code());
        }
    };
    let text = match format {
        Format::Markdown => checked.lesson.markdown.clone(),
        Format::Html => match site::markdown_page(
            &checked.lesson.title,
            checked.lesson.markdown.clone(),
            checked.lesson.figures.clone(),
            templates,
            lang,
        ) {
            Ok(page) => page,
            Err(e) => {
                file_error(file, &e.message);
                return ExitCode::from(2);
            }
        },
        Format::Latex => {
            let figures = |url: &str| {
                let name = url.strip_suffix(".svg")?;
                (checked.lesson.figures.iter())
                    .find(|(n, _)| n == name)
                    .map(|(_, svg)| svg.clone())
            };
            let body = match latex::page(&checked.lesson.markdown, &figures) {
                Ok(body) => body,
                Err(e) => {
                    file_error(file, &e);
                    return ExitCode::from(2);
                }
            };
            if standalone {
                latex::standalone(&body, lang)
            } else {
                body
            }
        }
        Format::Json => {
            file_error(
                file,
                "a lesson is written as Markdown, LaTeX or HTML: use --format markdown, latex or html",
            );
            return ExitCode::from(2);
        }
    };
    out(&text).err().unwrap_or(ExitCode::SUCCESS)
}
