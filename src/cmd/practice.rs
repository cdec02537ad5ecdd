//! `kinematex practice`: a set of practice questions with their proven answer key.

use std::process::ExitCode;

use kinematex::Lang;
use kinematex::problem::diag::Diagnostic;

use super::{err, out};
use crate::PracticeFormat;

pub(crate) fn run(
    topics: &[String],
    count: usize,
    seed: u64,
    format: PracticeFormat,
    lang: Lang,
) -> ExitCode {
    use kinematex::practice::{self, Options, Topic};
    let mut chosen = Vec::new();
    for t in topics {
        match Topic::parse(t) {
            Ok(t) => chosen.push(t),
            Err(e) => {
                err(&e.to_string());
                return ExitCode::from(2);
            }
        }
    }
    if count == 0 || count > practice::MAX_COUNT {
        err(
            &Diagnostic::general(format!("--count {count} is out of range"))
                .expected(format!(
                    "a number of questions from 1 to {}",
                    practice::MAX_COUNT
                ))
                .to_string(),
        );
        return ExitCode::from(2);
    }
    // One HTML page holds a bounded number of questions: refused before any is made.
    if matches!(format, PracticeFormat::Html)
        && let Err(e) = practice::html_fits(&chosen, count)
    {
        err(&e.to_string());
        return ExitCode::from(e.exit_code);
    }
    let set = match practice::generate(&Options {
        topics: chosen,
        count,
        seed,
    }) {
        Ok(s) => s,
        Err(e) => {
            err(&e.to_string());
            return ExitCode::from(e.exit_code);
        }
    };
    let text = match format {
        PracticeFormat::Markdown => practice::markdown(&set, lang),
        PracticeFormat::Json => Ok(practice::to_json(&set)),
        PracticeFormat::Html => practice::html(&set, lang),
    };
    let text = match text {
        Ok(t) => t,
        Err(e) => {
            err(&e.to_string());
            return ExitCode::from(e.exit_code);
        }
    };
    out(&text).err().unwrap_or(ExitCode::SUCCESS)
}
