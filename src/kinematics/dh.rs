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
/// A Denavit–Hartenberg convention: the order of a link's four motions.
pub enum Convention {
    /// The standard (distal) convention: Rz(θ)·Tz(d)·Tx(a)·Rx(α).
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
/// The type of a joint: what its variable is.
pub enum Joint {
    /// A revolute joint: θ is the variable.
    Revolute,
    /// A prismatic joint: d is the variable.
    Prismatic,
    /// A fixed joint: no variable.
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
    /// The DH convention of the table.
    pub convention: Convention,
    /// The links, from the base.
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
    /// Refused as soon as a partial product exceeds `MAX_CHAIN_TERMS` terms.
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

/// How a base or tool frame is given in a file: a translation with roll–pitch–yaw angles, or a
/// homogeneous matrix.
// At most two a chain, both kept whole: the size of a variant does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum FrameSpec {
    /// T = Trans(x, y, z)·Rz(yaw)·Ry(pitch)·Rx(roll); `rpy` is (roll, pitch, yaw).
    XyzRpy {
        /// The translation (x, y, z).
        xyz: [Expr; 3],
        /// The angles (roll, pitch, yaw).
        rpy: [AngleForm; 3],
    },
    /// A 4×4 homogeneous transform, checked a rigid motion when loaded.
    Matrix(Matrix<Expr>),
}

/// A base frame (the pose of DH frame {0} in the world frame) or a tool frame (the pose of the
/// tool in the last DH frame {n}).
#[derive(Clone, Debug)]
pub struct Frame {
    /// How the file gives the frame.
    pub spec: FrameSpec,
}

impl Frame {
    /// A frame from a translation and roll, pitch, yaw.
    pub fn xyz_rpy(xyz: [Expr; 3], rpy: [AngleForm; 3]) -> Frame {
        Frame {
            spec: FrameSpec::XyzRpy { xyz, rpy },
        }
    }

    /// The frame's homogeneous transform, entries written out (not yet compacted).
    pub(crate) fn matrix(&self) -> Matrix<Expr> {
        match &self.spec {
            FrameSpec::Matrix(m) => m.clone(),
            FrameSpec::XyzRpy { xyz, rpy } => {
                let [r, p, y] = rpy;
                let (cr, sr) = (Expr::cos(r), Expr::sin(r));
                let (cp, sp) = (Expr::cos(p), Expr::sin(p));
                let (cy, sy) = (Expr::cos(y), Expr::sin(y));
                let m = |v: Vec<&Expr>| Expr::mul(v.into_iter().cloned().collect());
                let add = |a: Expr, b: Expr| Expr::add(vec![a, b]);
                let sub = |a: Expr, b: Expr| Expr::add(vec![a, b.negate()]);
                // R = Rz(yaw)·Ry(pitch)·Rx(roll).
                let rows = vec![
                    vec![
                        m(vec![&cy, &cp]),
                        sub(m(vec![&cy, &sp, &sr]), m(vec![&sy, &cr])),
                        add(m(vec![&cy, &sp, &cr]), m(vec![&sy, &sr])),
                        xyz[0].clone(),
                    ],
                    vec![
                        m(vec![&sy, &cp]),
                        add(m(vec![&sy, &sp, &sr]), m(vec![&cy, &cr])),
                        sub(m(vec![&sy, &sp, &cr]), m(vec![&cy, &sr])),
                        xyz[1].clone(),
                    ],
                    vec![
                        sp.clone().negate(),
                        m(vec![&cp, &sr]),
                        m(vec![&cp, &cr]),
                        xyz[2].clone(),
                    ],
                    vec![Expr::int(0), Expr::int(0), Expr::int(0), Expr::int(1)],
                ];
                Matrix::from_rows(rows)
            }
        }
    }

    /// Every symbol of the frame (sorted), and those that are angles (in roll, pitch, yaw, or
    /// inside a sine or cosine of a matrix entry).
    pub(crate) fn symbols(&self) -> (Vec<Symbol>, Vec<Symbol>) {
        let mut all = Vec::new();
        let mut angles = Vec::new();
        match &self.spec {
            FrameSpec::XyzRpy { xyz, rpy } => {
                for e in xyz {
                    all.extend(e.symbols());
                }
                for f in rpy {
                    for (s, _) in f.terms() {
                        all.push(s.clone());
                        angles.push(s.clone());
                    }
                }
            }
            FrameSpec::Matrix(m) => {
                for e in m.entries() {
                    all.extend(e.symbols());
                    let mut forms = Vec::new();
                    e.angle_forms(&mut forms);
                    for f in forms {
                        angles.extend(f.terms().iter().map(|(s, _)| s.clone()));
                    }
                }
            }
        }
        for v in [&mut all, &mut angles] {
            v.sort();
            v.dedup();
        }
        (all, angles)
    }
}

/// The two ends of a chain: the base frame before ⁰T_n and the tool frame after it,
/// T = base·⁰T_n·tool (either may be absent).
#[derive(Clone, Debug, Default)]
pub struct Ends {
    /// The base frame, if any.
    pub base: Option<Frame>,
    /// The tool frame, if any.
    pub tool: Option<Frame>,
}

impl Ends {
    /// Whether neither end is given.
    pub fn is_empty(&self) -> bool {
        self.base.is_none() && self.tool.is_none()
    }

    /// Every symbol of both frames (sorted) and those that are angles.
    pub(crate) fn symbols(&self) -> (Vec<Symbol>, Vec<Symbol>) {
        let mut all = Vec::new();
        let mut angles = Vec::new();
        for f in self.base.iter().chain(&self.tool) {
            let (a, g) = f.symbols();
            all.extend(a);
            angles.extend(g);
        }
        for v in [&mut all, &mut angles] {
            v.sort();
            v.dedup();
        }
        (all, angles)
    }
}

/// The whole transform T = base·⁰T_n·tool of a chain with its ends.
#[derive(Clone, Debug)]
pub struct World {
    /// The base and tool transforms in textbook form (compacted), when given.
    pub(crate) base: Option<Matrix<Expr>>,
    pub(crate) tool: Option<Matrix<Expr>>,
    /// T in canonical form in the chain's angle basis, from the canonical factors.
    pub(crate) canonical_basis: Matrix<Poly>,
    /// T in textbook form.
    pub(crate) transform: Matrix<Expr>,
}

impl World {
    /// T = base·⁰T_n·tool in textbook form.
    pub fn transform(&self) -> &Matrix<Expr> {
        &self.transform
    }
}

impl Forward {
    /// The whole transform with the chain's ends; without ends it is ⁰T_n itself.
    pub fn world(&self, ends: &Ends) -> Result<World, ProductError> {
        if ends.is_empty() {
            return Ok(World {
                base: None,
                tool: None,
                canonical_basis: self.canonical_basis.clone(),
                transform: self.transform.clone(),
            });
        }
        let b = &self.basis;
        let canon = |f: &Frame| f.matrix().map(|e| b.to_basis(e)).expand();
        let mut t = match &ends.base {
            Some(f) => canon(f)?.mul(&self.canonical_basis)?,
            None => self.canonical_basis.clone(),
        };
        if let Some(f) = &ends.tool {
            t = t.mul(&canon(f)?)?;
        }
        let t = t.within(MAX_CHAIN_TERMS)?;
        let shown = |f: &Option<Frame>| -> Result<Option<Matrix<Expr>>, ProductError> {
            Ok(match f {
                Some(f) => Some(f.matrix().expand()?.compact()),
                None => None,
            })
        };
        Ok(World {
            base: shown(&ends.base)?,
            tool: shown(&ends.tool)?,
            transform: t.map(|p| compact_mapped(p, &|f| b.joint_form_of(f))),
            canonical_basis: t,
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
