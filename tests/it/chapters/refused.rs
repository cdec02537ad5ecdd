//! Bad input to the chapters' kinds is refused with exit 2 and a located message, never a
//! panic; a few diagnostics and one page are snapshots.

use crate::chapters::{has, page};
use crate::common::{root, run, temp_problem};

#[test]
fn refused_input_exits_2_with_a_located_message() {
    // (name, file text, what the message must say)
    let cases: &[(&str, &str, &[&str])] = &[
        (
            "unknown operation",
            "title = \"t\"\nkind = \"transform-2d\"\n[shape]\npoints = [[\"1\", \"2\"]]\n[[operations]]\nop = \"rotat\"\nangle = \"30deg\"\n",
            &[
                "bad.toml:6:6",
                "unknown operation `rotat`",
                "field: operations[1].op",
                "expected: one of: translate",
                "hint: did you mean `rotate`?",
            ],
        ),
        (
            "line 0x + 0y + c",
            "title = \"t\"\nkind = \"transform-2d\"\n[shape]\npoints = [[\"1\", \"2\"]]\n[[operations]]\nop = \"reflect\"\nline = [\"0\", \"0\", \"3\"]\n",
            &[
                "bad.toml:7:8",
                "not a line",
                "field: operations[1].line",
                "expected:",
                "hint:",
            ],
        ),
        (
            "scale 0 with an inverse",
            "title = \"t\"\nkind = \"transform-2d\"\ninverse = true\n[shape]\npoints = [[\"1\", \"2\"]]\n[[operations]]\nop = \"scale\"\nfactors = [\"0\", \"2\"]\n",
            &[
                "bad.toml:8:12",
                "scale factor of 0",
                "field: operations[1].factors[1]",
                "expected:",
                "hint:",
            ],
        ),
        (
            "2D point of three coordinates",
            "title = \"t\"\nkind = \"transform-2d\"\n[shape]\npoints = [[\"1\", \"2\", \"3\"]]\n[[operations]]\nop = \"translate\"\nby = [\"1\", \"1\"]\n",
            &[
                "bad.toml:4:11",
                "3 coordinates",
                "field: shape.points[1]",
                "expected: 2 coordinates",
                "hint:",
            ],
        ),
        (
            "3D point of two coordinates",
            "title = \"t\"\nkind = \"frames-3d\"\n[frame]\n[[frame.motions]]\ntranslate = [\"1\", \"2\", \"3\"]\n[[points]]\ngiven-in = 2\ncoords = [\"1\", \"2\"]\n",
            &[
                "bad.toml:8:10",
                "2 coordinates",
                "field: points[1].coords",
                "expected: 3 coordinates",
                "hint:",
            ],
        ),
        (
            "rotation about an unknown axis",
            "title = \"t\"\nkind = \"rotation-sequence\"\naxes = \"fixed\"\n[[rotations]]\naxis = \"w\"\nangle = \"30deg\"\n",
            &[
                "bad.toml:5:8",
                "unknown axis `w`",
                "field: rotations[1].axis",
                "expected: a principal axis",
                "hint:",
            ],
        ),
        (
            "cos and sin of no angle",
            "title = \"t\"\nkind = \"transform-2d\"\n[shape]\npoints = [[\"1\", \"2\"]]\n[[operations]]\nop = \"rotate\"\ncos = \"0.8\"\nsin = \"0.7\"\n",
            &[
                "bad.toml:7:7",
                "cos² + sin² = 113/100",
                "field: operations[1].cos",
            ],
        ),
        (
            "a key of another operation",
            "title = \"t\"\nkind = \"transform-2d\"\n[shape]\npoints = [[\"1\", \"2\"]]\n[[operations]]\nop = \"translate\"\nby = [\"1\", \"1\"]\nabout = [\"0\", \"0\"]\n",
            &[
                "bad.toml:8:9",
                "`about` does not apply to a translate operation",
                "field: operations[1].about",
            ],
        ),
    ];
    for (name, text, want) in cases {
        let d = kinematex::parse("bad.toml", text)
            .expect_err(name)
            .to_string();
        has(&d, want, name);
        let (_dir, path) = temp_problem("bad.toml", text.as_bytes());
        let out = run(&["solve", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{name}: {err}");
        assert!(err.contains(want[0]), "{name}: {err}");
    }
}

#[test]
fn diagnostics_and_a_page_snapshots() {
    let bad =
        std::fs::read_to_string(root().join("tests/fixtures/matrix-product/notes-4x3-by-2x2.toml"))
            .unwrap();
    let d = kinematex::parse("notes-4x3-by-2x2.toml", &bad).unwrap_err();
    insta::assert_snapshot!("nonconforming_product", d.to_string());
    let zero = "title = \"t\"\nkind = \"transform-2d\"\ninverse = true\n[shape]\npoints = [[\"1\", \"2\"]]\n[[operations]]\nop = \"scale\"\nfactors = [\"0\", \"2\"]\n";
    let d = kinematex::parse("scale-zero.toml", zero).unwrap_err();
    insta::assert_snapshot!("scale_zero_inverse", d.to_string());
    let line = "title = \"t\"\nkind = \"transform-2d\"\n[shape]\npoints = [[\"1\", \"2\"]]\n[[operations]]\nop = \"reflect\"\nline = [\"0\", \"0\", \"c\"]\n";
    let d = kinematex::parse("no-line.toml", line).unwrap_err();
    insta::assert_snapshot!("reflection_no_line", d.to_string());
    let (md, _) = page("problems/transform-2d/02-gate-2016-rotation-about-a-point.toml");
    insta::assert_snapshot!("gate_2016_page", md);
}
