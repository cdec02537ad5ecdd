//! The derivation of a transform-2d problem: each operation's stages and homogeneous matrix,
//! the points after every stage, the composite, the inverse if asked, and their checks (the
//! composite applied at once against the stages one by one, M⁻¹M = MM⁻¹ = I, and an
//! independent floating-point model).

use serde::Serialize;

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinds::kind::Derivation;
use crate::kinds::transform_2d::input::Transform2d;
use crate::kinds::transform_2d::ops_page::op_exprs;
use crate::verify::models::{Approx, bounded, bounded_point, op2d_bounded};
use crate::kinematics::transform2d::{Op, Part, column, composite};
use crate::solution::SolveError;
use crate::verify::{Tally, symbols_of};
use crate::solution::present::{
    LabelledPoint, ser_matrix, ser_matrix_values, ser_opt_matrix,
};

/// The results of a transform-2d problem; the JSON `results`.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct Transformed {
    pub(crate) shape: ShapeResult,
    pub(crate) operations: Vec<OpResult>,
    /// M, the composite: the last operation's matrix leftmost.
    #[serde(serialize_with = "ser_matrix")]
    pub(crate) composite: Matrix<Expr>,
    /// M again, written as numbers (null if it has symbols).
    #[serde(serialize_with = "ser_matrix_values")]
    pub(crate) composite_value: Matrix<Expr>,
    /// The images, labelled with a prime.
    pub(crate) images: Vec<LabelledPoint>,
    /// M⁻¹, if asked for.
    #[serde(serialize_with = "ser_opt_matrix")]
    pub(crate) inverse: Option<Matrix<Expr>>,
    /// Each operation's inverse matrix, in the operations' order, if the inverse was asked for.
    #[serde(skip)]
    pub(crate) inverses: Vec<Matrix<Expr>>,
    /// The symbols inside a sine or cosine (the figure's values are written in degrees).
    #[serde(skip)]
    pub(crate) angles: Vec<Symbol>,
}

/// The shape as given.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct ShapeResult {
    pub(crate) polygon: bool,
    pub(crate) points: Vec<LabelledPoint>,
}

/// What an operation is, as JSON names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum OpKind {
    Translate,
    Rotate,
    Scale,
    Shear,
    Reflect,
}

impl OpKind {
    pub(crate) fn of(op: &Op) -> OpKind {
        match op {
            Op::Translate { .. } => OpKind::Translate,
            Op::Rotate { .. } => OpKind::Rotate,
            Op::Scale { .. } => OpKind::Scale,
            Op::Shear { .. } => OpKind::Shear,
            Op::Reflect(_) => OpKind::Reflect,
        }
    }
}

/// A stage of an operation, as JSON names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum StagePart {
    ToOrigin,
    Main,
    Back,
}

impl From<Part> for StagePart {
    fn from(p: Part) -> Self {
        match p {
            Part::ToOrigin => StagePart::ToOrigin,
            Part::Main => StagePart::Main,
            Part::Back => StagePart::Back,
        }
    }
}

/// One operation: its homogeneous matrix, its 2×2 matrix if it is linear, and its stages.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct OpResult {
    pub(crate) op: OpKind,
    /// Hₖ, the homogeneous 3×3 matrix (the product of the stages).
    #[serde(serialize_with = "ser_matrix")]
    pub(crate) matrix: Matrix<Expr>,
    /// The 2×2 matrix, if the operation is linear (about the origin).
    #[serde(serialize_with = "ser_opt_matrix")]
    pub(crate) linear: Option<Matrix<Expr>>,
    pub(crate) stages: Vec<StageResult>,
    /// The 2×2 matrix of the operation about the origin (also for one about a pivot), if that
    /// is linear.
    #[serde(skip)]
    pub(crate) about_origin: Option<Matrix<Expr>>,
}

/// One stage of an operation: its matrix and every point after it.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct StageResult {
    pub(crate) part: StagePart,
    #[serde(serialize_with = "ser_matrix")]
    pub(crate) matrix: Matrix<Expr>,
    pub(crate) points: Vec<LabelledPoint>,
}

/// The expressions a problem is written with: the shape's coordinates and the operations'.
pub(crate) fn problem_exprs(p: &Transform2d) -> Vec<Expr> {
    let mut exprs: Vec<Expr> = p
        .shape
        .points
        .iter()
        .flat_map(|(_, q)| q.iter().cloned())
        .collect();
    for op in &p.ops {
        exprs.extend(op_exprs(op));
    }
    exprs
}

/// Derives and verifies a transform-2d problem.
pub(crate) fn derive(p: &Transform2d) -> Result<Derivation<Transformed>, SolveError> {
    let ops = &p.ops;
    let exprs = problem_exprs(p);
    let (symbols, angles) = symbols_of(&exprs);
    let mut tally = Tally::default();

    // The matrices: each operation's stages and its product, and the composite.
    let canon: Vec<Matrix<Poly>> = ops.iter().map(Op::canonical).collect::<Result<_, _>>()?;
    let homog: Vec<Matrix<Expr>> = canon.iter().map(Matrix::compact).collect();
    for (h, c) in homog.iter().zip(&canon) {
        tally.closed(h, c)?;
    }
    let m_canon = composite(ops)?;
    let m = m_canon.compact();
    tally.closed(&m, &m_canon)?;

    // The points through every stage, one after another; then the composite applied at once.
    let mut tracks: Vec<Vec<Matrix<Poly>>> = Vec::new();
    let mut images: Vec<[Expr; 2]> = Vec::new();
    for (_, q) in &p.shape.points {
        let mut col = column(q)?;
        let mut track = Vec::new();
        for op in ops {
            for s in op.stages() {
                col = s.matrix.expand()?.mul(&col)?;
                track.push(col.clone());
            }
        }
        let at_once = m_canon.mul(&column(q)?)?;
        tally.same(&at_once, &col)?;
        images.push([
            crate::algebra::compact::compact(at_once.get(0, 0)),
            crate::algebra::compact::compact(at_once.get(1, 0)),
        ]);
        tracks.push(track);
    }

    let inverse = if p.inverse {
        let invs: Vec<Matrix<Expr>> = ops
            .iter()
            .map(|o| o.inverse().map_err(SolveError::Inverse))
            .collect::<Result<_, _>>()?;
        let mut mi = Matrix::<Poly>::identity(3);
        for h in &invs {
            mi = mi.mul(&h.expand()?)?;
        }
        tally.same(&mi.mul(&m_canon)?, &Matrix::<Poly>::identity(3))?;
        tally.same(&m_canon.mul(&mi)?, &Matrix::<Poly>::identity(3))?;
        Some((invs, mi.compact()))
    } else {
        None
    };

    // The operations, stage by stage, with the points after each stage.
    let mut operations = Vec::with_capacity(ops.len());
    let mut at = 0;
    for (op, h) in ops.iter().zip(&homog) {
        let linear = match op.linear() {
            Some(l) => Some(l.expand()?.compact()),
            None => None,
        };
        let about_origin = match op.about_origin().linear() {
            Some(l) => Some(l.expand()?.compact()),
            None => None,
        };
        let mut stages = Vec::new();
        for s in op.stages() {
            let points = p
                .shape
                .points
                .iter()
                .zip(&tracks)
                .map(|((l, _), tr)| {
                    let c = &tr[at];
                    LabelledPoint::new(
                        l.clone(),
                        &[crate::algebra::compact::compact(c.get(0, 0)), crate::algebra::compact::compact(c.get(1, 0))],
                    )
                })
                .collect();
            stages.push(StageResult {
                part: s.part.into(),
                matrix: s.matrix.expand()?.compact(),
                points,
            });
            at += 1;
        }
        operations.push(OpResult {
            op: OpKind::of(op),
            matrix: h.clone(),
            linear,
            stages,
            about_origin,
        });
    }

    // The verification: the nalgebra model of each operation, composed and applied.
    let pts = p.shape.points.clone();
    let inv_m = inverse.as_ref().map(|(_, mi)| mi.clone());
    let verification = tally.numeric(&symbols, &angles, &|value| {
        let mut num = Approx::exact(nalgebra::DMatrix::identity(3, 3));
        let mut pairs = Vec::new();
        for (op, h) in ops.iter().zip(&homog) {
            let o = op2d_bounded(op, value);
            pairs.push((bounded(h, value), o.clone()));
            num = o.mul(&num);
        }
        pairs.push((bounded(&m, value), num.clone()));
        for ((_, q), img) in pts.iter().zip(&images) {
            let v = num.mul(&bounded_point(q, Some(1.0), value)).rows(2);
            pairs.push((bounded_point(img, None, value), v));
        }
        if let Some(mi) = &inv_m {
            pairs.push((bounded(mi, value), num.inverse()));
        }
        pairs
    })?;

    let (inverses, inverse) = match inverse {
        Some((invs, mi)) => (invs, Some(mi)),
        None => (Vec::new(), None),
    };
    let result = Transformed {
        shape: ShapeResult {
            polygon: p.shape.polygon,
            points: p
                .shape
                .points
                .iter()
                .map(|(l, q)| LabelledPoint::new(l.clone(), q))
                .collect(),
        },
        operations,
        composite: m.clone(),
        composite_value: m,
        images: p
            .shape
            .points
            .iter()
            .zip(images)
            .map(|((l, _), img)| LabelledPoint::new(format!("{l}'"), &img))
            .collect(),
        inverse,
        inverses,
        angles,
    };
    Ok(Derivation::verified(result, verification))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_and_kinds_are_named_as_the_json_names_them() {
        let names = serde_json::to_value([StagePart::ToOrigin, StagePart::Main, StagePart::Back])
            .unwrap();
        assert_eq!(names, serde_json::json!(["to-origin", "main", "back"]));
        let op = Op::Shear {
            x: Some(Expr::int(2)),
            y: None,
        };
        assert_eq!(serde_json::to_value(OpKind::of(&op)).unwrap(), "shear");
    }

    #[test]
    fn an_image_at_the_origin_is_verified() {
        // 180° about (2, −1) takes (0, 2) to (4, −4); the translation by (−4, 4) brings it to
        // the origin, which floating point computes as about 10⁻¹⁶.
        let text = "title = \"t\"\nkind = \"transform-2d\"\n[shape]\npoints = [[\"0\", \"2\"]]\n\
                    [[operations]]\nop = \"rotate\"\nangle = \"180deg\"\nabout = [\"2\", \"-1\"]\n\
                    [[operations]]\nop = \"translate\"\nby = [\"-4\", \"4\"]\n";
        let Ok(crate::kinds::Problem::Transform2d(l)) = crate::kinds::parse("t.toml", text) else {
            panic!("the problem loads");
        };
        let d = derive(&l.problem).expect("verified");
        assert_eq!(
            serde_json::to_value(&d.result.images).unwrap()[0]["coords"],
            serde_json::json!(["0", "0"])
        );
    }

    #[test]
    fn a_product_beyond_the_budget_is_a_typed_refusal() {
        let mut text = "title = \"t\"\nkind = \"transform-2d\"\n[shape]\npoints = [[\"x+y+z\", \"w\"]]\n"
            .to_string();
        for i in 0..4 {
            text.push_str(&format!(
                "[[operations]]\nop = \"rotate\"\nangle = \"t{i} + u{i} + v{i}\"\nabout = [\"p{i}\", \"q{i}\"]\n"
            ));
        }
        let Ok(crate::kinds::Problem::Transform2d(l)) = crate::kinds::parse("t.toml", &text) else {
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
