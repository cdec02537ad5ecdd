//! The worked solution of an ik-scara problem: the notes' SCARA closed form, the two-link
//! steps for θ1 and θ2, d3 from the height, θ4 from the orientation, the solutions, the top
//! view and what was verified.

use crate::algebra::expr::Expr;
use crate::solution::figure::{ArmFigure, Figure};
use crate::kinematics::ik::Reach;
use crate::kinds::ik_planar::page::figure_poses;
use crate::kinds::ik_scara::derive::ScaraResult;
use crate::kinds::ik_scara::input::IkScara;
use crate::kinds::ik_steps::{exact_tex, free_shoulder_cell, radians_degrees, verification_step};
use crate::kinds::kind::Derivation;
use crate::print::latex::{Notation, latex};
use crate::problem::header::Header;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix};

/// The steps of a derived ik-scara problem.
pub(crate) fn present(p: &IkScara, header: &Header, d: &Derivation<ScaraResult>) -> Vec<Step> {
    let w = &d.result.work;
    let verification = &d.verification;
    let (names, t, legend) = (&w.names, &w.transform, &w.legend);
    let (two, elbow, ik, follows) = (&w.two, &w.elbow, &w.ik, &w.follows[..]);
    let (x, y, phi, arm) = (w.x.1, w.y.1, w.phi, w.arm);
    let (k_d3, rest_c, form, n4, theta4) = (&w.k_d3, &w.rest, &w.form, w.n4, &w.without_theta4);
    let tex = |e: &Expr| latex(e, Notation::Compact, legend);
    let mut steps = vec![Step {
        heading: Words::new(Msg::ScaraPose),
        blocks: vec![
            Block::Text(Words::new(Msg::ScaraPoseIntro)),
            Block::Math(format!(
                "{{}}^{{0}}T_{{4}} = {}",
                bmatrix(&t.map(tex).to_rows())
            )),
            Block::Text(
                Words::new(Msg::ScaraTarget)
                    .with("x", exact_tex(&w.x))
                    .with("y", exact_tex(&w.y))
                    .with("z", exact_tex(&w.z))
                    .with("phi", p.phi.latex()),
            ),
        ],
    }];
    steps.extend(elbow.steps(two, ik, &tex, false));
    if elbow.reach != Reach::Outside {
        let d3_tex = if k_d3.is_one() {
            format!("d_{{3}} = z - \\left({}\\right)", tex(rest_c))
        } else {
            format!(
                "d_{{3}} = \\frac{{z - \\left({}\\right)}}{{{}}}",
                tex(rest_c),
                crate::print::latex::number(k_d3)
            )
        };
        // θ1, θ2, θ4 are angles; d3 (the third column) is a length.
        let table = crate::kinds::ik_steps::solutions_table(names, &ik.solutions, |k, v| {
            free_shoulder_cell(ik.free_shoulder, k, v, follows).unwrap_or_else(|| {
                Cell::Math(if k == 2 {
                    crate::kinds::ik_steps::fixed(v, 6)
                } else {
                    radians_degrees(v)
                })
            })
        });
        steps.push(Step {
            heading: Words::new(Msg::ScaraRest),
            blocks: vec![
                Block::Text(Words::new(Msg::ScaraHeight)),
                Block::Math(format!(
                    "p_z = {} \\quad\\Rightarrow\\quad {d3_tex}",
                    tex(t.get(2, 3))
                )),
                Block::Text(Words::new(Msg::ScaraOrientation)),
                Block::Math(format!(
                    "\\varphi = {} \\quad\\Rightarrow\\quad \\theta_{{4}} = {}",
                    form.latex(),
                    match n4 {
                        1 => format!("\\varphi - \\left({}\\right)", theta4.latex()),
                        -1 => format!("{} - \\varphi", theta4.latex()),
                        k => format!(
                            "\\frac{{\\varphi - \\left({}\\right)}}{{{k}}}",
                            theta4.latex()
                        ),
                    }
                )),
                Block::Text(Words::new(Msg::IkSolutionsIntro)),
                table,
            ],
        });
    }
    let fig = ArmFigure {
        title: header.title.clone(),
        lengths: arm.to_vec(),
        poses: figure_poses(ik, &arm, x, y, None),
        target: (x, y),
        heading: Some(phi),
        wrist: None,
        annulus: (ik.r_min, ik.r_max),
    };
    steps.push(Step {
        heading: Words::new(Msg::ScaraFigure),
        blocks: vec![Block::Figure {
            name: "top-view".into(),
            figure: Figure::Arm(fig),
            alt: Words::new(Msg::ScaraFigureAlt),
        }],
    });
    steps.push(verification_step(verification, elbow));
    steps
}
