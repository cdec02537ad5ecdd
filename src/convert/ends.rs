//! The transforms a conversion leaves over at one end, absorbed by the base or the tool frame.

use super::raw::FrameText;
use super::raw::RawFrame;
use super::text::{angle_text, frame_text, matrix_text, text_of};
use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::kinematics::dh::{Frame, FrameSpec};

/// The product of two frames' matrices, expanded (4×4 of a few terms each).
pub(super) fn product(a: &Frame, b: &Frame) -> Result<Matrix<Poly>, String> {
    let x = a.matrix().expand().map_err(|e| e.to_string())?;
    let y = b.matrix().expand().map_err(|e| e.to_string())?;
    x.mul(&y).map_err(|e| e.to_string())
}

/// Tx(a)·Rx(α) as a frame.
pub(super) fn along_x(a: &Expr, alpha: &AngleForm) -> Frame {
    Frame::xyz_rpy(
        [a.clone(), Expr::int(0), Expr::int(0)],
        [alpha.clone(), AngleForm::zero(), AngleForm::zero()],
    )
}

/// The tool frame Tx(a)·Rx(α)·E, E the tool the file gives (if any).
pub(super) fn tool_after(
    a: &Expr,
    alpha: &AngleForm,
    a_text: &str,
    alpha_text: &str,
    tool: Option<&Frame>,
    raw: Option<&RawFrame>,
) -> Result<FrameText, String> {
    let l = along_x(a, alpha);
    let Some(e) = tool else {
        return Ok(FrameText::XyzRpy(
            [a_text.to_string(), "0".into(), "0".into()],
            [alpha_text.to_string(), "0".into(), "0".into()],
        ));
    };
    let product = product(&l, e)?;
    if let (FrameSpec::XyzRpy { rpy, .. }, Some(FrameText::XyzRpy(xt, rt))) =
        (&e.spec, raw.map(frame_text))
        && rpy[1] == AngleForm::zero()
        && rpy[2] == AngleForm::zero()
    {
        // Rx(α)·Rx(roll) = Rx(α + roll): the composition keeps the xyz/rpy form.
        let p = [0, 1, 2].map(|i| product.get(i, 3).clone());
        let cands: Vec<&str> = [a_text]
            .into_iter()
            .chain(xt.iter().map(String::as_str))
            .collect();
        let roll = alpha
            .add_scaled(&rpy[0], 1)
            .ok_or("the roll angles are too large to add")?;
        return Ok(FrameText::XyzRpy(
            p.map(|e| text_of(&e, &cands)),
            [
                angle_text(&roll, &[alpha_text, &rt[0]]),
                "0".into(),
                "0".into(),
            ],
        ));
    }
    Ok(FrameText::Matrix(matrix_text(&product)))
}

/// The base frame B·Rx(α)·Tx(a), B the base the file gives (if any). With B by xyz and rpy,
/// Rz·Ry·Rx(roll)·Rx(α) = Rz·Ry·Rx(roll + α): the form is kept.
pub(super) fn base_before(
    a: &Expr,
    alpha: &AngleForm,
    a_text: &str,
    alpha_text: &str,
    base: Option<&Frame>,
    raw: Option<&RawFrame>,
) -> Result<FrameText, String> {
    let Some(b) = base else {
        return Ok(FrameText::XyzRpy(
            [a_text.to_string(), "0".into(), "0".into()],
            [alpha_text.to_string(), "0".into(), "0".into()],
        ));
    };
    let l = along_x(a, alpha);
    let product = product(b, &l)?;
    if let (FrameSpec::XyzRpy { rpy, .. }, Some(FrameText::XyzRpy(xt, rt))) =
        (&b.spec, raw.map(frame_text))
    {
        let p = [0, 1, 2].map(|i| product.get(i, 3).clone());
        let cands: Vec<&str> = [a_text]
            .into_iter()
            .chain(xt.iter().map(String::as_str))
            .collect();
        let roll = rpy[0]
            .add_scaled(alpha, 1)
            .ok_or("the roll angles are too large to add")?;
        return Ok(FrameText::XyzRpy(
            p.map(|e| text_of(&e, &cands)),
            [
                angle_text(&roll, &[alpha_text, &rt[0]]),
                rt[1].clone(),
                rt[2].clone(),
            ],
        ));
    }
    Ok(FrameText::Matrix(matrix_text(&product)))
}
