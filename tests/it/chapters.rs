//! The notes' chapters as problem kinds: every seed example's answer on its page and in its
//! JSON (a test a row), the 2D figures, properties of 2D transforms, and refused input.

use kinematex::Lang;
use kinematex::algebra::lower::value;
use kinematex::render::{json::json, markdown::markdown, svg::svg};
use serde_json::Value;

use crate::common::{root, run, solve_bundled};

/// The page and the JSON of a bundled problem.
pub(crate) fn page(rel: &str) -> (String, Value) {
    let s = solve_bundled(rel);
    let v: Value = serde_json::from_str(&json(&s)).expect("JSON parses");
    (markdown(&s, Lang::En), v)
}

/// Numbers of a JSON array, to compare within 1e-9.
fn close(v: &Value, want: &[f64], what: &str) {
    let got: Vec<f64> = v
        .as_array()
        .unwrap_or_else(|| panic!("{what}: not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect();
    assert_eq!(got.len(), want.len(), "{what}: {got:?}");
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() < 1e-9, "{what}: {got:?} != {want:?}");
    }
}

fn strings(v: &Value) -> Vec<Vec<String>> {
    v.as_array()
        .expect("rows")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("a row")
                .iter()
                .map(|x| x.as_str().expect("a string").to_string())
                .collect()
        })
        .collect()
}

/// Whether the page holds each part, line breaks read as spaces (display math is laid out one
/// row a line, which says nothing of what the formula is).
pub(crate) fn has(md: &str, parts: &[&str], what: &str) {
    let flat = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    let page = flat(md);
    for p in parts {
        assert!(
            page.contains(&flat(p)),
            "{what}: the page lacks {p:?}\n{md}"
        );
    }
}

/// Two expressions in the input syntax are equal exactly (canonical forms).
fn same_expr(a: &str, b: &str) -> bool {
    value(a).unwrap().expand().unwrap() == value(b).unwrap().expand().unwrap()
}

#[test]
fn row_01_matrix_product_trick_and_the_notes_nonconforming_product() {
    let (md, v) = page("problems/matrices/01-multiplication-trick.toml");
    let p = strings(&v["product"]);
    assert_eq!((p.len(), p[0].len()), (4, 2));
    assert_eq!(p[0][0], "a1*m1 + b1*n1 + c1*p1");
    assert_eq!(p[3][1], "a4*m2 + b4*n2 + c4*p2");
    has(
        &md,
        &[
            "(AB)_{11} &= a_{1} m_{1} + b_{1} n_{1} + c_{1} p_{1}",
            "Step ①",
        ],
        "row 1",
    );
    let out = run(&[
        "solve",
        "tests/fixtures/matrix-product/notes-4x3-by-2x2.toml",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    has(
        &err,
        &[
            "cannot multiply a 4×3 matrix by a 2×2 matrix",
            "notes-4x3-by-2x2.toml:15:8",
            "field: matrices[2].rows",
        ],
        "row 1 refused",
    );
}

#[test]
fn row_02_gate_2014_rotation_about_the_origin() {
    let (md, v) = page("problems/transform-2d/01-gate-2014-rotation-about-origin.toml");
    close(&v["images"][0]["value"], &[-5.0, 2.0], "P'");
    has(&md, &["$(-5, 2)$", "GATE 2014"], "row 2");
}

#[test]
fn row_03_gate_2016_rotation_about_a_point_stage_by_stage() {
    let (md, v) = page("problems/transform-2d/02-gate-2016-rotation-about-a-point.toml");
    let stages = &v["operations"][0]["stages"];
    let want = [[3.0, 2.0], [3.6, -0.2], [4.6, 2.8]];
    for (i, w) in want.iter().enumerate() {
        close(&stages[i]["points"][0]["value"], w, &format!("stage {i}"));
    }
    close(&v["images"][0]["value"], &[4.6, 2.8], "Q'");
    assert_eq!(v["images"][0]["coords"][0], "23/5");
    has(
        &md,
        &[
            "$(3, 2)$",
            "$(3.6, -0.2)$",
            "$(4.6, 2.8)$",
            "GATE 2016",
            "\\cos\\theta = 0.8",
        ],
        "row 3",
    );
}

#[test]
fn row_04_rotation_about_an_arbitrary_point_symbolically() {
    let (md, v) = page("problems/transform-2d/03-rotation-about-an-arbitrary-point.toml");
    let m = strings(&v["composite"]);
    let want = [
        [
            "cos(theta)",
            "-sin(theta)",
            "xp - xp*cos(theta) + yp*sin(theta)",
        ],
        [
            "sin(theta)",
            "cos(theta)",
            "yp - yp*cos(theta) - xp*sin(theta)",
        ],
        ["0", "0", "1"],
    ];
    for (i, row) in want.iter().enumerate() {
        for (j, w) in row.iter().enumerate() {
            assert!(same_expr(&m[i][j], w), "({i}, {j}): {} != {w}", m[i][j]);
        }
    }
    has(
        &md,
        &["T(x_{p}, y_{p}) \\, R\\left(\\theta\\right) \\, T(-x_{p}, -y_{p})"],
        "row 4",
    );
}

#[test]
fn row_05_scaling_shear_and_reflections_in_both_forms() {
    type Case<'a> = (&'a str, [[&'a str; 2]; 2]);
    let cases: &[Case] = &[
        ("04-scaling", [["Sx", "0"], ["0", "Sy"]]),
        ("05-shear-x", [["1", "a"], ["0", "1"]]),
        ("06-shear-y", [["1", "0"], ["b", "1"]]),
        ("07-shear-both", [["1", "a"], ["b", "1"]]),
        ("08-reflection-x-axis", [["1", "0"], ["0", "-1"]]),
        ("09-reflection-y-axis", [["-1", "0"], ["0", "1"]]),
        ("10-reflection-origin", [["-1", "0"], ["0", "-1"]]),
        ("11-reflection-y-equals-x", [["0", "1"], ["1", "0"]]),
        ("12-reflection-y-equals-minus-x", [["0", "-1"], ["-1", "0"]]),
    ];
    for (file, want) in cases {
        let (md, v) = page(&format!("problems/transform-2d/{file}.toml"));
        let op = &v["operations"][0];
        let l = strings(&op["linear"]);
        let h = strings(&op["matrix"]);
        for i in 0..2 {
            for j in 0..2 {
                assert_eq!(l[i][j], want[i][j], "{file} 2×2");
                assert_eq!(h[i][j], want[i][j], "{file} 3×3");
            }
            assert_eq!(h[i][2], "0", "{file}");
        }
        assert_eq!(h[2], ["0", "0", "1"], "{file}");
        let tex = |m: &Vec<Vec<String>>| {
            let rows: Vec<String> = m
                .iter()
                .map(|r| {
                    r.iter()
                        .map(|e| {
                            kinematex::print::latex::latex(
                                &value(e).unwrap(),
                                kinematex::print::latex::Notation::Compact,
                                &Default::default(),
                            )
                        })
                        .collect::<Vec<_>>()
                        .join(" & ")
                })
                .collect();
            // One row a line (the Markdown rule).
            format!(
                "\\begin{{bmatrix}}\n{}\n\\end{{bmatrix}}",
                rows.join(" \\\\\n")
            )
        };
        has(&md, &[&tex(&l), &tex(&h)], file);
        assert!(
            v["images"].as_array().is_some_and(|a| !a.is_empty()),
            "{file}"
        );
    }
}

#[test]
fn row_06_pure_translation_with_the_notes_slip() {
    let (md, v) = page("problems/frames/01-pure-translation.toml");
    let t = strings(&v["transform"]);
    assert_eq!([&t[0][3], &t[1][3], &t[2][3]], ["0", "2", "1"]);
    close(&v["points"][0]["mapped"]["value"], &[0.0, 4.0, 4.0], "¹p");
    has(
        &md,
        &[
            "$(0, 4, 4)$",
            "The notes write $4$ as the last entry",
            "\\cos 90^{\\circ}",
            "\\cos 0^{\\circ}",
        ],
        "row 6",
    );
}

#[test]
fn row_07_translation_of_a_vector_position_against_free() {
    let (md, v) = page("problems/frames/02-translation-of-a-vector.toml");
    let t = strings(&v["transform"]);
    assert_eq!([&t[0][3], &t[1][3], &t[2][3]], ["8", "5", "0"]);
    close(
        &v["vectors"][0]["position"]["value"],
        &[33.0, 15.0, 20.0],
        "position",
    );
    close(
        &v["vectors"][0]["free"]["value"],
        &[25.0, 10.0, 20.0],
        "free",
    );
    has(
        &md,
        &["33\\hat{i} + 15\\hat{j} + 20\\hat{k}", "$w = 0$"],
        "row 7",
    );
}

#[test]
fn row_08_pure_rotation_exact_and_approximate() {
    let (md, v) = page("problems/rotations/02-pure-rotation.toml");
    let t = strings(&v["transform"]);
    assert_eq!(t[0][..2], ["sqrt(3)/2", "-1/2"]);
    assert_eq!(t[1][..2], ["1/2", "sqrt(3)/2"]);
    close(
        &v["transform_value"][0],
        &[3f64.sqrt() / 2.0, -0.5, 0.0, 0.0],
        "row 1",
    );
    has(&md, &["\\frac{\\sqrt{3}}{2} & -0.5", "0.866"], "row 8");
}

#[test]
fn row_09_gate_2016_translate_then_rotate_about_z() {
    let (md, v) = page("problems/rotations/03-gate-2016-translate-then-rotate.toml");
    let p = &v["points"][0];
    close(
        &p["stages"][0]["value"],
        &[3.0, 6.0, -9.0],
        "after the translation",
    );
    close(
        &p["stages"][1]["value"],
        &[-6.0, 3.0, -9.0],
        "after the rotation",
    );
    close(&p["mapped"]["value"], &[-6.0, 3.0, -9.0], "P");
    has(&md, &["(3, 6, -9)", "(-6, 3, -9)", "GATE 2016"], "row 9");
}

#[test]
fn row_10_rotation_and_translation_with_the_notes_slip() {
    let (md, v) = page("problems/rotations/04-rotation-and-translation.toml");
    let p = &v["points"][0]["mapped"];
    let c: Vec<&str> = p["coords"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap())
        .collect();
    assert!(
        same_expr(c[1], "7 - 3*sqrt(3)") && same_expr(c[2], "10 + 2*sqrt(3)"),
        "{c:?}"
    );
    close(
        &p["value"],
        &[9.0, 7.0 - 3.0 * 3f64.sqrt(), 10.0 + 2.0 * 3f64.sqrt()],
        "¹P",
    );
    has(
        &md,
        &[
            "7 - 3\\sqrt{3}",
            "10 + 2\\sqrt{3}",
            "1.804",
            "13.464",
            "The notes write $13.467$",
        ],
        "row 10",
    );
    assert!(
        !md.contains("The notes write $1.804$"),
        "1.804 is only rounded"
    );
}

#[test]
fn row_11_principal_rotations_from_dot_products() {
    let (md, v) = page("problems/rotations/01-principal-rotations.toml");
    let t = strings(&v["transform"]);
    assert_eq!(t[0][..3], ["cos(theta)", "-sin(theta)", "0"]);
    assert_eq!(t[1][..3], ["sin(theta)", "cos(theta)", "0"]);
    has(
        &md,
        &[
            "\\cos\\left(90^{\\circ} + \\theta\\right)",
            "\\cos\\left(90^{\\circ} - \\theta\\right)",
            "R_{x}(\\theta) = \\begin{bmatrix}\n1 & 0 & 0 \\\\\n0 & \\cos \\theta & -\\sin \\theta \\\\\n0 & \\sin \\theta & \\cos \\theta\n\\end{bmatrix}",
            "R_{y}(\\theta) = \\begin{bmatrix}\n\\cos \\theta & 0 & \\sin \\theta \\\\\n0 & 1 & 0 \\\\\n-\\sin \\theta & 0 & \\cos \\theta\n\\end{bmatrix}",
        ],
        "row 11",
    );
}

#[test]
fn row_12_sequence_about_fixed_axes_first_goes_last() {
    let (md, v) = page("problems/rotations/05-sequence-about-x-then-y.toml");
    let r = strings(&v["rotation"]);
    let want = [
        [
            "cos(theta2)",
            "sin(theta1)*sin(theta2)",
            "cos(theta1)*sin(theta2)",
        ],
        ["0", "cos(theta1)", "-sin(theta1)"],
        [
            "-sin(theta2)",
            "sin(theta1)*cos(theta2)",
            "cos(theta1)*cos(theta2)",
        ],
    ];
    for (i, row) in want.iter().enumerate() {
        for (j, w) in row.iter().enumerate() {
            assert!(same_expr(&r[i][j], w), "({i}, {j})");
        }
    }
    assert_eq!(v["order"], serde_json::json!([2, 1]));
    has(
        &md,
        &[
            "R_{y}\\left(\\theta_{2}\\right)\\,R_{x}\\left(\\theta_{1}\\right)",
            "c_{2} & s_{1} s_{2} & c_{1} s_{2}",
            "the first rotation goes last",
        ],
        "row 12",
    );
}

#[test]
fn rows_13_15_16_17_direct_kinematics_and_dh_pages() {
    let cases: &[(&str, usize, usize, &str, &str)] = &[
        (
            "problems/dh/dh-planar-2r.toml",
            0,
            3,
            "L1*cos(theta1) + L2*cos(theta1 + theta2)",
            "L_{1} c_{1} + L_{2} C_{12}",
        ),
        (
            "problems/dh/dh-planar-3r.toml",
            1,
            3,
            "L1*sin(theta1) + L2*sin(theta1 + theta2) + L3*sin(theta1 + theta2 + theta3)",
            "S_{123}",
        ),
        (
            "problems/dh/dh-one-link.toml",
            0,
            1,
            "-sin(theta)*cos(alpha)",
            "the link twist",
        ),
        ("problems/dh/scara.toml", 2, 3, "L12 + d3 - L4", "C_{124}"),
    ];
    for (file, i, j, entry, on_page) in cases {
        let (md, v) = page(file);
        let t = strings(&v["transform"]);
        assert!(same_expr(&t[*i][*j], entry), "{file}: {}", t[*i][*j]);
        has(&md, &[on_page], file);
    }
}

#[test]
fn euler_angles_of_a_numeric_rotation_both_solutions() {
    let (md, v) = page("problems/rotations/06-zyz-euler-angles.toml");
    let zyz = &v["euler"]["zyz"]["solutions"];
    close(&zyz[0]["degrees"], &[30.0, 45.0, 60.0], "ZYZ 1");
    close(&zyz[1]["degrees"], &[-150.0, -45.0, -120.0], "ZYZ 2");
    assert_eq!(
        v["euler"]["roll_pitch_yaw"]["solutions"]
            .as_array()
            .map(Vec::len),
        Some(2)
    );
    has(
        &md,
        &["| $1$ | $30^{\\circ}$ | $45^{\\circ}$ | $60^{\\circ}$ |"],
        "ZYZ table",
    );
}

#[test]
fn every_2d_page_carries_a_figure_of_both_shapes() {
    let dir = root().join("problems/transform-2d");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 13);
    for f in files {
        let rel = f
            .strip_prefix(root())
            .unwrap()
            .to_string_lossy()
            .to_string();
        let s = solve_bundled(&rel);
        let svgs: Vec<String> = s
            .steps
            .iter()
            .flat_map(|st| &st.blocks)
            .filter_map(|b| match b {
                kinematex::solution::Block::Figure { figure, .. } => Some(svg(figure, Lang::En)),
                _ => None,
            })
            .collect();
        assert_eq!(svgs.len(), 1, "{rel}: one figure");
        let doc = roxmltree::Document::parse(&svgs[0]).unwrap_or_else(|e| panic!("{rel}: {e}"));
        assert_eq!(doc.root_element().tag_name().name(), "svg", "{rel}");
        for class in ["before", "after"] {
            let g = doc
                .descendants()
                .find(|n| {
                    n.attribute("class")
                        .is_some_and(|c| c.split(' ').any(|w| w == class))
                })
                .unwrap_or_else(|| panic!("{rel}: no {class} group"));
            let marks = g
                .children()
                .filter(|n| matches!(n.tag_name().name(), "polygon" | "circle"))
                .count();
            assert!(marks > 0, "{rel}: the {class} shape is empty");
        }
        assert_eq!(
            svgs[0],
            solve_bundled(&rel)
                .steps
                .iter()
                .flat_map(|st| st.blocks.clone())
                .find_map(|b| match b {
                    kinematex::solution::Block::Figure { figure, .. } => {
                        Some(svg(&figure, Lang::En))
                    }
                    _ => None,
                })
                .unwrap(),
            "{rel}: deterministic"
        );
    }
}

mod properties;
mod refused;
