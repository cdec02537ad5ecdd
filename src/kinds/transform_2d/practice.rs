//! Practice: the `transform-2d` topic (2D transformations).

use serde_json::Value;

use super::Transform2d;
use crate::kinds::kind::Kind;
use super::derive::Transformed;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::solution::Msg;

impl Practised for Transform2d {
    const TOPICS: &'static [KindTopic<Self>] = &[KindTopic {
        key: transform_2d_key,
        topic: TopicDef {
            name: "transform-2d",
            rank: 1,
            title: Msg::PracticeTopicTransform2d,
            subject: Msg::PracticeSubjectTransform2d,
            draw: transform_2d,
            shown: Shown::Points,
            answer: "point",
            multiple_choice: true,
            html_bytes: 79_000,
        },
    }];
}

/// What a student writes down for `transform-2d`.
fn transform_2d_key(r: &Transformed) -> Value {
    Value::Array(r.images.iter().map(coords).collect())
}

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
        kind: <Transform2d as Kind>::NAME,
        statement,
        body,
    }
}
