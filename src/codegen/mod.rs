//! Code export: the verified closed form of a problem whose kind declares it (its `code.rs`:
//! the 4×4 transform of a DH chain, and the 6×n geometric Jacobian of a jacobian problem) as
//! functions in Python, C99 or Rust, from the joint values (and the values of the problem's
//! other symbols) to the matrices.
//!
//! The entries are the compact forms the kind derived and proved; they are lowered into one
//! hash-consed graph a function (`algebra::dag`), repeated products and sums are pulled out, and
//! each subexpression used more than once is computed once, as a temporary (`c1 = cos(theta1)`,
//! `C23 = cos(theta2 + theta3)`, `t4 = a2*c1`), in a deterministic order. The languages differ
//! only in their syntax (`python`, `c`, `rust`).

pub(crate) mod c;
pub(crate) mod python;
pub(crate) mod reserved;
pub(crate) mod rust;
pub(crate) mod solver;
pub(crate) mod write;

pub use write::{Constant, Input, InputKind, Signature};
pub(crate) use write::{Function, Program, Takes, one_line};

use std::collections::BTreeSet;
use std::path::Path;

use serde::Deserialize;

use crate::algebra::dag::Dag;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::symbol::Symbol;
use crate::kinds::Problem;
use crate::kinds::kind::Motion;
use crate::kinematics::dh::{Chain, Convention, Ends, Joint};
use crate::problem::diag::{Diagnostic, Source};
use crate::solution::SolveError;

/// The languages code is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, strum::EnumString, strum::VariantNames)]
#[strum(serialize_all = "kebab-case")]
pub enum Language {
    /// Python.
    Python,
    /// C.
    C,
    /// Rust.
    Rust,
}

impl Language {
    /// The language's name, as messages say it.
    pub fn name(self) -> &'static str {
        match self {
            Language::Python => "Python",
            Language::C => "C",
            Language::Rust => "Rust",
        }
    }
}

/// How to write the code.
#[derive(Clone, Debug)]
pub struct Options {
    /// The language to write.
    pub lang: Language,
    /// The prefix of the function names (`PREFIX_transform`, `PREFIX_jacobian`); by default
    /// the file name's stem, made an identifier (`puma560-craig.toml` → `puma560_craig`).
    pub name: Option<String>,
}

/// Why no code was written.
#[derive(Debug, thiserror::Error)]
pub enum CodegenError {
    /// Bad input: the file, its kind, or a name (exit 2).
    #[error("{0}")]
    Input(Box<Diagnostic>),
    /// The derivation failed its check (exit 1) or passed a budget (exit 2).
    #[error("{}", Diagnostic::file(.file, .error.to_string()))]
    Solve {
        /// The problem file.
        file: String,
        /// Why it could not be solved.
        error: SolveError,
    },
}

impl CodegenError {
    /// 1 for a failed verification, 2 for bad input.
    pub fn exit_code(&self) -> u8 {
        match self {
            CodegenError::Solve { error, .. } if error.is_failed_check() => 1,
            _ => 2,
        }
    }
}

/// Reads a problem file and writes its code.
pub fn codegen_file(path: &Path, opts: &Options) -> Result<String, CodegenError> {
    let text = crate::problem::read_problem(path).map_err(|d| CodegenError::Input(Box::new(d)))?;
    codegen(&path.display().to_string(), &text, opts)
}

/// The code of a problem given as text; `file` names it in diagnostics and (its last
/// component) in the header of the code.
pub fn codegen(file: &str, text: &str, opts: &Options) -> Result<String, CodegenError> {
    let problem = crate::kinds::parse(file, text).map_err(|d| CodegenError::Input(Box::new(d)))?;
    let src = Source { file, text };
    if problem.exports_solver() {
        let program = solver_program(&src, &problem, opts)?;
        return Ok(match opts.lang {
            Language::Python => python::write_solver(&program),
            Language::C => c::write_solver(&program),
            Language::Rust => rust::write_solver(&program),
        });
    }
    let program = program(&src, &problem, opts)?;
    Ok(match opts.lang {
        Language::Python => python::write(&program),
        Language::C => c::write(&program),
        Language::Rust => rust::write(&program),
    })
}

/// The inputs of the functions generated for a problem (`None` for a kind without a
/// transform, and for a solver, whose input is a pose).
pub fn signature(problem: &Problem) -> Option<Signature> {
    if problem.exports_solver() {
        return None;
    }
    (problem.export_names().contains(&"transform"))
        .then(|| inputs(problem))
        .flatten()
}

/// The inputs of the functions generated for a problem of any kind code export writes (the
/// dynamics' too: its rates, accelerations and constants); `None` for a kind it does not write.
pub fn inputs(problem: &Problem) -> Option<Signature> {
    let t = problem.export_table()?;
    let mut sig = signature_of(t.chain, t.ends);
    if let Some(m) = problem.export_motion() {
        with_motion(&mut sig, &m);
    }
    Some(sig)
}

/// A signature with the rates, accelerations and constants of a kind of motion; each rate
/// and acceleration of the kind of its joint.
fn with_motion(sig: &mut Signature, m: &Motion) {
    let kinds: Vec<InputKind> = sig.joints.iter().map(|j| j.kind).collect();
    let of = |names: &[Symbol]| -> Vec<Input> {
        (names.iter().zip(&kinds))
            .map(|(s, k)| Input {
                name: s.name().to_string(),
                kind: *k,
            })
            .collect()
    };
    sig.rates = of(&m.rates);
    sig.accels = of(&m.accels);
    let taken: BTreeSet<&str> = sig.params.iter().map(|p| p.name.as_str()).collect();
    sig.constants = (m.constants.iter())
        .filter(|(s, _)| !taken.contains(s.name()))
        .map(|(s, what)| Constant {
            name: s.name().to_string(),
            what,
        })
        .collect();
}

/// The first two lines of a generated file's header: what made it from which problem, and the
/// robot with its convention.
fn opening(
    file_name: &str,
    problem: &Problem,
    robot: Option<&str>,
    convention: Convention,
) -> [String; 2] {
    let convention = match convention {
        Convention::Standard => "standard DH: A_i = Rz(theta_i)·Tz(d_i)·Tx(a_i)·Rx(alpha_i)",
        Convention::Modified => {
            "modified DH (Craig): A_i = Rx(alpha_{i-1})·Tx(a_{i-1})·Rz(theta_i)·Tz(d_i)"
        }
    };
    [
        format!(
            "Generated by kinematex {} from {file_name}: \"{}\". Do not edit; regenerate instead.",
            env!("CARGO_PKG_VERSION"),
            one_line(problem.title())
        ),
        match robot {
            Some(r) => format!("Robot: {}. Convention: {convention}.", one_line(r)),
            None => format!("Convention: {convention}."),
        },
    ]
}

fn signature_of(chain: &Chain, ends: &Ends) -> Signature {
    let joints: Vec<Input> = chain
        .links
        .iter()
        .filter_map(|l| {
            l.variable.as_ref().map(|v| Input {
                name: v.name().to_string(),
                kind: if l.joint == Joint::Prismatic {
                    InputKind::Prismatic
                } else {
                    InputKind::Revolute
                },
            })
        })
        .collect();
    let vars = chain.variables();
    let mut lengths = BTreeSet::new();
    let mut angles = BTreeSet::new();
    for l in &chain.links {
        lengths.extend(l.a.symbols());
        lengths.extend(l.d.symbols());
        angles.extend(l.alpha.terms().iter().map(|(s, _)| s.clone()));
        angles.extend(l.theta.terms().iter().map(|(s, _)| s.clone()));
    }
    // The base and tool frames' symbols: their angles (rpy) and their lengths (xyz).
    let (frame_all, frame_angles) = ends.symbols();
    angles.extend(frame_angles.iter().cloned());
    lengths.extend(frame_all.into_iter().filter(|s| !frame_angles.contains(s)));
    let mut all: BTreeSet<Symbol> = lengths.union(&angles).cloned().collect();
    all.retain(|s| !vars.contains(s));
    let params = all
        .into_iter()
        .map(|s| Input {
            kind: if angles.contains(&s) {
                InputKind::Angle
            } else {
                InputKind::Length
            },
            name: s.name().to_string(),
        })
        .collect();
    Signature {
        joints,
        params,
        constants: Vec::new(),
        rates: Vec::new(),
        accels: Vec::new(),
    }
}

#[derive(Deserialize)]
struct KindKey {
    kind: toml::Spanned<String>,
}

fn program(src: &Source, problem: &Problem, opts: &Options) -> Result<Program, CodegenError> {
    let (Some(table), Some(derived)) = (problem.export_table(), problem.export_functions()) else {
        let span = toml::from_str::<KindKey>(src.text)
            .map(|k| k.kind.span())
            .unwrap_or(0..0);
        let d = src
            .error(
                span,
                format!(
                    "a problem of kind `{}` has no closed form to write as code",
                    problem.kind()
                ),
            )
            .field("kind")
            .expected(format!(
                "a problem of kind {}",
                crate::kinds::exported_kinds().join(" or ")
            ))
            .hint("code is written for the closed forms of DH chains: the 4×4 transform of a dh-forward problem, the Jacobian too of a jacobian problem, the inverse kinematics of a six-joint arm (an ik-spatial problem), and the inverse dynamics of a dynamics problem");
        return Err(CodegenError::Input(Box::new(d)));
    };
    let (chain, ends, robot) = (table.chain, table.ends, table.robot);
    let derived = derived.map_err(|error| CodegenError::Solve {
        file: src.file.to_string(),
        error,
    })?;

    let file_name = Path::new(src.file)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| src.file.to_string());
    let prefix = prefix(src.file, &file_name, problem, opts)?;
    let mut signature = signature_of(chain, ends);
    let motion = problem.export_motion();
    if let Some(m) = &motion {
        with_motion(&mut signature, m);
    }
    let inputs: Vec<Symbol> = signature.names().into_iter().map(Symbol::new).collect();
    let functions = derived
        .into_iter()
        .map(|f| {
            let takes = motion
                .as_ref()
                .map_or(Takes::default(), |m| (m.takes)(f.what));
            function(f.what, f.symbol, &prefix, &f.matrix, &inputs, f.doc, takes)
        })
        .collect::<Result<Vec<_>, _>>()?;
    // A function takes the rates or accelerations only where it says so.
    let (n, k) = (signature.joints.len(), signature.scalars());
    for f in &functions {
        let used = &f.schedule.used_inputs;
        if (!f.takes.rates && used[n + k..n + k + signature.rates.len()].contains(&true))
            || (!f.takes.accels && used[n + k + signature.rates.len()..].contains(&true))
        {
            return Err(CodegenError::Input(Box::new(Diagnostic::file(
                src.file,
                format!(
                    "`{}` uses a joint rate or acceleration it does not take",
                    f.name
                ),
            ))));
        }
    }
    let [made, robot_line] = opening(&file_name, problem, robot, chain.convention);
    let mut header = vec![
        made,
        robot_line,
        format!(
            "Joints, in order: {}.",
            signature
                .joints
                .iter()
                .enumerate()
                .map(|(i, j)| format!("q[{i}] = {} ({})", j.name, unit(j.kind)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    ];
    if !signature.rates.is_empty() {
        header.push(format!(
            "Joint rates and accelerations, in the same order: {}.",
            (signature.rates.iter().zip(&signature.accels).enumerate())
                .map(|(i, (r, a))| format!("qd[{i}] = {}, qdd[{i}] = {}", r.name, a.name))
                .collect::<Vec<_>>()
                .join("; ")
        ));
    }
    if signature.scalars() > 0 {
        let after = if signature.rates.is_empty() {
            "the joints"
        } else {
            "the joint arrays"
        };
        header.push(format!(
            "Parameters, after {after}: {}.",
            (signature.params.iter())
                .map(|p| format!("{} ({})", p.name, unit(p.kind)))
                .chain(
                    signature
                        .constants
                        .iter()
                        .map(|c| format!("{} ({})", c.name, c.what))
                )
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    header.push(
        "Angles in radians; lengths in the problem's units. The closed form was derived and verified (exactly and numerically) by kinematex; each shared subexpression is computed once.".into(),
    );
    for f in &functions {
        header.push(format!(
            "{}: {}; {} temporaries, {} operations.",
            f.name,
            f.doc,
            f.schedule.temps.len(),
            f.dag.operations(&f.schedule)
        ));
    }
    Ok(Program {
        header,
        signature,
        functions,
    })
}

/// The program of a kind whose export is a solver: its header (the file, the robot, the
/// convention, the joints in order) and the kind's program, named by the prefix.
fn solver_program(
    src: &Source,
    problem: &Problem,
    opts: &Options,
) -> Result<solver::SolverProgram, CodegenError> {
    let table = problem.export_table().ok_or_else(|| {
        CodegenError::Input(Box::new(Diagnostic::file(src.file, "no table to write")))
    })?;
    let (chain, robot) = (table.chain, table.robot);
    let mut program = problem
        .export_solver()
        .ok_or_else(|| {
            CodegenError::Input(Box::new(Diagnostic::file(src.file, "no solver to write")))
        })?
        .map_err(|error| CodegenError::Solve {
            file: src.file.to_string(),
            error,
        })?;
    program.finish().map_err(|u| {
        CodegenError::Input(Box::new(Diagnostic::file(
            src.file,
            format!("the solver uses `{u}`, which is not one of its values"),
        )))
    })?;
    let file_name = Path::new(src.file)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| src.file.to_string());
    let prefix = prefix(src.file, &file_name, problem, opts)?;
    let [made, robot_line] = opening(&file_name, problem, robot, chain.convention);
    let header = vec![
        made,
        robot_line,
        format!(
            "Joints, in order: {}.",
            program
                .joints
                .iter()
                .enumerate()
                .map(|(i, (name, prismatic))| format!(
                    "q[{i}] = {name} ({})",
                    unit(if *prismatic {
                        InputKind::Prismatic
                    } else {
                        InputKind::Revolute
                    })
                ))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        "Angles in radians; lengths in the problem's units. The closed form was derived and verified by kinematex (every branch put back through the forward kinematics); each shared subexpression of a step is computed once.".into(),
    ];
    Ok(solver::SolverProgram {
        header,
        name: format!("{prefix}_{}", program.what),
        solver: program,
    })
}

fn function(
    what: &'static str,
    symbol: &'static str,
    prefix: &str,
    m: &Matrix<Expr>,
    inputs: &[Symbol],
    doc: String,
    takes: Takes,
) -> Result<Function, CodegenError> {
    let mut dag = Dag::new(inputs.to_vec());
    for e in m.entries() {
        dag.output(e).map_err(|u| {
            CodegenError::Input(Box::new(Diagnostic::file(
                "",
                format!("the closed form uses `{}`, which is not an input", u.0),
            )))
        })?;
    }
    dag.share();
    let schedule = dag.schedule();
    Ok(Function {
        symbol,
        name: format!("{prefix}_{what}"),
        rows: m.rows(),
        cols: m.cols(),
        doc,
        dag,
        schedule,
        takes,
    })
}

/// The prefix of the function names: `--name`, refused unless it is an identifier whose
/// functions' names the language does not reserve; by default the file name's stem made an
/// identifier, with `robot_` before it where any of the languages reserves the names it makes
/// (C reserves `str…`, `to…`: `tool-arm.toml` → `robot_tool_arm`), so that the functions have
/// the same names in every language.
fn prefix(
    file: &str,
    file_name: &str,
    problem: &Problem,
    opts: &Options,
) -> Result<String, CodegenError> {
    let names = |prefix: &str| -> Vec<String> {
        (problem.export_names().iter())
            .map(|what| format!("{prefix}_{what}"))
            .collect()
    };
    let reserved_in = |lang: Language, name: &str| match lang {
        Language::Python => python::is_reserved(name),
        Language::C => c::is_reserved(name),
        Language::Rust => rust::is_reserved(name),
    };
    let Some(n) = &opts.name else {
        let stem = Path::new(file_name)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned());
        let id = identifier_prefix(stem.as_deref().unwrap_or("robot"));
        let taken = names(&id).iter().any(|name| {
            [Language::Python, Language::C, Language::Rust]
                .into_iter()
                .any(|l| reserved_in(l, name))
        });
        return Ok(if taken { format!("robot_{id}") } else { id });
    };
    let id = identifier_prefix(n);
    if id != *n {
        return Err(CodegenError::Input(Box::new(
            Diagnostic::file(file, format!("`{n}` is not a name for the functions"))
                .field("--name")
                .expected("an identifier: a letter, then letters, digits or `_`")
                .hint(format!("try `{id}`")),
        )));
    }
    if let Some(name) = names(&id)
        .into_iter()
        .find(|name| reserved_in(opts.lang, name))
    {
        return Err(CodegenError::Input(Box::new(
            Diagnostic::file(
                file,
                format!(
                    "`{n}` makes the function name `{name}`, which {} reserves",
                    opts.lang.name()
                ),
            )
            .field("--name")
            .expected(format!(
                "a prefix whose function names {} does not reserve",
                opts.lang.name()
            ))
            .hint(format!("try `robot_{id}`")),
        )));
    }
    Ok(id)
}

fn unit(k: InputKind) -> &'static str {
    match k {
        InputKind::Revolute => "revolute, rad",
        InputKind::Prismatic => "prismatic, length",
        InputKind::Length => "length",
        InputKind::Angle => "angle, rad",
    }
}

/// A name made an identifier: letters, digits and `_`, starting with a letter (leading digits
/// and marks dropped), lower case, runs of `_` collapsed; `robot` if nothing is left.
pub(crate) fn identifier_prefix(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        let c = if c.is_ascii_alphanumeric() {
            c.to_ascii_lowercase()
        } else {
            '_'
        };
        if out.is_empty() && !c.is_ascii_alphabetic() {
            continue;
        }
        if c == '_' && out.ends_with('_') {
            continue;
        }
        out.push(c);
    }
    let out = out.trim_end_matches('_').to_string();
    if out.is_empty() { "robot".into() } else { out }
}

#[cfg(test)]
mod tests {
    use super::write::*;
    use super::*;

    #[test]
    fn names_avoid_keywords_and_each_other() {
        let reserved = |s: &str| ["lambda", "q", "T"].contains(&s);
        let mut n = Namer::new(&reserved, &["scara_transform"]);
        assert_eq!(n.name("lambda"), "lambda_");
        assert_eq!(n.name("q"), "q_");
        assert_eq!(n.name("c1"), "c1");
        assert_eq!(n.name("c1"), "c1_");
        assert_eq!(n.name("c1"), "c1_2");
        assert_eq!(n.name("scara_transform"), "scara_transform_");
        assert_eq!(n.name("2x"), "_2x");
    }

    #[test]
    fn each_language_refuses_its_keywords() {
        // (language's check, names it must refuse, names it must accept)
        type Reserved = fn(&str) -> bool;
        let cases: &[(Reserved, &[&str], &[&str])] = &[
            (
                python::is_reserved,
                &[
                    "lambda", "def", "None", "math", "as_array", "q", "float", "len", "print",
                    "np", "match",
                ],
                &["theta1", "a2", "L11", "double", "fn"],
            ),
            (
                c::is_reserved,
                &[
                    "double", "int", "y1", "gamma", "cos", "NAN", "_Bool", "__x", "q", "p", "T",
                    "NULL", "errno", "EOF", "I", "complex", "strain", "sinf", "new",
                ],
                &["theta1", "a2", "lambda", "fn", "_x"],
            ),
            (
                rust::is_reserved,
                &[
                    "fn", "let", "self", "type", "match", "q", "Ok", "Err", "Some", "None", "Box",
                    "u8", "String",
                ],
                &["theta1", "a2", "lambda", "double", "L11"],
            ),
        ];
        for (reserved, refused, accepted) in cases {
            for name in *refused {
                assert!(reserved(name), "{name}");
                let got = Namer::new(reserved, &[]).name(name);
                assert!(!reserved(&got) && got != *name, "{name} → {got}");
                // `_` added where that frees it, else `v` before it (C's `NAN_` is reserved too).
                if !name.starts_with('_') && !reserved(&format!("{name}_")) {
                    assert_eq!(got, format!("{name}_"));
                }
            }
            for name in *accepted {
                assert!(!reserved(name), "{name}");
            }
        }
    }

    #[test]
    fn prefixes_and_literals() {
        assert_eq!(identifier_prefix("puma560-craig"), "puma560_craig");
        assert_eq!(
            identifier_prefix("05-jacobian-puma560-craig"),
            "jacobian_puma560_craig"
        );
        assert_eq!(identifier_prefix("--"), "robot");
        assert_eq!(literal(0.4318), "0.4318");
        assert_eq!(literal(2.0), "2.0");
        assert_eq!(
            literal(std::f64::consts::FRAC_1_SQRT_2),
            "0.7071067811865476"
        );
        assert_eq!(literal(1e-20), "1e-20");
        assert_eq!(literal(1e20), "1e20");
        for v in [0.1, 1.0 / 3.0, 2f64.sqrt() / 2.0, 1e-300] {
            assert_eq!(literal(v).parse::<f64>().unwrap(), v);
        }
    }

    #[test]
    fn long_sums_wrap_at_top_level_signs() {
        let e = "a*b + c*(d + e) - f*g + h";
        assert_eq!(wrap_lines(e, 8, "    "), "a*b + c*(d + e)\n    - f*g + h");
        assert_eq!(wrap_lines(e, 100, "  "), e);
    }
}
