//! The library of real robots (`problems/robots/`): every robot is verified exactly and
//! numerically by `check` and `solve`, has a whole page in the built book (its DH table, its link
//! matrices, the closed form with its legend, its figure in space and the verification line), and
//! a statement naming its source and its convention; the chapter's first page lists every robot;
//! and the closed forms agree with end-effector poses that their sources publish.

use std::collections::BTreeMap;

use kinematex::algebra::lower::value;
use kinematex::algebra::symbol::Symbol;
use serde_json::Value;

use crate::book::bundled;
use crate::common::{names_in, root, run};

/// A robot of the library: its file below `problems/robots/`, its joints (R revolute, P
/// prismatic, in order), its convention, and words of the source its statement must name.
struct Robot {
    file: &'static str,
    joints: &'static str,
    convention: &'static str,
    source: &'static [&'static str],
}

const SPONG: &[&str] = &[
    "Spong, Hutchinson and Vidyasagar",
    "Robot Modeling and Control",
];

const ROBOTS: &[Robot] = &[
    Robot {
        file: "10-cartesian-ppp.toml",
        joints: "PPP",
        convention: "standard",
        source: SPONG,
    },
    Robot {
        file: "11-cylindrical.toml",
        joints: "RPP",
        convention: "standard",
        source: SPONG,
    },
    Robot {
        file: "12-spherical.toml",
        joints: "RRP",
        convention: "standard",
        source: SPONG,
    },
    Robot {
        file: "13-articulated.toml",
        joints: "RRR",
        convention: "standard",
        source: SPONG,
    },
    Robot {
        file: "20-scara-spong.toml",
        joints: "RRPR",
        convention: "standard",
        source: SPONG,
    },
    Robot {
        file: "21-scara-cobra600.toml",
        joints: "RRPR",
        convention: "standard",
        source: &["Adept", "Robotics Toolbox for Python"],
    },
    Robot {
        file: "30-stanford-arm.toml",
        joints: "RRPRRR",
        convention: "standard",
        source: SPONG,
    },
    Robot {
        file: "40-puma560-standard.toml",
        joints: "RRRRRR",
        convention: "standard",
        source: &["Corke and B. Armstrong-Hélouvry", "ICRA 1994"],
    },
    Robot {
        file: "41-puma560-modified.toml",
        joints: "RRRRRR",
        convention: "modified",
        source: &["Craig", "Introduction to Robotics", "eq. 3.14"],
    },
    Robot {
        file: "50-ur3.toml",
        joints: "RRRRRR",
        convention: "standard",
        source: &["Universal Robots' article", "DH parameters"],
    },
    Robot {
        file: "51-ur5.toml",
        joints: "RRRRRR",
        convention: "standard",
        source: &["Universal Robots' article", "DH parameters"],
    },
    Robot {
        file: "52-ur10.toml",
        joints: "RRRRRR",
        convention: "standard",
        source: &["Universal Robots' article", "DH parameters"],
    },
    Robot {
        file: "60-kuka-kr5.toml",
        joints: "RRRRRR",
        convention: "standard",
        source: &["ARTE", "KR5_arc/parameters.m"],
    },
    Robot {
        file: "61-abb-irb140.toml",
        joints: "RRRRRR",
        convention: "standard",
        source: &["IRB 140 data sheet"],
    },
    Robot {
        file: "70-kinova-jaco.toml",
        joints: "RRRRRR",
        convention: "standard",
        source: &["DH Parameters of Jaco", "1.0.8"],
    },
    Robot {
        file: "71-kinova-mico.toml",
        joints: "RRRRRR",
        convention: "standard",
        source: &["DH Parameters of Mico", "1.0.8"],
    },
    Robot {
        file: "80-franka-panda.toml",
        joints: "RRRRRRR",
        convention: "modified",
        source: &["Franka's documentation"],
    },
    Robot {
        file: "81-kuka-lwr4.toml",
        joints: "RRRRRRR",
        convention: "standard",
        source: &["De Luca", "KUKA LWR4"],
    },
    Robot {
        file: "82-rethink-sawyer.toml",
        joints: "RRRRRRR",
        convention: "standard",
        source: &["Layeghi", "Sawyer arm"],
    },
    Robot {
        file: "83-rethink-baxter.toml",
        joints: "RRRRRRR",
        convention: "standard",
        source: &["Ju, C. Yang and H. Ma", "Baxter robot"],
    },
];

fn rel(r: &Robot) -> String {
    format!("problems/robots/{}", r.file)
}

fn stem(r: &Robot) -> &'static str {
    r.file.strip_suffix(".toml").expect("a problem file")
}

/// The convention as a statement writes it.
fn convention_words(convention: &str) -> &'static str {
    match convention {
        "standard" => "standard DH",
        "modified" => "modified DH",
        other => panic!("no convention {other}"),
    }
}

fn solve_json(r: &Robot) -> Value {
    let out = run(&["solve", &rel(r), "--format", "json"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}: {}",
        r.file,
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

#[test]
fn the_chapter_holds_the_listed_robots_and_nothing_else() {
    let dir = root().join("problems/robots");
    let files: Vec<String> = names_in(&dir)
        .into_iter()
        .filter(|n| n.ends_with(".toml"))
        .collect();
    let listed: Vec<String> = ROBOTS.iter().map(|r| r.file.to_string()).collect();
    assert_eq!(files, listed);
    // The old places are gone: the robots moved out of the DH chapter, its own SCARA stays.
    for old in [
        "puma560-corke.toml",
        "puma560-craig.toml",
        "stanford.toml",
        "spong-scara.toml",
    ] {
        assert!(!root().join("problems/dh").join(old).exists(), "{old}");
    }
    assert!(root().join("problems/dh/scara.toml").exists());
}

#[test]
fn every_robot_is_verified_exactly_and_numerically() {
    for r in ROBOTS {
        let out = run(&["check", &rel(r)]);
        let text = String::from_utf8_lossy(&out.stdout);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}: {text}{}",
            r.file,
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            text.starts_with("verified ") && text.contains("1 verified, 0 failed, 0 refused"),
            "{}: {text}",
            r.file
        );

        let json = solve_json(r);
        assert_eq!(json["kind"], "dh-forward", "{}", r.file);
        assert_eq!(json["convention"], r.convention, "{}", r.file);
        let v = &json["verification"];
        assert_eq!(v["exact"]["passed"], true, "{}", r.file);
        assert_eq!(v["numeric"]["passed"], true, "{}", r.file);
        assert_eq!(v["printed"]["passed"], true, "{}", r.file);
        assert!(v["exact"]["entries"].as_u64().unwrap() >= 16 * (r.joints.len() as u64 + 1));
        assert!(
            v["numeric"]["samples"].as_u64().unwrap() >= 24,
            "{}",
            r.file
        );
        let rows = json["transform"].as_array().expect("a transform");
        assert_eq!(rows.len(), 4, "{}", r.file);
        assert_eq!(
            rows[3],
            serde_json::json!(["0", "0", "0", "1"]),
            "{}",
            r.file
        );
    }
}

#[test]
fn every_robot_has_its_whole_page_and_figure_in_the_book() {
    let book = &bundled().book;
    let page = |path: &str| {
        String::from_utf8(
            book.files
                .get(path)
                .unwrap_or_else(|| panic!("no {path} in the book"))
                .clone(),
        )
        .unwrap()
    };
    for r in ROBOTS {
        let stem = stem(r);
        let md = page(&format!("robots/{stem}.md"));
        let n = r.joints.len();
        // The statement names its source and its convention.
        let statement = md
            .split("\n## ")
            .next()
            .expect("the page's head")
            .to_string();
        for word in r.source {
            assert!(
                statement.contains(word),
                "{stem}: the statement does not name {word:?}"
            );
        }
        assert!(
            statement.contains(convention_words(r.convention)),
            "{stem}: the statement does not say {:?}",
            convention_words(r.convention)
        );
        // The DH table: its header and one row a link.
        assert!(md.contains("## DH parameters"), "{stem}");
        // A modified (Craig) row holds a_{i−1} and α_{i−1}.
        let head = match r.convention {
            "modified" => "| Link | $a_{i-1}$ | $\\alpha_{i-1}$ | $d_i$ | $\\theta_i$ |",
            _ => "| Link | $a_i$ | $\\alpha_i$ | $d_i$ | $\\theta_i$ |",
        };
        assert!(md.contains(head), "{stem}");
        for (i, joint) in r.joints.chars().enumerate() {
            let start = format!("| ${}$ | ", i + 1);
            let row = md
                .lines()
                .find(|l| l.starts_with(&start))
                .unwrap_or_else(|| panic!("{stem}: no row {}", i + 1));
            let kind = row
                .split('|')
                .map(str::trim)
                .nth(6)
                .expect("a joint column");
            let want = if joint == 'R' {
                "revolute"
            } else {
                "prismatic"
            };
            assert_eq!(kind, want, "{stem}: {row}");
        }
        assert!(
            !md.contains(&format!("\n| ${}$ | ", n + 1)),
            "{stem}: a row too many"
        );
        // Every link matrix, the product and the closed form with its legend.
        assert!(md.contains("## Link transforms"), "{stem}");
        for i in 1..=n {
            let m = format!("{{}}^{{{}}}T_{{{i}}} = \\begin{{bmatrix}}", i - 1);
            assert!(md.contains(&m), "{stem}: no {m}");
        }
        assert!(md.contains("## Closed form"), "{stem}");
        assert!(
            md.contains(&format!("{{}}^{{0}}T_{{{n}}} = \\begin{{bmatrix}}")),
            "{stem}: no closed form of 0T{n}"
        );
        let closed = section(&md, "## Closed form");
        if closed.contains("Entry by entry") {
            for entry in ["r_{11} &=", "p_x &=", "p_y &=", "p_z &="] {
                assert!(closed.contains(entry), "{stem}: no {entry}");
            }
        }
        // The legend: every abbreviation of the closed form is explained on the page.
        let used = abbreviations(&closed);
        assert!(
            used.is_empty() == (r.joints.chars().all(|j| j == 'P')),
            "{stem}: abbreviations {used:?}"
        );
        let legend = section(&md, "## Abbreviations");
        for a in &used {
            assert!(
                legend.contains(&format!("- ${a} = ")),
                "{stem}: {a} is not in the legend"
            );
        }
        // The figure in space, beside the page and named on it.
        let svg = page(&format!("robots/{stem}-3d.svg"));
        assert!(svg.starts_with("<svg"), "{stem}");
        assert!(
            md.contains(&format!("]({stem}-3d.svg)")),
            "{stem}: no figure"
        );
        // The verification line, linked to the page's report.
        let footer = format!("[Details](../verification.md#robots-{stem})");
        assert!(
            md.lines()
                .any(|l| l.starts_with("**Verified** exactly") && l.ends_with(&footer)),
            "{stem}: no verification line"
        );
        let report = page("verification.md");
        assert!(
            report.contains(&format!("<a id=\"robots-{stem}\"></a>"))
                || report.contains(&format!("{{#robots-{stem}}}"))
                || report.contains(&format!("id=\"robots-{stem}\"")),
            "{stem}: no report in verification.md"
        );
    }

    // The chapter's first page lists every robot, and the notes' SCARA of the DH chapter.
    let table = page("robots/00-the-robot-library.md");
    for r in ROBOTS {
        let link = format!("]({}.md)", stem(r));
        assert!(table.contains(&link), "the library's table has no {link}");
        let row = table.lines().find(|l| l.contains(&link)).expect("a row");
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        assert_eq!(
            cells[2],
            format!("{}: {}", r.joints.len(), r.joints),
            "{row}"
        );
        assert_eq!(cells[3], r.convention, "{row}");
    }
    assert!(table.contains("](../dh/scara.md)"));
    assert!(page("dh/scara.md").starts_with("# "));
}

/// The part of a page under a heading, up to the next heading of its level.
fn section(md: &str, heading: &str) -> String {
    md.split(&format!("\n{heading}\n"))
        .nth(1)
        .map(|s| s.split("\n## ").next().unwrap_or("").to_string())
        .unwrap_or_default()
}

/// The abbreviations (`c_{1}`, `S_{23}`, …) a piece of LaTeX uses, sorted.
fn abbreviations(latex: &str) -> std::collections::BTreeSet<String> {
    let mut out = std::collections::BTreeSet::new();
    for (at, _) in latex.match_indices("_{") {
        let Some(letter) = latex[..at].chars().next_back() else {
            continue;
        };
        let before = latex[..at - letter.len_utf8()].chars().next_back();
        let starts_word = before.is_none_or(|b| !b.is_ascii_alphanumeric() && b != '\\');
        let digits: String = latex[at + 2..]
            .chars()
            .take_while(|c| c.is_ascii_digit())
            .collect();
        let closes = latex[at + 2 + digits.len()..].starts_with('}');
        if "cCsS".contains(letter) && starts_word && !digits.is_empty() && closes {
            out.insert(format!("{letter}_{{{digits}}}"));
        }
    }
    out
}

/// A 4×4 homogeneous transform, row-major.
type M4 = [[f64; 4]; 4];

fn mul(a: &M4, b: &M4) -> M4 {
    let mut c = [[0.0; 4]; 4];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// Translation along z by `d`, then rotation about z by `t`: Tz(d)·Rz(t).
fn tz_rz(d: f64, t: f64) -> M4 {
    let (s, c) = t.sin_cos();
    [
        [c, -s, 0.0, 0.0],
        [s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, d],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// A robot's closed form (`solve --format json`'s transform) evaluated at joint values.
fn closed_form_at(json: &Value, joints: &BTreeMap<&str, f64>) -> M4 {
    let at = |s: &Symbol| {
        *joints
            .get(s.name())
            .unwrap_or_else(|| panic!("no value for {}", s.name()))
    };
    let rows = json["transform"].as_array().expect("a transform");
    let mut t = [[0.0; 4]; 4];
    for (i, row) in rows.iter().enumerate() {
        for (j, e) in row.as_array().expect("a row").iter().enumerate() {
            let e = value(e.as_str().expect("an entry")).expect("readable");
            t[i][j] = e.eval(&at);
        }
    }
    t
}

/// A pose a source publishes for a robot: the joint values, the transform beyond the table's
/// last frame that the source includes (Tz(d)·Rz(t); identity when (0, 0)), the published 3×4
/// upper part, and the places the source prints it to.
struct Published {
    file: &'static str,
    joints: &'static [(&'static str, f64)],
    beyond: (f64, f64),
    pose: [[f64; 4]; 3],
    places: i32,
}

const PI: f64 = std::f64::consts::PI;

// The entries are printed values; -0.5236 is one of them, not a stand-in for π/6.
#[allow(clippy::approx_constant)]
const POSES: &[Published] = &[
    // P. Corke, Robotics, Vision and Control (Springer, 2011), §7.1.1: the PUMA 560 of the
    // toolbox's mdl_puma560 (frame 0 at the shoulder), `p560.fkine(qz)`, printed to 4 places.
    Published {
        file: "40-puma560-standard.toml",
        joints: &[
            ("q1", 0.0),
            ("q2", 0.0),
            ("q3", 0.0),
            ("q4", 0.0),
            ("q5", 0.0),
            ("q6", 0.0),
        ],
        beyond: (0.0, 0.0),
        pose: [
            [1.0, 0.0, 0.0, 0.4521],
            [0.0, 1.0, 0.0, -0.1500],
            [0.0, 0.0, 1.0, 0.4318],
        ],
        places: 4,
    },
    // The same book and section: `p560.fkine(qr)`, the ready pose qr = (0, π/2, −π/2, 0, 0, 0).
    Published {
        file: "40-puma560-standard.toml",
        joints: &[
            ("q1", 0.0),
            ("q2", PI / 2.0),
            ("q3", -PI / 2.0),
            ("q4", 0.0),
            ("q5", 0.0),
            ("q6", 0.0),
        ],
        beyond: (0.0, 0.0),
        pose: [
            [1.0, 0.0, 0.0, 0.0203],
            [0.0, 1.0, 0.0, -0.1500],
            [0.0, 0.0, 1.0, 0.8636],
        ],
        places: 4,
    },
    // Robotics Toolbox for Python, tests/test_DHRobot.py, test_fkine_all: the Panda's frame 7
    // with Franka's 0.107 m flange (the toolbox puts it in d7; the file's tool frame) at
    // q = (1, 2, …, 7) rad, printed to 4 places.
    Published {
        file: "80-franka-panda.toml",
        joints: &[
            ("theta1", 1.0),
            ("theta2", 2.0),
            ("theta3", 3.0),
            ("theta4", 4.0),
            ("theta5", 5.0),
            ("theta6", 6.0),
            ("theta7", 7.0),
        ],
        beyond: (0.0, 0.0),
        pose: [
            [-0.5236, 0.6902, 0.4994, 0.08575],
            [0.8287, 0.5487, 0.1106, 0.3132],
            [-0.1977, 0.4718, -0.8593, 0.5321],
        ],
        places: 4,
    },
    // The same file, test_fkine_panda: `panda.fkine(q)` at q = (1, 2, …, 7) rad, with the flange
    // and the toolbox's tool (0.103 m along z, turned −45° about z), printed to 4 places.
    Published {
        file: "80-franka-panda.toml",
        joints: &[
            ("theta1", 1.0),
            ("theta2", 2.0),
            ("theta3", 3.0),
            ("theta4", 4.0),
            ("theta5", 5.0),
            ("theta6", 6.0),
            ("theta7", 7.0),
        ],
        beyond: (0.103, -PI / 4.0),
        pose: [
            [-0.8583, 0.1178, 0.4994, 0.1372],
            [0.1980, 0.9739, 0.1106, 0.3246],
            [-0.4734, 0.1938, -0.8593, 0.4436],
        ],
        places: 4,
    },
];

#[test]
fn closed_forms_agree_with_published_poses() {
    for p in POSES {
        let r = ROBOTS
            .iter()
            .find(|r| r.file == p.file)
            .expect("a listed robot");
        let joints: BTreeMap<&str, f64> = p.joints.iter().copied().collect();
        let t = mul(
            &closed_form_at(&solve_json(r), &joints),
            &tz_rz(p.beyond.0, p.beyond.1),
        );
        // A printed value is its true value rounded to `places`: off by half a unit of the last
        // place at most (and a rounding error of the evaluation).
        let tolerance = 0.5 * 10f64.powi(-p.places) + 1e-9;
        for (i, row) in p.pose.iter().enumerate() {
            for (j, want) in row.iter().enumerate() {
                let got = t[i][j];
                assert!(
                    (got - want).abs() <= tolerance,
                    "{} at {:?}: entry ({i}, {j}) is {got}, published {want}",
                    p.file,
                    p.joints
                );
            }
        }
    }
}
