//! The worked solution of an ik-scara problem: the notes' SCARA closed form, the two-link
//! steps for θ1 and θ2, d3 from the height, θ4 from the orientation, the solutions, the top
//! view and what was verified.

use crate::kinds::kind::Presented;
use crate::algebra::expr::Expr;
use crate::solution::figure::{ArmFigure, Figure};
use crate::kinematics::ik::Reach;
use crate::kinds::common::page::figure_poses;
use crate::kinds::ik_scara::derive::ScaraResult;
use crate::kinds::ik_scara::input::IkScara;
use crate::algebra::angle::AngleForm;
use crate::algebra::symbol::Symbol;
use crate::kinematics::ik::exact_value;
use crate::kinds::hand;
use crate::kinds::ik_scara::derive::ScaraWork;
use crate::kinds::ik_steps::{
    TwoNumbers, branch_tag, exact_tex, free_shoulder_cell, hand_number, radians_degrees,
    verification_blocks,
};
use crate::print::latex::Legend;
use crate::kinds::kind::Derivation;
use crate::print::latex::{Notation, latex};
use crate::problem::header::Header;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix};

/// The steps of a derived ik-scara problem.
pub(crate) fn present(p: &IkScara, header: &Header, d: &Derivation<ScaraResult>) -> Presented {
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
            Block::Text(Words::new(Msg::IkSums)),
            Block::Legend(
                legend
                    .entries()
                    .into_iter()
                    .filter(|e| e.latex.starts_with("C_") || e.latex.starts_with("S_"))
                    .collect(),
            ),
            Block::Text(
                Words::new(Msg::ScaraTarget)
                    .with("x", exact_tex(&w.x))
                    .with("y", exact_tex(&w.y))
                    .with("z", exact_tex(&w.z))
                    .with("phi", p.phi.latex()),
            ),
        ],
    }];
    let nums = TwoNumbers {
        point: &w.point,
        lengths: [&w.arm_values[0], &w.arm_values[1]],
    };
    steps.extend(elbow.steps(two, &w.textbook, &nums, ik, &tex, false));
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
        // d3 with the numbers put in, read back and proven equal to the verified stroke.
        let d3_numbers = d3_numbers(w);
        let theta4_numbers = theta4_numbers(w, n4, theta4);
        // θ1, θ2, θ4 are angles; d3 (the third column) is a length.
        let table = crate::kinds::ik_steps::solutions_table(names, &ik.solutions, |k, v| {
            free_shoulder_cell(ik.free_shoulder, k, v, follows).unwrap_or_else(|| {
                Cell::Math(if k == 2 {
                    crate::kinds::hand::approx(v)
                } else {
                    radians_degrees(v)
                })
            })
        });
        let mut blocks = vec![
            Block::Text(Words::new(Msg::ScaraHeight)),
            Block::Math(format!(
                "p_z = {} \\quad\\Rightarrow\\quad {d3_tex}",
                tex(t.get(2, 3))
            )),
        ];
        blocks.extend(d3_numbers.map(Block::Math));
        blocks.push(Block::Text(Words::new(Msg::ScaraOrientation)));
        blocks.push(Block::Math(format!(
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
        )));
        blocks.extend(theta4_numbers.map(Block::Math));
        blocks.push(Block::Text(Words::new(Msg::IkSolutionsIntro)));
        blocks.push(table);
        steps.push(Step {
            heading: Words::new(Msg::ScaraRest),
            blocks,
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
        triangle: false,
    };
    steps.push(Step {
        heading: Words::new(Msg::ScaraFigure),
        blocks: vec![Block::Figure {
            name: "top-view".into(),
            figure: Figure::Arm(fig),
            alt: Words::new(Msg::ScaraFigureAlt),
        }],
    });
    steps.extend(crate::solution::legend_step(&legend.entries()));
    Presented {
        steps,
        verification: verification_blocks(verification, elbow),
    }
}

/// `d3 = z − (rest)` with the numbers put in: `d_3 = 0.45 - (0.4 - 0.1) = 0.15`; the written
/// side is read back and proven equal to the stroke computed exactly, which must be the
/// verified one. `None` unless every number is exact.
fn d3_numbers(w: &ScaraWork) -> Option<String> {
    if !w.k_d3.is_one() || w.ik.solutions.is_empty() {
        return None;
    }
    let value = |s: &Symbol| {
        let v = w.lengths.iter().find(|(t, _)| t == s)?;
        let (shown, exact) = hand_number(&v.1);
        exact.then_some(shown)
    };
    let (z, z_exact) = hand_number(&w.z);
    let rest = hand::substituted(&w.rest, &value)?;
    let exact_rest = exact_value(&w.rest, &|s| {
        w.lengths.iter().find(|(t, _)| t == s)?.1.0.clone()
    })?;
    let d3 = w.z.0.as_ref().map(|z| z - &exact_rest)?;
    if !z_exact || (d3.to_f64() - w.ik.solutions[0].1[2]).abs() > 1e-9 {
        return None;
    }
    let written = format!("{z} - \\left({rest}\\right)");
    crate::print::audit::latex_printed(&Expr::Num(d3.clone()), &written, &Legend::default());
    Some(format!(
        "d_{{3}} = {written} = {}",
        hand_number(&(Some(d3), 0.0)).0
    ))
}

/// θ4 with each branch's numbers, when θ4's coefficient is ±1 and the rest of the angle is a
/// sum of joint angles: `θ4 = 1.247 + (-1.5232) - 0.5236 ≈ -0.7998 rad = -45.82°`.
fn theta4_numbers(w: &ScaraWork, n4: i64, rest: &AngleForm) -> Option<String> {
    if n4.abs() != 1 || !rest.is_constant_free() || w.ik.free_shoulder {
        return None;
    }
    let joint = |s: &Symbol| w.names.iter().position(|t| t == s);
    let mut lines = Vec::new();
    for (b, q) in &w.ik.solutions {
        // θ4 = (φ − rest)/n4: for n4 = −1, rest − φ; for n4 = 1, φ − rest.
        let mut terms: Vec<(f64, i64)> = Vec::new();
        for (s, k) in rest.terms() {
            terms.push((q[joint(s)?], -k * n4));
        }
        terms.push((w.phi, n4));
        let mut text = String::new();
        for (i, (v, k)) in terms.iter().enumerate() {
            let (sign, v) = if *k < 0 { ("-", *v) } else { ("+", *v) };
            if k.abs() != 1 {
                return None;
            }
            let t = hand::approx(v);
            let t = if t.starts_with('-') && (i > 0 || sign == "-") {
                format!("({t})")
            } else {
                t
            };
            match (i, sign) {
                (0, "-") => text.push_str(&format!("-{t}")),
                (0, _) => text.push_str(&t),
                (_, s) => text.push_str(&format!(" {s} {t}")),
            }
        }
        let raw: f64 = terms.iter().map(|(v, k)| v * *k as f64).sum();
        let value = if (raw - q[3]).abs() < 1e-9 {
            hand::angle(q[3])
        } else {
            format!("{} \\equiv {}", hand::approx(raw), hand::angle(q[3]))
        };
        lines.push(format!(
            "\\text{{{}}}: \\quad \\theta_{{4}} &= {text} \\approx {value}",
            branch_tag(*b).say(crate::solution::Lang::En)
        ));
    }
    Some(format!(
        "\\begin{{aligned}} {} \\end{{aligned}}",
        lines.join(" \\\\ ")
    ))
}
