//! The derivation of an ik-spatial problem: the pose the chain must reach (⁰T₆ =
//! base⁻¹·T·tool⁻¹), every formula of the method evaluated at it (exactly where the numbers
//! are exact), the branches and degenerate cases, and every solution put back through the
//! forward kinematics: exactly (the closed form ⁰T₆ at the exact joint values against the exact
//! pose) where the joints are exact, and always numerically with nalgebra to 10⁻¹².

use nalgebra::Matrix4;
use serde::Serialize;

use crate::algebra::number::Number;
use crate::algebra::poly::exact_fifteens;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh_float::numeric_frame;
use crate::kinematics::ik_spatial::branches::{
    Beyond, Elbow, JointValue as Joint, Pose, Shoulder, Solution, Solved, Wrist, solve,
};
use crate::kinematics::ik_spatial::classify::{Method, WristPart};
use crate::kinematics::ik_spatial::value::{Env, Val};
use crate::kinds::ik_spatial::input::IkSpatial;
use crate::kinds::ik_steps::JointValue;
use crate::kinds::kind::Derivation;
use crate::print::numbers::round12;
use crate::solution::{Outcome, SolveError, Spatial, Unreachable};
use crate::verify::verify_pose;

/// The results of an ik-spatial problem; the JSON `results`.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct SpatialResult {
    /// `spherical-wrist` or `parallel-axes`.
    pub(crate) method: Method,
    /// The wrist's Euler set (`ZYZ` or `ZYX`), for a spherical wrist.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) euler: Option<&'static str>,
    /// The wrist point in frame 0: the wrist centre, or the origin of frame 5 (parallel axes).
    pub(crate) wrist_point: [f64; 3],
    pub(crate) reachable: bool,
    /// A degenerate pose with a free joint: each family is shown by one member.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub(crate) infinitely_many: bool,
    /// How many solutions there are (each family counted once), before a `branch` chooses.
    pub(crate) count: usize,
    /// The branch the file asks for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) branch: Option<String>,
    pub(crate) solutions: Vec<SolutionResult>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub(crate) degenerate: Vec<Degenerate>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) unreachable: Option<OutOfReach>,
    #[serde(skip)]
    pub(crate) work: SpatialWork,
}

/// One solution: its branch, whether it was proven exactly, each joint by name (radians for a
/// revolute joint, a length for a prismatic one; a free joint `"arbitrary"`, a joint that follows
/// it an expression in it).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub(crate) struct SolutionResult {
    pub(crate) branch: String,
    pub(crate) shoulder: Shoulder,
    pub(crate) elbow: Elbow,
    pub(crate) wrist: Wrist,
    pub(crate) exact: bool,
    #[serde(serialize_with = "joints")]
    pub(crate) joints: Vec<(String, JointValue)>,
    /// The joints that are free in this solution's family but on which the others depend other
    /// than linearly: each shown at the value given (0), the others for that value.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub(crate) free: Vec<String>,
}

fn joints<S: serde::Serializer>(j: &[(String, JointValue)], s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    let mut map = s.serialize_map(Some(j.len()))?;
    for (name, v) in j {
        map.serialize_entry(name, v)?;
    }
    map.end()
}

/// A degenerate case met at this target, with the family it makes.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct Degenerate {
    /// `wrist-lined-up`, `wrist-point-on-axis-1`, `wrist-point-on-axis-2`, `shoulder-single`,
    /// `elbow-stretched`, `elbow-folded`, `boom-single`.
    pub(crate) case: &'static str,
    /// The joint that is free, if any (shown at 0).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) free: Option<String>,
    /// For a lined-up wrist: the combination of the outer joints that is fixed (`q4 + q6`,
    /// SymPy syntax) and its value in radians.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) combination: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) value: Option<f64>,
}

/// Why there is no solution, with the numbers.
#[derive(Clone, Debug, Serialize)]
#[serde(tag = "reason", rename_all = "kebab-case")]
pub(crate) enum OutOfReach {
    /// The wrist point nearer to axis 1 than the arm's offset.
    Shoulder { distance: f64, offset: f64 },
    /// The wrist point beyond (or within) the arm's reach from the shoulder.
    Arm { r: f64, r_min: f64, r_max: Option<f64> },
    /// No solution on the asked branch.
    Branch { reached: Vec<String> },
}

/// What the page shows that the results do not carry.
#[derive(Clone, Debug)]
pub(crate) struct SpatialWork {
    /// The named numbers, each with its value.
    pub(crate) named: Vec<(Symbol, Val)>,
    /// The pose asked for in the world, and the one the chain must reach, ⁰T₆ (3×4).
    pub(crate) world: [[Val; 4]; 3],
    pub(crate) pose: [[Val; 4]; 3],
    /// Whether ⁰T₆ differs from the pose asked for (a base or tool frame).
    pub(crate) ends: bool,
    pub(crate) solved: Solved,
    /// Each solution of `solved`, proven exactly or not, and whether the branch asked for
    /// chose it.
    pub(crate) exact: Vec<bool>,
    pub(crate) chosen: Vec<bool>,
}

/// The value of an expression: exact when it has one, and in floating point.
fn val(p: &IkSpatial, e: &crate::algebra::expr::Expr) -> Val {
    Val {
        exact: p.values.exact(e),
        float: p.values.float(e),
    }
}

fn matrix_vals(p: &IkSpatial, m: &crate::algebra::matrix::Matrix<crate::algebra::expr::Expr>) -> [[Val; 4]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| val(p, m.get(i, j))))
}

fn mul(a: &[[Val; 4]; 4], b: &[[Val; 4]; 4]) -> [[Val; 4]; 4] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let mut s = Val::int(0);
            for k in 0..4 {
                s = s.add(&a[i][k].mul(&b[k][j]));
            }
            s
        })
    })
}

/// [R p; 0 1]⁻¹ = [Rᵀ −Rᵀp; 0 1].
fn rigid_inverse(m: &[[Val; 4]; 4]) -> [[Val; 4]; 4] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            if i == 3 {
                Val::int(i64::from(j == 3))
            } else if j < 3 {
                m[j][i].clone()
            } else {
                m.iter()
                    .take(3)
                    .fold(Val::int(0), |s, row| s.sub(&row[i].mul(&row[3])))
            }
        })
    })
}

/// The symbols' values: the named numbers and every `[values]` entry.
fn params(p: &IkSpatial) -> (Env, Vec<(Symbol, Val)>) {
    let mut env = Env::default();
    for (s, n) in &p.values.0 {
        env.set(s, Val::exact(n.clone()));
    }
    let mut named = Vec::new();
    for (s, e) in &p.named {
        let v = val(p, e);
        env.set(s, v.clone());
        named.push((s.clone(), v));
    }
    (env, named)
}

/// The exact cosine and sine of an angle that is a multiple of 15° within 10⁻⁹ rad, if it is
/// one (a guess: the exact check that follows decides).
fn fifteens(rad: f64) -> Option<(Number, Number)> {
    let step = std::f64::consts::PI / 12.0;
    let k = (rad / step).round();
    ((rad - k * step).abs() < 1e-9).then(|| exact_fifteens(k as i64))
}

/// Whether a solution reaches the pose exactly: every joint exact (or a multiple of 15°), the
/// closed form ⁰T₆ at those values equal to the exact pose, entry by entry, and cos² + sin² = 1.
pub(crate) fn proven_exactly(
    p: &IkSpatial,
    params: &Env,
    pose: &[[Val; 4]; 3],
    joints: &[Joint],
) -> bool {
    let arm = &p.arm;
    if pose.iter().flatten().any(|v| !v.is_exact()) {
        return false;
    }
    let mut env = params.clone();
    for (q, j) in arm.joints.iter().zip(joints) {
        match j {
            Joint::Angle { c, s, rad } => {
                let (ce, se) = match (&c.exact, &s.exact) {
                    (Some(a), Some(b)) => (a.clone(), b.clone()),
                    _ => match fifteens(*rad) {
                        Some(cs) => cs,
                        None => return false,
                    },
                };
                if !(&(&ce * &ce) + &(&se * &se)).is_one() {
                    return false;
                }
                env.set_angle(q, Val::exact(ce), Val::exact(se));
            }
            Joint::Length(v) => match &v.exact {
                Some(n) => env.set(q, Val::exact(n.clone())),
                None => return false,
            },
        }
    }
    (0..3).all(|i| {
        (0..4).all(|j| {
            let got = env.eval(arm.forward.get(i, j));
            matches!((&got.exact, &pose[i][j].exact), (Some(a), Some(b)) if a == b)
        })
    })
}

/// The numbers a solution of the problem starts from: the symbols' values, the named numbers,
/// the pose asked for in the world and the one the chain must reach (⁰T₆ = base⁻¹·T·tool⁻¹),
/// and the arm's size (the scale of its tolerances).
pub(crate) struct Setup {
    pub(crate) env: Env,
    pub(crate) named: Vec<(Symbol, Val)>,
    pub(crate) world: [[Val; 4]; 3],
    pub(crate) pose: [[Val; 4]; 3],
    pub(crate) scale: f64,
}

pub(crate) fn setup(p: &IkSpatial) -> Setup {
    let (env, named) = params(p);
    let world4 = matrix_vals(p, &p.target.matrix());
    let mut t = world4.clone();
    if let Some(b) = &p.ends.base {
        t = mul(&rigid_inverse(&matrix_vals(p, &b.matrix())), &t);
    }
    if let Some(f) = &p.ends.tool {
        t = mul(&t, &rigid_inverse(&matrix_vals(p, &f.matrix())));
    }
    let pose: [[Val; 4]; 3] = std::array::from_fn(|i| t[i].clone());
    let world: [[Val; 4]; 3] = std::array::from_fn(|i| world4[i].clone());
    let float_of = |s: &Symbol| env.float_of(s);
    let size: f64 = p
        .chain
        .links
        .iter()
        .map(|l| {
            let at = |s: &Symbol| if Some(s) == l.variable.as_ref() { 0.0 } else { float_of(s) };
            l.a.eval(&at).abs() + l.d.eval(&at).abs()
        })
        .sum();
    let scale = (0..3).fold(size, |s, i| s.max(pose[i][3].float.abs())).max(1e-300);
    Setup {
        env,
        named,
        world,
        pose,
        scale,
    }
}

/// Solves the arm at a pose of the chain (⁰T₆), every branch.
pub(crate) fn solve_at(p: &IkSpatial, s: &Setup, pose: &[[Val; 4]; 3]) -> Solved {
    solve(
        &p.arm,
        &Pose {
            t: pose,
            params: &s.env,
            scale: s.scale,
        },
    )
}

/// Derives, evaluates and checks an ik-spatial problem.
pub(crate) fn derive(p: &IkSpatial) -> Result<Derivation<SpatialResult>, SolveError> {
    let arm = &p.arm;
    let set = setup(p);
    let solved = solve_at(p, &set, &set.pose);
    let Setup {
        env,
        named,
        world,
        pose,
        ..
    } = set;

    // The branch asked for.
    let matches = |s: &Solution| match &p.branch {
        None => true,
        Some((words, _)) => {
            let b = &s.branch;
            words.iter().all(|w| {
                [b.shoulder.name(), b.elbow.name(), b.wrist.name()].contains(&w.as_str())
            })
        }
    };
    let chosen: Vec<bool> = solved.solutions.iter().map(matches).collect();
    let exact: Vec<bool> = solved
        .solutions
        .iter()
        .map(|s| proven_exactly(p, &env, &pose, &s.joints))
        .collect();

    // Every solution (and a second member of each lined-up family) through nalgebra.
    let mut vectors: Vec<Vec<f64>> = Vec::new();
    for s in &solved.solutions {
        let q: Vec<f64> = s.joints.iter().map(Joint::float).collect();
        vectors.push(q.clone());
        for f in &s.families {
            if let Some((k, base, m)) = f.follows {
                let mut other = q.clone();
                other[f.free] = 1.0;
                other[k] = base + m as f64;
                vectors.push(other);
            }
        }
    }
    let target: Matrix4<f64> = numeric_frame(&p.target, &|s| p.values.float_of(s));
    let proven = exact.iter().filter(|e| **e).count();
    let verification = verify_pose(
        &p.chain,
        &p.ends,
        &arm.joints,
        &|s| p.values.float_of(s),
        &vectors,
        &target,
        (arm.identities + 12 * proven, arm.terms),
    )?;

    let names: Vec<String> = arm.joints.iter().map(|q| q.name().to_string()).collect();
    let results: Vec<SolutionResult> = solved
        .solutions
        .iter()
        .zip(&exact)
        .zip(&chosen)
        .filter(|(_, c)| **c)
        .map(|((s, e), _)| solution_result(s, *e, &names))
        .collect();
    let degenerate = degenerate_cases(&solved, &names);
    let infinitely_many = solved.solutions.iter().any(|s| !s.families.is_empty());
    let asked = p.branch.as_ref().map(|(w, _)| w.join("/"));
    let (unreachable, outcome) = match (&solved.beyond, results.is_empty()) {
        (Some(b), _) => {
            let (o, why) = match b {
                Beyond::Shoulder { rho, offset } => (
                    OutOfReach::Shoulder {
                        distance: round12(*rho),
                        offset: round12(*offset),
                    },
                    Spatial::Shoulder {
                        rho: round12(*rho),
                        offset: round12(*offset),
                    },
                ),
                Beyond::Arm { r, r_min, r_max } => (
                    OutOfReach::Arm {
                        r: round12(*r),
                        r_min: round12(*r_min),
                        r_max: r_max.is_finite().then(|| round12(*r_max)),
                    },
                    Spatial::Arm {
                        r: round12(*r),
                        r_min: round12(*r_min),
                        r_max: *r_max,
                    },
                ),
            };
            (Some(o), Outcome::Unreachable(Unreachable::Spatial(why)))
        }
        (None, true) => {
            let reached: Vec<String> = solved.solutions.iter().map(|s| s.branch.name()).collect();
            (
                Some(OutOfReach::Branch {
                    reached: reached.clone(),
                }),
                Outcome::Unreachable(Unreachable::Spatial(Spatial::Branch {
                    asked: asked.clone().unwrap_or_default(),
                    reached,
                })),
            )
        }
        (None, false) => (None, Outcome::Verified),
    };
    let euler = match &arm.wrist {
        WristPart::Spherical { euler, .. } => Some(euler.name()),
        WristPart::Parallel { .. } => None,
    };
    let result = SpatialResult {
        method: arm.method,
        euler,
        wrist_point: solved.point.clone().map(|v| round12(v.float)),
        reachable: solved.beyond.is_none(),
        infinitely_many,
        count: solved.solutions.len(),
        branch: asked,
        solutions: results,
        degenerate,
        unreachable,
        work: SpatialWork {
            named,
            world,
            pose,
            ends: !p.ends.is_empty(),
            solved,
            exact,
            chosen,
        },
    };
    Ok(Derivation {
        result,
        verification,
        outcome,
    })
}

/// A number as the joint text writes it: `1.2`, `-0.5`.
fn text(v: f64) -> String {
    let v = round12(v);
    if v == 0.0 { "0".into() } else { format!("{v}") }
}

pub(crate) fn solution_result(s: &Solution, exact: bool, names: &[String]) -> SolutionResult {
    let mut joints: Vec<(String, JointValue)> = names
        .iter()
        .zip(&s.joints)
        .map(|(n, j)| (n.clone(), JointValue::Value(round12(j.float()))))
        .collect();
    let mut free = Vec::new();
    for f in &s.families {
        let Some((k, base, m)) = f.follows else {
            free.push(names[f.free].clone());
            continue;
        };
        joints[f.free].1 = JointValue::Arbitrary;
        {
            let free = &names[f.free];
            let term = match m {
                1 => free.clone(),
                -1 => format!("-{free}"),
                m => format!("{m}*{free}"),
            };
            let expr = if round12(base) == 0.0 {
                term
            } else {
                match term.strip_prefix('-') {
                    Some(t) => format!("{} - {t}", text(base)),
                    None => format!("{} + {term}", text(base)),
                }
            };
            joints[k].1 = JointValue::Follows(expr);
        }
    }
    SolutionResult {
        branch: s.branch.name(),
        shoulder: s.branch.shoulder,
        elbow: s.branch.elbow,
        wrist: s.branch.wrist,
        exact,
        joints,
        free,
    }
}

/// The degenerate cases of the solutions, each once.
fn degenerate_cases(solved: &Solved, names: &[String]) -> Vec<Degenerate> {
    let mut out: Vec<Degenerate> = Vec::new();
    let mut push = |d: Degenerate| {
        if !out
            .iter()
            .any(|o| o.case == d.case && o.combination == d.combination && o.value == d.value)
        {
            out.push(d);
        }
    };
    for s in &solved.solutions {
        let b = &s.branch;
        let single = match b.elbow {
            Elbow::Stretched => Some("elbow-stretched"),
            Elbow::Folded => Some("elbow-folded"),
            Elbow::BoomSingle => Some("boom-single"),
            _ => None,
        };
        if let Some(case) = single {
            push(Degenerate {
                case,
                free: None,
                combination: None,
                value: None,
            });
        }
        if b.shoulder == Shoulder::Single {
            push(Degenerate {
                case: "shoulder-single",
                free: None,
                combination: None,
                value: None,
            });
        }
        for f in &s.families {
            let case = match (f.free, b.wrist, b.shoulder) {
                (0, _, Shoulder::Free) => "wrist-point-on-axis-1",
                (1, _, _) => "wrist-point-on-axis-2",
                _ => "wrist-lined-up",
            };
            // q_k = base + m·q_free  ⇔  q_k − m·q_free = base.
            let combination = f.follows.map(|(k, _, m)| {
                let free = &names[f.free];
                match m {
                    1 => format!("{} - {free}", names[k]),
                    -1 => format!("{free} + {}", names[k]),
                    m => format!("{} - {m}*{free}", names[k]),
                }
            });
            push(Degenerate {
                case,
                free: Some(names[f.free].clone()),
                combination,
                value: f.follows.map(|(_, base, _)| round12(base)),
            });
        }
    }
    out
}
