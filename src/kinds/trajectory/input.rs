//! The strict input of a trajectory file and its checks, located in the file.

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinematics::trajectory::Profile;
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::value_field;

/// The most via points a file may give.
pub(crate) const MAX_VIA: usize = 20;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    profile: Spanned<String>,
    joint: Option<Spanned<String>>,
    q0: Spanned<String>,
    qf: Spanned<String>,
    tf: Spanned<String>,
    v0: Option<Spanned<String>>,
    vf: Option<Spanned<String>>,
    a0: Option<Spanned<String>>,
    af: Option<Spanned<String>>,
    cruise: Option<Spanned<String>>,
    via: Option<Spanned<Vec<ViaRow>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ViaRow {
    t: Spanned<String>,
    q: Spanned<String>,
    v: Option<Spanned<String>>,
}

/// A given value: as written (for the page) and exact.
#[derive(Clone, Debug)]
pub(crate) struct Given {
    pub(crate) expr: Expr,
    pub(crate) poly: Poly,
}

/// A via point: its time, position and velocity (none: Craig's rule, numbers only).
#[derive(Clone, Debug)]
pub(crate) struct Via {
    pub(crate) t: Given,
    pub(crate) q: Given,
    pub(crate) v: Option<Given>,
}

/// A loaded trajectory problem.
#[derive(Clone, Debug)]
pub struct Trajectory {
    pub(crate) profile: Profile,
    /// The joint's name (`theta1`), or `q`.
    pub(crate) joint: Symbol,
    pub(crate) q0: Given,
    pub(crate) qf: Given,
    pub(crate) tf: Given,
    pub(crate) v0: Given,
    pub(crate) vf: Given,
    pub(crate) a0: Given,
    pub(crate) af: Given,
    pub(crate) cruise: Option<Given>,
    pub(crate) via: Vec<Via>,
}

const PROFILES: &[&str] = &["cubic", "quintic", "lspb"];

fn given(src: &Source, v: &Spanned<String>, field: &str) -> Result<Given, Diagnostic> {
    let expr = value_field(src, v, field)?;
    if expr.symbols().iter().any(|s| s.name() == "t") {
        return Err(src
            .error(v.span(), "`t` is the time of the trajectory, not a value")
            .field(field)
            .expected("numbers or symbols other than t (q0, tf, V)")
            .hint("name the value otherwise, such as T or t1"));
    }
    let poly = expr.expand().map_err(|e| {
        src.error(v.span(), format!("the value cannot be expanded exactly: {e}"))
            .field(field)
    })?;
    let mut trig = Vec::new();
    expr.angle_forms(&mut trig);
    if !trig.is_empty() {
        return Err(src
            .error(v.span(), "a trajectory's values take no sines or cosines")
            .field(field)
            .expected("a number or an expression in parameters, such as \"15\", \"pi/2\" or \"q0 + 1\"")
            .hint("give the value itself"));
    }
    Ok(Given { expr, poly })
}

fn zero() -> Given {
    Given {
        expr: Expr::int(0),
        poly: Poly::zero(),
    }
}

fn optional(src: &Source, v: &Option<Spanned<String>>, field: &str) -> Result<Given, Diagnostic> {
    match v {
        Some(v) => given(src, v, field),
        None => Ok(zero()),
    }
}

/// The value as a number, if it is one.
pub(crate) fn number(g: &Given) -> Option<Number> {
    g.poly.as_constant()
}

/// A duration: a positive number, or a product of a positive number and one symbol, so that
/// the boundary system has an exact inverse.
fn duration(src: &Source, v: &Spanned<String>, g: &Given, field: &str) -> Result<(), Diagnostic> {
    let ok = match number(g) {
        Some(n) => n.signum() == std::cmp::Ordering::Greater,
        None => {
            g.poly.len() == 1
                && g.poly.terms().all(|(m, c)| {
                    m.0.len() == 1 && m.0[0].1 == 1 && c.signum() == std::cmp::Ordering::Greater
                })
        }
    };
    if ok {
        return Ok(());
    }
    Err(src
        .error(v.span(), "a duration must be a positive number or a positive multiple of one symbol")
        .field(field)
        .expected("\"3\", \"2.5\", \"tf\" or \"2*T\"")
        .hint("a sum such as \"T1 + T2\" has no exact inverse in the boundary system; give the duration its own symbol"))
}

pub(crate) fn load(f: Input, src: &Source) -> Result<Trajectory, Diagnostic> {
    let profile = match f.profile.get_ref().as_str() {
        "cubic" => Profile::Cubic,
        "quintic" => Profile::Quintic,
        "lspb" => Profile::Lspb,
        other => {
            return Err(src
                .error(f.profile.span(), format!("unknown profile `{other}`"))
                .field("profile")
                .expected(format!("one of {}", PROFILES.join(", ")))
                .maybe_hint(
                    crate::problem::nearest(other, PROFILES).map(|n| format!("did you mean `{n}`?")),
                ));
        }
    };
    let joint = match &f.joint {
        Some(j) if Symbol::is_identifier(j.get_ref()) && j.get_ref() != "t" => {
            Symbol::new(j.get_ref())
        }
        Some(j) => {
            return Err(src
                .error(j.span(), "the joint's name must be a name such as theta1 or q2, not t")
                .field("joint")
                .expected("a name: letters, digits and underscores, such as \"theta1\""));
        }
        None => Symbol::new("q"),
    };
    let q0 = given(src, &f.q0, "q0")?;
    let qf = given(src, &f.qf, "qf")?;
    let tf = given(src, &f.tf, "tf")?;
    duration(src, &f.tf, &tf, "tf")?;
    // Keys that belong to another profile are refused where they stand.
    let refuse = |v: &Option<Spanned<String>>, key: &str, why: &str| -> Result<(), Diagnostic> {
        match v {
            Some(v) => Err(src
                .error(v.span(), format!("`{key}` is not a condition of this profile: {why}"))
                .field(key)
                .hint("remove the line, or choose the profile that takes it")),
            None => Ok(()),
        }
    };
    if profile != Profile::Quintic {
        refuse(&f.a0, "a0", "only a quintic meets accelerations at its ends")?;
        refuse(&f.af, "af", "only a quintic meets accelerations at its ends")?;
    }
    if profile != Profile::Lspb {
        refuse(&f.cruise, "cruise", "only an LSPB has a cruise velocity")?;
    }
    let mut via = Vec::new();
    if let Some(rows) = &f.via {
        if profile != Profile::Cubic {
            return Err(src
                .error(rows.span(), "via points are joined by cubic segments")
                .field("via")
                .expected("profile = \"cubic\" with [[via]] points")
                .hint("write profile = \"cubic\", or remove the via points"));
        }
        if rows.get_ref().len() > MAX_VIA {
            return Err(src
                .error(rows.span(), format!("{} via points, over the limit of {MAX_VIA}", rows.get_ref().len()))
                .field("via"));
        }
        let mut before = Given {
            expr: Expr::int(0),
            poly: Poly::zero(),
        };
        for (i, r) in rows.get_ref().iter().enumerate() {
            let field = |k: &str| format!("via[{}].{k}", i + 1);
            let t = given(src, &r.t, &field("t"))?;
            let q = given(src, &r.q, &field("q"))?;
            let v = match &r.v {
                Some(v) => Some(given(src, v, &field("v"))?),
                None => None,
            };
            // Times are numbers, increasing, inside (0, tf).
            let (Some(tn), Some(bn)) = (number(&t), number(&before)) else {
                return Err(src
                    .error(r.t.span(), "a via point's time must be a number")
                    .field(field("t"))
                    .expected("a number between 0 and tf, after the via point before"));
            };
            let after_before = (&tn - &bn).signum() == std::cmp::Ordering::Greater;
            let before_end = number(&tf)
                .map(|e| (&e - &tn).signum() == std::cmp::Ordering::Greater)
                .unwrap_or(false);
            if !after_before || !before_end {
                return Err(src
                    .error(r.t.span(), "via points' times must increase strictly inside (0, tf)")
                    .field(field("t"))
                    .expected("0 < t₁ < t₂ < … < tf, with tf a number")
                    .hint("order the via points by time"));
            }
            before = t.clone();
            via.push(Via { t, q, v });
        }
    }
    let v0 = optional(src, &f.v0, "v0")?;
    let vf = optional(src, &f.vf, "vf")?;
    let a0 = optional(src, &f.a0, "a0")?;
    let af = optional(src, &f.af, "af")?;
    let cruise = match (&f.cruise, profile) {
        (Some(c), _) => Some((c, given(src, c, "cruise")?)),
        (None, Profile::Lspb) => {
            return Err(src
                .error(0..0, "an LSPB needs its cruise velocity")
                .field("cruise")
                .expected("cruise = \"…\", the velocity of the linear segment"));
        }
        (None, _) => None,
    };
    if profile == Profile::Lspb {
        for (v, key) in [(&f.v0, "v0"), (&f.vf, "vf")] {
            refuse(v, key, "an LSPB starts and ends at rest")?;
        }
        let (span, c) = cruise.as_ref().expect("checked");
        let (Some(q0n), Some(qfn), Some(tfn), Some(vn)) =
            (number(&q0), number(&qf), number(&tf), number(c))
        else {
            return Err(src
                .error(span.span(), "an LSPB is derived from numbers: q0, qf, tf and cruise")
                .field("cruise")
                .expected("numbers, such as q0 = \"0\", qf = \"40\", tf = \"4\", cruise = \"15\"")
                .hint("its blend time divides by the cruise velocity and its condition compares magnitudes; use a cubic or a quintic for symbols"));
        };
        lspb_bounds(src, span, &q0n, &qfn, &tfn, &vn)?;
    }
    Ok(Trajectory {
        profile,
        joint,
        q0,
        qf,
        tf,
        v0,
        vf,
        a0,
        af,
        cruise: cruise.map(|(_, c)| c),
        via,
    })
}

/// |qf − q0|/tf < |V| ≤ 2|qf − q0|/tf, with V in the direction of the motion: else refused
/// with the bounds.
fn lspb_bounds(
    src: &Source,
    span: &Spanned<String>,
    q0: &Number,
    qf: &Number,
    tf: &Number,
    v: &Number,
) -> Result<(), Diagnostic> {
    use std::cmp::Ordering::*;
    let dq = qf - q0;
    let abs = |n: &Number| if n.signum() == Less { -n } else { n.clone() };
    let inv = tf.inverse().unwrap_or_else(Number::zero);
    let low = &abs(&dq) * &inv;
    let high = &low * &Number::from_int(2);
    let show = |n: &Number| crate::kinds::hand::approx(n.to_f64());
    let bounds = format!("{} < |cruise| ≤ {}", show(&low), show(&high));
    if dq.is_zero() {
        return Err(src
            .error(span.span(), "an LSPB from q0 to the same qf does not move")
            .field("cruise")
            .hint("give qf ≠ q0"));
    }
    if v.signum() != dq.signum() {
        return Err(src
            .error(span.span(), "the cruise velocity points away from qf")
            .field("cruise")
            .expected(format!("the sign of qf − q0, and {bounds}"))
            .hint("change its sign"));
    }
    let av = abs(v);
    if (&av - &low).signum() != Greater {
        return Err(src
            .error(span.span(), format!("the cruise velocity is too low: at {} the joint cannot cover |qf − q0| = {} in tf = {}", show(&av), show(&abs(&dq)), show(tf)))
            .field("cruise")
            .expected(bounds)
            .hint("raise the cruise velocity or give more time"));
    }
    if (&av - &high).signum() == Greater {
        return Err(src
            .error(span.span(), format!("the cruise velocity is too high: at {} the blends would overlap (t_b > tf/2)", show(&av)))
            .field("cruise")
            .expected(bounds)
            .hint("lower the cruise velocity, or use a cubic"));
    }
    Ok(())
}
