//! Each revolute column's cross product worked as a student works it: the axis z_{i−1}, the
//! offset p_n − o_{i−1} of the end from the axis, and z × (p_n − o) component by component
//! (the determinant's expansion, z_y d_z − z_z d_y, …), each vector proven: the offset and the
//! product expand back to the canonical forms computed here, and the product times the joint's
//! rate is exactly the verified column (which central differences confirm numerically).

use crate::algebra::compact::compact_mapped;
use crate::algebra::expr::Expr;
use crate::algebra::poly::Poly;
use crate::kinematics::dh::{Joint, World};
use crate::kinematics::jacobian::{Axis, Jacobian};
use crate::print::latex::Legend;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, SolveError, bmatrix};
use crate::verify::VerifyError;

/// One revolute column's cross product, in textbook form.
#[derive(Clone, Debug)]
pub(crate) struct Cross {
    /// The joint's column (from 0) and the frame its axis is of.
    pub(crate) column: usize,
    pub(crate) frame: usize,
    /// z, p − o and z × (p − o).
    pub(crate) z: [Expr; 3],
    pub(crate) offset: [Expr; 3],
    pub(crate) product: [Expr; 3],
}

/// The most pairs of terms one component of a cross product may multiply out for the cross
/// products to be worked on the page. A worked product is a student's step: the bundled arms
/// and fixtures need at most 208 pairs, while random six-link chains with radian offsets need
/// thousands (their steps cost over ten times the chain's forward kinematics, for components
/// a page long) and a five-link chain with every twist and offset in radians over 800,000
/// (most of a minute). Beyond the bound the page says so, and the columns stand as derived
/// and verified.
pub(crate) const WORKED_PAIRS: usize = 2_000;

/// The revolute columns' cross products: worked, or not worked because one component would
/// multiply out more than [`WORKED_PAIRS`] pairs of terms (the most it would).
#[derive(Clone, Debug)]
pub(crate) enum Crosses {
    Worked(Vec<Cross>),
    TooLong { pairs: usize },
}

/// The pairs of terms the components of z × d multiply out, the largest of the three.
fn pairs(z: &[Poly; 3], d: &[Poly; 3]) -> usize {
    (0..3)
        .map(|k| {
            let (a, b) = ((k + 1) % 3, (k + 2) % 3);
            z[a].len() * d[b].len() + z[b].len() * d[a].len()
        })
        .max()
        .unwrap_or(0)
}

/// The cross products of the revolute columns of `j`, for the point of `world`, proven; not
/// worked where one would pass [`WORKED_PAIRS`].
pub(crate) fn derive(j: &Jacobian, world: &World) -> Result<Crosses, SolveError> {
    // Each revolute column (its index and axis) with the offset d = p − o of the point.
    let columns: Vec<(usize, &Axis, [Poly; 3])> = (j.axes.iter().enumerate())
        .filter(|(_, a)| a.joint != Joint::Prismatic)
        .map(|(c, a)| (c, a, [0, 1, 2].map(|k| world.canonical_basis.get(k, 3).sub(&a.origin[k]))))
        .collect();
    let most = columns.iter().map(|(_, a, d)| pairs(&a.z, d)).max().unwrap_or(0);
    if most > WORKED_PAIRS {
        return Ok(Crosses::TooLong { pairs: most });
    }
    worked(j, &columns).map(Crosses::Worked)
}

/// The cross products of the revolute `columns` of `j` (each with its offset), proven.
fn worked(j: &Jacobian, columns: &[(usize, &Axis, [Poly; 3])]) -> Result<Vec<Cross>, SolveError> {
    let basis = &j.basis;
    let compact = |p: &Poly| compact_mapped(p, &|f| basis.joint_form_of(f));
    let back = |e: &Expr, p: &Poly, col: usize| -> Result<(), SolveError> {
        let e = basis.to_basis(e).expand().map_err(|e| SolveError::Verify(VerifyError::TooLarge(e)))?;
        if &e != p {
            return Err(SolveError::Verify(VerifyError::Exact { row: 1, col }));
        }
        Ok(())
    };
    let mut out = Vec::new();
    for &(c, a, ref d) in columns {
        let z = &a.z;
        let times = |x: &Poly, y: &Poly| x.mul(y).map_err(|e| SolveError::Verify(VerifyError::TooLarge(e)));
        let v = [
            times(&z[1], &d[2])?.sub(&times(&z[2], &d[1])?),
            times(&z[2], &d[0])?.sub(&times(&z[0], &d[2])?),
            times(&z[0], &d[1])?.sub(&times(&z[1], &d[0])?),
        ];
        // The column is the rate times the cross product, exactly.
        for (k, vk) in v.iter().enumerate() {
            if &times(vk, &a.rate)? != j.canonical.get(k, c) {
                return Err(SolveError::Verify(VerifyError::Exact { row: k + 1, col: c + 1 }));
            }
        }
        let cross = Cross {
            column: c,
            frame: a.frame,
            z: [0, 1, 2].map(|k| compact(&z[k])),
            offset: [0, 1, 2].map(|k| compact(&d[k])),
            product: [0, 1, 2].map(|k| compact(&v[k])),
        };
        for k in 0..3 {
            back(&cross.offset[k], &d[k], c + 1)?;
            back(&cross.product[k], &v[k], c + 1)?;
        }
        out.push(cross);
    }
    Ok(out)
}

/// The expressions the cross products print (for the page's legend).
pub(crate) fn shown(crosses: &Crosses) -> Vec<Expr> {
    let Crosses::Worked(crosses) = crosses else {
        return Vec::new();
    };
    crosses
        .iter()
        .flat_map(|c| c.offset.iter().chain(&c.product).cloned())
        .collect()
}

/// A factor in parentheses, as a student writes a product of two entries.
fn bracketed(t: &str) -> String {
    if t.contains(' ') || t.contains("\\frac") || t.contains("\\sqrt") {
        format!("\\left({t}\\right)")
    } else {
        format!("({t})")
    }
}

/// The page's blocks: the component rule once, then for each revolute joint the offset and
/// the cross product, each component written out as the expansion and then its value (every
/// side read back and proven equal to the component).
pub(crate) fn blocks(crosses: &Crosses, point: &str, legend: &Legend, tex: &dyn Fn(&Expr) -> String) -> Vec<Block> {
    let crosses = match crosses {
        Crosses::Worked(c) => c,
        Crosses::TooLong { pairs } => {
            return vec![Block::Text(
                Words::new(Msg::JacCrossTooLong)
                    .with("pairs", pairs.to_string())
                    .with("limit", WORKED_PAIRS.to_string()),
            )];
        }
    };
    if crosses.is_empty() {
        return Vec::new();
    }
    let mut out = vec![
        Block::Text(Words::new(Msg::JacCrossIntro).with("point", point.to_string())),
        Block::Math(
            "z \\times d = \\begin{bmatrix}\nz_y d_z - z_z d_y \\\\\nz_z d_x - z_x d_z \\\\\nz_x d_y - z_y d_x\n\\end{bmatrix}"
                .into(),
        ),
    ];
    for c in crosses {
        let f = c.frame;
        out.push(Block::Text(
            Words::new(Msg::JacCrossJoint)
                .with("i", (c.column + 1).to_string())
                .with("f", f.to_string()),
        ));
        let d = bmatrix(&c.offset.iter().map(|e| vec![tex(e)]).collect::<Vec<_>>());
        out.push(Block::Math(format!("d = {point} - o_{{{f}}} = {d}")));
        let (z, dt): (Vec<String>, Vec<String>) =
            (c.z.iter().map(|e| bracketed(&tex(e))).collect(), c.offset.iter().map(|e| bracketed(&tex(e))).collect());
        let names = ["x", "y", "z"];
        let mut lines = Vec::new();
        for (k, name) in names.iter().enumerate() {
            let (a, b) = ((k + 1) % 3, (k + 2) % 3);
            let written = format!("{}{} - {}{}", z[a], dt[b], z[b], dt[a]);
            let value = tex(&c.product[k]);
            crate::print::audit::latex_printed(&c.product[k], &written, legend);
            lines.push(format!(
                "(z_{{{f}}} \\times d)_{name} &= {written} = {value}"
            ));
        }
        out.push(Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )));
    }
    out
}
