//! The named mistakes that several kinds share, and the pieces the kinds' mistakes are made
//! of: TOML edits of a problem file (the order reversed, angles negated, degrees read as
//! radians) and transformations of results (a matrix transposed, points mapped by a wrong
//! matrix). A mistake of one kind only is declared in that kind's `grade.rs`.

use serde_json::Value;

use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::kinds::ik_steps::{JointValue, ReachResult};
use crate::kinds::kind::{IkBranch, IkSolutions, Mistake, PageNames, Rows};
use crate::print::latex::LegendEntry;
use crate::print::sympy::sympy;
use crate::solution::present::LabelledPoint;

/// The answer matrix transposed.
pub(crate) const TRANSPOSED: Mistake = Mistake {
    id: "transposed",
    rank: 0,
    on_answer: true,
    explanation: "Your matrix is the transpose of the right one: rows and columns are swapped (of a homogeneous transform, the rotation part Rᵀ where R is, the translation and the last row as they are, or the whole matrix).",
};

/// Every rotation angle taken clockwise (negated).
pub(crate) const CLOCKWISE: Mistake = Mistake {
    id: "clockwise",
    rank: 1,
    on_answer: false,
    explanation: "Your angles are taken clockwise: every rotation angle has the wrong sign (positive angles turn anticlockwise).",
};

/// The product of the operations (matrices, links, rotations) in the reverse order.
pub(crate) const REVERSED_ORDER: Mistake = Mistake {
    id: "reversed-order",
    rank: 2,
    on_answer: false,
    explanation: "You multiplied in the reverse order: the matrices (operations, links or rotations) are composed the other way round.",
};

/// An angle in degrees read as radians (`30deg` as 30 rad).
pub(crate) const DEGREES_AS_RADIANS: Mistake = Mistake {
    id: "degrees-as-radians",
    rank: 3,
    on_answer: false,
    explanation: "You read an angle given in degrees as radians (30° is pi/6 rad, not 30 rad).",
};

/// The translation and the rotation swapped (a rotation about a point taken as T(−p)·R·T(p),
/// or a translate-then-rotate composition the other way round).
pub(crate) const ROTATE_THEN_TRANSLATE: Mistake = Mistake {
    id: "rotate-then-translate",
    rank: 4,
    on_answer: false,
    explanation: "You swapped the translation and the rotation: a rotation about a point p is T(p)·R·T(−p), and the order of translate and rotate matters.",
};

/// The standard and the modified (Craig's) DH conventions confused.
pub(crate) const DH_CONVENTION: Mistake = Mistake {
    id: "dh-convention",
    rank: 6,
    on_answer: false,
    explanation: "You used the other DH convention: standard DH is Rz(θ)·Tz(d)·Tx(a)·Rx(α), modified (Craig's) is Rx(α)·Tx(a)·Rz(θ)·Tz(d).",
};

/// Inverse kinematics: the joint angles of the other elbow branch.
pub(crate) const OTHER_ELBOW: Mistake = Mistake {
    id: "other-elbow",
    rank: 7,
    on_answer: true,
    explanation: "Your angles are those of the other elbow branch (elbow up and elbow down swapped).",
};

/// Inverse kinematics: θ1 from atan(y/x) instead of atan2(y, x) (the quadrant lost).
pub(crate) const ATAN_QUADRANT: Mistake = Mistake {
    id: "atan-quadrant",
    rank: 8,
    on_answer: true,
    explanation: "You took atan(y/x) where atan2(y, x) is needed: the angle lands in the wrong quadrant (off by 180°).",
};

/// The mistakes of a DH table's answer (a transform or a Jacobian), as the kinds of a chain
/// declare them.
pub(crate) const DH_TABLE: &[Mistake] = &[
    TRANSPOSED,
    CLOCKWISE,
    REVERSED_ORDER,
    DEGREES_AS_RADIANS,
    DH_CONVENTION,
];

/// The mistakes of planar inverse kinematics (the two-link arm, and the SCARA's arm).
pub(crate) const INVERSE_KINEMATICS: &[Mistake] =
    &[CLOCKWISE, DEGREES_AS_RADIANS, OTHER_ELBOW, ATAN_QUADRANT];

/// The mistakes of a DH table (dh-forward and jacobian files), made on the file.
pub(crate) fn dh_file(t: &mut toml::Table, m: Mistake) -> Option<()> {
    if m == CLOCKWISE {
        for l in robot_links(t)? {
            negate_key(l, "theta")?;
            negate_key(l, "alpha")?;
        }
    } else if m == REVERSED_ORDER {
        robot_links(t)?.reverse();
    } else if m == DEGREES_AS_RADIANS {
        degrees_in_body(t);
    } else if m == DH_CONVENTION {
        let robot = t.get_mut("robot")?.as_table_mut()?;
        let modified = robot.get("convention").and_then(|v| v.as_str()) == Some("modified");
        let other = if modified { "standard" } else { "modified" };
        robot.insert("convention".into(), other.into());
    } else {
        return None;
    }
    Some(())
}

/// The mistakes of an inverse-kinematics target (ik-planar and ik-scara files), made on the
/// file.
pub(crate) fn ik_file(t: &mut toml::Table, m: Mistake) -> Option<()> {
    if m == CLOCKWISE {
        let target = t.get_mut("target")?;
        negate_key(target, "y")?;
        if target.get("phi").is_some() {
            negate_key(target, "phi")?;
        }
    } else if m == DEGREES_AS_RADIANS {
        degrees_in_body(t);
    } else {
        return None;
    }
    Some(())
}

/// The mistakes of inverse kinematics made on the answer: the other elbow, atan for atan2.
pub(crate) fn ik_results(
    right: &ReachResult,
    m: Mistake,
    g: Option<IkGeometry>,
) -> Option<ReachResult> {
    if m == OTHER_ELBOW {
        other_elbow(right)
    } else if m == ATAN_QUADRANT {
        atan_quadrant(&g?, right)
    } else {
        None
    }
}

/// Every degree literal of the kind's keys (not the header's) read as radians.
pub(crate) fn degrees_in_body(t: &mut toml::Table) {
    for (k, v) in t.iter_mut() {
        if !crate::problem::header::KEYS.contains(&k.as_str()) {
            degrees_to_radians(v);
        }
    }
}

/// Rows transposed; `None` when they are not all of one length, or there are none.
pub(crate) fn transposed<T: Clone>(rows: &[Vec<T>]) -> Option<Vec<Vec<T>>> {
    transpose_rows(rows.iter().map(Some))
}

/// Whether rows are a homogeneous matrix: square, the last row 0 … 0 1 (`is(entry, k)`: the
/// entry is the integer k).
fn is_homogeneous<T>(rows: &[Vec<T>], is: impl Fn(&T, i64) -> bool) -> bool {
    let n = rows.len();
    n >= 2
        && rows.iter().all(|r| r.len() == n)
        && (0..n).all(|j| is(&rows[n - 1][j], i64::from(j == n - 1)))
}

/// A homogeneous matrix (a rotation R, a translation p, the last row 0 … 0 1) transposed as a
/// student transposes one: Rᵀ in R's place, p and the last row kept, so that the matrix is
/// still homogeneous. A matrix that is not homogeneous is transposed whole.
fn rotation_transposed<T: Clone>(
    rows: &[Vec<T>],
    is: impl Fn(&T, i64) -> bool,
) -> Option<Vec<Vec<T>>> {
    if !is_homogeneous(rows, is) {
        return transposed(rows);
    }
    let k = rows.len() - 1;
    let mut out = rows.to_vec();
    for (i, row) in out.iter_mut().enumerate().take(k) {
        for (j, cell) in row.iter_mut().enumerate().take(k) {
            *cell = rows[j][i].clone();
        }
    }
    Some(out)
}

/// Rows of SymPy texts transposed as [`rotation_transposed`] transposes a homogeneous matrix.
pub(crate) fn transposed_homogeneous(rows: &[Vec<String>]) -> Option<Rows> {
    rotation_transposed(rows, |e, k| e.trim() == k.to_string())
}

/// A matrix transposed as [`rotation_transposed`] transposes a homogeneous matrix, its
/// entries judged as they are printed.
pub(crate) fn transposed_homogeneous_matrix(m: &Matrix<Expr>) -> Option<Matrix<Expr>> {
    let t = rotation_transposed(&m.to_rows(), |e, k| sympy(e).trim() == k.to_string())?;
    Some(Matrix::from_rows(t))
}

/// A matrix as it is printed: rows of SymPy texts.
pub(crate) fn printed(m: &Matrix<Expr>) -> Rows {
    (m.to_rows().iter())
        .map(|r| r.iter().map(sympy).collect())
        .collect()
}

/// Points as they are printed: each label with its coordinates' SymPy texts.
pub(crate) fn printed_points(ps: &[LabelledPoint]) -> Vec<(String, Vec<String>)> {
    ps.iter()
        .map(|p| (p.label.clone(), p.coords.iter().map(sympy).collect()))
        .collect()
}

/// A point's coordinates as a column of SymPy texts.
pub(crate) fn point_column(p: &LabelledPoint) -> Rows {
    p.coords.iter().map(|e| vec![sympy(e)]).collect()
}

/// Texts as a column.
pub(crate) fn column_of(v: &[String]) -> Rows {
    v.iter().map(|e| vec![e.clone()]).collect()
}

/// A results field as rows of strings.
pub(crate) fn strings(v: &Value) -> Option<Vec<Vec<String>>> {
    v.as_array()?
        .iter()
        .map(|row| {
            row.as_array()?
                .iter()
                .map(|e| e.as_str().map(str::to_string))
                .collect()
        })
        .collect()
}

fn other_elbow(right: &ReachResult) -> Option<ReachResult> {
    if right.solutions.len() != 2 {
        return None;
    }
    let mut wrong = right.clone();
    let (a, b) = wrong.solutions.split_at_mut(1);
    std::mem::swap(&mut a[0].joints, &mut b[0].joints);
    Some(wrong)
}

/// A joint's value by name, where it is a number.
fn joint(joints: &[(String, JointValue)], name: &str) -> Option<f64> {
    joints
        .iter()
        .find(|(n, _)| n == name)
        .and_then(|(_, v)| match v {
            JointValue::Value(x) => Some(*x),
            _ => None,
        })
}

/// Sets a joint's value by name, where the joint is there.
fn set_joint(joints: &mut [(String, JointValue)], name: &str, x: f64) {
    if let Some((_, v)) = joints.iter_mut().find(|(n, _)| n == name) {
        *v = JointValue::Value(x);
    }
}

fn atan_quadrant(g: &IkGeometry, right: &ReachResult) -> Option<ReachResult> {
    let (x, y) = g.wrist;
    let (l1, l2) = g.arm;
    if x == 0.0 {
        return None;
    }
    let mut wrong = right.clone();
    for s in &mut wrong.solutions {
        let t2 = joint(&s.joints, "theta2")?;
        let t1 = joint(&s.joints, "theta1")?;
        let (k1, k2) = (l1 + l2 * t2.cos(), l2 * t2.sin());
        if k1 == 0.0 {
            return None;
        }
        // atan(y/x) − atan(k2/k1) in place of atan2(y, x) − atan2(k2, k1).
        let shift = ((y / x).atan() - y.atan2(x)) - ((k2 / k1).atan() - k2.atan2(k1));
        let t1w = round12(wrap(t1 + shift));
        // The joints that follow θ1 carry the slip: θ3 = φ − θ1 − θ2, θ4 = θ1 + θ2 − φ.
        let d1 = t1w - t1;
        let (t3, t4) = (joint(&s.joints, "theta3"), joint(&s.joints, "theta4"));
        set_joint(&mut s.joints, "theta1", t1w);
        if let Some(t3) = t3 {
            set_joint(&mut s.joints, "theta3", round12(wrap(t3 - d1)));
        }
        if let Some(t4) = t4 {
            set_joint(&mut s.joints, "theta4", round12(wrap(t4 + d1)));
        }
    }
    Some(wrong)
}

/// The names of a page an answer may use: its joint variables and its legend's abbreviations.
pub(crate) fn page_names(variables: &[String], legend: &[LegendEntry]) -> PageNames {
    PageNames {
        variables: variables.to_vec(),
        abbreviations: (legend.iter())
            .map(|e| (e.name.clone(), e.sympy.clone()))
            .collect(),
    }
}

/// The solutions of a planar arm's (or a SCARA's) inverse kinematics.
pub(crate) fn reach_solutions(r: &ReachResult) -> IkSolutions {
    IkSolutions {
        reachable: r.reachable,
        branches: (r.solutions.iter())
            .map(|s| IkBranch {
                name: s.branch.to_string(),
                joints: s.joints.clone(),
            })
            .collect(),
    }
}

pub(crate) fn array<'a>(t: &'a mut toml::Table, key: &str) -> Option<&'a mut Vec<toml::Value>> {
    t.get_mut(key)?.as_array_mut()
}

pub(crate) fn frame_motions(t: &mut toml::Table) -> Option<&mut Vec<toml::Value>> {
    t.get_mut("frame")?.get_mut("motions")?.as_array_mut()
}

pub(crate) fn robot_links(t: &mut toml::Table) -> Option<&mut Vec<toml::Value>> {
    t.get_mut("robot")?.get_mut("links")?.as_array_mut()
}

/// Replaces the string under `key` by its negation.
pub(crate) fn negate_key(v: &mut toml::Value, key: &str) -> Option<()> {
    let tbl = v.as_table_mut()?;
    let s = tbl.get(key)?.as_str()?.to_string();
    tbl.insert(key.into(), negated(&s).into());
    Some(())
}

/// The negation of an expression as a person writes it: `0` stays, `-x` is `x`, a single
/// name or number gets a sign, anything else is parenthesised.
pub(crate) fn negated(s: &str) -> String {
    let t = s.trim();
    let simple = |u: &str| {
        !u.is_empty()
            && u.chars()
                .all(|c| c.is_alphanumeric() || c == '_' || c == '.' || c == '°')
    };
    if t == "0" {
        return "0".into();
    }
    if let Some(rest) = t.strip_prefix('-')
        && simple(rest.trim())
    {
        return rest.trim().to_string();
    }
    if simple(t) {
        format!("-{t}")
    } else {
        format!("-({t})")
    }
}

/// Every angle literal in degrees (`30deg`, `30°`) in the strings of `v` written in radians.
pub(crate) fn degrees_to_radians(v: &mut toml::Value) {
    match v {
        toml::Value::String(s) => *s = deg_literals_to_rad(s),
        toml::Value::Array(a) => a.iter_mut().for_each(degrees_to_radians),
        toml::Value::Table(t) => t.iter_mut().for_each(|(_, v)| degrees_to_radians(v)),
        _ => {}
    }
}

/// `theta1 - 90deg` → `theta1 - 90rad`; `30°` → `30rad`.
pub(crate) fn deg_literals_to_rad(s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let starts_number = (c.is_ascii_digit() || c == '.')
            && (i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_'));
        if starts_number {
            let mut j = i;
            while j < chars.len() && (chars[j].is_ascii_digit() || chars[j] == '.') {
                j += 1;
            }
            let num: String = chars[i..j].iter().collect();
            let rest: String = chars[j..].iter().collect();
            let after_ok = |k: usize| {
                chars
                    .get(k)
                    .is_none_or(|c| !(c.is_alphanumeric() || *c == '_'))
            };
            if rest.starts_with("deg") && after_ok(j + 3) {
                out.push_str(&num);
                out.push_str("rad");
                i = j + 3;
                continue;
            }
            if rest.starts_with('°') {
                out.push_str(&num);
                out.push_str("rad");
                i = j + 1;
                continue;
            }
            out.push_str(&num);
            i = j;
            continue;
        }
        out.push(c);
        i += 1;
    }
    out
}

/// Swaps each adjacent pair whose keys are `a` and `b` (either order), left to right.
pub(crate) fn swap_pairs(
    items: &mut [toml::Value],
    key: impl Fn(&toml::Value) -> Option<String>,
    a: &str,
    b: &str,
) {
    let mut i = 0;
    while i + 1 < items.len() {
        let (k1, k2) = (key(&items[i]), key(&items[i + 1]));
        let pair = matches!((k1.as_deref(), k2.as_deref()), (Some(x), Some(y)) if (x == a && y == b) || (x == b && y == a));
        if pair {
            items.swap(i, i + 1);
            i += 2;
        } else {
            i += 1;
        }
    }
}

/// Rows (each `None` where a row is no array) transposed; `None` when they are not all arrays
/// of one length, or there are none.
fn transpose_rows<'a, T: Clone + 'a>(
    rows: impl IntoIterator<Item = Option<&'a Vec<T>>>,
) -> Option<Vec<Vec<T>>> {
    let mut out: Option<Vec<Vec<T>>> = None;
    for r in rows {
        let r = r?;
        let cols = out.get_or_insert_with(|| vec![Vec::new(); r.len()]);
        if r.len() != cols.len() {
            return None;
        }
        for (j, e) in r.iter().enumerate() {
            cols[j].push(e.clone());
        }
    }
    out
}

/// A TOML array of rows transposed.
pub(crate) fn transpose_value(rows: &toml::Value) -> Option<toml::Value> {
    let t = transpose_rows(rows.as_array()?.iter().map(toml::Value::as_array))?;
    Some(toml::Value::Array(
        t.into_iter().map(toml::Value::Array).collect(),
    ))
}

/// A JSON matrix (array of rows) transposed; `null` stays.
pub(crate) fn transpose_json(v: &Value) -> Option<Value> {
    if v.is_null() {
        return Some(Value::Null);
    }
    let t = transpose_rows(v.as_array()?.iter().map(Value::as_array))?;
    Some(Value::Array(t.into_iter().map(Value::Array).collect()))
}

/// A matrix's canonical forms.
pub(crate) fn expanded(m: &Matrix<Expr>) -> Option<Vec<Vec<Poly>>> {
    Some(m.expand().ok()?.to_rows())
}

/// Each point mapped by the homogeneous matrix `m`, labelled as the corresponding `labels`
/// item; `w`: points (1) or vectors (0).
pub(crate) fn mapped_by(
    m: &[Vec<Poly>],
    points: &[LabelledPoint],
    labels: &[LabelledPoint],
    w: bool,
) -> Option<Vec<LabelledPoint>> {
    let n = m.len().checked_sub(1)?;
    let mut out = Vec::new();
    for (p, l) in points.iter().zip(labels) {
        let mut v: Vec<Poly> = (p.coords.iter())
            .map(|e| e.expand().ok())
            .collect::<Option<_>>()?;
        if v.len() != n {
            return None;
        }
        v.push(if w { Poly::int(1) } else { Poly::zero() });
        let mut image = Vec::new();
        for row in m.iter().take(n) {
            let mut sum = Poly::zero();
            for (a, b) in row.iter().zip(&v) {
                sum = sum.add(&a.mul(b).ok()?);
            }
            image.push(compact(&sum));
        }
        out.push(LabelledPoint::new(l.label.clone(), &image));
    }
    Some(out)
}

/// The target (the wrist point for three links), the two arm lengths and the tool angle φ
/// of an inverse-kinematics problem, in floating point.
pub(crate) struct IkGeometry {
    pub(crate) wrist: (f64, f64),
    pub(crate) arm: (f64, f64),
}

/// Rounds as the results do (12 decimals).
pub(crate) fn round12(x: f64) -> f64 {
    (x * 1e12).round() / 1e12
}

/// Wraps an angle into (−π, π].
pub(crate) fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let mut r = a.rem_euclid(t);
    if r > std::f64::consts::PI {
        r -= t;
    }
    r
}
