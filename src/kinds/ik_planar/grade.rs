//! Grading an ik-planar answer: the joint `angles` of a branch, checked by exact forward
//! kinematics, and the mistakes of inverse kinematics.

use super::IkPlanar;
use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::symbol::Symbol;
use crate::kinds::kind::Kind;
use super::derive::PlanarResult;
use crate::kinds::kind::{AnswerKey, Graded, IkFacts, IkSolutions, Mistake, Rows};
use crate::kinds::common::mistakes::{self as m, IkGeometry};

impl Graded for IkPlanar {
    const MISTAKES: &'static [Mistake] = m::INVERSE_KINEMATICS;
    const ANGLES: bool = true;

    fn target(_r: &PlanarResult, key: AnswerKey) -> Result<Rows, String> {
        Err(key.missing(Self::NAME))
    }

    fn answer_changed(right: &PlanarResult, wrong: &PlanarResult) -> bool {
        right.reach.solutions != wrong.reach.solutions
    }

    fn mistaken_results(&self, right: &PlanarResult, mistake: Mistake) -> Option<PlanarResult> {
        let mut wrong = right.clone();
        wrong.reach = m::ik_results(&right.reach, mistake, geometry(self))?;
        Some(wrong)
    }

    fn ik_solutions(r: &PlanarResult) -> Option<IkSolutions> {
        Some(m::reach_solutions(&r.reach))
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        m::ik_file(t, mistake)
    }

    fn ik_facts(&self) -> Option<IkFacts> {
        let d = self.derive().ok()?;
        let w = &d.result.work;
        let names = d
            .result
            .links
            .iter()
            .enumerate()
            .map(|(i, n)| (n.clone(), i))
            .chain((0..w.length_values.len()).map(|i| (format!("L{}", i + 1), i)))
            .collect();
        Some(IkFacts {
            lengths: w.length_values.clone(),
            names,
            target: [w.x.0.clone(), w.y.0.clone()],
            phi: self.phi.as_ref().map(cos_sin),
            d3: None,
        })
    }
}

/// cos φ and sin φ exactly.
fn cos_sin(f: &AngleForm) -> Option<(Number, Number)> {
    let none = |_: &Symbol| None;
    Some((
        crate::kinematics::ik::exact_value(&Expr::cos(f), &none)?,
        crate::kinematics::ik::exact_value(&Expr::sin(f), &none)?,
    ))
}

/// The wrist point and the two arm lengths, in floating point.
fn geometry(p: &IkPlanar) -> Option<IkGeometry> {
    let d = p.derive().ok()?;
    let w = &d.result.work;
    let lv = &w.length_values;
    Some(IkGeometry {
        wrist: (w.wrist.x.1, w.wrist.y.1),
        arm: (lv.first()?.1, lv.get(1)?.1),
    })
}
