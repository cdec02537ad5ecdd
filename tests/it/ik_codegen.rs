//! Code export of six-joint inverse kinematics (`kinematex codegen` on an ik-spatial file): for
//! every bundled six-joint arm the methods cover (the robot library's PUMA 560 in both
//! conventions, Stanford arm, KUKA KR5 and ABB IRB 140 (each also converted to the modified
//! convention), UR3, UR5, UR10, the PUMA with a base and a tool frame, and the PUMA with its lengths named `lambda`, `double` and `fn`), the solver is generated once per language and run once on 200 poses made
//! by the forward kinematics of random joint vectors, computed here by the crate's nalgebra chain
//! of the table (not by the code under test). In Python, C and Rust: every solution reproduces
//! the pose to 1e-9, the joint vector the pose was made from is among them (mod 2π for revolute
//! joints), and their number is one of the arm's (on the first 5 poses, the number `solve`
//! finds). Three poses with the wrist lined up (the
//! middle wrist joint at 0) give solutions that each reproduce the pose, and a pose far out of
//! reach gives none. The Python runs with nested lists and, where NumPy imports, with a NumPy
//! array too (the same solutions). A missing compiler or Python skips that language with a
//! message, or fails where `CI` is set. The PUMA's generated Rust committed for the benchmark
//! (`benches/generated/`) is what `codegen` writes now.

use std::path::{Path, PathBuf};
use std::process::Command;

use kinematex::Problem;
use kinematex::algebra::symbol::Symbol;
use kinematex::kinematics::dh::{Chain, Ends};
use kinematex::kinematics::dh_float::numeric_world;
use kinematex::verify::Sampler;
use nalgebra::{Matrix4, Rotation3};

use crate::common::{python, require_or_skip, root, run, runs};

const POSES: usize = 200;
const TOLERANCE: f64 = 1e-9;

/// A covered arm: its robot file, the values of its symbols, frames added to `[robot]`, and
/// the numbers of solutions a pose may have (as tests/it/ik_spatial.rs counts them).
struct Arm {
    file: &'static str,
    values: &'static [(&'static str, &'static str)],
    frames: &'static str,
    counts: &'static [usize],
    /// Substitutions made in the robot's text (symbols named like the languages' keywords).
    rename: &'static [(&'static str, &'static str)],
    /// Positions out of reach (the tool frame unturned): beyond the arm, or nearer to axis 1
    /// than the shoulder's offset (the Stanford arm's boom reaches any distance).
    far: &'static [[f64; 3]],
    /// The table converted to the modified convention (`kinematex convert`, the tool frame
    /// absorbing the leftover).
    modified: bool,
}

const BEYOND: [f64; 3] = [10.0, 0.0, 3.0];
const NEAR_AXIS_1: [f64; 3] = [0.05, 0.02, 0.5];

const PUMA_CRAIG: &[(&str, &str)] = &[
    ("a2", "0.4318"),
    ("a3", "0.0203"),
    ("d3", "0.15005"),
    ("d4", "0.4318"),
];

const BASE_AND_TOOL: &str = "\n[robot.base]\nxyz = [\"0.1\", \"-0.2\", \"0.5\"]\nrpy = [\"10deg\", \"-20deg\", \"30deg\"]\n\n[robot.tool]\nxyz = [\"0\", \"0.05\", \"0.12\"]\nrpy = [\"0\", \"90deg\", \"15deg\"]\n";

const ARMS: &[Arm] = &[
    Arm {
        file: "40-puma560-standard.toml",
        values: &[],
        frames: "",
        counts: &[8],
        rename: &[],
        far: &[BEYOND, NEAR_AXIS_1],
        modified: false,
    },
    Arm {
        file: "41-puma560-modified.toml",
        values: PUMA_CRAIG,
        frames: "",
        counts: &[8],
        rename: &[],
        far: &[BEYOND, NEAR_AXIS_1],
        modified: false,
    },
    Arm {
        file: "30-stanford-arm.toml",
        values: &[("d2", "0.154"), ("d6", "0.263")],
        frames: "",
        counts: &[8],
        rename: &[],
        far: &[NEAR_AXIS_1],
        modified: false,
    },
    Arm {
        file: "60-kuka-kr5.toml",
        values: &[],
        frames: "",
        counts: &[8, 4],
        rename: &[],
        far: &[BEYOND],
        modified: false,
    },
    Arm {
        file: "61-abb-irb140.toml",
        values: &[],
        frames: "",
        counts: &[8, 4],
        rename: &[],
        far: &[BEYOND],
        modified: false,
    },
    Arm {
        file: "50-ur3.toml",
        values: &[],
        frames: "",
        counts: &[8, 6, 4, 2],
        rename: &[],
        far: &[BEYOND, NEAR_AXIS_1],
        modified: false,
    },
    Arm {
        file: "51-ur5.toml",
        values: &[],
        frames: "",
        counts: &[8, 6, 4, 2],
        rename: &[],
        far: &[BEYOND, NEAR_AXIS_1],
        modified: false,
    },
    Arm {
        file: "52-ur10.toml",
        values: &[],
        frames: "",
        counts: &[8, 6, 4, 2],
        rename: &[],
        far: &[BEYOND, NEAR_AXIS_1],
        modified: false,
    },
    Arm {
        file: "40-puma560-standard.toml",
        values: &[],
        frames: BASE_AND_TOOL,
        counts: &[8],
        rename: &[],
        far: &[BEYOND],
        modified: false,
    },
    // The PUMA with its lengths named like keywords and builtins of the three languages.
    Arm {
        file: "40-puma560-standard.toml",
        values: &[
            ("lambda", "0.4318"),
            ("double", "0.15005"),
            ("fn", "0.0203"),
        ],
        frames: "",
        counts: &[8],
        rename: &[
            ("a = \"0.4318\"", "a = \"lambda\""),
            ("d = \"0.4318\"", "d = \"lambda\""),
            ("d = \"0.15005\"", "d = \"double\""),
            ("a = \"0.0203\"", "a = \"fn\""),
        ],
        far: &[BEYOND],
        modified: false,
    },
    // The shoulder offset a1 in the row of joint 2 of the modified table.
    Arm {
        file: "60-kuka-kr5.toml",
        values: &[],
        frames: "",
        counts: &[8, 4],
        rename: &[],
        far: &[BEYOND],
        modified: true,
    },
    Arm {
        file: "61-abb-irb140.toml",
        values: &[],
        frames: "",
        counts: &[8, 4],
        rename: &[],
        far: &[BEYOND],
        modified: true,
    },
];

/// What a pose checks.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    /// Made from a random joint vector away from the singularities: it must be found.
    Random,
    /// The middle wrist joint at 0: every solution must reproduce the pose.
    Lined,
    /// Far out of reach: no solution.
    Far,
}

struct Case {
    label: String,
    /// The ik-spatial file, written in `_dir`.
    path: PathBuf,
    _dir: tempfile::TempDir,
    chain: Chain,
    ends: Ends,
    values: &'static [(&'static str, &'static str)],
    names: Vec<String>,
    counts: &'static [usize],
    poses: Vec<(Kind, Vec<f64>, Matrix4<f64>)>,
    /// The number of solutions `solve` finds for the first poses.
    solve_counts: Vec<usize>,
}

/// How many of the random poses are also solved by `solve`, whose count the code must give.
const SOLVED: usize = 5;

/// The `[target]` of a pose: xyz and roll–pitch–yaw in radians to 17 digits.
fn target_text(t: &Matrix4<f64>) -> String {
    let r = Rotation3::from_matrix(&t.fixed_view::<3, 3>(0, 0).into_owned());
    let (roll, pitch, yaw) = r.euler_angles();
    format!(
        "xyz = [\"{:.17}\", \"{:.17}\", \"{:.17}\"]\nrpy = [\"{roll:.17}rad\", \"{pitch:.17}rad\", \"{yaw:.17}rad\"]\n",
        t[(0, 3)],
        t[(1, 3)],
        t[(2, 3)]
    )
}

fn robot_text(file: &str) -> String {
    let text = std::fs::read_to_string(root().join("problems/robots").join(file)).unwrap();
    text[text.find("[robot]").expect("a [robot] table")..].to_string()
}

/// The `[robot]` table (with the tool frame that absorbs the leftover) of a robot file
/// converted to the modified convention.
fn modified_robot_text(file: &str) -> String {
    let path = root().join("problems/robots").join(file);
    let c =
        kinematex::convert::convert_file(&path, kinematex::kinematics::dh::Convention::Modified)
            .unwrap_or_else(|e| panic!("{file}: {e}"));
    c.text[c.text.find("[robot]").expect("a [robot] table")..].to_string()
}

fn value_of(values: &[(&str, &str)], s: &Symbol) -> f64 {
    values
        .iter()
        .find(|(k, _)| *k == s.name())
        .map_or(f64::NAN, |(_, v)| v.parse().unwrap())
}

fn is_length(name: &str) -> bool {
    name.starts_with('d')
}

/// The pose of the tool frame in the world at joint values `q`, by the nalgebra chain.
fn fk(case: &Case, q: &[f64]) -> Matrix4<f64> {
    let vars = case.chain.variables();
    numeric_world(
        &case.chain,
        &case.ends,
        &|s: &Symbol| match vars.iter().position(|v| v == s) {
            Some(i) => q[i],
            None => value_of(case.values, s),
        },
    )
}

fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f64::consts::PI { r - t } else { r }
}

fn same(a: &[f64], b: &[f64], names: &[String]) -> bool {
    a.iter().zip(b).zip(names).all(|((x, y), n)| {
        if is_length(n) {
            (x - y).abs() < TOLERANCE
        } else {
            wrap(x - y).abs() < TOLERANCE
        }
    })
}

/// A random joint vector away from the singularities (as tests/it/ik_spatial.rs draws them).
fn joint_vector(rng: &mut Sampler, names: &[String]) -> Vec<f64> {
    loop {
        let q: Vec<f64> = names
            .iter()
            .map(|n| {
                if is_length(n) {
                    rng.uniform(0.3, 0.8)
                } else {
                    rng.uniform(-3.0, 3.0)
                }
            })
            .collect();
        if q[4].sin().abs() > 0.15 {
            return q;
        }
    }
}

fn values_text(values: &[(&str, &str)]) -> String {
    let mut s = String::new();
    if !values.is_empty() {
        s.push_str("\n[values]\n");
        for (k, v) in values {
            s.push_str(&format!("{k} = \"{v}\"\n"));
        }
    }
    s
}

fn cases() -> Vec<Case> {
    ARMS.iter()
        .enumerate()
        .map(|(k, arm)| {
            let table = if arm.modified {
                modified_robot_text(arm.file)
            } else {
                robot_text(arm.file)
            };
            let mut robot = format!("{table}{}", arm.frames);
            for (from, to) in arm.rename {
                assert!(robot.contains(from), "{}: no {from}", arm.file);
                robot = robot.replace(from, to);
            }
            // The file's own target (codegen solves it first): the pose of the first vector.
            let head = |target: &str| {
                format!(
                    "title = \"ik {k}\"\nkind = \"ik-spatial\"\n{robot}\n[target]\n{target}{}",
                    values_text(arm.values)
                )
            };
            let dir = tempfile::tempdir().expect("a folder");
            let path = dir.path().join(format!("arm{k}.toml"));
            let p = kinematex::parse("arm.toml", &head("xyz = [\"0.3\", \"0.2\", \"0.1\"]\n"))
                .unwrap_or_else(|d| panic!("{d}"));
            let Problem::IkSpatial(l) = p else {
                panic!("{}: not ik-spatial", arm.file)
            };
            let (chain, ends) = (l.problem.chain.clone(), l.problem.ends.clone());
            let names: Vec<String> = chain
                .variables()
                .iter()
                .map(|v| v.name().to_string())
                .collect();
            let mut case = Case {
                label: format!(
                    "{}{}{}{}",
                    arm.file,
                    if arm.frames.is_empty() {
                        ""
                    } else {
                        " with base and tool"
                    },
                    if arm.rename.is_empty() {
                        ""
                    } else {
                        " with keyword names"
                    },
                    if arm.modified { " (modified)" } else { "" }
                ),
                path,
                _dir: dir,
                chain,
                ends,
                values: arm.values,
                names,
                counts: arm.counts,
                poses: Vec::new(),
                solve_counts: Vec::new(),
            };
            let mut rng = Sampler::new(22 + k as u64);
            for _ in 0..POSES {
                let q = joint_vector(&mut rng, &case.names);
                let t = fk(&case, &q);
                case.poses.push((Kind::Random, q, t));
            }
            for _ in 0..3 {
                let mut q = joint_vector(&mut rng, &case.names);
                q[4] = 0.0;
                let t = fk(&case, &q);
                case.poses.push((Kind::Lined, q, t));
            }
            for p in arm.far {
                let mut far = Matrix4::identity();
                for (i, x) in p.iter().enumerate() {
                    far[(i, 3)] = *x;
                }
                case.poses.push((Kind::Far, Vec::new(), far));
            }
            for (_, _, t) in case.poses.iter().take(SOLVED) {
                let p = kinematex::parse("pose.toml", &head(&target_text(t)))
                    .unwrap_or_else(|d| panic!("{d}"));
                let r = kinematex::grade::mistake::results(&p).expect("derives");
                case.solve_counts
                    .push(r["count"].as_u64().expect("a count") as usize);
            }
            let target = target_text(&case.poses[0].2);
            std::fs::write(&case.path, head(&target)).unwrap();
            case
        })
        .collect()
}

/// The solver of case `k` in a language, named `k{k}_ik`.
fn generate(case: &Case, k: usize, lang: &str) -> String {
    let out = run(&[
        "codegen",
        case.path.to_str().unwrap(),
        "--lang",
        lang,
        "--name",
        &format!("k{k}"),
    ]);
    assert!(
        out.status.success(),
        "{} ({lang}): {}",
        case.label,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 code")
}

fn rows(t: &Matrix4<f64>) -> Vec<Vec<f64>> {
    (0..4)
        .map(|i| (0..4).map(|j| t[(i, j)]).collect())
        .collect()
}

/// Reads a driver's lines `k s n COUNT` and `k s q v…`, and checks every pose of every case.
fn compare(lang: &str, cases: &[Case], output: &str) {
    let mut counts: Vec<Vec<Option<usize>>> =
        cases.iter().map(|c| vec![None; c.poses.len()]).collect();
    let mut found: Vec<Vec<Vec<Vec<f64>>>> = cases
        .iter()
        .map(|c| vec![Vec::new(); c.poses.len()])
        .collect();
    for line in output.lines() {
        let parts: Vec<&str> = line.split_whitespace().collect();
        let [k, s, what, rest @ ..] = parts.as_slice() else {
            continue;
        };
        let (Ok(k), Ok(s)) = (k.parse::<usize>(), s.parse::<usize>()) else {
            continue;
        };
        let nums: Vec<f64> = rest.iter().map(|x| x.parse().unwrap_or(f64::NAN)).collect();
        match *what {
            "n" => counts[k][s] = Some(nums[0] as usize),
            "q" => found[k][s].push(nums),
            other => panic!("{lang}: unexpected line {other}"),
        }
    }
    for (k, case) in cases.iter().enumerate() {
        let mut tally = std::collections::BTreeMap::new();
        for (s, (kind, q, t)) in case.poses.iter().enumerate() {
            let sols = &found[k][s];
            let n = counts[k][s]
                .unwrap_or_else(|| panic!("{lang} {}: pose {s} not solved", case.label));
            assert_eq!(n, sols.len(), "{lang} {}: pose {s}", case.label);
            for sol in sols {
                assert_eq!(sol.len(), 6, "{lang} {}: pose {s}", case.label);
                let err = (fk(case, sol) - t).abs().max();
                assert!(
                    err < TOLERANCE,
                    "{lang} {}: pose {s} ({kind:?}): {sol:?} misses by {err:e}",
                    case.label
                );
            }
            match kind {
                Kind::Random => {
                    assert!(
                        sols.iter().any(|x| same(x, q, &case.names)),
                        "{lang} {}: pose {s}: {q:?} is not among {sols:?}",
                        case.label
                    );
                    assert!(
                        case.counts.contains(&n),
                        "{lang} {}: pose {s} has {n} solutions",
                        case.label
                    );
                    if let Some(want) = case.solve_counts.get(s) {
                        assert_eq!(
                            n, *want,
                            "{lang} {}: pose {s}: solve finds {want}",
                            case.label
                        );
                    }
                    *tally.entry(n).or_insert(0) += 1;
                }
                Kind::Lined => assert!(n > 0, "{lang} {}: a lined-up pose unsolved", case.label),
                Kind::Far => assert_eq!(n, 0, "{lang} {}: a pose out of reach", case.label),
            }
        }
        assert!(
            tally.get(&8).copied().unwrap_or(0) > POSES / 2,
            "{lang} {}: {tally:?}",
            case.label
        );
    }
}

fn run_c(dir: &Path, cases: &[Case]) -> String {
    let mut main = String::from("#include <stdio.h>\n");
    for (k, c) in cases.iter().enumerate() {
        let file = format!("k{k}.c");
        std::fs::write(dir.join(&file), generate(c, k, "c")).unwrap();
        main.push_str(&format!("#include \"{file}\"\n"));
    }
    main.push_str("\nint main(void)\n{\n    double q[8][6];\n    int s, i, j, n;\n");
    for (k, c) in cases.iter().enumerate() {
        let ts: Vec<String> = c
            .poses
            .iter()
            .map(|(_, _, t)| format!("{{{}}}", crate::common::f64_list(&rows(t).concat())))
            .collect();
        main.push_str(&format!(
            "    {{\n        static const double T[{}][16] = {{{}}};\n        for (s = 0; s < {}; s++) {{\n            n = k{k}_ik(T[s], q);\n            printf(\"{k} %d n %d\\n\", s, n);\n            for (i = 0; i < n; i++) {{\n                printf(\"{k} %d q\", s);\n                for (j = 0; j < 6; j++) printf(\" %.17g\", q[i][j]);\n                printf(\"\\n\");\n            }}\n        }}\n    }}\n",
            c.poses.len(),
            ts.join(", "),
            c.poses.len()
        ));
    }
    main.push_str("    return 0;\n}\n");
    std::fs::write(dir.join("main.c"), main).unwrap();
    let exe = dir.join("driver_c");
    crate::common::succeeded(
        "cc",
        Command::new("cc")
            .args([
                "-std=c99",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-O1",
                "-o",
            ])
            .arg(&exe)
            .arg(dir.join("main.c"))
            .arg("-lm")
            .output()
            .expect("cc runs"),
    );
    crate::common::succeeded("the C driver", Command::new(&exe).output().expect("runs"))
}

fn run_rust(dir: &Path, cases: &[Case]) -> String {
    let mut main = String::new();
    for (k, c) in cases.iter().enumerate() {
        main.push_str(&format!("mod k{k} {{\n{}}}\n\n", generate(c, k, "rust")));
    }
    main.push_str("fn main() {\n");
    for (k, c) in cases.iter().enumerate() {
        let ts: Vec<String> = c
            .poses
            .iter()
            .map(|(_, _, t)| {
                let r: Vec<String> = rows(t)
                    .iter()
                    .map(|r| format!("[{}]", crate::common::f64_list(r)))
                    .collect();
                format!("[{}]", r.join(", "))
            })
            .collect();
        main.push_str(&format!(
            "    let t: [[[f64; 4]; 4]; {}] = [{}];\n    for (s, pose) in t.iter().enumerate() {{\n        let sols = k{k}::k{k}_ik(pose);\n        println!(\"{k} {{s}} n {{}}\", sols.len());\n        for q in &sols {{\n            let v: Vec<String> = q.iter().map(|x| format!(\"{{x:?}}\")).collect();\n            println!(\"{k} {{s}} q {{}}\", v.join(\" \"));\n        }}\n    }}\n",
            c.poses.len(),
            ts.join(", ")
        ));
    }
    main.push_str("}\n");
    let src = dir.join("main.rs");
    std::fs::write(&src, main).unwrap();
    let exe = dir.join("driver_rs");
    crate::common::succeeded(
        "rustc",
        Command::new("rustc")
            .args(["--edition", "2021", "-D", "warnings", "-o"])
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

/// The Python of every case, run with nested lists and (where NumPy imports) with arrays too,
/// which must give the same solutions. Returns the output and whether NumPy was there.
fn run_python(py: &str, dir: &Path, cases: &[Case]) -> (String, bool) {
    let mut main = String::from(
        "import sys\n\ntry:\n    import numpy\nexcept ImportError:\n    numpy = None\nprint(\"numpy\", \"yes\" if numpy is not None else \"no\")\n\n",
    );
    for (k, c) in cases.iter().enumerate() {
        std::fs::write(dir.join(format!("k{k}.py")), generate(c, k, "python")).unwrap();
        let ts: Vec<String> = c
            .poses
            .iter()
            .map(|(_, _, t)| {
                let r: Vec<String> = rows(t)
                    .iter()
                    .map(|r| format!("[{}]", crate::common::f64_list(r)))
                    .collect();
                format!("[{}]", r.join(", "))
            })
            .collect();
        main.push_str(&format!(
            "import k{k}\n\nfor s, T in enumerate([{}]):\n    sols = k{k}.k{k}_ik(T)\n    if numpy is not None:\n        assert k{k}.k{k}_ik(numpy.array(T)) == sols, (k{k}, s)\n    print({k}, s, \"n\", len(sols))\n    for q in sols:\n        print({k}, s, \"q\", \" \".join(repr(float(x)) for x in q))\n\n",
            ts.join(", ")
        ));
    }
    std::fs::write(dir.join("main.py"), main).unwrap();
    let out = crate::common::succeeded(
        "the Python driver",
        Command::new(py)
            .arg("main.py")
            .current_dir(dir)
            .output()
            .expect("python runs"),
    );
    let numpy = out.lines().next() == Some("numpy yes");
    (out, numpy)
}

#[test]
fn c_solvers_find_every_joint_vector() {
    if !runs("cc", &["--version"]) {
        require_or_skip("cc", "the generated C solvers were not compiled");
        return;
    }
    let cases = cases();
    let dir = tempfile::tempdir().expect("a folder");
    compare("C", &cases, &run_c(dir.path(), &cases));
}

#[test]
fn rust_solvers_find_every_joint_vector() {
    if !runs("rustc", &["--version"]) {
        require_or_skip("rustc", "the generated Rust solvers were not compiled");
        return;
    }
    let cases = cases();
    let dir = tempfile::tempdir().expect("a folder");
    compare("Rust", &cases, &run_rust(dir.path(), &cases));
}

#[test]
fn python_solvers_find_every_joint_vector() {
    let py = python();
    if !runs(&py, &["--version"]) {
        require_or_skip(
            "Python",
            &format!("{py} does not run; the generated Python solvers were not run"),
        );
        return;
    }
    let cases = cases();
    let dir = tempfile::tempdir().expect("a folder");
    let (output, numpy) = run_python(&py, dir.path(), &cases);
    if !numpy {
        require_or_skip(
            "NumPy",
            &format!("{py} has no NumPy; the solvers were not run on arrays"),
        );
    }
    compare("Python", &cases, &output);
}

#[test]
fn the_benchmarked_solver_is_what_codegen_writes() {
    // benches/ik.rs times this file; it must be the code `codegen` writes today.
    let committed = std::fs::read_to_string(root().join("benches/generated/puma560_ik.rs"))
        .expect("the benchmark's solver");
    let out = run(&[
        "codegen",
        "problems/ik-spatial/10-puma560-standard.toml",
        "--lang",
        "rust",
        "--name",
        "puma560",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        String::from_utf8_lossy(&out.stdout) == committed,
        "benches/generated/puma560_ik.rs is not what codegen writes now; regenerate it: kinematex codegen problems/ik-spatial/10-puma560-standard.toml --lang rust --name puma560 -o benches/generated/puma560_ik.rs"
    );
}
