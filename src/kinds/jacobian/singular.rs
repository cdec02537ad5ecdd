//! The singular configurations of a jacobian page: the determinant's named factors
//! ([`crate::kinematics::singular`]), their product proven equal to the determinant, each
//! factor's meaning, where it vanishes and the arm drawn there; for a Jacobian with no square
//! block, its maximal minors.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::factor::factor;
use crate::algebra::poly::Poly;
use crate::kinds::jacobian::problem::Jacobian;
use crate::kinematics::dh::Joint;
use crate::kinematics::singular::{Role, Singularities, Split, joints_of, maximal_minors};
use crate::print::sympy::sympy;
use crate::solution::figure::Figure;
use crate::solution::words::{Lang, Msg, Words};
use crate::solution::{Block, SolveError};

/// At most this many maximal minors are listed on a page.
const MAX_MINORS: usize = 20;

/// One factor of the determinant in the JSON: the factor (with its power) and what it means.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct SingularJson {
    pub(crate) factor: String,
    pub(crate) meaning: String,
    /// Where it vanishes, in words (none for a constant).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) vanishes: Option<String>,
}

/// The named factors of a square block's determinant.
#[derive(Clone, Debug)]
pub(crate) struct Named {
    pub(crate) sing: Singularities,
    /// Each factor compacted, raised to its power, in the order of `sing.factors`.
    pub(crate) factors: Vec<Expr>,
    /// The constant times the factors: the factored determinant the page prints.
    pub(crate) product: Expr,
    /// The split's parts, compacted.
    pub(crate) parts: Vec<(&'static str, Expr)>,
    pub(crate) json: Vec<SingularJson>,
}

/// A maximal minor of a Jacobian with no square block.
#[derive(Clone, Debug)]
pub(crate) struct Minor {
    pub(crate) rows: Vec<usize>,
    pub(crate) cols: Vec<usize>,
    /// Factored and compacted.
    pub(crate) expr: Expr,
}

/// The rank conditions of a Jacobian with no square block.
#[derive(Clone, Debug)]
pub(crate) struct Minors {
    pub(crate) count: usize,
    /// Listed when there are at most [`MAX_MINORS`].
    pub(crate) minors: Vec<Minor>,
    /// Factors that depend on the joints and divide every minor.
    pub(crate) common: Vec<Expr>,
}

fn power(f: Expr, e: u32) -> Expr {
    if e == 1 { f } else { Expr::Pow(Box::new(f), e as i32) }
}

/// The name of a factor's role, in words.
fn role_name(p: &Jacobian, role: &Role, joint: Option<usize>) -> Words {
    let q = |k: usize| (k + 1).to_string();
    match role {
        Role::Length => Words::new(Msg::SingNameLength),
        Role::Wrist { a, b } => Words::new(Msg::SingNameWrist)
            .with("a", a.to_string())
            .with("b", b.to_string()),
        Role::Shoulder => Words::new(Msg::SingNameShoulder),
        Role::Elbow => Words::new(Msg::SingNameElbow),
        Role::Aligned { prev, joint } => Words::new(Msg::SingNameAligned)
            .with("prev", prev.to_string())
            .with("joint", joint.to_string()),
        Role::Parallel { a, b } => Words::new(if *b == p.chain.variables().len() && *b >= 6 {
            Msg::SingNameWristParallel
        } else {
            Msg::SingNameParallel
        })
        .with("a", a.to_string())
        .with("b", b.to_string()),
        Role::Sin => Words::new(Msg::SingNameSin),
        Role::Cos => Words::new(Msg::SingNameCos),
        Role::Prismatic => {
            Words::new(Msg::SingNamePrismatic).with("joint", joint.map(q).unwrap_or_default())
        }
        Role::Other => {
            let _ = p;
            Words::new(Msg::SingNameOther)
        }
    }
}

/// The joint variables' names, for the plain words of the JSON.
fn var_names(p: &Jacobian) -> Vec<String> {
    p.chain
        .variables()
        .iter()
        .map(|v| v.name().to_string())
        .collect()
}

/// Names the factors of the determinant `det` of the block `rows`, and proves their product
/// (constant included) equal to it, as polynomials and as the printed expression.
pub(crate) fn name(
    p: &Jacobian,
    j: &crate::kinematics::jacobian::Jacobian,
    rows: &[usize],
    det: &Poly,
) -> Result<Named, SolveError> {
    let scale = crate::kinds::space::length_scale(&p.chain);
    let sing = crate::kinematics::singular::singularities(j, rows, det, scale)
        .map_err(SolveError::Determinant)?;
    let factors: Vec<Expr> = sing
        .factors
        .iter()
        .map(|f| power(compact(&f.poly), f.power))
        .collect();
    let mut all = vec![Expr::Num(sing.constant.clone())];
    all.extend(factors.iter().cloned());
    let product = Expr::mul(all);
    // The proof: the printed product expands to the determinant exactly.
    if sing.product().map_err(SolveError::Determinant)? != *det
        || product.expand().map_err(SolveError::Determinant)? != *det
    {
        return Err(SolveError::DeterminantMismatch);
    }
    let parts = sing
        .parts
        .iter()
        .map(|(k, p)| (*k, compact(p)))
        .collect();
    let names = var_names(p);
    let vars = p.chain.variables();
    let mut json = Vec::new();
    if !sing.constant.is_one() {
        json.push(SingularJson {
            factor: sympy(&Expr::Num(sing.constant.clone())),
            meaning: Words::new(Msg::SingNameConstant).say(Lang::En),
            vanishes: None,
        });
    }
    for (f, e) in sing.factors.iter().zip(&factors) {
        let q = f.joint.map(|k| names[k].clone()).unwrap_or_default();
        let vanishes = match f.role {
            Role::Length => None,
            Role::Wrist { .. } | Role::Aligned { .. } | Role::Parallel { .. } | Role::Sin => {
                Some(Words::new(Msg::SingSetSin).with("q", q))
            }
            Role::Cos => Some(Words::new(Msg::SingSetCos).with("q", q)),
            Role::Prismatic => Some(Words::new(Msg::SingSetZero).with("q", q)),
            _ => Some(Words::new(Msg::SingSetOther).with(
                "joints",
                joints_of(&f.poly, &vars)
                    .iter()
                    .map(|&k| names[k].clone())
                    .collect::<Vec<_>>()
                    .join(", "),
            )),
        };
        json.push(SingularJson {
            factor: sympy(e),
            meaning: role_name(p, &f.role, f.joint).say(Lang::En),
            vanishes: vanishes.map(|w| w.say(Lang::En)),
        });
    }
    Ok(Named {
        sing,
        factors,
        product,
        parts,
        json,
    })
}

/// The maximal minors of a Jacobian with no square block, factored, with their common
/// factors; `None` when a minor is too large.
pub(crate) fn minors(p: &Jacobian, j: &crate::kinematics::jacobian::Jacobian) -> Option<Minors> {
    let live = crate::kinematics::jacobian::live_rows(j);
    let all = maximal_minors(j, &live).ok()?;
    let count = all.len();
    let vars = p.chain.variables();
    let mut common: Option<Vec<Poly>> = None;
    let mut minors = Vec::new();
    for (rows, cols, d) in &all {
        let f = factor(d);
        if f.product().ok()? != *d {
            return None;
        }
        let here: Vec<Poly> = f
            .factors
            .iter()
            .filter(|(g, _)| !joints_of(g, &vars).is_empty())
            .map(|(g, _)| g.clone())
            .collect();
        common = Some(match common {
            None => here,
            Some(c) => c.into_iter().filter(|g| here.contains(g)).collect(),
        });
        if count <= MAX_MINORS {
            let mut fs = vec![Expr::Num(f.constant.clone())];
            fs.extend(f.factors.iter().map(|(g, e)| power(compact(g), *e)));
            let expr = Expr::mul(fs);
            if expr.expand().ok()? != *d {
                return None;
            }
            minors.push(Minor {
                rows: rows.clone(),
                cols: cols.clone(),
                expr,
            });
        }
    }
    Some(Minors {
        count,
        minors,
        common: common.unwrap_or_default().iter().map(compact).collect(),
    })
}

/// Every expression the singularity blocks print, for the page's legend.
pub(crate) fn shown(named: Option<&Named>, minors: Option<&Minors>) -> Vec<Expr> {
    let mut out = Vec::new();
    if let Some(n) = named {
        out.push(n.product.clone());
        out.extend(n.factors.iter().cloned());
        out.extend(n.parts.iter().map(|(_, e)| e.clone()));
    }
    if let Some(m) = minors {
        out.extend(m.minors.iter().map(|m| m.expr.clone()));
        out.extend(m.common.iter().cloned());
    }
    out
}

/// The blocks of the singular configurations of a square block.
/// `shown`: the determinant as the page printed it just before; a factored form that prints
/// the same is not printed again.
pub(crate) fn blocks(
    p: &Jacobian,
    n: &Named,
    shown: &str,
    tex: &dyn Fn(&Expr) -> String,
) -> Vec<Block> {
    let vars = p.chain.variables();
    let joint_count = n.sing.factors.iter().filter(|f| f.role != Role::Length).count();
    let product = tex(&n.product);
    let mut out = if product == shown {
        vec![Block::Text(
            Words::new(Msg::SingFactoredAlready).count("n", joint_count),
        )]
    } else {
        vec![
            Block::Text(Words::new(Msg::SingFactored).count("n", joint_count)),
            Block::Math(format!("\\det J = {product}")),
        ]
    };
    let part = |k: &str| n.parts.iter().find(|(name, _)| *name == k).map(|(_, e)| tex(e));
    if n.sing.split != Split::None {
        out.push(Block::Text(Words::new(Msg::SingSplitWrist)));
        if let (Some(a), Some(b)) = (part("j11"), part("j22")) {
            out.push(Block::Math(format!(
                "\\det J_{{11}} = {a}, \\qquad \\det J_{{22}} = {b}"
            )));
        }
    }
    if n.sing.split == Split::ShoulderElbowWrist {
        out.push(Block::Text(Words::new(Msg::SingSplitArm)));
        if let (Some(a), Some(b)) = (part("shoulder"), part("elbow")) {
            out.push(Block::Math(format!(
                "z_{{(2)}} \\cdot (z_{{(1)}} \\times (w - o_{{(1)}})) = {a}, \\qquad \\pm z_{{(2)}} \\cdot ((w - o_{{(2)}}) \\times (w - o_{{(3)}})) = {b}"
            )));
        }
    }
    let mut drawn = 0;
    for (f, e) in n.sing.factors.iter().zip(&n.factors) {
        let ft = tex(&compact(&f.poly));
        let q = f.joint.map(|k| vars[k].latex()).unwrap_or_default();
        let joint = f.joint.map(|k| (k + 1).to_string()).unwrap_or_default();
        let w = match &f.role {
            Role::Length => Words::new(Msg::SingLength).with("f", tex(e)),
            Role::Wrist { a, b } => Words::new(Msg::SingWrist)
                .with("a", a.to_string())
                .with("b", b.to_string()),
            Role::Shoulder => Words::new(Msg::SingShoulder),
            Role::Elbow => Words::new(Msg::SingElbow),
            Role::Aligned { prev, joint } => Words::new(Msg::SingAligned)
                .with("prev", prev.to_string())
                .with("joint", joint.to_string()),
            Role::Parallel { a, b } => Words::new(Msg::SingParallel)
                .with("a", a.to_string())
                .with("b", b.to_string()),
            Role::Sin => Words::new(Msg::SingSin),
            Role::Cos => Words::new(Msg::SingCos),
            Role::Prismatic => Words::new(Msg::SingPrismatic).with("joint", joint),
            Role::Other => Words::new(Msg::SingOther).with(
                "joints",
                joints_of(&f.poly, &vars)
                    .iter()
                    .map(|&k| format!("${}$", vars[k].latex()))
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
        };
        out.push(Block::Text(w.with("f", ft.clone()).with("q", q)));
        if f.role == Role::Other {
            out.push(Block::Math(format!("{ft} = 0")));
        }
        if f.role == Role::Length {
            continue;
        }
        match &f.config {
            Some(q) => {
                drawn += 1;
                out.push(figure(p, &f.role, f.joint, q, drawn));
            }
            None => out.push(Block::Text(Words::new(Msg::SingFigureNone))),
        }
    }
    out
}

/// The arm drawn at joint values where a factor vanishes.
fn figure(p: &Jacobian, role: &Role, joint: Option<usize>, q: &[f64], k: usize) -> Block {
    let vars = p.chain.variables();
    let at: BTreeMap<String, f64> = vars
        .iter()
        .zip(q)
        .map(|(v, x)| (v.name().to_string(), *x))
        .collect();
    let drawn = crate::kinds::space::chain_at(&p.chain, &p.ends, &at);
    let mut fig = drawn.figure;
    fig.title = p.robot.clone().unwrap_or_default();
    let prismatic: Vec<bool> = p
        .chain
        .links
        .iter()
        .filter(|l| l.variable.is_some())
        .map(|l| l.joint == Joint::Prismatic)
        .collect();
    let values: Vec<String> = vars
        .iter()
        .zip(q)
        .zip(&prismatic)
        .map(|((v, x), pr)| {
            let label = crate::kinds::space::symbol_label(v.name()).plain();
            if *pr {
                format!("{label} = {}", crate::kinds::space::number(*x))
            } else {
                format!("{label} = {}°", crate::kinds::space::number(x.to_degrees()))
            }
        })
        .collect();
    let mut values = values.join(", ");
    if drawn.stand_in {
        values = format!("{values}; {}", drawn.text);
    }
    let robot = match &p.robot {
        Some(r) => r.clone(),
        None => Words::new(Msg::RobotUnnamed).say(Lang::En),
    };
    Block::Figure {
        name: format!("singular-{k}"),
        figure: Figure::Space(fig),
        alt: Words::new(Msg::SingFigureAlt)
            .with("robot", robot)
            .with_words("name", role_name(p, role, joint))
            .with("values", values),
    }
}

/// The blocks of the rank conditions of a Jacobian with no square block.
pub(crate) fn minor_blocks(m: &Minors, tex: &dyn Fn(&Expr) -> String) -> Vec<Block> {
    const ROWS: [&str; 6] = ["v_x", "v_y", "v_z", "\\omega_x", "\\omega_y", "\\omega_z"];
    let mut out = Vec::new();
    if m.minors.is_empty() {
        out.push(Block::Text(
            Words::new(Msg::SingMinorsMany).count("n", m.count),
        ));
    } else {
        out.push(Block::Text(Words::new(Msg::SingMinors).count("n", m.count)));
        let lines: Vec<String> = m
            .minors
            .iter()
            .map(|x| {
                let rows: Vec<&str> = x.rows.iter().map(|&r| ROWS[r]).collect();
                let cols: Vec<String> = x.cols.iter().map(|c| (c + 1).to_string()).collect();
                format!(
                    "M_{{{};\\,{}}} &= {}",
                    rows.join(","),
                    cols.join(","),
                    tex(&x.expr)
                )
            })
            .collect();
        out.push(Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )));
    }
    for c in &m.common {
        out.push(Block::Text(Words::new(Msg::SingCommon).with("f", tex(c))));
    }
    out
}
