//! The floating-point value of an expression at sampled values, computed independently of the
//! exact one: factor by factor with nalgebra (rotations, translations, DH links and 2D maps
//! built geometrically).

use super::calls::{arguments, axis_of, mirror};
use super::*;

pub(super) fn lift_float(r: &DMatrix<f64>) -> DMatrix<f64> {
    let n = r.nrows();
    DMatrix::from_fn(n + 1, n + 1, |i, j| {
        if i < n && j < n {
            r[(i, j)]
        } else {
            (i == j) as u8 as f64
        }
    })
}

/// The floating-point values of the `let` names at one sample (each evaluated once), and the
/// largest magnitude an evaluation met (the scale of its rounding).
#[derive(Default)]
pub(super) struct Floats {
    values: BTreeMap<String, Float>,
    pub(super) peak: f64,
}

impl Floats {
    /// Notes a magnitude the evaluation met.
    fn record(&mut self, size: f64) {
        self.peak = self.peak.max(size);
    }
}

/// A floating-point value at sampled values, and whether it is a scalar.
#[derive(Clone, Debug)]
pub(super) struct Float(pub(super) DMatrix<f64>, pub(super) bool);

/// The largest absolute entry of a matrix (0 for an empty one).
pub(super) fn largest(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0, |a, x| a.max(x.abs()))
}

pub(super) fn rotation3(axis: Axis, t: f64) -> Matrix3<f64> {
    let unit = match axis {
        Axis::X => nalgebra::Vector3::x_axis(),
        Axis::Y => nalgebra::Vector3::y_axis(),
        Axis::Z => nalgebra::Vector3::z_axis(),
    };
    *Rotation3::from_axis_angle(&unit, t).matrix()
}

pub(super) fn dyn3(m: Matrix3<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(3, 3, |i, j| m[(i, j)])
}

pub(super) fn dyn4(m: Matrix4<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(4, 4, |i, j| m[(i, j)])
}

impl Deriver<'_> {
    /// The value in floating point at sampled values, computed independently of the exact
    /// path: each constructor built with nalgebra, the operations in f64.
    pub(super) fn float(
        &self,
        a: &Ast,
        subs: &Subs,
        value: &dyn Fn(&Symbol) -> f64,
        memo: &mut Floats,
    ) -> Result<Float, Failure> {
        let f = self.float_node(a, subs, value, memo)?;
        let largest = f.0.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        memo.peak = memo.peak.max(largest);
        Ok(f)
    }

    pub(super) fn float_node(
        &self,
        a: &Ast,
        subs: &Subs,
        value: &dyn Fn(&Symbol) -> f64,
        memo: &mut Floats,
    ) -> Result<Float, Failure> {
        let scalar = |x: f64| Float(DMatrix::from_element(1, 1, x), true);
        let bug = |what: &str| {
            Failure::False(self.src.error(
                a.span.clone(),
                format!("numeric check failed: {what} (a bug)"),
            ))
        };
        if self.pure(a) {
            let e = lower_value(&self.scalar_ast_with(a, subs)?)
                .map_err(|e| expr_error(self.src, e, 0))?;
            memo.record(crate::verify::numeric::magnitude(&e, value));
            return Ok(scalar(e.eval(value)));
        }
        let angle = |x: &Ast| -> Result<f64, Failure> {
            let f = lower_angle(&self.scalar_ast_with(x, subs)?)
                .map_err(|e| expr_error(self.src, e, 0))?;
            Ok(f.eval(value))
        };
        let num = |x: &Ast, memo: &mut Floats| -> Result<f64, Failure> {
            let v = self.float(x, subs, value, memo)?;
            Ok(v.0[(0, 0)])
        };
        Ok(match &a.node {
            Node::Name(n) => {
                if let Some(d) = self.get_let(n) {
                    let subs = merged(&d.subs, subs);
                    let key = fingerprint(n, &subs);
                    if let Some(f) = memo.values.get(&key) {
                        return Ok(f.clone());
                    }
                    let sub = self.scoped(d.order, subs.clone());
                    let f = sub.float(&d.ast, &subs, value, memo)?;
                    memo.values.insert(key, f.clone());
                    return Ok(f);
                }
                let k: usize = n[1..].parse().unwrap_or(3);
                Float(DMatrix::identity(k, k), false)
            }
            Node::Num => return Err(bug("a number outside the scalar syntax")),
            Node::Group(x) => self.float(x, subs, value, memo)?,
            Node::Neg(x) => {
                let v = self.float(x, subs, value, memo)?;
                Float(-v.0, v.1)
            }
            Node::Transpose(x) => {
                let v = self.float(x, subs, value, memo)?;
                Float(v.0.transpose(), v.1)
            }
            Node::Sum(terms) => {
                let mut acc: Option<Float> = None;
                let mut size = 0.0;
                for (minus, t) in terms {
                    let v = self.float(t, subs, value, memo)?;
                    size += largest(&v.0);
                    let v = if *minus { Float(-v.0, v.1) } else { v };
                    acc = Some(match acc {
                        None => v,
                        Some(x) if x.0.shape() == v.0.shape() => Float(x.0 + v.0, x.1),
                        Some(_) => return Err(bug("a sum of different shapes")),
                    });
                }
                memo.record(size);
                acc.ok_or_else(|| bug("an empty sum"))?
            }
            Node::Product(factors) => {
                let mut acc: Option<(DMatrix<f64>, bool)> = None;
                for (divides, f) in factors {
                    let Float(v, is_scalar) = self.float(f, subs, value, memo)?;
                    acc = Some(match acc {
                        None => (v, is_scalar),
                        Some((x, xs)) => {
                            if *divides {
                                (x / v[(0, 0)], xs)
                            } else if xs {
                                (v * x[(0, 0)], is_scalar)
                            } else if is_scalar {
                                (x * v[(0, 0)], false)
                            } else {
                                let (mut x, mut v) = (x, v);
                                if x.shape() == (3, 3) && v.nrows() == 4 {
                                    x = lift_float(&x);
                                } else if v.shape() == (3, 3) && x.ncols() == 4 {
                                    v = lift_float(&v);
                                }
                                if x.ncols() != v.nrows() {
                                    return Err(bug("a product of shapes that do not conform"));
                                }
                                // Each entry is a sum of ncols products.
                                memo.record(x.ncols() as f64 * largest(&x) * largest(&v));
                                (x * v, false)
                            }
                        }
                    });
                }
                let (m, s) = acc.ok_or_else(|| bug("an empty product"))?;
                Float(m, s)
            }
            Node::Pow(b, e) => {
                let Float(base, is_scalar) = self.float(b, subs, value, memo)?;
                let n = num(e, memo)?.round() as i32;
                if is_scalar {
                    scalar(base[(0, 0)].powi(n))
                } else if n == -1 {
                    Float(
                        base.try_inverse().ok_or_else(|| bug("a singular matrix"))?,
                        false,
                    )
                } else {
                    let mut m = DMatrix::identity(base.nrows(), base.ncols());
                    for _ in 0..n {
                        m = &m * &base;
                    }
                    Float(m, false)
                }
            }
            Node::Matrix(rows) => {
                let mut data = Vec::new();
                for row in rows {
                    for e in row {
                        data.push(num(e, memo)?);
                    }
                }
                Float(
                    DMatrix::from_row_slice(rows.len(), rows[0].len(), &data),
                    false,
                )
            }
            Node::Call { name, args, .. } => {
                let arg = |i: usize| -> &Ast {
                    // By name or by place, as the exact path read them.
                    &args[i].value
                };
                let ordered = |params: &[&str]| -> Result<Vec<&Ast>, Failure> {
                    arguments(self.src, a, name, args, params).map_err(Failure::Input)
                };
                if let Some(axis) = axis_of(name) {
                    return Ok(Float(dyn3(rotation3(axis, angle(arg(0))?)), false));
                }
                match name.as_str() {
                    "Trans" => {
                        let v = ordered(&["x", "y", "z"])?;
                        let (x, y, z) = (num(v[0], memo)?, num(v[1], memo)?, num(v[2], memo)?);
                        Float(dyn4(Translation3::new(x, y, z).to_homogeneous()), false)
                    }
                    "Tx" | "Ty" | "Tz" => {
                        let d = num(arg(0), memo)?;
                        let t = match name.as_str() {
                            "Tx" => Translation3::new(d, 0.0, 0.0),
                            "Ty" => Translation3::new(0.0, d, 0.0),
                            _ => Translation3::new(0.0, 0.0, d),
                        };
                        Float(dyn4(t.to_homogeneous()), false)
                    }
                    "dh" | "mdh" => {
                        let v = ordered(&["a", "alpha", "d", "theta"])?;
                        let len = num(v[0], memo)?;
                        let alpha = angle(v[1])?;
                        let d = num(v[2], memo)?;
                        let theta = angle(v[3])?;
                        let rz = Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), theta)
                            .to_homogeneous();
                        let rx = Rotation3::from_axis_angle(&nalgebra::Vector3::x_axis(), alpha)
                            .to_homogeneous();
                        let tz = Translation3::new(0.0, 0.0, d).to_homogeneous();
                        let tx = Translation3::new(len, 0.0, 0.0).to_homogeneous();
                        Float(
                            dyn4(if name == "dh" {
                                rz * tz * tx * rx
                            } else {
                                rx * tx * rz * tz
                            }),
                            false,
                        )
                    }
                    "H" => {
                        let r = self.float(arg(0), subs, value, memo)?.0;
                        let mut h = lift_float(&r);
                        if args.len() == 2 {
                            let d = self.float(arg(1), subs, value, memo)?.0;
                            for i in 0..r.nrows() {
                                h[(i, r.nrows())] = d[(i, 0)];
                            }
                        }
                        Float(h, false)
                    }
                    "Rot2" => Float(dyn3(Rotation2::new(angle(arg(0))?).to_homogeneous()), false),
                    "Trans2" => {
                        let v = ordered(&["tx", "ty"])?;
                        let (x, y) = (num(v[0], memo)?, num(v[1], memo)?);
                        Float(dyn3(Translation2::new(x, y).to_homogeneous()), false)
                    }
                    "Scale2" => {
                        let v = ordered(&["sx", "sy"])?;
                        let (x, y) = (num(v[0], memo)?, num(v[1], memo)?);
                        Float(
                            dyn3(Matrix3::new_nonuniform_scaling(&nalgebra::Vector2::new(
                                x, y,
                            ))),
                            false,
                        )
                    }
                    "ShearX2" | "ShearY2" => {
                        let k = num(arg(0), memo)?;
                        let mut m = Matrix3::identity();
                        if name == "ShearX2" {
                            m[(0, 1)] = k;
                        } else {
                            m[(1, 0)] = k;
                        }
                        Float(dyn3(m), false)
                    }
                    "Reflect2" => {
                        let (m, _) = mirror(self.src, a, args)?;
                        Float(
                            dyn3(crate::verify::models::op2d(&Op::Reflect(m), value)),
                            false,
                        )
                    }
                    "inv" => {
                        let Float(v, is_scalar) = self.float(arg(0), subs, value, memo)?;
                        if is_scalar {
                            scalar(1.0 / v[(0, 0)])
                        } else {
                            Float(
                                v.try_inverse().ok_or_else(|| bug("a singular matrix"))?,
                                false,
                            )
                        }
                    }
                    "det" => {
                        let m = self.float(arg(0), subs, value, memo)?.0;
                        // n! products of n entries.
                        let n = m.nrows();
                        let terms: f64 = (1..=n).map(|k| k as f64).product();
                        memo.record(terms * largest(&m).powi(n as i32));
                        scalar(m.determinant())
                    }
                    _ => return Err(bug("a function outside the scalar syntax")),
                }
            }
        })
    }
}
