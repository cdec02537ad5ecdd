//! Pieces of the worked solutions that several kinds' pages share: the DH table of a chain,
//! the step of a chain's base and tool frames, the poses of a planar arm's figure.

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::kinematics::dh::{Chain, Convention, Ends, FrameSpec, Joint, World};
use crate::kinematics::ik::{PlanarIk, Reach, wrap};
use crate::print::latex::{Notation, latex};
use crate::solution::figure::Pose;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Step};

/// The DH table of a chain: a row a link with its parameters, its joint type and variable.
pub(crate) fn dh_table(chain: &Chain, tex: &dyn Fn(&Expr) -> String) -> Block {
    let rows: Vec<Vec<Cell>> = chain
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let joint = match l.joint {
                Joint::Revolute => Msg::JointRevolute,
                Joint::Prismatic => Msg::JointPrismatic,
                Joint::Fixed => Msg::JointFixed,
            };
            vec![
                Cell::Math((i + 1).to_string()),
                Cell::Math(tex(&l.a)),
                Cell::Math(crate::print::latex::angle(&l.alpha)),
                Cell::Math(tex(&l.d)),
                Cell::Math(crate::print::latex::angle(&l.theta)),
                Cell::Words(Words::new(joint)),
                l.variable
                    .as_ref()
                    .map_or(Cell::Words(Words::new(Msg::NoVariable)), |v| {
                        Cell::Math(v.latex())
                    }),
            ]
        })
        .collect();
    // A modified (Craig) row i holds a_{i−1} and α_{i−1}, measured along x_{i−1}.
    let (a, alpha) = match chain.convention {
        Convention::Standard => ("a_i", "\\alpha_i"),
        Convention::Modified => ("a_{i-1}", "\\alpha_{i-1}"),
    };
    Block::Table {
        head: vec![
            Cell::Words(Words::new(Msg::ColLink)),
            Cell::Math(a.into()),
            Cell::Math(alpha.into()),
            Cell::Math("d_i".into()),
            Cell::Math("\\theta_i".into()),
            Cell::Words(Words::new(Msg::ColJoint)),
            Cell::Words(Words::new(Msg::ColVariable)),
        ],
        rows,
    }
}

/// The poses to draw: each branch, or, out of reach, the arm stretched towards the wrist.
pub(crate) fn figure_poses(
    ik: &PlanarIk,
    lengths: &[f64],
    xw: f64,
    yw: f64,
    phi: Option<f64>,
) -> Vec<Pose> {
    if ik.reach == Reach::Outside {
        let beta = yw.atan2(xw);
        let mut q = vec![beta, 0.0];
        if lengths.len() == 3 {
            q.push(phi.map_or(0.0, |p| wrap(p - beta)));
        }
        return vec![Pose {
            label: Words::new(Msg::ArmFigureStretched),
            joints: q,
            dashed: true,
        }];
    }
    ik.solutions
        .iter()
        .map(|(b, q)| Pose {
            label: figure_label(*b),
            joints: q.clone(),
            dashed: false,
        })
        .collect()
}

/// A figure's key for a branch (VAL's words and the notes' symbols, from the catalog).
pub(crate) fn figure_label(b: crate::kinematics::ik::Branch) -> Words {
    use crate::kinematics::ik::Branch;
    Words::new(match b {
        Branch::ElbowUp => Msg::ArmFigureAbove,
        Branch::ElbowDown => Msg::ArmFigureBelow,
        Branch::Stretched => Msg::ArmFigureStretched,
        Branch::Folded => Msg::ArmFigureFolded,
    })
}

/// The step of the base and tool frames: each matrix, how it is built, and where it sits.
pub(crate) fn ends_step(
    ends: &Ends,
    n: usize,
    world: &World,
    legend: &crate::print::latex::Legend,
    mat: &dyn Fn(&Matrix<Expr>) -> String,
) -> Option<Step> {
    if ends.is_empty() {
        return None;
    }
    let mut blocks = Vec::new();
    let frames = [
        (
            &ends.base,
            &world.base,
            "{}^{W}T_{0}".to_string(),
            Msg::EndsBase,
            Msg::EndsBaseMatrix,
        ),
        (
            &ends.tool,
            &world.tool,
            format!("{{}}^{{{n}}}T_{{t}}"),
            Msg::EndsTool,
            Msg::EndsToolMatrix,
        ),
    ];
    for (frame, shown, name, xyz_msg, matrix_msg) in frames {
        let (Some(f), Some(m)) = (frame, shown) else {
            continue;
        };
        match &f.spec {
            FrameSpec::XyzRpy { xyz, rpy } => {
                blocks.push(Block::Text(Words::new(xyz_msg).with("n", n.to_string())));
                let how = built_from(xyz, rpy, legend);
                blocks.push(Block::Math(format!("{name} = {how} = {}", mat(m))));
            }
            FrameSpec::Matrix(_) => {
                blocks.push(Block::Text(Words::new(matrix_msg).with("n", n.to_string())));
                blocks.push(Block::Math(format!("{name} = {}", mat(m))));
            }
        }
    }
    Some(Step {
        heading: Words::new(Msg::Ends),
        blocks,
    })
}

/// The LaTeX of how a frame is built from its translation and roll, pitch, yaw, leaving out
/// the factors that are the identity: `T(0, 0, 0.333)\,R_z(90^\circ)`.
fn built_from(
    xyz: &[Expr; 3],
    rpy: &[crate::algebra::angle::AngleForm; 3],
    legend: &crate::print::latex::Legend,
) -> String {
    let mut parts = Vec::new();
    if xyz.iter().any(|e| !e.is_zero()) {
        let v: Vec<String> = xyz
            .iter()
            .map(|e| latex(e, Notation::Compact, legend))
            .collect();
        parts.push(format!("T({})", v.join(", ")));
    }
    for (k, axis) in [(2, "z"), (1, "y"), (0, "x")] {
        if rpy[k] != crate::algebra::angle::AngleForm::zero() {
            parts.push(format!("R_{axis}({})", crate::print::latex::angle(&rpy[k])));
        }
    }
    if parts.is_empty() {
        "I".into()
    } else {
        parts.join("\\,")
    }
}
