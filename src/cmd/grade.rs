//! `kinematex grade`: a student's answer against a problem.

use std::path::Path;
use std::process::ExitCode;

use super::{err, out};
use crate::GradeFormat;

pub(crate) fn run(problem: &Path, answer: &Path, format: GradeFormat) -> ExitCode {
    match kinematex::grade::grade_files(problem, answer) {
        Ok(v) => {
            let text = match format {
                GradeFormat::Text => v.text(),
                GradeFormat::Json => v.json(),
            };
            match out(&text) {
                Ok(()) => ExitCode::from(v.exit_code()),
                Err(code) => code,
            }
        }
        Err(e) => {
            err(&e.to_string());
            ExitCode::from(2)
        }
    }
}
