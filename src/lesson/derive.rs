//! Deriving and proving the statements of a lesson. Each expression is evaluated exactly, to
//! canonical forms ([`Poly`], through the constructors of [`crate::kinematics`]), and a claim
//! holds when the canonical forms of its sides are identical. Each side is then evaluated again
//! at sampled values of its symbols, independently, in floating point (nalgebra, factor by
//! factor: rotations, translations, DH links and 2D maps built geometrically), and compared
//! with the printed result.
//!
//! The maximal scalar parts of an expression are read by the problem files' own parser and
//! lowering ([`crate::algebra::parse`], [`crate::algebra::lower`]), so `30deg`, `pi/2`,
//! `sqrt(3)/2` and `cos(theta1)` mean here what they mean in a problem file. The budgets of the
//! canonical form hold for every product, sum and power: an adversarial block is refused with a
//! located error, never left to run.

use std::collections::BTreeMap;
use std::ops::Range;

use nalgebra::{DMatrix, Matrix3, Matrix4, Rotation2, Rotation3, Translation2, Translation3};

use crate::algebra::angle::AngleForm;
use crate::algebra::budget;
use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::lower::{MAX_POWER, lower_angle, lower_value};
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::parse::{self as scalar, ExprError};
use crate::algebra::poly::{MAX_TERMS, Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Convention, Joint, Link, MAX_CHAIN_TERMS};
use crate::kinematics::rotation::{Axis, principal};
use crate::kinematics::transform2d::{Mirror, Op, Sense, Turn, reciprocal, translation};
use crate::lesson::syntax::{Arg, Ast, IDENTITIES, Located, Node, Statement};
use crate::print::sympy::sympy;
use crate::problem::diag::{Diagnostic, Source};
use crate::verify::{SAMPLES, Sampler, TOLERANCE, lookup, sample_values, symbols_of};

/// The largest matrix whose determinant or general inverse is expanded (cofactors).
pub(crate) const MAX_DET: usize = 4;

/// Why a statement was not proven.
#[derive(Debug)]
pub(crate) enum Failure {
    /// It cannot be read or derived (exit 2).
    Input(Diagnostic),
    /// It does not hold (exit 1).
    False(Diagnostic),
}

impl From<Diagnostic> for Failure {
    fn from(d: Diagnostic) -> Self {
        Failure::Input(d)
    }
}

/// A value: a scalar (1×1) or a matrix, exactly, with the form it is shown in as a factor.
#[derive(Clone, Debug)]
pub(crate) struct Value {
    pub(crate) scalar: bool,
    /// As a factor is written out: a constructor's matrix, a literal's entries; `None` for a
    /// computed value, shown compacted (compaction is the slow part: only what is shown is).
    shown: Option<Matrix<Expr>>,
    pub(crate) exact: Matrix<Poly>,
}

/// A factor as it is written out on the page.
#[derive(Clone, Debug)]
pub(crate) struct Shown {
    pub(crate) scalar: bool,
    pub(crate) shown: Matrix<Expr>,
}

impl Value {
    fn of_shown(
        shown: Matrix<Expr>,
        scalar: bool,
        span: &Range<usize>,
        src: &Source,
    ) -> Result<Value, Diagnostic> {
        let exact = shown
            .try_map(Expr::expand)
            .map_err(|t| too_large(src, span, &t.to_string()))?;
        Ok(Value {
            scalar,
            shown: Some(shown),
            exact,
        })
    }

    fn of_exact(exact: Matrix<Poly>, scalar: bool) -> Value {
        Value {
            scalar,
            shown: None,
            exact,
        }
    }

    /// The form written out: as built, or compacted.
    pub(crate) fn shown(&self) -> Matrix<Expr> {
        match &self.shown {
            Some(m) => m.clone(),
            None => self.exact.compact(),
        }
    }

    fn shape(&self) -> (usize, usize) {
        self.exact.shape()
    }

    fn describe(&self) -> String {
        if self.scalar {
            "a scalar".to_string()
        } else {
            let (r, c) = self.shape();
            format!("a {r}×{c} matrix")
        }
    }
}

/// The values given by a `with`: each symbol's value as the scalar parser read it.
pub(crate) type Subs = Vec<(String, scalar::Ast)>;

/// A `let` of the page.
#[derive(Clone, Debug)]
struct Defined {
    value: Value,
    ast: Ast,
    subs: Subs,
    /// The inputs it was built from (for the symbols to sample).
    leaves: Vec<Expr>,
    /// The symbols of its inputs.
    symbols: Vec<String>,
    /// How many names were defined before it (the names its definition can see).
    order: usize,
}

/// The `with` values a `let` is evaluated with: its own, then those in force for the symbols it
/// left free.
fn merged(own: &Subs, now: &Subs) -> Subs {
    let mut out = own.clone();
    out.extend(
        now.iter()
            .filter(|(n, _)| !own.iter().any(|(m, _)| m == n))
            .cloned(),
    );
    out
}

/// What tells substitutions apart: the names and where their values are written.
fn fingerprint(name: &str, subs: &Subs) -> String {
    let mut out = name.to_string();
    for (n, v) in subs {
        out.push_str(&format!("|{n}@{}", v.span.start));
    }
    out
}

/// A derived statement, ready to be shown.
#[derive(Clone, Debug)]
pub(crate) enum Derived {
    /// `with …`: the values, as written.
    With(Vec<(String, Ast)>),
    Formula(Formula),
}

#[derive(Clone, Debug)]
pub(crate) struct Formula {
    /// The `let` name, if any.
    pub(crate) name: Option<String>,
    /// The sides as written.
    pub(crate) sides: Vec<Ast>,
    /// The `with` values in force, as written (shown substituted).
    pub(crate) subs: Vec<(String, Ast)>,
    /// The written-out factors of the first side, when it is a product of matrices.
    pub(crate) factors: Option<Vec<Shown>>,
    /// The result: the first side's canonical form, compacted.
    pub(crate) result: Matrix<Expr>,
    pub(crate) scalar: bool,
    /// How many samples the numeric check took.
    pub(crate) samples: usize,
    /// Each side written in the scalar syntax, as its value: as written, and with the `with`
    /// values substituted (what the printed notation must read back to).
    pub(crate) readings: Vec<(Option<Expr>, Option<Expr>)>,
    /// The special values of the sines and cosines the `with` values make constant, by where
    /// each call is written.
    pub(crate) specials: Vec<(usize, Expr)>,
}

/// The derivation of a page: `let` names and the `with` in force.
pub(crate) struct Deriver<'a> {
    src: &'a Source<'a>,
    /// The page's statement text (everything outside the blocks blanked, comments too).
    text: &'a str,
    lets: std::rc::Rc<BTreeMap<String, Defined>>,
    /// The names defined before this many are seen (all at the top; fewer where a `let` is
    /// evaluated again).
    horizon: usize,
    subs: Subs,
    shown_subs: Vec<(String, Ast)>,
    leaves: Vec<Expr>,
    /// The `let` names evaluated again under the `with` in force, in this statement.
    memo: BTreeMap<String, (Value, Vec<Expr>)>,
}

fn too_large(src: &Source, span: &Range<usize>, why: &str) -> Diagnostic {
    src.error(
        span.clone(),
        format!("the expression is too large to expand exactly: {why}"),
    )
    .hint("see README, Limits: a statement and the whole page have budgets; split the statement or the page, or use smaller matrices")
}

fn expr_error(src: &Source, e: ExprError, offset: usize) -> Diagnostic {
    src.error(e.span.start + offset..e.span.end + offset, e.message)
        .maybe_hint(e.hint)
}

/// Moves every span of a scalar tree by `offset` (from the part's text to the file's).
fn shift(a: &mut scalar::Ast, offset: usize) {
    a.span = a.span.start + offset..a.span.end + offset;
    a.for_each_child_mut(|x| shift(x, offset));
}

/// Replaces the symbols given by a `with` with their values.
fn substitute(a: &mut scalar::Ast, subs: &Subs) {
    match &mut a.node {
        scalar::Node::Sym(name) => {
            let name = Symbol::new(name);
            if let Some((_, v)) = subs.iter().find(|(n, _)| n == name.name()) {
                let span = a.span.clone();
                *a = v.clone();
                // Errors about the value point at the use; its text is the value's.
                a.span = span;
            }
        }
        _ => a.for_each_child_mut(|x| substitute(x, subs)),
    }
}

fn axis_of(name: &str) -> Option<Axis> {
    match name {
        "Rx" => Some(Axis::X),
        "Ry" => Some(Axis::Y),
        "Rz" => Some(Axis::Z),
        _ => None,
    }
}

fn zero() -> Expr {
    Expr::int(0)
}

fn one() -> Expr {
    Expr::int(1)
}

/// The 4×4 translation by (x, y, z).
fn trans3(x: Expr, y: Expr, z: Expr) -> Matrix<Expr> {
    let d = [x, y, z];
    Matrix::from_fn(4, 4, |i, j| {
        if i == j {
            one()
        } else if j == 3 {
            d[i].clone()
        } else {
            zero()
        }
    })
}

/// [[R, d], [0, 1]] of a square R.
fn homogeneous(r: &Matrix<Expr>, d: Option<&Matrix<Expr>>) -> Matrix<Expr> {
    let n = r.rows();
    Matrix::from_fn(n + 1, n + 1, |i, j| {
        if i < n && j < n {
            r.get(i, j).clone()
        } else if i == n {
            Expr::int((j == n) as i64)
        } else {
            d.map_or_else(zero, |d| d.get(i, 0).clone())
        }
    })
}

fn lift_poly(r: &Matrix<Poly>) -> Matrix<Poly> {
    let n = r.rows();
    Matrix::from_fn(n + 1, n + 1, |i, j| {
        if i < n && j < n {
            r.get(i, j).clone()
        } else {
            Poly::int((i == j) as i64)
        }
    })
}

fn lift_float(r: &DMatrix<f64>) -> DMatrix<f64> {
    let n = r.nrows();
    DMatrix::from_fn(n + 1, n + 1, |i, j| {
        if i < n && j < n {
            r[(i, j)]
        } else {
            (i == j) as u8 as f64
        }
    })
}

/// Whether the names of a call's arguments are those of its parameters, in order or by name:
/// the arguments in the parameters' order.
fn arguments<'x>(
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
fn mirror(src: &Source, call: &Ast, args: &[Arg]) -> Result<(Mirror, &'static str), Diagnostic> {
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

/// The factors of a product as it multiplies them: a 3×3 rotation next to a 4×4 transform is
/// lifted to [[R, 0], [0, 1]] (the running product of rotations before a 4×4 factor, or a
/// rotation after one), and shown so.
fn lift_shown(factors: &mut [Shown]) {
    let mut running: Option<(usize, usize)> = None;
    for k in 0..factors.len() {
        if factors[k].scalar {
            continue;
        }
        let shape = factors[k].shown.shape();
        running = Some(match running {
            None => shape,
            Some((3, 3)) if shape.0 == 4 => {
                for f in factors[..k].iter_mut().filter(|f| !f.scalar) {
                    f.shown = homogeneous(&f.shown, None);
                }
                (4, shape.1)
            }
            Some((r, 4)) if shape == (3, 3) => {
                factors[k].shown = homogeneous(&factors[k].shown, None);
                (r, 4)
            }
            Some((r, _)) => (r, shape.1),
        });
    }
}

/// The floating-point values of the `let` names at one sample (each evaluated once), and the
/// largest magnitude an evaluation met (the scale of its rounding).
#[derive(Default)]
struct Floats {
    values: BTreeMap<String, Float>,
    peak: f64,
}

impl Floats {
    /// Notes a magnitude the evaluation met.
    fn record(&mut self, size: f64) {
        self.peak = self.peak.max(size);
    }
}

/// The largest relative difference between the printed result (evaluated) and the numeric
/// value, entry by entry: relative to the entry, with a floor of a thousandth of the largest
/// magnitude the evaluation met, so that an entry that cancels to zero (x·x²/x² − x) is held to
/// the rounding of its terms; NaN counts as a failure.
fn difference(printed: &DMatrix<f64>, numeric: &DMatrix<f64>, peak: f64) -> (f64, usize, usize) {
    let scale = numeric.iter().fold(peak, |m, x| m.max(x.abs()));
    let mut worst = (0.0, 0, 0);
    for i in 0..numeric.nrows() {
        for j in 0..numeric.ncols() {
            let (e, n) = (printed[(i, j)], numeric[(i, j)]);
            let d = (e - n).abs() / n.abs().max(1e-3 * scale).max(f64::MIN_POSITIVE);
            let d = if d.is_nan() { f64::INFINITY } else { d };
            if d > worst.0 {
                worst = (d, i, j);
            }
        }
    }
    worst
}

/// A floating-point value at sampled values, and whether it is a scalar.
#[derive(Clone, Debug)]
struct Float(DMatrix<f64>, bool);

/// The largest absolute entry of a matrix (0 for an empty one).
fn largest(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0, |a, x| a.max(x.abs()))
}

fn rotation3(axis: Axis, t: f64) -> Matrix3<f64> {
    let unit = match axis {
        Axis::X => nalgebra::Vector3::x_axis(),
        Axis::Y => nalgebra::Vector3::y_axis(),
        Axis::Z => nalgebra::Vector3::z_axis(),
    };
    *Rotation3::from_axis_angle(&unit, t).matrix()
}

fn dyn3(m: Matrix3<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(3, 3, |i, j| m[(i, j)])
}

fn dyn4(m: Matrix4<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(4, 4, |i, j| m[(i, j)])
}

impl<'a> Deriver<'a> {
    pub(crate) fn new(src: &'a Source<'a>, text: &'a str) -> Deriver<'a> {
        Deriver {
            src,
            text,
            lets: std::rc::Rc::new(BTreeMap::new()),
            horizon: usize::MAX,
            subs: Vec::new(),
            shown_subs: Vec::new(),
            leaves: Vec::new(),
            memo: BTreeMap::new(),
        }
    }

    /// A deriver that sees only the names defined before the `order`-th, with `subs` in force:
    /// where a `let` is evaluated again.
    fn scoped(&self, order: usize, subs: Subs) -> Deriver<'a> {
        Deriver {
            src: self.src,
            text: self.text,
            lets: std::rc::Rc::clone(&self.lets),
            horizon: order.min(self.horizon),
            subs,
            shown_subs: Vec::new(),
            leaves: Vec::new(),
            memo: BTreeMap::new(),
        }
    }

    /// Every name is a `let` name, an identity or a symbol: the name of a function without its
    /// arguments (`Rz * Rz(b)`) would be read as a symbol, and is refused.
    fn names(&self, a: &Ast) -> Result<(), Diagnostic> {
        match &a.node {
            Node::Name(n) => {
                if self.get_let(n).is_none()
                    && let Some((_, usage)) = crate::lesson::syntax::CONSTRUCTORS
                        .iter()
                        .find(|(c, _)| c == n)
                {
                    return Err(self
                        .src
                        .error(
                            a.span.clone(),
                            format!("`{n}` is a function, written with its arguments"),
                        )
                        .expected(usage.to_string())
                        .hint(format!(
                            "write {usage}, or define `{n}` first with `let {n} = …`"
                        )));
                }
                Ok(())
            }
            Node::Num => Ok(()),
            Node::Call { args, .. } => args.iter().try_for_each(|x| self.names(&x.value)),
            Node::Matrix(rows) => rows.iter().flatten().try_for_each(|x| self.names(x)),
            Node::Neg(x) | Node::Group(x) | Node::Transpose(x) => self.names(x),
            Node::Sum(v) | Node::Product(v) => v.iter().try_for_each(|(_, x)| self.names(x)),
            Node::Pow(x, y) => {
                self.names(x)?;
                self.names(y)
            }
        }
    }

    /// A `let` name this deriver sees.
    fn get_let(&self, n: &str) -> Option<&Defined> {
        self.lets.get(n).filter(|d| d.order < self.horizon)
    }

    /// Whether the `with` in force gives a value to a symbol of a `let`: it is then evaluated
    /// again with the values.
    fn touches(&self, d: &Defined) -> bool {
        self.subs.iter().any(|(n, _)| d.symbols.contains(n))
    }

    /// A new block: the `with` of the last one ends.
    pub(crate) fn end_block(&mut self) {
        self.subs.clear();
        self.shown_subs.clear();
    }

    /// Derives and proves one statement.
    pub(crate) fn statement(&mut self, st: &Located) -> Result<Derived, Failure> {
        let parts: Vec<&Ast> = match &st.statement {
            Statement::Show(a) | Statement::Let { expr: a, .. } => vec![a],
            Statement::Claim(sides) => sides.iter().collect(),
            Statement::With(list) => list.iter().map(|(_, _, v)| v).collect(),
        };
        for a in parts {
            self.names(a)?;
        }
        match &st.statement {
            Statement::With(list) => {
                let mut subs = Vec::new();
                for (name, span, value) in list {
                    if !self.pure(value) {
                        return Err(self
                            .src
                            .error(
                                value.span.clone(),
                                format!("the value of `{name}` is not a number or an angle"),
                            )
                            .expected("a number or an angle: 2, 0.5, sqrt(3)/2, 45deg, pi/4")
                            .into());
                    }
                    let a = self.scalar_ast(value, false)?;
                    let constant = match lower_value(&a) {
                        Ok(e) => e.symbols().iter().all(|s| s.name() == "pi"),
                        Err(value_error) => match lower_angle(&a) {
                            Ok(f) => f.is_constant(),
                            // Neither a value nor an angle: the value's own error.
                            Err(_) => return Err(expr_error(self.src, value_error, 0).into()),
                        },
                    };
                    if !constant {
                        return Err(self
                            .src
                            .error(
                                value.span.clone(),
                                format!("the value of `{name}` has a symbol in it"),
                            )
                            .expected("a number or an angle: 2, 0.5, sqrt(3)/2, 45deg, pi/4")
                            .hint("`with` gives numbers for symbols; write the number")
                            .into());
                    }
                    if IDENTITIES.contains(&name.as_str()) || self.get_let(name).is_some() {
                        return Err(self
                            .src
                            .error(span.clone(), format!("`{name}` is a name, not a symbol"))
                            .hint("`with` gives values to the symbols of the statements")
                            .into());
                    }
                    // By the symbol's name (`θ1` is `theta1`).
                    subs.push((Symbol::new(name).name().to_string(), a));
                }
                self.subs = subs;
                self.shown_subs = list
                    .iter()
                    .map(|(n, _, v)| (n.clone(), v.clone()))
                    .collect();
                Ok(Derived::With(self.shown_subs.clone()))
            }
            Statement::Let {
                name,
                name_span,
                expr,
            } => {
                if self.get_let(name).is_some() {
                    return Err(self
                        .src
                        .error(
                            name_span.clone(),
                            format!("`{name}` is already defined on this page"),
                        )
                        .hint("choose another name")
                        .into());
                }
                self.leaves.clear();
                self.memo.clear();
                let value = self.exact(expr)?;
                let mut leaves = std::mem::take(&mut self.leaves);
                // A name used twice brings its inputs twice: once is enough.
                leaves.sort();
                leaves.dedup();
                let f = self.prove(st, std::slice::from_ref(expr), &value, &leaves)?;
                let symbols = symbols_of(leaves.iter())
                    .0
                    .iter()
                    .map(|s| s.name().to_string())
                    .collect();
                let order = self.lets.len();
                std::rc::Rc::make_mut(&mut self.lets).insert(
                    name.clone(),
                    Defined {
                        value: value.clone(),
                        ast: expr.clone(),
                        subs: self.subs.clone(),
                        leaves,
                        symbols,
                        order,
                    },
                );
                Ok(Derived::Formula(Formula {
                    name: Some(name.clone()),
                    ..f
                }))
            }
            Statement::Show(expr) => {
                self.leaves.clear();
                self.memo.clear();
                let value = self.exact(expr)?;
                let leaves = std::mem::take(&mut self.leaves);
                Ok(Derived::Formula(self.prove(
                    st,
                    std::slice::from_ref(expr),
                    &value,
                    &leaves,
                )?))
            }
            Statement::Claim(sides) => {
                self.leaves.clear();
                self.memo.clear();
                let first = self.exact(&sides[0])?;
                for side in &sides[1..] {
                    let other = self.exact(side)?;
                    self.compare(st, &sides[0], &first, side, &other)?;
                }
                let leaves = std::mem::take(&mut self.leaves);
                Ok(Derived::Formula(self.prove(st, sides, &first, &leaves)?))
            }
        }
    }

    /// The exact comparison of two sides of a claim.
    fn compare(
        &self,
        st: &Located,
        left_ast: &Ast,
        left: &Value,
        right_ast: &Ast,
        right: &Value,
    ) -> Result<(), Failure> {
        let text = |a: &Ast| crate::print::audit::shorten(&self.written(a));
        if left.shape() != right.shape() || left.scalar != right.scalar {
            let mut d = self
                .src
                .error(
                    right_ast.span.clone(),
                    format!(
                        "the two sides cannot be equal: `{}` is {} and `{}` is {}",
                        text(left_ast),
                        left.describe(),
                        text(right_ast),
                        right.describe()
                    ),
                )
                .expected("sides of the same shape");
            if matches!(
                (left.shape(), right.shape()),
                ((3, 3), (4, 4)) | ((4, 4), (3, 3))
            ) {
                d = d.hint("write H(R) to compare a rotation with a 4×4 transform");
            }
            return Err(Failure::Input(d));
        }
        for i in 0..left.exact.rows() {
            for j in 0..left.exact.cols() {
                let (a, b) = (left.exact.get(i, j), right.exact.get(i, j));
                if a != b {
                    let show = |p: &Poly| crate::print::audit::shorten(&sympy(&compact(p)));
                    let at = if left.scalar {
                        "the two sides differ".to_string()
                    } else {
                        format!("the two sides differ at entry ({}, {})", i + 1, j + 1)
                    };
                    let d = self
                        .src
                        .error(
                            st.span.clone(),
                            format!(
                                "the claim is false: `{}` is not `{}`",
                                text(left_ast),
                                text(right_ast)
                            ),
                        )
                        .hint(format!(
                            "{at}: left {} … right {}{}",
                            show(a),
                            show(b),
                            if left.scalar {
                                ""
                            } else {
                                "; check the order of the factors and the signs of the angles"
                            }
                        ));
                    return Err(Failure::False(d));
                }
            }
        }
        Ok(())
    }

    /// The numeric check of a statement's sides against its printed result, and the formula.
    fn prove(
        &self,
        st: &Located,
        sides: &[Ast],
        value: &Value,
        leaves: &[Expr],
    ) -> Result<Formula, Failure> {
        // Compaction, the read-back of its form and the page's writing grow with the terms of
        // the value: charged before.
        let terms: usize = value.exact.entries().map(Poly::len).sum();
        budget::charge((terms as u64).saturating_mul(budget::COMPACT_TERM))
            .map_err(|s| too_large(self.src, &st.span, &s.to_string()))?;
        let result = value.exact.compact();
        // The printed result expands to the canonical form it was compacted from.
        for i in 0..result.rows() {
            for j in 0..result.cols() {
                let p = result
                    .get(i, j)
                    .expand()
                    .map_err(|t| too_large(self.src, &st.span, &t.to_string()))?;
                if &p != value.exact.get(i, j) {
                    return Err(Failure::False(self.src.error(
                        st.span.clone(),
                        format!("exact check failed: the printed result at entry ({}, {}) does not expand to the derived value (a bug)", i + 1, j + 1),
                    )));
                }
            }
        }
        let (symbols, angles) = symbols_of(leaves.iter());
        let samples = if symbols.iter().all(|s| s.name() == "pi") {
            1
        } else {
            SAMPLES
        };
        // The numeric check evaluates the printed result at every sample (exactly where f64
        // cancels): charged before.
        let cost: u64 = result.entries().map(Expr::eval_cost).sum();
        budget::charge(
            cost.saturating_mul(samples as u64)
                .saturating_mul(budget::EVAL_NODE),
        )
        .map_err(|s| too_large(self.src, &st.span, &s.to_string()))?;
        let mut rng = Sampler::new(0x6c65_7373_6f6e_7321);
        for _ in 0..samples {
            let values = sample_values(&symbols, &angles, &mut rng);
            let value_of = lookup(&values);
            let printed = crate::verify::models::dmatrix(&result, &value_of);
            let mut memo = Floats::default();
            for side in sides {
                memo.peak = 0.0;
                let numeric = self.float(side, &self.subs, &value_of, &mut memo)?;
                let (error, row, col) = if numeric.0.shape() == printed.shape() {
                    difference(&printed, &numeric.0, memo.peak)
                } else {
                    (f64::INFINITY, 0, 0)
                };
                if error.is_nan() || error > TOLERANCE {
                    let at: Vec<String> = values
                        .iter()
                        .map(|(s, v)| format!("{s} = {}", crate::print::numbers::fixed(*v, 6)))
                        .collect();
                    let d = self
                        .src
                        .error(
                            side.span.clone(),
                            format!(
                                "numeric check failed: at entry ({}, {}) the printed result is {} but `{}` evaluates to {} in floating point",
                                row + 1,
                                col + 1,
                                printed.get((row, col)).copied().unwrap_or(f64::NAN),
                                crate::print::audit::shorten(&self.written(side)),
                                numeric.0.get((row, col)).copied().unwrap_or(f64::NAN),
                            ),
                        )
                        .hint(format!("at the sampled values {}", at.join(", ")));
                    return Err(Failure::False(d));
                }
            }
        }
        let factors = match &sides[0].node {
            Node::Product(fs) if !value.scalar && fs.iter().all(|(d, _)| !d) => {
                let mut out = Vec::new();
                let mut ok = true;
                for (_, f) in fs {
                    match self.exact_quiet(f) {
                        Some(v) => out.push(Shown {
                            scalar: v.scalar,
                            shown: v.shown(),
                        }),
                        None => ok = false,
                    }
                }
                lift_shown(&mut out);
                ok.then_some(out)
            }
            _ => None,
        };
        let readings = sides
            .iter()
            .map(|side| {
                if !self.pure(side) {
                    return (None, None);
                }
                let read = |substituted: bool| {
                    self.scalar_ast(side, substituted)
                        .ok()
                        .and_then(|a| lower_value(&a).ok())
                };
                (
                    read(false),
                    (!self.subs.is_empty()).then(|| read(true)).flatten(),
                )
            })
            .collect();
        // With values given, the sines and cosines of the angles they make are special
        // values a student writes down (cos 45° = √2/2): each, by where it is written.
        let mut specials = Vec::new();
        if !self.subs.is_empty() {
            for side in sides.iter().filter(|x| self.pure(x)) {
                self.specials(side, &mut specials);
            }
        }
        Ok(Formula {
            readings,
            specials,
            name: None,
            sides: sides.to_vec(),
            subs: self.shown_subs.clone(),
            factors,
            result,
            scalar: value.scalar,
            samples,
        })
    }

    /// The sine or cosine calls of a part whose angle the `with` makes a constant with an exact
    /// value: (where the call starts, its value).
    fn specials(&self, a: &Ast, out: &mut Vec<(usize, Expr)>) {
        match &a.node {
            Node::Call { name, args, .. } if matches!(name.as_str(), "sin" | "cos") => {
                if let [arg] = args.as_slice()
                    && let Ok(ast) = self.scalar_ast(&arg.value, true)
                    && let Ok(f) = lower_angle(&ast)
                    && f.is_constant()
                {
                    let e = if name == "cos" {
                        Expr::cos(&f)
                    } else {
                        Expr::sin(&f)
                    };
                    if matches!(e, Expr::Num(_)) {
                        out.push((a.span.start, e));
                    }
                }
            }
            Node::Call { args, .. } => args.iter().for_each(|x| self.specials(&x.value, out)),
            Node::Neg(x) | Node::Group(x) | Node::Transpose(x) => self.specials(x, out),
            Node::Sum(v) | Node::Product(v) => v.iter().for_each(|(_, x)| self.specials(x, out)),
            Node::Pow(x, y) => {
                self.specials(x, out);
                self.specials(y, out);
            }
            Node::Matrix(rows) => rows.iter().flatten().for_each(|x| self.specials(x, out)),
            Node::Num | Node::Name(_) => {}
        }
    }

    /// A factor evaluated again for its written-out form (it was evaluated once already).
    fn exact_quiet(&self, a: &Ast) -> Option<Value> {
        let mut again = Deriver {
            src: self.src,
            text: self.text,
            lets: std::rc::Rc::clone(&self.lets),
            horizon: self.horizon,
            subs: self.subs.clone(),
            shown_subs: Vec::new(),
            leaves: Vec::new(),
            memo: BTreeMap::new(),
        };
        again.exact(a).ok()
    }

    /// A part as written, on one line (a continued statement's lines joined, comments dropped).
    fn written(&self, a: &Ast) -> String {
        self.text[a.span.clone()]
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// Whether a part is written in the scalar syntax alone (no matrix, no `let` name).
    pub(crate) fn pure(&self, a: &Ast) -> bool {
        match &a.node {
            Node::Num => true,
            Node::Name(n) => self.get_let(n).is_none() && !IDENTITIES.contains(&n.as_str()),
            Node::Call { name, args, .. } => {
                matches!(name.as_str(), "sin" | "cos" | "sqrt")
                    && args.len() == 1
                    && args[0].name.is_none()
                    && self.pure(&args[0].value)
            }
            Node::Neg(x) | Node::Group(x) => self.pure(x),
            Node::Sum(v) | Node::Product(v) => v.iter().all(|(_, x)| self.pure(x)),
            Node::Pow(x, y) => self.pure(x) && self.pure(y),
            Node::Matrix(_) | Node::Transpose(_) => false,
        }
    }

    /// A part in the scalar syntax, read by the problem files' parser, with the `with` values
    /// substituted (when `substituted`).
    fn scalar_ast(&self, a: &Ast, substituted: bool) -> Result<scalar::Ast, Diagnostic> {
        let text = &self.text[a.span.clone()];
        let mut ast = scalar::parse(text).map_err(|e| expr_error(self.src, e, a.span.start))?;
        shift(&mut ast, a.span.start);
        if substituted {
            substitute(&mut ast, &self.subs);
        }
        Ok(ast)
    }

    fn scalar_ast_with(&self, a: &Ast, subs: &Subs) -> Result<scalar::Ast, Diagnostic> {
        let text = &self.text[a.span.clone()];
        let mut ast = scalar::parse(text).map_err(|e| expr_error(self.src, e, a.span.start))?;
        shift(&mut ast, a.span.start);
        substitute(&mut ast, subs);
        Ok(ast)
    }

    /// A scalar part as an expression (as written where it is in the scalar syntax).
    fn scalar_expr(&mut self, a: &Ast) -> Result<Expr, Diagnostic> {
        if self.pure(a) {
            let e =
                lower_value(&self.scalar_ast(a, true)?).map_err(|e| expr_error(self.src, e, 0))?;
            self.leaves.push(e.clone());
            return Ok(e);
        }
        let v = self.exact(a)?;
        if !v.scalar {
            return Err(self
                .src
                .error(
                    a.span.clone(),
                    format!("expected a scalar here, but this is {}", v.describe()),
                )
                .expected("a number or a scalar expression"));
        }
        Ok(v.shown().get(0, 0).clone())
    }

    /// An angle argument.
    fn angle(&mut self, a: &Ast) -> Result<AngleForm, Diagnostic> {
        if !self.pure(a) {
            return Err(self
                .src
                .error(a.span.clone(), "an angle is written in the scalar syntax")
                .expected("an angle: theta1, theta1 + theta2, 30deg, pi/2")
                .hint("a `let` name or a matrix cannot be an angle"));
        }
        let f = lower_angle(&self.scalar_ast(a, true)?).map_err(|e| expr_error(self.src, e, 0))?;
        self.leaves.push(Expr::Cos(f.clone()));
        Ok(f)
    }

    /// The exact value of an expression.
    pub(crate) fn exact(&mut self, a: &Ast) -> Result<Value, Diagnostic> {
        let src = self.src;
        let span = &a.span;
        if self.pure(a) {
            let e = self.scalar_expr(a)?;
            return Value::of_shown(Matrix::from_rows(vec![vec![e]]), true, span, src);
        }
        match &a.node {
            Node::Num | Node::Name(_) if !matches!(&a.node, Node::Name(n) if self.get_let(n).is_some() || IDENTITIES.contains(&n.as_str())) =>
            {
                unreachable!("pure")
            }
            Node::Name(n) => {
                let lets = std::rc::Rc::clone(&self.lets);
                if let Some(d) = lets.get(n).filter(|d| d.order < self.horizon) {
                    if !self.touches(d) {
                        self.leaves.extend(d.leaves.iter().cloned());
                        return Ok(d.value.clone());
                    }
                    // Evaluated again with the values of the `with` in force.
                    let subs = merged(&d.subs, &self.subs);
                    let key = fingerprint(n, &subs);
                    if let Some((v, leaves)) = self.memo.get(&key) {
                        let v = v.clone();
                        self.leaves.extend(leaves.iter().cloned());
                        return Ok(v);
                    }
                    let (ast, order) = (d.ast.clone(), d.order);
                    let mut sub = self.scoped(order, subs);
                    sub.memo = std::mem::take(&mut self.memo);
                    let v = sub.exact(&ast);
                    self.memo = std::mem::take(&mut sub.memo);
                    let v = v?;
                    self.leaves.extend(sub.leaves.iter().cloned());
                    self.memo.insert(key, (v.clone(), sub.leaves));
                    return Ok(v);
                }
                let k: usize = n[1..].parse().unwrap_or(3);
                Value::of_shown(Matrix::<Expr>::identity(k), false, span, src)
            }
            Node::Num => unreachable!("pure"),
            Node::Group(x) => self.exact(x),
            Node::Neg(x) => {
                let v = self.exact(x)?;
                Ok(Value::of_exact(v.exact.map(Poly::neg), v.scalar))
            }
            Node::Transpose(x) => {
                let v = self.exact(x)?;
                Ok(Value {
                    scalar: v.scalar,
                    shown: v.shown.as_ref().map(Matrix::transpose),
                    exact: v.exact.transpose(),
                })
            }
            Node::Sum(terms) => {
                let mut acc: Option<(Value, &Ast)> = None;
                for (minus, t) in terms {
                    let v = self.exact(t)?;
                    let v = if *minus {
                        Value::of_exact(v.exact.map(Poly::neg), v.scalar)
                    } else {
                        v
                    };
                    acc = Some(match acc {
                        None => (v, t),
                        Some((left, lt)) => {
                            if left.shape() != v.shape() || left.scalar != v.scalar {
                                return Err(src
                                    .error(
                                        t.span.clone(),
                                        format!(
                                            "cannot add {} to {}",
                                            v.describe(),
                                            left.describe()
                                        ),
                                    )
                                    .expected(format!(
                                        "{} like `{}`",
                                        left.describe(),
                                        self.written(lt)
                                    ))
                                    .hint("sums are of values of the same shape"));
                            }
                            let mut total = 0;
                            let mut out = Vec::new();
                            for (x, y) in left.exact.entries().zip(v.exact.entries()) {
                                let s = x.add(y);
                                total += s.len();
                                out.push(s);
                            }
                            if total > MAX_TERMS {
                                return Err(too_large(
                                    src,
                                    span,
                                    &TooLarge::terms(total).to_string(),
                                ));
                            }
                            let (r, c) = left.shape();
                            let m = Matrix::from_fn(r, c, |i, j| out[i * c + j].clone());
                            let m = self.guard(m, span)?;
                            (Value::of_exact(m, left.scalar), lt)
                        }
                    });
                }
                Ok(acc.expect("a sum has terms").0)
            }
            Node::Product(factors) => {
                let mut acc: Option<Value> = None;
                for (divides, f) in factors {
                    let v = self.exact(f)?;
                    acc = Some(match acc {
                        None => {
                            if *divides {
                                unreachable!("the first factor does not divide")
                            }
                            v
                        }
                        Some(left) if *divides => self.divide(left, v, f)?,
                        Some(left) => self.multiply(left, v, f)?,
                    });
                }
                Ok(acc.expect("a product has factors"))
            }
            Node::Pow(b, e) => {
                let base = self.exact(b)?;
                let n = self.integer(e)?;
                if base.scalar {
                    if n < 0 {
                        return Err(src
                            .error(
                                e.span.clone(),
                                "a negative power of a scalar that is not in the scalar syntax",
                            )
                            .hint("write the power inside the scalar expression"));
                    }
                    let p = base
                        .exact
                        .get(0, 0)
                        .pow(n as u32)
                        .map_err(|t| too_large(src, span, &t.to_string()))?;
                    let p = self.guard(Matrix::from_rows(vec![vec![p]]), span)?;
                    return Ok(Value::of_exact(p, true));
                }
                let (r, c) = base.shape();
                if r != c {
                    return Err(src
                        .error(
                            b.span.clone(),
                            format!("a power of {}, which is not square", base.describe()),
                        )
                        .expected("a square matrix"));
                }
                if n == -1 {
                    return self.inverse(base, b);
                }
                if n < 0 {
                    return Err(src
                        .error(
                            e.span.clone(),
                            "a matrix power is 0 or more, or -1 for the inverse",
                        )
                        .hint("write inv(A)^n"));
                }
                let mut m = Matrix::<Poly>::identity(r);
                for _ in 0..n {
                    m = self.product(&m, &base.exact, span)?;
                }
                Ok(Value::of_exact(m, false))
            }
            Node::Matrix(rows) => {
                let mut out = Vec::new();
                for row in rows {
                    let mut r = Vec::new();
                    for e in row {
                        r.push(self.scalar_expr(e)?);
                    }
                    out.push(r);
                }
                Value::of_shown(Matrix::from_rows(out), false, span, src)
            }
            Node::Call { name, args, .. } => self.call(a, name, args),
        }
    }

    fn integer(&mut self, e: &Ast) -> Result<i64, Diagnostic> {
        let v = self.exact(e)?;
        let n = v
            .scalar
            .then(|| v.exact.get(0, 0).as_constant())
            .flatten()
            .and_then(|n| n.as_i64());
        match n {
            Some(n) if n.abs() <= MAX_POWER => Ok(n),
            Some(_) => Err(self
                .src
                .error(
                    e.span.clone(),
                    format!("the exponent is larger than {MAX_POWER}"),
                )
                .expected(format!("a whole number from -{MAX_POWER} to {MAX_POWER}"))),
            None => Err(self
                .src
                .error(e.span.clone(), "the exponent is not a whole number")
                .expected("a whole number, or T for the transpose")),
        }
    }

    /// The exact product of two canonical matrices, bounded before the work.
    fn product(
        &self,
        a: &Matrix<Poly>,
        b: &Matrix<Poly>,
        span: &Range<usize>,
    ) -> Result<Matrix<Poly>, Diagnostic> {
        let bound = a.product_pairs(b);
        if bound > MAX_TERMS {
            return Err(too_large(
                self.src,
                span,
                &format!(
                    "its entries could hold {bound} terms together, over the limit of {MAX_TERMS}"
                ),
            ));
        }
        let m = a.mul(b).map_err(|e| match e {
            ProductError::TooLarge(t) => too_large(self.src, span, &t.to_string()),
            ProductError::Shape(s) => self.src.error(span.clone(), s.to_string()),
        })?;
        self.guard(m, span)
    }

    /// A value whose entries together hold at most [`MAX_CHAIN_TERMS`] terms: what a page can
    /// show, and the bound of every running product, so that growth is refused early.
    fn guard(&self, m: Matrix<Poly>, span: &Range<usize>) -> Result<Matrix<Poly>, Diagnostic> {
        let terms: usize = m.entries().map(Poly::len).sum();
        if terms > MAX_CHAIN_TERMS {
            return Err(too_large(
                self.src,
                span,
                &format!(
                    "its entries hold {terms} terms together, over the limit of {MAX_CHAIN_TERMS} for a formula of a page"
                ),
            ));
        }
        Ok(m)
    }

    fn multiply(&self, left: Value, right: Value, at: &Ast) -> Result<Value, Diagnostic> {
        let src = self.src;
        if left.scalar || right.scalar {
            let (k, m, scalar) = if left.scalar {
                (left.exact.get(0, 0).clone(), right.exact, right.scalar)
            } else {
                (right.exact.get(0, 0).clone(), left.exact, false)
            };
            let mut total = 0;
            let out = m.try_map(|p| {
                let q = p.mul(&k)?;
                Ok::<Poly, TooLarge>(q)
            });
            let out = out.map_err(|t| too_large(src, &at.span, &t.to_string()))?;
            for p in out.entries() {
                total += p.len();
            }
            if total > MAX_TERMS {
                return Err(too_large(
                    src,
                    &at.span,
                    &TooLarge::terms(total).to_string(),
                ));
            }
            return Ok(Value::of_exact(out, scalar));
        }
        let (mut a, mut b) = (left.exact, right.exact);
        // A rotation times a homogeneous transform: the rotation is lifted.
        if a.shape() == (3, 3) && b.rows() == 4 {
            a = lift_poly(&a);
        } else if b.shape() == (3, 3) && a.cols() == 4 {
            b = lift_poly(&b);
        }
        if a.cols() != b.rows() {
            return Err(src
                .error(
                    at.span.clone(),
                    format!(
                        "cannot multiply a {}×{} matrix by a {}×{} matrix: the first has {} columns but the second has {} rows",
                        a.rows(),
                        a.cols(),
                        b.rows(),
                        b.cols(),
                        a.cols(),
                        b.rows()
                    ),
                )
                .expected(format!("a matrix with {} rows", a.cols()))
                .hint("check the order of the factors; a 3×3 rotation is lifted to 4×4 only next to a 4×4 matrix"));
        }
        let m = self.product(&a, &b, &at.span)?;
        Ok(Value::of_exact(m, false))
    }

    fn divide(&self, left: Value, right: Value, at: &Ast) -> Result<Value, Diagnostic> {
        if !right.scalar {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    format!("cannot divide by {}", right.describe()),
                )
                .expected("a number or a symbol")
                .hint("write inv(A) for the inverse"));
        }
        let d = compact(right.exact.get(0, 0));
        if d.is_zero() {
            return Err(self.src.error(at.span.clone(), "division by zero"));
        }
        let Some(r) = reciprocal(&d) else {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    "division by an expression that is not a number or a product of symbols",
                )
                .hint("divide by numbers or by symbols"));
        };
        let r = Value::of_shown(Matrix::from_rows(vec![vec![r]]), true, &at.span, self.src)?;
        self.multiply(left, r, at)
    }

    fn det(&self, m: &Matrix<Poly>, span: &Range<usize>) -> Result<Poly, Diagnostic> {
        let n = m.rows();
        if n == 1 {
            return Ok(m.get(0, 0).clone());
        }
        let mut total = Poly::zero();
        for j in 0..n {
            if m.get(0, j).is_zero() {
                continue;
            }
            let minor = Matrix::from_fn(n - 1, n - 1, |r, c| {
                m.get(r + 1, if c < j { c } else { c + 1 }).clone()
            });
            let t = m
                .get(0, j)
                .mul(&self.det(&minor, span)?)
                .map_err(|t| too_large(self.src, span, &t.to_string()))?;
            total.add_assign(&t, j % 2 == 1);
            if total.len() > MAX_TERMS {
                return Err(too_large(
                    self.src,
                    span,
                    &TooLarge::terms(total.len()).to_string(),
                ));
            }
        }
        Ok(total)
    }

    fn square(&self, v: &Value, at: &Ast, what: &str) -> Result<usize, Diagnostic> {
        let (r, c) = v.shape();
        if v.scalar || r != c {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    format!("{what} of {}, which is not a square matrix", v.describe()),
                )
                .expected("a square matrix"));
        }
        if r > MAX_DET && what == "the determinant" {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    format!("determinants are expanded for matrices up to {MAX_DET}×{MAX_DET}"),
                )
                .hint("split the matrix"));
        }
        Ok(r)
    }

    /// Whether the leading block of a square matrix is orthonormal (RᵀR = I), and the rest of a
    /// homogeneous transform: `Some(true)` for [R d; 0 1], `Some(false)` for R alone.
    fn orthonormal(
        &self,
        m: &Matrix<Poly>,
        span: &Range<usize>,
    ) -> Result<Option<bool>, Diagnostic> {
        let n = m.rows();
        let check = |k: usize| -> Result<bool, Diagnostic> {
            let r = Matrix::from_fn(k, k, |i, j| m.get(i, j).clone());
            let rtr = self.product(&r.transpose(), &r, span)?;
            Ok(rtr == Matrix::<Poly>::identity(k))
        };
        let homogeneous =
            n >= 2 && (0..n).all(|j| *m.get(n - 1, j) == Poly::int((j == n - 1) as i64));
        if homogeneous && check(n - 1)? {
            return Ok(Some(true));
        }
        if check(n)? {
            return Ok(Some(false));
        }
        Ok(None)
    }

    fn inverse(&self, v: Value, at: &Ast) -> Result<Value, Diagnostic> {
        let n = self.square(&v, at, "the inverse")?;
        let m = &v.exact;
        match self.orthonormal(m, &at.span)? {
            Some(true) => {
                // [Rᵀ −Rᵀd; 0 1].
                let k = n - 1;
                let mut rows = Vec::new();
                for i in 0..k {
                    let mut row: Vec<Poly> = (0..k).map(|j| m.get(j, i).clone()).collect();
                    let mut t = Poly::zero();
                    for l in 0..k {
                        t = t.sub(
                            &m.get(l, i)
                                .mul(m.get(l, k))
                                .map_err(|t| too_large(self.src, &at.span, &t.to_string()))?,
                        );
                    }
                    row.push(t);
                    rows.push(row);
                }
                rows.push((0..n).map(|j| Poly::int((j == k) as i64)).collect());
                return Ok(Value::of_exact(Matrix::from_rows(rows), false));
            }
            Some(false) => return Ok(Value::of_exact(m.transpose(), false)),
            None => {}
        }
        if n > MAX_DET {
            return Err(self
                .src
                .error(at.span.clone(), format!("the inverse of a {n}×{n} matrix that is neither a rotation nor a homogeneous transform"))
                .expected(format!("a rotation, a homogeneous transform [R d; 0 1], or a matrix up to {MAX_DET}×{MAX_DET}")));
        }
        let det = self.det(m, &at.span)?;
        let d = compact(&det);
        if d.is_zero() {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    "the matrix has no inverse: its determinant is 0",
                )
                .expected("a matrix whose determinant is not zero"));
        }
        let Some(r) = reciprocal(&d) else {
            return Err(self
                .src
                .error(
                    at.span.clone(),
                    format!("the inverse cannot be written exactly: its determinant {} is not a number or a product of symbols", sympy(&d)),
                )
                .hint("the inverse is computed exactly for rotations, homogeneous transforms and matrices whose determinant is a number"));
        };
        let r = r
            .expand()
            .map_err(|t| too_large(self.src, &at.span, &t.to_string()))?;
        let mut rows = Vec::new();
        for i in 0..n {
            let mut row = Vec::new();
            for j in 0..n {
                // The adjugate: the cofactor of (j, i).
                let c = if n == 1 {
                    Poly::int(1)
                } else {
                    let minor = Matrix::from_fn(n - 1, n - 1, |a, b| {
                        m.get(if a < j { a } else { a + 1 }, if b < i { b } else { b + 1 })
                            .clone()
                    });
                    let c = self.det(&minor, &at.span)?;
                    if (i + j) % 2 == 1 { c.neg() } else { c }
                };
                row.push(
                    c.mul(&r)
                        .map_err(|t| too_large(self.src, &at.span, &t.to_string()))?,
                );
            }
            rows.push(row);
        }
        let m = self.guard(Matrix::from_rows(rows), &at.span)?;
        Ok(Value::of_exact(m, false))
    }

    fn call(&mut self, a: &Ast, name: &str, args: &[Arg]) -> Result<Value, Diagnostic> {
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

    /// The value in floating point at sampled values, computed independently of the exact
    /// path: each constructor built with nalgebra, the operations in f64.
    fn float(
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

    fn float_node(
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
