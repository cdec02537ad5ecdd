//! The worked solution of a dh-forward problem: the DH table, each A_i, the product, the
//! closed form with its legend, and what was verified.

use serde_json::{Value, json};

use crate::kinds::kind::Worked;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::Limit;
use crate::kinematics::dh::{Convention, Joint};
use crate::print::latex::{Legend, Notation, latex};
use crate::print::sympy::sympy;
use crate::kinds::dh_forward::input::DhForward;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, SolveError, Step, bmatrix, legend_step};
use crate::verify::{tolerance_tex, verify_forward, verify_shown};

/// Entries longer than this (in LaTeX) are listed one by one under the matrix.
const WIDE_ENTRY: usize = 48;
/// Partial products are shown for chains up to this many links.
const SHOW_PARTIALS: usize = 6;

/// Derives, verifies and writes up a dh-forward problem.
pub fn solve(p: &DhForward) -> Result<Worked, SolveError> {
    let chain = &p.chain;
    let fwd = chain.forward().map_err(|e| match e {
        ProductError::TooLarge(t) if t.limit != Limit::Terms => SolveError::TooLarge(format!(
            "the chain cannot be expanded exactly: {t} (see README, Limits)"
        )),
        ProductError::TooLarge(t) => SolveError::TooLarge(format!(
            "the chain is too large to expand exactly: its partial product reached {} canonical terms, over the limit of {} (see README, Limits); chains with many revolute joints on twisted axes grow exponentially",
            t.terms,
            crate::kinematics::dh::MAX_CHAIN_TERMS
        )),
        ProductError::Shape(s) => SolveError::TooLarge(s.to_string()),
    })?;
    let mut verification = verify_forward(chain, &fwd)?;
    let n = chain.links.len();
    let t = fwd.transform();

    let shown: Vec<Matrix<Expr>> = if n <= SHOW_PARTIALS {
        (2..n).map(|i| fwd.partial(i)).collect()
    } else {
        Vec::new()
    };
    // Every matrix the page shows is checked, not only ⁰T_n.
    let numbered: Vec<(usize, Matrix<Expr>)> = shown
        .iter()
        .cloned()
        .enumerate()
        .map(|(k, m)| (k + 2, m))
        .collect();
    verify_shown(chain, &fwd, &numbered, &mut verification)?;
    let mut all: Vec<&Expr> = t.entries().collect();
    for m in fwd.links.iter().chain(&shown) {
        all.extend(m.entries());
    }
    let legend = Legend::for_exprs(all);
    let tex = |e: &Expr| latex(e, Notation::Compact, &legend);
    let mat = |m: &Matrix<Expr>| bmatrix(&m.map(tex).to_rows());

    let mut steps = Vec::new();

    // 1. The table.
    let intro = Words::new(Msg::DhTableIntro);
    let intro = match &p.robot {
        Some(name) => intro.with("robot", name.clone()),
        None => intro.with_words("robot", Words::new(Msg::RobotUnnamed)),
    };
    let convention = Words::new(match chain.convention {
        Convention::Standard => Msg::ConventionStandard,
        Convention::Modified => Msg::ConventionModified,
    });
    let rows: Vec<Vec<Cell>> = chain
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let joint = match l.joint {
                Joint::Revolute => Msg::JointRevolute,
                Joint::Prismatic => Msg::JointPrismatic,
                Joint::Fixed => Msg::JointFixed,
            };
            vec![
                Cell::Math((i + 1).to_string()),
                Cell::Math(tex(&l.a)),
                Cell::Math(crate::print::latex::angle(&l.alpha)),
                Cell::Math(tex(&l.d)),
                Cell::Math(crate::print::latex::angle(&l.theta)),
                Cell::Words(Words::new(joint)),
                l.variable
                    .as_ref()
                    .map_or(Cell::Words(Words::new(Msg::NoVariable)), |v| {
                        Cell::Math(v.latex())
                    }),
            ]
        })
        .collect();
    let rule = match chain.convention {
        Convention::Standard => (
            Msg::DhStandardRule,
            "\\begin{bmatrix} c_{\\theta} & -s_{\\theta} c_{\\alpha} & s_{\\theta} s_{\\alpha} & a c_{\\theta} \\\\ s_{\\theta} & c_{\\theta} c_{\\alpha} & -c_{\\theta} s_{\\alpha} & a s_{\\theta} \\\\ 0 & s_{\\alpha} & c_{\\alpha} & d \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        ),
        Convention::Modified => (
            Msg::DhModifiedRule,
            "\\begin{bmatrix} c_{\\theta} & -s_{\\theta} & 0 & a \\\\ s_{\\theta} c_{\\alpha} & c_{\\theta} c_{\\alpha} & -s_{\\alpha} & -s_{\\alpha} d \\\\ s_{\\theta} s_{\\alpha} & c_{\\theta} s_{\\alpha} & c_{\\alpha} & c_{\\alpha} d \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        ),
    };
    steps.push(Step {
        heading: Words::new(Msg::DhTable),
        blocks: vec![
            Block::Text(
                intro
                    .with("n", n.to_string())
                    .with_words("convention", convention),
            ),
            Block::Table {
                head: vec![
                    Cell::Words(Words::new(Msg::ColLink)),
                    Cell::Math("a_i".into()),
                    Cell::Math("\\alpha_i".into()),
                    Cell::Math("d_i".into()),
                    Cell::Math("\\theta_i".into()),
                    Cell::Words(Words::new(Msg::ColJoint)),
                    Cell::Words(Words::new(Msg::ColVariable)),
                ],
                rows,
            },
            Block::Text(Words::new(rule.0)),
            Block::Math(format!("A_i = {}", rule.1)),
        ],
    });

    // 2. Each link.
    let mut blocks = vec![Block::Text(Words::new(Msg::LinkMatricesIntro))];
    for (i, a) in fwd.links.iter().enumerate() {
        blocks.push(Block::Math(format!(
            "{{}}^{{{}}}T_{{{}}} = {}",
            i,
            i + 1,
            mat(a)
        )));
    }
    steps.push(Step {
        heading: Words::new(Msg::LinkMatrices),
        blocks,
    });

    // 3. The product and the partial products.
    let factors: Vec<String> = (0..n)
        .map(|i| format!("{{}}^{{{}}}T_{{{}}}", i, i + 1))
        .collect();
    let mut blocks = vec![
        Block::Text(Words::new(Msg::ProductIntro)),
        Block::Math(format!("{{}}^{{0}}T_{{{n}}} = {}", factors.join("\\,"))),
    ];
    for (k, m) in shown.iter().enumerate() {
        let i = k + 2;
        blocks.push(Block::Text(
            Words::new(Msg::PartialProduct).with("i", i.to_string()),
        ));
        blocks.push(Block::Math(format!("{{}}^{{0}}T_{{{i}}} = {}", mat(m))));
    }
    steps.push(Step {
        heading: Words::new(Msg::Product),
        blocks,
    });

    // 4. The closed form.
    let names = [
        ["r_{11}", "r_{12}", "r_{13}", "p_x"],
        ["r_{21}", "r_{22}", "r_{23}", "p_y"],
        ["r_{31}", "r_{32}", "r_{33}", "p_z"],
    ];
    let wide = t.entries().any(|e| tex(e).len() > WIDE_ENTRY);
    let mut blocks = vec![Block::Text(Words::new(Msg::ClosedFormIntro))];
    if wide {
        let mut rows: Vec<Vec<String>> = names
            .iter()
            .map(|r| r.iter().map(|s| s.to_string()).collect())
            .collect();
        rows.push(vec!["0".into(), "0".into(), "0".into(), "1".into()]);
        blocks.push(Block::Math(format!(
            "{{}}^{{0}}T_{{{n}}} = {}",
            bmatrix(&rows)
        )));
        blocks.push(Block::Text(Words::new(Msg::ClosedFormEntries)));
        let mut lines = Vec::new();
        for (i, row) in names.iter().enumerate() {
            for (j, name) in row.iter().enumerate() {
                lines.push(format!("{name} &= {}", tex(t.get(i, j))));
            }
        }
        blocks.push(Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )));
    } else {
        blocks.push(Block::Math(format!("{{}}^{{0}}T_{{{n}}} = {}", mat(t))));
    }
    steps.push(Step {
        heading: Words::new(Msg::ClosedForm),
        blocks,
    });

    // 5. The legend.
    let entries = legend.entries();
    steps.extend(legend_step(&entries));

    // 6. The verification.
    steps.push(Step {
        heading: Words::new(Msg::Verification),
        blocks: vec![
            Block::Text(
                Words::new(if fwd.basis.latex().is_empty() {
                    Msg::VerifiedExactNoAngles
                } else {
                    Msg::VerifiedExact
                })
                .with("basis", fwd.basis.latex())
                .with("entries", verification.exact_entries.to_string())
                .with("terms", verification.canonical_terms.to_string()),
            ),
            Block::Text(
                Words::new(Msg::VerifiedNumeric)
                    .with("samples", verification.numeric_samples.to_string())
                    .with("tolerance", tolerance_tex(verification.tolerance)),
            ),
        ],
    });

    let mut results = serde_json::Map::new();
    results.insert("robot".into(), json!(p.robot));
    results.insert("convention".into(), json!(chain.convention));
    let rows: Vec<Value> = t
        .to_rows()
        .iter()
        .map(|r| json!(r.iter().map(sympy).collect::<Vec<_>>()))
        .collect();
    results.insert("transform".into(), Value::Array(rows));
    results.insert(
        "variables".into(),
        json!(
            chain
                .variables()
                .iter()
                .map(|v| v.name().to_string())
                .collect::<Vec<_>>()
        ),
    );
    let abbreviations: serde_json::Map<String, Value> = entries
        .iter()
        .map(|e| (e.name.clone(), json!(e.sympy)))
        .collect();
    results.insert("abbreviations".into(), Value::Object(abbreviations));

    Ok(Worked {
        steps,
        results,
        verification,
        outcome: crate::solution::Outcome::Verified,
    })
}
