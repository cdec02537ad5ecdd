//! C99: `void NAME(const double q[n], const double p[k], double T[16])`, row-major, no
//! allocation, `<math.h>` only.

use crate::codegen::reserved;
use crate::codegen::solver::{RootNames, SolverProgram, Syntax, Walk};
use crate::codegen::write::{
    Namer, Program, Writer, capitalised, identifiers, inert, literal, one_line, wrap_lines,
};

/// The code's own names: the joint values, the parameters and the matrices.
const OWN: &[&str] = &["q", "p", "T", "J"];

/// C's reserved words ([`reserved::c`]: keywords, the standard library's names and reserved
/// patterns) and the code's own names.
pub(crate) fn is_reserved(s: &str) -> bool {
    reserved::c(s) || OWN.contains(&s)
}

/// Text inside a `/* … */` comment: [`inert`], with a space put between `*` and `/` (either
/// way round: no `*/` ends the comment, no `/*` nests one, which `-Wcomment` refuses) and
/// between two `?` (no trigraph such as `??/`).
fn comment(text: &str) -> String {
    let mut out = String::new();
    let mut prev = None;
    for c in inert(text).chars() {
        if matches!(
            (prev, c),
            (Some('*'), '/') | (Some('/'), '*') | (Some('?'), '?')
        ) {
            out.push(' ');
        }
        out.push(c);
        prev = Some(c);
    }
    out
}

pub(crate) fn write(p: &Program) -> String {
    let mut out = String::from("/*\n");
    for line in &p.header {
        out.push_str(&format!(" * {}\n", comment(line)));
    }
    let n = p.signature.joints.len();
    let k = p.signature.scalars();
    if k > 0 {
        let ps: Vec<String> = (p.signature.names()[n..n + k].iter())
            .enumerate()
            .map(|(i, x)| format!("p[{i}] = {x}"))
            .collect();
        out.push_str(&format!(
            " * {}\n",
            comment(&format!(
                "In C the parameters are an array: {}.",
                ps.join(", ")
            ))
        ));
    }
    out.push_str(" */\n\n#include <math.h>\n");
    for f in &p.functions {
        let (inputs, names) = identifiers(p, f, &is_reserved);
        let w = Writer {
            dag: &f.dag,
            names: &names,
            call: &|func, arg| format!("{func}({arg})"),
        };
        let m = f.symbol;
        let size = f.rows * f.cols;
        let layout = if f.takes.vector {
            format!("{m}[i]")
        } else {
            format!("row-major: {m}[{}*row + col]", f.cols)
        };
        out.push_str(&format!(
            "\n/* {} */\n",
            comment(&format!("{}, {layout}.", capitalised(&one_line(&f.doc)),))
        ));
        // A chain without joints (every link fixed) takes no q: C has no empty arrays.
        let mut args = Vec::new();
        if n > 0 {
            args.push(format!("const double q[{n}]"));
        }
        // The arrays of the dynamics: the rates and accelerations, where the function takes them.
        let rates = n + k..n + k + p.signature.rates.len();
        let accels = rates.end..inputs.len();
        let mut arrays = Vec::new();
        if f.takes.rates && !rates.is_empty() {
            arrays.push(("qd", rates.clone()));
        }
        if f.takes.accels && !accels.is_empty() {
            arrays.push(("qdd", accels.clone()));
        }
        for (a, r) in &arrays {
            args.push(format!("const double {a}[{}]", r.len()));
        }
        if k > 0 {
            args.push(format!("const double p[{k}]"));
        }
        args.push(format!("double {m}[{size}]"));
        out.push_str(&format!("void {}({})\n{{\n", f.name, args.join(", ")));
        let used = &f.schedule.used_inputs;
        if n > 0 && !used[..n].iter().any(|u| *u) {
            out.push_str("    (void)q;\n");
        }
        for (a, r) in &arrays {
            if !used[r.clone()].iter().any(|u| *u) {
                out.push_str(&format!("    (void){a};\n"));
            }
        }
        if k > 0 && !used[n..n + k].iter().any(|u| *u) {
            out.push_str("    (void)p;\n");
        }
        for (i, name) in inputs.iter().enumerate() {
            if !used[i] {
                continue;
            }
            let src = if i < n {
                format!("q[{i}]")
            } else if i < n + k {
                format!("p[{}]", i - n)
            } else if rates.contains(&i) {
                format!("qd[{}]", i - rates.start)
            } else {
                format!("qdd[{}]", i - accels.start)
            };
            out.push_str(&format!("    const double {name} = {src};\n"));
        }
        for &t in &f.schedule.temps {
            let name = names[t].as_deref().unwrap_or_default();
            let def = wrap_lines(&w.definition(t), 88, "        ");
            out.push_str(&format!("    const double {name} = {def};\n"));
        }
        for i in 0..size {
            let e = wrap_lines(&w.entry(f.dag.outputs[i]), 88, "        ");
            out.push_str(&format!("    {m}[{i}] = {e};\n"));
        }
        out.push_str("}\n");
    }
    out
}

/// The code's own names in a solver: the pose, the solutions and their count.
const SOLVER_OWN: &[&str] = &["T", "q", "count"];

/// C's syntax; `most` bounds the solutions written.
struct CSyntax {
    most: usize,
}

impl Syntax for CSyntax {
    fn call(&self, f: &str, arg: &str) -> String {
        format!("{f}({arg})")
    }
    fn define(&self, name: &str, value: &str) -> String {
        format!("const double {name} = {value};")
    }
    fn declare(&self, names: &[String]) -> Vec<String> {
        vec![format!("double {};", names.join(", "))]
    }
    fn atan2(&self, y: &str, x: &str) -> String {
        format!("atan2({y}, {x})")
    }
    fn open_if(&self, cond: &str) -> String {
        format!("if ({cond}) {{")
    }
    fn roots(&self, r: &RootNames) -> (Vec<(usize, String)>, usize, usize) {
        let RootNames {
            disc,
            tol,
            count,
            sqrt,
            k,
            root,
        } = r;
        (
            vec![
                (0, format!("if ({disc} >= -{tol}) {{")),
                (1, format!("const int {count} = {disc} > {tol} ? 2 : 1;")),
                (
                    1,
                    format!("const double {sqrt} = {count} == 2 ? sqrt({disc}) : 0.0;"),
                ),
                (1, format!("int {k};")),
                (1, format!("for ({k} = 0; {k} < {count}; {k}++) {{")),
                (
                    2,
                    format!("const double {root} = {k} == 0 ? {sqrt} : -{sqrt};"),
                ),
            ],
            2,
            2,
        )
    }
    fn push(&self, names: &[String]) -> Vec<String> {
        let mut v = vec![format!("if (count < {}) {{", self.most)];
        for (i, n) in names.iter().enumerate() {
            v.push(format!("    q[count][{i}] = {n};"));
        }
        v.push("    count++;".into());
        v.push("}".into());
        v
    }
}

/// A solver: `int NAME(const double T[16], double q[most][n])` from a row-major 4×4 pose to
/// the joint vectors in `q`, returning their count.
pub(crate) fn write_solver(p: &SolverProgram) -> String {
    let s = &p.solver;
    let mut out = String::from("/*\n");
    for line in &p.header {
        out.push_str(&format!(" * {}\n", comment(line)));
    }
    out.push_str(" */\n\n#include <math.h>\n");
    let reserved = |n: &str| is_reserved(n) || SOLVER_OWN.contains(&n);
    let namer = Namer::new(&reserved, &[p.name.as_str()]);
    let syntax = CSyntax { most: s.most };
    let mut walk = Walk::new(&syntax, s, namer);
    out.push_str("\n/*\n");
    for line in &s.doc {
        out.push_str(&format!(" * {}\n", comment(line)));
    }
    out.push_str(" */\n");
    let (most, n) = (s.most, s.joints.len());
    out.push_str(&format!(
        "int {}(const double T[16], double q[{most}][{n}])\n{{\n",
        p.name
    ));
    let used = s.used();
    for (v, i, j) in &s.pose {
        if used.contains(v) {
            out.push_str(&format!(
                "    const double {} = T[{}];\n",
                walk.names[*v],
                4 * i + j
            ));
        }
    }
    for (v, x) in &s.constants {
        if used.contains(v) {
            out.push_str(&format!(
                "    const double {} = {};\n",
                walk.names[*v],
                literal(*x)
            ));
        }
    }
    out.push_str("    int count = 0;\n");
    walk.body(&s.body, 1);
    out.push_str(&walk.out);
    out.push_str("    return count;\n}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_cannot_end_nest_or_splice() {
        // (text, inside /* … */)
        let cases: &[(&str, &str)] = &[
            ("a */ b", "a * / b"),
            ("a /* b", "a / * b"),
            ("*/*/", "* / * /"),
            ("/*/", "/ * /"),
            ("??/", "? ?/"),
            ("???", "? ? ?"),
            ("a\nb", "a<U+000A>b"),
            ("// #include \\", "// #include \\"),
        ];
        for (text, want) in cases {
            assert_eq!(comment(text), *want, "{text:?}");
        }
    }
}
