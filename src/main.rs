//! The command line: the flags (clap) and the dispatch to the commands, one file each in
//! `cmd/`; all logic lives in the library.

// Errors are large but rare, as in the library; boxing them would only add noise.
#![allow(clippy::result_large_err)]

mod cmd;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use kinematex::Lang;
use kinematex::problem::diag::Diagnostic;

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

/// The language of the pages and messages, as the commands that write them take it.
#[derive(clap::Args, Clone, Copy)]
struct PageLang {
    /// The language of the pages and messages (English only for now).
    #[arg(long, value_enum, default_value = "en")]
    lang: LangArg,
}

/// The languages of the catalog.
#[derive(Clone, Copy, ValueEnum)]
enum LangArg {
    En,
}

impl From<PageLang> for Lang {
    fn from(l: PageLang) -> Lang {
        match l.lang {
            LangArg::En => Lang::En,
        }
    }
}

/// The languages `codegen` writes.
#[derive(Clone, Copy, ValueEnum)]
enum CodeLang {
    Python,
    C,
    Rust,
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
        #[command(flatten)]
        page: PageLang,
    },
    /// Solve one problem and print it.
    Solve {
        file: PathBuf,
        #[arg(long, value_enum, default_value = "markdown")]
        format: Format,
        /// The file to write (default: standard output). A Markdown page's figures are written
        /// beside it; on standard output they are named, not linked.
        #[arg(short = 'o', long = "out")]
        out: Option<PathBuf>,
        /// With `--format latex`: a whole document (preamble, `\begin{document}` …
        /// `\end{document}`) that pdflatex compiles, instead of a fragment.
        #[arg(long)]
        standalone: bool,
        /// A folder whose page.md, layout.html, fragment.tex or book.css replace the built-in.
        #[arg(long)]
        templates: Option<PathBuf>,
        #[command(flatten)]
        page: PageLang,
    },
    /// Write the verified closed form of a dh-forward, jacobian, ik-spatial or dynamics problem
    /// as code: a function from the joint values (and the other symbols' values) to the 4×4
    /// transform, and to the 6×n Jacobian for a jacobian problem; for an ik-spatial problem, one
    /// function from a pose to every joint vector that reaches it; for a dynamics problem,
    /// τ(q, q̇, q̈), M(q), C(q, q̇) and G(q).
    Codegen {
        file: PathBuf,
        /// The language of the code.
        #[arg(long, value_enum)]
        lang: CodeLang,
        /// The file to write (default: standard output).
        #[arg(short = 'o', long = "out")]
        out: Option<PathBuf>,
        /// The prefix of the function names (default: the file name's stem).
        #[arg(long)]
        name: Option<String>,
    },
    /// Derive and verify problems: one line a problem; non-zero exit on failure.
    Check {
        /// Problem files or folders (default: problems/).
        paths: Vec<PathBuf>,
        /// The templates the pages are checked with, as `build --templates` uses them.
        #[arg(long)]
        templates: Option<PathBuf>,
        #[command(flatten)]
        page: PageLang,
    },
    /// Convert a DH table between the standard and the modified (Craig) convention; the
    /// converted problem file goes to standard output or OUT.
    Convert {
        file: PathBuf,
        /// The convention to convert to.
        #[arg(long, value_enum)]
        to: ConventionArg,
        /// Write the converted file here instead of to standard output.
        #[arg(short = 'o', long = "out", value_name = "OUT")]
        out: Option<PathBuf>,
    },
    /// A set of exam-style practice questions with their proven answer key.
    Practice {
        /// A topic of the questions (repeat for several; each question takes the next in
        /// turn; default: every topic): matrix-product, transform-2d, frames-3d,
        /// rotation-sequence, forward-2r, forward-3r, ik-2r, scara-forward, dh-forward,
        /// jacobian-2r, dynamics-2r, statics-2r, trajectory-cubic, ik-6r.
        #[arg(long = "topic", value_name = "T")]
        topics: Vec<String>,
        /// How many questions (1 to 10000).
        #[arg(long, default_value_t = 10, value_name = "N")]
        count: usize,
        /// The seed of the set: the same seed gives the same questions.
        #[arg(long, default_value_t = 1, value_name = "S")]
        seed: u64,
        #[arg(long, value_enum, default_value = "markdown")]
        format: PracticeFormat,
        #[command(flatten)]
        page: PageLang,
    },
    /// Grade a student's answer (a TOML file) against a problem: right (0), wrong (1, with the
    /// entries that differ and the named mistake that explains them) or bad input (2).
    Grade {
        problem: PathBuf,
        answer: PathBuf,
        #[arg(long, value_enum, default_value = "text")]
        format: GradeFormat,
    },
}

/// The DH conventions, as `--to` takes them.
#[derive(Clone, Copy, ValueEnum)]
enum ConventionArg {
    Standard,
    Modified,
}

#[derive(Clone, Copy, ValueEnum)]
enum PracticeFormat {
    Markdown,
    Html,
    /// The schema of the guide (Practice): {"seed", "questions": [{"id", "topic", "statement", "problem",
    /// "answer", "choices", "correct"}]}.
    Json,
}

#[derive(Clone, Copy, ValueEnum)]
enum GradeFormat {
    Text,
    Json,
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
            // A help text cut short by a closed pipe is no error.
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    use kinematex::codegen::Language;
    match cli.command {
        Command::Codegen {
            file,
            lang,
            out: to,
            name,
        } => {
            let code = match lang {
                CodeLang::Python => Language::Python,
                CodeLang::C => Language::C,
                CodeLang::Rust => Language::Rust,
            };
            cmd::codegen::run(&file, code, to.as_deref(), name)
        }
        Command::Build {
            problems,
            out,
            templates,
            page,
        } => cmd::build::run(&problems, &out, templates.as_deref(), page.into()),
        Command::Solve {
            file,
            format,
            out: to,
            standalone,
            templates,
            page,
        } => {
            if standalone && !matches!(format, Format::Latex) {
                cmd::err(
                    &Diagnostic::general(
                        "--standalone makes a whole LaTeX document: use it with --format latex",
                    )
                    .to_string(),
                );
                return ExitCode::from(2);
            }
            cmd::solve::run(
                &file,
                format,
                to.as_deref(),
                standalone,
                templates.as_deref(),
                page.into(),
            )
        }
        Command::Check {
            paths,
            templates,
            page,
        } => cmd::check::run(&paths, templates.as_deref(), page.into()),
        Command::Convert { file, to, out } => cmd::convert::run(&file, to, out.as_deref()),
        Command::Practice {
            topics,
            count,
            seed,
            format,
            page,
        } => cmd::practice::run(&topics, count, seed, format, page.into()),
        Command::Grade {
            problem,
            answer,
            format,
        } => cmd::grade::run(&problem, &answer, format),
    }
}
