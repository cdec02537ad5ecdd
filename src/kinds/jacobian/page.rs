//! The worked solution of a jacobian problem: the joint axes from the frames, the geometric
//! Jacobian column by column, the linear part again by differentiating the closed-form
//! position, the determinant of a square block and where it vanishes, and the checks.

use crate::kinds::kind::Presented;
use crate::algebra::expr::Expr;
use crate::kinds::jacobian::derive::JacobianResult;
use crate::kinds::jacobian::problem::Jacobian;
use crate::kinds::kind::Derivation;
use crate::kinematics::dh::{Convention, Joint};
use crate::print::latex::{Notation, latex};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix, column_inline, legend_step, sums_where};
use crate::verify::SAMPLES;

const ROWS: [&str; 6] = ["v_x", "v_y", "v_z", "\\omega_x", "\\omega_y", "\\omega_z"];
/// Matrices with an entry longer than this (LaTeX) are listed entry by entry.
const WIDE_ENTRY: usize = 40;

/// The steps of a derived jacobian problem.
pub(crate) fn present(p: &Jacobian, d: &Derivation<JacobianResult>) -> Presented {
    let chain = &p.chain;
    let r = &d.result;
    let (j, zs, legend, block) = (&r.jacobian_matrix, &r.axes, &r.legend, &r.block);
    let (entries, terms) = (
        d.verification.exact_entries - 3 * j.axes.len(),
        d.verification.canonical_terms,
    );
    let n = j.axes.len();
    let tex = |e: &Expr| latex(e, Notation::Compact, legend);
    let vec3 = |v: &[Expr]| bmatrix(&v.iter().map(|e| vec![tex(e)]).collect::<Vec<_>>());
    let cell3 = |v: &[Expr]| column_inline(&v.iter().map(tex).collect::<Vec<_>>());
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
                Cell::Math(cell3(z)),
                Cell::Math(cell3(o)),
            ]
        })
        .collect();
    // Each abbreviation of a sum of angles is defined under the first formula that uses it.
    let mut defined = std::collections::BTreeSet::new();
    let table_tex: Vec<String> = (rows.iter().flatten())
        .filter_map(|c| match c {
            Cell::Math(m) => Some(m.clone()),
            Cell::Words(_) => None,
        })
        .collect();
    let table_sums = sums_where(&table_tex.join(" "), &r.abbreviations, &mut defined);
    let mut axes = vec![
        Block::Text(
                Words::new(Msg::JacAxesIntro)
                    .with("robot", p.robot.clone().unwrap_or_default())
                    .count("n", n),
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
    ];
    axes.extend(table_sums);
    if !p.ends.is_empty() {
        axes.push(Block::Text(Words::new(Msg::JacEnds).with(
            "point",
            if p.ends.tool.is_some() { "t" } else { "n" }.to_string(),
        )));
    }
    axes.push(crate::kinds::space::chain_block(chain, &p.ends, p.robot.as_deref()));
    steps.push(Step {
        heading: Words::new(Msg::JacAxes),
        blocks: axes,
    });
    let mat = |m: &crate::algebra::matrix::Matrix<Expr>| bmatrix(&m.map(tex).to_rows());
    if let Some(step) =
        crate::kinds::common::page::ends_step(&p.ends, chain.links.len(), &r.world, legend, &mat)
    {
        steps.push(step);
    }

    // 2. The Jacobian.
    let position = vec3(&r.position);
    let mut blocks = vec![
        Block::Text(Words::new(Msg::JacColumnsIntro)),
        Block::MathWords {
            tex: "J_i = \\begin{bmatrix} z \\times (p_n - o) \\\\ z \\end{bmatrix} \\ {$revolute}, \\qquad J_i = \\begin{bmatrix} z \\\\ 0 \\end{bmatrix} \\ {$prismatic}"
                .replace("p_n", if p.ends.tool.is_some() { "p_t" } else { "p_n" }),
            words: vec![
                ("revolute", Words::new(Msg::JacRevoluteColumn)),
                ("prismatic", Words::new(Msg::JacPrismaticColumn)),
            ],
        },
        Block::Math(format!(
            "p_{} = {position}",
            if p.ends.tool.is_some() { "t" } else { "n" }
        )),
    ];
    blocks.extend(sums_where(&position, &r.abbreviations, &mut defined));
    let point = if p.ends.tool.is_some() { "p_t" } else { "p_n" };
    for b in super::cross::blocks(&r.crosses, point, legend, &tex) {
        let sums = match &b {
            Block::Math(m) => sums_where(m, &r.abbreviations, &mut defined),
            _ => None,
        };
        blocks.push(b);
        blocks.extend(sums);
    }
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
        let body = lines.join(" \\\\ ");
        blocks.push(Block::Math(format!(
            "\\begin{{aligned}} {body} \\end{{aligned}}"
        )));
        blocks.extend(sums_where(&body, &r.abbreviations, &mut defined));
    } else {
        let jt = bmatrix(&j.compact.map(tex).to_rows());
        blocks.push(Block::Math(format!("J = {jt}")));
        blocks.extend(sums_where(&jt, &r.abbreviations, &mut defined));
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
    match block {
        Some(Ok((rows, b))) => {
            let names: Vec<String> = rows.iter().map(|r| format!("${}$", ROWS[*r])).collect();
            blocks.push(Block::Text(
                Words::new(Msg::JacDetIntro)
                    .with("rows", names.join(", "))
                    .count("n", n),
            ));
            let det_shown = tex(&b.det_compact);
            blocks.push(Block::Math(format!("\\det J = {det_shown}")));
            let (factors, planar) = (&r.singular, r.planar);
            let named = r.named.as_ref().filter(|_| !b.det.is_zero());
            if let Some(n) = named {
                blocks.extend(super::singular::blocks(p, n, &det_shown, &tex));
            } else if b.det.is_zero() {
                blocks.push(Block::Text(Words::new(Msg::JacDetZero)));
            } else if factors.is_empty() {
                blocks.push(Block::Text(Words::new(Msg::JacDetNever)));
            }
            for f in factors.iter().filter(|_| named.is_none()) {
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
        None => {
            blocks.push(Block::Text(
                Words::new(Msg::JacNotSquare)
                    .with_words(
                        "rows",
                        Words::new(Msg::JacLiveRows)
                            .count("n", crate::kinematics::jacobian::live_rows(j).len()),
                    )
                    .with_words("cols", Words::new(Msg::JacColumns).count("n", n)),
            ));
            if let Some(m) = &r.minors {
                blocks.extend(super::singular::minor_blocks(m, &tex));
            }
        }
    }
    steps.push(Step {
        heading: Words::new(Msg::JacSingular),
        blocks,
    });

    // 5. Velocity, statics and the ellipses.
    let (motion_steps, motion_checks) =
        super::velocity_page::steps(p, j, &r.motion, legend, &tex);
    steps.extend(motion_steps);

    // 6. The legend and the verification.
    steps.extend(legend_step(&r.abbreviations));
    Presented {
        steps,
        verification: vec![
        Block::Text(
            Words::new(Msg::JacVerifiedExact)
                .with("entries", entries.to_string())
                .with("terms", terms.to_string())
                .with("linear", (3 * n).to_string()),
        ),
        Block::Text(
            Words::new(Msg::JacVerifiedNumeric)
                .with("samples", SAMPLES.to_string())
                .with(
                    "tolerance",
                    crate::verify::tolerance_tex(crate::verify::FD_TOLERANCE),
                ),
        ),
    ]
    .into_iter()
    .chain(motion_checks)
    .collect(),
    }
}

#[cfg(test)]
mod tests {
    use crate::solution::Block;
    use crate::solution::words::Lang;

    /// Every paragraph of the page of a jacobian file.
    fn paragraphs(links: &str) -> Vec<String> {
        let text = format!("title = \"t\"\nkind = \"jacobian\"\n[robot]\n{links}");
        let p = crate::kinds::parse("t.toml", &text).expect("loads");
        let s = crate::kinds::solve(&p).expect("solves");
        s.steps
            .iter()
            .flat_map(|st| &st.blocks)
            .filter_map(|b| match b {
                Block::Text(w) => Some(w.say(Lang::En)),
                _ => None,
            })
            .collect()
    }

    const LINK: &str = "[[robot.links]]\njoint = \"revolute\"\na = \"L1\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"q1\"\n";

    #[test]
    fn one_joint_is_said_in_the_singular() {
        let ps = paragraphs(LINK);
        assert!(
            ps.iter().any(|p| p.starts_with("The Jacobian maps the rate of the single joint ")
                && p.ends_with("Its column comes from the joint axis.")),
            "{ps:#?}"
        );
        assert!(
            ps.iter().any(|p| p.starts_with(
                "The Jacobian has 3 rows that are not identically zero and 1 column: no square block"
            )),
            "{ps:#?}"
        );
    }

    #[test]
    fn two_joints_are_said_in_the_plural() {
        let ps = paragraphs(&format!("{LINK}{}", LINK.replace("q1", "q2").replace("L1", "L2")));
        assert!(
            ps.iter().any(|p| p.starts_with("The Jacobian maps the 2 joint rates ")),
            "{ps:#?}"
        );
        assert!(
            ps.iter().any(|p| p.starts_with("The rows $v_x$, $v_y$ form a square block of the 2 columns.")),
            "{ps:#?}"
        );
    }

    #[test]
    fn one_live_row_is_said_in_the_singular() {
        let w = crate::solution::words::Words::new(crate::solution::Msg::JacNotSquare)
            .with_words(
                "rows",
                crate::solution::words::Words::new(crate::solution::Msg::JacLiveRows).count("n", 1),
            )
            .with_words(
                "cols",
                crate::solution::words::Words::new(crate::solution::Msg::JacColumns).count("n", 2),
            );
        assert!(
            w.say(Lang::En)
                .starts_with("The Jacobian has 1 row that is not identically zero and 2 columns:")
        );
    }
}
