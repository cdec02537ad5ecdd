//! Rust: a `pub fn` from `[f64; n]` (and the parameters, by name) to `[[f64; 4]; 4]`; no
//! dependencies, no `unsafe`.

use crate::codegen::reserved;
use crate::codegen::solver::{RootNames, SolverProgram, Syntax, Walk};
use crate::codegen::write::{
    Namer, Program, Writer, capitalised, identifiers, inert, literal, one_line, wrap_lines,
};

/// The code's own names: the joint values (and their name when unused).
const OWN: &[&str] = &["q", "_q"];

/// Rust's reserved words ([`reserved::rust`]: keywords, primitive types, the prelude) and the
/// code's own names.
pub(crate) fn is_reserved(s: &str) -> bool {
    reserved::rust(s) || OWN.contains(&s)
}

/// Text of a `//` or `///` comment: [`inert`], so no line break ends it and no bidirectional
/// control (which rustc refuses in comments) is in it.
fn comment(text: &str) -> String {
    inert(text)
}

pub(crate) fn write(p: &Program) -> String {
    let mut out = String::new();
    for line in &p.header {
        out.push_str(&format!("// {}\n", comment(line)));
    }
    let n = p.signature.joints.len();
    for f in &p.functions {
        let (inputs, names) = identifiers(p, f, &is_reserved);
        let w = Writer {
            dag: &f.dag,
            names: &names,
            call: &|func, arg| format!("f64::{func}({arg})"),
        };
        let used = &f.schedule.used_inputs;
        let q = if used[..n].iter().any(|u| *u) {
            "q"
        } else {
            "_q"
        };
        let mut args = vec![format!("{q}: [f64; {n}]")];
        // The arrays of the dynamics: the rates and accelerations, where the function takes them.
        let k = p.signature.scalars();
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
            let mark = if used[r.clone()].iter().any(|u| *u) {
                ""
            } else {
                "_"
            };
            args.push(format!("{mark}{a}: [f64; {}]", r.len()));
        }
        for (i, name) in inputs.iter().enumerate().skip(n).take(k) {
            // An unused parameter keeps its place, marked unused.
            let mark = if used[i] { "" } else { "_" };
            args.push(format!("{mark}{name}: f64"));
        }
        let joint_list: Vec<&str> = p.signature.joints.iter().map(|j| j.name.as_str()).collect();
        let mut lists = format!("the joint values q = [{}]", joint_list.join(", "));
        for (a, r) in &arrays {
            let what = if *a == "qd" { "rates" } else { "accelerations" };
            let names: Vec<&str> = inputs[r.clone()].iter().map(String::as_str).collect();
            lists.push_str(&format!(", the {what} {a} = [{}]", names.join(", ")));
        }
        out.push_str(&format!(
            "\n/// {}\n",
            comment(&format!("{}, for {lists}.", capitalised(&one_line(&f.doc)),))
        ));
        out.push_str("#[allow(non_snake_case, clippy::all, clippy::pedantic)]\n");
        let returns = if f.takes.vector {
            format!("[f64; {}]", f.rows)
        } else {
            format!("[[f64; {}]; {}]", f.cols, f.rows)
        };
        out.push_str(&format!(
            "pub fn {}({}) -> {returns} {{\n",
            f.name,
            args.join(", "),
        ));
        for (i, name) in inputs.iter().enumerate().take(n) {
            if used[i] {
                out.push_str(&format!("    let {name} = q[{i}];\n"));
            }
        }
        for (a, r) in &arrays {
            for i in r.clone() {
                if used[i] {
                    out.push_str(&format!("    let {} = {a}[{}];\n", inputs[i], i - r.start));
                }
            }
        }
        for &t in &f.schedule.temps {
            let name = names[t].as_deref().unwrap_or_default();
            let def = wrap_lines(&w.definition(t), 88, "        ");
            out.push_str(&format!("    let {name} = {def};\n"));
        }
        out.push_str("    [\n");
        for r in 0..f.rows {
            let row: Vec<String> = (0..f.cols)
                .map(|c| w.entry(f.dag.outputs[r * f.cols + c]))
                .collect();
            let text = if f.takes.vector {
                format!("{},", row.join(", "))
            } else {
                format!("[{}],", row.join(", "))
            };
            out.push_str(&format!(
                "        {}\n",
                wrap_lines(&text, 88, "            ")
            ));
        }
        out.push_str("    ]\n}\n");
    }
    out
}

/// The code's own names in a solver: the pose and the solutions.
const SOLVER_OWN: &[&str] = &["T", "solutions"];

struct RustSyntax;

impl Syntax for RustSyntax {
    fn call(&self, f: &str, arg: &str) -> String {
        format!("f64::{f}({arg})")
    }
    fn define(&self, name: &str, value: &str) -> String {
        format!("let {name} = {value};")
    }
    fn declare(&self, names: &[String]) -> Vec<String> {
        names.iter().map(|n| format!("let {n}: f64;")).collect()
    }
    fn atan2(&self, y: &str, x: &str) -> String {
        format!("f64::atan2({y}, {x})")
    }
    fn open_if(&self, cond: &str) -> String {
        format!("if {cond} {{")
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
                (0, format!("if {disc} >= -{tol} {{")),
                (
                    1,
                    format!("let {count} = if {disc} > {tol} {{ 2 }} else {{ 1 }};"),
                ),
                (
                    1,
                    format!("let {sqrt} = if {count} == 2 {{ f64::sqrt({disc}) }} else {{ 0.0 }};"),
                ),
                (1, format!("for {k} in 0..{count} {{")),
                (
                    2,
                    format!("let {root} = if {k} == 0 {{ {sqrt} }} else {{ -{sqrt} }};"),
                ),
            ],
            2,
            2,
        )
    }
    fn push(&self, names: &[String]) -> Vec<String> {
        vec![format!("solutions.push([{}]);", names.join(", "))]
    }
}

/// A solver: `pub fn NAME(T: &[[f64; 4]; 4]) -> Vec<[f64; n]>`, no dependencies.
pub(crate) fn write_solver(p: &SolverProgram) -> String {
    let s = &p.solver;
    let mut out = String::new();
    for line in &p.header {
        out.push_str(&format!("// {}\n", comment(line)));
    }
    let reserved = |n: &str| is_reserved(n) || SOLVER_OWN.contains(&n);
    let namer = Namer::new(&reserved, &[p.name.as_str()]);
    let mut walk = Walk::new(&RustSyntax, s, namer);
    out.push('\n');
    for (k, line) in s.doc.iter().enumerate() {
        if k > 0 {
            out.push_str("///\n");
        }
        out.push_str(&format!("/// {}\n", comment(line)));
    }
    out.push_str("#[allow(non_snake_case, clippy::all, clippy::pedantic)]\n");
    out.push_str(&format!(
        "pub fn {}(T: &[[f64; 4]; 4]) -> Vec<[f64; {}]> {{\n",
        p.name,
        s.joints.len()
    ));
    let used = s.used();
    for (v, i, j) in &s.pose {
        if used.contains(v) {
            out.push_str(&format!("    let {} = T[{i}][{j}];\n", walk.names[*v]));
        }
    }
    for (v, x) in &s.constants {
        if used.contains(v) {
            out.push_str(&format!(
                "    let {}: f64 = {};\n",
                walk.names[*v],
                literal(*x)
            ));
        }
    }
    out.push_str(&format!(
        "    let mut solutions = Vec::with_capacity({});\n",
        s.most
    ));
    walk.body(&s.body, 1);
    out.push_str(&walk.out);
    out.push_str("    solutions\n}\n");
    out
}
