//! The chapters on disk: which files of a folder are pages, their names, and the folders
//! `book.toml` must list.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::error::BuildError;
use crate::book::config::BookConfig;
use crate::problem;
use crate::problem::diag::Diagnostic;
use crate::render::site::{self, SitePage};
use crate::render::templates::inside;

pub(super) fn safe_name(s: &str) -> bool {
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
pub(super) fn has_pages(dir: &Path) -> bool {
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
pub(super) fn chapter_files(dir: &Path) -> Result<Vec<PathBuf>, BuildError> {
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
pub(super) fn check_folders(problems: &Path, config: &BookConfig) -> Result<(), BuildError> {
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

/// A chapter read and solved.
pub(super) struct Chapter {
    pub(super) title: String,
    pub(super) pages: Vec<SitePage>,
}
