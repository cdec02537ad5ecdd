//! The rotation of a frame derived from the dot products of unit vectors, as the notes derive
//! Rz: each entry of ¹R₂ is the cosine of the angle between an axis of {1} and one of {2}.
//! [`derive`] computes and checks it (for the derivation), [`step`] writes it up (for the page).

use num_traits::Zero;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::kinds::frames_3d::input::Frames3d;
use crate::kinematics::frames::Motion;
use crate::kinematics::rotation::{Axis, axis_angles, from_dot_products, principal};
use crate::print::latex::Legend;
use crate::solution::present::matrix;
use crate::verify::Tally;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, SolveError, Step, bmatrix};

/// The cosine of an angle between axes as the notes write it: cos 90°, cos(90° + θ), cos θ.
fn cos_of(f: &AngleForm) -> String {
    let mut out = String::new();
    if !f.deg().is_zero() {
        out.push_str(&format!(
            "{}^{{\\circ}}",
            crate::algebra::angle::latex_rational(f.deg())
        ));
    }
    for (s, n) in f.terms() {
        match (out.is_empty(), *n < 0) {
            (true, false) => {}
            (true, true) => out.push('-'),
            (false, false) => out.push_str(" + "),
            (false, true) => out.push_str(" - "),
        }
        if n.abs() != 1 {
            out.push_str(&n.abs().to_string());
        }
        out.push_str(&s.latex());
    }
    // Constant atoms (37°, 0.1 rad), each on its own.
    for (c, n) in f.consts() {
        let atom = AngleForm::constant(c.clone(), n.signum()).latex();
        let (neg, body) = match atom.strip_prefix('-') {
            Some(b) => (true, b.to_string()),
            None => (false, atom),
        };
        match (out.is_empty(), neg) {
            (true, false) => {}
            (true, true) => out.push('-'),
            (false, false) => out.push_str(" + "),
            (false, true) => out.push_str(" - "),
        }
        if n.abs() != 1 {
            out.push_str(&format!("{}\\cdot ", n.abs()));
        }
        out.push_str(&body);
    }
    if out.is_empty() {
        out.push_str("0^{\\circ}");
    }
    let single = (f.terms().is_empty() && f.consts().len() + usize::from(!f.deg().is_zero()) <= 1)
        || (f.is_constant_free() && matches!(f.terms(), [(_, 1)]));
    if single {
        format!("\\cos {out}")
    } else {
        format!("\\cos\\left({out}\\right)")
    }
}

/// ¹R₂ from dot products: the frame's one rotation (or none), and then the other two
/// principal rotations by an angle θ.
#[derive(Clone, Debug)]
pub(crate) struct DotProducts {
    /// The frame's rotation, if it has one: its axis and angle.
    pub(crate) turn: Option<(Axis, AngleForm)>,
    /// ¹R₂ as the angles between the axes of {1} and those of {2}, and its value.
    pub(crate) rotation: Rotation,
    /// With a rotation, the other two axes' principal rotations by θ.
    pub(crate) others: Vec<Rotation>,
}

/// A principal rotation from the angles between axes.
#[derive(Clone, Debug)]
pub(crate) struct Rotation {
    pub(crate) axis: Axis,
    /// The angle between the i-th axis of {1} and the j-th of {2}.
    pub(crate) angles: Matrix<AngleForm>,
    pub(crate) matrix: Matrix<Expr>,
}

/// Derives ¹R₂ from the dot products of the unit vectors, for the frame's one rotation (or
/// none), then the other two principal rotations the same way; each checked against the
/// principal rotation.
pub(crate) fn derive(p: &Frames3d, tally: &mut Tally) -> Result<DotProducts, SolveError> {
    let turn = p.motions.iter().find_map(|m| match m {
        Motion::Rotate(a, f) => Some((*a, f.clone())),
        Motion::Translate(_) => None,
    });
    let (axis, angle) = turn.clone().unwrap_or((Axis::Z, AngleForm::zero()));
    let derive = |axis: Axis, angle: &AngleForm, tally: &mut Tally| -> Result<Rotation, SolveError> {
        let angles = axis_angles(axis, angle);
        let got = from_dot_products(&angles)?;
        tally.same(&got, &principal(axis, angle).expand()?)?;
        Ok(Rotation {
            axis,
            angles,
            matrix: got.compact(),
        })
    };
    let rotation = derive(axis, &angle, tally)?;
    let mut others = Vec::new();
    if turn.is_some() {
        let theta = AngleForm::symbol(crate::algebra::symbol::Symbol::new("theta"));
        for a in Axis::ALL.into_iter().filter(|a| *a != axis) {
            others.push(derive(a, &theta, tally)?);
        }
    }
    Ok(DotProducts {
        turn,
        rotation,
        others,
    })
}

/// The step that derives ¹R₂ from dot products.
pub(crate) fn step(d: &DotProducts, lg: &Legend) -> Step {
    let dots = Matrix::from_fn(3, 3, |i, j| {
        format!(
            "\\hat{{{}}} \\cdot \\hat{{{}}}",
            ["x", "y", "z"][i],
            ["u", "v", "w"][j]
        )
    });
    let mut blocks = vec![
        Block::Text(Words::new(Msg::FrDotRule)),
        Block::Math(format!("{{}}^{{1}}R_{{2}} = {}", bmatrix(&dots.to_rows()))),
    ];
    let cos = |r: &Rotation| bmatrix(&r.angles.map(cos_of).to_rows());
    let name = match &d.turn {
        Some((axis, angle)) => format!(
            "R_{{{}}}\\left({}\\right)",
            axis.name(),
            crate::print::latex::angle(angle)
        ),
        None => "I".into(),
    };
    blocks.push(Block::Math(format!(
        "{{}}^{{1}}R_{{2}} = {} = {} = {name}",
        cos(&d.rotation),
        matrix(&d.rotation.matrix, lg)
    )));
    if d.turn.is_some() {
        let others: Vec<String> = d
            .others
            .iter()
            .map(|r| {
                format!(
                    "R_{{{}}}(\\theta) = {}",
                    r.axis.name(),
                    matrix(&r.matrix, &Legend::default())
                )
            })
            .collect();
        blocks.push(Block::Text(Words::new(Msg::FrDotOthers)));
        blocks.push(Block::Math(others.join(", \\quad ")));
        blocks.push(Block::Text(Words::new(Msg::FrDotSign)));
    }
    Step {
        heading: Words::new(Msg::FrDot),
        blocks,
    }
}
