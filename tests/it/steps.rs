//! The steps a student looks for on a page and does not find elsewhere: the sum-of-angles
//! identities a product pairs its terms by, the hand arithmetic of a numeric DH product, each
//! cross product of a Jacobian column, and the closed form written out beside its shared form.
//! Each is read from the page `solve` writes (Markdown), and what it prints is recomputed here.

use kinematex::Lang;
use kinematex::render::markdown::markdown;

use kinematex::algebra::lower::value;

use crate::chapters::has;
use crate::common::{root, run, solve_bundled};

/// The Markdown page of a bundled problem.
fn page(rel: &str) -> String {
    markdown(&solve_bundled(rel), Lang::En)
}

#[test]
fn the_scara_pairs_its_products_by_the_sum_of_angles() {
    let md = page("problems/dh/scara.toml");
    // Before ⁰T₂, the pairings of θ1 and θ2; before ⁰T₄, those of θ1 + θ2 and θ4, each once.
    has(
        &md,
        &[
            "Multiplying ${}^{0}T_{1}$ by ${}^{1}T_{2}$ row by column",
            "c_{1} c_{2} - s_{1} s_{2} &= C_{12} \\\\\ns_{1} c_{2} + c_{1} s_{2} &= S_{12}",
            "Multiplying ${}^{0}T_{3}$ by ${}^{3}T_{4}$ row by column",
            "C_{12} c_{4} + S_{12} s_{4} &= C_{124} \\\\\nS_{12} c_{4} - C_{12} s_{4} &= S_{124}",
        ],
        "scara",
    );
    // The identities come before the matrix they give, and none is written twice.
    let at = |s: &str| md.find(s).unwrap_or_else(|| panic!("{s}"));
    assert!(at("&= C_{124}") < at("{}^{0}T_{4} = \\begin{bmatrix}"));
    assert!(at("&= C_{12} \\\\") < at("{}^{0}T_{2} = \\begin{bmatrix}"));
    assert_eq!(md.matches("&= S_{12}\n").count(), 1, "{md}");
    // ⁰T₃ = ⁰T₂·²T₃ pairs nothing (the quill's matrix has no angle): no identities there.
    assert!(!md.contains("Multiplying ${}^{0}T_{2}$ by"), "{md}");
}

#[test]
fn every_pairing_identity_on_a_dh_page_is_true() {
    // Each printed identity, read back in the page's abbreviations, holds at random angles.
    for rel in [
        "problems/dh/dh-planar-3r.toml",
        "problems/robots/41-puma560-modified.toml",
        "problems/robots/70-kinova-jaco.toml",
        "problems/robots/51-ur5.toml",
    ] {
        let md = page(rel);
        let lines = identity_lines(&md);
        assert!(!lines.is_empty(), "{rel}: no identities");
        for (left, right) in lines {
            let (l, r) = (input(&left, &md), input(&right, &md));
            let (l, r) = (value(&l).unwrap(), value(&r).unwrap());
            assert_eq!(
                l.expand().unwrap(),
                r.expand().unwrap(),
                "{rel}: {left} = {right}"
            );
        }
    }
}

/// The `left &= right` lines of the identity blocks of a page.
fn identity_lines(md: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for piece in md.split("the identities used:").skip(1) {
        let body = &piece[..piece.find("\\end{aligned}").expect("an aligned block")];
        let body = body.split("\\begin{aligned}").nth(1).expect("aligned");
        for line in body.split("\\\\") {
            let (l, r) = line.split_once("&=").expect("an equation");
            out.push((l.trim().to_string(), r.trim().to_string()));
        }
    }
    out
}

/// The page's abbreviations, `(C_{124}, cos(theta1+theta2-theta4))`, longest first.
fn abbreviations(md: &str) -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = md
        .lines()
        .filter_map(|l| l.strip_prefix("- $")?.strip_suffix('$')?.split_once(" = "))
        .map(|(k, v)| (k.to_string(), plain(v)))
        .collect();
    out.sort_by_key(|(k, _)| std::cmp::Reverse(k.len()));
    out
}

/// The LaTeX of the pages' sines, cosines and angles in the input syntax (products still
/// written by spaces).
fn plain(tex: &str) -> String {
    let mut s = tex
        .replace("\\left(", "(")
        .replace("\\right)", ")")
        .replace("\\cos", "cos")
        .replace("\\sin", "sin")
        .replace("^{\\circ}", "deg");
    while let Some(i) = s.find("\\theta_{") {
        let end = i + s[i..].find('}').expect("a closing brace");
        let k = s[i + "\\theta_{".len()..end].to_string();
        s.replace_range(i..=end, &format!("theta{k}"));
    }
    // A symbol's subscript: L_{11} is L11.
    while let Some(i) = s.find("_{") {
        let end = i + s[i..].find('}').expect("a closing brace");
        let k = s[i + 2..end].to_string();
        s.replace_range(i..=end, &k);
    }
    s
}

/// Two printed formulas of a page are equal exactly (read with the page's abbreviations).
fn same(left: &str, right: &str, md: &str) -> bool {
    let read = |t: &str| {
        let text = input(t, md);
        value(&text)
            .unwrap_or_else(|e| panic!("{t} ({text}): {e:?}"))
            .expand()
            .unwrap()
    };
    read(left) == read(right)
}

/// A printed formula in the input syntax: each abbreviation by its definition, products by `*`.
fn input(tex: &str, md: &str) -> String {
    let mut s = tex.to_string();
    for (k, v) in abbreviations(md) {
        s = s.replace(&k, &format!("({v})"));
    }
    let s = plain(&s);
    let c: Vec<char> = s.chars().collect();
    let mut out = String::new();
    for (i, ch) in c.iter().enumerate() {
        if *ch != ' ' {
            out.push(*ch);
            continue;
        }
        let before = c[..i].iter().rev().find(|x| **x != ' ');
        let after = c[i + 1..].iter().find(|x| **x != ' ');
        let operand =
            |x: Option<&char>| x.is_some_and(|x| x.is_alphanumeric() || *x == '(' || *x == ')');
        if operand(before) && operand(after) && before != Some(&'(') && after != Some(&')') {
            out.push('*');
        }
    }
    // (a)(b), 2(a): products written side by side.
    let mut s = out.replace(")(", ")*(");
    for d in '0'..='9' {
        s = s.replace(&format!("{d}("), &format!("{d}*("));
    }
    s
}

#[test]
fn a_numeric_dh_product_is_worked_row_by_column() {
    let path = root().join("tests/fixtures/steps/numeric-2r.toml");
    let out = run(&["solve", path.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let md = String::from_utf8(out.stdout).unwrap();
    // Every entry of the upper rows, the translation's x entry with its products in:
    // (1/2)(0.4) + (√3/2)(0.4√3) + 0(0) + (1/2)(1) = 0.2 + 0.6 + 0.5 = 1.3 (cos 30° · 0.8 cos 60°…).
    has(
        &md,
        &[
            "By hand, each entry $t_{rc}$ of ${}^{0}T_{2} = {}^{0}T_{1}\\thinspace {}^{1}T_{2}$",
            "t_{24} &= \\left(\\frac{1}{2}\\right)(0.4) + \\left(\\frac{\\sqrt{3}}{2}\\right)\\left(0.4\\sqrt{3}\\right) + 0(0) + \\left(\\frac{1}{2}\\right)(1) = 0.2 + 0.6 + \\frac{1}{2} = 1.3",
            "t_{12} &= \\left(\\frac{\\sqrt{3}}{2}\\right)\\left(-\\frac{\\sqrt{3}}{2}\\right) + \\left(-\\frac{1}{2}\\right)\\left(\\frac{1}{2}\\right) + 0(0) + \\left(\\frac{\\sqrt{3}}{2}\\right)(0) = -\\frac{3}{4} - \\frac{1}{4} = -1",
        ],
        "numeric 2R",
    );
    assert_eq!(
        (1..=3)
            .flat_map(|r| (1..=4).map(move |c| format!("t_{{{r}{c}}} &= ")))
            .filter(|t| md.contains(t.as_str()))
            .count(),
        12
    );
    // 0.8·cos 90° + cos 30° and 0.8·sin 90° + sin 30°: the position the arithmetic reaches.
    assert!(
        md.contains("= \\frac{\\sqrt{3}}{2} \\\\") && md.contains("= 1.3 \\\\"),
        "{md}"
    );
    // A symbolic table is not worked by hand.
    assert!(!page("problems/dh/scara.toml").contains("By hand"));
}

#[test]
fn every_revolute_jacobian_column_works_its_cross_product() {
    let md = page("problems/beyond/02-jacobian-planar-2r.toml");
    has(
        &md,
        &[
            "d = p_n - o_{1} = \\begin{bmatrix}\nL_{2} C_{12} \\\\\nL_{2} S_{12} \\\\\n0\n\\end{bmatrix}",
            "(z_{1} \\times d)_x &= (0)(0) - (1)\\left(L_{2} S_{12}\\right) = -L_{2} S_{12}",
        ],
        "2R",
    );
    // Each component's expansion equals its value, and the value is the Jacobian's entry
    // (the column's rate is 1 on these tables): every revolute column is worked.
    for (rel, revolute) in [
        ("problems/beyond/02-jacobian-planar-2r.toml", 2),
        ("problems/beyond/03-jacobian-planar-3r.toml", 3),
        ("problems/beyond/04-jacobian-scara.toml", 3),
        ("problems/beyond/05-jacobian-puma560-craig.toml", 6),
        ("problems/beyond/06-jacobian-stanford.toml", 5),
    ] {
        let md = page(rel);
        let lines: Vec<&str> = md.lines().filter(|l| l.contains(" \\times d)_")).collect();
        assert_eq!(lines.len(), 3 * revolute, "{rel}");
        for l in lines {
            let l = l.trim_end_matches(" \\\\");
            let (_, rest) = l.split_once("&= ").unwrap();
            let (written, value) = rest.rsplit_once(" = ").unwrap();
            assert!(same(written, value, &md), "{rel}: {l}");
        }
    }
}

#[test]
fn the_shared_closed_form_is_written_out_for_comparison() {
    let md = page("problems/robots/41-puma560-modified.toml");
    let at = md
        .find("**Written out (for comparison with textbooks).**")
        .expect("the written-out block");
    let block = &md[at..md[at..].find("\\end{aligned}").map_or(md.len(), |e| at + e)];
    // No shared name in it, every entry in it, after the shared form.
    assert!(!block.contains("u_{"), "{block}");
    assert!(md.find("u_{1} &=").is_some_and(|u| u < at));
    let entry = |name: &str| {
        let l = block
            .lines()
            .find(|l| l.starts_with(&format!("{name} &= ")))
            .unwrap_or_else(|| panic!("{name}"));
        l[name.len() + 4..].trim_end_matches(" \\\\").to_string()
    };
    // Craig's eq. 3.14, entry by entry (three of them).
    let craig = [
        (
            "r_{11}",
            "c_{1} (C_{23} (c_{4} c_{5} c_{6} - s_{4} s_{6}) - S_{23} s_{5} c_{6}) + s_{1} (s_{4} c_{5} c_{6} + c_{4} s_{6})",
        ),
        (
            "r_{23}",
            "-s_{1} (C_{23} c_{4} s_{5} + S_{23} c_{5}) + c_{1} s_{4} s_{5}",
        ),
        ("p_z", "-a_{3} S_{23} - a_{2} s_{2} - d_{4} C_{23}"),
    ];
    for (name, theirs) in craig {
        assert!(same(&entry(name), theirs, &md), "{name}: {}", entry(name));
    }
}
