//! The derivation of an ik-scara problem: the notes' SCARA closed form from its DH chain, then
//! θ1, θ2 from x and y (the two-link steps), d3 from z, θ4 from the orientation, each solution
//! checked by forward kinematics.

use serde::Serialize;

use crate::algebra::angle::AngleForm;
use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::lower::angle;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Poly};
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Joint, Link};
use crate::kinematics::ik::{
    DeriveError, PlanarIk, ShapeError, TwoLink, coefficient_of, derive_two_link, planar_from, wrap,
};
use crate::kinds::ik_scara::input::{IkScara, JOINTS};
use crate::kinds::ik_steps::{
    ElbowWork, Exactly, ReachResult, SymbolValues, Textbook, derivation_lengths, derive_error,
    elbow_steps, reach_result, textbook,
};
use crate::kinds::kind::Derivation;
use crate::print::latex::Legend;
use crate::solution::SolveError;
use crate::verify::{Target, verify_ik};

/// The results of an ik-scara problem; the JSON `results`.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct ScaraResult {
    #[serde(flatten)]
    pub(crate) reach: ReachResult,
    /// What the page shows besides.
    #[serde(skip)]
    pub(crate) work: ScaraWork,
}

/// What the page of an ik-scara problem shows that the results do not carry.
#[derive(Clone, Debug)]
pub(crate) struct ScaraWork {
    /// The joints θ1, θ2, d3, θ4.
    pub(crate) names: Vec<Symbol>,
    /// The chain's closed form ⁰T_4.
    pub(crate) transform: Matrix<Expr>,
    /// The target, exactly where possible and in floating point, and φ in radians.
    pub(crate) x: (Option<Number>, f64),
    pub(crate) y: (Option<Number>, f64),
    pub(crate) z: (Option<Number>, f64),
    pub(crate) phi: f64,
    /// The lengths of the arm seen from above, L11 and L2.
    pub(crate) arm: [f64; 2],
    /// p_z = rest + k·d3: k, and the rest compacted.
    pub(crate) k_d3: Number,
    pub(crate) rest: Expr,
    /// r11 = cos(form): the angle of the tool's x axis, θ4's coefficient in it, and the form
    /// without θ4.
    pub(crate) form: AngleForm,
    pub(crate) n4: i64,
    pub(crate) without_theta4: AngleForm,
    pub(crate) two: TwoLink,
    /// The textbook's squaring and adding, each line proven.
    pub(crate) textbook: Textbook,
    /// The target's (x, y) and the lengths L11 and L2, exactly where possible.
    pub(crate) point: Exactly,
    pub(crate) arm_values: [(Option<Number>, f64); 2],
    /// Each length's symbol and its value, exactly where possible.
    pub(crate) lengths: Vec<(Symbol, (Option<Number>, f64))>,
    pub(crate) elbow: ElbowWork,
    pub(crate) ik: PlanarIk,
    /// The joints that follow a free θ1.
    pub(crate) follows: Vec<(usize, i64)>,
    /// The abbreviations of every expression shown.
    pub(crate) legend: Legend,
}

const NAMES: [&str; 4] = ["L11", "L12", "L2", "L4"];

/// The notes' SCARA with the given lengths (symbols kept; numbers named L11 … L4).
pub(crate) fn scara_chain(lengths: &[Expr; 4]) -> ([Expr; 4], Chain) {
    let named = derivation_lengths(lengths, |i| NAMES[i].to_string());
    let sym: [Expr; 4] = std::array::from_fn(|i| named[i].clone());
    let row = |joint, a: Expr, alpha: &str, d: Expr, theta: &str| {
        Link::new(
            joint,
            a,
            angle(alpha).expect("an angle"),
            d,
            angle(theta).expect("an angle"),
        )
        .expect("the notes' SCARA table is valid")
    };
    let links = vec![
        row(
            Joint::Revolute,
            sym[0].clone(),
            "0",
            sym[1].clone(),
            "theta1",
        ),
        row(Joint::Revolute, sym[2].clone(), "0", Expr::int(0), "theta2"),
        row(
            Joint::Prismatic,
            Expr::int(0),
            "180deg",
            Expr::param("d3"),
            "0",
        ),
        row(Joint::Revolute, Expr::int(0), "0", sym[3].clone(), "theta4"),
    ];
    let chain = Chain {
        convention: Convention::Standard,
        links,
    };
    (sym, chain)
}

/// Derives, evaluates and checks an ik-scara problem.
pub(crate) fn derive(p: &IkScara) -> Result<Derivation<ScaraResult>, SolveError> {
    let (sym, chain) = scara_chain(&p.lengths);
    let names: Vec<Symbol> = JOINTS.iter().map(|j| Symbol::new(j)).collect();
    let fwd = chain.forward()?;
    let t = fwd.transform();
    let c = &fwd.canonical()?;
    let shape = |e: ShapeError| SolveError::IkShape(e);
    let two = derive_two_link(c.get(0, 3), c.get(1, 3), &names[0], &names[1]).map_err(|e| match e {
        DeriveError::TooLarge(t) => derive_error(t),
        e => shape(ShapeError::TwoLink(e)),
    })?;
    // p_z = rest + k·d3: linear in d3.
    let not_linear = || shape(ShapeError::NotLinearIn(names[2].name().to_string()));
    let d3 = Atom::Param(names[2].clone());
    let (k_d3, rest) = (
        coefficient_of(c.get(2, 3), &d3, 1),
        coefficient_of(c.get(2, 3), &d3, 0),
    );
    let k_d3 = k_d3
        .as_constant()
        .filter(|k| !k.is_zero())
        .ok_or_else(not_linear)?;
    // The split is an identity, checked: p_z = rest + k·d3 exactly (no d3² left behind).
    let rebuilt = rest.add(&Poly::param(names[2].clone()).scale(&k_d3));
    if &rebuilt != c.get(2, 3) {
        return Err(not_linear());
    }
    let rest_c = compact(&rest);
    // r11 = cos(form): the tool's x axis makes the angle `form` with x0.
    let form: AngleForm = match t.get(0, 0) {
        Expr::Cos(f) => f.clone(),
        _ => return Err(shape(ShapeError::NoOrientation)),
    };
    let n4 = form.coefficient(&names[3]);
    let not_in = || shape(ShapeError::NotIn(names[3].name().to_string()));
    if n4 == 0 {
        return Err(not_in());
    }
    let without_theta4 = form
        .add_scaled(&AngleForm::symbol(names[3].clone()), -n4)
        .ok_or_else(not_in)?;

    let v = &p.values;
    let values = SymbolValues::new(&sym, &p.lengths, v);
    let len_f = &values.float;
    let sym_float = |s: &Symbol| values.float_of(s);
    let (x, y, z) = (v.float(&p.x), v.float(&p.y), v.float(&p.z));
    let phi = p.phi.eval(&|_| 0.0);
    let point = Exactly::pair(v.exact(&p.x), v.exact(&p.y), x, y);
    let elbow = elbow_steps(&two, &point, &|s| values.exact_of(s), &sym_float);
    let textbook = textbook([&sym[0], &sym[2]], [&names[0], &names[1]], &two)?;
    let arm_values = [
        (values.exact[0].clone(), len_f[0]),
        (values.exact[2].clone(), len_f[2]),
    ];
    let arm = [len_f[0], len_f[2]];
    let mut ik = planar_from(&arm, (x, y), None, elbow.c2.1, elbow.verdict());
    // θ4 = (φ − n1θ1 − …)/n4 follows θ1 when the shoulder is free (n1/n4 = −1 for the notes'
    // SCARA, whose 180° twist subtracts θ4).
    let n1 = form.coefficient(&names[0]);
    let follows_theta4 = [(3, -n1 / n4)];
    let follows: &[(usize, i64)] = if n1 % n4 == 0 { &follows_theta4 } else { &[] };
    let d3_value = (z - rest.eval(&sym_float)) / k_d3.to_f64();
    for (_, q) in ik.solutions.iter_mut() {
        // form = n1θ1 + n2θ2 + n4θ4 + const = φ  ⇒  θ4 = (φ − the rest)/n4
        let others = form.eval(&|s: &Symbol| {
            if s == &names[0] {
                q[0]
            } else if s == &names[1] {
                q[1]
            } else {
                0.0
            }
        });
        let theta4 = wrap((phi - others) / n4 as f64);
        q.push(d3_value);
        q.push(theta4);
    }
    let target = Target {
        position: &[x, y, z],
        heading: Some(phi),
    };
    let exact = (
        two.identities + 1 + textbook.proven,
        two.canonical_terms + c.get(2, 3).len(),
    );
    let verification = verify_ik(&chain, &names, &sym_float, &ik.solutions, target, exact)?;

    let mut all: Vec<&Expr> = t.entries().collect();
    all.extend([
        &two.x_expanded,
        &two.y_expanded,
        &two.x_squared,
        &two.y_squared,
        &two.k1,
        &two.k2,
    ]);
    all.extend(textbook.exprs());
    let legend = Legend::for_exprs(all);

    let reach = reach_result(&ik, &elbow, &names, follows);
    let outcome = crate::kinds::ik_steps::outcome(&ik, &elbow, false);
    let result = ScaraResult {
        reach,
        work: ScaraWork {
            names,
            transform: t.clone(),
            x: (v.exact(&p.x), x),
            y: (v.exact(&p.y), y),
            z: (v.exact(&p.z), z),
            phi,
            arm,
            k_d3,
            rest: rest_c,
            form,
            n4,
            without_theta4,
            two,
            textbook,
            point,
            arm_values,
            lengths: sym
                .iter()
                .zip(values.exact.iter().zip(len_f))
                .filter_map(|(e, (x, f))| match e {
                    Expr::Param(s) => Some((s.clone(), (x.clone(), *f))),
                    _ => None,
                })
                .collect(),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_closed_form_of_the_wrong_shape_is_a_failed_check_that_names_it() {
        let e = SolveError::IkShape(ShapeError::NotLinearIn("d3".into()));
        assert!(e.is_failed_check());
        assert_eq!(
            e.to_string(),
            "exact check failed: p_z is not linear in d3 with a constant, non-zero coefficient"
        );
    }

    #[test]
    fn the_notes_scara_has_its_height_linear_in_d3_and_theta4_in_its_orientation() {
        let lengths = ["L11", "L12", "L2", "L4"].map(Expr::param);
        let (_, chain) = scara_chain(&lengths);
        let fwd = chain.forward().unwrap();
        let c = fwd.canonical().unwrap();
        let d3 = Atom::Param(Symbol::new("d3"));
        let k = coefficient_of(c.get(2, 3), &d3, 1).as_constant().unwrap();
        assert_eq!(k.as_i64(), Some(1));
        match fwd.transform().get(0, 0) {
            Expr::Cos(f) => assert_eq!(f.coefficient(&Symbol::new("theta4")), -1),
            e => panic!("r11 is not a cosine: {e:?}"),
        }
    }
}
