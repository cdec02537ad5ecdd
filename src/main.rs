//! The command line: thin; all logic lives in the library.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand, ValueEnum};

use kinematex::render::book::{self, BuildOptions};
use kinematex::render::json;
use kinematex::render::site;
use kinematex::render::templates::Templates;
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
    /// Build the book: every problem solved, verified and written as Markdown and HTML.
    Build {
        /// The problems: book.toml and one folder a chapter.
        #[arg(long, default_value = "problems")]
        problems: PathBuf,
        /// The book's folder (replaced whole); the HTML site goes into its html/.
        #[arg(long, default_value = "book")]
        out: PathBuf,
        /// A folder whose page.md, layout.html, fragment.tex or book.css replace the built-in.
        #[arg(long)]
        templates: Option<PathBuf>,
    },
    /// Solve one problem and print it.
    Solve {
        file: PathBuf,
        #[arg(long, value_enum, default_value = "markdown")]
        format: Format,
        /// A folder whose page.md, layout.html, fragment.tex or book.css replace the built-in.
        #[arg(long)]
        templates: Option<PathBuf>,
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
    /// One standalone HTML page, MathML, the stylesheet inline.
    Html,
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
        Command::Build {
            problems,
            out,
            templates,
        } => build(&problems, &out, templates.as_deref()),
        Command::Solve {
            file,
            format,
            templates,
        } => solve(&file, format, templates.as_deref()),
        Command::Check { paths } => check(&paths),
    }
}

/// The built-in templates, or those of a folder.
fn templates(dir: Option<&Path>) -> Result<Templates, ExitCode> {
    match dir {
        None => Ok(Templates::builtin()),
        Some(d) => Templates::load(d).map_err(|d| {
            eprint!("{d}");
            ExitCode::from(2)
        }),
    }
}

fn build(problems: &Path, out: &Path, dir: Option<&Path>) -> ExitCode {
    let templates = match templates(dir) {
        Ok(t) => t,
        Err(code) => return code,
    };
    let start = Instant::now();
    let opts = BuildOptions {
        problems,
        out,
        templates: &templates,
        lang: Lang::En,
    };
    match book::build(&opts) {
        Ok(b) => {
            // The time goes to the terminal only, never into a file of the book.
            println!(
                "built {}: {b}, in {:.2} s",
                out.display(),
                start.elapsed().as_secs_f64()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprint!("{e}");
            eprintln!("the book in {} was left as it was", out.display());
            ExitCode::from(e.exit_code())
        }
    }
}

fn solve(file: &Path, format: Format, dir: Option<&Path>) -> ExitCode {
    let templates = match templates(dir) {
        Ok(t) => t,
        Err(code) => return code,
    };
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
                Format::Markdown => templates.markdown(&s, Lang::En),
                Format::Latex => templates.latex(&s, Lang::En),
                Format::Json => json::json(&s),
                Format::Html => match site::solution_page(&s, &templates, Lang::En) {
                    Ok(page) => page,
                    Err(e) => {
                        eprintln!("error: {e}\n  --> {}", file.display());
                        return ExitCode::from(2);
                    }
                },
            };
            print!("{out}");
            // An unreachable target still has a page that explains why, but it is bad input.
            if let Some(why) = kinematex::unreachable(&s) {
                eprintln!("error: {why}\n  --> {}", file.display());
                return ExitCode::from(2);
            }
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
                "verified {}  ({} entries exact, {} samples, max error {:.1e}, {} printed forms read back)",
                f.display(),
                s.verification.exact_entries,
                s.verification.numeric_samples,
                s.verification.max_error,
                s.verification.printed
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
