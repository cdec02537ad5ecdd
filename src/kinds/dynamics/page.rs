//! The worked solution of a dynamics problem: the arm and its inertial data, Euler–Lagrange
//! step by step (centres of mass, velocity Jacobians, the mass matrix and the kinetic energy,
//! the potential energy and G, the Christoffel symbols and C, τ), the recursive Newton–Euler
//! algorithm, the properties, the legend and what was verified.

use std::collections::BTreeSet;

use crate::kinds::kind::Presented;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::kinds::common::page::dh_table;
use crate::kinds::dynamics::derive::DynamicsResult;
use crate::kinds::dynamics::input::Dynamics;
use crate::kinds::kind::Derivation;
use crate::kinematics::dh::{Convention, Joint};
use crate::kinematics::dynamics::inertial::Definiteness;
use crate::print::latex::{Notation, latex};
use crate::print::sympy::reads_negative;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix, column_inline, legend_step, sums_where};

/// An entry longer than this (in LaTeX) is written on a line of its own, not in a matrix.
const WIDE: usize = 72;

/// A matrix whose rows are longer than this together (in LaTeX) is written entry by entry.
const ROW: usize = 110;

/// A line longer than this (in LaTeX) is broken after its terms.
const LONG: usize = 150;

/// The list of links `1`, `1 and 3`, `1, 2 and 4`.
fn list(links: &[usize]) -> String {
    let names: Vec<String> = links.iter().map(|i| (i + 1).to_string()).collect();
    match names.as_slice() {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

/// Writes the page's formulas: every expression through the LaTeX printer (read back and
/// proven inside the solve's audit), each sum of angles defined under the first formula that
/// uses it.
struct Writer<'a> {
    r: &'a DynamicsResult,
    defined: BTreeSet<String>,
}

impl Writer<'_> {
    fn tex(&self, e: &Expr) -> String {
        latex(e, Notation::Compact, &self.r.legend)
    }

    /// A display formula, with the line that defines the sums of angles it uses first.
    fn math(&mut self, blocks: &mut Vec<Block>, tex: String) {
        let sums = sums_where(&tex, &self.r.abbreviations, &mut self.defined);
        blocks.push(Block::Math(tex));
        blocks.extend(sums);
    }

    /// `lhs &= e` as the lines of an aligned block: one line, or, when it is long, its terms
    /// over several lines (each term printed, and so proven, on its own).
    fn lines(&self, lhs: &str, e: &Expr) -> Vec<String> {
        let whole = self.tex(e);
        let Expr::Add(terms) = e else {
            return vec![format!("{lhs} &= {whole}")];
        };
        if whole.len() <= LONG {
            return vec![format!("{lhs} &= {whole}")];
        }
        // Each term with its sign, as the printers write a sum.
        let mut pieces: Vec<(bool, String)> = Vec::new();
        for t in terms {
            let parts: Vec<Expr> = match t {
                Expr::Num(n) => n.parts().into_iter().map(Expr::Num).collect(),
                t => vec![t.clone()],
            };
            for t in parts {
                let neg = reads_negative(&t);
                let body = if neg { self.tex(&t.negate()) } else { self.tex(&t) };
                pieces.push((neg, body));
            }
        }
        let mut out: Vec<String> = Vec::new();
        let mut line = String::new();
        for (k, (neg, body)) in pieces.into_iter().enumerate() {
            let sign = if neg { "-" } else { "+" };
            if k == 0 {
                line = format!("{lhs} &= {}{body}", if neg { "-" } else { "" });
            } else if line.len() + body.len() > LONG {
                out.push(std::mem::take(&mut line));
                line = format!("&\\quad {sign} {body}");
            } else {
                line.push_str(&format!(" {sign} {body}"));
            }
        }
        out.push(line);
        out
    }

    fn aligned(lines: Vec<String>) -> String {
        format!("\\begin{{aligned}} {} \\end{{aligned}}", lines.join(" \\\\ "))
    }

    /// A column vector named `base` with the subscript `sub`: whole when its entries are
    /// short, else one entry a line (`p_{c1,x}`).
    fn vector(&self, base: &str, sub: &str, v: &[Expr], comps: &[&str]) -> Vec<String> {
        let texs: Vec<String> = v.iter().map(|e| self.tex(e)).collect();
        let name = |c: Option<&str>| match (sub.is_empty(), c) {
            (true, None) => base.to_string(),
            (true, Some(c)) => format!("{base}_{{{c}}}"),
            (false, None) => format!("{base}_{{{sub}}}"),
            (false, Some(c)) => format!("{base}_{{{sub},{c}}}"),
        };
        if texs.iter().all(|t| t.len() <= WIDE) {
            let rows: Vec<Vec<String>> = texs.into_iter().map(|t| vec![t]).collect();
            return vec![format!("{} &= {}", name(None), bmatrix(&rows))];
        }
        v.iter()
            .zip(comps)
            .flat_map(|(e, c)| self.lines(&name(Some(c)), e))
            .collect()
    }

    /// A matrix: whole when its entries are short, else its entries (non-zero ones, those on
    /// and above the diagonal when `symmetric`) one a line, named by `entry`.
    fn matrix(
        &self,
        name: &str,
        m: &Matrix<Expr>,
        symmetric: bool,
        entry: &dyn Fn(usize, usize) -> String,
    ) -> (String, bool) {
        let texs = m.map(|e| self.tex(e));
        let rows_fit = (0..m.rows()).all(|i| {
            (0..m.cols()).map(|j| texs.get(i, j).len()).sum::<usize>() <= ROW
        });
        if rows_fit && texs.entries().all(|t| t.len() <= WIDE) {
            return (format!("{name} = {}", bmatrix(&texs.to_rows())), false);
        }
        let mut lines = Vec::new();
        for i in 0..m.rows() {
            for j in 0..m.cols() {
                if (symmetric && j < i) || m.get(i, j).is_zero() {
                    continue;
                }
                lines.extend(self.lines(&entry(i, j), m.get(i, j)));
            }
        }
        (Self::aligned(lines), true)
    }
}

/// The steps of a derived dynamics problem.
pub(crate) fn present(p: &Dynamics, d: &Derivation<DynamicsResult>) -> Presented {
    let arm = &p.arm;
    let chain = &arm.chain;
    let r = &d.result;
    let s = &r.shown;
    let coords = &r.coords;
    let n = coords.len();
    let mut w = Writer {
        r,
        defined: BTreeSet::new(),
    };
    let mut steps = Vec::new();
    let modified = chain.convention == Convention::Modified;

    // 1. The arm.
    let intro = Words::new(Msg::DynArmIntro);
    let intro = match &p.robot {
        Some(name) => intro.with("robot", name.clone()),
        None => intro.with_words("robot", Words::new(Msg::RobotUnnamed)),
    };
    let convention = Words::new(if modified {
        Msg::ConventionModified
    } else {
        Msg::ConventionStandard
    });
    let mut blocks = vec![
        Block::Text(
            intro
                .count("n", chain.links.len())
                .with_words("convention", convention),
        ),
        dh_table(chain, &|e| w.tex(e)),
        crate::kinds::space::chain_block(chain, &arm.ends, p.robot.as_deref()),
        Block::Text(Words::new(if modified {
            Msg::DynInertialModified
        } else {
            Msg::DynInertialStandard
        })),
    ];
    let mut full = Vec::new();
    let rows: Vec<Vec<Cell>> = arm
        .bodies
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let com: Vec<String> = b.com.iter().map(|e| w.tex(e)).collect();
            let inertia = if b.is_diagonal() {
                let diag: Vec<String> = (0..3).map(|k| w.tex(&b.inertia[k][k])).collect();
                Cell::Math(format!("\\operatorname{{diag}}({})", diag.join(", ")))
            } else {
                full.push(i);
                Cell::Words(Words::new(Msg::DynInertiaBelow))
            };
            vec![
                Cell::Math((i + 1).to_string()),
                Cell::Math(w.tex(&b.mass)),
                Cell::Math(column_inline(&com)),
                inertia,
            ]
        })
        .collect();
    blocks.push(Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::ColLink)),
            Cell::Math("m_i".into()),
            Cell::Math("r_{ci}".into()),
            Cell::Math("I_i".into()),
        ],
        rows,
    });
    for i in full {
        let m = arm.bodies[i].inertia_matrix();
        let texs = m.map(|e| w.tex(e));
        blocks.push(Block::Text(
            Words::new(Msg::DynInertiaFull).with("i", (i + 1).to_string()),
        ));
        w.math(&mut blocks, format!("I_{{{}}} = {}", i + 1, bmatrix(&texs.to_rows())));
    }
    let which = |k: Definiteness| -> Vec<usize> {
        p.definiteness
            .iter()
            .enumerate()
            .filter(|(_, d)| **d == k)
            .map(|(i, _)| i)
            .collect()
    };
    for (k, msg) in [
        (Definiteness::PositiveSymbols, Msg::DynInertiaPositive),
        (Definiteness::Assumed, Msg::DynInertiaAssumed),
    ] {
        let links = which(k);
        if !links.is_empty() {
            blocks.push(Block::Text(
                Words::new(msg).with("links", list(&links)).count("n", links.len()),
            ));
        }
    }
    let g: Vec<String> = arm.gravity.iter().map(|e| w.tex(e)).collect();
    let g = column_inline(&g);
    blocks.push(Block::Text(match &arm.ends.base {
        None => Words::new(Msg::DynGravity).with("g", g),
        Some(_) => {
            let g0: Vec<String> = s.gravity0.iter().map(|e| w.tex(e)).collect();
            Words::new(Msg::DynGravityBase)
                .with("g", g)
                .with("g0", column_inline(&g0))
        }
    }));
    if arm.ends.tool.is_some() {
        blocks.push(Block::Text(Words::new(Msg::DynTool)));
    }
    steps.push(Step {
        heading: Words::new(Msg::DynArm),
        blocks,
    });

    // 2. The coordinates.
    let names = |f: &dyn Fn(&crate::kinematics::dynamics::Coordinate) -> String| {
        column_inline(&coords.iter().map(f).collect::<Vec<_>>())
    };
    let mut blocks = vec![
        Block::Text(Words::new(Msg::DynCoordinatesIntro)),
        Block::Math(format!(
            "q = {}, \\quad \\dot{{q}} = {}, \\quad \\ddot{{q}} = {}",
            names(&|c| c.q.latex()),
            names(&|c| c.qd.latex()),
            names(&|c| c.qdd.latex())
        )),
    ];
    if coords.iter().any(|c| c.joint == Joint::Prismatic) {
        blocks.push(Block::Text(Words::new(Msg::DynCoordinatesPrismatic)));
    }
    steps.push(Step {
        heading: Words::new(Msg::DynCoordinates),
        blocks,
    });

    // 3. The centres of mass.
    let mut blocks = vec![Block::Text(Words::new(Msg::DynComIntro))];
    let empty: Vec<usize> = (0..arm.bodies.len())
        .filter(|i| arm.bodies[*i].is_empty())
        .collect();
    if !empty.is_empty() {
        blocks.push(Block::Text(
            Words::new(Msg::DynNoMass)
                .with("links", list(&empty))
                .count("n", empty.len()),
        ));
    }
    for ls in &s.links {
        let i = ls.link + 1;
        let lines = w.vector("p", &format!("c{i}"), &ls.com, &["x", "y", "z"]);
        w.math(&mut blocks, Writer::aligned(lines));
    }
    steps.push(Step {
        heading: Words::new(Msg::DynCom),
        blocks,
    });

    // 4. The velocity Jacobians.
    let mut blocks = vec![Block::Text(Words::new(if modified {
        Msg::DynJacobiansModified
    } else {
        Msg::DynJacobiansStandard
    }))];
    for ls in &s.links {
        let i = ls.link + 1;
        let (jv, _) = w.matrix(&format!("J_{{v{i}}}"), &ls.jv, false, &|a, b| {
            format!("{{[J_{{v{i}}}]}}_{{{}{}}}", a + 1, b + 1)
        });
        let (jw, _) = w.matrix(&format!("J_{{\\omega {i}}}"), &ls.jw, false, &|a, b| {
            format!("{{[J_{{\\omega {i}}}]}}_{{{}{}}}", a + 1, b + 1)
        });
        w.math(&mut blocks, jv);
        w.math(&mut blocks, jw);
    }
    steps.push(Step {
        heading: Words::new(Msg::DynJacobians),
        blocks,
    });

    // 5. The kinetic energy and the mass matrix.
    let mut blocks = vec![
        Block::Text(Words::new(Msg::DynMassIntro)),
        Block::Math("M(q) = \\sum_{i} \\left( m_{i} J_{vi}^{T} J_{vi} + J_{\\omega i}^{T} R_{i} I_{i} R_{i}^{T} J_{\\omega i} \\right)".into()),
    ];
    if s.links.len() > 1 {
        for ls in &s.links {
            let i = ls.link + 1;
            blocks.push(Block::Text(
                Words::new(Msg::DynMassLink).with("i", i.to_string()),
            ));
            let (tex, _) = w.matrix(&format!("M^{{({i})}}"), &ls.mass_part, true, &|a, b| {
                format!("M^{{({i})}}_{{{}{}}}", a + 1, b + 1)
            });
            w.math(&mut blocks, tex);
        }
    }
    let (tex, listed) = w.matrix("M", &s.mass, true, &|a, b| {
        format!("M_{{{}{}}}", a + 1, b + 1)
    });
    match (s.links.len() > 1, listed) {
        (true, false) => blocks.push(Block::Text(Words::new(Msg::DynMassSum))),
        (true, true) => blocks.push(Block::Text(Words::new(Msg::DynMassSumEntries))),
        (false, true) => blocks.push(Block::Text(Words::new(Msg::DynMassEntries))),
        (false, false) => {}
    }
    w.math(&mut blocks, tex);
    let kinetic = w.lines("K", &s.kinetic);
    if kinetic.len() <= 4 {
        blocks.push(Block::Text(Words::new(Msg::DynKinetic)));
        w.math(&mut blocks, Writer::aligned(kinetic));
    }
    steps.push(Step {
        heading: Words::new(Msg::DynMass),
        blocks,
    });

    // 6. The potential energy and G.
    let base = arm.ends.base.is_some();
    let mut blocks = vec![Block::Text(Words::new(if base {
        Msg::DynPotentialIntroBase
    } else {
        Msg::DynPotentialIntro
    }))];
    w.math(&mut blocks, Writer::aligned(w.lines("P", &s.potential)));
    blocks.push(Block::Text(Words::new(Msg::DynGravityVector)));
    let subs: Vec<String> = (1..=n).map(|k| k.to_string()).collect();
    let subs: Vec<&str> = subs.iter().map(String::as_str).collect();
    let g = w.vector("G", "", &s.gravity, &subs);
    w.math(&mut blocks, Writer::aligned(g));
    steps.push(Step {
        heading: Words::new(Msg::DynPotential),
        blocks,
    });

    // 7. The Christoffel symbols and C.
    let mut blocks = vec![
        Block::Text(Words::new(Msg::DynChristoffelIntro)),
        Block::Math("c_{ijk} = \\frac{1}{2}\\left(\\frac{\\partial M_{kj}}{\\partial q_{i}} + \\frac{\\partial M_{ki}}{\\partial q_{j}} - \\frac{\\partial M_{ij}}{\\partial q_{k}}\\right)".into()),
    ];
    if s.christoffel.is_empty() {
        blocks.push(Block::Text(Words::new(Msg::DynChristoffelNone)));
    } else {
        blocks.push(Block::Text(Words::new(Msg::DynChristoffelList)));
        let sep = if n >= 10 { "," } else { "" };
        let mut lines = Vec::new();
        for ((i, j, k), e) in &s.christoffel {
            let name = format!("c_{{{}{sep}{}{sep}{}}}", i + 1, j + 1, k + 1);
            lines.extend(w.lines(&name, e));
        }
        w.math(&mut blocks, Writer::aligned(lines));
        let (tex, listed) = w.matrix("C", &s.coriolis, false, &|a, b| {
            format!("{{[C]}}_{{{}{}}}", a + 1, b + 1)
        });
        blocks.push(Block::Text(Words::new(if listed {
            Msg::DynCoriolisEntries
        } else {
            Msg::DynCoriolisIntro
        })));
        w.math(&mut blocks, tex);
        blocks.push(Block::Text(Words::new(Msg::DynVelocity)));
        let lines = w.vector("(C\\dot{q})", "", &s.velocity, &subs);
        w.math(&mut blocks, Writer::aligned(lines));
    }
    steps.push(Step {
        heading: Words::new(Msg::DynChristoffel),
        blocks,
    });

    // 8. The equations of motion.
    let mut blocks = vec![Block::Text(Words::new(Msg::DynEquationsIntro))];
    let mut lines = Vec::new();
    for (k, t) in s.torque.iter().enumerate() {
        lines.extend(w.lines(&format!("\\tau_{{{}}}", k + 1), t));
    }
    w.math(&mut blocks, Writer::aligned(lines));
    if coords.iter().any(|c| c.joint == Joint::Prismatic) {
        blocks.push(Block::Text(Words::new(Msg::DynEquationsPrismatic)));
    }
    steps.push(Step {
        heading: Words::new(Msg::DynEquations),
        blocks,
    });

    // 9. Newton–Euler.
    let (intro, outward, inward, point, torques) = if modified {
        (
            Msg::DynNeIntroModified,
            "\\begin{aligned} \\omega_{i} &= R_{i}^{T} \\omega_{i-1} + s_{i} \\dot{q}_{i} z \\\\ \\dot{\\omega}_{i} &= R_{i}^{T} \\dot{\\omega}_{i-1} + R_{i}^{T} \\omega_{i-1} \\times s_{i} \\dot{q}_{i} z + s_{i} \\ddot{q}_{i} z \\\\ \\dot{v}_{i} &= R_{i}^{T} \\left( \\dot{\\omega}_{i-1} \\times p_{i} + \\omega_{i-1} \\times (\\omega_{i-1} \\times p_{i}) + \\dot{v}_{i-1} \\right) \\\\ \\dot{v}_{ci} &= \\dot{\\omega}_{i} \\times r_{ci} + \\omega_{i} \\times (\\omega_{i} \\times r_{ci}) + \\dot{v}_{i} \\end{aligned}",
            "\\begin{aligned} f_{i} &= R_{i+1} f_{i+1} + m_{i} \\dot{v}_{ci} \\\\ n_{i} &= I_{i} \\dot{\\omega}_{i} + \\omega_{i} \\times I_{i} \\omega_{i} + R_{i+1} n_{i+1} + r_{ci} \\times m_{i} \\dot{v}_{ci} + p_{i+1} \\times R_{i+1} f_{i+1} \\end{aligned}",
            "o_{i}",
            Msg::DynNeTorquesModified,
        )
    } else {
        (
            Msg::DynNeIntroStandard,
            "\\begin{aligned} \\omega_{i} &= R_{i}^{T} \\left( \\omega_{i-1} + s_{i} \\dot{q}_{i} z \\right) \\\\ \\dot{\\omega}_{i} &= R_{i}^{T} \\left( \\dot{\\omega}_{i-1} + s_{i} \\ddot{q}_{i} z + \\omega_{i-1} \\times s_{i} \\dot{q}_{i} z \\right) \\\\ \\dot{v}_{i} &= R_{i}^{T} \\dot{v}_{i-1} + \\dot{\\omega}_{i} \\times r_{i} + \\omega_{i} \\times (\\omega_{i} \\times r_{i}) \\\\ \\dot{v}_{ci} &= \\dot{v}_{i} + \\dot{\\omega}_{i} \\times r_{ci} + \\omega_{i} \\times (\\omega_{i} \\times r_{ci}) \\end{aligned}",
            "\\begin{aligned} f_{i} &= R_{i+1} f_{i+1} + m_{i} \\dot{v}_{ci} \\\\ n_{i} &= R_{i+1} n_{i+1} + r_{i} \\times R_{i+1} f_{i+1} + (r_{i} + r_{ci}) \\times m_{i} \\dot{v}_{ci} + I_{i} \\dot{\\omega}_{i} + \\omega_{i} \\times I_{i} \\omega_{i} \\end{aligned}",
            "o_{i-1}",
            Msg::DynNeTorquesStandard,
        )
    };
    let mut blocks = vec![
        Block::Text(Words::new(intro)),
        Block::Math(outward.into()),
    ];
    if coords.iter().any(|c| c.joint == Joint::Prismatic) {
        blocks.push(Block::Text(Words::new(if modified {
            Msg::DynNePrismaticModified
        } else {
            Msg::DynNePrismaticStandard
        })));
    }
    let xyz = ["x", "y", "z"];
    for (i, l) in s.ne.iter().enumerate() {
        blocks.push(Block::Text(Words::new(Msg::DynNeLink).with("i", (i + 1).to_string())));
        let k = (i + 1).to_string();
        let mut lines = Vec::new();
        lines.extend(w.vector("\\omega", &k, &l.omega, &xyz));
        lines.extend(w.vector("\\dot{\\omega}", &k, &l.omega_dot, &xyz));
        lines.extend(w.vector("\\dot{v}", &k, &l.accel, &xyz));
        lines.extend(w.vector("\\dot{v}", &format!("c{k}"), &l.accel_com, &xyz));
        w.math(&mut blocks, Writer::aligned(lines));
    }
    blocks.push(Block::Text(Words::new(Msg::DynNeInward).with("point", point)));
    blocks.push(Block::Math(inward.into()));
    for (i, l) in s.ne.iter().enumerate().rev() {
        blocks.push(Block::Text(Words::new(Msg::DynNeLink).with("i", (i + 1).to_string())));
        let k = (i + 1).to_string();
        let mut lines = Vec::new();
        lines.extend(w.vector("f", &k, &l.force, &xyz));
        lines.extend(w.vector("n", &k, &l.moment, &xyz));
        w.math(&mut blocks, Writer::aligned(lines));
    }
    blocks.push(Block::Text(Words::new(torques)));
    let mut lines = Vec::new();
    for (k, t) in s.torque_ne.iter().enumerate() {
        lines.extend(w.lines(&format!("\\tau_{{{}}}", k + 1), t));
    }
    w.math(&mut blocks, Writer::aligned(lines));
    blocks.push(Block::Text(Words::new(Msg::DynNeAgree)));
    steps.push(Step {
        heading: Words::new(Msg::DynNe),
        blocks,
    });

    // 10. The properties.
    let mut blocks = vec![
        Block::Text(Words::new(Msg::DynSymmetric)),
        Block::Text(
            Words::new(Msg::DynDefinite).count("samples", r.definite.factored),
        ),
    ];
    if r.definite.skipped > 0 {
        blocks.push(Block::Text(
            Words::new(Msg::DynDefiniteSkipped).count("skipped", r.definite.skipped),
        ));
    }
    blocks.push(Block::Text(Words::new(Msg::DynSkew)));
    let (tex, _) = w.matrix("\\dot{M} - 2C", &s.skew, false, &|a, b| {
        format!("{{[\\dot{{M}} - 2C]}}_{{{}{}}}", a + 1, b + 1)
    });
    w.math(&mut blocks, tex);
    blocks.push(Block::Text(Words::new(Msg::DynMethods)));
    steps.push(Step {
        heading: Words::new(Msg::DynProperties),
        blocks,
    });

    // 11. The legend.
    steps.extend(legend_step(&r.abbreviations));

    // 12. The verification.
    let basis = r.lagrange.basis.latex();
    let v = &d.verification;
    Presented {
        steps,
        verification: vec![
        Block::Text(
            Words::new(if basis.is_empty() {
                Msg::DynVerifiedExactNoAngles
            } else {
                Msg::DynVerifiedExact
            })
            .with("basis", basis)
            .with("entries", v.exact_entries.to_string())
            .with("terms", v.canonical_terms.to_string()),
        ),
        Block::Text(
            Words::new(Msg::DynVerifiedNumeric)
                .count("samples", v.numeric_samples)
                .with("tolerance", crate::verify::tolerance_tex(v.tolerance)),
        ),
    ],
    }
}
