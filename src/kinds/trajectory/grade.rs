//! Grading a trajectory answer: the polynomial's `coefficients` (a0, a1, …; one list a segment
//! for via points and LSPB) or `position`, q(t) in `t` (one a segment), each entry proven equal
//! to the result exactly, whatever its form (expanded, factored). The two mistakes are made on
//! the problem file, which is then solved again: the start and end conditions exchanged, and
//! the positions put into the polynomial in degrees while the rates stay in radians.

use super::Trajectory;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Poly};
use crate::kinds::common::mistakes as m;
use crate::kinds::kind::Kind;
use super::derive::{OneOrMany, TrajectoryResult};
use crate::kinds::kind::{AnswerKey, Graded, Mistake, Rows};
use crate::print::sympy::sympy;

/// The start and end conditions exchanged: q0 ↔ qf, v0 ↔ vf, a0 ↔ af.
pub(crate) const BOUNDARY_CONDITIONS_SWAPPED: Mistake = Mistake {
    id: "boundary-conditions-swapped",
    rank: 30,
    on_answer: false,
    explanation: "Your polynomial runs from the end to the start: the start conditions (q0, v0, a0) hold at t = 0 and the end conditions (qf, vf, af) at t = tf, not the other way round.",
};

/// Positions given in radians (multiples of π, an exam's degrees) put into the polynomial in
/// degrees, the rates kept in radians.
pub(crate) const DEGREES_IN_A_POLYNOMIAL: Mistake = Mistake {
    id: "degrees-in-a-polynomial",
    rank: 31,
    on_answer: false,
    explanation: "Your positions went into the polynomial in degrees while its rates are in radians: one polynomial takes one unit, so convert q0, qf (and the via points) to radians, as the problem gives them.",
};

const MISTAKES: &[Mistake] = &[BOUNDARY_CONDITIONS_SWAPPED, DEGREES_IN_A_POLYNOMIAL];

/// The conditions at the start and at the end, pair by pair.
const ENDS: [(&str, &str); 3] = [("q0", "qf"), ("v0", "vf"), ("a0", "af")];

/// A position in degrees, where the file gives it in radians as a rational multiple of π
/// (`"5*pi/12"` → `"75"`; zero stays zero); `None` for any other value.
fn in_degrees(text: &str) -> Option<String> {
    let p = crate::algebra::lower::value(text).ok()?.expand().ok()?;
    if p.is_zero() {
        return Some(text.to_string());
    }
    let mut terms = p.terms();
    let (mono, c) = terms.next()?;
    let pi = matches!(&mono.0[..], [(Atom::Param(s), 1)] if s.name() == "pi");
    if !pi || terms.next().is_some() {
        return None;
    }
    let degrees = c * &Number::from_int(180);
    Some(sympy(&Expr::from_poly(&Poly::constant(degrees))))
}

fn swapped(t: &mut toml::Table) -> Option<()> {
    let profile = t.get("profile")?.as_str()?;
    // One polynomial from one end to the other: via points join several, and an LSPB's
    // cruise velocity points one way.
    if !matches!(profile, "cubic" | "quintic") || t.contains_key("via") {
        return None;
    }
    for (a, b) in ENDS {
        let (x, y) = (t.remove(a), t.remove(b));
        if let Some(y) = y {
            t.insert(a.into(), y);
        }
        if let Some(x) = x {
            t.insert(b.into(), x);
        }
    }
    Some(())
}

fn degrees(t: &mut toml::Table) -> Option<()> {
    let put = |v: &mut toml::Value| -> Option<()> {
        let d = in_degrees(v.as_str()?)?;
        *v = toml::Value::String(d);
        Some(())
    };
    for key in ["q0", "qf"] {
        put(t.get_mut(key)?)?;
    }
    if let Some(rows) = m::array(t, "via") {
        for r in rows {
            put(r.as_table_mut()?.get_mut("q")?)?;
        }
    }
    Some(())
}

/// The coefficients (one row a segment) or q(t) (one row a segment) an answer of form `key` is
/// graded against.
fn target_of(
    coefficients: &OneOrMany<Vec<String>>,
    position: &OneOrMany<String>,
    key: AnswerKey,
) -> Result<Rows, String> {
    let got = match (key, coefficients, position) {
        (AnswerKey::Coefficients, OneOrMany::One(cs), _) => Some(vec![cs.clone()]),
        // No segment (an empty list, as one polynomial's would be): one empty row.
        (AnswerKey::Coefficients, OneOrMany::Many(rows), _) if rows.is_empty() => {
            Some(vec![Vec::new()])
        }
        (AnswerKey::Coefficients, OneOrMany::Many(rows), _) => Some(rows.clone()),
        (AnswerKey::Position, _, OneOrMany::One(s)) => Some(vec![vec![s.clone()]]),
        (AnswerKey::Position, _, OneOrMany::Many(v)) => Some(m::column_of(v)),
        _ => None,
    };
    got.ok_or_else(|| {
        format!(
            "{}; it answers `coefficients = [\"a0\", \"a1\", …]` or `position = \"…\"` (q(t) in t)",
            key.missing(Trajectory::NAME)
        )
    })
}

impl Graded for Trajectory {
    const MISTAKES: &'static [Mistake] = MISTAKES;

    fn target(r: &TrajectoryResult, key: AnswerKey) -> Result<Rows, String> {
        target_of(&r.coefficients, &r.position, key)
    }

    fn answer_changed(right: &TrajectoryResult, wrong: &TrajectoryResult) -> bool {
        right.coefficients != wrong.coefficients || right.position != wrong.position
    }

    fn mistaken_file(t: &mut toml::Table, mistake: Mistake) -> Option<()> {
        if mistake == BOUNDARY_CONDITIONS_SWAPPED {
            swapped(t)
        } else if mistake == DEGREES_IN_A_POLYNOMIAL {
            degrees(t)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grade::mistake::{mistaken, mistaken_problem};

    fn file(body: &str) -> String {
        format!("title = \"t\"\nkind = \"trajectory\"\njoint = \"theta1\"\n{body}")
    }

    fn coefficients(v: &serde_json::Value) -> Vec<String> {
        let cs = v["coefficients"].as_array().unwrap();
        cs.iter().map(|c| c.as_str().unwrap().to_string()).collect()
    }

    #[test]
    fn positions_in_degrees_from_multiples_of_pi() {
        let cases = [
            ("5*pi/12", Some("75")),
            ("pi/8", Some("45/2")),
            ("-pi", Some("-180")),
            ("0", Some("0")),
            ("15", None),
            ("q0", None),
            ("pi/2 + 1", None),
        ];
        for (given, want) in cases {
            assert_eq!(in_degrees(given).as_deref(), want, "{given}");
        }
    }

    #[test]
    fn the_mistaken_problems_are_solved_again() {
        // (the file, the mistake, the mistaken coefficients, by hand)
        let cases: &[(&str, Mistake, Option<&[&str]>)] = &[
            // From 75 to 15 in 3 s: a2 = 3·(15 − 75)/9 = −20, a3 = −2·(15 − 75)/27 = 40/9.
            (
                "profile = \"cubic\"\nq0 = \"15\"\nqf = \"75\"\ntf = \"3\"\n",
                BOUNDARY_CONDITIONS_SWAPPED,
                Some(&["75", "0", "-20", "40/9"]),
            ),
            // Swapped: q0 = 1, v0 = 0, qf = 0, vf = 1 in 2 s. By Craig (7.11),
            // a2 = 3(qf − q0)/tf² − (2v0 + vf)/tf = −3/4 − 1/2 = −5/4 and
            // a3 = −2(qf − q0)/tf³ + (v0 + vf)/tf² = 1/4 + 1/4 = 1/2.
            (
                "profile = \"cubic\"\nq0 = \"0\"\nqf = \"1\"\ntf = \"2\"\nv0 = \"1\"\n",
                BOUNDARY_CONDITIONS_SWAPPED,
                Some(&["1", "0", "-5/4", "1/2"]),
            ),
            // π/12 → 5π/12 read as 15 → 75 (degrees), v0 = π/36 kept: a1 = π/36,
            // a2 = 3·60/9 − 2·(π/36)/3 = 20 − π/54, a3 = −2·60/27 + (π/36)/9 = −40/9 + π/324.
            (
                "profile = \"cubic\"\nq0 = \"pi/12\"\nqf = \"5*pi/12\"\ntf = \"3\"\nv0 = \"pi/36\"\n",
                DEGREES_IN_A_POLYNOMIAL,
                Some(&["15", "pi/36", "20 - pi/54", "pi/324 - 40/9"]),
            ),
            // Positions not given as multiples of π: no degrees to read them in.
            (
                "profile = \"cubic\"\nq0 = \"15\"\nqf = \"75\"\ntf = \"3\"\n",
                DEGREES_IN_A_POLYNOMIAL,
                None,
            ),
            // An LSPB, via points: no single polynomial to run backwards.
            (
                "profile = \"lspb\"\nq0 = \"0\"\nqf = \"40\"\ntf = \"4\"\ncruise = \"15\"\n",
                BOUNDARY_CONDITIONS_SWAPPED,
                None,
            ),
            (
                "profile = \"cubic\"\nq0 = \"0\"\nqf = \"1\"\ntf = \"2\"\n[[via]]\nt = \"1\"\nq = \"2\"\n",
                BOUNDARY_CONDITIONS_SWAPPED,
                None,
            ),
        ];
        for (body, mistake, want) in cases {
            let text = file(body);
            let p = crate::kinds::parse("t.toml", &text).unwrap();
            let got = mistaken(&p, *mistake);
            match want {
                Some(w) => {
                    let v = got.unwrap_or_else(|| panic!("{mistake:?} applies to {body}"));
                    let same = coefficients(&v).iter().zip(w.iter()).all(|(g, w)| {
                        let a = crate::algebra::lower::printed_value(g).unwrap().expand();
                        let b = crate::algebra::lower::value(w).unwrap().expand();
                        a.unwrap() == b.unwrap()
                    });
                    assert!(same, "{mistake:?}: {:?} ≠ {w:?}", coefficients(&v));
                    assert!(mistaken_problem(&text, &p, *mistake).is_some());
                }
                None => assert!(got.is_none(), "{mistake:?} on {body}"),
            }
        }
    }

    #[test]
    fn the_targets_of_each_form() {
        let s = |x: &str| x.to_string();
        let (cs, q) = (OneOrMany::One(vec![s("1"), s("2")]), OneOrMany::One(s("1 + 2*t")));
        let c = target_of(&cs, &q, AnswerKey::Coefficients).unwrap();
        assert_eq!(c, vec![vec![s("1"), s("2")]]);
        let t = target_of(&cs, &q, AnswerKey::Position).unwrap();
        assert_eq!(t, vec![vec![s("1 + 2*t")]]);
        let many_cs = OneOrMany::Many(vec![vec![s("1")], vec![s("2")]]);
        let many_q = OneOrMany::Many(vec![s("1"), s("2")]);
        assert_eq!(target_of(&many_cs, &many_q, AnswerKey::Coefficients).unwrap().len(), 2);
        assert_eq!(target_of(&many_cs, &many_q, AnswerKey::Position).unwrap().len(), 2);
        assert!(target_of(&cs, &q, AnswerKey::Matrix).is_err());
    }
}
