//! Two-dimensional transformations in homogeneous coordinates: translation, rotation (about the
//! origin or a point, either sense), scaling, shear and reflections, each as its elementary
//! 3×3 matrices (a pivot is moved to the origin and back), its 2×2 matrix where it is linear,
//! and its inverse.

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::number::Number;
use crate::algebra::poly::{Poly, TooLarge};

/// The sense of a rotation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sense {
    /// Anticlockwise: a positive angle.
    Anticlockwise,
    /// Clockwise: a negative angle.
    Clockwise,
}

/// How much a rotation turns: an angle, or its cosine and sine (which satisfy c² + s² = 1).
#[derive(Clone, Debug)]
pub enum Turn {
    /// An angle, as the problem wrote it.
    Angle(AngleForm),
    /// The cosine and the sine of the angle.
    CosSin {
        /// The cosine, c.
        cos: Expr,
        /// The sine, s.
        sin: Expr,
    },
}

/// The mirror of a reflection.
// A problem holds a few operations; boxing the line's coefficients would only add noise.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum Mirror {
    /// The x axis: (x, y) → (x, −y).
    XAxis,
    /// The y axis: (x, y) → (−x, y).
    YAxis,
    /// The origin: (x, y) → (−x, −y).
    Origin,
    /// The line y = x: (x, y) → (y, x).
    YEqualsX,
    /// The line y = −x: (x, y) → (−y, −x).
    YEqualsMinusX,
    /// The line a·x + b·y + c = 0, where a² + b² is a non-zero number.
    Line {
        /// The coefficient a of x.
        a: Expr,
        /// The coefficient b of y.
        b: Expr,
        /// The constant c.
        c: Expr,
    },
}

/// One operation of a 2D transformation.
#[derive(Clone, Debug)]
pub enum Op {
    /// A translation by (dx, dy).
    Translate {
        /// The shift along x.
        dx: Expr,
        /// The shift along y.
        dy: Expr,
    },
    /// A rotation, about the origin or about a point.
    Rotate {
        /// How much it turns.
        turn: Turn,
        /// Which way it turns.
        sense: Sense,
        /// The point (x, y) it turns about; the origin when `None`.
        about: Option<[Expr; 2]>,
    },
    /// A scaling by (sx, sy), about the origin or about a point.
    Scale {
        /// The factor along x.
        sx: Expr,
        /// The factor along y.
        sy: Expr,
        /// The point (x, y) that stays fixed; the origin when `None`.
        about: Option<[Expr; 2]>,
    },
    /// x' = x + a·y (shear in x), y' = y + b·x (shear in y), or both.
    Shear {
        /// The factor a of the shear in x, if any.
        x: Option<Expr>,
        /// The factor b of the shear in y, if any.
        y: Option<Expr>,
    },
    /// A reflection in a mirror.
    Reflect(Mirror),
}

/// What an elementary matrix of an operation does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Part {
    /// Move the pivot to the origin.
    ToOrigin,
    /// The operation itself, about the origin.
    Main,
    /// Move the pivot back.
    Back,
}

/// An elementary matrix of an operation.
#[derive(Clone, Debug)]
pub(crate) struct Stage {
    pub(crate) part: Part,
    pub(crate) matrix: Matrix<Expr>,
}

/// Why an operation has no inverse that can be written exactly.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InverseError {
    /// The field at fault: `factors[1]`, `factors[2]`, `x` or `y`.
    pub(crate) field: &'static str,
    pub(crate) message: String,
    pub(crate) hint: Option<String>,
}

/// 1/(a² + b²) when a² + b² is a non-zero number; `None` when it is zero or not a number.
pub(crate) fn line_scale(a: &Expr, b: &Expr) -> Result<Option<Number>, TooLarge> {
    let n = sq(a).expand()?.add(&sq(b).expand()?);
    Ok(n.as_constant().and_then(|k| k.inverse()))
}

/// The cosine and sine of a rotation, with its sense applied.
pub(crate) fn cos_sin(turn: &Turn, sense: Sense) -> (Expr, Expr) {
    match (turn, sense) {
        (Turn::Angle(f), Sense::Anticlockwise) => (Expr::cos(f), Expr::sin(f)),
        (Turn::Angle(f), Sense::Clockwise) => (Expr::cos(&f.neg()), Expr::sin(&f.neg())),
        (Turn::CosSin { cos, sin }, Sense::Anticlockwise) => (cos.clone(), sin.clone()),
        (Turn::CosSin { cos, sin }, Sense::Clockwise) => (cos.clone(), sin.clone().negate()),
    }
}

fn sq(e: &Expr) -> Expr {
    Expr::Pow(Box::new(e.clone()), 2)
}

fn prod(v: Vec<Expr>) -> Expr {
    Expr::mul(v)
}

fn z() -> Expr {
    Expr::int(0)
}

fn one() -> Expr {
    Expr::int(1)
}

/// The homogeneous matrix of a linear map [[p, q], [r, s]].
fn lift(l: &Matrix<Expr>) -> Matrix<Expr> {
    Matrix::from_fn(3, 3, |i, j| match (i, j) {
        (2, 2) => one(),
        (2, _) | (_, 2) => z(),
        _ => l.get(i, j).clone(),
    })
}

/// The homogeneous translation by (dx, dy).
pub(crate) fn translation(dx: &Expr, dy: &Expr) -> Matrix<Expr> {
    Matrix::from_rows(vec![
        vec![one(), z(), dx.clone()],
        vec![z(), one(), dy.clone()],
        vec![z(), z(), one()],
    ])
}

fn m2(rows: [[i64; 2]; 2]) -> Matrix<Expr> {
    Matrix::from_fn(2, 2, |i, j| Expr::int(rows[i][j]))
}

impl Mirror {
    /// The 2×2 matrix, for mirrors through the origin.
    fn linear(&self) -> Option<Matrix<Expr>> {
        Some(match self {
            Mirror::XAxis => m2([[1, 0], [0, -1]]),
            Mirror::YAxis => m2([[-1, 0], [0, 1]]),
            Mirror::Origin => m2([[-1, 0], [0, -1]]),
            Mirror::YEqualsX => m2([[0, 1], [1, 0]]),
            Mirror::YEqualsMinusX => m2([[0, -1], [-1, 0]]),
            Mirror::Line { c, .. } => {
                if !c.is_zero() {
                    return None;
                }
                let h = self.homogeneous();
                Matrix::from_fn(2, 2, |i, j| h.get(i, j).clone())
            }
        })
    }

    /// The 3×3 matrix; about a line: (1/(a²+b²))·[[b²−a², −2ab, −2ac], [−2ab, a²−b², −2bc], [0, 0, a²+b²]].
    fn homogeneous(&self) -> Matrix<Expr> {
        match self {
            Mirror::Line { a, b, c } => {
                let k = line_scale(a, b).ok().flatten().unwrap_or_else(Number::zero);
                let k = Expr::Num(k);
                let m2k = || prod(vec![Expr::int(-2), k.clone()]);
                Matrix::from_rows(vec![
                    vec![
                        prod(vec![k.clone(), Expr::add(vec![sq(b), sq(a).negate()])]),
                        prod(vec![m2k(), a.clone(), b.clone()]),
                        prod(vec![m2k(), a.clone(), c.clone()]),
                    ],
                    vec![
                        prod(vec![m2k(), a.clone(), b.clone()]),
                        prod(vec![k.clone(), Expr::add(vec![sq(a), sq(b).negate()])]),
                        prod(vec![m2k(), b.clone(), c.clone()]),
                    ],
                    vec![z(), z(), one()],
                ])
            }
            _ => lift(
                &self
                    .linear()
                    .expect("mirrors through the origin are linear"),
            ),
        }
    }
}

impl Op {
    /// The 2×2 matrix of the operation, where it is linear (no translation part).
    pub(crate) fn linear(&self) -> Option<Matrix<Expr>> {
        match self {
            Op::Translate { .. } => None,
            Op::Rotate {
                turn,
                sense,
                about: None,
            } => {
                let (c, s) = cos_sin(turn, *sense);
                Some(Matrix::from_rows(vec![
                    vec![c.clone(), s.clone().negate()],
                    vec![s, c],
                ]))
            }
            Op::Scale {
                sx,
                sy,
                about: None,
            } => Some(Matrix::from_rows(vec![
                vec![sx.clone(), z()],
                vec![z(), sy.clone()],
            ])),
            Op::Rotate { .. } | Op::Scale { .. } => None,
            Op::Shear { x, y } => Some(Matrix::from_rows(vec![
                vec![one(), x.clone().unwrap_or_else(z)],
                vec![y.clone().unwrap_or_else(z), one()],
            ])),
            Op::Reflect(m) => m.linear(),
        }
    }

    /// The same operation about the origin (without its pivot).
    pub(crate) fn about_origin(&self) -> Op {
        match self {
            Op::Rotate { turn, sense, .. } => Op::Rotate {
                turn: turn.clone(),
                sense: *sense,
                about: None,
            },
            Op::Scale { sx, sy, .. } => Op::Scale {
                sx: sx.clone(),
                sy: sy.clone(),
                about: None,
            },
            other => other.clone(),
        }
    }

    /// The pivot of the operation, if it is about a point.
    pub(crate) fn pivot(&self) -> Option<&[Expr; 2]> {
        match self {
            Op::Rotate { about, .. } | Op::Scale { about, .. } => about.as_ref(),
            _ => None,
        }
    }

    /// The elementary homogeneous matrices, in the order they act: about a pivot p,
    /// T(−p), then the operation about the origin, then T(p).
    pub(crate) fn stages(&self) -> Vec<Stage> {
        let main = match self {
            Op::Translate { dx, dy } => translation(dx, dy),
            Op::Rotate { turn, sense, .. } => {
                let (c, s) = cos_sin(turn, *sense);
                lift(&Matrix::from_rows(vec![
                    vec![c.clone(), s.clone().negate()],
                    vec![s, c],
                ]))
            }
            Op::Scale { sx, sy, .. } => lift(&Matrix::from_rows(vec![
                vec![sx.clone(), z()],
                vec![z(), sy.clone()],
            ])),
            Op::Shear { .. } => lift(&self.linear().expect("a shear is linear")),
            Op::Reflect(m) => m.homogeneous(),
        };
        match self.pivot() {
            None => vec![Stage {
                part: Part::Main,
                matrix: main,
            }],
            Some([px, py]) => vec![
                Stage {
                    part: Part::ToOrigin,
                    matrix: translation(&px.clone().negate(), &py.clone().negate()),
                },
                Stage {
                    part: Part::Main,
                    matrix: main,
                },
                Stage {
                    part: Part::Back,
                    matrix: translation(px, py),
                },
            ],
        }
    }

    /// The homogeneous matrix of the whole operation (the product of its stages), canonical.
    pub fn canonical(&self) -> Result<Matrix<Poly>, ProductError> {
        let mut m = Matrix::<Poly>::identity(3);
        for s in self.stages() {
            m = s.matrix.expand()?.mul(&m)?;
        }
        Ok(m)
    }

    /// The homogeneous matrix of the inverse operation.
    pub(crate) fn inverse(&self) -> Result<Matrix<Expr>, InverseError> {
        let inv = match self {
            Op::Translate { dx, dy } => Op::Translate {
                dx: dx.clone().negate(),
                dy: dy.clone().negate(),
            },
            Op::Rotate { turn, sense, about } => Op::Rotate {
                turn: turn.clone(),
                sense: match sense {
                    Sense::Anticlockwise => Sense::Clockwise,
                    Sense::Clockwise => Sense::Anticlockwise,
                },
                about: about.clone(),
            },
            Op::Scale { sx, sy, about } => Op::Scale {
                sx: reciprocal_factor(sx, "factors[1]")?,
                sy: reciprocal_factor(sy, "factors[2]")?,
                about: about.clone(),
            },
            Op::Shear {
                x: Some(a),
                y: Some(b),
            } => return shear_both_inverse(a, b),
            Op::Shear { x, y } => Op::Shear {
                x: x.clone().map(Expr::negate),
                y: y.clone().map(Expr::negate),
            },
            Op::Reflect(_) => self.clone(),
        };
        let mut m = Matrix::<Poly>::identity(3);
        for s in inv.stages() {
            let e = s.matrix.expand().map_err(too_large)?;
            m = e.mul(&m).map_err(|_| too_large(TooLarge::terms(0)))?;
        }
        Ok(m.compact())
    }
}

fn too_large(_: TooLarge) -> InverseError {
    InverseError {
        field: "",
        message: "the inverse is too large to expand".into(),
        hint: None,
    }
}

/// The inverse of a shear in both directions: 1/(1 − ab)·[[1, −a], [−b, 1]].
fn shear_both_inverse(a: &Expr, b: &Expr) -> Result<Matrix<Expr>, InverseError> {
    let det = Poly::int(1).sub(
        &prod(vec![a.clone(), b.clone()])
            .expand()
            .map_err(too_large)?,
    );
    let Some(d) = det.as_constant() else {
        return Err(InverseError {
            field: "x",
            message: "the inverse of a shear in both directions divides by 1 − ab, which is not a number here".into(),
            hint: Some("give the shear factors as numbers, or drop `inverse = true`".into()),
        });
    };
    let Some(k) = d.inverse() else {
        return Err(InverseError {
            field: "x",
            message: "the shear has ab = 1: it flattens the plane onto a line and has no inverse"
                .into(),
            hint: Some("choose factors with ab ≠ 1, or drop `inverse = true`".into()),
        });
    };
    let k = Expr::Num(k);
    let l = Matrix::from_rows(vec![
        vec![k.clone(), prod(vec![k.clone(), a.clone()]).negate()],
        vec![prod(vec![k.clone(), b.clone()]).negate(), k],
    ]);
    Ok(lift(&l).expand().map_err(too_large)?.compact())
}

/// 1/f for a factor that is a non-zero number or a product of a number and symbols.
fn reciprocal_factor(f: &Expr, field: &'static str) -> Result<Expr, InverseError> {
    if f.is_zero() {
        return Err(InverseError {
            field,
            message: "a scale factor of 0 squashes the shape and has no inverse".into(),
            hint: Some("use a non-zero factor, or drop `inverse = true`".into()),
        });
    }
    reciprocal(f).ok_or_else(|| InverseError {
        field,
        message: "the inverse needs 1 over this scale factor, which is not a number or a product of symbols".into(),
        hint: Some("write the factor as a number or a product such as \"2*k\"".into()),
    })
}

/// 1/e for a number, a symbol, a power of a symbol or a product of those.
pub(crate) fn reciprocal(e: &Expr) -> Option<Expr> {
    match e {
        Expr::Num(n) => n.inverse().map(Expr::Num),
        Expr::Param(_) => Some(Expr::Pow(Box::new(e.clone()), -1)),
        Expr::Pow(b, k) if matches!(b.as_ref(), Expr::Param(_)) => Some(Expr::Pow(b.clone(), -k)),
        Expr::Mul(fs) => fs
            .iter()
            .map(reciprocal)
            .collect::<Option<Vec<_>>>()
            .map(Expr::mul),
        _ => None,
    }
}

/// The composite of operations applied in order: M = H_n ⋯ H_2 H_1 (the first acts first,
/// so it stands last), canonical.
pub fn composite(ops: &[Op]) -> Result<Matrix<Poly>, ProductError> {
    let mut m = Matrix::<Poly>::identity(3);
    for op in ops {
        m = op
            .canonical()?
            .mul(&m)?
            .within(crate::kinematics::dh::MAX_CHAIN_TERMS)?;
    }
    Ok(m)
}

/// A point as a homogeneous column (x, y, 1), canonical.
pub fn column(p: &[Expr; 2]) -> Result<Matrix<Poly>, TooLarge> {
    Ok(Matrix::from_rows(vec![
        vec![p[0].expand()?],
        vec![p[1].expand()?],
        vec![Poly::int(1)],
    ]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::{angle, value};

    fn v(s: &str) -> Expr {
        value(s).unwrap()
    }

    fn image(ops: &[Op], p: [&str; 2]) -> Vec<String> {
        let m = composite(ops).unwrap();
        let q = m.mul(&column(&[v(p[0]), v(p[1])]).unwrap()).unwrap();
        (0..2)
            .map(|i| crate::print::sympy::sympy(&crate::compact(q.get(i, 0))))
            .collect()
    }

    #[test]
    fn worked_cases() {
        let rot90 = Op::Rotate {
            turn: Turn::Angle(angle("90deg").unwrap()),
            sense: Sense::Anticlockwise,
            about: None,
        };
        let gate16 = Op::Rotate {
            turn: Turn::CosSin {
                cos: v("0.8"),
                sin: v("0.6"),
            },
            sense: Sense::Clockwise,
            about: Some([v("1"), v("3")]),
        };
        let line = Op::Reflect(Mirror::Line {
            a: v("1"),
            b: v("-1"),
            c: v("0"),
        });
        let cases: &[(&str, Op, [&str; 2], [&str; 2])] = &[
            ("GATE 2014", rot90, ["2", "5"], ["-5", "2"]),
            ("GATE 2016", gate16, ["4", "5"], ["23/5", "14/5"]),
            ("x - y = 0 is y = x", line, ["2", "7"], ["7", "2"]),
        ];
        for (name, op, p, want) in cases {
            assert_eq!(image(std::slice::from_ref(op), *p), want.to_vec(), "{name}");
        }
    }

    #[test]
    fn inverses_and_their_refusals() {
        let s0 = Op::Scale {
            sx: v("0"),
            sy: v("2"),
            about: None,
        };
        assert_eq!(s0.inverse().unwrap_err().field, "factors[1]");
        let sh = Op::Shear {
            x: Some(v("2")),
            y: Some(v("1/2")),
        };
        assert!(sh.inverse().unwrap_err().message.contains("ab = 1"));
        let sk = Op::Scale {
            sx: v("2*k"),
            sy: v("3"),
            about: Some([v("1"), v("h")]),
        };
        let inv = sk.inverse().unwrap().expand().unwrap();
        assert_eq!(
            inv.mul(&sk.canonical().unwrap()).unwrap(),
            Matrix::<Poly>::identity(3)
        );
    }
}
