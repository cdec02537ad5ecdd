//! Floating-point models of the 2D operations, frame motions and rotation sequences, built with
//! nalgebra from the numeric inputs alone: the independent side of every numeric check (a DH
//! chain's model is [`numeric_chain`](crate::kinematics::dh_float::numeric_chain)).

use nalgebra::{DMatrix, Matrix3, Matrix4, Rotation2, Rotation3, Translation2, Vector3};

use crate::algebra::expr::Expr;
use crate::kinematics::frames::Motion;
use crate::kinematics::rotation::{Axes, Axis};
use crate::kinematics::transform2d::{Mirror, Op, Sense, Turn};

use super::numeric::{U, eval_accurately};
use super::report::Values;
use super::rounding::{Bounded, eval_bounded};

fn unit(axis: Axis) -> nalgebra::Unit<Vector3<f64>> {
    match axis {
        Axis::X => Vector3::x_axis(),
        Axis::Y => Vector3::y_axis(),
        Axis::Z => Vector3::z_axis(),
    }
}

/// A principal rotation as a 3×3 matrix.
pub(crate) fn rotation(axis: Axis, radians: f64) -> nalgebra::Matrix3<f64> {
    *Rotation3::from_axis_angle(&unit(axis), radians).matrix()
}

/// The homogeneous transform of frame motions, composed by the rule of its axes.
pub(crate) fn motions(axes: Axes, list: &[Motion], value: Values) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    for m in list {
        let h = match m {
            Motion::Translate(d) => {
                nalgebra::Translation3::new(d[0].eval(value), d[1].eval(value), d[2].eval(value))
                    .to_homogeneous()
            }
            Motion::Rotate(a, f) => {
                Rotation3::from_axis_angle(&unit(*a), f.eval(value)).to_homogeneous()
            }
        };
        t = match axes {
            Axes::Fixed => h * t,
            Axes::Moving => t * h,
        };
    }
    t
}

/// The homogeneous matrix of a 2D operation.
pub fn op2d(op: &Op, value: Values) -> Matrix3<f64> {
    let e = |x: &Expr| x.eval(value);
    let about = |m: Matrix3<f64>, p: &Option<[Expr; 2]>| match p {
        None => m,
        Some([px, py]) => {
            let (px, py) = (e(px), e(py));
            Translation2::new(px, py).to_homogeneous()
                * m
                * Translation2::new(-px, -py).to_homogeneous()
        }
    };
    match op {
        Op::Translate { dx, dy } => Translation2::new(e(dx), e(dy)).to_homogeneous(),
        Op::Rotate {
            turn,
            sense,
            about: p,
        } => {
            let a = match turn {
                Turn::Angle(f) => f.eval(value),
                Turn::CosSin { cos, sin } => e(sin).atan2(e(cos)),
            };
            let a = if *sense == Sense::Clockwise { -a } else { a };
            about(Rotation2::new(a).to_homogeneous(), p)
        }
        Op::Scale { sx, sy, about: p } => about(
            Matrix3::new_nonuniform_scaling(&nalgebra::Vector2::new(e(sx), e(sy))),
            p,
        ),
        Op::Shear { x, y } => {
            let mut m = Matrix3::identity();
            m[(0, 1)] = x.as_ref().map_or(0.0, e);
            m[(1, 0)] = y.as_ref().map_or(0.0, e);
            m
        }
        Op::Reflect(mirror) => reflection(mirror, value),
    }
}

/// A reflection built geometrically: turn the mirror onto the x-axis, flip y, turn back.
fn reflection(mirror: &Mirror, value: Values) -> Matrix3<f64> {
    let flip = Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0);
    let across = |angle: f64| {
        Rotation2::new(angle).to_homogeneous() * flip * Rotation2::new(-angle).to_homogeneous()
    };
    let quarter = std::f64::consts::FRAC_PI_4;
    match mirror {
        Mirror::XAxis => across(0.0),
        Mirror::YAxis => across(2.0 * quarter),
        Mirror::Origin => Rotation2::new(std::f64::consts::PI).to_homogeneous(),
        Mirror::YEqualsX => across(quarter),
        Mirror::YEqualsMinusX => across(-quarter),
        Mirror::Line { a, b, c } => {
            let (a, b, c) = (a.eval(value), b.eval(value), c.eval(value));
            let n2 = a * a + b * b;
            // The foot of the perpendicular from the origin, and the direction (b, −a).
            let (x0, y0) = (-a * c / n2, -b * c / n2);
            Translation2::new(x0, y0).to_homogeneous()
                * across((-a).atan2(b))
                * Translation2::new(-x0, -y0).to_homogeneous()
        }
    }
}

/// A matrix of expressions evaluated at the sampled values, exactly where f64 would lose to
/// cancellation ([`eval_accurately`]), so that a closed form with large cancelling
/// terms (cos 10θ in powers of cos θ) is as accurate as the nalgebra model it is compared with.
pub(crate) fn dmatrix(m: &crate::algebra::matrix::Matrix<Expr>, value: Values) -> DMatrix<f64> {
    DMatrix::from_fn(m.rows(), m.cols(), |i, j| {
        eval_accurately(m.get(i, j), value)
    })
}

/// A matrix computed in floating point with an entrywise bound on its error: the independent
/// models carry one through every product, so that the numeric check allows what their
/// rounding can cost and no more.
#[derive(Clone, Debug)]
pub(crate) struct Approx {
    pub(crate) value: DMatrix<f64>,
    pub(crate) error: DMatrix<f64>,
}

impl Approx {
    /// A matrix of exact numbers.
    pub(crate) fn exact(value: DMatrix<f64>) -> Approx {
        let error = DMatrix::zeros(value.nrows(), value.ncols());
        Approx { value, error }
    }

    /// A fixed-size nalgebra matrix with an error bound of `error` on every entry.
    pub(crate) fn uniform<const R: usize, const C: usize>(
        m: &nalgebra::SMatrix<f64, R, C>,
        error: f64,
    ) -> Approx {
        Approx {
            value: DMatrix::from_column_slice(R, C, m.as_slice()),
            error: DMatrix::from_element(R, C, error),
        }
    }

    /// The product, with the first-order bound |A|·E_B + E_A·|B| + E_A·E_B + γ_n·|A|·|B|.
    pub(crate) fn mul(&self, o: &Approx) -> Approx {
        let n = self.value.ncols() as f64;
        let gamma = n * U / (1.0 - n * U);
        let (a, b) = (self.value.abs(), o.value.abs());
        let error = &a * &o.error
            + &self.error * &b
            + &self.error * &o.error
            + (&a * &b) * gamma
            + DMatrix::from_element(self.value.nrows(), o.value.ncols(), TINY);
        Approx {
            value: &self.value * &o.value,
            error,
        }
    }

    /// nalgebra's general inverse, bounded a posteriori: X − A⁻¹ = −A⁻¹(AX − I), so
    /// |X − A⁻¹| ≤ |X|·(|R| + γ_n|A||X|) with R = I − AX computed, plus the first-order effect
    /// of A's own error, |X|·E_A·|X|. NaN when A is singular.
    pub(crate) fn inverse(&self) -> Approx {
        let n = self.value.nrows();
        let Some(x) = self.value.clone().try_inverse() else {
            return Approx {
                value: DMatrix::from_element(n, n, f64::NAN),
                error: DMatrix::zeros(n, n),
            };
        };
        let gamma = n as f64 * U / (1.0 - n as f64 * U);
        let ax = &self.value * &x;
        let r = (DMatrix::identity(n, n) - &ax).abs() + (self.value.abs() * x.abs()) * gamma;
        let xa = x.abs();
        let error = &xa * r + &xa * &self.error * &xa;
        Approx { value: x, error }
    }

    /// The first `rows` entries of a column, as a column.
    pub(crate) fn rows(&self, rows: usize) -> Approx {
        Approx {
            value: self.value.rows(0, rows).into_owned(),
            error: self.error.rows(0, rows).into_owned(),
        }
    }
}

/// Added to every error bound a product makes, for entries near the underflow range.
const TINY: f64 = 1e-300;

/// A matrix of expressions evaluated at the sampled values with the bound on each entry's
/// error ([`eval_bounded`]); an entry without a bound is evaluated as [`dmatrix`] does and
/// held to the fixed tolerance alone.
pub(crate) fn bounded(m: &crate::algebra::matrix::Matrix<Expr>, value: Values) -> Approx {
    let entries: Vec<Bounded> = m.entries().map(|e| eval_bounded(e, value)).collect();
    let cols = m.cols();
    let at = |i: usize, j: usize| entries[i * cols + j];
    let finite = |b: Bounded| if b.bound.is_finite() { b.bound } else { 0.0 };
    Approx {
        value: DMatrix::from_fn(m.rows(), cols, |i, j| at(i, j).value),
        error: DMatrix::from_fn(m.rows(), cols, |i, j| finite(at(i, j))),
    }
}

/// A column of expressions, bounded ([`bounded`]), with a last entry `w` (exact).
pub(crate) fn bounded_point(coords: &[Expr], w: Option<f64>, value: Values) -> Approx {
    let mut entries: Vec<Bounded> = coords.iter().map(|e| eval_bounded(e, value)).collect();
    entries.extend(w.map(Bounded::exact));
    let finite = |b: &Bounded| if b.bound.is_finite() { b.bound } else { 0.0 };
    Approx {
        value: DMatrix::from_iterator(entries.len(), 1, entries.iter().map(|b| b.value)),
        error: DMatrix::from_iterator(entries.len(), 1, entries.iter().map(finite)),
    }
}

/// An angle evaluated as the models evaluate it (in f64), with a bound on its error.
pub(crate) fn angle(f: &crate::algebra::angle::AngleForm, value: Values) -> Bounded {
    Bounded {
        value: f.eval(value),
        bound: super::rounding::angle_error(f, value),
    }
}

/// A principal rotation as a 3×3 matrix, bounded: each entry is 0, ±1 or the libm sine or
/// cosine of the angle (one ulp), moved at most by the angle's own error.
pub(crate) fn rotation_bounded(axis: Axis, radians: Bounded) -> Approx {
    let m = rotation(axis, radians.value);
    Approx {
        error: DMatrix::from_fn(3, 3, |i, j| {
            let v: f64 = m[(i, j)];
            if v == 0.0 && i != j {
                0.0
            } else {
                radians.bound + 2.0 * U * v.abs() + TINY
            }
        }),
        value: DMatrix::from_column_slice(3, 3, m.as_slice()),
    }
}

/// A sequence of principal rotations, composed by the rule of its axes, bounded: the products
/// carry the bound of each rotation.
pub(crate) fn sequence_bounded(axes: Axes, rotations: &[(Axis, Bounded)]) -> Approx {
    let mut r = Approx::exact(DMatrix::identity(3, 3));
    for (a, t) in rotations {
        let m = rotation_bounded(*a, *t);
        r = match axes {
            Axes::Fixed => m.mul(&r),
            Axes::Moving => r.mul(&m),
        };
    }
    r
}

/// [`motions`], bounded: each rotation's entries by its angle's error, each translation by
/// its coordinates' bounds, through the same products.
pub(crate) fn motions_bounded(axes: Axes, list: &[Motion], value: Values) -> Approx {
    let mut t = Approx::exact(DMatrix::identity(4, 4));
    for m in list {
        let h = match m {
            Motion::Translate(d) => {
                let mut h = Approx::exact(DMatrix::identity(4, 4));
                let p = bounded_point(d, None, value);
                for k in 0..3 {
                    h.value[(k, 3)] = p.value[(k, 0)];
                    h.error[(k, 3)] = p.error[(k, 0)];
                }
                h
            }
            Motion::Rotate(a, f) => {
                let r = rotation_bounded(*a, angle(f, value));
                let mut h = Approx::exact(DMatrix::identity(4, 4));
                h.value.view_mut((0, 0), (3, 3)).copy_from(&r.value);
                h.error.view_mut((0, 0), (3, 3)).copy_from(&r.error);
                h
            }
        };
        t = match axes {
            Axes::Fixed => h.mul(&t),
            Axes::Moving => t.mul(&h),
        };
    }
    t
}

/// [`op2d`], bounded: the matrix of an operation is a few operations on its evaluated inputs
/// (a turn's angle, the lengths and the mirror line), so each entry is held to 64 units of
/// roundoff of the matrix's size plus what the inputs' errors move it by (an angle's error
/// times the size, the other inputs' relative errors times the size).
pub(crate) fn op2d_bounded(op: &Op, value: Values) -> Approx {
    let m = op2d(op, value);
    let size = 1.0 + m.iter().map(|x| x.abs()).sum::<f64>();
    // An input's relative error (at most 10⁻⁹: beyond it the model itself is ill-conditioned
    // and the check stays strict).
    let input = |e: &Expr| {
        let b = eval_bounded(e, value);
        if b.bound.is_finite() && b.bound > 0.0 {
            (b.bound / b.value.abs().max(f64::MIN_POSITIVE)).min(1e-9)
        } else {
            0.0
        }
    };
    let inputs = match op {
        Op::Translate { dx, dy } => input(dx) + input(dy),
        Op::Rotate { turn, about, .. } => {
            let t = match turn {
                Turn::Angle(f) => super::rounding::angle_error(f, value),
                Turn::CosSin { cos, sin } => input(cos) + input(sin),
            };
            t + about.as_ref().map_or(0.0, |[x, y]| input(x) + input(y))
        }
        Op::Scale { sx, sy, about } => {
            input(sx) + input(sy) + about.as_ref().map_or(0.0, |[x, y]| input(x) + input(y))
        }
        Op::Shear { x, y } => x.as_ref().map_or(0.0, input) + y.as_ref().map_or(0.0, input),
        Op::Reflect(Mirror::Line { a, b, c }) => input(a) + input(b) + input(c),
        Op::Reflect(_) => 0.0,
    };
    Approx::uniform(&m, (64.0 * U + inputs) * size)
}
