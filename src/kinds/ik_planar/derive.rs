//! The derivation of an ik-planar problem, as the notes derive it: direct kinematics from the
//! chain, the x² + y² identity found by the engine, the elbow angle with its two branches
//! (ABOVE/BELOW), θ1 = β − α, each branch checked by forward kinematics; or why no solution.

use serde::Serialize;

use crate::algebra::angle::AngleForm;
use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Joint, Link};
use crate::kinematics::ik::{DeriveError, PlanarIk, ShapeError, TwoLink, derive_two_link, planar_from};
use crate::kinds::ik_planar::input::{IkPlanar, joint_names};
use crate::kinds::ik_steps::{
    ElbowWork, Exactly, ReachResult, SymbolValues, Textbook, derivation_lengths, derive_error,
    elbow_steps, reach_result, textbook,
};
use crate::kinds::kind::Derivation;
use crate::print::latex::Legend;
use crate::print::sympy::sympy;
use crate::solution::SolveError;
use crate::verify::{Target, verify_ik};

/// The results of an ik-planar problem; the JSON `results`.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct PlanarResult {
    #[serde(flatten)]
    pub(crate) reach: ReachResult,
    /// The lengths as written, in SymPy syntax.
    pub(crate) links: Vec<String>,
    /// The identity the engine found: `x**2 + y**2 = …`.
    pub(crate) identity: String,
    /// What the page shows besides.
    #[serde(skip)]
    pub(crate) work: PlanarWork,
}

/// What the page of an ik-planar problem shows that the results do not carry.
#[derive(Clone, Debug)]
pub(crate) struct PlanarWork {
    /// The lengths the derivation uses (a symbol for each number), and the joint angles.
    pub(crate) lengths: Vec<Expr>,
    pub(crate) names: Vec<Symbol>,
    /// The chain's closed form.
    pub(crate) transform: Matrix<Expr>,
    /// The end orientation read off r11 = cos φ, if it is a cosine.
    pub(crate) orientation: Option<AngleForm>,
    /// The wrist point in the closed form, compacted (three links).
    pub(crate) wrist_form: Option<(Expr, Expr)>,
    /// Each length, exactly where possible and in floating point.
    pub(crate) length_values: Vec<(Option<Number>, f64)>,
    /// The target, exactly where possible and in floating point, and φ in radians.
    pub(crate) x: (Option<Number>, f64),
    pub(crate) y: (Option<Number>, f64),
    pub(crate) phi: Option<f64>,
    /// The wrist point (the target with two links), with its numbers.
    pub(crate) wrist: Exactly,
    pub(crate) two: TwoLink,
    /// The textbook's squaring and adding, each line proven.
    pub(crate) textbook: Textbook,
    pub(crate) elbow: ElbowWork,
    pub(crate) ik: PlanarIk,
    /// The joints that follow a free θ1.
    pub(crate) follows: Vec<(usize, i64)>,
    /// The abbreviations of every expression shown.
    pub(crate) legend: Legend,
}

/// The planar arm as a standard DH chain: a = L_i, α = 0, d = 0, θ = θ_i.
pub fn planar_chain(lengths: &[Expr]) -> Chain {
    let names = joint_names(lengths.len());
    let links = lengths
        .iter()
        .zip(&names)
        .map(|(l, t)| {
            Link::new(
                Joint::Revolute,
                l.clone(),
                AngleForm::zero(),
                Expr::int(0),
                AngleForm::symbol(t.clone()),
            )
            .expect("a revolute joint with one variable")
        })
        .collect();
    Chain {
        convention: Convention::Standard,
        links,
    }
}

/// Derives, evaluates and checks an ik-planar problem.
pub(crate) fn derive(p: &IkPlanar) -> Result<Derivation<PlanarResult>, SolveError> {
    let n = p.lengths.len();
    let sym = derivation_lengths(&p.lengths, |i| format!("L{}", i + 1));
    let chain = planar_chain(&sym);
    let names = joint_names(n);
    let fwd = chain.forward()?;
    let t = fwd.transform();
    let canonical = fwd.canonical()?;
    let (px, py) = (canonical.get(0, 3), canonical.get(1, 3));
    // The wrist: the end minus the last link along the end orientation (r11, r21).
    let (wx, wy): (Poly, Poly) = if n == 3 {
        let l3 = sym[2].expand().map_err(derive_error)?;
        let r11 = canonical.get(0, 0);
        let r21 = canonical.get(1, 0);
        (
            px.sub(&l3.mul(r11).map_err(derive_error)?),
            py.sub(&l3.mul(r21).map_err(derive_error)?),
        )
    } else {
        (px.clone(), py.clone())
    };
    let two = derive_two_link(&wx, &wy, &names[0], &names[1]).map_err(|e| match e {
        DeriveError::TooLarge(t) => derive_error(t),
        e => SolveError::IkShape(ShapeError::TwoLink(e)),
    })?;
    let textbook = textbook([&sym[0], &sym[1]], [&names[0], &names[1]], &two)?;
    let orientation = match t.get(0, 0) {
        Expr::Cos(f) => Some(f.clone()),
        _ => None,
    };

    // Numbers: exact where the inputs are exact.
    let v = &p.values;
    let values = SymbolValues::new(&sym, &p.lengths, v);
    let (len_exact, len_f) = (&values.exact, &values.float);
    let sym_float = |s: &Symbol| values.float_of(s);
    let (x_f, y_f) = (v.float(&p.x), v.float(&p.y));
    let phi_f = p.phi.as_ref().map(|f| f.eval(&|_| 0.0));
    let mut wrist = Exactly::pair(v.exact(&p.x), v.exact(&p.y), x_f, y_f);
    if let (Some(phi), Some(pf)) = (&p.phi, phi_f) {
        let l3 = (len_exact[2].clone(), len_f[2]);
        wrist = wrist.minus_polar(l3, phi, pf);
    }
    let elbow = elbow_steps(&two, &wrist, &|s| values.exact_of(s), &sym_float);
    let ik: PlanarIk = planar_from(
        len_f,
        (wrist.x.1, wrist.y.1),
        phi_f,
        elbow.c2.1,
        elbow.verdict(),
    );
    // θ3 = φ − θ1 − θ2 follows θ1 when the shoulder is free.
    let follows: &[(usize, i64)] = if n == 3 { &[(2, -1)] } else { &[] };

    // Forward kinematics of each branch, through the independent nalgebra chain. Only what was
    // compared is counted exactly (the wrist point is a definition, not a check).
    let target = Target {
        position: &[x_f, y_f],
        heading: phi_f,
    };
    let exact = (two.identities + textbook.proven, two.canonical_terms);
    let verification = verify_ik(&chain, &names, &sym_float, &ik.solutions, target, exact)?;

    let mut all: Vec<&Expr> = vec![t.get(0, 3), t.get(1, 3)];
    all.extend([
        &two.x_expanded,
        &two.y_expanded,
        &two.x_squared,
        &two.y_squared,
    ]);
    all.extend([&two.squared_compact, &two.k1, &two.k2]);
    all.extend(textbook.exprs());
    let legend = Legend::for_exprs(all);

    let reach = reach_result(&ik, &elbow, &names, follows);
    let outcome = crate::kinds::ik_steps::outcome(&ik, &elbow, n == 3);
    let result = PlanarResult {
        reach,
        links: p.lengths.iter().map(sympy).collect(),
        identity: format!("x**2 + y**2 = {}", sympy(&two.squared_compact)),
        work: PlanarWork {
            lengths: sym.clone(),
            names,
            transform: t.clone(),
            orientation,
            wrist_form: (n == 3).then(|| (compact(&wx), compact(&wy))),
            length_values: len_exact.iter().cloned().zip(len_f.iter().copied()).collect(),
            x: (v.exact(&p.x), x_f),
            y: (v.exact(&p.y), y_f),
            phi: phi_f,
            wrist,
            two,
            textbook,
            elbow,
            ik,
            follows: follows.to_vec(),
            legend,
        },
    };
    Ok(Derivation {
        result,
        verification,
        outcome,
    })
}
