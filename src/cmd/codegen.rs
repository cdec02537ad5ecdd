//! `kinematex codegen`: the verified closed form of a problem as code.

use std::path::Path;
use std::process::ExitCode;

use super::{err, out, write_file};

/// Writes a problem's code to a file or to standard output.
pub(crate) fn run(
    file: &Path,
    lang: kinematex::codegen::Language,
    to: Option<&Path>,
    name: Option<String>,
) -> ExitCode {
    if let Some(t) = to
        && let Err(d) = kinematex::output::not_the_input(
            file,
            t,
            "the code would overwrite the problem file it is generated from",
        )
    {
        err(&d.to_string());
        return ExitCode::from(2);
    }
    let opts = kinematex::codegen::Options { lang, name };
    let code = match kinematex::codegen::codegen_file(file, &opts) {
        Ok(c) => c,
        Err(e) => {
            err(&e.to_string());
            return ExitCode::from(e.exit_code());
        }
    };
    match to {
        None => out(&code).err().unwrap_or(ExitCode::SUCCESS),
        Some(path) => write_file(path, code.as_bytes()),
    }
}
