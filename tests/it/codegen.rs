//! Code export: for every dh-forward and jacobian file under problems/ (the folders walked, so
//! new chapters are picked up), `kinematex codegen` writes Python, C and Rust; the C is compiled
//! with `cc -std=c99 -Wall -Wextra -Werror -pedantic`, the Rust with `rustc -D warnings`, the
//! Python run (with NumPy's path too where NumPy imports), each once for all problems, and at
//! 100 sampled configurations a problem every entry must agree with the crate's independent
//! nalgebra forward kinematics (and its numeric Jacobian) to 1e-12, relative to the largest
//! entry of the matrix (at least 1). Two fixtures (tests/fixtures/codegen/) add symbols named
//! like keywords, irrational constants and a chain without joints. Hostile input: file names,
//! titles and robot names that would end a comment (every line break, `*/`, `"""`, `coding=` …)
//! followed by code that would run, and symbols named after every word the C compiler knows
//! after the standard headers, Python's keywords and builtins and Rust's prelude; that code
//! differs from a plain twin's only in comments, compiles (C99, C11, GNU C11 after every standard
//! header; Rust 2021 and 2024), imports without running anything, and agrees with nalgebra. A
//! missing compiler or Python skips that language with a message, or fails the test where `CI`
//! is set. Snapshots of the code for the planar 2R and the SCARA; the errors of a kind without a
//! transform, of a missing or unknown language and of a reserved `--name`.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use kinematex::Problem;
use kinematex::algebra::random::Random;
use kinematex::codegen::{InputKind, Signature};
use kinematex::kinematics::dh::{Chain, Ends};

use crate::common::{python, require_or_skip, root, run, toml_files};

const SAMPLES: usize = 100;
const TOLERANCE: f64 = 1e-12;

/// One bundled problem with a transform: its file (relative), chain, inputs, samples and the
/// reference values.
struct Case {
    rel: String,
    jacobian: bool,
    signature: Signature,
    /// Each sample: joint values, then parameter values.
    samples: Vec<(Vec<f64>, Vec<f64>)>,
    /// The nalgebra transform of each sample, row-major.
    want_t: Vec<Vec<f64>>,
    /// The numeric Jacobian of each sample (6×n, row-major), for jacobian problems.
    want_j: Vec<Vec<f64>>,
}

fn sample(kind: InputKind, rng: &mut Random) -> f64 {
    use std::f64::consts::PI;
    match kind {
        InputKind::Revolute | InputKind::Angle => rng.uniform(-PI, PI),
        InputKind::Prismatic | InputKind::Length => rng.uniform(0.1, 1.0),
    }
}

fn chain(p: &Problem) -> (&Chain, &Ends) {
    match p {
        Problem::DhForward(l) => (&l.problem.chain, &l.problem.ends),
        Problem::Jacobian(l) => (&l.problem.chain, &l.problem.ends),
        _ => unreachable!("only chains are cases"),
    }
}

fn cases() -> Vec<Case> {
    let mut files = toml_files(&root().join("problems"));
    // Fixtures: names that are keywords of the languages, irrational constants, constant and
    // negated angles, a prismatic offset; a chain without joints.
    files.extend(toml_files(&root().join("tests/fixtures/codegen")));
    files
        .iter()
        .filter_map(|f| {
            let rel = f
                .strip_prefix(root())
                .expect("under the root")
                .to_string_lossy()
                .into_owned();
            case_of(f, rel, SAMPLES)
        })
        .collect()
}

/// The case of one problem file (`None` for a kind without a transform), with `n` samples;
/// `rel` names it on the command line (from the crate root) and seeds its samples.
fn case_of(f: &Path, rel: String, n: usize) -> Option<Case> {
    let p = kinematex::load(f).unwrap_or_else(|d| panic!("{d}"));
    let signature = kinematex::codegen::signature(&p)?;
    let (chain, ends) = chain(&p);
    // The crate's one generator, seeded per problem.
    let mut rng = Random::new(crate::common::seed_of(&rel));
    let mut samples = Vec::new();
    let (mut want_t, mut want_j) = (Vec::new(), Vec::new());
    for _ in 0..n {
        let q: Vec<f64> = signature
            .joints
            .iter()
            .map(|i| sample(i.kind, &mut rng))
            .collect();
        let k: Vec<f64> = signature
            .params
            .iter()
            .map(|i| sample(i.kind, &mut rng))
            .collect();
        let names: BTreeMap<&str, f64> = signature
            .joints
            .iter()
            .zip(&q)
            .chain(signature.params.iter().zip(&k))
            .map(|(i, v)| (i.name.as_str(), *v))
            .collect();
        let value = |s: &kinematex::algebra::symbol::Symbol| {
            *names
                .get(s.name())
                .unwrap_or_else(|| panic!("{rel}: no value for {s}"))
        };
        let t = kinematex::kinematics::dh_float::numeric_world(chain, ends, &value);
        // nalgebra is column-major: read it row by row.
        want_t.push((0..16).map(|i| t[(i / 4, i % 4)]).collect());
        if p.kind() == "jacobian" {
            let j = kinematex::kinematics::numeric_ik::numeric_jacobian_world(chain, ends, &value);
            let n = j.ncols();
            want_j.push((0..6 * n).map(|i| j[(i / n, i % n)]).collect());
        }
        samples.push((q, k));
    }
    Some(Case {
        rel,
        jacobian: p.kind() == "jacobian",
        signature,
        samples,
        want_t,
        want_j,
    })
}

/// The code of a case in one language, and the prefix of its functions' names.
struct Generated {
    prefix: String,
    code: String,
}

/// The code of a case in a language, through the command line; `name` prefixes its functions
/// (by default the file name's stem does).
fn generate(case: &Case, lang: &str, name: Option<&str>) -> Generated {
    let mut args = vec!["codegen", case.rel.as_str(), "--lang", lang];
    if let Some(n) = name {
        args.extend(["--name", n]);
    }
    let out = run(&args);
    assert!(
        out.status.success(),
        "{:?} ({lang}): {}",
        case.rel,
        String::from_utf8_lossy(&out.stderr)
    );
    let code = String::from_utf8(out.stdout).expect("UTF-8 code");
    let start = match lang {
        "c" => "void ",
        "rust" => "pub fn ",
        _ => "def ",
    };
    let prefix = code
        .lines()
        .find_map(|l| {
            Some(
                l.strip_prefix(start)?
                    .split_once("_transform(")?
                    .0
                    .to_string(),
            )
        })
        .unwrap_or_else(|| panic!("{:?} ({lang}): no transform function\n{code}", case.rel));
    Generated { prefix, code }
}

/// The bundled cases' code in a language, the functions of case k prefixed `k{k}`.
fn generate_all(cases: &[Case], lang: &str) -> Vec<Generated> {
    (cases.iter().enumerate())
        .map(|(k, c)| generate(c, lang, Some(&format!("k{k}"))))
        .collect()
}

/// Whether a tool runs (`tool --version`).
fn available(tool: &str) -> bool {
    Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Compares a driver's lines `k T s v…` / `k J s v…` against the references; every line of
/// every case must be there. Returns the largest error seen, relative to each matrix's scale.
fn compare(lang: &str, cases: &[Case], output: &str) -> f64 {
    let mut seen = vec![[0usize; 2]; cases.len()];
    let mut worst: f64 = 0.0;
    for line in output.lines() {
        let mut parts = line.split_whitespace();
        let (Some(k), Some(what), Some(s)) = (parts.next(), parts.next(), parts.next()) else {
            continue;
        };
        let (Ok(k), Ok(s)) = (k.parse::<usize>(), s.parse::<usize>()) else {
            continue;
        };
        let got: Vec<f64> = parts
            .map(|v| v.parse::<f64>().unwrap_or(f64::NAN))
            .collect();
        let case = &cases[k];
        let (want, slot) = match what {
            "T" => (&case.want_t[s], 0),
            "J" => (&case.want_j[s], 1),
            other => panic!("{lang}: unexpected line kind {other}"),
        };
        seen[k][slot] += 1;
        assert_eq!(got.len(), want.len(), "{lang} {}: entries", case.rel);
        let scale = want.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            let e = (g - w).abs() / scale;
            assert!(
                e <= TOLERANCE,
                "{lang} {} sample {s}, {what} entry {i}: got {g:e}, nalgebra {w:e} (error {e:e})",
                case.rel
            );
            worst = worst.max(e);
        }
    }
    for (k, c) in cases.iter().enumerate() {
        let n = c.samples.len();
        assert_eq!(seen[k][0], n, "{lang} {}: transforms printed", c.rel);
        let want_j = if c.jacobian { n } else { 0 };
        assert_eq!(seen[k][1], want_j, "{lang} {}: Jacobians printed", c.rel);
    }
    worst
}

/// Compiles the C of each case (`k{k}.c`, included after the given standard headers) with a
/// driver that prints every sample, with `cc` and the given flags, and runs it.
fn run_c(cases: &[Case], generated: &[Generated], headers: &[&str], flags: &[&str]) -> String {
    let dir = tempfile::tempdir().expect("a folder");
    let mut main = String::from("#include <stdio.h>\n");
    for h in headers {
        main.push_str(&format!("#include <{h}>\n"));
    }
    for (k, g) in generated.iter().enumerate() {
        let file = format!("k{k}.c");
        std::fs::write(dir.path().join(&file), &g.code).unwrap();
        main.push_str(&format!("#include \"{file}\"\n"));
    }
    main.push_str("\nstatic void show(int k, const char *what, int s, const double *v, int n)\n{\n    int i;\n    printf(\"%d %s %d\", k, what, s);\n    for (i = 0; i < n; i++) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n}\n\nint main(void)\n{\n    int s;\n");
    for (k, (c, g)) in cases.iter().zip(generated).enumerate() {
        let (n, m) = (c.signature.joints.len(), c.signature.params.len());
        let (f, samples) = (&g.prefix, c.samples.len());
        let qs: Vec<String> = c
            .samples
            .iter()
            .map(|(q, _)| format!("{{{}}}", crate::common::f64_list(q)))
            .collect();
        main.push_str("    {\n");
        let q_arg = if n > 0 {
            main.push_str(&format!(
                "        static const double q[{samples}][{n}] = {{{}}};\n",
                qs.join(", ")
            ));
            "q[s], "
        } else {
            ""
        };
        let p_arg = if m > 0 {
            let ps: Vec<String> = c
                .samples
                .iter()
                .map(|(_, p)| format!("{{{}}}", crate::common::f64_list(p)))
                .collect();
            main.push_str(&format!(
                "        static const double p[{samples}][{m}] = {{{}}};\n",
                ps.join(", ")
            ));
            "p[s], "
        } else {
            ""
        };
        main.push_str(&format!(
            "        for (s = 0; s < {samples}; s++) {{\n            double T[16];\n            {f}_transform({q_arg}{p_arg}T);\n            show({k}, \"T\", s, T, 16);\n"
        ));
        if c.jacobian {
            main.push_str(&format!(
                "            {{\n                double J[{}];\n                {f}_jacobian({q_arg}{p_arg}J);\n                show({k}, \"J\", s, J, {});\n            }}\n",
                6 * n,
                6 * n
            ));
        }
        main.push_str("        }\n    }\n");
    }
    main.push_str("    return 0;\n}\n");
    std::fs::write(dir.path().join("main.c"), main).unwrap();
    let exe = dir.path().join("driver");
    crate::common::succeeded(
        &format!("cc {}", flags.join(" ")),
        Command::new("cc")
            .args(flags)
            .arg("-o")
            .arg(&exe)
            .arg(dir.path().join("main.c"))
            .arg("-lm")
            .output()
            .expect("cc runs"),
    );
    crate::common::succeeded("the C driver", Command::new(&exe).output().expect("runs"))
}

/// The flags the bundled chains' C is compiled with.
const C99: &[&str] = &["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"];

/// Compiles the Rust of each case (`mod k{k}`) with a driver that prints every sample, with
/// `rustc -D warnings` in the given edition, and runs it.
fn run_rust(cases: &[Case], generated: &[Generated], edition: &str) -> String {
    let dir = tempfile::tempdir().expect("a folder");
    let mut main = String::new();
    for (k, g) in generated.iter().enumerate() {
        main.push_str(&format!("mod k{k} {{\n{}}}\n\n", g.code));
    }
    main.push_str("fn show(k: usize, what: &str, s: usize, v: &[f64]) {\n    let mut line = format!(\"{k} {what} {s}\");\n    for x in v {\n        line.push_str(&format!(\" {x:?}\"));\n    }\n    println!(\"{line}\");\n}\n\nfn main() {\n");
    for (k, (c, g)) in cases.iter().zip(generated).enumerate() {
        let (n, m) = (c.signature.joints.len(), c.signature.params.len());
        let (f, samples) = (&g.prefix, c.samples.len());
        let qs: Vec<String> = c
            .samples
            .iter()
            .map(|(q, _)| format!("[{}]", crate::common::f64_list(q)))
            .collect();
        main.push_str(&format!(
            "    let q: [[f64; {n}]; {samples}] = [{}];\n",
            qs.join(", ")
        ));
        let ps: Vec<String> = c
            .samples
            .iter()
            .map(|(_, p)| format!("[{}]", crate::common::f64_list(p)))
            .collect();
        main.push_str(&format!(
            "    let p: [[f64; {m}]; {samples}] = [{}];\n",
            ps.join(", ")
        ));
        let args: String = (0..m).map(|i| format!(", p[s][{i}]")).collect();
        main.push_str(&format!(
            "    for s in 0..{samples} {{\n        let _ = &p;\n        let t = k{k}::{f}_transform(q[s]{args});\n        show({k}, \"T\", s, t.as_flattened());\n"
        ));
        if c.jacobian {
            main.push_str(&format!(
                "        let j = k{k}::{f}_jacobian(q[s]{args});\n        show({k}, \"J\", s, j.as_flattened());\n"
            ));
        }
        main.push_str("    }\n");
    }
    main.push_str("}\n");
    let src = dir.path().join("main.rs");
    std::fs::write(&src, main).unwrap();
    let exe = dir.path().join("driver");
    crate::common::succeeded(
        &format!("rustc --edition {edition}"),
        Command::new("rustc")
            .args(["--edition", edition, "-D", "warnings", "-o"])
            .arg(&exe)
            .arg(&src)
            .output()
            .expect("rustc runs"),
    );
    crate::common::succeeded(
        "the Rust driver",
        Command::new(&exe).output().expect("runs"),
    )
}

/// Imports the Python of each case (`k{k}.py`) from a driver that prints every sample (and
/// checks the NumPy path where NumPy imports), run in `dir`. Returns the output and whether
/// NumPy was there.
fn run_python(py: &str, dir: &Path, cases: &[Case], generated: &[Generated]) -> (String, bool) {
    let mut main = String::from(
        "import sys\n\ntry:\n    import numpy\nexcept ImportError:\n    numpy = None\nprint(\"numpy\", \"yes\" if numpy is not None else \"no\")\n\n\ndef show(k, what, s, rows):\n    print(k, what, s, \" \".join(repr(float(x)) for row in rows for x in row))\n\n\n",
    );
    for (k, g) in generated.iter().enumerate() {
        std::fs::write(dir.join(format!("k{k}.py")), &g.code).unwrap();
        main.push_str(&format!("import k{k}\n"));
    }
    main.push_str("\n\ndef check(f, q, *p):\n    rows = f(q, *p)\n    assert isinstance(rows, list) and all(isinstance(r, list) for r in rows)\n    if numpy is not None:\n        a = f(q, *p, as_array=True)\n        assert isinstance(a, numpy.ndarray) and a.dtype == numpy.float64\n        assert a.tolist() == [[float(x) for x in r] for r in rows], (a, rows)\n    return rows\n\n\n");
    for (k, (c, g)) in cases.iter().zip(generated).enumerate() {
        let f = &g.prefix;
        let qs: Vec<String> = c
            .samples
            .iter()
            .map(|(q, _)| format!("[{}]", crate::common::f64_list(q)))
            .collect();
        let ps: Vec<String> = c
            .samples
            .iter()
            .map(|(_, p)| format!("[{}]", crate::common::f64_list(p)))
            .collect();
        main.push_str(&format!(
            "qs = [{}]\nps = [{}]\nfor s in range({}):\n",
            qs.join(", "),
            ps.join(", "),
            c.samples.len()
        ));
        main.push_str(&format!(
            "    show({k}, \"T\", s, check(k{k}.{f}_transform, qs[s], *ps[s]))\n"
        ));
        if c.jacobian {
            main.push_str(&format!(
                "    show({k}, \"J\", s, check(k{k}.{f}_jacobian, qs[s], *ps[s]))\n"
            ));
        }
    }
    let src = dir.join("driver.py");
    std::fs::write(&src, main).unwrap();
    let output = crate::common::succeeded(
        "the Python driver",
        Command::new(py)
            .arg(&src)
            .current_dir(dir)
            .output()
            .expect("python runs"),
    );
    let numpy = output.lines().next() == Some("numpy yes");
    (output, numpy)
}

#[test]
fn c_agrees_with_nalgebra_on_every_bundled_chain() {
    if !available("cc") {
        require_or_skip("cc", "the generated C was not compiled");
        return;
    }
    let cases = cases();
    assert!(cases.len() >= 15, "{} chains", cases.len());
    let output = run_c(&cases, &generate_all(&cases, "c"), &[], C99);
    let worst = compare("C", &cases, &output);
    eprintln!(
        "C: {} chains, {SAMPLES} samples each, largest error {worst:.1e}",
        cases.len()
    );
}

#[test]
fn rust_agrees_with_nalgebra_on_every_bundled_chain() {
    if !available("rustc") {
        require_or_skip("rustc", "the generated Rust was not compiled");
        return;
    }
    let cases = cases();
    let output = run_rust(&cases, &generate_all(&cases, "rust"), "2021");
    let worst = compare("Rust", &cases, &output);
    eprintln!(
        "Rust: {} chains, {SAMPLES} samples each, largest error {worst:.1e}",
        cases.len()
    );
}

#[test]
fn python_agrees_with_nalgebra_on_every_bundled_chain() {
    let py = python();
    if !available(&py) {
        require_or_skip(
            "Python",
            &format!("{py} does not run; the generated Python was not run"),
        );
        return;
    }
    let cases = cases();
    let dir = tempfile::tempdir().expect("a folder");
    let (output, numpy) = run_python(&py, dir.path(), &cases, &generate_all(&cases, "python"));
    if !numpy {
        require_or_skip(
            "NumPy",
            &format!("{py} has no NumPy; the as_array=True path was not run"),
        );
    }
    let worst = compare("Python", &cases, &output);
    eprintln!(
        "Python (NumPy path {}): {} chains, {SAMPLES} samples each, largest error {worst:.1e}",
        if numpy { "checked" } else { "skipped" },
        cases.len()
    );
}

#[test]
fn generated_code_snapshots() {
    // Reviewed by hand: each shared subexpression once, inline where used once, the header.
    for (rel, name) in [
        ("problems/dh/dh-planar-2r.toml", "planar_2r"),
        ("problems/dh/scara.toml", "scara"),
    ] {
        for lang in ["python", "c", "rust"] {
            let out = run(&["codegen", rel, "--lang", lang]);
            assert!(out.status.success(), "{rel} {lang}");
            let code = String::from_utf8(out.stdout).unwrap();
            insta::assert_snapshot!(format!("codegen_{name}_{lang}"), code);
        }
    }
}

#[test]
fn output_is_deterministic_and_written_to_a_file() {
    let rel = "problems/beyond/05-jacobian-puma560-craig.toml";
    let a = run(&["codegen", rel, "--lang", "c"]);
    let b = run(&["codegen", rel, "--lang", "c"]);
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("puma.c");
    let c = run(&["codegen", rel, "--lang", "c", "-o", path.to_str().unwrap()]);
    assert!(c.status.success() && c.stdout.is_empty());
    assert_eq!(std::fs::read(&path).unwrap(), a.stdout);
    // The header names the source, the version, the convention and the joint order.
    let text = String::from_utf8(a.stdout).unwrap();
    for want in [
        "05-jacobian-puma560-craig.toml",
        "PUMA 560 (Craig's modified DH): Jacobian",
        concat!("kinematex ", env!("CARGO_PKG_VERSION")),
        "modified DH (Craig)",
        "q[0] = theta1 (revolute, rad)",
        "q[5] = theta6",
        "Generated",
    ] {
        assert!(text.contains(want), "{want}");
    }
}

#[test]
fn bad_requests_exit_2_with_a_located_message() {
    // (arguments, what the message says)
    let cases: &[(&[&str], &str)] = &[
        (
            &["codegen", "problems/beyond/01-scara-ik.toml", "--lang", "c"],
            "problems/beyond/01-scara-ik.toml:2:8",
        ),
        (
            &["codegen", "problems/dh/scara.toml", "--lang", "fortran"],
            "invalid value 'fortran'",
        ),
        (&["codegen", "problems/dh/scara.toml"], "--lang <LANG>"),
        (
            &[
                "codegen",
                "problems/dh/scara.toml",
                "--lang",
                "c",
                "--name",
                "9 lives",
            ],
            "is not a name for the functions",
        ),
        (
            &["codegen", "problems/dh/no-such-file.toml", "--lang", "rust"],
            "no-such-file.toml",
        ),
        // C reserves names that begin with `to` and a lower-case letter (<ctype.h>).
        (
            &[
                "codegen",
                "problems/dh/scara.toml",
                "--lang",
                "c",
                "--name",
                "tool",
            ],
            "`tool` makes the function name `tool_transform`, which C reserves",
        ),
        (
            &["solve", "problems/dh/scara.toml", "--lang", "rust"],
            "invalid value 'rust'",
        ),
    ];
    for (args, want) in cases {
        let out = run(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

/// What ends a line, a comment or a string in one of the languages, or hides text: every
/// line break and separator, the comment delimiters, Python's docstring quotes and encoding
/// declaration, a backslash, C's trigraph of a backslash, a bidirectional override, NUL.
const HOSTILE: &[&str] = &[
    "\n",
    "\r",
    "\r\n",
    "\u{2028}",
    "\u{2029}",
    "\u{85}",
    "\u{b}",
    "\u{c}",
    "*/",
    "/*",
    "//",
    "\"\"\"",
    "'''",
    "#",
    "\\",
    "??/",
    "\u{202e}",
    "\u{0}",
    "coding=bogus ",
];

/// A TOML basic string of any text: `"` and `\` escaped, and every character that is not
/// printable ASCII as `\uXXXX`.
fn toml_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            ' '..='~' => out.push(c),
            c if (c as u32) <= 0xFFFF => out.push_str(&format!("\\u{:04X}", c as u32)),
            c => out.push_str(&format!("\\U{:08X}", c as u32)),
        }
    }
    out.push('"');
    out
}

/// A jacobian problem of two links, with this title and robot name.
fn arm(title: &str, robot: &str) -> String {
    format!(
        "title = {}\nkind = \"jacobian\"\n\n[robot]\nname = {}\nconvention = \"standard\"\n\n[[robot.links]]\njoint = \"revolute\"\na = \"L1\"\nalpha = \"30deg\"\nd = \"h\"\ntheta = \"theta1\"\n\n[[robot.links]]\njoint = \"revolute\"\na = \"L2\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"theta2\"\n",
        toml_string(title),
        toml_string(robot)
    )
}

/// Whether a line of generated code is a comment (or inside the C header's comment).
fn is_comment(lang: &str, line: &str) -> bool {
    match lang {
        "python" => line.starts_with('#'),
        "c" => line.starts_with(" * ") || line.starts_with("/* "),
        _ => line.starts_with("// ") || line.starts_with("/// "),
    }
}

/// The standard headers a C user may include beside the generated file: C99's, and with
/// C11 its new ones. Those this system lacks are left out, with a message.
fn c_headers(c11: bool) -> Vec<&'static str> {
    let c99 = [
        "assert.h",
        "complex.h",
        "ctype.h",
        "errno.h",
        "fenv.h",
        "float.h",
        "inttypes.h",
        "iso646.h",
        "limits.h",
        "locale.h",
        "math.h",
        "setjmp.h",
        "signal.h",
        "stdarg.h",
        "stdbool.h",
        "stddef.h",
        "stdint.h",
        "stdio.h",
        "stdlib.h",
        "string.h",
        "tgmath.h",
        "time.h",
        "wchar.h",
        "wctype.h",
    ];
    let c11_only = [
        "stdalign.h",
        "stdatomic.h",
        "stdnoreturn.h",
        "threads.h",
        "uchar.h",
    ];
    let std = if c11 { "-std=c11" } else { "-std=c99" };
    let dir = tempfile::tempdir().unwrap();
    (c99.iter().chain(if c11 { &c11_only[..] } else { &[] }))
        .copied()
        .filter(|h| {
            let src = dir.path().join("h.c");
            std::fs::write(&src, format!("#include <{h}>\n")).unwrap();
            let ok = Command::new("cc")
                .args([std, "-fsyntax-only"])
                .arg(&src)
                .output()
                .is_ok_and(|o| o.status.success());
            if !ok {
                eprintln!("{h}: not on this system, not included");
            }
            ok
        })
        .collect()
}

/// The headers and flags of one way to compile C.
type CConfiguration = (Vec<&'static str>, Vec<&'static str>);

/// The ways a C user compiles the code beside the standard headers: C99 and C11 (strict,
/// every warning an error, `-Wshadow` too: no name may shadow one a header declares), and
/// GNU C11 with `_GNU_SOURCE` (its macros: `linux`, `unix` …). Found once a run.
fn c_configurations() -> &'static [CConfiguration] {
    static FOUND: std::sync::OnceLock<Vec<CConfiguration>> = std::sync::OnceLock::new();
    FOUND.get_or_init(|| {
        let strict = ["-Wall", "-Wextra", "-Werror", "-pedantic", "-Wshadow"];
        let with = |std: &'static str, extra: &[&'static str]| {
            let mut v = vec![std];
            v.extend(extra);
            v
        };
        let (c99, c11) = (c_headers(false), c_headers(true));
        vec![
            (c99, with("-std=c99", &strict)),
            (c11.clone(), with("-std=c11", &strict)),
            (
                c11,
                with(
                    "-std=gnu11",
                    &["-D_GNU_SOURCE", "-Wall", "-Wextra", "-Werror", "-pedantic"],
                ),
            ),
        ]
    })
}

/// Generates, compiles and runs the code of the cases in every language there is a tool for,
/// and checks each against nalgebra: C in each of [`c_configurations`], Rust in the 2021 and
/// 2024 editions, Python imported and run (in a folder where nothing may appear, printing
/// nothing but the samples).
fn compile_run_and_compare(what: &str, cases: &[Case], name: &dyn Fn(usize) -> Option<String>) {
    let code_in = |lang: &str| -> Vec<Generated> {
        (cases.iter().enumerate())
            .map(|(k, c)| generate(c, lang, name(k).as_deref()))
            .collect()
    };
    if available("cc") {
        let code = code_in("c");
        for (headers, flags) in c_configurations() {
            let output = run_c(cases, &code, headers, flags);
            let worst = compare("C", cases, &output);
            eprintln!(
                "{what}, C {}: {} files, largest error {worst:.1e}",
                flags[0],
                cases.len()
            );
        }
    } else {
        require_or_skip("cc", &format!("{what}: the generated C was not compiled"));
    }
    if available("rustc") {
        let code = code_in("rust");
        for edition in ["2021", "2024"] {
            let worst = compare("Rust", cases, &run_rust(cases, &code, edition));
            eprintln!("{what}, Rust {edition}: largest error {worst:.1e}");
        }
    } else {
        require_or_skip(
            "rustc",
            &format!("{what}: the generated Rust was not compiled"),
        );
    }
    let py = python();
    if available(&py) {
        let dir = tempfile::tempdir().expect("a folder");
        let (output, _) = run_python(&py, dir.path(), cases, &code_in("python"));
        let worst = compare("Python", cases, &output);
        let printed: Vec<&str> = output
            .lines()
            .filter(|l| !l.starts_with("numpy ") && l.split_whitespace().count() < 4)
            .collect();
        assert!(printed.is_empty(), "{what}: the Python printed {printed:?}");
        let mut left = crate::common::names_in(dir.path());
        left.retain(|n| !(n.ends_with(".py") || n == "__pycache__"));
        assert!(left.is_empty(), "{what}: the Python wrote {left:?}");
        eprintln!("{what}, Python: largest error {worst:.1e}");
    } else {
        require_or_skip(
            "Python",
            &format!("{what}: the generated Python was not run"),
        );
    }
}

#[test]
fn hostile_file_names_titles_and_robot_names_stay_in_comments() {
    // Each hostile text in a file's name (where a file name can hold it), its title and its
    // robot's name, each followed by code that would run, compile or break the build if it
    // ever left its comment: Python that writes a file and prints, Rust that exports a function
    // or stops the build, C that stops the build.
    let dir = tempfile::tempdir().unwrap();
    let mut cases = Vec::new();
    let mut twins = Vec::new();
    for (i, h) in HOSTILE.iter().enumerate() {
        let py = format!("{h}open('PWNED', 'w').close(); print('INJECTED'){h}#");
        let file = if h.contains(['/', '\0']) {
            format!("k{i}.toml")
        } else {
            format!("k{i}{py}.toml")
        };
        let title = format!("T{py} */ typedef char injected[-1]; /* {h}");
        let robot = format!(
            "R{h}pub fn injected() {{}}{h}compile_error!(\"injected\");{h}*/ #error injected\n/* {h}"
        );
        let path = dir.path().join(&file);
        std::fs::write(&path, arm(&title, &robot)).unwrap();
        cases.push(case_of(&path, path.to_str().unwrap().to_string(), 10).unwrap());
        // The same problem, named plainly.
        let twin = dir.path().join(format!("twin{i}.toml"));
        std::fs::write(&twin, arm("T", "R")).unwrap();
        twins.push(case_of(&twin, twin.to_str().unwrap().to_string(), 10).unwrap());
    }
    // Line for line the code of the plain twin, but for comments: nothing hostile made a line
    // of code, and no line break, separator or invisible character is left in any comment.
    for lang in ["python", "c", "rust"] {
        for (case, twin) in cases.iter().zip(&twins) {
            let g = generate(case, lang, None);
            let t = generate(twin, lang, None);
            let want = t.code.replace(&t.prefix, &g.prefix);
            let (got, want): (Vec<&str>, Vec<&str>) =
                (g.code.lines().collect(), want.lines().collect());
            assert_eq!(
                got.len(),
                want.len(),
                "{lang} {:?}: lines\n{}",
                case.rel,
                g.code
            );
            for (a, b) in got.iter().zip(&want) {
                assert!(
                    a == b || (is_comment(lang, a) && is_comment(lang, b)),
                    "{lang} {:?}: a line of code changed:\n{a}\n{b}",
                    case.rel
                );
            }
            let bad = |c: char| {
                (c.is_control() && c != '\n')
                    || matches!(c, '\u{2028}' | '\u{2029}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
            };
            assert!(!g.code.contains(bad), "{lang} {:?}: {}", case.rel, g.code);
        }
    }
    // The default prefix comes from the hostile file name: still an identifier.
    let g = generate(&cases[0], "c", None);
    assert_eq!(g.prefix, "k0_open_pwned_w_close_print_injected");
    compile_run_and_compare("hostile names", &cases, &|_| None);
}

/// Rust's keywords of every edition, its primitive types and the names of its preludes
/// (std::prelude::v1, rust_2021, rust_2024), as the Rust reference and std document them.
#[rustfmt::skip]
const RUST_WORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub",
    "ref", "return", "self", "Self", "static", "struct", "super", "trait", "true", "type", "unsafe",
    "use", "where", "while", "abstract", "become", "box", "do", "final", "gen", "macro", "override",
    "priv", "try", "typeof", "unsized", "virtual", "yield", "union", "macro_rules", "raw", "safe",
    "bool", "char", "str", "i8", "i16", "i32", "i64", "i128", "isize", "u8", "u16", "u32", "u64",
    "u128", "usize", "f16", "f32", "f64", "f128", "Copy", "Send", "Sized", "Sync", "Unpin", "Drop",
    "Fn", "FnMut", "FnOnce", "AsyncFn", "AsyncFnMut", "AsyncFnOnce", "drop", "align_of",
    "align_of_val", "size_of", "size_of_val", "Box", "ToOwned", "Clone", "PartialEq", "PartialOrd",
    "Eq", "Ord", "AsRef", "AsMut", "Into", "From", "Default", "Iterator", "Extend", "IntoIterator",
    "DoubleEndedIterator", "ExactSizeIterator", "Option", "Some", "None", "Result", "Ok", "Err",
    "String", "ToString", "Vec", "TryFrom", "TryInto", "FromIterator", "Future", "IntoFuture",
];

/// Names that must break nothing: the C standard-library macros and names of the issue, the
/// math functions, the reserved prefixes, and the modules a Python user imports.
#[rustfmt::skip]
const NAMED_WORDS: &[&str] = &[
    "NULL", "errno", "EOF", "I", "complex", "imaginary", "bool", "true", "false", "assert",
    "math_errhandling", "INFINITY", "NAN", "HUGE_VAL", "sin", "cos", "y0", "y1", "j0", "j1",
    "gamma", "isalpha", "toupper", "strain", "memo", "EDOM", "Ex", "linux", "unix", "math", "np",
    "numpy", "main", "q", "p", "T", "J", "as_array", "double",
];

/// Every name a C compiler knows after the standard headers, as it sees them: the macros
/// (`-dM`) in each configuration of [`c_configurations`], and each identifier of the strict
/// C99 and C11 headers' preprocessed text (functions, types, objects, which `-Wshadow` guards
/// there; names the implementation keeps for itself, starting with `_`, cannot be symbols).
fn c_words() -> Vec<String> {
    let dir = tempfile::tempdir().unwrap();
    let mut words = Vec::new();
    for (headers, flags) in c_configurations() {
        let strict = flags.contains(&"-Wshadow");
        let src = dir.path().join("all.c");
        let text: String = headers
            .iter()
            .map(|h| format!("#include <{h}>\n"))
            .collect();
        std::fs::write(&src, text).unwrap();
        for dm in [true, false] {
            if !dm && !strict {
                continue;
            }
            let mut cmd = Command::new("cc");
            cmd.args(
                flags
                    .iter()
                    .filter(|f| f.starts_with("-std") || f.starts_with("-D")),
            );
            if dm {
                cmd.arg("-dM");
            }
            let out = crate::common::succeeded(
                "cc -E",
                cmd.arg("-E").arg(&src).output().expect("cc runs"),
            );
            for line in out.lines() {
                if dm {
                    // #define NAME value, #define NAME(args) value
                    if let Some(rest) = line.strip_prefix("#define ") {
                        let name: String = rest
                            .chars()
                            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                            .collect();
                        words.push(name);
                    }
                } else if !line.starts_with('#') {
                    words.extend(
                        line.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                            .filter(|w| w.starts_with(|c: char| c.is_ascii_alphabetic()))
                            .map(str::to_string),
                    );
                }
            }
        }
    }
    words
}

/// Python's keywords, soft keywords and builtins, as the interpreter lists them.
fn python_words(py: &str) -> Vec<String> {
    let out = Command::new(py)
        .args([
            "-c",
            "import keyword, builtins\nfor w in keyword.kwlist + getattr(keyword, 'softkwlist', []) + dir(builtins): print(w)",
        ])
        .output()
        .expect("python runs");
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect()
}

#[test]
fn symbols_named_after_reserved_words_compile_and_agree() {
    let mut words: Vec<String> = RUST_WORDS
        .iter()
        .chain(NAMED_WORDS)
        .map(|w| w.to_string())
        .collect();
    let c_known = available("cc");
    if c_known {
        words.extend(c_words());
    } else {
        require_or_skip("cc", "the C headers' names were not gathered");
    }
    let py = python();
    if available(&py) {
        words.extend(python_words(&py));
    }
    // C reserves every `__x` and `_X` by one rule: the headers' thousand such names are left
    // to these few.
    words.retain(|w| !w.starts_with('_'));
    words.extend(
        [
            "_Bool",
            "_Complex",
            "_Imaginary",
            "__x",
            "__STDC__",
            "__GNUC__",
            "__linux__",
            "_GNU_SOURCE",
            "__FILE__",
        ]
        .map(String::from),
    );
    // Each word as kinematex names the symbol (`y_0` is `y0`), once; words that are not
    // symbols (`pi`, `sqrt`, `sin`) are left out.
    let mut names = std::collections::BTreeSet::new();
    let mut refused = std::collections::BTreeSet::new();
    for w in &words {
        let text = format!(
            "title = \"t\"\nkind = \"dh-forward\"\n[robot]\n[[robot.links]]\njoint = \"revolute\"\na = \"{w}\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"zz1\"\n"
        );
        let params = kinematex::parse("w.toml", &text)
            .ok()
            .and_then(|p| kinematex::codegen::signature(&p))
            .map(|s| s.params);
        match params.as_deref() {
            Some([one]) => names.insert(one.name.clone()),
            _ => refused.insert(w.clone()),
        };
    }
    for must in [
        "Ok", "Err", "Some", "None", "NULL", "errno", "EOF", "I", "complex", "y0",
    ] {
        assert!(names.contains(must), "{must} is a symbol");
    }
    eprintln!(
        "{} names as symbols; {} words are no symbols: {:?}",
        names.len(),
        refused.len(),
        refused.iter().take(40).collect::<Vec<_>>()
    );
    // Problems of 100 such symbols (5 samples each): the first two the joint variables, the
    // third a twist, the rest lengths.
    let names: Vec<String> = names.into_iter().collect();
    let dir = tempfile::tempdir().unwrap();
    let mut cases = Vec::new();
    for (b, batch) in names.chunks(100).enumerate() {
        let lengths = |part: &[String]| {
            if part.is_empty() {
                "0".to_string()
            } else {
                part.join(" + ")
            }
        };
        let (joints, rest) = batch.split_at(2.min(batch.len()));
        let (twist, rest) = rest.split_at(1.min(rest.len()));
        let half = rest.len() / 2;
        let theta = |k: usize| joints.get(k).cloned().unwrap_or_else(|| format!("zz{k}"));
        let text = format!(
            "title = \"Reserved words {b}\"\nkind = \"jacobian\"\n[robot]\nconvention = \"standard\"\n[[robot.links]]\njoint = \"revolute\"\na = \"{}\"\nalpha = \"{}\"\nd = \"0\"\ntheta = \"{}\"\n[[robot.links]]\njoint = \"revolute\"\na = \"0.5\"\nalpha = \"0\"\nd = \"{}\"\ntheta = \"{}\"\n",
            lengths(&rest[..half]),
            twist.first().cloned().unwrap_or_else(|| "0".into()),
            theta(0),
            lengths(&rest[half..]),
            theta(1),
        );
        let path = dir.path().join(format!("words{b}.toml"));
        std::fs::write(&path, text).unwrap();
        let case = case_of(&path, path.to_str().unwrap().to_string(), 5).unwrap();
        let inputs = case.signature.joints.len() + case.signature.params.len();
        assert_eq!(inputs, batch.len(), "{}: every word an input", case.rel);
        cases.push(case);
    }
    compile_run_and_compare("reserved words", &cases, &|k| Some(format!("k{k}")));
}

#[test]
fn the_default_prefix_avoids_names_any_language_reserves() {
    // `tool-arm.toml` would make `tool_arm_transform`, which C reserves: the default prefix is
    // `robot_tool_arm` in every language, so the functions keep one name. `--name tool` is the
    // user's choice: refused in C (above), taken in Python and Rust.
    let (_d, path) = crate::common::temp_problem(
        "tool-arm.toml",
        &std::fs::read(root().join("problems/dh/scara.toml")).unwrap(),
    );
    let case = case_of(&path, path.to_str().unwrap().to_string(), 1).unwrap();
    for lang in ["python", "c", "rust"] {
        assert_eq!(
            generate(&case, lang, None).prefix,
            "robot_tool_arm",
            "{lang}"
        );
    }
    for lang in ["python", "rust"] {
        assert_eq!(generate(&case, lang, Some("tool")).prefix, "tool", "{lang}");
    }
}
