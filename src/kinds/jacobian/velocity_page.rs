//! The velocity, statics and ellipse steps of a jacobian page: J at the configuration, the
//! twist of the joint rates row by row, the rates of a twist (and put back), the torques of a
//! wrench column by column, the virtual work, and a planar arm's manipulability ellipses with
//! their figure. Every printed side is read back in the solve's audit scope.

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::kinds::hand::{approx, row_by_column_in, special_values_in};
use crate::kinds::jacobian::problem::Jacobian;
use crate::kinds::jacobian::velocity::MotionResult;
use crate::kinematics::jacobian::live_rows;
use crate::print::latex::Legend;
use crate::solution::figure::{Chart, Figure, Panel, Series};
use crate::solution::words::{Lang, Msg, Words};
use crate::solution::{Block, Cell, Step, bmatrix};

const ROWS: [&str; 6] = ["v_x", "v_y", "v_z", "\\omega_x", "\\omega_y", "\\omega_z"];
const WRENCH: [&str; 6] = ["F_x", "F_y", "F_z", "M_x", "M_y", "M_z"];

/// The configuration and the numbers given, as inline math: `$\theta_1 = 30^\circ$, …`.
pub(crate) fn configuration(p: &Jacobian) -> String {
    let m = &p.motion;
    let mut parts: Vec<String> = Vec::new();
    for q in p.chain.variables() {
        if let Some((_, a)) = m.angles.iter().find(|(s, _)| *s == q) {
            parts.push(format!("${} = {}$", q.latex(), crate::print::latex::angle(a)));
        } else if let Some((_, n)) = m.numbers.iter().find(|(s, _)| *s == q) {
            parts.push(format!("${} = {}$", q.latex(), crate::print::latex::number(n)));
        }
    }
    for (s, n) in &m.numbers {
        if !p.chain.variables().contains(s) {
            parts.push(format!("${} = {}$", s.latex(), crate::print::latex::number(n)));
        }
    }
    parts.join(", ")
}

/// The configuration in plain words, for a figure's alternative text: `theta1 = 30°, L1 = 1`.
fn plain_configuration(p: &Jacobian) -> String {
    let m = &p.motion;
    let mut parts: Vec<String> = Vec::new();
    for (s, a) in &m.angles {
        let deg = a.eval(&|_| f64::NAN).to_degrees();
        parts.push(format!("{} = {}°", s.name(), crate::kinds::hand::rounded(deg, 2)));
    }
    for (s, n) in &m.numbers {
        parts.push(format!("{} = {}", s.name(), approx(n.to_f64())));
    }
    parts.join(", ")
}

/// The steps of the motion results, and their verification paragraphs.
pub(crate) fn steps(
    p: &Jacobian,
    j: &crate::kinematics::jacobian::Jacobian,
    r: &MotionResult,
    legend: &Legend,
    tex: &dyn Fn(&Expr) -> String,
) -> (Vec<Step>, Vec<Block>) {
    // Every printed form is read back.
    let shown = |e: &Expr| {
        let t = tex(e);
        crate::print::audit::latex_printed(e, &t, legend);
        t
    };
    let column = |v: &[Expr]| bmatrix(&v.iter().map(|e| vec![shown(e)]).collect::<Vec<_>>());
    let inline = |v: &[Expr]| {
        crate::solution::column_inline(&v.iter().map(&shown).collect::<Vec<_>>())
    };
    let mut steps = Vec::new();
    let mut verification = Vec::new();
    let Some(at) = &r.at else {
        return (steps, verification);
    };
    let live = live_rows(j);
    let n = j.axes.len();
    let numbers = at.entries().all(|e| matches!(e, Expr::Num(_)));
    let line = |row: &[Expr], col: &[Expr], want: &Expr| -> String {
        let plain = |row: &[Expr], col: &[Expr]| {
            let terms: Vec<String> = row
                .iter()
                .zip(col)
                .map(|(a, b)| format!("\\left({}\\right)\\left({}\\right)", shown(a), shown(b)))
                .collect();
            terms.join(" + ")
        };
        let hand = (numbers && col.iter().all(|e| matches!(e, Expr::Num(_))))
            .then(|| row_by_column_in(col, row, want, legend, tex))
            .flatten();
        match hand {
            Some(h) => h.line(),
            None => format!("{} = {}", plain(row, col), shown(want)),
        }
    };
    let mut blocks = Vec::new();
    // The special values of the configuration's angles.
    let mut forms: Vec<AngleForm> = Vec::new();
    for e in j.compact.entries() {
        let mut fs = Vec::new();
        e.angle_forms(&mut fs);
        for f in fs {
            let g = p.motion.put_angle(&f).normalised().0;
            if g.is_constant() && !forms.contains(&g) {
                forms.push(g);
            }
        }
    }
    for f in &forms {
        blocks.extend(special_values_in(f, legend, tex));
    }
    let rows_named: Vec<String> = live.iter().map(|&k| format!("${}$", ROWS[k])).collect();
    blocks.push(Block::Text(
        Words::new(if p.motion.configured {
            Msg::VelAt
        } else {
            Msg::VelAtSymbols
        })
        .with("config", configuration(p))
        .with("rows", rows_named.join(", ")),
    ));
    let live_matrix: Vec<Vec<String>> = live
        .iter()
        .map(|&k| (0..n).map(|c| shown(at.get(k, c))).collect())
        .collect();
    blocks.push(Block::Math(format!(
        "J_{{({})}} = {}",
        live.iter().map(|&k| ROWS[k]).collect::<Vec<_>>().join(", "),
        bmatrix(&live_matrix)
    )));
    let at_row = |k: usize| -> Vec<Expr> { (0..n).map(|c| at.get(k, c).clone()).collect() };

    if let (Some(q), Some(v)) = (&r.rates_in, &r.twist) {
        blocks.push(Block::Text(
            Words::new(Msg::VelTwist).with("q", inline(q)),
        ));
        let lines: Vec<String> = live
            .iter()
            .map(|&k| format!("{} &= {}", ROWS[k], line(&at_row(k), q, &v[k])))
            .collect();
        blocks.push(Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )));
        blocks.push(Block::Math(format!("\\dot x = J \\dot q = {}", column(v))));
    }
    if let (Some(x), Some(rt)) = (&r.twist_in, &r.rates) {
        let names: Vec<String> = rt.rows.iter().map(|&k| format!("${}$", ROWS[k])).collect();
        let xr: Vec<Expr> = rt.rows.iter().map(|&k| x[k].clone()).collect();
        blocks.push(Block::Text(
            Words::new(if rt.redundant {
                Msg::VelRatesRedundant
            } else {
                Msg::VelRatesSquare
            })
            .with("x", inline(x))
            .with("rows", names.join(", "))
            .with("n", n.to_string()),
        ));
        let b: Vec<Vec<String>> = rt
            .rows
            .iter()
            .map(|&k| (0..n).map(|c| shown(at.get(k, c))).collect())
            .collect();
        let inv = |m: &Matrix<Expr>| bmatrix(&m.map(shown).to_rows());
        if rt.redundant {
            blocks.push(Block::Math(format!(
                "B = {}, \\quad B B^T = {}, \\quad \\det (B B^T) = {}",
                bmatrix(&b),
                inv(&rt.inverted),
                shown(&rt.det)
            )));
        } else {
            blocks.push(Block::Math(format!(
                "B = {}, \\quad \\det B = {}",
                bmatrix(&b),
                shown(&rt.det)
            )));
        }
        let what = if rt.redundant {
            "B^T \\operatorname{adj}(B B^T)\\, \\dot x"
        } else {
            "\\operatorname{adj}(B)\\, \\dot x"
        };
        if rt.numbers {
            blocks.push(Block::Math(format!(
                "{what} = {}, \\qquad \\dot q = \\frac{{1}}{{{}}} {} = {}",
                column(&rt.adj_x),
                shown(&rt.det),
                column(&rt.adj_x),
                column(&rt.values)
            )));
            blocks.push(Block::Text(Words::new(Msg::VelPutBack)));
            let lines: Vec<String> = rt
                .rows
                .iter()
                .zip(&xr)
                .map(|(&k, want)| format!("{} &= {}", ROWS[k], line(&at_row(k), &rt.values, want)))
                .collect();
            blocks.push(Block::Math(format!(
                "\\begin{{aligned}} {} \\end{{aligned}}",
                lines.join(" \\\\ ")
            )));
            if !rt.follows.is_empty() {
                blocks.push(Block::Text(Words::new(Msg::VelFollows)));
                let lines: Vec<String> = rt
                    .follows
                    .iter()
                    .map(|(k, want)| format!("{} &= {}", ROWS[*k], line(&at_row(*k), &rt.values, want)))
                    .collect();
                blocks.push(Block::Math(format!(
                    "\\begin{{aligned}} {} \\end{{aligned}}",
                    lines.join(" \\\\ ")
                )));
            }
        } else {
            blocks.push(Block::Text(Words::new(Msg::VelRatesSymbols)));
            blocks.push(Block::Math(format!(
                "{what} = {}, \\qquad \\dot q = \\frac{{1}}{{{}}} {}",
                column(&rt.adj_x),
                shown(&rt.det),
                column(&rt.adj_x),
            )));
        }
    }
    if let (Some(f), Some(tau)) = (&r.wrench_in, &r.torques) {
        blocks.push(Block::Text(
            Words::new(Msg::VelTorques).with("f", inline(f)),
        ));
        let fl: Vec<Expr> = live.iter().map(|&k| f[k].clone()).collect();
        let lines: Vec<String> = (0..n)
            .map(|c| {
                let col: Vec<Expr> = live.iter().map(|&k| at.get(k, c).clone()).collect();
                format!("\\tau_{{{}}} &= {}", c + 1, line(&col, &fl, &tau[c]))
            })
            .collect();
        let _ = WRENCH;
        blocks.push(Block::Math(format!(
            "\\begin{{aligned}} {} \\end{{aligned}}",
            lines.join(" \\\\ ")
        )));
        blocks.push(Block::Math(format!("\\tau = J^T \\mathcal{{F}} = {}", column(tau))));
        if let Some(w) = &r.power {
            blocks.push(Block::Text(Words::new(Msg::VelVirtualWork)));
            let twist = r.twist.as_deref().unwrap_or_default();
            let q = r.rates_in.as_deref().unwrap_or_default();
            blocks.push(Block::Math(format!(
                "\\begin{{aligned}} \\tau \\cdot \\dot q &= {} \\\\ \\mathcal{{F}} \\cdot \\dot x &= {} \\end{{aligned}}",
                line(tau, q, w),
                line(f, twist, w)
            )));
        }
    }
    steps.push(Step {
        heading: Words::new(Msg::VelHeading),
        blocks,
    });
    if r.exact > 0 {
        verification.push(Block::Text(
            Words::new(Msg::VelVerifiedExact).with("n", r.exact.to_string()),
        ));
        verification.push(Block::Text(
            Words::new(Msg::VelVerifiedNumeric)
                .count("samples", r.samples)
                .with(
                    "tolerance",
                    crate::verify::tolerance_tex(crate::verify::FD_TOLERANCE),
                ),
        ));
    }
    if let Some(e) = &r.ellipses {
        let mut blocks = vec![Block::Text(Words::new(Msg::EllIntro))];
        blocks.push(Block::Math(format!(
            "A = J_v J_v^T = {}, \\qquad \\det A = {}",
            bmatrix(&e.a.map(shown).to_rows()),
            shown(&e.det)
        )));
        blocks.push(Block::Math(format!(
            "w = \\sqrt{{\\det A}} = \\sqrt{{{}}} \\approx {}",
            shown(&e.det),
            approx(e.e.manipulability())
        )));
        blocks.push(Block::Text(Words::new(Msg::EllEigen)));
        let rows: Vec<Vec<Cell>> = (0..2)
            .map(|k| {
                let v = e.e.vectors[k];
                vec![
                    Cell::Math(format!("\\lambda_{} \\approx {}", k + 1, approx(e.e.values[k]))),
                    Cell::Math(format!(
                        "({}, {}) \\enspace ({}^\\circ)",
                        approx(v[0]),
                        approx(v[1]),
                        crate::kinds::hand::rounded(v[1].atan2(v[0]).to_degrees(), 2)
                    )),
                    Cell::Math(approx(e.e.velocity_axes()[k])),
                    Cell::Math(approx(e.e.force_axes()[k])),
                ]
            })
            .collect();
        blocks.push(Block::Table {
            head: vec![
                Cell::Words(Words::new(Msg::EllColEigenvalue)),
                Cell::Words(Words::new(Msg::EllColDirection)),
                Cell::Words(Words::new(Msg::EllColVelocity)),
                Cell::Words(Words::new(Msg::EllColForce)),
            ],
            rows,
        });
        blocks.push(Block::Figure {
            name: "ellipses".into(),
            figure: figure(e),
            alt: Words::new(Msg::EllFigureAlt).with("config", plain_configuration(p)),
        });
        steps.push(Step {
            heading: Words::new(Msg::EllHeading),
            blocks,
        });
        verification.push(Block::Text(Words::new(Msg::EllVerified).with(
            "tolerance",
            crate::verify::tolerance_tex(crate::verify::FD_TOLERANCE),
        )));
    } else if p.motion.configured
        && r.rates_in.is_none()
        && r.twist_in.is_none()
        && r.wrench_in.is_none()
        && crate::kinds::jacobian::velocity::is_planar(j)
        && numbers
    {
        steps.push(Step {
            heading: Words::new(Msg::EllHeading),
            blocks: vec![Block::Text(Words::new(Msg::EllSingular))],
        });
    }
    (steps, verification)
}

/// The arm from above with its two ellipses at the tool, and their common axes.
fn figure(e: &crate::kinds::jacobian::velocity::EllipseResult) -> Figure {
    let say = |m: Msg| Words::new(m).say(Lang::En);
    let tool = *e.points.last().unwrap_or(&(0.0, 0.0));
    let (v, f) = (e.e.velocity_axes(), e.e.force_axes());
    let mut series = vec![
        Series {
            points: e.points.clone(),
            colour: 3,
            dashed: false,
            dots: true,
            label: Some(say(Msg::EllKeyArm)),
        },
        Series {
            points: e.e.outline(v, tool, 96),
            colour: 0,
            dashed: false,
            dots: false,
            label: Some(say(Msg::EllKeyVelocity)),
        },
        Series {
            points: e.e.outline(f, tool, 96),
            colour: 1,
            dashed: true,
            dots: false,
            label: Some(say(Msg::EllKeyForce)),
        },
    ];
    for k in 0..2 {
        let r = v[k].max(f[k]);
        let u = e.e.vectors[k];
        series.push(Series {
            points: vec![
                (tool.0 - r * u[0], tool.1 - r * u[1]),
                (tool.0 + r * u[0], tool.1 + r * u[1]),
            ],
            colour: 2,
            dashed: true,
            dots: false,
            label: None,
        });
    }
    Figure::Chart(Chart {
        title: String::new(),
        panels: vec![Panel {
            x_label: "x".into(),
            y_label: "y".into(),
            series,
            marks: Vec::new(),
            equal: true,
        }],
    })
}
