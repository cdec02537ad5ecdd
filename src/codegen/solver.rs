//! The solver shape of code export: one function from a 4×4 pose to every joint vector that
//! reaches it (closed-form inverse kinematics), beside the matrix shape of `write.rs`.
//!
//! A kind builds the program ([`Solver`]) from its derivation: straight-line blocks of
//! arithmetic, each lowered into one hash-consed graph (`dag`) whose shared subexpressions are
//! computed once, as for the matrices; `atan2`; tests on computed values; the roots of a
//! discriminant (none below −tol, one within ±tol, two above, the root taken ±√); and the
//! joint vectors found, pushed in order. The language writers render it through [`Syntax`];
//! nothing here knows a kind.

use std::collections::BTreeSet;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::codegen::dag::{Dag, Schedule};
use crate::codegen::write::{Namer, Writer, literal, wrap_lines};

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

/// The syntax of a language, for the statements of a solver. Each method returns lines (or a
/// text) without indentation; `Block` says where the walker indents.
pub(crate) trait Syntax {
    /// `cos(x)` / `sin(x)` (constant angles are folded, so rarely written).
    fn call(&self, f: &str, arg: &str) -> String;
    /// A new variable defined.
    fn define(&self, name: &str, value: &str) -> String;
    /// A variable declared before, assigned.
    fn assign(&self, name: &str, value: &str) -> String;
    /// Variables declared to be set in both arms of an `if` (none in Python).
    fn declare(&self, names: &[String]) -> Vec<String>;
    fn atan2(&self, y: &str, x: &str) -> String;
    /// The lines opening `if cond`; the body is indented one level.
    fn open_if(&self, cond: &str) -> String;
    /// The line between the arms, at the `if`'s indentation.
    fn else_line(&self) -> String;
    /// The line closing a block, at its opener's indentation (none in Python).
    fn close(&self) -> Option<String>;
    /// An arm without statements (Python's `pass`).
    fn empty(&self) -> Option<String>;
    /// The roots of `disc`: lines with their indentation (relative, in levels) before the body,
    /// the body's level, and how many blocks to close after it (from the innermost).
    fn roots(&self, r: &RootNames) -> (Vec<(usize, String)>, usize, usize);
    /// A joint vector pushed.
    fn push(&self, names: &[String]) -> Vec<String>;
    /// The indentation of one level.
    fn indent(&self) -> &'static str {
        "    "
    }
}

/// The names a `Roots` statement writes.
pub(crate) struct RootNames {
    pub(crate) disc: String,
    pub(crate) tol: String,
    pub(crate) count: String,
    pub(crate) sqrt: String,
    pub(crate) k: String,
    pub(crate) root: String,
}

impl Cmp {
    pub(crate) fn text(self) -> &'static str {
        match self {
            Cmp::Le => "<=",
            Cmp::Ge => ">=",
        }
    }
}

/// Writes the statements of a solver's body in a language: its identifiers chosen by `namer`
/// (every variable and temporary its own name), `level` the indentation of the body.
pub(crate) struct Walk<'a> {
    pub(crate) syntax: &'a dyn Syntax,
    pub(crate) names: Vec<String>,
    pub(crate) namer: Namer<'a>,
    pub(crate) temps: usize,
    pub(crate) out: String,
}

impl<'a> Walk<'a> {
    /// A walk whose variables are named by `namer`, in order of their index.
    pub(crate) fn new(syntax: &'a dyn Syntax, solver: &Solver, mut namer: Namer<'a>) -> Walk<'a> {
        let used = solver.used();
        let names = (0..solver.vars.len())
            .map(|v| {
                // An unused variable needs no name of its own (it is never written).
                if used.contains(&v) || solver.pose.iter().any(|(p, _, _)| *p == v) {
                    namer.name(&solver.vars[v])
                } else {
                    String::new()
                }
            })
            .collect();
        Walk {
            syntax,
            names,
            namer,
            temps: 0,
            out: String::new(),
        }
    }

    fn line(&mut self, level: usize, text: &str) {
        for _ in 0..level {
            self.out.push_str(self.syntax.indent());
        }
        self.out.push_str(text);
        self.out.push('\n');
    }

    fn operand(&self, o: &Operand) -> String {
        match o {
            Operand::Var(v) => self.names[*v].clone(),
            Operand::Num(x) => literal(*x),
        }
    }

    pub(crate) fn body(&mut self, body: &[Stmt], level: usize) {
        for s in body {
            self.stmt(s, level);
        }
    }

    fn stmt(&mut self, s: &Stmt, level: usize) {
        let syn = self.syntax;
        match s {
            Stmt::Let(b) => self.block(b, level),
            Stmt::Declare(vs) => {
                let names: Vec<String> = vs.iter().map(|v| self.names[*v].clone()).collect();
                for l in syn.declare(&names) {
                    self.line(level, &l);
                }
            }
            Stmt::Atan2 { var, y, x, assign } => {
                let value = syn.atan2(&self.operand(y), &self.operand(x));
                let name = self.names[*var].clone();
                let l = if *assign {
                    syn.assign(&name, &value)
                } else {
                    syn.define(&name, &value)
                };
                self.line(level, &l);
            }
            Stmt::If {
                cond,
                then,
                otherwise,
            } => {
                let c = format!(
                    "{} {} {}",
                    self.names[cond.lhs],
                    cond.cmp.text(),
                    self.operand(&cond.rhs)
                );
                self.line(level, &syn.open_if(&c));
                self.arm(then, level + 1);
                if !otherwise.is_empty() {
                    self.line(level, &syn.else_line());
                    self.arm(otherwise, level + 1);
                }
                if let Some(c) = syn.close() {
                    self.line(level, &c);
                }
            }
            Stmt::Roots {
                disc,
                tol,
                root,
                body,
            } => {
                let names = RootNames {
                    disc: self.names[*disc].clone(),
                    tol: literal(*tol),
                    count: self.namer.name(&format!("n_{}", self.names[*root])),
                    sqrt: self.namer.name(&format!("sq_{}", self.names[*root])),
                    k: self.namer.name(&format!("k_{}", self.names[*root])),
                    root: self.names[*root].clone(),
                };
                let (head, inner, closes) = syn.roots(&names);
                for (l, text) in head {
                    self.line(level + l, &text);
                }
                self.arm(body, level + inner);
                if let Some(c) = syn.close() {
                    for k in (0..closes).rev() {
                        self.line(level + k, &c);
                    }
                }
            }
            Stmt::Push(vs) => {
                let names: Vec<String> = vs.iter().map(|v| self.names[*v].clone()).collect();
                for l in syn.push(&names) {
                    self.line(level, &l);
                }
            }
        }
    }

    fn arm(&mut self, body: &[Stmt], level: usize) {
        if body.is_empty() {
            if let Some(e) = self.syntax.empty() {
                self.line(level, &e);
            }
            return;
        }
        self.body(body, level);
    }

    fn block(&mut self, b: &Block, level: usize) {
        let Some(low) = &b.lowered else { return };
        let dag = &low.dag;
        let mut names: Vec<Option<String>> = vec![None; low.schedule.uses.len()];
        for (i, v) in low.inputs.iter().enumerate() {
            names[i] = Some(self.names[*v].clone());
        }
        for &t in &low.schedule.temps {
            self.temps += 1;
            names[t] = Some(self.namer.name(&format!("t{}", self.temps)));
        }
        let syn = self.syntax;
        let call = |f: &str, a: &str| syn.call(f, a);
        let w = Writer {
            dag,
            names: &names,
            call: &call,
        };
        let pad = " ".repeat(4 * (level + 2));
        for &t in &low.schedule.temps {
            let name = names[t].clone().unwrap_or_default();
            let def = wrap_lines(&w.definition(t), 88, &pad);
            self.line(level, &syn.define(&name, &def));
        }
        for (k, (v, _, assign)) in b.outputs.iter().enumerate() {
            let value = wrap_lines(&w.entry(dag.outputs[k]), 88, &pad);
            let name = self.names[*v].clone();
            let l = if *assign {
                syn.assign(&name, &value)
            } else {
                syn.define(&name, &value)
            };
            self.line(level, &l);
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

/// Everything a language writer needs for a solver: the header's lines, the function's name
/// and its program.
pub(crate) struct SolverProgram {
    pub(crate) header: Vec<String>,
    pub(crate) name: String,
    pub(crate) solver: Solver,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::codegen::{c, python, rust};

    /// The roots of x (±√x, one root 0 within the tolerance, none below): a program whose
    /// first block also computes a value nothing reads.
    fn roots_of_x() -> SolverProgram {
        let mut s = Solver::new("roots");
        s.joints = vec![("q1".into(), false)];
        s.most = 2;
        let x = s.var("x");
        s.pose.push((x, 0, 3));
        let d = s.var("d");
        let unused = s.var("unused");
        let r = s.var("r");
        s.body = vec![
            block(vec![
                (d, Solver::expr(x), false),
                (
                    unused,
                    Expr::mul(vec![Solver::expr(x), Solver::expr(x)]),
                    false,
                ),
            ]),
            Stmt::Roots {
                disc: d,
                tol: 1e-12,
                root: r,
                body: vec![Stmt::Push(vec![r])],
            },
        ];
        s.finish().unwrap();
        SolverProgram {
            header: vec!["h".into()],
            name: "f_roots".into(),
            solver: s,
        }
    }

    #[test]
    fn what_nothing_reads_is_dropped() {
        let p = roots_of_x();
        let Stmt::Let(b) = &p.solver.body[0] else {
            panic!("a block first")
        };
        assert_eq!(b.outputs.len(), 1);
        for code in [
            python::write_solver(&p),
            c::write_solver(&p),
            rust::write_solver(&p),
        ] {
            assert!(!code.contains("unused"), "{code}");
        }
    }

    #[test]
    fn roots_are_written_in_each_language() {
        let p = roots_of_x();
        // (language, the roots as written)
        let cases = [
            (
                python::write_solver(&p),
                "    d = x\n    if d >= -1e-12:\n        n_r = 2 if d > 1e-12 else 1\n        sq_r = math.sqrt(d) if n_r == 2 else 0.0\n        for k_r in range(n_r):\n            r = sq_r if k_r == 0 else -sq_r\n            solutions.append([r])\n    return solutions\n",
            ),
            (
                c::write_solver(&p),
                "    const double d = x;\n    if (d >= -1e-12) {\n        const int n_r = d > 1e-12 ? 2 : 1;\n        const double sq_r = n_r == 2 ? sqrt(d) : 0.0;\n        int k_r;\n        for (k_r = 0; k_r < n_r; k_r++) {\n            const double r = k_r == 0 ? sq_r : -sq_r;\n            if (count < 2) {\n                q[count][0] = r;\n                count++;\n            }\n        }\n    }\n    return count;\n",
            ),
            (
                rust::write_solver(&p),
                "    let d = x;\n    if d >= -1e-12 {\n        let n_r = if d > 1e-12 { 2 } else { 1 };\n        let sq_r = if n_r == 2 { f64::sqrt(d) } else { 0.0 };\n        for k_r in 0..n_r {\n            let r = if k_r == 0 { sq_r } else { -sq_r };\n            solutions.push([r]);\n        }\n    }\n    solutions\n",
            ),
        ];
        for (code, want) in cases {
            assert!(code.contains(want), "{code}");
        }
        assert!(c::write_solver(&p).contains("int f_roots(const double T[16], double q[2][1])"));
        assert!(
            rust::write_solver(&p).contains("pub fn f_roots(T: &[[f64; 4]; 4]) -> Vec<[f64; 1]>")
        );
        assert!(python::write_solver(&p).contains("def f_roots(T):"));
    }
}
