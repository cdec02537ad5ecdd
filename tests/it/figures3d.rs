//! Figures in space: every dh-forward, jacobian, frames-3d and rotation-sequence page of the
//! built book has one, and a chain's figure is drawn from the chain the page derives — its frame
//! origins and axes are the numeric forward kinematics (nalgebra, link by link) and the page's
//! closed form, at the values the figure says it is drawn at.

use std::collections::BTreeMap;
use std::path::PathBuf;

use kinematex::algebra::lower::value;
use kinematex::kinematics::dh::{Chain, Ends};
use kinematex::kinematics::dh_float::numeric_world;
use kinematex::solution::Block;
use kinematex::solution::figure::{Figure, SpaceFigure};
use kinematex::{Problem, Solution};

use crate::common::root;

/// The kinds whose pages draw a figure in space.
const KINDS: &[&str] = &["dh-forward", "jacobian", "frames-3d", "rotation-sequence"];

/// Every bundled problem file of those kinds: (path below `problems/`, kind).
fn bundled() -> Vec<(String, &'static str)> {
    let mut out = Vec::new();
    let dir = root().join("problems");
    let mut chapters: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("problems/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    chapters.sort();
    for chapter in chapters {
        let mut files: Vec<PathBuf> = std::fs::read_dir(&chapter)
            .expect("a chapter")
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        files.sort();
        for f in files {
            let p = kinematex::load(&f).unwrap_or_else(|d| panic!("{d}"));
            if let Some(k) = KINDS.iter().find(|k| **k == p.kind()) {
                let rel = f.strip_prefix(&dir).expect("below problems/");
                out.push((rel.to_string_lossy().replace('\\', "/"), *k));
            }
        }
    }
    out
}

/// The figures of the chain itself (its home drawing), not the arm drawn at a singular
/// configuration.
fn chain_figures(s: &Solution) -> Vec<&SpaceFigure> {
    s.steps
        .iter()
        .flat_map(|st| &st.blocks)
        .filter_map(|b| match b {
            Block::Figure {
                figure: Figure::Space(f),
                name,
                ..
            } if !name.starts_with("singular-") => Some(f),
            _ => None,
        })
        .collect()
}

fn close(a: [f64; 3], b: [f64; 3], scale: f64) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() <= 1e-12 * scale.max(1.0))
}

#[test]
fn a_chain_figure_is_the_numeric_forward_kinematics_of_the_page_chain() {
    let mut checked = 0;
    for (rel, kind) in bundled() {
        if kind != "dh-forward" && kind != "jacobian" {
            continue;
        }
        let problem = kinematex::load(&root().join("problems").join(&rel)).unwrap();
        let (chain, ends): (Chain, Ends) = match &problem {
            Problem::DhForward(p) => (p.problem.chain.clone(), p.problem.ends.clone()),
            Problem::Jacobian(p) => (p.problem.chain.clone(), p.problem.ends.clone()),
            _ => unreachable!("{rel} is a chain"),
        };
        let solution = kinematex::solve(&problem).unwrap_or_else(|e| panic!("{rel}: {e}"));
        let figures = chain_figures(&solution);
        assert_eq!(figures.len(), 1, "{rel}: one figure of the chain");
        let fig = figures[0];
        let values: BTreeMap<&str, f64> =
            fig.values().iter().map(|(k, v)| (k.as_str(), *v)).collect();
        let at = |s: &kinematex::algebra::symbol::Symbol| {
            *values
                .get(s.name())
                .unwrap_or_else(|| panic!("{rel}: the figure does not say the value of {s}"))
        };
        // Every joint variable at home is 0 but a prismatic one, drawn extended.
        // With a base frame the world frame {W} comes first, at the identity; with a tool
        // frame {t} comes last.
        let all = fig.scenes()[0].frames();
        let (first, last) = (
            usize::from(ends.base.is_some()),
            usize::from(ends.tool.is_some()),
        );
        assert_eq!(
            all.len(),
            first + chain.links.len() + 1 + last,
            "{rel}: frames {{0}} … {{n}} and the ends"
        );
        if first == 1 {
            assert_eq!(all[0].name(), "W", "{rel}");
            assert!(
                close(all[0].origin(), [0.0; 3], 1.0),
                "{rel}: {{W}} at the origin"
            );
        }
        let frames = &all[first..];
        let base_only = Ends {
            base: ends.base.clone(),
            tool: None,
        };
        let mut scale: f64 = 1.0;
        for (i, f) in frames.iter().enumerate() {
            let prefix = Chain {
                convention: chain.convention,
                links: chain.links[..i.min(chain.links.len())].to_vec(),
            };
            // Frame {i} is base·⁰T_i; the tool frame after {n} is the whole base·⁰T_n·tool.
            let (t, i) = if i > chain.links.len() {
                assert_eq!(f.name(), "t", "{rel}");
                (numeric_world(&prefix, &ends, &at), "t".to_string())
            } else {
                (numeric_world(&prefix, &base_only, &at), i.to_string())
            };
            let col = |j: usize| [t[(0, j)], t[(1, j)], t[(2, j)]];
            scale = scale.max(col(3).iter().fold(0.0, |m, x| f64::max(m, x.abs())));
            assert_eq!(f.name(), i, "{rel}");
            assert!(
                close(f.origin(), col(3), scale),
                "{rel}: origin of frame {i}: figure {:?}, forward kinematics {:?}",
                f.origin(),
                col(3)
            );
            for (k, axis) in f.axes().iter().enumerate() {
                assert!(
                    close(*axis, col(k), 1.0),
                    "{rel}: axis {k} of frame {i}: figure {axis:?}, forward kinematics {:?}",
                    col(k)
                );
            }
        }
        // The last frame is the page's own closed form, evaluated at the same values.
        if kind == "dh-forward" {
            let last = frames.last().expect("a frame");
            let rows = solution.results["transform"].as_array().expect("rows");
            for (r, row) in rows.iter().take(3).enumerate() {
                let entry = |c: usize| {
                    let e = value(row[c].as_str().expect("an entry")).expect("readable");
                    e.eval(&at)
                };
                let axes = last.axes();
                for (c, want) in [axes[0][r], axes[1][r], axes[2][r], last.origin()[r]]
                    .into_iter()
                    .enumerate()
                {
                    let got = entry(c);
                    assert!(
                        (got - want).abs() <= 1e-12 * scale.max(1.0),
                        "{rel}: entry ({r}, {c}) of the closed form is {got}, the figure {want}"
                    );
                }
            }
        }
        checked += 1;
    }
    assert!(checked >= 12, "only {checked} chains checked");
}

#[test]
fn every_page_of_the_3d_kinds_has_a_figure_in_the_built_book() {
    let book = &crate::book::bundled().book;
    let pages = bundled();
    assert!(pages.len() >= 20, "{} pages", pages.len());
    for kind in KINDS {
        assert!(pages.iter().any(|(_, k)| k == kind), "no {kind} page");
    }
    for (rel, kind) in pages {
        let stem = rel.strip_suffix(".toml").expect("a problem file");
        let name = stem.rsplit('/').next().expect("a file name");
        let md = String::from_utf8(book.files[&format!("{stem}.md")].clone()).unwrap();
        let image = format!("]({name}-3d.svg)");
        assert!(
            md.contains(&image),
            "{rel} ({kind}): no {image} in its page"
        );
        let svg = String::from_utf8(
            book.files
                .get(&format!("{stem}-3d.svg"))
                .unwrap_or_else(|| panic!("{rel}: no figure file"))
                .clone(),
        )
        .unwrap();
        assert!(
            svg.starts_with("<svg") && svg.ends_with("</svg>\n"),
            "{rel}"
        );
        assert!(svg.contains("<tspan"), "{rel}: axis labels with subscripts");
        for size in svg.split("font-size=\"").skip(1) {
            let px: f64 = size[..size.find('"').unwrap()].parse().unwrap();
            assert!(px >= 12.0, "{rel}: text at {px} px");
        }
        // The alt text says when a stand-in is drawn, as the figure's note does.
        let alt = md[..md.find(&image).unwrap()].rsplit("![").next().unwrap();
        assert_eq!(
            alt.contains("stand-in"),
            svg.contains("stand-in"),
            "{rel}: alt text {alt:?}"
        );
        let html = String::from_utf8(book.files[&format!("html/{stem}.html")].clone()).unwrap();
        let body = svg.trim_end();
        assert!(
            html.contains("<span class=\"figure scroll\" role=\"img\" aria-label=\"")
                && html.contains(body),
            "{rel}: the figure is not inlined in its HTML page"
        );
    }
}
