//! `problems/book.toml`: the book's title, its introduction and its chapters in reading order.
//! Strict like the problem files: unknown keys, empty titles and unsafe folder names are located
//! errors, so that a typo never silently drops a chapter.
//!
//! ```toml
//! title = "Robot kinematics, worked and verified"
//!
//! [introduction]
//! title = "Introduction"
//! file = "introduction.md"   # Markdown, relative to book.toml
//!
//! [[chapter]]
//! folder = "dh"              # problems/dh/*.toml, pages in file-name order
//! title = "DH notation"
//! ```

use std::ops::Range;
use std::path::{Component, Path};

use serde::Deserialize;
use toml::Spanned;

use crate::problem::diag::{Diagnostic, Source};
use crate::problem::{MAX_FILE_BYTES, read_bounded, toml_error};
use crate::render::templates::inside;

/// The largest introduction accepted, in bytes.
pub(crate) const MAX_INTRO_BYTES: usize = 1 << 20;

/// Folder names a chapter may not take: the site lives in `html/`.
const RESERVED: &[&str] = &["html"];

/// The loaded `book.toml`, with its text kept for locating later errors.
#[derive(Clone, Debug)]
pub(crate) struct BookConfig {
    pub(crate) file: String,
    pub(crate) text: String,
    pub(crate) title: String,
    pub(crate) introduction: Introduction,
    pub(crate) chapters: Vec<ChapterConfig>,
}

/// The introduction: the book's first page.
#[derive(Clone, Debug)]
pub(crate) struct Introduction {
    pub(crate) title: String,
    /// Its file, relative to the folder of `book.toml`.
    pub(crate) file: String,
    /// Its Markdown, read from the file named in `book.toml`.
    pub(crate) markdown: String,
}

/// One chapter: a folder of problems and its title.
#[derive(Clone, Debug)]
pub(crate) struct ChapterConfig {
    pub(crate) folder: String,
    pub(crate) title: String,
    /// Where `folder` is written in `book.toml`.
    pub(crate) span: Range<usize>,
    /// A practice chapter: generated question sets instead of a folder of problems.
    pub(crate) practice: Option<PracticeConfig>,
}

/// A practice chapter: a question set a topic, drawn with a fixed seed, each question with an
/// answer page of its own.
#[derive(Clone, Debug)]
pub(crate) struct PracticeConfig {
    pub(crate) seed: u64,
    /// Questions a topic.
    pub(crate) questions: usize,
    pub(crate) topics: Vec<crate::practice::Topic>,
}

/// The most questions a topic of a practice chapter may have.
pub(crate) const MAX_PRACTICE_QUESTIONS: usize = 20;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    title: Spanned<String>,
    introduction: RawIntroduction,
    #[serde(default)]
    chapter: Vec<RawChapter>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawIntroduction {
    title: Spanned<String>,
    file: Spanned<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawChapter {
    folder: Spanned<String>,
    title: Spanned<String>,
    #[serde(default)]
    practice: Option<RawPractice>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPractice {
    seed: u64,
    questions: Spanned<i64>,
    #[serde(default)]
    topics: Option<Vec<Spanned<String>>>,
}

impl BookConfig {
    /// A diagnostic at a byte range of `book.toml`.
    pub(crate) fn error(&self, span: Range<usize>, message: impl Into<String>) -> Diagnostic {
        Source {
            file: &self.file,
            text: &self.text,
        }
        .error(span, message)
    }
}

/// Reads and checks `book.toml` at `path`, and the introduction it names.
pub(crate) fn load(path: &Path) -> Result<BookConfig, Diagnostic> {
    let file = path.display().to_string();
    let text = read_text(path, &file, MAX_FILE_BYTES).map_err(|d| {
        d.hint("a book needs problems/book.toml: its title, introduction and chapters")
    })?;
    let src = Source {
        file: &file,
        text: &text,
    };
    let raw: Raw = toml::from_str(&text).map_err(|e| toml_error(&src, &e))?;
    let title = nonempty(&src, &raw.title, "title")?;
    let intro_title = nonempty(&src, &raw.introduction.title, "introduction.title")?;
    let intro_file = &raw.introduction.file;
    let rel = Path::new(intro_file.get_ref());
    if !rel
        .components()
        .all(|c| matches!(c, Component::Normal(_) | Component::CurDir))
        || intro_file.get_ref().is_empty()
    {
        return Err(src
            .error(
                intro_file.span(),
                "the introduction must be a file beside book.toml",
            )
            .field("introduction.file")
            .expected("a relative path without `..`, such as \"introduction.md\""));
    }
    let dir = path.parent().unwrap_or(Path::new(""));
    let intro_path = dir.join(rel);
    let real_dir = if dir.as_os_str().is_empty() {
        Path::new(".").canonicalize()
    } else {
        dir.canonicalize()
    };
    if let (Ok(real_dir), true) = (real_dir, intro_path.exists()) {
        inside(&intro_path, &real_dir).map_err(|d| {
            src.error(intro_file.span(), d.message)
                .field("introduction.file")
                .expected("a Markdown file inside the folder of book.toml")
                .hint("copy the file instead of linking to it")
        })?;
    }
    let markdown = read_text(
        &intro_path,
        &intro_path.display().to_string(),
        MAX_INTRO_BYTES,
    )
    .map_err(|d| {
        src.error(intro_file.span(), d.message)
            .field("introduction.file")
            .expected("a Markdown file, UTF-8")
    })?;

    if raw.chapter.is_empty() {
        return Err(src
            .error(0..0, "the book has no chapters")
            .field("chapter")
            .expected("at least one [[chapter]] with `folder` and `title`"));
    }
    let mut chapters: Vec<ChapterConfig> = Vec::new();
    for (i, c) in raw.chapter.iter().enumerate() {
        let field = |f: &str| format!("chapter[{}].{f}", i + 1);
        let folder = c.folder.get_ref();
        let plain = !folder.is_empty()
            && !folder.starts_with('.')
            && folder
                .chars()
                .all(|ch| ch.is_ascii_alphanumeric() || ch == '-' || ch == '_');
        if !plain || RESERVED.contains(&folder.as_str()) {
            return Err(src
                .error(
                    c.folder.span(),
                    format!("`{folder}` cannot be a chapter folder"),
                )
                .field(field("folder"))
                .expected("a folder name of letters, digits, `-` and `_`, other than `html`"));
        }
        if chapters.iter().any(|p| &p.folder == folder) {
            return Err(src
                .error(
                    c.folder.span(),
                    format!("the chapter `{folder}` is listed twice"),
                )
                .field(field("folder"))
                .hint("each folder is one chapter; remove one of the two"));
        }
        let practice = match &c.practice {
            None => None,
            Some(p) => Some(practice(&src, p, &field("practice"))?),
        };
        chapters.push(ChapterConfig {
            folder: folder.clone(),
            title: nonempty(&src, &c.title, &field("title"))?,
            span: c.folder.span(),
            practice,
        });
    }
    Ok(BookConfig {
        file: file.clone(),
        text: text.clone(),
        title,
        introduction: Introduction {
            title: intro_title,
            file: intro_file.get_ref().clone(),
            markdown,
        },
        chapters,
    })
}

/// A practice chapter's settings, checked: 1 to 20 questions a topic, topics by name.
fn practice(src: &Source, p: &RawPractice, field: &str) -> Result<PracticeConfig, Diagnostic> {
    let n = *p.questions.get_ref();
    if !(1..=MAX_PRACTICE_QUESTIONS as i64).contains(&n) {
        return Err(src
            .error(
                p.questions.span(),
                format!("{n} questions a topic is out of range"),
            )
            .field(format!("{field}.questions"))
            .expected(format!(
                "a number of questions a topic from 1 to {MAX_PRACTICE_QUESTIONS}"
            )));
    }
    let mut topics = Vec::new();
    for t in p.topics.iter().flatten() {
        match crate::practice::Topic::parse(t.get_ref()) {
            Ok(topic) if !topics.contains(&topic) => topics.push(topic),
            Ok(_) => {
                return Err(src
                    .error(
                        t.span(),
                        format!("the topic `{}` is listed twice", t.get_ref()),
                    )
                    .field(format!("{field}.topics"))
                    .hint("list each topic once"));
            }
            Err(e) => {
                return Err(src
                    .error(
                        t.span(),
                        format!("there is no practice topic `{}`", t.get_ref()),
                    )
                    .field(format!("{field}.topics"))
                    .expected(format!(
                        "one of {}",
                        crate::practice::Topic::names().join(", ")
                    ))
                    .maybe_hint(e.nearest.map(|n| format!("did you mean `{n}`?"))));
            }
        }
    }
    if topics.is_empty() {
        topics = crate::practice::Topic::all();
    }
    Ok(PracticeConfig {
        seed: p.seed,
        questions: n as usize,
        topics,
    })
}

fn nonempty(src: &Source, v: &Spanned<String>, field: &str) -> Result<String, Diagnostic> {
    let t = v.get_ref().trim();
    if t.is_empty() {
        return Err(src
            .error(v.span(), format!("`{field}` is empty"))
            .field(field)
            .expected("a title of plain text"));
    }
    Ok(t.to_string())
}

/// A UTF-8 text file of at most `max` bytes, a regular file (see [`read_bounded`]).
fn read_text(path: &Path, file: &str, max: usize) -> Result<String, Diagnostic> {
    let bytes = read_bounded(path, max, "book.toml and the introduction")?;
    String::from_utf8(bytes)
        .map_err(|_| Diagnostic::file(file, format!("{file} is not valid UTF-8")))
}
