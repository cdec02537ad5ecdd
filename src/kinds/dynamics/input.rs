//! The strict input of a dynamics file: dh-forward's `[robot]` table whose links also carry
//! `mass`, `com` and `inertia`, and the `[gravity]` table; checked and located in the file.

use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::Deserialize;
use toml::Spanned;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::kinds::common::robot::{DhRow, Robot, robot_chain, robot_ends};
use crate::kinematics::dh::Chain;
use crate::kinematics::dynamics::inertial::{Definiteness, InertiaError, check_inertia};
use crate::kinematics::dynamics::{Arm, Body};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::value_field;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    robot: Robot<LinkRow>,
    gravity: Option<Spanned<GravityRow>>,
}

/// A list of strings with their places.
type Strings = Spanned<Vec<Spanned<String>>>;

/// A link: the DH row, and its inertial data.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct LinkRow {
    joint: Spanned<String>,
    a: Spanned<String>,
    alpha: Spanned<String>,
    d: Spanned<String>,
    theta: Spanned<String>,
    mass: Option<Spanned<String>>,
    com: Option<Strings>,
    inertia: Option<Spanned<Vec<Spanned<Cell>>>>,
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

/// An entry of `inertia`: a diagonal entry (the list is three of them) or a row of the 3×3
/// tensor (the list is three rows).
pub(crate) enum Cell {
    Entry(String),
    Row(Vec<Spanned<String>>),
}

impl<'de> Deserialize<'de> for Cell {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Cell, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Cell;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("an expression as a string, or a row of three")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Cell, E> {
                Ok(Cell::Entry(v.to_string()))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Cell, A::Error> {
                let mut row = Vec::new();
                while let Some(e) = seq.next_element::<Spanned<String>>()? {
                    row.push(e);
                }
                Ok(Cell::Row(row))
            }
        }
        d.deserialize_any(V)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GravityRow {
    vector: Option<Strings>,
}

/// A loaded dynamics problem.
#[derive(Clone, Debug)]
pub struct Dynamics {
    pub(crate) robot: Option<String>,
    /// The chain, its ends, the links' inertial data and gravity.
    pub arm: Arm,
    /// What is known of each link's inertia tensor.
    pub(crate) definiteness: Vec<Definiteness>,
}

fn path_of(i: usize, field: &str) -> String {
    format!("robot.links[{}].{field}", i + 1)
}

const INERTIA_EXPECTED: &str = "the inertia tensor about the centre of mass in the link's axes: three diagonal entries [\"Ixx\", \"Iyy\", \"Izz\"], or three rows of three";

/// The names a problem may not use for its own symbols: the joint rates and accelerations.
fn reserved(chain: &Chain) -> Vec<(Symbol, Symbol)> {
    chain
        .variables()
        .iter()
        .flat_map(|q| {
            [1, 2].map(|k| (crate::algebra::symbol::time_derivative(q, k), q.clone()))
        })
        .collect()
}

/// A constant of the problem (an inertial parameter, gravity, a DH parameter): no joint
/// variable, and no name of a joint rate or acceleration.
fn constant(
    src: &Source,
    v: &Spanned<String>,
    symbols: &[Symbol],
    vars: &[Symbol],
    rates: &[(Symbol, Symbol)],
    field: &str,
    what: &str,
) -> Result<(), Diagnostic> {
    if let Some(q) = symbols.iter().find(|s| vars.contains(s)) {
        return Err(src
            .error(v.span(), format!("`{q}` is a joint variable, but {what} is a constant"))
            .field(field)
            .expected("constants: numbers or parameter names that are not joint variables")
            .hint("give the link's constants names of their own (m1, L1, Izz1)"));
    }
    if let Some((r, q)) = rates.iter().find(|(r, _)| symbols.contains(r)) {
        let which = if r == &crate::algebra::symbol::time_derivative(q, 1) {
            "rate"
        } else {
            "acceleration"
        };
        return Err(src
            .error(v.span(), format!("`{r}` is the name of the {which} of the joint variable `{q}`"))
            .field(field)
            .expected("parameter names that are not joint variables, rates or accelerations")
            .hint(format!("the joint rates and accelerations are named after the variables ({r} is d{q}/dt{}); rename this parameter", if which == "rate" { "" } else { "²" })));
    }
    Ok(())
}

pub(crate) fn load(f: Input, src: &Source) -> Result<Dynamics, Diagnostic> {
    let chain = robot_chain(src, &f.robot)?;
    if chain.variables().is_empty() {
        return Err(src
            .error(f.robot.links.span(), "the robot has no joint variable: it has no equations of motion")
            .field("robot.links")
            .expected("at least one revolute or prismatic joint"));
    }
    let ends = robot_ends(src, &f.robot, &chain)?;
    let vars = chain.variables();
    let rates = reserved(&chain);
    // The DH table's own symbols may not be rate names either.
    for (i, (l, row)) in chain.links.iter().zip(f.robot.links.get_ref()).enumerate() {
        let theta: Vec<Symbol> = l.theta.terms().iter().map(|(s, _)| s.clone()).collect();
        let alpha: Vec<Symbol> = l.alpha.terms().iter().map(|(s, _)| s.clone()).collect();
        for (name, v, syms) in [
            ("a", &row.a, l.a.symbols()),
            ("alpha", &row.alpha, alpha),
            ("d", &row.d, l.d.symbols()),
            ("theta", &row.theta, theta),
        ] {
            constant(src, v, &syms, &[], &rates, &path_of(i, name), "a DH parameter")?;
        }
    }
    let (frame_symbols, _) = ends.symbols();
    if let Some((r, _)) = rates.iter().find(|(r, _)| frame_symbols.contains(r)) {
        return Err(src
            .error(f.robot.links.span(), format!("`{r}` is the name of a joint rate or acceleration, and a base or tool frame uses it"))
            .field("robot")
            .expected("parameter names that are not joint variables, rates or accelerations"));
    }
    let mut bodies = Vec::with_capacity(chain.links.len());
    let mut definiteness = Vec::with_capacity(chain.links.len());
    let rows = f.robot.links.get_ref();
    for (i, row) in rows.iter().enumerate() {
        let link_span = link_span(row);
        let missing = |key: &str, example: &str| {
            src.error(link_span.clone(), format!("link {} has no `{key}`: every link needs its mass, centre of mass and inertia", i + 1))
                .field(path_of(i, key))
                .expected("mass = \"m1\", com = [\"x\", \"y\", \"z\"] (in the link's DH frame) and inertia = [\"Ixx\", \"Iyy\", \"Izz\"] or three rows of three")
                .hint(format!("write {example} (zero for a link that carries no mass, a point mass has zero inertia)"))
        };
        let Some(mass) = &row.mass else {
            return Err(missing("mass", "mass = \"0\""));
        };
        let Some(com) = &row.com else {
            return Err(missing("com", "com = [\"0\", \"0\", \"0\"]"));
        };
        let Some(inertia) = &row.inertia else {
            return Err(missing("inertia", "inertia = [\"0\", \"0\", \"0\"]"));
        };
        let field = path_of(i, "mass");
        let m = value_field(src, mass, &field)?;
        constant(src, mass, &m.symbols(), &vars, &rates, &field, "a mass")?;
        if m.symbols().is_empty() && m.eval(&|_| f64::NAN) < 0.0 {
            return Err(src
                .error(mass.span(), format!("the mass of link {} is negative", i + 1))
                .field(field)
                .expected("a mass of 0 or more")
                .hint("a link that carries nothing has mass = \"0\""));
        }
        let field = path_of(i, "com");
        let n = com.get_ref().len();
        if n != 3 {
            return Err(src
                .error(com.span(), format!("`com` has {n} entries; it takes 3"))
                .field(field)
                .expected("the centre of mass in the link's DH frame: [\"x\", \"y\", \"z\"]")
                .hint("write all three, with \"0\" for the ones that are zero"));
        }
        let mut c = [Expr::int(0), Expr::int(0), Expr::int(0)];
        for (k, e) in com.get_ref().iter().enumerate() {
            let f = format!("{field}[{}]", k + 1);
            let x = value_field(src, e, &f)?;
            constant(src, e, &x.symbols(), &vars, &rates, &f, "a centre of mass")?;
            c[k] = x;
        }
        let tensor = inertia_tensor(src, inertia, i, &vars, &rates)?;
        let field = path_of(i, "inertia");
        let known = check_inertia(&tensor).map_err(|e| {
            let (message, hint) = match e {
                InertiaError::NotSymmetric { row, col } => (
                    format!("the inertia tensor of link {} is not symmetric: entry ({}, {}) differs from entry ({}, {})", i + 1, row + 1, col + 1, col + 1, row + 1),
                    "an inertia tensor is symmetric: I_xy = I_yx, I_xz = I_zx, I_yz = I_zy".to_string(),
                ),
                InertiaError::NegativeEigenvalue { eigenvalue } => (
                    format!("the inertia tensor of link {} is not positive semi-definite: it has the eigenvalue {}", i + 1, crate::print::numbers::trimmed(eigenvalue, 6)),
                    "the principal moments of inertia are 0 or more; the products of inertia (off the diagonal) are usually small beside them".to_string(),
                ),
                InertiaError::NegativeDiagonal { index } => (
                    format!("the inertia tensor of link {} is not positive semi-definite: its diagonal entry {} is negative", i + 1, index + 1),
                    "a moment of inertia is 0 or more (the tensor is about the centre of mass, in the link's axes)".to_string(),
                ),
                InertiaError::NegativeMinor { i: a, j: b } => (
                    format!("the inertia tensor of link {} is not positive semi-definite: the block of rows and columns {} and {} has a negative determinant", i + 1, a + 1, b + 1),
                    "a product of inertia is at most the geometric mean of the two moments beside it".to_string(),
                ),
            };
            src.error(inertia.span(), message)
                .field(field.clone())
                .expected("a symmetric, positive semi-definite tensor")
                .hint(hint)
        })?;
        definiteness.push(known);
        bodies.push(Body {
            mass: m,
            com: c,
            inertia: tensor,
        });
    }
    let Some(gravity) = &f.gravity else {
        return Err(src
            .error(0..0, "the file has no [gravity] table: the equations of motion need the gravity vector")
            .field("gravity")
            .expected("[gravity] with vector = [\"gx\", \"gy\", \"gz\"], the gravitational acceleration in the base frame")
            .hint("for z up write [gravity] vector = [\"0\", \"0\", \"-9.81\"] (or \"-g\"); for an arm without gravity, [\"0\", \"0\", \"0\"]"));
    };
    let Some(vector) = &gravity.get_ref().vector else {
        return Err(src
            .error(gravity.span(), "[gravity] has no `vector`")
            .field("gravity.vector")
            .expected("vector = [\"gx\", \"gy\", \"gz\"], the gravitational acceleration in the base frame")
            .hint("for z up write vector = [\"0\", \"0\", \"-9.81\"] (or \"-g\")"));
    };
    let n = vector.get_ref().len();
    if n != 3 {
        return Err(src
            .error(vector.span(), format!("`vector` has {n} entries; it takes 3"))
            .field("gravity.vector")
            .expected("the gravitational acceleration in the base frame: [\"gx\", \"gy\", \"gz\"]")
            .hint("for z up: [\"0\", \"0\", \"-9.81\"]"));
    }
    let mut g = [Expr::int(0), Expr::int(0), Expr::int(0)];
    for (k, e) in vector.get_ref().iter().enumerate() {
        let field = format!("gravity.vector[{}]", k + 1);
        let x = value_field(src, e, &field)?;
        constant(src, e, &x.symbols(), &vars, &rates, &field, "gravity")?;
        g[k] = x;
    }
    Ok(Dynamics {
        robot: f.robot.name.clone(),
        arm: Arm {
            chain,
            ends,
            bodies,
            gravity: g,
        },
        definiteness,
    })
}

/// The place of a link's table: from its first key to its last.
fn link_span(row: &LinkRow) -> std::ops::Range<usize> {
    let spans = [
        row.joint.span(),
        row.a.span(),
        row.alpha.span(),
        row.d.span(),
        row.theta.span(),
    ];
    let start = spans.iter().map(|s| s.start).min().unwrap_or(0);
    let end = spans.iter().map(|s| s.end).max().unwrap_or(0);
    start..end
}

/// The inertia tensor of a link: three diagonal entries, or three rows of three.
fn inertia_tensor(
    src: &Source,
    inertia: &Spanned<Vec<Spanned<Cell>>>,
    i: usize,
    vars: &[Symbol],
    rates: &[(Symbol, Symbol)],
) -> Result<[[Expr; 3]; 3], Diagnostic> {
    let field = path_of(i, "inertia");
    let cells = inertia.get_ref();
    let wrong = |span: std::ops::Range<usize>, message: String| {
        src.error(span, message)
            .field(field.clone())
            .expected(INERTIA_EXPECTED)
            .hint("a diagonal tensor: inertia = [\"Ixx1\", \"Iyy1\", \"Izz1\"]; a full one: inertia = [[\"Ixx\", \"Ixy\", \"Ixz\"], [\"Ixy\", \"Iyy\", \"Iyz\"], [\"Ixz\", \"Iyz\", \"Izz\"]]")
    };
    if cells.len() != 3 {
        return Err(wrong(
            inertia.span(),
            format!("`inertia` has {} entries; it takes 3 (the diagonal) or 3 rows of 3", cells.len()),
        ));
    }
    let entry = |v: &Spanned<String>, f: &str| -> Result<Expr, Diagnostic> {
        let x = value_field(src, v, f)?;
        constant(src, v, &x.symbols(), vars, rates, f, "an inertia")?;
        Ok(x)
    };
    let mut t: [[Expr; 3]; 3] = std::array::from_fn(|_| std::array::from_fn(|_| Expr::int(0)));
    let diagonal = cells.iter().all(|c| matches!(c.get_ref(), Cell::Entry(_)));
    let rows = cells.iter().all(|c| matches!(c.get_ref(), Cell::Row(_)));
    if diagonal {
        for (k, c) in cells.iter().enumerate() {
            let Cell::Entry(text) = c.get_ref() else { unreachable!("checked") };
            let v = Spanned::new(c.span(), text.clone());
            t[k][k] = entry(&v, &format!("{field}[{}]", k + 1))?;
        }
        return Ok(t);
    }
    if !rows {
        return Err(wrong(
            inertia.span(),
            "`inertia` mixes entries and rows: give three diagonal entries or three rows of three".into(),
        ));
    }
    for (r, c) in cells.iter().enumerate() {
        let Cell::Row(row) = c.get_ref() else { unreachable!("checked") };
        if row.len() != 3 {
            return Err(wrong(c.span(), format!("row {} of `inertia` has {} entries; it takes 3", r + 1, row.len())));
        }
        for (k, v) in row.iter().enumerate() {
            t[r][k] = entry(v, &format!("{field}[{}][{}]", r + 1, k + 1))?;
        }
    }
    Ok(t)
}
