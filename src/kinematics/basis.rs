//! The chain's angle basis: new angle variables φ that follow the chain's structure, so that
//! products stay small. Joints on parallel axes (twist 0° or 180°) add or subtract their
//! angles: φ_k = φ_{k−1} ± q_k; a twisted link starts a new run, φ_k = q_k.
//!
//! The change q ↦ φ is unimodular (triangular with ±1 on the diagonal), so it is an
//! automorphism of the trigonometric polynomials: the canonical form in the φ (sines and
//! cosines of single φ, s² = 1 − c²) is as canonical as the one in the joint angles. The exact
//! check compares canonical forms in the φ, where a planar chain's product has a handful of
//! terms instead of 2^(n−1).

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Zero;

use crate::algebra::angle::AngleForm;
use crate::algebra::diff::diff_poly;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::{Poly, TooLarge};
use crate::algebra::symbol::Symbol;

/// The basis: each φ with its definition in the joint angles, and each joint angle in the φ.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Basis {
    /// (φ symbol, its definition as a form in the joint variables)
    phis: Vec<(Symbol, AngleForm)>,
    /// (joint variable, the same angle as a form in the φ)
    inverse: Vec<(Symbol, AngleForm)>,
}

impl Basis {
    /// Adds φ := def, where def = (earlier φ definitions) ± q, and records q in the φ.
    fn push(&mut self, phi: Symbol, def: AngleForm, q: &Symbol) {
        // def = ε·q + rest(earlier q) ⇒ q = ε·(φ − rest in φ).
        let eps = def.coefficient(q);
        let mut in_phi = AngleForm::symbol(phi.clone());
        for (s, n) in def.terms() {
            if s == q {
                continue;
            }
            let earlier = self.to_basis_form(&AngleForm::symbol(s.clone()));
            in_phi = in_phi.add_scaled(&earlier, -n).expect("small coefficients");
        }
        if eps < 0 {
            in_phi = in_phi.neg();
        }
        self.phis.push((phi, def));
        self.inverse.push((q.clone(), in_phi));
    }

    /// A form in the joint angles, written in the φ.
    pub(crate) fn to_basis_form(&self, f: &AngleForm) -> AngleForm {
        substitute(f, &self.inverse)
    }

    /// A form in the φ, written in the joint angles.
    pub(crate) fn joint_form_of(&self, f: &AngleForm) -> AngleForm {
        substitute(f, &self.phis)
    }

    /// Each φ symbol with its definition in the joint angles.
    pub(crate) fn phis(&self) -> impl Iterator<Item = (&Symbol, &AngleForm)> {
        self.phis.iter().map(|(s, d)| (s, d))
    }

    /// A canonical form in the φ, written again in the joint angles and expanded there.
    pub(crate) fn to_joint_angles(&self, p: &Poly) -> Result<Poly, TooLarge> {
        if self.phis.is_empty() {
            return Ok(p.clone());
        }
        map_angles(&Expr::from_poly(p), &|f| self.joint_form_of(f)).expand()
    }

    /// An expression with every angle written in the φ.
    pub(crate) fn to_basis(&self, e: &Expr) -> Expr {
        map_angles(e, &|f| self.to_basis_form(f))
    }

    /// ∂p/∂x of a polynomial canonical in the basis: for a joint angle x of the basis, through
    /// each φ whose definition holds it (∂φ_k/∂x is x's coefficient there), ∂p/∂x =
    /// Σ_k (∂φ_k/∂x)·∂p/∂φ_k; for any other symbol (a prismatic joint's length, a rate), the
    /// derivative itself.
    pub(crate) fn diff(&self, p: &Poly, x: &Symbol) -> Result<Poly, TooLarge> {
        if !self.inverse.iter().any(|(s, _)| s == x) {
            return diff_poly(p, x);
        }
        let mut out = Poly::zero();
        for (phi, def) in &self.phis {
            let k = def.coefficient(x);
            if k != 0 {
                out.add_assign(&diff_poly(p, phi)?.scale(&Number::from_int(k)), false);
            }
        }
        Ok(out)
    }

    /// A polynomial canonical in the joint angles, made canonical in the basis.
    pub(crate) fn poly_to_basis(&self, p: &Poly) -> Result<Poly, TooLarge> {
        self.to_basis(&Expr::from_poly(p)).expand()
    }

    /// The definitions in LaTeX (empty for a chain without revolute joints), for a page: `$\varphi_{1} = \theta_{1}$, $\varphi_{2} = …$`.
    pub(crate) fn latex(&self) -> String {
        let defs: Vec<String> = self
            .phis
            .iter()
            .enumerate()
            .map(|(k, (_, d))| format!("$\\varphi_{{{}}} = {}$", k + 1, d.latex()))
            .collect();
        defs.join(", ")
    }
}

/// The basis built link by link, in the chain's order: a twist continues or ends the current
/// run, a revolute joint adds a φ to it. Which of the two comes first in a link is the DH
/// convention's (see `Chain::angle_basis`).
pub(crate) struct Runs {
    basis: Basis,
    /// The accumulated angle of the current run.
    run: Option<AngleForm>,
    sign: i64,
}

impl Runs {
    pub(crate) fn new() -> Runs {
        Runs {
            basis: Basis::default(),
            run: None,
            sign: 1,
        }
    }

    /// A link's twist: 0° continues the run, 180° continues it with the sign flipped, anything
    /// else (or a symbolic twist) ends it.
    pub(crate) fn twist(&mut self, alpha: &AngleForm) {
        let half_turns = if alpha.is_constant() && alpha.consts().is_empty() {
            let k = alpha.deg() / BigRational::from_integer(BigInt::from(180));
            k.is_integer().then(|| k.to_integer())
        } else {
            None
        };
        match half_turns {
            Some(k) => {
                if (k % BigInt::from(2)) != BigInt::zero() {
                    self.sign = -self.sign;
                }
            }
            None => {
                self.run = None;
                self.sign = 1;
            }
        }
    }

    /// The revolute joint of link `k` (counted from 0) with variable `q` in its angle `theta`:
    /// φ_{k+1} = the run ± q. A variable already in the basis adds nothing.
    pub(crate) fn revolute(&mut self, k: usize, q: &Symbol, theta: &AngleForm) {
        if self.basis.inverse.iter().any(|(s, _)| s == q) {
            return;
        }
        let c = theta.coefficient(q);
        let base = self.run.clone().unwrap_or_else(AngleForm::zero);
        let acc = base
            .add_scaled(&AngleForm::symbol(q.clone()), self.sign * c)
            .expect("small coefficients");
        self.basis
            .push(Symbol::new(&format!("#phi{}", k + 1)), acc.clone(), q);
        self.run = Some(acc);
    }

    pub(crate) fn finish(self) -> Basis {
        self.basis
    }
}

/// Replaces symbols by forms (symbols without an entry stay).
fn substitute(f: &AngleForm, map: &[(Symbol, AngleForm)]) -> AngleForm {
    let mut out = f.constant_part();
    for (s, n) in f.terms() {
        let g = map
            .iter()
            .find(|(t, _)| t == s)
            .map_or_else(|| AngleForm::symbol(s.clone()), |(_, g)| g.clone());
        out = out.add_scaled(&g, *n).expect("small coefficients");
    }
    out
}

/// The expression with every sine and cosine argument mapped (signs normalised again).
pub(crate) fn map_angles(e: &Expr, f: &dyn Fn(&AngleForm) -> AngleForm) -> Expr {
    match e {
        Expr::Num(_) | Expr::Param(_) => e.clone(),
        Expr::Cos(a) => Expr::cos(&f(a)),
        Expr::Sin(a) => Expr::sin(&f(a)),
        Expr::Pow(b, k) => Expr::Pow(Box::new(map_angles(b, f)), *k),
        Expr::Mul(v) => Expr::mul(v.iter().map(|x| map_angles(x, f)).collect()),
        Expr::Add(v) => Expr::add(v.iter().map(|x| map_angles(x, f)).collect()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::{angle, value};
    use crate::kinematics::dh::{Chain, Convention, Joint, Link};

    fn chain(rows: &[(&str, &str)], convention: Convention) -> Chain {
        let links = rows
            .iter()
            .map(|(alpha, theta)| {
                Link::new(
                    Joint::Revolute,
                    value("1").unwrap(),
                    angle(alpha).unwrap(),
                    value("0").unwrap(),
                    angle(theta).unwrap(),
                )
                .unwrap()
            })
            .collect();
        Chain { convention, links }
    }

    #[test]
    fn runs_follow_the_twists() {
        // (twists and angles, the φ definitions)
        type Case<'a> = (&'a [(&'a str, &'a str)], &'a [&'a str]);
        let cases: &[Case] = &[
            (
                &[("0", "t1"), ("0", "t2"), ("0", "t3")],
                &["t1", "t1 + t2", "t1 + t2 + t3"],
            ),
            (
                &[("0", "t1"), ("180deg", "t2"), ("0", "t4")],
                &["t1", "t1 + t2", "t1 + t2 - t4"],
            ),
            (
                &[("-90deg", "t1"), ("0", "t2"), ("-90deg", "t3"), ("0", "t4")],
                &["t1", "t2", "t2 + t3", "t4"],
            ),
            (&[("0", "-t1"), ("0", "t2")], &["-t1", "-t1 + t2"]),
        ];
        for (rows, want) in cases {
            let b = chain(rows, Convention::Standard).angle_basis();
            let defs: Vec<String> = b.phis.iter().map(|(_, d)| d.sympy()).collect();
            assert_eq!(&defs, want);
            // Round trip: every joint angle, into the φ and back.
            for (q, _) in &b.inverse {
                let f = AngleForm::symbol(q.clone());
                assert_eq!(b.joint_form_of(&b.to_basis_form(&f)), f);
            }
        }
    }

    #[test]
    fn derivatives_in_the_basis_are_those_in_the_joint_angles() {
        let b = chain(
            &[("0", "t1"), ("180deg", "t2"), ("0", "t4"), ("90deg", "t5")],
            Convention::Standard,
        )
        .angle_basis();
        let f = value("L1*cos(t1 + t2 - t4)*sin(t5) + d3^2*sin(t1) - cos(t2)").unwrap();
        let in_basis = b.to_basis(&f).expand().unwrap();
        for x in ["t1", "t2", "t4", "t5", "d3", "L1"] {
            let x = Symbol::new(x);
            let want = diff_poly(&f.expand().unwrap(), &x).unwrap();
            assert_eq!(
                b.diff(&in_basis, &x).unwrap(),
                b.poly_to_basis(&want).unwrap(),
                "∂/∂{x}"
            );
        }
    }

    #[test]
    fn modified_convention_uses_the_twist_before_the_joint() {
        let b = chain(
            &[("0", "t1"), ("-90deg", "t2"), ("0", "t3")],
            Convention::Modified,
        )
        .angle_basis();
        let defs: Vec<String> = b.phis.iter().map(|(_, d)| d.sympy()).collect();
        assert_eq!(defs, ["t1", "t2", "t2 + t3"]);
    }
}
