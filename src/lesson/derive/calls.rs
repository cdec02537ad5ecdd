//! The constructors a statement calls (rotations, translations, DH links, 2D maps), exactly:
//! their arguments read and checked.

use super::*;

pub(super) fn axis_of(name: &str) -> Option<Axis> {
    match name {
        "Rx" => Some(Axis::X),
        "Ry" => Some(Axis::Y),
        "Rz" => Some(Axis::Z),
        _ => None,
    }
}

/// Whether the names of a call's arguments are those of its parameters, in order or by name:
/// the arguments in the parameters' order.
pub(super) fn arguments<'x>(
    src: &Source,
    call: &Ast,
    name: &str,
    args: &'x [Arg],
    params: &[&str],
) -> Result<Vec<&'x Ast>, Diagnostic> {
    let usage = crate::lesson::syntax::CONSTRUCTORS
        .iter()
        .find(|(c, _)| *c == name)
        .map_or(name, |(_, u)| *u);
    if args.len() != params.len() {
        return Err(src
            .error(
                call.span.clone(),
                format!(
                    "`{name}` takes {} argument{}, but {} {} given",
                    params.len(),
                    if params.len() == 1 { "" } else { "s" },
                    args.len(),
                    if args.len() == 1 { "is" } else { "are" }
                ),
            )
            .expected(usage.to_string()));
    }
    let mut out: Vec<Option<&Ast>> = vec![None; params.len()];
    for (i, a) in args.iter().enumerate() {
        let k = match &a.name {
            None => i,
            Some((n, span)) => match params.iter().position(|p| p == n) {
                Some(k) => k,
                None => {
                    return Err(src
                        .error(span.clone(), format!("`{name}` has no argument `{n}`"))
                        .expected(usage.to_string())
                        .maybe_hint(
                            crate::problem::diag::nearest(n, params)
                                .map(|p| format!("did you mean `{p}`?")),
                        ));
                }
            },
        };
        if out[k].is_some() {
            let at = a
                .name
                .as_ref()
                .map_or(a.value.span.clone(), |n| n.1.clone());
            return Err(src
                .error(at, format!("the argument `{}` is given twice", params[k]))
                .expected(usage.to_string()));
        }
        out[k] = Some(&a.value);
    }
    Ok(out
        .into_iter()
        .map(|a| a.expect("every argument given"))
        .collect())
}

/// Which mirror a `Reflect2` names.
pub(super) fn mirror(
    src: &Source,
    call: &Ast,
    args: &[Arg],
) -> Result<(Mirror, &'static str), Diagnostic> {
    let bad = || {
        src.error(
            call.span.clone(),
            "`Reflect2` reflects in x, y, origin, y = x or y = -x",
        )
        .expected("Reflect2(x), Reflect2(y), Reflect2(origin), Reflect2(y = x) or Reflect2(y = -x)")
    };
    let [arg] = args else { return Err(bad()) };
    let name = |a: &Ast| match &a.node {
        Node::Name(n) => Some(n.clone()),
        _ => None,
    };
    match (&arg.name, &arg.value.node) {
        (None, Node::Name(n)) if n == "x" => Ok((Mirror::XAxis, "x")),
        (None, Node::Name(n)) if n == "y" => Ok((Mirror::YAxis, "y")),
        (None, Node::Name(n)) if n == "origin" => Ok((Mirror::Origin, "origin")),
        (Some((y, _)), _) if y == "y" => match &arg.value.node {
            Node::Name(x) if x == "x" => Ok((Mirror::YEqualsX, "y=x")),
            Node::Neg(inner) if name(inner).as_deref() == Some("x") => {
                Ok((Mirror::YEqualsMinusX, "y=-x"))
            }
            _ => Err(bad()),
        },
        _ => Err(bad()),
    }
}

impl Deriver<'_> {
    pub(super) fn call(&mut self, a: &Ast, name: &str, args: &[Arg]) -> Result<Value, Diagnostic> {
        let src = self.src;
        let span = &a.span;
        let matrix = |m: Matrix<Expr>| Value::of_shown(m, false, span, src);
        if let Some(axis) = axis_of(name) {
            let [t] = arguments(src, a, name, args, &["t"])?[..] else {
                unreachable!()
            };
            let f = self.angle(t)?;
            return matrix(principal(axis, &f));
        }
        match name {
            "Trans" => {
                let v = arguments(src, a, name, args, &["x", "y", "z"])?;
                let (x, y, z) = (
                    self.scalar_expr(v[0])?,
                    self.scalar_expr(v[1])?,
                    self.scalar_expr(v[2])?,
                );
                matrix(trans3(x, y, z))
            }
            "Tx" | "Ty" | "Tz" => {
                let [d] = arguments(src, a, name, args, &["a"])?[..] else {
                    unreachable!()
                };
                let d = self.scalar_expr(d)?;
                let m = match name {
                    "Tx" => trans3(d, zero(), zero()),
                    "Ty" => trans3(zero(), d, zero()),
                    _ => trans3(zero(), zero(), d),
                };
                matrix(m)
            }
            "dh" | "mdh" => {
                let v = arguments(src, a, name, args, &["a", "alpha", "d", "theta"])?;
                let len = self.scalar_expr(v[0])?;
                let alpha = self.angle(v[1])?;
                let d = self.scalar_expr(v[2])?;
                let theta = self.angle(v[3])?;
                let link = Link::new(Joint::Fixed, len, alpha, d, theta)
                    .map_err(|e| src.error(span.clone(), e.message.clone()))?;
                let convention = if name == "dh" {
                    Convention::Standard
                } else {
                    Convention::Modified
                };
                matrix(link.matrix(convention))
            }
            "H" => {
                if args.is_empty() || args.len() > 2 || args.iter().any(|x| x.name.is_some()) {
                    return Err(src
                        .error(
                            span.clone(),
                            format!("`H` takes 1 or 2 arguments, but {} are given", args.len()),
                        )
                        .expected("H(R) or H(R, [x; y; z])"));
                }
                let r = self.exact(&args[0].value)?;
                let (n, c) = r.shape();
                if r.scalar || n != c {
                    return Err(src
                        .error(
                            args[0].value.span.clone(),
                            format!("`H` lifts a square matrix, but this is {}", r.describe()),
                        )
                        .expected("a rotation such as Rz(theta)"));
                }
                let d = match args.get(1) {
                    None => None,
                    Some(x) => {
                        let d = self.exact(&x.value)?;
                        if d.shape() != (n, 1) || d.scalar {
                            return Err(src
                                .error(
                                    x.value.span.clone(),
                                    format!(
                                        "the translation of `H` is a column of {n}, but this is {}",
                                        d.describe()
                                    ),
                                )
                                .expected(format!("a column [x; y; z] of {n} entries")));
                        }
                        Some(d)
                    }
                };
                matrix(homogeneous(&r.shown(), d.map(|d| d.shown()).as_ref()))
            }
            "Rot2" => {
                let [t] = arguments(src, a, name, args, &["t"])?[..] else {
                    unreachable!()
                };
                let f = self.angle(t)?;
                let op = Op::Rotate {
                    turn: Turn::Angle(f),
                    sense: Sense::Anticlockwise,
                    about: None,
                };
                matrix(op.stages().remove(0).matrix)
            }
            "Trans2" => {
                let v = arguments(src, a, name, args, &["tx", "ty"])?;
                let (x, y) = (self.scalar_expr(v[0])?, self.scalar_expr(v[1])?);
                matrix(translation(&x, &y))
            }
            "Scale2" => {
                let v = arguments(src, a, name, args, &["sx", "sy"])?;
                let (sx, sy) = (self.scalar_expr(v[0])?, self.scalar_expr(v[1])?);
                let op = Op::Scale {
                    sx,
                    sy,
                    about: None,
                };
                matrix(op.stages().remove(0).matrix)
            }
            "ShearX2" | "ShearY2" => {
                let [k] = arguments(src, a, name, args, &["k"])?[..] else {
                    unreachable!()
                };
                let k = self.scalar_expr(k)?;
                let op = if name == "ShearX2" {
                    Op::Shear {
                        x: Some(k),
                        y: None,
                    }
                } else {
                    Op::Shear {
                        x: None,
                        y: Some(k),
                    }
                };
                matrix(op.stages().remove(0).matrix)
            }
            "Reflect2" => {
                let (m, _) = mirror(src, a, args)?;
                matrix(Op::Reflect(m).stages().remove(0).matrix)
            }
            "inv" | "det" => {
                let [x] = arguments(src, a, name, args, &["A"])?[..] else {
                    unreachable!()
                };
                let v = self.exact(x)?;
                if name == "inv" {
                    if v.scalar {
                        return self.divide(
                            Value::of_exact(Matrix::from_rows(vec![vec![Poly::int(1)]]), true),
                            v,
                            x,
                        );
                    }
                    self.inverse(v, x)
                } else {
                    self.square(&v, x, "the determinant")?;
                    let d = self.det(&v.exact, span)?;
                    let d = self.guard(Matrix::from_rows(vec![vec![d]]), span)?;
                    Ok(Value::of_exact(d, true))
                }
            }
            "sin" | "cos" | "sqrt" => Err(src
                .error(
                    a.span.clone(),
                    format!("`{name}()` takes an expression of the scalar syntax"),
                )
                .expected(if name == "sqrt" {
                    "a number, as sqrt(3)"
                } else {
                    "an angle, as cos(theta1) or sin(30deg)"
                })
                .hint("a `let` name or a matrix cannot stand inside it")),
            _ => unreachable!("the parser knows the constructors"),
        }
    }
}
