//! The worked solution of an ik-spatial problem: the arm and the pose, the method and why it
//! applies, the wrist point, joint 1, the reach (joint 3), joint 2, the wrist, the solutions
//! with their branches and degenerate cases, and what was verified; or why no solution.

use std::cmp::Ordering;

use crate::kinds::kind::Presented;
use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::Convention;
use crate::kinematics::ik_spatial::branches::{
    JointValue as Joint, LinearStep, ReachRoots, ReachStep, Shoulder, Steps,
};
use crate::kinematics::ik_spatial::classify::{Method, WristPart};
use crate::kinematics::ik_spatial::position::Norm;
use crate::kinematics::ik_spatial::value::Val;
use crate::kinematics::ik_spatial::wrist_names;
use crate::kinds::hand;
use crate::kinds::ik_spatial::derive::SpatialResult;
use crate::kinds::ik_spatial::input::IkSpatial;
use crate::kinds::kind::Derivation;
use crate::print::latex::{Legend, Notation, latex};
use crate::problem::header::Header;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix, legend_step};
use crate::verify::tolerance_tex;

mod shown;

use shown::{AXES, Shown, angle, bare, column, eq, names, num, shown};

mod wrist;

use wrist::{linear_step, parallel_wrist_step, planar_step, single_step, spherical_linear, spherical_wrist_step};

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
    blocks.push(crate::kinds::common::page::dh_table(&p.chain, &tex));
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
    let centred = !s.centre.is_empty();
    let mut blocks = vec![Block::Text(
        Words::new(if centred {
            Msg::IksReachIntroCentre
        } else if planar {
            Msg::IksReachIntroPlanar
        } else {
            Msg::IksReachIntro
        })
        .with("q2", q[1].clone())
        .with("q3", q[2].clone()),
    )];
    if centred {
        let col = column(&s.centre.iter().map(tex).collect::<Vec<_>>());
        blocks.push(Block::Math(format!(
            "\\mathbf{{s}} = {{}}^{{1}}\\mathbf{{p}}_{{2}} = {col}"
        )));
    }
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
    let from = if centred { " - \\mathbf{s}" } else { "" };
    let lhs = if planar {
        format!("N = |\\mathbf{{u}}{from}|^2")
    } else {
        format!("N = |{point}{from}|^2 = {}", tex(&s.lhs_norm))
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
