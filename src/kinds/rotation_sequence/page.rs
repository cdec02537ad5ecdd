//! The worked solution of a rotation-sequence problem: each principal rotation, the order of
//! the product with its rule, the closed form in c1/s1 notation, and for a numeric result the
//! ZYZ Euler and roll–pitch–yaw angles (both solutions where two exist).

use crate::algebra::expr::Expr;
use crate::kinds::kind::Derivation;
use crate::kinds::rotation_sequence::input::RotationSequence;
use crate::kinds::rotation_sequence::derive::RotationResult;
use crate::kinematics::euler::Convention;
use crate::kinematics::rotation::{Axes, homogeneous};
use crate::algebra::matrix::Matrix;
use crate::print::latex::{Legend, Notation, latex};
use crate::solution::present::{approx_matrix, decimal, verification_step};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix};

/// A matrix in the notes' notation, numbers by the book's rule (sin 30° is ½ beside √3/2).
fn matrix(m: &Matrix<Expr>, legend: &Legend) -> String {
    bmatrix(&m.map(|e| latex(e, Notation::Compact, legend)).to_rows())
}

fn name(axis: &str, angle: &str) -> String {
    format!("R_{{{axis}}}\\left({angle}\\right)")
}

/// An extracted angle: exact (30°) or approximate (≈ 36.87°).
fn angle_cell(rad: f64, exact: Option<&crate::algebra::angle::AngleForm>) -> String {
    match exact {
        Some(f) => f.latex(),
        None => format!("\\approx {}^{{\\circ}}", decimal(rad.to_degrees())),
    }
}

/// The steps of a derived rotation-sequence problem.
pub(crate) fn present(p: &RotationSequence, d: &Derivation<RotationResult>) -> Vec<Step> {
    let seq = &p.sequence;
    let res = &d.result;
    let (factors, r, lg) = (&res.factors, &res.closed, &res.legend);
    let names: Vec<String> = seq
        .rotations
        .iter()
        .map(|(a, f)| name(a.name(), &f.latex()))
        .collect();
    let mut steps = Vec::new();

    // 1. The rotations.
    // The c_i, s_i of the notation are named only where the page uses them.
    let intro = if res.abbreviations.is_empty() {
        Msg::RsIntroNumeric
    } else {
        Msg::RsIntro
    };
    let mut blocks = vec![Block::Text(
        Words::new(intro).count("n", seq.rotations.len()),
    )];
    for (nm, f) in names.iter().zip(factors) {
        blocks.push(Block::Math(format!("{nm} = {}", matrix(f, lg))));
    }
    blocks.push(crate::kinds::space::rotations_block(seq));
    steps.push(Step {
        heading: Words::new(Msg::RsRotations),
        blocks,
    });

    // 2. The order.
    let order: Vec<String> = seq
        .product_order()
        .iter()
        .map(|&i| names[i].clone())
        .collect();
    let msg = match seq.axes {
        Axes::Fixed => Msg::RsFixedRule,
        Axes::Moving => Msg::RsMovingRule,
    };
    let shown: Vec<String> = seq
        .product_order()
        .iter()
        .map(|&i| matrix(&factors[i], lg))
        .collect();
    steps.push(Step {
        heading: Words::new(Msg::RsOrder),
        blocks: vec![
            Block::Text(Words::new(msg)),
            Block::Math(format!(
                "{{}}^{{1}}R_{{2}} = {} = {}",
                order.join("\\,"),
                shown.join(" ")
            )),
        ],
    });

    // 3. The closed form, its legend and the HTM.
    let mut blocks = vec![
        Block::Text(Words::new(Msg::RsClosedForm)),
        Block::Math(format!("{{}}^{{1}}R_{{2}} = {}", matrix(r, lg))),
    ];
    if let Some(a) = approx_matrix(r) {
        blocks.push(Block::Math(format!("{{}}^{{1}}R_{{2}} \\approx {a}")));
    }
    if !res.abbreviations.is_empty() {
        let sums = (res.abbreviations.iter()).any(|e| e.latex.starts_with("C_{"));
        blocks.push(Block::Text(Words::new(if sums {
            Msg::RsNotationSums
        } else {
            Msg::RsNotation
        })));
        blocks.push(Block::Legend(res.abbreviations.clone()));
    }
    let htm = homogeneous(
        r,
        [&Expr::int(0), &Expr::int(0), &Expr::int(0)],
        Expr::int(0),
        Expr::int(1),
    );
    blocks.push(Block::Text(Words::new(Msg::RsHtm)));
    blocks.push(Block::Math(format!(
        "{{}}^{{1}}T_{{2}} = {}",
        matrix(&htm, lg)
    )));
    steps.push(Step {
        heading: Words::new(Msg::RsProduct),
        blocks,
    });

    // 4. The angles of a numeric result.
    for e in &res.extractions {
        let (heading, rule, cols) = match e.convention {
            Convention::Zyz => (
                Msg::RsZyz,
                Msg::RsZyzRule,
                [
                    Cell::Math("\\phi".into()),
                    Cell::Math("\\theta".into()),
                    Cell::Math("\\psi".into()),
                ],
            ),
            Convention::RollPitchYaw => (
                Msg::RsRpy,
                Msg::RsRpyRule,
                [
                    Cell::Words(Words::new(Msg::RsColYaw)),
                    Cell::Words(Words::new(Msg::RsColPitch)),
                    Cell::Words(Words::new(Msg::RsColRoll)),
                ],
            ),
        };
        let mut head = vec![Cell::Words(Words::new(Msg::RsColSolution))];
        head.extend(cols);
        let rows: Vec<Vec<Cell>> = e
            .solutions
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let mut row = vec![Cell::Math((k + 1).to_string())];
                for i in 0..3 {
                    row.push(Cell::Math(angle_cell(
                        s.radians[i],
                        s.exact.as_ref().map(|f| &f[i]),
                    )));
                }
                row
            })
            .collect();
        let mut blocks = vec![Block::Text(Words::new(rule)), Block::Table { head, rows }];
        blocks.push(Block::Text(Words::new(if e.singular {
            Msg::RsSingular
        } else {
            Msg::RsTwoSolutions
        })));
        steps.push(Step {
            heading: Words::new(heading),
            blocks,
        });
    }

    steps.push(verification_step(
        &d.verification,
        Msg::RsVerifiedExact,
        Msg::RsVerifiedNumeric,
    ));
    steps
}

#[cfg(test)]
mod tests {
    use crate::solution::Block;
    use crate::solution::words::Lang;

    /// The first paragraph of the page of a sequence of rotations about x.
    fn intro(angles: &[&str]) -> String {
        let mut text = "title = \"t\"\nkind = \"rotation-sequence\"\naxes = \"fixed\"\n".to_string();
        for a in angles {
            text.push_str(&format!("[[rotations]]\naxis = \"x\"\nangle = \"{a}\"\n"));
        }
        let p = crate::kinds::parse("t.toml", &text).expect("loads");
        let s = crate::kinds::solve(&p).expect("solves");
        match &s.steps[0].blocks[0] {
            Block::Text(w) => w.say(Lang::En),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn one_rotation_is_said_in_the_singular() {
        assert!(intro(&["theta1"]).starts_with("The principal rotation, with "));
        // A numeric rotation names no c_i, s_i.
        assert_eq!(intro(&["30deg"]), "The principal rotation:");
        assert_eq!(
            intro(&["30deg", "45deg"]),
            "The 2 principal rotations, in the order they are made:"
        );
        assert!(
            intro(&["theta1", "theta2"])
                .starts_with("The 2 principal rotations, in the order they are made, with ")
        );
    }
}
