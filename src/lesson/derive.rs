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
use crate::verify::{
    SAMPLES, Sampler, TOLERANCE, lookup, matrix_difference, sample_values, symbols_of,
};

mod calls;
mod exact;
mod float;
mod matrices;
mod prove;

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
    .hint("see the guide, Budgets and limits: a statement and the whole page have budgets; split the statement or the page, or use smaller matrices")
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
}
