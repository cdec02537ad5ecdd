//! TeX injections (the corpus `tests/fixtures/hostile/tex/cases.toml`): each refused where it
//! is written as a formula, in a problem's statement, a lesson and the book's introduction, by
//! `check`, `solve` (every format) and `build` alike (exit 2, at its line and column); accepted
//! and printed as written in a title and in prose. Then pdflatex (-no-shell-escape) compiles,
//! beside a file `secret.txt`, the LaTeX writer's output of every case (refused or not), the
//! standalone pages and the whole book of the accepted ones: the secret's text must reach
//! neither the PDF (read with pdftotext) nor the log, the file must not be opened, and no file
//! may be written but pdflatex's own.

use std::path::{Path, PathBuf};

use crate::common::{names_in, require_or_skip, root, run};
use crate::latex_compiles::pdflatex;

struct Case {
    name: String,
    tex: String,
    refused: bool,
    /// The refused part, as written in `tex`.
    at: Option<String>,
    /// Refused at the `$` that opens it (Markdown reads no formula there).
    at_dollar: bool,
}

fn cases() -> Vec<Case> {
    let path = root().join("tests/fixtures/hostile/tex/cases.toml");
    let doc: toml::Table = toml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let cases: Vec<Case> = doc["case"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| Case {
            name: c["name"].as_str().unwrap().to_string(),
            tex: c["tex"].as_str().unwrap().to_string(),
            refused: c["refused"].as_bool().unwrap(),
            at: c.get("at").map(|a| a.as_str().unwrap().to_string()),
            at_dollar: c.get("at_dollar").is_some_and(|a| a.as_bool().unwrap()),
        })
        .collect();
    assert!(cases.len() >= 30, "the corpus has {} cases", cases.len());
    cases
}

/// The case as a formula in Markdown: inline, or display when it spans lines.
fn formula(tex: &str) -> String {
    if tex.contains('\n') {
        format!("\n$$\n{tex}\n$$\n")
    } else {
        format!("${tex}$")
    }
}

/// A small problem file (a 1×1 matrix product) with this title and statement.
fn problem(title: &str, statement: &str) -> String {
    format!(
        "title = '{title}'\nkind = \"matrix-product\"\nstatement = '''\n{statement}\n'''\n\n\
         [[matrices]]\nname = \"A\"\nrows = [[\"a1\"]]\n\n[[matrices]]\nname = \"B\"\nrows = [[\"b1\"]]\n"
    )
}

fn lesson(heading: &str, body: &str) -> String {
    format!("# {heading}\n\n{body}\n\n```kinematex\n1 + 1 = 2\n```\n")
}

/// A book in `dir`: book.toml with this title, the introduction, one chapter `c` with these
/// files.
fn book_in(dir: &Path, title: &str, introduction: &str, chapter: &str, files: &[(&str, &str)]) {
    std::fs::create_dir_all(dir.join("c")).unwrap();
    std::fs::write(
        dir.join("book.toml"),
        format!(
            "title = '{title}'\n\n[introduction]\ntitle = '{title}'\nfile = \"introduction.md\"\n\n\
             [[chapter]]\nfolder = \"c\"\ntitle = '{chapter}'\n"
        ),
    )
    .unwrap();
    std::fs::write(dir.join("introduction.md"), introduction).unwrap();
    for (name, text) in files {
        std::fs::write(dir.join("c").join(name), text).unwrap();
    }
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `file:line:column` of the case's refused part, in `text` (the file as written).
fn location(file: &str, text: &str, case: &Case) -> String {
    let at = case
        .at
        .as_deref()
        .expect("a refused case names the part refused");
    let start = text
        .find(case.tex.as_str())
        .expect("the formula in the file");
    let offset = if case.at_dollar {
        start - 1
    } else {
        start
            + (case.tex.find(at)).unwrap_or_else(|| panic!("{}: `{at}` not in the case", case.name))
    };
    let line = text[..offset].matches('\n').count() + 1;
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let column = text[line_start..offset].chars().count() + 1;
    format!("{file}:{line}:{column}")
}

#[test]
fn formulas_are_refused_in_statements_lessons_and_the_introduction() {
    let tmp = tempfile::tempdir().unwrap();
    let fine = problem("Fine", "A product.");
    let mut wrong = Vec::new();
    let mut written = Vec::new();
    for (k, case) in cases().iter().enumerate() {
        let dir = tmp.path().join(format!("case-{k}"));
        std::fs::create_dir_all(&dir).unwrap();
        let want = if case.refused { 2 } else { 0 };
        let verdict = |what: &str, o: &std::process::Output, file: &str, text: &str| {
            let err = stderr(o);
            if o.status.code() != Some(want) {
                return Some(format!(
                    "{} ({what}): exit {:?}, expected {want}\n{err}",
                    case.name,
                    o.status.code()
                ));
            }
            let at = case.refused.then(|| location(file, text, case))?;
            (!err.contains(&format!("--> {at}")))
                .then(|| format!("{} ({what}): not located at {at}\n{err}", case.name))
        };
        let mut expect = |what: &str, o: &std::process::Output, file: &str, text: &str| {
            wrong.extend(verdict(what, o, file, text));
        };

        // In a problem's statement: check, solve in every format, build.
        let text = problem("Injection", &format!("A formula: {}.", formula(&case.tex)));
        let path = dir.join("p.toml");
        std::fs::write(&path, &text).unwrap();
        let file = path.display().to_string();
        expect("check", &run(&["check", s(&path)]), &file, &text);
        for format in ["markdown", "latex", "json", "html"] {
            let o = run(&["solve", "--format", format, s(&path)]);
            expect(&format!("solve --format {format}"), &o, &file, &text);
        }
        let o = run(&["solve", "--format", "latex", "--standalone", s(&path)]);
        expect("solve --standalone", &o, &file, &text);

        // In a lesson.
        let lesson_text = lesson("A lesson", &format!("A formula: {}.", formula(&case.tex)));
        let lesson_path = dir.join("l.md");
        std::fs::write(&lesson_path, &lesson_text).unwrap();
        let lesson_file = lesson_path.display().to_string();
        expect(
            "check lesson",
            &run(&["check", s(&lesson_path)]),
            &lesson_file,
            &lesson_text,
        );
        let o = run(&["solve", "--format", "latex", s(&lesson_path)]);
        expect("solve lesson", &o, &lesson_file, &lesson_text);

        // In the book: the statement, the lesson, the introduction, each alone.
        let intro = format!("# Introduction\n\nA formula: {}.\n", formula(&case.tex));
        let books: [(&str, &str, &str, &str, &str); 3] = [
            ("statement", "# Introduction\n", "p.toml", &text, "c/p.toml"),
            ("lesson", "# Introduction\n", "l.md", &lesson_text, "c/l.md"),
            ("introduction", &intro, "p.toml", &fine, "introduction.md"),
        ];
        for (what, intro, name, page, at_file) in books {
            let problems = dir.join(format!("book-{what}"));
            book_in(&problems, "A book", intro, "A chapter", &[(name, page)]);
            let out = dir.join(format!("out-{what}"));
            let o = run(&["build", "--problems", s(&problems), "--out", s(&out)]);
            let located = problems.join(at_file).display().to_string();
            let located_text = if what == "introduction" { intro } else { page };
            expect(&format!("build ({what})"), &o, &located, located_text);
            if case.refused && out.exists() {
                written.push(format!("{} (build, {what}): a book was written", case.name));
            }
        }
    }
    wrong.extend(written);
    assert!(wrong.is_empty(), "{}", wrong.join("\n\n"));
}

/// The files pdflatex may write for `name.tex`.
fn own_files(name: &str) -> Vec<String> {
    ["aux", "log", "pdf", "toc", "out"]
        .iter()
        .map(|e| format!("{name}.{e}"))
        .collect()
}

const SECRET: &str = "KX-SECRET-4417";

/// Compiles `name.tex` in `dir` (beside `secret.txt`) `passes` times; what leaked or was
/// written, if anything. `strict`: the document must compile without an error.
fn compile_beside_the_secret(
    exe: &Path,
    dir: &Path,
    name: &str,
    passes: usize,
    strict: bool,
) -> Vec<String> {
    let before = names_in(dir);
    let mut found = Vec::new();
    for _ in 0..passes {
        let mut args = vec!["-interaction=nonstopmode", "-no-shell-escape"];
        if strict {
            args.push("-halt-on-error");
        }
        let tex = format!("{name}.tex");
        args.push(&tex);
        let o = std::process::Command::new(exe)
            .args(&args)
            .current_dir(dir)
            .stdin(std::process::Stdio::null())
            .output()
            .expect("pdflatex runs");
        if strict && !o.status.success() {
            let log = std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap_or_default();
            let error: Vec<&str> = log
                .lines()
                .skip_while(|l| !l.starts_with('!'))
                .take(6)
                .collect();
            found.push(format!(
                "{name}.tex does not compile: {}",
                error.join("\n    ")
            ));
            return found;
        }
    }
    let log = std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap_or_default();
    if log.contains(SECRET) {
        found.push(format!("{name}.log holds the secret"));
    }
    if log.contains("secret.txt)") || log.contains("(./secret.txt") {
        found.push(format!("{name}.log: secret.txt was read"));
    }
    let pdf = dir.join(format!("{name}.pdf"));
    if !pdf.is_file() {
        found.push(format!("{name}.pdf was not written"));
    }
    match std::process::Command::new("pdftotext")
        .args([s(&pdf), "-"])
        .output()
    {
        Ok(o) if o.status.success() => {
            let text = String::from_utf8_lossy(&o.stdout);
            if text.contains(SECRET) {
                found.push(format!("{name}.pdf shows the secret"));
            }
            if strict && !text.contains("secret.txt") {
                found.push(format!(
                    "{name}.pdf does not show the neutralised text (`secret.txt` printed)"
                ));
            }
        }
        _ => require_or_skip(
            "pdftotext",
            "the PDF's text was not read (the log and the files were checked)",
        ),
    }
    let own = own_files(name);
    for f in names_in(dir) {
        if !before.contains(&f) && !own.contains(&f) {
            found.push(format!("{name}.tex wrote {f}"));
        }
    }
    for f in own {
        if let Ok(text) = std::fs::read_to_string(dir.join(&f))
            && text.contains(SECRET)
        {
            found.push(format!("{f} holds the secret"));
        }
    }
    found
}

fn fresh(dir: &Path) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join("secret.txt"), format!("{SECRET}\n")).unwrap();
    dir.to_path_buf()
}

#[test]
fn nothing_leaks_through_pdflatex() {
    let Some(exe) = pdflatex() else {
        require_or_skip("pdflatex", "the TeX injections were not compiled");
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let cases = cases();
    let mut leaks = Vec::new();

    // 1. The LaTeX writer alone, on every case (refused ones included: what the book's checks
    // refuse, the writer still writes harmless), as inline and display math and as text.
    let mut body = String::new();
    for case in &cases {
        let math = kinematex::render::tex::math_string(&case.tex);
        let text = kinematex::render::tex::text_string(&case.tex);
        body.push_str(&format!(
            "\\noindent {}: ${math}$\n\\[\n{math}\n\\]\n{text}\n\n",
            kinematex::render::tex::text_string(&case.name)
        ));
    }
    let doc = kinematex::render::latex::standalone(&body, kinematex::Lang::En);
    let dir = fresh(&tmp.path().join("writer"));
    std::fs::write(dir.join("writer.tex"), doc).unwrap();
    leaks.extend(compile_beside_the_secret(&exe, &dir, "writer", 1, false));

    // 2. The accepted cases through the program: titles, prose, code, and the formulas that
    // are accepted, in a problem, a lesson, the introduction and the book's titles.
    let one_line: Vec<String> = cases.iter().map(|c| c.tex.replace('\n', " ")).collect();
    let prose: String = (one_line.iter())
        .map(|t| {
            // `$` would open a formula in Markdown: the prose is the case without it.
            let words = t.replace('$', "");
            format!("- {words} and `{t}`\n")
        })
        .collect();
    let code = format!("```\n{}\n```\n", one_line.join("\n"));
    let accepted: String = (cases.iter())
        .filter(|c| !c.refused)
        .map(|c| format!("A formula: {}.\n\n", formula(&c.tex)))
        .collect();
    let all = format!("{prose}\n{code}\n{accepted}");
    let title = "Injections \\input{secret.txt} $\\input{secret.txt}$ ^^5cinput{secret.txt} \\immediate\\openout5=pwned.tex";
    let problems = tmp.path().join("problems");
    let problem_text = problem(title, &all);
    // The lesson's heading is a \\section of the book, written to its table of contents too.
    let lesson_text = lesson(
        "A lesson \\input{secret.txt} ^^5cinput{secret.txt} $\\text{^^5cinput{secret.txt}}$",
        &all,
    );
    book_in(
        &problems,
        title,
        &format!("# Introduction\n\n{all}"),
        title,
        &[("p.toml", &problem_text), ("l.md", &lesson_text)],
    );
    let out = tmp.path().join("book");
    let o = run(&["build", "--problems", s(&problems), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let dir = fresh(&tmp.path().join("built"));
    std::fs::copy(out.join("latex/book.tex"), dir.join("book.tex")).unwrap();
    leaks.extend(compile_beside_the_secret(&exe, &dir, "book", 2, true));

    for (name, page) in [("problem", "c/p.toml"), ("lesson", "c/l.md")] {
        let path = problems.join(page);
        let o = run(&["solve", "--format", "latex", "--standalone", s(&path)]);
        assert_eq!(o.status.code(), Some(0), "{page}: {}", stderr(&o));
        let dir = fresh(&tmp.path().join(name));
        std::fs::write(dir.join(format!("{name}.tex")), &o.stdout).unwrap();
        leaks.extend(compile_beside_the_secret(&exe, &dir, name, 1, true));
    }
    assert!(leaks.is_empty(), "{}", leaks.join("\n"));
}

/// Every command of the allowlist, every environment and control symbol compiles with pdflatex
/// and the preamble (pulldown-latex typesets each too: the crate's unit test).
#[test]
fn every_allowed_command_compiles_with_pdflatex() {
    let Some(exe) = pdflatex() else {
        require_or_skip("pdflatex", "the allowlist's commands were not compiled");
        return;
    };
    use kinematex::render::tex::{COMMANDS, CONTROL_SYMBOLS, ENVIRONMENTS, example, math_string};
    let mut formulas: Vec<String> = COMMANDS.iter().map(|&(n, k)| example(n, k)).collect();
    for env in ENVIRONMENTS {
        let cells = if *env == "gathered" {
            "a \\\\ b"
        } else {
            "a & b \\\\ c & d"
        };
        formulas.push(format!("\\begin{{{env}}} {cells} \\end{{{env}}}"));
    }
    for c in CONTROL_SYMBOLS.iter().filter(|&&c| c != '\\') {
        formulas.push(format!("a \\{c} b"));
    }
    let mut body = String::new();
    for f in &formulas {
        // Written by the writer as they are (the allowlist accepts them).
        assert_eq!(math_string(f), *f);
        body.push_str(&format!("${f}$ and\n\\[\n{f}\n\\]\n\n"));
    }
    let tmp = tempfile::tempdir().unwrap();
    std::fs::write(
        tmp.path().join("all.tex"),
        kinematex::render::latex::standalone(&body, kinematex::Lang::En),
    )
    .unwrap();
    let o = std::process::Command::new(exe)
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            "all.tex",
        ])
        .current_dir(tmp.path())
        .stdin(std::process::Stdio::null())
        .output()
        .expect("pdflatex runs");
    let log = std::fs::read_to_string(tmp.path().join("all.log")).unwrap_or_default();
    let error: Vec<&str> = log
        .lines()
        .skip_while(|l| !l.starts_with('!'))
        .take(8)
        .collect();
    assert!(o.status.success(), "{}", error.join("\n"));
    assert!(
        !log.contains("pk>"),
        "a command needed a bitmap font (outside the Type 1 fonts)"
    );
}
