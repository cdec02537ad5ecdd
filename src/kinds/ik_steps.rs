//! The steps that every closed-form inverse kinematics page shares (planar arms, the SCARA's
//! arm): squaring and adding, the elbow angle and its branches, the shoulder angle, the
//! reachability verdict, and the results in machine form.

use crate::algebra::angle::{AngleForm, short_decimal};
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::TooLarge;
use crate::algebra::symbol::Symbol;
use crate::kinds::hand;
use crate::kinematics::ik::{
    BOUNDARY_TOLERANCE, Branch, PlanarIk, Reach, ShapeError, Side, TwoLink, Verdict, exact_value,
};
use crate::print::latex::number;
use crate::solution::words::{Lang, Msg, Words};
use crate::solution::{Block, Cell, SolveError, Step};
use crate::verify::{Verification, tolerance_tex};

pub(crate) use crate::print::numbers::round12;

mod work;

pub(crate) use work::{ElbowWork, Follows};

mod results;

pub(crate) use results::{
    JointValue, ReachResult, SymbolValues, derivation_lengths, outcome, reach_result,
};

/// An angle in radians and degrees, as a cell: `1.0573\ (60.58^\circ)` (see [`hand`]).
pub(crate) fn radians_degrees(a: f64) -> String {
    hand::angle_cell(a)
}

/// A number as the hand arithmetic writes it, and whether that is exact: an integer or a short
/// decimal as given (0.4318), another rational as a fraction (1/21); a surd or a value known
/// only in floating point at [`hand::PLACES`] decimals (not exact).
pub(crate) fn hand_number(v: &(Option<Number>, f64)) -> (String, bool) {
    match v.0.as_ref().and_then(Number::as_rational) {
        Some(q) if q.is_integer() => (q.to_integer().to_string(), true),
        Some(q) => match short_decimal(&q) {
            Some(d) => (d, true),
            None => (number(v.0.as_ref().expect("a rational")), true),
        },
        None => (hand::approx(v.1), false),
    }
}

/// A number as it is carried into the next lines of hand arithmetic: exact when it is an
/// integer or a short decimal, else at [`hand::PLACES`] decimals.
pub(crate) fn carried(v: &(Option<Number>, f64)) -> String {
    match v.0.as_ref().and_then(Number::as_rational) {
        Some(q) if q.is_integer() || short_decimal(&q).is_some() => hand_number(v).0,
        _ => hand::approx(v.1),
    }
}

/// `= v` or `\approx v`, as the value is written exactly or not.
pub(crate) fn equals_tex(v: &(Option<Number>, f64)) -> String {
    let shown = exact_tex(v);
    if shown.starts_with("\\approx") {
        shown
    } else {
        format!("= {shown}")
    }
}

/// A factor in parentheses: `(0.8)`, `\left(\frac{1}{21}\right)`.
fn paren(v: &str) -> String {
    if v.contains('\\') {
        format!("\\left({v}\\right)")
    } else {
        format!("({v})")
    }
}

/// An exact value (if known) and its floating-point value, in LaTeX: `0.03125`,
/// `\frac{1}{21} \approx 0.0476`, `\approx 0.9402`.
pub(crate) fn exact_tex(v: &(Option<Number>, f64)) -> String {
    let (shown, exact) = hand_number(v);
    if !exact {
        return format!("\\approx {shown}");
    }
    match v.0.as_ref().and_then(Number::as_rational) {
        Some(q) if !q.is_integer() && short_decimal(&q).is_none() => {
            format!("{shown} \\approx {}", hand::approx(v.1))
        }
        _ => shown,
    }
}

/// A value after its relation sign: `= 0.5`, `= 1/3 \\approx 0.3333`, or `\\approx 4.2206` when
/// only the rounded value is known (never `= \\approx`).
pub(crate) fn relation_tex(v: &(Option<Number>, f64)) -> String {
    let shown = exact_tex(v);
    if shown.starts_with("\\approx") {
        shown
    } else {
        format!("= {shown}")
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
        Some(t) => format!("{} - {t}", hand::approx(a)),
        None => format!("{} + {term}", hand::approx(a)),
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

/// The textbook's squaring and adding for a two-link arm, as the notes group it: with
/// x = L1c1 + L2C12 and y = L1s1 + L2S12,
/// x² + y² = L1²(c1² + s1²) + L2²(C12² + S12²) + 2L1L2(c1C12 + s1S12) = L1² + L2² + 2L1L2c2.
/// Every line is proven equal to the next, and the last to the engine's identity.
#[derive(Clone, Debug)]
pub(crate) struct Textbook {
    /// The two lengths, as the derivation names them.
    pub(crate) l: [Expr; 2],
    /// x and y in the angles θ1 and θ1 + θ2.
    pub(crate) x: Expr,
    pub(crate) y: Expr,
    /// The squares written out, grouped by the lengths.
    pub(crate) grouped: Expr,
    /// c1² + s1², C12² + S12² and c1C12 + s1S12, each proven equal to 1, 1 and c2.
    pub(crate) groups: [Expr; 3],
    /// L1² + L2² + 2L1L2c2.
    pub(crate) result: Expr,
    /// How many identities were proven.
    pub(crate) proven: usize,
}

impl Textbook {
    /// Every expression the page prints, for the legend.
    pub(crate) fn exprs(&self) -> Vec<&Expr> {
        let mut v = vec![&self.x, &self.y, &self.grouped, &self.result];
        v.extend(&self.groups);
        v
    }
}

/// The textbook route for lengths `l` and joint angles `t`, each line proven (against the
/// engine's own derivation `two` too). A line that does not hold is a failed check.
pub(crate) fn textbook(
    l: [&Expr; 2],
    t: [&Symbol; 2],
    two: &TwoLink,
) -> Result<Textbook, SolveError> {
    let (l1, l2) = (l[0].clone(), l[1].clone());
    let a1 = AngleForm::symbol(t[0].clone());
    let a12 = AngleForm::of_symbols(vec![(t[0].clone(), 1), (t[1].clone(), 1)]);
    let a2 = AngleForm::symbol(t[1].clone());
    let (c1, s1, c12, s12) = (
        Expr::cos(&a1),
        Expr::sin(&a1),
        Expr::cos(&a12),
        Expr::sin(&a12),
    );
    let sq = |e: Expr| Expr::Pow(Box::new(e), 2);
    let x = Expr::add(vec![
        Expr::mul(vec![l1.clone(), c1.clone()]),
        Expr::mul(vec![l2.clone(), c12.clone()]),
    ]);
    let y = Expr::add(vec![
        Expr::mul(vec![l1.clone(), s1.clone()]),
        Expr::mul(vec![l2.clone(), s12.clone()]),
    ]);
    let groups = [
        Expr::add(vec![sq(c1.clone()), sq(s1.clone())]),
        Expr::add(vec![sq(c12.clone()), sq(s12.clone())]),
        Expr::add(vec![
            Expr::mul(vec![c1.clone(), c12.clone()]),
            Expr::mul(vec![s1.clone(), s12.clone()]),
        ]),
    ];
    let grouped = Expr::add(vec![
        Expr::mul(vec![sq(l1.clone()), groups[0].clone()]),
        Expr::mul(vec![sq(l2.clone()), groups[1].clone()]),
        Expr::mul(vec![
            Expr::int(2),
            l1.clone(),
            l2.clone(),
            groups[2].clone(),
        ]),
    ]);
    let result = Expr::add(vec![
        sq(l1.clone()),
        sq(l2.clone()),
        Expr::mul(vec![Expr::int(2), l1, l2, Expr::cos(&a2)]),
    ]);
    let squares = Expr::add(vec![sq(x.clone()), sq(y.clone())]);
    let claims: [(&Expr, &Expr); 7] = [
        (&x, &two.x_expanded),
        (&y, &two.y_expanded),
        (&squares, &grouped),
        (&grouped, &result),
        (&result, &two.squared_compact),
        (&groups[0], &Expr::int(1)),
        (&groups[1], &Expr::int(1)),
    ];
    let c2 = Expr::cos(&a2);
    let mut proven = 0;
    for (a, b) in claims.into_iter().chain([(&groups[2], &c2)]) {
        if a.expand().map_err(derive_error)? != b.expand().map_err(derive_error)? {
            return Err(SolveError::IkShape(ShapeError::TwoLink(
                crate::kinematics::ik::DeriveError::NoSplit(t[0].to_string()),
            )));
        }
        proven += 1;
    }
    Ok(Textbook {
        l: [l[0].clone(), l[1].clone()],
        x,
        y,
        grouped,
        groups,
        result,
        proven,
    })
}

/// The numbers of a two-link step: the point and the two lengths, exactly where known.
pub(crate) struct TwoNumbers<'a> {
    pub(crate) point: &'a Exactly,
    pub(crate) lengths: [&'a (Option<Number>, f64); 2],
}

/// `v²` as a student writes it: `1.2^2`, `(-0.5)^2`.
fn squared_tex(v: &str) -> String {
    if v.starts_with('-') || v.contains('\\') {
        format!("\\left({v}\\right)^2")
    } else {
        format!("{v}^2")
    }
}

fn exact_pair(a: &(Option<Number>, f64), b: &(Option<Number>, f64)) -> (Option<Number>, f64) {
    (mul(&a.0, &b.0), a.1 * b.1)
}

/// `c2 = (x² + y² − L1² − L2²)/(2 L1 L2)` with the numbers put in, line by line:
/// the formula, the numbers, their squares, the difference over the product, c2. Exact lines
/// are read back and proven equal to the verified c2; a line with a rounded number is
/// written with ≈.
fn c2_lines(
    e: &ElbowWork,
    tb: &Textbook,
    n: &TwoNumbers,
    names: (&str, &str),
    tex: &dyn Fn(&Expr) -> String,
) -> Vec<String> {
    let (x, y) = names;
    let (l1, l2) = (tex(&tb.l[0]), tex(&tb.l[1]));
    let p = n.point;
    let vals = [&p.x, &p.y, n.lengths[0], n.lengths[1]];
    let shown: Vec<(String, bool)> = vals.iter().map(|v| hand_number(v)).collect();
    let exact = shown.iter().all(|(_, e)| *e);
    let rel = |exact: bool| if exact { "=" } else { "\\approx" };
    let mut lines = vec![format!(
        "c_{{2}} &= \\frac{{{x}^2 + {y}^2 - {l1}^2 - {l2}^2}}{{2 {l1} {l2}}}"
    )];
    let sqs: Vec<String> = shown.iter().map(|(t, _)| squared_tex(t)).collect();
    let numbers = format!(
        "\\frac{{{} + {} - {} - {}}}{{2{}{}}}",
        sqs[0],
        sqs[1],
        sqs[2],
        sqs[3],
        paren(&shown[2].0),
        paren(&shown[3].0)
    );
    lines.push(format!("&{} {numbers}", rel(exact)));
    // The squares and the product, then the difference over the product.
    let squares: Vec<(Option<Number>, f64)> = vals.iter().map(|v| exact_pair(v, v)).collect();
    // The difference over the product: the very numbers the verdict was decided on.
    let product = e.coefficient.clone();
    let show = |v: &(Option<Number>, f64)| hand_number(v).0;
    let sq_line = format!(
        "\\frac{{{} + {} - {} - {}}}{{{}}}",
        show(&squares[0]),
        show(&squares[1]),
        show(&squares[2]),
        show(&squares[3]),
        show(&product)
    );
    let top = (sub(&e.r2.0, &e.constant.0), e.r2.1 - e.constant.1);
    let top_line = format!("\\frac{{{}}}{{{}}}", show(&top), show(&product));
    let value = if exact {
        exact_tex(&e.c2)
    } else {
        carried(&e.c2)
    };
    let mut audited = vec![numbers.clone()];
    for side in [sq_line, top_line] {
        if !lines.iter().any(|l| l.ends_with(&side)) {
            lines.push(format!("&{} {side}", rel(exact)));
            audited.push(side);
        }
    }
    lines.push(format!("&{} {value}", rel(exact)));
    if exact && let Some(c) = &e.c2.0 {
        let want = Expr::Num(c.clone());
        let lg = crate::print::latex::Legend::default();
        for side in audited {
            crate::print::audit::latex_printed(&want, &side, &lg);
        }
    }
    lines
}

impl ElbowWork {
    /// Squaring and adding (the textbook's route, then the engine's check), the elbow with the
    /// numbers put in, the branches and the shoulder by the notes' ★, as steps.
    pub(crate) fn steps(
        &self,
        two: &TwoLink,
        tb: &Textbook,
        nums: &TwoNumbers,
        ik: &PlanarIk,
        tex: &dyn Fn(&Expr) -> String,
        wrist: bool,
    ) -> Vec<Step> {
        let (x, y) = if wrist { ("x_w", "y_w") } else { ("x", "y") };
        let (l1, l2) = (tex(&tb.l[0]), tex(&tb.l[1]));
        let mut steps = Vec::new();
        steps.push(Step {
            heading: Words::new(Msg::IkSquare),
            blocks: vec![
                Block::Text(Words::new(Msg::IkSquareIntro)),
                Block::Math(format!(
                    "\\begin{{aligned}} {x}^2 + {y}^2 &= \\left({}\\right)^2 + \\left({}\\right)^2 \\\\ &= {} \\\\ &= {} \\end{{aligned}}",
                    tex(&tb.x),
                    tex(&tb.y),
                    tex(&tb.grouped),
                    tex(&tb.result)
                )),
                Block::Text(
                    Words::new(Msg::IkSquareGroups)
                        .with("g1", tex(&tb.groups[0]))
                        .with("g2", tex(&tb.groups[1]))
                        .with("g3", tex(&tb.groups[2])),
                ),
            ],
        });
        steps.push(Step {
            heading: Words::new(Msg::IkEngineCheck),
            blocks: vec![
                Block::Text(Words::new(Msg::IkEngineCheckIntro)),
                Block::Math(format!(
                    "\\begin{{aligned}} {x} &= {} \\\\ {y} &= {} \\\\ {x}^2 &= {} \\\\ {y}^2 &= {} \\end{{aligned}}",
                    tex(&two.x_expanded),
                    tex(&two.y_expanded),
                    tex(&two.x_squared),
                    tex(&two.y_squared)
                )),
                Block::Text(Words::new(Msg::IkEngineCheckSum)),
                Block::Math(format!("{x}^2 + {y}^2 = {}", tex(&two.squared_compact))),
            ],
        });
        let mut blocks = vec![
            Block::Text(Words::new(Msg::IkElbowIntro)),
            Block::Math(format!(
                "\\begin{{aligned}} {} \\end{{aligned}}",
                c2_lines(self, tb, nums, (x, y), tex).join(" \\\\ ")
            )),
        ];
        let numbers = |w: Words| {
            w.with("r", hand::approx(ik.r))
                .with("rmin", hand::approx(ik.r_min))
                .with("rmax", hand::approx(ik.r_max))
                .with("c2", relation_tex(&self.c2))
                .with_words(
                    "point",
                    Words::new(if wrist {
                        Msg::UnreachableWrist
                    } else {
                        Msg::UnreachableTarget
                    }),
                )
                .with("l1", l1.clone())
                .with("l2", l2.clone())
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
        // The branches: s2 from c2, θ2 by atan2, with the numbers.
        let c2_shown = carried(&self.c2);
        // Inside the annulus s2 is a rounded root, and what is computed from it is ≈.
        let rel = if self.reach == Reach::Inside {
            "\\approx"
        } else {
            "="
        };
        let mut lines = Vec::new();
        for (branch, q) in &ik.solutions {
            let name = format!("\\text{{{}}}", said(branch_tag(*branch)));
            let s2 = q[1].sin();
            let sign = if self.reach != Reach::Inside {
                ""
            } else if s2 < 0.0 {
                "-"
            } else {
                "+"
            };
            lines.push(format!(
                "{name}: \\quad s_{{2}} &= {sign}\\sqrt{{1 - {}}} {} {} \\\\ \\theta_{{2}} &= \\operatorname{{atan2}}\\left({}, {c2_shown}\\right) {} {}",
                squared_tex(&c2_shown),
                rel,
                hand::approx(s2),
                hand::approx(s2),
                // Folded back θ2 = π, which four decimals only approximate.
                if rel == "=" && q[1] == 0.0 { "=" } else { "\\approx" },
                hand::angle(q[1])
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
        steps.push(self.shoulder_step(two, tb, nums, ik, tex, (x, y)));
        if self.free_shoulder {
            steps.push(Step {
                heading: Words::new(Msg::IkDegenerate),
                blocks: vec![Block::Text(Words::new(Msg::IkDegenerateText))],
            });
        }
        steps
    }

    /// θ1 by the notes' ★ with the numbers put in, branch by branch, then the β − α route as
    /// a table that agrees.
    fn shoulder_step(
        &self,
        two: &TwoLink,
        tb: &Textbook,
        nums: &TwoNumbers,
        ik: &PlanarIk,
        tex: &dyn Fn(&Expr) -> String,
        (x, y): (&str, &str),
    ) -> Step {
        let (l1, l2) = (tex(&tb.l[0]), tex(&tb.l[1]));
        let mut blocks = vec![
            Block::Text(Words::new(Msg::IkShoulderIntro)),
            Block::Math(format!(
                "\\begin{{aligned}} {x} &= k_1 c_{{1}} - k_2 s_{{1}} \\\\ {y} &= k_1 s_{{1}} + k_2 c_{{1}} \\end{{aligned}} \\qquad k_1 = {}, \\quad k_2 = {}",
                tex(&two.k1),
                tex(&two.k2)
            )),
            Block::Text(Words::new(Msg::IkShoulderStar)),
            Block::Math(format!(
                "\\tan\\theta_{{1}} = \\frac{{{y}\\,k_1 - {x}\\,k_2}}{{{x}\\,k_1 + {y}\\,k_2}} = \\frac{{{y}\\left({l1} + {l2} c_{{2}}\\right) - {x}\\,{l2} s_{{2}}}}{{{x}\\left({l1} + {l2} c_{{2}}\\right) + {y}\\,{l2} s_{{2}}}}"
            )),
        ];
        if !self.free_shoulder {
            let (xs, _) = hand_number(&nums.point.x);
            let (ys, _) = hand_number(&nums.point.y);
            let (a, _) = hand_number(nums.lengths[0]);
            let (b, _) = hand_number(nums.lengths[1]);
            let (c2s, _) = hand_number(&self.c2);
            let (xf, yf) = (nums.point.x.1, nums.point.y.1);
            // k1 = L1 + L2 c2, exact when the inputs are.
            let k1 = (
                mul(&nums.lengths[1].0, &self.c2.0)
                    .and_then(|p| Some(nums.lengths[0].0.as_ref()? + &p)),
                nums.lengths[0].1 + nums.lengths[1].1 * self.c2.1,
            );
            let (_, k1_exact) = hand_number(&k1);
            let k1_written = format!("{a} + {b}{}", paren(&c2s));
            let k1_value = equals_tex(&k1);
            let k1s = carried(&k1);
            blocks.push(Block::Text(Words::new(Msg::IkShoulderNumbers)));
            let mut lines = vec![format!(
                "k_1 &= {l1} + {l2} c_{{2}} = {k1_written} {k1_value}"
            )];
            if k1_exact && let Some(k) = &k1.0 {
                let lg = crate::print::latex::Legend::default();
                crate::print::audit::latex_printed(&Expr::Num(k.clone()), &k1_written, &lg);
            }
            let bracket = |v: &str| paren(v);
            for (branch, q) in &ik.solutions {
                let name = format!("\\text{{{}}}", said(branch_tag(*branch)));
                let s2 = q[1].sin();
                let k2 = nums.lengths[1].1 * s2;
                let (s2s, k2s) = (hand::approx(s2), hand::approx(k2));
                // On the boundary s2 = 0 exactly.
                let k2_value = if self.reach == Reach::Inside {
                    format!("{b}{} \\approx {k2s}", bracket(&s2s))
                } else {
                    "0".to_string()
                };
                let top = yf * k1.1 - xf * k2;
                let bottom = xf * k1.1 + yf * k2;
                lines.push(format!("{name}: \\quad k_2 &= {l2} s_{{2}} = {k2_value}"));
                lines.push(format!(
                    "\\tan\\theta_{{1}} &= \\frac{{{ys}{} - {xs}{}}}{{{xs}{} + {ys}{}}} \\approx \\frac{{{}}}{{{}}}",
                    bracket(&k1s),
                    bracket(&k2s),
                    bracket(&k1s),
                    bracket(&k2s),
                    hand::approx(top),
                    hand::approx(bottom)
                ));
                lines.push(format!(
                    "\\theta_{{1}} &= \\operatorname{{atan2}}\\left({}, {}\\right) \\approx {}",
                    hand::approx(top),
                    hand::approx(bottom),
                    hand::angle(q[0])
                ));
            }
            blocks.push(Block::Math(format!(
                "\\begin{{aligned}} {} \\end{{aligned}}",
                lines.join(" \\\\ ")
            )));
        }
        // The notes' other route: θ1 = β − α.
        let rows: Vec<Vec<Cell>> = ik
            .solutions
            .iter()
            .map(|(branch, q)| {
                let beta = ik.wrist.1.atan2(ik.wrist.0);
                let alpha = crate::kinematics::ik::wrap(beta - q[0]);
                let mut row = branch_cell(*branch);
                row.push(Cell::Math(radians_degrees(beta)));
                row.push(Cell::Math(radians_degrees(alpha)));
                row.push(Cell::Math(radians_degrees(q[0])));
                row
            })
            .collect();
        blocks.push(Block::Text(Words::new(Msg::IkShoulderAngles)));
        blocks.push(Block::Math(format!(
            "\\tan\\beta = \\frac{{{y}}}{{{x}}}, \\quad \\tan\\alpha = \\frac{{{}}}{{{}}}, \\quad \\theta_{{1}} = \\beta - \\alpha",
            tex(&two.k2),
            tex(&two.k1)
        )));
        blocks.push(Block::Table {
            head: vec![
                Cell::Words(Words::new(Msg::IkColBranch)),
                Cell::Words(Words::new(Msg::IkColVal)),
                Cell::Math("\\beta".into()),
                Cell::Math("\\alpha".into()),
                Cell::Math("\\theta_{1}".into()),
            ],
            rows,
        });
        Step {
            heading: Words::new(Msg::IkShoulder),
            blocks,
        }
    }
}

/// The verification of an inverse-kinematics page (the registry makes it the last step).
pub(crate) fn verification_blocks(v: &Verification, e: &ElbowWork) -> Vec<Block> {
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
    blocks
}

#[cfg(test)]
mod tests {
    use super::results::SolutionResult;
    use super::work::follow_text;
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
