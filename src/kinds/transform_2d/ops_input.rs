//! The operations of a transform-2d problem: each `[[operations]]` table checked against the
//! keys its operation takes, with c² + s² = 1 for a rotation by cosine and sine and a² + b² ≠ 0
//! for a mirror line.

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::expr::Expr;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinematics::transform2d::{Mirror, Op, Sense, Turn, line_scale};
use crate::problem::coords::{Entries, missing, only, vector};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::{angle_field, nearest, value_field};

/// The operation names, as written in `op`.
pub(crate) const OPERATIONS: &[&str] = &["translate", "rotate", "scale", "shear", "reflect"];
/// The named mirrors, as written in `mirror`.
pub(crate) const MIRRORS: &[&str] = &["x-axis", "y-axis", "origin", "y = x", "y = -x"];

type Coords = Spanned<Vec<Spanned<String>>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct OpRow {
    pub(crate) op: Spanned<String>,
    pub(crate) by: Option<Coords>,
    pub(crate) angle: Option<Spanned<String>>,
    pub(crate) cos: Option<Spanned<String>>,
    pub(crate) sin: Option<Spanned<String>>,
    pub(crate) direction: Option<Spanned<String>>,
    pub(crate) about: Option<Coords>,
    pub(crate) factors: Option<Coords>,
    pub(crate) factor: Option<Spanned<String>>,
    pub(crate) x: Option<Spanned<String>>,
    pub(crate) y: Option<Spanned<String>>,
    pub(crate) mirror: Option<Spanned<String>>,
    pub(crate) line: Option<Coords>,
}

pub(crate) fn load_op(
    src: &Source,
    row: &Spanned<OpRow>,
    i: usize,
    angles: &mut Vec<Symbol>,
) -> Result<Op, Diagnostic> {
    let r = row.get_ref();
    let path = |k: &str| format!("operations[{}].{k}", i + 1);
    let keys = [
        ("by", r.by.as_ref().map(|x| x.span())),
        ("angle", r.angle.as_ref().map(|x| x.span())),
        ("cos", r.cos.as_ref().map(|x| x.span())),
        ("sin", r.sin.as_ref().map(|x| x.span())),
        ("direction", r.direction.as_ref().map(|x| x.span())),
        ("about", r.about.as_ref().map(|x| x.span())),
        ("factors", r.factors.as_ref().map(|x| x.span())),
        ("factor", r.factor.as_ref().map(|x| x.span())),
        ("x", r.x.as_ref().map(|x| x.span())),
        ("y", r.y.as_ref().map(|x| x.span())),
        ("mirror", r.mirror.as_ref().map(|x| x.span())),
        ("line", r.line.as_ref().map(|x| x.span())),
    ];
    let name = r.op.get_ref().as_str();
    let allowed: &[&str] = match name {
        "translate" => &["by"],
        "rotate" => &["angle", "cos", "sin", "direction", "about"],
        "scale" => &["factors", "factor", "about"],
        "shear" => &["x", "y"],
        "reflect" => &["mirror", "line"],
        other => {
            return Err(src
                .error(r.op.span(), format!("unknown operation `{other}`"))
                .field(path("op"))
                .expected(format!("one of: {}", OPERATIONS.join(", ")))
                .maybe_hint(nearest(other, OPERATIONS).map(|n| format!("did you mean `{n}`?"))));
        }
    };
    let what = format!("a {name} operation");
    only(
        src,
        &what,
        &allowed.join(", "),
        keys.into_iter().filter(|(k, _)| !allowed.contains(k)),
        &path,
    )?;
    let pivot = |src: &Source| -> Result<Option<[Expr; 2]>, Diagnostic> {
        r.about
            .as_ref()
            .map(|a| {
                vector::<2>(
                    src,
                    a,
                    &path("about"),
                    Entries::coords("a pivot point", "x, y"),
                )
            })
            .transpose()
    };
    Ok(match name {
        "translate" => {
            let by =
                r.by.as_ref()
                    .ok_or_else(|| missing(src, row.span(), &what, "by", path("by")))?;
            let [dx, dy] = vector::<2>(
                src,
                by,
                &path("by"),
                Entries::coords("a translation", "dx, dy"),
            )?;
            Op::Translate { dx, dy }
        }
        "rotate" => {
            let sense = match r.direction.as_ref().map(|d| (d, d.get_ref().as_str())) {
                None | Some((_, "anticlockwise" | "counterclockwise")) => Sense::Anticlockwise,
                Some((_, "clockwise")) => Sense::Clockwise,
                Some((d, other)) => {
                    return Err(src
                        .error(d.span(), format!("unknown direction `{other}`"))
                        .field(path("direction"))
                        .expected("\"anticlockwise\" or \"clockwise\""));
                }
            };
            let turn = match (&r.angle, &r.cos, &r.sin) {
                (Some(a), None, None) => {
                    let f = angle_field(src, a, &path("angle"))?;
                    angles.extend(f.terms().iter().map(|(s, _)| s.clone()));
                    Turn::Angle(f)
                }
                (None, Some(c), Some(s)) => {
                    let cos = value_field(src, c, &path("cos"))?;
                    let sin = value_field(src, s, &path("sin"))?;
                    check_unit(src, c, &cos, &sin, &path("cos"))?;
                    Turn::CosSin { cos, sin }
                }
                _ => {
                    return Err(src
                        .error(
                            row.span(),
                            "a rotation needs its angle, or its cosine and sine",
                        )
                        .field(path("angle"))
                        .expected("angle = \"90deg\", or both cos = \"0.8\" and sin = \"0.6\"")
                        .hint("give one of the two forms, not both"));
                }
            };
            Op::Rotate {
                turn,
                sense,
                about: pivot(src)?,
            }
        }
        "scale" => {
            let (sx, sy) = match (&r.factors, &r.factor) {
                (Some(v), None) => {
                    let [sx, sy] = vector::<2>(
                        src,
                        v,
                        &path("factors"),
                        Entries {
                            what: "a scaling",
                            one: "factor",
                            many: "factors",
                            names: "Sx, Sy",
                        },
                    )?;
                    (sx, sy)
                }
                (None, Some(k)) => {
                    let k = value_field(src, k, &path("factor"))?;
                    (k.clone(), k)
                }
                _ => {
                    return Err(src
                        .error(row.span(), "a scaling needs its factors")
                        .field(path("factors"))
                        .expected("factors = [\"Sx\", \"Sy\"], or factor = \"k\" for both")
                        .hint("give one of the two forms, not both"));
                }
            };
            Op::Scale {
                sx,
                sy,
                about: pivot(src)?,
            }
        }
        "shear" => {
            if r.x.is_none() && r.y.is_none() {
                return Err(missing(src, row.span(), &what, "x", path("x"))
                    .expected("x = \"a\" (x' = x + a·y), y = \"b\" (y' = y + b·x), or both"));
            }
            Op::Shear {
                x: r.x
                    .as_ref()
                    .map(|v| value_field(src, v, &path("x")))
                    .transpose()?,
                y: r.y
                    .as_ref()
                    .map(|v| value_field(src, v, &path("y")))
                    .transpose()?,
            }
        }
        _ => Op::Reflect(load_mirror(src, row, &path)?),
    })
}

fn load_mirror(
    src: &Source,
    row: &Spanned<OpRow>,
    path: &dyn Fn(&str) -> String,
) -> Result<Mirror, Diagnostic> {
    let r = row.get_ref();
    match (&r.mirror, &r.line) {
        (Some(m), None) => {
            let compact: String = m.get_ref().chars().filter(|c| !c.is_whitespace()).collect();
            Ok(match compact.as_str() {
                "x-axis" => Mirror::XAxis,
                "y-axis" => Mirror::YAxis,
                "origin" => Mirror::Origin,
                "y=x" => Mirror::YEqualsX,
                "y=-x" => Mirror::YEqualsMinusX,
                other => {
                    return Err(src
                        .error(m.span(), format!("unknown mirror `{other}`"))
                        .field(path("mirror"))
                        .expected(format!("one of: {}", MIRRORS.join(", ")))
                        .hint("for any other line a·x + b·y + c = 0 write line = [\"a\", \"b\", \"c\"]"));
                }
            })
        }
        (None, Some(l)) => {
            let [a, b, c] = vector::<3>(
                src,
                l,
                &path("line"),
                Entries {
                    what: "a line a·x + b·y + c = 0",
                    one: "coefficient",
                    many: "coefficients",
                    names: "a, b, c",
                },
            )
            .map_err(|d| d.expected("the coefficients [a, b, c] of the line a·x + b·y + c = 0"))?;
            let n = Expr::add(vec![
                Expr::Pow(Box::new(a.clone()), 2),
                Expr::Pow(Box::new(b.clone()), 2),
            ])
            .expand()
            .map_err(|_| {
                src.error(l.span(), "the line is too large to expand")
                    .field(path("line"))
                    .expected("coefficients small enough to square exactly")
            })?;
            if n.is_zero() {
                return Err(src
                    .error(
                        l.span(),
                        "0·x + 0·y + c = 0 is not a line: a and b are both zero",
                    )
                    .field(path("line"))
                    .expected("coefficients [a, b, c] with a or b non-zero")
                    .hint(
                        "the x-axis is [\"0\", \"1\", \"0\"], the y-axis [\"1\", \"0\", \"0\"]",
                    ));
            }
            if !matches!(line_scale(&a, &b), Ok(Some(_))) {
                return Err(src
                    .error(
                        l.span(),
                        "the reflection divides by a² + b², which is not a number here",
                    )
                    .field(path("line"))
                    .expected(
                        "a and b such that a² + b² is a number: numbers, or cos(φ) and sin(φ)",
                    )
                    .hint("c may be a symbol; a and b set the line's direction"));
            }
            Ok(Mirror::Line { a, b, c })
        }
        (Some(m), Some(_)) => Err(src
            .error(m.span(), "a reflection has `mirror` and `line`")
            .field(path("mirror"))
            .expected("one of `mirror` or `line`")),
        (None, None) => Err(src
            .error(row.span(), "a reflection needs its mirror")
            .field(path("mirror"))
            .expected(format!(
                "mirror = one of {}, or line = [\"a\", \"b\", \"c\"]",
                MIRRORS.join(", ")
            ))),
    }
}

/// cos and sin given as values must satisfy c² + s² = 1 exactly.
fn check_unit(
    src: &Source,
    at: &Spanned<String>,
    c: &Expr,
    s: &Expr,
    field: &str,
) -> Result<(), Diagnostic> {
    let sum = Expr::add(vec![
        Expr::Pow(Box::new(c.clone()), 2),
        Expr::Pow(Box::new(s.clone()), 2),
    ])
    .expand()
    .map_err(|_| {
        src.error(at.span(), "cos and sin are too large to expand")
            .field(field)
            .expected("a cosine and a sine small enough to square exactly")
    })?;
    if sum == Poly::int(1) {
        return Ok(());
    }
    let shown = match sum.as_constant() {
        Some(n) => format!(
            "cos² + sin² = {}",
            crate::print::sympy::sympy(&Expr::Num(n))
        ),
        None => "cos² + sin² is not identically 1".to_string(),
    };
    Err(src
        .error(
            at.span(),
            format!(
                "cos = {} and sin = {} are not the cosine and sine of one angle: {shown}",
                c_str(c),
                c_str(s)
            ),
        )
        .field(field)
        .expected("a cosine and a sine with cos² + sin² = 1, such as 0.8 and 0.6")
        .hint("or give the angle itself: angle = \"36.87deg\""))
}

fn c_str(e: &Expr) -> String {
    crate::print::sympy::sympy(e)
}
