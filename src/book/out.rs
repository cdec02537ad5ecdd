//! The book in memory and on disk: the output folder checked before anything is built, the
//! book written to a temporary folder beside it and swapped in, stale files removed.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use super::error::BuildError;
use crate::problem::diag::Diagnostic;
use crate::solution::{Lang, Msg, Words};

/// A whole book in memory: every file by its path relative to the output folder (with `/`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Book {
    /// Every file's contents, by its path.
    pub files: BTreeMap<String, Vec<u8>>,
    /// Problem pages written.
    pub(crate) problems: usize,
    /// Lesson pages written.
    pub(crate) lessons: usize,
    pub(crate) chapters: usize,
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

/// The whole book as one LaTeX document, inside the book's folder.
pub const LATEX_BOOK: &str = "latex/book.tex";

/// The file that marks a folder as written by kinematex: only such a folder (or an empty one)
/// is ever replaced by a build.
pub(crate) const MARKER: &str = ".kinematex-book";

/// The marker's text (fixed, so that builds stay byte-identical).
pub(super) const MARKER_TEXT: &str =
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
pub(super) fn remove_stale(parent: &Path, name: &str) {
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

/// Refuses an output folder a build must not replace, before anything is built, locked or
/// created: one without a name (`.`, `/`), the problems folder or one that holds it, a folder
/// inside it (the build's lock and temporary folders would go there too), and anything that
/// exists but is not a folder that is empty or marked as a book ([`MARKER`]): a file, a device
/// (`/dev/null`), a link, a folder of other files. [`write`] checks the last again under its
/// lock.
pub(super) fn check_out(problems: &Path, out: &Path) -> Result<(), BuildError> {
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
pub(super) fn not_a_book(out: &Path) -> Option<String> {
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
pub(super) fn resolved(path: &Path) -> PathBuf {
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
