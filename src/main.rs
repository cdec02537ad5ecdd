//! The command line: thin; all logic lives in the library.

// Errors are large but rare, as in the library; boxing them would only add noise.
#![allow(clippy::result_large_err)]

use std::collections::HashSet;
use std::io::{ErrorKind, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand, ValueEnum};

use kinematex::Lang;
use kinematex::book::{self, BuildOptions};
use kinematex::render::json;
use kinematex::render::latex;
use kinematex::render::site;
use kinematex::render::templates::Templates;
use kinematex::solution::{Msg, Words};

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
    /// Write the verified closed form of a dh-forward or jacobian problem as code: a function
    /// from the joint values (and the other symbols' values) to the 4×4 transform, and to the
    /// 6×n Jacobian for a jacobian problem.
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
        /// jacobian-2r.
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
    /// The schema of the README: {"seed", "questions": [{"id", "topic", "statement", "problem",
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
            codegen(&file, code, to.as_deref(), name)
        }
        Command::Build {
            problems,
            out,
            templates,
            page,
        } => build(&problems, &out, templates.as_deref(), page.into()),
        Command::Solve {
            file,
            format,
            standalone,
            templates,
            page,
        } => {
            if standalone && !matches!(format, Format::Latex) {
                err(
                    "error: --standalone makes a whole LaTeX document: use it with --format latex\n",
                );
                return ExitCode::from(2);
            }
            solve(&file, format, standalone, templates.as_deref(), page.into())
        }
        Command::Check {
            paths,
            templates,
            page,
        } => check(&paths, templates.as_deref(), page.into()),
        Command::Convert { file, to, out } => convert(&file, to, out.as_deref()),
        Command::Practice {
            topics,
            count,
            seed,
            format,
            page,
        } => practice(&topics, count, seed, format, page.into()),
        Command::Grade {
            problem,
            answer,
            format,
        } => grade(&problem, &answer, format),
    }
}

/// Converts a problem file's DH table and writes the converted file.
fn convert(file: &Path, to: ConventionArg, target: Option<&Path>) -> ExitCode {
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

/// Writes a problem's code to a file or to standard output.
fn codegen(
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

/// Writes an `-o` file whole (a temporary file beside it, then a rename): 0, or 2 with the
/// reason where it could not be written (the file left as it was).
fn write_file(path: &Path, bytes: &[u8]) -> ExitCode {
    match kinematex::output::write_whole(path, bytes) {
        Ok(()) => ExitCode::SUCCESS,
        Err(d) => {
            err(&d.to_string());
            ExitCode::from(2)
        }
    }
}

fn grade(problem: &Path, answer: &Path, format: GradeFormat) -> ExitCode {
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

fn practice(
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
        err(&format!(
            "error: --count {count} is out of range\n  = expected: a number of questions from 1 to {}\n",
            practice::MAX_COUNT
        ));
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

/// Writes to standard output. A reader that stops reading (`| head -1`: a broken pipe) ends
/// the command quietly with status 0; any other failure to write (a full disk, `/dev/full`)
/// is an error, status 2.
fn out(text: &str) -> Result<(), ExitCode> {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Err(ExitCode::SUCCESS),
        Err(e) => {
            err(&format!("error: cannot write to standard output: {e}\n"));
            Err(ExitCode::from(2))
        }
    }
}

/// Writes to standard error; a failure there has nowhere to be reported.
fn err(text: &str) {
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}

/// The built-in templates, or those of a folder.
fn templates(dir: Option<&Path>) -> Result<Templates, ExitCode> {
    match dir {
        None => Ok(Templates::builtin()),
        Some(d) => Templates::load(d).map_err(|d| {
            err(&d.to_string());
            ExitCode::from(2)
        }),
    }
}

fn build(problems: &Path, out_dir: &Path, dir: Option<&Path>, lang: Lang) -> ExitCode {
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

fn solve(
    file: &Path,
    format: Format,
    standalone: bool,
    dir: Option<&Path>,
    lang: Lang,
) -> ExitCode {
    let templates = match templates(dir) {
        Ok(t) => t,
        Err(code) => return code,
    };
    if is_lesson(file) {
        return solve_lesson(file, format, standalone, &templates, lang);
    }
    // The book's verdict: loaded, solved, verified, its page typeset and its links checked.
    let checked = match book::check_file(file, &templates, lang, &kinematex::solve, None) {
        Ok(c) => c,
        Err(e) => {
            err(&e.to_string());
            return ExitCode::from(e.exit_code());
        }
    };
    let s = &checked.solution;
    let text = match format {
        Format::Markdown => checked.markdown.clone(),
        Format::Latex => match templates.latex(s, lang) {
            Ok(body) if standalone => latex::standalone(&body, lang),
            Ok(body) => body,
            Err(e) => {
                err(&format!("error: {e}\n  --> {}\n", file.display()));
                return ExitCode::from(2);
            }
        },
        Format::Json => json::json(s),
        Format::Html => match site::solution_page(s, &templates, lang) {
            Ok(page) => page,
            Err(e) => {
                err(&format!("error: {}\n  --> {}\n", e.message, file.display()));
                return ExitCode::from(2);
            }
        },
    };
    if text.len() > book::MAX_PAGE_BYTES {
        err(&format!(
            "error: the page is {} bytes; pages are at most {}\n  --> {}\n",
            text.len(),
            book::MAX_PAGE_BYTES,
            file.display()
        ));
        return ExitCode::from(2);
    }
    if let Err(code) = out(&text) {
        return code;
    }
    // An unreachable target still has a page that explains why, but it is bad input.
    match checked.verdict() {
        Ok(_) => ExitCode::SUCCESS,
        Err(e) => {
            err(&e.to_string());
            ExitCode::from(e.exit_code())
        }
    }
}

/// A lesson's page: its Markdown, its LaTeX, or one standalone HTML page.
fn solve_lesson(
    file: &Path,
    format: Format,
    standalone: bool,
    templates: &Templates,
    lang: Lang,
) -> ExitCode {
    let checked = match book::check_lesson(file, lang) {
        Ok(c) => c,
        Err(e) => {
            err(&e.to_string());
            return ExitCode::from(e.exit_code());
        }
    };
    let text = match format {
        Format::Markdown => checked.lesson.markdown.clone(),
        Format::Html => match site::markdown_page(
            &checked.lesson.title,
            checked.lesson.markdown.clone(),
            checked.lesson.figures.clone(),
            templates,
            lang,
        ) {
            Ok(page) => page,
            Err(e) => {
                err(&format!("error: {}\n  --> {}\n", e.message, file.display()));
                return ExitCode::from(2);
            }
        },
        Format::Latex => {
            let figures = |url: &str| {
                let name = url.strip_suffix(".svg")?;
                (checked.lesson.figures.iter())
                    .find(|(n, _)| n == name)
                    .map(|(_, svg)| svg.clone())
            };
            let body = match latex::page(&checked.lesson.markdown, &figures) {
                Ok(body) => body,
                Err(e) => {
                    err(&format!("error: {e}\n  --> {}\n", file.display()));
                    return ExitCode::from(2);
                }
            };
            if standalone {
                latex::standalone(&body, lang)
            } else {
                body
            }
        }
        Format::Json => {
            err(&format!(
                "error: a lesson is written as Markdown, LaTeX or HTML: use --format markdown, latex or html\n  --> {}\n",
                file.display()
            ));
            return ExitCode::from(2);
        }
    };
    out(&text).err().unwrap_or(ExitCode::SUCCESS)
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

/// Whether a path names a lesson (`*.md`, in any case).
fn is_lesson(path: &Path) -> bool {
    path.file_name()
        .and_then(|n| n.to_str())
        .is_some_and(book::md_name)
}

fn check(paths: &[PathBuf], dir: Option<&Path>, lang: Lang) -> ExitCode {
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
