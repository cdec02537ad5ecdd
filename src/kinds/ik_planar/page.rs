//! The worked solution of an ik-planar problem, as the notes derive it: direct kinematics from
//! the chain, the x² + y² identity found by the engine, the elbow angle with its two branches
//! (ABOVE/BELOW), θ1 = β − α, each branch checked by forward kinematics; or why no solution.

use serde_json::{Value, json};

use crate::kinds::kind::Worked;
use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Joint, Link};
use crate::kinematics::ik::{PlanarIk, Reach, derive_two_link, planar_from, wrap};
use crate::print::latex::{Legend, Notation, latex};
use crate::kinds::ik_planar::input::{IkPlanar, joint_names};
use crate::kinds::ik_steps::{
    Exactly, derive_error, elbow_steps, exact_tex, fixed, free_shoulder_cell, radians_degrees,
    reach_results, solutions_table, verification_step,
};
use crate::solution::figure::{ArmFigure, Figure, Pose};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, SolveError, Step};
use crate::verify::{Target, VerifyError, verify_ik};

/// The symbols the derivation uses for the lengths: the length's own symbol, or `L{i}` for a
/// number (unless that name is taken), or the expression itself.
fn derivation_lengths(given: &[Expr]) -> Vec<Expr> {
    let taken: Vec<Symbol> = given.iter().flat_map(Expr::symbols).collect();
    given
        .iter()
        .enumerate()
        .map(|(i, e)| match e {
            Expr::Param(_) => e.clone(),
            _ => {
                let s = Symbol::new(&format!("L{}", i + 1));
                if taken.contains(&s) {
                    e.clone()
                } else {
                    Expr::Param(s)
                }
            }
        })
        .collect()
}

/// The planar arm as a standard DH chain: a = L_i, α = 0, d = 0, θ = θ_i.
pub fn planar_chain(lengths: &[Expr]) -> Chain {
    let names = joint_names(lengths.len());
    let links = lengths
        .iter()
        .zip(&names)
        .map(|(l, t)| {
            Link::new(
                Joint::Revolute,
                l.clone(),
                AngleForm::zero(),
                Expr::int(0),
                AngleForm::symbol(t.clone()),
            )
            .expect("a revolute joint with one variable")
        })
        .collect();
    Chain {
        convention: Convention::Standard,
        links,
    }
}

/// Derives, evaluates, checks and writes up an ik-planar problem.
pub fn solve(p: &IkPlanar) -> Result<Worked, SolveError> {
    let n = p.lengths.len();
    let sym = derivation_lengths(&p.lengths);
    let chain = planar_chain(&sym);
    let names = joint_names(n);
    let fwd = chain
        .forward()
        .map_err(|e| SolveError::TooLarge(e.to_string()))?;
    let t = fwd.transform();
    let canonical = fwd
        .canonical()
        .map_err(|e| SolveError::TooLarge(e.to_string()))?;
    let (px, py) = (canonical.get(0, 3), canonical.get(1, 3));
    // The wrist: the end minus the last link along the end orientation (r11, r21).
    let (wx, wy): (Poly, Poly) = if n == 3 {
        let l3 = sym[2].expand().map_err(derive_error)?;
        let r11 = canonical.get(0, 0);
        let r21 = canonical.get(1, 0);
        (
            px.sub(&l3.mul(r11).map_err(derive_error)?),
            py.sub(&l3.mul(r21).map_err(derive_error)?),
        )
    } else {
        (px.clone(), py.clone())
    };
    let two = derive_two_link(&wx, &wy, &names[0], &names[1]).map_err(|e| match e {
        crate::kinematics::ik::DeriveError::TooLarge(t) => derive_error(t),
        _ => SolveError::Verify(VerifyError::Exact { row: 1, col: 4 }),
    })?;
    let orientation = match t.get(0, 0) {
        Expr::Cos(f) => Some(f.clone()),
        _ => None,
    };

    // Numbers: exact where the inputs are exact.
    let v = &p.values;
    let len_exact: Vec<_> = p.lengths.iter().map(|e| v.exact(e)).collect();
    let len_f: Vec<f64> = p.lengths.iter().map(|e| v.float(e)).collect();
    let sym_value = |s: &Symbol| {
        sym.iter()
            .position(|e| matches!(e, Expr::Param(t) if t == s))
            .and_then(|i| len_exact[i].clone())
            .or_else(|| v.get(s))
    };
    let sym_float = |s: &Symbol| {
        sym.iter()
            .position(|e| matches!(e, Expr::Param(t) if t == s))
            .map_or_else(|| v.float_of(s), |i| len_f[i])
    };
    let (x_f, y_f) = (v.float(&p.x), v.float(&p.y));
    let phi_f = p.phi.as_ref().map(|f| f.eval(&|_| 0.0));
    let mut wrist = Exactly::pair(v.exact(&p.x), v.exact(&p.y), x_f, y_f);
    if let (Some(phi), Some(pf)) = (&p.phi, phi_f) {
        let l3 = (len_exact[2].clone(), len_f[2]);
        wrist = wrist.minus_polar(l3, phi, pf);
    }
    let elbow = elbow_steps(&two, &wrist, &|s| sym_value(s), &|s| sym_float(s));
    let ik: PlanarIk = planar_from(
        &len_f,
        (wrist.x.1, wrist.y.1),
        phi_f,
        elbow.c2.1,
        elbow.verdict(),
    );
    // θ3 = φ − θ1 − θ2 follows θ1 when the shoulder is free.
    let follows: &[(usize, i64)] = if n == 3 { &[(2, -1)] } else { &[] };

    // Forward kinematics of each branch, through the independent nalgebra chain. Only what was
    // compared is counted exactly (the wrist point is a definition, not a check).
    let target = Target {
        position: &[x_f, y_f],
        heading: phi_f,
    };
    let exact = (two.identities, two.canonical_terms);
    let verification = verify_ik(&chain, &names, &sym_float, &ik.solutions, target, exact)?;

    let mut all: Vec<&Expr> = vec![t.get(0, 3), t.get(1, 3)];
    all.extend([
        &two.x_expanded,
        &two.y_expanded,
        &two.x_squared,
        &two.y_squared,
    ]);
    all.extend([&two.squared_compact, &two.k1, &two.k2]);
    let legend = Legend::for_exprs(all);
    let tex = |e: &Expr| latex(e, Notation::Compact, &legend);
    let mut steps = Vec::new();

    // 1. The arm and the target.
    let rows: Vec<Vec<Cell>> = (0..n)
        .map(|i| {
            let shown = exact_tex(&(len_exact[i].clone(), len_f[i]));
            vec![
                Cell::Math((i + 1).to_string()),
                Cell::Math(tex(&sym[i])),
                Cell::Math(shown),
            ]
        })
        .collect();
    let phi_text = match (&p.phi, phi_f) {
        (Some(f), Some(pf)) => format!(", $\\varphi = {}$ (${}$ rad)", f.latex(), fixed(pf, 6)),
        _ => String::new(),
    };
    steps.push(Step {
        heading: Words::new(Msg::IkArm),
        blocks: vec![
            Block::Text(Words::new(Msg::IkArmIntro).with("n", n.to_string())),
            Block::Table {
                head: vec![
                    Cell::Words(Words::new(Msg::ColLink)),
                    Cell::Words(Words::new(Msg::IkColLength)),
                    Cell::Words(Words::new(Msg::IkColValue)),
                ],
                rows,
            },
            Block::Text(
                Words::new(Msg::IkTarget)
                    .with("x", format!("${}$", exact_tex(&(v.exact(&p.x), x_f))))
                    .with("y", format!("${}$", exact_tex(&(v.exact(&p.y), y_f))))
                    .with("phi", phi_text),
            ),
        ],
    });

    // 2. Direct kinematics.
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IkDirectIntro)),
        Block::Math(format!(
            "\\begin{{aligned}} x &= {} \\\\ y &= {} \\end{{aligned}}",
            tex(t.get(0, 3)),
            tex(t.get(1, 3))
        )),
    ];
    if let Some(f) = &orientation
        && n == 3
    {
        blocks.push(Block::Math(format!("\\varphi = {}", f.latex())));
    }
    steps.push(Step {
        heading: Words::new(Msg::IkDirect),
        blocks,
    });

    // 3. The wrist (three links).
    if n == 3 {
        steps.push(Step {
            heading: Words::new(Msg::IkWrist),
            blocks: vec![
                Block::Text(Words::new(Msg::IkWristIntro).with("l3", tex(&sym[2]))),
                Block::Math(format!(
                    "\\begin{{aligned}} x_w &= x - {l} \\cos\\varphi = {} \\\\ y_w &= y - {l} \\sin\\varphi = {} \\end{{aligned}}",
                    tex(&crate::algebra::compact::compact(&wx)),
                    tex(&crate::algebra::compact::compact(&wy)),
                    l = tex(&sym[2])
                )),
                Block::Text(
                    Words::new(Msg::IkWristValue)
                        .with("xw", wrist.x_tex())
                        .with("yw", wrist.y_tex()),
                ),
            ],
        });
    }

    // 4–6. Squaring and adding, the elbow, the branches and the shoulder.
    steps.extend(elbow.steps(&two, &ik, &tex, n == 3));

    // 7. The last angle (three links) and the solutions.
    let mut blocks = Vec::new();
    if n == 3 {
        blocks.push(Block::Text(Words::new(Msg::IkLastAngle)));
        blocks.push(Block::Math(
            "\\theta_{3} = \\varphi - \\theta_{1} - \\theta_{2}".into(),
        ));
    }
    if ik.reach != Reach::Outside {
        blocks.push(Block::Text(Words::new(Msg::IkSolutionsIntro)));
        blocks.push(solutions_table(&names, &ik.solutions, |k, a| {
            free_shoulder_cell(ik.free_shoulder, k, a, follows)
                .unwrap_or_else(|| Cell::Math(radians_degrees(a)))
        }));
        steps.push(Step {
            heading: Words::new(Msg::IkSolutions),
            blocks,
        });
    }

    // 8. The figure.
    let poses = figure_poses(&ik, &len_f, wrist.x.1, wrist.y.1, phi_f);
    let fig = ArmFigure {
        title: String::new(),
        lengths: len_f.clone(),
        poses,
        target: (x_f, y_f),
        heading: phi_f,
        wrist: (n == 3).then_some((wrist.x.1, wrist.y.1)),
        annulus: (ik.r_min, ik.r_max),
    };
    steps.push(Step {
        heading: Words::new(Msg::IkFigure),
        blocks: vec![Block::Figure {
            name: "arm".into(),
            figure: Figure::Arm(fig),
            alt: Words::new(if ik.reach == Reach::Outside {
                Msg::IkFigureUnreachableAlt
            } else {
                Msg::IkFigureAlt
            }),
        }],
    });

    // 9. The verification.
    steps.push(verification_step(&verification, &elbow));

    let mut results = serde_json::Map::new();
    reach_results(&mut results, &ik, &elbow, &names, follows);
    let outcome = crate::kinds::ik_steps::outcome(&ik, &elbow, n == 3);
    results.insert(
        "links".into(),
        json!(
            p.lengths
                .iter()
                .map(crate::print::sympy::sympy)
                .collect::<Vec<_>>()
        ),
    );
    results.insert(
        "identity".into(),
        Value::String(format!(
            "x**2 + y**2 = {}",
            crate::print::sympy::sympy(&two.squared_compact)
        )),
    );
    Ok(Worked {
        steps,
        results,
        verification,
        outcome,
    })
}

/// The poses to draw: each branch, or, out of reach, the arm stretched towards the wrist.
pub fn figure_poses(
    ik: &PlanarIk,
    lengths: &[f64],
    xw: f64,
    yw: f64,
    phi: Option<f64>,
) -> Vec<Pose> {
    if ik.reach == Reach::Outside {
        let beta = yw.atan2(xw);
        let mut q = vec![beta, 0.0];
        if lengths.len() == 3 {
            q.push(phi.map_or(0.0, |p| wrap(p - beta)));
        }
        return vec![Pose {
            label: Words::new(Msg::ArmFigureStretched),
            joints: q,
            dashed: true,
        }];
    }
    ik.solutions
        .iter()
        .map(|(b, q)| Pose {
            label: figure_label(*b),
            joints: q.clone(),
            dashed: false,
        })
        .collect()
}

/// A figure's key for a branch (VAL's words and the notes' symbols, from the catalog).
pub fn figure_label(b: crate::kinematics::ik::Branch) -> Words {
    use crate::kinematics::ik::Branch;
    Words::new(match b {
        Branch::ElbowUp => Msg::ArmFigureAbove,
        Branch::ElbowDown => Msg::ArmFigureBelow,
        Branch::Stretched => Msg::ArmFigureStretched,
        Branch::Folded => Msg::ArmFigureFolded,
    })
}
