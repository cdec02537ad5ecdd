//! The steps that every closed-form inverse kinematics page shares (planar arms, the SCARA's
//! arm): squaring and adding, the elbow angle and its branches, the shoulder angle, the
//! reachability verdict, and the results in machine form.

use serde::Serialize;

use crate::algebra::angle::{AngleForm, short_decimal};
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::TooLarge;
use crate::algebra::symbol::Symbol;
use crate::kinds::ik_planar::input::Values;
use crate::kinematics::ik::{
    BOUNDARY_TOLERANCE, Branch, PlanarIk, Reach, Side, TwoLink, Verdict, exact_value,
};
use crate::print::latex::number;
use crate::solution::words::{Lang, Msg, Words};
use crate::solution::{Block, Cell, Outcome, SolveError, Step, Unreachable};
use crate::verify::{Verification, tolerance_tex};

pub(crate) use crate::solution::numbers::{fixed, round12};

/// An angle in radians and degrees, as inline LaTeX.
pub(crate) fn radians_degrees(a: f64) -> String {
    format!("{}\\ (= {}^\\circ)", fixed(a, 6), fixed(a.to_degrees(), 4))
}

/// An exact value (if known) and its floating-point value, in LaTeX: `\frac{1}{32} ≈ 0.031250`.
pub(crate) fn exact_tex(v: &(Option<Number>, f64)) -> String {
    let decimal = v.0.as_ref().and_then(|n| short_decimal(&n.as_rational()?));
    if let Some(d) = decimal {
        return d;
    }
    match &v.0 {
        Some(n) if n.as_i64().is_some() => number(n),
        Some(n) => format!("{} \\approx {}", number(n), fixed(v.1, 6)),
        None => format!("\\approx {}", fixed(v.1, 6)),
    }
}

/// An expansion of the derivation beyond a budget, as the typed failure (bad input: exit 2).
pub(crate) fn derive_error(t: TooLarge) -> SolveError {
    SolveError::Expansion(t)
}

// A value out of the exact numbers' range has no exact form: the float path takes over.
fn sub(a: &Option<Number>, b: &Option<Number>) -> Option<Number> {
    Some(a.as_ref()? - b.as_ref()?).filter(|n| !n.is_out_of_range())
}

fn mul(a: &Option<Number>, b: &Option<Number>) -> Option<Number> {
    Some(a.as_ref()? * b.as_ref()?).filter(|n| !n.is_out_of_range())
}

/// A point in the plane, exactly where possible and in floating point.
#[derive(Clone, Debug)]
pub(crate) struct Exactly {
    pub(crate) x: (Option<Number>, f64),
    pub(crate) y: (Option<Number>, f64),
}

impl Exactly {
    pub(crate) fn pair(xe: Option<Number>, ye: Option<Number>, xf: f64, yf: f64) -> Exactly {
        Exactly {
            x: (xe, xf),
            y: (ye, yf),
        }
    }

    /// The point moved back by `l` along the constant angle `phi`.
    pub(crate) fn minus_polar(self, l: (Option<Number>, f64), phi: &AngleForm, pf: f64) -> Exactly {
        let none = |_: &Symbol| None;
        let c = exact_value(&Expr::cos(phi), &none);
        let s = exact_value(&Expr::sin(phi), &none);
        Exactly {
            x: (sub(&self.x.0, &mul(&l.0, &c)), self.x.1 - l.1 * pf.cos()),
            y: (sub(&self.y.0, &mul(&l.0, &s)), self.y.1 - l.1 * pf.sin()),
        }
    }

    pub(crate) fn x_tex(&self) -> String {
        exact_tex(&self.x)
    }

    pub(crate) fn y_tex(&self) -> String {
        exact_tex(&self.y)
    }
}

/// The numbers of the elbow step: r² = x² + y², the identity's two sides, cos θ2, the verdict.
#[derive(Clone, Debug)]
pub(crate) struct ElbowWork {
    pub(crate) r2: (Option<Number>, f64),
    pub(crate) constant: (Option<Number>, f64),
    pub(crate) coefficient: (Option<Number>, f64),
    pub(crate) c2: (Option<Number>, f64),
    pub(crate) reach: Reach,
    /// The circle of the annulus a target on or beyond the boundary belongs to.
    pub(crate) side: Side,
    /// The wrist is at the base and L1 = L2: θ1 is arbitrary.
    pub(crate) free_shoulder: bool,
    /// Whether the verdict was decided in exact arithmetic.
    pub(crate) exact: bool,
}

/// Evaluates the identity at the wrist point and decides the reach.
pub(crate) fn elbow_steps(
    two: &TwoLink,
    w: &Exactly,
    exact_of: &dyn Fn(&Symbol) -> Option<Number>,
    float_of: &dyn Fn(&Symbol) -> f64,
) -> ElbowWork {
    let r2 = (
        mul(&w.x.0, &w.x.0).and_then(|a| Some(&a + &mul(&w.y.0, &w.y.0)?)),
        w.x.1 * w.x.1 + w.y.1 * w.y.1,
    );
    let constant = (
        exact_value(&two.constant, exact_of),
        two.constant.eval(float_of),
    );
    let coefficient = (
        exact_value(&two.coefficient, exact_of),
        two.coefficient.eval(float_of),
    );
    let c2e = sub(&r2.0, &constant.0)
        .and_then(|d| Some(&d * &coefficient.0.as_ref()?.inverse()?))
        .filter(|c| !c.is_out_of_range());
    let c2f = (r2.1 - constant.1) / coefficient.1;
    // Every fact of the verdict (reach, side, a free shoulder) comes from the exact numbers
    // when the inputs are exact; floating point decides only when they are not.
    let (reach, side, exact) = match &c2e {
        Some(c) => (Reach::of_exact_cos(c), Side::of_exact_cos(c), true),
        None => (Reach::of_cos(c2f), Side::of_cos(c2f), false),
    };
    let at_base = match &r2.0 {
        Some(r) => r.is_zero(),
        None => r2.1 == 0.0,
    };
    ElbowWork {
        r2,
        constant,
        coefficient,
        c2: (c2e, c2f),
        reach,
        side,
        free_shoulder: reach == Reach::Boundary && side == Side::Inner && at_base,
        exact,
    }
}

impl ElbowWork {
    /// The decided facts, for the floating-point solutions.
    pub(crate) fn verdict(&self) -> Verdict {
        Verdict {
            reach: self.reach,
            side: self.side,
            free_shoulder: self.free_shoulder,
        }
    }
}

/// The joints that follow θ1 when the shoulder is free: (column, k) for a joint whose value is
/// its tabulated value (at θ1 = 0) plus k·θ1.
pub(crate) type Follows = [(usize, i64)];

/// A joint that follows θ1, in SymPy syntax: `2.617993877991 - theta1`.
fn follow_text(v: f64, k: i64, theta1: &str) -> String {
    let v = round12(v);
    let term = match k {
        1 => theta1.to_string(),
        -1 => format!("-{theta1}"),
        k => format!("{k}*{theta1}"),
    };
    if v == 0.0 {
        return term;
    }
    match term.strip_prefix('-') {
        Some(t) => format!("{v} - {t}"),
        None => format!("{v} + {term}"),
    }
}

/// A cell of the table of solutions when the shoulder is free: θ1 (column 0) reads
/// "arbitrary", and a joint that follows it reads `value ± θ1`; `None` for any other cell.
pub(crate) fn free_shoulder_cell(free: bool, k: usize, a: f64, follows: &Follows) -> Option<Cell> {
    if !free {
        return None;
    }
    if k == 0 {
        return Some(Cell::Words(Words::new(Msg::IkArbitrary)));
    }
    let &(_, c) = follows.iter().find(|(j, _)| *j == k)?;
    let term = match c {
        1 => "\\theta_{1}".to_string(),
        -1 => "-\\theta_{1}".to_string(),
        c => format!("{c}\\,\\theta_{{1}}"),
    };
    Some(Cell::Math(match term.strip_prefix('-') {
        Some(t) => format!("{} - {t}", fixed(a, 6)),
        None => format!("{} + {term}", fixed(a, 6)),
    }))
}

/// The branch and VAL cells of a solution row.
/// The table of solutions: a row a branch, a column a joint (each value written by `cell`).
pub(crate) fn solutions_table(
    names: &[Symbol],
    solutions: &[(Branch, Vec<f64>)],
    cell: impl Fn(usize, f64) -> Cell,
) -> Block {
    let mut head = vec![
        Cell::Words(Words::new(Msg::IkColBranch)),
        Cell::Words(Words::new(Msg::IkColVal)),
    ];
    head.extend(names.iter().map(|s| Cell::Math(s.latex())));
    let rows = solutions
        .iter()
        .map(|(b, q)| {
            let mut row = branch_cell(*b);
            row.extend(q.iter().enumerate().map(|(k, a)| cell(k, *a)));
            row
        })
        .collect();
    Block::Table { head, rows }
}

/// A branch's short tag in formulas: VAL's configuration name where it has one (`ABOVE`),
/// else the branch's name (`stretched`).
pub(crate) fn branch_tag(b: Branch) -> Words {
    Words::new(match b {
        Branch::ElbowUp => Msg::IkTagAbove,
        Branch::ElbowDown => Msg::IkTagBelow,
        Branch::Stretched => Msg::IkTagStretched,
        Branch::Folded => Msg::IkTagFolded,
    })
}

/// Words said inside display or inline math, which is text, not words: English until the
/// page model carries words in math.
fn said(w: Words) -> String {
    w.say(Lang::En)
}

pub(crate) fn branch_cell(b: Branch) -> Vec<Cell> {
    let msg = match b {
        Branch::ElbowUp => Msg::IkBranchUp,
        Branch::ElbowDown => Msg::IkBranchDown,
        Branch::Stretched => Msg::IkBranchStretched,
        Branch::Folded => Msg::IkBranchFolded,
    };
    vec![
        Cell::Words(Words::new(msg)),
        match b.val() {
            Some(_) => Cell::Math(format!("\\mathrm{{{}}}", said(branch_tag(b)))),
            None => Cell::Words(Words::new(Msg::NoVariable)),
        },
    ]
}

impl ElbowWork {
    /// Squaring and adding, the elbow, the branches and the shoulder, as steps.
    pub(crate) fn steps(
        &self,
        two: &TwoLink,
        ik: &PlanarIk,
        tex: &dyn Fn(&Expr) -> String,
        wrist: bool,
    ) -> Vec<Step> {
        let (x, y) = if wrist { ("x_w", "y_w") } else { ("x", "y") };
        let mut steps = Vec::new();
        steps.push(Step {
            heading: Words::new(Msg::IkSquare),
            blocks: vec![
                Block::Text(Words::new(Msg::IkSquareIntro)),
                Block::Math(format!(
                    "\\begin{{aligned}} {x} &= {} \\\\ {y} &= {} \\end{{aligned}}",
                    tex(&two.x_expanded),
                    tex(&two.y_expanded)
                )),
                Block::Text(Words::new(Msg::IkSquareEach)),
                Block::Math(format!(
                    "\\begin{{aligned}} {x}^2 &= {} \\\\ {y}^2 &= {} \\end{{aligned}}",
                    tex(&two.x_squared),
                    tex(&two.y_squared)
                )),
                Block::Text(Words::new(Msg::IkSquareSum)),
                Block::Math(format!("{x}^2 + {y}^2 = {}", tex(&two.squared_compact))),
            ],
        });
        let (a, b) = (tex(&two.constant), tex(&two.coefficient));
        let a_sub = if matches!(two.constant, Expr::Add(_)) {
            format!("\\left({a}\\right)")
        } else {
            a.clone()
        };
        let mut blocks = vec![
            Block::Text(Words::new(Msg::IkElbowIntro)),
            Block::Math(format!(
                "c_{{2}} = \\frac{{{x}^2 + {y}^2 - {a_sub}}}{{{b}}}"
            )),
            Block::Text(Words::new(Msg::IkElbowValue)),
            Block::Math(format!(
                "\\begin{{aligned}} {x}^2 + {y}^2 &= {} \\\\ {a} &= {} \\\\ {b} &= {} \\\\ c_{{2}} &= {} \\end{{aligned}}",
                exact_tex(&self.r2),
                exact_tex(&self.constant),
                exact_tex(&self.coefficient),
                exact_tex(&self.c2)
            )),
        ];
        let numbers = |w: Words| {
            w.with("r", fixed(ik.r, 6))
                .with("rmin", fixed(ik.r_min, 6))
                .with("rmax", fixed(ik.r_max, 6))
                .with("c2", fixed(self.c2.1, 6))
        };
        let how = if self.exact {
            Words::new(Msg::IkDecidedExact)
        } else {
            Words::new(Msg::IkDecidedFloat).with("tolerance", tolerance_tex(BOUNDARY_TOLERANCE))
        };
        blocks.push(Block::Text(how));
        match self.reach {
            Reach::Inside => blocks.push(Block::Text(numbers(Words::new(Msg::IkReachInside)))),
            Reach::Boundary => {
                let m = match (self.side, self.free_shoulder) {
                    (Side::Outer, _) => Msg::IkReachStretched,
                    (Side::Inner, false) => Msg::IkReachFolded,
                    (Side::Inner, true) => Msg::IkReachFoldedAtBase,
                };
                blocks.push(Block::Text(numbers(Words::new(m))));
            }
            Reach::Outside => {
                blocks.push(Block::Text(numbers(Words::new(Msg::IkUnreachable))));
                let m = match self.side {
                    Side::Outer => Msg::IkTooFar,
                    Side::Inner => Msg::IkTooNear,
                };
                blocks.push(Block::Text(numbers(Words::new(m))));
            }
        }
        steps.push(Step {
            heading: Words::new(Msg::IkElbow),
            blocks,
        });
        if self.reach == Reach::Outside {
            return steps;
        }
        // The branches.
        let mut lines = Vec::new();
        for (branch, q) in &ik.solutions {
            let name = format!("\\text{{{}}}", said(branch_tag(*branch)));
            lines.push(format!(
                "{name}: & \\quad s_{{2}} = {}, & \\theta_{{2}} &= \\operatorname{{atan2}}(s_{{2}}, c_{{2}}) = {}",
                fixed(q[1].sin(), 6),
                radians_degrees(q[1])
            ));
        }
        steps.push(Step {
            heading: Words::new(Msg::IkBranches),
            blocks: vec![
                Block::Text(Words::new(if self.reach == Reach::Inside {
                    Msg::IkBranchesIntro
                } else {
                    Msg::IkBranchesBoundary
                })),
                Block::Math(format!(
                    "\\begin{{aligned}} {} \\end{{aligned}}",
                    lines.join(" \\\\ ")
                )),
            ],
        });
        // The shoulder.
        let rows: Vec<Vec<Cell>> = ik
            .solutions
            .iter()
            .map(|(branch, q)| {
                // θ1 = β − α, so α is what separates the shoulder from the target direction.
                let beta = ik.wrist.1.atan2(ik.wrist.0);
                let alpha = crate::kinematics::ik::wrap(beta - q[0]);
                let mut row = branch_cell(*branch);
                row.push(Cell::Math(radians_degrees(beta)));
                row.push(Cell::Math(radians_degrees(alpha)));
                row.push(Cell::Math(radians_degrees(q[0])));
                row
            })
            .collect();
        steps.push(Step {
            heading: Words::new(Msg::IkShoulder),
            blocks: vec![
                Block::Text(Words::new(Msg::IkShoulderIntro)),
                Block::Math(format!(
                    "\\begin{{aligned}} {x} &= k_1 c_{{1}} - k_2 s_{{1}} \\\\ {y} &= k_1 s_{{1}} + k_2 c_{{1}} \\end{{aligned}} \\qquad k_1 = {}, \\quad k_2 = {}",
                    tex(&two.k1),
                    tex(&two.k2)
                )),
                Block::Text(Words::new(Msg::IkShoulderAngles)),
                Block::Math(format!(
                    "\\tan\\beta = \\frac{{{y}}}{{{x}}}, \\quad \\tan\\alpha = \\frac{{{}}}{{{}}}, \\quad \\theta_{{1}} = \\beta - \\alpha",
                    tex(&two.k2),
                    tex(&two.k1)
                )),
                Block::Text(Words::new(Msg::IkShoulderStar)),
                Block::Math(format!(
                    "\\tan\\theta_{{1}} = \\frac{{{y}\\,k_1 - {x}\\,k_2}}{{{x}\\,k_1 + {y}\\,k_2}}"
                )),
                Block::Table {
                    head: vec![
                        Cell::Words(Words::new(Msg::IkColBranch)),
                        Cell::Words(Words::new(Msg::IkColVal)),
                        Cell::Math("\\beta".into()),
                        Cell::Math("\\alpha".into()),
                        Cell::Math("\\theta_{1}".into()),
                    ],
                    rows,
                },
            ],
        });
        if self.free_shoulder {
            steps.push(Step {
                heading: Words::new(Msg::IkDegenerate),
                blocks: vec![Block::Text(Words::new(Msg::IkDegenerateText))],
            });
        }
        steps
    }
}

/// The verification step of an inverse-kinematics page.
pub(crate) fn verification_step(v: &Verification, e: &ElbowWork) -> Step {
    let mut blocks = vec![Block::Text(
        Words::new(Msg::IkVerifiedExact)
            .with("identities", v.exact_entries.to_string())
            .with("terms", v.canonical_terms.to_string()),
    )];
    if e.reach == Reach::Outside {
        blocks.push(Block::Text(Words::new(Msg::IkVerifiedUnreachable)));
    } else {
        blocks.push(Block::Text(
            Words::new(Msg::IkVerifiedForward)
                .count("branches", v.numeric_samples)
                .with("tolerance", tolerance_tex(v.tolerance)),
        ));
    }
    Step {
        heading: Words::new(Msg::Verification),
        blocks,
    }
}

/// The reach and the solutions of an inverse-kinematics problem, as the results carry them:
/// `reachable`, `reach` (with `side` on or beyond the boundary), `cos_theta2` (exact too when
/// it is known) and `solutions`; `unreachable` with the numbers when there is no solution;
/// with a free shoulder `"infinitely_many": true`.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct ReachResult {
    pub(crate) reachable: bool,
    pub(crate) reach: Reach,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) side: Option<Side>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub(crate) infinitely_many: bool,
    pub(crate) cos_theta2: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) cos_theta2_exact: Option<String>,
    pub(crate) solutions: Vec<SolutionResult>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) unreachable: Option<OutOfReach>,
}

/// One solution: its branch, VAL's name for it, and each joint's value by name.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct SolutionResult {
    pub(crate) branch: &'static str,
    pub(crate) val: Option<&'static str>,
    #[serde(serialize_with = "joints")]
    pub(crate) joints: Vec<(String, JointValue)>,
}

/// A joint's value in the results.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum JointValue {
    /// Radians (or a length), rounded to 12 decimals.
    Value(f64),
    /// θ1 when the shoulder is free: `"arbitrary"`.
    Arbitrary,
    /// A joint that follows a free θ1, in SymPy syntax: `"2.617993877991 - theta1"`.
    Follows(String),
}

impl Serialize for JointValue {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            JointValue::Value(v) => s.serialize_f64(*v),
            JointValue::Arbitrary => s.serialize_str("arbitrary"),
            JointValue::Follows(t) => s.serialize_str(t),
        }
    }
}

/// The joints of a solution as a JSON object, in the joints' order.
fn joints<S: serde::Serializer>(j: &[(String, JointValue)], s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    let mut map = s.serialize_map(Some(j.len()))?;
    for (name, v) in j {
        map.serialize_entry(name, v)?;
    }
    map.end()
}

/// The numbers that show a target out of reach.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct OutOfReach {
    pub(crate) side: Side,
    pub(crate) r: f64,
    pub(crate) r_min: f64,
    pub(crate) r_max: f64,
    pub(crate) cos_theta2: f64,
}

/// The reach and the solutions in machine form; with a free shoulder θ1 is `"arbitrary"` and
/// each joint that follows it a SymPy expression in `theta1`.
pub(crate) fn reach_result(
    ik: &PlanarIk,
    e: &ElbowWork,
    names: &[Symbol],
    follows: &Follows,
) -> ReachResult {
    let solutions = ik
        .solutions
        .iter()
        .map(|(b, q)| {
            let joints = names
                .iter()
                .zip(q)
                .enumerate()
                .map(|(j, (s, v))| {
                    let value = match follows.iter().find(|(c, _)| *c == j) {
                        _ if !e.free_shoulder => JointValue::Value(round12(*v)),
                        _ if j == 0 => JointValue::Arbitrary,
                        Some(&(_, k)) => JointValue::Follows(follow_text(*v, k, names[0].name())),
                        None => JointValue::Value(round12(*v)),
                    };
                    (s.name().to_string(), value)
                })
                .collect();
            SolutionResult {
                branch: b.name(),
                val: b.val(),
                joints,
            }
        })
        .collect();
    ReachResult {
        reachable: ik.reach != Reach::Outside,
        reach: ik.reach,
        side: (ik.reach != Reach::Inside).then_some(e.side),
        infinitely_many: e.free_shoulder,
        cos_theta2: round12(e.c2.1),
        cos_theta2_exact: e.c2.0.as_ref().map(|c| c.to_string()),
        solutions,
        unreachable: (ik.reach == Reach::Outside).then(|| OutOfReach {
            side: e.side,
            r: round12(ik.r),
            r_min: round12(ik.r_min),
            r_max: round12(ik.r_max),
            cos_theta2: round12(e.c2.1),
        }),
    }
}

/// The symbols a derivation uses for an arm's lengths: a length's own symbol, or `name(i)`
/// for any other length (unless a length already uses that name), or the expression itself.
pub(crate) fn derivation_lengths(given: &[Expr], name: impl Fn(usize) -> String) -> Vec<Expr> {
    let taken: Vec<Symbol> = given.iter().flat_map(Expr::symbols).collect();
    given
        .iter()
        .enumerate()
        .map(|(i, e)| match e {
            Expr::Param(_) => e.clone(),
            _ => {
                let s = Symbol::new(&name(i));
                if taken.contains(&s) {
                    e.clone()
                } else {
                    Expr::Param(s)
                }
            }
        })
        .collect()
}

/// The values of a derivation's symbols: the symbol of a length (see [`derivation_lengths`])
/// has the given length's value, any other symbol its value in the file.
pub(crate) struct SymbolValues<'a> {
    sym: &'a [Expr],
    values: &'a Values,
    /// Each given length, exactly where possible, and in floating point.
    pub(crate) exact: Vec<Option<Number>>,
    pub(crate) float: Vec<f64>,
}

impl<'a> SymbolValues<'a> {
    pub(crate) fn new(sym: &'a [Expr], given: &[Expr], values: &'a Values) -> SymbolValues<'a> {
        SymbolValues {
            sym,
            values,
            exact: given.iter().map(|e| values.exact(e)).collect(),
            float: given.iter().map(|e| values.float(e)).collect(),
        }
    }

    fn length(&self, s: &Symbol) -> Option<usize> {
        self.sym
            .iter()
            .position(|e| matches!(e, Expr::Param(t) if t == s))
    }

    /// The exact value of a symbol, if it has one.
    pub(crate) fn exact_of(&self, s: &Symbol) -> Option<Number> {
        self.length(s)
            .and_then(|i| self.exact[i].clone())
            .or_else(|| self.values.get(s))
    }

    /// The value of a symbol in floating point.
    pub(crate) fn float_of(&self, s: &Symbol) -> f64 {
        self.length(s)
            .map_or_else(|| self.values.float_of(s), |i| self.float[i])
    }
}

/// How an inverse-kinematics problem ended: verified, or out of reach with the numbers (the
/// command line refuses such a file with status 2 unless it expects it; see README, Exit
/// codes). `wrist`: the point to reach is the wrist point of a three-link arm.
pub(crate) fn outcome(ik: &PlanarIk, e: &ElbowWork, wrist: bool) -> Outcome {
    if ik.reach != Reach::Outside {
        return Outcome::Verified;
    }
    Outcome::Unreachable(Unreachable {
        wrist,
        side: e.side,
        r: round12(ik.r),
        r_min: round12(ik.r_min),
        r_max: round12(ik.r_max),
        cos_theta2: round12(e.c2.1),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_solution_is_not_each_of_1() {
        let say = |n| {
            Words::new(Msg::IkVerifiedForward)
                .count("branches", n)
                .with("tolerance", "10^{-9}")
                .say(Lang::En)
        };
        assert!(
            say(1).starts_with("**Forward kinematics.** The solution was put back"),
            "{}",
            say(1)
        );
        assert!(
            say(2).starts_with("**Forward kinematics.** Each of the 2 solutions was put back"),
            "{}",
            say(2)
        );
    }

    #[test]
    fn branch_tags_are_val_names_or_the_branch_names() {
        for b in [
            Branch::ElbowUp,
            Branch::ElbowDown,
            Branch::Stretched,
            Branch::Folded,
        ] {
            let want = b.val().unwrap_or(b.name());
            assert_eq!(said(branch_tag(b)), want);
        }
    }

    #[test]
    fn joints_are_an_object_in_order_with_words_for_a_free_shoulder() {
        let s = SolutionResult {
            branch: Branch::Folded.name(),
            val: None,
            joints: vec![
                ("theta1".into(), JointValue::Arbitrary),
                (
                    "theta2".into(),
                    JointValue::Value(round12(std::f64::consts::PI)),
                ),
                (
                    "theta3".into(),
                    JointValue::Follows(follow_text(std::f64::consts::PI, -1, "theta1")),
                ),
            ],
        };
        assert_eq!(
            serde_json::to_string(&s).unwrap(),
            r#"{"branch":"folded","val":null,"joints":{"theta1":"arbitrary","theta2":3.14159265359,"theta3":"3.14159265359 - theta1"}}"#
        );
    }

    #[test]
    fn an_expansion_beyond_the_budget_is_typed_bad_input() {
        let t = TooLarge {
            terms: 123,
            limit: crate::algebra::poly::Limit::Terms,
        };
        let e = derive_error(t);
        assert!(matches!(e, SolveError::Expansion(_)));
        assert!(!e.is_failed_check());
        assert_eq!(
            e.to_string(),
            "the expressions are too large to expand exactly (about 123 terms)"
        );
    }
}
