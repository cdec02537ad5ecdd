//! The derivation of a dynamics problem: Euler–Lagrange step by step and the recursive
//! Newton–Euler algorithm, the properties proven, every form the page shows compacted and
//! proven to expand to its canonical form, and the numeric check against an independent
//! numeric recursive Newton–Euler.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::algebra::angle::AngleForm;
use crate::algebra::compact::compact_mapped;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Monomial, Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinds::common::legend::abbreviations;
use crate::kinds::dynamics::input::Dynamics;
use crate::kinds::kind::Derivation;
use crate::kinematics::basis::Basis;
use crate::kinematics::dh::Convention;
use crate::kinematics::dynamics::lagrange::{DynamicsError, Lagrange, lagrange};
use crate::kinematics::dynamics::newton_euler::{NewtonEuler, newton_euler};
use crate::kinematics::dynamics::properties::{PropertyFailure, Proofs, prove};
use crate::kinematics::dynamics::{Coordinate, V3};
use crate::print::latex::{Legend, LegendEntry};
use crate::print::sympy::{reads_negative, sympy};
use crate::solution::SolveError;
use crate::verify::dynamics::{Definite, Forms, positive_definite, verify_dynamics};
use crate::verify::{Tally, VerifyError};

/// The names of the joint variables, their rates and their accelerations, as the JSON gives
/// them.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct Variables {
    pub(crate) q: Vec<String>,
    pub(crate) qd: Vec<String>,
    pub(crate) qdd: Vec<String>,
}

/// What one link shows on the Lagrangian route, each entry proven.
#[derive(Clone, Debug)]
pub(crate) struct LinkShown {
    /// The link (from 0).
    pub(crate) link: usize,
    pub(crate) com: [Expr; 3],
    pub(crate) jv: Matrix<Expr>,
    pub(crate) jw: Matrix<Expr>,
    pub(crate) mass_part: Matrix<Expr>,
    pub(crate) potential: Expr,
}

/// What one link shows of the Newton–Euler recursion, in its own frame.
#[derive(Clone, Debug)]
pub(crate) struct NeShown {
    pub(crate) omega: [Expr; 3],
    pub(crate) omega_dot: [Expr; 3],
    pub(crate) accel: [Expr; 3],
    pub(crate) accel_com: [Expr; 3],
    pub(crate) force: [Expr; 3],
    pub(crate) moment: [Expr; 3],
}

/// Every form the page shows, in textbook form (compact notation, each sum of rate terms
/// ordered by its rates), each proven to expand to the canonical form it shows.
#[derive(Clone, Debug)]
pub(crate) struct Shown {
    pub(crate) links: Vec<LinkShown>,
    pub(crate) mass: Matrix<Expr>,
    pub(crate) kinetic: Expr,
    pub(crate) potential: Expr,
    pub(crate) gravity: Vec<Expr>,
    /// The Christoffel symbols c_ijk with i ≤ j that are not zero (c_jik = c_ijk).
    pub(crate) christoffel: Vec<((usize, usize, usize), Expr)>,
    pub(crate) coriolis: Matrix<Expr>,
    pub(crate) velocity: Vec<Expr>,
    pub(crate) torque: Vec<Expr>,
    pub(crate) mass_dot: Matrix<Expr>,
    pub(crate) skew: Matrix<Expr>,
    pub(crate) ne: Vec<NeShown>,
    pub(crate) torque_ne: Vec<Expr>,
    /// g in frame {0}.
    pub(crate) gravity0: [Expr; 3],
}

/// The derived dynamics; its JSON is the `results` of the page. The equations of motion are
/// τ = M(q) q̈ + C(q, q̇) q̇ + G(q), with the names of `variables`.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct DynamicsResult {
    pub(crate) robot: Option<String>,
    pub(crate) convention: Convention,
    pub(crate) variables: Variables,
    /// M(q), n×n, row by row, in SymPy syntax.
    pub(crate) mass_matrix: Vec<Vec<String>>,
    /// C(q, q̇), n×n: C q̇ are the Coriolis and centrifugal torques.
    pub(crate) coriolis: Vec<Vec<String>>,
    /// G(q), n.
    pub(crate) gravity: Vec<String>,
    /// τ, n.
    pub(crate) torque: Vec<String>,
    /// Each abbreviation of the page and its definition in SymPy syntax.
    #[serde(serialize_with = "abbreviations")]
    pub(crate) abbreviations: Vec<LegendEntry>,
    /// The joint coordinates.
    #[serde(skip)]
    pub(crate) coords: Vec<Coordinate>,
    /// The two derivations, canonical, and the proofs of the properties: what grading, practice
    /// and code export build on (the page reads the textbook forms of `shown`).
    #[serde(skip)]
    pub(crate) lagrange: Lagrange,
    #[serde(skip)]
    #[allow(dead_code)]
    pub(crate) newton_euler: NewtonEuler,
    #[serde(skip)]
    #[allow(dead_code)]
    pub(crate) proofs: Proofs,
    /// The textbook forms the page shows.
    #[serde(skip)]
    pub(crate) shown: Shown,
    /// Where M was factored (positive definite) and where the sampled parameters were not
    /// physical.
    #[serde(skip)]
    pub(crate) definite: Definite,
    #[serde(skip)]
    pub(crate) legend: Legend,
}

/// The terms of a polynomial that share one product of rates: its exponents and the terms.
type Group = (Vec<i32>, Vec<(Monomial, Number)>);

/// The textbook form of a polynomial with joint rates and accelerations in it: the terms
/// grouped by their rates, the accelerations first (q̈1, q̈2, …), then the products of rates
/// (q̇1², q̇1q̇2, …), then the terms without rates, each group's coefficient compacted.
pub(crate) fn by_rates(
    p: &Poly,
    coords: &[Coordinate],
    map: &dyn Fn(&AngleForm) -> AngleForm,
) -> Expr {
    let n = coords.len();
    // Index of a rate symbol: accelerations 0..n, rates n..2n.
    let index = |s: &Symbol| {
        coords
            .iter()
            .position(|c| &c.qdd == s)
            .or_else(|| coords.iter().position(|c| &c.qd == s).map(|k| n + k))
    };
    let mut groups: BTreeMap<Vec<i32>, Vec<(Monomial, Number)>> = BTreeMap::new();
    for (m, c) in p.terms() {
        let mut key = vec![0i32; 2 * n];
        let mut rest = Vec::with_capacity(m.0.len());
        for (a, e) in &m.0 {
            match a {
                Atom::Param(s) if index(s).is_some() => key[index(s).unwrap_or(0)] += e,
                _ => rest.push((a.clone(), *e)),
            }
        }
        groups
            .entry(key)
            .or_default()
            .push((Monomial(rest), c.clone()));
    }
    // Accelerations first by joint, then rates by falling powers, then the rest.
    let rank = |key: &Vec<i32>| -> (u8, Vec<i32>) {
        let acc = key[..n].iter().any(|e| *e != 0);
        let rate = key[n..].iter().any(|e| *e != 0);
        match (acc, rate) {
            (true, _) => (0, key[..n].iter().map(|e| -e).collect()),
            (false, true) => (1, key[n..].iter().map(|e| -e).collect()),
            (false, false) => (2, Vec::new()),
        }
    };
    let mut ordered: Vec<Group> = groups.into_iter().collect();
    ordered.sort_by_key(|(k, _)| rank(k));
    let terms = ordered
        .into_iter()
        .map(|(key, terms)| {
            let coef = compact_mapped(&Poly::from_terms(terms), map);
            // A sum whose every term reads negative is written as minus the positive sum.
            let mut factors = match coef {
                Expr::Add(ts) if !key.iter().all(|e| *e == 0) && ts.iter().all(reads_negative) => {
                    vec![Expr::int(-1), Expr::add(ts.into_iter().map(Expr::negate).collect())]
                }
                coef => vec![coef],
            };
            for (k, e) in key.iter().enumerate() {
                if *e == 0 {
                    continue;
                }
                let s = if k < n { &coords[k].qdd } else { &coords[k - n].qd };
                let p = Expr::Param(s.clone());
                factors.push(if *e == 1 { p } else { Expr::Pow(Box::new(p), *e) });
            }
            Expr::mul(factors)
        })
        .collect();
    Expr::add(terms)
}

/// Proves the forms shown: each expands (in the basis or in the joint angles) to its canonical
/// form; counts what it compared.
struct Prover<'a> {
    basis: &'a Basis,
    entries: usize,
    terms: usize,
}

impl Prover<'_> {
    fn check(&mut self, e: Expr, p: &Poly, in_basis: bool) -> Result<Expr, VerifyError> {
        let back = if in_basis {
            self.basis.to_basis(&e).expand()
        } else {
            e.expand()
        }
        .map_err(VerifyError::TooLarge)?;
        if &back != p {
            return Err(VerifyError::Exact {
                row: self.entries + 1,
                col: 1,
            });
        }
        self.entries += 1;
        self.terms += p.len();
        Ok(e)
    }

    /// The plain compact form of a polynomial canonical in the basis.
    fn plain(&mut self, p: &Poly) -> Result<Expr, VerifyError> {
        let b = self.basis;
        self.check(compact_mapped(p, &|f| b.joint_form_of(f)), p, true)
    }

    /// The form grouped by rates of a polynomial canonical in the basis (`in_basis`) or in the
    /// joint angles.
    fn rates(&mut self, p: &Poly, coords: &[Coordinate], in_basis: bool) -> Result<Expr, VerifyError> {
        let b = self.basis;
        let e = if in_basis {
            by_rates(p, coords, &|f| b.joint_form_of(f))
        } else {
            by_rates(p, coords, &|f| f.clone())
        };
        self.check(e, p, in_basis)
    }

    fn matrix(
        &mut self,
        m: &Matrix<Poly>,
        f: &mut dyn FnMut(&mut Self, &Poly) -> Result<Expr, VerifyError>,
    ) -> Result<Matrix<Expr>, VerifyError> {
        let mut rows = Vec::with_capacity(m.rows());
        for i in 0..m.rows() {
            let mut row = Vec::with_capacity(m.cols());
            for j in 0..m.cols() {
                row.push(f(self, m.get(i, j))?);
            }
            rows.push(row);
        }
        Ok(if rows.is_empty() {
            Matrix::from_fn(0, m.cols(), |_, _| Expr::int(0))
        } else {
            Matrix::from_rows(rows)
        })
    }

    fn vector(
        &mut self,
        v: &V3,
        coords: &[Coordinate],
        in_basis: bool,
    ) -> Result<[Expr; 3], VerifyError> {
        Ok([
            self.rates(&v[0], coords, in_basis)?,
            self.rates(&v[1], coords, in_basis)?,
            self.rates(&v[2], coords, in_basis)?,
        ])
    }
}

fn expansion(e: TooLarge) -> SolveError {
    SolveError::Expansion(e)
}

/// Derives and verifies a dynamics problem.
pub(crate) fn derive(p: &Dynamics) -> Result<Derivation<DynamicsResult>, SolveError> {
    let arm = &p.arm;
    let l = lagrange(arm).map_err(|e| match e {
        DynamicsError::Product(e) => SolveError::Chain(e),
        e @ DynamicsError::Disagree { .. } => SolveError::DynamicsCheck(e.to_string()),
    })?;
    let ne = newton_euler(arm).map_err(expansion)?;
    let proofs = prove(&l, &ne).map_err(|e| match e {
        PropertyFailure::TooLarge(t) => expansion(t),
        e => SolveError::DynamicsCheck(e.to_string()),
    })?;
    let coords = l.coords.clone();
    let n = coords.len();
    let mut pr = Prover {
        basis: &l.basis,
        entries: proofs.entries,
        terms: proofs.terms,
    };
    let mut links = Vec::new();
    for t in &l.links {
        if arm.bodies[t.link].is_empty() {
            continue;
        }
        links.push(LinkShown {
            link: t.link,
            com: [pr.plain(&t.com[0])?, pr.plain(&t.com[1])?, pr.plain(&t.com[2])?],
            jv: pr.matrix(&t.jv, &mut |pr, e| pr.plain(e))?,
            jw: pr.matrix(&t.jw, &mut |pr, e| pr.plain(e))?,
            mass_part: pr.matrix(&t.mass_part, &mut |pr, e| pr.plain(e))?,
            potential: pr.plain(&t.potential)?,
        });
    }
    let mass = pr.matrix(&l.mass, &mut |pr, e| pr.plain(e))?;
    let kinetic = pr.rates(&l.kinetic, &coords, true)?;
    let potential = pr.plain(&l.potential)?;
    let gravity: Vec<Expr> = l.gravity.iter().map(|g| pr.plain(g)).collect::<Result<_, _>>()?;
    let mut christoffel = Vec::new();
    for i in 0..n {
        for j in i..n {
            for k in 0..n {
                let c = &l.christoffel[i][j][k];
                if !c.is_zero() {
                    christoffel.push(((i, j, k), pr.plain(c)?));
                }
            }
        }
    }
    let c2 = coords.clone();
    let coriolis = pr.matrix(&l.coriolis, &mut |pr, e| pr.rates(e, &c2, true))?;
    let velocity: Vec<Expr> = l
        .velocity
        .iter()
        .map(|h| pr.rates(h, &coords, true))
        .collect::<Result<_, _>>()?;
    let torque: Vec<Expr> = l
        .torque
        .iter()
        .map(|t| pr.rates(t, &coords, true))
        .collect::<Result<_, _>>()?;
    let mass_dot = pr.matrix(&proofs.mass_dot, &mut |pr, e| pr.rates(e, &c2, true))?;
    let skew = pr.matrix(&proofs.skew, &mut |pr, e| pr.rates(e, &c2, true))?;
    let mut ne_shown = Vec::with_capacity(ne.links.len());
    for nl in &ne.links {
        ne_shown.push(NeShown {
            omega: pr.vector(&nl.omega, &coords, false)?,
            omega_dot: pr.vector(&nl.omega_dot, &coords, false)?,
            accel: pr.vector(&nl.accel, &coords, false)?,
            accel_com: pr.vector(&nl.accel_com, &coords, false)?,
            force: pr.vector(&nl.force, &coords, false)?,
            moment: pr.vector(&nl.moment, &coords, false)?,
        });
    }
    let torque_ne: Vec<Expr> = ne
        .torque
        .iter()
        .map(|t| pr.rates(t, &coords, false))
        .collect::<Result<_, _>>()?;
    let gravity0 = pr.vector(&l.gravity0, &coords, true)?;
    let shown = Shown {
        links,
        mass,
        kinetic,
        potential,
        gravity,
        christoffel,
        coriolis,
        velocity,
        torque,
        mass_dot,
        skew,
        ne: ne_shown,
        torque_ne,
        gravity0,
    };
    let tally = Tally {
        entries: pr.entries,
        terms: pr.terms,
    };
    let verification = verify_dynamics(
        arm,
        &coords,
        &Forms {
            mass: &shown.mass,
            velocity: &shown.velocity,
            gravity: &shown.gravity,
            torque: &shown.torque,
        },
        tally,
    )?;
    let definite = positive_definite(arm, &coords, &shown.mass)
        .map_err(|sample| SolveError::SingularMass { sample })?;

    // The legend of every form shown.
    let mut all: Vec<&Expr> = Vec::new();
    for ls in &shown.links {
        all.extend(ls.com.iter());
        all.extend(ls.jv.entries());
        all.extend(ls.jw.entries());
        all.extend(ls.mass_part.entries());
        all.push(&ls.potential);
    }
    all.extend(shown.mass.entries());
    all.extend([&shown.kinetic, &shown.potential]);
    all.extend(shown.gravity.iter());
    all.extend(shown.christoffel.iter().map(|(_, e)| e));
    all.extend(shown.coriolis.entries());
    all.extend(shown.velocity.iter());
    all.extend(shown.torque.iter());
    all.extend(shown.mass_dot.entries());
    all.extend(shown.skew.entries());
    for s in &shown.ne {
        for v in [&s.omega, &s.omega_dot, &s.accel, &s.accel_com, &s.force, &s.moment] {
            all.extend(v.iter());
        }
    }
    all.extend(shown.torque_ne.iter());
    for b in &arm.bodies {
        all.extend(b.com.iter());
        all.extend(b.inertia.iter().flatten());
    }
    let legend = Legend::for_exprs(all);

    let rows = |m: &Matrix<Expr>| -> Vec<Vec<String>> {
        m.to_rows()
            .iter()
            .map(|r| r.iter().map(sympy).collect())
            .collect()
    };
    let names = |f: fn(&Coordinate) -> &Symbol| coords.iter().map(|c| f(c).name().to_string()).collect();
    let result = DynamicsResult {
        robot: p.robot.clone(),
        convention: arm.chain.convention,
        variables: Variables {
            q: names(|c| &c.q),
            qd: names(|c| &c.qd),
            qdd: names(|c| &c.qdd),
        },
        mass_matrix: rows(&shown.mass),
        coriolis: rows(&shown.coriolis),
        gravity: shown.gravity.iter().map(sympy).collect(),
        torque: shown.torque.iter().map(sympy).collect(),
        abbreviations: legend.entries(),
        coords,
        lagrange: l,
        newton_euler: ne,
        proofs,
        shown,
        definite,
        legend,
    };
    Ok(Derivation::verified(result, verification))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;
    use crate::kinematics::dh::Joint;

    fn coords() -> Vec<Coordinate> {
        ["theta1", "d2"]
            .iter()
            .enumerate()
            .map(|(k, q)| {
                let q = Symbol::new(q);
                Coordinate {
                    link: k,
                    joint: if k == 0 { Joint::Revolute } else { Joint::Prismatic },
                    qd: crate::algebra::symbol::time_derivative(&q, 1),
                    qdd: crate::algebra::symbol::time_derivative(&q, 2),
                    q,
                    rate: Poly::int(1),
                }
            })
            .collect()
    }

    #[test]
    fn terms_are_grouped_by_their_rates_accelerations_first() {
        // (expression, its form grouped by rates)
        let cases = [
            (
                "g*m*cos(theta1) + m*d2*thetaddot1 - 2*m*d2*ddot2*thetadot1 + m*dddot2 + I*thetaddot1 - m*d2*thetadot1^2",
                "(I + d2*m)*thetaddot1 + m*dddot2 - d2*m*thetadot1**2 - 2*d2*m*thetadot1*ddot2 + g*m*cos(theta1)",
            ),
            // A coefficient whose every term is negative is minus a positive sum.
            (
                "-a*thetadot1^2 - b*cos(theta1)*thetadot1^2 + ddot2^2",
                "-(a + b*cos(theta1))*thetadot1**2 + ddot2**2",
            ),
        ];
        for (src, want) in cases {
            let p = value(src).unwrap().expand().unwrap();
            let e = by_rates(&p, &coords(), &|f| f.clone());
            assert_eq!(sympy(&e), want, "{src}");
            assert_eq!(e.expand().unwrap(), p, "{src}");
        }
    }
}
