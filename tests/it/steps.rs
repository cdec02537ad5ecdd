//! The steps a student looks for on a page and does not find elsewhere: the sum-of-angles
//! identities a product pairs its terms by, the hand arithmetic of a numeric DH product, each
//! cross product of a Jacobian column, and the closed form written out beside its shared form.
//! Each is read from the page `solve` writes (Markdown), and what it prints is recomputed here.

use kinematex::Lang;
use kinematex::render::markdown::markdown;

use kinematex::algebra::lower::value;

use crate::chapters::has;
use crate::common::solve_bundled;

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
    s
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
    out
}
