//! Grading an ik-scara answer: the joint `angles` (θ1, θ2, d3, θ4) of a branch, checked by
//! exact forward kinematics, and the mistakes of inverse kinematics.

use super::IkScara;
use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::symbol::Symbol;
use crate::kinds::kind::Kind;
use super::derive::ScaraResult;
use crate::kinds::kind::{AnswerKey, Graded, IkFacts, IkSolutions, Mistake, Rows};
use crate::kinds::common::mistakes::{self as m, IkGeometry};

impl Graded for IkScara {
    const MISTAKES: &'static [Mistake] = m::INVERSE_KINEMATICS;
    const ANGLES: bool = true;

    fn target(_r: &ScaraResult, key: AnswerKey) -> Result<Rows, String> {
        Err(key.missing(Self::NAME))
    }

    fn answer_changed(right: &ScaraResult, wrong: &ScaraResult) -> bool {
        right.reach.solutions != wrong.reach.solutions
    }

    fn mistaken_results(&self, right: &ScaraResult, mistake: Mistake) -> Option<ScaraResult> {
        let g = (|| {
            let d = self.derive().ok()?;
            let w = &d.result.work;
            Some(IkGeometry {
                wrist: (w.x.1, w.y.1),
                arm: (w.arm[0], w.arm[1]),
            })
        })();
        let mut wrong = right.clone();
        wrong.reach = m::ik_results(&right.reach, mistake, g)?;
        Some(wrong)
    }

    fn ik_solutions(r: &ScaraResult) -> Option<IkSolutions> {
        Some(m::reach_solutions(&r.reach))
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        m::ik_file(t, mistake)
    }

    fn ik_facts(&self) -> Option<IkFacts> {
        let q = self;
        let d = q.derive().ok()?;
        let w = &d.result.work;
        let (sym, _) = super::derive::scara_chain(&q.lengths);
        let sv = crate::kinds::ik_steps::SymbolValues::new(&sym, &q.lengths, &q.values);
        let rest = crate::kinematics::ik::exact_value(&w.rest, &|s| sv.exact_of(s));
        let d3 = (|| Some(&(&w.z.0.clone()? - &rest?) * &w.k_d3.inverse()?))();
        let all = ["L11", "L12", "L2", "L4"];
        Some(IkFacts {
            lengths: vec![
                (sv.exact[0].clone(), sv.float[0]),
                (sv.exact[2].clone(), sv.float[2]),
                (sv.exact[1].clone(), sv.float[1]),
                (sv.exact[3].clone(), sv.float[3]),
            ],
            names: all
                .iter()
                .zip([0, 2, 1, 3])
                .map(|(n, i)| (n.to_string(), i))
                .collect(),
            target: [w.x.0.clone(), w.y.0.clone()],
            phi: Some(cos_sin(&q.phi)),
            d3: Some(d3),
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
