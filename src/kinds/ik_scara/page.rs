//! The worked solution of an ik-scara problem: the notes' SCARA closed form from its DH chain,
//! then θ1, θ2 from x and y (the two-link steps), d3 from z, θ4 from the orientation, each
//! solution checked by forward kinematics.

use crate::kinds::kind::Worked;
use crate::algebra::angle::AngleForm;
use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::lower::angle;
use crate::algebra::poly::{Atom, Poly};
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Joint, Link};
use crate::kinematics::figure::{ArmFigure, arm_svg};
use crate::kinematics::ik::{Reach, coefficient_of, derive_two_link, planar_from, wrap};
use crate::print::latex::{Legend, Notation, latex};
use crate::kinds::ik_planar::page::figure_poses;
use crate::kinds::ik_scara::input::{IkScara, JOINTS};
use crate::kinds::ik_steps::{
    Exactly, derive_error, elbow_steps, exact_tex, free_shoulder_cell, radians_degrees,
    reach_result, verification_step,
};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, SolveError, Step, bmatrix};
use crate::verify::{Target, VerifyError, verify_ik};

const NAMES: [&str; 4] = ["L11", "L12", "L2", "L4"];

/// The notes' SCARA with the given lengths (symbols kept; numbers named L11 … L4).
pub fn scara_chain(lengths: &[Expr; 4]) -> ([Expr; 4], Chain) {
    let taken: Vec<Symbol> = lengths.iter().flat_map(Expr::symbols).collect();
    let sym: [Expr; 4] = std::array::from_fn(|i| match &lengths[i] {
        Expr::Param(_) => lengths[i].clone(),
        e => {
            let s = Symbol::new(NAMES[i]);
            if taken.contains(&s) {
                e.clone()
            } else {
                Expr::Param(s)
            }
        }
    });
    let row = |joint, a: Expr, alpha: &str, d: Expr, theta: &str| {
        Link::new(
            joint,
            a,
            angle(alpha).expect("an angle"),
            d,
            angle(theta).expect("an angle"),
        )
        .expect("the notes' SCARA table is valid")
    };
    let links = vec![
        row(
            Joint::Revolute,
            sym[0].clone(),
            "0",
            sym[1].clone(),
            "theta1",
        ),
        row(Joint::Revolute, sym[2].clone(), "0", Expr::int(0), "theta2"),
        row(
            Joint::Prismatic,
            Expr::int(0),
            "180deg",
            Expr::param("d3"),
            "0",
        ),
        row(Joint::Revolute, Expr::int(0), "0", sym[3].clone(), "theta4"),
    ];
    let chain = Chain {
        convention: Convention::Standard,
        links,
    };
    (sym, chain)
}

pub fn solve(p: &IkScara) -> Result<Worked, SolveError> {
    let (sym, chain) = scara_chain(&p.lengths);
    let names: Vec<Symbol> = JOINTS.iter().map(|j| Symbol::new(j)).collect();
    let fwd = chain
        .forward()
        .map_err(|e| SolveError::TooLarge(e.to_string()))?;
    let t = fwd.transform();
    let c = &fwd
        .canonical()
        .map_err(|e| SolveError::TooLarge(e.to_string()))?;
    let wrong = || SolveError::Verify(VerifyError::Exact { row: 3, col: 4 });
    let two =
        derive_two_link(c.get(0, 3), c.get(1, 3), &names[0], &names[1]).map_err(|_| wrong())?;
    // p_z = rest + k·d3: linear in d3.
    let d3 = Atom::Param(names[2].clone());
    let (k_d3, rest) = (
        coefficient_of(c.get(2, 3), &d3, 1),
        coefficient_of(c.get(2, 3), &d3, 0),
    );
    let k_d3 = k_d3
        .as_constant()
        .filter(|k| !k.is_zero())
        .ok_or_else(wrong)?;
    // The split is an identity, checked: p_z = rest + k·d3 exactly (no d3² left behind).
    let rebuilt = rest.add(&Poly::param(names[2].clone()).scale(&k_d3));
    if &rebuilt != c.get(2, 3) {
        return Err(wrong());
    }
    let rest_c = compact(&rest);
    // r11 = cos(form): the tool's x axis makes the angle `form` with x0.
    let form: AngleForm = match t.get(0, 0) {
        Expr::Cos(f) => f.clone(),
        _ => return Err(wrong()),
    };
    let n4 = form.coefficient(&names[3]);
    if n4 == 0 {
        return Err(wrong());
    }

    let v = &p.values;
    let len_f: Vec<f64> = p.lengths.iter().map(|e| v.float(e)).collect();
    let len_exact: Vec<_> = p.lengths.iter().map(|e| v.exact(e)).collect();
    let pos = |s: &Symbol| {
        sym.iter()
            .position(|e| matches!(e, Expr::Param(t) if t == s))
    };
    let sym_value = |s: &Symbol| {
        pos(s)
            .and_then(|i| len_exact[i].clone())
            .or_else(|| v.get(s))
    };
    let sym_float = |s: &Symbol| pos(s).map_or_else(|| v.float_of(s), |i| len_f[i]);
    let (x, y, z) = (v.float(&p.x), v.float(&p.y), v.float(&p.z));
    let phi = p.phi.eval(&|_| 0.0);
    let point = Exactly::pair(v.exact(&p.x), v.exact(&p.y), x, y);
    let elbow = elbow_steps(&two, &point, &|s| sym_value(s), &|s| sym_float(s));
    let arm = [len_f[0], len_f[2]];
    let mut ik = planar_from(&arm, (x, y), None, elbow.c2.1, elbow.verdict());
    // θ4 = (φ − n1θ1 − …)/n4 follows θ1 when the shoulder is free (n1/n4 = −1 for the notes'
    // SCARA, whose 180° twist subtracts θ4).
    let n1 = form.coefficient(&names[0]);
    let follows_theta4 = [(3, -n1 / n4)];
    let follows: &[(usize, i64)] = if n1 % n4 == 0 { &follows_theta4 } else { &[] };
    let d3_value = (z - rest.eval(&sym_float)) / k_d3.to_f64();
    for (_, q) in ik.solutions.iter_mut() {
        // form = n1θ1 + n2θ2 + n4θ4 + const = φ  ⇒  θ4 = (φ − the rest)/n4
        let others = form.eval(&|s: &Symbol| {
            if s == &names[0] {
                q[0]
            } else if s == &names[1] {
                q[1]
            } else {
                0.0
            }
        });
        let theta4 = wrap((phi - others) / n4 as f64);
        q.push(d3_value);
        q.push(theta4);
    }
    let target = Target {
        position: &[x, y, z],
        heading: Some(phi),
    };
    let exact = (two.identities + 1, two.canonical_terms + c.get(2, 3).len());
    let verification = verify_ik(&chain, &names, &sym_float, &ik.solutions, target, exact)?;

    let mut all: Vec<&Expr> = t.entries().collect();
    all.extend([
        &two.x_expanded,
        &two.y_expanded,
        &two.x_squared,
        &two.y_squared,
        &two.k1,
        &two.k2,
    ]);
    let legend = Legend::for_exprs(all);
    let tex = |e: &Expr| latex(e, Notation::Compact, &legend);
    let mut steps = vec![Step {
        heading: Words::new(Msg::ScaraPose),
        blocks: vec![
            Block::Text(Words::new(Msg::ScaraPoseIntro)),
            Block::Math(format!(
                "{{}}^{{0}}T_{{4}} = {}",
                bmatrix(&t.map(tex).to_rows())
            )),
            Block::Text(
                Words::new(Msg::ScaraTarget)
                    .with("x", exact_tex(&(v.exact(&p.x), x)))
                    .with("y", exact_tex(&(v.exact(&p.y), y)))
                    .with("z", exact_tex(&(v.exact(&p.z), z)))
                    .with("phi", p.phi.latex()),
            ),
        ],
    }];
    steps.extend(elbow.steps(&two, &ik, &tex, false));
    if elbow.reach != Reach::Outside {
        let d3_tex = if k_d3.is_one() {
            format!("d_{{3}} = z - \\left({}\\right)", tex(&rest_c))
        } else {
            format!(
                "d_{{3}} = \\frac{{z - \\left({}\\right)}}{{{}}}",
                tex(&rest_c),
                crate::print::latex::number(&k_d3)
            )
        };
        let theta4 = form
            .add_scaled(&AngleForm::symbol(names[3].clone()), -n4)
            .expect("small");
        // θ1, θ2, θ4 are angles; d3 (the third column) is a length.
        let table = crate::kinds::ik_steps::solutions_table(&names, &ik.solutions, |k, v| {
            free_shoulder_cell(ik.free_shoulder, k, v, follows).unwrap_or_else(|| {
                Cell::Math(if k == 2 {
                    crate::kinds::ik_steps::fixed(v, 6)
                } else {
                    radians_degrees(v)
                })
            })
        });
        steps.push(Step {
            heading: Words::new(Msg::ScaraRest),
            blocks: vec![
                Block::Text(Words::new(Msg::ScaraHeight)),
                Block::Math(format!(
                    "p_z = {} \\quad\\Rightarrow\\quad {d3_tex}",
                    tex(t.get(2, 3))
                )),
                Block::Text(Words::new(Msg::ScaraOrientation)),
                Block::Math(format!(
                    "\\varphi = {} \\quad\\Rightarrow\\quad \\theta_{{4}} = {}",
                    form.latex(),
                    match n4 {
                        1 => format!("\\varphi - \\left({}\\right)", theta4.latex()),
                        -1 => format!("{} - \\varphi", theta4.latex()),
                        k => format!(
                            "\\frac{{\\varphi - \\left({}\\right)}}{{{k}}}",
                            theta4.latex()
                        ),
                    }
                )),
                Block::Text(Words::new(Msg::IkSolutionsIntro)),
                table,
            ],
        });
    }
    let fig = ArmFigure {
        title: String::new(),
        lengths: arm.to_vec(),
        poses: figure_poses(&ik, &arm, x, y, None),
        target: (x, y),
        heading: Some(phi),
        wrist: None,
        annulus: (ik.r_min, ik.r_max),
    };
    steps.push(Step {
        heading: Words::new(Msg::ScaraFigure),
        blocks: vec![Block::Figure {
            name: "top-view".into(),
            svg: arm_svg(&fig),
            alt: Words::new(Msg::ScaraFigureAlt),
        }],
    });
    steps.push(verification_step(&verification, &elbow));
    let results = match serde_json::to_value(reach_result(&ik, &elbow, &names, follows)) {
        Ok(serde_json::Value::Object(m)) => m,
        _ => serde_json::Map::new(),
    };
    let outcome = crate::kinds::ik_steps::outcome(&ik, &elbow, false);
    let _ = derive_error;
    Ok(Worked {
        steps,
        results,
        verification,
        outcome,
    })
}
