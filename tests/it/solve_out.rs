//! `solve FILE -o PAGE`: the page and every figure it links written beside it; on standard
//! output a page links no file at all (its figures are named, with the way to get them).

use std::path::Path;

use pulldown_cmark::{Event, Options, Parser, Tag};

use crate::common::{root, run};

/// The targets of the page's images whose links are files (no scheme, no anchor).
fn image_files(md: &str) -> Vec<String> {
    Parser::new_ext(md, Options::all())
        .filter_map(|e| match e {
            Event::Start(Tag::Image { dest_url, .. })
                if !dest_url.contains(':') && !dest_url.starts_with('#') =>
            {
                Some(dest_url.to_string())
            }
            _ => None,
        })
        .collect()
}

/// (bundled file, the page's name, how many figures it links, the committed book's copy of each
/// figure by its name in the page)
const PAGES: &[(&str, &str, usize, &str)] = &[
    // A problem with a generated figure: the book stores it as `scara-3d.svg` too.
    ("problems/dh/scara.toml", "scara.md", 1, "book/dh"),
    // A lesson with two figures of its own folder.
    (
        "problems/dh/00-the-dh-procedure.md",
        "00-the-dh-procedure.md",
        2,
        "book/dh",
    ),
    // An inverse-kinematics page and its drawing of the arm.
    (
        "problems/kinematics/02-ik-2r-notes.toml",
        "02-ik-2r-notes.md",
        1,
        "book/kinematics",
    ),
];

#[test]
fn a_page_written_with_o_has_every_figure_it_links_beside_it() {
    for (file, page, figures, book) in PAGES {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let to = dir.path().join(page);
        let o = run(&["solve", file, "-o", to.to_str().expect("UTF-8")]);
        assert!(
            o.status.success(),
            "{file}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(o.stdout.is_empty(), "{file}: nothing on standard output");
        let md = std::fs::read_to_string(&to).expect("the page is written");
        let linked = image_files(&md);
        assert_eq!(linked.len(), *figures, "{file}: {linked:?}");
        for name in &linked {
            let written = std::fs::read(dir.path().join(name))
                .unwrap_or_else(|_| panic!("{file}: {name} is linked but not written"));
            // The same figure as the committed book's, where the book names it alike.
            let committed = root().join(book).join(name);
            if committed.exists() {
                assert_eq!(
                    written,
                    std::fs::read(&committed).expect("readable"),
                    "{file}: {name} differs from the book's"
                );
            }
        }
        // Nothing else is written.
        let mut names: Vec<String> = std::fs::read_dir(dir.path())
            .expect("listed")
            .map(|e| {
                e.expect("an entry")
                    .file_name()
                    .to_string_lossy()
                    .into_owned()
            })
            .collect();
        names.sort();
        let mut expected: Vec<String> = linked.clone();
        expected.push(page.to_string());
        expected.sort();
        assert_eq!(names, expected, "{file}");
    }
}

#[test]
fn a_page_on_standard_output_links_no_file() {
    for (file, _, figures, _) in PAGES {
        let o = run(&["solve", file]);
        assert!(o.status.success(), "{file}");
        let md = String::from_utf8(o.stdout).expect("UTF-8");
        assert_eq!(image_files(&md), Vec::<String>::new(), "{file}");
        // Each figure is named instead, with the way to get it.
        assert_eq!(
            md.matches("written beside the page by `kinematex solve FILE -o PAGE.md`")
                .count(),
            *figures,
            "{file}"
        );
    }
    // A page without figures is printed as it is.
    let o = run(&["solve", "problems/matrices/01-multiplication-trick.toml"]);
    assert!(o.status.success());
    assert!(!String::from_utf8_lossy(&o.stdout).contains("Figure ("));
}

#[test]
fn two_pages_in_one_folder_keep_their_own_figures() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let at = |n: &str| dir.path().join(n).to_str().expect("UTF-8").to_string();
    for (file, page) in [
        ("problems/dh/dh-planar-2r.toml", "a.md"),
        ("problems/dh/dh-planar-3r.toml", "b.md"),
    ] {
        assert!(run(&["solve", file, "-o", &at(page)]).status.success());
    }
    let a = image_files(&std::fs::read_to_string(at("a.md")).expect("a"));
    let b = image_files(&std::fs::read_to_string(at("b.md")).expect("b"));
    assert!(!a.is_empty() && !b.is_empty());
    assert!(a.iter().all(|n| !b.contains(n)), "{a:?} {b:?}");
    assert_ne!(
        std::fs::read(dir.path().join(&a[0])).expect("a's figure"),
        std::fs::read(dir.path().join(&b[0])).expect("b's figure")
    );
}

#[test]
fn o_refuses_the_input_and_a_lessons_own_figures() {
    // (what, the file, -o, the text the error names)
    let lesson = "problems/dh/00-the-dh-procedure.md";
    let cases = [
        (
            "the problem file itself",
            "problems/dh/scara.toml",
            "problems/dh/scara.toml",
            "the page would overwrite the file it is made from",
        ),
        (
            "the lesson itself",
            lesson,
            lesson,
            "the page would overwrite the file it is made from",
        ),
    ];
    for (what, file, to, says) in cases {
        let before = std::fs::read(root().join(file)).expect("readable");
        let o = run(&["solve", file, "-o", to]);
        assert_eq!(o.status.code(), Some(2), "{what}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(says), "{what}: {e}");
        assert_eq!(
            std::fs::read(root().join(file)).expect("readable"),
            before,
            "{what}"
        );
    }
    // A page whose figure names (`<stem>-<name>.svg`) would be one of the lesson's own figures:
    // the lesson links `x.svg` and `p-x.svg`, and `-o p.md` would write `p-x.svg` from `x.svg`.
    let dir = tempfile::tempdir().expect("a temporary folder");
    let svg = std::fs::read(root().join("problems/dh/common-normal.svg")).expect("readable");
    std::fs::write(dir.path().join("x.svg"), &svg).expect("written");
    std::fs::write(dir.path().join("p-x.svg"), &svg).expect("written");
    let lesson_copy = dir.path().join("l.md");
    std::fs::write(
        &lesson_copy,
        "# Two figures\n\n![One](x.svg)\n\n![Two](p-x.svg)\n",
    )
    .expect("written");
    let page = dir.path().join("p.md");
    let o = run(&[
        "solve",
        lesson_copy.to_str().expect("UTF-8"),
        "-o",
        page.to_str().expect("UTF-8"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("the lesson's own figures"), "{e}");
    assert_eq!(
        std::fs::read(dir.path().join("p-x.svg")).expect("readable"),
        svg
    );
    assert!(!Path::new(&page).exists(), "no page is written");
}

#[test]
fn o_writes_the_other_formats_whole() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    for (format, page) in [("json", "p.json"), ("latex", "p.tex"), ("html", "p.html")] {
        let to = dir.path().join(page);
        let o = run(&[
            "solve",
            "problems/dh/scara.toml",
            "--format",
            format,
            "-o",
            to.to_str().expect("UTF-8"),
        ]);
        assert!(o.status.success(), "{format}");
        let printed = run(&["solve", "problems/dh/scara.toml", "--format", format]).stdout;
        assert_eq!(std::fs::read(&to).expect("written"), printed, "{format}");
    }
    // Only the pages: these formats carry their figures inside.
    assert_eq!(std::fs::read_dir(dir.path()).expect("listed").count(), 3);
}
