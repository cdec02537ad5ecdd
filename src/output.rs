//! The files a command writes with `-o` (`convert`, `codegen`): never the file it reads, and
//! always whole.
//!
//! [`not_the_input`] compares files by identity, not by name: on Unix the device and inode,
//! so a hard link, a symbolic link or another spelling of the input's path (`./x/../x.toml`)
//! is the input; elsewhere the canonical paths. [`write_whole`] writes a temporary file in the
//! target's folder and renames it onto the target, so the target is its old self or the new
//! text, never a part of it, whatever fails or stops the write.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::problem::diag::Diagnostic;

/// Whether two paths name one existing file: the same device and inode on Unix (through any
/// hard link, symbolic link or spelling), the same canonical path elsewhere.
pub fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (std::fs::metadata(a), std::fs::metadata(b)) {
            (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

/// Refuses an output (`-o OUT`) that is the input file by any name, saying `message` (what
/// would be lost), at OUT.
pub fn not_the_input(input: &Path, out: &Path, message: &str) -> Result<(), Diagnostic> {
    if !same_file(input, out) {
        return Ok(());
    }
    Err(Diagnostic::file(&out.display().to_string(), message)
        .field("-o")
        .expected(format!(
            "a file other than {} (the same file by any name is refused: a hard link, a symbolic link, another spelling of its path)",
            input.display()
        ))
        .hint("give `-o` another file, or leave it out to write to standard output"))
}

/// Writes `bytes` to `target` whole: into a temporary file in the target's folder (flushed to
/// the disk), then renamed onto the target. On any failure the target is left as it was and
/// the temporary file is removed. A symbolic link is followed: the file it names is replaced
/// and the link stays. A replaced file keeps its permissions; a new one gets the usual ones
/// (0666 less the umask). A target that is not a regular file (`/dev/null`, a FIFO) is written
/// to as it is; a folder is refused.
pub fn write_whole(target: &Path, bytes: &[u8]) -> Result<(), Diagnostic> {
    write_with(target, &mut |f: &mut File| f.write_all(bytes))
}

/// [`write_whole`], with the bytes written by `fill` (which tests make fail).
fn write_with(
    target: &Path,
    fill: &mut dyn FnMut(&mut File) -> std::io::Result<()>,
) -> Result<(), Diagnostic> {
    let shown = target.display().to_string();
    let fail = |e: std::io::Error| {
        Diagnostic::file(&shown, format!("cannot write the file: {e}"))
            .field("-o")
            .hint("the file was left as it was")
    };
    let meta = std::fs::metadata(target);
    let path: PathBuf = match &meta {
        Ok(m) if m.is_dir() => {
            return Err(Diagnostic::file(&shown, "is a folder, not a file")
                .field("-o")
                .expected("the path of a file to write"));
        }
        Ok(m) if !m.is_file() => {
            // A device or a FIFO: nothing to replace, and no folder to put a file beside it.
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(target)
                .map_err(fail)?;
            return fill(&mut f).and_then(|()| f.flush()).map_err(fail);
        }
        Ok(_) => target.canonicalize().map_err(fail)?,
        Err(_) => target.to_path_buf(),
    };
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut builder = tempfile::Builder::new();
    builder.prefix(".kinematex-").suffix(".tmp");
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
    let mut tmp = builder.tempfile_in(dir).map_err(fail)?;
    if let Ok(m) = &meta {
        tmp.as_file()
            .set_permissions(m.permissions())
            .map_err(fail)?;
    }
    fill(tmp.as_file_mut())
        .and_then(|()| tmp.as_file().sync_all())
        .map_err(fail)?;
    tmp.persist(&path).map_err(|e| fail(e.error))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entries(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_failed_write_leaves_the_target_and_no_temporary_file() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("t.c");
        std::fs::write(&target, "old").unwrap();
        // Half written, then the disk is full.
        let d = write_with(&target, &mut |f: &mut File| {
            f.write_all(b"new, half")?;
            Err(std::io::Error::other("no space left on device"))
        })
        .unwrap_err();
        assert!(d.message.contains("no space left"), "{d}");
        assert_eq!(d.file, target.display().to_string());
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "old");
        assert_eq!(entries(dir.path()), ["t.c"]);
        // Whole, it replaces the file.
        write_whole(&target, b"new").unwrap();
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "new");
        assert_eq!(entries(dir.path()), ["t.c"]);
    }

    #[cfg(unix)]
    #[test]
    fn links_are_followed_and_permissions_kept() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.c");
        std::fs::write(&real, "old").unwrap();
        std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o640)).unwrap();
        let link = dir.path().join("link.c");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        write_whole(&link, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link).unwrap().is_symlink());
        assert_eq!(std::fs::read_to_string(&real).unwrap(), "new");
        let mode = std::fs::metadata(&real).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
        // A device is written to as it is; a folder is refused.
        write_whole(Path::new("/dev/null"), b"x").unwrap();
        let d = write_whole(dir.path(), b"x").unwrap_err();
        assert!(d.message.contains("is a folder"), "{d}");
    }

    #[test]
    fn the_input_by_any_name_is_the_input() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("x.toml");
        std::fs::write(&input, "t").unwrap();
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        let other = dir.path().join("y.toml");
        std::fs::write(&other, "t").unwrap();
        // (output, the input by another name)
        let mut cases = vec![
            (input.clone(), true),
            (dir.path().join("sub/../x.toml"), true),
            (dir.path().join("./x.toml"), true),
            (other, false),
            (dir.path().join("new.toml"), false),
        ];
        #[cfg(unix)]
        {
            let hard = dir.path().join("hard.toml");
            std::fs::hard_link(&input, &hard).unwrap();
            let soft = dir.path().join("soft.toml");
            std::os::unix::fs::symlink(&input, &soft).unwrap();
            cases.extend([(hard, true), (soft, true)]);
        }
        for (out, same) in cases {
            assert_eq!(same_file(&input, &out), same, "{}", out.display());
            let r = not_the_input(&input, &out, "m");
            assert_eq!(r.is_err(), same, "{}", out.display());
        }
    }
}
