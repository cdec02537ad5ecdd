//! The worked solution of an ik-spatial problem: the arm and the pose, the method and why it
//! applies, the wrist point, joint 1, the reach (joint 3), joint 2, the wrist, the solutions
//! with their branches and degenerate cases, and what was verified; or why no solution.

use std::cmp::Ordering;

use crate::kinds::kind::Presented;
use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::Convention;
use crate::kinematics::ik_spatial::branches::{
    ArmStep, Elbow, JointValue as Joint, LinearStep, ReachRoots, ReachStep, Shoulder,
    ShoulderParallel, Steps, Wrist,
};
use crate::kinematics::ik_spatial::classify::{Method, WristPart};
use crate::kinematics::ik_spatial::orientation::{Euler, Pair, Trig};
use crate::kinematics::ik_spatial::position::{Norm, norm_squared};
use crate::kinematics::ik_spatial::value::Val;
use crate::kinematics::ik_spatial::{world_point, wrist_names};
use crate::kinds::hand;
use crate::kinds::ik_spatial::derive::SpatialResult;
use crate::kinds::ik_spatial::input::IkSpatial;
use crate::kinds::ik_steps::exact_tex;
use crate::kinds::kind::Derivation;
use crate::print::latex::{Legend, Notation, latex};
use crate::problem::header::Header;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix, column_inline, legend_step};
use crate::verify::tolerance_tex;

/// A value as the page writes it: exact when it is a short number (an integer, a short decimal,
/// a fraction or surd of a few digits), else `\approx` 4 decimals.
fn num(v: &Val) -> String {
    let short = v.exact.as_ref().filter(|n| {
        n.as_rational()
            .and_then(|q| crate::algebra::angle::short_decimal(&q))
            .is_some()
            || n.to_string().len() <= 10
    });
    exact_tex(&(short.cloned(), v.float))
}

/// A value inside a formula: the number alone (4 decimals when it is not exact).
fn bare(v: &Val) -> String {
    let t = num(v);
    match t.strip_prefix("\\approx ") {
        Some(r) => r.to_string(),
        None => t.split(" \\approx").next().unwrap_or(&t).to_string(),
    }
}

fn angle(j: &Joint) -> String {
    match j {
        Joint::Angle { rad, .. } => hand::angle_cell(*rad),
        Joint::Length(v) => hand::approx(v.float),
    }
}

fn names(b: (Shoulder, Option<Elbow>, Option<Wrist>)) -> Words {
    let s = Words::new(match b.0 {
        Shoulder::Left => Msg::IksShoulderLeft,
        Shoulder::Right => Msg::IksShoulderRight,
        Shoulder::Front => Msg::IksShoulderFront,
        Shoulder::Back => Msg::IksShoulderBack,
        Shoulder::Single => Msg::IksShoulderSingle,
        Shoulder::Free => Msg::IksShoulderFree,
    });
    let e = b.1.map(|e| {
        Words::new(match e {
            Elbow::Up => Msg::IksElbowUp,
            Elbow::Down => Msg::IksElbowDown,
            Elbow::Stretched => Msg::IksElbowStretched,
            Elbow::Folded => Msg::IksElbowFolded,
            Elbow::BoomOut => Msg::IksBoomOut,
            Elbow::BoomReversed => Msg::IksBoomReversed,
            Elbow::BoomSingle => Msg::IksBoomSingle,
        })
    });
    let w = b.2.map(|w| {
        Words::new(match w {
            Wrist::NoFlip => Msg::IksWristNoFlip,
            Wrist::Flip => Msg::IksWristFlip,
            Wrist::Lined => Msg::IksWristLined,
        })
    });
    match (e, w) {
        (None, None) => s,
        (Some(e), None) => Words::new(Msg::IksTwo).with_words("a", s).with_words("b", e),
        (None, Some(w)) => Words::new(Msg::IksTwo).with_words("a", s).with_words("b", w),
        (Some(e), Some(w)) => Words::new(Msg::IksThree)
            .with_words("a", s)
            .with_words("b", e)
            .with_words("c", w),
    }
}

/// The printed forms of the derivation, compacted once, so the legend can name every
/// abbreviation they use.
struct Shown {
    in_last: Vec<Expr>,
    local: Vec<Expr>,
    wrist: Vec<Expr>,
    lhs: Vec<Expr>,
    rhs: Vec<Expr>,
    a: Expr,
    b: Expr,
    c: Expr,
    lhs_norm: Expr,
    k: [Expr; 3],
    linear: Vec<[Expr; 3]>,
    /// Each linear row as P·c2 + Q·s2 + R, the zero parts left out.
    linear_rhs: Vec<Expr>,
    rot: Vec<Vec<Expr>>,
    /// Parallel axes: the constant row of ¹R₄, the row of ¹R₆, the same row from the target,
    /// the point on axis 4 in frame 4 and in frame 1, q4's link matrix.
    row14: Vec<Expr>,
    target_row: Vec<Expr>,
    v4: Vec<Expr>,
    a4: Vec<Vec<Expr>>,
}

fn c(p: &Poly) -> Expr {
    crate::kinematics::ik::constants_first(compact(p))
}

fn shown(p: &IkSpatial) -> Shown {
    let arm = &p.arm;
    let cs = |v: &[Poly]| v.iter().map(c).collect::<Vec<_>>();
    let sh = &arm.shoulder;
    let k = match &arm.two.reading {
        Norm::Revolute { k } | Norm::Prismatic { k } => k,
    };
    let (rot, row14, target_row, v4, a4) = match &arm.wrist {
        WristPart::Spherical { r36, .. } => (
            (0..3)
                .map(|i| (0..3).map(|j| c(r36.get(i, j))).collect())
                .collect(),
            Vec::new(),
            Vec::new(),
            Vec::new(),
            Vec::new(),
        ),
        WristPart::Parallel {
            row,
            lhs,
            point,
            ..
        } => {
            let t14 = arm.links[1]
                .mul(&arm.links[2])
                .and_then(|t| t.mul(&arm.links[3]))
                .expect("small");
            let kk = arm.two.k;
            (
                vec![cs(row)],
                (0..3).map(|j| c(t14.get(kk, j))).collect(),
                cs(lhs),
                cs(point),
                (0..3)
                    .map(|i| (0..3).map(|j| c(arm.links[3].get(i, j))).collect())
                    .collect(),
            )
        }
    };
    let q2 = crate::algebra::angle::AngleForm::symbol(arm.joints[1].clone());
    let linear: Vec<[Expr; 3]> = arm
        .two
        .linear
        .iter()
        .map(|(a, b, r)| [c(a), c(b), c(r)])
        .collect();
    let linear_rhs = linear
        .iter()
        .map(|[pp, qq, rr]| {
            Expr::add(vec![
                Expr::mul(vec![pp.clone(), Expr::cos(&q2)]),
                Expr::mul(vec![qq.clone(), Expr::sin(&q2)]),
                rr.clone(),
            ])
        })
        .collect();
    Shown {
        in_last: cs(&arm.point.in_last),
        local: cs(&arm.point.local),
        wrist: cs(&world_point(&arm.point.in_last)),
        lhs: cs(&sh.lhs),
        rhs: cs(&arm.two.rhs),
        a: c(&sh.a),
        b: c(&sh.b),
        c: c(&sh.c),
        lhs_norm: c(&norm_squared(&sh.lhs).expect("small")),
        k: [c(&k[0]), c(&k[1]), c(&k[2])],
        linear,
        linear_rhs,
        rot,
        row14,
        target_row,
        v4,
        a4,
    }
}

impl Shown {
    fn all(&self) -> Vec<&Expr> {
        let mut v: Vec<&Expr> = Vec::new();
        for x in [
            &self.in_last,
            &self.local,
            &self.wrist,
            &self.lhs,
            &self.rhs,
            &self.row14,
            &self.target_row,
            &self.v4,
        ] {
            v.extend(x.iter());
        }
        v.extend([&self.a, &self.b, &self.c, &self.lhs_norm]);
        v.extend(self.k.iter());
        v.extend(self.linear.iter().flatten());
        v.extend(self.linear_rhs.iter());
        v.extend(self.rot.iter().flatten());
        v.extend(self.a4.iter().flatten());
        v
    }
}

fn column(v: &[String]) -> String {
    bmatrix(&v.iter().map(|x| vec![x.clone()]).collect::<Vec<_>>())
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// The steps of a derived ik-spatial problem.
pub(crate) fn present(p: &IkSpatial, _h: &Header, d: &Derivation<SpatialResult>) -> Presented {
    let arm = &p.arm;
    let r = &d.result;
    let w = &r.work;
    let s = shown(p);
    let legend = Legend::for_exprs(s.all());
    let tex = |e: &Expr| latex(e, Notation::Compact, &legend);
    let q: Vec<String> = arm.joints.iter().map(Symbol::latex).collect();
    let mut steps = Vec::new();

    // 1. The arm and the pose.
    let mut blocks = vec![Block::Text(
        Words::new(Msg::IksArmIntro)
            .with(
                "robot",
                p.robot.clone().unwrap_or_else(|| Words::new(Msg::RobotUnnamed).say(crate::solution::Lang::En)),
            )
            .with_words(
                "convention",
                Words::new(match p.chain.convention {
                    Convention::Standard => Msg::ConventionStandard,
                    Convention::Modified => Msg::ConventionModified,
                }),
            ),
    )];
    blocks.push(crate::kinds::dh_forward::page::dh_table(&p.chain, &tex));
    let mut given: Vec<String> = w
        .named
        .iter()
        .map(|(sym, v)| format!("${} = {}$", sym.latex(), bare(v)))
        .collect();
    if !given.is_empty() {
        blocks.push(Block::Text(
            Words::new(Msg::IksNamed).with("list", given.join(", ")),
        ));
    }
    given = p
        .values
        .0
        .iter()
        .map(|(sym, n)| format!("${} = {}$", sym.latex(), crate::print::latex::number(n)))
        .collect();
    if !given.is_empty() {
        blocks.push(Block::Text(
            Words::new(Msg::IksValues).with("list", given.join(", ")),
        ));
    }
    let pose_rows = |m: &[[Val; 4]; 3]| -> String {
        let mut rows: Vec<Vec<String>> = m.iter().map(|r| r.iter().map(bare).collect()).collect();
        rows.push(vec!["0".into(), "0".into(), "0".into(), "1".into()]);
        bmatrix(&rows)
    };
    blocks.push(Block::Text(Words::new(Msg::IksTarget)));
    blocks.push(Block::Math(format!(
        "T = \\begin{{bmatrix}} \\mathbf{{n}} & \\mathbf{{o}} & \\mathbf{{a}} & \\mathbf{{p}} \\\\ 0 & 0 & 0 & 1 \\end{{bmatrix}} = {}",
        pose_rows(&w.world)
    )));
    if w.ends {
        blocks.push(Block::Text(Words::new(Msg::IksEnds)));
        blocks.push(Block::Math(format!(
            "{{}}^{{0}}T_{{6}} = {}",
            pose_rows(&w.pose)
        )));
    }
    blocks.push(Block::Text(Words::new(Msg::IksTargetSymbols)));
    steps.push(Step {
        heading: Words::new(Msg::IksArm),
        blocks,
    });

    // 2. The method.
    let col = |v: &[Expr]| column(&v.iter().map(&tex).collect::<Vec<_>>());
    let mut blocks = Vec::new();
    match arm.method {
        Method::SphericalWrist => {
            let WristPart::Spherical { euler, .. } = &arm.wrist else {
                unreachable!("a spherical wrist")
            };
            blocks.push(Block::Text(Words::new(Msg::IksMethodSpherical)));
            blocks.push(Block::Math(format!(
                "{{}}^{{6}}\\mathbf{{p}}_{{5}} = {}, \\qquad {{}}^{{3}}\\mathbf{{p}}_{{5}} = {}",
                col(&s.in_last),
                col(&s.local)
            )));
            blocks.push(Block::Text(
                Words::new(Msg::IksMethodSphericalWhy)
                    .with("q4", q[3].clone())
                    .with("q5", q[4].clone())
                    .with("q6", q[5].clone())
                    .with("euler", euler.name()),
            ));
        }
        Method::ParallelAxes => {
            blocks.push(Block::Text(
                Words::new(Msg::IksMethodParallel).with("axis", AXES[arm.two.k]),
            ));
            blocks.push(Block::Math(format!(
                "\\text{{row {}}} \\text{{ of }} {{}}^{{1}}R_{{4}} = {}, \\qquad {{}}^{{6}}\\mathbf{{p}}_{{5}} = {}, \\qquad {{}}^{{4}}\\mathbf{{p}}_{{5}} = {}",
                arm.two.k + 1,
                bmatrix(&[s.row14.iter().map(&tex).collect()]),
                col(&s.in_last),
                col(&s.local)
            )));
            blocks.push(Block::Text(Words::new(Msg::IksMethodParallelWhy)));
        }
    }
    steps.push(Step {
        heading: Words::new(Msg::IksMethod),
        blocks,
    });

    // 3. The wrist point.
    let xs: Vec<String> = wrist_names().iter().map(Symbol::latex).collect();
    let lines: Vec<String> = (0..3)
        .map(|i| {
            format!(
                "{} &= {} {}",
                xs[i],
                tex(&s.wrist[i]),
                if w.solved.point[i].is_exact() {
                    format!("= {}", bare(&w.solved.point[i]))
                } else {
                    format!("\\approx {}", bare(&w.solved.point[i]))
                }
            )
        })
        .collect();
    steps.push(Step {
        heading: Words::new(match arm.method {
            Method::SphericalWrist => Msg::IksWristCentre,
            Method::ParallelAxes => Msg::IksWristPoint,
        }),
        blocks: vec![
            Block::Text(Words::new(match arm.method {
                Method::SphericalWrist => Msg::IksWristCentreIntro,
                Method::ParallelAxes => Msg::IksWristPointIntro,
            })),
            Block::Math(format!(
                "\\begin{{aligned}} {} \\end{{aligned}}",
                lines.join(" \\\\ ")
            )),
        ],
    });

    // 4. Joint 1.
    steps.push(shoulder_step(p, d, &s, &tex, &q));

    // 5–7. The arm and the wrist.
    match &w.solved.steps {
        Steps::Spherical(arms) => {
            steps.push(reach_step(p, &s, &tex, &q, arms.iter().map(|a| (names((a.shoulder, None, None)), &a.reach)).collect(), false));
            steps.push(linear_step(p, &s, &tex, &q, spherical_linear(arms), false));
            steps.push(spherical_wrist_step(p, &s, &tex, &q, arms));
        }
        Steps::Parallel(sh) => {
            steps.push(parallel_wrist_step(p, &s, &tex, &q, sh));
            steps.push(planar_step(&s, &tex, &q, sh));
            let reaches: Vec<(Words, &ReachStep)> = sh
                .iter()
                .flat_map(|x| {
                    x.planar
                        .iter()
                        .map(move |pl| (names((x.shoulder, None, Some(pl.wrist))), &pl.reach))
                })
                .collect();
            steps.push(reach_step(p, &s, &tex, &q, reaches, true));
            let lin: Vec<(Words, &LinearStep)> = sh
                .iter()
                .flat_map(|x| {
                    x.planar.iter().flat_map(move |pl| {
                        pl.elbows
                            .iter()
                            .map(move |(e, _, l, _)| (names((x.shoulder, Some(*e), Some(pl.wrist))), l))
                    })
                })
                .collect();
            steps.push(linear_step(p, &s, &tex, &q, lin, true));
            steps.push(single_step(p, &s, &tex, &q, sh));
        }
    }

    // 8. The solutions.
    steps.push(solutions_step(p, d, &q));

    // 9. Verification.
    let v = &d.verification;
    let mut blocks = vec![Block::Text(
        Words::new(Msg::IksVerifiedExact)
            .with("identities", arm.identities.to_string())
            .with("terms", arm.terms.to_string()),
    )];
    let proven = w.exact.iter().filter(|e| **e).count();
    if proven > 0 {
        blocks.push(Block::Text(
            Words::new(Msg::IksVerifiedExactSolutions).count("n", proven),
        ));
    }
    if w.solved.solutions.is_empty() {
        blocks.push(Block::Text(Words::new(Msg::IksVerifiedUnreachable)));
    } else {
        blocks.push(Block::Text(
            Words::new(Msg::IksVerifiedForward)
                .count("n", v.numeric_samples)
                .with("tolerance", tolerance_tex(v.tolerance)),
        ));
    }
    if let Some(l) = legend_step(&legend.entries()) {
        steps.push(l);
    }
    Presented {
        steps,
        verification: blocks,
    }
}

fn sign_tex(s: i64) -> &'static str {
    if s < 0 { "-" } else { "" }
}

/// Joint 1 from A·c1 + B·s1 = C.
fn shoulder_step(
    p: &IkSpatial,
    d: &Derivation<SpatialResult>,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
) -> Step {
    let arm = &p.arm;
    let w = &d.result.work;
    let k = arm.shoulder.k;
    let frame = match arm.method {
        Method::SphericalWrist => 3,
        Method::ParallelAxes => 4,
    };
    let col = |v: &[Expr]| column(&v.iter().map(tex).collect::<Vec<_>>());
    let mut blocks = vec![
        Block::Text(
            Words::new(Msg::IksShoulderIntro)
                .with("frame", frame.to_string())
                .with("q1", q[0].clone()),
        ),
        Block::Math(format!(
            "\\left({{}}^{{0}}T_{{1}}\\right)^{{-1}} \\mathbf{{p}}_c = {} = {{}}^{{1}}T_{{{frame}}}\\,{{}}^{{{frame}}}\\mathbf{{p}}_{{5}} = {}",
            col(&s.lhs),
            col(&s.rhs)
        )),
        Block::Text(
            Words::new(Msg::IksShoulderRow)
                .with("row", (k + 1).to_string())
                .with("q1", q[0].clone()),
        ),
        Block::Math(format!(
            "A\\,c_{{1}} + B\\,s_{{1}} = C, \\qquad A = {}, \\quad B = {}, \\quad C = {}",
            tex(&s.a),
            tex(&s.b),
            tex(&s.c)
        )),
        Block::Text(Words::new(Msg::IksSinusoid)),
        Block::Math(format!(
            "{} = \\operatorname{{atan2}}(B, A) \\pm \\operatorname{{atan2}}\\left(\\sqrt{{A^2 + B^2 - C^2}}, C\\right)",
            q[0]
        )),
    ];
    let sh = &w.solved.shoulder;
    blocks.push(Block::Math(format!(
        "A {}, \\quad B {}, \\quad C {}, \\quad A^2 + B^2 - C^2 {}",
        eq(&sh.a),
        eq(&sh.b),
        eq(&sh.c),
        eq(&sh.d)
    )));
    let decided = if [&sh.a, &sh.b, &sh.c].iter().all(|v| v.is_exact()) {
        Msg::IksDecidedExact
    } else {
        Msg::IksDecidedFloat
    };
    blocks.push(Block::Text(Words::new(decided)));
    let roots: Vec<(Shoulder, &Joint)> = match &w.solved.steps {
        Steps::Spherical(a) => a.iter().map(|x| (x.shoulder, &x.q1)).collect(),
        Steps::Parallel(a) => a.iter().map(|x| (x.shoulder, &x.q1)).collect(),
    };
    let msg = if sh.degenerate && sh.reach == Ordering::Equal {
        Msg::IksShoulderFreeText
    } else if sh.degenerate || sh.reach == Ordering::Less {
        Msg::IksShoulderBeyond
    } else if sh.reach == Ordering::Equal {
        Msg::IksShoulderOne
    } else {
        Msg::IksShoulderTwo
    };
    blocks.push(Block::Text(
        Words::new(msg)
            .with("q1", q[0].clone())
            .with("rho", hand::approx(sh.a.float.hypot(sh.b.float)))
            .with("offset", hand::approx(sh.c.float.abs())),
    ));
    if !roots.is_empty() {
        blocks.push(Block::Table {
            head: vec![
                Cell::Words(Words::new(Msg::IkColBranch)),
                Cell::Math(q[0].clone()),
            ],
            rows: roots
                .iter()
                .map(|(b, j)| vec![Cell::Words(names((*b, None, None))), Cell::Math(angle(j))])
                .collect(),
        });
        blocks.push(Block::Text(Words::new(Msg::IksShoulderNames)));
    }
    Step {
        heading: Words::new(Msg::IksShoulder),
        blocks,
    }
}

fn eq(v: &Val) -> String {
    let t = num(v);
    if t.starts_with("\\approx") {
        t
    } else {
        format!("= {t}")
    }
}

/// The squared norm and joint 3, at each position branch.
fn reach_step(
    p: &IkSpatial,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    branches: Vec<(Words, &ReachStep)>,
    planar: bool,
) -> Step {
    let arm = &p.arm;
    let prismatic = matches!(arm.two.reading, Norm::Prismatic { .. });
    let point = if planar { "\\mathbf{u}" } else { "{}^{1}\\mathbf{p}_c" };
    let mut blocks = vec![Block::Text(
        Words::new(if planar {
            Msg::IksReachIntroPlanar
        } else {
            Msg::IksReachIntro
        })
        .with("q2", q[1].clone())
        .with("q3", q[2].clone()),
    )];
    let (form, formula) = if prismatic {
        (
            format!("K_0 + K_1 {q3} + K_2 {q3}^2", q3 = q[2]),
            format!(
                "{q3} = \\frac{{-K_1 \\pm \\sqrt{{K_1^2 - 4 K_2 (K_0 - N)}}}}{{2 K_2}}",
                q3 = q[2]
            ),
        )
    } else {
        (
            "K_0 + K_1 c_{3} + K_2 s_{3}".to_string(),
            format!(
                "{} = \\operatorname{{atan2}}(K_2, K_1) \\pm \\operatorname{{atan2}}\\left(\\sqrt{{K_1^2 + K_2^2 - (N - K_0)^2}}, N - K_0\\right)",
                q[2]
            ),
        )
    };
    let lhs = if planar {
        "N = |\\mathbf{u}|^2".to_string()
    } else {
        format!("N = |{point}|^2 = {}", tex(&s.lhs_norm))
    };
    blocks.push(Block::Math(format!(
        "{lhs} = {form}, \\qquad K_0 = {}, \\quad K_1 = {}, \\quad K_2 = {}",
        tex(&s.k[0]),
        tex(&s.k[1]),
        tex(&s.k[2])
    )));
    blocks.push(Block::Text(Words::new(if prismatic {
        Msg::IksReachQuadratic
    } else {
        Msg::IksReachSinusoid
    })));
    blocks.push(Block::Math(formula));
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    for (name, st) in &branches {
        let (disc, roots): (&Val, Vec<String>) = match &st.roots {
            ReachRoots::Revolute(r) => (
                &r.d,
                r.roots
                    .iter()
                    .map(|(_, c, sn)| hand::angle_cell(sn.float.atan2(c.float)))
                    .collect(),
            ),
            ReachRoots::Prismatic(r) => (
                &r.discriminant,
                r.roots.iter().map(|(_, d)| hand::approx(d.float)).collect(),
            ),
        };
        let verdict = if roots.is_empty() {
            Words::new(Msg::IksReachNone)
        } else if roots.len() == 1 {
            Words::new(Msg::IksReachOne)
        } else {
            Words::new(Msg::IksReachTwo)
        };
        if roots.is_empty() {
            notes.push(name.clone());
        }
        rows.push(vec![
            Cell::Words(name.clone()),
            Cell::Math(num(&st.n)),
            Cell::Math(num(disc)),
            Cell::Words(verdict),
            Cell::Math(if roots.is_empty() {
                "-".into()
            } else {
                roots.join(", \\quad ")
            }),
        ]);
    }
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Math("N".into()),
            Cell::Words(Words::new(Msg::IksColDiscriminant)),
            Cell::Words(Words::new(Msg::IksColRoots)),
            Cell::Math(q[2].clone()),
        ],
        rows,
    });
    if !notes.is_empty() {
        blocks.push(Block::Text(Words::new(Msg::IksReachBeyond)));
    }
    Step {
        heading: Words::new(Msg::IksReach),
        blocks,
    }
}

fn spherical_linear(arms: &[ArmStep]) -> Vec<(Words, &LinearStep)> {
    arms.iter()
        .flat_map(|a| {
            a.elbows
                .iter()
                .map(move |(e, _, l, _)| (names((a.shoulder, Some(*e), None)), l))
        })
        .collect()
}

/// Joint 2 from the two other components, linear in c2 and s2.
fn linear_step(
    p: &IkSpatial,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    branches: Vec<(Words, &LinearStep)>,
    planar: bool,
) -> Step {
    let arm = &p.arm;
    let rows = arm.two.rows;
    let lines: Vec<String> = (0..2)
        .map(|r| {
            let lhs = if planar {
                format!("u_{{{}}}", AXES[rows[r]])
            } else {
                tex(&s.lhs[rows[r]])
            };
            format!("{lhs} &= {}", tex(&s.linear_rhs[r]))
        })
        .collect();
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksLinearIntro).with("q2", q[1].clone())),
        Block::Math(format!("\\begin{{aligned}} {} \\end{{aligned}}", lines.join(" \\\\ "))),
        Block::Text(Words::new(Msg::IksLinearCramer)),
        Block::Math(format!(
            "c_{{2}} = \\frac{{b_1 Q_2 - b_2 Q_1}}{{P_1 Q_2 - P_2 Q_1}}, \\quad s_{{2}} = \\frac{{P_1 b_2 - P_2 b_1}}{{P_1 Q_2 - P_2 Q_1}}, \\quad {} = \\operatorname{{atan2}}(s_{{2}}, c_{{2}})",
            q[1]
        )),
    ];
    let table: Vec<Vec<Cell>> = branches
        .iter()
        .map(|(name, l)| {
            vec![
                Cell::Words(name.clone()),
                Cell::Math(format!("{}, {}", bare(&l.rhs[0]), bare(&l.rhs[1]))),
                Cell::Math(format!("{}, {}", bare(&l.p[0]), bare(&l.p[1]))),
                Cell::Math(format!("{}, {}", bare(&l.q[0]), bare(&l.q[1]))),
                Cell::Math(angle(&l.value)),
            ]
        })
        .collect();
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Math("b_1, b_2".into()),
            Cell::Math("P_1, P_2".into()),
            Cell::Math("Q_1, Q_2".into()),
            Cell::Math(q[1].clone()),
        ],
        rows: table,
    });
    if branches.iter().any(|(_, l)| l.free) {
        blocks.push(Block::Text(Words::new(Msg::IksLinearFree).with("q2", q[1].clone())));
    }
    Step {
        heading: Words::new(Msg::IksLinear),
        blocks,
    }
}

/// `atan2(±w_ij / u, ±w_kl / u)` of a pair.
fn pair_formula(pr: &Pair, at: &dyn Fn(usize) -> String, u: &str, qx: &str) -> String {
    format!(
        "{qx} &= \\operatorname{{atan2}}\\left({}{} / {u}, {}{} / {u}\\right)",
        sign_tex(pr.sin_at.1),
        at(pr.sin_at.0),
        sign_tex(pr.cos_at.1),
        at(pr.cos_at.0)
    )
}

fn middle_formula(e: &Euler, at: &dyn Fn(usize, usize) -> String, qm: &str) -> (String, String) {
    let (i, j) = e.at;
    let others: Vec<usize> = (0..3).filter(|c| *c != j).collect();
    let root = format!(
        "\\pm\\sqrt{{{}^2 + {}^2}}",
        at(i, others[0]),
        at(i, others[1])
    );
    let entry = format!("{}{}", sign_tex(e.sign), at(i, j));
    let u = match e.outer_trig() {
        Trig::Sin => "s_{5}",
        Trig::Cos => "c_{5}",
    };
    let f = match e.trig {
        Trig::Cos => format!("{qm} &= \\operatorname{{atan2}}\\left({root}, {entry}\\right)"),
        Trig::Sin => format!("{qm} &= \\operatorname{{atan2}}\\left({entry}, {root}\\right)"),
    };
    (f, u.to_string())
}

fn spherical_wrist_step(
    p: &IkSpatial,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    arms: &[ArmStep],
) -> Step {
    let arm = &p.arm;
    let WristPart::Spherical { euler, .. } = &arm.wrist else {
        unreachable!("a spherical wrist")
    };
    let idx = |x: &Symbol| arm.joints.iter().position(|t| t == x).expect("a joint");
    let wsym = |i: usize, j: usize| format!("w_{{{}{}}}", i + 1, j + 1);
    let (fm, u) = middle_formula(euler, &wsym, &q[idx(&euler.middle)]);
    let (i, j) = euler.at;
    let frow = pair_formula(&euler.row, &|c| wsym(i, c), &u, &q[idx(&euler.row.joint)]);
    let col = euler.col.as_ref().expect("a column");
    let fcol = pair_formula(col, &|r| wsym(r, j), &u, &q[idx(&col.joint)]);
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksWristIntro)),
        Block::Math(format!(
            "W = \\left({{}}^{{0}}R_{{3}}\\right)^{{T}} R = {{}}^{{3}}R_{{6}} = {}",
            bmatrix(
                &s.rot
                    .iter()
                    .map(|r| r.iter().map(tex).collect())
                    .collect::<Vec<_>>()
            )
        )),
        Block::Text(
            Words::new(match euler.trig {
                Trig::Cos => Msg::IksEulerZyz,
                Trig::Sin => Msg::IksEulerZyx,
            })
            .with("entry", wsym(i, j))
            .with("q5", q[idx(&euler.middle)].clone())
            .with("row", (i + 1).to_string())
            .with("col", (j + 1).to_string())
            .with("qrow", q[idx(&euler.row.joint)].clone())
            .with("qcol", q[idx(&col.joint)].clone()),
        ),
        Block::Math(format!(
            "\\begin{{aligned}} {fm} \\\\ {frow} \\\\ {fcol} \\end{{aligned}}"
        )),
        Block::Text(Words::new(Msg::IksWristFlipText)),
    ];
    let mut rows = Vec::new();
    for a in arms {
        for (e, _, _, ws) in &a.elbows {
            let name = names((a.shoulder, Some(*e), None));
            let m = &ws.matrix;
            let entries: Vec<String> = (0..3)
                .flat_map(|r| (0..3).map(move |c| (r, c)))
                .filter(|(r, c)| *r == i || *c == j)
                .map(|(r, c)| format!("{} = {}", wsym(r, c), bare(&m[r][c])))
                .collect();
            for (wb, js) in &ws.branches {
                let v = |k: usize| {
                    js.iter()
                        .find(|(x, _)| *x == k)
                        .map_or("-".to_string(), |(_, j)| angle(j))
                };
                rows.push(vec![
                    Cell::Words(name.clone()),
                    Cell::Math(entries.join(", \\ ")),
                    Cell::Words(names_wrist(*wb)),
                    Cell::Math(v(3)),
                    Cell::Math(v(4)),
                    Cell::Math(v(5)),
                ]);
            }
            if ws.lined {
                blocks.push(Block::Text(
                    Words::new(Msg::IksWristLinedText)
                        .with("q4", q[3].clone())
                        .with("q6", q[5].clone())
                        .with("sum", ws.together.as_ref().map_or_else(String::new, |(f, form)| {
                            format!("{} = {}", crate::print::latex::angle(form), hand::approx(*f))
                        })),
                ));
            }
        }
    }
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Words(Words::new(Msg::IksColEntries)),
            Cell::Words(Words::new(Msg::IksColWrist)),
            Cell::Math(q[3].clone()),
            Cell::Math(q[4].clone()),
            Cell::Math(q[5].clone()),
        ],
        rows,
    });
    Step {
        heading: Words::new(Msg::IksWrist),
        blocks,
    }
}

fn names_wrist(w: Wrist) -> Words {
    Words::new(match w {
        Wrist::NoFlip => Msg::IksWristNoFlip,
        Wrist::Flip => Msg::IksWristFlip,
        Wrist::Lined => Msg::IksWristLined,
    })
}

/// Parallel axes: q5 and q6 from the parallel direction seen from frame 6.
fn parallel_wrist_step(
    p: &IkSpatial,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    sh: &[ShoulderParallel],
) -> Step {
    let arm = &p.arm;
    let WristPart::Parallel { pattern, .. } = &arm.wrist else {
        unreachable!("parallel axes")
    };
    let k = arm.two.k;
    let vsym = |_: usize, j: usize| format!("v_{{{}}}", j + 1);
    let (fm, u) = middle_formula(pattern, &vsym, &q[4]);
    let frow = pair_formula(&pattern.row, &|c| vsym(0, c), &u, &q[5]);
    let row = |v: &[Expr]| bmatrix(&[v.iter().map(tex).collect()]);
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksParallelWristIntro).with("row", (k + 1).to_string())),
        Block::Math(format!(
            "\\mathbf{{v}} = \\text{{row {}}} \\text{{ of }} \\left({{}}^{{0}}R_{{1}}\\right)^{{T}} R = {} = \\text{{row {}}} \\text{{ of }} {{}}^{{1}}R_{{6}} = {}",
            k + 1,
            row(&s.target_row),
            k + 1,
            row(&s.rot[0])
        )),
        Block::Math(format!("\\begin{{aligned}} {fm} \\\\ {frow} \\end{{aligned}}")),
        Block::Text(Words::new(Msg::IksParallelWristFlip)),
    ];
    let mut rows = Vec::new();
    for x in sh {
        for pl in &x.planar {
            rows.push(vec![
                Cell::Words(names((x.shoulder, None, None))),
                Cell::Math(
                    x.row
                        .iter()
                        .enumerate()
                        .map(|(j, v)| format!("v_{{{}}} = {}", j + 1, bare(v)))
                        .collect::<Vec<_>>()
                        .join(", \\ "),
                ),
                Cell::Words(names_wrist(pl.wrist)),
                Cell::Math(angle(&pl.q5)),
                Cell::Math(angle(&pl.q6)),
            ]);
        }
        if x.planar.iter().any(|pl| pl.q6_free) {
            blocks.push(Block::Text(Words::new(Msg::IksParallelLined).with("q6", q[5].clone())));
        }
    }
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Math("\\mathbf{v}".into()),
            Cell::Words(Words::new(Msg::IksColWrist)),
            Cell::Math(q[4].clone()),
            Cell::Math(q[5].clone()),
        ],
        rows,
    });
    Step {
        heading: Words::new(Msg::IksWrist),
        blocks,
    }
}

/// Parallel axes: the point on axis 4 seen from frame 1, a planar problem.
fn planar_step(
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    sh: &[ShoulderParallel],
) -> Step {
    let col = |v: &[Expr]| column(&v.iter().map(tex).collect::<Vec<_>>());
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksPlanarIntro)),
        Block::Math(format!(
            "{{}}^{{1}}T_{{4}} = \\left({{}}^{{0}}T_{{1}}\\right)^{{-1}} {{}}^{{0}}T_{{6}} \\left({{}}^{{4}}T_{{6}}\\right)^{{-1}}, \\qquad \\mathbf{{u}} = {{}}^{{1}}T_{{4}}\\,{} = {}",
            col(&s.v4),
            col(&s.rhs)
        )),
    ];
    let mut rows = Vec::new();
    for x in sh {
        for pl in &x.planar {
            rows.push(vec![
                Cell::Words(names((x.shoulder, None, Some(pl.wrist)))),
                Cell::Math(column_inline(
                    &pl.reach.point.iter().map(bare).collect::<Vec<_>>(),
                )),
            ]);
        }
    }
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Math("\\mathbf{u}".into()),
        ],
        rows,
    });
    let _ = q;
    Step {
        heading: Words::new(Msg::IksPlanar),
        blocks,
    }
}

/// Parallel axes: q4 off its link matrix.
fn single_step(
    p: &IkSpatial,
    s: &Shown,
    tex: &dyn Fn(&Expr) -> String,
    q: &[String],
    sh: &[ShoulderParallel],
) -> Step {
    let WristPart::Parallel { single, .. } = &p.arm.wrist else {
        unreachable!("parallel axes")
    };
    let t = |(i, j, sg): (usize, usize, i64)| format!("{}t_{{{}{}}}", sign_tex(sg), i + 1, j + 1);
    let mut blocks = vec![
        Block::Text(Words::new(Msg::IksSingleIntro).with("q4", q[3].clone())),
        Block::Math(format!(
            "{{}}^{{3}}T_{{4}} = \\left({{}}^{{1}}T_{{3}}\\right)^{{-1}} {{}}^{{1}}T_{{4}}, \\qquad {{}}^{{3}}R_{{4}} = {}, \\qquad {} = \\operatorname{{atan2}}\\left({}, {}\\right)",
            bmatrix(&s.a4.iter().map(|r| r.iter().map(tex).collect()).collect::<Vec<_>>()),
            q[3],
            t(single.sin_at),
            t(single.cos_at)
        )),
    ];
    let mut rows = Vec::new();
    for x in sh {
        for pl in &x.planar {
            for (e, _, _, q4) in &pl.elbows {
                rows.push(vec![
                    Cell::Words(names((x.shoulder, Some(*e), Some(pl.wrist)))),
                    Cell::Math(angle(q4)),
                ]);
            }
        }
    }
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::IkColBranch)),
            Cell::Math(q[3].clone()),
        ],
        rows,
    });
    Step {
        heading: Words::new(Msg::IksSingle),
        blocks,
    }
}

fn solutions_step(p: &IkSpatial, d: &Derivation<SpatialResult>, q: &[String]) -> Step {
    let w = &d.result.work;
    let sols = &w.solved.solutions;
    let mut blocks = Vec::new();
    if sols.is_empty() {
        blocks.push(Block::Text(Words::new(Msg::IksNoSolution)));
        if let crate::solution::Outcome::Unreachable(u) = &d.outcome {
            blocks.push(Block::Text(
                Words::new(Msg::IksWhy).with("why", u.explain(crate::solution::Lang::En)),
            ));
        }
        return Step {
            heading: Words::new(Msg::IkSolutions),
            blocks,
        };
    }
    blocks.push(Block::Text(
        Words::new(Msg::IksSolutionsIntro).count("n", sols.len()),
    ));
    let mut head = vec![Cell::Words(Words::new(Msg::IkColBranch))];
    head.extend(q.iter().map(|x| Cell::Math(x.clone())));
    head.push(Cell::Words(Words::new(Msg::IksColExact)));
    let rows = sols
        .iter()
        .zip(&w.exact)
        .zip(&w.chosen)
        .map(|((s, e), chosen)| {
            let b = s.branch;
            let mut row = vec![Cell::Words(if *chosen && p.branch.is_some() {
                Words::new(Msg::IksChosen).with_words("b", names((b.shoulder, Some(b.elbow), Some(b.wrist))))
            } else {
                names((b.shoulder, Some(b.elbow), Some(b.wrist)))
            })];
            for (k, j) in s.joints.iter().enumerate() {
                let free = s.families.iter().any(|f| f.free == k && f.follows.is_some());
                let follows = s.families.iter().find_map(|f| f.follows.filter(|(x, _, _)| *x == k).map(|(_, base, m)| (f.free, base, m)));
                let shown_free = s.families.iter().any(|f| f.free == k && f.follows.is_none());
                row.push(match (free, follows) {
                    (true, _) => Cell::Words(Words::new(Msg::IkArbitrary)),
                    _ if shown_free => Cell::Words(Words::new(Msg::IksFreeShown).with("value", angle(j))),
                    (_, Some((fr, base, m))) => Cell::Math(match (base == 0.0, m < 0) {
                        (true, true) => format!("-{}", q[fr]),
                        (true, false) => q[fr].clone(),
                        (false, neg) => format!(
                            "{} {} {}",
                            hand::approx(base),
                            if neg { "-" } else { "+" },
                            q[fr]
                        ),
                    }),
                    _ => Cell::Math(angle(j)),
                });
            }
            row.push(Cell::Words(Words::new(if *e { Msg::IksYes } else { Msg::IksNo })));
            row
        })
        .collect();
    blocks.push(Block::Table { head, rows });
    if !d.result.degenerate.is_empty() {
        blocks.push(Block::Text(Words::new(Msg::IksDegenerate)));
    }
    if let Some(asked) = &d.result.branch {
        blocks.push(Block::Text(Words::new(Msg::IksAsked).with("branch", asked.clone())));
    }
    Step {
        heading: Words::new(Msg::IkSolutions),
        blocks,
    }
}
