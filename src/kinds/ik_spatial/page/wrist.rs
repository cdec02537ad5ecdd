//! The wrist steps of the six-joint page: a spherical wrist (its linear joint, the pair and the
//! middle formula), a wrist with parallel axes, a planar and a single remaining joint.

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::kinematics::ik_spatial::branches::{
    ArmStep, LinearStep,
    ShoulderParallel, Wrist,
};
use crate::kinematics::ik_spatial::classify::WristPart;
use crate::kinematics::ik_spatial::orientation::{Euler, Pair, Trig};
use crate::kinds::hand;
use crate::kinds::ik_spatial::input::IkSpatial;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix, column_inline};
use super::shown::{AXES, Shown, angle, bare, column, names, sign_tex};

pub(super) fn spherical_linear(arms: &[ArmStep]) -> Vec<(Words, &LinearStep)> {
    arms.iter()
        .flat_map(|a| {
            a.elbows
                .iter()
                .map(move |(e, _, l, _)| (names((a.shoulder, Some(*e), None)), l))
        })
        .collect()
}

/// Joint 2 from the two other components, linear in c2 and s2.
pub(super) fn linear_step(
    p: &IkSpatial,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    branches: Vec<(Words, &LinearStep)>,
    planar: bool,
) -> Step {
    let arm = &p.arm;
    let rows = arm.two.rows;
    let lines: Vec<String> = (0..2)
        .map(|r| {
            let lhs = if planar {
                format!("u_{{{}}}", AXES[rows[r]])
            } else {
                tex(&s.lhs[rows[r]])
            };
            format!("{lhs} &= {}", tex(&s.linear_rhs[r]))
        })
        .collect();
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksLinearIntro).with("q2", q[1].clone())),
        Block::Math(format!("\\begin{{aligned}} {} \\end{{aligned}}", lines.join(" \\\\ "))),
        Block::Text(Words::new(Msg::IksLinearCramer)),
        Block::Math(format!(
            "c_{{2}} = \\frac{{b_1 Q_2 - b_2 Q_1}}{{P_1 Q_2 - P_2 Q_1}}, \\quad s_{{2}} = \\frac{{P_1 b_2 - P_2 b_1}}{{P_1 Q_2 - P_2 Q_1}}, \\quad {} = \\operatorname{{atan2}}(s_{{2}}, c_{{2}})",
            q[1]
        )),
    ];
    let table: Vec<Vec<Cell>> = branches
        .iter()
        .map(|(name, l)| {
            vec![
                Cell::Words(name.clone()),
                Cell::Math(format!("{}, {}", bare(&l.rhs[0]), bare(&l.rhs[1]))),
                Cell::Math(format!("{}, {}", bare(&l.p[0]), bare(&l.p[1]))),
                Cell::Math(format!("{}, {}", bare(&l.q[0]), bare(&l.q[1]))),
                Cell::Math(angle(&l.value)),
            ]
        })
        .collect();
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Math("b_1, b_2".into()),
            Cell::Math("P_1, P_2".into()),
            Cell::Math("Q_1, Q_2".into()),
            Cell::Math(q[1].clone()),
        ],
        rows: table,
    });
    if branches.iter().any(|(_, l)| l.free) {
        blocks.push(Block::Text(Words::new(Msg::IksLinearFree).with("q2", q[1].clone())));
    }
    Step {
        heading: Words::new(Msg::IksLinear),
        blocks,
    }
}

/// `atan2(±w_ij / u, ±w_kl / u)` of a pair.
pub(super) fn pair_formula(pr: &Pair, at: &dyn Fn(usize) -> String, u: &str, qx: &str) -> String {
    format!(
        "{qx} &= \\operatorname{{atan2}}\\left({}{} / {u}, {}{} / {u}\\right)",
        sign_tex(pr.sin_at.1),
        at(pr.sin_at.0),
        sign_tex(pr.cos_at.1),
        at(pr.cos_at.0)
    )
}

pub(super) fn middle_formula(e: &Euler, at: &dyn Fn(usize, usize) -> String, qm: &str) -> (String, String) {
    let (i, j) = e.at;
    let others: Vec<usize> = (0..3).filter(|c| *c != j).collect();
    let root = format!(
        "\\pm\\sqrt{{{}^2 + {}^2}}",
        at(i, others[0]),
        at(i, others[1])
    );
    let entry = format!("{}{}", sign_tex(e.sign), at(i, j));
    let u = match e.outer_trig() {
        Trig::Sin => "s_{5}",
        Trig::Cos => "c_{5}",
    };
    let f = match e.trig {
        Trig::Cos => format!("{qm} &= \\operatorname{{atan2}}\\left({root}, {entry}\\right)"),
        Trig::Sin => format!("{qm} &= \\operatorname{{atan2}}\\left({entry}, {root}\\right)"),
    };
    (f, u.to_string())
}

pub(super) fn spherical_wrist_step(
    p: &IkSpatial,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    arms: &[ArmStep],
) -> Step {
    let arm = &p.arm;
    let WristPart::Spherical { euler, .. } = &arm.wrist else {
        unreachable!("a spherical wrist")
    };
    let idx = |x: &Symbol| arm.joints.iter().position(|t| t == x).expect("a joint");
    let wsym = |i: usize, j: usize| format!("w_{{{}{}}}", i + 1, j + 1);
    let (fm, u) = middle_formula(euler, &wsym, &q[idx(&euler.middle)]);
    let (i, j) = euler.at;
    let frow = pair_formula(&euler.row, &|c| wsym(i, c), &u, &q[idx(&euler.row.joint)]);
    let col = euler.col.as_ref().expect("a column");
    let fcol = pair_formula(col, &|r| wsym(r, j), &u, &q[idx(&col.joint)]);
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksWristIntro)),
        Block::Math(format!(
            "W = \\left({{}}^{{0}}R_{{3}}\\right)^{{T}} R = {{}}^{{3}}R_{{6}} = {}",
            bmatrix(
                &s.rot
                    .iter()
                    .map(|r| r.iter().map(tex).collect())
                    .collect::<Vec<_>>()
            )
        )),
        Block::Text(
            Words::new(match euler.trig {
                Trig::Cos => Msg::IksEulerZyz,
                Trig::Sin => Msg::IksEulerZyx,
            })
            .with("entry", wsym(i, j))
            .with("q5", q[idx(&euler.middle)].clone())
            .with("row", (i + 1).to_string())
            .with("col", (j + 1).to_string())
            .with("qrow", q[idx(&euler.row.joint)].clone())
            .with("qcol", q[idx(&col.joint)].clone()),
        ),
        Block::Math(format!(
            "\\begin{{aligned}} {fm} \\\\ {frow} \\\\ {fcol} \\end{{aligned}}"
        )),
        Block::Text(Words::new(Msg::IksWristFlipText)),
    ];
    let mut rows = Vec::new();
    for a in arms {
        for (e, _, _, ws) in &a.elbows {
            let name = names((a.shoulder, Some(*e), None));
            let m = &ws.matrix;
            let entries: Vec<String> = (0..3)
                .flat_map(|r| (0..3).map(move |c| (r, c)))
                .filter(|(r, c)| *r == i || *c == j)
                .map(|(r, c)| format!("{} = {}", wsym(r, c), bare(&m[r][c])))
                .collect();
            for (wb, js) in &ws.branches {
                let v = |k: usize| {
                    js.iter()
                        .find(|(x, _)| *x == k)
                        .map_or("-".to_string(), |(_, j)| angle(j))
                };
                rows.push(vec![
                    Cell::Words(name.clone()),
                    Cell::Math(entries.join(", \\ ")),
                    Cell::Words(names_wrist(*wb)),
                    Cell::Math(v(3)),
                    Cell::Math(v(4)),
                    Cell::Math(v(5)),
                ]);
            }
            if ws.lined {
                blocks.push(Block::Text(
                    Words::new(Msg::IksWristLinedText)
                        .with("q4", q[3].clone())
                        .with("q6", q[5].clone())
                        .with("sum", ws.together.as_ref().map_or_else(String::new, |(f, form)| {
                            format!("{} = {}", crate::print::latex::angle(form), hand::approx(*f))
                        })),
                ));
            }
        }
    }
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Words(Words::new(Msg::IksColEntries)),
            Cell::Words(Words::new(Msg::IksColWrist)),
            Cell::Math(q[3].clone()),
            Cell::Math(q[4].clone()),
            Cell::Math(q[5].clone()),
        ],
        rows,
    });
    Step {
        heading: Words::new(Msg::IksWrist),
        blocks,
    }
}

pub(super) fn names_wrist(w: Wrist) -> Words {
    Words::new(match w {
        Wrist::NoFlip => Msg::IksWristNoFlip,
        Wrist::Flip => Msg::IksWristFlip,
        Wrist::Lined => Msg::IksWristLined,
    })
}

/// Parallel axes: q5 and q6 from the parallel direction seen from frame 6.
pub(super) fn parallel_wrist_step(
    p: &IkSpatial,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    sh: &[ShoulderParallel],
) -> Step {
    let arm = &p.arm;
    let WristPart::Parallel { pattern, .. } = &arm.wrist else {
        unreachable!("parallel axes")
    };
    let k = arm.two.k;
    let vsym = |_: usize, j: usize| format!("v_{{{}}}", j + 1);
    let (fm, u) = middle_formula(pattern, &vsym, &q[4]);
    let frow = pair_formula(&pattern.row, &|c| vsym(0, c), &u, &q[5]);
    let row = |v: &[Expr]| bmatrix(&[v.iter().map(tex).collect()]);
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksParallelWristIntro).with("row", (k + 1).to_string())),
        Block::Math(format!(
            "\\mathbf{{v}} = \\text{{row {}}} \\text{{ of }} \\left({{}}^{{0}}R_{{1}}\\right)^{{T}} R = {} = \\text{{row {}}} \\text{{ of }} {{}}^{{1}}R_{{6}} = {}",
            k + 1,
            row(&s.target_row),
            k + 1,
            row(&s.rot[0])
        )),
        Block::Math(format!("\\begin{{aligned}} {fm} \\\\ {frow} \\end{{aligned}}")),
        Block::Text(Words::new(Msg::IksParallelWristFlip)),
    ];
    let mut rows = Vec::new();
    for x in sh {
        for pl in &x.planar {
            rows.push(vec![
                Cell::Words(names((x.shoulder, None, None))),
                Cell::Math(
                    x.row
                        .iter()
                        .enumerate()
                        .map(|(j, v)| format!("v_{{{}}} = {}", j + 1, bare(v)))
                        .collect::<Vec<_>>()
                        .join(", \\ "),
                ),
                Cell::Words(names_wrist(pl.wrist)),
                Cell::Math(angle(&pl.q5)),
                Cell::Math(angle(&pl.q6)),
            ]);
        }
        if x.planar.iter().any(|pl| pl.q6_free) {
            blocks.push(Block::Text(Words::new(Msg::IksParallelLined).with("q6", q[5].clone())));
        }
    }
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Math("\\mathbf{v}".into()),
            Cell::Words(Words::new(Msg::IksColWrist)),
            Cell::Math(q[4].clone()),
            Cell::Math(q[5].clone()),
        ],
        rows,
    });
    Step {
        heading: Words::new(Msg::IksWrist),
        blocks,
    }
}

/// Parallel axes: the point on axis 4 seen from frame 1, a planar problem.
pub(super) fn planar_step(
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    sh: &[ShoulderParallel],
) -> Step {
    let col = |v: &[Expr]| column(&v.iter().map(tex).collect::<Vec<_>>());
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksPlanarIntro)),
        Block::Math(format!(
            "{{}}^{{1}}T_{{4}} = \\left({{}}^{{0}}T_{{1}}\\right)^{{-1}} {{}}^{{0}}T_{{6}} \\left({{}}^{{4}}T_{{6}}\\right)^{{-1}}, \\qquad \\mathbf{{u}} = {{}}^{{1}}T_{{4}}\\,{} = {}",
            col(&s.v4),
            col(&s.rhs)
        )),
    ];
    let mut rows = Vec::new();
    for x in sh {
        for pl in &x.planar {
            rows.push(vec![
                Cell::Words(names((x.shoulder, None, Some(pl.wrist)))),
                Cell::Math(column_inline(
                    &pl.reach.point.iter().map(bare).collect::<Vec<_>>(),
                )),
            ]);
        }
    }
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Math("\\mathbf{u}".into()),
        ],
        rows,
    });
    let _ = q;
    Step {
        heading: Words::new(Msg::IksPlanar),
        blocks,
    }
}

/// Parallel axes: q4 off its link matrix.
pub(super) fn single_step(
    p: &IkSpatial,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    sh: &[ShoulderParallel],
) -> Step {
    let WristPart::Parallel { single, .. } = &p.arm.wrist else {
        unreachable!("parallel axes")
    };
    let t = |(i, j, sg): (usize, usize, i64)| format!("{}t_{{{}{}}}", sign_tex(sg), i + 1, j + 1);
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksSingleIntro).with("q4", q[3].clone())),
        Block::Math(format!(
            "{{}}^{{3}}T_{{4}} = \\left({{}}^{{1}}T_{{3}}\\right)^{{-1}} {{}}^{{1}}T_{{4}}, \\qquad {{}}^{{3}}R_{{4}} = {}, \\qquad {} = \\operatorname{{atan2}}\\left({}, {}\\right)",
            bmatrix(&s.a4.iter().map(|r| r.iter().map(tex).collect()).collect::<Vec<_>>()),
            q[3],
            t(single.sin_at),
            t(single.cos_at)
        )),
    ];
    let mut rows = Vec::new();
    for x in sh {
        for pl in &x.planar {
            for (e, _, _, q4) in &pl.elbows {
                rows.push(vec![
                    Cell::Words(names((x.shoulder, Some(*e), Some(pl.wrist)))),
                    Cell::Math(angle(q4)),
                ]);
            }
        }
    }
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Math(q[3].clone()),
        ],
        rows,
    });
    Step {
        heading: Words::new(Msg::IksSingle),
        blocks,
    }
}
