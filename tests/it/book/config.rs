//! `problems/book.toml` and the chapter folders: strict, located errors, and a build that
//! never replaces a folder that is not a book.

use super::{copy_problems, read_tree};
use crate::common::{root, run};

#[test]
fn book_toml_errors_are_located() {
    let chapter = "[[chapter]]\nfolder = \"dh\"\ntitle = \"DH notation\"\n";
    let head = "title = \"B\"\n[introduction]\ntitle = \"I\"\nfile = \"introduction.md\"\n";
    // (book.toml, what stderr must say)
    let cases: Vec<(String, &[&str])> = vec![
        (
            format!("titel = \"B\"\n{head}{chapter}"),
            &["unknown field `titel`", "book.toml:1:1"],
        ),
        (head.to_string(), &["no chapters"]),
        (
            format!("{head}{chapter}[[chapter]]\nfolder = \"matrices\"\ntitle = \"M\"\n"),
            &[
                "book.toml:9:10",
                "cannot read",
                "matrices",
                "remove the chapter",
            ],
        ),
        (
            format!("{head}[[chapter]]\nfolder = \"html\"\ntitle = \"H\"\n"),
            &["book.toml:6:10", "cannot be a chapter folder"],
        ),
        (
            format!("{head}[[chapter]]\nfolder = \"../x\"\ntitle = \"H\"\n"),
            &["cannot be a chapter folder"],
        ),
        (
            format!("{head}{chapter}{chapter}"),
            &["book.toml:9:10", "listed twice"],
        ),
        (
            format!("{head}[[chapter]]\nfolder = \"dh\"\ntitle = \" \"\n"),
            &["book.toml:7:9", "is empty"],
        ),
        (
            format!("title = \"B\"\n[introduction]\ntitle = \"I\"\nfile = \"nope.md\"\n{chapter}"),
            &["book.toml:4:8", "nope.md", "introduction.file"],
        ),
        (
            format!(
                "title = \"B\"\n[introduction]\ntitle = \"I\"\nfile = \"../intro.md\"\n{chapter}"
            ),
            &["book.toml:4:8", "without `..`"],
        ),
        (
            format!(
                "{}{chapter}",
                head.replacen("title = \"B\"", "title = 3", 1)
            ),
            &["book.toml:1:9"],
        ),
    ];
    for (text, says) in &cases {
        // Just one chapter folder, so that the cases need not list the others.
        let problems = tempfile::tempdir().unwrap();
        std::fs::create_dir(problems.path().join("dh")).unwrap();
        for f in ["introduction.md", "dh/scara.toml"] {
            std::fs::copy(root().join("problems").join(f), problems.path().join(f)).unwrap();
        }
        std::fs::write(problems.path().join("book.toml"), text).unwrap();
        let (_outside, out) = crate::common::out_folder();
        let o = run(&[
            "build",
            "--problems",
            problems.path().to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{text}\n{err}");
        for s in *says {
            assert!(err.contains(s), "{text}\nmissing {s:?} in:\n{err}");
        }
        assert!(
            !out.exists(),
            "{text}: a failed build wrote {}",
            out.display()
        );
    }
}

#[test]
fn unlisted_folders_and_stray_problems_are_errors() {
    let problems = copy_problems();
    let extra = problems.path().join("extra");
    std::fs::create_dir(&extra).unwrap();
    std::fs::copy(
        problems.path().join("dh/scara.toml"),
        extra.join("scara.toml"),
    )
    .unwrap();
    let (_outside, out) = crate::common::out_folder();
    let build = || {
        run(&[
            "build",
            "--problems",
            problems.path().to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
    };
    let o = build();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("is not a chapter of the book") && err.contains("folder = \"extra\""),
        "{err}"
    );

    std::fs::remove_dir_all(&extra).unwrap();
    std::fs::copy(
        problems.path().join("dh/scara.toml"),
        problems.path().join("loose.toml"),
    )
    .unwrap();
    let o = build();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("loose.toml") && err.contains("outside a chapter folder"),
        "{err}"
    );

    // A folder without problem files (notes, drafts) is not a chapter and is no error.
    std::fs::remove_file(problems.path().join("loose.toml")).unwrap();
    std::fs::create_dir(problems.path().join("drafts")).unwrap();
    std::fs::write(problems.path().join("drafts/notes.md"), "later").unwrap();
    assert!(build().status.success());
}

#[test]
fn refuses_to_replace_what_is_not_a_book() {
    let problems = copy_problems();
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("src");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("main.rs"), "fn main() {}").unwrap();
    let p = problems.path().to_str().unwrap();
    for o in [out.to_str().unwrap(), p] {
        let r = run(&["build", "--problems", p, "--out", o]);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{err}");
        assert!(
            err.contains("refusing to replace") || err.contains("holds the problems"),
            "{err}"
        );
    }
    assert_eq!(read_tree(&out).len(), 1, "the folder was touched");
    assert!(problems.path().join("book.toml").is_file());
    // An empty folder is fine.
    std::fs::remove_file(out.join("main.rs")).unwrap();
    assert!(
        run(&["build", "--problems", p, "--out", out.to_str().unwrap()])
            .status
            .success()
    );
}
