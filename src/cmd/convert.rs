//! `kinematex convert`: a DH table in the other convention, proven equal.

use std::path::Path;
use std::process::ExitCode;

use super::{err, out, write_file};
use crate::ConventionArg;

/// Converts a problem file's DH table and writes the converted file.
pub(crate) fn run(file: &Path, to: ConventionArg, target: Option<&Path>) -> ExitCode {
    use kinematex::kinematics::dh::Convention;
    let to = match to {
        ConventionArg::Standard => Convention::Standard,
        ConventionArg::Modified => Convention::Modified,
    };
    if let Some(t) = target
        && let Err(d) = kinematex::output::not_the_input(
            file,
            t,
            "the converted file would overwrite the file it is converted from",
        )
    {
        err(&d.to_string());
        return ExitCode::from(2);
    }
    let converted = match kinematex::convert::convert_file(file, to) {
        Ok(c) => c,
        Err(e) => {
            err(&e.to_string());
            return ExitCode::from(e.exit_code());
        }
    };
    match target {
        None => out(&converted.text).err().unwrap_or(ExitCode::SUCCESS),
        Some(t) => write_file(t, converted.text.as_bytes()),
    }
}
