//! The strict input of a dh-forward file (the `[robot]` table, shared with jacobian) and its
//! checks, located in the file.

use serde::Deserialize;
use toml::Spanned;

use strum::VariantNames;

use crate::kinematics::dh::{Chain, Convention, Joint, Link};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::{angle_field, nearest, value_field};

/// The most links a chain may have; larger chains are refused before any expansion.
pub(crate) const MAX_LINKS: usize = 500;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    robot: Robot,
}

/// The `[robot]` table, shared by every kind that takes a DH chain (dh-forward, jacobian).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Robot {
    pub(crate) name: Option<String>,
    convention: Option<Spanned<String>>,
    links: Spanned<Vec<LinkRow>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LinkRow {
    joint: Spanned<String>,
    a: Spanned<String>,
    alpha: Spanned<String>,
    d: Spanned<String>,
    theta: Spanned<String>,
}

/// A loaded dh-forward problem.
#[derive(Clone, Debug)]
pub struct DhForward {
    pub(crate) robot: Option<String>,
    pub chain: Chain,
}

fn path_of(i: usize, field: &str) -> String {
    format!("robot.links[{}].{field}", i + 1)
}

pub(crate) fn load(f: Input, src: &Source) -> Result<DhForward, Diagnostic> {
    let chain = robot_chain(src, &f.robot)?;
    Ok(DhForward {
        robot: f.robot.name,
        chain,
    })
}

/// The chain of a `[robot]` table, checked row by row (diagnostics name `robot.links[i]`).
pub(crate) fn robot_chain(src: &Source, robot: &Robot) -> Result<Chain, Diagnostic> {
    let convention = match &robot.convention {
        None => Convention::Standard,
        Some(c) => match c.get_ref().parse::<Convention>() {
            Ok(c) => c,
            Err(_) => {
                let other = c.get_ref().as_str();
                return Err(src
                    .error(c.span(), format!("unknown convention `{other}`"))
                    .field("robot.convention")
                    .expected("\"standard\" (A = Rz(θ)·Tz(d)·Tx(a)·Rx(α)) or \"modified\" (Craig: A = Rx(α)·Tx(a)·Rz(θ)·Tz(d))")
                    .maybe_hint(nearest(other, Convention::VARIANTS).map(|n| format!("did you mean `{n}`?"))));
            }
        },
    };
    let rows = robot.links.get_ref();
    if rows.is_empty() {
        return Err(src
            .error(robot.links.span(), "the robot has no links")
            .field("robot.links")
            .expected("at least one [[robot.links]] table"));
    }
    if rows.len() > MAX_LINKS {
        return Err(src
            .error(
                robot.links.span(),
                format!(
                    "the robot has {} links; at most {MAX_LINKS} are accepted",
                    rows.len()
                ),
            )
            .field("robot.links")
            .expected(format!("at most {MAX_LINKS} links")));
    }
    let mut links: Vec<Link> = Vec::with_capacity(rows.len());
    for (i, row) in rows.iter().enumerate() {
        let path = |field: &str| path_of(i, field);
        let joint = match row.joint.get_ref().parse::<Joint>() {
            Ok(j) => j,
            Err(_) => {
                let other = row.joint.get_ref().as_str();
                return Err(src
                    .error(row.joint.span(), format!("unknown joint type `{other}`"))
                    .field(path("joint"))
                    .expected("\"revolute\", \"prismatic\" or \"fixed\"")
                    .maybe_hint(
                        nearest(other, Joint::VARIANTS)
                            .map(|n| format!("did you mean `{n}`?")),
                    ));
            }
        };
        let a = value_field(src, &row.a, &path("a"))?;
        let alpha = angle_field(src, &row.alpha, &path("alpha"))?;
        let d = value_field(src, &row.d, &path("d"))?;
        let theta = angle_field(src, &row.theta, &path("theta"))?;
        let link = Link::new(joint, a, alpha, d, theta).map_err(|e| {
            let span = if e.field == "theta" {
                row.theta.span()
            } else {
                row.d.span()
            };
            let expected = if e.field == "theta" {
                "for a revolute joint, an angle with one symbol, its variable: \"theta1\" or \"q2 - 90deg\""
            } else {
                "for a prismatic joint, a length with one symbol, its variable: \"d3\" or \"d3 + 0.1\""
            };
            src.error(span, e.message)
                .field(path(e.field))
                .expected(expected)
                .maybe_hint(e.hint)
        })?;
        if let Some(v) = &link.variable
            && let Some(k) = links.iter().position(|l| l.variable.as_ref() == Some(v))
        {
            let span = if link.joint == Joint::Prismatic {
                row.d.span()
            } else {
                row.theta.span()
            };
            return Err(src
                .error(
                    span,
                    format!("`{v}` is already the variable of link {}", k + 1),
                )
                .field(path(if link.joint == Joint::Prismatic {
                    "d"
                } else {
                    "theta"
                }))
                .expected("a variable of its own for each joint")
                .hint("each joint has its own variable: theta1, theta2, …"));
        }
        links.push(link);
    }
    // A joint variable may not also be a constant parameter (of its own or another link).
    let vars: Vec<_> = links.iter().filter_map(|l| l.variable.clone()).collect();
    for (i, (l, row)) in links.iter().zip(rows).enumerate() {
        let theta_syms: Vec<_> = l.theta.terms().iter().map(|(s, _)| s.clone()).collect();
        let alpha_syms: Vec<_> = l.alpha.terms().iter().map(|(s, _)| s.clone()).collect();
        let fields = [
            ("a", &row.a, l.a.symbols(), true),
            ("alpha", &row.alpha, alpha_syms, true),
            ("d", &row.d, l.d.symbols(), l.joint != Joint::Prismatic),
            ("theta", &row.theta, theta_syms, l.joint != Joint::Revolute),
        ];
        for (name, spanned, syms, constant) in fields {
            if !constant {
                continue;
            }
            if let Some(v) = syms.iter().find(|s| vars.contains(s)) {
                return Err(src
                    .error(
                        spanned.span(),
                        format!(
                            "`{v}` is a joint variable but appears as a constant in link {}",
                            i + 1
                        ),
                    )
                    .field(path_of(i, name))
                    .expected("constants whose names are not joint variables")
                    .hint("give constant parameters names of their own (a1, d2, alpha3)"));
            }
        }
    }
    Ok(Chain { convention, links })
}
