//! Denavit–Hartenberg chains: standard (A = Rz(θ)·Tz(d)·Tx(a)·Rx(α)) and modified, Craig's
//! (A = Rx(α)·Tx(a)·Rz(θ)·Tz(d), with α and a of link i−1); revolute, prismatic and fixed
//! joints; each A_i, the partial products ⁰T_i and ⁰T_n.

use crate::algebra::angle::AngleForm;
use crate::algebra::compact::compact_mapped;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::{Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::basis::{Basis, Runs};

#[derive(
    Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, strum::EnumString, strum::VariantNames,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum Convention {
    Standard,
    /// Craig's convention, also read as `craig`.
    #[strum(to_string = "modified", serialize = "craig")]
    Modified,
}

#[derive(
    Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, strum::EnumString, strum::VariantNames,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum Joint {
    Revolute,
    Prismatic,
    Fixed,
}

/// One row of the DH table.
#[derive(Clone, Debug)]
pub struct Link {
    pub(crate) joint: Joint,
    pub(crate) a: Expr,
    pub(crate) alpha: AngleForm,
    pub(crate) d: Expr,
    pub(crate) theta: AngleForm,
    /// The joint variable: the free symbol of θ (revolute) or of d (prismatic).
    pub(crate) variable: Option<Symbol>,
}

/// A link that breaks a rule of its joint type: which field, what is wrong, and a hint.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LinkError {
    pub(crate) field: &'static str,
    pub(crate) message: String,
    pub(crate) hint: Option<String>,
}

impl Link {
    /// Checks the joint rules and finds the joint variable.
    pub fn new(
        joint: Joint,
        a: Expr,
        alpha: AngleForm,
        d: Expr,
        theta: AngleForm,
    ) -> Result<Link, LinkError> {
        let variable = match joint {
            Joint::Revolute => {
                let syms: Vec<&Symbol> = theta.terms().iter().map(|(s, _)| s).collect();
                match syms.as_slice() {
                    [] => {
                        return Err(LinkError {
                            field: "theta",
                            message: "a revolute joint needs its variable in theta, and theta has no symbol".into(),
                            hint: Some("write theta = \"theta1\" (or with an offset, \"q1 - 90deg\"), or make the joint \"fixed\"".into()),
                        });
                    }
                    [s] => {
                        if theta.coefficient(s).abs() != 1 {
                            return Err(LinkError {
                                field: "theta",
                                message: format!(
                                    "the joint variable `{s}` must appear once, as +{s} or -{s}"
                                ),
                                hint: None,
                            });
                        }
                        Some((*s).clone())
                    }
                    many => {
                        let names: Vec<String> = many.iter().map(|s| format!("`{s}`")).collect();
                        return Err(LinkError {
                            field: "theta",
                            message: format!("a revolute joint has one variable, but theta has {}: {}", many.len(), names.join(", ")),
                            hint: Some("constant angles need a unit (\"30deg\"); symbols in theta other than the joint variable are not allowed".into()),
                        });
                    }
                }
            }
            Joint::Prismatic => {
                let syms = d.symbols();
                match syms.as_slice() {
                    [] => {
                        return Err(LinkError {
                            field: "d",
                            message:
                                "a prismatic joint needs its variable in d, and d has no symbol"
                                    .into(),
                            hint: Some("write d = \"d3\", or make the joint \"fixed\"".into()),
                        });
                    }
                    [s] => {
                        let linear = d
                            .expand()
                            .map(|p| p.terms().all(|(m, _)| m.0.iter().all(|(_, e)| *e == 1)))
                            .unwrap_or(false);
                        if !linear {
                            return Err(LinkError {
                                field: "d",
                                message: format!("d must be linear in the joint variable `{s}`"),
                                hint: Some("write d = \"d3\" or d = \"d3 + 0.5\"".into()),
                            });
                        }
                        Some(s.clone())
                    }
                    many => {
                        let names: Vec<String> = many.iter().map(|s| format!("`{s}`")).collect();
                        return Err(LinkError {
                            field: "d",
                            message: format!(
                                "a prismatic joint has one variable, but d has {}: {}",
                                many.len(),
                                names.join(", ")
                            ),
                            hint: None,
                        });
                    }
                }
            }
            Joint::Fixed => None,
        };
        Ok(Link {
            joint,
            a,
            alpha,
            d,
            theta,
            variable,
        })
    }

    /// The link's homogeneous transform, entries written out (not yet compacted).
    pub(crate) fn matrix(&self, convention: Convention) -> Matrix<Expr> {
        let (ct, st) = (Expr::cos(&self.theta), Expr::sin(&self.theta));
        let (ca, sa) = (Expr::cos(&self.alpha), Expr::sin(&self.alpha));
        let m = |v: Vec<Expr>| Expr::mul(v);
        let z = || Expr::int(0);
        let rows = match convention {
            Convention::Standard => vec![
                vec![
                    ct.clone(),
                    m(vec![st.clone(), ca.clone()]).negate(),
                    m(vec![st.clone(), sa.clone()]),
                    m(vec![self.a.clone(), ct.clone()]),
                ],
                vec![
                    st.clone(),
                    m(vec![ct.clone(), ca.clone()]),
                    m(vec![ct.clone(), sa.clone()]).negate(),
                    m(vec![self.a.clone(), st]),
                ],
                vec![z(), sa, ca, self.d.clone()],
                vec![z(), z(), z(), Expr::int(1)],
            ],
            Convention::Modified => vec![
                vec![ct.clone(), st.clone().negate(), z(), self.a.clone()],
                vec![
                    m(vec![st.clone(), ca.clone()]),
                    m(vec![ct.clone(), ca.clone()]),
                    sa.clone().negate(),
                    m(vec![sa.clone(), self.d.clone()]).negate(),
                ],
                vec![
                    m(vec![st, sa.clone()]),
                    m(vec![ct, sa.clone()]),
                    ca.clone(),
                    m(vec![ca, self.d.clone()]),
                ],
                vec![z(), z(), z(), Expr::int(1)],
            ],
        };
        Matrix::from_rows(rows)
    }
}

/// A serial chain.
#[derive(Clone, Debug)]
pub struct Chain {
    pub convention: Convention,
    pub links: Vec<Link>,
}

/// The derivation of ⁰T_n.
#[derive(Clone, Debug)]
pub struct Forward {
    /// Each A_i in textbook form.
    pub(crate) links: Vec<Matrix<Expr>>,
    /// The chain's angle basis, in which the products below are canonical.
    pub(crate) basis: Basis,
    /// ⁰T_1 … ⁰T_n in canonical form in the basis (the last is the product).
    pub(crate) partials: Vec<Matrix<Poly>>,
    /// ⁰T_n in canonical form in the basis, from the product of the canonical A_i.
    pub(crate) canonical_basis: Matrix<Poly>,
    /// The chain, for the canonical form in the joint angles on demand.
    chain: Chain,
    /// ⁰T_n in textbook form.
    transform: Matrix<Expr>,
}

impl Forward {
    /// ⁰T_n in textbook form.
    pub fn transform(&self) -> &Matrix<Expr> {
        &self.transform
    }

    /// ⁰T_i in textbook form (i from 1), compacted on demand.
    pub(crate) fn partial(&self, i: usize) -> Matrix<Expr> {
        let b = &self.basis;
        self.partials[i - 1].map(|p| compact_mapped(p, &|f| b.joint_form_of(f)))
    }

    /// ⁰T_n in canonical form in the joint angles themselves (expanded on demand: for long
    /// planar chains this is exponentially larger than the form in the basis).
    pub fn canonical(&self) -> Result<Matrix<Poly>, ProductError> {
        let mut t = Matrix::<Poly>::identity(4);
        for l in &self.chain.links {
            t = t.mul(&l.matrix(self.chain.convention).expand()?)?;
        }
        Ok(t)
    }
}

impl Chain {
    /// The joint variables in link order.
    pub fn variables(&self) -> Vec<Symbol> {
        self.links
            .iter()
            .filter_map(|l| l.variable.clone())
            .collect()
    }

    /// The chain's angle basis ([`crate::kinematics::basis`]): in the standard convention a
    /// link's twist comes after its joint, in the modified one before it.
    pub(crate) fn angle_basis(&self) -> Basis {
        let mut runs = Runs::new();
        for (k, link) in self.links.iter().enumerate() {
            if self.convention == Convention::Modified {
                runs.twist(&link.alpha);
            }
            if link.joint == Joint::Revolute
                && let Some(q) = &link.variable
            {
                runs.revolute(k, q, &link.theta);
            }
            if self.convention == Convention::Standard {
                runs.twist(&link.alpha);
            }
        }
        runs.finish()
    }

    /// Multiplies the link matrices (in the chain's angle basis) and compacts the product.
    /// Refused as soon as a partial product exceeds [`MAX_CHAIN_TERMS`] terms.
    pub fn forward(&self) -> Result<Forward, ProductError> {
        let basis = self.angle_basis();
        let mut links = Vec::with_capacity(self.links.len());
        let mut canon = Vec::with_capacity(self.links.len());
        for l in &self.links {
            let m = l.matrix(self.convention);
            links.push(m.expand()?.compact());
            canon.push(m.map(|e| basis.to_basis(e)).expand()?);
        }
        let mut partials = Vec::with_capacity(canon.len());
        let mut t = Matrix::<Poly>::identity(4);
        for a in canon {
            t = t.mul(&a)?.within(MAX_CHAIN_TERMS)?;
            partials.push(t.clone());
        }
        let transform = t.map(|p| compact_mapped(p, &|f| basis.joint_form_of(f)));
        Ok(Forward {
            links,
            basis,
            partials,
            canonical_basis: t,
            chain: self.clone(),
            transform,
        })
    }
}

/// The most canonical terms (in the chain's angle basis) that the entries of a partial product
/// ⁰T_i may hold together; a chain whose product grows past it is refused as soon as it does,
/// before the closed form is compacted and checked (the slow part, which grows with the size).
/// Planar chains stay far below it at any length. A chain of revolute joints with symbolic
/// twists grows about 2.6-fold a link: 8 links hold 10,945 terms, 9 links 28,656 (refused).
pub(crate) const MAX_CHAIN_TERMS: usize = 12_000;

/// The rotation part of a 4×4 transform's canonical form, checked orthogonal: RᵀR = I.
pub fn rotation_is_orthonormal(t: &Matrix<Poly>) -> Result<bool, TooLarge> {
    let r = Matrix::from_fn(3, 3, |i, j| t.get(i, j).clone());
    let rtr = r.transpose().mul(&r).map_err(|e| match e {
        ProductError::TooLarge(t) => t,
        ProductError::Shape(_) => unreachable!("3×3 by 3×3"),
    })?;
    Ok(rtr == Matrix::<Poly>::identity(3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_files_words() {
        use strum::VariantNames;
        assert_eq!(Joint::VARIANTS, ["revolute", "prismatic", "fixed"]);
        assert_eq!(Convention::VARIANTS, ["standard", "modified"]);
        for (text, c) in [
            ("standard", Convention::Standard),
            ("modified", Convention::Modified),
            ("craig", Convention::Modified),
        ] {
            assert_eq!(text.parse::<Convention>(), Ok(c));
        }
        assert!("Revolute".parse::<Joint>().is_err());
    }
    use crate::algebra::lower::{angle, value};

    fn link(joint: Joint, a: &str, alpha: &str, d: &str, theta: &str) -> Result<Link, LinkError> {
        Link::new(
            joint,
            value(a).unwrap(),
            angle(alpha).unwrap(),
            value(d).unwrap(),
            angle(theta).unwrap(),
        )
    }

    #[test]
    fn joint_rules() {
        type Case<'a> = (Joint, &'a str, &'a str, &'a str, &'a str, Option<&'a str>);
        let cases: &[Case] = &[
            (Joint::Revolute, "L1", "0", "0", "theta1", None),
            (Joint::Revolute, "L1", "0", "0", "q2 - 90deg", None),
            (Joint::Revolute, "L1", "0", "0", "-q1", None),
            (
                Joint::Revolute,
                "L1",
                "0",
                "0",
                "30deg",
                Some("has no symbol"),
            ),
            (
                Joint::Revolute,
                "L1",
                "0",
                "0",
                "q1 + q2",
                Some("theta has 2"),
            ),
            (
                Joint::Revolute,
                "L1",
                "0",
                "0",
                "2*q1",
                Some("must appear once"),
            ),
            (Joint::Prismatic, "0", "0", "d3", "0", None),
            (Joint::Prismatic, "0", "0", "d3^2", "0", Some("linear")),
            (
                Joint::Prismatic,
                "0",
                "0",
                "0.5",
                "0",
                Some("has no symbol"),
            ),
            (Joint::Fixed, "a", "90deg", "d", "30deg", None),
        ];
        for (j, a, al, d, th, err) in cases {
            let got = link(*j, a, al, d, th);
            match err {
                None => assert!(got.is_ok(), "{th}: {got:?}"),
                Some(msg) => assert!(got.unwrap_err().message.contains(msg), "{th}"),
            }
        }
    }

    #[test]
    fn planar_two_link() {
        let chain = Chain {
            convention: Convention::Standard,
            links: vec![
                link(Joint::Revolute, "L1", "0", "0", "theta1").unwrap(),
                link(Joint::Revolute, "L2", "0", "0", "theta2").unwrap(),
            ],
        };
        let f = chain.forward().unwrap();
        let x = crate::print::sympy::sympy(f.transform().get(0, 3));
        assert_eq!(x, "L1*cos(theta1) + L2*cos(theta1 + theta2)");
        assert!(rotation_is_orthonormal(&f.canonical().unwrap()).unwrap());
    }
}
