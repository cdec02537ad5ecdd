//! A DH chain converted between the standard convention (link i = Rz(θi)·Tz(di)·Tx(ai)·Rx(αi))
//! and Craig's modified one (link i = Rx(α_{i−1})·Tx(a_{i−1})·Rz(θi)·Tz(di)), with the base or
//! the tool frame absorbing the transform left over at one end, and the converted problem file
//! written as TOML.
//!
//! Regrouping the standard product, with Tx(a)·Rx(α) = Rx(α)·Tx(a) (both along x):
//!
//! ```text
//! A1 ⋯ An = Rz(θ1)Tz(d1) · [Rx(α1)Tx(a1) Rz(θ2)Tz(d2)] ⋯ [Rx(α_{n−1})Tx(a_{n−1}) Rz(θn)Tz(dn)] · Tx(an)Rx(αn)
//! ```
//!
//! so modified link i+1 takes (α_i, a_i) of standard link i, modified link 1 has α0 = a0 = 0,
//! and the leftover Tx(an)·Rx(αn) is absorbed by the tool frame (composed before any tool the
//! file gives). The other way, standard link i takes (a_i, α_i) of modified link i+1, standard
//! link n has a = α = 0, and the leading Rx(α0)·Tx(a0) is absorbed by the base frame (composed
//! after any base the file gives). The whole transform base·⁰T_n·tool is unchanged, and so is a
//! Jacobian: the tool frame's origin is the same point and the world frame the same frame (the
//! DH frames in between move, which is why the ends must absorb the leftovers; without them the
//! Jacobian of the last DH frame's origin would be that of another point).
//!
//! [`convert`] proves every conversion before it returns it: the converted text is loaded again
//! and its end-effector transform (and, for a jacobian file, its Jacobian) is proven identical
//! to the original's, exactly, as canonical forms in the chains' shared angle basis, or in the
//! joint angles ([`end_effector`]) where the bases differ.
//!
//! A conversion is refused, with a located error (exit 2), for a file of a kind without a DH
//! table (only dh-forward and jacobian files have one), and for a file already in the target
//! convention (nothing to convert).

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::Poly;
use crate::kinds::Problem;
use crate::kinds::kind::{DhTable, Kept};
use crate::kinematics::dh::{Chain, Convention, Ends, Frame, FrameSpec};
use crate::print::sympy::sympy;
use crate::problem::diag::{Diagnostic, Source};

/// Why a conversion failed: bad input (exit 2) or a converted file that does not give the
/// original's transform (a failed proof, exit 1; a bug if it ever happens).
#[derive(Debug, thiserror::Error)]
pub enum ConvertError {
    /// Bad input: the file, or one that cannot be converted (exit 2).
    #[error("{0}")]
    Input(Box<Diagnostic>),
    /// The converted file does not load back, or does not give the original's result (exit 1).
    #[error("error: the converted file does not give the same {what}: {detail}\n  --> {file}\n")]
    Disproved {
        /// The problem file.
        file: String,
        /// What the converted file does not give.
        what: &'static str,
        /// How it differs.
        detail: String,
    },
    /// The proof needs a product beyond the limits of the canonical form (exit 2, as for a
    /// chain too large to solve).
    #[error(
        "error: the conversion cannot be proven: {detail}\n  --> {file}\n  = hint: see the guide, Budgets and limits\n"
    )]
    TooLarge {
        /// The problem file.
        file: String,
        /// Which limit the proof passes.
        detail: String,
    },
}

impl ConvertError {
    /// The exit code: 2 for bad input, 1 for a failed proof.
    pub fn exit_code(&self) -> u8 {
        match self {
            ConvertError::Input(_) | ConvertError::TooLarge { .. } => 2,
            ConvertError::Disproved { .. } => 1,
        }
    }
}

impl From<Diagnostic> for ConvertError {
    fn from(d: Diagnostic) -> Self {
        ConvertError::Input(Box::new(d))
    }
}

/// The raw text of a file's DH parts, to keep the author's spellings in the converted file.
#[derive(Deserialize)]
struct RawFile {
    title: String,
    kind: Spanned<String>,
    statement: Option<String>,
    robot: Option<Spanned<RawRobot>>,
    gravity: Option<RawGravity>,
}

#[derive(Deserialize)]
struct RawGravity {
    vector: Option<Vec<String>>,
}

#[derive(Deserialize)]
struct RawRobot {
    name: Option<String>,
    convention: Option<Spanned<String>>,
    base: Option<RawFrame>,
    tool: Option<RawFrame>,
    links: Vec<RawLink>,
}

#[derive(Clone, Deserialize)]
struct RawFrame {
    xyz: Option<Vec<String>>,
    rpy: Option<Vec<String>>,
    matrix: Option<Vec<Vec<String>>>,
}

#[derive(Clone, Deserialize)]
struct RawLink {
    joint: String,
    a: String,
    alpha: String,
    d: String,
    theta: String,
    /// A dynamics file's inertial data, written back as TOML values (`inertia` is three
    /// entries or three rows).
    mass: Option<String>,
    com: Option<Vec<String>>,
    inertia: Option<toml::Value>,
}

/// A frame to write: its keys as text.
#[derive(Clone, Debug, PartialEq)]
enum FrameText {
    XyzRpy([String; 3], [String; 3]),
    Matrix(Vec<Vec<String>>),
}

/// The converted problem: its TOML text and what the ends absorbed.
#[derive(Clone, Debug)]
pub struct Converted {
    /// The converted problem file.
    pub text: String,
    /// The convention converted to.
    pub to: Convention,
    /// The absorbed transform in the problem syntax, `Tx(a6)·Rx(alpha6)`, if one was not the
    /// identity.
    pub absorbed: Option<String>,
}

fn word(c: Convention) -> &'static str {
    match c {
        Convention::Standard => "standard",
        Convention::Modified => "modified",
    }
}

/// Converts the problem file `text` (named `file` in diagnostics and in the converted
/// statement, by its last component) to the convention `to`, and proves the result.
pub fn convert(file: &str, text: &str, to: Convention) -> Result<Converted, ConvertError> {
    let src = Source { file, text };
    let problem = crate::kinds::parse(file, text)?;
    let table = match problem.dh_table() {
        Some(t) => t,
        None => {
            #[derive(Deserialize)]
            struct KindOnly {
                kind: Spanned<String>,
            }
            let k: KindOnly =
                toml::from_str(text).map_err(|e| Diagnostic::file(file, e.to_string()))?;
            let kind = k.kind.get_ref();
            return Err(src
                .error(
                    k.kind.span(),
                    format!("a file of kind `{kind}` has no DH table to convert"),
                )
                .field("kind")
                .expected(format!(
                    "a file of a kind with a DH table: {}",
                    crate::kinds::converted_kinds().join(", ")
                ))
                .hint("only the [robot] table of dh-forward, jacobian and dynamics files has a convention")
                .into());
        }
    };
    let (chain, ends) = (table.chain, table.ends);
    let raw: RawFile = toml::from_str(text).map_err(|e| Diagnostic::file(file, e.to_string()))?;
    let Some(robot) = raw.robot.as_ref() else {
        return Err(Diagnostic::file(file, "the file has no [robot] table").into());
    };
    if chain.convention == to {
        let span = robot
            .get_ref()
            .convention
            .as_ref()
            .map_or(robot.span(), |c| c.span());
        let other = match to {
            Convention::Standard => Convention::Modified,
            Convention::Modified => Convention::Standard,
        };
        return Err(src
            .error(
                span,
                format!(
                    "the table is already in the {} convention: nothing needs converting",
                    word(to)
                ),
            )
            .field("robot.convention")
            .expected(format!(
                "a table in the other convention ({}) to convert to {}",
                word(other),
                word(to)
            ))
            .hint(match to {
                Convention::Standard => "`convention` is \"standard\" when omitted; to get Craig's table write `--to modified`",
                Convention::Modified => "to get the standard table write `--to standard`",
            })
            .into());
    }
    let r = robot.get_ref();
    let n = r.links.len();
    let too_large = |detail: String| ConvertError::TooLarge {
        file: file.to_string(),
        detail,
    };
    let zero = || "0".to_string();
    let (links, base, tool, absorbed) = match to {
        Convention::Modified => {
            // Modified link i+1 takes (a_i, α_i) of standard link i.
            let mut links = Vec::with_capacity(n);
            for i in 0..n {
                let mut l = r.links[i].clone();
                let (a, alpha) = if i == 0 {
                    (zero(), zero())
                } else {
                    (r.links[i - 1].a.clone(), r.links[i - 1].alpha.clone())
                };
                l.a = a;
                l.alpha = alpha;
                links.push(l);
            }
            let last = &chain.links[n - 1];
            let (a, alpha) = (&r.links[n - 1].a, &r.links[n - 1].alpha);
            let trivial = last.a.is_zero() && last.alpha == AngleForm::zero();
            let tool = if trivial {
                r.tool.clone().map(|f| frame_text(&f))
            } else {
                Some(
                    tool_after(
                        &last.a,
                        &last.alpha,
                        a,
                        alpha,
                        ends.tool.as_ref(),
                        r.tool.as_ref(),
                    )
                    .map_err(too_large)?,
                )
            };
            let absorbed = (!trivial).then(|| pair(&last.a, &last.alpha, a, alpha, false));
            (
                links,
                r.base.clone().map(|f| frame_text(&f)),
                tool,
                absorbed,
            )
        }
        Convention::Standard => {
            // Standard link i takes (a_i, α_i) of modified link i+1.
            let mut links = Vec::with_capacity(n);
            for i in 0..n {
                let mut l = r.links[i].clone();
                let (a, alpha) = if i + 1 == n {
                    (zero(), zero())
                } else {
                    (r.links[i + 1].a.clone(), r.links[i + 1].alpha.clone())
                };
                l.a = a;
                l.alpha = alpha;
                links.push(l);
            }
            let first = &chain.links[0];
            let (a, alpha) = (&r.links[0].a, &r.links[0].alpha);
            let trivial = first.a.is_zero() && first.alpha == AngleForm::zero();
            let base = if trivial {
                r.base.clone().map(|f| frame_text(&f))
            } else {
                Some(
                    base_before(
                        &first.a,
                        &first.alpha,
                        a,
                        alpha,
                        ends.base.as_ref(),
                        r.base.as_ref(),
                    )
                    .map_err(too_large)?,
                )
            };
            let absorbed = (!trivial).then(|| pair(&first.a, &first.alpha, a, alpha, true));
            (
                links,
                base,
                r.tool.clone().map(|f| frame_text(&f)),
                absorbed,
            )
        }
    };
    // A dynamics file's links carry their inertial data in their own frames, which move.
    let mut links = links;
    if let Some(bodies) = table.bodies {
        for (i, l) in links.iter_mut().enumerate() {
            let (a, alpha, forward) = match to {
                // Modified {i} = standard {i}·(Tx(a_i)·Rx(α_i))⁻¹, with standard link i's a, α.
                Convention::Modified => (&chain.links[i].a, &chain.links[i].alpha, true),
                // Standard {i} = modified {i}·Tx(a)·Rx(α), with modified link i+1's a, α.
                Convention::Standard if i + 1 < n => {
                    (&chain.links[i + 1].a, &chain.links[i + 1].alpha, false)
                }
                Convention::Standard => continue,
            };
            if a.is_zero() && *alpha == AngleForm::zero() {
                continue;
            }
            let raw = &r.links[i];
            let (com, inertia) = rebased(&bodies[i], a, alpha, forward, raw).map_err(too_large)?;
            l.com = Some(com);
            l.inertia = Some(inertia);
        }
    }
    let name = std::path::Path::new(file)
        .file_name()
        .map_or_else(|| file.to_string(), |f| f.to_string_lossy().into_owned());
    let from = word(chain.convention);
    let note = match (&absorbed, to) {
        (Some((_, t)), Convention::Modified) => format!(
            "The tool frame absorbs the transform left over at the end of the standard chain, ${t}$."
        ),
        (Some((_, t)), Convention::Standard) => format!(
            "The base frame absorbs the transform at the start of the modified chain, ${t}$."
        ),
        (None, Convention::Modified) => "The transform left over at the end of the standard chain is the identity (its last link has a = 0 and α = 0): nothing is absorbed.".to_string(),
        (None, Convention::Standard) => "The transform at the start of the modified chain is the identity (its first link has a = 0 and α = 0): nothing is absorbed.".to_string(),
    };
    let mut statement = format!(
        "Converted from the {from} DH table of `{name}` to the {} (Craig's) convention by `kinematex convert`: the end-effector transform is the same. {note}",
        word(to)
    );
    if to == Convention::Standard {
        statement = format!(
            "Converted from the {from} (Craig's) DH table of `{name}` to the standard convention by `kinematex convert`: the end-effector transform is the same. {note}"
        );
    }
    if table.bodies.is_some() {
        statement.push_str(" Each link's centre of mass and inertia tensor are written in its frame of the new convention (standard frame $\\lbrace i \\rbrace$ is modified frame $\\lbrace i \\rbrace$ moved by $T_x(a_i)\\thinspace R_x(\\alpha_i)$, with standard link $i$'s $a_i$ and $\\alpha_i$), and gravity stays in the world frame: the joint torques are the same.");
    }
    if let Some(s) = &raw.statement {
        // The original statement describes the original table: quoted as such.
        let quoted: Vec<String> = s
            .trim_end()
            .lines()
            .map(|l| {
                if l.is_empty() {
                    ">".to_string()
                } else {
                    format!("> {l}")
                }
            })
            .collect();
        statement = format!(
            "{statement}\n\nThe statement of the original file, about its {from} table:\n\n{}",
            quoted.join("\n")
        );
    }
    // A title that already names a convention (a file converted before) has it replaced.
    let bare = ["standard", "modified"]
        .iter()
        .find_map(|w| raw.title.strip_suffix(&format!(" ({w} DH)")))
        .unwrap_or(&raw.title);
    let title = format!("{bare} ({} DH)", word(to));
    let out = write_toml(
        &title,
        raw.kind.get_ref(),
        &statement,
        r.name.as_deref(),
        to,
        base.as_ref(),
        tool.as_ref(),
        &links,
        raw.gravity.as_ref().and_then(|g| g.vector.as_deref()),
    );
    // The proof: the converted file loads and gives the same end effector (and Jacobian).
    let back = crate::kinds::parse(&name, &out).map_err(|d| ConvertError::Disproved {
        file: file.to_string(),
        what: "problem: it does not load",
        detail: d.to_string(),
    })?;
    same(file, &problem, &back)?;
    Ok(Converted {
        text: out,
        to,
        absorbed: absorbed.map(|(text, _)| text),
    })
}

/// Reads a problem file and converts it ([`convert`]).
pub fn convert_file(path: &std::path::Path, to: Convention) -> Result<Converted, ConvertError> {
    let text = crate::problem::read_problem(path)?;
    convert(&path.display().to_string(), &text, to)
}

/// Proves two DH problems give the same end-effector transform (and, for jacobian files, the
/// same Jacobian), exactly: in the chains' angle basis when both chains have the same one (a
/// conversion keeps the twists between the joints, so it usually does; there a long planar
/// chain stays small), else in the joint angles themselves.
fn same(file: &str, a: &Problem, b: &Problem) -> Result<(), ConvertError> {
    let disproved = |what: &'static str, detail: String| ConvertError::Disproved {
        file: file.to_string(),
        what,
        detail,
    };
    let too_large = |e: ProductError| ConvertError::TooLarge {
        file: file.to_string(),
        detail: e.to_string(),
    };
    let (ta, tb) = match (in_basis(a), in_basis(b)) {
        (Some(Ok((ba, ta))), Some(Ok((bb, tb)))) if ba == bb => (ta, tb),
        (Some(Err(e)), _) | (_, Some(Err(e))) => return Err(too_large(e)),
        _ => match (end_effector(a), end_effector(b)) {
            (Some(Ok(x)), Some(Ok(y))) => (x, y),
            (Some(Err(e)), _) | (_, Some(Err(e))) => return Err(too_large(e)),
            _ => {
                return Err(disproved(
                    "end-effector transform",
                    "not a DH problem".into(),
                ));
            }
        },
    };
    if let Some((i, j)) = first_difference(&ta, &tb) {
        return Err(disproved(
            "end-effector transform",
            format!("entry ({}, {}) differs", i + 1, j + 1),
        ));
    }
    match (a.kept(), b.kept()) {
        (Some(Ok(ka)), Some(Ok(kb))) => {
            for (x, y) in ka.iter().zip(&kb) {
                match (x, y) {
                    (Kept::Matrix(what, ma), Kept::Matrix(_, mb)) => {
                        if let Some((i, k)) = first_difference(ma, mb) {
                            return Err(disproved(
                                what,
                                format!("entry ({}, {}) differs", i + 1, k + 1),
                            ));
                        }
                    }
                    (Kept::Torques(ta), Kept::Torques(tb)) => {
                        if let Some(k) = (0..ta.len()).find(|&k| tb.get(k) != Some(&ta[k])) {
                            return Err(disproved(
                                "joint torques",
                                format!("the torque of joint {} differs", k + 1),
                            ));
                        }
                    }
                    _ => return Err(disproved("problem", "its kind changed".into())),
                }
            }
        }
        (Some(Err(detail)), _) | (_, Some(Err(detail))) => {
            return Err(ConvertError::TooLarge {
                file: file.to_string(),
                detail,
            });
        }
        _ => {}
    }
    Ok(())
}

/// The chain's angle basis and T = base·⁰T_n·tool canonical in it.
fn in_basis(
    p: &Problem,
) -> Option<Result<(crate::kinematics::basis::Basis, Matrix<Poly>), ProductError>> {
    let DhTable { chain, ends, .. } = p.dh_table()?;
    Some(
        chain
            .forward()
            .and_then(|f| Ok((f.basis.clone(), f.world(ends)?.canonical_basis))),
    )
}

fn first_difference(a: &Matrix<Poly>, b: &Matrix<Poly>) -> Option<(usize, usize)> {
    if a.shape() != b.shape() {
        return Some((0, 0));
    }
    (0..a.rows())
        .flat_map(|i| (0..a.cols()).map(move |j| (i, j)))
        .find(|&(i, j)| a.get(i, j) != b.get(i, j))
}

/// The end-effector transform T = base·⁰T_n·tool of a dh-forward or jacobian problem, in
/// canonical form in the joint angles (so that two conventions, whose angle bases differ,
/// compare entry by entry); `None` for a problem of another kind.
pub fn end_effector(p: &Problem) -> Option<Result<Matrix<Poly>, ProductError>> {
    let DhTable { chain, ends, .. } = p.dh_table()?;
    Some(whole(chain, ends))
}

fn whole(chain: &Chain, ends: &Ends) -> Result<Matrix<Poly>, ProductError> {
    let mut t = match &ends.base {
        Some(b) => b.matrix().expand()?,
        None => Matrix::<Poly>::identity(4),
    };
    for l in &chain.links {
        t = t.mul(&l.matrix(chain.convention).expand()?)?;
    }
    if let Some(f) = &ends.tool {
        t = t.mul(&f.matrix().expand()?)?;
    }
    Ok(t)
}

/// The absorbed screw along x, as text in the problem syntax (`Tx(a6)·Rx(90deg)`) and in
/// LaTeX for the statement, its identity factor left out: Rx(α)·Tx(a) at the base
/// (`base_side`), Tx(a)·Rx(α) at the tool.
fn pair(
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

fn frame_text(f: &RawFrame) -> FrameText {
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
fn text_of(p: &Poly, candidates: &[&str]) -> String {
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

fn angle_text(f: &AngleForm, candidates: &[&str]) -> String {
    for c in candidates {
        if crate::algebra::lower::angle(c).ok().as_ref() == Some(f) {
            return (*c).to_string();
        }
    }
    f.sympy()
}

/// The rows of a frame's matrix as text, compacted.
fn matrix_text(m: &Matrix<Poly>) -> Vec<Vec<String>> {
    m.compact()
        .to_rows()
        .iter()
        .map(|r| r.iter().map(sympy).collect())
        .collect()
}

/// The product of two frames' matrices, expanded (4×4 of a few terms each).
fn product(a: &Frame, b: &Frame) -> Result<Matrix<Poly>, String> {
    let x = a.matrix().expand().map_err(|e| e.to_string())?;
    let y = b.matrix().expand().map_err(|e| e.to_string())?;
    x.mul(&y).map_err(|e| e.to_string())
}

/// Tx(a)·Rx(α) as a frame.
fn along_x(a: &Expr, alpha: &AngleForm) -> Frame {
    Frame::xyz_rpy(
        [a.clone(), Expr::int(0), Expr::int(0)],
        [alpha.clone(), AngleForm::zero(), AngleForm::zero()],
    )
}

/// The tool frame Tx(a)·Rx(α)·E, E the tool the file gives (if any).
fn tool_after(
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
fn base_before(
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

fn quoted(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

fn list(v: &[String]) -> String {
    let items: Vec<String> = v.iter().map(|s| quoted(s)).collect();
    format!("[{}]", items.join(", "))
}

fn frame_toml(out: &mut String, table: &str, f: &FrameText) {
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
fn write_toml(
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
fn rebased(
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

#[cfg(test)]
mod tests {
    use super::*;

    const TWO_R: &str = r#"title = "2R"
kind = "dh-forward"
[robot]
[[robot.links]]
joint = "revolute"
a = "L1"
alpha = "0"
d = "0"
theta = "theta1"
[[robot.links]]
joint = "revolute"
a = "L2"
alpha = "90deg"
d = "0"
theta = "theta2"
"#;

    #[test]
    fn standard_to_modified_moves_the_last_link_into_the_tool() {
        let c = convert("2r.toml", TWO_R, Convention::Modified).unwrap();
        assert_eq!(c.absorbed.as_deref(), Some("Tx(L2)·Rx(90deg)"));
        assert!(
            c.text.contains(
                "[robot.tool]\nxyz = [\"L2\", \"0\", \"0\"]\nrpy = [\"90deg\", \"0\", \"0\"]\n"
            ),
            "{}",
            c.text
        );
        // Back to standard: the base absorbs nothing (link 1 of the modified table has a = α = 0).
        let back = convert("2r-m.toml", &c.text, Convention::Standard).unwrap();
        assert_eq!(back.absorbed, None);
        let p0 = crate::kinds::parse("a", TWO_R).unwrap();
        let p2 = crate::kinds::parse("b", &back.text).unwrap();
        assert_eq!(
            end_effector(&p0).unwrap().unwrap(),
            end_effector(&p2).unwrap().unwrap()
        );
    }

    #[test]
    fn a_given_tool_is_composed_after_the_leftover() {
        // With a roll-only tool the form stays xyz/rpy; with a yaw it becomes a matrix.
        for (rpy, matrix) in [
            ("[\"10deg\", \"0\", \"0\"]", false),
            ("[\"0\", \"0\", \"30deg\"]", true),
        ] {
            let tool =
                format!("[robot]\n[robot.tool]\nxyz = [\"0.1\", \"0.2\", \"d6\"]\nrpy = {rpy}\n");
            let text = TWO_R.replacen("[robot]\n", &tool, 1);
            let c = convert("t.toml", &text, Convention::Modified).unwrap();
            assert_eq!(c.text.contains("matrix = ["), matrix, "{}", c.text);
            let back = convert("t-m.toml", &c.text, Convention::Standard).unwrap();
            let p0 = crate::kinds::parse("a", &text).unwrap();
            let p2 = crate::kinds::parse("b", &back.text).unwrap();
            assert_eq!(
                end_effector(&p0).unwrap().unwrap(),
                end_effector(&p2).unwrap().unwrap()
            );
        }
    }

    #[test]
    fn a_given_base_keeps_its_form() {
        let text = TWO_R
            .replacen("[robot]\n", "[robot]\nconvention = \"modified\"\n[robot.base]\nxyz = [\"0\", \"0\", \"0.333\"]\nrpy = [\"0\", \"0\", \"90deg\"]\n", 1)
            .replacen("a = \"L1\"\nalpha = \"0\"", "a = \"a0\"\nalpha = \"-90deg\"", 1);
        let c = convert("b.toml", &text, Convention::Standard).unwrap();
        assert_eq!(c.absorbed.as_deref(), Some("Rx(-90deg)·Tx(a0)"));
        // B·Rx(α0)·Tx(a0): the translation gains a0 along the base's x axis (y of the world).
        assert!(
            c.text.contains("[robot.base]\nxyz = [\"0\", \"a0\", \"0.333\"]\nrpy = [\"-90deg\", \"0\", \"90deg\"]\n"),
            "{}",
            c.text
        );
    }

    #[test]
    fn a_long_planar_chain_is_proven_in_its_angle_basis() {
        // In the joint angles the product of 60 planar links would hold 2^59 terms; in the
        // chain's angle basis, which both conventions share, it is small.
        let mut text = String::from("title = \"t\"\nkind = \"dh-forward\"\n[robot]\n");
        for i in 1..=60 {
            text.push_str(&format!(
                "[[robot.links]]\njoint = \"revolute\"\na = \"L{i}\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"t{i}\"\n"
            ));
        }
        let c = convert("long.toml", &text, Convention::Modified).unwrap();
        assert_eq!(c.absorbed.as_deref(), Some("Tx(L60)"));
        let back = convert("long-m.toml", &c.text, Convention::Standard).unwrap();
        assert_eq!(back.absorbed, None);
    }
}
