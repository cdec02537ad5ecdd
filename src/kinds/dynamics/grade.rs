//! Grading a dynamics answer: the joint torques (`torque = […]`), the mass matrix
//! (`matrix = [[…], …]`) or the gravity vector (`gravity = […]`), and the mistakes of the
//! Euler–Lagrange derivation a student makes.
//!
//! Three of the mistakes are made on the problem: the arm with the slip built in (its kinetic
//! energy doubled, the parallel-axis terms taken out of its inertias, its gravity reversed) is
//! derived by the same pipeline as the right one, proofs and numeric check included. The
//! fourth, the Coriolis terms written once, is made on the right torques: each term with two
//! different joint rates (q̇ᵢq̇ⱼ, i ≠ j) halved, as a student gets who sums cᵢⱼₖ q̇ᵢ q̇ⱼ over
//! i ≤ j only, where the sum over every i, j counts each such product twice.

use super::Dynamics;
use super::derive::DynamicsResult;
use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Poly};
use crate::algebra::symbol::Symbol;
use crate::kinds::common::mistakes as m;
use crate::kinds::kind::{AnswerKey, Graded, Kind, Mistake, PageNames, Rows};
use crate::print::sympy::sympy;

/// ½ dropped from the kinetic energy: T = Σ (m v_c² + ωᵀ I ω), so M and C doubled, G right.
pub(crate) const KINETIC_HALF: Mistake = Mistake {
    id: "kinetic-energy-half",
    rank: 20,
    on_answer: true,
    explanation: "You dropped the ½ of the kinetic energy (T = ½ m v·v + ½ ωᵀIω): your mass matrix and Coriolis terms are twice the right ones, while gravity is right.",
};

/// The inertia about the link frame's origin taken as the one about the centre of mass: the
/// parallel-axis term m(|r|²1 − r rᵀ) left out.
pub(crate) const PARALLEL_AXIS: Mistake = Mistake {
    id: "parallel-axis",
    rank: 21,
    on_answer: true,
    explanation: "You left out the parallel-axis term: about a point other than the centre of mass the inertia is I + m(|r|²1 − r rᵀ) (a rod about its end is m l²/3, not m l²/12).",
};

/// The gravity vector reversed (g taken upwards, or the potential energy's sign flipped).
pub(crate) const GRAVITY_SIGN: Mistake = Mistake {
    id: "gravity-sign",
    rank: 22,
    on_answer: true,
    explanation: "Your gravity terms have the wrong sign: the potential energy is V = −Σ m gᵀ r_c (m g h with h measured up), so G = ∂V/∂q points the way gravity pulls.",
};

/// The Coriolis terms q̇ᵢq̇ⱼ (i ≠ j) counted once: Σ_{i≤j} cᵢⱼₖ q̇ᵢq̇ⱼ for Σ_{i,j}.
pub(crate) const CORIOLIS_ONCE: Mistake = Mistake {
    id: "coriolis-once",
    rank: 23,
    on_answer: true,
    explanation: "Your Coriolis terms are half the right ones: in Σ cᵢⱼₖ q̇ᵢq̇ⱼ over every i and j each product q̇ᵢq̇ⱼ with i ≠ j comes twice (cᵢⱼₖ = cⱼᵢₖ), hence the 2 in −2 m₂ l₁ l₂ s₂ θ̇₁θ̇₂.",
};

impl Graded for Dynamics {
    const MISTAKES: &'static [Mistake] = &[KINETIC_HALF, PARALLEL_AXIS, GRAVITY_SIGN, CORIOLIS_ONCE];

    fn target(r: &DynamicsResult, key: AnswerKey) -> Result<Rows, String> {
        match key {
            AnswerKey::Matrix => Ok(r.mass_matrix.clone()),
            AnswerKey::Torque => Ok(m::column_of(&r.torque)),
            AnswerKey::Gravity => Ok(m::column_of(&r.gravity)),
            _ => Err(key.missing(Self::NAME)),
        }
    }

    fn answer_changed(right: &DynamicsResult, wrong: &DynamicsResult) -> bool {
        right.torque != wrong.torque
            || right.mass_matrix != wrong.mass_matrix
            || right.gravity != wrong.gravity
    }

    fn page_names(r: &super::derive::DynamicsResult) -> PageNames {
        // The legend only: an answer's joint variables are those of the result's expressions.
        m::page_names(&[], &r.abbreviations)
    }

    fn mistaken_results(&self, right: &DynamicsResult, mistake: Mistake) -> Option<DynamicsResult> {
        if mistake == CORIOLIS_ONCE {
            return coriolis_once(right);
        }
        let wrong = mistaken_problem(self, mistake)?;
        Some(super::derive::derive(&wrong).ok()?.result)
    }
}

fn half() -> Expr {
    Expr::Num(Number::ratio(1, 2))
}

fn times(k: Expr, e: &Expr) -> Expr {
    Expr::mul(vec![k, e.clone()])
}

/// The problem with a mistake of the derivation built into its arm (`None` where it changes
/// nothing).
pub(crate) fn mistaken_problem(p: &Dynamics, mistake: Mistake) -> Option<Dynamics> {
    let mut q = p.clone();
    let arm = &mut q.arm;
    if mistake == KINETIC_HALF {
        // Twice the masses and inertias double T; half the gravity keeps V = −Σ m gᵀ r_c.
        for b in &mut arm.bodies {
            b.mass = times(Expr::int(2), &b.mass);
            for e in b.inertia.iter_mut().flatten() {
                *e = times(Expr::int(2), e);
            }
        }
        for g in &mut arm.gravity {
            *g = times(half(), g);
        }
    } else if mistake == PARALLEL_AXIS {
        // T = Σ ½ m v_c² + ½ ωᵀ I ω, with ½ m v_c² = ½ m v_O² + m v_O·(ω×r) + ½ ωᵀ m(|r|²1 − r rᵀ) ω:
        // the last term is the parallel-axis one a student leaves out.
        let mut changed = false;
        for b in &mut arm.bodies {
            let r = b.com.clone();
            if b.mass.is_zero() || r.iter().all(Expr::is_zero) {
                continue;
            }
            changed = true;
            let r2 = Expr::add(r.iter().map(|x| Expr::Pow(Box::new(x.clone()), 2)).collect());
            for i in 0..3 {
                for j in 0..3 {
                    let mut shift = vec![Expr::mul(vec![Expr::int(-1), r[i].clone(), r[j].clone()])];
                    if i == j {
                        shift.push(r2.clone());
                    }
                    let term = Expr::mul(vec![b.mass.clone(), Expr::add(shift)]);
                    b.inertia[i][j] = Expr::add(vec![b.inertia[i][j].clone(), term.negate()]);
                }
            }
        }
        if !changed {
            return None;
        }
    } else if mistake == GRAVITY_SIGN {
        if arm.gravity.iter().all(Expr::is_zero) {
            return None;
        }
        for g in &mut arm.gravity {
            *g = g.clone().negate();
        }
    } else {
        return None;
    }
    Some(q)
}

/// The right results with the Coriolis terms of the torques counted once: each term with two
/// different joint rates halved (`None` where the torques have none).
fn coriolis_once(right: &DynamicsResult) -> Option<DynamicsResult> {
    let rates: Vec<Symbol> = right.variables.qd.iter().map(|v| Symbol::new(v)).collect();
    let torque = &right.torque;
    let mut changed = false;
    let mut wrong = Vec::with_capacity(torque.len());
    for t in torque {
        let e = crate::algebra::lower::printed_value(t).ok()?;
        let p = e.expand().ok()?;
        let terms = p.terms().map(|(mono, c)| {
            let distinct = (mono.0.iter())
                .filter(|(a, _)| matches!(a, Atom::Param(s) if rates.contains(s)))
                .count();
            if distinct >= 2 {
                changed = true;
                (mono.clone(), c * &Number::ratio(1, 2))
            } else {
                (mono.clone(), c.clone())
            }
        });
        let halved = Poly::from_terms(terms.collect::<Vec<_>>());
        wrong.push(sympy(&compact(&halved)));
    }
    if !changed {
        return None;
    }
    let mut out = right.clone();
    out.torque = wrong;
    Some(out)
}
