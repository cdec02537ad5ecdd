//! The input of a transform-2d problem: the shape, the operations and the figure's values,
//! checked and loaded (the schema is in the kind's module).

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::kinematics::transform2d::{Mirror, Op, Turn};
use crate::problem::coords::{Entries, MAX_POINTS, MAX_STEPS, label, sample_values, vector};
use crate::problem::diag::{Diagnostic, Source};
use crate::kinds::transform_2d::ops_input::{OpRow, load_op};


type Coords = Spanned<Vec<Spanned<String>>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    inverse: Option<bool>,
    shape: Spanned<ShapeRow>,
    operations: Spanned<Vec<Spanned<OpRow>>>,
    figure: Option<FigureRow>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ShapeRow {
    points: Option<Spanned<Vec<Coords>>>,
    polygon: Option<Spanned<Vec<Coords>>>,
    labels: Option<Spanned<Vec<Spanned<String>>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FigureRow {
    pub(crate) values: Spanned<BTreeMap<String, Spanned<String>>>,
}

/// The shape: labelled points, joined into a polygon or not.
#[derive(Clone, Debug)]
pub(crate) struct Shape {
    pub(crate) polygon: bool,
    pub(crate) points: Vec<(String, [Expr; 2])>,
}

/// A loaded transform-2d problem.
#[derive(Clone, Debug)]
pub struct Transform2d {
    pub(crate) shape: Shape,
    pub(crate) ops: Vec<Op>,
    pub(crate) inverse: bool,
    /// Symbols that are angles (sampled as angles in checks).
    pub angles: Vec<Symbol>,
    /// Every symbol of the problem.
    pub symbols: Vec<Symbol>,
    /// Numbers for the symbols to draw the figure with (none needed for a numeric problem).
    pub(crate) figure_values: Option<Vec<(Symbol, f64)>>,
}

pub(crate) fn load(f: Input, src: &Source) -> Result<Transform2d, Diagnostic> {
    let shape = load_shape(src, &f.shape)?;
    let rows = f.operations.get_ref();
    if rows.is_empty() || rows.len() > MAX_STEPS {
        return Err(src
            .error(
                f.operations.span(),
                format!("the problem lists {} operations", rows.len()),
            )
            .field("operations")
            .expected(format!("1 to {MAX_STEPS} [[operations]] tables")));
    }
    let inverse = f.inverse.unwrap_or(false);
    let mut ops = Vec::with_capacity(rows.len());
    let mut angles: Vec<Symbol> = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let op = load_op(src, row, i, &mut angles)?;
        if inverse && let Err(e) = op.inverse() {
            let r = row.get_ref();
            let path = format!("operations[{}].{}", i + 1, e.field);
            let span = match e.field {
                "factors[1]" | "factors[2]" => r
                    .factors
                    .as_ref()
                    .and_then(|v| v.get_ref().get(if e.field == "factors[1]" { 0 } else { 1 }))
                    .map(|s| s.span())
                    .or_else(|| r.factor.as_ref().map(|s| s.span())),
                _ => r.x.as_ref().map(|s| s.span()),
            }
            .unwrap_or_else(|| row.span());
            return Err(src
                .error(span, e.message)
                .field(path)
                .expected(
                    "an operation that can be undone, since `inverse = true` asks for the inverse",
                )
                .maybe_hint(e.hint));
        }
        ops.push(op);
    }
    let mut symbols: Vec<Symbol> = Vec::new();
    for (_, p) in &shape.points {
        symbols.extend(p.iter().flat_map(Expr::symbols));
    }
    for op in &ops {
        let (all, trig) = op_symbols(op);
        symbols.extend(all);
        angles.extend(trig);
    }
    symbols.retain(|s| s.name() != "pi");
    symbols.sort();
    symbols.dedup();
    angles.retain(|s| s.name() != "pi");
    angles.sort();
    angles.dedup();
    let figure_values = match &f.figure {
        Some(fig) => Some(sample_values(
            src,
            &fig.values,
            &symbols,
            &angles,
            "figure.values",
        )?),
        None if symbols.is_empty() => Some(Vec::new()),
        None => None,
    };
    Ok(Transform2d {
        shape,
        ops,
        inverse,
        angles,
        symbols,
        figure_values,
    })
}

fn load_shape(src: &Source, shape: &Spanned<ShapeRow>) -> Result<Shape, Diagnostic> {
    let s = shape.get_ref();
    let (polygon, list, key) = match (&s.points, &s.polygon) {
        (Some(p), None) => (false, p, "shape.points"),
        (None, Some(p)) => (true, p, "shape.polygon"),
        (Some(_), Some(p)) => {
            return Err(src
                .error(p.span(), "the shape has both `points` and `polygon`")
                .field("shape")
                .expected("one of `points` (separate points) or `polygon` (joined in order)"));
        }
        (None, None) => {
            return Err(src
                .error(shape.span(), "the shape has no points")
                .field("shape")
                .expected("points = [[\"x\", \"y\"], …] or polygon = [[\"x\", \"y\"], …]"));
        }
    };
    let n = list.get_ref().len();
    let least = if polygon { 3 } else { 1 };
    if n < least || n > MAX_POINTS {
        return Err(src
            .error(list.span(), format!("the shape has {n} points"))
            .field(key)
            .expected(format!("{least} to {MAX_POINTS} points")));
    }
    let labels: Vec<String> = match &s.labels {
        Some(l) => {
            if l.get_ref().len() != n {
                return Err(src
                    .error(
                        l.span(),
                        format!("{} labels for {n} points", l.get_ref().len()),
                    )
                    .field("shape.labels")
                    .expected("one label a point"));
            }
            l.get_ref()
                .iter()
                .enumerate()
                .map(|(i, x)| label(src, x, &format!("shape.labels[{}]", i + 1), "point label"))
                .collect::<Result<_, _>>()?
        }
        None => default_labels(n, polygon),
    };
    let mut points = Vec::with_capacity(n);
    for (i, (p, l)) in list.get_ref().iter().zip(labels).enumerate() {
        points.push((
            l,
            vector::<2>(
                src,
                p,
                &format!("{key}[{}]", i + 1),
                Entries::coords("a point", "x, y"),
            )?,
        ));
    }
    Ok(Shape { polygon, points })
}

fn default_labels(n: usize, polygon: bool) -> Vec<String> {
    match (polygon, n) {
        (false, 1) => vec!["P".into()],
        (true, n) if n <= 26 => (0..n)
            .map(|i| ((b'A' + i as u8) as char).to_string())
            .collect(),
        _ => (1..=n).map(|i| format!("P{i}")).collect(),
    }
}

/// The symbols of an operation, and those of them inside a sine or cosine (angles).
fn op_symbols(op: &Op) -> (Vec<Symbol>, Vec<Symbol>) {
    let mut exprs: Vec<Expr> = Vec::new();
    match op {
        Op::Translate { dx, dy } => exprs.extend([dx.clone(), dy.clone()]),
        Op::Rotate { turn, about, .. } => {
            match turn {
                Turn::Angle(f) => exprs.push(Expr::cos(f)),
                Turn::CosSin { cos, sin } => exprs.extend([cos.clone(), sin.clone()]),
            }
            exprs.extend(about.iter().flatten().cloned());
        }
        Op::Scale { sx, sy, about } => {
            exprs.extend([sx.clone(), sy.clone()]);
            exprs.extend(about.iter().flatten().cloned());
        }
        Op::Shear { x, y } => exprs.extend(x.iter().chain(y).cloned()),
        Op::Reflect(Mirror::Line { a, b, c }) => exprs.extend([a.clone(), b.clone(), c.clone()]),
        Op::Reflect(_) => {}
    }
    let mut forms = Vec::new();
    for e in &exprs {
        e.angle_forms(&mut forms);
    }
    let angles = forms
        .iter()
        .flat_map(|f| f.terms().iter().map(|(s, _)| s.clone()))
        .collect();
    (exprs.iter().flat_map(Expr::symbols).collect(), angles)
}
