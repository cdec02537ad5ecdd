//! How the six-joint page writes its values: numbers, angles, the names of the table's
//! symbols, and an expression shown exactly or as a decimal.

use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::poly::Poly;
use crate::kinematics::ik_spatial::branches::{
    Elbow, JointValue as Joint, Shoulder, Wrist,
};
use crate::kinematics::ik_spatial::classify::WristPart;
use crate::kinematics::ik_spatial::position::{Norm, norm_squared};
use crate::kinematics::ik_spatial::value::Val;
use crate::kinematics::ik_spatial::world_point;
use crate::kinds::hand;
use crate::kinds::ik_spatial::input::IkSpatial;
use crate::kinds::ik_steps::exact_tex;
use crate::solution::words::{Msg, Words};
use crate::solution::bmatrix;

/// A value as the page writes it: exact when it is a short number (an integer, a short decimal,
/// a fraction or surd of a few digits), else `\approx` 4 decimals.
pub(super) fn num(v: &Val) -> String {
    let short = v.exact.as_ref().filter(|n| {
        n.as_rational()
            .and_then(|q| crate::algebra::angle::short_decimal(&q))
            .is_some()
            || n.to_string().len() <= 10
    });
    exact_tex(&(short.cloned(), v.float))
}

/// A value inside a formula: the number alone (4 decimals when it is not exact).
pub(super) fn bare(v: &Val) -> String {
    let t = num(v);
    match t.strip_prefix("\\approx ") {
        Some(r) => r.to_string(),
        None => t.split(" \\approx").next().unwrap_or(&t).to_string(),
    }
}

pub(super) fn angle(j: &Joint) -> String {
    match j {
        Joint::Angle { rad, .. } => hand::angle_cell(*rad),
        Joint::Length(v) => hand::approx(v.float),
    }
}

pub(super) fn names(b: (Shoulder, Option<Elbow>, Option<Wrist>)) -> Words {
    let s = Words::new(match b.0 {
        Shoulder::Left => Msg::IksShoulderLeft,
        Shoulder::Right => Msg::IksShoulderRight,
        Shoulder::Front => Msg::IksShoulderFront,
        Shoulder::Back => Msg::IksShoulderBack,
        Shoulder::Single => Msg::IksShoulderSingle,
        Shoulder::Free => Msg::IksShoulderFree,
    });
    let e = b.1.map(|e| {
        Words::new(match e {
            Elbow::Up => Msg::IksElbowUp,
            Elbow::Down => Msg::IksElbowDown,
            Elbow::Stretched => Msg::IksElbowStretched,
            Elbow::Folded => Msg::IksElbowFolded,
            Elbow::BoomOut => Msg::IksBoomOut,
            Elbow::BoomReversed => Msg::IksBoomReversed,
            Elbow::BoomSingle => Msg::IksBoomSingle,
        })
    });
    let w = b.2.map(|w| {
        Words::new(match w {
            Wrist::NoFlip => Msg::IksWristNoFlip,
            Wrist::Flip => Msg::IksWristFlip,
            Wrist::Lined => Msg::IksWristLined,
        })
    });
    match (e, w) {
        (None, None) => s,
        (Some(e), None) => Words::new(Msg::IksTwo).with_words("a", s).with_words("b", e),
        (None, Some(w)) => Words::new(Msg::IksTwo).with_words("a", s).with_words("b", w),
        (Some(e), Some(w)) => Words::new(Msg::IksThree)
            .with_words("a", s)
            .with_words("b", e)
            .with_words("c", w),
    }
}

/// The printed forms of the derivation, compacted once, so the legend can name every
/// abbreviation they use.
pub(super) struct Shown {
    pub(super) in_last: Vec<Expr>,
    pub(super) local: Vec<Expr>,
    pub(super) wrist: Vec<Expr>,
    pub(super) lhs: Vec<Expr>,
    pub(super) rhs: Vec<Expr>,
    pub(super) a: Expr,
    pub(super) b: Expr,
    pub(super) c: Expr,
    /// |lhs − centre|², and the centre (empty when it is frame 1's origin).
    pub(super) lhs_norm: Expr,
    pub(super) centre: Vec<Expr>,
    pub(super) k: [Expr; 3],
    pub(super) linear: Vec<[Expr; 3]>,
    /// Each linear row as P·c2 + Q·s2 + R, the zero parts left out.
    pub(super) linear_rhs: Vec<Expr>,
    pub(super) rot: Vec<Vec<Expr>>,
    /// Parallel axes: the constant row of ¹R₄, the row of ¹R₆, the same row from the target,
    /// the point on axis 4 in frame 4 and in frame 1, q4's link matrix.
    pub(super) row14: Vec<Expr>,
    pub(super) target_row: Vec<Expr>,
    pub(super) v4: Vec<Expr>,
    pub(super) a4: Vec<Vec<Expr>>,
}

pub(super) fn c(p: &Poly) -> Expr {
    crate::kinematics::ik::constants_first(compact(p))
}

pub(super) fn shown(p: &IkSpatial) -> Shown {
    let arm = &p.arm;
    let cs = |v: &[Poly]| v.iter().map(c).collect::<Vec<_>>();
    let sh = &arm.shoulder;
    let k = match &arm.two.reading {
        Norm::Revolute { k } | Norm::Prismatic { k } => k,
    };
    let (rot, row14, target_row, v4, a4) = match &arm.wrist {
        WristPart::Spherical { r36, .. } => (
            (0..3)
                .map(|i| (0..3).map(|j| c(r36.get(i, j))).collect())
                .collect(),
            Vec::new(),
            Vec::new(),
            Vec::new(),
            Vec::new(),
        ),
        WristPart::Parallel {
            row,
            lhs,
            point,
            ..
        } => {
            let t14 = arm.links[1]
                .mul(&arm.links[2])
                .and_then(|t| t.mul(&arm.links[3]))
                .expect("small");
            let kk = arm.two.k;
            (
                vec![cs(row)],
                (0..3).map(|j| c(t14.get(kk, j))).collect(),
                cs(lhs),
                cs(point),
                (0..3)
                    .map(|i| (0..3).map(|j| c(arm.links[3].get(i, j))).collect())
                    .collect(),
            )
        }
    };
    let from_centre: [Poly; 3] = std::array::from_fn(|i| sh.lhs[i].sub(&arm.two.centre[i]));
    let q2 = crate::algebra::angle::AngleForm::symbol(arm.joints[1].clone());
    let linear: Vec<[Expr; 3]> = arm
        .two
        .linear
        .iter()
        .map(|(a, b, r)| [c(a), c(b), c(r)])
        .collect();
    let linear_rhs = linear
        .iter()
        .map(|[pp, qq, rr]| {
            Expr::add(vec![
                Expr::mul(vec![pp.clone(), Expr::cos(&q2)]),
                Expr::mul(vec![qq.clone(), Expr::sin(&q2)]),
                rr.clone(),
            ])
        })
        .collect();
    Shown {
        in_last: cs(&arm.point.in_last),
        local: cs(&arm.point.local),
        wrist: cs(&world_point(&arm.point.in_last)),
        lhs: cs(&sh.lhs),
        rhs: cs(&arm.two.rhs),
        a: c(&sh.a),
        b: c(&sh.b),
        c: c(&sh.c),
        lhs_norm: c(&norm_squared(&from_centre).expect("small")),
        centre: if arm.two.centred_at_origin() {
            Vec::new()
        } else {
            cs(&arm.two.centre)
        },
        k: [c(&k[0]), c(&k[1]), c(&k[2])],
        linear,
        linear_rhs,
        rot,
        row14,
        target_row,
        v4,
        a4,
    }
}

impl Shown {
    pub(super) fn all(&self) -> Vec<&Expr> {
        let mut v: Vec<&Expr> = Vec::new();
        for x in [
            &self.in_last,
            &self.local,
            &self.wrist,
            &self.lhs,
            &self.rhs,
            &self.row14,
            &self.target_row,
            &self.v4,
            &self.centre,
        ] {
            v.extend(x.iter());
        }
        v.extend([&self.a, &self.b, &self.c, &self.lhs_norm]);
        v.extend(self.k.iter());
        v.extend(self.linear.iter().flatten());
        v.extend(self.linear_rhs.iter());
        v.extend(self.rot.iter().flatten());
        v.extend(self.a4.iter().flatten());
        v
    }
}

pub(super) fn column(v: &[String]) -> String {
    bmatrix(&v.iter().map(|x| vec![x.clone()]).collect::<Vec<_>>())
}

pub(super) const AXES: [&str; 3] = ["x", "y", "z"];

pub(super) fn sign_tex(s: i64) -> &'static str {
    if s < 0 { "-" } else { "" }
}

pub(super) fn eq(v: &Val) -> String {
    let t = num(v);
    if t.starts_with("\\approx") {
        t
    } else {
        format!("= {t}")
    }
}
