//! The command line: thin; all logic lives in the library.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use kinematex::render::{json, latex, markdown};
use kinematex::{Lang, SolveError};

#[derive(Parser)]
#[command(
    name = "kinematex",
    version,
    about = "Verified closed-form robot kinematics, written up as worked solutions"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Solve one problem and print it.
    Solve {
        file: PathBuf,
        #[arg(long, value_enum, default_value = "markdown")]
        format: Format,
    },
    /// Derive and verify problems: one line a problem; non-zero exit on failure.
    Check {
        /// Problem files or folders (default: problems/).
        paths: Vec<PathBuf>,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Markdown,
    Latex,
    Json,
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    match cli.command {
        Command::Solve { file, format } => solve(&file, format),
        Command::Check { paths } => check(&paths),
    }
}

fn solve(file: &Path, format: Format) -> ExitCode {
    let problem = match kinematex::load(file) {
        Ok(p) => p,
        Err(d) => {
            eprint!("{d}");
            return ExitCode::from(2);
        }
    };
    match kinematex::solve(&problem) {
        Ok(s) => {
            let out = match format {
                Format::Markdown => markdown::markdown(&s, Lang::En),
                Format::Latex => latex::latex(&s, Lang::En),
                Format::Json => json::json(&s),
            };
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => report(file, &e),
    }
}

fn report(file: &Path, e: &SolveError) -> ExitCode {
    eprintln!("error: {e}\n  --> {}", file.display());
    match e {
        SolveError::TooLarge(_) => ExitCode::from(2),
        SolveError::Verify(_) => ExitCode::from(1),
    }
}

/// Problem files under the given paths, sorted.
fn problem_files(paths: &[PathBuf]) -> Vec<PathBuf> {
    let roots = if paths.is_empty() {
        vec![PathBuf::from("problems")]
    } else {
        paths.to_vec()
    };
    let mut out = Vec::new();
    for r in roots {
        collect(&r, &mut out);
    }
    out.sort();
    out
}

fn collect(p: &Path, out: &mut Vec<PathBuf>) {
    if p.is_dir() {
        let Ok(rd) = std::fs::read_dir(p) else { return };
        for e in rd.flatten() {
            let path = e.path();
            if path.is_dir() {
                collect(&path, out);
            } else if path.extension().is_some_and(|x| x == "toml")
                && path.file_name().is_some_and(|n| n != "book.toml")
            {
                out.push(path);
            }
        }
    } else {
        out.push(p.to_path_buf());
    }
}

fn check(paths: &[PathBuf]) -> ExitCode {
    let files = problem_files(paths);
    let (mut bad_input, mut failed) = (0, 0);
    for f in &files {
        let problem = match kinematex::load(f) {
            Ok(p) => p,
            Err(d) => {
                eprint!("{d}");
                println!("error    {}", f.display());
                bad_input += 1;
                continue;
            }
        };
        match kinematex::solve(&problem) {
            Ok(s) => println!(
                "verified {}  ({} entries exact, {} samples, max error {:.1e})",
                f.display(),
                s.verification.exact_entries,
                s.verification.numeric_samples,
                s.verification.max_error
            ),
            Err(e) => {
                println!("FAILED   {}: {e}", f.display());
                match e {
                    SolveError::TooLarge(_) => bad_input += 1,
                    SolveError::Verify(_) => failed += 1,
                }
            }
        }
    }
    println!(
        "{} problems: {} verified, {} failed, {} refused",
        files.len(),
        files.len() - failed - bad_input,
        failed,
        bad_input
    );
    if failed > 0 {
        ExitCode::from(1)
    } else if bad_input > 0 {
        ExitCode::from(2)
    } else {
        ExitCode::SUCCESS
    }
}
