//! The program of a closed-form solver, as a kind builds it from its derivation (code export
//! writes it as one function from a 4×4 pose to every joint vector that reaches it):
//! straight-line blocks of arithmetic, each lowered into one hash-consed graph (`algebra::dag`)
//! whose shared subexpressions are computed once; `atan2`; tests on computed values; the roots
//! of a discriminant (none below −tol, one within ±tol, two above, the root taken ±√); and the
//! joint vectors found, pushed in order. Nothing here knows a language (`codegen::solver`
//! writes it).

use std::collections::BTreeSet;

use crate::algebra::dag::{Dag, Schedule};
use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;

/// A variable of the program, by index into [`Solver::vars`].
pub(crate) type Var = usize;

/// A value a test or an `atan2` reads: a variable or a number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Operand {
    Var(Var),
    Num(f64),
}

/// A comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Cmp {
    Le,
    Ge,
}

/// `lhs cmp rhs`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Cond {
    pub(crate) lhs: Var,
    pub(crate) cmp: Cmp,
    pub(crate) rhs: Operand,
}

/// Arithmetic: each output variable's expression (over earlier variables), and whether it was
/// declared before (then it is assigned, not defined). Lowered into one graph when the program
/// is finished.
#[derive(Clone, Debug)]
pub(crate) struct Block {
    pub(crate) outputs: Vec<(Var, Expr, bool)>,
    pub(crate) lowered: Option<Lowered>,
}

/// A block's graph: node `i < inputs.len()` is the variable `inputs[i]`.
#[derive(Clone, Debug)]
pub(crate) struct Lowered {
    pub(crate) dag: Dag,
    pub(crate) schedule: Schedule,
    pub(crate) inputs: Vec<Var>,
}

/// A statement of the program.
#[derive(Clone, Debug)]
pub(crate) enum Stmt {
    Let(Block),
    /// Variables set later in both arms of an `If`.
    Declare(Vec<Var>),
    /// `var = atan2(y, x)`, defined or (declared before) assigned.
    Atan2 {
        var: Var,
        y: Operand,
        x: Operand,
        assign: bool,
    },
    If {
        cond: Cond,
        then: Vec<Stmt>,
        otherwise: Vec<Stmt>,
    },
    /// The roots of a discriminant: none when `disc < −tol`; the body once with `root = 0`
    /// when `|disc| ≤ tol`; twice, `root = +√disc` then `−√disc`, above.
    Roots {
        disc: Var,
        tol: f64,
        root: Var,
        body: Vec<Stmt>,
    },
    /// A joint vector found.
    Push(Vec<Var>),
}

/// The program of a solver.
#[derive(Clone, Debug)]
pub(crate) struct Solver {
    /// The suffix of its name (`ik`) and what it returns, one line.
    pub(crate) what: &'static str,
    pub(crate) doc: Vec<String>,
    /// The joints in order: name and whether prismatic.
    pub(crate) joints: Vec<(String, bool)>,
    /// At most this many joint vectors are pushed.
    pub(crate) most: usize,
    /// The wanted name of each variable.
    pub(crate) vars: Vec<String>,
    /// The variables read from the pose T (row, column).
    pub(crate) pose: Vec<(Var, usize, usize)>,
    /// Named constants and their values.
    pub(crate) constants: Vec<(Var, f64)>,
    pub(crate) body: Vec<Stmt>,
}

/// The symbol a variable stands for in a block's expressions.
fn symbol_of(v: Var) -> Symbol {
    Symbol::new(&format!("v{v}"))
}

fn var_of(s: &Symbol) -> Option<Var> {
    s.name().strip_prefix('v')?.parse().ok()
}

impl Solver {
    pub(crate) fn new(what: &'static str) -> Solver {
        Solver {
            what,
            doc: Vec::new(),
            joints: Vec::new(),
            most: 0,
            vars: Vec::new(),
            pose: Vec::new(),
            constants: Vec::new(),
            body: Vec::new(),
        }
    }

    /// A new variable, named `wanted` where the language allows.
    pub(crate) fn var(&mut self, wanted: &str) -> Var {
        self.vars.push(wanted.to_string());
        self.vars.len() - 1
    }

    /// A variable in an expression.
    pub(crate) fn expr(v: Var) -> Expr {
        Expr::Param(symbol_of(v))
    }

    /// Drops what nothing uses (repeatedly: a dropped output frees what it read), then lowers
    /// every block into its graph. Fails only when an expression reads a symbol that is no
    /// variable (a bug of the kind's builder), naming it.
    pub(crate) fn finish(&mut self) -> Result<(), String> {
        loop {
            let mut used = BTreeSet::new();
            uses(&self.body, &mut used);
            if !prune(&mut self.body, &used) {
                break;
            }
        }
        lower(&mut self.body)
    }

    /// Every variable the program reads.
    pub(crate) fn used(&self) -> BTreeSet<Var> {
        let mut used = BTreeSet::new();
        uses(&self.body, &mut used);
        used
    }
}

fn operand_uses(o: &Operand, used: &mut BTreeSet<Var>) {
    if let Operand::Var(v) = o {
        used.insert(*v);
    }
}

fn uses(body: &[Stmt], used: &mut BTreeSet<Var>) {
    for s in body {
        match s {
            Stmt::Let(b) => {
                for (_, e, _) in &b.outputs {
                    used.extend(e.symbols().iter().filter_map(var_of));
                }
            }
            Stmt::Declare(_) => {}
            Stmt::Atan2 { y, x, .. } => {
                operand_uses(y, used);
                operand_uses(x, used);
            }
            Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                used.insert(cond.lhs);
                operand_uses(&cond.rhs, used);
                uses(then, used);
                uses(otherwise, used);
            }
            Stmt::Roots { disc, body, .. } => {
                used.insert(*disc);
                uses(body, used);
            }
            Stmt::Push(vs) => used.extend(vs.iter().copied()),
        }
    }
}

/// Removes the outputs, declarations and angles nothing reads; whether anything went.
fn prune(body: &mut Vec<Stmt>, used: &BTreeSet<Var>) -> bool {
    let mut changed = false;
    for s in body.iter_mut() {
        match s {
            Stmt::Let(b) => {
                let before = b.outputs.len();
                b.outputs.retain(|(v, _, _)| used.contains(v));
                changed |= b.outputs.len() != before;
            }
            Stmt::Declare(vs) => {
                let before = vs.len();
                vs.retain(|v| used.contains(v));
                changed |= vs.len() != before;
            }
            Stmt::If {
                then, otherwise, ..
            } => {
                changed |= prune(then, used);
                changed |= prune(otherwise, used);
            }
            Stmt::Roots { body, .. } => changed |= prune(body, used),
            Stmt::Atan2 { .. } | Stmt::Push(_) => {}
        }
    }
    let before = body.len();
    body.retain(|s| match s {
        Stmt::Let(b) => !b.outputs.is_empty(),
        Stmt::Declare(vs) => !vs.is_empty(),
        Stmt::Atan2 { var, .. } => used.contains(var),
        _ => true,
    });
    changed | (body.len() != before)
}

fn lower(body: &mut [Stmt]) -> Result<(), String> {
    for s in body.iter_mut() {
        match s {
            Stmt::Let(b) => {
                let mut inputs: BTreeSet<Var> = BTreeSet::new();
                for (_, e, _) in &b.outputs {
                    for sym in e.symbols() {
                        inputs.insert(var_of(&sym).ok_or_else(|| sym.name().to_string())?);
                    }
                }
                let inputs: Vec<Var> = inputs.into_iter().collect();
                let mut dag = Dag::new(inputs.iter().map(|v| symbol_of(*v)).collect());
                for (_, e, _) in &b.outputs {
                    dag.output(e).map_err(|u| u.0)?;
                }
                dag.share();
                let schedule = dag.schedule();
                b.lowered = Some(Lowered {
                    dag,
                    schedule,
                    inputs,
                });
            }
            Stmt::If {
                then, otherwise, ..
            } => {
                lower(then)?;
                lower(otherwise)?;
            }
            Stmt::Roots { body, .. } => lower(body)?,
            _ => {}
        }
    }
    Ok(())
}

impl Cmp {
    pub(crate) fn text(self) -> &'static str {
        match self {
            Cmp::Le => "<=",
            Cmp::Ge => ">=",
        }
    }
}

/// A block of outputs, for the builder.
pub(crate) fn block(outputs: Vec<(Var, Expr, bool)>) -> Stmt {
    Stmt::Let(Block {
        outputs,
        lowered: None,
    })
}
