//! The book: every problem of every chapter listed in `problems/book.toml`, solved and
//! verified, written as Markdown (`SUMMARY.md`, `README.md`, a page a problem and its figures, as
//! `<chapter>/<stem>-<figure>.svg`) and
//! as an HTML site in `html/`. The whole book is assembled in memory first, then written to a
//! temporary folder beside the output and swapped in, so a failed build leaves the old book.
//!
//! Chapters come only from `book.toml`: a listed folder that does not exist, a folder of
//! problems that is not listed, or a problem file outside a chapter folder is an error, so a
//! chapter is never silently left out. Pages of a chapter are in file-name order.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use crate::problem::diag::Diagnostic;
use crate::problem::{self, Problem};
use crate::render::book_config::{self, BookConfig};
use crate::render::site::{self, Outline, PageError, SitePage};
use crate::render::templates::Templates;
use crate::solution::{Block, Lang, Msg, Solution, SolveError, Words};

/// A whole book in memory: every file by its path relative to the output folder (with `/`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Book {
    pub files: BTreeMap<String, Vec<u8>>,
    /// Problem pages written.
    pub problems: usize,
    pub chapters: usize,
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
    /// A page's math could not be typeset (exit 2).
    #[error("error: {0}\n")]
    Page(PageError),
    /// The output could not be written (exit 2).
    #[error("error: cannot write the book: {error}\n  --> {path}\n")]
    Io { path: String, error: std::io::Error },
}

impl BuildError {
    /// The process exit code: 1 for a failed verification, 2 for everything else.
    pub fn exit_code(&self) -> u8 {
        match self {
            BuildError::Solve {
                error: SolveError::Verify(_),
                ..
            } => 1,
            _ => 2,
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
    build_with(opts, &crate::solve)
}

/// Builds the book with the given solver (tests pass one that fails) and writes it.
pub fn build_with(
    opts: &BuildOptions,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
) -> Result<Book, BuildError> {
    if let (Ok(p), Ok(o)) = (opts.problems.canonicalize(), opts.out.canonicalize())
        && p.starts_with(&o)
    {
        return Err(BuildError::Io {
            path: opts.out.display().to_string(),
            error: std::io::Error::other("the output folder holds the problems: choose another"),
        });
    }
    let book = assemble(opts.problems, opts.templates, opts.lang, solve)?;
    write(&book, opts.out)?;
    Ok(book)
}

/// A chapter read and solved.
struct Chapter {
    title: String,
    pages: Vec<SitePage>,
}

/// The whole book in memory, without writing anything.
pub fn assemble(
    problems: &Path,
    templates: &Templates,
    lang: Lang,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
) -> Result<Book, BuildError> {
    let config = book_config::load(&problems.join("book.toml"))?;
    check_folders(problems, &config)?;
    let mut files: BTreeMap<String, Vec<u8>> = BTreeMap::new();
    let mut chapters = Vec::new();
    for (i, ch) in config.chapters.iter().enumerate() {
        let field = format!("chapter[{}].folder", i + 1);
        let dir = problems.join(&ch.folder);
        let paths = toml_files(&dir).map_err(|e| {
            let d = config.error(
                ch.span.clone(),
                format!("cannot read {}: {e}", dir.display()),
            );
            d.field(field.clone())
                .hint("create the folder with at least one problem, or remove the chapter")
        })?;
        if paths.is_empty() {
            return Err(config
                .error(
                    ch.span.clone(),
                    format!("{} holds no problem files", dir.display()),
                )
                .field(field)
                .hint("add a problem (*.toml) to the folder, or remove the chapter")
                .into());
        }
        let mut pages = Vec::new();
        for path in paths {
            let page = problem_page(&path, &ch.folder, templates, lang, solve, &mut files)?;
            pages.push(page);
        }
        chapters.push(Chapter {
            title: ch.title.clone(),
            pages,
        });
    }

    let intro = SitePage {
        md_path: "README.md".to_string(),
        source: problems
            .join(&config.introduction.file)
            .display()
            .to_string(),
        title: config.introduction.title.clone(),
        markdown: introduction(&config, &chapters, lang),
        figures: Vec::new(),
    };
    files.insert(
        "SUMMARY.md".to_string(),
        summary(&config, &chapters, lang).into_bytes(),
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
    };
    for (path, bytes) in site::site(&outline, templates, lang).map_err(BuildError::Page)? {
        files.insert(format!("html/{path}"), bytes);
    }
    Ok(Book {
        files,
        problems: chapters.iter().map(|c| c.pages.len()).sum(),
        chapters: chapters.len(),
    })
}

/// Loads, solves and renders one problem; its figures go into `files` beside the page.
fn problem_page(
    path: &Path,
    folder: &str,
    templates: &Templates,
    lang: Lang,
    solve: &dyn Fn(&Problem) -> Result<Solution, SolveError>,
    files: &mut BTreeMap<String, Vec<u8>>,
) -> Result<SitePage, BuildError> {
    let file = path.display().to_string();
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| safe_name(s))
        .ok_or_else(|| {
            Diagnostic::file(&file, "this file name cannot be a page of the book")
                .expected("a name of letters, digits, `-`, `_` and `.`, ending in .toml")
        })?;
    let problem = problem::load(path)?;
    let mut solution = solve(&problem).map_err(|error| BuildError::Solve {
        file: file.clone(),
        error,
    })?;
    // A figure is saved beside the page as <stem>-<name>.svg: pages of one kind draw figures
    // of the same name, and a chapter folder holds them all.
    for block in solution.steps.iter_mut().flat_map(|s| &mut s.blocks) {
        if let Block::Figure { name, .. } = block {
            *name = format!("{stem}-{name}");
        }
    }
    let figures = site::figures(&solution);
    for (name, svg) in &figures {
        let at = format!("{folder}/{name}.svg");
        let lower = svg.to_ascii_lowercase();
        let unsafe_svg = [
            "<script",
            "<foreignobject",
            "javascript:",
            "href=\"http",
            "href=\"//",
        ]
        .iter()
        .any(|bad| lower.contains(bad));
        if !safe_name(name) || unsafe_svg {
            return Err(Diagnostic::file(
                &file,
                format!("the figure `{name}` cannot be part of the book"),
            )
            .expected("a file name of letters, digits, `-`, `_` and `.`, and an SVG without scripts or links outside the book")
            .into());
        }
        if let Some(old) = files.get(&at)
            && old != svg.as_bytes()
        {
            return Err(Diagnostic::file(
                &file,
                format!("another page of the chapter already wrote a different {at}"),
            )
            .hint("figure names must be unique within a chapter")
            .into());
        }
        files.insert(at, svg.as_bytes().to_vec());
    }
    Ok(SitePage {
        md_path: format!("{folder}/{stem}.md"),
        source: file,
        title: solution.title.clone(),
        markdown: templates.markdown(&solution, lang),
        figures,
    })
}

fn safe_name(s: &str) -> bool {
    !s.is_empty()
        && !s.starts_with('.')
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
}

/// The `*.toml` files of a folder, sorted by name.
fn toml_files(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir)? {
        let path = entry?.path();
        if path.is_file() && path.extension().is_some_and(|x| x == "toml") {
            out.push(path);
        }
    }
    out.sort();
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
            let has_problems = toml_files(&path).is_ok_and(|f| !f.is_empty());
            if !listed && has_problems {
                return Err(Diagnostic::file(
                    &config.file,
                    format!("the folder {shown} is not a chapter of the book"),
                )
                .expected("every folder of problems listed in book.toml, in reading order")
                .hint(format!(
                    "add [[chapter]] folder = \"{name}\" title = \"…\" to {}",
                    config.file
                ))
                .into());
            }
        } else if name.ends_with(".toml") && name != "book.toml" {
            return Err(
                Diagnostic::file(&shown, "a problem file outside a chapter folder")
                    .hint("move it into the folder of its chapter, problems/<chapter>/")
                    .into(),
            );
        }
    }
    Ok(())
}

/// Plain text in Markdown: every character that could start markup is escaped.
fn md_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if matches!(
            c,
            '\\' | '`' | '*' | '_' | '[' | ']' | '<' | '>' | '|' | '~' | '$' | '&'
        ) {
            out.push('\\');
        }
        out.push(c);
    }
    out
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

/// Writes the book to a temporary folder beside `out`, then swaps it in. `out` is replaced
/// whole: it holds only generated files. A folder that is neither empty nor a book (it has no
/// `SUMMARY.md`) is never replaced.
pub fn write(book: &Book, out: &Path) -> Result<(), BuildError> {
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
    // Replacing a folder that is not a book (a typo in --out) would lose its files.
    if out.exists() {
        let empty = std::fs::read_dir(out).is_ok_and(|mut d| d.next().is_none());
        if !out.is_dir() || !(empty || out.join("SUMMARY.md").is_file()) {
            return Err(BuildError::Io {
                path: out.display().to_string(),
                error: std::io::Error::other(
                    "exists and is not a book (no SUMMARY.md): refusing to replace it",
                ),
            });
        }
    }
    std::fs::create_dir_all(&parent).map_err(io(&parent))?;
    let prefix = format!(".{name}.new-");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix);
    // The new book becomes `out`: an ordinary folder (umask applies), not a private 0700 one.
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o777));
    let tmp = builder.tempdir_in(&parent).map_err(io(&parent))?;
    for (rel, bytes) in &book.files {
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
    Ok(())
}

impl fmt::Display for Book {
    /// The summary line: pages and chapters (the caller adds the time).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} pages ({} problems in {} chapter{}, and the introduction), {} files",
            self.problems + 1,
            self.problems,
            self.chapters,
            if self.chapters == 1 { "" } else { "s" },
            self.files.len()
        )
    }
}
