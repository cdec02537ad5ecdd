//! Lessons: Markdown pages whose `kinematex` blocks are derived, proven and typeset. A true
//! lesson builds and its page shows the result; a false claim fails with exit 1 located in the
//! `.md` file; an unreadable statement exits 2, located at its token; an unsafe or missing image
//! is refused; `check FILE.md` checks one lesson.

use std::path::{Path, PathBuf};

use crate::common::{root, run};

/// The fixture book: a chapter of a lesson and a problem, and a chapter of lessons only.
fn fixture() -> PathBuf {
    root().join("tests/fixtures/lessons")
}

/// A copy of the fixture book in a temporary folder, to change.
fn copy_fixture() -> tempfile::TempDir {
    let tmp = tempfile::tempdir().unwrap();
    copy_dir(&fixture(), tmp.path());
    tmp
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap().flatten() {
        let target = to.join(e.file_name());
        if e.path().is_dir() {
            copy_dir(&e.path(), &target);
        } else {
            std::fs::copy(e.path(), target).unwrap();
        }
    }
}

fn build(problems: &Path, out: &Path) -> std::process::Output {
    run(&[
        "build",
        "--problems",
        problems.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
}

fn text(out: &[u8]) -> String {
    String::from_utf8_lossy(out).into_owned()
}

/// Writes a lesson into a fresh folder and checks it: (exit code, stdout, stderr).
fn check_lesson(name: &str, body: &str) -> (Option<i32>, String, String, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, body).unwrap();
    let o = run(&["check", path.to_str().unwrap()]);
    (o.status.code(), text(&o.stdout), text(&o.stderr), dir)
}

#[test]
fn a_true_lesson_builds_and_its_page_shows_the_result() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    let o = build(&fixture(), &out);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let summary = text(&o.stdout);
    assert!(
        summary.contains("(1 problem and 3 lessons in 2 chapters"),
        "{summary}"
    );

    let page = std::fs::read_to_string(out.join("rotations/00-adding-angles.md")).unwrap();
    // The title, the author's prose, the claim in notation with its result and the other side.
    assert!(
        page.starts_with("# Turns about one axis add up\n"),
        "{page}"
    );
    assert!(page.contains("A rotation about $z$ by $a$"), "{page}");
    assert!(page.contains("R_z(a)\\,R_z(b) &="), "{page}");
    assert!(page.contains("C_{ab} & -S_{ab} & 0 \\\\\n"), "{page}");
    assert!(page.contains("&= R_z(a + b)"), "{page}");
    // Numbers as a person writes them, exact where exact.
    assert!(page.contains("3 \\cdot 0.8 + 2 \\cdot 0.6 = 3.6"), "{page}");
    assert!(
        page.contains("\\cos\\left(30^{\\circ}\\right) = \\frac{\\sqrt{3}}{2} \\approx 0.866"),
        "{page}"
    );
    // No block is left as code; the legend and the footer close the page.
    assert!(!page.contains("```"), "{page}");
    assert!(page.contains("- $C_{ab} = \\cos(a+b)$"), "{page}");
    assert!(
        page.trim_end().ends_with(
            "Every formula on this page is proven: 7 statements, exactly and at 24 sampled values."
        ),
        "{page}"
    );

    // The lesson comes before the problem of its chapter (file-name order); a chapter of
    // lessons only is a chapter.
    let contents = std::fs::read_to_string(out.join("SUMMARY.md")).unwrap();
    let lesson = contents.find("rotations/00-adding-angles.md").unwrap();
    let problem = contents
        .find("rotations/01-principal-rotations.md")
        .unwrap();
    assert!(lesson < problem, "{contents}");
    assert!(
        contents.contains("- [The two-link arm, link by link](arm/01-forward.md)"),
        "{contents}"
    );

    // The drawing is copied beside the page in the figures' shared style (its drawing as
    // drawn, after the style block and the paper) and inlined in the site; prev/next link the
    // pages.
    let svg = std::fs::read_to_string(out.join("rotations/two-turns.svg")).unwrap();
    let drawn = std::fs::read_to_string(fixture().join("rotations/two-turns.svg")).unwrap();
    let body = &drawn[drawn.find('>').unwrap() + 1..];
    assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 120 80\" width=\"120\" height=\"80\" class=\"kx-fig\">\n<style>"), "{svg}");
    assert!(svg.contains("prefers-color-scheme:dark"), "{svg}");
    assert!(svg.contains("<rect class=\"kx-paper\""), "{svg}");
    assert!(svg.ends_with(body), "{svg}");
    let html = std::fs::read_to_string(out.join("html/rotations/00-adding-angles.html")).unwrap();
    assert!(
        html.contains("<span class=\"figure scroll\" role=\"img\" aria-label=\"two turns about z\" style=\"--figure-min: "),
        "{html}"
    );
    assert!(html.contains("01-principal-rotations.html"), "{html}");
    assert!(html.contains("<math"), "{html}");

    // The substitution of a `with` is shown, then the values.
    let arm = std::fs::read_to_string(out.join("arm/02-at-a-pose.md")).unwrap();
    assert!(
        arm.contains("With $L_{1} = 2$, $L_{2} = 1$, $\\theta_{1} = 45^{\\circ}$, $\\theta_{2} = 30^{\\circ}$:"),
        "{arm}"
    );
    assert!(
        arm.contains(
            "&= 2 \\cos\\left(45^{\\circ}\\right) + 1 \\cos\\left(45^{\\circ} + 30^{\\circ}\\right)"
        ),
        "{arm}"
    );
    // The special angles' values, as a student writes them down, then the value.
    assert!(
        arm.contains("&= 2 \\cdot \\frac{\\sqrt{2}}{2} + 1 \\left(-\\frac{\\sqrt{2}}{4} + \\frac{\\sqrt{6}}{4}\\right) \\\\\n"),
        "{arm}"
    );
    assert!(arm.contains("&\\approx 1.673"), "{arm}");
    // A `with` gives its values to a name defined before it.
    assert!(arm.contains("0 & 1 & 0 & 2 \\\\\n"), "{arm}");

    // The same book twice is the same bytes.
    let again = tmp.path().join("again");
    assert!(build(&fixture(), &again).status.success());
    for rel in [
        "rotations/00-adding-angles.md",
        "arm/01-forward.md",
        "html/arm/02-at-a-pose.html",
    ] {
        assert_eq!(
            std::fs::read(out.join(rel)).unwrap(),
            std::fs::read(again.join(rel)).unwrap(),
            "{rel}"
        );
    }
}

#[test]
fn a_false_block_fails_the_build_located_in_the_markdown() {
    let problems = copy_fixture();
    let lesson = problems.path().join("rotations/00-adding-angles.md");
    let body = std::fs::read_to_string(&lesson).unwrap();
    // Line 9 of the file, after four spaces: the wrong sign of the second angle.
    let body = body.replace(
        "Rz(a) * Rz(b) = Rz(a + b)\n",
        "Rz(a) * Rz(b) = Rz(a + b)\n    Rz(a)*Rz(b) = Rz(a-b)\n",
    );
    std::fs::write(&lesson, &body).unwrap();
    let line = body.lines().position(|l| l.contains("Rz(a-b)")).unwrap() + 1;
    let (_outside, out) = crate::common::out_folder();
    let o = build(problems.path(), &out);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains(&format!("00-adding-angles.md:{line}:5")),
        "{err}"
    );
    assert!(err.contains("the claim is false"), "{err}");
    assert!(
        err.contains("the two sides differ at entry (1, 1): left cos(a + b) … right cos(a - b)"),
        "{err}"
    );
    assert!(!out.exists(), "a failed build writes nothing");

    // `check` of the file says the same, with exit 1.
    let o = run(&["check", lesson.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains(&format!(":{line}:5")));
    assert!(text(&o.stdout).contains("1 lesson: 0 verified, 1 failed, 0 refused"));
}

#[test]
fn an_unreadable_statement_exits_2_located_at_its_token() {
    // (the block's line, where the error is, words of the message, words of the hint)
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            "Rz(a) * Rzz(b)",
            ":5:9",
            "unknown function `Rzz`",
            "did you mean `Rz`?",
        ),
        (
            "Trans(1, 2)",
            ":5:1",
            "`Trans` takes 3 arguments, but 2 are given",
            "",
        ),
        (
            "Rz(a) * [1; 2]",
            ":5:9",
            "cannot multiply a 3×3 matrix by a 2×1 matrix",
            "order of the factors",
        ),
        (
            "Rz(a) Rz(b)",
            ":5:7",
            "expected an operator",
            "write products with `*`",
        ),
        (
            "Rz(a) + 1",
            ":5:9",
            "cannot add a scalar to a 3×3 matrix",
            "",
        ),
        (
            "dh(a = L1, alpha = 0, d = 0, tehta = q)",
            ":5:30",
            "`dh` has no argument `tehta`",
            "did you mean `theta`?",
        ),
        (
            "Rz(30)",
            ":5:4",
            "no unit where an angle is expected",
            "deg",
        ),
        (
            "Rz(a) = Trans(0, 0, 0)",
            ":5:9",
            "the two sides cannot be equal",
            "H(R)",
        ),
        (
            "inv([a, b; c, d])",
            ":5:5",
            "the inverse cannot be written exactly",
            "",
        ),
        (
            "Rz * Rz(b)",
            ":5:1",
            "`Rz` is a function, written with its arguments",
            "Rz(angle)",
        ),
        (
            "Rz(a, b)",
            ":5:1",
            "`Rz` takes 1 argument, but 2 are given",
            "",
        ),
        (
            "Reflect2(z)",
            ":5:1",
            "`Reflect2` reflects in x, y, origin",
            "",
        ),
        (
            "cos(Rz(a))",
            ":5:1",
            "`cos()` takes an expression of the scalar syntax",
            "",
        ),
        (
            "Rz(a) / Rz(b)",
            ":5:9",
            "cannot divide by a 3×3 matrix",
            "inv(A)",
        ),
        (
            "det(Trans2(1, 2) * [1; 2; 1])",
            ":5:5",
            "not a square matrix",
            "",
        ),
        // π is a constant and the functions are the language's: a `with` cannot give them a
        // value (it was ignored), nor a `let` another meaning (`Rz` alone would have been the
        // name, `Rz(b)` the rotation).
        (
            "with pi = 3",
            ":5:6",
            "`pi` is the constant π, not a symbol",
            "gives values to symbols",
        ),
        (
            "with L1 = 2, cos = 1",
            ":5:14",
            "`cos` is a function of the language, not a symbol",
            "",
        ),
        (
            "let Rz = Rx(a)",
            ":5:5",
            "`Rz` is a function of the language",
            "choose another name",
        ),
        ("let I3 = Rx(a)", ":5:5", "`I3` is an identity matrix", ""),
    ];
    for (line, at, msg, hint) in cases {
        let body = format!("# A lesson\n\nProse.\n\n```kinematex\n{line}\n```\n").replacen(
            "```kinematex\n",
            "```kinematex\n",
            1,
        );
        // The statement is on line 6; the table gives columns on that line.
        let at = at.replace(":5:", ":6:");
        let (code, _, err, _dir) = check_lesson("l.md", &body);
        assert_eq!(code, Some(2), "{line}: {err}");
        assert!(err.contains(&format!("l.md{at}")), "{line}: {err}");
        assert!(err.contains(msg), "{line}: {err}");
        assert!(err.contains(hint), "{line}: {err}");
    }
}

#[test]
fn a_lesson_needs_a_title_and_its_images_safe_svg_beside_it() {
    let (code, _, err, _d) = check_lesson("l.md", "Prose.\n\n```kinematex\nRz(a)\n```\n");
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("a lesson needs a title"), "{err}");

    let dir = tempfile::tempdir().unwrap();
    let lesson = dir.path().join("l.md");
    let check = || {
        let o = run(&["check", lesson.to_str().unwrap()]);
        (o.status.code(), text(&o.stderr))
    };
    // (the drawing, or none; what the error says; where: the lesson, or the drawing's own
    // file at line:column)
    let svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\">";
    let cases: &[(Option<String>, &str, &str)] = &[
        (None, "the image `d.svg` cannot be read", "l.md:5:1"),
        (
            Some(format!("{svg}\n<script>alert(1)</script></svg>")),
            "<script> is not an element a figure may use (the image at ",
            "d.svg:2:1",
        ),
        (
            Some(format!("{svg}\n  <foreignObject/></svg>")),
            "<foreignObject> is not an element",
            "d.svg:2:3",
        ),
        (
            Some(format!("{svg}<image href=\"https://x.org/a.png\"/></svg>")),
            "<image> is not an element",
            "d.svg:1:61",
        ),
        (
            Some(format!("{svg}\n<line x1=\"1\"\n onload=\"x()\"/></svg>")),
            "<line> may not have the attribute onload",
            "d.svg:3:2",
        ),
        (
            Some(format!("{svg}<line x1=\"1e999\"/></svg>")),
            "x1=\"1e999\" is not a value a figure may use",
            "d.svg:1:71",
        ),
    ];
    std::fs::write(&lesson, "# L\n\nProse.\n\n![a drawing](d.svg)\n").unwrap();
    for (svg, msg, at) in cases {
        let _ = std::fs::remove_file(dir.path().join("d.svg"));
        if let Some(svg) = svg {
            std::fs::write(dir.path().join("d.svg"), svg).unwrap();
        }
        let (code, err) = check();
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains(msg), "{err}");
        assert!(err.contains(at), "{at}: {err}");
        assert!(err.contains("l.md:5:1"), "{err}");
    }
    // An image that is not SVG is refused too.
    std::fs::write(&lesson, "# L\n\n![a photo](p.png)\n").unwrap();
    let (code, err) = check();
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("cannot be part of the book"), "{err}");

    // In a book, an unsafe drawing fails the build.
    let problems = copy_fixture();
    std::fs::write(
        problems.path().join("rotations/two-turns.svg"),
        "<svg><script>alert(1)</script></svg>",
    )
    .unwrap();
    let (_outside, out) = crate::common::out_folder();
    let o = build(problems.path(), &out);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(
        text(&o.stderr).contains("two-turns.svg:1:1"),
        "{}",
        text(&o.stderr)
    );
}

/// The commands a lesson goes through, each with its exit code and its error output: `check`,
/// `solve` in every format, and `build` of a book of the lesson.
fn verdicts(problems: &Path, lesson: &Path) -> Vec<(String, Option<i32>, String)> {
    let l = lesson.to_str().unwrap();
    let mut runs: Vec<(String, Vec<&str>)> = vec![("check".into(), vec!["check", l])];
    for format in ["markdown", "html", "latex", "json"] {
        runs.push((
            format!("solve --format {format}"),
            vec!["solve", l, "--format", format],
        ));
    }
    runs.push((
        "solve --format latex --standalone".into(),
        vec!["solve", l, "--format", "latex", "--standalone"],
    ));
    let (_outside, out) = crate::common::out_folder();
    let mut verdicts: Vec<(String, Option<i32>, String)> = runs
        .into_iter()
        .map(|(name, args)| {
            let o = run(&args);
            (name, o.status.code(), text(&o.stderr))
        })
        .collect();
    let o = build(problems, &out);
    verdicts.push(("build".into(), o.status.code(), text(&o.stderr)));
    verdicts
}

/// One verdict on a lesson's drawing from `check`, `solve` (every format) and `build`: the
/// same exit code, and a refused drawing refused with the same message, located in its own
/// file. `solve --format json` refuses a lesson (a lesson has no JSON form), with the
/// drawing's error first when the drawing is refused.
#[test]
fn check_solve_and_build_agree_on_every_drawing() {
    let open = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 50\">\n";
    let hostile = root().join("tests/fixtures/hostile");
    let read = |rel: &str| std::fs::read_to_string(hostile.join(rel)).unwrap();
    // (name, the drawing, its exit code)
    let mut cases: Vec<(&str, String, i32)> = vec![
        (
            "a line",
            format!("{open}<line x2=\"9\" stroke=\"currentColor\"/></svg>"),
            0,
        ),
        (
            "a red stroke",
            format!("{open}<line x2=\"9\" stroke=\"#f00\"/></svg>"),
            2,
        ),
        (
            "a rotation",
            format!("{open}<g transform=\"rotate(30)\"><line x2=\"9\"/></g></svg>"),
            2,
        ),
        (
            "a path command S",
            format!("{open}<path d=\"M0 0 S1 1 2 2\"/></svg>"),
            2,
        ),
        (
            "a short path",
            format!("{open}<path d=\"M0 0 L1\"/></svg>"),
            2,
        ),
        (
            "a link up",
            format!("{open}<a href=\"../../../x\"><text x=\"1\" y=\"9\">a</text></a></svg>"),
            2,
        ),
        (
            "an image",
            format!("{open}<image href=\"x.png\"/></svg>"),
            2,
        ),
        (
            "NaN",
            format!("{open}<line x1=\"NaN\" stroke=\"currentColor\"/></svg>"),
            2,
        ),
        (
            "no viewBox",
            "<svg xmlns=\"http://www.w3.org/2000/svg\"><line/></svg>".into(),
            2,
        ),
        (
            "a huge viewBox",
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1e6 1\"/>".into(),
            2,
        ),
        (
            "a far label",
            format!("{open}<text x=\"9000\" y=\"9\">far</text></svg>"),
            2,
        ),
        ("not well-formed", "<svg><line></svg>".into(), 2),
        ("not SVG", "<svg/>".into(), 2),
    ];
    for f in [
        "svg/event-onload-root.svg",
        "svg/event-animate-onbegin.svg",
        "svg/js-entity-decimal.svg",
        "svg/remote-fill-url-spaces.svg",
        "svg/style-url-css-escape.svg",
        "svg/doctype-internal-entity.svg",
        "svg/nan-coordinates.svg",
        "near-miss/text-breaks-out-of-html.svg",
        "near-miss/prefixed-svg-elements.svg",
        "near-miss/translate-and-tspans.svg",
    ] {
        let code = if f.starts_with("svg/") { 2 } else { 0 };
        cases.push((f, read(f), code));
    }
    let problems = tempfile::tempdir().unwrap();
    std::fs::write(
        problems.path().join("book.toml"),
        "title = \"T\"\n[introduction]\ntitle = \"Introduction\"\nfile = \"introduction.md\"\n[[chapter]]\nfolder = \"ch\"\ntitle = \"C\"\n",
    )
    .unwrap();
    std::fs::write(problems.path().join("introduction.md"), "# Introduction\n").unwrap();
    let ch = problems.path().join("ch");
    std::fs::create_dir(&ch).unwrap();
    let lesson = ch.join("l.md");
    std::fs::write(
        &lesson,
        "# L\n\n![a drawing](d.svg)\n\n```kinematex\ncos(0) = 1\n```\n",
    )
    .unwrap();
    for (name, svg, code) in &cases {
        std::fs::write(ch.join("d.svg"), svg).unwrap();
        let verdicts = verdicts(problems.path(), &lesson);
        let (_, check, check_err) = &verdicts[0];
        assert_eq!(*check, Some(*code), "{name}: check: {check_err}");
        let first = check_err.lines().next().unwrap_or("").to_string();
        for (command, got, err) in &verdicts {
            if command == "solve --format json" {
                assert_eq!(*got, Some(2), "{name}: {command}: {err}");
                let said = if *code == 0 {
                    "a lesson is written as Markdown"
                } else {
                    first.as_str()
                };
                assert!(err.contains(said), "{name}: {command}: {err}");
                continue;
            }
            assert_eq!(got, check, "{name}: {command} disagrees with check: {err}");
            if *code == 2 {
                assert!(
                    err.contains(&first),
                    "{name}: {command}: {err}\ncheck said: {first}"
                );
                assert!(err.contains("d.svg"), "{name}: {command}: {err}");
            }
        }
    }
}

/// A drawing that resolves outside the lesson's folder (a symbolic link to a file outside the
/// problems folder, or to another chapter's file) is refused by `check`, `solve` and `build`,
/// located at the image; a link to a file of the same folder is that file.
#[test]
fn a_drawing_linked_from_outside_the_folder_is_refused() {
    use std::os::unix::fs::symlink;
    let problems = copy_fixture();
    let outside = tempfile::tempdir().unwrap();
    let secret = outside.path().join("secret.svg");
    std::fs::copy(fixture().join("rotations/two-turns.svg"), &secret).unwrap();
    std::fs::copy(&secret, problems.path().join("arm/other.svg")).unwrap();
    let lesson = problems.path().join("rotations/00-adding-angles.md");
    let drawing = problems.path().join("rotations/two-turns.svg");
    let l = lesson.to_str().unwrap();
    for to in [secret.clone(), PathBuf::from("../arm/other.svg")] {
        std::fs::remove_file(&drawing).unwrap();
        symlink(&to, &drawing).unwrap();
        let (_outside, out) = crate::common::out_folder();
        for o in [
            run(&["check", l]),
            run(&["solve", l, "--format", "html"]),
            build(problems.path(), &out),
        ] {
            let err = text(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{}: {err}", to.display());
            assert!(err.contains("00-adding-angles.md:5:1"), "{err}");
            assert!(
                err.contains("the image `two-turns.svg` cannot be part of the book"),
                "{err}"
            );
            assert!(err.contains("outside its folder"), "{err}");
            assert!(
                err.contains("copy the drawing into the chapter folder"),
                "{err}"
            );
        }
    }
    // Inside the folder, a link is fine.
    std::fs::remove_file(&drawing).unwrap();
    std::fs::copy(&secret, problems.path().join("rotations/drawn.svg")).unwrap();
    symlink("drawn.svg", &drawing).unwrap();
    let o = run(&["check", l]);
    assert!(o.status.success(), "{}", text(&o.stderr));
}

#[test]
fn check_finds_lessons_and_solve_prints_one() {
    // One lesson: proven, exit 0.
    let lesson = fixture().join("arm/01-forward.md");
    let o = run(&["check", lesson.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("verified"), "{out}");
    assert!(
        out.contains("1 lesson: 1 verified, 0 failed, 0 refused"),
        "{out}"
    );

    // A folder: its problems and the Markdown files with a block; notes without one are not
    // lessons to check.
    let problems = copy_fixture();
    std::fs::write(problems.path().join("rotations/notes.md"), "later").unwrap();
    let o = run(&["check", problems.path().to_str().unwrap()]);
    let out = text(&o.stdout);
    assert!(o.status.success(), "{out}{}", text(&o.stderr));
    assert!(out.contains("1 problem and 3 lessons: 4 verified"), "{out}");
    assert!(!out.contains("notes.md"), "{out}");

    // `solve` prints the page; its HTML inlines the drawing.
    let page = fixture().join("rotations/00-adding-angles.md");
    let o = run(&["solve", page.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("&= R_z(a + b)"));
    let o = run(&["solve", page.to_str().unwrap(), "--format", "html"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("<span class=\"figure scroll\""));
}

#[test]
fn lesson_folders_follow_the_chapter_rules() {
    // A folder of lessons that is not listed is an error, as a folder of problems is.
    let problems = copy_fixture();
    let extra = problems.path().join("extra");
    std::fs::create_dir(&extra).unwrap();
    std::fs::copy(
        fixture().join("arm/01-forward.md"),
        extra.join("01-forward.md"),
    )
    .unwrap();
    let (_outside, out) = crate::common::out_folder();
    let o = build(problems.path(), &out);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("is not a chapter of the book"), "{err}");
    std::fs::remove_dir_all(&extra).unwrap();

    // A lesson and a problem of one name would write one page.
    std::fs::copy(
        fixture().join("rotations/01-principal-rotations.toml"),
        problems.path().join("rotations/00-adding-angles.toml"),
    )
    .unwrap();
    let o = build(problems.path(), &out);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("would write the same page"), "{err}");
    std::fs::remove_file(problems.path().join("rotations/00-adding-angles.toml")).unwrap();

    // A lesson named in upper case is refused, not skipped.
    std::fs::rename(
        problems.path().join("arm/01-forward.md"),
        problems.path().join("arm/01-forward.MD"),
    )
    .unwrap();
    let o = build(problems.path(), &out);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("must end in `.md`, in lower case"), "{err}");
}

#[test]
fn an_angle_written_with_an_exponent_is_proven_and_reads_back() {
    // `2e1deg` was printed 2·10¹ with the degree sign as a second superscript, which did not
    // read back (exit 1).
    let (code, out, err, _d) = check_lesson(
        "l.md",
        "# Exponents\n\n```kinematex\ncos(2e1deg) = cos(20deg)\nwith a = 1.5e2deg\nsin(a) = 1/2\n```\n",
    );
    assert_eq!(code, Some(0), "{out}{err}");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("l.md");
    std::fs::write(
        &path,
        "# E\n\n```kinematex\ncos(2e1deg) = cos(20deg)\n```\n",
    )
    .unwrap();
    let o = run(&["solve", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let page = text(&o.stdout);
    assert!(
        page.contains("\\cos\\left(\\left(2 \\cdot 10^{1}\\right)^{\\circ}\\right) = \\cos\\left(20^{\\circ}\\right)"),
        "{page}"
    );
}

#[test]
fn an_adversarial_block_is_refused_not_left_to_run() {
    let started = std::time::Instant::now();
    let (code, _, err, _d) = check_lesson(
        "l.md",
        "# Big\n\n```kinematex\nlet A = Rx(a)*Ry(b)*Rz(c)*Rx(d)*Ry(e)*Rz(f)\nlet B = A*A*A\nB*B*B*B\n```\n",
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("too large to expand exactly"), "{err}");
    assert!(err.contains("l.md:5:13"), "{err}");
    assert!(started.elapsed().as_secs() < 60, "{:?}", started.elapsed());
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 256, ..Default::default() })]

    /// Any sequence of the language's tokens is proven, refused or found false: never a panic
    /// or a hang.
    #[test]
    fn any_statement_gets_a_verdict(
        words in proptest::collection::vec(0usize..TOKENS.len(), 1..14)
    ) {
        let line: Vec<&str> = words.iter().map(|&i| TOKENS[i]).collect();
        let text = format!("# T\n\n```kinematex\n{}\n```\n", line.join(" "));
        let r = kinematex::lesson::lesson("t.md", &text, Path::new("."), kinematex::Lang::En);
        if let Err(e) = r {
            let shown = e.to_string();
            proptest::prop_assert!(shown.contains("t.md"), "{}", shown);
        }
    }

    /// Well-formed statements (operands joined by operators, perhaps a claim) too.
    #[test]
    fn any_formula_gets_a_verdict(
        parts in proptest::collection::vec((0usize..OPERANDS.len(), 0usize..OPERATORS.len()), 1..6)
    ) {
        let mut line = String::new();
        for (i, (a, o)) in parts.iter().enumerate() {
            if i > 0 {
                line.push_str(OPERATORS[*o]);
            }
            line.push_str(OPERANDS[*a]);
        }
        let text = format!("# T\n\n```kinematex\n{line}\n```\n");
        let r = kinematex::lesson::lesson("t.md", &text, Path::new("."), kinematex::Lang::En);
        // Only a claim can be false: what a statement shows is proven.
        proptest::prop_assert!(
            line.contains('=') || !matches!(r, Err(kinematex::lesson::LessonError::False(_))),
            "{}: {:?}", line, r.as_ref().err()
        );
        if let Err(e) = r {
            let shown = e.to_string();
            proptest::prop_assert!(shown.contains("t.md"), "{}", shown);
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 256, ..Default::default() })]

    /// A statement to show cannot be false: whatever scalar expression it is, what the page
    /// prints reads back to its value (or the statement is refused as input).
    #[test]
    fn a_shown_scalar_reads_back(
        parts in proptest::collection::vec((0usize..SCALARS.len(), 0usize..4), 1..6),
        with in proptest::bool::ANY,
    ) {
        let mut line = String::new();
        for (i, (a, o)) in parts.iter().enumerate() {
            if i > 0 {
                line.push_str([" * ", " + ", " - ", " / "][*o]);
            }
            line.push_str(SCALARS[*a]);
        }
        // With values, the page shows the substitution and the special values too.
        let values = if with { "with a = 30deg, x = 0.5, theta2 = 45deg, L1 = 2\n" } else { "" };
        let text = format!("# T\n\n```kinematex\n{values}{line}\n```\n");
        let r = kinematex::lesson::lesson("t.md", &text, Path::new("."), kinematex::Lang::En);
        proptest::prop_assert!(
            !matches!(r, Err(kinematex::lesson::LessonError::False(_))),
            "{}: {:?}", line, r.err()
        );
    }
}

const SCALARS: &[&str] = &[
    "2",
    "0.5",
    "0.4318",
    "x",
    "L1",
    "theta1",
    "pi",
    "cos(a)",
    "sin(30deg)",
    "sqrt(3)",
    "cos(theta1 + theta2)",
    "(a + b)",
    "(x - 1)",
    "-y",
    "x^2",
    "cos(a)^2",
    "2^-1",
    "sin(pi/2 - a)",
    "1e-3",
    "45°",
    "cos(45°)",
    "det([a, b; c, d])",
    "(-x)",
];

const OPERANDS: &[&str] = &[
    "Rz(a)",
    "Rx(b)",
    "Ry(30deg)",
    "Trans(x, y, z)",
    "Tz(d)",
    "dh(a, alpha, d, t)",
    "mdh(a, 0, d, t)",
    "H(Rz(t))",
    "Rot2(t)",
    "Trans2(1, 2)",
    "Scale2(2, k)",
    "ShearX2(k)",
    "Reflect2(y = -x)",
    "[a, b; c, d]",
    "[x; y; 1]",
    "[1; 0; 0; 1]",
    "I3",
    "I4",
    "inv(Rz(a))",
    "det([a, b; c, d])",
    "Rz(a)^T",
    "Rot2(t)^2",
    "inv(Scale2(2, k))",
    "cos(a)",
    "2",
    "0.5",
    "k",
];

const OPERATORS: &[&str] = &[" * ", " + ", " - ", " / ", " = "];

/// The tokens the property test draws statements from.
const TOKENS: &[&str] = &[
    "Rz(a)",
    "Rx(b)",
    "Ry(30deg)",
    "Trans(x, y, z)",
    "Tz(d)",
    "dh(a, alpha, d, t)",
    "mdh(a, 0, d, t)",
    "H(Rz(t))",
    "H(Rz(t), [x; y; z])",
    "Rot2(t)",
    "Trans2(1, 2)",
    "Scale2(2, k)",
    "ShearX2(k)",
    "Reflect2(y = -x)",
    "[a, b; c, d]",
    "[x; y; 1]",
    "I3",
    "I4",
    "inv(",
    "det(",
    ")",
    "(",
    "*",
    "+",
    "-",
    "/",
    "^T",
    "^2",
    "^-1",
    "=",
    ",",
    ";",
    "[",
    "]",
    "cos(a)",
    "sin(30deg)",
    "sqrt(3)",
    "2",
    "0.5",
    "a",
    "pi",
    "let",
    "with",
    "H",
    "x",
];
