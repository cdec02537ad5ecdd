//! The hand arithmetic on the numeric pages: every numeric bundled problem, whatever its kind,
//! shows its substitution step (the formula with the problem's numbers in, each row by column,
//! the special angles as a student writes them), and the rounded lines of the inverse
//! kinematics add up to what they claim.
//!
//! **Which problems are numeric.** A problem is numeric when no symbol of its inputs is left
//! free: every expression of the file (the points, angles, translations, joint values, link
//! lengths, targets, DH parameters, matrix entries …, that is every string field but the words:
//! titles, statements, names, labels, kinds, axes, ops, joint types, conventions, directions,
//! mirrors) has only numbers and the symbols the file's own `[values]` table gives a number.
//! The values a `[figure]` is drawn at do not make a problem numeric: they place the drawing of
//! a symbolic result (those pages show their images at the figure's values, checked below too,
//! but need not). So `theta = "q1"` in a DH row, `angle = "theta"`, `factors = ["Sx", "Sy"]`
//! make a page symbolic; `angle = "30deg"`, `links = ["L1", "L2"]` with `[values] L1 = "1"`
//! make it numeric.

use kinematex::Lang;
use kinematex::render::markdown::markdown;

use crate::chapters::has;
use crate::common::{names_in, root, solve_bundled};

/// The string fields that are words, not expressions.
const WORDS: &[&str] = &[
    "title",
    "statement",
    "kind",
    "name",
    "labels",
    "axes",
    "axis",
    "rotate",
    "op",
    "joint",
    "convention",
    "direction",
    "mirror",
    "expect",
];

/// The names an expression may use that are not symbols.
const NOT_SYMBOLS: &[&str] = &["sin", "cos", "tan", "sqrt", "pi", "deg", "rad"];

/// The free symbols of an expression: identifiers not preceded by a digit (`30deg`, `1e-3`
/// are numbers) that are not function names or units.
fn symbols_in(expr: &str) -> Vec<String> {
    let mut out = Vec::new();
    let chars: Vec<char> = expr.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_ascii_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            let after_digit = start > 0 && chars[start - 1].is_ascii_digit();
            let word: String = chars[start..i].iter().collect();
            if !after_digit && !NOT_SYMBOLS.contains(&word.as_str()) {
                out.push(word);
            }
        } else {
            i += 1;
        }
    }
    out
}

/// Every expression of a problem file with the key it is under, and the symbols its
/// `[values]` table gives numbers.
fn expressions(v: &toml::Value, key: &str, out: &mut Vec<String>, bound: &mut Vec<String>) {
    match v {
        toml::Value::String(s) if !WORDS.contains(&key) => out.push(s.clone()),
        toml::Value::Array(xs) => {
            for x in xs {
                expressions(x, key, out, bound);
            }
        }
        toml::Value::Table(t) => {
            for (k, x) in t {
                // The figure's values only place the drawing.
                if key == "figure" && k == "values" {
                    continue;
                }
                if k == "values"
                    && let toml::Value::Table(vals) = x
                {
                    bound.extend(vals.keys().cloned());
                }
                expressions(x, k, out, bound);
            }
        }
        _ => {}
    }
}

/// Whether a problem file is numeric, by the rule of this module.
fn is_numeric(text: &str) -> bool {
    let v: toml::Value = toml::from_str(text).expect("a problem file");
    let (mut exprs, mut bound) = (Vec::new(), Vec::new());
    expressions(&v, "", &mut exprs, &mut bound);
    exprs
        .iter()
        .flat_map(|e| symbols_in(e))
        .all(|s| bound.contains(&s))
}

#[test]
fn the_numeric_rule_reads_the_files() {
    let cases = [
        (
            "kind = \"rotation-sequence\"\naxes = \"moving\"\n[[rotations]]\naxis = \"z\"\nangle = \"30deg\"\n",
            true,
        ),
        (
            "kind = \"rotation-sequence\"\naxes = \"fixed\"\n[[rotations]]\naxis = \"x\"\nangle = \"theta1\"\n",
            false,
        ),
        (
            "kind = \"ik-planar\"\n[arm]\nlinks = [\"L1\", \"L2\"]\n[target]\nx = \"1.2\"\ny = \"sqrt(3)/2\"\n[values]\nL1 = \"1\"\nL2 = \"0.8\"\n",
            true,
        ),
        (
            "kind = \"ik-planar\"\n[arm]\nlinks = [\"L1\", \"L2\"]\n[target]\nx = \"1.2\"\ny = \"0.5\"\n[values]\nL1 = \"1\"\n",
            false,
        ),
        (
            "kind = \"transform-2d\"\n[[operations]]\nop = \"scale\"\nfactors = [\"Sx\", \"2\"]\n[figure]\nvalues = { Sx = \"2\" }\n",
            false,
        ),
        (
            "kind = \"dh-forward\"\n[robot]\nname = \"arm\"\n[[robot.links]]\njoint = \"revolute\"\na = \"0.4318\"\nalpha = \"-pi/2\"\nd = \"0\"\ntheta = \"q1\"\n",
            false,
        ),
        (
            "kind = \"frames-3d\"\n[[frame.motions]]\nrotate = \"z\"\nangle = \"1e-3rad\"\n",
            true,
        ),
    ];
    for (text, numeric) in cases {
        assert_eq!(is_numeric(text), numeric, "{text}");
    }
}

/// Each numeric bundled problem, with what its page must say by hand; and the symbolic pages
/// with checks of their own (`&[]`: a symbolic page, with no "by hand" on it).
const PAGES: &[(&str, &[&str])] = &[
    (
        "transform-2d/00b-translating-a-triangle.toml",
        &[
            "A:\\quad x' &= 1(1) + 1(0) + 1(3) = 1 + 3 = 4",
            "C:\\quad x' &= 1(1) + 3(0) + 1(3) = 1 + 3 = 4 \\\\\ny' &= 1(0) + 3(1) + 1(2) = 3 + 2 = 5",
        ],
    ),
    (
        "transform-2d/01-gate-2014-rotation-about-origin.toml",
        &[
            "\\cos 90^{\\circ} = 0, \\quad \\sin 90^{\\circ} = 1",
            "P:\\quad x' &= 2(0) + 5(-1) + 1(0) = -5",
            "y' &= 2(1) + 5(0) + 1(0) = 2",
        ],
    ),
    (
        "transform-2d/02-gate-2016-rotation-about-a-point.toml",
        &[
            "Q:\\quad x' &= 4(1) + 5(0) + 1(-1) = 4 - 1 = 3",
            "x' &= 3(0.8) + 2(0.6) + 1(0) = 2.4 + 1.2 = 3.6",
            "y' &= 3(-0.6) + 2(0.8) + 1(0) = -1.8 + 1.6 = -0.2",
            "x' &= 3.6(1) + (-0.2)(0) + 1(1) = 3.6 + 1 = 4.6",
            "y' &= 3.6(0) + (-0.2)(1) + 1(3) = -0.2 + 3 = 2.8",
        ],
    ),
    (
        "transform-2d/03-rotation-about-an-arbitrary-point.toml",
        &[],
    ),
    // Symbolic factors: the images at the figure's values, by hand.
    (
        "transform-2d/04-scaling.toml",
        &["B' &= (3 S_{x}, S_{y}) = (3(2), 1.5) = (6, 1.5)"],
    ),
    (
        "transform-2d/05-shear-x.toml",
        &["C' &= (a + 1, 1) = (1.5 + 1, 1) = (2.5, 1)"],
    ),
    (
        "transform-2d/06-shear-y.toml",
        &["C' &= (1, b + 1) = (1, 0.5 + 1) = (1, 1.5)"],
    ),
    (
        "transform-2d/07-shear-both.toml",
        &["C' &= (a + 1, b + 1) = (1 + 1, 0.5 + 1) = (2, 1.5)"],
    ),
    (
        "transform-2d/08-reflection-x-axis.toml",
        &["y' &= 4(0) + 1(-1) + 1(0) = -1"],
    ),
    (
        "transform-2d/09-reflection-y-axis.toml",
        &["B:\\quad x' &= 4(-1) + 1(0) + 1(0) = -4"],
    ),
    (
        "transform-2d/10-reflection-origin.toml",
        &["y' &= 1(0) + 3(-1) + 1(0) = -3"],
    ),
    (
        "transform-2d/11-reflection-y-equals-x.toml",
        &["y' &= 4(1) + 1(0) + 1(0) = 4"],
    ),
    (
        "transform-2d/12-reflection-y-equals-minus-x.toml",
        &["y' &= 4(-1) + 1(0) + 1(0) = -4"],
    ),
    (
        "transform-2d/13-reflection-in-a-line.toml",
        &[
            "A:\\quad x' &= 1(0.6) + 1(0.8) + 1(-1.6) = 0.6 + 0.8 - 1.6 = -0.2",
            "y' &= 1.2(0) + 9.6(1) + 1(1) = 9.6 + 1 = 10.6",
        ],
    ),
    (
        "frames/01-pure-translation.toml",
        &["{}^{1}p_{y} &= 0(0) + 2(1) + 3(0) + 1(2) = 2 + 2 = 4"],
    ),
    (
        "frames/02-translation-of-a-vector.toml",
        &[
            "{}^{1}v_{x} &= 25(1) + 10(0) + 20(0) + 1(8) = 25 + 8 = 33",
            "{}^{1}v_{x} &= 25(1) + 10(0) + 20(0) + 0(8) = 25",
        ],
    ),
    ("rotations/01-principal-rotations.toml", &[]),
    (
        "rotations/02-pure-rotation.toml",
        &["\\cos 30^{\\circ} = \\frac{\\sqrt{3}}{2} \\approx 0.866, \\quad \\sin 30^{\\circ} = "],
    ),
    (
        "rotations/03-gate-2016-translate-then-rotate.toml",
        &[
            "x &= 1(1) + 3(0) + (-5)(0) + 1(2) = 1 + 2 = 3",
            "x &= 3(0) + 6(-1) + (-9)(0) + 1(0) = -6",
        ],
    ),
    (
        "rotations/04-rotation-and-translation.toml",
        &[
            // ½ as the printers write it (0.5 or a fraction), so only the rest is fixed here.
            "\\quad \\sin 60^{\\circ} = \\frac{\\sqrt{3}}{2} \\approx 0.866",
            "{}^{1}P_{y} &= 2(0) + 4",
            " + 6\\left(-\\frac{\\sqrt{3}}{2}\\right) + 1(5) = 2 - 3\\sqrt{3} + 5 = 7 - 3\\sqrt{3}",
        ],
    ),
    ("rotations/05-sequence-about-x-then-y.toml", &[]),
    (
        "rotations/06-zyz-euler-angles.toml",
        &[
            // The special angles, ½ as the page's matrices write it.
            "\\cos 30^{\\circ} = \\frac{\\sqrt{3}}{2} \\approx 0.866, \\quad \\sin 30^{\\circ} = \\frac{1}{2}",
            "\\cos 45^{\\circ} = \\frac{\\sqrt{2}}{2} \\approx 0.707, \\quad \\sin 45^{\\circ} = \\frac{\\sqrt{2}}{2} \\approx 0.707",
            // The substitution into the product.
            "{}^{1}R_{2} = R_{z}\\left(30^{\\circ}\\right)\\,R_{y}\\left(45^{\\circ}\\right)\\,R_{z}\\left(60^{\\circ}\\right) = \\begin{bmatrix}\n\\frac{\\sqrt{3}}{2} & -\\frac{1}{2} & 0",
            // Each entry, row by column, two matrices at a time.
            "m_{11} &= \\left(\\frac{\\sqrt{3}}{2}\\right)\\left(\\frac{\\sqrt{2}}{2}\\right) + \\left(-\\frac{1}{2}\\right)(0) + 0\\left(-\\frac{\\sqrt{2}}{2}\\right) = \\frac{\\sqrt{6}}{4}",
            "m_{32} &= 0(0) + 0(1) + 1(0) = 0",
            "r_{11} &= \\left(\\frac{\\sqrt{6}}{4}\\right)\\left(\\frac{1}{2}\\right) + \\left(-\\frac{1}{2}\\right)\\left(\\frac{\\sqrt{3}}{2}\\right) + \\left(\\frac{\\sqrt{6}}{4}\\right)(0) = -\\frac{\\sqrt{3}}{4} + \\frac{\\sqrt{6}}{8}",
            "r_{21} &= \\left(\\frac{\\sqrt{2}}{4}\\right)\\left(\\frac{1}{2}\\right) + \\left(\\frac{\\sqrt{3}}{2}\\right)\\left(\\frac{\\sqrt{3}}{2}\\right) + \\left(\\frac{\\sqrt{2}}{4}\\right)(0) = \\frac{3}{4} + \\frac{\\sqrt{2}}{8}",
        ],
    ),
    (
        "kinematics/02-ik-2r-notes.toml",
        &[
            "L_{1}^{2} \\left(c_{1}^{2} + s_{1}^{2}\\right)",
            "&= \\frac{1.2^2 + 0.5^2 - 1^2 - 0.8^2}{2(1)(0.8)} \\\\ &= \\frac{1.44 + 0.25 - 1 - 0.64}{1.6} \\\\ &= \\frac{0.05}{1.6} \\\\ &= 0.03125",
            "k_1 &= L_{1} + L_{2} c_{2} = 1 + 0.8(0.03125) = 1.025",
        ],
    ),
    (
        "kinematics/03-ik-2r-boundary.toml",
        &[
            "&= \\frac{0.84^2 + 1.12^2 - 0.6^2 - 0.8^2}{2(0.6)(0.8)}",
            "s_{2} &= \\sqrt{1 - 1^2} = 0",
        ],
    ),
    (
        "kinematics/04-ik-2r-unreachable.toml",
        &[
            "&= \\frac{1.5^2 + 1.2^2 - 1^2 - 0.8^2}{2(1)(0.8)}",
            "&= 1.28125",
        ],
    ),
    (
        "kinematics/06-ik-3r-notes.toml",
        &[
            "x_w &= 1.2 - 0.3\\cos 30^{\\circ} = 1.2 - 0.3\\left(\\frac{\\sqrt{3}}{2}\\right) \\approx 0.9402",
            "y_w &= 0.9 - 0.3\\sin 30^{\\circ} = 0.9 - 0.3\\left(\\frac{1}{2}\\right) = 0.75",
            "&\\approx \\frac{0.9402^2 + 0.75^2 - 1^2 - 0.8^2}{2(1)(0.8)}",
        ],
    ),
    (
        "beyond/01-scara-ik.toml",
        &[
            "&= \\frac{0.4^2 + 0.25^2 - 0.35^2 - 0.3^2}{2(0.35)(0.3)}",
            "d_{3} = 0.45 - \\left(0.4 - 0.1\\right) = 0.15",
        ],
    ),
];

#[test]
fn every_numeric_page_shows_its_substitution_step() {
    // Every numeric bundled problem, of any kind, is listed with its lines, so that a new one
    // cannot go unchecked.
    let problems = root().join("problems");
    let mut numeric = Vec::new();
    for chapter in names_in(&problems) {
        let dir = problems.join(&chapter);
        if !dir.is_dir() {
            continue;
        }
        for name in names_in(&dir).iter().filter(|n| n.ends_with(".toml")) {
            let rel = format!("{chapter}/{name}");
            let text = std::fs::read_to_string(dir.join(name)).unwrap();
            if is_numeric(&text) {
                let listed = PAGES.iter().find(|(p, _)| *p == rel);
                assert!(
                    listed.is_some_and(|(_, parts)| !parts.is_empty()),
                    "{rel} is numeric: list its substitution step here"
                );
                numeric.push(rel);
            }
        }
    }
    // The rule finds the numeric pages of every kind that has them.
    assert!(numeric.len() >= 20, "{numeric:?}");
    for (rel, parts) in PAGES {
        let md = markdown(&solve_bundled(&format!("problems/{rel}")), Lang::En);
        has(&md, parts, rel);
        if parts.is_empty() {
            assert!(!numeric.contains(&rel.to_string()), "{rel}");
            assert!(
                !md.to_lowercase().contains("by hand"),
                "{rel}: by hand on a symbolic page"
            );
        }
    }
}

/// The numbers of a LaTeX fragment, in order: `atan2\left(-0.447, 1.6298\right)` gives
/// −0.447 and 1.6298.
fn numbers(s: &str) -> Vec<f64> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let chars: Vec<char> = s.chars().collect();
    for (i, c) in chars.iter().enumerate() {
        let starts_negative = *c == '-'
            && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit())
            && (i == 0 || matches!(chars[i - 1], '(' | ' ' | '{'));
        if c.is_ascii_digit() || *c == '.' || (starts_negative && cur.is_empty()) {
            cur.push(*c);
        } else if !cur.is_empty() {
            out.extend(cur.parse::<f64>().ok());
            cur.clear();
        }
    }
    out.extend(cur.parse::<f64>().ok());
    out
}

/// The text between `from` and the next `until`, for every `from` in `md`.
fn pieces<'a>(md: &'a str, from: &str, until: &str) -> Vec<&'a str> {
    md.match_indices(from)
        .map(|(i, _)| {
            let rest = &md[i + from.len()..];
            &rest[..rest.find(until).unwrap_or(rest.len())]
        })
        .collect()
}

#[test]
fn the_rounded_lines_of_inverse_kinematics_add_up() {
    // Rounded to 4 decimals, a line's result may differ from what its rounded operands give
    // by a few units in the last place.
    let close = |a: f64, b: f64, what: &str| {
        assert!((a - b).abs() <= 2e-3, "{what}: {a} against {b}");
    };
    for rel in [
        "kinematics/02-ik-2r-notes.toml",
        "kinematics/03-ik-2r-boundary.toml",
        "kinematics/06-ik-3r-notes.toml",
        "beyond/01-scara-ik.toml",
    ] {
        let md = markdown(&solve_bundled(&format!("problems/{rel}")), Lang::En);
        // θ = atan2(a, b) ≈ r rad: the angle of the printed pair.
        let atan2 = pieces(&md, "\\operatorname{atan2}\\left(", "\\,\\mathrm{rad}");
        assert!(atan2.len() >= 2, "{rel}: no atan2 lines");
        for p in atan2 {
            let n = numbers(p);
            assert_eq!(n.len(), 3, "{rel}: {p}");
            close(n[0].atan2(n[1]), n[2], &format!("{rel}: atan2 in {p}"));
        }
        // tan θ1 = (y(k1) − x(k2)) / (x(k1) + y(k2)) ≈ top / bottom.
        for p in pieces(&md, "\\tan\\theta_{1} &= \\frac{", "\\\\") {
            let n = numbers(p);
            assert_eq!(n.len(), 10, "{rel}: {p}");
            close(
                n[0] * n[1] - n[2] * n[3],
                n[8],
                &format!("{rel}: numerator in {p}"),
            );
            close(
                n[4] * n[5] + n[6] * n[7],
                n[9],
                &format!("{rel}: denominator in {p}"),
            );
        }
        // k2 = L2(s2) ≈ k2.
        for p in pieces(&md, "k_2 &= L_{2} s_{2} = ", "\\\\") {
            let n = numbers(p);
            if n.len() == 3 {
                close(n[0] * n[1], n[2], &format!("{rel}: k2 in {p}"));
            }
        }
        // θ3 and θ4: a sum of rounded angles ≈ the angle.
        for from in ["\\theta_{3} &= ", "\\theta_{4} &= "] {
            for p in pieces(&md, from, "\\,\\mathrm{rad}") {
                let n = numbers(p);
                let sum = match from {
                    "\\theta_{3} &= " => n[0] - n[1] - n[2],
                    _ => n[0] + n[1] - n[2],
                };
                close(sum, n[n.len() - 1], &format!("{rel}: {from}{p}"));
            }
        }
    }
}

#[test]
fn numbers_are_read_off_in_order() {
    assert_eq!(
        numbers("\\left(-0.447, 1.6298\\right) \\approx -0.2677"),
        vec![-0.447, 1.6298, -0.2677]
    );
    assert_eq!(
        numbers("0.5(1.025) - 1.2(-0.7996)"),
        vec![0.5, 1.025, 1.2, -0.7996]
    );
}
