//! The derivation of a frames-3d problem: ¹T₂ from the motions, the inverse ²T₁ in closed form
//! (checked both ways against ¹T₂), points mapped and mapped back (and followed motion by
//! motion about fixed axes), free and position vectors, the notes' answers compared, and the
//! independent floating-point model.

use serde::Serialize;

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::kinds::frames_3d::input::Frames3d;
use crate::kinds::frames_3d::dot_products::{self, DotProducts};
use crate::kinds::frames_3d::input::Item;
use crate::kinematics::frames::{column, compose, inverse_parts};
use crate::verify::models::{Approx, bounded, bounded_point, motions_bounded};
use crate::kinematics::rotation::{Axes, homogeneous};
use crate::kinds::kind::Derivation;
use crate::solution::SolveError;
use crate::verify::{Tally, symbols_of};
use crate::solution::present::{LabelledPoint, ser_matrix, ser_matrix_values};

/// The most canonical terms the mapped points, their stages and the vectors of one problem may
/// hold together, bounded from ¹T₂ and the coordinates before any is mapped: each is
/// compacted, printed and read back, about 25,000 terms a second.
pub(crate) const MAX_MAPPED_TERMS: usize = 50_000;

/// The results of a frames-3d problem; the JSON `results`.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct Framed {
    pub(crate) axes: Axes,
    /// ¹T₂.
    #[serde(serialize_with = "ser_matrix")]
    pub(crate) transform: Matrix<Expr>,
    /// ¹T₂ again, written as numbers (null if it has symbols).
    #[serde(serialize_with = "ser_matrix_values")]
    pub(crate) transform_value: Matrix<Expr>,
    /// ²T₁.
    #[serde(serialize_with = "ser_matrix")]
    pub(crate) inverse: Matrix<Expr>,
    /// The points, in the problem's order.
    pub(crate) points: Vec<MappedPoint>,
    /// The vectors, in the problem's order.
    pub(crate) vectors: Vec<MappedVector>,
    /// The parts of the inverse: Rᵀ and −Rᵀd.
    #[serde(skip)]
    pub(crate) rotation_t: Matrix<Expr>,
    #[serde(skip)]
    pub(crate) minus_rt_d: [Expr; 3],
    /// ¹R₂ from dot products, if asked for.
    #[serde(skip)]
    pub(crate) dot_products: Option<DotProducts>,
}

/// A point described in the other frame.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct MappedPoint {
    pub(crate) name: String,
    pub(crate) given_in: u8,
    pub(crate) given: LabelledPoint,
    pub(crate) mapped_in: u8,
    pub(crate) mapped: LabelledPoint,
    /// About fixed axes, the point after each motion (given in frame {2}, two motions or more).
    pub(crate) stages: Vec<LabelledPoint>,
    /// The notes' answer against the mapped point, coordinate by coordinate, if they give one.
    #[serde(skip)]
    pub(crate) notes: Option<[bool; 3]>,
}

/// A vector described in the other frame, as a free vector and as a position vector.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct MappedVector {
    pub(crate) name: String,
    pub(crate) given_in: u8,
    pub(crate) given: LabelledPoint,
    pub(crate) free: LabelledPoint,
    pub(crate) position: LabelledPoint,
}

/// The first three entries of a homogeneous column, textbook form.
fn xyz(c: &Matrix<Poly>) -> [Expr; 3] {
    [
        crate::algebra::compact::compact(c.get(0, 0)),
        crate::algebra::compact::compact(c.get(1, 0)),
        crate::algebra::compact::compact(c.get(2, 0)),
    ]
}

/// The notes' value agrees with the exact one to the digits written, or is a slip.
pub(crate) fn agrees(notes: &Expr, exact: &Expr) -> bool {
    if !notes.symbols().is_empty() || !exact.symbols().is_empty() {
        return notes.expand().ok() == exact.expand().ok();
    }
    let digits = match notes {
        Expr::Num(n) => n
            .as_rational()
            .and_then(|q| crate::algebra::angle::short_decimal(&q))
            .map_or(12, |s| s.split('.').nth(1).map_or(0, str::len)),
        _ => 12,
    };
    if digits == 0 {
        // A whole number is an exact claim: 4 against 4.4 is a slip, not a rounding.
        return notes.expand().ok() == exact.expand().ok();
    }
    let tol = 0.5 * 10f64.powi(-(digits as i32)) + 1e-12;
    (notes.eval(&|_| f64::NAN) - exact.eval(&|_| f64::NAN)).abs() <= tol
}

/// The expressions a problem is written with: the motions' matrices and the coordinates.
pub(crate) fn problem_exprs(p: &Frames3d) -> Vec<Expr> {
    let mut exprs: Vec<Expr> = Vec::new();
    for m in &p.motions {
        exprs.extend(m.matrix().entries().cloned());
    }
    for it in p.points.iter().chain(&p.vectors) {
        exprs.extend(it.coords.iter().cloned());
    }
    exprs
}

/// Derives and verifies a frames-3d problem.
pub(crate) fn derive(p: &Frames3d) -> Result<Derivation<Framed>, SolveError> {
    let n = p.motions.len();
    let exprs = problem_exprs(p);
    let (symbols, angles) = symbols_of(&exprs);
    let mut tally = Tally::default();

    let partials = compose(p.axes, &p.motions)?;
    let t_canon = partials
        .last()
        .ok_or(SolveError::Derivation {
            what: "a frame without motions",
        })?
        .clone();
    let t = t_canon.compact();
    tally.closed(&t, &t_canon)?;
    let (rt, minus) = inverse_parts(&t_canon)?;
    let inv_canon = homogeneous(
        &rt,
        [minus.get(0, 0), minus.get(1, 0), minus.get(2, 0)],
        Poly::zero(),
        Poly::int(1),
    );
    tally.same(&inv_canon.mul(&t_canon)?, &Matrix::<Poly>::identity(4))?;
    tally.same(&t_canon.mul(&inv_canon)?, &Matrix::<Poly>::identity(4))?;
    let inv = inv_canon.compact();
    tally.closed(&inv, &inv_canon)?;

    // The budget of the whole problem, bounded before any point is mapped: every mapped
    // point, stage and vector holds at most Σ_k |T_ik|·|c_k| terms.
    let columns: Vec<(u8, Matrix<Poly>, usize)> = p
        .points
        .iter()
        .map(|it| Ok((it.given_in, column(&it.coords, 1)?, 1)))
        .chain(p.vectors.iter().map(|it| Ok((it.given_in, column(&it.coords, 1)?, 2))))
        .collect::<Result<_, crate::algebra::poly::TooLarge>>()?;
    let mut bound = 0usize;
    for (given_in, col, copies) in &columns {
        let there = if *given_in == 2 { &t_canon } else { &inv_canon };
        let mut size = there.product_pairs(col);
        if *given_in == 2 && p.axes == Axes::Fixed && n > 1 && *copies == 1 {
            size = partials
                .iter()
                .fold(size, |s, m| s.saturating_add(m.product_pairs(col)));
        }
        bound = bound.saturating_add(size.saturating_mul(*copies));
    }
    if bound > MAX_MAPPED_TERMS {
        return Err(SolveError::Budget {
            what: format!(
                "the {} points and {} vectors, mapped between the frames,",
                p.points.len(),
                p.vectors.len()
            ),
            bound,
            limit: MAX_MAPPED_TERMS,
        });
    }

    // The motions one by one, and their inverses, to map a column motion by motion: about
    // fixed axes ¹T₂ = M_n⋯M_1 acts on a column with M_1 first, about moving axes with M_n
    // first; ²T₁ undoes them in the other order.
    let steps: Vec<(Matrix<Poly>, Matrix<Poly>)> = p
        .motions
        .iter()
        .map(|m| {
            let h = m.matrix().expand()?;
            let inv = h.htm_inverse().expect("a motion is homogeneous")?;
            Ok((h, inv))
        })
        .collect::<Result<_, crate::algebra::poly::TooLarge>>()?;
    let order: Vec<usize> = match p.axes {
        Axes::Fixed => (0..n).collect(),
        Axes::Moving => (0..n).rev().collect(),
    };
    let by_motions = |c: &Matrix<Poly>, forward: bool| -> Result<Matrix<Poly>, SolveError> {
        let mut c = c.clone();
        if forward {
            for &k in &order {
                c = steps[k].0.mul(&c)?;
            }
        } else {
            for &k in order.iter().rev() {
                c = steps[k].1.mul(&c)?;
            }
        }
        Ok(c)
    };

    // Points (w = 1): mapped, mapped back motion by motion (an independent path: the inverse
    // motions applied to the result one at a time must give the point again), and (about fixed
    // axes) followed motion by motion.
    let mut mapped: Vec<(Item, [Expr; 3], Vec<[Expr; 3]>)> = Vec::new();
    for (it, (_, col, _)) in p.points.iter().zip(&columns) {
        let there = if it.given_in == 2 {
            &t_canon
        } else {
            &inv_canon
        };
        let out = there.mul(col)?;
        tally.same(&by_motions(&out, it.given_in != 2)?, col)?;
        let mut stages = Vec::new();
        if it.given_in == 2 && p.axes == Axes::Fixed && n > 1 {
            let mut c = col.clone();
            for (h, _) in &steps {
                c = h.mul(&c)?;
                stages.push(xyz(&c));
            }
            tally.same(&c, &out)?;
        }
        mapped.push((it.clone(), xyz(&out), stages));
    }
    // Vectors: free (w = 0) and as positions (w = 1).
    let mut vectors = Vec::new();
    for it in &p.vectors {
        let there = if it.given_in == 2 {
            &t_canon
        } else {
            &inv_canon
        };
        let free = there.mul(&column(&it.coords, 0)?)?;
        let pos = there.mul(&column(&it.coords, 1)?)?;
        vectors.push((it.clone(), xyz(&free), xyz(&pos)));
    }

    // The rotation from dot products.
    let dots = if p.derive_rotation {
        Some(dot_products::derive(p, &mut tally)?)
    } else {
        None
    };

    // The verification, against nalgebra's own composition and general inverse.
    let axes = p.axes;
    let motions = p.motions.clone();
    let (t2, inv2) = (t.clone(), inv.clone());
    let pts: Vec<(Item, [Expr; 3])> = mapped
        .iter()
        .map(|(it, res, _)| (it.clone(), res.clone()))
        .collect();
    let vecs = vectors.clone();
    let verification = tally.numeric(&symbols, &angles, &|value| {
        let num = motions_bounded(axes, &motions, value);
        let ninv = num.inverse();
        let mut pairs = vec![
            (bounded(&t2, value), num.clone()),
            (bounded(&inv2, value), ninv.clone()),
        ];
        let ev = |v: &[Expr; 3]| bounded_point(v, None, value);
        let apply = |m: &Approx, v: &[Expr; 3], w: f64| {
            m.mul(&bounded_point(v, Some(w), value)).rows(3)
        };
        for (it, res) in &pts {
            let m = if it.given_in == 2 { &num } else { &ninv };
            pairs.push((ev(res), apply(m, &it.coords, 1.0)));
        }
        for (it, free, pos) in &vecs {
            let m = if it.given_in == 2 { &num } else { &ninv };
            pairs.push((ev(free), apply(m, &it.coords, 0.0)));
            pairs.push((ev(pos), apply(m, &it.coords, 1.0)));
        }
        pairs
    })?;

    let minus_e = minus.compact();
    let result = Framed {
        axes: p.axes,
        transform: t.clone(),
        transform_value: t,
        inverse: inv,
        points: mapped
            .into_iter()
            .map(|(it, res, stages)| MappedPoint {
                notes: it.notes.as_ref().map(|notes| {
                    [0, 1, 2].map(|k| agrees(&notes[k], &res[k]))
                }),
                given: LabelledPoint::new(it.name.clone(), &it.coords),
                mapped_in: 3 - it.given_in,
                mapped: LabelledPoint::new(it.name.clone(), &res),
                stages: stages
                    .iter()
                    .map(|s| LabelledPoint::new(it.name.clone(), s))
                    .collect(),
                name: it.name,
                given_in: it.given_in,
            })
            .collect(),
        vectors: vectors
            .into_iter()
            .map(|(it, free, pos)| MappedVector {
                given: LabelledPoint::new(it.name.clone(), &it.coords),
                free: LabelledPoint::new(it.name.clone(), &free),
                position: LabelledPoint::new(it.name.clone(), &pos),
                name: it.name,
                given_in: it.given_in,
            })
            .collect(),
        rotation_t: rt.compact(),
        minus_rt_d: [
            minus_e.get(0, 0).clone(),
            minus_e.get(1, 0).clone(),
            minus_e.get(2, 0).clone(),
        ],
        dot_products: dots,
    };
    Ok(Derivation::verified(result, verification))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_notes_agree_to_the_digits_they_write() {
        let e = |s: &str| crate::algebra::lower::value(s).unwrap();
        assert!(agrees(&e("1.804"), &e("1.8038")));
        assert!(!agrees(&e("1.9"), &e("1.8038")));
        // A whole number is an exact claim.
        assert!(!agrees(&e("4"), &e("4.4")));
        assert!(agrees(&e("4"), &e("4")));
    }

    #[test]
    fn a_product_beyond_the_budget_is_a_typed_refusal() {
        let mut text = "title = \"t\"\nkind = \"frames-3d\"\n[frame]\naxes = \"moving\"\n".to_string();
        for i in 0..6 {
            let axis = ["x", "y", "z"][i % 3];
            text.push_str(&format!(
                "[[frame.motions]]\nrotate = \"{axis}\"\nangle = \"t{i} + u{i} + v{i}\"\n[[frame.motions]]\ntranslate = [\"a{i}\", \"b{i}\", \"c{i}\"]\n"
            ));
        }
        let Ok(crate::kinds::Problem::Frames3d(l)) = crate::kinds::parse("t.toml", &text) else {
            panic!("the problem loads");
        };
        match derive(&l.problem) {
            Err(e @ SolveError::Product(crate::algebra::matrix::ProductError::TooLarge(_))) => {
                assert!(e.to_string().starts_with("the product is too large to expand exactly"));
            }
            other => panic!("expected the term budget, got {:?}", other.map(|_| ())),
        }
    }
}
