//! Closed-form inverse kinematics of a two-link sub-arm, as the notes derive it: the engine
//! squares and adds x and y itself to find x² + y² = A + B·c2 (θ1 drops out), solves for c2,
//! splits x = k1c1 − k2s1 to get θ1 = β − α, and evaluates both elbow branches, deciding
//! reachability exactly when the inputs are exact.

use std::cmp::Ordering;
use std::f64::consts::PI;

use crate::algebra::angle::{AngleForm, AngleVar};
use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Monomial, Poly, TooLarge};
use crate::algebra::symbol::Symbol;

/// How close |c2| may come to 1, in floating point, and still count as the boundary.
pub(crate) const BOUNDARY_TOLERANCE: f64 = 1e-12;

/// The symbolic derivation for a two-link arm with position (x, y) in θ1 and θ2.
#[derive(Clone, Debug)]
pub(crate) struct TwoLink {
    /// x and y in canonical form (single angles), as written out for the page.
    pub(crate) x_expanded: Expr,
    pub(crate) y_expanded: Expr,
    /// x² and y² in canonical form, written out term by term.
    pub(crate) x_squared: Expr,
    pub(crate) y_squared: Expr,
    /// x² + y², compacted.
    pub(crate) squared_compact: Expr,
    /// x² + y² = constant + coefficient · cos θ2.
    pub(crate) constant: Expr,
    pub(crate) coefficient: Expr,
    /// x = k1·c1 − k2·s1 and y = k1·s1 + k2·c1 (k1 = L1 + L2c2, k2 = L2s2 for the notes' arm).
    pub(crate) k1: Expr,
    pub(crate) k2: Expr,
    /// How many identities were checked exactly, and how many canonical terms that took.
    pub(crate) identities: usize,
    pub(crate) canonical_terms: usize,
}

/// Why the two-link derivation does not apply to the given position.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DeriveError {
    /// x² + y² still depends on the named angle.
    #[error("x² + y² still depends on {0}: the arm is not a two-link arm in these angles")]
    NotEliminated(String),
    /// x² + y² is not linear in the cosine of the named angle.
    #[error("x² + y² is not linear in cos {0}")]
    NotLinear(String),
    /// x and y do not split as k1·cos − k2·sin and its partner in the named angle.
    #[error("x is not of the form k1·cos {0} − k2·sin {0}, or y does not match it")]
    NoSplit(String),
    /// The expressions are too large to expand.
    #[error("the expressions are too large to expand ({} terms)", .0.terms)]
    TooLarge(TooLarge),
}

/// Why an arm's closed form is not of the shape its inverse solution reads.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ShapeError {
    /// The position is not that of a two-link arm (never a budget: that is [`TooLarge`]).
    #[error("{0}")]
    TwoLink(DeriveError),
    /// The height is not `rest + k·d` for a joint `d`, with `k` a non-zero number.
    #[error("p_z is not linear in {0} with a constant, non-zero coefficient")]
    NotLinearIn(String),
    /// r11 is not the cosine of an angle.
    #[error("r11 is not the cosine of an angle")]
    NoOrientation,
    /// The orientation does not depend on the last joint.
    #[error("the orientation does not depend on {0}")]
    NotIn(String),
}

impl From<TooLarge> for DeriveError {
    fn from(e: TooLarge) -> Self {
        DeriveError::TooLarge(e)
    }
}

fn cos_atom(s: &Symbol) -> Atom {
    Atom::Cos(AngleVar::Sym(s.clone()))
}

fn sin_atom(s: &Symbol) -> Atom {
    Atom::Sin(AngleVar::Sym(s.clone()))
}

/// The terms of `p` in which `atom` has exactly exponent `e`, with the atom removed.
pub(crate) fn coefficient_of(p: &Poly, atom: &Atom, e: i32) -> Poly {
    Poly::from_terms(
        p.terms()
            .filter(|(m, _)| m.degree_of(atom) == e)
            .map(|(m, c)| {
                let rest: Vec<(Atom, i32)> =
                    m.0.iter().filter(|(a, _)| a != atom).cloned().collect();
                (Monomial(rest), c.clone())
            }),
    )
}

/// Derives the two-link identity and the split of x for the angles `t1`, `t2`.
pub(crate) fn derive_two_link(
    x: &Poly,
    y: &Poly,
    t1: &Symbol,
    t2: &Symbol,
) -> Result<TwoLink, DeriveError> {
    let x2 = x.mul(x)?;
    let y2 = y.mul(y)?;
    let squared = x2.add(&y2);
    let (c1, s1, c2, s2) = (cos_atom(t1), sin_atom(t1), cos_atom(t2), sin_atom(t2));
    let depends = |p: &Poly, a: &Atom| p.terms().any(|(m, _)| m.degree_of(a) != 0);
    if depends(&squared, &c1) || depends(&squared, &s1) {
        return Err(DeriveError::NotEliminated(t1.to_string()));
    }
    if depends(&squared, &s2) || squared.terms().any(|(m, _)| m.degree_of(&c2) > 1) {
        return Err(DeriveError::NotLinear(t2.to_string()));
    }
    let constant = coefficient_of(&squared, &c2, 0);
    let coefficient = coefficient_of(&squared, &c2, 1);
    if coefficient.is_zero() {
        return Err(DeriveError::NotLinear(t2.to_string()));
    }
    // x = k1 c1 − k2 s1: every term of x carries exactly one of c1, s1 to the first power.
    let k1 = coefficient_of(x, &c1, 1);
    let k2 = coefficient_of(x, &s1, 1).neg();
    let c1p = Poly::atom(c1.clone());
    let s1p = Poly::atom(s1.clone());
    let x_again = k1.mul(&c1p)?.sub(&k2.mul(&s1p)?);
    let y_again = k1.mul(&s1p)?.add(&k2.mul(&c1p)?);
    if &x_again != x || &y_again != y {
        return Err(DeriveError::NoSplit(t1.to_string()));
    }
    let mut identities = 2; // x and y rebuilt from k1, k2: counted as they are checked

    let (constant_c, coefficient_c) = (
        constants_first(compact(&constant)),
        constants_first(compact(&coefficient)),
    );
    // The notes' reading: the constant part, then the coefficient times c2.
    let squared_compact = Expr::add(vec![
        constant_c.clone(),
        Expr::mul(vec![
            coefficient_c.clone(),
            Expr::Cos(AngleForm::symbol(t2.clone())),
        ]),
    ]);
    let (k1c, k2c) = (constants_first(compact(&k1)), constants_first(compact(&k2)));
    // Every compacted form must expand back to what it abbreviates.
    let mut terms = 0;
    for (e, p) in [
        (&squared_compact, &squared),
        (&constant_c, &constant),
        (&coefficient_c, &coefficient),
        (&k1c, &k1),
        (&k2c, &k2),
    ] {
        if &e.expand()? != p {
            return Err(DeriveError::NoSplit(t1.to_string()));
        }
        identities += 1;
        terms += p.len();
    }
    Ok(TwoLink {
        x_expanded: Expr::from_poly(x),
        y_expanded: Expr::from_poly(y),
        x_squared: Expr::from_poly(&x2),
        y_squared: Expr::from_poly(&y2),
        squared_compact,
        constant: constant_c,
        coefficient: coefficient_c,
        k1: k1c,
        k2: k2c,
        identities,
        canonical_terms: terms + x.len() + y.len(),
    })
}

/// A sum with its terms free of sines and cosines first (L1 + L2c2, as the notes write it),
/// otherwise in the compacted order.
pub(crate) fn constants_first(e: Expr) -> Expr {
    match e {
        Expr::Add(mut ts) => {
            ts.sort_by_key(|t| {
                let mut forms = Vec::new();
                t.angle_forms(&mut forms);
                (t.looks_negative(), !forms.is_empty())
            });
            Expr::add(ts)
        }
        e => e,
    }
}

/// The exact value of an expression whose symbols all have exact values, if it has one
/// (sines and cosines of multiples of 15° are exact; other angles and `pi` are not; nor is a
/// value beyond the exact numbers' limits, see [`Number::check`]).
pub(crate) fn exact_value(e: &Expr, value: &dyn Fn(&Symbol) -> Option<Number>) -> Option<Number> {
    exact_value_unchecked(e, value).filter(|n| !n.is_out_of_range())
}

fn exact_value_unchecked(e: &Expr, value: &dyn Fn(&Symbol) -> Option<Number>) -> Option<Number> {
    Some(match e {
        Expr::Num(n) => n.clone(),
        Expr::Param(s) => value(s)?,
        Expr::Cos(f) | Expr::Sin(f) => {
            if !f.is_constant() {
                return None;
            }
            match (e, Expr::cos(f), Expr::sin(f)) {
                (Expr::Cos(_), Expr::Num(n), _) | (Expr::Sin(_), _, Expr::Num(n)) => n,
                _ => return None,
            }
        }
        Expr::Pow(b, k) => {
            let v = exact_value(b, value)?;
            let v = if *k < 0 { v.inverse()? } else { v };
            v.pow(k.unsigned_abs())
        }
        Expr::Mul(fs) => {
            let mut p = Number::one();
            for f in fs {
                p = &p * &exact_value(f, value)?;
            }
            p
        }
        Expr::Add(ts) => {
            let mut s = Number::zero();
            for t in ts {
                s = &s + &exact_value(t, value)?;
            }
            s
        }
    })
}

/// Where a target lies relative to the reachable annulus.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Reach {
    /// Strictly inside the annulus: two branches.
    Inside,
    /// On its inner or outer circle (within the tolerance): one solution.
    Boundary,
    /// Outside it: no solution.
    Outside,
}

impl Reach {
    /// The verdict from cos θ2 in floating point, with [`BOUNDARY_TOLERANCE`].
    pub(crate) fn of_cos(c2: f64) -> Reach {
        let m = c2.abs();
        if !m.is_finite() || m > 1.0 + BOUNDARY_TOLERANCE {
            Reach::Outside
        } else if m >= 1.0 - BOUNDARY_TOLERANCE {
            Reach::Boundary
        } else {
            Reach::Inside
        }
    }

    /// The verdict from an exact cos θ2: the sign of 1 − c2².
    pub(crate) fn of_exact_cos(c2: &Number) -> Reach {
        match (&Number::one() - &(c2 * c2)).signum() {
            Ordering::Greater => Reach::Inside,
            Ordering::Equal => Reach::Boundary,
            Ordering::Less => Reach::Outside,
        }
    }
}

/// Which circle of the annulus a target on or outside the boundary belongs to: the outer one
/// (r ≥ L1 + L2, c2 ≥ 1) or the inner one (r ≤ |L1 − L2|, c2 ≤ −1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Side {
    Outer,
    Inner,
}

impl Side {
    /// The side from cos θ2 in floating point (only meaningful on or beyond the boundary).
    pub(crate) fn of_cos(c2: f64) -> Side {
        if c2 > 0.0 { Side::Outer } else { Side::Inner }
    }

    /// The side from an exact cos θ2: its sign, decided exactly.
    pub(crate) fn of_exact_cos(c2: &Number) -> Side {
        if c2.signum() == Ordering::Greater {
            Side::Outer
        } else {
            Side::Inner
        }
    }
}

/// An elbow branch. ABOVE is VAL's name for elbow up: the elbow lies to the left of the line
/// from the base to the wrist (above it when the target is to the right), which is θ2 < 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Branch {
    /// Elbow up (ABOVE): θ2 < 0.
    ElbowUp,
    /// Elbow down (BELOW): θ2 > 0.
    ElbowDown,
    /// On the outer boundary: the arm stretched out, θ2 = 0.
    Stretched,
    /// On the inner boundary: the arm folded back, θ2 = 180°.
    Folded,
}

impl Branch {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Branch::ElbowUp => "elbow-up",
            Branch::ElbowDown => "elbow-down",
            Branch::Stretched => "stretched",
            Branch::Folded => "folded",
        }
    }

    /// VAL's configuration name, where it has one.
    pub(crate) fn val(self) -> Option<&'static str> {
        match self {
            Branch::ElbowUp => Some("ABOVE"),
            Branch::ElbowDown => Some("BELOW"),
            _ => None,
        }
    }
}

/// One solution of the two-link problem: the elbow branch and the angles in radians, with
/// the intermediate angles of the derivation (β, α).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Elbow {
    pub(crate) branch: Branch,
    pub(crate) s2: f64,
    pub(crate) theta1: f64,
    pub(crate) theta2: f64,
    pub(crate) beta: f64,
    pub(crate) alpha: f64,
}

/// An angle in (−π, π].
pub fn wrap(a: f64) -> f64 {
    let mut v = a.rem_euclid(2.0 * PI);
    if v > PI {
        v -= 2.0 * PI;
    }
    v
}

/// cos θ2 = (x² + y² − L1² − L2²) / (2L1L2) in floating point.
pub(crate) fn cos_elbow(l1: f64, l2: f64, x: f64, y: f64) -> f64 {
    (x * x + y * y - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
}

/// The elbow solutions for a decided reach and side: two inside, one on the boundary (the
/// side says which circle), none outside. With `free` (the target at the base, L1 = L2) the
/// shoulder is arbitrary and the one solution shown has θ1 = 0.
pub(crate) fn elbows(
    l1: f64,
    l2: f64,
    (x, y): (f64, f64),
    c2: f64,
    (reach, side): (Reach, Side),
    free: bool,
) -> Vec<Elbow> {
    let c2 = c2.clamp(-1.0, 1.0);
    let branches: Vec<(Branch, f64)> = match (reach, side) {
        (Reach::Outside, _) => return Vec::new(),
        (Reach::Boundary, Side::Outer) => vec![(Branch::Stretched, 0.0)],
        (Reach::Boundary, Side::Inner) => vec![(Branch::Folded, 0.0)],
        (Reach::Inside, _) => {
            let s = (1.0 - c2 * c2).sqrt();
            vec![(Branch::ElbowUp, -s), (Branch::ElbowDown, s)]
        }
    };
    let c2 = match (reach, side) {
        (Reach::Boundary, Side::Outer) => 1.0,
        (Reach::Boundary, Side::Inner) => -1.0,
        _ => c2,
    };
    branches
        .into_iter()
        .map(|(branch, s2)| {
            let theta2 = s2.atan2(c2);
            let beta = y.atan2(x);
            let alpha = (l2 * s2).atan2(l1 + l2 * c2);
            Elbow {
                branch,
                s2,
                theta1: if free { 0.0 } else { wrap(beta - alpha) },
                theta2,
                beta,
                alpha,
            }
        })
        .collect()
}

/// A planar arm's solution in floating point: the joint angles of each branch.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarIk {
    /// Where the target lies relative to the reachable annulus.
    pub reach: Reach,
    /// The circle a target on or beyond the boundary belongs to (decided exactly when the
    /// inputs are exact); for a target strictly inside, the side it is nearer to in c2.
    pub(crate) side: Side,
    /// The wrist is at the base and L1 = L2: every θ1 is a solution (infinitely many).
    pub(crate) free_shoulder: bool,
    /// The wrist point (the target itself for two links).
    pub(crate) wrist: (f64, f64),
    /// Distance of the wrist from the base, and the annulus radii |L1 − L2|, L1 + L2.
    pub r: f64,
    pub(crate) r_min: f64,
    pub(crate) r_max: f64,
    /// cos θ2 = (r² − L1² − L2²) / (2·L1·L2), not clamped: beyond ±1 when out of reach.
    pub cos_theta2: f64,
    /// The joint angles of each branch, in radians.
    pub solutions: Vec<(Branch, Vec<f64>)>,
}

/// Inverse kinematics of a planar arm of two or three links in floating point; three links
/// need the end orientation `phi`. Never produces NaN for finite inputs.
pub fn planar_ik(lengths: &[f64], x: f64, y: f64, phi: Option<f64>) -> PlanarIk {
    let (l1, l2) = (lengths[0], lengths[1]);
    let (xw, yw) = match (lengths.get(2), phi) {
        (Some(l3), Some(p)) => (x - l3 * p.cos(), y - l3 * p.sin()),
        _ => (x, y),
    };
    let c2 = cos_elbow(l1, l2, xw, yw);
    let verdict = Verdict {
        reach: Reach::of_cos(c2),
        side: Side::of_cos(c2),
        free_shoulder: false,
    };
    let free =
        verdict.reach == Reach::Boundary && verdict.side == Side::Inner && xw == 0.0 && yw == 0.0;
    planar_from(
        lengths,
        (xw, yw),
        phi,
        c2,
        Verdict {
            free_shoulder: free,
            ..verdict
        },
    )
}

/// The decided facts of a two-link problem: the reach, the side of the annulus, and whether
/// the shoulder is free.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Verdict {
    pub(crate) reach: Reach,
    pub(crate) side: Side,
    pub(crate) free_shoulder: bool,
}

/// [`planar_ik`] with the wrist point, cos θ2 and the verdict already decided (exactly, by the
/// caller, when the inputs are exact).
pub(crate) fn planar_from(
    lengths: &[f64],
    wrist: (f64, f64),
    phi: Option<f64>,
    c2: f64,
    verdict: Verdict,
) -> PlanarIk {
    let (l1, l2) = (lengths[0], lengths[1]);
    let Verdict {
        reach,
        side,
        free_shoulder,
    } = verdict;
    let solutions = elbows(l1, l2, wrist, c2, (reach, side), free_shoulder)
        .into_iter()
        .map(|e| {
            let mut q = vec![e.theta1, e.theta2];
            if let (Some(_), Some(p)) = (lengths.get(2), phi) {
                q.push(wrap(p - e.theta1 - e.theta2));
            }
            (e.branch, q)
        })
        .collect();
    PlanarIk {
        reach,
        side,
        free_shoulder,
        wrist,
        r: wrist.0.hypot(wrist.1),
        r_min: (l1 - l2).abs(),
        r_max: l1 + l2,
        cos_theta2: c2,
        solutions,
    }
}

/// The end of a planar arm at joint angles `q` (x, y, orientation), directly from the angles.
#[cfg(test)]
pub(crate) fn planar_forward(lengths: &[f64], q: &[f64]) -> (f64, f64, f64) {
    let (mut x, mut y, mut a) = (0.0, 0.0, 0.0);
    for (l, t) in lengths.iter().zip(q) {
        a += t;
        x += l * a.cos();
        y += l * a.sin();
    }
    (x, y, a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    #[test]
    fn the_notes_identity() {
        let x = value("L1*cos(t1) + L2*cos(t1 + t2)")
            .unwrap()
            .expand()
            .unwrap();
        let y = value("L1*sin(t1) + L2*sin(t1 + t2)")
            .unwrap()
            .expand()
            .unwrap();
        let d = derive_two_link(&x, &y, &Symbol::new("t1"), &Symbol::new("t2")).unwrap();
        let want = value("L1^2 + L2^2 + 2*L1*L2*cos(t2)")
            .unwrap()
            .expand()
            .unwrap();
        assert_eq!(d.squared_compact.expand().unwrap(), want);
        assert_eq!(
            d.k1.expand().unwrap(),
            value("L1 + L2*cos(t2)").unwrap().expand().unwrap()
        );
        assert_eq!(
            d.k2.expand().unwrap(),
            value("L2*sin(t2)").unwrap().expand().unwrap()
        );
    }

    #[test]
    fn reach_verdicts() {
        let cases = [
            (Number::ratio(1, 32), Reach::Inside, Side::Outer),
            (Number::one(), Reach::Boundary, Side::Outer),
            (Number::from_int(-1), Reach::Boundary, Side::Inner),
            (Number::ratio(33, 32), Reach::Outside, Side::Outer),
            (Number::ratio(-33, 32), Reach::Outside, Side::Inner),
        ];
        for (c, want, side) in cases {
            assert_eq!(Reach::of_exact_cos(&c), want);
            assert_eq!(Reach::of_cos(c.to_f64()), want);
            assert_eq!(Side::of_exact_cos(&c), side);
            assert_eq!(Side::of_cos(c.to_f64()), side);
        }
    }

    #[test]
    fn branches_reach_the_target() {
        let ik = planar_ik(&[1.0, 0.8], 1.2, 0.5, None);
        assert_eq!(ik.solutions.len(), 2);
        for (b, q) in &ik.solutions {
            let (x, y, _) = planar_forward(&[1.0, 0.8], q);
            assert!((x - 1.2).abs() < 1e-12 && (y - 0.5).abs() < 1e-12, "{b:?}");
            assert_eq!(*b == Branch::ElbowUp, q[1] < 0.0);
        }
        let far = planar_ik(&[1.0, 0.8], 3.0, 0.0, None);
        assert_eq!((far.reach, far.solutions.len()), (Reach::Outside, 0));
        assert!(far.cos_theta2.is_finite());
    }
}
