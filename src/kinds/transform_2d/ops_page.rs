//! How each 2D operation is named and explained on a page: its matrix's name (T, R, S, Sh, M),
//! the heading of its step and the rule the notes give for it.

use crate::algebra::expr::Expr;
use crate::kinematics::transform2d::{Mirror, Op, Sense, Turn, column};
use crate::print::latex::Legend;
use crate::solution::Block;
use crate::solution::present::{point, tex};
use crate::solution::words::{Msg, Words};

/// The expressions an operation is made of.
pub(crate) fn op_exprs(op: &Op) -> Vec<Expr> {
    let mut v = Vec::new();
    match op {
        Op::Translate { dx, dy } => v.extend([dx.clone(), dy.clone()]),
        Op::Rotate { turn, about, .. } => {
            match turn {
                Turn::Angle(f) => v.extend([Expr::cos(f), Expr::sin(f)]),
                Turn::CosSin { cos, sin } => v.extend([cos.clone(), sin.clone()]),
            }
            v.extend(about.iter().flatten().cloned());
        }
        Op::Scale { sx, sy, about } => {
            v.extend([sx.clone(), sy.clone()]);
            v.extend(about.iter().flatten().cloned());
        }
        Op::Shear { x, y } => v.extend(x.iter().chain(y).cloned()),
        Op::Reflect(Mirror::Line { a, b, c }) => v.extend([a.clone(), b.clone(), c.clone()]),
        Op::Reflect(_) => {}
    }
    v
}

/// The angle of a rotation in LaTeX, with its sense: `90^{\circ}`, `-\theta`.
pub(crate) fn angle_tex(turn: &Turn, sense: Sense) -> String {
    let a = match turn {
        Turn::Angle(f) => crate::print::latex::angle(f),
        Turn::CosSin { .. } => "\\theta".into(),
    };
    match sense {
        Sense::Anticlockwise => a,
        Sense::Clockwise if a.contains(['+', '-']) => format!("-\\left({a}\\right)"),
        Sense::Clockwise => format!("-{a}"),
    }
}

/// The name of an operation's main matrix: T(…), R(…), S(…), Sh(…), M_….
pub(crate) fn main_name(op: &Op, lg: &Legend) -> String {
    let t = |e: &Expr| tex(e, lg);
    match op {
        Op::Translate { dx, dy } => format!("T({}, {})", t(dx), t(dy)),
        Op::Rotate { turn, sense, .. } => format!("R\\left({}\\right)", angle_tex(turn, *sense)),
        Op::Scale { sx, sy, .. } => format!("S({}, {})", t(sx), t(sy)),
        Op::Shear {
            x: Some(a),
            y: None,
        } => format!("\\mathit{{Sh}}_{{x}}({})", t(a)),
        Op::Shear {
            x: None,
            y: Some(b),
        } => format!("\\mathit{{Sh}}_{{y}}({})", t(b)),
        Op::Shear { x, y } => format!(
            "\\mathit{{Sh}}({}, {})",
            x.as_ref().map_or("0".into(), t),
            y.as_ref().map_or("0".into(), t)
        ),
        Op::Reflect(m) => match m {
            Mirror::XAxis => "M_{x}".into(),
            Mirror::YAxis => "M_{y}".into(),
            Mirror::Origin => "M_{O}".into(),
            Mirror::YEqualsX => "M_{y=x}".into(),
            Mirror::YEqualsMinusX => "M_{y=-x}".into(),
            Mirror::Line { .. } => "M_{L}".into(),
        },
    }
}

/// The heading of an operation's step.
pub(crate) fn heading(k: usize, op: &Op, lg: &Legend) -> Words {
    let t = |e: &Expr| tex(e, lg);
    let about = |p: &Option<[Expr; 2]>| match p {
        Some(p) => point(p, lg),
        None => "(0, 0)".into(),
    };
    let w = match op {
        Op::Translate { dx, dy } => {
            Words::new(Msg::T2OpTranslate).with("d", format!("({}, {})", t(dx), t(dy)))
        }
        Op::Rotate {
            turn,
            sense,
            about: p,
        } => {
            let angle = match turn {
                Turn::Angle(f) => crate::print::latex::angle(f),
                Turn::CosSin { .. } => "\\theta".into(),
            };
            let msg = match sense {
                Sense::Anticlockwise => Msg::T2OpRotateAnticlockwise,
                Sense::Clockwise => Msg::T2OpRotateClockwise,
            };
            Words::new(msg).with("angle", angle).with("about", about(p))
        }
        Op::Scale { sx, sy, about: p } => Words::new(Msg::T2OpScale)
            .with("sx", t(sx))
            .with("sy", t(sy))
            .with("about", about(p)),
        Op::Shear {
            x: Some(a),
            y: None,
        } => Words::new(Msg::T2OpShearX).with("a", t(a)),
        Op::Shear {
            x: None,
            y: Some(b),
        } => Words::new(Msg::T2OpShearY).with("b", t(b)),
        Op::Shear { x, y } => Words::new(Msg::T2OpShearBoth)
            .with("a", x.as_ref().map_or("0".into(), t))
            .with("b", y.as_ref().map_or("0".into(), t)),
        Op::Reflect(m) => match m {
            Mirror::XAxis => Words::new(Msg::T2OpReflectXAxis),
            Mirror::YAxis => Words::new(Msg::T2OpReflectYAxis),
            Mirror::Origin => Words::new(Msg::T2OpReflectOrigin),
            Mirror::YEqualsX => Words::new(Msg::T2OpReflectYEqualsX),
            Mirror::YEqualsMinusX => Words::new(Msg::T2OpReflectYEqualsMinusX),
            Mirror::Line { a, b, c } => {
                let x = Expr::param("x");
                let y = Expr::param("y");
                let line = Expr::add(vec![
                    Expr::mul(vec![a.clone(), x]),
                    Expr::mul(vec![b.clone(), y]),
                    c.clone(),
                ]);
                let line = line.expand().map(|p| crate::algebra::compact::compact(&p)).unwrap_or(line);
                Words::new(Msg::T2OpReflectLine).with("line", tex(&line, lg))
            }
        },
    };
    w.with("k", k.to_string())
}

/// The rule of an operation, as the notes state it.
pub(crate) fn rule(op: &Op, lg: &Legend) -> Vec<Block> {
    let mut out = Vec::new();
    match op {
        Op::Translate { .. } => out.push(Block::Text(Words::new(Msg::T2RuleTranslate))),
        Op::Rotate { turn, .. } => {
            out.push(Block::Text(Words::new(Msg::T2RuleRotate)));
            if let Turn::CosSin { cos, sin } = turn {
                out.push(Block::Text(
                    Words::new(Msg::T2RuleCosSin)
                        .with("c", tex(cos, lg))
                        .with("s", tex(sin, lg)),
                ));
            }
        }
        Op::Scale { .. } => out.push(Block::Text(Words::new(Msg::T2RuleScale))),
        Op::Shear { .. } => out.push(Block::Text(Words::new(Msg::T2RuleShear))),
        Op::Reflect(Mirror::Line { .. }) => {
            out.push(Block::Text(Words::new(Msg::T2RuleLine)));
            out.push(Block::Math(
                "M_L = \\frac{1}{a^2 + b^2}\\begin{bmatrix}\nb^2 - a^2 & -2ab & -2ac \\\\\n-2ab & a^2 - b^2 & -2bc \\\\\n0 & 0 & a^2 + b^2\n\\end{bmatrix}".into(),
            ));
        }
        Op::Reflect(_) => {}
    }
    if let Op::Reflect(_) = op {
        // The mapping (x, y) ↦ (x', y'), computed from the matrix.
        let xy = [Expr::param("x"), Expr::param("y")];
        if let (Ok(col), Ok(h)) = (column(&xy), op.canonical())
            && let Ok(img) = h.mul(&col)
        {
            let img = img.compact();
            out.push(Block::Text(Words::new(Msg::T2RuleReflect).with(
                "map",
                point(&[img.get(0, 0).clone(), img.get(1, 0).clone()], lg),
            )));
        }
    }
    out
}
