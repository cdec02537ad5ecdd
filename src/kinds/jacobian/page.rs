//! The worked solution of a jacobian problem: the joint axes from the frames, the geometric
//! Jacobian column by column, the linear part again by differentiating the closed-form
//! position, the determinant of a square block and where it vanishes, and the checks.

use serde_json::{Value, json};

use crate::kinds::kind::Worked;
use crate::algebra::expr::Expr;
use crate::kinematics::dh::{Convention, Joint};
use crate::kinematics::jacobian::{
    JacobianError, jacobian, singular_factors, square_block, square_rows,
};
use crate::print::latex::{Legend, Notation, latex};
use crate::print::sympy::sympy;
use crate::kinds::jacobian::input::Jacobian;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, SolveError, Step, bmatrix, legend_step};
use crate::verify::{
    FD_TOLERANCE, SAMPLES, Verification, VerifyError, finite_differences, tolerance_tex,
};

const ROWS: [&str; 6] = ["v_x", "v_y", "v_z", "\\omega_x", "\\omega_y", "\\omega_z"];
/// Matrices with an entry longer than this (LaTeX) are listed entry by entry.
const WIDE_ENTRY: usize = 40;

pub fn solve(p: &Jacobian) -> Result<Worked, SolveError> {
    let chain = &p.chain;
    let j = jacobian(chain).map_err(|e| match e {
        JacobianError::Product(e) => SolveError::TooLarge(e.to_string()),
        JacobianError::Disagree(d) => SolveError::Verify(VerifyError::Exact {
            row: d.row,
            col: d.col,
        }),
    })?;
    // Every compacted entry expands back to the canonical Jacobian.
    let (entries, terms) = crate::verify::exact(&j.compact, &j.canonical)?;
    let fd_error = finite_differences(chain, &j, SAMPLES)?;
    let n = j.axes.len();
    let fwd = chain
        .forward()
        .map_err(|e| SolveError::TooLarge(e.to_string()))?;
    let t = fwd.transform();
    let block = square_rows(&j).map(|rows| square_block(&j, &rows).map(|b| (rows, b)));
    // The determinant the page prints (and reads singularities from) is checked too: its
    // compact form must expand back to the exact determinant of the verified Jacobian.
    if let Some(Ok((_, b))) = &block {
        let back = b.det_compact.expand().map_err(|e| {
            SolveError::TooLarge(format!(
                "the determinant is too large to expand ({} terms)",
                e.terms
            ))
        })?;
        if back != b.det {
            return Err(SolveError::Verify(VerifyError::Exact { row: 0, col: 0 }));
        }
    }

    let zs: Vec<Expr> = j
        .axes
        .iter()
        .flat_map(|a| {
            a.z.iter()
                .chain(&a.origin)
                .map(crate::algebra::compact::compact)
        })
        .collect();
    let mut all: Vec<&Expr> = j.compact.entries().collect();
    all.extend(&zs);
    all.extend([t.get(0, 3), t.get(1, 3), t.get(2, 3)]);
    if let Some(Ok((_, b))) = &block {
        all.push(&b.det_compact);
    }
    let legend = Legend::for_exprs(all);
    let tex = |e: &Expr| latex(e, Notation::Compact, &legend);
    let vec3 = |v: &[Expr]| bmatrix(&v.iter().map(|e| vec![tex(e)]).collect::<Vec<_>>());
    let mut steps = Vec::new();

    // 1. The axes.
    let rows: Vec<Vec<Cell>> = j
        .axes
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let (z, o) = (&zs[6 * k..6 * k + 3], &zs[6 * k + 3..6 * k + 6]);
            vec![
                Cell::Math((k + 1).to_string()),
                Cell::Math(a.variable.latex()),
                Cell::Words(Words::new(if a.joint == Joint::Prismatic {
                    Msg::JointPrismatic
                } else {
                    Msg::JointRevolute
                })),
                Cell::Math(a.frame.to_string()),
                Cell::Math(vec3(z)),
                Cell::Math(vec3(o)),
            ]
        })
        .collect();
    steps.push(Step {
        heading: Words::new(Msg::JacAxes),
        blocks: vec![
            Block::Text(
                Words::new(Msg::JacAxesIntro)
                    .with("robot", p.robot.clone().unwrap_or_default())
                    .with("n", n.to_string()),
            ),
            Block::Text(Words::new(match chain.convention {
                Convention::Standard => Msg::JacAxesStandard,
                Convention::Modified => Msg::JacAxesModified,
            })),
            Block::Table {
                head: vec![
                    Cell::Words(Words::new(Msg::ColJoint)),
                    Cell::Words(Words::new(Msg::ColVariable)),
                    Cell::Words(Words::new(Msg::JacColType)),
                    Cell::Words(Words::new(Msg::JacColFrame)),
                    Cell::Math("z".into()),
                    Cell::Math("o".into()),
                ],
                rows,
            },
        ],
    });

    // 2. The Jacobian.
    let mut blocks = vec![
        Block::Text(Words::new(Msg::JacColumnsIntro)),
        Block::Math(
            "J_i = \\begin{bmatrix} z \\times (p_n - o) \\\\ z \\end{bmatrix} \\ \\text{(revolute)}, \\qquad J_i = \\begin{bmatrix} z \\\\ 0 \\end{bmatrix} \\ \\text{(prismatic)}".into(),
        ),
        Block::Math(format!(
            "p_n = {}",
            vec3(&[t.get(0, 3).clone(), t.get(1, 3).clone(), t.get(2, 3).clone()])
        )),
    ];
    let wide = j.compact.entries().any(|e| tex(e).len() > WIDE_ENTRY);
    if wide {
        blocks.push(Block::Text(Words::new(Msg::JacEntries)));
        let mut lines = Vec::new();
        for c in 0..n {
            for (r, name) in ROWS.iter().enumerate() {
                let e = j.compact.get(r, c);
                if !e.is_zero() {
                    lines.push(format!(
                        "J_{{{},{}}} &= {}  && ({name})",
                        r + 1,
                        c + 1,
                        tex(e)
                    ));
                }
            }
        }
        blocks.push(Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )));
    } else {
        blocks.push(Block::Math(format!(
            "J = {}",
            bmatrix(&j.compact.map(tex).to_rows())
        )));
    }
    steps.push(Step {
        heading: Words::new(Msg::JacMatrix),
        blocks,
    });

    // 3. Differentiation.
    steps.push(Step {
        heading: Words::new(Msg::JacDiff),
        blocks: vec![
            Block::Text(Words::new(Msg::JacDiffIntro)),
            Block::Math(
                "\\frac{\\partial c_i}{\\partial \\theta_i} = -s_i, \\quad \\frac{\\partial s_i}{\\partial \\theta_i} = c_i, \\quad J_{v} = \\frac{\\partial p_n}{\\partial q}".into(),
            ),
            Block::Text(Words::new(Msg::JacDiffAgree).with("entries", (3 * n).to_string())),
        ],
    });

    // 4. The determinant and the singular configurations.
    let vars = chain.variables();
    let mut blocks = Vec::new();
    let mut det_json = Value::Null;
    match &block {
        Some(Ok((rows, b))) => {
            let names: Vec<String> = rows.iter().map(|r| format!("${}$", ROWS[*r])).collect();
            blocks.push(Block::Text(
                Words::new(Msg::JacDetIntro)
                    .with("rows", names.join(", "))
                    .with("n", n.to_string()),
            ));
            blocks.push(Block::Math(format!("\\det J = {}", tex(&b.det_compact))));
            det_json = json!(sympy(&b.det_compact));
            let factors = singular_factors(&b.det_compact, &vars);
            if b.det.is_zero() {
                blocks.push(Block::Text(Words::new(Msg::JacDetZero)));
            } else if factors.is_empty() {
                blocks.push(Block::Text(Words::new(Msg::JacDetNever)));
            }
            let planar = j
                .axes
                .iter()
                .all(|a| a.z[0].is_zero() && a.z[1].is_zero() && a.z[2].as_constant().is_some());
            for f in &factors {
                let w = match f {
                    Expr::Sin(form) if form.terms().len() == 1 && form.is_constant_free() => {
                        let s = &form.terms()[0].0;
                        let k = vars.iter().position(|v| v == s).unwrap_or(0);
                        let msg = if planar && k > 0 {
                            Msg::JacSingularAligned
                        } else {
                            Msg::JacSingularSin
                        };
                        Words::new(msg)
                            .with("f", tex(f))
                            .with("q", s.latex())
                            .with("i", (k + 1).to_string())
                            .with("prev", k.to_string())
                    }
                    Expr::Cos(form) if form.terms().len() == 1 && form.is_constant_free() => {
                        Words::new(Msg::JacSingularCos)
                            .with("f", tex(f))
                            .with("q", form.terms()[0].0.latex())
                    }
                    _ => Words::new(Msg::JacSingularOther).with("f", tex(f)),
                };
                blocks.push(Block::Text(w));
            }
        }
        Some(Err(e)) => blocks.push(Block::Text(
            Words::new(Msg::JacDetTooLarge).with("terms", e.terms.to_string()),
        )),
        None => blocks.push(Block::Text(
            Words::new(Msg::JacNotSquare)
                .with(
                    "rows",
                    crate::kinematics::jacobian::live_rows(&j).len().to_string(),
                )
                .with("n", n.to_string()),
        )),
    }
    steps.push(Step {
        heading: Words::new(Msg::JacSingular),
        blocks,
    });

    // 5. The legend and the verification.
    let entries_legend = legend.entries();
    steps.extend(legend_step(&entries_legend));
    steps.push(Step {
        heading: Words::new(Msg::Verification),
        blocks: vec![
            Block::Text(
                Words::new(Msg::JacVerifiedExact)
                    .with("entries", entries.to_string())
                    .with("terms", terms.to_string())
                    .with("linear", (3 * n).to_string()),
            ),
            Block::Text(
                Words::new(Msg::JacVerifiedNumeric)
                    .with("samples", SAMPLES.to_string())
                    .with("tolerance", tolerance_tex(FD_TOLERANCE)),
            ),
        ],
    });

    let mut results = serde_json::Map::new();
    results.insert("robot".into(), json!(p.robot));
    results.insert("convention".into(), json!(chain.convention));
    results.insert(
        "variables".into(),
        json!(
            vars.iter()
                .map(|v| v.name().to_string())
                .collect::<Vec<_>>()
        ),
    );
    let rows: Vec<Value> = j
        .compact
        .to_rows()
        .iter()
        .map(|r| json!(r.iter().map(sympy).collect::<Vec<_>>()))
        .collect();
    results.insert("jacobian".into(), Value::Array(rows));
    results.insert("determinant".into(), det_json);
    if let Some(Ok((rows, _))) = &block {
        results.insert("determinant_rows".into(), json!(rows));
    }
    let abbreviations: serde_json::Map<String, Value> = entries_legend
        .iter()
        .map(|e| (e.name.clone(), json!(e.sympy)))
        .collect();
    results.insert("abbreviations".into(), Value::Object(abbreviations));
    Ok(Worked {
        steps,
        results,
        verification: Verification {
            exact_entries: entries + 3 * n,
            canonical_terms: terms,
            numeric_samples: SAMPLES,
            tolerance: FD_TOLERANCE,
            printed: 0,
            max_error: fd_error,
        },
        outcome: crate::solution::Outcome::Verified,
    })
}
