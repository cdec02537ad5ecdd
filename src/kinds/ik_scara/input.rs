//! The input of an ik-scara problem: its strict keys and how it is loaded.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::problem::diag::{Diagnostic, Source};
use crate::kinds::common::values::{
    Values, read_values, refuse_unused, require_positive, require_values,
};
use crate::problem::{angle_field, value_field};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    arm: Arm,
    target: Target,
    values: Option<BTreeMap<String, Spanned<String>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct Arm {
    L11: Spanned<String>,
    L12: Spanned<String>,
    L2: Spanned<String>,
    L4: Spanned<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Target {
    x: Spanned<String>,
    y: Spanned<String>,
    z: Spanned<String>,
    phi: Spanned<String>,
}

/// A loaded ik-scara problem.
#[derive(Clone, Debug)]
pub struct IkScara {
    /// L11, L12, L2, L4 as written.
    pub(crate) lengths: [Expr; 4],
    pub(crate) x: Expr,
    pub(crate) y: Expr,
    pub(crate) z: Expr,
    pub(crate) phi: AngleForm,
    pub(crate) values: Values,
}

/// The joint variables of the notes' SCARA.
pub(crate) const JOINTS: [&str; 4] = ["theta1", "theta2", "d3", "theta4"];

pub(crate) fn load(f: Input, src: &Source) -> Result<IkScara, Diagnostic> {
    let (values, spans) = read_values(src, &f.values)?;
    let joints: Vec<Symbol> = JOINTS.iter().map(|j| Symbol::new(j)).collect();
    let mut used: Vec<Symbol> = Vec::new();
    let mut read =
        |at: &Spanned<String>, field: &str, positive: bool| -> Result<Expr, Diagnostic> {
            let e = value_field(src, at, field)?;
            if let Some(j) = e.symbols().into_iter().find(|s| joints.contains(s)) {
                return Err(src
                    .error(
                        at.span(),
                        format!("`{j}` names a joint variable of the SCARA"),
                    )
                    .field(field)
                    .expected("a number, or a symbol with a value under [values]")
                    .hint("the joint variables are theta1, theta2, d3 and theta4"));
            }
            require_values(src, &e, at, field, &values)?;
            if positive {
                require_positive(src, &e, at, field, &values, &spans)?;
            }
            used.extend(e.symbols());
            Ok(e)
        };
    let a = &f.arm;
    let lengths = [
        read(&a.L11, "arm.L11", true)?,
        read(&a.L12, "arm.L12", false)?,
        read(&a.L2, "arm.L2", true)?,
        read(&a.L4, "arm.L4", false)?,
    ];
    let t = &f.target;
    let x = read(&t.x, "target.x", false)?;
    let y = read(&t.y, "target.y", false)?;
    let z = read(&t.z, "target.z", false)?;
    let phi = angle_field(src, &t.phi, "target.phi")?;
    if !phi.is_constant() {
        return Err(src
            .error(t.phi.span(), "phi must be a constant angle")
            .field("target.phi")
            .expected("an angle such as \"30deg\", \"pi/6\" or \"0.5rad\""));
    }
    used.sort();
    used.dedup();
    refuse_unused(src, &spans, &used)?;
    Ok(IkScara {
        lengths,
        x,
        y,
        z,
        phi,
        values,
    })
}
