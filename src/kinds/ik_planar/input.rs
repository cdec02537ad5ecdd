//! The input of an ik-planar problem: its strict keys and how it is loaded.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::problem::diag::{Diagnostic, Source};
use crate::kinds::common::values::*;
use crate::problem::{angle_field, value_field};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    arm: Arm,
    target: Spanned<Target>,
    values: Option<BTreeMap<String, Spanned<String>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Arm {
    links: Spanned<Vec<Spanned<String>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Target {
    x: Spanned<String>,
    y: Spanned<String>,
    phi: Option<Spanned<String>>,
}

/// A loaded ik-planar problem.
#[derive(Clone, Debug)]
pub struct IkPlanar {
    /// The link lengths as written.
    pub(crate) lengths: Vec<Expr>,
    pub(crate) x: Expr,
    pub(crate) y: Expr,
    /// The end orientation (three links only), a constant angle.
    pub(crate) phi: Option<AngleForm>,
    pub(crate) values: Values,
}

/// The names of the joint angles of an arm of `n` links.
pub(crate) fn joint_names(n: usize) -> Vec<Symbol> {
    (1..=n).map(|i| Symbol::new(&format!("theta{i}"))).collect()
}

pub(crate) fn load(f: Input, src: &Source) -> Result<IkPlanar, Diagnostic> {
    let (values, spans) = read_values(src, &f.values)?;
    let rows = f.arm.links.get_ref();
    if rows.len() < 2 || rows.len() > 3 {
        let said = match rows.len() {
            1 => "one link".to_string(),
            k => format!("{k} links"),
        };
        return Err(src
            .error(
                f.arm.links.span(),
                format!("the arm has {said}; ik-planar solves two or three"),
            )
            .field("arm.links")
            .expected("two or three lengths: [\"L1\", \"L2\"] or [\"L1\", \"L2\", \"L3\"]")
            .hint(if rows.len() > 3 {
                "for longer chains use the numeric inverse kinematics of a dh chain"
            } else {
                "a single link reaches only a circle: add the second link's length"
            }));
    }
    let joints = joint_names(rows.len());
    let mut lengths = Vec::with_capacity(rows.len());
    let mut used: Vec<Symbol> = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let field = format!("arm.links[{}]", i + 1);
        let e = value_field(src, row, &field)?;
        if let Some(j) = e.symbols().into_iter().find(|s| joints.contains(s)) {
            return Err(src
                .error(row.span(), format!("`{j}` names a joint angle of this arm"))
                .field(field)
                .expected("a length: a number or a symbol such as \"L1\"")
                .hint("the joint angles are theta1, theta2, theta3; call the lengths L1, L2, L3"));
        }
        require_values(src, &e, row, &field, &values)?;
        require_positive(src, &e, row, &field, &values, &spans)?;
        used.extend(e.symbols());
        lengths.push(e);
    }
    let t = f.target.get_ref();
    let x = value_field(src, &t.x, "target.x")?;
    let y = value_field(src, &t.y, "target.y")?;
    require_values(src, &x, &t.x, "target.x", &values)?;
    require_values(src, &y, &t.y, "target.y", &values)?;
    used.extend(x.symbols());
    used.extend(y.symbols());
    let phi = match (&t.phi, rows.len()) {
        (Some(p), 2) => {
            return Err(src
                .error(
                    p.span(),
                    "an end orientation `phi` is given for a two-link arm",
                )
                .field("target.phi")
                .expected("no phi for two links: the position fixes both angles")
                .hint("remove phi, or add a third link to choose the orientation"));
        }
        (None, _) if rows.len() == 3 => {
            return Err(src
                .error(
                    f.target.span(),
                    "a three-link arm needs the end orientation `phi`",
                )
                .field("target.phi")
                .expected("an angle such as phi = \"30deg\"")
                .hint("with three links the position alone leaves one angle free: add phi"));
        }
        (Some(p), _) => {
            let a = angle_field(src, p, "target.phi")?;
            if !a.is_constant() {
                return Err(src
                    .error(p.span(), "phi must be a constant angle")
                    .field("target.phi")
                    .expected("an angle such as \"30deg\", \"pi/6\" or \"0.5rad\""));
            }
            Some(a)
        }
        (None, _) => None,
    };
    used.sort();
    used.dedup();
    refuse_unused(src, &spans, &used)?;
    Ok(IkPlanar {
        lengths,
        x,
        y,
        phi,
        values,
    })
}
