//! The strict input of an ik-spatial file: the `[robot]` table read as dh-forward reads it, the
//! `[target]` pose (a matrix, or xyz and rpy as the base and tool frames, with an optional
//! `branch`), `[values]` for the table's symbols; the method chosen when the file is loaded, so
//! an arm outside the methods is refused at `[robot]` with the condition it fails.

use std::collections::BTreeMap;
use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Ends, Frame};
use crate::kinematics::ik_spatial::classify::{Arm, Failed, Refusal, classify};
use crate::kinematics::ik_spatial::{RESERVED, symbolize};
use crate::kinds::common::robot::{
    Cells, FrameParts, LastRow, Robot, frame_from, robot_chain, robot_ends,
};
use crate::kinds::common::values::{Values, read_values, refuse_unused};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::nearest;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    robot: Spanned<Robot>,
    target: Spanned<TargetRow>,
    values: Option<BTreeMap<String, Spanned<String>>>,
}

/// The `[target]` table: `matrix`, or `xyz` and/or `rpy`; `branch` optional.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TargetRow {
    xyz: Option<Spanned<Vec<Spanned<String>>>>,
    rpy: Option<Spanned<Vec<Spanned<String>>>>,
    matrix: Option<Cells>,
    branch: Option<Spanned<String>>,
}

/// The words of a branch, each part from its allowlist.
pub(crate) const BRANCH_WORDS: &[&str] = &[
    "shoulder-left",
    "shoulder-right",
    "shoulder-front",
    "shoulder-back",
    "elbow-up",
    "elbow-down",
    "boom-out",
    "boom-reversed",
    "no-flip",
    "flip",
];

/// A loaded ik-spatial problem.
#[derive(Clone, Debug)]
pub struct IkSpatial {
    pub(crate) robot: Option<String>,
    /// The table as written, and its ends.
    pub chain: Chain,
    pub ends: Ends,
    /// The pose of the tool frame to reach, in the world frame (T = base·⁰T₆·tool).
    pub(crate) target: Frame,
    /// The branch asked for: its words, and where they are written.
    pub(crate) branch: Option<(Vec<String>, Range<usize>)>,
    pub(crate) values: Values,
    /// The symbols the derivation gives the table's numbers, with their values.
    pub(crate) named: Vec<(Symbol, Expr)>,
    /// The method and its symbolic equations.
    pub(crate) arm: Arm,
}

pub(crate) fn load(f: Input, src: &Source) -> Result<IkSpatial, Diagnostic> {
    let robot = f.robot.get_ref();
    let chain = robot_chain(src, robot)?;
    let ends = robot_ends(src, robot, &chain)?;
    let vars = chain.variables();
    let t = f.target.get_ref();
    let parts = FrameParts {
        xyz: t.xyz.as_ref(),
        rpy: t.rpy.as_ref(),
        matrix: t.matrix.as_ref(),
        span: f.target.span(),
    };
    let target = frame_from(src, &parts, "target", &vars, LastRow::Optional)?;
    let (values, spans) = read_values(src, &f.values)?;
    // The method first: an arm outside them is refused for that, whatever else the file says.
    let (named_chain, named) = symbolize(&chain);
    let arm = classify(&named_chain).map_err(|r| refusal(src, robot, f.robot.span(), r))?;

    // Every symbol: a joint variable, or a length with a value; no constant angle symbols.
    let mut used: Vec<Symbol> = Vec::new();
    for (i, l) in chain.links.iter().enumerate() {
        let field = |name: &str| format!("robot.links[{}].{name}", i + 1);
        let at = |name: &str| robot.field_span(i, name).unwrap_or(f.robot.span());
        for (name, syms) in [("alpha", l.alpha.terms()), ("theta", l.theta.terms())] {
            if let Some((s, _)) = syms.iter().find(|(s, _)| Some(s) != l.variable.as_ref()) {
                return Err(src
                    .error(at(name), format!("`{s}` is a symbol in an angle of the table"))
                    .field(field(name))
                    .expected("the twists and offsets of an ik-spatial table as numbers: \"90deg\", \"pi/2\", \"theta2 - 90deg\"")
                    .hint("the method is chosen from the table's twists, so they must be known"));
            }
        }
        for (name, e) in [("a", &l.a), ("d", &l.d)] {
            for s in e.symbols() {
                if Some(&s) == l.variable.as_ref() {
                    continue;
                }
                reserved(src, &s, at(name), &field(name))?;
                need_value(src, &s, &values, at(name), &field(name))?;
                used.push(s);
            }
        }
    }
    let frames = [
        ("robot.base", ends.base.as_ref(), f.robot.span()),
        ("robot.tool", ends.tool.as_ref(), f.robot.span()),
        ("target", Some(&target), f.target.span()),
    ];
    for (name, frame, span) in frames {
        let Some(frame) = frame else { continue };
        let (all, angles) = frame.symbols();
        if let Some(s) = angles.first() {
            return Err(src
                .error(span, format!("`{s}` is a symbol in an angle of [{name}]"))
                .field(name.to_string())
                .expected("angles as numbers: \"30deg\", \"pi/6\", \"0.5rad\"")
                .hint("give the angle its value in the file"));
        }
        for s in all {
            if s.name() == "pi" {
                continue;
            }
            reserved(src, &s, span.clone(), name)?;
            need_value(src, &s, &values, span.clone(), name)?;
            used.push(s);
        }
    }
    used.sort();
    used.dedup();
    refuse_unused(src, &spans, &used)?;

    let branch = match &t.branch {
        None => None,
        Some(b) => Some((branch_words(src, b)?, b.span())),
    };

    if let Some((words, span)) = &branch {
        let prismatic = arm.prismatic[2];
        if let Some(w) = words.iter().find(|w| {
            (prismatic && w.starts_with("elbow")) || (!prismatic && w.starts_with("boom"))
        }) {
            return Err(src
                .error(span.clone(), format!("`{w}` is no branch of this arm"))
                .field("target.branch")
                .expected(if prismatic {
                    "the boom of joint 3 is out or reversed: boom-out, boom-reversed"
                } else {
                    "the elbow is up or down: elbow-up, elbow-down"
                })
                .hint("joint 3 is prismatic in this table, so its two branches are the boom's"));
        }
    }
    Ok(IkSpatial {
        robot: robot.name.clone(),
        chain,
        ends,
        target,
        branch,
        values,
        named,
        arm,
    })
}

fn reserved(src: &Source, s: &Symbol, span: Range<usize>, field: &str) -> Result<(), Diagnostic> {
    if RESERVED.contains(&s.name()) {
        return Err(src
            .error(span, format!("`{s}` names an entry of the target in the derivation"))
            .field(field.to_string())
            .expected("symbols other than r11 … r33, px, py, pz, xc, yc, zc")
            .hint("rename the symbol, e.g. `a_x` or `L1`"));
    }
    Ok(())
}

fn need_value(
    src: &Source,
    s: &Symbol,
    values: &Values,
    span: Range<usize>,
    field: &str,
) -> Result<(), Diagnostic> {
    if s.name() != "pi" && values.get(s).is_none() {
        return Err(src
            .error(span, format!("no value for `{s}`"))
            .field(field.to_string())
            .expected(format!("a number for `{s}` under [values]"))
            .hint(format!("add `{s} = \"0.4318\"` (its length) under [values]")));
    }
    Ok(())
}

/// The branch's words, `shoulder-right/elbow-up/no-flip` or any of them, each from the
/// allowlist and each part at most once.
fn branch_words(src: &Source, b: &Spanned<String>) -> Result<Vec<String>, Diagnostic> {
    let mut words: Vec<String> = Vec::new();
    let expected = "up to three of shoulder-left|right|front|back, elbow-up|down (boom-out|reversed for a prismatic joint 3), no-flip|flip, separated by `/`: \"shoulder-right/elbow-up/no-flip\"";
    for w in b.get_ref().split('/').map(str::trim) {
        if !BRANCH_WORDS.contains(&w) {
            return Err(src
                .error(b.span(), format!("`{w}` is not a branch"))
                .field("target.branch")
                .expected(expected)
                .maybe_hint(nearest(w, BRANCH_WORDS).map(|n| format!("did you mean `{n}`?"))));
        }
        let part = |x: &str| {
            if x.starts_with("shoulder") {
                0
            } else if x.starts_with("elbow") || x.starts_with("boom") {
                1
            } else {
                2
            }
        };
        if words.iter().any(|v| part(v) == part(w)) {
            return Err(src
                .error(b.span(), format!("`{w}` names a part of the branch twice"))
                .field("target.branch")
                .expected(expected)
                .hint("give each part (shoulder, elbow, wrist) at most once"));
        }
        words.push(w.to_string());
    }
    Ok(words)
}

/// A table outside the methods, located at the field that breaks the first condition (or at
/// `[robot]`).
fn refusal(src: &Source, robot: &Robot, span: Range<usize>, r: Refusal) -> Diagnostic {
    let at = |f: &Failed| -> (Range<usize>, String) {
        match f.at {
            Some((i, field)) => (
                robot.field_span(i, field).unwrap_or(span.clone()),
                format!("robot.links[{}].{field}", i + 1),
            ),
            None => (span.clone(), "robot".to_string()),
        }
    };
    match r {
        Refusal::Shape(f) => {
            let (place, field) = match f.at {
                Some(_) => at(&f),
                None => (robot.links_span(), "robot.links".to_string()),
            };
            src.error(place, f.message)
                .field(field)
                .expected("an arm of six revolute or prismatic joints")
                .hint("a fixed mounting or flange is [robot.base] or [robot.tool], not a row of the table")
        }
        Refusal::Methods(fs) => {
            // A spherical wrist whose arm fails names that; else the first condition a field of
            // the table breaks.
            let first = (fs.iter().find(|f| f.wrist_met))
                .or_else(|| fs.iter().find(|f| f.at.is_some()))
                .unwrap_or(&fs[0]);
            let (place, field) = at(first);
            let says: Vec<String> = fs.iter().map(|f| f.message.clone()).collect();
            src.error(
                place,
                format!("this arm has no closed form here: {}", says.join("; and ")),
            )
            .field(field)
            .expected("a spherical wrist (the axes of joints 4, 5 and 6 meet in one point) or three parallel axes (joints 2, 3 and 4, as in the UR arms)")
            .hint("the PUMA 560, the Stanford arm, the KUKA KR5, the ABB IRB 140 and the UR3/UR5/UR10 tables of problems/robots have one of the two")
        }
        Refusal::TooLarge(t) => src
            .error(span, format!("the table is too large to read its inverse kinematics exactly: {t}"))
            .field("robot")
            .expected("a six-joint table within the limits of the canonical form (see the guide, Budgets and limits)"),
    }
}
