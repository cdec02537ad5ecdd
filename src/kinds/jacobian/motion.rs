//! The optional motion tables of a jacobian file, read strictly: the configuration `[at]`
//! (a number for each joint variable), the numbers of the lengths `[values]`, and what J is
//! used for: `[joint_rates]` (the tool's twist J q̇), `[twist]` (the joint rates that give it)
//! and `[wrench]` (the joint torques Jᵀ F). Each entry is a number or an expression in symbols.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Joint};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::{angle_field, value_field};

type Entries = Spanned<Vec<Spanned<String>>>;

/// `[joint_rates]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RatesIn {
    rates: Entries,
}

/// `[twist]`: the tool's linear velocity, and optionally its angular velocity.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct TwistIn {
    linear: Entries,
    angular: Option<Entries>,
}

/// `[wrench]`: the force at the tool, and optionally a moment, in the world frame.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct WrenchIn {
    force: Entries,
    moment: Option<Entries>,
}

/// The motion tables as read from the file.
#[derive(Default)]
pub(crate) struct MotionIn {
    pub(crate) at: Option<Spanned<BTreeMap<String, Spanned<String>>>>,
    pub(crate) values: Option<BTreeMap<String, Spanned<String>>>,
    pub(crate) joint_rates: Option<Spanned<RatesIn>>,
    pub(crate) twist: Option<Spanned<TwistIn>>,
    pub(crate) wrench: Option<Spanned<WrenchIn>>,
}

/// A twist asked for: six entries (v, then ω), where an angular velocity not given is zero.
#[derive(Clone, Debug)]
pub(crate) struct TwistGiven {
    pub(crate) entries: Vec<Expr>,
    /// Where each entry was written (the table's span for an entry not given).
    pub(crate) spans: Vec<std::ops::Range<usize>>,
    /// The span of the `[twist]` table.
    pub(crate) span: std::ops::Range<usize>,
}

/// The loaded motion tables.
#[derive(Clone, Debug, Default)]
pub(crate) struct Motion {
    /// The value of each revolute joint variable, a constant angle.
    pub(crate) angles: Vec<(Symbol, AngleForm)>,
    /// The numbers of the lengths and of the prismatic joint variables.
    pub(crate) numbers: Vec<(Symbol, Number)>,
    /// Whether `[at]` gave the configuration, and where.
    pub(crate) configured: bool,
    pub(crate) at_span: Option<std::ops::Range<usize>>,
    pub(crate) rates: Option<Vec<Expr>>,
    pub(crate) twist: Option<TwistGiven>,
    /// Force then moment, six entries.
    pub(crate) wrench: Option<Vec<Expr>>,
}

impl Motion {
    /// Whether the file asks for anything beyond the Jacobian.
    pub(crate) fn asks(&self) -> bool {
        self.rates.is_some() || self.twist.is_some() || self.wrench.is_some() || self.configured
    }

    /// The expression with the configuration and the lengths' numbers put in.
    pub(crate) fn put(&self, e: &Expr) -> Expr {
        match e {
            Expr::Num(_) => e.clone(),
            Expr::Param(s) => self
                .numbers
                .iter()
                .find(|(t, _)| t == s)
                .map_or_else(|| e.clone(), |(_, n)| Expr::Num(n.clone())),
            Expr::Cos(f) => Expr::cos(&self.put_angle(f)),
            Expr::Sin(f) => Expr::sin(&self.put_angle(f)),
            Expr::Pow(b, k) => Expr::Pow(Box::new(self.put(b)), *k),
            Expr::Mul(v) => Expr::mul(v.iter().map(|x| self.put(x)).collect()),
            Expr::Add(v) => Expr::add(v.iter().map(|x| self.put(x)).collect()),
        }
    }

    /// An angle with the joint values put in.
    pub(crate) fn put_angle(&self, f: &AngleForm) -> AngleForm {
        let mut out = f.constant_part();
        for (s, n) in f.terms() {
            let g = self
                .angles
                .iter()
                .find(|(t, _)| t == s)
                .map_or_else(|| AngleForm::symbol(s.clone()), |(_, g)| g.clone());
            out = out
                .add_scaled(&g, *n)
                .unwrap_or_else(|| AngleForm::symbol(s.clone()));
        }
        out
    }

    /// The value of a symbol in floating point, if the file gives one.
    pub(crate) fn float_of(&self, s: &Symbol) -> Option<f64> {
        if let Some((_, f)) = self.angles.iter().find(|(t, _)| t == s) {
            return Some(f.eval(&|_| f64::NAN));
        }
        self.numbers
            .iter()
            .find(|(t, _)| t == s)
            .map(|(_, n)| n.to_f64())
    }
}

fn entries(
    src: &Source,
    e: &Entries,
    want: usize,
    field: &str,
    what: &str,
) -> Result<(Vec<Expr>, Vec<std::ops::Range<usize>>), Diagnostic> {
    if e.get_ref().len() != want {
        return Err(src
            .error(
                e.span(),
                format!(
                    "{what} has {} {}, not {want}",
                    e.get_ref().len(),
                    if e.get_ref().len() == 1 { "entry" } else { "entries" }
                ),
            )
            .field(field)
            .expected(format!("{want} entries, numbers or expressions"))
            .hint(if field.ends_with("rates") {
                "one rate for each joint, in the order of the links".to_string()
            } else {
                "the x, y and z components in the world frame".to_string()
            }));
    }
    let mut out = Vec::new();
    let mut spans = Vec::new();
    for (k, v) in e.get_ref().iter().enumerate() {
        out.push(value_field(src, v, &format!("{field}[{k}]"))?);
        spans.push(v.span());
    }
    Ok((out, spans))
}

fn zeros() -> Vec<Expr> {
    vec![Expr::int(0); 3]
}

/// Reads the motion tables of a jacobian file for `chain`.
pub(crate) fn load(src: &Source, chain: &Chain, f: MotionIn) -> Result<Motion, Diagnostic> {
    let vars = chain.variables();
    let mut m = Motion::default();
    // The lengths' numbers.
    let (values, value_spans) = crate::kinds::common::values::read_values(src, &f.values)?;
    let (symbols, _) = crate::verify::chain_symbols(chain);
    for (s, span) in &value_spans {
        if vars.contains(s) {
            return Err(src
                .error(span.clone(), format!("`{s}` is a joint variable, not a length"))
                .field(format!("values.{s}"))
                .expected("numbers for the lengths of the table only")
                .hint(format!("give the joint's value under [at]: {s} = \"30deg\"")));
        }
    }
    let lengths: Vec<Symbol> = symbols.iter().filter(|s| !vars.contains(s)).cloned().collect();
    crate::kinds::common::values::refuse_unused(src, &value_spans, &lengths)?;
    m.numbers = values.0;
    // The configuration.
    if let Some(at) = &f.at {
        for (key, v) in at.get_ref() {
            let field = format!("at.{key}");
            let Some(k) = vars.iter().position(|s| s.name() == key) else {
                let names: Vec<String> = vars.iter().map(|v| format!("`{v}`")).collect();
                return Err(src
                    .error(v.span(), format!("`{key}` is not a joint variable of the robot"))
                    .field(field)
                    .expected(format!("a value for each joint variable: {}", names.join(", ")))
                    .hint("lengths take their numbers under [values]"));
            };
            let joint = chain
                .links
                .iter()
                .find(|l| l.variable.as_ref() == Some(&vars[k]))
                .map(|l| l.joint);
            if joint == Some(Joint::Prismatic) {
                let e = value_field(src, v, &field)?;
                let Expr::Num(n) = e else {
                    return Err(src
                        .error(v.span(), format!("the value of `{key}` is not a number"))
                        .field(field)
                        .expected("a number such as \"0.5\"")
                        .hint("a configuration gives every joint a number"));
                };
                m.numbers.push((vars[k].clone(), n));
            } else {
                let a = angle_field(src, v, &field)?;
                if !a.is_constant() {
                    return Err(src
                        .error(v.span(), format!("the value of `{key}` is not a number"))
                        .field(field)
                        .expected("an angle such as \"30deg\" or \"pi/6\"")
                        .hint("a configuration gives every joint a number; leave [at] out to work in symbols"));
                }
                m.angles.push((vars[k].clone(), a));
            }
        }
        if let Some(q) = vars.iter().find(|q| {
            !m.angles.iter().any(|(s, _)| s == *q) && !m.numbers.iter().any(|(s, _)| s == *q)
        }) {
            return Err(src
                .error(at.span(), format!("no value for the joint variable `{q}`"))
                .field("at")
                .expected("a value for every joint variable")
                .hint(format!("add `{q} = \"0deg\"` under [at]")));
        }
        m.configured = true;
        m.at_span = Some(at.span());
    }
    let n = vars.len();
    if let Some(r) = &f.joint_rates {
        let (e, _) = entries(src, &r.get_ref().rates, n, "joint_rates.rates", "the list of joint rates")?;
        m.rates = Some(e);
    }
    if let Some(t) = &f.twist {
        let (mut e, mut spans) = entries(src, &t.get_ref().linear, 3, "twist.linear", "the linear velocity")?;
        match &t.get_ref().angular {
            Some(a) => {
                let (w, s) = entries(src, a, 3, "twist.angular", "the angular velocity")?;
                e.extend(w);
                spans.extend(s);
            }
            None => {
                e.extend(zeros());
                spans.extend(vec![t.span(); 3]);
            }
        }
        m.twist = Some(TwistGiven {
            entries: e,
            spans,
            span: t.span(),
        });
    }
    if let Some(w) = &f.wrench {
        let (mut e, _) = entries(src, &w.get_ref().force, 3, "wrench.force", "the force")?;
        match &w.get_ref().moment {
            Some(a) => e.extend(entries(src, a, 3, "wrench.moment", "the moment")?.0),
            None => e.extend(zeros()),
        }
        m.wrench = Some(e);
    }
    Ok(m)
}
