//! Constant angles and the numeric check that scales: odd multiples of 7.5°, several constants
//! on parallel axes (radians, degrees that are not 7.5°-multiples), high multiples of an angle,
//! long chains, and values beyond floating point. Every case was a false alarm (exit 1) or a
//! wrong refusal before; each must verify (exit 0) or be refused (exit 2), and what is printed
//! must read back into the result.

use kinematex::Expr;
use kinematex::algebra::angle::AngleForm;
use kinematex::algebra::lower::{angle, printed_value, value};
use kinematex::kinematics::dh::{Chain, Convention, Joint, Link};
use kinematex::verify::verify_forward;
use proptest::prelude::*;

use crate::common::{run, temp_problem};

/// A dh-forward problem of revolute links (a, alpha, d, theta), in either convention.
fn dh(convention: &str, statement: &str, links: &[(&str, &str, &str, &str)]) -> String {
    let mut s = format!(
        "title = \"t\"\nkind = \"dh-forward\"\nstatement = \"{statement}\"\n[robot]\nname = \"r\"\nconvention = \"{convention}\"\n"
    );
    for (a, alpha, d, theta) in links {
        s.push_str(&format!(
            "[[robot.links]]\njoint = \"revolute\"\na = \"{a}\"\nalpha = \"{alpha}\"\nd = \"{d}\"\ntheta = \"{theta}\"\n"
        ));
    }
    s
}

fn rotations(axes: &str, list: &[(&str, &str)]) -> String {
    let mut s = format!("title = \"t\"\nkind = \"rotation-sequence\"\naxes = \"{axes}\"\n");
    for (axis, a) in list {
        s.push_str(&format!(
            "[[rotations]]\naxis = \"{axis}\"\nangle = \"{a}\"\n"
        ));
    }
    s
}

/// Robotics Toolbox for Python, `roboticstoolbox/models/DH/AL5D.py` (Lynxmotion AL5D, modified
/// DH): a = 0, 0.002, 0.14679, 0.17751; d = −0.06858, 0, 0, 0; α = π, π/2, π, π; offsets π/2,
/// π, −0.0427, −0.0427 − π/2.
fn al5d(last_offset: &str) -> String {
    dh(
        "modified",
        "The Lynxmotion AL5D as Robotics Toolbox for Python models it (models/DH/AL5D.py).",
        &[
            ("0", "pi", "-0.06858", "q1 + pi/2"),
            ("0.002", "pi/2", "0", "q2 + pi"),
            ("0.14679", "pi", "0", "q3 - 0.0427rad"),
            ("0.17751", "pi", "0", last_offset),
        ],
    )
}

#[test]
fn constant_angles_verify() {
    // (name, problem file)
    let planar_rad = dh(
        "standard",
        "",
        &[
            ("L1", "0", "0", "t1 + 0.1rad"),
            ("L2", "0", "0", "t2 + 0.2rad"),
        ],
    );
    let cases: Vec<(&str, String)> = vec![
        (
            "twist 7.5deg",
            dh("standard", "", &[("1", "7.5deg", "0", "t1"), ("1", "0", "0", "t2")]),
        ),
        (
            "twists pi/8 and 22.5deg",
            dh(
                "standard",
                "",
                &[
                    ("1", "pi/8", "0", "t1"),
                    ("1", "22.5deg", "1", "t2"),
                    ("2", "0", "0", "t3"),
                ],
            ),
        ),
        (
            "offsets 7.5deg and 22.5deg",
            dh(
                "modified",
                "",
                &[
                    ("1", "0", "0", "t1 + 7.5deg"),
                    ("a2", "-37.5deg", "d2", "t2 - 22.5deg"),
                    ("1", "0", "0", "t3 + 52.5deg"),
                ],
            ),
        ),
        ("planar 2R, offsets 0.1 rad and 0.2 rad", planar_rad),
        ("AL5D", al5d("q4 - 0.0427rad - pi/2")),
        ("AL5D, offset -1.6135 rad", al5d("q4 - 1.6135rad")),
        (
            "degrees that are not 7.5deg-multiples on parallel axes",
            dh(
                "standard",
                "",
                &[
                    ("1", "0", "0", "t1 + 37deg"),
                    ("1", "180deg", "0", "t2 - 41deg"),
                    ("1", "0", "0", "t3 + 0.3rad"),
                ],
            ),
        ),
        ("z(37deg) then z(41deg)", rotations("fixed", &[("z", "37deg"), ("z", "41deg")])),
        (
            "moving axes with constants and symbols",
            rotations("moving", &[("z", "t + 37deg"), ("z", "0.5rad - t"), ("x", "7.5deg")]),
        ),
        (
            "cos(10t) and cos(16t) in a rotation sequence",
            rotations("fixed", &[("z", "10*t"), ("x", "16*t"), ("z", "-12*t")]),
        ),
        (
            "cos(10t) and sin(16t) in a matrix product",
            "title = \"t\"\nkind = \"matrix-product\"\n[[matrices]]\nname = \"A\"\nrows = [[\"cos(10*t)\", \"sin(16*t)\"]]\n[[matrices]]\nname = \"B\"\nrows = [[\"cos(10*t)\"], [\"sin(16*t)\"]]\n".to_string(),
        ),
    ];
    for (name, text) in cases {
        let (_dir, path) = temp_problem("p.toml", text.as_bytes());
        let out = run(&["check", path.to_str().unwrap()]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{name}: {}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn long_planar_chains_verify() {
    let n = 500;
    let links: Vec<(String, String)> = (1..=n)
        .map(|k| (format!("L{k}"), format!("t{k}")))
        .collect();
    let rows: Vec<(&str, &str, &str, &str)> = links
        .iter()
        .map(|(a, t)| (a.as_str(), "0", "0", t.as_str()))
        .collect();
    let (_dir, path) = temp_problem("p.toml", dh("standard", "", &rows).as_bytes());
    let out = run(&["check", path.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{n}R: {}",
        String::from_utf8_lossy(&out.stdout)
    );
}

#[test]
fn values_beyond_floating_point_are_refused() {
    let text = dh(
        "standard",
        "",
        &[("1e40^8", "0", "0", "t1"), ("1", "0", "0", "t2")],
    );
    let (_dir, path) = temp_problem("p.toml", text.as_bytes());
    let out = run(&["check", path.to_str().unwrap()]);
    let stdout =
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stdout}");
    assert!(
        stdout.contains("out of range for the numeric check"),
        "{stdout}"
    );
    assert!(!stdout.contains("differs by"), "{stdout}");
}

#[test]
fn printed_closed_forms_read_back() {
    // The JSON text of each entry, read back by the parser of printed text, expands to the
    // canonical form of the derived entry.
    for text in [
        al5d("q4 - 0.0427rad - pi/2"),
        dh(
            "standard",
            "",
            &[
                ("L1", "90deg", "0", "t1 + 0.1rad"),
                ("L2", "0", "0", "t2 + 0.2rad - 37deg"),
                ("L3", "180deg", "0", "t3 + 22.5deg"),
                ("L4", "0", "0", "t4 - 41deg + 0.1rad"),
            ],
        ),
    ] {
        let p = kinematex::parse("p.toml", &text).unwrap();
        let s = kinematex::solve(&p).unwrap();
        let kinematex::Problem::DhForward(d) = &p else {
            panic!("a dh-forward problem")
        };
        let fwd = d.problem.chain.forward().unwrap();
        for i in 0..4 {
            for j in 0..4 {
                let printed = s.results["transform"][i][j].as_str().unwrap();
                let back = printed_value(printed).unwrap_or_else(|e| panic!("{printed}: {e:?}"));
                assert_eq!(
                    back.expand().unwrap(),
                    fwd.transform().get(i, j).expand().unwrap(),
                    "entry ({i}, {j}): {printed}"
                );
            }
        }
    }
}

fn angles_of(e: &Expr, out: &mut Vec<AngleForm>) {
    match e {
        Expr::Cos(f) | Expr::Sin(f) => out.push(f.clone()),
        Expr::Pow(b, _) => angles_of(b, out),
        Expr::Mul(v) | Expr::Add(v) => v.iter().for_each(|x| angles_of(x, out)),
        Expr::Num(_) | Expr::Param(_) => {}
    }
}

fn link(a: &str, alpha: &str, d: &str, theta: &str) -> Link {
    Link::new(
        Joint::Revolute,
        value(a).unwrap(),
        angle(alpha).unwrap(),
        value(d).unwrap(),
        angle(theta).unwrap(),
    )
    .unwrap()
}

/// A constant angle: a multiple of 7.5°, a few degrees that are not, or radians.
fn constant(k: u8) -> &'static str {
    [
        "0",
        "7.5deg",
        "-22.5deg",
        "pi/8",
        "45deg",
        "37deg",
        "-41deg",
        "0.1rad",
        "-0.2rad",
        "1.6135rad",
        "52.5deg",
    ][k as usize % 11]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Random chains whose twists and offsets are drawn from the constants above (parallel
    /// axes often, so that constants meet in one angle sum): both checks pass, and every
    /// printed entry reads back into the derived one.
    #[test]
    fn random_constant_chains_verify(
        rows in proptest::collection::vec((0u8..4, 0u8..11, any::<bool>()), 1..5)
    ) {
        let links: Vec<Link> = rows
            .iter()
            .enumerate()
            .map(|(k, (twist, offset, neg))| {
                let alpha = match twist {
                    0 | 1 => "0",
                    2 => "180deg",
                    _ => constant(*offset + 3),
                };
                let q = format!("{}t{}", if *neg { "-" } else { "" }, k + 1);
                link(&format!("L{}", k + 1), alpha, "0", &format!("{q} + {}", constant(*offset)))
            })
            .collect();
        for convention in [Convention::Standard, Convention::Modified] {
            let chain = Chain { convention, links: links.clone() };
            let fwd = chain.forward().unwrap();
            prop_assert!(verify_forward(&chain, &fwd).is_ok(), "{rows:?}");
            // Every angle the closed form prints reads back into the identical form.
            let mut forms = Vec::new();
            for e in fwd.transform().to_rows().iter().flatten() {
                angles_of(e, &mut forms);
            }
            for f in forms {
                let text = format!("cos({})", f.sympy());
                prop_assert_eq!(printed_value(&text).unwrap(), Expr::cos(&f), "{}", text);
            }
        }
    }
}
