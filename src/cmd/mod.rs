//! The commands, one file each (`build`, `solve`, `check`, `convert`, `codegen`, `practice`,
//! `grade`), and what they share: writing to standard output and error, the templates, the
//! `-o` files.

pub(crate) mod build;
pub(crate) mod check;
pub(crate) mod codegen;
pub(crate) mod convert;
pub(crate) mod grade;
pub(crate) mod practice;
pub(crate) mod solve;

use std::io::{ErrorKind, Write};
use std::path::Path;
use std::process::ExitCode;

use kinematex::book;
use kinematex::problem::diag::Diagnostic;
use kinematex::render::templates::Templates;

/// Writes to standard output. A reader that stops reading (`| head -1`: a broken pipe) ends
/// the command quietly with status 0; any other failure to write (a full disk, `/dev/full`)
/// is an error, status 2.
pub(crate) fn out(text: &str) -> Result<(), ExitCode> {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Err(ExitCode::SUCCESS),
        Err(e) => {
            err(&Diagnostic::general(format!("cannot write to standard output: {e}")).to_string());
            Err(ExitCode::from(2))
        }
    }
}

/// An error about a file as a whole, as the one diagnostic renderer prints it.
pub(crate) fn file_error(file: &Path, message: impl std::fmt::Display) {
    err(&Diagnostic::file(&file.display().to_string(), message.to_string()).to_string());
}

/// Writes to standard error; a failure there has nowhere to be reported.
pub(crate) fn err(text: &str) {
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}

/// The built-in templates, or those of a folder.
pub(crate) fn templates(dir: Option<&Path>) -> Result<Templates, ExitCode> {
    match dir {
        None => Ok(Templates::builtin()),
        Some(d) => Templates::load(d).map_err(|d| {
            err(&d.to_string());
            ExitCode::from(2)
        }),
    }
}

/// Writes an `-o` file whole (a temporary file beside it, then a rename): 0, or 2 with the
/// reason where it could not be written (the file left as it was).
pub(crate) fn write_file(path: &Path, bytes: &[u8]) -> ExitCode {
    match kinematex::output::write_whole(path, bytes) {
        Ok(()) => ExitCode::SUCCESS,
        Err(d) => {
            err(&d.to_string());
            ExitCode::from(2)
        }
    }
}

/// Whether a path names a lesson (`*.md`, in any case).
pub(crate) fn is_lesson(path: &Path) -> bool {
    path.file_name()
        .and_then(|n| n.to_str())
        .is_some_and(book::md_name)
}
