//! The derivation of a rotation-sequence problem: the product of the principal rotations in
//! the order of the rule, checked exactly (and R^T R = I) and numerically, and for a numeric
//! result the ZYZ Euler and roll–pitch–yaw angles, each solution rebuilt.

use serde::Serialize;
use serde_json::Value;

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::Poly;
use crate::kinds::common::legend::abbreviations;
use crate::kinds::kind::Derivation;
use crate::kinds::rotation_sequence::input::RotationSequence;
use crate::kinematics::euler::{Convention, Extraction, extract};
use crate::verify::models::{angle, bounded, rotation_bounded, sequence_bounded};
use crate::verify::rounding::Bounded;
use crate::kinematics::rotation::Axes;
use crate::print::latex::{Legend, LegendEntry};
use crate::solution::SolveError;
use crate::solution::present::{matrix_json, matrix_values};
use crate::verify::{Tally, symbols_of};

/// The derived rotation; its JSON is the `results` of the page.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct RotationResult {
    pub(crate) axes: Axes,
    /// The rotations (1-based) in the order of the product.
    pub(crate) order: Vec<usize>,
    /// The rotation in SymPy syntax, and its values when it has no symbol.
    pub(crate) rotation: Value,
    pub(crate) rotation_value: Value,
    /// Each abbreviation of the page and its definition in SymPy syntax.
    #[serde(serialize_with = "abbreviations")]
    pub(crate) abbreviations: Vec<LegendEntry>,
    /// The angles of a numeric rotation.
    pub(crate) euler: Option<Euler>,
    /// Each principal rotation, in the order they are made.
    #[serde(skip)]
    pub(crate) factors: Vec<Matrix<Expr>>,
    /// The rotation in textbook form.
    #[serde(skip)]
    pub(crate) closed: Matrix<Expr>,
    /// The extracted angles (none for a rotation with symbols).
    #[serde(skip)]
    pub(crate) extractions: Vec<Extraction>,
    /// The abbreviations of every matrix shown.
    #[serde(skip)]
    pub(crate) legend: Legend,
}

/// The ZYZ Euler and roll–pitch–yaw angles of a numeric rotation.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct Euler {
    pub(crate) zyz: EulerAngles,
    pub(crate) roll_pitch_yaw: EulerAngles,
}

/// The angles of one convention.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct EulerAngles {
    /// Only one solution is listed: one angle is free (set to 0).
    pub(crate) singular: bool,
    pub(crate) solutions: Vec<EulerSolution>,
}

/// One set of angles: in degrees, rounded to 12 decimals, and exactly when they are exact.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct EulerSolution {
    pub(crate) degrees: Vec<f64>,
    pub(crate) exact: Option<Vec<String>>,
}

impl EulerAngles {
    fn of(e: &Extraction) -> EulerAngles {
        EulerAngles {
            singular: e.singular,
            solutions: e
                .solutions
                .iter()
                .map(|s| EulerSolution {
                    degrees: s
                        .radians
                        .iter()
                        .map(|x| crate::kinds::ik_steps::round12(x.to_degrees()))
                        .collect(),
                    exact: s
                        .exact
                        .as_ref()
                        .map(|f| f.iter().map(|a| a.sympy()).collect()),
                })
                .collect(),
        }
    }
}

/// Derives and verifies a rotation-sequence problem.
pub(crate) fn derive(p: &RotationSequence) -> Result<Derivation<RotationResult>, SolveError> {
    let seq = &p.sequence;
    let factors = seq.factors();
    let (symbols, angles) = symbols_of(factors.iter().flat_map(Matrix::entries));
    let mut tally = Tally::default();
    let canonical = seq
        .canonical()
        .map_err(SolveError::Product)?;
    let r = canonical.compact();
    tally.closed(&r, &canonical)?;
    tally.same(
        &canonical
            .transpose()
            .mul(&canonical)
            .map_err(SolveError::Product)?,
        &Matrix::<Poly>::identity(3),
    )?;

    let mut all: Vec<&Expr> = r.entries().collect();
    all.extend(factors.iter().flat_map(Matrix::entries));
    let legend = Legend::for_exprs(all);

    // The angles of a numeric result.
    let numeric: Option<Matrix<Number>> =
        canonical.try_map(|p: &Poly| p.as_constant().ok_or(())).ok();
    let extractions: Vec<Extraction> = match &numeric {
        Some(m) => [Convention::Zyz, Convention::RollPitchYaw]
            .into_iter()
            .map(|c| extract(m, c))
            .collect(),
        None => Vec::new(),
    };

    // The verification: nalgebra's rotations composed by the rule, and the angles rebuilt.
    let rots: Vec<(
        crate::kinematics::rotation::Axis,
        crate::algebra::angle::AngleForm,
    )> = seq.rotations.clone();
    let axes = seq.axes;
    let r2 = r.clone();
    let ex = extractions.clone();
    let verification = tally.numeric(&symbols, &angles, &|value| {
        let list: Vec<_> = rots.iter().map(|(a, f)| (*a, angle(f, value))).collect();
        let num = sequence_bounded(axes, &list);
        let mut pairs = vec![(bounded(&r2, value), num.clone())];
        for e in &ex {
            for s in &e.solutions {
                let ax = e.convention.axes();
                let turn = |k: usize| rotation_bounded(ax[k], Bounded::exact(s.radians[k]));
                pairs.push((num.clone(), turn(0).mul(&turn(1)).mul(&turn(2))));
            }
        }
        pairs
    })?;

    let of = |c: Convention| extractions.iter().find(|e| e.convention == c);
    let euler = match (of(Convention::Zyz), of(Convention::RollPitchYaw)) {
        (Some(zyz), Some(rpy)) => Some(Euler {
            zyz: EulerAngles::of(zyz),
            roll_pitch_yaw: EulerAngles::of(rpy),
        }),
        _ => None,
    };
    let result = RotationResult {
        axes: seq.axes,
        order: seq.product_order().iter().map(|i| i + 1).collect(),
        rotation: matrix_json(&r),
        rotation_value: matrix_values(&r),
        abbreviations: legend.entries(),
        euler,
        factors,
        closed: r,
        extractions,
        legend,
    };
    Ok(Derivation::verified(result, verification))
}
