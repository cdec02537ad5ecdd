//! What is printed is what was derived: random DH chains (both conventions, every joint type,
//! twists and offsets in multiples of 15°, in radians and symbolic, symbolic and numeric lengths
//! with surds), solved by kinematex; the printed SymPy text of every entry of ⁰T_n is evaluated
//! by a small evaluator written here (it shares no code with kinematex) and compared with the
//! chain's product computed here with nalgebra from the same table.

use std::collections::BTreeMap;

use nalgebra::{Matrix4, Rotation3, Translation3, Vector3};
use proptest::prelude::*;

/// Evaluates SymPy text (and the input syntax's `90deg`, `1.2rad`, `^`) with symbol values.
struct Eval<'a> {
    s: &'a [u8],
    i: usize,
    vars: &'a BTreeMap<String, f64>,
}

impl Eval<'_> {
    fn run(text: &str, vars: &BTreeMap<String, f64>) -> f64 {
        let mut e = Eval {
            s: text.as_bytes(),
            i: 0,
            vars,
        };
        let v = e.sum();
        e.ws();
        assert_eq!(e.i, e.s.len(), "unread text in `{text}` at {}", e.i);
        v
    }

    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i] == b' ' {
            self.i += 1;
        }
    }

    fn eat(&mut self, t: &str) -> bool {
        self.ws();
        if self.s[self.i..].starts_with(t.as_bytes()) {
            self.i += t.len();
            true
        } else {
            false
        }
    }

    fn sum(&mut self) -> f64 {
        let mut v = self.product();
        loop {
            if self.eat("+") {
                v += self.product();
            } else if self.eat("-") {
                v -= self.product();
            } else {
                return v;
            }
        }
    }

    fn product(&mut self) -> f64 {
        let mut v = self.unary();
        loop {
            self.ws();
            if self.s[self.i..].starts_with(b"**") {
                return v; // handled in power
            }
            if self.eat("*") {
                v *= self.unary();
            } else if self.eat("/") {
                v /= self.unary();
            } else {
                return v;
            }
        }
    }

    fn unary(&mut self) -> f64 {
        if self.eat("-") {
            -self.unary()
        } else if self.eat("+") {
            self.unary()
        } else {
            self.power()
        }
    }

    fn power(&mut self) -> f64 {
        let base = self.atom();
        if self.eat("**") || self.eat("^") {
            let e = self.unary();
            base.powf(e)
        } else {
            base
        }
    }

    fn atom(&mut self) -> f64 {
        self.ws();
        if self.eat("(") {
            let v = self.sum();
            assert!(self.eat(")"), "a `(` without `)`");
            return v;
        }
        let start = self.i;
        let c = self.s[self.i];
        if c.is_ascii_digit() || c == b'.' {
            while self.i < self.s.len()
                && (self.s[self.i].is_ascii_digit() || self.s[self.i] == b'.')
            {
                self.i += 1;
            }
            let v: f64 = std::str::from_utf8(&self.s[start..self.i])
                .unwrap()
                .parse()
                .unwrap();
            return if self.eat("deg") {
                v.to_radians()
            } else {
                self.eat("rad");
                v
            };
        }
        while self.i < self.s.len()
            && (self.s[self.i].is_ascii_alphanumeric() || self.s[self.i] == b'_')
        {
            self.i += 1;
        }
        let name = std::str::from_utf8(&self.s[start..self.i])
            .unwrap()
            .to_string();
        assert!(!name.is_empty(), "nothing to read at {start}");
        if self.eat("(") {
            let x = self.sum();
            assert!(self.eat(")"), "`{name}(` without `)`");
            return match name.as_str() {
                "cos" => x.cos(),
                "sin" => x.sin(),
                "sqrt" => x.sqrt(),
                f => panic!("unknown function {f}"),
            };
        }
        if name == "pi" {
            return std::f64::consts::PI;
        }
        *self
            .vars
            .get(&name)
            .unwrap_or_else(|| panic!("no value for `{name}`"))
    }
}

#[derive(Debug, Clone)]
struct Row {
    joint: usize,
    twist: usize,
    offset: usize,
    a: usize,
    d: usize,
    negate: bool,
}

const ANGLES: &[&str] = &[
    "0", "15deg", "-45deg", "90deg", "-90deg", "180deg", "135deg", "-105deg", "0.3rad", "-1.1rad",
    "pi/4", "SYM",
];
const LENGTHS: &[&str] = &[
    "0",
    "SYM",
    "1/2",
    "-1.25",
    "sqrt(2)",
    "1 + sqrt(3)",
    "0.2073 + 0.0743/sqrt(3)",
];

fn row() -> impl Strategy<Value = Row> {
    (
        0usize..3,
        0..ANGLES.len(),
        0..ANGLES.len() - 1,
        0..LENGTHS.len(),
        0..LENGTHS.len(),
        any::<bool>(),
    )
        .prop_map(|(joint, twist, offset, a, d, negate)| Row {
            joint,
            twist,
            offset,
            a,
            d,
            negate,
        })
}

/// The table's fields as strings of the input syntax: (joint, a, alpha, d, theta).
fn fields(i: usize, r: &Row) -> [String; 5] {
    let pick = |table: &[&str], k: usize, sym: String| {
        if table[k] == "SYM" {
            sym
        } else {
            table[k].to_string()
        }
    };
    let sign = if r.negate { "-" } else { "" };
    let offset = ANGLES[r.offset];
    let a = pick(LENGTHS, r.a, format!("a{i}"));
    let alpha = pick(ANGLES, r.twist, format!("alpha{i}"));
    let d = pick(LENGTHS, r.d, format!("d{i}"));
    let (joint, d, theta) = match r.joint {
        0 => ("revolute", d, format!("{sign}q{i} + {offset}")),
        // A prismatic joint's d has one symbol, its variable: a numeric offset only.
        1 => {
            let off = if LENGTHS[r.d] == "SYM" {
                "1/2"
            } else {
                LENGTHS[r.d]
            };
            (
                "prismatic",
                format!("{sign}q{i} + {off}"),
                offset.to_string(),
            )
        }
        _ => ("fixed", d, offset.to_string()),
    };
    [joint.to_string(), a, alpha, d, theta]
}

/// A DH table as strings of the input syntax, a row a link: [joint, a, alpha, d, theta].
type Table = Vec<[String; 5]>;

fn table(rows: &[Row]) -> Table {
    rows.iter()
        .enumerate()
        .map(|(i, r)| fields(i + 1, r))
        .collect()
}

fn problem(table: &Table, modified: bool) -> String {
    let mut s = String::from("title = \"chain\"\nkind = \"dh-forward\"\n[robot]\n");
    if modified {
        s.push_str("convention = \"modified\"\n");
    }
    for [joint, a, alpha, d, theta] in table {
        s.push_str(&format!(
            "[[robot.links]]\njoint = \"{joint}\"\na = \"{a}\"\nalpha = \"{alpha}\"\nd = \"{d}\"\ntheta = \"{theta}\"\n"
        ));
    }
    s
}

/// The chain's product, computed here from the table with nalgebra.
fn product(table: &Table, modified: bool, vars: &BTreeMap<String, f64>) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    for [_, a, alpha, d, theta] in table {
        let [a, alpha, d, theta] = [a, alpha, d, theta].map(|f| Eval::run(f, vars));
        let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), theta).to_homogeneous();
        let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), alpha).to_homogeneous();
        let tz = Translation3::new(0.0, 0.0, d).to_homogeneous();
        let tx = Translation3::new(a, 0.0, 0.0).to_homogeneous();
        t *= if modified {
            rx * tx * rz * tz
        } else {
            rz * tz * tx * rx
        };
    }
    t
}

/// Solves the chain and compares each printed entry with the product at a few samples.
fn check(table: &Table, modified: bool, seed: u64) -> Result<(), String> {
    let text = problem(table, modified);
    let p = kinematex::parse("chain.toml", &text).map_err(|d| format!("{d}\n{text}"))?;
    let s = kinematex::solve(&p).map_err(|e| format!("{e}\n{text}"))?;
    if s.verification.printed == 0 {
        return Err(format!("nothing printed was read back\n{text}"));
    }
    let printed = &s.results["transform"];
    let mut rng = seed;
    let mut next = || {
        rng = rng
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (rng >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..4 {
        let mut vars = BTreeMap::new();
        for i in 1..=table.len() {
            for (name, lo, hi) in [
                ("q", -3.0, 3.0),
                ("alpha", -3.0, 3.0),
                ("a", 0.5, 2.0),
                ("d", 0.5, 2.0),
                ("L", 0.5, 2.0),
            ] {
                vars.insert(format!("{name}{i}"), lo + (hi - lo) * next());
            }
        }
        let want = product(table, modified, &vars);
        for r in 0..4 {
            for c in 0..4 {
                let entry = printed[r][c].as_str().ok_or("an entry is not a string")?;
                let got = Eval::run(entry, &vars);
                let w = want[(r, c)];
                if (got - w).abs() > 1e-9 * (1.0 + w.abs()) * table.len() as f64 * 4.0 {
                    return Err(format!(
                        "entry ({}, {}) prints `{entry}` = {got}, the chain gives {w}\n{text}",
                        r + 1,
                        c + 1
                    ));
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    #[test]
    fn printed_entries_are_the_chain(rows in prop::collection::vec(row(), 1..5), modified: bool, seed: u64) {
        let r = check(&table(&rows), modified, seed);
        prop_assert!(r.is_ok(), "{}", r.unwrap_err());
    }
}

/// Chains that printed a wrong sign before the printers wrote a number with several parts as a
/// sum: a 45° twist, and Robotics Toolbox's Kinova Jaco and Mico (standard DH, lengths with
/// 1/√3; roboticstoolbox/models/DH/Jaco.py and Mico.py).
#[test]
fn known_cases() {
    let jaco = [
        ("0", "90deg", "0.2755", "-q1"),
        ("0.41", "180deg", "0", "q2 - 90deg"),
        ("0", "90deg", "-0.0098", "q3 + 90deg"),
        ("0", "60deg", "-(0.2073 + 0.0743/sqrt(3))", "q4"),
        ("0", "60deg", "-(0.1486/sqrt(3))", "q5 - 180deg"),
        ("0", "180deg", "-(0.0743/sqrt(3) + 0.1687)", "q6 + 100deg"),
    ];
    let mico = [
        ("0", "90deg", "0.2755", "-q1"),
        ("0.29", "180deg", "0", "q2 - 90deg"),
        ("0", "90deg", "-0.007", "q3 + 90deg"),
        ("0", "60deg", "-(0.1233 + 0.0741/sqrt(3))", "q4"),
        ("0", "60deg", "-(0.1482/sqrt(3))", "q5 - 180deg"),
        ("0", "180deg", "-(0.0741/sqrt(3) + 0.16)", "q6 + 100deg"),
    ];
    let twist = [("L1", "45deg", "0", "q1"), ("L2", "0", "0", "q2")];
    for (name, rows) in [
        ("jaco", &jaco[..]),
        ("mico", &mico[..]),
        ("twist 45", &twist[..]),
    ] {
        let table: Table = rows
            .iter()
            .map(|(a, alpha, d, theta)| ["revolute", a, alpha, d, theta].map(String::from))
            .collect();
        if let Err(e) = check(&table, false, 7) {
            panic!("{name}: {e}");
        }
    }
}
