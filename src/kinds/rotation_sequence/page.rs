//! The worked solution of a rotation-sequence problem: each principal rotation, the order of
//! the product with its rule, the closed form in c1/s1 notation, and for a numeric result the
//! ZYZ Euler and roll–pitch–yaw angles (both solutions where two exist).

use nalgebra::DMatrix;
use serde_json::{Value, json};

use crate::kinds::kind::Worked;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::number::Number;
use crate::algebra::poly::Poly;
use crate::kinematics::euler::{Convention, Extraction, extract};
use crate::kinematics::rotation::{Axes, homogeneous};
use crate::print::latex::Legend;
use crate::kinds::rotation_sequence::input::RotationSequence;
use crate::solution::present::{
    approx_matrix, decimal, matrix, matrix_json, matrix_values, verification_step,
};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, SolveError, Step};
use crate::verify::models::{dmatrix, rotation, sequence};
use crate::verify::{Tally, symbols_of};

fn too_large(e: impl Into<ProductError>) -> SolveError {
    SolveError::TooLarge(e.into().to_string())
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

/// Derives, verifies and writes up a rotation-sequence problem.
pub fn solve(p: &RotationSequence) -> Result<Worked, SolveError> {
    let seq = &p.sequence;
    let factors = seq.factors();
    let (symbols, angles) = symbols_of(factors.iter().flat_map(Matrix::entries));
    let mut tally = Tally::default();
    let canonical = seq.canonical().map_err(too_large)?;
    let r = canonical.compact();
    tally.closed(&r, &canonical)?;
    tally.same(
        &canonical.transpose().mul(&canonical).map_err(too_large)?,
        &Matrix::<Poly>::identity(3),
    )?;

    let mut all: Vec<&Expr> = r.entries().collect();
    all.extend(factors.iter().flat_map(Matrix::entries));
    let lg = Legend::for_exprs(all);
    let names: Vec<String> = seq
        .rotations
        .iter()
        .map(|(a, f)| name(a.name(), &f.latex()))
        .collect();
    let mut steps = Vec::new();

    // 1. The rotations.
    let mut blocks = vec![Block::Text(
        Words::new(Msg::RsIntro).with("n", seq.rotations.len().to_string()),
    )];
    for (nm, f) in names.iter().zip(&factors) {
        blocks.push(Block::Math(format!("{nm} = {}", matrix(f, &lg))));
    }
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
        .map(|&i| matrix(&factors[i], &lg))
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
        Block::Math(format!("{{}}^{{1}}R_{{2}} = {}", matrix(&r, &lg))),
    ];
    if let Some(a) = approx_matrix(&r) {
        blocks.push(Block::Math(format!("{{}}^{{1}}R_{{2}} \\approx {a}")));
    }
    let entries = lg.entries();
    if !entries.is_empty() {
        blocks.push(Block::Text(Words::new(Msg::RsNotation)));
        blocks.push(Block::Legend(entries.clone()));
    }
    let htm = homogeneous(
        &r,
        [&Expr::int(0), &Expr::int(0), &Expr::int(0)],
        Expr::int(0),
        Expr::int(1),
    );
    blocks.push(Block::Text(Words::new(Msg::RsHtm)));
    blocks.push(Block::Math(format!(
        "{{}}^{{1}}T_{{2}} = {}",
        matrix(&htm, &lg)
    )));
    steps.push(Step {
        heading: Words::new(Msg::RsProduct),
        blocks,
    });

    // 4. The angles of a numeric result.
    let numeric: Option<Matrix<Number>> =
        canonical.try_map(|p: &Poly| p.as_constant().ok_or(())).ok();
    let extractions: Vec<Extraction> = match &numeric {
        Some(m) => [Convention::Zyz, Convention::RollPitchYaw]
            .into_iter()
            .map(|c| extract(m, c))
            .collect(),
        None => Vec::new(),
    };
    for e in &extractions {
        let (heading, rule, cols) = match e.convention {
            Convention::Zyz => (Msg::RsZyz, Msg::RsZyzRule, ["\\phi", "\\theta", "\\psi"]),
            Convention::RollPitchYaw => (
                Msg::RsRpy,
                Msg::RsRpyRule,
                ["\\text{yaw}", "\\text{pitch}", "\\text{roll}"],
            ),
        };
        let mut head = vec![Cell::Words(Words::new(Msg::RsColSolution))];
        head.extend(cols.iter().map(|c| Cell::Math(c.to_string())));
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

    // 5. The verification: nalgebra's rotations composed by the rule, and the angles rebuilt.
    let rots: Vec<(
        crate::kinematics::rotation::Axis,
        crate::algebra::angle::AngleForm,
    )> = seq.rotations.clone();
    let axes = seq.axes;
    let r2 = r.clone();
    let ex = extractions.clone();
    let verification = tally.numeric(&symbols, &angles, &|value| {
        let list: Vec<_> = rots.iter().map(|(a, f)| (*a, f.eval(value))).collect();
        let num = sequence(axes, &list);
        let d3 = |m: &nalgebra::Matrix3<f64>| DMatrix::from_column_slice(3, 3, m.as_slice());
        let mut pairs = vec![(dmatrix(&r2, value), d3(&num))];
        for e in &ex {
            for s in &e.solutions {
                let ax = e.convention.axes();
                let rebuilt = rotation(ax[0], s.radians[0])
                    * rotation(ax[1], s.radians[1])
                    * rotation(ax[2], s.radians[2]);
                pairs.push((d3(&num), d3(&rebuilt)));
            }
        }
        pairs
    })?;
    steps.push(verification_step(
        &verification,
        Msg::RsVerifiedExact,
        Msg::RsVerifiedNumeric,
    ));

    let mut results = serde_json::Map::new();
    results.insert("axes".into(), json!(seq.axes));
    results.insert(
        "order".into(),
        json!(
            seq.product_order()
                .iter()
                .map(|i| i + 1)
                .collect::<Vec<_>>()
        ),
    );
    results.insert("rotation".into(), matrix_json(&r));
    results.insert("rotation_value".into(), matrix_values(&r));
    results.insert(
        "abbreviations".into(),
        Value::Object(
            entries
                .iter()
                .map(|e| (e.name.clone(), json!(e.sympy)))
                .collect(),
        ),
    );
    let mut angles_json = serde_json::Map::new();
    for e in &extractions {
        let key = match e.convention {
            Convention::Zyz => "zyz",
            Convention::RollPitchYaw => "roll_pitch_yaw",
        };
        let sols: Vec<Value> = e
            .solutions
            .iter()
            .map(|s| {
                json!({
                    "degrees": s.radians.iter().map(|x| crate::kinds::ik_steps::round12(x.to_degrees())).collect::<Vec<_>>(),
                    "exact": s.exact.as_ref().map(|f| f.iter().map(|a| a.sympy()).collect::<Vec<_>>()),
                })
            })
            .collect();
        angles_json.insert(
            key.into(),
            json!({"singular": e.singular, "solutions": sols}),
        );
    }
    results.insert(
        "euler".into(),
        if extractions.is_empty() {
            Value::Null
        } else {
            Value::Object(angles_json)
        },
    );

    Ok(Worked {
        steps,
        results,
        verification,
        outcome: crate::solution::Outcome::Verified,
    })
}
