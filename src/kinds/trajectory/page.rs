//! The worked solution of a trajectory problem: the boundary conditions, the linear system of
//! the coefficients written out and solved, q(t), q̇(t), q̈(t), the plots and the checks.

use crate::kinds::kind::Presented;
use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::poly::Poly;
use crate::kinds::kind::Derivation;
use crate::kinds::trajectory::derive::TrajectoryResult;
use crate::kinds::trajectory::input::Trajectory;
use crate::kinematics::trajectory::{Order, Profile};
use crate::solution::figure::{Chart, Figure, Panel, Series};
use crate::solution::present::tex;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix};

/// The LaTeX of q, q̇ or q̈ of the joint at a time.
fn q_of(joint: &str, order: Order, at: &str) -> String {
    let d = match order {
        Order::Position => joint.to_string(),
        Order::Velocity => format!("\\dot{{{joint}}}"),
        Order::Acceleration => format!("\\ddot{{{joint}}}"),
    };
    format!("{d}({at})")
}

/// The steps of a derived trajectory problem.
pub(crate) fn present(p: &Trajectory, d: &Derivation<TrajectoryResult>) -> Presented {
    let r = &d.result;
    let lg = &r.legend;
    let t = |e: &Expr| tex(e, lg);
    let tp = |e: &Poly| t(&compact(e));
    let joint = p.joint.latex();
    let mut steps = Vec::new();

    // 1. The conditions.
    let mut conds = vec![
        format!("{} = {}", q_of(&joint, Order::Position, "0"), t(&p.q0.expr)),
        format!("{} = {}", q_of(&joint, Order::Position, "t_f"), t(&p.qf.expr)),
        format!("t_f = {}", t(&p.tf.expr)),
    ];
    match p.profile {
        Profile::Lspb => {
            conds.push(format!(
                "V = {}",
                t(&p.cruise.as_ref().map(|c| c.expr.clone()).unwrap_or(Expr::int(0)))
            ));
        }
        _ => {
            conds.push(format!("{} = {}", q_of(&joint, Order::Velocity, "0"), t(&p.v0.expr)));
            conds.push(format!("{} = {}", q_of(&joint, Order::Velocity, "t_f"), t(&p.vf.expr)));
            if p.profile == Profile::Quintic {
                conds.push(format!("{} = {}", q_of(&joint, Order::Acceleration, "0"), t(&p.a0.expr)));
                conds.push(format!("{} = {}", q_of(&joint, Order::Acceleration, "t_f"), t(&p.af.expr)));
            }
        }
    }
    let mut blocks = vec![
        Block::Text(Words::new(match p.profile {
            Profile::Cubic if !p.via.is_empty() => Msg::TrajIntroVia,
            Profile::Cubic => Msg::TrajIntroCubic,
            Profile::Quintic => Msg::TrajIntroQuintic,
            Profile::Lspb => Msg::TrajIntroLspb,
        })),
        Block::Math(conds.join(", \\quad ")),
    ];
    if !p.via.is_empty() {
        let rows: Vec<Vec<Cell>> = p
            .via
            .iter()
            .zip(&r.via_velocities)
            .enumerate()
            .map(|(k, (v, (vel, rule)))| {
                vec![
                    Cell::Math((k + 1).to_string()),
                    Cell::Math(t(&v.t.expr)),
                    Cell::Math(t(&v.q.expr)),
                    Cell::Math(tp(vel)),
                    Cell::Words(Words::new(if *rule { Msg::TrajViaRule } else { Msg::TrajViaGiven })),
                ]
            })
            .collect();
        blocks.push(Block::Text(Words::new(Msg::TrajViaIntro)));
        blocks.push(Block::Table {
            head: vec![
                Cell::Words(Words::new(Msg::TrajColVia)),
                Cell::Math("t".into()),
                Cell::Math(joint.clone()),
                Cell::Math(format!("\\dot{{{joint}}}")),
                Cell::Words(Words::new(Msg::TrajColSource)),
            ],
            rows,
        });
    }
    steps.push(Step {
        heading: Words::new(Msg::TrajConditions),
        blocks,
    });

    // 2. The coefficients.
    let mut blocks = Vec::new();
    if let Some((tb, a)) = &r.derived.blend {
        blocks.push(Block::Text(Words::new(Msg::TrajLspbBlend)));
        blocks.push(Block::Math(format!(
            "t_b = \\frac{{{{{joint}}}_0 - {{{joint}}}_f + V t_f}}{{V}} = {tb}, \\qquad a = \\frac{{V}}{{t_b}} = {a}",
            tb = tp(tb),
            a = tp(a)
        )));
        blocks.push(Block::Text(Words::new(Msg::TrajLspbPieces)));
    }
    for (k, s) in r.derived.segments.iter().enumerate() {
        let n = s.coefficients.len();
        let names: Vec<String> = (0..n).map(|i| format!("a_{{{i}}}")).collect();
        if let Some((m, b, det)) = &s.system {
            if r.derived.segments.len() > 1 {
                blocks.push(Block::Text(
                    Words::new(Msg::TrajSegment)
                        .count("k", k + 1)
                        .with("from", tp(&s.start))
                        .with("to", tp(&s.end)),
                ));
            }
            let poly: Vec<String> = names
                .iter()
                .enumerate()
                .map(|(i, a)| match i {
                    0 => a.clone(),
                    1 => format!("{a} t"),
                    _ => format!("{a} t^{{{i}}}"),
                })
                .collect();
            blocks.push(Block::Text(Words::new(Msg::TrajSystem).count("n", n)));
            blocks.push(Block::Math(format!("{joint}(t) = {}", poly.join(" + "))));
            let mt = bmatrix(&m.map(|e: &Poly| tp(e)).to_rows());
            let at = bmatrix(&names.iter().map(|a| vec![a.clone()]).collect::<Vec<_>>());
            let bt = bmatrix(&b.iter().map(|e| vec![tp(e)]).collect::<Vec<_>>());
            blocks.push(Block::Math(format!("{mt} {at} = {bt}")));
            blocks.push(Block::Text(Words::new(Msg::TrajSolved).with("det", tp(det))));
        }
        let lines: Vec<String> = s
            .coefficients
            .iter()
            .enumerate()
            .map(|(i, c)| format!("a_{{{i}}} &= {}", tp(c)))
            .collect();
        blocks.push(Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )));
    }
    steps.push(Step {
        heading: Words::new(Msg::TrajCoefficients),
        blocks,
    });

    // 3. The curves.
    let mut lines = Vec::new();
    for (k, (s, c)) in r.derived.segments.iter().zip(&r.curves).enumerate() {
        let range = if r.derived.segments.len() > 1 {
            format!(" && {} \\le t \\le {}", tp(&s.start), tp(&s.end))
        } else {
            String::new()
        };
        let _ = k;
        lines.push(format!("{} &= {}{range}", q_of(&joint, Order::Position, "t"), t(&c[0])));
        lines.push(format!("{} &= {}{range}", q_of(&joint, Order::Velocity, "t"), t(&c[1])));
        lines.push(format!("{} &= {}{range}", q_of(&joint, Order::Acceleration, "t"), t(&c[2])));
    }
    let mut blocks = vec![
        Block::Text(Words::new(Msg::TrajCurvesIntro)),
        Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )),
    ];
    let marks: Vec<f64> = r
        .derived
        .segments
        .iter()
        .skip(1)
        .map(|s| {
            s.start.eval(&|x| {
                r.stand_ins
                    .iter()
                    .find(|(n, _)| n == x.name())
                    .map_or(1.0, |(_, v)| *v)
            })
        })
        .collect();
    let name = crate::kinds::space::symbol_label(p.joint.name()).plain();
    let labels = [
        Words::new(Msg::TrajPlotPosition).with("q", name.clone()),
        Words::new(Msg::TrajPlotVelocity),
        Words::new(Msg::TrajPlotAcceleration),
    ]
    .map(|w| w.say(crate::solution::words::Lang::En));
    let panels = (0..3)
        .map(|o| Panel {
            x_label: "t".into(),
            y_label: labels[o].clone(),
            series: vec![Series {
                points: r.samples[o].clone(),
                colour: o,
                dashed: false,
                dots: false,
                label: None,
            }],
            marks: marks.clone(),
            equal: false,
        })
        .collect();
    let values: Vec<String> = r
        .stand_ins
        .iter()
        .map(|(k, v)| format!("{k} = {}", crate::kinds::space::number(*v)))
        .collect();
    let alt = if values.is_empty() {
        Words::new(Msg::TrajFigureAlt)
    } else {
        Words::new(Msg::TrajFigureAltStandIn).with("values", values.join(", "))
    };
    blocks.push(Block::Figure {
        name: "trajectory".into(),
        figure: Figure::Chart(Chart {
            title: String::new(),
            panels,
        }),
        alt,
    });
    steps.push(Step {
        heading: Words::new(Msg::TrajCurves),
        blocks,
    });

    // 4. The checks.
    let rows: Vec<Vec<Cell>> = r
        .derived
        .checks
        .iter()
        .map(|c| {
            let at = tp(&c.at);
            let what = if c.segments.0 == c.segments.1 {
                Words::new(Msg::TrajCheckCondition).count("k", c.segments.0 + 1)
            } else {
                Words::new(Msg::TrajCheckJunction)
                    .count("k", c.segments.0 + 1)
                    .with("next", (c.segments.1 + 1).to_string())
            };
            vec![
                Cell::Words(what),
                Cell::Math(q_of(&joint, c.order, &at)),
                Cell::Math(tp(&c.left)),
                Cell::Math(tp(&c.right)),
            ]
        })
        .collect();
    Presented {
        steps,
        verification: vec![
        Block::Table {
            head: vec![
                Cell::Words(Words::new(Msg::TrajColCheck)),
                Cell::Words(Words::new(Msg::TrajColQuantity)),
                Cell::Words(Words::new(Msg::TrajColDerived)),
                Cell::Words(Words::new(Msg::TrajColRequired)),
            ],
            rows,
        },
        Block::Text(
            Words::new(Msg::TrajVerifiedExact).count("n", r.derived.checks.len()),
        ),
        Block::Text(
            Words::new(Msg::TrajVerifiedNumeric)
                .with("samples", d.verification.numeric_samples.to_string())
                .with(
                    "tolerance",
                    crate::verify::tolerance_tex(crate::verify::FD_TOLERANCE),
                ),
        ),
    ],
    }
}
