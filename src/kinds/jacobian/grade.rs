//! Grading a jacobian answer: the Jacobian (`matrix`), its determinant (`value`), or the
//! vector a velocity or statics problem asks for (`point`: the torques of a `[wrench]`, else
//! the joint rates of a `[twist]` in numbers, else the twist of `[joint_rates]`); the mistakes
//! of a DH table, and of velocity and statics: J in place of Jᵀ for the torques, the angular
//! rows of J left out. Each mistaken answer is computed from the right Jacobian and the
//! problem's own values, never written down.

use super::Jacobian;
use super::derive::JacobianResult;
use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::poly::Poly;
use crate::kinds::common::mistakes as m;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{AnswerKey, Graded, Mistake, PageNames, Rows};
use crate::print::sympy::sympy;

/// The torques taken as J F instead of Jᵀ F (a square block's rows times the wrench's).
pub(crate) const J_FOR_JT: Mistake = Mistake {
    id: "j-for-jt",
    rank: 20,
    on_answer: true,
    explanation: "Your torques are J F, not Jᵀ F: each joint's torque is its column of J dotted with the wrench (τ = Jᵀ F), not a row of J.",
};

/// The angular rows of J left out: the moment ignored in the torques, ω left out of the twist.
pub(crate) const ANGULAR_ROWS_LEFT_OUT: Mistake = Mistake {
    id: "angular-rows-left-out",
    rank: 21,
    on_answer: true,
    explanation: "You left out the angular rows of J: a moment at the tool reaches the joints through them (τ = J_vᵀ F + J_ωᵀ M), and the twist's angular velocity is ω = J_ω q̇.",
};

const MISTAKES: &[Mistake] = &[
    m::TRANSPOSED,
    m::CLOCKWISE,
    m::REVERSED_ORDER,
    m::DEGREES_AS_RADIANS,
    m::DH_CONVENTION,
    J_FOR_JT,
    ANGULAR_ROWS_LEFT_OUT,
];

impl Jacobian {
    /// The right Jacobian of the results with the problem's values put in, exactly.
    fn jacobian_at(&self, r: &JacobianResult) -> Option<Vec<Vec<Poly>>> {
        (r.jacobian.iter())
            .map(|row| {
                row.iter()
                    .map(|s| {
                        let e = crate::algebra::lower::value(s).ok()?;
                        self.motion.put(&e).expand().ok()
                    })
                    .collect()
            })
            .collect()
    }

    fn put_all(&self, v: &[Expr]) -> Option<Vec<Poly>> {
        v.iter().map(|e| self.motion.put(e).expand().ok()).collect()
    }
}

fn texts(v: &[Poly]) -> Vec<String> {
    v.iter().map(|p| sympy(&compact(p))).collect()
}

/// Σ_k a(k) b(k), exactly.
fn dot(terms: impl Iterator<Item = (Poly, Poly)>) -> Option<Poly> {
    let mut acc = Poly::zero();
    for (a, b) in terms {
        acc = acc.add(&a.mul(&b).ok()?);
    }
    Some(acc)
}

impl Graded for Jacobian {
    const MISTAKES: &'static [Mistake] = MISTAKES;

    fn target(r: &JacobianResult, key: AnswerKey) -> Result<Rows, String> {
        match key {
            AnswerKey::Matrix => Ok(r.jacobian.clone()),
            AnswerKey::Value => (r.determinant.as_ref())
                .map(|s| vec![vec![s.clone()]])
                .ok_or_else(|| format!("a {} problem has no determinant to grade", Self::NAME)),
            AnswerKey::Point => {
                let rates = (r.joint_rates.as_ref())
                    .filter(|_| r.joint_rates_denominator.is_none());
                (r.torques.as_ref())
                    .or(rates)
                    .or(r.twist.as_ref())
                    .map(|v| m::column_of(v))
                    .ok_or_else(|| {
                        format!(
                            "a {} problem answers a `point` only with [wrench], [twist] or [joint_rates] (the torques, the joint rates, the twist)",
                            Self::NAME
                        )
                    })
            }
            _ => Err(key.missing(Self::NAME)),
        }
    }

    fn answer_changed(right: &JacobianResult, wrong: &JacobianResult) -> bool {
        right.jacobian != wrong.jacobian
            || right.torques != wrong.torques
            || right.twist != wrong.twist
    }

    fn mistaken_results(&self, right: &JacobianResult, mistake: Mistake) -> Option<JacobianResult> {
        if mistake == m::TRANSPOSED {
            let mut wrong = right.clone();
            wrong.jacobian = m::transposed(&right.jacobian)?;
            return Some(wrong);
        }
        let j = self.jacobian_at(right)?;
        let n = j.first()?.len();
        let mut wrong = right.clone();
        if mistake == J_FOR_JT {
            // The rows of the square block times the wrench in those rows.
            let f = self.put_all(self.motion.wrench.as_ref()?)?;
            let rows: Vec<usize> = right.determinant_rows.clone()?;
            if rows.len() != n {
                return None;
            }
            let tau: Vec<Poly> = rows
                .iter()
                .map(|&i| dot((0..n).map(|k| (j[i][k].clone(), f[rows[k]].clone()))))
                .collect::<Option<_>>()?;
            wrong.torques = Some(texts(&tau));
            return Some(wrong);
        }
        if mistake == ANGULAR_ROWS_LEFT_OUT {
            let mut any = false;
            if let Some(f) = &self.motion.wrench {
                let f = self.put_all(f)?;
                let tau: Vec<Poly> = (0..n)
                    .map(|c| dot((0..3).map(|r| (j[r][c].clone(), f[r].clone()))))
                    .collect::<Option<_>>()?;
                wrong.torques = Some(texts(&tau));
                any = true;
            }
            if let Some(q) = &self.motion.rates {
                let q = self.put_all(q)?;
                let v: Vec<Poly> = (0..6)
                    .map(|r| {
                        if r < 3 {
                            dot((0..n).map(|c| (j[r][c].clone(), q[c].clone())))
                        } else {
                            Some(Poly::zero())
                        }
                    })
                    .collect::<Option<_>>()?;
                wrong.twist = Some(texts(&v));
                any = true;
            }
            return any.then_some(wrong);
        }
        None
    }

    fn page_names(r: &super::derive::JacobianResult) -> PageNames {
        m::page_names(&r.variables, &r.abbreviations)
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        m::dh_file(t, mistake)?;
        // The links reversed number the joints the other way round: the joint rates, one a
        // joint, follow them, so that each still drives its own joint.
        if mistake == m::REVERSED_ORDER
            && let Some(rates) = t
                .get_mut("joint_rates")
                .and_then(|j| j.get_mut("rates"))
                .and_then(toml::Value::as_array_mut)
        {
            rates.reverse();
        }
        Some(())
    }

    /// The links reversed: the file's joint k is the problem's joint n − k + 1, so its
    /// Jacobian's columns, torques and joint rates are put back in the problem's order (a
    /// student who multiplies in the reverse order still writes θ1's column first). Reversing
    /// n columns changes a square block's determinant by the sign of that permutation.
    fn student_order(wrong: &mut JacobianResult, mistake: Mistake) {
        if mistake != m::REVERSED_ORDER {
            return;
        }
        let mut n = 0;
        for r in wrong.jacobian.iter_mut() {
            n = r.len();
            r.reverse();
        }
        for v in [&mut wrong.torques, &mut wrong.joint_rates].into_iter().flatten() {
            v.reverse();
        }
        if (n * n.saturating_sub(1) / 2) % 2 == 1
            && let Some(d) = wrong.determinant.as_mut()
            && let Some(p) = crate::algebra::lower::printed_value(d)
                .ok()
                .and_then(|e| e.expand().ok())
        {
            *d = sympy(&compact(&p.neg()));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grade::mistake::mistaken;

    const ARM: &str = r#"
title = "t"
kind = "jacobian"
[robot]
[[robot.links]]
joint = "revolute"
a = "L1"
alpha = "0"
d = "0"
theta = "theta1"
[[robot.links]]
joint = "revolute"
a = "L2"
alpha = "0"
d = "0"
theta = "theta2"
[values]
L1 = "1"
L2 = "0.8"
[at]
theta1 = "30deg"
theta2 = "60deg"
"#;

    fn field(v: &serde_json::Value, key: &str) -> Vec<String> {
        v[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap().to_string())
            .collect()
    }

    #[test]
    fn a_reversed_chain_keeps_theta1s_column_first() {
        // The links multiplied in the reverse order: x = L2 cos θ2 + L1 cos(θ1 + θ2), whose
        // ∂/∂θ1 is −L1 sin(θ1 + θ2); the file numbers θ2 first, the student does not.
        let arm = &ARM[..ARM.find("[values]").unwrap()];
        let p = crate::kinds::parse("t.toml", arm).unwrap();
        let v = mistaken(&p, m::REVERSED_ORDER).unwrap();
        let j = m::strings(&v["jacobian"]).unwrap();
        let same = |a: &str, b: &str| {
            let e = |s: &str| crate::algebra::lower::printed_value(s).unwrap().expand().unwrap();
            e(a) == e(b)
        };
        assert!(same(&j[0][0], "-L1*sin(theta1 + theta2)"), "{j:?}");
        assert!(same(&j[0][1], "-L2*sin(theta2) - L1*sin(theta1 + theta2)"), "{j:?}");
    }

    #[test]
    fn velocity_and_statics_mistakes_are_computed() {
        // (the tables added, the mistake, the field it changes, its wrong value)
        let cases: &[(&str, Mistake, &str, &[&str])] = &[
            // J F with J's rows v_x, v_y = [[-1.3, -0.8], [√3/2, 0]] and F = (2, -1).
            ("[wrench]\nforce = [\"2\", \"-1\", \"0\"]\n", J_FOR_JT, "torques", &["-9/5", "sqrt(3)"]),
            // The moment M_z = 0.5 left out: τ = J_vᵀ F only.
            (
                "[wrench]\nforce = [\"2\", \"-1\", \"0\"]\nmoment = [\"0\", \"0\", \"0.5\"]\n",
                ANGULAR_ROWS_LEFT_OUT,
                "torques",
                &["-13/5 - sqrt(3)/2", "-8/5"],
            ),
            // ω_z = q̇1 + q̇2 = 0.3 left out of the twist.
            (
                "[joint_rates]\nrates = [\"0.5\", \"-0.2\"]\n",
                ANGULAR_ROWS_LEFT_OUT,
                "twist",
                &["-49/100", "sqrt(3)/4", "0", "0", "0", "0"],
            ),
        ];
        for (tables, mistake, key, want) in cases {
            let p = crate::kinds::parse("t.toml", &format!("{ARM}{tables}")).unwrap();
            let v = mistaken(&p, *mistake).unwrap_or_else(|| panic!("{mistake:?} applies"));
            assert_eq!(field(&v, key), *want, "{mistake:?}");
        }
        // A pure force: leaving the angular rows out changes nothing, so it explains nothing.
        let p = crate::kinds::parse(
            "t.toml",
            &format!("{ARM}[wrench]\nforce = [\"2\", \"-1\", \"0\"]\n"),
        )
        .unwrap();
        assert!(mistaken(&p, ANGULAR_ROWS_LEFT_OUT).is_none());
    }
}
