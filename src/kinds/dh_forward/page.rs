//! The worked solution of a dh-forward problem: the DH table, each A_i, the product, the
//! closed form with its legend, and what was verified.

use crate::kinds::kind::Presented;
use crate::kinds::common::page::{dh_table, ends_step};
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::kinds::dh_forward::input::DhForward;
use crate::kinds::dh_forward::derive::ForwardResult;
use crate::kinds::kind::Derivation;
use crate::kinematics::dh::Convention;
use crate::print::latex::{Notation, latex};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Step, bmatrix, legend_step, sums_where};

/// Entries longer than this (in LaTeX) are listed one by one under the matrix.
const WIDE_ENTRY: usize = 48;

/// The shared form is also written out without names where no entry is longer than this (LaTeX).
const WRITTEN_OUT: usize = 240;

/// The steps of a derived dh-forward problem.
pub(crate) fn present(p: &DhForward, d: &Derivation<ForwardResult>) -> Presented {
    let chain = &p.chain;
    let r = &d.result;
    let (fwd, shown, legend) = (&r.forward, &r.shown, &r.legend);
    let verification = &d.verification;
    let n = chain.links.len();
    let t = fwd.transform();
    let tex = |e: &Expr| latex(e, Notation::Compact, legend);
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
    let rule = dh_rule(chain.convention);
    steps.push(Step {
        heading: Words::new(Msg::DhTable),
        blocks: vec![
            Block::Text(
                intro
                    .count("n", n)
                    .with_words("convention", convention)
                    .with_words(
                        "params",
                        Words::new(match chain.convention {
                            Convention::Standard => Msg::DhParamsStandard,
                            Convention::Modified => Msg::DhParamsModified,
                        }),
                    ),
            ),
            dh_table(chain, &tex),
            crate::kinds::space::chain_block(chain, &p.ends, p.robot.as_deref()),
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

    // 2b. The base and tool frames, when the file gives them.
    if let Some(step) = ends_step(&p.ends, n, &r.world, legend, &mat) {
        steps.push(step);
    }

    // 3. The product and the partial products; a product of one factor is no equation.
    // Each abbreviation of a sum of angles is defined under the first matrix that uses it.
    let mut defined = std::collections::BTreeSet::new();
    if n > 1 {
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
            blocks.extend(pairing_blocks(&r.pairings, i, &tex, &r.abbreviations, &mut defined));
            blocks.extend(by_hand(&fwd.links, shown, i, m, legend));
            let tex = mat(m);
            let sums = sums_where(&tex, &r.abbreviations, &mut defined);
            blocks.push(Block::Math(format!("{{}}^{{0}}T_{{{i}}} = {tex}")));
            blocks.extend(sums);
        }
        steps.push(Step {
            heading: Words::new(Msg::Product),
            blocks,
        });
    }

    // 4. The closed form.
    let names = [
        ["r_{11}", "r_{12}", "r_{13}", "p_x"],
        ["r_{21}", "r_{22}", "r_{23}", "p_y"],
        ["r_{31}", "r_{32}", "r_{33}", "p_z"],
    ];
    // The shared form where names shorten it (its definitions under the matrix), else the plain
    // form. The shared form is of the end-effector transform: ⁰T_n, or with base and tool frames
    // T = base·⁰T_n·tool (then ⁰T_n is shown plain first).
    let world = r.world_transform();
    let target: &Matrix<Expr> = if p.ends.is_empty() { t } else { &world };
    let shared = &r.shared_form;
    let st = &shared.transform;
    let full = shared.full_definitions();
    let canon = crate::kinds::dh_forward::derive::canon_in(fwd);
    // Each printed entry (and definition) read back with the names substituted is proven to be
    // the entry without names (and the definition in full).
    let stex = |i: usize, j: usize| {
        let text = tex(st.get(i, j));
        if !full.is_empty() {
            crate::print::audit::shared_printed("latex", &text, legend, &full, target.get(i, j), &canon);
        }
        text
    };
    let definitions = || {
        let lines: Vec<String> = shared
            .definitions
            .iter()
            .enumerate()
            .map(|(k, (name, value))| {
                let text = tex(value);
                crate::print::audit::shared_printed("latex", &text, legend, &full[..k], &full[k].1, &canon);
                format!("{} &= {}", name.latex(), text)
            })
            .collect();
        format!("\\begin{{aligned}} {} \\end{{aligned}}", lines.join(" \\\\ "))
    };
    let mut blocks = pairing_blocks(&r.pairings, n, &tex, &r.abbreviations, &mut defined);
    let paired = !blocks.is_empty();
    let mut hand = Vec::new();
    if n > 1 && n <= crate::kinds::dh_forward::derive::SHOW_PARTIALS {
        hand = by_hand(&fwd.links, shown, n, t, legend);
    }
    // The sentence before the product says what the page has just shown: the entries worked by
    // hand (a numeric table), the identities the products pair by, or neither (and whether any
    // product pairs at all: a Cartesian arm's never do).
    let intro = match (n > 1, hand.is_empty(), paired) {
        (false, _, _) => Msg::ClosedFormOneLink,
        (true, false, _) => Msg::ClosedFormByHand,
        (true, true, true) => Msg::ClosedFormWithPairings,
        (true, true, false) if r.pairings.iter().all(Vec::is_empty) => Msg::ClosedFormPlain,
        (true, true, false) => Msg::ClosedFormIntro,
    };
    blocks.extend(hand);
    blocks.push(Block::Text(Words::new(intro)));
    // The left side of the shared form's equation.
    let lhs = if p.ends.is_empty() {
        format!("{{}}^{{0}}T_{{{n}}}")
    } else {
        // ⁰T_n plain, then the whole transform.
        if t.entries().any(|e| tex(e).len() > WIDE_ENTRY) {
            blocks.push(Block::Math(format!("{{}}^{{0}}T_{{{n}}} = {}", bmatrix(&name_rows(&names)))));
            blocks.push(Block::Text(Words::new(Msg::ClosedFormEntries)));
            let body = entry_lines(&names, |i, j| tex(t.get(i, j)));
            let sums = sums_where(&body, &r.abbreviations, &mut defined);
            blocks.push(Block::Math(body));
            blocks.extend(sums);
        } else {
            let m = mat(t);
            let sums = sums_where(&m, &r.abbreviations, &mut defined);
            blocks.push(Block::Math(format!("{{}}^{{0}}T_{{{n}}} = {m}")));
            blocks.extend(sums);
        }
        let (lhs, factors) = world_names(p, n);
        blocks.push(Block::Text(Words::new(Msg::EndsWorldIntro).with("lhs", lhs.clone())));
        format!("{lhs} = {factors}")
    };
    let wide = st.entries().any(|e| tex(e).len() > WIDE_ENTRY);
    if wide {
        blocks.push(Block::Math(format!("{lhs} = {}", bmatrix(&name_rows(&names)))));
        blocks.push(Block::Text(Words::new(if full.is_empty() {
            Msg::ClosedFormEntries
        } else {
            Msg::ClosedFormSharedEntries
        })));
        if !full.is_empty() {
            let defs = definitions();
            let sums = sums_where(&defs, &r.abbreviations, &mut defined);
            blocks.push(Block::Math(defs));
            blocks.extend(sums);
        }
        let body = entry_lines(&names, stex);
        let sums = sums_where(&body, &r.abbreviations, &mut defined);
        blocks.push(Block::Math(body));
        blocks.extend(sums);
    } else {
        let rows: Vec<Vec<String>> = (0..st.rows())
            .map(|i| (0..st.cols()).map(|j| stex(i, j)).collect())
            .collect();
        let tex = bmatrix(&rows);
        let sums = sums_where(&tex, &r.abbreviations, &mut defined);
        blocks.push(Block::Math(format!("{lhs} = {tex}")));
        blocks.extend(sums);
        if !full.is_empty() {
            blocks.push(Block::Text(Words::new(Msg::ClosedFormShared)));
            let defs = definitions();
            let sums = sums_where(&defs, &r.abbreviations, &mut defined);
            blocks.push(Block::Math(defs));
            blocks.extend(sums);
        }
    }
    // The shared form written out, entry by entry, to hold against a textbook's: each entry is
    // the plain form whose equality with the shared entry the read-back above proved.
    // Only where each entry is a line a reader can hold against a book's (the six-joint arms);
    // the seven-joint arms' entries run to a page each, and their shared form is the readable one.
    if !full.is_empty() && target.entries().all(|e| tex(e).len() <= WRITTEN_OUT) {
        blocks.push(Block::Text(Words::new(Msg::ClosedFormWrittenOut)));
        let body = entry_lines(&names, |i, j| tex(target.get(i, j)));
        let sums = sums_where(&body, &r.abbreviations, &mut defined);
        blocks.push(Block::Math(body));
        blocks.extend(sums);
    }
    steps.push(Step {
        heading: Words::new(Msg::ClosedForm),
        blocks,
    });

    // 5. The legend.
    steps.extend(legend_step(&r.abbreviations));

    // 6. The verification.
    let mut checks = Vec::new();
    if !p.ends.is_empty() {
        checks.push(Block::Text(
            Words::new(Msg::EndsVerified).with("lhs", world_names(p, n).0),
        ));
    }
    let names_checked = (!shared.definitions.is_empty()).then(|| {
        let list: Vec<String> = shared
            .definitions
            .iter()
            .map(|(n, _)| n.latex())
            .collect();
        // u₁, u₂, u₃, or u₁, …, u₈ for more.
        let names = match list.as_slice() {
            [first, .., last] if list.len() > 3 => format!("${first}, \\dots, {last}$"),
            _ => format!("${}$", list.join(", ")),
        };
        Block::Text(Words::new(Msg::VerifiedShared).with("names", names))
    });
    Presented {
        steps,
        verification: vec![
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
                .with(
                    "tolerance",
                    crate::verify::tolerance_tex(verification.tolerance),
                ),
        ),
    ]
    .into_iter()
    .chain(checks)
    .chain(names_checked)
    .collect(),
    }
}

/// The sum-of-angles identities the product ⁰T_i = ⁰T_{i−1}·A_i pairs its products by, one a
/// line, each sum defined where first used; nothing when it pairs none (or i < 2).
fn pairing_blocks(
    pairings: &[Vec<(Expr, Expr)>],
    i: usize,
    tex: &dyn Fn(&Expr) -> String,
    abbreviations: &[crate::print::latex::LegendEntry],
    defined: &mut std::collections::BTreeSet<String>,
) -> Vec<Block> {
    let Some(step) = i.checked_sub(2).and_then(|k| pairings.get(k)).filter(|s| !s.is_empty())
    else {
        return Vec::new();
    };
    let lines: Vec<String> = step
        .iter()
        .map(|(left, right)| format!("{} &= {}", tex(left), tex(right)))
        .collect();
    let body = format!("\\begin{{aligned}} {} \\end{{aligned}}", lines.join(" \\\\ "));
    let mut out = vec![
        Block::Text(
            Words::new(Msg::PairingIdentities)
                .with("j", (i - 1).to_string())
                .with("i", i.to_string()),
        ),
    ];
    let sums = sums_where(&body, abbreviations, defined);
    out.push(Block::Math(body));
    out.extend(sums);
    out
}

/// The product ⁰T_i = ⁰T_{i−1}·A_i by hand where every link matrix is numbers: each entry of
/// the upper three rows a row times a column, every side read back and proven equal to the
/// entry of `want`, the verified ⁰T_i. Nothing for a table with symbols (or a product whose
/// expansion passes the budgets).
fn by_hand(
    links: &[Matrix<Expr>],
    shown: &[Matrix<Expr>],
    i: usize,
    want: &Matrix<Expr>,
    lg: &crate::print::latex::Legend,
) -> Vec<Block> {
    if !links.iter().all(|m| crate::kinds::hand::numeric(m.entries())) {
        return Vec::new();
    }
    let (left, right) = (if i == 2 { &links[0] } else { &shown[i - 3] }, &links[i - 1]);
    let print = |e: &Expr| latex(e, Notation::Compact, lg);
    let mut lines = Vec::new();
    for r in 0..3 {
        for c in 0..4 {
            let row: Vec<Expr> = (0..4).map(|k| left.get(r, k).clone()).collect();
            let col: Vec<Expr> = (0..4).map(|k| right.get(k, c).clone()).collect();
            // Written a_ik(b_kj): the column's entries are the bracketed ones.
            let Some(rc) = crate::kinds::hand::row_by_column_in(&col, &row, want.get(r, c), lg, &print)
            else {
                return Vec::new();
            };
            lines.push(format!("t_{{{}{}}} &= {}", r + 1, c + 1, rc.line()));
        }
    }
    vec![
        Block::Text(
            Words::new(Msg::DhHandProduct)
                .with("j", (i - 1).to_string())
                .with("i", i.to_string()),
        ),
        Block::Math(format!("\\begin{{aligned}} {} \\end{{aligned}}", lines.join(" \\\\ "))),
    ]
}

/// The sentence and the matrix A_i of a convention's link transform.
pub(crate) fn dh_rule(convention: Convention) -> (Msg, &'static str) {
    match convention {
        Convention::Standard => (
            Msg::DhStandardRule,
            "\\begin{bmatrix} c_{\\theta} & -s_{\\theta} c_{\\alpha} & s_{\\theta} s_{\\alpha} & a c_{\\theta} \\\\ s_{\\theta} & c_{\\theta} c_{\\alpha} & -c_{\\theta} s_{\\alpha} & a s_{\\theta} \\\\ 0 & s_{\\alpha} & c_{\\alpha} & d \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        ),
        Convention::Modified => (
            Msg::DhModifiedRule,
            "\\begin{bmatrix} c_{\\theta} & -s_{\\theta} & 0 & a \\\\ s_{\\theta} c_{\\alpha} & c_{\\theta} c_{\\alpha} & -s_{\\alpha} & -s_{\\alpha} d \\\\ s_{\\theta} s_{\\alpha} & c_{\\theta} s_{\\alpha} & c_{\\alpha} & c_{\\alpha} d \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        ),
    }
}

/// The upper entries one a line, `r_{11} &= …`, as an aligned block.
fn entry_lines(names: &[[&str; 4]; 3], entry: impl Fn(usize, usize) -> String) -> String {
    let mut lines = Vec::new();
    for (i, row) in names.iter().enumerate() {
        for (j, name) in row.iter().enumerate() {
            lines.push(format!("{name} &= {}", entry(i, j)));
        }
    }
    format!("\\begin{{aligned}} {} \\end{{aligned}}", lines.join(" \\\\ "))
}

/// The entries' names as the rows of a matrix, with the last row 0 0 0 1.
fn name_rows(names: &[[&str; 4]; 3]) -> Vec<Vec<String>> {
    let mut rows: Vec<Vec<String>> = names
        .iter()
        .map(|r| r.iter().map(|s| s.to_string()).collect())
        .collect();
    rows.push(vec!["0".into(), "0".into(), "0".into(), "1".into()]);
    rows
}

/// The name of the whole transform and its factors: ${}^{W}T_{t} = {}^{W}T_{0}\,{}^{0}T_{n}\,{}^{n}T_{t}$
/// (W without a base frame is 0, t without a tool frame is n).
pub(crate) fn world_names(p: &DhForward, n: usize) -> (String, String) {
    let (from, to) = (
        if p.ends.base.is_some() { "W" } else { "0" },
        if p.ends.tool.is_some() { "t".to_string() } else { n.to_string() },
    );
    let mut factors = Vec::new();
    if p.ends.base.is_some() {
        factors.push("{}^{W}T_{0}".to_string());
    }
    factors.push(format!("{{}}^{{0}}T_{{{n}}}"));
    if p.ends.tool.is_some() {
        factors.push(format!("{{}}^{{{n}}}T_{{t}}"));
    }
    (format!("{{}}^{{{from}}}T_{{{to}}}"), factors.join("\\,"))
}

#[cfg(test)]
mod tests {
    use crate::solution::words::{Lang, Msg, Words};

    #[test]
    fn the_table_counts_its_links() {
        let say = |n| {
            Words::new(Msg::DhTableIntro)
                .with("robot", "SCARA")
                .with("convention", "standard")
                .count("n", n)
                .say(Lang::En)
        };
        // One link is not "1 link" of a robot: the chain is that link.
        assert!(say(1).starts_with("The chain is a single link, given by its "), "{}", say(1));
        assert!(say(1).contains("of the row is"));
        assert!(say(2).starts_with("The SCARA has 2 links, given by their "), "{}", say(2));
        assert!(say(2).contains("of each row is"));
        let unnamed = Words::new(Msg::DhTableIntro)
            .with_words("robot", Words::new(Msg::RobotUnnamed))
            .with("convention", "standard")
            .count("n", 3)
            .say(Lang::En);
        assert!(unnamed.starts_with("The robot has 3 links"), "{unnamed}");
    }
}
