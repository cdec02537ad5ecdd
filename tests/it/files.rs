//! Files and processes: every input read through a bounded reader and refused unless it is a
//! regular file; folders walked once; symbolic links out of a folder, nested chapters, `*.TOML`
//! and two files of one page refused; broken pipes and full disks; parallel builds and the
//! book's marker; links that leave the site; and one verdict from `check`, `solve` and `build`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use crate::book::{copy_problems, read_tree};
use crate::common::{root, run};

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 path")
}

/// `build --problems P --out O`.
fn build(problems: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["build", "--problems", s(problems), "--out", s(out)];
    args.extend_from_slice(extra);
    run(&args)
}

/// A file of a test folder: its name and its bytes.
type NamedFile<'a> = (&'a str, &'a [u8]);

/// A book of one chapter, `c`, holding the given problem files.
fn book_of(files: &[NamedFile]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path();
    std::fs::write(
        p.join("book.toml"),
        "title = \"B\"\n[introduction]\ntitle = \"I\"\nfile = \"introduction.md\"\n[[chapter]]\nfolder = \"c\"\ntitle = \"C\"\n",
    )
    .unwrap();
    std::fs::write(p.join("introduction.md"), "Hello.\n").unwrap();
    std::fs::create_dir(p.join("c")).unwrap();
    for (name, text) in files {
        std::fs::write(p.join("c").join(name), text).unwrap();
    }
    dir
}

fn scara() -> String {
    std::fs::read_to_string(root().join("problems/dh/scara.toml")).unwrap()
}

#[cfg(unix)]
fn mkfifo(path: &Path) {
    let ok = Command::new("mkfifo").arg(path).status().unwrap().success();
    assert!(ok, "mkfifo {}", path.display());
}

#[cfg(unix)]
#[test]
fn devices_and_fifos_are_refused_without_reading_them() {
    let tmp = tempfile::tempdir().unwrap();
    let fifo = tmp.path().join("p.toml");
    mkfifo(&fifo);
    // (arguments, the file named in the message)
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["check", "/dev/zero"], "/dev/zero"),
        (vec!["solve", "/dev/zero"], "/dev/zero"),
        (vec!["check", s(&fifo)], "p.toml"),
        (vec!["solve", s(&fifo), "--format", "json"], "p.toml"),
        (vec!["check", s(tmp.path()), "/dev/null"], "/dev/null"),
    ];
    for (args, file) in &cases {
        // A FIFO without a writer would block an open(): the check must come first.
        let o = run(args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("FIFO, socket or device") && err.contains(file),
            "{args:?}: {err}"
        );
    }
    // book.toml, the introduction and a template as FIFOs.
    for target in ["book.toml", "introduction.md"] {
        let problems = copy_problems();
        let path = problems.path().join(target);
        std::fs::remove_file(&path).unwrap();
        mkfifo(&path);
        let (_outside, out) = crate::common::out_folder();
        let o = build(problems.path(), &out, &[]);
        assert_eq!(o.status.code(), Some(2), "{target}: {}", stderr(&o));
        assert!(stderr(&o).contains("FIFO"), "{target}: {}", stderr(&o));
    }
    let templates = tempfile::tempdir().unwrap();
    mkfifo(&templates.path().join("page.md"));
    let o = run(&[
        "solve",
        "problems/dh/scara.toml",
        "--templates",
        s(templates.path()),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("page.md") && stderr(&o).contains("FIFO"));
}

#[test]
fn oversized_inputs_are_refused() {
    let big = vec![b'#'; (1 << 20) + 1];
    let (_dir, path) = crate::common::temp_problem("big.toml", &big);
    let o = run(&["check", s(&path)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("problem files are at most 1048576"),
        "{}",
        stderr(&o)
    );
    let templates = tempfile::tempdir().unwrap();
    std::fs::write(
        templates.path().join("book.css"),
        vec![b' '; 256 * 1024 + 1],
    )
    .unwrap();
    let o = run(&[
        "solve",
        "problems/dh/scara.toml",
        "--templates",
        s(templates.path()),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("templates are at most 262144"),
        "{}",
        stderr(&o)
    );
}

#[cfg(unix)]
#[test]
fn check_visits_each_real_folder_once() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("d");
    std::fs::create_dir_all(d.join("sub")).unwrap();
    std::fs::write(d.join("sub/scara.toml"), scara()).unwrap();
    // Two loops: a link to the folder itself, and one back up to its parent.
    std::os::unix::fs::symlink(".", d.join("self")).unwrap();
    std::os::unix::fs::symlink("..", d.join("sub/up")).unwrap();
    let o = run(&["check", s(&d)]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{out}{}", stderr(&o));
    assert_eq!(out.matches("verified ").count(), 1, "{out}");
    assert!(out.contains("1 problem: 1 verified"), "{out}");
}

#[cfg(unix)]
#[test]
fn build_refuses_links_out_of_their_folder() {
    use std::os::unix::fs::symlink;
    let outside = tempfile::tempdir().unwrap();
    let elsewhere = outside.path().join("x.toml");
    std::fs::write(&elsewhere, scara()).unwrap();
    std::fs::write(outside.path().join("intro.md"), "Hi\n").unwrap();
    std::fs::create_dir(outside.path().join("dh")).unwrap();
    std::fs::write(outside.path().join("dh/a.toml"), scara()).unwrap();
    // (what is linked, in the problems folder, to what outside it)
    let cases: &[(&str, PathBuf)] = &[
        ("dh/zz-linked.toml", elsewhere.clone()),
        ("introduction.md", outside.path().join("intro.md")),
        ("dh", outside.path().join("dh")),
    ];
    for (at, to) in cases {
        let problems = copy_problems();
        let path = problems.path().join(at);
        if path.is_dir() {
            std::fs::remove_dir_all(&path).unwrap();
        } else if path.exists() {
            std::fs::remove_file(&path).unwrap();
        }
        symlink(to, &path).unwrap();
        let (_outside, out) = crate::common::out_folder();
        let o = build(problems.path(), &out, &[]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{at}: {err}");
        assert!(err.contains("outside its folder"), "{at}: {err}");
        assert!(!out.exists(), "{at}");
    }
    // A link inside the folder is fine.
    let problems = copy_problems();
    symlink("scara.toml", problems.path().join("dh/zz-same.toml")).unwrap();
    let (_outside, out) = crate::common::out_folder();
    let o = build(problems.path(), &out, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // A template linked from outside.
    let templates = tempfile::tempdir().unwrap();
    std::fs::write(outside.path().join("page.md"), "# {{ title }}\n").unwrap();
    symlink(
        outside.path().join("page.md"),
        templates.path().join("page.md"),
    )
    .unwrap();
    let o = run(&[
        "solve",
        "problems/dh/scara.toml",
        "--templates",
        s(templates.path()),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("outside its folder"), "{}", stderr(&o));
}

#[test]
fn chapter_files_that_would_be_dropped_or_overwritten_are_errors() {
    let text = scara();
    let t = text.as_bytes();
    // (files of chapter `c`, what the error says)
    let cases: &[(&[NamedFile], &str)] = &[
        (&[("a.toml", t), ("B.TOML", t)], "in lower case"),
        (&[("a.toml", t), ("A.toml", t)], "would write the same page"),
        (
            &[("index.toml", t), ("README.toml", t)],
            "would write the same page (index.html)",
        ),
        (&[("a.toml", t), ("sub/b.toml", t)], "inside a chapter"),
    ];
    for (files, says) in cases {
        let dir = tempfile::tempdir().unwrap();
        let problems = book_of(&[]);
        for (name, text) in *files {
            let path = problems.path().join("c").join(name);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, text).unwrap();
        }
        let o = build(problems.path(), &dir.path().join("out"), &[]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{files:?}: {err}");
        assert!(err.contains(says), "{says}: {err}");
    }
    // `check` and `solve` refuse `*.TOML` as the book does, instead of skipping or reading it.
    let problems = book_of(&[("B.TOML", t)]);
    let file = problems.path().join("c/B.TOML");
    for args in [
        vec!["check", s(&problems.path().join("c"))],
        vec!["solve", s(&file)],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("in lower case"),
            "{args:?}: {}",
            stderr(&o)
        );
    }
}

#[test]
fn a_closed_pipe_ends_quietly_and_a_full_disk_is_an_error() {
    for args in [
        &["check", "problems"][..],
        &["solve", "problems/robots/41-puma560-modified.toml"],
        &["solve", "problems/dh/scara.toml", "--format", "html"],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_kinematex"))
            .args(args)
            .current_dir(root())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The reader is gone before the first line is written.
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).is_empty(), "{args:?}: {}", stderr(&o));
    }
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        crate::common::say_skipped("the full disk: no /dev/full on this system");
        return;
    };
    let o = Command::new(env!("CARGO_BIN_EXE_kinematex"))
        .args(["solve", "problems/dh/scara.toml"])
        .current_dir(root())
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("cannot write to standard output"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn parallel_builds_into_one_folder_all_succeed() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    let small = copy_problems();
    let problems = small.path().to_path_buf();
    let children: Vec<_> = (0..3)
        .map(|_| {
            Command::new(env!("CARGO_BIN_EXE_kinematex"))
                .args(["build", "--problems", s(&problems), "--out", s(&out)])
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for c in children {
        let o = c.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
    let single = tmp.path().join("single");
    assert!(build(&problems, &single, &[]).status.success());
    assert_eq!(read_tree(&out), read_tree(&single));
    let left = crate::common::names_in(tmp.path());
    assert_eq!(left, [".book.lock", ".single.lock", "book", "single"]);
}

#[test]
fn only_a_marked_book_is_replaced() {
    assert!(
        root().join("book/.kinematex-book").is_file(),
        "the committed book has its marker"
    );
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("notes");
    std::fs::create_dir(&out).unwrap();
    // A folder that merely looks like a book is not one kinematex wrote.
    std::fs::write(out.join("SUMMARY.md"), "# Mine\n").unwrap();
    let problems = copy_problems();
    let o = build(problems.path(), &out, &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("no .kinematex-book file"),
        "{}",
        stderr(&o)
    );
    assert_eq!(read_tree(&out).len(), 1);
    std::fs::remove_file(out.join("SUMMARY.md")).unwrap();
    assert!(build(problems.path(), &out, &[]).status.success());
    assert!(out.join(".kinematex-book").is_file());
    // Now marked: replaced by the next build.
    assert!(build(problems.path(), &out, &[]).status.success());
}

/// A copy of the SCARA with this statement (a TOML literal string).
fn scara_saying(statement: &str) -> String {
    let text = scara();
    let at = text.find("[robot]").unwrap();
    format!(
        "{}statement = '''\n{statement}\n'''\n{}",
        strip_statement(&text[..at]),
        &text[at..]
    )
}

fn strip_statement(head: &str) -> String {
    match head.find("statement = \"\"\"") {
        Some(i) => {
            let end = head[i + 15..].find("\"\"\"").unwrap() + i + 18;
            format!("{}{}", &head[..i], &head[end..])
        }
        None => head.to_string(),
    }
}

#[test]
fn links_and_images_stay_inside_the_book() {
    // (statement, refused)
    let cases: &[(&str, bool)] = &[
        ("See ![x](https://example.org/a.png).", true),
        ("See [x](//example.org/a).", true),
        ("See [x](/etc/passwd).", true),
        ("See [x](../../outside.md).", true),
        ("See <https://example.org>.", true),
        (
            "See [the Stanford arm](../robots/30-stanford-arm.md#top).",
            false,
        ),
        ("See [below](#steps).", false),
    ];
    for (statement, refused) in cases {
        let text = scara_saying(statement);
        let line = 1 + text[..text.find(statement).unwrap()].matches('\n').count();
        let (_dir, path) = crate::common::temp_problem("p.toml", text.as_bytes());
        let o = run(&["check", s(&path)]);
        let err = stderr(&o);
        if *refused {
            assert_eq!(o.status.code(), Some(2), "{statement}: {err}");
            assert!(
                err.contains(&format!("p.toml:{line}:")) && err.contains("outside the book"),
                "{statement}: {err}"
            );
        } else {
            assert_eq!(o.status.code(), Some(0), "{statement}: {err}");
        }
    }
    // The introduction, too, located in its file.
    let problems = copy_problems();
    std::fs::write(
        problems.path().join("introduction.md"),
        "Intro\n\n![logo](http://example.org/logo.png)\n",
    )
    .unwrap();
    let (_outside, out) = crate::common::out_folder();
    let o = build(problems.path(), &out, &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("introduction.md:3:") && stderr(&o).contains("outside the book"),
        "{}",
        stderr(&o)
    );
    // A layout or a stylesheet that loads something from outside.
    for (name, text, says) in [
        (
            "layout.html",
            "<html><head><link rel=\"stylesheet\" href=\"https://cdn.example.org/x.css\"></head><body>{{ content }}</body></html>",
            "https://cdn.example.org/x.css",
        ),
        (
            "book.css",
            "@import url(\"https://fonts.example.org/f.css\");",
            "book.css:1:9",
        ),
    ] {
        let templates = tempfile::tempdir().unwrap();
        std::fs::write(templates.path().join(name), text).unwrap();
        let o = run(&[
            "solve",
            "problems/dh/scara.toml",
            "--format",
            "html",
            "--templates",
            s(templates.path()),
        ]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains(says), "{name}: {}", stderr(&o));
    }
}

#[test]
fn page_titles_are_escaped_as_in_the_contents() {
    let text = scara().replacen(
        "title = \"SCARA robot: forward kinematics\"",
        "title = \"*Not* emphasis, [not](a.md) a link, #1\"",
        1,
    );
    let problems = book_of(&[("p.toml", text.as_bytes())]);
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = build(problems.path(), &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = std::fs::read_to_string(out.join("c/p.md")).unwrap();
    let summary = std::fs::read_to_string(out.join("SUMMARY.md")).unwrap();
    let escaped = r"\*Not\* emphasis, \[not\](a.md) a link, \#1";
    assert!(page.starts_with(&format!("# {escaped}\n")), "{page}");
    assert!(
        summary.contains(&format!("- [{escaped}](c/p.md)")),
        "{summary}"
    );
}

/// The exit codes of `check`, `solve` in every format, and `build` of a book of this file.
fn verdicts(path: &Path) -> Vec<(String, Option<i32>)> {
    let mut codes = vec![("check".to_string(), run(&["check", s(path)]).status.code())];
    for format in ["markdown", "latex", "json", "html"] {
        let o = run(&["solve", s(path), "--format", format]);
        codes.push((format!("solve --format {format}"), o.status.code()));
    }
    let name = path.file_name().unwrap().to_str().unwrap();
    let problems = book_of(&[(name, &std::fs::read(path).unwrap())]);
    let (_outside, out) = crate::common::out_folder();
    codes.push((
        "build".to_string(),
        build(problems.path(), &out, &[]).status.code(),
    ));
    codes
}

#[test]
fn check_solve_and_build_agree_on_every_file() {
    let mut files: Vec<(PathBuf, i32)> = read_tree(&root().join("problems"))
        .keys()
        .filter(|k| k.contains('/') && k.ends_with(".toml"))
        .map(|k| (root().join("problems").join(k), 0))
        .collect();
    assert!(files.len() >= 40, "{files:?}");
    let bad_latex = scara_saying("A formula that does not close: $\\frac{1}{$ here.");
    let remote = scara_saying("![robot](https://example.org/robot.png)");
    let tmp = tempfile::tempdir().unwrap();
    for (name, text) in [("bad-latex.toml", &bad_latex), ("remote.toml", &remote)] {
        std::fs::write(tmp.path().join(name), text).unwrap();
        files.push((tmp.path().join(name), 2));
    }
    files.push((root().join("tests/fixtures/verdict/unreachable.toml"), 2));
    // Two at a time: the machine's cores.
    let chunks: Vec<_> = files.chunks(files.len().div_ceil(2)).collect();
    let wrong: Vec<String> = std::thread::scope(|scope| {
        let handles: Vec<_> = chunks
            .iter()
            .map(|chunk| {
                scope.spawn(move || {
                    let mut wrong = Vec::new();
                    for (path, expected) in chunk.iter() {
                        for (command, code) in verdicts(path) {
                            if code != Some(*expected) {
                                wrong.push(format!(
                                    "{}: {command} exited {code:?}, expected {expected}",
                                    path.display()
                                ));
                            }
                        }
                    }
                    wrong
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));

    // Bad LaTeX is located on its line by `check`, as by `build`.
    let path = tmp.path().join("bad-latex.toml");
    let line = 1 + bad_latex[..bad_latex.find("$\\frac").unwrap()]
        .matches('\n')
        .count();
    let o = run(&["check", s(&path)]);
    let err = stderr(&o);
    assert!(
        err.contains(&format!("bad-latex.toml:{line}:")) && err.contains("cannot typeset"),
        "{err}"
    );
    // The unreachable target: `solve` still prints its page; `build` names the file.
    let unreachable = root().join("tests/fixtures/verdict/unreachable.toml");
    let o = run(&["solve", s(&unreachable), "--format", "json"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("\"reachable\": false"));
    let problems = book_of(&[("far.toml", &std::fs::read(&unreachable).unwrap())]);
    let (_outside, out) = crate::common::out_folder();
    let o = build(problems.path(), &out, &[]);
    assert!(
        stderr(&o).contains("out of reach") && stderr(&o).contains("far.toml"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn expect_unreachable_is_checked() {
    let far = std::fs::read_to_string(root().join("tests/fixtures/verdict/unreachable.toml"))
        .unwrap()
        .replacen(
            "kind = \"ik-planar\"\n",
            "kind = \"ik-planar\"\nexpect = \"unreachable\"\n",
            1,
        );
    // (file, exit code, what stderr says)
    let cases: Vec<(String, i32, &str)> = vec![
        (far.clone(), 0, ""),
        (far.replace("x = \"1.5\"", "x = \"0.5\""), 2, "p.toml:3:10"),
        (
            far.replace("expect = \"unreachable\"", "expect = \"reachable\""),
            2,
            "can only be \"unreachable\"",
        ),
        (
            scara().replacen(
                "kind = \"dh-forward\"\n",
                "kind = \"dh-forward\"\nexpect = \"unreachable\"\n",
                1,
            ),
            2,
            "has no `expect` key",
        ),
    ];
    for (text, code, says) in &cases {
        let (_dir, path) = crate::common::temp_problem("p.toml", text.as_bytes());
        for args in [vec!["check", s(&path)], vec!["solve", s(&path)]] {
            let o = run(&args);
            assert_eq!(
                o.status.code(),
                Some(*code),
                "{args:?} {text}: {}",
                stderr(&o)
            );
            assert!(stderr(&o).contains(says), "{says}: {}", stderr(&o));
        }
    }
}

#[test]
fn check_uses_the_templates_that_build_uses() {
    let templates = tempfile::tempdir().unwrap();
    std::fs::write(
        templates.path().join("page.md"),
        "# {{ title }}\n\n$\\frac{a}$\n\n{{ steps }}\n",
    )
    .unwrap();
    let t = s(templates.path());
    let problems = book_of(&[("scara.toml", scara().as_bytes())]);
    let file = problems.path().join("c/scara.toml");
    assert_eq!(run(&["check", s(&file)]).status.code(), Some(0));
    let o = run(&["check", s(&file), "--templates", t]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("cannot typeset"), "{}", stderr(&o));
    let (_outside, out) = crate::common::out_folder();
    let o = build(problems.path(), &out, &["--templates", t]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// `convert` and `codegen` with `-o OUT`, from the folder of the input.
fn write_to(cmd: &str, input: &Path, out: &str) -> Output {
    let dir = input.parent().unwrap();
    let name = input.file_name().unwrap().to_str().unwrap();
    let args: Vec<&str> = match cmd {
        "convert" => vec!["convert", name, "--to", "modified", "-o", out],
        _ => vec!["codegen", name, "--lang", "c", "-o", out],
    };
    Command::new(env!("CARGO_BIN_EXE_kinematex"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

#[cfg(unix)]
#[test]
fn dash_o_is_never_the_input_by_any_name() {
    // The input by its own name, another spelling, a hard link and a symbolic link: refused
    // before anything is derived (exit 2, at `-o`), the input byte for byte as it was.
    for cmd in ["convert", "codegen"] {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("x.toml");
        std::fs::write(&input, scara()).unwrap();
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        std::fs::hard_link(&input, dir.path().join("hard.toml")).unwrap();
        std::os::unix::fs::symlink("x.toml", dir.path().join("soft.toml")).unwrap();
        for out in [
            "x.toml",
            "./x.toml",
            "sub/../x.toml",
            "hard.toml",
            "soft.toml",
        ] {
            let o = write_to(cmd, &input, out);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{cmd} -o {out}: {err}");
            assert!(
                err.contains("would overwrite")
                    && err.contains(&format!("--> {out}\n"))
                    && err.contains("field: -o"),
                "{cmd} -o {out}: {err}"
            );
            assert!(o.stdout.is_empty());
            assert_eq!(
                std::fs::read_to_string(&input).unwrap(),
                scara(),
                "{cmd} -o {out}"
            );
        }
        // Another file is written, whole, and reads back as what standard output gets.
        let o = write_to(cmd, &input, "other.out");
        assert_eq!(o.status.code(), Some(0), "{cmd}: {}", stderr(&o));
        let printed = Command::new(env!("CARGO_BIN_EXE_kinematex"))
            .args(match cmd {
                "convert" => vec!["convert", "x.toml", "--to", "modified"],
                _ => vec!["codegen", "x.toml", "--lang", "c"],
            })
            .current_dir(dir.path())
            .output()
            .unwrap();
        assert_eq!(
            std::fs::read(dir.path().join("other.out")).unwrap(),
            printed.stdout
        );
    }
}

#[cfg(unix)]
#[test]
fn dash_o_is_written_whole_or_not_at_all() {
    // A write that fails half way (a file-size limit, which binds root too; SIGXFSZ ignored so
    // that the write returns an error): exit 2 at the file, the old file intact, no temporary
    // file left.
    for cmd in ["convert", "codegen"] {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("x.toml");
        std::fs::write(&input, scara()).unwrap();
        std::fs::write(dir.path().join("old.out"), "the old file\n").unwrap();
        let args = match cmd {
            "convert" => "convert x.toml --to modified -o old.out",
            _ => "codegen x.toml --lang c -o old.out",
        };
        let o = Command::new("sh")
            .arg("-c")
            .arg(format!("trap '' XFSZ; ulimit -f 1; exec \"$0\" {args}"))
            .arg(env!("CARGO_BIN_EXE_kinematex"))
            .current_dir(dir.path())
            .output()
            .unwrap();
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{cmd}: {err}");
        assert!(
            err.contains("cannot write the file") && err.contains("--> old.out"),
            "{cmd}: {err}"
        );
        assert_eq!(
            std::fs::read_to_string(dir.path().join("old.out")).unwrap(),
            "the old file\n"
        );
        assert_eq!(crate::common::names_in(dir.path()), ["old.out", "x.toml"]);
    }
    // A folder that cannot be written to (where the test runs without the privilege to write
    // there anyway): the same.
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let ro = dir.path().join("ro");
    std::fs::create_dir(&ro).unwrap();
    std::fs::write(ro.join("old.c"), "the old file\n").unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    if std::fs::write(ro.join("probe"), "").is_ok() {
        crate::common::say_skipped(
            "the read-only folder: this process writes into one (it runs as root)",
        );
    } else {
        let o = run(&[
            "codegen",
            "problems/dh/scara.toml",
            "--lang",
            "c",
            "-o",
            s(&ro.join("old.c")),
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(
            stderr(&o).contains("cannot write the file"),
            "{}",
            stderr(&o)
        );
        assert_eq!(
            std::fs::read_to_string(ro.join("old.c")).unwrap(),
            "the old file\n"
        );
    }
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o755)).unwrap();
}

#[test]
fn a_refused_build_creates_no_lock_and_nothing_in_the_problems_folder() {
    let problems = book_of(&[("scara.toml", scara().as_bytes())]);
    let p = problems.path();
    let before = read_tree(p);
    let elsewhere = tempfile::tempdir().unwrap();
    std::fs::write(elsewhere.path().join("notes.txt"), "mine\n").unwrap();
    let null_lock = Path::new("/dev/.null.lock");
    let null_lock_before = null_lock.exists();
    // (--out, what the message says)
    let cases: Vec<(PathBuf, &str)> = vec![
        (PathBuf::from("/dev/null"), "is not a folder"),
        (p.join("introduction.md"), "inside the problems folder"),
        (p.join("c"), "inside the problems folder"),
        (p.join("new/book"), "inside the problems folder"),
        (
            p.join("c/../c/../introduction.md"),
            "inside the problems folder",
        ),
        (p.to_path_buf(), "holds the problems"),
        (p.join("c/.."), "the output must be a folder with a name"),
        (p.parent().unwrap().to_path_buf(), "holds the problems"),
        (elsewhere.path().join("notes.txt"), "is not a folder"),
        (elsewhere.path().to_path_buf(), "no .kinematex-book file"),
    ];
    for (out, says) in &cases {
        let o = build(p, out, &[]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{}: {err}", out.display());
        assert!(
            err.contains(says)
                && err.contains(&format!("--> {}\n", out.display()))
                && err.contains("field: --out"),
            "{}: {err}",
            out.display()
        );
        assert!(err.contains("hint:"), "{}: {err}", out.display());
    }
    assert_eq!(read_tree(p), before, "the problems folder was changed");
    assert_eq!(
        crate::common::names_in(elsewhere.path()),
        ["notes.txt"],
        "a lock file was left beside a refused output"
    );
    if null_lock_before {
        eprintln!(
            "{} was there before the test: not checked",
            null_lock.display()
        );
    } else {
        assert!(
            !null_lock.exists(),
            "a build refused for /dev/null locked /dev/.null.lock"
        );
    }
}

#[test]
fn the_next_build_removes_what_stopped_builds_left() {
    let problems = book_of(&[("scara.toml", scara().as_bytes())]);
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let out = t.join("book");
    assert!(build(problems.path(), &out, &[]).status.success());
    let book = read_tree(&out);
    // What a build killed after each step of its swap leaves: the previous book set aside, a
    // new book written whole or in part (the marker is its first file), an empty folder.
    let put = |rel: &str, files: &std::collections::BTreeMap<String, Vec<u8>>| {
        for (name, bytes) in files {
            let path = t.join(rel).join(name);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, bytes).unwrap();
        }
    };
    put(".book.old-a1B2c3/book", &book);
    put(".book.new-D4e5F6", &book);
    let marker = ".kinematex-book".to_string();
    let marker_only = std::collections::BTreeMap::from([(marker.clone(), book[&marker].clone())]);
    put(".book.new-g7H8i9", &marker_only);
    std::fs::create_dir(t.join(".book.old-j0K1l2")).unwrap();
    // Not provably a build's: kept.
    let keep: &[(&str, &str)] = &[
        (".book.old-m3N4o5/notes.txt", "mine"),
        (".book.old-p6Q7r8/book/notes.txt", "no marker"),
        (
            ".book.old-s9T0u1/book/.kinematex-book",
            "a marked book, and beside it",
        ),
        (".book.old-s9T0u1/other.txt", "another file"),
        (".book.new-v2W3x4/notes.txt", "no marker"),
        (".book.old-toolong1/book/.kinematex-book", "another name"),
        (".notes.old-y5Z6a7/notes/.kinematex-book", "another book's"),
        (".book.old-b8C9d0", "a file, not a folder"),
    ];
    for (rel, text) in keep {
        let path = t.join(rel);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
    // A link that names a stale-looking folder elsewhere is not followed.
    let target = tempfile::tempdir().unwrap();
    put(&target.path().join("book").display().to_string(), &book);
    #[cfg(unix)]
    std::os::unix::fs::symlink(target.path(), t.join(".book.old-e1F2g3")).unwrap();
    let kept_before = |t: &Path| {
        let mut v = crate::common::names_in(t);
        v.retain(|n| {
            !matches!(
                n.as_str(),
                ".book.old-a1B2c3" | ".book.new-D4e5F6" | ".book.new-g7H8i9" | ".book.old-j0K1l2"
            )
        });
        v
    };
    let want = kept_before(t);
    let o = build(problems.path(), &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(crate::common::names_in(t), want);
    for (rel, text) in keep {
        assert_eq!(
            std::fs::read_to_string(t.join(rel)).unwrap(),
            *text,
            "{rel}"
        );
    }
    #[cfg(unix)]
    assert!(t.join(".book.old-e1F2g3/book/.kinematex-book").is_file());
    assert_eq!(read_tree(&out), book);
}
