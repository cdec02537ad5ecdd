//! The orientation problem: in a rotation R(qa, qm, qb) of three joints, one entry is ±cos qm
//! (or ±sin qm), the other entries of its row are ±sin qm (or ±cos qm) times the cosine and the
//! sine of one outer joint, and those of its column the same for the other outer joint. That
//! pattern, found and checked exactly in the symbolic matrix, is the Euler set of the wrist;
//! it gives qm up to its sign (the wrist flip) and then each outer joint by atan2. A single
//! joint is read off its own link matrix the same way.

use std::cmp::Ordering;

use crate::algebra::angle::AngleForm;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Monomial, Poly};
use crate::algebra::symbol::Symbol;

use super::position::{cos_atom, sin_atom};
use super::value::Val;

/// A sine or a cosine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Trig {
    Cos,
    Sin,
}

impl Trig {
    fn other(self) -> Trig {
        match self {
            Trig::Cos => Trig::Sin,
            Trig::Sin => Trig::Cos,
        }
    }

    fn atom(self, q: &Symbol) -> Atom {
        match self {
            Trig::Cos => cos_atom(q),
            Trig::Sin => sin_atom(q),
        }
    }
}

/// `p = sign·f(q)` exactly, for f a cosine or a sine of one joint.
fn single(p: &Poly, q: &Symbol) -> Option<(Trig, i64)> {
    for t in [Trig::Cos, Trig::Sin] {
        let a = Poly::atom(t.atom(q));
        if p == &a {
            return Some((t, 1));
        }
        if p == &a.neg() {
            return Some((t, -1));
        }
    }
    None
}

/// `p = sign·u(qm)·v(qx)` exactly, for u the trig function `u` of qm and v a cosine or sine of
/// one of the joints `outer`.
fn product(p: &Poly, qm: &Symbol, u: Trig, outer: &[&Symbol]) -> Option<(Symbol, Trig, i64)> {
    for q in outer {
        for v in [Trig::Cos, Trig::Sin] {
            let m = Poly::atom(u.atom(qm)).mul(&Poly::atom(v.atom(q))).ok()?;
            if p == &m {
                return Some(((*q).clone(), v, 1));
            }
            if p == &m.neg() {
                return Some(((*q).clone(), v, -1));
            }
        }
    }
    None
}

/// Two entries that give an outer joint: sign·u(qm)·cos qx at one and sign·u(qm)·sin qx at
/// the other (each as (index, sign)).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Pair {
    pub(crate) joint: Symbol,
    pub(crate) cos_at: (usize, i64),
    pub(crate) sin_at: (usize, i64),
}

fn pair(entries: [(usize, &Poly); 2], qm: &Symbol, u: Trig, outer: &[&Symbol]) -> Option<Pair> {
    let a = product(entries[0].1, qm, u, outer)?;
    let b = product(entries[1].1, qm, u, outer)?;
    if a.0 != b.0 || a.1 == b.1 {
        return None;
    }
    let (c, s) = if a.1 == Trig::Cos {
        ((entries[0].0, a.2), (entries[1].0, b.2))
    } else {
        ((entries[1].0, b.2), (entries[0].0, a.2))
    };
    Some(Pair {
        joint: a.0,
        cos_at: c,
        sin_at: s,
    })
}

/// The Euler pattern of a wrist: the middle entry (i, j) = sign·trig(qm), the other entries of
/// row i give one outer joint, those of column j the other (absent for a single row).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Euler {
    pub(crate) middle: Symbol,
    pub(crate) at: (usize, usize),
    pub(crate) trig: Trig,
    pub(crate) sign: i64,
    /// From row i (indices are columns).
    pub(crate) row: Pair,
    /// From column j (indices are rows); `None` for a pattern in one row.
    pub(crate) col: Option<Pair>,
}

impl Euler {
    /// The set's name: ZYZ when the middle entry is a cosine (the outer axes line up when the
    /// middle angle is 0 or 180°), ZYX when it is a sine (they line up at ±90°).
    pub(crate) fn name(&self) -> &'static str {
        match self.trig {
            Trig::Cos => "ZYZ",
            Trig::Sin => "ZYX",
        }
    }

    /// The function of qm in the row and column entries: sin qm for a cosine in the middle.
    pub(crate) fn outer_trig(&self) -> Trig {
        self.trig.other()
    }
}

/// Finds the Euler pattern in a 3×3 rotation of the joints `qa`, `qm`, `qb` (the middle one
/// `qm`), checked entry by entry exactly.
pub(crate) fn find_euler(r: &Matrix<Poly>, qa: &Symbol, qm: &Symbol, qb: &Symbol) -> Option<Euler> {
    for i in 0..3 {
        for j in 0..3 {
            let Some((trig, sign)) = single(r.get(i, j), qm) else {
                continue;
            };
            let u = trig.other();
            let cols: Vec<usize> = (0..3).filter(|c| *c != j).collect();
            let rows: Vec<usize> = (0..3).filter(|r| *r != i).collect();
            let Some(row) = pair(
                [(cols[0], r.get(i, cols[0])), (cols[1], r.get(i, cols[1]))],
                qm,
                u,
                &[qa, qb],
            ) else {
                continue;
            };
            let other = if &row.joint == qa { qb } else { qa };
            let Some(col) = pair(
                [(rows[0], r.get(rows[0], j)), (rows[1], r.get(rows[1], j))],
                qm,
                u,
                &[other],
            ) else {
                continue;
            };
            return Some(Euler {
                middle: qm.clone(),
                at: (i, j),
                trig,
                sign,
                row,
                col: Some(col),
            });
        }
    }
    None
}

/// Finds the pattern in one row of three entries in the joints `qm` (the middle one) and `qx`.
pub(crate) fn find_row(v: &[Poly; 3], qm: &Symbol, qx: &Symbol) -> Option<Euler> {
    for j in 0..3 {
        let Some((trig, sign)) = single(&v[j], qm) else {
            continue;
        };
        let cols: Vec<usize> = (0..3).filter(|c| *c != j).collect();
        let Some(row) = pair(
            [(cols[0], &v[cols[0]]), (cols[1], &v[cols[1]])],
            qm,
            trig.other(),
            &[qx],
        ) else {
            continue;
        };
        return Some(Euler {
            middle: qm.clone(),
            at: (0, j),
            trig,
            sign,
            row,
            col: None,
        });
    }
    None
}

/// The middle joint at numbers: u(qm) = σ·√(e₁² + e₂²) from the two other entries of the row
/// (σ = ±1, the two wrist branches), trig(qm) = sign·e_middle. Returns (cos qm, sin qm, u).
pub(crate) fn middle(e: &Euler, entry: &Val, others: [&Val; 2], sigma: i64) -> (Val, Val, Val) {
    let u = others[0].square().add(&others[1].square()).sqrt();
    let u = if sigma < 0 { u.neg() } else { u };
    let t = if e.sign < 0 {
        entry.neg()
    } else {
        entry.clone()
    };
    match e.trig {
        Trig::Cos => (t, u.clone(), u),
        Trig::Sin => (u.clone(), t, u),
    }
}

/// An outer joint at numbers from its pair, given u(qm) ≠ 0: cos qx = e_cos/(σ_c·u),
/// sin qx = e_sin/(σ_s·u).
pub(crate) fn outer(p: &Pair, at: &dyn Fn(usize) -> Val, u: &Val) -> (Val, Val) {
    let signed = |(i, s): (usize, i64)| {
        let v = at(i).div(u);
        if s < 0 { v.neg() } else { v }
    };
    (signed(p.cos_at), signed(p.sin_at))
}

/// A joint read off its own link matrix: the entry that is ±cos q and the one that is ±sin q.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct SingleJoint {
    pub(crate) q: Symbol,
    pub(crate) cos_at: (usize, usize, i64),
    pub(crate) sin_at: (usize, usize, i64),
}

pub(crate) fn find_single(a: &Matrix<Poly>, q: &Symbol) -> Option<SingleJoint> {
    let (mut c, mut s) = (None, None);
    for i in 0..3 {
        for j in 0..3 {
            match single(a.get(i, j), q) {
                Some((Trig::Cos, sg)) if c.is_none() => c = Some((i, j, sg)),
                Some((Trig::Sin, sg)) if s.is_none() => s = Some((i, j, sg)),
                _ => {}
            }
        }
    }
    Some(SingleJoint {
        q: q.clone(),
        cos_at: c?,
        sin_at: s?,
    })
}

/// A canonical form with the cosine and sine of the joint `q` replaced by numbers.
pub(crate) fn at_angle(p: &Poly, q: &Symbol, c: &Number, s: &Number) -> Poly {
    let (ca, sa) = (cos_atom(q), sin_atom(q));
    let mut out = Poly::zero();
    for (m, k) in p.terms() {
        let mut coef = k.clone();
        let mut rest = Vec::new();
        for (a, e) in &m.0 {
            if a == &ca {
                coef = &coef * &c.pow(*e as u32);
            } else if a == &sa {
                coef = &coef * &s.pow(*e as u32);
            } else {
                rest.push((a.clone(), *e));
            }
        }
        out = out.add(&Poly::from_terms([(Monomial(rest), coef)]));
    }
    out
}

/// Where the wrist lines up (u(qm) = 0, with trig(qm) = τ): the outer joints move as one, and
/// the 2×2 block of R off the middle row and column is a rotation by one angle
/// F = n_a·qa + n_b·qb + const. The block entries that are ±cos F and ±sin F.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Lined {
    /// trig(qm) there: +1 or −1.
    pub(crate) tau: i64,
    pub(crate) form: AngleForm,
    pub(crate) cos_at: (usize, usize, i64),
    pub(crate) sin_at: (usize, usize, i64),
}

/// Finds, for τ = ±1, the angle the outer joints turn together by when the wrist lines up.
pub(crate) fn find_lined(r: &Matrix<Poly>, e: &Euler, qa: &Symbol, qb: &Symbol) -> Vec<Lined> {
    let mut out = Vec::new();
    for tau in [1i64, -1] {
        let t = Number::from_int(tau);
        let (c, s) = match e.trig {
            Trig::Cos => (t, Number::zero()),
            Trig::Sin => (Number::zero(), t),
        };
        let block: Vec<(usize, usize, Poly)> = (0..3)
            .filter(|i| *i != e.at.0)
            .flat_map(|i| (0..3).filter(move |j| *j != e.at.1).map(move |j| (i, j)))
            .map(|(i, j)| (i, j, at_angle(r.get(i, j), &e.middle, &c, &s)))
            .collect();
        'forms: for nb in [1i64, -1] {
            for quarter in 0..4 {
                let form = AngleForm::of_symbols(vec![(qa.clone(), 1), (qb.clone(), nb)])
                    .add_scaled(
                        &AngleForm::degrees(num_rational::BigRational::from_integer(
                            (90 * quarter).into(),
                        )),
                        1,
                    )
                    .expect("small");
                let (Ok(cf), Ok(sf)) = (Poly::cos(&form), Poly::sin(&form)) else {
                    continue;
                };
                let find = |target: &Poly| {
                    block.iter().find_map(|(i, j, p)| {
                        if p == target {
                            Some((*i, *j, 1))
                        } else if p == &target.neg() {
                            Some((*i, *j, -1))
                        } else {
                            None
                        }
                    })
                };
                if let (Some(ca), Some(sa)) = (find(&cf), find(&sf)) {
                    out.push(Lined {
                        tau,
                        form,
                        cos_at: ca,
                        sin_at: sa,
                    });
                    break 'forms;
                }
            }
        }
    }
    out
}

/// Whether u(qm) vanishes at numbers: exactly when its square is exact, else within `tol`.
pub(crate) fn lined_up(u2: &Val, tol: f64) -> bool {
    u2.sign(tol * tol) == Ordering::Equal
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn rz_ry_rz() -> Matrix<Poly> {
        // Rz(a)·Ry(b)·Rz(c)
        let rows = [
            [
                "cos(a)*cos(b)*cos(c) - sin(a)*sin(c)",
                "-cos(a)*cos(b)*sin(c) - sin(a)*cos(c)",
                "cos(a)*sin(b)",
            ],
            [
                "sin(a)*cos(b)*cos(c) + cos(a)*sin(c)",
                "-sin(a)*cos(b)*sin(c) + cos(a)*cos(c)",
                "sin(a)*sin(b)",
            ],
            ["-sin(b)*cos(c)", "sin(b)*sin(c)", "cos(b)"],
        ];
        Matrix::from_rows(
            rows.iter()
                .map(|r| {
                    r.iter()
                        .map(|e| value(e).unwrap().expand().unwrap())
                        .collect()
                })
                .collect(),
        )
    }

    #[test]
    fn the_zyz_pattern_is_found_and_solved() {
        let (a, b, c) = (Symbol::new("a"), Symbol::new("b"), Symbol::new("c"));
        let r = rz_ry_rz();
        let e = find_euler(&r, &a, &b, &c).unwrap();
        assert_eq!(
            (e.at, e.trig, e.sign, e.name()),
            ((2, 2), Trig::Cos, 1, "ZYZ")
        );
        assert_eq!(e.row.joint, c);
        assert_eq!(e.col.as_ref().unwrap().joint, a);
        // At a = 0.3, b = 0.7, c = −1.1 the pattern gives the angles back (σ = +1).
        let (av, bv, cv) = (0.3f64, 0.7f64, -1.1f64);
        let val = |i: usize, j: usize| {
            Val::float(r.get(i, j).eval(&|s: &Symbol| match s.name() {
                "a" => av,
                "b" => bv,
                _ => cv,
            }))
        };
        let (cm, sm, u) = middle(&e, &val(2, 2), [&val(2, 0), &val(2, 1)], 1);
        assert!((sm.float.atan2(cm.float) - bv).abs() < 1e-14);
        let (cc, sc) = outer(&e.row, &|j| val(2, j), &u);
        assert!((sc.float.atan2(cc.float) - cv).abs() < 1e-14);
        let (ca, sa) = outer(e.col.as_ref().unwrap(), &|i| val(i, 2), &u);
        assert!((sa.float.atan2(ca.float) - av).abs() < 1e-14);
        // Lined up at b = 0 the block is a rotation by a + c, at b = 180° by a − c.
        let lined = find_lined(&r, &e, &a, &c);
        let forms: Vec<String> = lined.iter().map(|l| l.form.sympy()).collect();
        assert_eq!(forms, ["a + c", "a - c"]);
    }
}
