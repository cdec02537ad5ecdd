//! Which closed form a six-joint table has, decided by conditions proven on its symbolic link
//! transforms (never by the robot's name), and the symbolic equations of that form.
//!
//! - **Spherical wrist** (Pieper): the origin of frame 5 stays put when joint 6 turns (⁶p₅ is
//!   free of q6) and, seen from frame 3, when joints 4 and 5 turn (³p₅ is free of q4, q5): a
//!   point on all three wrist axes, the wrist centre. Its position is the arm's problem
//!   (q1 from the component of ¹p that q2, q3 cannot change, q3 from the squared norm, q2
//!   from a linear system), and ³R₆ = (⁰R₃)ᵀ·R the wrist's, read by its Euler pattern.
//! - **Three parallel axes** (the UR family, after Hawkins): a direction of frame 1 that
//!   joints 2, 3 and 4 leave unchanged (a row of ¹R₄ free of q2, q3, q4); the origin of frame 5
//!   is fixed in frame 6 and its component along that direction is constant, which gives q1;
//!   the same row of ¹R₆ gives q5 and q6; a point on axis 4 gives the planar problem of q2, q3;
//!   q4 is read off its link matrix.

use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::{Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Joint};

use super::orientation::{
    Euler, Lined, SingleJoint, find_euler, find_lined, find_row, find_single,
};
use super::position::{Shoulder, TwoJoint, TwoJointError, apply, free_of, mentions, position};
use super::{rotation_polys, wrist_symbols};

/// The closed-form method a table allows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Method {
    SphericalWrist,
    ParallelAxes,
}

/// A point fixed in the last frame: its coordinates in frame 6, and in the frame where the
/// joints before it see it (frame 3 for a spherical wrist, frame 4 for parallel axes).
#[derive(Clone, Debug)]
pub(crate) struct FixedPoint {
    pub(crate) in_last: [Poly; 3],
    pub(crate) local: [Poly; 3],
}

/// The orientation part of the method.
// One a derivation: the size of a variant does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub(crate) enum WristPart {
    /// ³R₆ with its Euler pattern (joints 4, 5, 6), and where the wrist lines up.
    Spherical {
        r36: Matrix<Poly>,
        euler: Euler,
        lined: Vec<Lined>,
    },
    /// Row k of ¹R₆ in q5, q6 with its pattern, the same row of (⁰R₁)ᵀ·R in the target's
    /// symbols; the point on axis 4 in frame 4; q4 from its link matrix.
    Parallel {
        row: [Poly; 3],
        lhs: [Poly; 3],
        pattern: Euler,
        point: [Poly; 3],
        single: SingleJoint,
    },
}

/// A six-joint table's inverse kinematics in symbols: the method, its equations, each shape
/// proven exactly, and the closed form ⁰T₆ for the exact checks of the solutions.
#[derive(Clone, Debug)]
pub(crate) struct Arm {
    pub(crate) method: Method,
    pub(crate) convention: Convention,
    pub(crate) joints: Vec<Symbol>,
    pub(crate) prismatic: Vec<bool>,
    /// Each link's transform, canonical in the joints.
    pub(crate) links: Vec<Matrix<Poly>>,
    pub(crate) point: FixedPoint,
    pub(crate) shoulder: Shoulder,
    pub(crate) two: TwoJoint,
    pub(crate) wrist: WristPart,
    /// ⁰T₆, canonical in the joints.
    pub(crate) forward: Matrix<Poly>,
    /// Each link's d, canonical (a prismatic joint's length), and each link's a.
    pub(crate) ds: Vec<Poly>,
    pub(crate) a_s: Vec<Poly>,
    /// The identities proven while reading the shapes, and their canonical terms.
    pub(crate) identities: usize,
    pub(crate) terms: usize,
}

/// A condition of a method that the table fails: what, and which row and field of the table
/// makes it fail (0-based link, field name), where that can be told.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Failed {
    pub(crate) method: Option<Method>,
    pub(crate) message: String,
    pub(crate) at: Option<(usize, &'static str)>,
    /// The spherical wrist's conditions hold and the arm's position problem fails: the
    /// condition a refusal names first (located at `[robot]` when no field is to blame), the
    /// other method's being beside the point.
    pub(crate) wrist_met: bool,
}

/// Why a table has no closed form here: the first condition each method fails.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Refusal {
    /// Not an arm of six joints (the count, or the fixed link).
    Shape(Failed),
    /// Neither method applies.
    Methods(Vec<Failed>),
    /// An expansion beyond the budgets.
    TooLarge(TooLarge),
}

impl From<TooLarge> for Refusal {
    fn from(t: TooLarge) -> Self {
        Refusal::TooLarge(t)
    }
}

impl From<ProductError> for Refusal {
    fn from(e: ProductError) -> Self {
        match e {
            ProductError::TooLarge(t) => Refusal::TooLarge(t),
            ProductError::Shape(_) => Refusal::TooLarge(TooLarge::terms(0)),
        }
    }
}

fn product(ms: &[&Matrix<Poly>]) -> Result<Matrix<Poly>, ProductError> {
    let mut t = Matrix::<Poly>::identity(4);
    for m in ms {
        t = t.mul(m)?;
    }
    Ok(t)
}

fn rotation(t: &Matrix<Poly>) -> Matrix<Poly> {
    Matrix::from_fn(3, 3, |i, j| t.get(i, j).clone())
}

fn inverse(t: &Matrix<Poly>) -> Result<Matrix<Poly>, Refusal> {
    match t.htm_inverse() {
        Some(r) => Ok(r?),
        None => Err(Refusal::TooLarge(TooLarge::terms(0))),
    }
}

fn origin() -> [Poly; 3] {
    [Poly::zero(), Poly::zero(), Poly::zero()]
}

/// Counts an identity checked exactly and its terms.
struct Tally {
    identities: usize,
    terms: usize,
}

impl Tally {
    /// Each canonical form of `ps` checked exactly (a shape read, an entry free of a joint).
    fn add(&mut self, ps: &[&Poly]) {
        self.identities += ps.len();
        self.terms += ps.iter().map(|p| p.len()).sum::<usize>();
    }
}

/// The method of a six-joint chain and its symbolic equations, or why there is none.
pub(crate) fn classify(chain: &Chain) -> Result<Arm, Refusal> {
    let n = chain.links.len();
    let joints = chain.variables();
    if let Some(k) = chain.links.iter().position(|l| l.joint == Joint::Fixed) {
        return Err(Refusal::Shape(Failed {
            method: None,
            message: format!(
                "link {} is fixed; ik-spatial solves a table of six moving joints",
                k + 1
            ),
            at: Some((k, "joint")),
            wrist_met: false,
        }));
    }
    if n != 6 {
        return Err(Refusal::Shape(Failed {
            method: None,
            message: format!(
                "the arm has {n} joints; ik-spatial solves arms of six (three for the position, three for the orientation)"
            ),
            at: None,
            wrist_met: false,
        }));
    }
    let prismatic: Vec<bool> = chain
        .links
        .iter()
        .map(|l| l.joint == Joint::Prismatic)
        .collect();
    let mut links = Vec::with_capacity(6);
    for l in &chain.links {
        links.push(l.matrix(chain.convention).expand()?);
    }
    let forward = product(&links.iter().collect::<Vec<_>>())?;
    let mut ds = Vec::with_capacity(6);
    let mut a_s = Vec::with_capacity(6);
    for l in &chain.links {
        ds.push(l.d.expand()?);
        a_s.push(l.a.expand()?);
    }
    let mut failed = Vec::new();
    match spherical(chain, &joints, &prismatic, &links) {
        Ok((point, shoulder, two, wrist, tally)) => {
            return Ok(Arm {
                method: Method::SphericalWrist,
                convention: chain.convention,
                joints,
                prismatic,
                links,
                point,
                shoulder,
                two,
                wrist,
                forward,
                ds,
                a_s,
                identities: tally.identities,
                terms: tally.terms,
            });
        }
        Err(Attempt::Failed(f)) => failed.push(f),
        Err(Attempt::Refused(r)) => return Err(r),
    }
    match parallel(chain, &joints, &prismatic, &links) {
        Ok((point, shoulder, two, wrist, tally)) => Ok(Arm {
            method: Method::ParallelAxes,
            convention: chain.convention,
            joints,
            prismatic,
            links,
            point,
            shoulder,
            two,
            wrist,
            forward,
            ds,
            a_s,
            identities: tally.identities,
            terms: tally.terms,
        }),
        Err(Attempt::Failed(f)) => {
            failed.push(f);
            Err(Refusal::Methods(failed))
        }
        Err(Attempt::Refused(r)) => Err(r),
    }
}

enum Attempt {
    Failed(Failed),
    Refused(Refusal),
}

impl From<TooLarge> for Attempt {
    fn from(t: TooLarge) -> Self {
        Attempt::Refused(Refusal::TooLarge(t))
    }
}

impl From<ProductError> for Attempt {
    fn from(e: ProductError) -> Self {
        Attempt::Refused(e.into())
    }
}

impl From<Refusal> for Attempt {
    fn from(r: Refusal) -> Self {
        Attempt::Refused(r)
    }
}

type Parts = (FixedPoint, Shoulder, TwoJoint, WristPart, Tally);

fn fail(method: Method, message: String, at: Option<(usize, &'static str)>) -> Attempt {
    Attempt::Failed(Failed {
        method: Some(method),
        message,
        at,
        wrist_met: false,
    })
}

/// A condition of the spherical wrist's position problem that fails, its wrist being one.
fn fail_arm(message: String) -> Attempt {
    Attempt::Failed(Failed {
        method: Some(Method::SphericalWrist),
        message,
        at: None,
        wrist_met: true,
    })
}

/// The first of the table entries `candidates` (link, field) that is not zero: the one that
/// keeps a condition from holding.
fn culprit(chain: &Chain, candidates: &[(usize, &'static str)]) -> Option<(usize, &'static str)> {
    candidates.iter().copied().find(|(i, f)| {
        let l = &chain.links[*i];
        match *f {
            "a" => !l.a.is_zero(),
            "d" => !l.d.is_zero(),
            _ => true,
        }
    })
}

fn name(q: &Symbol) -> String {
    q.name().to_string()
}

fn two_joint_message(e: &TwoJointError, q2: &Symbol, q3: &Symbol) -> String {
    match e {
        TwoJointError::NormDepends => format!(
            "the squared distance of the point from frame 1's origin (and from any frame origin on axis 2) still depends on {}, so {} cannot be found from it",
            name(q2),
            name(q3)
        ),
        TwoJointError::NormShape => format!(
            "the squared distance of the point from frame 1 is not of the form K0 + K1·cos {q} + K2·sin {q} (or a quadratic in {q})",
            q = name(q3)
        ),
        TwoJointError::NotLinear => format!(
            "the point's position is not linear in the cosine and sine of {}",
            name(q2)
        ),
        TwoJointError::TooLarge(t) => t.to_string(),
    }
}

/// The points fixed in frame 1 that the arm's reach may be measured from: frame 1's origin
/// (on axis 2 in a standard table), then the origin of frame 2 where joint 2 does not move it
/// (¹p₂ free of q2: a point of axis 2; in a modified table, the shoulder offset a₁ along x₁
/// and d₂ along axis 2). A point the second joint turns about keeps its distance from every
/// point of that joint's axis; [`TwoJoint::find`] proves it for the centre it takes.
fn centres(links: &[Matrix<Poly>], q2: &Symbol) -> Vec<[Poly; 3]> {
    let mut out = vec![origin()];
    let p2 = position(&links[1]);
    if p2.iter().all(|p| !mentions(p, q2)) && p2.iter().any(|p| !p.is_zero()) {
        out.push(p2);
    }
    out
}

/// The spherical wrist, or the first condition that does not hold.
fn spherical(
    chain: &Chain,
    q: &[Symbol],
    prismatic: &[bool],
    links: &[Matrix<Poly>],
) -> Result<Parts, Attempt> {
    let m = Method::SphericalWrist;
    let conv = chain.convention;
    if let Some(i) = (3..6).find(|i| prismatic[*i]) {
        return Err(fail(
            m,
            format!(
                "joint {} is prismatic; a spherical wrist turns about three axes",
                i + 1
            ),
            Some((i, "joint")),
        ));
    }
    if prismatic[0] || prismatic[1] {
        let i = usize::from(!prismatic[0]);
        return Err(fail(
            m,
            format!(
                "joint {} is prismatic; the position is solved for a revolute joint 1 and 2",
                i + 1
            ),
            Some((i, "joint")),
        ));
    }
    let mut tally = Tally {
        identities: 0,
        terms: 0,
    };
    // ⁶p₅: the origin of frame 5 seen from frame 6 must not move with q6.
    let inv6 = inverse(&links[5])?;
    let in_last = position(&inv6);
    if in_last.iter().any(|p| mentions(p, &q[5])) {
        let at = match conv {
            Convention::Standard => None,
            Convention::Modified => culprit(chain, &[(5, "a")]),
        };
        return Err(fail(
            m,
            format!(
                "the axes of joints 4, 5 and 6 do not meet in one point: the origin of frame 5 is not on the axis of joint 6 (⁶p₅ moves with {})",
                name(&q[5])
            ),
            at,
        ));
    }
    tally.add(&in_last.iter().collect::<Vec<_>>());
    // ³p₅: the same point seen from frame 3 must not move with q4, q5.
    let t35 = product(&[&links[3], &links[4]])?;
    let local = position(&t35);
    for (j, qj) in [(4usize, &q[4]), (3, &q[3])] {
        if local.iter().any(|p| mentions(p, qj)) {
            let candidates: &[(usize, &'static str)] = match (conv, j) {
                (Convention::Standard, 4) => &[(4, "a")],
                (Convention::Standard, _) => &[(3, "a"), (4, "d")],
                (Convention::Modified, 4) => &[],
                (Convention::Modified, _) => &[(4, "a"), (4, "d")],
            };
            return Err(fail(
                m,
                format!(
                    "the axes of joints 4, 5 and 6 do not meet in one point: the origin of frame 5, on the axis of joint 6, moves with {} (³p₅ depends on it)",
                    name(qj)
                ),
                culprit(chain, candidates),
            ));
        }
    }
    tally.add(&local.iter().collect::<Vec<_>>());
    // ³R₆ and its Euler pattern.
    let t36 = t35.mul(&links[5])?;
    let r36 = rotation(&t36);
    let Some(euler) = find_euler(&r36, &q[3], &q[4], &q[5]) else {
        return Err(fail(
            m,
            format!(
                "³R₆ has no entry ±cos {q5} (or ±sin {q5}) whose row and column are ±sin {q5} (or ±cos {q5}) times the cosine and sine of {q4} and {q6}: the wrist axes are not those of an Euler set",
                q4 = name(&q[3]),
                q5 = name(&q[4]),
                q6 = name(&q[5])
            ),
            None,
        ));
    };
    tally.add(&r36.entries().collect::<Vec<_>>());
    let lined = find_lined(&r36, &euler, &q[3], &q[5]);
    // The position: (⁰T₁)⁻¹·p_c = ¹T₃·³p₅.
    let lhs = apply(&inverse(&links[0])?, &wrist_symbols())?;
    let rhs = apply(&product(&[&links[1], &links[2]])?, &local)?;
    let Some(shoulder) = Shoulder::find(&q[0], lhs, rhs, &q[1..3]) else {
        // A modified table's axis 2 is the z axis of frame 2: along no axis of frame 1 unless
        // the twist α₁ in joint 2's row is a multiple of 90°.
        let r12 = rotation(&links[1]);
        let skew = conv == Convention::Modified
            && (0..3).filter(|&i| !r12.get(i, 2).is_zero()).count() > 1;
        let why = if skew {
            " (a modified table's axis 2 is along an axis of frame 1 only when the twist in joint 2's row is a multiple of 90°; the standard table has it)"
        } else {
            ""
        };
        return Err(fail_arm(format!(
            "no component of the wrist centre in frame 1 is free of {} and {}: {} cannot be found first{why}",
            name(&q[1]),
            name(&q[2]),
            name(&q[0])
        )));
    };
    tally.add(&[&shoulder.lhs[shoulder.k], &shoulder.rhs[shoulder.k]]);
    let centres = centres(links, &q[1]);
    let two = TwoJoint::find(
        &q[1],
        &q[2],
        prismatic[2],
        shoulder.rhs.clone(),
        shoulder.k,
        &centres,
    )
    .map_err(|e| fail_arm(two_joint_message(&e, &q[1], &q[2])))?;
    tally.add(&[&two.norm, &two.rhs[two.rows[0]], &two.rhs[two.rows[1]]]);
    let point = FixedPoint { in_last, local };
    let wrist = WristPart::Spherical { r36, euler, lined };
    Ok((point, shoulder, two, wrist, tally))
}

/// The parallel-axes method, or the first condition that does not hold.
fn parallel(
    chain: &Chain,
    q: &[Symbol],
    prismatic: &[bool],
    links: &[Matrix<Poly>],
) -> Result<Parts, Attempt> {
    let m = Method::ParallelAxes;
    let conv = chain.convention;
    if let Some(i) = (0..6).find(|i| prismatic[*i]) {
        return Err(fail(
            m,
            format!(
                "joint {} is prismatic; this method turns six revolute joints",
                i + 1
            ),
            Some((i, "joint")),
        ));
    }
    let mut tally = Tally {
        identities: 0,
        terms: 0,
    };
    // A direction of frame 1 (a row k of ¹R₃, then of ¹R₄) that joints 2, 3 (and 4) leave as it is.
    let twist_at = |axis: usize| -> (usize, &'static str) {
        // The twist between the axes of joints `axis` and `axis + 1` (1-based).
        match conv {
            Convention::Standard => (axis - 1, "alpha"),
            Convention::Modified => (axis, "alpha"),
        }
    };
    let t13 = product(&[&links[1], &links[2]])?;
    let r13 = rotation(&t13);
    let Some(k) = (0..3).find(|&k| (0..3).all(|j| free_of(r13.get(k, j), &q[1..3]))) else {
        return Err(fail(
            m,
            "the axes of joints 2 and 3 are not parallel (no direction of frame 1 is left unchanged by both)".into(),
            Some(twist_at(2)),
        ));
    };
    let t14 = t13.mul(&links[3])?;
    let r14 = rotation(&t14);
    if !(0..3).all(|j| free_of(r14.get(k, j), &q[1..4])) {
        return Err(fail(
            m,
            "the axis of joint 4 is not parallel to those of joints 2 and 3".into(),
            Some(twist_at(3)),
        ));
    }
    tally.add(&(0..3).map(|j| r14.get(k, j)).collect::<Vec<_>>());
    // The origin of frame 5: fixed in frame 6 and, along the direction k, constant.
    let inv6 = inverse(&links[5])?;
    let in_last = position(&inv6);
    if in_last.iter().any(|p| mentions(p, &q[5])) {
        return Err(fail(
            m,
            format!(
                "the origin of frame 5 is not on the axis of joint 6 (⁶p₅ moves with {})",
                name(&q[5])
            ),
            match conv {
                Convention::Standard => None,
                Convention::Modified => culprit(chain, &[(5, "a")]),
            },
        ));
    }
    let local = position(&links[4]);
    if local.iter().any(|p| mentions(p, &q[4])) {
        return Err(fail(
            m,
            format!(
                "the origin of frame 5 is not on the axis of joint 5 (⁴p₅ moves with {})",
                name(&q[4])
            ),
            match conv {
                Convention::Standard => culprit(chain, &[(4, "a")]),
                Convention::Modified => None,
            },
        ));
    }
    tally.add(&in_last.iter().chain(&local).collect::<Vec<_>>());
    let lhs = apply(&inverse(&links[0])?, &wrist_symbols())?;
    let rhs = apply(&t14, &local)?;
    let Some(shoulder) = Shoulder::find(&q[0], lhs, rhs, &q[1..5]) else {
        return Err(fail(
            m,
            format!(
                "the origin of frame 5 moves along the parallel axes: {} cannot be found first",
                name(&q[0])
            ),
            None,
        ));
    };
    if shoulder.k != k {
        return Err(fail(
            m,
            "the constant component of the wrist point is not along the parallel axes".into(),
            None,
        ));
    }
    tally.add(&[&shoulder.lhs[shoulder.k], &shoulder.rhs[shoulder.k]]);
    // Row k of ¹R₆ in q5, q6, and the same row from the target.
    let t16 = t14.mul(&links[4])?.mul(&links[5])?;
    let row: [Poly; 3] = [0, 1, 2].map(|j| t16.get(k, j).clone());
    if !row.iter().all(|p| free_of(p, &q[1..4])) {
        return Err(fail(
            m,
            "the parallel direction seen from frame 6 depends on joints 2 to 4".into(),
            None,
        ));
    }
    let Some(pattern) = find_row(&row, &q[4], &q[5]) else {
        return Err(fail(
            m,
            format!(
                "the parallel direction seen from frame 6 has no entry ±cos {q5} with the others ±sin {q5} times the cosine and sine of {q6}",
                q5 = name(&q[4]),
                q6 = name(&q[5])
            ),
            None,
        ));
    };
    tally.add(&row.iter().collect::<Vec<_>>());
    let inv1 = inverse(&links[0])?;
    let rot = rotation_polys();
    let lhs_row: [Poly; 3] = [0, 1, 2].map(|j| {
        let mut v = Poly::zero();
        for (l, rl) in rot.iter().enumerate() {
            v = v.add(&inv1.get(k, l).mul(&rl[j]).expect("small"));
        }
        v
    });
    // A point on axis 4: fixed in frame 4, moved only by joints 2 and 3 in frame 1.
    let inv4 = inverse(&links[3])?;
    let candidates = [position(&inv4), origin()];
    let mut found = None;
    for v in candidates {
        if v.iter().any(|p| mentions(p, &q[3])) {
            continue;
        }
        let in1 = apply(&t14, &v)?;
        if in1.iter().any(|p| mentions(p, &q[3])) {
            continue;
        }
        found = Some((v, in1));
        break;
    }
    let Some((point, in1)) = found else {
        return Err(fail(
            m,
            "no frame origin on the axis of joint 4 is moved by joints 2 and 3 alone".into(),
            None,
        ));
    };
    let two = TwoJoint::find(&q[1], &q[2], false, in1, k, &centres(links, &q[1]))
        .map_err(|e| fail(m, two_joint_message(&e, &q[1], &q[2]), None))?;
    tally.add(&point.iter().collect::<Vec<_>>());
    tally.add(&[&two.norm, &two.rhs[two.rows[0]], &two.rhs[two.rows[1]]]);
    let Some(single) = find_single(&links[3], &q[3]) else {
        return Err(fail(
            m,
            format!(
                "the link matrix of joint 4 has no entries ±cos {q} and ±sin {q}",
                q = name(&q[3])
            ),
            None,
        ));
    };
    tally.add(&[
        links[3].get(single.cos_at.0, single.cos_at.1),
        links[3].get(single.sin_at.0, single.sin_at.1),
    ]);
    Ok((
        FixedPoint { in_last, local },
        shoulder,
        two,
        WristPart::Parallel {
            row,
            lhs: lhs_row,
            pattern,
            point,
            single,
        },
        tally,
    ))
}
