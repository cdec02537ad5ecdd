//! A DH chain converted between the standard convention (link i = Rz(θi)·Tz(di)·Tx(ai)·Rx(αi))
//! and Craig's modified one (link i = Rx(α_{i−1})·Tx(a_{i−1})·Rz(θi)·Tz(di)), with the base or
//! the tool frame absorbing the transform left over at one end, and the converted problem file
//! written as TOML.
//!
//! Regrouping the standard product, with Tx(a)·Rx(α) = Rx(α)·Tx(a) (both along x):
//!
//! ```text
//! A1 ⋯ An = Rz(θ1)Tz(d1) · [Rx(α1)Tx(a1) Rz(θ2)Tz(d2)] ⋯ [Rx(α_{n−1})Tx(a_{n−1}) Rz(θn)Tz(dn)] · Tx(an)Rx(αn)
//! ```
//!
//! so modified link i+1 takes (α_i, a_i) of standard link i, modified link 1 has α0 = a0 = 0,
//! and the leftover Tx(an)·Rx(αn) is absorbed by the tool frame (composed before any tool the
//! file gives). The other way, standard link i takes (a_i, α_i) of modified link i+1, standard
//! link n has a = α = 0, and the leading Rx(α0)·Tx(a0) is absorbed by the base frame (composed
//! after any base the file gives). The whole transform base·⁰T_n·tool is unchanged, and so is a
//! Jacobian: the tool frame's origin is the same point and the world frame the same frame (the
//! DH frames in between move, which is why the ends must absorb the leftovers; without them the
//! Jacobian of the last DH frame's origin would be that of another point).
//!
//! [`convert`] proves every conversion before it returns it: the converted text is loaded again
//! and its end-effector transform, with what its kind declares it keeps (a Jacobian, the joint
//! torques), is proven identical to the original's, exactly, as canonical forms in the chains'
//! shared angle basis, or in the joint angles ([`end_effector`]) where the bases differ.
//!
//! A conversion is refused, with a located error (exit 2), for a file of a kind that declares
//! no conversion (the kinds with a DH table declare one), for a file already in the target
//! convention (nothing to convert), and for a file whose kind refuses the converted table
//! (the table alone, as a file of the table-only kind, proven to give the same end effector
//! first).

mod ends;
mod error;
mod proof;
mod raw;
mod text;

pub use error::ConvertError;

pub use proof::end_effector;

use ends::{base_before, tool_after};
use proof::same;
use raw::{RawFile, word};
use text::{frame_text, pair, rebased, write_toml};

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::angle::AngleForm;
use crate::kinematics::dh::Convention;
use crate::problem::diag::{Diagnostic, Source};

/// The converted problem: its TOML text and what the ends absorbed.
#[derive(Clone, Debug)]
pub struct Converted {
    /// The converted problem file.
    pub text: String,
    /// The convention converted to.
    pub to: Convention,
    /// The absorbed transform in the problem syntax, `Tx(a6)·Rx(alpha6)`, if one was not the
    /// identity.
    pub absorbed: Option<String>,
}

/// Converts the problem file `text` (named `file` in diagnostics and in the converted
/// statement, by its last component) to the convention `to`, and proves the result.
pub fn convert(file: &str, text: &str, to: Convention) -> Result<Converted, ConvertError> {
    let src = Source { file, text };
    let problem = crate::kinds::parse(file, text)?;
    let table = match problem.dh_table() {
        Some(t) => t,
        None => {
            #[derive(Deserialize)]
            struct KindOnly {
                kind: Spanned<String>,
            }
            let k: KindOnly =
                toml::from_str(text).map_err(|e| Diagnostic::file(file, e.to_string()))?;
            let kind = k.kind.get_ref();
            return Err(src
                .error(
                    k.kind.span(),
                    format!("a file of kind `{kind}` has no DH table to convert"),
                )
                .field("kind")
                .expected(format!(
                    "a file of a kind with a DH table: {}",
                    crate::kinds::converted_kinds().join(", ")
                ))
                .hint(format!(
                    "only the [robot] table of {} files has a convention",
                    crate::kinds::converted_kinds().join(", ")
                ))
                .into());
        }
    };
    let (chain, ends) = (table.chain, table.ends);
    let raw: RawFile = toml::from_str(text).map_err(|e| Diagnostic::file(file, e.to_string()))?;
    let Some(robot) = raw.robot.as_ref() else {
        return Err(Diagnostic::file(file, "the file has no [robot] table").into());
    };
    if chain.convention == to {
        let span = robot
            .get_ref()
            .convention
            .as_ref()
            .map_or(robot.span(), |c| c.span());
        let other = match to {
            Convention::Standard => Convention::Modified,
            Convention::Modified => Convention::Standard,
        };
        return Err(src
            .error(
                span,
                format!(
                    "the table is already in the {} convention: nothing needs converting",
                    word(to)
                ),
            )
            .field("robot.convention")
            .expected(format!(
                "a table in the other convention ({}) to convert to {}",
                word(other),
                word(to)
            ))
            .hint(match to {
                Convention::Standard => "`convention` is \"standard\" when omitted; to get Craig's table write `--to modified`",
                Convention::Modified => "to get the standard table write `--to standard`",
            })
            .into());
    }
    let r = robot.get_ref();
    let n = r.links.len();
    let too_large = |detail: String| ConvertError::TooLarge {
        file: file.to_string(),
        detail,
    };
    let zero = || "0".to_string();
    let (links, base, tool, absorbed) = match to {
        Convention::Modified => {
            // Modified link i+1 takes (a_i, α_i) of standard link i.
            let mut links = Vec::with_capacity(n);
            for i in 0..n {
                let mut l = r.links[i].clone();
                let (a, alpha) = if i == 0 {
                    (zero(), zero())
                } else {
                    (r.links[i - 1].a.clone(), r.links[i - 1].alpha.clone())
                };
                l.a = a;
                l.alpha = alpha;
                links.push(l);
            }
            let last = &chain.links[n - 1];
            let (a, alpha) = (&r.links[n - 1].a, &r.links[n - 1].alpha);
            let trivial = last.a.is_zero() && last.alpha == AngleForm::zero();
            let tool = if trivial {
                r.tool.clone().map(|f| frame_text(&f))
            } else {
                Some(
                    tool_after(
                        &last.a,
                        &last.alpha,
                        a,
                        alpha,
                        ends.tool.as_ref(),
                        r.tool.as_ref(),
                    )
                    .map_err(too_large)?,
                )
            };
            let absorbed = (!trivial).then(|| pair(&last.a, &last.alpha, a, alpha, false));
            (
                links,
                r.base.clone().map(|f| frame_text(&f)),
                tool,
                absorbed,
            )
        }
        Convention::Standard => {
            // Standard link i takes (a_i, α_i) of modified link i+1.
            let mut links = Vec::with_capacity(n);
            for i in 0..n {
                let mut l = r.links[i].clone();
                let (a, alpha) = if i + 1 == n {
                    (zero(), zero())
                } else {
                    (r.links[i + 1].a.clone(), r.links[i + 1].alpha.clone())
                };
                l.a = a;
                l.alpha = alpha;
                links.push(l);
            }
            let first = &chain.links[0];
            let (a, alpha) = (&r.links[0].a, &r.links[0].alpha);
            let trivial = first.a.is_zero() && first.alpha == AngleForm::zero();
            let base = if trivial {
                r.base.clone().map(|f| frame_text(&f))
            } else {
                Some(
                    base_before(
                        &first.a,
                        &first.alpha,
                        a,
                        alpha,
                        ends.base.as_ref(),
                        r.base.as_ref(),
                    )
                    .map_err(too_large)?,
                )
            };
            let absorbed = (!trivial).then(|| pair(&first.a, &first.alpha, a, alpha, true));
            (
                links,
                base,
                r.tool.clone().map(|f| frame_text(&f)),
                absorbed,
            )
        }
    };
    // A dynamics file's links carry their inertial data in their own frames, which move.
    let mut links = links;
    if let Some(bodies) = table.bodies {
        for (i, l) in links.iter_mut().enumerate() {
            let (a, alpha, forward) = match to {
                // Modified {i} = standard {i}·(Tx(a_i)·Rx(α_i))⁻¹, with standard link i's a, α.
                Convention::Modified => (&chain.links[i].a, &chain.links[i].alpha, true),
                // Standard {i} = modified {i}·Tx(a)·Rx(α), with modified link i+1's a, α.
                Convention::Standard if i + 1 < n => {
                    (&chain.links[i + 1].a, &chain.links[i + 1].alpha, false)
                }
                Convention::Standard => continue,
            };
            if a.is_zero() && *alpha == AngleForm::zero() {
                continue;
            }
            let raw = &r.links[i];
            let (com, inertia) = rebased(&bodies[i], a, alpha, forward, raw).map_err(too_large)?;
            l.com = Some(com);
            l.inertia = Some(inertia);
        }
    }
    let name = std::path::Path::new(file)
        .file_name()
        .map_or_else(|| file.to_string(), |f| f.to_string_lossy().into_owned());
    let from = word(chain.convention);
    let note = match (&absorbed, to) {
        (Some((_, t)), Convention::Modified) => format!(
            "The tool frame absorbs the transform left over at the end of the standard chain, ${t}$."
        ),
        (Some((_, t)), Convention::Standard) => format!(
            "The base frame absorbs the transform at the start of the modified chain, ${t}$."
        ),
        (None, Convention::Modified) => "The transform left over at the end of the standard chain is the identity (its last link has a = 0 and α = 0): nothing is absorbed.".to_string(),
        (None, Convention::Standard) => "The transform at the start of the modified chain is the identity (its first link has a = 0 and α = 0): nothing is absorbed.".to_string(),
    };
    let mut statement = format!(
        "Converted from the {from} DH table of `{name}` to the {} (Craig's) convention by `kinematex convert`: the end-effector transform is the same. {note}",
        word(to)
    );
    if to == Convention::Standard {
        statement = format!(
            "Converted from the {from} (Craig's) DH table of `{name}` to the standard convention by `kinematex convert`: the end-effector transform is the same. {note}"
        );
    }
    if table.bodies.is_some() {
        statement.push_str(" Each link's centre of mass and inertia tensor are written in its frame of the new convention (standard frame $\\lbrace i \\rbrace$ is modified frame $\\lbrace i \\rbrace$ moved by $T_x(a_i)\\thinspace R_x(\\alpha_i)$, with standard link $i$'s $a_i$ and $\\alpha_i$), and gravity stays in the world frame: the joint torques are the same.");
    }
    if let Some(s) = &raw.statement {
        // The original statement describes the original table: quoted as such.
        let quoted: Vec<String> = s
            .trim_end()
            .lines()
            .map(|l| {
                if l.is_empty() {
                    ">".to_string()
                } else {
                    format!("> {l}")
                }
            })
            .collect();
        statement = format!(
            "{statement}\n\nThe statement of the original file, about its {from} table:\n\n{}",
            quoted.join("\n")
        );
    }
    // A title that already names a convention (a file converted before) has it replaced.
    let bare = ["standard", "modified"]
        .iter()
        .find_map(|w| raw.title.strip_suffix(&format!(" ({w} DH)")))
        .unwrap_or(&raw.title);
    let title = format!("{bare} ({} DH)", word(to));
    let out = write_toml(
        &title,
        raw.kind.get_ref(),
        &statement,
        r.name.as_deref(),
        to,
        base.as_ref(),
        tool.as_ref(),
        &links,
        raw.gravity.as_ref().and_then(|g| g.vector.as_deref()),
    );
    // The tables that do not depend on the convention (an ik-spatial file's target), as they
    // are.
    let mut out = out;
    let keeps = problem.convert_keeps();
    if !keeps.is_empty() {
        let whole: toml::Table =
            toml::from_str(text).map_err(|e| Diagnostic::file(file, e.to_string()))?;
        let mut kept = toml::Table::new();
        for k in keeps {
            if let Some(v) = whole.get(*k) {
                kept.insert((*k).to_string(), v.clone());
            }
        }
        if !kept.is_empty() {
            let t = toml::to_string(&kept).map_err(|e| Diagnostic::file(file, e.to_string()))?;
            out.push('\n');
            out.push_str(&t);
        }
    }
    // The proof: the converted file loads and gives the same end effector (and what its kind
    // keeps).
    let back = match crate::kinds::parse(&name, &out) {
        Ok(back) => back,
        Err(d) => {
            // The converted table alone (a file of the table-only kind): when it loads and gives the same
            // end effector, the conversion is right and the file's kind refuses the converted
            // table (an ik-spatial arm outside the methods in that convention): bad input.
            let alone = write_toml(
                &title,
                crate::kinds::TABLE_ALONE,
                &statement,
                r.name.as_deref(),
                to,
                base.as_ref(),
                tool.as_ref(),
                &links,
                None,
            );
            let proven = crate::kinds::parse(&name, &alone)
                .ok()
                .is_some_and(|t| same(file, &problem, &t).is_ok());
            if !proven {
                return Err(ConvertError::Disproved {
                    file: file.to_string(),
                    what: "problem: it does not load",
                    detail: d.to_string(),
                });
            }
            let kind = raw.kind.get_ref();
            let mut e = src
                .error(
                    robot.span(),
                    format!(
                        "the table converts to the {} convention (its end effector proven the same), but a file of kind `{kind}` with that table is refused",
                        word(to)
                    ),
                )
                .note("refused", d.message.clone())
                .field("robot")
                .expected(format!(
                    "a table that `{kind}` also takes in the {} convention",
                    word(to)
                ))
                .hint(format!(
                    "keep the {} table, or convert the [robot] table alone in a {} file",
                    word(chain.convention),
                    crate::kinds::TABLE_ALONE
                ));
            if let Some(f) = d.field.as_ref().filter(|f| f.as_str() != "robot") {
                e = e.note("converted", format!("{f} of the converted table"));
            }
            return Err(e.into());
        }
    };
    same(file, &problem, &back)?;
    Ok(Converted {
        text: out,
        to,
        absorbed: absorbed.map(|(text, _)| text),
    })
}

/// Reads a problem file and converts it ([`convert`]).
pub fn convert_file(path: &std::path::Path, to: Convention) -> Result<Converted, ConvertError> {
    let text = crate::problem::read_problem(path)?;
    convert(&path.display().to_string(), &text, to)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO_R: &str = r#"title = "2R"
kind = "dh-forward"
[robot]
[[robot.links]]
joint = "revolute"
a = "L1"
alpha = "0"
d = "0"
theta = "theta1"
[[robot.links]]
joint = "revolute"
a = "L2"
alpha = "90deg"
d = "0"
theta = "theta2"
"#;

    #[test]
    fn standard_to_modified_moves_the_last_link_into_the_tool() {
        let c = convert("2r.toml", TWO_R, Convention::Modified).unwrap();
        assert_eq!(c.absorbed.as_deref(), Some("Tx(L2)·Rx(90deg)"));
        assert!(
            c.text.contains(
                "[robot.tool]\nxyz = [\"L2\", \"0\", \"0\"]\nrpy = [\"90deg\", \"0\", \"0\"]\n"
            ),
            "{}",
            c.text
        );
        // Back to standard: the base absorbs nothing (link 1 of the modified table has a = α = 0).
        let back = convert("2r-m.toml", &c.text, Convention::Standard).unwrap();
        assert_eq!(back.absorbed, None);
        let p0 = crate::kinds::parse("a", TWO_R).unwrap();
        let p2 = crate::kinds::parse("b", &back.text).unwrap();
        assert_eq!(
            end_effector(&p0).unwrap().unwrap(),
            end_effector(&p2).unwrap().unwrap()
        );
    }

    #[test]
    fn a_given_tool_is_composed_after_the_leftover() {
        // With a roll-only tool the form stays xyz/rpy; with a yaw it becomes a matrix.
        for (rpy, matrix) in [
            ("[\"10deg\", \"0\", \"0\"]", false),
            ("[\"0\", \"0\", \"30deg\"]", true),
        ] {
            let tool =
                format!("[robot]\n[robot.tool]\nxyz = [\"0.1\", \"0.2\", \"d6\"]\nrpy = {rpy}\n");
            let text = TWO_R.replacen("[robot]\n", &tool, 1);
            let c = convert("t.toml", &text, Convention::Modified).unwrap();
            assert_eq!(c.text.contains("matrix = ["), matrix, "{}", c.text);
            let back = convert("t-m.toml", &c.text, Convention::Standard).unwrap();
            let p0 = crate::kinds::parse("a", &text).unwrap();
            let p2 = crate::kinds::parse("b", &back.text).unwrap();
            assert_eq!(
                end_effector(&p0).unwrap().unwrap(),
                end_effector(&p2).unwrap().unwrap()
            );
        }
    }

    #[test]
    fn a_given_base_keeps_its_form() {
        let text = TWO_R
            .replacen("[robot]\n", "[robot]\nconvention = \"modified\"\n[robot.base]\nxyz = [\"0\", \"0\", \"0.333\"]\nrpy = [\"0\", \"0\", \"90deg\"]\n", 1)
            .replacen("a = \"L1\"\nalpha = \"0\"", "a = \"a0\"\nalpha = \"-90deg\"", 1);
        let c = convert("b.toml", &text, Convention::Standard).unwrap();
        assert_eq!(c.absorbed.as_deref(), Some("Rx(-90deg)·Tx(a0)"));
        // B·Rx(α0)·Tx(a0): the translation gains a0 along the base's x axis (y of the world).
        assert!(
            c.text.contains("[robot.base]\nxyz = [\"0\", \"a0\", \"0.333\"]\nrpy = [\"-90deg\", \"0\", \"90deg\"]\n"),
            "{}",
            c.text
        );
    }

    #[test]
    fn a_long_planar_chain_is_proven_in_its_angle_basis() {
        // In the joint angles the product of 60 planar links would hold 2^59 terms; in the
        // chain's angle basis, which both conventions share, it is small.
        let mut text = String::from("title = \"t\"\nkind = \"dh-forward\"\n[robot]\n");
        for i in 1..=60 {
            text.push_str(&format!(
                "[[robot.links]]\njoint = \"revolute\"\na = \"L{i}\"\nalpha = \"0\"\nd = \"0\"\ntheta = \"t{i}\"\n"
            ));
        }
        let c = convert("long.toml", &text, Convention::Modified).unwrap();
        assert_eq!(c.absorbed.as_deref(), Some("Tx(L60)"));
        let back = convert("long-m.toml", &c.text, Convention::Standard).unwrap();
        assert_eq!(back.absorbed, None);
    }
}
