//! The `[robot]` table of the kinds that take a DH chain (dh-forward, jacobian, dynamics,
//! ik-spatial) and its checks, located in the file.

use serde::Deserialize;
use toml::Spanned;

use strum::VariantNames;

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Ends, Frame, FrameSpec, Joint, Link};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::{angle_field, nearest, value_field};

/// The most links a chain may have; larger chains are refused before any expansion.
pub(crate) const MAX_LINKS: usize = 500;

/// The `[robot]` table, shared by every kind that takes a DH chain (dh-forward, jacobian,
/// dynamics); its rows are dh-forward's, or a kind's own rows that hold the DH parameters and
/// more ([`DhRow`]).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Robot<L = LinkRow> {
    pub(crate) name: Option<String>,
    convention: Option<Spanned<String>>,
    /// The pose of DH frame {0} in the world frame.
    base: Option<Spanned<FrameRow>>,
    /// The pose of the tool frame in the last DH frame {n}.
    tool: Option<Spanned<FrameRow>>,
    pub(crate) links: Spanned<Vec<L>>,
}

/// A row of the DH table: its joint type and four parameters, each with its place in the file.
pub(crate) trait DhRow {
    fn joint(&self) -> &Spanned<String>;
    fn a(&self) -> &Spanned<String>;
    fn alpha(&self) -> &Spanned<String>;
    fn d(&self) -> &Spanned<String>;
    fn theta(&self) -> &Spanned<String>;
}

impl DhRow for LinkRow {
    fn joint(&self) -> &Spanned<String> {
        &self.joint
    }
    fn a(&self) -> &Spanned<String> {
        &self.a
    }
    fn alpha(&self) -> &Spanned<String> {
        &self.alpha
    }
    fn d(&self) -> &Spanned<String> {
        &self.d
    }
    fn theta(&self) -> &Spanned<String> {
        &self.theta
    }
}

/// The rows of a frame's `matrix`, each entry with its place in the file.
pub(crate) type Cells = Spanned<Vec<Spanned<Vec<Spanned<String>>>>>;

/// A `[robot.base]` or `[robot.tool]` table: `xyz` and/or `rpy`, or `matrix`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FrameRow {
    xyz: Option<Spanned<Vec<Spanned<String>>>>,
    rpy: Option<Spanned<Vec<Spanned<String>>>>,
    matrix: Option<Cells>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct LinkRow {
    joint: Spanned<String>,
    a: Spanned<String>,
    alpha: Spanned<String>,
    d: Spanned<String>,
    theta: Spanned<String>,
}

impl Robot {
    /// Where the table of links is.
    pub(crate) fn links_span(&self) -> std::ops::Range<usize> {
        self.links.span()
    }

    /// Where a field of link `i` (counted from 0) is written: `joint`, `a`, `alpha`, `d` or
    /// `theta`.
    pub(crate) fn field_span(&self, i: usize, field: &str) -> Option<std::ops::Range<usize>> {
        let row = self.links.get_ref().get(i)?;
        Some(match field {
            "joint" => row.joint.span(),
            "a" => row.a.span(),
            "alpha" => row.alpha.span(),
            "d" => row.d.span(),
            "theta" => row.theta.span(),
            _ => return None,
        })
    }
}

fn path_of(i: usize, field: &str) -> String {
    format!("robot.links[{}].{field}", i + 1)
}

/// The chain of a `[robot]` table, checked row by row (diagnostics name `robot.links[i]`).
pub(crate) fn robot_chain<L: DhRow>(src: &Source, robot: &Robot<L>) -> Result<Chain, Diagnostic> {
    let convention = match &robot.convention {
        None => Convention::Standard,
        Some(c) => match c.get_ref().parse::<Convention>() {
            Ok(c) => c,
            Err(_) => {
                let other = c.get_ref().as_str();
                return Err(src
                    .error(c.span(), format!("unknown convention `{other}`"))
                    .field("robot.convention")
                    .expected("\"standard\" (A = Rz(θ)·Tz(d)·Tx(a)·Rx(α)) or \"modified\" (Craig: A = Rx(α)·Tx(a)·Rz(θ)·Tz(d))")
                    .maybe_hint(nearest(other, Convention::VARIANTS).map(|n| format!("did you mean `{n}`?"))));
            }
        },
    };
    let rows = robot.links.get_ref();
    if rows.is_empty() {
        return Err(src
            .error(robot.links.span(), "the robot has no links")
            .field("robot.links")
            .expected("at least one [[robot.links]] table"));
    }
    if rows.len() > MAX_LINKS {
        return Err(src
            .error(
                robot.links.span(),
                format!(
                    "the robot has {} links; at most {MAX_LINKS} are accepted",
                    rows.len()
                ),
            )
            .field("robot.links")
            .expected(format!("at most {MAX_LINKS} links")));
    }
    let mut links: Vec<Link> = Vec::with_capacity(rows.len());
    for (i, row) in rows.iter().enumerate() {
        let path = |field: &str| path_of(i, field);
        let joint = match row.joint().get_ref().parse::<Joint>() {
            Ok(j) => j,
            Err(_) => {
                let other = row.joint().get_ref().as_str();
                return Err(src
                    .error(row.joint().span(), format!("unknown joint type `{other}`"))
                    .field(path("joint"))
                    .expected("\"revolute\", \"prismatic\" or \"fixed\"")
                    .maybe_hint(
                        nearest(other, Joint::VARIANTS).map(|n| format!("did you mean `{n}`?")),
                    ));
            }
        };
        let a = value_field(src, row.a(), &path("a"))?;
        let alpha = angle_field(src, row.alpha(), &path("alpha"))?;
        let d = value_field(src, row.d(), &path("d"))?;
        let theta = angle_field(src, row.theta(), &path("theta"))?;
        let link = Link::new(joint, a, alpha, d, theta).map_err(|e| {
            let span = if e.field == "theta" {
                row.theta().span()
            } else {
                row.d().span()
            };
            let expected = if e.field == "theta" {
                "for a revolute joint, an angle with one symbol, its variable: \"theta1\" or \"q2 - 90deg\""
            } else {
                "for a prismatic joint, a length with one symbol, its variable: \"d3\" or \"d3 + 0.1\""
            };
            src.error(span, e.message)
                .field(path(e.field))
                .expected(expected)
                .maybe_hint(e.hint)
        })?;
        if let Some(v) = &link.variable
            && let Some(k) = links.iter().position(|l| l.variable.as_ref() == Some(v))
        {
            let span = if link.joint == Joint::Prismatic {
                row.d().span()
            } else {
                row.theta().span()
            };
            return Err(src
                .error(
                    span,
                    format!("`{v}` is already the variable of link {}", k + 1),
                )
                .field(path(if link.joint == Joint::Prismatic {
                    "d"
                } else {
                    "theta"
                }))
                .expected("a variable of its own for each joint")
                .hint("each joint has its own variable: theta1, theta2, …"));
        }
        links.push(link);
    }
    // A joint variable may not also be a constant parameter (of its own or another link).
    let vars: Vec<_> = links.iter().filter_map(|l| l.variable.clone()).collect();
    for (i, (l, row)) in links.iter().zip(rows).enumerate() {
        let theta_syms: Vec<_> = l.theta.terms().iter().map(|(s, _)| s.clone()).collect();
        let alpha_syms: Vec<_> = l.alpha.terms().iter().map(|(s, _)| s.clone()).collect();
        let fields = [
            ("a", row.a(), l.a.symbols(), true),
            ("alpha", row.alpha(), alpha_syms, true),
            ("d", row.d(), l.d.symbols(), l.joint != Joint::Prismatic),
            ("theta", row.theta(), theta_syms, l.joint != Joint::Revolute),
        ];
        for (name, spanned, syms, constant) in fields {
            if !constant {
                continue;
            }
            if let Some(v) = syms.iter().find(|s| vars.contains(s)) {
                return Err(src
                    .error(
                        spanned.span(),
                        format!(
                            "`{v}` is a joint variable but appears as a constant in link {}",
                            i + 1
                        ),
                    )
                    .field(path_of(i, name))
                    .expected("constants whose names are not joint variables")
                    .hint("give constant parameters names of their own (a1, d2, alpha3)"));
            }
        }
    }
    Ok(Chain { convention, links })
}

/// The base and tool frames of a `[robot]` table, checked (diagnostics name `robot.base.xyz[2]`,
/// `robot.tool.matrix[1][3]`, counted from 1). A frame that is exactly the identity is kept: it
/// changes nothing, but the page shows what the file says.
pub(crate) fn robot_ends<L>(
    src: &Source,
    robot: &Robot<L>,
    chain: &Chain,
) -> Result<Ends, Diagnostic> {
    let vars = chain.variables();
    let base = match &robot.base {
        Some(row) => Some(frame(src, row, "base", &vars)?),
        None => None,
    };
    let tool = match &robot.tool {
        Some(row) => Some(frame(src, row, "tool", &vars)?),
        None => None,
    };
    Ok(Ends { base, tool })
}

const FRAME_KEYS: &str = "`xyz = [\"x\", \"y\", \"z\"]` and/or `rpy = [\"roll\", \"pitch\", \"yaw\"]`, or `matrix = [[…4 entries…], …4 rows…]`";

/// A frame's entry may not use a joint variable: the base and tool are fixed.
fn no_joint_variable(
    src: &Source,
    v: &Spanned<String>,
    symbols: Vec<Symbol>,
    vars: &[Symbol],
    field: &str,
) -> Result<(), Diagnostic> {
    if let Some(q) = symbols.iter().find(|s| vars.contains(s)) {
        return Err(src
            .error(
                v.span(),
                format!("`{q}` is a joint variable, but the base and tool frames are fixed"),
            )
            .field(field)
            .expected("constants: numbers or parameter names that are not joint variables")
            .hint("a frame that moves with a joint is a link: add it to [[robot.links]]"));
    }
    Ok(())
}

/// Three entries of `xyz` or `rpy`.
fn triple<'a>(
    src: &Source,
    v: &'a Spanned<Vec<Spanned<String>>>,
    field: &str,
    what: &str,
) -> Result<&'a [Spanned<String>], Diagnostic> {
    let n = v.get_ref().len();
    if n != 3 {
        return Err(src
            .error(v.span(), format!("`{field}` has {n} entries; it takes 3"))
            .field(field)
            .expected(what.to_string())
            .hint("write all three, with \"0\" for the ones that are zero"));
    }
    Ok(v.get_ref())
}

fn frame(
    src: &Source,
    row: &Spanned<FrameRow>,
    name: &str,
    vars: &[Symbol],
) -> Result<Frame, Diagnostic> {
    let r = row.get_ref();
    let parts = FrameParts {
        xyz: r.xyz.as_ref(),
        rpy: r.rpy.as_ref(),
        matrix: r.matrix.as_ref(),
        span: row.span(),
    };
    frame_from(
        src,
        &parts,
        &format!("robot.{name}"),
        vars,
        LastRow::Required,
    )
}

/// The keys of a table that gives a pose (a base or tool frame, an inverse-kinematics
/// target) and where the table is.
pub(crate) struct FrameParts<'a> {
    pub(crate) xyz: Option<&'a Spanned<Vec<Spanned<String>>>>,
    pub(crate) rpy: Option<&'a Spanned<Vec<Spanned<String>>>>,
    pub(crate) matrix: Option<&'a Cells>,
    pub(crate) span: std::ops::Range<usize>,
}

/// Whether a pose's `matrix` must give its last row `0 0 0 1` or may leave it out.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum LastRow {
    Required,
    Optional,
}

/// A pose from `xyz` and/or `rpy`, or `matrix` (diagnostics name `table.xyz[2]`,
/// `table.matrix[1][3]`, counted from 1), with no joint variable of `vars` in it.
pub(crate) fn frame_from(
    src: &Source,
    r: &FrameParts,
    table: &str,
    vars: &[Symbol],
    last_row: LastRow,
) -> Result<Frame, Diagnostic> {
    if let Some(m) = r.matrix {
        if r.xyz.is_some() || r.rpy.is_some() {
            return Err(src
                .error(
                    m.span(),
                    format!("[{table}] gives both `matrix` and `xyz`/`rpy`"),
                )
                .field(format!("{table}.matrix"))
                .expected(format!("one way of giving the frame: {FRAME_KEYS}"))
                .hint("keep `matrix`, or remove it and keep `xyz`/`rpy`"));
        }
        return matrix_frame(src, m, table, vars, last_row);
    }
    if r.xyz.is_none() && r.rpy.is_none() {
        return Err(src
            .error(r.span.clone(), format!("[{table}] gives no transform"))
            .field(table.to_string())
            .expected(FRAME_KEYS)
            .hint(format!("remove [{table}] if the frame is the identity")));
    }
    let zero = || Expr::int(0);
    let mut xyz = [zero(), zero(), zero()];
    if let Some(v) = r.xyz {
        let field = format!("{table}.xyz");
        for (k, e) in triple(
            src,
            v,
            &field,
            "three expressions, the translation x, y, z: [\"0\", \"0\", \"0.333\"]",
        )?
        .iter()
        .enumerate()
        {
            let f = format!("{field}[{}]", k + 1);
            let x = value_field(src, e, &f)?;
            no_joint_variable(src, e, x.symbols(), vars, &f)?;
            xyz[k] = x;
        }
    }
    let z = crate::algebra::angle::AngleForm::zero;
    let mut rpy = [z(), z(), z()];
    if let Some(v) = r.rpy {
        let field = format!("{table}.rpy");
        for (k, e) in triple(src, v, &field, "three angles, roll (about x), pitch (about y), yaw (about z): [\"0\", \"0\", \"90deg\"]")?.iter().enumerate() {
            let f = format!("{field}[{}]", k + 1);
            let a = angle_field(src, e, &f)?;
            no_joint_variable(src, e, a.terms().iter().map(|(s, _)| s.clone()).collect(), vars, &f)?;
            rpy[k] = a;
        }
    }
    Ok(Frame::xyz_rpy(xyz, rpy))
}

fn matrix_frame(
    src: &Source,
    m: &Cells,
    table: &str,
    vars: &[Symbol],
    last_row: LastRow,
) -> Result<Frame, Diagnostic> {
    let field = format!("{table}.matrix");
    let expected = match last_row {
        LastRow::Required => {
            "a 4×4 homogeneous transform: 4 rows of 4 expressions, [R p; 0 0 0 1] with R a rotation"
        }
        LastRow::Optional => {
            "a homogeneous transform: 3 or 4 rows of 4 expressions, [R p] or [R p; 0 0 0 1] with R a rotation"
        }
    };
    let rows = m.get_ref();
    if rows.len() != 4 && !(last_row == LastRow::Optional && rows.len() == 3) {
        return Err(src
            .error(
                m.span(),
                format!(
                    "the matrix has {} rows; it takes {}",
                    rows.len(),
                    match last_row {
                        LastRow::Required => "4",
                        LastRow::Optional => "3 or 4",
                    }
                ),
            )
            .field(field)
            .expected(expected)
            .hint("write the last row too: [\"0\", \"0\", \"0\", \"1\"]"));
    }
    let mut out: Vec<Vec<Expr>> = Vec::with_capacity(4);
    for (i, row) in rows.iter().enumerate() {
        if row.get_ref().len() != 4 {
            return Err(src
                .error(
                    row.span(),
                    format!(
                        "row {} has {} entries; it takes 4",
                        i + 1,
                        row.get_ref().len()
                    ),
                )
                .field(format!("{field}[{}]", i + 1))
                .expected(expected));
        }
        let mut r = Vec::with_capacity(4);
        for (j, e) in row.get_ref().iter().enumerate() {
            let f = format!("{field}[{}][{}]", i + 1, j + 1);
            let x = value_field(src, e, &f)?;
            no_joint_variable(src, e, x.symbols(), vars, &f)?;
            if i == 3 {
                let want = i64::from(j == 3);
                if x.expand().ok() != Some(crate::algebra::poly::Poly::int(want)) {
                    return Err(src
                        .error(e.span(), format!("the last row of a homogeneous transform is 0 0 0 1, and this entry is not {want}"))
                        .field(f)
                        .expected(expected)
                        .hint("the last row is [\"0\", \"0\", \"0\", \"1\"]"));
                }
            }
            r.push(x);
        }
        out.push(r);
    }
    if out.len() == 3 {
        out.push(vec![Expr::int(0), Expr::int(0), Expr::int(0), Expr::int(1)]);
    }
    let matrix = Matrix::from_rows(out);
    rotation_check(src, m, &field, &matrix)?;
    Ok(Frame {
        spec: FrameSpec::Matrix(matrix),
    })
}

/// The rotation part of a frame's matrix must be a rotation: RᵀR = I exactly and det R = 1.
fn rotation_check(
    src: &Source,
    m: &Cells,
    field: &str,
    matrix: &Matrix<Expr>,
) -> Result<(), Diagnostic> {
    use crate::algebra::poly::Poly;
    let refuse = |message: String| {
        src.error(m.span(), message)
            .field(field.to_string())
            .expected("a rotation in the upper-left 3×3 block: orthonormal columns (RᵀR = I, exactly) and det R = 1")
            .hint("decimals are exact here, so 0.7071 is not √2/2: write \"sqrt(2)/2\", or give the frame by `xyz` and `rpy`")
    };
    let too_large = |_| refuse("the rotation part is too large to check exactly".into());
    let r = Matrix::from_fn(3, 3, |i, j| matrix.get(i, j).clone())
        .expand()
        .map_err(too_large)?;
    let rtr = r
        .transpose()
        .mul(&r)
        .map_err(|_| refuse("the rotation part is too large to check exactly".into()))?;
    for i in 0..3 {
        for j in i..3 {
            let want = Poly::int(i64::from(i == j));
            if rtr.get(i, j) != &want {
                let what = if i == j {
                    format!("column {} of the rotation part is not of length 1", i + 1)
                } else {
                    format!(
                        "columns {} and {} of the rotation part are not perpendicular",
                        i + 1,
                        j + 1
                    )
                };
                return Err(refuse(format!("the matrix is not a rigid motion: {what}")));
            }
        }
    }
    let det = crate::kinematics::jacobian::determinant(&r).map_err(too_large)?;
    if det != Poly::int(1) {
        return Err(refuse(
            "the matrix is not a rigid motion: its rotation part is a reflection (det R = −1)"
                .into(),
        ));
    }
    Ok(())
}
