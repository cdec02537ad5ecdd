//! The book's 2D figures as a student reads them: every reflection draws its mirror, the
//! given line is written as given, the arm figures name their angles, no label covers another
//! label or a vertex, and no SVG of the book has small text or a fixed colour.

use std::collections::BTreeMap;

use crate::book::bundled;
use crate::common::{root, solve_bundled};
use kinematex::Lang;
use kinematex::render::svg::{MIN_FONT, lint, svg};

/// The 2D figures (arms and planes) of a bundled page, as SVG.
fn figures(rel: &str) -> Vec<String> {
    solve_bundled(rel)
        .steps
        .iter()
        .flat_map(|st| &st.blocks)
        .filter_map(|b| match b {
            kinematex::solution::Block::Figure { figure, .. } if figure.planar() => {
                Some(svg(figure, Lang::En))
            }
            _ => None,
        })
        .collect()
}

/// The only figure of a bundled page, parsed.
fn only_figure(rel: &str) -> String {
    let f = figures(rel);
    assert_eq!(f.len(), 1, "{rel}");
    f[0].clone()
}

fn has_class(n: &roxmltree::Node, class: &str) -> bool {
    n.attribute("class")
        .is_some_and(|c| c.split(' ').any(|w| w == class))
}

fn number(n: &roxmltree::Node, a: &str) -> f64 {
    n.attribute(a)
        .unwrap_or_else(|| panic!("no {a}"))
        .parse()
        .unwrap_or_else(|e| panic!("{a}: {e}"))
}

/// An attribute of a node or of its nearest ancestor that has it.
fn inherited<'a>(n: &roxmltree::Node<'a, 'a>, a: &str) -> Option<&'a str> {
    n.ancestors().find_map(|m| m.attribute(a))
}

/// The text of a `<text>`, its runs joined (`θ1` for θ with a subscript 1).
fn text_of(n: &roxmltree::Node) -> String {
    n.descendants()
        .filter(|t| t.is_text())
        .filter_map(|t| t.text())
        .collect()
}

/// The box a `<text>` covers, estimated from its characters and sizes (a little narrower
/// than the writers reserve, so that a touching pair is not taken for an overlap).
fn text_box(n: &roxmltree::Node) -> (f64, f64, f64, f64) {
    let size = inherited(n, "font-size").map_or(16.0, |s| s.parse().unwrap());
    let (x, y) = (number(n, "x"), number(n, "y"));
    let mut w = 0.0;
    let mut drop: f64 = 0.0;
    for t in n.descendants().filter(|t| t.is_text()) {
        let p = t.parent().unwrap();
        let s = inherited(&p, "font-size").map_or(size, |s| s.parse().unwrap());
        if let Some(dy) = p.attribute("dy") {
            drop = drop.max(dy.parse().unwrap());
        }
        w += t.text().unwrap().chars().count() as f64 * s * 0.5;
    }
    let left = match inherited(n, "text-anchor") {
        Some("middle") => x - w / 2.0,
        Some("end") => x - w,
        _ => x,
    };
    (left, y - 0.7 * size, left + w, y + 0.15 * size + drop)
}

fn overlap(a: (f64, f64, f64, f64), b: (f64, f64, f64, f64)) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// What of a figure's text covers other text or a vertex (a marked point or joint).
fn collisions(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let texts: Vec<(String, (f64, f64, f64, f64))> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| (text_of(&n), text_box(&n)))
        .collect();
    let dots: Vec<(f64, f64, f64)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .map(|n| (number(&n, "cx"), number(&n, "cy"), number(&n, "r")))
        .collect();
    let mut out = Vec::new();
    for (i, (a, ra)) in texts.iter().enumerate() {
        for (b, rb) in &texts[i + 1..] {
            if overlap(*ra, *rb) {
                out.push(format!("`{a}` covers `{b}`"));
            }
        }
        for (x, y, r) in &dots {
            if overlap(*ra, (x - r, y - r, x + r, y + r)) {
                out.push(format!("`{a}` covers the point at ({x}, {y})"));
            }
        }
    }
    out
}

/// The bundled problem files of a chapter, sorted.
fn chapter(name: &str) -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(root().join("problems").join(name))
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|f| f.ends_with(".toml") && f != "book.toml")
        .map(|f| format!("problems/{name}/{f}"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_figure_keeps_its_labels_apart_and_off_the_vertices() {
    let mut pages = 0;
    for dir in std::fs::read_dir(root().join("problems"))
        .unwrap()
        .flatten()
    {
        if !dir.path().is_dir() {
            continue;
        }
        for rel in chapter(&dir.file_name().to_string_lossy()) {
            for f in figures(&rel) {
                pages += 1;
                assert_eq!(lint(&f), Vec::<String>::new(), "{rel}");
                assert_eq!(collisions(&f), Vec::<String>::new(), "{rel}");
            }
        }
    }
    assert!(pages >= 18, "only {pages} figures");
}

#[test]
fn every_reflection_draws_its_mirror() {
    // file => the mirror's label, and whether it is one reflection (each point and its image
    // then lie symmetric about the mirror).
    let cases = [
        ("08-reflection-x-axis", "y = 0", true),
        ("09-reflection-y-axis", "x = 0", true),
        ("10-reflection-origin", "O", true),
        ("11-reflection-y-equals-x", "y = x", true),
        ("12-reflection-y-equals-minus-x", "y = −x", true),
        ("13-reflection-in-a-line", "x − 2y + 4 = 0", false),
    ];
    for (stem, label, single) in cases {
        let rel = format!("problems/transform-2d/{stem}.toml");
        let svg = only_figure(&rel);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let mirror = doc
            .descendants()
            .find(|n| has_class(n, "mirror"))
            .unwrap_or_else(|| panic!("{stem}: no mirror drawn"));
        let labels: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text") && has_class(n, "kx-accent3"))
            .map(|n| text_of(&n))
            .collect();
        assert_eq!(labels, [label], "{stem}");
        let centres = |class: &str| -> Vec<(f64, f64)> {
            doc.descendants()
                .find(|n| has_class(n, class))
                .unwrap()
                .children()
                .filter(|n| n.has_tag_name("circle"))
                .map(|n| (number(&n, "cx"), number(&n, "cy")))
                .collect()
        };
        let (before, after) = (centres("before"), centres("after"));
        assert!(!before.is_empty() && before.len() == after.len(), "{stem}");
        if let Some(l) = mirror.children().find(|n| n.has_tag_name("line")) {
            let (p, q) = (
                (number(&l, "x1"), number(&l, "y1")),
                (number(&l, "x2"), number(&l, "y2")),
            );
            assert!(
                (q.0 - p.0).hypot(q.1 - p.1) > 200.0,
                "{stem}: a short mirror"
            );
            let off = |m: (f64, f64)| {
                ((q.0 - p.0) * (m.1 - p.1) - (q.1 - p.1) * (m.0 - p.0)).abs()
                    / (q.0 - p.0).hypot(q.1 - p.1)
            };
            if single {
                for (u, w) in before.iter().zip(&after) {
                    let m = ((u.0 + w.0) / 2.0, (u.1 + w.1) / 2.0);
                    assert!(off(m) < 0.05, "{stem}: {u:?} and {w:?} not mirrored");
                }
            } else {
                // x − 2y + 4 = 0: slope 1/2 (pixels: y grows downwards), through (−4, 0), where
                // the x-axis meets the tick −4.
                let slope = (q.1 - p.1) / (q.0 - p.0);
                assert!((slope + 0.5).abs() < 1e-3, "{stem}: slope {slope}");
                let axis = doc
                    .descendants()
                    .find(|n| has_class(n, "axes"))
                    .unwrap()
                    .children()
                    .find(|n| n.has_tag_name("line"))
                    .unwrap();
                let tick = doc
                    .descendants()
                    .find(|n| n.has_tag_name("text") && text_of(n) == "-4")
                    .unwrap();
                let at = (number(&tick, "x"), number(&axis, "y1"));
                assert!(off(at) < 0.05, "{stem}: the line misses (−4, 0)");
            }
        } else {
            assert_eq!(label, "O", "{stem}: a point mirror only for the origin");
            let o = mirror
                .children()
                .find(|n| n.has_tag_name("circle"))
                .unwrap();
            let o = (number(&o, "cx"), number(&o, "cy"));
            for (u, w) in before.iter().zip(&after) {
                let m = ((u.0 + w.0) / 2.0, (u.1 + w.1) / 2.0);
                assert!(
                    (m.0 - o.0).abs() + (m.1 - o.1).abs() < 0.05,
                    "{stem}: {m:?}"
                );
            }
        }
    }
    // No other page draws a mirror.
    for rel in chapter("transform-2d") {
        if !rel.contains("reflection") {
            assert!(!only_figure(&rel).contains("class=\"mirror"), "{rel}");
        }
    }
}

#[test]
fn a_rotation_about_a_point_labels_its_pivot() {
    let svg = only_figure("problems/transform-2d/02-gate-2016-rotation-about-a-point.toml");
    let doc = roxmltree::Document::parse(&svg).unwrap();
    assert!(doc.descendants().any(|n| has_class(&n, "pivot")));
    let texts: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| text_of(&n))
        .collect();
    assert!(texts.iter().any(|t| t == "(1, 3)"), "{texts:?}");
    // The turn from Q to Q′ is drawn about the pivot.
    assert!(doc.descendants().any(|n| has_class(&n, "turn")));
}

#[test]
fn the_arm_figures_name_their_angles() {
    // file => the names marked: each non-zero joint angle by an arc, and on the two-link
    // pages the notes' β and α (α is zero where the arm is stretched).
    let pages: [(&str, &[&str], &[&str]); 4] = [
        (
            "problems/kinematics/02-ik-2r-notes.toml",
            &["θ1", "θ2", "β", "α", "L1", "L2", "base"],
            &[],
        ),
        (
            "problems/kinematics/03-ik-2r-boundary.toml",
            &["θ1", "β", "L1", "L2", "base"],
            &["θ2", "α"],
        ),
        (
            "problems/kinematics/06-ik-3r-notes.toml",
            &["θ1", "θ2", "θ3", "L1", "L2", "L3", "base"],
            &["β", "α"],
        ),
        (
            "problems/beyond/01-scara-ik.toml",
            &["θ1", "θ2", "L1", "L2", "base"],
            &["β", "α"],
        ),
    ];
    for (rel, have, lack) in pages {
        let svg = only_figure(rel);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| text_of(&n))
            .collect();
        for want in have {
            assert_eq!(
                texts.iter().filter(|t| t == want).count(),
                1,
                "{rel}: {want} in {texts:?}"
            );
        }
        for not in lack {
            assert!(!texts.iter().any(|t| t == not), "{rel}: {not} in {texts:?}");
        }
        // Each angle's name has its arc: a path with an elliptical arc, besides the annulus.
        let arcs = doc
            .descendants()
            .filter(|n| {
                n.has_tag_name("path")
                    && n.attribute("d").is_some_and(|d| d.contains(" A "))
                    && !has_class(n, "kx-fill")
            })
            .count();
        let angles = have
            .iter()
            .filter(|t| t.starts_with('θ') || **t == "β" || **t == "α")
            .count();
        assert_eq!(arcs, angles, "{rel}");
    }
}

#[test]
fn the_collision_check_sees_a_covered_label() {
    let ok = "<svg xmlns=\"http://www.w3.org/2000/svg\" font-size=\"15\"><text x=\"0\" y=\"20\">A</text><text x=\"40\" y=\"20\">B</text><circle cx=\"80\" cy=\"80\" r=\"3\"/></svg>";
    assert_eq!(collisions(ok), Vec::<String>::new());
    let on_text = ok.replace("x=\"40\"", "x=\"4\"");
    assert_eq!(collisions(&on_text), ["`A` covers `B`"]);
    let on_dot = ok.replace("cx=\"80\" cy=\"80\"", "cx=\"44\" cy=\"15\"");
    assert_eq!(collisions(&on_dot), ["`B` covers the point at (44, 15)"]);
}

/// Every SVG of the built book, as a file beside the Markdown or inlined in the site: text
/// at 12 px or more and no fixed colour; the generated figures follow the shared style whole.
#[test]
fn no_svg_of_the_book_has_small_text_or_a_fixed_colour() {
    let book = &bundled().book;
    let mut svgs: BTreeMap<String, String> = BTreeMap::new();
    for (path, bytes) in &book.files {
        let text = String::from_utf8_lossy(bytes).into_owned();
        if path.ends_with(".svg") {
            svgs.insert(path.clone(), text);
        } else if path.ends_with(".html") {
            for (k, part) in text.split("<svg").skip(1).enumerate() {
                let end = part
                    .find("</svg>")
                    .map_or(part.len(), |i| i + "</svg>".len());
                svgs.insert(format!("{path} #{k}"), format!("<svg{}", &part[..end]));
            }
        }
    }
    assert!(svgs.len() > 40, "only {} SVGs", svgs.len());
    let mut generated = 0;
    let mut bad = Vec::new();
    for (path, s) in &svgs {
        let found = lint(s);
        if s.contains("class=\"kx-fig\"") {
            generated += 1;
            bad.extend(found.into_iter().map(|f| format!("{path}: {f}")));
        } else {
            // A drawing of a lesson: its own style is its own, but the sizes and colours hold.
            bad.extend(
                found
                    .into_iter()
                    .filter(|f| !f.starts_with("the root") && !f.starts_with("no <style>"))
                    .map(|f| format!("{path}: {f}")),
            );
        }
    }
    assert!(generated >= 36, "only {generated} generated figures");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
    const { assert!(MIN_FONT >= 12.0) };
}
