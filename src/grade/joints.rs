//! Grading joint angles: each answered branch matched to a solution of the problem, and the
//! joint values evaluated and proven.

use super::angles::{Angle, EvalError, Val};
use super::mistake::Mistake;
use super::read::{inner_offset, word_at};
use super::verdict::Entry;
use super::verdict::{DECIMAL_TOLERANCE, GradeError, Verdict};
use super::{angles, mistake};
use crate::kinds::Problem;
use crate::kinds::Solved;
use crate::kinds::ik_steps::JointValue;
use crate::kinds::kind::{GivenJoint, IkBranch, IkFacts};
use crate::problem::diag::{Diagnostic, Source, nearest};
use crate::verify::answer::NUMERIC_TOLERANCE;
use std::collections::BTreeMap;
use toml::Spanned;

/// The student's joint values, evaluated.
pub(super) struct Joints {
    pub(super) names: Vec<String>,
    pub(super) values: Vec<Val>,
    pub(super) texts: Vec<String>,
}

pub(super) fn grade_angles(
    p: &Problem,
    solved: &Solved,
    src: &Source,
    angles: Spanned<BTreeMap<Spanned<String>, Spanned<String>>>,
    branch: Option<Spanned<String>>,
) -> Result<Verdict, GradeError> {
    let ik = solved.ik_solutions();
    let sols: Vec<IkBranch> = ik.as_ref().map_or_else(Vec::new, |s| s.branches.clone());
    let joint_names: Vec<String> = sols
        .first()
        .map(|s| s.joints.iter().map(|(n, _)| n.clone()).collect())
        .unwrap_or_default();
    if sols.is_empty() || ik.as_ref().is_some_and(|s| !s.reachable) {
        return Err(src
            .error(
                angles.span(),
                "the problem's target is out of reach: there are no angles to grade",
            )
            .field("angles")
            .into());
    }
    if sols
        .iter()
        .any(|s| (s.joints.iter()).any(|(_, v)| !matches!(v, JointValue::Value(_))))
    {
        return Err(src
            .error(angles.span(), "the problem has infinitely many solutions (a joint is arbitrary); grading it is not supported")
            .field("angles")
            .into());
    }
    let branches: Vec<&str> = sols.iter().map(|s| s.name.as_str()).collect();
    if let Some(b) = &branch
        && !branches.contains(&b.get_ref().as_str())
    {
        return Err(src
            .error(b.span(), format!("unknown branch `{}`", b.get_ref()))
            .field("branch")
            .expected(branches.join(" or "))
            .into());
    }
    let list = joint_names.join(", ");
    for k in angles.get_ref().keys() {
        if !joint_names.contains(k.get_ref()) {
            let known: Vec<&str> = joint_names.iter().map(String::as_str).collect();
            return Err(src
                .error(k.span(), format!("unknown joint `{}`", k.get_ref()))
                .field(format!("angles.{}", k.get_ref()))
                .expected(format!("the problem's joints: {list}"))
                .maybe_hint(nearest(k.get_ref(), &known).map(|n| format!("did you mean `{n}`?")))
                .into());
        }
    }
    let texts: BTreeMap<String, Spanned<String>> = angles
        .get_ref()
        .iter()
        .map(|(k, v)| (k.get_ref().clone(), v.clone()))
        .collect();
    if let Some(missing) = joint_names.iter().find(|j| !texts.contains_key(*j)) {
        return Err(src
            .error(
                angles.span(),
                format!("the answer has no value for `{missing}`"),
            )
            .field("angles")
            .expected(format!("a value for each joint: {list}"))
            .into());
    }
    let facts = p.ik_facts();
    let joints = evaluate_joints(src, &joint_names, &texts, facts.as_ref())?;
    // A rounded joint, and a joint whose formula uses one (θ1 through a rounded θ2), is not
    // proven.
    let n = joints.names.len();
    let mut rounded_set: Vec<bool> = (0..n)
        .map(|i| angles::is_decimal_answer(&joints.texts[i]))
        .collect();
    for _ in 0..n {
        for i in 0..n {
            if !rounded_set[i] {
                rounded_set[i] = (0..n).any(|j| {
                    rounded_set[j] && word_at(&joints.texts[i], &joints.names[j]).is_some()
                });
            }
        }
    }
    let rounded = |i: usize| rounded_set[i];
    // A decimal joint is judged by the places it gives (in degrees where it is written in
    // degrees); a formula through one within the decimal tolerance.
    let places: Vec<Option<f64>> = (0..n)
        .map(|i| {
            angles::decimal_places(&joints.texts[i]).map(|(p, degrees)| {
                let t = angles::places_tolerance(p);
                if degrees { t.to_radians() } else { t }
            })
        })
        .collect();
    let tol = |i: usize| {
        if let Some(t) = places[i] {
            t
        } else if rounded(i) {
            DECIMAL_TOLERANCE
        } else {
            NUMERIC_TOLERANCE
        }
    };
    let any_rounded = (0..joints.names.len()).any(rounded);
    // Exact forms are decided exactly: forward kinematics in exact arithmetic, where every
    // value has exact cosines and sines (a rounded value is only ever near).
    let proof = facts.as_ref().and_then(|f| proven(f, &joints));
    // A kind that puts the values back through its forward kinematics (a six-joint arm):
    // exactly where every value is exact, and always numerically.
    let fk = p.joint_reach(&given(&joints));
    let proof = proof.or(fk.and_then(|r| r.exact));
    let far = fk.is_some_and(|r| r.error > NUMERIC_TOLERANCE);
    let disproven = (proof == Some(false) || far) && !any_rounded;
    let differing = |sol: &IkBranch| -> Vec<usize> {
        (0..joints.names.len())
            .filter(|&i| {
                let right = sol.value(&joints.names[i]).unwrap_or(f64::NAN);
                let got = float_of(&joints.values[i]);
                let d = if places[i].is_some() && joints.names[i].starts_with('d') {
                    (got - right).abs()
                } else if joints.names[i].starts_with('d') {
                    (got - right).abs() / right.abs().max(1.0)
                } else {
                    mistake::wrap(got - right).abs()
                };
                d.is_nan() || d > tol(i)
            })
            .collect()
    };
    let matched = sols
        .iter()
        .find(|s| !disproven && differing(s).is_empty())
        .map(|s| s.name.clone());
    let declared = branch.as_ref().map(|b| b.get_ref().clone());
    let to_entries = |d: Vec<usize>| d.into_iter().map(|i| [i + 1, 1]).collect::<Vec<_>>();
    if let Some(b) = &matched
        && declared.as_ref().is_none_or(|d| d == b)
    {
        let exact = proof == Some(true);
        let how = if exact {
            "proven exactly: forward kinematics of these angles reaches the target in exact arithmetic".to_string()
        } else if any_rounded {
            let through = (0..n).any(|i| rounded(i) && places[i].is_none());
            format!(
                "each decimal the solution rounded to the places it gives{} (a rounded value is judged by its places, not proven)",
                if through {
                    format!(", a formula through one within {DECIMAL_TOLERANCE}")
                } else {
                    String::new()
                }
            )
        } else if fk.is_some() {
            format!(
                "checked numerically: forward kinematics of these values reaches the target to {NUMERIC_TOLERANCE:e} (they have no exact form the engine holds)"
            )
        } else {
            format!(
                "checked numerically to {NUMERIC_TOLERANCE:e} (these values have no exact form the engine holds)"
            )
        };
        return Ok(Verdict {
            correct: true,
            exact,
            wrong_entries: vec![],
            mistake: None,
            explanation: format!("the joint values are the {b} solution, {how}."),
            branch: Some(b.clone()),
        });
    }
    // Wrong: the declared branch, or the nearest one.
    let reference = match &declared {
        Some(d) => sols.iter().find(|s| s.name == *d).expect("a known branch"),
        None => sols
            .iter()
            .min_by_key(|s| differing(s).len())
            .expect("a solution"),
    };
    let mut wrong = to_entries(differing(reference));
    if wrong.is_empty() {
        // Near the solution in floating point, but exactly not it.
        wrong = (1..=joints.names.len()).map(|i| [i, 1]).collect();
    }
    let other_elbow = crate::kinds::common::mistakes::OTHER_ELBOW;
    let mistake = if matched.is_some() {
        // Another branch's values: the other elbow where the kind names that mistake.
        p.grader()
            .filter(|g| g.mistakes.contains(&other_elbow))
            .map(|_| other_elbow)
    } else {
        Mistake::all().iter().copied().find(|&m| {
            m != crate::kinds::common::mistakes::OTHER_ELBOW
                && (mistake::mistaken_from(p, solved, m).and_then(|v| v.ik_solutions()))
                    .is_some_and(|v| v.branches.iter().any(|s| differing(s).is_empty()))
        })
    };
    let names: Vec<String> = wrong
        .iter()
        .map(|[i, _]| format!("{} (joint {i})", joints.names[i - 1]))
        .collect();
    let mut explanation = format!(
        "{} differ{} from the {} solution.",
        names.join(", "),
        if names.len() == 1 { "s" } else { "" },
        reference.name,
    );
    if let (Some(b), None) = (&matched, mistake) {
        explanation.push_str(&format!(" They are the {b} solution."));
    }
    Ok(Verdict::wrong(wrong, mistake, explanation, matched))
}

/// The joint values as a forward-kinematics check takes them, by name.
fn given(j: &Joints) -> Vec<(String, GivenJoint)> {
    (j.names.iter().zip(&j.values))
        .map(|(n, v)| {
            let g = match v {
                Val::A(a) => GivenJoint::Angle {
                    rad: a.float,
                    cos_sin: a.cos_sin(),
                },
                Val::S(s) => GivenJoint::Length {
                    value: s.float,
                    exact: s.exact.clone(),
                },
            };
            (n.clone(), g)
        })
        .collect()
}

pub(super) fn float_of(v: &Val) -> f64 {
    match v {
        Val::S(s) => s.float,
        Val::A(a) => a.float,
    }
}

/// Evaluates every joint, a joint's text may name the others (`theta2` in θ1's formula) and
/// the problem's lengths.
pub(super) fn evaluate_joints(
    src: &Source,
    names: &[String],
    texts: &BTreeMap<String, Spanned<String>>,
    facts: Option<&IkFacts>,
) -> Result<Joints, Diagnostic> {
    use std::cell::RefCell;
    let cache: RefCell<BTreeMap<String, Val>> = RefCell::new(BTreeMap::new());
    let busy: RefCell<Vec<String>> = RefCell::new(Vec::new());
    let failure: RefCell<Option<Diagnostic>> = RefCell::new(None);

    fn one(
        name: &str,
        src: &Source,
        texts: &BTreeMap<String, Spanned<String>>,
        facts: Option<&IkFacts>,
        cache: &std::cell::RefCell<BTreeMap<String, Val>>,
        busy: &std::cell::RefCell<Vec<String>>,
        failure: &std::cell::RefCell<Option<Diagnostic>>,
    ) -> Result<Val, EvalError> {
        if let Some(v) = cache.borrow().get(name) {
            return Ok(v.clone());
        }
        let t = &texts[name];
        if busy.borrow().iter().any(|b| b == name) {
            return Err(EvalError {
                span: 0..0,
                message: format!("`{name}` is defined through itself"),
                hint: Some("write one joint without the other".into()),
            });
        }
        busy.borrow_mut().push(name.to_string());
        let lookup = |w: &str| -> Option<Result<Val, EvalError>> {
            if texts.contains_key(w) {
                return Some(one(w, src, texts, facts, cache, busy, failure));
            }
            let f = facts?;
            let (_, i) = f.names.iter().find(|(n, _)| n == w)?;
            let (e, x) = f.lengths.get(*i)?.clone();
            Some(Ok(Val::S(angles::Scalar { exact: e, float: x })))
        };
        let r = angles::eval(t.get_ref(), &lookup);
        busy.borrow_mut().pop();
        if let Err(e) = &r
            && failure.borrow().is_none()
        {
            let entry = Entry {
                text: t.get_ref().clone(),
                span: t.span(),
                field: format!("angles.{name}"),
                at: [0, 0],
            };
            let span = match inner_offset(src, &entry) {
                Some(o) if e.span.end > 0 => o + e.span.start..o + e.span.end,
                _ => t.span(),
            };
            *failure.borrow_mut() = Some(
                src.error(span, e.message.clone())
                    .field(entry.field)
                    .expected("an angle: \"30deg\", \"pi/6\", \"-acos(1/32)\", \"atan2(0.5, 1.2) - atan2(0.8*sin(theta2), 1 + 0.8*cos(theta2))\", or radians \"1.0573\"")
                    .maybe_hint(e.hint.clone()),
            );
        }
        let v = r?;
        cache.borrow_mut().insert(name.to_string(), v.clone());
        Ok(v)
    }

    let mut values = Vec::new();
    for n in names {
        match one(n, src, texts, facts, &cache, &busy, &failure) {
            Ok(v) => values.push(if n.starts_with('d') {
                Val::S(v.scalar())
            } else {
                Val::A(v.angle())
            }),
            Err(_) => {
                return Err(failure.into_inner().expect("a located failure"));
            }
        }
    }
    Ok(Joints {
        names: names.to_vec(),
        values,
        texts: names.iter().map(|n| texts[n].get_ref().clone()).collect(),
    })
}

/// Whether the joints reach the target in exact arithmetic (None: not decidable exactly).
pub(super) fn proven(f: &IkFacts, j: &Joints) -> Option<bool> {
    let angle = |name: &str| -> Option<&Angle> {
        let i = j.names.iter().position(|n| n == name)?;
        match &j.values[i] {
            Val::A(a) => Some(a),
            Val::S(_) => None,
        }
    };
    let t1 = angle("theta1")?;
    let t2 = angle("theta2")?;
    let len = |i: usize| f.lengths.get(i).and_then(|l| l.0.clone());
    let c1 = angles::cs_of_sum(&[(t1, 1)])?;
    let c12 = angles::cs_of_sum(&[(t1, 1), (t2, 1)])?;
    let (l1, l2) = (len(0)?, len(1)?);
    let mut x = &(&l1 * &c1.0) + &(&l2 * &c12.0);
    let mut y = &(&l1 * &c1.1) + &(&l2 * &c12.1);
    let mut ok = true;
    if let Some(t3) = angle("theta3") {
        let c123 = angles::cs_of_sum(&[(t1, 1), (t2, 1), (t3, 1)])?;
        let l3 = len(2)?;
        x = &x + &(&l3 * &c123.0);
        y = &y + &(&l3 * &c123.1);
        let (pc, ps) = f.phi.clone()??;
        ok &= c123.0 == pc && c123.1 == ps;
    }
    if let Some(t4) = angle("theta4") {
        // The notes' SCARA: the tool's x axis at θ1 + θ2 − θ4.
        let form = angles::cs_of_sum(&[(t1, 1), (t2, 1), (t4, -1)])?;
        let (pc, ps) = f.phi.clone()??;
        ok &= form.0 == pc && form.1 == ps;
        let i = j.names.iter().position(|n| n == "d3")?;
        let d3 = match &j.values[i] {
            Val::S(s) => s.exact.clone()?,
            Val::A(_) => return None,
        };
        ok &= Some(d3) == f.d3.clone()?;
    }
    let (tx, ty) = (f.target[0].clone()?, f.target[1].clone()?);
    if [&x, &y, &tx, &ty].iter().any(|n| n.is_out_of_range()) {
        return None;
    }
    Some(ok && x == tx && y == ty)
}
