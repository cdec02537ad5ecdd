//! The converted problem written as TOML: its frames, links and inertial data, each entry in
//! the file's own spelling where its value is unchanged.

use super::raw::{FrameText, RawFrame, RawLink, word};
use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::kinematics::dh::Convention;
use crate::print::sympy::sympy;

/// The absorbed screw along x, as text in the problem syntax (`Tx(a6)·Rx(90deg)`) and in
/// LaTeX for the statement, its identity factor left out: Rx(α)·Tx(a) at the base
/// (`base_side`), Tx(a)·Rx(α) at the tool.
pub(super) fn pair(
    a: &Expr,
    alpha: &AngleForm,
    a_text: &str,
    alpha_text: &str,
    base_side: bool,
) -> (String, String) {
    use crate::print::latex::{Legend, Notation, angle, latex};
    let mut text = Vec::new();
    let mut tex = Vec::new();
    if !a.is_zero() {
        text.push(format!("Tx({a_text})"));
        tex.push(format!(
            "T_x({})",
            latex(a, Notation::Compact, &Legend::default())
        ));
    }
    if *alpha != AngleForm::zero() {
        text.push(format!("Rx({alpha_text})"));
        tex.push(format!("R_x({})", angle(alpha)));
    }
    if base_side {
        text.reverse();
        tex.reverse();
    }
    (text.join("·"), tex.join("\\thinspace "))
}

pub(super) fn frame_text(f: &RawFrame) -> FrameText {
    match &f.matrix {
        Some(m) => FrameText::Matrix(m.clone()),
        None => {
            let three = |v: &Option<Vec<String>>| -> [String; 3] {
                match v {
                    Some(v) => [v[0].clone(), v[1].clone(), v[2].clone()],
                    None => ["0".into(), "0".into(), "0".into()],
                }
            };
            FrameText::XyzRpy(three(&f.xyz), three(&f.rpy))
        }
    }
}

/// The text of an expression: one of the given texts if it is the same value, else its SymPy
/// form (which the problem syntax reads).
pub(super) fn text_of(p: &Poly, candidates: &[&str]) -> String {
    for c in candidates {
        if let Ok(v) = crate::algebra::lower::value(c)
            && v.expand().ok().as_ref() == Some(p)
        {
            return (*c).to_string();
        }
    }
    // A number with a short exact decimal is written as that decimal (0.068, not 17/250).
    if let Some(q) = p.as_constant().and_then(|n| n.as_rational())
        && let Some(d) = crate::print::numbers::exact_decimal(&q, 12)
    {
        return d;
    }
    sympy(&crate::algebra::compact::compact(p))
}

pub(super) fn angle_text(f: &AngleForm, candidates: &[&str]) -> String {
    for c in candidates {
        if crate::algebra::lower::angle(c).ok().as_ref() == Some(f) {
            return (*c).to_string();
        }
    }
    f.sympy()
}

/// The rows of a frame's matrix as text, compacted.
pub(super) fn matrix_text(m: &Matrix<Poly>) -> Vec<Vec<String>> {
    m.compact()
        .to_rows()
        .iter()
        .map(|r| r.iter().map(sympy).collect())
        .collect()
}

pub(super) fn quoted(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

pub(super) fn list(v: &[String]) -> String {
    let items: Vec<String> = v.iter().map(|s| quoted(s)).collect();
    format!("[{}]", items.join(", "))
}

pub(super) fn frame_toml(out: &mut String, table: &str, f: &FrameText) {
    out.push_str(&format!("\n[{table}]\n"));
    match f {
        FrameText::XyzRpy(xyz, rpy) => {
            // A key that is all zeros is left out, unless both are (a table needs a key).
            let zero = |v: &[String; 3]| v.iter().all(|e| e == "0");
            if !zero(xyz) || zero(rpy) {
                out.push_str(&format!("xyz = {}\n", list(xyz)));
            }
            if !zero(rpy) {
                out.push_str(&format!("rpy = {}\n", list(rpy)));
            }
        }
        FrameText::Matrix(rows) => {
            let rows: Vec<String> = rows.iter().map(|r| format!("  {}", list(r))).collect();
            out.push_str(&format!("matrix = [\n{},\n]\n", rows.join(",\n")));
        }
    }
}

#[allow(clippy::too_many_arguments)]
pub(super) fn write_toml(
    title: &str,
    kind: &str,
    statement: &str,
    name: Option<&str>,
    to: Convention,
    base: Option<&FrameText>,
    tool: Option<&FrameText>,
    links: &[RawLink],
    gravity: Option<&[String]>,
) -> String {
    let mut out = String::new();
    out.push_str(&format!("title = {}\n", quoted(title)));
    out.push_str(&format!("kind = {}\n", quoted(kind)));
    out.push_str(&format!("statement = {}\n", quoted(statement)));
    out.push_str("\n[robot]\n");
    if let Some(n) = name {
        out.push_str(&format!("name = {}\n", quoted(n)));
    }
    out.push_str(&format!("convention = {}\n", quoted(word(to))));
    if let Some(b) = base {
        frame_toml(&mut out, "robot.base", b);
    }
    if let Some(t) = tool {
        frame_toml(&mut out, "robot.tool", t);
    }
    for l in links {
        out.push_str("\n[[robot.links]]\n");
        for (k, v) in [
            ("joint", &l.joint),
            ("a", &l.a),
            ("alpha", &l.alpha),
            ("d", &l.d),
            ("theta", &l.theta),
        ] {
            out.push_str(&format!("{k} = {}\n", quoted(v)));
        }
        if let Some(m) = &l.mass {
            out.push_str(&format!("mass = {}\n", quoted(m)));
        }
        if let Some(c) = &l.com {
            out.push_str(&format!("com = {}\n", list(c)));
        }
        if let Some(i) = &l.inertia {
            out.push_str(&format!("inertia = {i}\n"));
        }
    }
    if let Some(g) = gravity {
        out.push_str(&format!("\n[gravity]\nvector = {}\n", list(g)));
    }
    out
}

/// A link's centre of mass and inertia tensor written in the frame of the other convention:
/// `forward` (standard → modified) c' = Rx(α)·c + (a, 0, 0) and I' = Rx(α)·I·Rx(α)ᵀ, else
/// (modified → standard) c' = Rx(α)ᵀ·(c − (a, 0, 0)) and I' = Rx(α)ᵀ·I·Rx(α). Entries that keep
/// their value keep their text; the tensor is written as its diagonal when it stays diagonal.
pub(super) fn rebased(
    body: &crate::kinematics::dynamics::Body,
    a: &Expr,
    alpha: &AngleForm,
    forward: bool,
    raw: &RawLink,
) -> Result<(Vec<String>, toml::Value), String> {
    let (c, s) = (Expr::cos(alpha), Expr::sin(alpha));
    let rx = Matrix::from_rows(vec![
        vec![Expr::int(1), Expr::int(0), Expr::int(0)],
        vec![Expr::int(0), c.clone(), s.clone().negate()],
        vec![Expr::int(0), s, c],
    ])
    .expand()
    .map_err(|e| e.to_string())?;
    let rot = if forward { rx.clone() } else { rx.transpose() };
    let e = |x: &Expr| x.expand().map_err(|e| e.to_string());
    let shift = if forward { e(a)? } else { e(a)?.neg() };
    let com: Vec<Poly> = body.com.iter().map(e).collect::<Result<_, _>>()?;
    let moved: Vec<Poly> = if forward {
        com.clone()
    } else {
        vec![com[0].add(&shift), com[1].clone(), com[2].clone()]
    };
    let v = Matrix::from_fn(3, 1, |i, _| moved[i].clone());
    let mut turned = rot.mul(&v).map_err(|e| e.to_string())?;
    if forward {
        turned = Matrix::from_fn(3, 1, |i, _| {
            if i == 0 {
                turned.get(0, 0).add(&shift)
            } else {
                turned.get(i, 0).clone()
            }
        });
    }
    let raw_com = raw.com.clone().unwrap_or_default();
    let cands: Vec<&str> = raw_com.iter().map(String::as_str).collect();
    let com_text: Vec<String> = (0..3)
        .map(|i| match raw_com.get(i) {
            Some(t) if turned.get(i, 0) == &com[i] => t.clone(),
            _ => text_of(turned.get(i, 0), &cands),
        })
        .collect();
    let inertia = body.inertia_matrix().expand().map_err(|e| e.to_string())?;
    let turned_i = rot
        .mul(&inertia)
        .and_then(|m| m.mul(&rot.transpose()))
        .map_err(|e| e.to_string())?;
    // The file's own spellings of the tensor's entries.
    fn strings(v: &toml::Value, out: &mut Vec<String>) {
        match v {
            toml::Value::String(s) => out.push(s.clone()),
            toml::Value::Array(xs) => xs.iter().for_each(|x| strings(x, out)),
            _ => {}
        }
    }
    let mut texts = Vec::new();
    if let Some(v) = &raw.inertia {
        strings(v, &mut texts);
    }
    let cands: Vec<&str> = texts.iter().map(String::as_str).collect();
    let cell = |i: usize, j: usize| toml::Value::String(text_of(turned_i.get(i, j), &cands));
    let diagonal = (0..3).all(|i| (0..3).all(|j| i == j || turned_i.get(i, j).is_zero()));
    let value = if diagonal {
        toml::Value::Array((0..3).map(|i| cell(i, i)).collect())
    } else {
        toml::Value::Array(
            (0..3)
                .map(|i| toml::Value::Array((0..3).map(|j| cell(i, j)).collect()))
                .collect(),
        )
    };
    Ok((com_text, value))
}
