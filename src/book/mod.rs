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

pub(crate) mod config;
pub(crate) mod verification;

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use crate::book::config::BookConfig;
use crate::kinds::Problem;
use crate::problem;
use crate::problem::diag::{Diagnostic, Source};
use crate::render::html::{leaves_site, link_targets, markdown_to_html};
use crate::render::markdown::md_text;
use crate::render::site::{self, Outline, PageError, SitePage};
use crate::render::templates::{Templates, inside};
use crate::solution::{Block, Lang, Msg, Solution, SolveError, Words};

/// A whole book in memory: every file by its path relative to the output folder (with `/`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Book {
    pub files: BTreeMap<String, Vec<u8>>,
    /// Problem pages written.
    pub(crate) problems: usize,
    /// Lesson pages written.
    pub(crate) lessons: usize,
    pub(crate) chapters: usize,
}

/// Why a book could not be built.
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    /// A problem file, `book.toml` or a template is wrong (exit 2).
    #[error("{0}")]
    Input(Diagnostic),
    /// A problem could not be solved: a failed verification (exit 1) or too large (exit 2).
    #[error("error: {error}\n  --> {file}\n")]
    Solve { file: String, error: SolveError },
    /// A page's math could not be typeset, or a page is too large (exit 2).
    #[error("error: {0}\n")]
    Page(PageError),
    /// A formula of a lesson does not hold (exit 1).
    #[error("{0}")]
    Lesson(Diagnostic),
    /// An inverse-kinematics target is out of reach and the file does not say
    /// `expect = "unreachable"` (exit 2; `solve` still prints the page that explains why).
    #[error(
        "error: {why}\n  --> {file}\n  = hint: to keep the page, add expect = \"unreachable\" at the top of the file\n"
    )]
    Unreachable { file: String, why: String },
    /// The output could not be written (exit 2).
    #[error("error: cannot write the book: {error}\n  --> {path}\n")]
    Io { path: String, error: std::io::Error },
}

impl BuildError {
    /// The process exit code: 1 for a failed verification, 2 for everything else.
    pub fn exit_code(&self) -> u8 {
        match self {
            BuildError::Solve { error, .. } if error.is_failed_check() => 1,
            BuildError::Lesson(_) => 1,
            _ => 2,
        }
    }
}

impl From<crate::lesson::LessonError> for BuildError {
    fn from(e: crate::lesson::LessonError) -> Self {
        match e {
            crate::lesson::LessonError::Input(d) => BuildError::Input(d),
            crate::lesson::LessonError::False(d) => BuildError::Lesson(d),
        }
    }
}

impl From<Diagnostic> for BuildError {
    fn from(d: Diagnostic) -> Self {
        BuildError::Input(d)
    }
}

/// What a build is asked to do.
pub struct BuildOptions<'a> {
    pub problems: &'a Path,
    pub out: &'a Path,
    pub templates: &'a Templates,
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

/// Refuses an output folder a build must not replace, before anything is built, locked or
/// created: one without a name (`.`, `/`), the problems folder or one that holds it, a folder
/// inside it (the build's lock and temporary folders would go there too), and anything that
/// exists but is not a folder that is empty or marked as a book ([`MARKER`]): a file, a device
/// (`/dev/null`), a link, a folder of other files. [`write`] checks the last again under its
/// lock.
fn check_out(problems: &Path, out: &Path) -> Result<(), BuildError> {
    let shown = out.display().to_string();
    let refuse = |message: String, hint: String| {
        BuildError::Input(Diagnostic::file(&shown, message).field("--out").hint(hint))
    };
    if out.file_name().and_then(|n| n.to_str()).is_none() {
        return Err(refuse(
            "the output must be a folder with a name".into(),
            "give the book's folder by its name, such as `--out book`".into(),
        ));
    }
    let (p, o) = (resolved(problems), resolved(out));
    let outside = format!(
        "choose a folder outside the problems folder {}, such as `book` beside it",
        problems.display()
    );
    // The problems folder itself holds the problems too.
    if p.starts_with(&o) {
        return Err(refuse(
            format!(
                "the output folder holds the problems ({}): a build replaces it whole",
                problems.display()
            ),
            outside,
        ));
    }
    if o.starts_with(&p) {
        return Err(refuse(
            format!(
                "the output folder is inside the problems folder {}",
                problems.display()
            ),
            outside,
        ));
    }
    not_a_book(out).map_or(Ok(()), |why| {
        Err(refuse(
            why,
            "give an empty or new folder, or one a build wrote".into(),
        ))
    })
}

/// Why an existing `out` is no folder a build may replace, if it is none: neither an empty
/// folder nor one marked as a book.
fn not_a_book(out: &Path) -> Option<String> {
    let meta = std::fs::symlink_metadata(out).ok()?;
    if !meta.is_dir() {
        return Some(
            "exists and is not a folder (a file, a device or a link): refusing to replace it"
                .into(),
        );
    }
    let empty = std::fs::read_dir(out).is_ok_and(|mut d| d.next().is_none());
    let marked = std::fs::symlink_metadata(out.join(MARKER)).is_ok_and(|m| m.is_file());
    (!(empty || marked)).then(|| format!(
        "exists and is not a book written by kinematex (no {MARKER} file in it): refusing to replace it"
    ))
}

/// A path made absolute and real: its longest part that exists canonical (links followed),
/// the rest appended with `.` dropped and `..` going up, so that two spellings of one place,
/// existing or not, compare equal.
fn resolved(path: &Path) -> PathBuf {
    use std::path::Component;
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let parts: Vec<Component> = abs.components().collect();
    for i in (0..=parts.len()).rev() {
        let head: PathBuf = parts[..i].iter().collect();
        let Ok(mut real) = head.canonicalize() else {
            continue;
        };
        for c in &parts[i..] {
            match c {
                Component::ParentDir => {
                    real.pop();
                }
                Component::Normal(n) => real.push(n),
                _ => {}
            }
        }
        return real;
    }
    abs
}

/// A chapter read and solved.
struct Chapter {
    title: String,
    pages: Vec<SitePage>,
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
            let (pages, details) =
                practice_pages(pc, &dir, &ch.folder, templates, lang, solve, &mut files)?;
            verified.extend(details);
            chapters.push(Chapter {
                title: ch.title.clone(),
                pages,
            });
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
/// a link back to the set. Every question of a set links to its answer page.
///
/// The pages of a practice chapter, in reading order (each set, then its answers), with the
/// verification details of the answer pages.
fn practice_pages(
    pc: &config::PracticeConfig,
    dir: &Path,
    folder: &str,
    templates: &Templates,
    lang: Lang,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
    files: &mut BTreeMap<String, Vec<u8>>,
) -> Result<(Vec<SitePage>, Vec<verification::Details>), BuildError> {
    let mut pages = Vec::new();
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
                q, n, "##", lang,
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
        pages.extend(answers);
    }
    Ok((pages, details))
}

pub use site::MAX_PAGE_BYTES;

/// A problem file read, solved, written as its Markdown page and typeset as the book would:
/// the one verdict that `check`, `solve` (every format) and `build` share.
pub struct Checked {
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
fn locate_tex(src: &Source, formula: &str, refusal: &crate::render::tex::Refusal) -> Diagnostic {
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
fn locate(src: &Source, needle: &str, message: String) -> Diagnostic {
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

fn safe_name(s: &str) -> bool {
    !s.is_empty()
        && !s.starts_with('.')
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
}

/// Whether a file name ends in `.toml` in any case (`.TOML`, `.Toml`).
pub fn toml_name(name: &str) -> bool {
    name.len() > 5 && name[name.len() - 5..].eq_ignore_ascii_case(".toml")
}

/// Whether a file name ends in `.md` in any case (`.MD`).
pub fn md_name(name: &str) -> bool {
    name.len() > 3 && name[name.len() - 3..].eq_ignore_ascii_case(".md")
}

/// A lesson named `*.MD` (the extension in another case) is refused, rather than skipped.
pub(crate) fn lower_case_md(path: &Path) -> Result<(), Diagnostic> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    if md_name(name) && !name.ends_with(".md") {
        return Err(Diagnostic::file(
            &path.display().to_string(),
            "a lesson must end in `.md`, in lower case",
        )
        .expected("a name such as 00-reading-the-book.md")
        .hint(format!("rename it to {}.md", &name[..name.len() - 3])));
    }
    Ok(())
}

/// A problem file named `*.TOML` (the extension in another case) is refused by every command,
/// rather than skipped by one and read by another.
pub(crate) fn lower_case_toml(path: &Path) -> Result<(), Diagnostic> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    if toml_name(name) && !name.ends_with(".toml") {
        return Err(Diagnostic::file(
            &path.display().to_string(),
            "a problem file must end in `.toml`, in lower case",
        )
        .expected("a name such as scara.toml")
        .hint(format!("rename it to {}.toml", &name[..name.len() - 5])));
    }
    Ok(())
}

/// Whether a folder holds pages: problem files (`*.toml`, in any case) or lessons, directly.
/// Outside a chapter a Markdown file is a lesson when it has a block of kinematex input (as
/// `check` finds them), so that a folder of notes or drafts is no chapter and no error.
fn has_pages(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|rd| {
        rd.flatten().any(|e| {
            let name = e.file_name();
            let name = name.to_str().unwrap_or("");
            toml_name(name)
                || (md_name(name)
                    && problem::read_bounded(&e.path(), problem::MAX_FILE_BYTES, "lesson files")
                        .ok()
                        .and_then(|b| String::from_utf8(b).ok())
                        .is_some_and(|t| crate::lesson::has_blocks(&t)))
        })
    })
}

/// The problem files and lessons of a chapter folder, sorted by name. A file `*.TOML` or
/// `*.MD` (the extension in another case), a folder of problems or lessons inside the chapter,
/// a file that resolves outside the chapter through a symbolic link, or two files that would
/// write one page (`a.toml` and `A.toml`, `a.toml` and `a.md`, `index.toml` and `README.md`)
/// are located errors; other folders and files (images) are ignored.
fn chapter_files(dir: &Path) -> Result<Vec<PathBuf>, BuildError> {
    let shown = dir.display().to_string();
    let unreadable =
        |e: std::io::Error| Diagnostic::file(&shown, format!("cannot list the folder: {e}"));
    let real_dir = dir.canonicalize().map_err(unreadable)?;
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(unreadable)? {
        let path = entry.map_err(unreadable)?.path();
        let file = path.display().to_string();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if path.is_dir() {
            if has_pages(&path) {
                return Err(Diagnostic::file(
                    &file,
                    "a folder of problems or lessons inside a chapter: its pages would not be in the book",
                )
                .expected("problem files and lessons directly in the chapter folder; chapters do not nest")
                .hint("move the files up into the chapter, or make the folder a chapter of its own beside the others")
                .into());
            }
            continue;
        }
        if md_name(name) {
            lower_case_md(&path)?;
        } else if toml_name(name) {
            lower_case_toml(&path)?;
        } else {
            continue;
        }
        inside(&path, &real_dir)?;
        out.push(path);
    }
    out.sort();
    // One page a file: names that differ only in case, or map to one HTML page, collide (on a
    // case-insensitive disk they would overwrite each other).
    let mut pages: BTreeMap<String, &PathBuf> = BTreeMap::new();
    for path in &out {
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        let key = site::html_path(&format!("{stem}.md")).to_ascii_lowercase();
        if let Some(first) = pages.insert(key.clone(), path) {
            return Err(Diagnostic::file(
                &path.display().to_string(),
                format!(
                    "this file and {} would write the same page ({key})",
                    first.display()
                ),
            )
            .expected("file names that differ in more than letter case, one page a file")
            .hint("rename one of the two")
            .into());
        }
    }
    Ok(out)
}

/// Every folder of problems is a listed chapter, and no problem file lies outside them.
fn check_folders(problems: &Path, config: &BookConfig) -> Result<(), BuildError> {
    let unreadable = |e: std::io::Error| {
        Diagnostic::file(
            &problems.display().to_string(),
            format!("cannot list the folder: {e}"),
        )
    };
    let mut entries = Vec::new();
    for entry in std::fs::read_dir(problems).map_err(unreadable)? {
        entries.push(entry.map_err(unreadable)?.path());
    }
    entries.sort();
    for path in entries {
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if name.starts_with('.') {
            continue;
        }
        let shown = path.display().to_string();
        if path.is_dir() {
            let listed = config.chapters.iter().any(|c| c.folder == name);
            let has_problems = has_pages(&path);
            if !listed && has_problems {
                return Err(Diagnostic::file(
                    &config.file,
                    format!("the folder {shown} is not a chapter of the book"),
                )
                .expected(
                    "every folder of problems or lessons listed in book.toml, in reading order",
                )
                .hint(format!(
                    "add [[chapter]] folder = \"{name}\" title = \"…\" to {}",
                    config.file
                ))
                .into());
            }
        } else if toml_name(name) && name != "book.toml" {
            return Err(
                Diagnostic::file(&shown, "a problem file outside a chapter folder")
                    .hint("move it into the folder of its chapter, problems/<chapter>/")
                    .into(),
            );
        }
    }
    Ok(())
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

/// The whole book as one LaTeX document, inside the book's folder.
pub const LATEX_BOOK: &str = "latex/book.tex";

/// The file that marks a folder as written by kinematex: only such a folder (or an empty one)
/// is ever replaced by a build.
pub(crate) const MARKER: &str = ".kinematex-book";

/// The marker's text (fixed, so that builds stay byte-identical).
const MARKER_TEXT: &str =
    "This folder was written by `kinematex build` and is replaced whole by the next build.\n";

/// Writes the book to a temporary folder beside `out`, then swaps it in. `out` is replaced
/// whole: it holds only generated files. A folder that is neither empty nor marked as a book
/// (it has no [`MARKER`] file) is never replaced. Builds into one folder take turns: each
/// holds a lock on the file `.<name>.lock` beside `out` while it swaps.
pub(crate) fn write(book: &Book, out: &Path) -> Result<(), BuildError> {
    let io = |path: &Path| {
        let path = path.display().to_string();
        move |error| BuildError::Io { path, error }
    };
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let Some(name) = out.file_name().and_then(|n| n.to_str()) else {
        return Err(BuildError::Io {
            path: out.display().to_string(),
            error: std::io::Error::other("the output must be a folder with a name"),
        });
    };
    std::fs::create_dir_all(&parent).map_err(io(&parent))?;
    // Checked before the lock is taken (see `check_out`), and again under it.
    // The lock file stays: removing it would let a waiting build lock a file no one else sees.
    let lock_path = parent.join(format!(".{name}.lock"));
    let lock = std::fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(&lock_path)
        .map_err(io(&lock_path))?;
    lock.lock().map_err(io(&lock_path))?;
    // Replacing a folder that is not a book (a typo in --out) would lose its files.
    if let Some(why) = not_a_book(out) {
        return Err(BuildError::Io {
            path: out.display().to_string(),
            error: std::io::Error::other(why),
        });
    }
    let prefix = format!(".{name}.new-");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix);
    // The new book becomes `out`: an ordinary folder (umask applies), not a private 0700 one.
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o777));
    let tmp = builder.tempdir_in(&parent).map_err(io(&parent))?;
    // The marker first: a temporary folder left by a build that was stopped is then known as
    // ours, and the next build removes it.
    if let Some(bytes) = book.files.get(MARKER) {
        let path = tmp.path().join(MARKER);
        std::fs::write(&path, bytes).map_err(io(&path))?;
    }
    for (rel, bytes) in &book.files {
        if rel == MARKER {
            continue;
        }
        let path = tmp.path().join(rel);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(io(dir))?;
        }
        std::fs::write(&path, bytes).map_err(io(&path))?;
    }
    if out.exists() {
        // Two renames, as a folder cannot replace a non-empty one; the old book goes into a
        // temporary folder that is removed once the new one is in place.
        let old = tempfile::Builder::new()
            .prefix(&format!(".{name}.old-"))
            .tempdir_in(&parent)
            .map_err(io(&parent))?;
        let aside = old.path().join(name);
        std::fs::rename(out, &aside).map_err(io(out))?;
        if let Err(e) = std::fs::rename(tmp.path(), out) {
            let _ = std::fs::rename(&aside, out);
            return Err(io(out)(e));
        }
    } else {
        std::fs::rename(tmp.path(), out).map_err(io(out))?;
    }
    let _ = tmp.keep();
    remove_stale(&parent, name);
    drop(lock);
    Ok(())
}

/// Removes what builds into `<parent>/<name>` that were stopped (killed, a power cut) left
/// beside it, once a build has swapped its book in (under the lock, so no other build is
/// writing): a `.<name>.old-XXXXXX` folder that holds only the previous book (a folder
/// `<name>` with the [`MARKER`] file) or nothing, and a `.<name>.new-XXXXXX` folder that holds
/// the marker (written first) or nothing. Anything else, or another name, is not provably
/// ours and is left alone; links are never followed.
fn remove_stale(parent: &Path, name: &str) {
    let is_dir = |p: &Path| std::fs::symlink_metadata(p).is_ok_and(|m| m.is_dir());
    let is_file = |p: &Path| std::fs::symlink_metadata(p).is_ok_and(|m| m.is_file());
    let (old, new) = (format!(".{name}.old-"), format!(".{name}.new-"));
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    for e in entries.flatten() {
        let file = e.file_name();
        let Some(f) = file.to_str() else {
            continue;
        };
        let (aside, random) = match (f.strip_prefix(&old), f.strip_prefix(&new)) {
            (Some(r), _) => (true, r),
            (_, Some(r)) => (false, r),
            _ => continue,
        };
        // tempfile's names: the prefix and six random letters or digits.
        if random.len() != 6 || !random.chars().all(|c| c.is_ascii_alphanumeric()) {
            continue;
        }
        let path = e.path();
        if !is_dir(&path) {
            continue;
        }
        let Ok(inside) = std::fs::read_dir(&path) else {
            continue;
        };
        let inside: Vec<_> = inside.flatten().take(2).map(|e| e.file_name()).collect();
        let ours = match inside.as_slice() {
            [] => true,
            [one] if aside => {
                one.to_str() == Some(name)
                    && is_dir(&path.join(name))
                    && is_file(&path.join(name).join(MARKER))
            }
            _ => !aside && is_file(&path.join(MARKER)),
        };
        if ours {
            let _ = std::fs::remove_dir_all(&path);
        }
    }
}

impl Book {
    /// The summary line: pages and chapters (the caller adds the time).
    pub fn summary(&self, lang: Lang) -> String {
        let problems = Words::counted(Msg::CountProblems, self.problems);
        let problems = if self.lessons == 0 {
            problems
        } else {
            Words::new(Msg::CliTheseAndThose)
                .with_words("these", problems)
                .with_words("those", Words::counted(Msg::CountLessons, self.lessons))
        };
        Words::new(Msg::CliBookSummary)
            // The introduction and the verification page besides the problems and lessons.
            .with_words(
                "pages",
                Words::counted(Msg::CountPages, self.problems + self.lessons + 2),
            )
            .with_words("problems", problems)
            .with_words(
                "chapters",
                Words::counted(Msg::CountChapters, self.chapters),
            )
            .with_words("files", Words::counted(Msg::CountFiles, self.files.len()))
            .say(lang)
    }
}

impl fmt::Display for Book {
    /// The summary line in English.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.summary(Lang::En))
    }
}

#[cfg(test)]
mod tests {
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
