//! The derivation of a jacobian problem: the geometric Jacobian from the joint axes, checked
//! against the derivative of the closed-form position and by central differences; the
//! determinant of a square block, checked to expand back, and the factors where it vanishes.

use serde::Serialize;

use crate::algebra::expr::Expr;
use crate::algebra::poly::TooLarge;
use crate::kinds::common::legend::abbreviations;
use crate::kinds::jacobian::problem::Jacobian;
use crate::kinds::kind::Derivation;
use crate::kinematics::dh::Convention;
use crate::kinematics::jacobian::{
    JacobianError, SquareBlock, jacobian_of, singular_factors, square_block, square_rows,
};
use crate::print::latex::{Legend, LegendEntry};
use crate::print::sympy::sympy;
use crate::solution::SolveError;
use crate::verify::{SAMPLES, Verification};

/// The derived Jacobian; its JSON is the `results` of the page.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct JacobianResult {
    pub(crate) robot: Option<String>,
    pub(crate) convention: Convention,
    /// The joint variables, one a column.
    pub(crate) variables: Vec<String>,
    /// The compacted Jacobian, row by row, in SymPy syntax.
    pub(crate) jacobian: Vec<Vec<String>>,
    /// The compacted determinant of the square block, if there is one small enough.
    pub(crate) determinant: Option<String>,
    /// The rows of the square block (0-based), if its determinant was taken.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) determinant_rows: Option<Vec<usize>>,
    /// Each abbreviation of the page and its definition in SymPy syntax.
    #[serde(serialize_with = "abbreviations")]
    pub(crate) abbreviations: Vec<LegendEntry>,
    /// The Jacobian with its axes, compact and canonical.
    #[serde(skip)]
    pub(crate) jacobian_matrix: crate::kinematics::jacobian::Jacobian,
    /// Each joint's axis z and origin o, compacted, six entries a joint.
    #[serde(skip)]
    pub(crate) axes: Vec<Expr>,
    /// The position of the point whose velocity J gives: the tool frame's origin in the world
    /// frame (p_n without base and tool frames).
    #[serde(skip)]
    pub(crate) position: [Expr; 3],
    /// Each revolute column's cross product z × (p − o), worked and proven, or why not.
    #[serde(skip)]
    pub(crate) crosses: super::cross::Crosses,
    /// The base and tool matrices, shown when given.
    #[serde(skip)]
    pub(crate) world: crate::kinematics::dh::World,
    /// The square block and its determinant: none when the Jacobian has no square block, an
    /// error when its determinant is too large to expand.
    #[serde(skip)]
    pub(crate) block: Option<Result<(Vec<usize>, SquareBlock), TooLarge>>,
    /// The determinant's factors, constant included, with their meanings: their product is
    /// the determinant ([`super::singular`]).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub(crate) singularities: Vec<super::singular::SingularJson>,
    /// With no square block: the maximal minors, all of which vanish where the rank drops.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub(crate) rank_conditions: Vec<String>,
    #[serde(skip)]
    pub(crate) named: Option<super::singular::Named>,
    #[serde(skip)]
    pub(crate) minors: Option<super::singular::Minors>,
    /// The factors of the determinant that vanish for some joint values.
    #[serde(skip)]
    pub(crate) singular: Vec<Expr>,
    /// Whether every axis is a constant z axis (a planar chain).
    #[serde(skip)]
    pub(crate) planar: bool,
    /// The abbreviations of every expression shown.
    #[serde(skip)]
    pub(crate) legend: Legend,
    /// The tool's twist J q̇ (v, then ω) of `[joint_rates]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) twist: Option<Vec<String>>,
    /// The joint rates of `[twist]`; in symbols, their numerators over `joint_rates_denominator`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) joint_rates: Option<Vec<String>>,
    /// The denominator of the joint rates in symbols (det B, or det(B Bᵀ)).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) joint_rates_denominator: Option<String>,
    /// The joint torques Jᵀ F of `[wrench]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) torques: Option<Vec<String>>,
    /// τ·q̇ = F·v, when both rates and a wrench are given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) virtual_work: Option<String>,
    /// The manipulability ellipses of a planar arm at the configuration.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) ellipses: Option<EllipsesJson>,
    #[serde(skip)]
    pub(crate) motion: super::velocity::MotionResult,
}

/// The ellipses of a planar arm in the JSON.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct EllipsesJson {
    /// det(J Jᵀ) of the position rows, exact.
    pub(crate) det_jjt: String,
    /// √det(J Jᵀ).
    pub(crate) manipulability: f64,
    /// The eigenvalues of J Jᵀ, largest first, and their unit eigenvectors.
    pub(crate) eigenvalues: [f64; 2],
    pub(crate) eigenvectors: [[f64; 2]; 2],
    /// The semi-axes of the velocity ellipse (√λ) and of the force ellipse (1/√λ).
    pub(crate) velocity_axes: [f64; 2],
    pub(crate) force_axes: [f64; 2],
}

/// A float of the JSON at 9 decimals, so that the last bits of a platform's arithmetic do not
/// show.
fn rounded(x: f64) -> f64 {
    (x * 1e9).round() / 1e9
}

/// Each expression as SymPy text, read back.
fn sympy_all(v: &[Expr]) -> Vec<String> {
    v.iter()
        .map(|e| {
            let s = sympy(e);
            crate::print::audit::sympy_printed(e, &s);
            s
        })
        .collect()
}

/// Derives and verifies a jacobian problem.
pub(crate) fn derive(p: &Jacobian) -> Result<Derivation<JacobianResult>, SolveError> {
    let chain = &p.chain;
    let fwd = chain.forward().map_err(SolveError::Product)?;
    // The point whose velocity J gives: the tool frame's origin in the world frame (the last
    // DH frame's origin in the base frame without base and tool frames).
    let world = fwd.world(&p.ends).map_err(SolveError::Product)?;
    let j = jacobian_of(chain, &p.ends, &fwd, &world).map_err(|e| match e {
        JacobianError::Product(e) => SolveError::Product(e),
        JacobianError::Disagree(d) => SolveError::Disagree(d),
    })?;
    // Every compacted entry expands back to the canonical Jacobian (in the chain's angle
    // basis, where it was derived).
    let basis = &j.basis;
    let (entries, terms) =
        crate::verify::exact(&j.compact.map(|e| basis.to_basis(e)), &j.canonical)?;
    let fd_error = crate::verify::finite_differences(chain, &p.ends, &j, SAMPLES)?;
    let n = j.axes.len();
    let t = world.transform();
    let block = square_rows(&j).map(|rows| square_block(&j, &rows).map(|b| (rows, b)));
    // The determinant the page prints (and reads singularities from) is checked too: its
    // compact form must expand back to the exact determinant of the verified Jacobian.
    if let Some(Ok((_, b))) = &block {
        let back = b
            .basis
            .to_basis(&b.det_compact)
            .expand()
            .map_err(SolveError::Determinant)?;
        if back != b.det {
            return Err(SolveError::DeterminantMismatch);
        }
        // And numerically against the determinant of the verified Jacobian's block.
        crate::verify::determinant(chain, &p.ends, &j, &b.rows, &b.det_compact, SAMPLES)?;
    }

    // The factors are named in the joint angles: the verified determinant written there.
    let named = match &block {
        Some(Ok((rows, b))) => {
            let det = b
                .basis
                .to_joint_angles(&b.det)
                .map_err(SolveError::Determinant)?;
            Some(super::singular::name(p, &j, rows, &det)?)
        }
        _ => None,
    };
    let minors = match &block {
        None => super::singular::minors(p, &j),
        _ => None,
    };
    let shown = super::singular::shown(named.as_ref(), minors.as_ref());

    let zs: Vec<Expr> = j
        .axes
        .iter()
        .flat_map(|a| {
            a.z.iter()
                .chain(&a.origin)
                .map(|p| crate::algebra::compact::compact_mapped(p, &|f| basis.joint_form_of(f)))
        })
        .collect();
    let position = [t.get(0, 3).clone(), t.get(1, 3).clone(), t.get(2, 3).clone()];
    let crosses = super::cross::derive(&j, &world)?;
    let cross_shown = super::cross::shown(&crosses);
    let mut all: Vec<&Expr> = j.compact.entries().collect();
    all.extend(&cross_shown);
    all.extend(&zs);
    all.extend(&position);
    for m in world.base.iter().chain(&world.tool) {
        all.extend(m.entries());
    }
    if let Some(Ok((_, b))) = &block {
        all.push(&b.det_compact);
    }
    all.extend(&shown);
    let motion = super::velocity::derive(p, &j)?;
    let motion_shown = motion.shown();
    all.extend(&motion_shown);
    let legend = Legend::for_exprs(all);

    let vars = chain.variables();
    let singular = match &block {
        Some(Ok((_, b))) => singular_factors(&b.det_compact, &vars),
        _ => Vec::new(),
    };
    let planar = j
        .axes
        .iter()
        .all(|a| a.z[0].is_zero() && a.z[1].is_zero() && a.z[2].as_constant().is_some());
    let (determinant, determinant_rows) = match &block {
        Some(Ok((rows, b))) => (Some(sympy(&b.det_compact)), Some(rows.clone())),
        _ => (None, None),
    };
    let verification = Verification {
        exact_entries: entries + 3 * n,
        canonical_terms: terms,
        numeric_samples: SAMPLES,
        tolerance: crate::verify::FD_TOLERANCE,
        printed: 0,
        max_error: fd_error,
    };
    let result = JacobianResult {
        robot: p.robot.clone(),
        convention: chain.convention,
        variables: vars.iter().map(|v| v.name().to_string()).collect(),
        jacobian: j
            .compact
            .to_rows()
            .iter()
            .map(|r| r.iter().map(sympy).collect())
            .collect(),
        determinant,
        determinant_rows,
        abbreviations: legend.entries(),
        jacobian_matrix: j,
        axes: zs,
        crosses,
        position,
        world: world.clone(),
        block,
        singularities: named.as_ref().map(|n| n.json.clone()).unwrap_or_default(),
        rank_conditions: minors
            .as_ref()
            .map(|m| m.minors.iter().map(|x| sympy(&x.expr)).collect())
            .unwrap_or_default(),
        named,
        minors,
        singular,
        planar,
        legend,
        twist: motion.twist.as_deref().map(sympy_all),
        joint_rates: motion.rates.as_ref().map(|r| sympy_all(&r.values)),
        joint_rates_denominator: motion
            .rates
            .as_ref()
            .filter(|r| !r.numbers)
            .map(|r| sympy_all(std::slice::from_ref(&r.det)).remove(0)),
        torques: motion.torques.as_deref().map(sympy_all),
        virtual_work: motion.power.as_ref().map(|e| sympy_all(std::slice::from_ref(e)).remove(0)),
        ellipses: motion.ellipses.as_ref().map(|e| EllipsesJson {
            det_jjt: sympy_all(std::slice::from_ref(&e.det)).remove(0),
            manipulability: rounded(e.e.manipulability()),
            eigenvalues: e.e.values.map(rounded),
            eigenvectors: e.e.vectors.map(|v| v.map(rounded)),
            velocity_axes: e.e.velocity_axes().map(rounded),
            force_axes: e.e.force_axes().map(rounded),
        }),
        motion,
    };
    Ok(Derivation::verified(result, verification))
}
