//! The book: every problem of every chapter listed in `problems/book.toml`, solved and
//! verified, written as Markdown (`SUMMARY.md`, `README.md`, a page a problem and its figures, as
//! `<chapter>/<stem>-<figure>.svg`) and
//! as an HTML site in `html/`. The whole book is assembled in memory first, then written to a
//! temporary folder beside the output and swapped in, so a failed build leaves the old book.
//!
//! Chapters come only from `book.toml`: a listed folder that does not exist, a folder of
//! problems or lessons that is not listed, or a problem file outside a chapter folder is an
//! error, so a chapter is never silently left out. Pages of a chapter, problems (`*.toml`) and
//! lessons (`*.md`, see [`crate::lesson`]) together, are in file-name order; a chapter of
//! lessons only is a chapter.

mod chapters;
mod check;
pub(crate) mod config;
mod error;
mod out;
pub(crate) mod verification;

use std::collections::BTreeMap;
use std::path::Path;

use crate::book::config::BookConfig;
use crate::kinds::Problem;
use crate::problem::diag::{Diagnostic, Source};
use crate::render::markdown::md_text;
use crate::render::site::{self, Outline, PageError, SitePage};
use crate::render::templates::{Templates, inside};
use crate::solution::{Lang, Msg, Solution, SolveError, Words};

use chapters::{Chapter, chapter_files, check_folders, has_pages, safe_name};
pub use chapters::{md_name, toml_name};
pub use check::{Checked, CheckedLesson, check_file, check_lesson};
pub(crate) use check::{check_text, page_checks};
pub use error::BuildError;
pub use out::{Book, LATEX_BOOK};
pub(crate) use out::{MARKER, write};
use out::{MARKER_TEXT, check_out};

/// What a build is asked to do.
pub struct BuildOptions<'a> {
    /// The folder of the problems, with its `book.toml`.
    pub problems: &'a Path,
    /// The output folder.
    pub out: &'a Path,
    /// The templates of the pages.
    pub templates: &'a Templates,
    /// The language of the pages.
    pub lang: Lang,
}

/// Builds the book with [`crate::solve`] and writes it to `opts.out`.
pub fn build(opts: &BuildOptions) -> Result<Book, BuildError> {
    build_with(opts, &crate::kinds::solve)
}

/// Builds the book with the given solver (tests pass one that fails) and writes it.
pub fn build_with(
    opts: &BuildOptions,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
) -> Result<Book, BuildError> {
    check_out(opts.problems, opts.out)?;
    let book = assemble(opts.problems, opts.templates, opts.lang, solve)?;
    write(&book, opts.out)?;
    Ok(book)
}

/// The whole book in memory, without writing anything.
pub(crate) fn assemble(
    problems: &Path,
    templates: &Templates,
    lang: Lang,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
) -> Result<Book, BuildError> {
    let config = config::load(&problems.join("book.toml"))?;
    let real_problems = problems.canonicalize().map_err(|e| {
        Diagnostic::file(
            &problems.display().to_string(),
            format!("cannot read the folder: {e}"),
        )
    })?;
    check_folders(problems, &config)?;
    let mut files: BTreeMap<String, Vec<u8>> = BTreeMap::new();
    let mut chapters = Vec::new();
    let mut verified = Vec::new();
    let mut lessons = 0;
    // The answer pages of every practice chapter, a chapter of their own after the last one:
    // a question set's "next" page is the next set (or the next chapter), and an answer is one
    // deliberate click away, by the link under its question.
    let mut answer_pages = Vec::new();
    for (i, ch) in config.chapters.iter().enumerate() {
        let field = format!("chapter[{}].folder", i + 1);
        let dir = problems.join(&ch.folder);
        if let Some(pc) = &ch.practice {
            if dir.is_dir() && has_pages(&dir) {
                return Err(config
                    .error(
                        ch.span.clone(),
                        format!(
                            "{} holds problems or lessons, but a practice chapter is generated",
                            dir.display()
                        ),
                    )
                    .field(field)
                    .hint("name another folder for the practice chapter, or remove `practice`")
                    .into());
            }
            let (pages, answers, details) =
                practice_pages(pc, &dir, &ch.folder, templates, lang, solve, &mut files)?;
            verified.extend(details);
            chapters.push(Chapter {
                title: ch.title.clone(),
                pages,
            });
            answer_pages.extend(answers);
            continue;
        }
        if !dir.is_dir() {
            return Err(config
                .error(
                    ch.span.clone(),
                    format!("cannot read {}: there is no such folder", dir.display()),
                )
                .field(field)
                .hint(
                    "create the folder with at least one problem or lesson, or remove the chapter",
                )
                .into());
        }
        if let Err(d) = inside(&dir, &real_problems) {
            return Err(config
                .error(ch.span.clone(), d.message)
                .field(field)
                .expected("a folder inside the problems folder")
                .hint("copy the folder instead of linking to it")
                .into());
        }
        let paths = chapter_files(&dir)?;
        if paths.is_empty() {
            return Err(config
                .error(
                    ch.span.clone(),
                    format!("{} holds no problem files and no lessons", dir.display()),
                )
                .field(field)
                .hint("add a problem (*.toml) or a lesson (*.md) to the folder, or remove the chapter")
                .into());
        }
        let mut pages = Vec::new();
        for path in paths {
            let page = if md_name(path.file_name().and_then(|n| n.to_str()).unwrap_or("")) {
                lessons += 1;
                lesson_page(&path, &ch.folder, lang, &mut files)?
            } else {
                let (page, details) =
                    problem_page(&path, &ch.folder, templates, lang, solve, &mut files)?;
                verified.extend(details);
                page
            };
            pages.push(page);
        }
        chapters.push(Chapter {
            title: ch.title.clone(),
            pages,
        });
    }
    if !answer_pages.is_empty() {
        chapters.push(Chapter {
            title: Words::new(Msg::PracticeAnswersChapter).say(lang),
            pages: answer_pages,
        });
    }

    let intro_file = problems
        .join(&config.introduction.file)
        .display()
        .to_string();
    page_checks(
        &Source {
            file: &intro_file,
            text: &config.introduction.markdown,
        },
        &config.introduction.markdown,
        0,
    )?;
    let intro = SitePage {
        md_path: "README.md".to_string(),
        source: problems
            .join(&config.introduction.file)
            .display()
            .to_string(),
        title: config.introduction.title.clone(),
        markdown: introduction(&config, &chapters, lang),
        figures: Vec::new(),
        typeset: None,
    };
    // The verification page: the details of every page's footer, after the chapters.
    let folders: Vec<(&str, &str)> = (config.chapters.iter())
        .map(|c| (c.folder.as_str(), c.title.as_str()))
        .collect();
    let verification = verification::page(&folders, &verified, lang).map_err(|e| {
        BuildError::Page(PageError {
            file: verification::PAGE.to_string(),
            message: e.to_string(),
        })
    })?;
    files.insert(
        verification.md_path.clone(),
        verification.markdown.clone().into_bytes(),
    );
    files.insert(MARKER.to_string(), MARKER_TEXT.as_bytes().to_vec());
    files.insert(
        "SUMMARY.md".to_string(),
        (summary(&config, &chapters, lang) + &verification::summary_line(&verification))
            .into_bytes(),
    );
    files.insert(intro.md_path.clone(), intro.markdown.clone().into_bytes());
    for page in chapters.iter().flat_map(|c| &c.pages) {
        files.insert(page.md_path.clone(), page.markdown.clone().into_bytes());
    }
    let outline = Outline {
        book_title: &config.title,
        intro: &intro,
        chapters: chapters
            .iter()
            .map(|c| (c.title.as_str(), c.pages.as_slice()))
            .collect(),
        appendix: std::slice::from_ref(&verification),
    };
    // The whole book as one LaTeX document, from the same Markdown pages and figures.
    let figures = |path: &str| {
        let bytes = files.get(path)?;
        String::from_utf8(bytes.clone()).ok()
    };
    let latex_book = crate::render::latex::book(
        &crate::render::latex::BookParts {
            title: &config.title,
            introduction_title: &config.introduction.title,
            introduction: &config.introduction.markdown,
            chapters: (chapters.iter())
                .map(|c| {
                    let pages = (c.pages.iter())
                        .map(|p| {
                            let folder = p.md_path.rsplit_once('/').map_or("", |(f, _)| f);
                            (folder, p.markdown.as_str())
                        })
                        .collect();
                    (c.title.as_str(), pages)
                })
                .collect(),
            appendix: vec![verification.markdown.as_str()],
            figures: &figures,
        },
        lang,
    )
    .map_err(|message| {
        BuildError::Page(PageError {
            file: LATEX_BOOK.to_string(),
            message,
        })
    })?;
    files.insert(LATEX_BOOK.to_string(), latex_book.into_bytes());
    for (path, bytes) in site::site(&outline, templates, lang).map_err(BuildError::Page)? {
        files.insert(format!("html/{path}"), bytes);
    }
    Ok(Book {
        files,
        problems: chapters.iter().map(|c| c.pages.len()).sum::<usize>() - lessons,
        lessons,
        chapters: chapters.len(),
    })
}

/// The book's practice chapter: a chapter of `book.toml` with `practice = { seed, questions,
/// topics }` is generated, not read from its folder. Each topic gets a question-set page
/// (`<folder>/<topic>.md`) and each question an answer page of its own
/// (`<folder>/<topic>-<n>.md`): the question's problem written up as `solve` writes it, with
/// the answer (the right choice and the mistake behind each wrong one) after the statement and
/// a link back to the set. Every question of a set links to its answer page; the answer pages
/// make a chapter of their own, after the book's last.
///
/// Returns the question-set pages (a set a topic), the answer pages (in the sets' order), and
/// the verification details of the answer pages.
fn practice_pages(
    pc: &config::PracticeConfig,
    dir: &Path,
    folder: &str,
    templates: &Templates,
    lang: Lang,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
    files: &mut BTreeMap<String, Vec<u8>>,
) -> Result<PracticePages, BuildError> {
    let mut pages = Vec::new();
    let mut all_answers = Vec::new();
    let mut details = Vec::new();
    for &topic in &pc.topics {
        let name = topic.name();
        let set = crate::practice::generate(&crate::practice::Options {
            topics: vec![topic],
            count: pc.questions,
            seed: pc.seed,
        })
        .map_err(|e| {
            BuildError::Input(Diagnostic::file(&dir.display().to_string(), e.to_string()))
        })?;
        let topic_title = Words::new(topic.msg()).say(lang);
        let title = Words::new(Msg::PracticeSetTitle)
            .with("topic", topic_title.clone())
            .say(lang);
        let mut md = format!(
            "# {}\n\n{}\n",
            crate::render::markdown::md_text(&title),
            Words::new(Msg::PracticeSetIntro)
                .count("n", set.questions.len())
                .with("seed", pc.seed.to_string())
                .say(lang)
        );
        let mut answers = Vec::new();
        for (i, q) in set.questions.iter().enumerate() {
            let n = i + 1;
            let stem = format!("{name}-{n}");
            md.push('\n');
            md.push_str(&crate::practice::render::question_markdown(
                q,
                n,
                "##",
                &format!("{stem}.toml"),
                lang,
            ));
            md.push_str(&format!(
                "\n{}\n",
                Words::new(Msg::PracticeToAnswer)
                    .with("link", format!("{stem}.md"))
                    .say(lang)
            ));
            let path = dir.join(format!("{stem}.toml"));
            let answer_title = Words::new(Msg::PracticeAnswerTitle)
                .with("topic", topic_title.clone())
                .with("n", n.to_string())
                .say(lang);
            let statement = format!(
                "{}\n{}\n{}\n{}\n",
                q.statement.trim(),
                crate::practice::render::choices_markdown(q, lang),
                crate::practice::render::answer_markdown(q, lang),
                Words::new(Msg::PracticeToQuestions)
                    .with("link", format!("{name}.md"))
                    .say(lang)
            );
            // The page is the question's problem solved again, as `solve` solves it: its
            // results must be the answer the set shows.
            let differs = std::cell::Cell::new(false);
            let adjust = |s: &mut Solution| {
                differs.set(s.results != q.answer);
                s.title = answer_title.clone();
                s.statement = Some(statement.clone());
            };
            let (page, d) = problem_page_of(
                &path,
                Some(&q.problem),
                folder,
                templates,
                lang,
                solve,
                files,
                &adjust,
            )?;
            if differs.get() {
                return Err(BuildError::Input(Diagnostic::file(
                    &path.display().to_string(),
                    "the answer page's results differ from the question's answer",
                )));
            }
            details.extend(d);
            answers.push(page);
        }
        let md_path = format!("{folder}/{name}.md");
        let source = dir.join(format!("{name}.md")).display().to_string();
        let typeset = page_checks(
            &Source {
                file: &source,
                text: &md,
            },
            &md,
            1,
        )?;
        pages.push(SitePage {
            md_path,
            source,
            title,
            markdown: md,
            figures: Vec::new(),
            typeset: Some(typeset),
        });
        all_answers.extend(answers);
    }
    Ok((pages, all_answers, details))
}

pub use site::MAX_PAGE_BYTES;

/// What [`practice_pages`] writes: the question sets, the answers, their verification details.
type PracticePages = (Vec<SitePage>, Vec<SitePage>, Vec<verification::Details>);

/// Reads and writes one lesson; its images go into `files` beside the page.
fn lesson_page(
    path: &Path,
    folder: &str,
    lang: Lang,
    files: &mut BTreeMap<String, Vec<u8>>,
) -> Result<SitePage, BuildError> {
    let file = path.display().to_string();
    let stem = page_stem(path, &file, ".md")?;
    let checked = check_lesson(path, lang)?;
    let lesson = checked.lesson;
    for (name, svg) in &lesson.figures {
        let at = format!("{folder}/{name}.svg");
        store_figure(files, at, svg, &file)?;
    }
    Ok(SitePage {
        md_path: format!("{folder}/{stem}.md"),
        source: file,
        title: lesson.title.clone(),
        markdown: lesson.markdown,
        figures: lesson.figures,
        typeset: Some(checked.typeset),
    })
}

/// The stem of a page's file, which names the page: letters, digits, `-`, `_` and `.`.
fn page_stem<'p>(path: &'p Path, file: &str, ext: &str) -> Result<&'p str, Diagnostic> {
    path.file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| safe_name(s))
        .ok_or_else(|| {
            Diagnostic::file(file, "this file name cannot be a page of the book").expected(format!(
                "a name of letters, digits, `-`, `_` and `.`, ending in {ext}"
            ))
        })
}

/// Keeps a page's figure at `at`, unless another page of the chapter wrote a different one
/// there.
fn store_figure(
    files: &mut BTreeMap<String, Vec<u8>>,
    at: String,
    svg: &str,
    file: &str,
) -> Result<(), BuildError> {
    if let Some(old) = files.get(&at)
        && old != svg.as_bytes()
    {
        return Err(Diagnostic::file(
            file,
            format!("another page of the chapter already wrote a different {at}"),
        )
        .hint("figure names must be unique within a chapter")
        .into());
    }
    files.insert(at, svg.as_bytes().to_vec());
    Ok(())
}

/// Loads, solves and renders one problem; its figures go into `files` beside the page. With the
/// page, the details of its verification footer.
fn problem_page(
    path: &Path,
    folder: &str,
    templates: &Templates,
    lang: Lang,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
    files: &mut BTreeMap<String, Vec<u8>>,
) -> Result<(SitePage, Option<verification::Details>), BuildError> {
    problem_page_of(path, None, folder, templates, lang, solve, files, &|_| {})
}

/// [`problem_page`] of a file on disk (`text` None) or of a problem's text named `path`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn problem_page_of(
    path: &Path,
    text: Option<&str>,
    folder: &str,
    templates: &Templates,
    lang: Lang,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
    files: &mut BTreeMap<String, Vec<u8>>,
    adjust: &dyn Fn(&mut Solution),
) -> Result<(SitePage, Option<verification::Details>), BuildError> {
    let file = path.display().to_string();
    let stem = page_stem(path, &file, ".toml")?;
    let checked = match text {
        None => check_file(path, templates, lang, solve, Some(stem))?,
        Some(t) => check_text(path, t, templates, lang, solve, Some(stem), adjust)?,
    };
    let mut checked = checked.verdict()?;
    let details = checked.details.take();
    let solution = checked.solution;
    let figures = site::figures(&solution, lang);
    for (name, svg) in &figures {
        let at = format!("{folder}/{name}.svg");
        // The book's own figures pass the one allowlist every figure of the book passes.
        let refused = crate::render::svg::sanitise::sanitise(svg).err();
        if !safe_name(name) || refused.is_some() {
            return Err(Diagnostic::file(
                &file,
                format!(
                    "the figure `{name}` cannot be part of the book{}",
                    refused.map_or(String::new(), |e| format!(": {e}"))
                ),
            )
            .expected("a file name of letters, digits, `-`, `_` and `.`, and an SVG of the figures' allowlist")
            .into());
        }
        store_figure(files, at, svg, &file)?;
    }
    let page = SitePage {
        md_path: format!("{folder}/{stem}.md"),
        source: file,
        title: solution.title.clone(),
        markdown: checked.markdown,
        figures,
        typeset: Some(checked.typeset),
    };
    Ok((page, details))
}

/// `SUMMARY.md`: the table of contents, in mdBook's format.
fn summary(config: &BookConfig, chapters: &[Chapter], lang: Lang) -> String {
    let mut out = format!("# {}\n\n", Words::new(Msg::BookContents).say(lang));
    out.push_str(&format!(
        "[{}](README.md)\n",
        md_text(&config.introduction.title)
    ));
    for ch in chapters {
        out.push_str(&format!("\n# {}\n\n", md_text(&ch.title)));
        for p in &ch.pages {
            out.push_str(&format!("- [{}]({})\n", md_text(&p.title), p.md_path));
        }
    }
    out
}

/// `README.md`: the introduction, then the contents (a code host shows it for the folder).
fn introduction(config: &BookConfig, chapters: &[Chapter], lang: Lang) -> String {
    let mut out = config.introduction.markdown.trim().to_string();
    out.push_str(&format!(
        "\n\n## {}\n",
        Words::new(Msg::BookContents).say(lang)
    ));
    for ch in chapters {
        out.push_str(&format!("\n### {}\n\n", md_text(&ch.title)));
        for p in &ch.pages {
            out.push_str(&format!("- [{}]({})\n", md_text(&p.title), p.md_path));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::check::locate;
    use super::*;

    #[test]
    fn problem_file_names() {
        // (name, a problem file in some case)
        let cases: &[(&str, bool)] = &[
            ("a.toml", true),
            ("A.TOML", true),
            ("b.Toml", true),
            (".toml", false),
            ("toml", false),
            ("a.toml.bak", false),
            ("a.tom", false),
        ];
        for &(name, is) in cases {
            assert_eq!(toml_name(name), is, "{name}");
        }
    }

    #[test]
    fn errors_are_located_where_the_text_is_written() {
        let text = "title = \"t\"\nstatement = \"a $\\\\frac{1}{$ b\"\nlit = '$\\frac{2}{$'\n";
        let src = Source {
            file: "p.toml",
            text,
        };
        // (what is sought, the place found)
        let cases: &[(&str, &str)] = &[
            ("$\\frac{1}{$", "p.toml:2:16"),
            ("$\\frac{2}{$", "p.toml:3:8"),
            ("nowhere", "--> p.toml\n"),
        ];
        for &(needle, at) in cases {
            let shown = locate(&src, needle, "m".into()).to_string();
            assert!(shown.contains(at), "{needle}: {shown}");
        }
    }

    #[test]
    fn a_page_with_a_remote_image_or_bad_math_is_refused() {
        let src = Source {
            file: "p.toml",
            text: "statement = \"![a](https://x.org/a.png) $\\\\frac{a}$\"",
        };
        let d = page_checks(&src, "![a](https://x.org/a.png)", 1).unwrap_err();
        assert!(d.message.contains("outside the book"), "{d}");
        let d = page_checks(&src, "$\\frac{a}$", 1).unwrap_err();
        assert!(d.message.contains("cannot typeset"), "{d}");
        assert!(page_checks(&src, "[a](../dh/b.md) $x$", 1).is_ok());
    }
}
