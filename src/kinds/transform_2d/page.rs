//! The worked solution of a transform-2d problem: each operation's matrices (2×2 where it is
//! linear, homogeneous 3×3 always, a pivot's three stages), the points after every stage, the
//! composite in the right order, the inverse if asked, and a figure of the shape before and after.

use crate::kinds::kind::Presented;
use crate::algebra::expr::Expr;
use crate::kinds::kind::Derivation;
use crate::kinds::transform_2d::input::Transform2d;
use crate::algebra::symbol::Symbol;
use crate::kinds::hand;
use crate::kinds::transform_2d::derive::{StagePart, StageResult, Transformed, problem_exprs};
use crate::kinematics::transform2d::{Mirror, Op, Turn};
use crate::kinds::transform_2d::ops_page::{heading, main_name, rule};
use crate::print::latex::Legend;
use crate::solution::present::{approx_point, matrix, point, verification_blocks};
use crate::solution::figure::{Figure, Figure2d, Mirror2d};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, legend_step};

/// The coordinates of a point of a result.
fn xy(c: &[Expr]) -> [Expr; 2] {
    [c[0].clone(), c[1].clone()]
}

/// Writes up a derived transform-2d problem.
pub(crate) fn present(p: &Transform2d, d: &Derivation<Transformed>) -> Presented {
    let r = &d.result;
    let ops = &p.ops;
    let n = ops.len();
    let images: Vec<[Expr; 2]> = r.images.iter().map(|i| xy(&i.coords)).collect();

    let exprs = problem_exprs(p);
    let mut all: Vec<&Expr> = exprs.iter().collect();
    all.extend(r.operations.iter().flat_map(|o| o.matrix.entries()));
    all.extend(r.composite.entries());
    all.extend(images.iter().flatten());
    let lg = Legend::for_exprs(all);
    let mut steps = Vec::new();

    // 1. The shape.
    let rows: Vec<Vec<Cell>> = p
        .shape
        .points
        .iter()
        .map(|(l, q)| vec![Cell::Math(l.clone()), Cell::Math(point(q, &lg))])
        .collect();
    steps.push(Step {
        heading: Words::new(Msg::T2Shape),
        blocks: vec![
            Block::Text(
                Words::new(if p.shape.polygon {
                    Msg::T2ShapePolygon
                } else {
                    Msg::T2ShapePoints
                })
                .with("n", p.shape.points.len().to_string()),
            ),
            Block::Table {
                head: vec![
                    Cell::Words(Words::new(Msg::T2ColPoint)),
                    Cell::Math("(x, y)".into()),
                ],
                rows,
            },
        ],
    });

    // 2. Each operation.
    // The points each stage acts on: the shape first, then the images of the stage before.
    let mut before: Vec<Vec<Expr>> = p.shape.points.iter().map(|(_, q)| q.to_vec()).collect();
    for (k, (op, res)) in ops.iter().zip(&r.operations).enumerate() {
        let name = main_name(op, &lg);
        let mut blocks = rule(op, &lg);
        blocks.extend(special_values(op, &lg));
        if let Some(l) = &res.about_origin {
            blocks.push(Block::Text(Words::new(Msg::T2Linear)));
            blocks.push(Block::Math(format!("{name} = {}", matrix(l, &lg))));
        }
        let stages = &res.stages;
        if let Some(pv) = op.pivot() {
            let pt = point(pv, &lg);
            let neg = point(&[pv[0].clone().negate(), pv[1].clone().negate()], &lg);
            blocks.push(Block::Text(
                Words::new(Msg::T2RulePivot).with("p", pt.clone()),
            ));
            if let Some(mm) = stages.iter().find(|s| s.part == StagePart::Main) {
                blocks.push(Block::Math(format!(
                    "H_{{{}}} = T{pt} \\, {name} \\, T{neg} = {} \\, {} \\, {} = {}",
                    k + 1,
                    matrix(&stages[2].matrix, &lg),
                    matrix(&mm.matrix, &lg),
                    matrix(&stages[0].matrix, &lg),
                    matrix(&res.matrix, &lg)
                )));
            }
        } else {
            blocks.push(Block::Text(Words::new(Msg::T2Homogeneous)));
            blocks.push(Block::Math(format!(
                "H_{{{}}} = {name} = {}",
                k + 1,
                matrix(&res.matrix, &lg)
            )));
        }
        // The points after each stage of this operation.
        let mut head = vec![Cell::Words(Words::new(Msg::T2ColPoint))];
        for s in stages {
            head.push(Cell::Words(match s.part {
                StagePart::ToOrigin => Words::new(Msg::T2ColToOrigin),
                StagePart::Main => Words::new(Msg::T2ColAfter).with("k", (k + 1).to_string()),
                StagePart::Back => Words::new(Msg::T2ColBack),
            }));
        }
        let rows: Vec<Vec<Cell>> = p
            .shape
            .points
            .iter()
            .enumerate()
            .map(|(i, (l, _))| {
                let mut row = vec![Cell::Math(l.clone())];
                for s in stages {
                    row.push(Cell::Math(point(&s.points[i].coords, &lg)));
                }
                row
            })
            .collect();
        blocks.push(Block::Text(Words::new(Msg::T2StageImages)));
        blocks.push(Block::Table { head, rows });
        // By hand: each stage's matrix row by the point's column.
        let labels: Vec<&str> = p.shape.points.iter().map(|(l, _)| l.as_str()).collect();
        let mut first = true;
        for s in stages {
            if let Some(b) = by_hand(s, &before, &labels, k + 1, first, &lg) {
                blocks.extend(b);
                first = false;
            }
            before = s.points.iter().map(|q| q.coords.clone()).collect();
        }
        steps.push(Step {
            heading: heading(k + 1, op, &lg),
            blocks,
        });
    }

    // 3. The composite.
    let order: Vec<String> = (1..=n).rev().map(|k| format!("H_{{{k}}}")).collect();
    let mut blocks = vec![Block::Text(
        Words::new(if n == 1 {
            Msg::T2CompositeOne
        } else {
            Msg::T2CompositeRule
        })
        .with("order", order.join("\\thinspace ")),
    )];
    blocks.push(Block::Math(format!(
        "M = {} = {}",
        order.join("\\,"),
        matrix(&r.composite, &lg)
    )));
    blocks.push(Block::Text(Words::new(Msg::T2CompositeImages)));
    let rows: Vec<Vec<Cell>> = p
        .shape
        .points
        .iter()
        .zip(&images)
        .map(|((l, q), img)| {
            vec![
                Cell::Math(l.clone()),
                Cell::Math(point(q, &lg)),
                Cell::Math(format!("{l}'")),
                Cell::Math(point(img, &lg)),
                approx_point(img).map_or(Cell::Words(Words::new(Msg::T2NoApprox)), Cell::Math),
            ]
        })
        .collect();
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::T2ColPoint)),
            Cell::Math("(x, y)".into()),
            Cell::Words(Words::new(Msg::T2ColImage)),
            Cell::Math("(x', y')".into()),
            Cell::Words(Words::new(Msg::T2ColApprox)),
        ],
        rows,
    });
    steps.push(Step {
        heading: Words::new(Msg::T2Composite),
        blocks,
    });

    // 4. The inverse.
    if let Some(mi) = &r.inverse {
        let order: Vec<String> = (1..=n).map(|k| format!("H_{{{k}}}^{{-1}}")).collect();
        let mut blocks = vec![Block::Text(
            Words::new(Msg::T2InverseRule).with("order", order.join("\\thinspace ")),
        )];
        for (k, h) in r.inverses.iter().enumerate() {
            blocks.push(Block::Math(format!(
                "H_{{{}}}^{{-1}} = {}",
                k + 1,
                matrix(h, &lg)
            )));
        }
        blocks.push(Block::Math(format!(
            "M^{{-1}} = {} = {}",
            order.join("\\,"),
            matrix(mi, &lg)
        )));
        blocks.push(Block::Text(Words::new(Msg::T2InverseCheck)));
        steps.push(Step {
            heading: Words::new(Msg::T2Inverse),
            blocks,
        });
    }

    // 5. The figure.
    steps.extend(figure_step(p, r, &images));

    let entries = lg.entries();
    steps.extend(legend_step(&entries));

    // 6. The verification.
    Presented {
        steps,
        verification: verification_blocks(
            &d.verification,
            Msg::T2VerifiedExact,
            Msg::T2VerifiedNumeric,
        ),
    }
}

/// The values of a rotation's special angle, as a student writes them before filling in the
/// matrix: `cos 90° = 0, sin 90° = 1`.
fn special_values(op: &Op, lg: &Legend) -> Vec<Block> {
    match op {
        Op::Rotate {
            turn: Turn::Angle(f),
            ..
        } => hand::special_values(f, lg),
        _ => Vec::new(),
    }
}

/// The row-by-column products of one stage for every point, if the stage and the points are
/// numbers: `x' = 3(0.8) + 2(0.6) + 1(0) = 2.4 + 1.2 = 3.6` (the third row gives 1).
fn by_hand(
    s: &StageResult,
    before: &[Vec<Expr>],
    labels: &[&str],
    k: usize,
    first: bool,
    lg: &Legend,
) -> Option<Vec<Block>> {
    if !hand::numeric(s.matrix.entries()) || !before.iter().all(hand::numeric) {
        return None;
    }
    let mut lines = Vec::new();
    for ((q, after), label) in before.iter().zip(&s.points).zip(labels) {
        let column = [q[0].clone(), q[1].clone(), Expr::int(1)];
        for (i, name) in ["x'", "y'"].iter().enumerate() {
            let row: Vec<Expr> = (0..3).map(|j| s.matrix.get(i, j).clone()).collect();
            let rc = hand::row_by_column(&row, &column, &after.coords[i], lg)?;
            let lead = if i == 0 {
                format!("{label}:\\quad ")
            } else {
                String::new()
            };
            lines.push(format!("{lead}{name} &= {}", rc.line()));
        }
    }
    let stage = match s.part {
        StagePart::ToOrigin => Words::new(Msg::HandStageToOrigin),
        StagePart::Main => Words::new(Msg::HandStageMain).with("k", k.to_string()),
        StagePart::Back => Words::new(Msg::HandStageBack),
    };
    Some(vec![
        Block::Text(
            Words::new(if first {
                Msg::HandRowByColumn
            } else {
                Msg::HandRowByColumnNext
            })
            .with_words("stage", stage),
        ),
        Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )),
    ])
}

/// The images at the figure's values, by hand: `B' = (3 S_x, S_y) = (3(2), 1.5) = (6, 1.5)`.
/// Each substitution is read back from its LaTeX and evaluated; `None` (no lines) if one does
/// not give the image's value at those numbers, or an image has a sine or cosine in it.
fn figure_by_hand(p: &Transform2d, images: &[[Expr; 2]], values: &[(Symbol, f64)]) -> Option<String> {
    use crate::solution::present::decimal;
    let lg = Legend::default();
    let value = |s: &Symbol| values.iter().find(|(t, _)| t == s).map(|(_, v)| *v);
    let number = |s: &Symbol| value(s).map(decimal);
    let mut lines = Vec::new();
    for ((label, _), img) in p.shape.points.iter().zip(images) {
        // An image without symbols is its own value: nothing to put in.
        if hand::numeric(img) {
            continue;
        }
        let mut put = Vec::new();
        let mut got = Vec::new();
        for c in img {
            let text = hand::substituted(c, &number)?;
            let want = c.eval(&|s| value(s).unwrap_or(f64::NAN));
            let read = crate::print::audit::read_latex(&text, &lg).ok()?;
            let back = read.eval(&|_| f64::NAN);
            // NaN (an unread value) fails this too.
            let close = (back - want).abs() <= 1e-9 * want.abs().max(1.0);
            if !close {
                return None;
            }
            put.push(text);
            got.push(decimal(want));
        }
        let written = format!("({})", put.join(", "));
        let result = format!("({})", got.join(", "));
        let middle = if written == result {
            String::new()
        } else {
            format!(" = {written}")
        };
        lines.push(format!(
            "{label}' &= {}{middle} = {result}",
            crate::solution::present::point(img, &lg)
        ));
    }
    (!lines.is_empty()).then(|| {
        format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )
    })
}

/// A mirror at the figure's numbers, labelled with its equation (a given line as given:
/// `x − 2y + 4 = 0`), or the origin as a point mirror.
fn mirror(m: &Mirror, value: &dyn Fn(&Expr) -> f64) -> Mirror2d {
    let line = |a: f64, b: f64, c: f64, label: &str| Mirror2d::Line {
        a,
        b,
        c,
        label: label.to_string(),
    };
    match m {
        Mirror::XAxis => line(0.0, 1.0, 0.0, "y = 0"),
        Mirror::YAxis => line(1.0, 0.0, 0.0, "x = 0"),
        Mirror::YEqualsX => line(1.0, -1.0, 0.0, "y = x"),
        Mirror::YEqualsMinusX => line(1.0, 1.0, 0.0, "y = −x"),
        Mirror::Origin => Mirror2d::Point {
            at: (0.0, 0.0),
            label: "O".into(),
        },
        Mirror::Line { a, b, c } => {
            let (a, b, c) = (value(a), value(b), value(c));
            line(a, b, c, &line_equation(a, b, c))
        }
    }
}

/// `a·x + b·y + c = 0` as a student writes it: `x − 2y + 4 = 0` (unit coefficients dropped,
/// zero terms left out, a minus sign for a negative term).
fn line_equation(a: f64, b: f64, c: f64) -> String {
    let mut out = String::new();
    for (k, name) in [(a, "x"), (b, "y"), (c, "")] {
        if k == 0.0 || !k.is_finite() {
            continue;
        }
        let size = crate::solution::present::decimal(k.abs());
        let term = match (name, size.as_str()) {
            ("", _) => size.clone(),
            (_, "1") => name.to_string(),
            _ => format!("{size}{name}"),
        };
        match (out.is_empty(), k < 0.0) {
            (true, false) => out.push_str(&term),
            (true, true) => out.push_str(&format!("−{term}")),
            (false, false) => out.push_str(&format!(" + {term}")),
            (false, true) => out.push_str(&format!(" − {term}")),
        }
    }
    if out.is_empty() {
        out.push('0');
    }
    out.push_str(" = 0");
    out
}

/// The figure of the shape before and after, drawn at the problem's numbers, if it has them.
fn figure_step(p: &Transform2d, r: &Transformed, images: &[[Expr; 2]]) -> Option<Step> {
    let values = p.figure_values.as_ref()?;
    let value = |s: &crate::algebra::symbol::Symbol| {
        if s.name() == "pi" {
            std::f64::consts::PI
        } else {
            values
                .iter()
                .find(|(t, _)| t == s)
                .map_or(f64::NAN, |(_, v)| *v)
        }
    };
    let at = |q: &[Expr; 2]| (q[0].eval(&value), q[1].eval(&value));
    let fig = Figure2d {
        polygon: p.shape.polygon,
        before: p
            .shape
            .points
            .iter()
            .map(|(l, q)| (l.clone(), at(q)))
            .collect(),
        after: p
            .shape
            .points
            .iter()
            .zip(images)
            .map(|((l, _), img)| (format!("{l}′"), at(img)))
            .collect(),
        pivots: p.ops.iter().filter_map(|o| o.pivot().map(at)).collect(),
        mirrors: p
            .ops
            .iter()
            .filter_map(|o| match o {
                Op::Reflect(m) => Some(mirror(m, &|e: &Expr| e.eval(&value))),
                _ => None,
            })
            .collect(),
        turn: match p.ops.as_slice() {
            [Op::Rotate { turn, sense, about }] => {
                let (c, s) = crate::kinematics::transform2d::cos_sin(turn, *sense);
                let angle = s.eval(&value).atan2(c.eval(&value));
                Some((about.as_ref().map_or((0.0, 0.0), at), angle)).filter(|_| angle.is_finite())
            }
            _ => None,
        },
    };
    let mut blocks = Vec::new();
    if !values.is_empty() {
        let list: Vec<String> = values
            .iter()
            .map(|(s, v)| {
                if r.angles.contains(s) {
                    format!(
                        "${} = {}^{{\\circ}}$",
                        s.latex(),
                        crate::solution::present::decimal(v.to_degrees())
                    )
                } else {
                    format!(
                        "${} = {}$",
                        s.latex(),
                        crate::solution::present::decimal(*v)
                    )
                }
            })
            .collect();
        blocks.push(Block::Text(
            Words::new(Msg::T2FigureValues).with("values", list.join(", ")),
        ));
        if let Some(lines) = figure_by_hand(p, images, values) {
            blocks.push(Block::Text(Words::new(Msg::HandFigureValues)));
            blocks.push(Block::Math(lines));
        }
    }
    blocks.push(Block::Figure {
        name: "transform-2d".into(),
        figure: Figure::Plane(fig),
        alt: Words::new(Msg::T2FigureAlt).with("n", p.shape.points.len().to_string()),
    });
    Some(Step {
        heading: Words::new(Msg::T2Figure),
        blocks,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_given_line_is_written_as_given() {
        assert_eq!(line_equation(1.0, -2.0, 4.0), "x − 2y + 4 = 0");
        assert_eq!(line_equation(-1.0, 0.0, 2.5), "−x + 2.5 = 0");
        assert_eq!(line_equation(0.0, 3.0, -1.0), "3y − 1 = 0");
        assert_eq!(line_equation(2.0, 1.0, 0.0), "2x + y = 0");
    }
}
