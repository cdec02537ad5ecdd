//! `kinematex check`: derive and verify problems and lessons, one line each and a summary.

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use kinematex::Lang;
use kinematex::book;
use kinematex::solution::{Msg, Words};

use super::{err, is_lesson, out, templates};

pub(crate) fn run(paths: &[PathBuf], dir: Option<&Path>, lang: Lang) -> ExitCode {
    let templates = match templates(dir) {
        Ok(t) => t,
        Err(code) => return code,
    };
    let files = problem_files(paths);
    let (mut bad_input, mut failed) = (0, 0);
    for f in &files {
        if is_lesson(f) {
            let line = match book::check_lesson(f, lang) {
                Ok(c) => {
                    Words::new(Msg::CliLessonVerified)
                        .with("file", f.display().to_string())
                        .with_words(
                            "statements",
                            Words::counted(Msg::CountStatements, c.lesson.statements),
                        )
                        .with_words(
                            "samples",
                            Words::counted(Msg::CountSampledValues, c.lesson.samples),
                        )
                        .with_words(
                            "printed",
                            Words::counted(Msg::CountPrinted, c.lesson.printed),
                        )
                        .say(lang)
                        + "\n"
                }
                Err(e) => {
                    err(&e.to_string());
                    let msg = if e.exit_code() == 1 {
                        failed += 1;
                        Msg::CliFailed
                    } else {
                        bad_input += 1;
                        Msg::CliRefused
                    };
                    Words::new(msg)
                        .with("file", f.display().to_string())
                        .say(lang)
                        + "\n"
                }
            };
            if let Err(code) = out(&line) {
                return code;
            }
            continue;
        }
        let line = match book::check_file(f, &templates, lang, &kinematex::solve, None)
            .and_then(book::Checked::verdict)
        {
            Ok(c) => {
                let v = &c.solution.verification;
                let note = if matches!(c.solution.outcome, kinematex::Outcome::Unreachable(_)) {
                    Words::new(Msg::CliAsExpected).say(lang)
                } else {
                    String::new()
                };
                Words::new(Msg::CliVerified)
                    .with("file", f.display().to_string())
                    .with_words(
                        "entries",
                        Words::counted(Msg::CountEntries, v.exact_entries),
                    )
                    .with_words(
                        "samples",
                        Words::counted(Msg::CountSamples, v.numeric_samples),
                    )
                    .with("error", format!("{:.1e}", v.max_error))
                    .with_words("printed", Words::counted(Msg::CountPrinted, v.printed))
                    .with("note", note)
                    .say(lang)
                    + "\n"
            }
            Err(e) => {
                err(&e.to_string());
                if e.exit_code() == 1 {
                    failed += 1;
                    Words::new(Msg::CliFailed)
                        .with("file", f.display().to_string())
                        .say(lang)
                        + "\n"
                } else {
                    bad_input += 1;
                    Words::new(Msg::CliRefused)
                        .with("file", f.display().to_string())
                        .say(lang)
                        + "\n"
                }
            }
        };
        if let Err(code) = out(&line) {
            return code;
        }
    }
    let lessons = files.iter().filter(|f| is_lesson(f)).count();
    let problems = Words::counted(Msg::CountProblems, files.len() - lessons);
    let checked = if lessons == 0 {
        problems
    } else if lessons == files.len() {
        Words::counted(Msg::CountLessons, lessons)
    } else {
        Words::new(Msg::CliTheseAndThose)
            .with_words("these", problems)
            .with_words("those", Words::counted(Msg::CountLessons, lessons))
    };
    let line = Words::new(Msg::CliSummary)
        .with_words("problems", checked)
        .with("verified", (files.len() - failed - bad_input).to_string())
        .with("failed", failed.to_string())
        .with("refused", bad_input.to_string())
        .say(lang)
        + "\n";
    if let Err(code) = out(&line) {
        return code;
    }
    if failed > 0 {
        ExitCode::from(1)
    } else if bad_input > 0 {
        ExitCode::from(2)
    } else {
        ExitCode::SUCCESS
    }
}

/// Problem files under the given paths, sorted, each real file once. Folders are walked
/// through symbolic links, but each real (canonical) folder is visited once, so a link that
/// points back up the tree is not followed in a loop. A name ending in `.TOML` (another case)
/// is listed too, so that it is refused with a message rather than skipped.
fn problem_files(paths: &[PathBuf]) -> Vec<PathBuf> {
    let roots = if paths.is_empty() {
        vec![PathBuf::from("problems")]
    } else {
        paths.to_vec()
    };
    let mut seen_dirs = HashSet::new();
    let mut found = Vec::new();
    for r in roots {
        collect(&r, &mut seen_dirs, &mut found);
    }
    found.sort();
    let mut seen_files = HashSet::new();
    found.retain(|p| seen_files.insert(p.canonicalize().unwrap_or_else(|_| p.clone())));
    found
}

fn collect(p: &Path, seen: &mut HashSet<PathBuf>, found: &mut Vec<PathBuf>) {
    if !p.is_dir() {
        found.push(p.to_path_buf());
        return;
    }
    let Ok(real) = p.canonicalize() else {
        found.push(p.to_path_buf());
        return;
    };
    if !seen.insert(real) {
        return;
    }
    let Ok(rd) = std::fs::read_dir(p) else {
        found.push(p.to_path_buf());
        return;
    };
    let mut entries: Vec<PathBuf> = rd.flatten().map(|e| e.path()).collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if path.is_dir() {
            collect(&path, seen, found);
        } else if (book::toml_name(name) && name != "book.toml")
            || (book::md_name(name) && has_blocks(&path))
        {
            found.push(path);
        }
    }
}

/// Whether a Markdown file is a lesson to check: it has a block of kinematex input. A file
/// that is not a regular one, or larger than a lesson may be, is listed, so that `check`
/// refuses it with a message (it is never opened to be read whole).
fn has_blocks(path: &Path) -> bool {
    use std::io::Read;
    const MAX: u64 = 1 << 20;
    match std::fs::metadata(path) {
        Ok(m) if m.is_file() && m.len() <= MAX => {}
        _ => return true,
    }
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX + 1).read_to_string(&mut text))
        .is_ok_and(|_| kinematex::lesson::has_blocks(&text))
}
