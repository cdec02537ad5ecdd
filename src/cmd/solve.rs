//! `kinematex solve`: one problem or lesson, as Markdown, LaTeX, JSON or one HTML page.

use std::path::Path;
use std::process::ExitCode;

use kinematex::Lang;
use kinematex::book;
use kinematex::render::json;
use kinematex::render::latex;
use kinematex::render::site;
use kinematex::render::templates::Templates;

use super::{err, file_error, is_lesson, out, templates, write_file};
use crate::Format;

pub(crate) fn run(
    file: &Path,
    format: Format,
    to: Option<&Path>,
    standalone: bool,
    dir: Option<&Path>,
    lang: Lang,
) -> ExitCode {
    if let Some(t) = to
        && let Err(d) = kinematex::output::not_the_input(
            file,
            t,
            "the page would overwrite the file it is made from",
        )
    {
        err(&d.to_string());
        return ExitCode::from(2);
    }
    let templates = match templates(dir) {
        Ok(t) => t,
        Err(code) => return code,
    };
    if is_lesson(file) {
        return solve_lesson(file, format, to, standalone, &templates, lang);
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
    let figures = match format {
        Format::Markdown => site::page_figures(s, lang),
        _ => Vec::new(),
    };
    if let Err(code) = emit(file, &text, &figures, None, to, lang) {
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
    to: Option<&Path>,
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
    let figures = match format {
        Format::Markdown => checked.lesson.figures.clone(),
        _ => Vec::new(),
    };
    let folder = file.parent().unwrap_or(Path::new("."));
    emit(file, &text, &figures, Some(folder), to, lang)
        .err()
        .unwrap_or(ExitCode::SUCCESS)
}

/// Writes a page: to standard output, its figures named and not linked (a Markdown page); or
/// to the file `to`, its figures (`name`, SVG) written beside it first, each whole, as
/// `<stem>-<name>.svg` after the page's file name (so pages written into one folder keep their
/// own figures), none over the problem file or a lesson's own figure in `sources`.
fn emit(
    file: &Path,
    text: &str,
    figures: &[(String, String)],
    sources: Option<&Path>,
    to: Option<&Path>,
    lang: Lang,
) -> Result<(), ExitCode> {
    let Some(to) = to else {
        return if figures.is_empty() {
            out(text)
        } else {
            out(&kinematex::render::markdown::without_figure_files(
                text, lang,
            ))
        };
    };
    let beside = to.parent().unwrap_or(Path::new("."));
    let stem: String = (to
        .file_stem()
        .map(|s| s.to_string_lossy())
        .unwrap_or_default())
    .chars()
    .map(|c| match c {
        'a'..='z' | 'A'..='Z' | '0'..='9' | '-' | '_' | '.' => c,
        _ => '-',
    })
    .collect();
    let mut page = text.to_string();
    for (name, svg) in figures {
        let written = format!("{stem}-{name}.svg");
        page = page.replace(&format!("]({name}.svg)"), &format!("]({written})"));
        let path = beside.join(&written);
        let kept = kinematex::output::not_the_input(
            file,
            &path,
            "a figure would overwrite the file the page is made from",
        )
        .and_then(|()| match sources {
            Some(folder) => figures.iter().try_for_each(|(own, _)| {
                kinematex::output::not_the_input(
                    &folder.join(format!("{own}.svg")),
                    &path,
                    "a figure would overwrite one of the lesson's own figures: write the page into another folder",
                )
            }),
            None => Ok(()),
        });
        if let Err(d) = kept {
            err(&d.to_string());
            return Err(ExitCode::from(2));
        }
        let code = write_file(&path, svg.as_bytes());
        if code != ExitCode::SUCCESS {
            return Err(code);
        }
    }
    let code = write_file(to, page.as_bytes());
    if code == ExitCode::SUCCESS {
        Ok(())
    } else {
        Err(code)
    }
}
