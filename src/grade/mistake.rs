//! Named mistakes: the wrong answers a student gets by a known slip (the answer transposed,
//! angles taken clockwise, the product in the reverse order, degrees read as radians, …).
//! Each kind declares the mistakes its answers may show and how each is made (its `grade.rs`;
//! shared ones in `crate::kinds::common::mistakes`); this module makes them on a problem.
//!
//! [`mistaken`] gives the result of problem `p` with the mistake made, in the kind's JSON
//! results form; [`mistaken_problem`] gives, where the mistake is one of the input (the order,
//! the sense of the angles, their unit, the convention), the problem file that `kinematex
//! solve` solves to that value (in the file's order of the joints: [`in_student_order`] puts a
//! reversed chain's back). A mistake that does not apply to a problem, or that gives the
//! right answer on it, is `None`.

use serde_json::{Map, Value};

pub(crate) use crate::kinds::common::mistakes::wrap;
pub use crate::kinds::kind::Mistake;
use crate::kinds::{Problem, Solved};

impl Mistake {
    /// Every named mistake of every kind, in the order a diagnosis tries them (by
    /// [`Mistake::rank`]). This order is the one precedence of the names: where two mistakes
    /// give one value, the first of them names it, both in `grade` (the first that explains an
    /// answer) and in practice (a distractor keeps the name of the first mistake that gives its
    /// value; a later one with that value is not offered).
    pub fn all() -> &'static [Mistake] {
        crate::kinds::all_mistakes()
    }

    /// The mistake with this id.
    pub fn from_name(name: &str) -> Option<Mistake> {
        Mistake::all().iter().copied().find(|m| m.id == name)
    }
}

/// The derived results of a problem, in the kind's JSON results form (without the page, the
/// audit or the verification record); `None` when it does not derive.
pub fn results(p: &Problem) -> Option<Map<String, Value>> {
    solved(p)?.json().ok()
}

/// The derived result of a problem, typed (without the page, the audit or the verification
/// record); `None` when it does not derive.
pub(crate) fn solved(p: &Problem) -> Option<Solved> {
    p.derive_solved().ok().map(|(s, _)| s)
}

/// The result a student gets who makes mistake `m` on problem `p`, in the kind's JSON results
/// form (the `results` object that `solve --format json` prints for that kind), or None when
/// the mistake does not apply to this problem or gives the right answer.
pub fn mistaken(p: &Problem, m: Mistake) -> Option<Value> {
    let wrong = mistaken_from(p, &solved(p)?, m)?;
    wrong.json().ok().map(Value::Object)
}

/// As [`mistaken`], typed, given the problem's right result, so that trying every mistake
/// derives the problem once.
pub(crate) fn mistaken_from(p: &Problem, right: &Solved, m: Mistake) -> Option<Solved> {
    let g = p.grader()?;
    if !g.mistakes.contains(&m) {
        return None;
    }
    let wrong = if m.on_answer {
        p.mistaken(right, m)?
    } else {
        let text = mistaken_problem(&p.header().source, p, m)?;
        let q = crate::kinds::parse("mistaken.toml", &text).ok()?;
        in_student_order(m, solved(&q)?)
    };
    right.answer_changed(&wrong).then_some(wrong)
}

/// The result of a mistaken problem file ([`mistaken_problem`]) as the student who makes the
/// mistake writes it: in the joints' order of the problem where the file numbers them
/// otherwise (a reversed chain's Jacobian keeps θ1's column first).
pub(crate) fn in_student_order(m: Mistake, mut file_result: Solved) -> Solved {
    file_result.student_order(m);
    file_result
}

/// The mistaken problem file itself, where the mistake is one of the input (reversed order,
/// clockwise, degrees read as radians, …), so that `kinematex solve` of it reproduces the
/// value of [`mistaken`]. None where the mistake is not one of the input (an answer transposed
/// is, for a product and for a rotation sequence: (AB)ᵀ = BᵀAᵀ, Rᵀ is the rotations reversed
/// with their angles negated), does not apply, or leaves the problem as it was.
pub fn mistaken_problem(toml_text: &str, p: &Problem, m: Mistake) -> Option<String> {
    let g = p.grader()?;
    if !g.mistakes.contains(&m) {
        return None;
    }
    let mut t: toml::Table = toml_text.parse().ok()?;
    let before = t.clone();
    (g.mistaken_file)(&mut t, m)?;
    if t == before {
        return None;
    }
    (g.tidy_mistaken)(&mut t);
    toml::to_string(&t).ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinds::common::mistakes::*;
    use crate::kinds::frames_3d::grade::INVERSE_WITHOUT_TRANSPOSE;

    fn load(text: &str) -> Problem {
        crate::kinds::parse("t.toml", text).expect("loads")
    }

    fn results_of(text: &str) -> Map<String, Value> {
        results(&load(text)).expect("derives")
    }

    const PRODUCT: &str = r#"
title = "p"
kind = "matrix-product"
[[matrices]]
rows = [["1", "2"], ["3", "4"]]
[[matrices]]
rows = [["0", "1"], ["1", "0"]]
"#;

    const ROT2D: &str = r#"
title = "r"
kind = "transform-2d"
[shape]
points = [["4", "5"]]
[[operations]]
op = "rotate"
angle = "90deg"
about = ["1", "3"]
"#;

    const FRAMES: &str = r#"
title = "f"
kind = "frames-3d"
[frame]
axes = "moving"
[[frame.motions]]
translate = ["7", "5", "7"]
[[frame.motions]]
rotate = "x"
angle = "60deg"
"#;

    const SEQ: &str = r#"
title = "s"
kind = "rotation-sequence"
axes = "fixed"
[[rotations]]
axis = "x"
angle = "30deg"
[[rotations]]
axis = "z"
angle = "90deg"
"#;

    const DH: &str = r#"
title = "d"
kind = "dh-forward"
[robot]
[[robot.links]]
joint = "revolute"
a = "L1"
alpha = "90deg"
d = "0"
theta = "theta1"
[[robot.links]]
joint = "revolute"
a = "L2"
alpha = "0"
d = "0"
theta = "theta2"
"#;

    const IK: &str = r#"
title = "i"
kind = "ik-planar"
[arm]
links = ["1", "0.8"]
[target]
x = "-1.2"
y = "0.5"
"#;

    fn matrix(v: &Value) -> Vec<Vec<String>> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|r| {
                r.as_array()
                    .unwrap()
                    .iter()
                    .map(|e| e.as_str().unwrap().to_string())
                    .collect()
            })
            .collect()
    }

    #[test]
    fn names_are_kebab_case_and_unique() {
        let mut seen = std::collections::BTreeSet::new();
        for m in Mistake::all() {
            let n = m.name();
            assert!(n.chars().all(|c| c.is_ascii_lowercase() || c == '-'), "{n}");
            assert!(seen.insert(n), "{n} twice");
            assert_eq!(Mistake::from_name(n), Some(*m));
            assert!(m.explanation().ends_with('.'));
        }
    }

    #[test]
    fn transposed_product_by_hand_and_by_file() {
        let p = load(PRODUCT);
        let w = mistaken(&p, TRANSPOSED).unwrap();
        // A·B = [[2, 1], [4, 3]]; transposed [[2, 4], [1, 3]].
        assert_eq!(matrix(&w["product"]), [["2", "4"], ["1", "3"]]);
        let text = mistaken_problem(PRODUCT, &p, TRANSPOSED).unwrap();
        // A 2D image mapped by the transposed matrix: Rot(90°) about (1, 3) is
        // [[0, −1, 4], [1, 0, 2], [0, 0, 1]]; a homogeneous matrix is transposed in its
        // rotation part, [[0, 1, 4], [−1, 0, 2], [0, 0, 1]] (the last row kept), which maps
        // (4, 5) to (9, −2).
        let r = load(ROT2D);
        let image = mistaken(&r, TRANSPOSED).unwrap();
        assert_eq!(
            matrix(&image["composite"]),
            [["0", "1", "4"], ["-1", "0", "2"], ["0", "0", "1"]]
        );
        assert_eq!(image["images"][0]["coords"], serde_json::json!(["9", "-2"]));
        let q = results_of(&text);
        assert_eq!(q["product"], w["product"]);
    }

    #[test]
    fn reversed_product() {
        let p = load(PRODUCT);
        let w = mistaken(&p, REVERSED_ORDER).unwrap();
        // B·A = [[3, 4], [1, 2]].
        assert_eq!(matrix(&w["product"]), [["3", "4"], ["1", "2"]]);
        assert_eq!(mistaken(&p, CLOCKWISE), None);
        assert_eq!(mistaken(&p, DEGREES_AS_RADIANS), None);
    }

    #[test]
    fn clockwise_rotation_about_a_point() {
        let p = load(ROT2D);
        let w = mistaken(&p, CLOCKWISE).unwrap();
        // Clockwise 90° about (1, 3): (4, 5) − (1, 3) = (3, 2) → (2, −3) → (3, 0).
        assert_eq!(w["images"][0]["coords"], serde_json::json!(["3", "0"]));
    }

    #[test]
    fn rotate_then_translate_about_a_point() {
        let p = load(ROT2D);
        let w = mistaken(&p, ROTATE_THEN_TRANSLATE).unwrap();
        // T(−p)·R·T(p): (4, 5) + (1, 3) = (5, 8) → (−8, 5) → (−9, 2).
        assert_eq!(w["images"][0]["coords"], serde_json::json!(["-9", "2"]));
        let text = mistaken_problem(ROT2D, &p, ROTATE_THEN_TRANSLATE).unwrap();
        assert!(text.contains("\"-1\""), "{text}");
    }

    #[test]
    fn degrees_as_radians() {
        assert_eq!(deg_literals_to_rad("theta1 - 90deg"), "theta1 - 90rad");
        assert_eq!(deg_literals_to_rad("30°"), "30rad");
        assert_eq!(deg_literals_to_rad("L2deg"), "L2deg");
        assert_eq!(deg_literals_to_rad("pi/2"), "pi/2");
        let p = load(ROT2D);
        let w = mistaken(&p, DEGREES_AS_RADIANS).unwrap();
        // cos 90 rad is not a special value: the composite has cos(90) in it.
        let c = &matrix(&w["composite"])[0][0];
        assert!(c.contains("cos(90)"), "{c}");
    }

    #[test]
    fn frames_mistakes() {
        let p = load(FRAMES);
        let right = results(&p).unwrap();
        // Clockwise: the rotation by −60°: r23 = sin 60° where the right one has −sin 60°.
        let w = mistaken(&p, CLOCKWISE).unwrap();
        assert_eq!(matrix(&w["transform"])[1][2], "sqrt(3)/2");
        assert_eq!(matrix(&right["transform"])[1][2], "-sqrt(3)/2");
        // Reversed order: the rotation first, then the translation along the fixed-up axes.
        let r = mistaken(&p, REVERSED_ORDER).unwrap();
        assert_eq!(matrix(&r["transform"])[1][3], "5/2 - 7*sqrt(3)/2");
        let s = mistaken(&p, ROTATE_THEN_TRANSLATE).unwrap();
        assert_eq!(s["transform"], r["transform"]);
        // −R·d: R·d = (7, 5/2 − 7√3/2, 5√3/2 + 7/2).
        let i = mistaken(&p, INVERSE_WITHOUT_TRANSPOSE).unwrap();
        let inv = matrix(&i["inverse"]);
        assert_eq!(inv[0][3], "-7");
        assert_eq!(inv[1][3], "-5/2 + 7*sqrt(3)/2");
        assert_eq!(inv[2][3], "-7/2 - 5*sqrt(3)/2");
        assert_eq!(i["transform"], right["transform"]);
        // A point given in {1} is mapped into {2} by the wrong inverse: Rᵀ·p − R·d, by hand
        // (−6, −3/2 + 5√3, −2 − 7√3/2) for p = (1, 2, 3).
        let with_point = format!(
            "{FRAMES}[[points]]\nname = \"P\"\ngiven-in = 1\ncoords = [\"1\", \"2\", \"3\"]\n"
        );
        let q = load(&with_point);
        let i = mistaken(&q, INVERSE_WITHOUT_TRANSPOSE).unwrap();
        let r3 = 3f64.sqrt();
        let want = [-6.0, -1.5 + 5.0 * r3, -2.0 - 3.5 * r3];
        let got = i["points"][0]["mapped"]["value"].as_array().unwrap();
        for (g, w) in got.iter().zip(want) {
            assert!((g.as_f64().unwrap() - w).abs() < 1e-9, "{got:?}");
        }
    }

    #[test]
    fn rotation_sequence_mistakes() {
        let p = load(SEQ);
        let right = results(&p).unwrap();
        let t = mistaken(&p, TRANSPOSED).unwrap();
        let (a, b) = (matrix(&right["rotation"]), matrix(&t["rotation"]));
        for i in 0..3 {
            for j in 0..3 {
                assert_eq!(a[i][j], b[j][i]);
            }
        }
        let text = mistaken_problem(SEQ, &p, TRANSPOSED).unwrap();
        assert_eq!(results_of(&text)["rotation"], t["rotation"]);
        let r = mistaken(&p, REVERSED_ORDER).unwrap();
        assert_ne!(r["rotation"], right["rotation"]);
        assert!(mistaken(&p, DEGREES_AS_RADIANS).is_some());
        assert_eq!(mistaken(&p, DH_CONVENTION), None);
    }

    #[test]
    fn dh_mistakes() {
        let p = load(DH);
        for m in [
            TRANSPOSED,
            CLOCKWISE,
            REVERSED_ORDER,
            DEGREES_AS_RADIANS,
            DH_CONVENTION,
        ] {
            assert!(mistaken(&p, m).is_some(), "{m:?}");
        }
        let text = mistaken_problem(DH, &p, DH_CONVENTION).unwrap();
        assert!(text.contains("convention = \"modified\""), "{text}");
        let cw = mistaken_problem(DH, &p, CLOCKWISE).unwrap();
        assert!(
            cw.contains("theta = \"-theta1\"") && cw.contains("alpha = \"-90deg\""),
            "{cw}"
        );
        let rev = mistaken_problem(DH, &p, REVERSED_ORDER).unwrap();
        assert!(rev.find("L2").unwrap() < rev.find("L1").unwrap(), "{rev}");
        for m in [ROTATE_THEN_TRANSLATE, OTHER_ELBOW, ATAN_QUADRANT] {
            assert_eq!(mistaken(&p, m), None, "{m:?}");
        }
    }

    #[test]
    fn ik_mistakes() {
        let p = load(IK);
        let right = Value::Object(results(&p).unwrap());
        let e = mistaken(&p, OTHER_ELBOW).unwrap();
        assert_eq!(e["solutions"][0]["joints"], right["solutions"][1]["joints"]);
        let c = mistaken(&p, CLOCKWISE).unwrap();
        let t1 = |v: &Value, i: usize| v["solutions"][i]["joints"]["theta1"].as_f64().unwrap();
        // Mirrored target: the angles negated (the branches swap).
        assert!((t1(&c, 0) + t1(&right, 1)).abs() < 1e-9);
        // x < 0: atan(y/x) is off by π.
        let a = mistaken(&p, ATAN_QUADRANT).unwrap();
        let d = wrap(t1(&a, 0) - t1(&right, 0)).abs();
        assert!((d - std::f64::consts::PI).abs() < 1e-9, "{d}");
        assert_eq!(mistaken(&p, TRANSPOSED), None);
        assert_eq!(mistaken(&p, DEGREES_AS_RADIANS), None);
    }

    /// Every bundled problem: each mistaken file is solved by `solve` (page and audit
    /// included) to the value `mistaken` gives.
    #[test]
    fn mistaken_files_solve_to_the_mistaken_value() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("problems");
        let mut files = Vec::new();
        for ch in std::fs::read_dir(&root).unwrap() {
            let ch = ch.unwrap().path();
            if ch.is_dir() {
                for f in std::fs::read_dir(&ch).unwrap() {
                    let f = f.unwrap().path();
                    if f.extension().is_some_and(|e| e == "toml") {
                        files.push(f);
                    }
                }
            }
        }
        files.sort();
        let mut checked = 0;
        for f in &files {
            let text = std::fs::read_to_string(f).unwrap();
            let Ok(p) = crate::kinds::parse("t.toml", &text) else {
                continue;
            };
            let Some(right) = solved(&p) else { continue };
            for &m in Mistake::all() {
                let Some(t) = mistaken_problem(&text, &p, m) else {
                    continue;
                };
                let Some(v) = mistaken_from(&p, &right, m) else {
                    continue;
                };
                let q = crate::kinds::parse("m.toml", &t)
                    .unwrap_or_else(|e| panic!("{f:?} {m:?}: {e:?}"));
                let (_, s) =
                    crate::kinds::solve_typed(&q).unwrap_or_else(|e| panic!("{f:?} {m:?}: {e}"));
                let s = in_student_order(m, s);
                assert!(!v.answer_changed(&s), "{f:?} {m:?}");
                checked += 1;
            }
        }
        assert!(checked > 40, "{checked}");
    }

    #[test]
    fn from_the_results_is_the_same() {
        for text in [PRODUCT, ROT2D, FRAMES, SEQ, DH, IK] {
            let p = load(text);
            let right = solved(&p).unwrap();
            for &m in Mistake::all() {
                let typed = mistaken_from(&p, &right, m).map(|s| Value::Object(s.json().unwrap()));
                assert_eq!(typed, mistaken(&p, m), "{m:?}");
            }
        }
    }

    #[test]
    fn negation_as_written() {
        assert_eq!(negated("theta1"), "-theta1");
        assert_eq!(negated("-q1"), "q1");
        assert_eq!(negated("0"), "0");
        assert_eq!(negated("q2 - 90deg"), "-(q2 - 90deg)");
        assert_eq!(negated("90deg"), "-90deg");
    }
}
