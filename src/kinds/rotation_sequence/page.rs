//! The worked solution of a rotation-sequence problem: each principal rotation, the order of
//! the product with its rule, the closed form in c1/s1 notation, and for a numeric result the
//! ZYZ Euler and roll–pitch–yaw angles (both solutions where two exist).

use crate::kinds::kind::Presented;
use crate::algebra::expr::Expr;
use crate::kinds::hand;
use crate::kinds::kind::Derivation;
use crate::kinds::rotation_sequence::input::RotationSequence;
use crate::kinds::rotation_sequence::derive::RotationResult;
use crate::kinematics::euler::Convention;
use crate::kinematics::rotation::{Axes, homogeneous};
use crate::algebra::matrix::Matrix;
use crate::print::latex::{Legend, Notation, latex};
use crate::solution::present::{approx_matrix, decimal, verification_blocks};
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

/// The cosine and sine of each constant angle, once each, as a student writes them before
/// filling in the matrices (nothing when an angle has symbols).
fn special_values(seq: &crate::kinematics::rotation::Sequence, lg: &Legend) -> Vec<Block> {
    let mut lines: Vec<String> = Vec::new();
    let mut surds = false;
    for (_, f) in &seq.rotations {
        let blocks = hand::special_values_in(f, lg, &|e| latex(e, Notation::Compact, lg));
        if blocks.is_empty() {
            return Vec::new();
        }
        for b in blocks {
            match b {
                Block::Math(m) if !lines.contains(&m) => lines.push(m),
                Block::Text(w) if w == Words::new(Msg::HandSurds) => surds = true,
                _ => {}
            }
        }
    }
    let mut out = vec![Block::Text(Words::new(Msg::RsHandSpecial))];
    out.extend(lines.into_iter().map(Block::Math));
    if surds {
        out.push(Block::Text(Words::new(Msg::HandSurds)));
    }
    out
}

/// One product `a·b` by hand: each entry a row of `a` times a column of `b`, every side read
/// back and proven equal to the entry of `want` (the verified product). `entry` names an
/// entry (`m_{11}`).
fn product_lines(
    a: &Matrix<Expr>,
    b: &Matrix<Expr>,
    want: &Matrix<Expr>,
    entry: &dyn Fn(usize, usize) -> String,
    lg: &Legend,
) -> Option<String> {
    let mut lines = Vec::new();
    for i in 0..a.rows() {
        for j in 0..b.cols() {
            let row: Vec<Expr> = (0..a.cols()).map(|k| a.get(i, k).clone()).collect();
            let col: Vec<Expr> = (0..b.rows()).map(|k| b.get(k, j).clone()).collect();
            // Written a_ik(b_kj): the column's entries are the bracketed ones.
            let print = |e: &Expr| latex(e, Notation::Compact, lg);
            let rc = hand::row_by_column_in(&col, &row, want.get(i, j), lg, &print)?;
            lines.push(format!("{} &= {}", entry(i, j), rc.line()));
        }
    }
    Some(format!(
        "\\begin{{aligned}} {} \\end{{aligned}}",
        lines.join(" \\\\ ")
    ))
}

/// The product of numeric rotations by hand, two at a time in the order of the product: the
/// partial product named `M` (`M_1`, `M_2` … for more than one), then the overall rotation,
/// whose entries are the page's closed form. `None` for rotations with symbols.
fn by_hand(seq: &crate::kinematics::rotation::Sequence, res: &RotationResult) -> Option<Step> {
    let (factors, lg) = (&res.factors, &res.legend);
    if factors.len() < 2 || !factors.iter().all(|f| hand::numeric(f.entries())) {
        return None;
    }
    let order = seq.product_order();
    let names: Vec<String> = seq
        .rotations
        .iter()
        .map(|(a, f)| name(a.name(), &f.latex()))
        .collect();
    let exact = |m: &Matrix<Expr>| m.try_map(Expr::expand).ok();
    let partials = factors.len() - 2;
    let partial_name = |k: usize| {
        if partials == 1 {
            ("M".to_string(), "m".to_string())
        } else {
            (format!("M_{{{}}}", k + 1), format!("(M_{{{}}})", k + 1))
        }
    };
    let mut blocks = vec![Block::Text(Words::new(Msg::RsHandIntro))];
    let mut left = factors[order[0]].clone();
    let mut left_name = names[order[0]].clone();
    let mut left_exact = exact(&left)?;
    for (k, &next) in order.iter().enumerate().skip(1) {
        let right = &factors[next];
        let product = left_exact.mul(&exact(right)?).ok()?;
        let last = k + 1 == order.len();
        let shown = if last { res.closed.clone() } else { product.compact() };
        let product_tex = format!("{left_name}\\thinspace {}", names[next]);
        let lines = if last {
            let entry = |i: usize, j: usize| format!("r_{{{}{}}}", i + 1, j + 1);
            blocks.push(Block::Text(
                Words::new(Msg::RsHandNext).with("product", product_tex),
            ));
            product_lines(&left, right, &shown, &entry, lg)?
        } else {
            let (big, small) = partial_name(k - 1);
            let entry = |i: usize, j: usize| format!("{small}_{{{}{}}}", i + 1, j + 1);
            blocks.push(Block::Text(
                Words::new(Msg::RsHandFirst)
                    .with("product", product_tex)
                    .with("name", big.clone()),
            ));
            let lines = product_lines(&left, right, &shown, &entry, lg)?;
            blocks.push(Block::Math(lines));
            blocks.push(Block::Math(format!("{big} = {}", matrix(&shown, lg))));
            left_name = big;
            left = shown;
            left_exact = product;
            continue;
        };
        blocks.push(Block::Math(lines));
    }
    Some(Step {
        heading: Words::new(Msg::RsHand),
        blocks,
    })
}

/// The steps of a derived rotation-sequence problem.
pub(crate) fn present(p: &RotationSequence, d: &Derivation<RotationResult>) -> Presented {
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
    blocks.extend(special_values(seq, lg));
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

    // 2b. The product by hand, for numeric rotations.
    if let Some(step) = by_hand(seq, res) {
        steps.push(step);
    }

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

    Presented {
        steps,
        verification: verification_blocks(
            &d.verification,
            Msg::RsVerifiedExact,
            Msg::RsVerifiedNumeric,
        ),
    }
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

    /// The Markdown page of a sequence about fixed axes.
    fn page(rotations: &[(&str, &str)]) -> String {
        let mut text = "title = \"t\"\nkind = \"rotation-sequence\"\naxes = \"fixed\"\n".to_string();
        for (axis, a) in rotations {
            text.push_str(&format!("[[rotations]]\naxis = \"{axis}\"\nangle = \"{a}\"\n"));
        }
        let p = crate::kinds::parse("t.toml", &text).expect("loads");
        let s = crate::kinds::solve(&p).expect("solves");
        crate::render::markdown::markdown(&s, Lang::En)
    }

    #[test]
    fn numeric_rotations_are_multiplied_by_hand() {
        // About fixed axes Rx(90°) then Rz(90°) is Rz(90°)·Rx(90°): one product, its entries
        // named r_ij, no partial product.
        let md = page(&[("x", "90deg"), ("z", "90deg")]);
        assert!(md.contains("## The product by hand"), "{md}");
        assert!(md.contains("\\cos 90^{\\circ} = 0, \\quad \\sin 90^{\\circ} = 1"), "{md}");
        assert!(md.contains("r_{11} &= 0(1) + (-1)(0) + 0(0) = 0"), "{md}");
        assert!(!md.contains("m_{11}"), "{md}");
        // Four rotations: two partial products, M_1 and M_2.
        let md = page(&[("x", "30deg"), ("y", "45deg"), ("z", "60deg"), ("x", "90deg")]);
        assert!(md.contains("(M_{1})_{11} &= ") && md.contains("(M_{2})_{33} &= "), "{md}");
        // A symbol: nothing by hand.
        let md = page(&[("x", "theta1"), ("z", "30deg")]);
        assert!(!md.contains("by hand"), "{md}");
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
