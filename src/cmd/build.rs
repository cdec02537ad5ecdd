//! `kinematex build`: the book, every problem solved, verified and written, swapped in whole.

use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

use kinematex::Lang;
use kinematex::book::{self, BuildOptions};
use kinematex::solution::{Msg, Words};

use super::{err, out, templates};

pub(crate) fn run(problems: &Path, out_dir: &Path, dir: Option<&Path>, lang: Lang) -> ExitCode {
    let templates = match templates(dir) {
        Ok(t) => t,
        Err(code) => return code,
    };
    let start = Instant::now();
    let opts = BuildOptions {
        problems,
        out: out_dir,
        templates: &templates,
        lang,
    };
    match book::build(&opts) {
        Ok(b) => {
            // The time goes to the terminal only, never into a file of the book.
            let line = Words::new(Msg::CliBuilt)
                .with("out", out_dir.display().to_string())
                .with("summary", b.summary(lang))
                .with("secs", format!("{:.2}", start.elapsed().as_secs_f64()))
                .say(lang)
                + "\n";
            out(&line).err().unwrap_or(ExitCode::SUCCESS)
        }
        Err(e) => {
            err(&e.to_string());
            err(&(Words::new(Msg::CliLeftAsItWas)
                .with("out", out_dir.display().to_string())
                .say(lang)
                + "\n"));
            ExitCode::from(e.exit_code())
        }
    }
}
