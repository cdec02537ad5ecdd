//! The catalog of messages: every sentence a page says, by key, in `templates/words/<lang>.toml`,
//! with `{name}` placeholders filled from the step's values at rendering.

use std::collections::BTreeMap;
use std::sync::OnceLock;

use serde::Deserialize;

/// A language of the catalog.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lang {
    En,
}

/// A message key. Every key must be in every language's catalog (a test checks it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Msg {
    DhTable,
    DhTableIntro,
    DhStandardRule,
    DhModifiedRule,
    ColLink,
    ColJoint,
    ColVariable,
    LinkMatrices,
    LinkMatricesIntro,
    Product,
    ProductIntro,
    PartialProduct,
    ClosedForm,
    ClosedFormIntro,
    ClosedFormEntries,
    Legend,
    LegendIntro,
    Verification,
    VerifiedExact,
    VerifiedNumeric,
    JointRevolute,
    JointPrismatic,
    JointFixed,
    NoVariable,
}

impl Msg {
    pub const ALL: &'static [Msg] = &[
        Msg::DhTable,
        Msg::DhTableIntro,
        Msg::DhStandardRule,
        Msg::DhModifiedRule,
        Msg::ColLink,
        Msg::ColJoint,
        Msg::ColVariable,
        Msg::LinkMatrices,
        Msg::LinkMatricesIntro,
        Msg::Product,
        Msg::ProductIntro,
        Msg::PartialProduct,
        Msg::ClosedForm,
        Msg::ClosedFormIntro,
        Msg::ClosedFormEntries,
        Msg::Legend,
        Msg::LegendIntro,
        Msg::Verification,
        Msg::VerifiedExact,
        Msg::VerifiedNumeric,
        Msg::JointRevolute,
        Msg::JointPrismatic,
        Msg::JointFixed,
        Msg::NoVariable,
    ];
}

/// A message with its values.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Words {
    pub msg: Msg,
    pub args: Vec<(&'static str, String)>,
}

impl Words {
    pub fn new(msg: Msg) -> Words {
        Words {
            msg,
            args: Vec::new(),
        }
    }

    pub fn with(mut self, name: &'static str, value: impl Into<String>) -> Words {
        self.args.push((name, value.into()));
        self
    }

    /// The sentence in a language, placeholders filled.
    pub fn say(&self, lang: Lang) -> String {
        let template = catalog(lang)
            .get(&self.msg)
            .map(String::as_str)
            .unwrap_or("");
        let mut out = template.to_string();
        for (name, value) in &self.args {
            out = out.replace(&format!("{{{name}}}"), value);
        }
        out
    }
}

fn parse_catalog(text: &str) -> BTreeMap<Msg, String> {
    let raw: BTreeMap<Msg, String> = toml::from_str(text).expect("the built-in catalog parses");
    raw.into_iter()
        .map(|(k, v)| (k, v.trim_end().to_string()))
        .collect()
}

fn catalog(lang: Lang) -> &'static BTreeMap<Msg, String> {
    static EN: OnceLock<BTreeMap<Msg, String>> = OnceLock::new();
    match lang {
        Lang::En => EN.get_or_init(|| parse_catalog(include_str!("../../templates/words/en.toml"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_is_in_every_catalog() {
        for lang in [Lang::En] {
            let c = catalog(lang);
            for m in Msg::ALL {
                assert!(c.contains_key(m), "{m:?} missing in {lang:?}");
            }
            assert_eq!(c.len(), Msg::ALL.len(), "a catalog key is not in Msg::ALL");
        }
    }

    #[test]
    fn placeholders_fill() {
        let w = Words::new(Msg::PartialProduct).with("i", "2");
        assert!(w.say(Lang::En).contains('2'));
    }
}
