//! Code export of a dynamics problem: the inverse dynamics τ(q, q̇, q̈) = M q̈ + C q̇ + G, the
//! mass matrix M(q), the Coriolis and centrifugal matrix C(q, q̇) and the gravity vector G(q),
//! each the compact form the page shows (proven to expand to the canonical form, and checked
//! against the numeric recursive Newton–Euler by `derive`).

use std::collections::BTreeMap;

use super::Dynamics;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::symbol::Symbol;
use crate::kinds::kind::{ExportFn, ExportTable, Exported, Motion, Takes};
use crate::solution::SolveError;

/// What each function takes beyond q and the constants, and whether it returns a vector.
fn takes(what: &str) -> Takes {
    match what {
        "torque" => Takes {
            rates: true,
            accels: true,
            vector: true,
        },
        "coriolis" => Takes {
            rates: true,
            ..Takes::default()
        },
        "gravity" => Takes {
            vector: true,
            ..Takes::default()
        },
        _ => Takes::default(),
    }
}

fn column(v: &[Expr]) -> Matrix<Expr> {
    Matrix::from_rows(v.iter().map(|e| vec![e.clone()]).collect())
}

impl Exported for Dynamics {
    const FUNCTIONS: &'static [&'static str] = &["torque", "mass_matrix", "coriolis", "gravity"];

    fn table(&self) -> ExportTable<'_> {
        ExportTable {
            chain: &self.arm.chain,
            ends: &self.arm.ends,
            robot: self.robot.as_deref(),
        }
    }

    fn functions(&self) -> Result<Vec<ExportFn>, SolveError> {
        let d = super::derive::derive(self)?;
        let s = d.result.shown;
        let n = s.torque.len();
        Ok(vec![
            ExportFn {
                what: "torque",
                symbol: "tau",
                matrix: column(&s.torque),
                doc: "the inverse dynamics tau = M(q) qdd + C(q, qd) qd + G(q): the torque at each joint (a force at a prismatic one)".into(),
            },
            ExportFn {
                what: "mass_matrix",
                symbol: "M",
                matrix: s.mass,
                doc: format!("the {n}×{n} mass matrix M(q), symmetric and positive definite"),
            },
            ExportFn {
                what: "coriolis",
                symbol: "C",
                matrix: s.coriolis,
                doc: format!(
                    "the {n}×{n} Coriolis and centrifugal matrix C(q, qd) of the Christoffel symbols: C qd are the velocity torques"
                ),
            },
            ExportFn {
                what: "gravity",
                symbol: "G",
                matrix: column(&s.gravity),
                doc: "the gravity vector G(q): the torque gravity loads each joint with".into(),
            },
        ])
    }

    fn motion(&self) -> Option<Motion> {
        let coords = self.arm.coordinates().ok()?;
        // Each constant once, named by what it first is: a mass, a centre of mass's
        // coordinate (a length), gravity, an inertia.
        let mut constants: BTreeMap<Symbol, &'static str> = BTreeMap::new();
        let mut add = |e: &Expr, what: &'static str| {
            for s in e.symbols() {
                constants.entry(s).or_insert(what);
            }
        };
        for b in &self.arm.bodies {
            add(&b.mass, "mass");
        }
        for b in &self.arm.bodies {
            b.com.iter().for_each(|e| add(e, "length"));
        }
        self.arm.gravity.iter().for_each(|e| add(e, "gravity, length/s²"));
        for b in &self.arm.bodies {
            (b.inertia.iter().flatten()).for_each(|e| add(e, "inertia, mass·length²"));
        }
        Some(Motion {
            rates: coords.iter().map(|c| c.qd.clone()).collect(),
            accels: coords.iter().map(|c| c.qdd.clone()).collect(),
            constants: constants.into_iter().collect(),
            takes,
        })
    }
}
