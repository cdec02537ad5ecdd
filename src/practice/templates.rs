//! The question templates: for each topic, a problem file of an existing kind drawn from
//! parameter ranges that keep the hand arithmetic clean (the special angles 0°, 30°, 45°, 60°,
//! 90° … and small whole numbers or one decimal), with its statement as an exam writes it.
//!
//! A template only writes the problem; the engine solves and verifies it, and its `results`
//! are the answer. Nothing here computes an answer.

use super::rng::Rng;

mod draft;

pub(crate) use draft::{Draft, matrix_tex, tex, toml_str};
use draft::{column_tex, deg, deg_tex, exact, toml_list};

pub(crate) fn matrix_product(r: &mut Rng) -> Draft {
    const SHAPES: &[(usize, usize, usize)] =
        &[(2, 2, 2), (2, 3, 2), (3, 3, 1), (2, 2, 1), (3, 2, 2)];
    const ENTRIES: &[i32] = &[-3, -2, -1, 0, 1, 2, 3, 4, 5];
    let (m, k, n) = r.pick(SHAPES);
    let mut draw = |rows: usize, cols: usize| -> Vec<Vec<String>> {
        (0..rows)
            .map(|_| (0..cols).map(|_| r.pick(ENTRIES).to_string()).collect())
            .collect()
    };
    let a = draw(m, k);
    let b = draw(k, n);
    let statement = format!(
        "Find the product $AB$ ({m}×{k} times {k}×{n}) of\n\n{}\n\nand\n\n{}",
        matrix_tex(Some("A"), &a),
        matrix_tex(Some("B"), &b)
    );
    let rows = |x: &[Vec<String>]| {
        let lines: Vec<String> = x.iter().map(|r| format!("    {},", toml_list(r))).collect();
        format!("[\n{}\n]", lines.join("\n"))
    };
    let body = format!(
        "[[matrices]]\nname = \"A\"\nrows = {}\n\n[[matrices]]\nname = \"B\"\nrows = {}\n",
        rows(&a),
        rows(&b)
    );
    Draft {
        title: "Practice: a matrix product".into(),
        kind: "matrix-product",
        statement,
        body,
    }
}

// ---------------------------------------------------------------------------------------------
// 2D transformations.

/// One 2D operation of a question.
#[derive(Clone, Debug)]
enum Op2 {
    Rotate {
        deg: i32,
        clockwise: bool,
        about: Option<(i32, i32)>,
    },
    Translate(i32, i32),
    Scale {
        x: &'static str,
        y: &'static str,
        about: Option<(i32, i32)>,
    },
    Reflect(&'static str),
    Shear {
        x: Option<&'static str>,
        y: Option<&'static str>,
    },
}

impl Op2 {
    fn draw(r: &mut Rng) -> Op2 {
        const ANGLES: &[i32] = &[30, 45, 60, 90, 90, 120, 180, 270];
        const PIVOTS: &[i32] = &[-2, -1, 1, 2, 3];
        const SHIFT: &[i32] = &[-4, -3, -2, -1, 0, 1, 2, 3, 4, 5];
        const FACTORS: &[&str] = &["2", "3", "0.5", "-1", "1.5"];
        const SHEARS: &[&str] = &["1", "2", "0.5", "-1", "3"];
        const MIRRORS: &[&str] = &["x-axis", "y-axis", "origin", "y = x", "y = -x"];
        match r.below(5) {
            0 => {
                let about = r.chance(1, 3).then(|| (r.pick(PIVOTS), r.pick(PIVOTS)));
                Op2::Rotate {
                    deg: r.pick(ANGLES),
                    clockwise: r.chance(1, 3),
                    about,
                }
            }
            1 => {
                let (dx, dy) = (r.pick(SHIFT), r.pick(SHIFT));
                if dx == 0 && dy == 0 {
                    Op2::Translate(5, 0)
                } else {
                    Op2::Translate(dx, dy)
                }
            }
            2 => {
                let x = r.pick(FACTORS);
                let y = if r.chance(1, 2) { x } else { r.pick(FACTORS) };
                let about = r.chance(1, 4).then(|| (r.pick(PIVOTS), r.pick(PIVOTS)));
                Op2::Scale { x, y, about }
            }
            3 => Op2::Reflect(r.pick(MIRRORS)),
            _ => {
                let k = r.pick(SHEARS);
                match r.below(3) {
                    0 => Op2::Shear {
                        x: Some(k),
                        y: None,
                    },
                    1 => Op2::Shear {
                        x: None,
                        y: Some(k),
                    },
                    _ => Op2::Shear {
                        x: Some(k),
                        y: Some(r.pick(SHEARS)),
                    },
                }
            }
        }
    }

    /// The operation as a phrase: "rotate by $90^{\circ}$ anticlockwise about the origin".
    fn phrase(&self) -> String {
        let point = |(x, y): (i32, i32)| format!("the point $({x}, {y})$");
        match self {
            Op2::Rotate {
                deg,
                clockwise,
                about,
            } => format!(
                "rotate by ${}$ {} about {}",
                deg_tex(*deg),
                if *clockwise {
                    "clockwise"
                } else {
                    "anticlockwise"
                },
                about.map_or("the origin".to_string(), point)
            ),
            Op2::Translate(dx, 0) => format!("translate {dx} along $x$"),
            Op2::Translate(0, dy) => format!("translate {dy} along $y$"),
            Op2::Translate(dx, dy) => format!("translate by $({dx}, {dy})$"),
            Op2::Scale { x, y, about } => {
                let by = if x == y {
                    format!("by the factor ${}$", tex(x))
                } else {
                    format!("by $S_x = {}$, $S_y = {}$", tex(x), tex(y))
                };
                format!(
                    "scale {by} about {}",
                    about.map_or("the origin".to_string(), point)
                )
            }
            Op2::Reflect(m) => match *m {
                "x-axis" => "reflect in the $x$-axis".into(),
                "y-axis" => "reflect in the $y$-axis".into(),
                "origin" => "reflect in the origin".into(),
                "y = x" => "reflect in the line $y = x$".into(),
                _ => "reflect in the line $y = -x$".into(),
            },
            Op2::Shear { x, y } => match (x, y) {
                (Some(a), None) => {
                    format!(
                        "shear in $x$ by ${}$ ($x' = {}$)",
                        tex(a),
                        plus("x", a, "y")
                    )
                }
                (None, Some(b)) => {
                    format!(
                        "shear in $y$ by ${}$ ($y' = {}$)",
                        tex(b),
                        plus("y", b, "x")
                    )
                }
                (Some(a), Some(b)) => format!(
                    "shear in both directions, $x' = {}$ and $y' = {}$",
                    plus("x", a, "y"),
                    plus("y", b, "x")
                ),
                (None, None) => unreachable!("a shear has a direction"),
            },
        }
    }

    /// The operation as an `[[operations]]` table.
    fn toml(&self) -> String {
        let pair = |(x, y): (i32, i32)| toml_list(&[x.to_string(), y.to_string()]);
        let mut out = String::from("[[operations]]\n");
        match self {
            Op2::Rotate {
                deg: d,
                clockwise,
                about,
            } => {
                out.push_str(&format!("op = \"rotate\"\nangle = \"{}\"\n", deg(*d)));
                if *clockwise {
                    out.push_str("direction = \"clockwise\"\n");
                }
                if let Some(p) = about {
                    out.push_str(&format!("about = {}\n", pair(*p)));
                }
            }
            Op2::Translate(dx, dy) => {
                out.push_str(&format!("op = \"translate\"\nby = {}\n", pair((*dx, *dy))));
            }
            Op2::Scale { x, y, about } => {
                out.push_str("op = \"scale\"\n");
                if x == y {
                    out.push_str(&format!("factor = {}\n", toml_str(x)));
                } else {
                    out.push_str(&format!("factors = {}\n", toml_list(&[x, y])));
                }
                if let Some(p) = about {
                    out.push_str(&format!("about = {}\n", pair(*p)));
                }
            }
            Op2::Reflect(m) => {
                out.push_str(&format!("op = \"reflect\"\nmirror = {}\n", toml_str(m)))
            }
            Op2::Shear { x, y } => {
                out.push_str("op = \"shear\"\n");
                if let Some(a) = x {
                    out.push_str(&format!("x = {}\n", toml_str(a)));
                }
                if let Some(b) = y {
                    out.push_str(&format!("y = {}\n", toml_str(b)));
                }
            }
        }
        out
    }
}

/// `x + k y` in LaTeX, as a person writes it (`x + y`, `x - y`, `x + 0.5 y`).
fn plus(a: &str, k: &str, b: &str) -> String {
    match k {
        "1" => format!("{a} + {b}"),
        "-1" => format!("{a} - {b}"),
        k if k.starts_with('-') => format!("{a} - {} {b}", tex(&k[1..])),
        k => format!("{a} + {} {b}", tex(k)),
    }
}

pub(crate) fn transform_2d(r: &mut Rng) -> Draft {
    const COORDS: &[i32] = &[-2, -1, 1, 2, 3, 4, 5];
    // The exam's classic first: rotate 90° about the origin (Z), then translate along x.
    let ops = match r.below(10) {
        0 => vec![
            Op2::Rotate {
                deg: 90,
                clockwise: false,
                about: None,
            },
            Op2::Translate(r.pick(&[2, 3, 4, 5]), 0),
        ],
        1..=3 => {
            let first = Op2::draw(r);
            let mut second = Op2::draw(r);
            // Two translations in a row are one translation: no question in that.
            while matches!((&first, &second), (Op2::Translate(..), Op2::Translate(..))) {
                second = Op2::draw(r);
            }
            vec![first, second]
        }
        _ => vec![Op2::draw(r)],
    };
    let triangle = r.chance(1, 4);
    let (shape_toml, shape_tex) = if triangle {
        const TRIANGLES: &[[(i32, i32); 3]] = &[
            [(1, 1), (4, 1), (1, 3)],
            [(0, 0), (2, 0), (0, 2)],
            [(1, 0), (3, 1), (2, 3)],
            [(2, 2), (4, 2), (3, 4)],
        ];
        let t = r.pick(TRIANGLES);
        let pts: Vec<String> = t
            .iter()
            .map(|(x, y)| toml_list(&[x.to_string(), y.to_string()]))
            .collect();
        (
            format!("[shape]\npolygon = [{}]\n", pts.join(", ")),
            format!(
                "the triangle $A({}, {})$, $B({}, {})$, $C({}, {})$",
                t[0].0, t[0].1, t[1].0, t[1].1, t[2].0, t[2].1
            ),
        )
    } else {
        let (x, y) = (r.pick(COORDS), r.pick(COORDS));
        (
            format!("[shape]\npoints = [[\"{x}\", \"{y}\"]]\nlabels = [\"P\"]\n"),
            format!("the point $P({x}, {y})$"),
        )
    };
    let what = if triangle { "its corners" } else { "its image" };
    let statement = if ops.len() == 1 {
        let p = ops[0].phrase();
        let mut cs = p.chars();
        let first = cs.next().map(|c| c.to_ascii_uppercase()).unwrap_or(' ');
        let (verb, rest) = cs.as_str().split_once(' ').unwrap_or((cs.as_str(), ""));
        format!("{first}{verb} {shape_tex} {rest}. Find the transformation matrix and {what}.")
    } else {
        format!(
            "Take {shape_tex}: first {}, then {}. Find the composite transformation matrix and {what}.",
            ops[0].phrase(),
            ops[1].phrase()
        )
    };
    let mut body = shape_toml;
    for op in &ops {
        body.push('\n');
        body.push_str(&op.toml());
    }
    Draft {
        title: "Practice: a 2D transformation".into(),
        kind: "transform-2d",
        statement,
        body,
    }
}

// ---------------------------------------------------------------------------------------------
// Frames in space: a point mapped from one frame to the other.

pub(crate) fn frames_3d(r: &mut Rng) -> Draft {
    const ANGLES: &[i32] = &[30, 45, 60, 90, 90, -90, 180];
    const SHIFT: &[i32] = &[-3, -2, -1, 0, 1, 2, 3, 4, 5];
    const COORDS: &[i32] = &[-2, -1, 0, 1, 2, 3, 4, 6];
    let axis = r.pick(&["x", "y", "z"]);
    let angle = r.pick(ANGLES);
    let mut d = [r.pick(SHIFT), r.pick(SHIFT), r.pick(SHIFT)];
    if d == [0, 0, 0] {
        d = [5, 0, 0];
    }
    let rotate_first = r.chance(1, 2);
    let fixed = r.chance(1, 2);
    let inverse = r.chance(1, 2);
    let p = [r.pick(COORDS), r.pick(COORDS), r.pick(COORDS)];
    let ds: Vec<String> = d.iter().map(i32::to_string).collect();
    let ps: Vec<String> = p.iter().map(i32::to_string).collect();
    let rot_phrase = format!("a rotation by ${}$ about ${axis}$", deg_tex(angle));
    let tr_phrase = format!("a translation by ${}$", column_tex(&ds));
    let (m1, m2) = if rotate_first {
        (rot_phrase, tr_phrase)
    } else {
        (tr_phrase, rot_phrase)
    };
    let sense = if fixed {
        "both about the fixed axes of $\\lbrace 1 \\rbrace$"
    } else {
        "both about the moving axes of the frame being turned"
    };
    let (given, find) = if inverse { (1, 2) } else { (2, 1) };
    let mut statement = format!(
        "Frame $\\lbrace 2 \\rbrace$ is obtained from frame $\\lbrace 1 \\rbrace$ by {m1} followed by {m2}, {sense}. \
         A point has the coordinates ${{}}^{{{given}}}P = {}$ in frame $\\lbrace {given} \\rbrace$. \
         Find ${{}}^{{1}}T_{{2}}$",
        column_tex(&ps)
    );
    if inverse {
        statement.push_str(", its inverse ${}^{2}T_{1}$");
    }
    statement.push_str(&format!(
        " and the point's coordinates ${{}}^{{{find}}}P$ in frame $\\lbrace {find} \\rbrace$."
    ));
    let rot_toml = format!(
        "[[frame.motions]]\nrotate = \"{axis}\"\nangle = \"{}\"\n",
        deg(angle)
    );
    let tr_toml = format!("[[frame.motions]]\ntranslate = {}\n", toml_list(&ds));
    let (t1, t2) = if rotate_first {
        (rot_toml, tr_toml)
    } else {
        (tr_toml, rot_toml)
    };
    let body = format!(
        "[frame]\naxes = \"{}\"\n\n{t1}\n{t2}\n[[points]]\nname = \"P\"\ngiven-in = {given}\ncoords = {}\n",
        if fixed { "fixed" } else { "moving" },
        toml_list(&ps)
    );
    Draft {
        title: "Practice: mapping a point between two frames".into(),
        kind: "frames-3d",
        statement,
        body,
    }
}

// ---------------------------------------------------------------------------------------------
// Rotation sequences about fixed or moving axes.

pub(crate) fn rotation_sequence(r: &mut Rng) -> Draft {
    const RIGHT: &[i32] = &[90, -90, 180];
    const ANY: &[i32] = &[30, 45, 60, 90, -90, 120];
    let n = if r.chance(2, 3) { 2 } else { 3 };
    let mut axes: Vec<&str> = Vec::new();
    while axes.len() < n {
        let a = r.pick(&["x", "y", "z"]);
        if axes.last() != Some(&a) {
            axes.push(a);
        }
    }
    // One angle may be any special angle; the others are right angles, so that the product
    // stays a hand calculation.
    let free = r.below(n);
    let angles: Vec<i32> = (0..n)
        .map(|i| {
            if i == free {
                r.pick(ANY)
            } else {
                r.pick(RIGHT)
            }
        })
        .collect();
    let fixed = r.chance(1, 2);
    let steps: Vec<String> = axes
        .iter()
        .zip(&angles)
        .map(|(a, d)| format!("${}$ about ${a}$", deg_tex(*d)))
        .collect();
    let statement = format!(
        "A frame is turned {}, in this order, each about the {} axes. Find the overall rotation matrix.",
        join_then(&steps),
        if fixed {
            "fixed (world)"
        } else {
            "moving (current)"
        }
    );
    let mut body = format!("axes = \"{}\"\n", if fixed { "fixed" } else { "moving" });
    for (a, d) in axes.iter().zip(&angles) {
        body.push_str(&format!(
            "\n[[rotations]]\naxis = \"{a}\"\nangle = \"{}\"\n",
            deg(*d)
        ));
    }
    Draft {
        title: "Practice: a sequence of rotations".into(),
        kind: "rotation-sequence",
        statement,
        body,
    }
}

/// "a, then b, then c".
fn join_then(parts: &[String]) -> String {
    parts.join(", then ")
}

// ---------------------------------------------------------------------------------------------
// Arms: forward kinematics by a DH table with every joint held at its value.

/// One row of a DH table: a, alpha (degrees), d, theta (degrees); every joint is held, so the
/// rows are fixed and the transform is a matrix of numbers.
struct Row {
    a: String,
    alpha: i32,
    d: String,
    theta: i32,
}

fn dh_body(name: &str, rows: &[Row]) -> String {
    let mut body = format!(
        "[robot]\nname = {}\nconvention = \"standard\"\n",
        toml_str(name)
    );
    for row in rows {
        body.push_str(&format!(
            "\n[[robot.links]]\njoint = \"fixed\"\na = {}\nalpha = \"{}\"\nd = {}\ntheta = \"{}\"\n",
            toml_str(&row.a),
            if row.alpha == 0 {
                "0".to_string()
            } else {
                deg(row.alpha)
            },
            toml_str(&row.d),
            if row.theta == 0 {
                "0".to_string()
            } else {
                deg(row.theta)
            },
        ));
    }
    body
}

const LENGTHS: &[&str] = &["1", "2", "3", "0.5", "1.5"];
const THETA1: &[i32] = &[0, 30, 45, 60, 90, 120];
const THETA2: &[i32] = &[-90, -60, -45, -30, 30, 45, 60, 90];

fn planar(r: &mut Rng, n: usize) -> Draft {
    let lengths: Vec<&str> = (0..n).map(|_| r.pick(LENGTHS)).collect();
    let angles: Vec<i32> = (0..n)
        .map(|i| {
            if i == 0 {
                r.pick(THETA1)
            } else {
                r.pick(THETA2)
            }
        })
        .collect();
    let rows: Vec<Row> = lengths
        .iter()
        .zip(&angles)
        .map(|(l, t)| Row {
            a: l.to_string(),
            alpha: 0,
            d: "0".into(),
            theta: *t,
        })
        .collect();
    let ls: Vec<String> = lengths
        .iter()
        .enumerate()
        .map(|(i, l)| format!("$L_{} = {}$ m", i + 1, tex(l)))
        .collect();
    let ts: Vec<String> = angles
        .iter()
        .enumerate()
        .map(|(i, t)| format!("$\\theta_{} = {}$", i + 1, deg_tex(*t)))
        .collect();
    let statement = format!(
        "A planar {n}R arm has the links {}. Find ${{}}^{{0}}T_{{{n}}}$ and the position $(x, y)$ \
         of its end point for {}. The joints are held at these angles, so each row of the DH \
         table is a fixed one.",
        ls.join(", "),
        ts.join(", ")
    );
    Draft {
        title: format!("Practice: forward kinematics of a {n}R arm"),
        kind: "dh-forward",
        statement,
        body: dh_body(&format!("planar {n}R arm"), &rows),
    }
}

pub(crate) fn forward_2r(r: &mut Rng) -> Draft {
    planar(r, 2)
}

pub(crate) fn forward_3r(r: &mut Rng) -> Draft {
    planar(r, 3)
}

pub(crate) fn scara_forward(r: &mut Rng) -> Draft {
    let l11 = r.pick(&["0.3", "0.4", "0.5"]);
    let l12 = r.pick(&["0.4", "0.5", "0.6"]);
    let l2 = r.pick(&["0.2", "0.3", "0.4"]);
    let l4 = r.pick(&["0.1", "0.2"]);
    let t1 = r.pick(&[0, 30, 45, 60, 90]);
    let t2 = r.pick(&[-90, -60, -30, 30, 45, 60, 90]);
    let d3 = r.pick(&["0.1", "0.2", "0.3"]);
    let t4 = r.pick(&[0, 30, 45, 90, -90]);
    let rows = [
        Row {
            a: l11.into(),
            alpha: 0,
            d: l12.into(),
            theta: t1,
        },
        Row {
            a: l2.into(),
            alpha: 0,
            d: "0".into(),
            theta: t2,
        },
        Row {
            a: "0".into(),
            alpha: 180,
            d: d3.into(),
            theta: 0,
        },
        Row {
            a: "0".into(),
            alpha: 0,
            d: l4.into(),
            theta: t4,
        },
    ];
    let statement = format!(
        "The SCARA of the notes (DH rows $(L_{{11}}, 0, L_{{12}}, \\theta_1)$, $(L_2, 0, 0, \\theta_2)$, \
         $(0, 180^{{\\circ}}, d_3, 0)$, $(0, 0, L_4, \\theta_4)$) has $L_{{11}} = {}$ m, $L_{{12}} = {}$ m, \
         $L_2 = {}$ m and $L_4 = {}$ m. Find ${{}}^{{0}}T_{{4}}$ for $\\theta_1 = {}$, $\\theta_2 = {}$, \
         $d_3 = {}$ m and $\\theta_4 = {}$ (the joints held there, so each row is a fixed one).",
        tex(l11),
        tex(l12),
        tex(l2),
        tex(l4),
        deg_tex(t1),
        deg_tex(t2),
        tex(d3),
        deg_tex(t4)
    );
    Draft {
        title: "Practice: forward kinematics of the SCARA".into(),
        kind: "dh-forward",
        statement,
        body: dh_body("SCARA", &rows),
    }
}

pub(crate) fn dh_forward(r: &mut Rng) -> Draft {
    let n = if r.chance(1, 2) { 2 } else { 3 };
    let rows: Vec<Row> = (0..n)
        .map(|_| Row {
            a: r.pick(&["0", "1", "2", "0.5"]).into(),
            alpha: r.pick(&[0, 0, 90, -90]),
            d: r.pick(&["0", "0", "1", "0.5", "2"]).into(),
            theta: r.pick(&[0, 30, 45, 60, 90, -90]),
        })
        .collect();
    let mut table = String::from(
        "| Link | $a_i$ | $\\alpha_i$ | $d_i$ | $\\theta_i$ |\n| --- | --- | --- | --- | --- |\n",
    );
    for (i, row) in rows.iter().enumerate() {
        table.push_str(&format!(
            "| ${}$ | ${}$ | ${}$ | ${}$ | ${}$ |\n",
            i + 1,
            tex(&row.a),
            deg_tex(row.alpha),
            tex(&row.d),
            deg_tex(row.theta)
        ));
    }
    let statement = format!(
        "A chain of {n} links has the DH table below (standard convention; every joint held at \
         the value shown, so every row is a fixed one). Find ${{}}^{{0}}T_{{{n}}}$.\n\n{table}"
    );
    Draft {
        title: format!("Practice: a {n}-link DH chain"),
        kind: "dh-forward",
        statement,
        body: dh_body(&format!("{n}-link chain"), &rows),
    }
}

// ---------------------------------------------------------------------------------------------
// Inverse kinematics of the 2R arm.

pub(crate) fn ik_2r(r: &mut Rng) -> Draft {
    let l1 = r.pick(&[1, 2, 3]);
    let mut l2 = r.pick(&[1, 2]);
    if l2 == l1 && l1 > 1 {
        l2 = 1;
    }
    let t1 = r.pick(&[0, 30, 60, 90]);
    let t2 = r.pick(&[-120, -90, -60, -30, 30, 60, 90, 120]);
    // The target is where the arm is at (t1, t2): reachable, with clean numbers.
    let x = exact(&format!(
        "{l1}*cos({}) + {l2}*cos({})",
        deg(t1),
        deg(t1 + t2)
    ));
    let y = exact(&format!(
        "{l1}*sin({}) + {l2}*sin({})",
        deg(t1),
        deg(t1 + t2)
    ));
    let statement = format!(
        "A planar 2R arm with $L_1 = {l1}$ m and $L_2 = {l2}$ m must put its end point at \
         $x = {}$, $y = {}$. Find the joint angles $\\theta_1$, $\\theta_2$ of both solutions \
         (elbow up and elbow down).",
        tex(&x),
        tex(&y)
    );
    let body = format!(
        "[arm]\nlinks = [\"{l1}\", \"{l2}\"]\n\n[target]\nx = {}\ny = {}\n",
        toml_str(&x),
        toml_str(&y)
    );
    Draft {
        title: "Practice: inverse kinematics of a 2R arm".into(),
        kind: "ik-planar",
        statement,
        body,
    }
}

// ---------------------------------------------------------------------------------------------
// The Jacobian of the 2R arm and its singularity.

pub(crate) fn jacobian_2r(r: &mut Rng) -> Draft {
    let l1 = r.pick(LENGTHS);
    let l2 = r.pick(LENGTHS);
    let statement = format!(
        "A planar 2R arm has $L_1 = {}$ m and $L_2 = {}$ m. Find its Jacobian $J(\\theta_1, \\theta_2)$, \
         the determinant of its planar part (the rows $v_x$, $v_y$) and the configurations where the \
         arm is singular.",
        tex(l1),
        tex(l2)
    );
    let link = |a: &str, t: &str| {
        format!(
            "\n[[robot.links]]\njoint = \"revolute\"\na = {}\nalpha = \"0\"\nd = \"0\"\ntheta = \"{t}\"\n",
            toml_str(a)
        )
    };
    let body = format!(
        "[robot]\nname = \"planar RR arm\"\nconvention = \"standard\"\n{}{}",
        link(l1, "theta1"),
        link(l2, "theta2")
    );
    Draft {
        title: "Practice: the Jacobian of a 2R arm".into(),
        kind: "jacobian",
        statement,
        body,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_strings_escape_what_toml_needs() {
        assert_eq!(toml_str("a \"b\" \\c\nd"), "\"a \\\"b\\\" \\\\c\\nd\"");
        let v: toml::Value =
            toml::from_str(&format!("x = {}", toml_str("$\\lbrace 1 \\rbrace$\n"))).unwrap();
        assert_eq!(v["x"].as_str(), Some("$\\lbrace 1 \\rbrace$\n"));
    }

    #[test]
    fn exact_values_are_simplified() {
        assert_eq!(exact("2*cos(60deg) + cos(90deg)"), "1");
        assert_eq!(exact("2*sin(60deg)"), "sqrt(3)");
    }
}
