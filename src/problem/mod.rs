//! Problem files: strict TOML, one problem a file. Loading reads the common keys (`title`,
//! `kind`, `statement`), then the kind's own schema; every error is a [`Diagnostic`] that
//! names the file, the line and column, the field, what was expected and a hint.

pub(crate) mod coords;
pub mod diag;
pub(crate) mod header;

use std::ops::Range;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::lower;
use crate::algebra::parse::ExprError;
pub(crate) use diag::nearest;
pub(crate) use diag::schema::toml_error;
pub use diag::{Diagnostic, Source};

/// The largest problem file accepted, in bytes.
pub(crate) const MAX_FILE_BYTES: usize = 1 << 20;

/// The text of a problem file: a regular file of at most [`MAX_FILE_BYTES`], UTF-8.
pub(crate) fn read_problem(path: &Path) -> Result<String, Diagnostic> {
    let file = path.display().to_string();
    let bytes = read_bounded(path, MAX_FILE_BYTES, "problem files")?;
    match String::from_utf8(bytes) {
        Ok(t) => Ok(t),
        Err(e) => {
            let bytes = e.as_bytes();
            let valid = e.utf8_error().valid_up_to();
            let good = std::str::from_utf8(&bytes[..valid]).unwrap_or("");
            let src = Source {
                file: &file,
                text: good,
            };
            let d = src.error(good.len()..good.len(), "the file is not valid UTF-8");
            Err(d.hint("save the file as UTF-8"))
        }
    }
}

/// Reads a file of at most `max` bytes (`what` names such files in the message). Anything
/// that is not a regular file (a folder, a FIFO, a device, a socket) is refused before it is
/// opened, and no more than `max + 1` bytes are ever read, so `/dev/zero` or a FIFO cannot
/// make a command grow or hang.
pub(crate) fn read_bounded(path: &Path, max: usize, what: &str) -> Result<Vec<u8>, Diagnostic> {
    use std::io::Read;
    let file = path.display().to_string();
    let cannot = |e: std::io::Error| Diagnostic::file(&file, format!("cannot read the file: {e}"));
    let not_regular = |m: &std::fs::Metadata| {
        let ft = m.file_type();
        let what_it_is = if ft.is_dir() {
            "a folder"
        } else if is_special(&ft) {
            "a FIFO, socket or device"
        } else {
            "not a regular file"
        };
        Diagnostic::file(&file, format!("cannot read the file: it is {what_it_is}"))
            .expected("a regular file")
            .hint("name a file saved on disk; input from a pipe or device is not read")
    };
    let meta = std::fs::metadata(path).map_err(cannot)?;
    if !meta.is_file() {
        return Err(not_regular(&meta));
    }
    let f = std::fs::File::open(path).map_err(cannot)?;
    // The path may have been replaced between the two calls: check what was opened.
    let meta = f.metadata().map_err(cannot)?;
    if !meta.is_file() {
        return Err(not_regular(&meta));
    }
    let too_large = |n: String| {
        Diagnostic::file(
            &file,
            format!("the file is {n} bytes; {what} are at most {max}"),
        )
    };
    if meta.len() > max as u64 {
        return Err(too_large(meta.len().to_string()));
    }
    let mut bytes = Vec::new();
    f.take(max as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() > max {
        return Err(too_large(format!("more than {max}")));
    }
    Ok(bytes)
}

#[cfg(unix)]
fn is_special(ft: &std::fs::FileType) -> bool {
    use std::os::unix::fs::FileTypeExt;
    ft.is_fifo() || ft.is_socket() || ft.is_block_device() || ft.is_char_device()
}

#[cfg(not(unix))]
fn is_special(_: &std::fs::FileType) -> bool {
    false
}

#[derive(Deserialize)]
struct Lenient {
    title: Option<Spanned<toml::Value>>,
    kind: Option<Spanned<toml::Value>>,
    expect: Option<Spanned<toml::Value>>,
}

/// Checks the shared header of a file before its kind is read: the file is not empty, it has a
/// `title` and a `kind` that is a string, and `expect` only where `expecting` (kinds whose
/// files may say `expect = "unreachable"`) has the kind. Returns the kind's name.
pub(crate) fn check_header(
    src: &Source,
    kinds: &[&str],
    expecting: &[&str],
) -> Result<String, Diagnostic> {
    let (file, text) = (src.file, src.text);
    if text.trim().is_empty() {
        return Err(Diagnostic::file(file, "the file is empty")
            .expected("a problem: at least `title` and `kind`")
            .hint("see problems/dh/scara.toml for an example"));
    }
    let header: Lenient = toml::from_str(text).map_err(|e| toml_error(src, &e))?;
    let Some(kind) = header.kind else {
        return Err(src
            .error(0..0, "the problem has no `kind`")
            .field("kind")
            .expected(format!("one of: {}", kinds.join(", "))));
    };
    if header.title.is_none() {
        return Err(src
            .error(0..0, "the problem has no `title`")
            .field("title")
            .expected("a string")
            .hint("add title = \"…\" at the top"));
    }
    let kind_name = match kind.get_ref() {
        toml::Value::String(s) => s.clone(),
        _ => {
            return Err(src
                .error(kind.span(), "`kind` must be a string")
                .field("kind")
                .expected(format!("one of: {}", kinds.join(", "))));
        }
    };
    if let Some(e) = &header.expect {
        if kinds.contains(&kind_name.as_str()) && !expecting.contains(&kind_name.as_str()) {
            return Err(src
                .error(
                    e.span(),
                    format!("a `{kind_name}` problem has no `expect` key"),
                )
                .field("expect")
                .expected(format!("`expect` only in {} problems", {
                    let (last, rest) = expecting.split_last().unwrap_or((&"", &[]));
                    if rest.is_empty() {
                        last.to_string()
                    } else {
                        format!("{} and {last}", rest.join(", "))
                    }
                }))
                .hint("remove the line"));
        }
        if e.get_ref().as_str() != Some("unreachable") {
            return Err(src
                .error(e.span(), "`expect` can only be \"unreachable\"")
                .field("expect")
                .expected("expect = \"unreachable\", for a target out of reach on purpose")
                .hint("remove the line for a target that the arm reaches"));
        }
    }
    if !kinds.contains(&kind_name.as_str()) {
        return Err(unknown_kind(src, kind.span(), &kind_name, kinds));
    }
    Ok(kind_name)
}

/// The diagnostic of a `kind` that is none of `kinds`.
pub(crate) fn unknown_kind(
    src: &Source,
    span: Range<usize>,
    name: &str,
    kinds: &[&str],
) -> Diagnostic {
    let mut d = src
        .error(span, format!("unknown kind `{name}`"))
        .field("kind")
        .expected(format!("one of: {}", kinds.join(", ")));
    if let Some(near) = nearest(name, kinds) {
        d = d.hint(format!("did you mean `{near}`?"));
    }
    d
}

/// The byte range of a string value's content, given the span of the TOML value.
fn content_span(src: &Source, span: &Range<usize>, value: &str) -> Option<usize> {
    let raw = src.text.get(span.clone())?;
    let inner = raw.get(1..raw.len().checked_sub(1)?)?;
    (inner == value).then_some(span.start + 1)
}

fn expr_error(
    src: &Source,
    span: &Range<usize>,
    value: &str,
    e: ExprError,
    field: &str,
    expected: &str,
) -> Diagnostic {
    let at = match content_span(src, span, value) {
        Some(base) => base + e.span.start..base + e.span.end.max(e.span.start),
        None => span.clone(),
    };
    src.error(at, e.message)
        .field(field)
        .expected(expected)
        .maybe_hint(e.hint)
}

/// A value field (length, coordinate) as an expression.
pub(crate) fn value_field(
    src: &Source,
    v: &Spanned<String>,
    field: &str,
) -> Result<Expr, Diagnostic> {
    lower::value(v.get_ref()).map_err(|e| {
        expr_error(
            src,
            &v.span(),
            v.get_ref(),
            e,
            field,
            "an expression such as \"L1\", \"0.5\" or \"sqrt(3)/2\"",
        )
    })
}

/// An angle field.
pub(crate) fn angle_field(
    src: &Source,
    v: &Spanned<String>,
    field: &str,
) -> Result<AngleForm, Diagnostic> {
    lower::angle(v.get_ref()).map_err(|e| expr_error(src, &v.span(), v.get_ref(), e, field, "an angle: \"0\", \"90deg\", \"pi/2\", \"1.2rad\" or a symbol such as \"theta1 - 90deg\""))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_are_bounded_and_of_regular_files_only() {
        let dir = tempfile::tempdir().unwrap();
        let file = |name: &str, n: usize| {
            let p = dir.path().join(name);
            std::fs::write(&p, vec![b'x'; n]).unwrap();
            p
        };
        // (path, limit, the message, if refused)
        let cases: Vec<(std::path::PathBuf, usize, Option<&str>)> = vec![
            (file("at.toml", 10), 10, None),
            (
                file("over.toml", 11),
                10,
                Some("the file is 11 bytes; tests are at most 10"),
            ),
            (file("empty.toml", 0), 10, None),
            (dir.path().to_path_buf(), 10, Some("it is a folder")),
            (
                dir.path().join("none.toml"),
                10,
                Some("cannot read the file"),
            ),
        ];
        for (path, max, refused) in &cases {
            let got = read_bounded(path, *max, "tests");
            match refused {
                None => assert_eq!(
                    got.unwrap().len(),
                    std::fs::metadata(path).unwrap().len() as usize
                ),
                Some(says) => {
                    let d = got.unwrap_err();
                    assert!(d.message.contains(says), "{}: {d}", path.display());
                }
            }
        }
        #[cfg(unix)]
        {
            let d = read_bounded(Path::new("/dev/zero"), 10, "tests").unwrap_err();
            assert!(d.message.contains("FIFO, socket or device"), "{d}");
        }
    }
}
