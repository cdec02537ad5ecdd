//! Python: plain `math`, nested lists by default; `as_array=True` returns a NumPy array.

use crate::codegen::reserved;
use crate::codegen::solver::{RootNames, SolverProgram, Syntax, Walk};
use crate::codegen::write::{
    Namer, Program, Writer, capitalised, identifiers, inert, literal, wrap_lines,
};

/// The code's own names: the joint values, the option and the matrix.
const OWN: &[&str] = &["q", "as_array", "T", "J"];

/// Python's reserved words ([`reserved::python`]: keywords, builtins, `math`, `numpy`) and the
/// code's own names.
pub(crate) fn is_reserved(s: &str) -> bool {
    reserved::python(s) || OWN.contains(&s)
}

/// A line of a `#` comment: the text made [`inert`], so no line break or other character
/// ends the comment or hides code.
fn comment(text: &str) -> String {
    format!("# {}\n", inert(text))
}

/// Text inside a `"""` docstring: [`inert`], with `\` and `"` escaped, so that it neither
/// ends the string nor starts an escape.
fn docstring(text: &str) -> String {
    inert(text).replace('\\', "\\\\").replace('"', "\\\"")
}

pub(crate) fn write(p: &Program) -> String {
    // The encoding is declared on the first line, as Python reads a declaration on either of
    // the first two lines: the next one, which names the problem's file, cannot declare another.
    let mut out = String::from("# -*- coding: utf-8 -*-\n");
    for line in &p.header {
        out.push_str(&comment(line));
    }
    out.push_str("\nimport math\n");
    for f in &p.functions {
        let (inputs, names) = identifiers(p, f, &is_reserved);
        let w = Writer {
            dag: &f.dag,
            names: &names,
            call: &|func, arg| format!("math.{func}({arg})"),
        };
        let n = p.signature.joints.len();
        let k = p.signature.scalars();
        let params = &inputs[n..n + k];
        // The arrays the function takes: (name, what, its inputs' names, their names here).
        let mut arrays = vec![("q", "joint values", &p.signature.joints, &inputs[..n])];
        if f.takes.rates {
            arrays.push((
                "qd",
                "joint rates",
                &p.signature.rates,
                &inputs[n + k..n + k + n],
            ));
        }
        if f.takes.accels {
            arrays.push((
                "qdd",
                "joint accelerations",
                &p.signature.accels,
                &inputs[n + k + n..],
            ));
        }
        let mut args: Vec<String> = arrays.iter().map(|a| a.0.to_string()).collect();
        args.extend(params.iter().cloned());
        args.push("as_array=False".into());
        out.push_str(&format!("\n\ndef {}({}):\n", f.name, args.join(", ")));
        let lists: Vec<String> = (arrays.iter())
            .map(|(a, _, ins, _)| {
                let names: Vec<&str> = ins.iter().map(|j| j.name.as_str()).collect();
                format!("{a} = [{}]", names.join(", "))
            })
            .collect();
        let shape = if f.takes.vector {
            format!("a list of {} values", f.rows)
        } else {
            format!("a list of {} rows", f.rows)
        };
        out.push_str(&format!(
            "    \"\"\"{}\"\"\"\n",
            docstring(&format!(
                "{}: {}; {shape}, or a numpy.array with as_array=True.",
                capitalised(&f.doc),
                lists.join(", "),
            ))
        ));
        for (a, what, _, names) in &arrays {
            out.push_str(&format!(
                "    if len({a}) != {n}:\n        raise ValueError(\"{} takes {n} {what}, got %d\" % len({a}))\n",
                f.name
            ));
            match n {
                0 => {}
                1 => out.push_str(&format!("    ({},) = {a}\n", names[0])),
                _ => out.push_str(&format!("    {} = {a}\n", names.join(", "))),
            }
        }
        for &t in &f.schedule.temps {
            let name = names[t].as_deref().unwrap_or_default();
            let def = wrap_lines(&w.definition(t), 88, "        ");
            if def.contains('\n') {
                out.push_str(&format!("    {name} = (\n        {def}\n    )\n"));
            } else {
                out.push_str(&format!("    {name} = {def}\n"));
            }
        }
        let m = f.symbol;
        out.push_str(&format!("    {m} = [\n"));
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
        out.push_str("    ]\n");
        out.push_str(&format!(
            "    if as_array:\n        import numpy\n\n        return numpy.array({m}, dtype=float)\n    return {m}\n"
        ));
    }
    out
}

/// The code's own names in a solver: the pose and the list of solutions.
const SOLVER_OWN: &[&str] = &["T", "solutions"];

struct PythonSyntax;

impl Syntax for PythonSyntax {
    fn call(&self, f: &str, arg: &str) -> String {
        format!("math.{f}({arg})")
    }
    fn define(&self, name: &str, value: &str) -> String {
        if value.contains('\n') {
            format!("{name} = ({value})")
        } else {
            format!("{name} = {value}")
        }
    }
    fn assign(&self, name: &str, value: &str) -> String {
        self.define(name, value)
    }
    fn declare(&self, _names: &[String]) -> Vec<String> {
        Vec::new()
    }
    fn atan2(&self, y: &str, x: &str) -> String {
        format!("math.atan2({y}, {x})")
    }
    fn open_if(&self, cond: &str) -> String {
        format!("if {cond}:")
    }
    fn else_line(&self) -> String {
        "else:".into()
    }
    fn close(&self) -> Option<String> {
        None
    }
    fn empty(&self) -> Option<String> {
        Some("pass".into())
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
                (0, format!("if {disc} >= -{tol}:")),
                (1, format!("{count} = 2 if {disc} > {tol} else 1")),
                (
                    1,
                    format!("{sqrt} = math.sqrt({disc}) if {count} == 2 else 0.0"),
                ),
                (1, format!("for {k} in range({count}):")),
                (2, format!("{root} = {sqrt} if {k} == 0 else -{sqrt}")),
            ],
            2,
            0,
        )
    }
    fn push(&self, names: &[String]) -> Vec<String> {
        vec![format!("solutions.append([{}])", names.join(", "))]
    }
}

/// A solver: `def NAME(T)` from a 4×4 pose (nested lists or a NumPy array) to a list of joint
/// vectors (lists).
pub(crate) fn write_solver(p: &SolverProgram) -> String {
    let s = &p.solver;
    let mut out = String::from("# -*- coding: utf-8 -*-\n");
    for line in &p.header {
        out.push_str(&comment(line));
    }
    out.push_str("\nimport math\n");
    let reserved = |n: &str| is_reserved(n) || SOLVER_OWN.contains(&n);
    let namer = Namer::new(&reserved, &[p.name.as_str()]);
    let mut walk = Walk::new(&PythonSyntax, s, namer);
    out.push_str(&format!("\n\ndef {}(T):\n", p.name));
    out.push_str("    \"\"\"");
    for (k, line) in s.doc.iter().enumerate() {
        if k > 0 {
            out.push_str("\n\n    ");
        }
        out.push_str(&docstring(line));
    }
    out.push_str("\n    \"\"\"\n");
    let used = s.used();
    for (v, i, j) in &s.pose {
        if used.contains(v) {
            out.push_str(&format!("    {} = T[{i}][{j}]\n", walk.names[*v]));
        }
    }
    for (v, x) in &s.constants {
        if used.contains(v) {
            out.push_str(&format!("    {} = {}\n", walk.names[*v], literal(*x)));
        }
    }
    out.push_str("    solutions = []\n");
    walk.body(&s.body, 1);
    out.push_str(&walk.out);
    out.push_str("    return solutions\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_and_docstrings_cannot_end() {
        assert_eq!(comment("a\nimport os"), "# a<U+000A>import os\n");
        assert_eq!(comment("a\rb"), "# a<U+000D>b\n");
        // (text, inside """ … """)
        let cases: &[(&str, &str)] = &[
            ("\"\"\"", "\\\"\\\"\\\""),
            ("a\\", "a\\\\"),
            ("\\N{x}", "\\\\N{x}"),
            ("'''", "'''"),
        ];
        for (text, want) in cases {
            assert_eq!(docstring(text), *want, "{text:?}");
        }
    }
}
