//! The worked solution of an ik-planar problem: the arm and the target, direct kinematics, the
//! wrist point (three links), squaring and adding, the elbow with its branches, the shoulder,
//! the solutions, the figure and what was verified; or why no solution.

use crate::kinds::kind::Presented;
use crate::kinds::common::page::figure_poses;
use crate::algebra::expr::Expr;
use crate::solution::figure::{ArmFigure, Figure};
use crate::kinematics::ik::{PlanarIk, Reach};
use crate::kinds::ik_planar::derive::PlanarResult;
use crate::kinds::ik_planar::input::IkPlanar;
use crate::kinds::ik_steps::{
    TwoNumbers, equals_tex, exact_tex, free_shoulder_cell, hand_number, radians_degrees,
    solutions_table, verification_blocks,
};
use crate::algebra::angle::AngleForm;
use crate::kinds::hand;
use crate::kinds::ik_steps::branch_tag;
use crate::print::latex::{Legend, number};
use crate::kinds::kind::Derivation;
use crate::print::latex::{Notation, latex};
use crate::problem::header::Header;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step};

/// The steps of a derived ik-planar problem.
pub(crate) fn present(p: &IkPlanar, header: &Header, d: &Derivation<PlanarResult>) -> Presented {
    let w = &d.result.work;
    let verification = &d.verification;
    let n = p.lengths.len();
    let (sym, names, t) = (&w.lengths, &w.names, &w.transform);
    let (two, elbow, ik) = (&w.two, &w.elbow, &w.ik);
    let (wrist, follows, legend) = (&w.wrist, &w.follows[..], &w.legend);
    let (x_f, y_f, phi_f) = (w.x.1, w.y.1, w.phi);
    let len_f: Vec<f64> = w.length_values.iter().map(|v| v.1).collect();
    let tex = |e: &Expr| latex(e, Notation::Compact, legend);
    let mut steps = Vec::new();

    // 1. The arm and the target.
    let rows: Vec<Vec<Cell>> = (0..n)
        .map(|i| {
            let shown = exact_tex(&w.length_values[i]);
            vec![
                Cell::Math((i + 1).to_string()),
                Cell::Math(tex(&sym[i])),
                Cell::Math(shown),
            ]
        })
        .collect();
    let target = Words::new(Msg::IkTarget)
        .with("x", equals_tex(&w.x))
        .with("y", equals_tex(&w.y));
    let target = match (&p.phi, phi_f) {
        (Some(f), Some(pf)) => target.with_words(
            "phi",
            Words::new(Msg::IkTargetPhi)
                .with("phi", f.latex())
                .with("rad", crate::kinds::hand::approx(pf)),
        ),
        _ => target.with("phi", ""),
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
            Block::Text(target),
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
    if let Some(f) = &w.orientation
        && n == 3
    {
        blocks.push(Block::Math(format!("\\varphi = {}", f.latex())));
    }
    steps.push(Step {
        heading: Words::new(Msg::IkDirect),
        blocks,
    });

    // 3. The wrist (three links).
    if let Some((wx, wy)) = &w.wrist_form {
        steps.push(Step {
            heading: Words::new(Msg::IkWrist),
            blocks: vec![
                Block::Text(Words::new(Msg::IkWristIntro).with("l3", tex(&sym[2]))),
                Block::Math(format!(
                    "\\begin{{aligned}} x_w &= x - {l} \\cos\\varphi = {} \\\\ y_w &= y - {l} \\sin\\varphi = {} \\end{{aligned}}",
                    tex(wx),
                    tex(wy),
                    l = tex(&sym[2])
                )),
                Block::Text(Words::new(Msg::IkWristValue)),
                Block::Math(wrist_numbers(w, p.phi.as_ref())),
            ],
        });
    }

    // 4–6. Squaring and adding, the elbow, the branches and the shoulder.
    let nums = TwoNumbers {
        point: wrist,
        lengths: [&w.length_values[0], &w.length_values[1]],
    };
    steps.extend(elbow.steps(two, &w.textbook, &nums, ik, &tex, n == 3));

    // 7. The last angle (three links) and the solutions.
    let mut blocks = Vec::new();
    if n == 3 {
        blocks.push(Block::Text(Words::new(Msg::IkLastAngle)));
        blocks.push(Block::Math(
            "\\theta_{3} = \\varphi - \\theta_{1} - \\theta_{2}".into(),
        ));
        if let (Some(pf), false) = (phi_f, ik.reach == Reach::Outside || ik.free_shoulder) {
            blocks.push(Block::Math(last_angle_lines(ik, pf)));
        }
    }
    if ik.reach != Reach::Outside {
        blocks.push(Block::Text(Words::new(Msg::IkSolutionsIntro)));
        blocks.push(solutions_table(names, &ik.solutions, |k, a| {
            free_shoulder_cell(ik.free_shoulder, k, a, follows)
                .unwrap_or_else(|| Cell::Math(radians_degrees(a)))
        }));
        steps.push(Step {
            heading: Words::new(Msg::IkSolutions),
            blocks,
        });
    }

    // 8. The figure.
    let poses = figure_poses(ik, &len_f, wrist.x.1, wrist.y.1, phi_f);
    let fig = ArmFigure {
        title: header.title.clone(),
        lengths: len_f.clone(),
        poses,
        target: (x_f, y_f),
        heading: phi_f,
        wrist: (n == 3).then_some((wrist.x.1, wrist.y.1)),
        annulus: (ik.r_min, ik.r_max),
        // The notes' β/α triangle belongs to the two-link page (θ₁ = β ∓ α).
        triangle: n == 2 && ik.reach != Reach::Outside,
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

    // 9. The abbreviations and the verification.
    steps.extend(crate::solution::legend_step(&legend.entries()));
    Presented {
        steps,
        verification: verification_blocks(verification, elbow),
    }
}

/// The wrist point with the numbers put in, as a student writes it:
/// `x_w = 1.2 - 0.3\cos 30^{\circ} = 1.2 - 0.3\left(\frac{\sqrt{3}}{2}\right) \approx 0.9402`; the exact
/// sides are read back and proven equal to the wrist point.
fn wrist_numbers(w: &crate::kinds::ik_planar::derive::PlanarWork, phi: Option<&AngleForm>) -> String {
    let l3 = hand_number(&w.length_values[2]).0;
    let lg = Legend::default();
    let mut lines = Vec::new();
    for (name, given, at, trig, cos) in [
        ("x_w", &w.x, &w.wrist.x, "\\cos", true),
        ("y_w", &w.y, &w.wrist.y, "\\sin", false),
    ] {
        let (g, g_exact) = hand_number(given);
        let mut line = format!("{name} &= {}", equals_tex(at));
        if let Some(f) = phi {
            let value = if cos { Expr::cos(f) } else { Expr::sin(f) };
            let angle = crate::print::latex::angle(f);
            let mut sides = vec![format!("{g} - {l3}{trig} {angle}")];
            if let Expr::Num(v) = &value {
                let written = format!("{g} - {l3}{}", paren_tex(&number(v)));
                if g_exact
                    && hand_number(&w.length_values[2]).1
                    && let Some(x) = &at.0
                {
                    crate::print::audit::latex_printed(&Expr::Num(x.clone()), &written, &lg);
                }
                sides.push(format!("= {written}"));
            } else {
                // An angle without an exact cosine: its value at the decimals of the page.
                let v = hand::approx(value.eval(&|_| f64::NAN));
                sides.push(format!("\\approx {g} - {l3}({v})"));
            }
            line = format!("{name} &= {} {}", sides.join(" "), equals_tex(at));
        }
        lines.push(line);
    }
    format!("\\begin{{aligned}} {} \\end{{aligned}}", lines.join(" \\\\ "))
}

/// θ3 = φ − θ1 − θ2 with each branch's numbers, in radians; a sum beyond ±π is brought back
/// by a turn (≡).
fn last_angle_lines(ik: &PlanarIk, phi: f64) -> String {
    let lines: Vec<String> = ik
        .solutions
        .iter()
        .map(|(b, q)| {
            let signed = |v: f64| {
                let t = hand::approx(v);
                if t.starts_with('-') { format!("({t})") } else { t }
            };
            let raw = phi - q[0] - q[1];
            let value = if (raw - q[2]).abs() < 1e-9 {
                format!("\\approx {}", hand::angle(q[2]))
            } else {
                format!("\\approx {} \\equiv {}", hand::approx(raw), hand::angle(q[2]))
            };
            format!(
                "\\text{{{}}}: \\quad \\theta_{{3}} &= {} - {} - {} {value}",
                branch_tag(*b).say(crate::solution::Lang::En),
                hand::approx(phi),
                signed(q[0]),
                signed(q[1])
            )
        })
        .collect();
    format!("\\begin{{aligned}} {} \\end{{aligned}}", lines.join(" \\\\ "))
}

/// A factor in parentheses: `(0.5)`, `\left(\frac{\sqrt{3}}{2}\right)`.
fn paren_tex(v: &str) -> String {
    if v.contains('\\') {
        format!("\\left({v}\\right)")
    } else {
        format!("({v})")
    }
}

