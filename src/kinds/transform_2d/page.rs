//! The worked solution of a transform-2d problem: each operation's matrices (2×2 where it is
//! linear, homogeneous 3×3 always, a pivot's three stages), the points after every stage, the
//! composite in the right order, the inverse if asked, and a figure of the shape before and after.

use serde_json::{Value, json};

use crate::kinds::kind::Worked;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::Poly;
use crate::kinematics::figure2d::Figure2d;
use crate::kinematics::transform2d::{Op, Part, column, composite};
use crate::print::latex::Legend;
use crate::kinds::transform_2d::input::Transform2d;
use crate::solution::present::{
    approx_point, matrix, matrix_json, matrix_values, point, point_json, verification_step,
};
use crate::kinds::transform_2d::ops_page::{heading, main_name, op_exprs, op_kind, rule};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, SolveError, Step, legend_step};
use crate::verify::models::{dmatrix, op2d};
use crate::verify::{Tally, symbols_of};

fn too_large(e: impl Into<ProductError>) -> SolveError {
    SolveError::TooLarge(e.into().to_string())
}

/// Derives, verifies and writes up a transform-2d problem.
pub fn solve(p: &Transform2d) -> Result<Worked, SolveError> {
    let ops = &p.ops;
    let n = ops.len();
    let mut exprs: Vec<Expr> = p
        .shape
        .points
        .iter()
        .flat_map(|(_, q)| q.iter().cloned())
        .collect();
    for op in ops {
        exprs.extend(op_exprs(op));
    }
    let (symbols, angles) = symbols_of(&exprs);
    let mut tally = Tally::default();

    // The matrices: each operation's stages and its product, and the composite.
    let canon: Vec<Matrix<Poly>> = ops
        .iter()
        .map(Op::canonical)
        .collect::<Result<_, _>>()
        .map_err(too_large)?;
    let homog: Vec<Matrix<Expr>> = canon.iter().map(Matrix::compact).collect();
    for (h, c) in homog.iter().zip(&canon) {
        tally.closed(h, c)?;
    }
    let m_canon = composite(ops).map_err(too_large)?;
    let m = m_canon.compact();
    tally.closed(&m, &m_canon)?;

    // The points through every stage, one after another; then the composite applied at once.
    let mut tracks: Vec<Vec<Matrix<Poly>>> = Vec::new();
    let mut images: Vec<[Expr; 2]> = Vec::new();
    for (_, q) in &p.shape.points {
        let mut col = column(q).map_err(too_large)?;
        let mut track = Vec::new();
        for op in ops {
            for s in op.stages() {
                col = s
                    .matrix
                    .expand()
                    .map_err(too_large)?
                    .mul(&col)
                    .map_err(too_large)?;
                track.push(col.clone());
            }
        }
        let at_once = m_canon
            .mul(&column(q).map_err(too_large)?)
            .map_err(too_large)?;
        tally.same(&at_once, &col)?;
        images.push([
            crate::algebra::compact::compact(at_once.get(0, 0)),
            crate::algebra::compact::compact(at_once.get(1, 0)),
        ]);
        tracks.push(track);
    }

    let inverse = if p.inverse {
        let invs: Vec<Matrix<Expr>> = ops
            .iter()
            .map(|o| o.inverse().map_err(|e| SolveError::TooLarge(e.message)))
            .collect::<Result<_, _>>()?;
        let mut mi = Matrix::<Poly>::identity(3);
        for h in &invs {
            mi = mi.mul(&h.expand().map_err(too_large)?).map_err(too_large)?;
        }
        tally.same(
            &mi.mul(&m_canon).map_err(too_large)?,
            &Matrix::<Poly>::identity(3),
        )?;
        tally.same(
            &m_canon.mul(&mi).map_err(too_large)?,
            &Matrix::<Poly>::identity(3),
        )?;
        Some((invs, mi.compact()))
    } else {
        None
    };

    let mut all: Vec<&Expr> = exprs.iter().collect();
    all.extend(homog.iter().flat_map(Matrix::entries));
    all.extend(m.entries());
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
    let mut stage_index = 0;
    for (k, op) in ops.iter().enumerate() {
        let name = main_name(op, &lg);
        let mut blocks = rule(op, &lg);
        if let Some(l) = op.about_origin().linear() {
            let l = l.expand().map_err(too_large)?.compact();
            blocks.push(Block::Text(Words::new(Msg::T2Linear)));
            blocks.push(Block::Math(format!("{name} = {}", matrix(&l, &lg))));
        }
        let stages = op.stages();
        if let Some(pv) = op.pivot() {
            let pt = point(pv, &lg);
            let neg = point(&[pv[0].clone().negate(), pv[1].clone().negate()], &lg);
            blocks.push(Block::Text(
                Words::new(Msg::T2RulePivot).with("p", pt.clone()),
            ));
            let mains = stages
                .iter()
                .find(|s| s.part == Part::Main)
                .map(|s| s.matrix.clone());
            if let Some(mm) = mains {
                let mm = mm.expand().map_err(too_large)?.compact();
                blocks.push(Block::Math(format!(
                    "H_{{{}}} = T{pt} \\, {name} \\, T{neg} = {} \\, {} \\, {} = {}",
                    k + 1,
                    matrix(
                        &stages[2].matrix.expand().map_err(too_large)?.compact(),
                        &lg
                    ),
                    matrix(&mm, &lg),
                    matrix(
                        &stages[0].matrix.expand().map_err(too_large)?.compact(),
                        &lg
                    ),
                    matrix(&homog[k], &lg)
                )));
            }
        } else {
            blocks.push(Block::Text(Words::new(Msg::T2Homogeneous)));
            blocks.push(Block::Math(format!(
                "H_{{{}}} = {name} = {}",
                k + 1,
                matrix(&homog[k], &lg)
            )));
        }
        // The points after each stage of this operation.
        let mut head = vec![Cell::Words(Words::new(Msg::T2ColPoint))];
        for s in &stages {
            head.push(Cell::Words(match s.part {
                Part::ToOrigin => Words::new(Msg::T2ColToOrigin),
                Part::Main => Words::new(Msg::T2ColAfter).with("k", (k + 1).to_string()),
                Part::Back => Words::new(Msg::T2ColBack),
            }));
        }
        let rows: Vec<Vec<Cell>> = p
            .shape
            .points
            .iter()
            .zip(&tracks)
            .map(|((l, _), track)| {
                let mut row = vec![Cell::Math(l.clone())];
                for col in &track[stage_index..stage_index + stages.len()] {
                    row.push(Cell::Math(point(
                        &[crate::algebra::compact::compact(col.get(0, 0)), crate::algebra::compact::compact(col.get(1, 0))],
                        &lg,
                    )));
                }
                row
            })
            .collect();
        stage_index += stages.len();
        blocks.push(Block::Text(Words::new(Msg::T2StageImages)));
        blocks.push(Block::Table { head, rows });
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
        .with("order", order.join("\\,")),
    )];
    blocks.push(Block::Math(format!(
        "M = {} = {}",
        order.join("\\,"),
        matrix(&m, &lg)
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
    if let Some((invs, mi)) = &inverse {
        let order: Vec<String> = (1..=n).map(|k| format!("H_{{{k}}}^{{-1}}")).collect();
        let mut blocks = vec![Block::Text(
            Words::new(Msg::T2InverseRule).with("order", order.join("\\,")),
        )];
        for (k, h) in invs.iter().enumerate() {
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
    if let Some(values) = &p.figure_values {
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
                .zip(&images)
                .map(|((l, _), img)| (format!("{l}′"), at(img)))
                .collect(),
            pivots: ops.iter().filter_map(|o| o.pivot().map(at)).collect(),
        };
        let mut blocks = Vec::new();
        if !values.is_empty() {
            let list: Vec<String> = values
                .iter()
                .map(|(s, v)| {
                    if angles.contains(s) {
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
        }
        blocks.push(Block::Figure {
            name: "transform-2d".into(),
            svg: fig.svg(),
            alt: Words::new(Msg::T2FigureAlt).with("n", p.shape.points.len().to_string()),
        });
        steps.push(Step {
            heading: Words::new(Msg::T2Figure),
            blocks,
        });
    }

    let entries = lg.entries();
    steps.extend(legend_step(&entries));

    // 6. The verification: the nalgebra model of each operation, composed and applied.
    let pts = p.shape.points.clone();
    let inv_m = inverse.as_ref().map(|(_, mi)| mi.clone());
    let verification = tally.numeric(&symbols, &angles, &|value| {
        let mut num = nalgebra::Matrix3::identity();
        let mut pairs = Vec::new();
        for (op, h) in ops.iter().zip(&homog) {
            let o = op2d(op, value);
            pairs.push((
                dmatrix(h, value),
                nalgebra::DMatrix::from_column_slice(3, 3, o.as_slice()),
            ));
            num = o * num;
        }
        let num_d = nalgebra::DMatrix::from_column_slice(3, 3, num.as_slice());
        pairs.push((dmatrix(&m, value), num_d.clone()));
        for ((_, q), img) in pts.iter().zip(&images) {
            let v = num * nalgebra::Vector3::new(q[0].eval(value), q[1].eval(value), 1.0);
            let exact = nalgebra::DMatrix::from_column_slice(
                2,
                1,
                &[img[0].eval(value), img[1].eval(value)],
            );
            pairs.push((
                exact,
                nalgebra::DMatrix::from_column_slice(2, 1, &[v[0], v[1]]),
            ));
        }
        if let Some(mi) = &inv_m {
            let ni = num_d
                .try_inverse()
                .unwrap_or_else(|| nalgebra::DMatrix::from_element(3, 3, f64::NAN));
            pairs.push((dmatrix(mi, value), ni));
        }
        pairs
    })?;
    steps.push(verification_step(
        &verification,
        Msg::T2VerifiedExact,
        Msg::T2VerifiedNumeric,
    ));

    let mut results = serde_json::Map::new();
    results.insert(
        "shape".into(),
        json!({
            "polygon": p.shape.polygon,
            "points": p.shape.points.iter().map(|(l, q)| point_json(l, q)).collect::<Vec<_>>(),
        }),
    );
    let mut op_json = Vec::new();
    let mut at = 0;
    for (k, op) in ops.iter().enumerate() {
        let stages = op.stages();
        let linear = match op.linear() {
            Some(l) => matrix_json(&l.expand().map_err(too_large)?.compact()),
            None => Value::Null,
        };
        let mut st = Vec::new();
        for (i, s) in stages.iter().enumerate() {
            let pts: Vec<Value> = p
                .shape
                .points
                .iter()
                .zip(&tracks)
                .map(|((l, _), tr)| {
                    point_json(
                        l,
                        &[
                            crate::algebra::compact::compact(tr[at + i].get(0, 0)),
                            crate::algebra::compact::compact(tr[at + i].get(1, 0)),
                        ],
                    )
                })
                .collect();
            let part = match s.part {
                Part::ToOrigin => "to-origin",
                Part::Main => "main",
                Part::Back => "back",
            };
            st.push(json!({"part": part, "matrix": matrix_json(&s.matrix.expand().map_err(too_large)?.compact()), "points": pts}));
        }
        at += stages.len();
        op_json.push(json!({"op": op_kind(op), "matrix": matrix_json(&homog[k]), "linear": linear, "stages": st}));
    }
    results.insert("operations".into(), Value::Array(op_json));
    results.insert("composite".into(), matrix_json(&m));
    results.insert("composite_value".into(), matrix_values(&m));
    results.insert(
        "images".into(),
        Value::Array(
            p.shape
                .points
                .iter()
                .zip(&images)
                .map(|((l, _), img)| point_json(&format!("{l}'"), img))
                .collect(),
        ),
    );
    results.insert(
        "inverse".into(),
        inverse
            .as_ref()
            .map_or(Value::Null, |(_, mi)| matrix_json(mi)),
    );

    Ok(Worked {
        steps,
        results,
        verification,
        outcome: crate::solution::Outcome::Verified,
    })
}
