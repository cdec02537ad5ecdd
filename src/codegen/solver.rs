//! The solver shape of code export: one function from a 4×4 pose to every joint vector that
//! reaches it (closed-form inverse kinematics), beside the matrix shape of `write.rs`.
//!
//! A kind builds the program (`kinds::common::solver`, in the kinds' own layer, since the kinds
//! may not use code export) from its derivation; the language writers render it through
//! [`Syntax`], walking its statements here; nothing here knows a kind.

use crate::codegen::write::{Namer, Writer, literal, wrap_lines};
use crate::kinds::common::solver::{Block, Operand, Solver, Stmt};

/// The syntax of a language, for the statements of a solver. Each method returns lines (or a
/// text) without indentation; `Block` says where the walker indents.
pub(crate) trait Syntax {
    /// `cos(x)` / `sin(x)` (constant angles are folded, so rarely written).
    fn call(&self, f: &str, arg: &str) -> String;
    /// A new variable defined.
    fn define(&self, name: &str, value: &str) -> String;
    /// A variable declared before, assigned (`name = value;` in the brace languages).
    fn assign(&self, name: &str, value: &str) -> String {
        format!("{name} = {value};")
    }
    /// Variables declared to be set in both arms of an `if` (none in Python).
    fn declare(&self, names: &[String]) -> Vec<String>;
    fn atan2(&self, y: &str, x: &str) -> String;
    /// The lines opening `if cond`; the body is indented one level.
    fn open_if(&self, cond: &str) -> String;
    /// The line between the arms, at the `if`'s indentation.
    fn else_line(&self) -> String {
        "} else {".into()
    }
    /// The line closing a block, at its opener's indentation (none in Python).
    fn close(&self) -> Option<String> {
        Some("}".into())
    }
    /// An arm without statements (Python's `pass`; nothing in the brace languages).
    fn empty(&self) -> Option<String> {
        None
    }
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
    use crate::algebra::expr::Expr;
    use crate::codegen::{c, python, rust};
    use crate::kinds::common::solver::block;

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
