//! The catalog of messages: every sentence a page says, by key, in `templates/words/<lang>.toml`,
//! with `{$name}` placeholders filled from the step's values at rendering. A message may depend
//! on a count (`by = "n"`), with one form for each plural category of the language.
//!
//! The keys ([`Msg`]) are generated from the English catalog by the build script, which also
//! checks that every language has every key: a missing key is a build error.
//!
//! An own small catalog rather than Fluent: the messages are mostly LaTeX, full of braces
//! (`{}^{1}T_{2}`, the notes' frame numbers `{1}`), which Fluent's syntax would make us escape
//! one by one, and Fluent wraps values in Unicode isolation marks that do not belong in
//! LaTeX. The plural categories come from the CLDR rules of `intl_pluralrules`.

use std::sync::OnceLock;

use intl_pluralrules::{PluralCategory, PluralRuleType, PluralRules};
use unic_langid::LanguageIdentifier;

include!(concat!(env!("OUT_DIR"), "/msg.rs"));

/// A language of the catalog.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Lang {
    /// English.
    #[default]
    En,
}

impl Lang {
    /// Every language, in the order of the catalog's files (`LANGS`).
    pub const ALL: &'static [Lang] = &[Lang::En];

    /// The language's code: the catalog's file name and the HTML `lang`.
    pub fn code(self) -> &'static str {
        match self {
            Lang::En => "en",
        }
    }

    /// The language of a code, if there is a catalog for it.
    pub fn from_code(code: &str) -> Option<Lang> {
        Lang::ALL.iter().copied().find(|l| l.code() == code)
    }
}

// Every catalog file has its language, and every language its file.
const _: () = assert!(Lang::ALL.len() == LANGS.len());

/// One entry of a catalog: a sentence, or sentences by the plural category of a count. The
/// build script writes every catalog as a table of these (checked, in `Msg::ALL`'s order).
#[derive(Debug)]
enum Entry {
    Plain(&'static str),
    Plural {
        by: &'static str,
        zero: Option<&'static str>,
        one: Option<&'static str>,
        two: Option<&'static str>,
        few: Option<&'static str>,
        many: Option<&'static str>,
        other: &'static str,
    },
}

impl Entry {
    fn form(&self, lang: Lang, count: impl Fn(&str) -> Option<u64>) -> &'static str {
        match self {
            Entry::Plain(s) => s,
            Entry::Plural {
                by,
                zero,
                one,
                two,
                few,
                many,
                other,
            } => {
                let form = match count(by).map(|n| plural(lang, n)) {
                    Some(PluralCategory::ZERO) => zero,
                    Some(PluralCategory::ONE) => one,
                    Some(PluralCategory::TWO) => two,
                    Some(PluralCategory::FEW) => few,
                    Some(PluralCategory::MANY) => many,
                    _ => &None,
                };
                form.unwrap_or(other)
            }
        }
    }
}

/// The plural category of `n` in a language (CLDR cardinal rules).
fn plural(lang: Lang, n: u64) -> PluralCategory {
    static EN: OnceLock<Option<PluralRules>> = OnceLock::new();
    let rules = match lang {
        Lang::En => EN.get_or_init(|| {
            let id: LanguageIdentifier = "en".parse().ok()?;
            PluralRules::create(id, PluralRuleType::CARDINAL).ok()
        }),
    };
    rules
        .as_ref()
        .and_then(|r| r.select(n).ok())
        .unwrap_or(PluralCategory::OTHER)
}

/// A message with its values.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Words {
    pub(crate) msg: Msg,
    pub(crate) args: Vec<(&'static str, String)>,
    /// Values that are words themselves, said in the same language.
    pub(crate) nested: Vec<(&'static str, Words)>,
}

impl Words {
    /// The message, with no values yet.
    pub fn new(msg: Msg) -> Words {
        Words {
            msg,
            args: Vec::new(),
            nested: Vec::new(),
        }
    }

    /// The message with the value of the placeholder `{$name}`.
    pub fn with(mut self, name: &'static str, value: impl Into<String>) -> Words {
        self.args.push((name, value.into()));
        self
    }

    /// A value that is itself a message (a joint type, a convention's name).
    pub fn with_words(mut self, name: &'static str, value: Words) -> Words {
        self.nested.push((name, value));
        self
    }

    /// A number of things said with their noun: a `count-*` message (`1 page`, `2 pages`),
    /// whose count is `n`.
    pub fn counted(msg: Msg, n: usize) -> Words {
        Words::new(msg).count("n", n)
    }

    /// A count: a value that also chooses the form of a message that depends on it.
    pub fn count(self, name: &'static str, n: usize) -> Words {
        self.with(name, n.to_string())
    }

    /// The sentence in a language, placeholders filled.
    pub fn say(&self, lang: Lang) -> String {
        let count = |name: &str| {
            self.args
                .iter()
                .find(|(k, _)| *k == name)
                .and_then(|(_, v)| v.parse::<u64>().ok())
        };
        let template = catalog(lang)[self.msg as usize].form(lang, count);
        let mut out = String::with_capacity(template.len());
        let mut rest = template;
        while let Some(i) = rest.find("{$") {
            out.push_str(&rest[..i]);
            let after = &rest[i + 2..];
            let Some(end) = after.find('}') else {
                out.push_str(&rest[i..]);
                rest = "";
                break;
            };
            let name = &after[..end];
            if let Some((_, v)) = self.args.iter().find(|(k, _)| *k == name) {
                out.push_str(v);
            } else if let Some((_, w)) = self.nested.iter().find(|(k, _)| *k == name) {
                out.push_str(&w.say(lang));
            } else {
                // A placeholder without a value is kept, so a test finds it on the page.
                out.push_str(&rest[i..i + 2 + end + 1]);
            }
            rest = &after[end + 1..];
        }
        out.push_str(rest);
        out
    }

    /// The names of the placeholders of this message's sentence that have no value.
    #[cfg(test)]
    pub(crate) fn unfilled(&self, lang: Lang) -> Vec<String> {
        let said = self.say(lang);
        let mut names = Vec::new();
        let mut rest = said.as_str();
        while let Some(i) = rest.find("{$") {
            rest = &rest[i + 2..];
            if let Some(end) = rest.find('}') {
                names.push(rest[..end].to_string());
            }
        }
        names
    }
}

/// A language's catalog, an entry for each key at the key's place in `Msg::ALL`.
fn catalog(lang: Lang) -> &'static [Entry; Msg::ALL.len()] {
    match lang {
        Lang::En => &CATALOG_EN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_is_in_every_catalog() {
        // The build script writes each catalog in the keys' order: an entry is where its
        // key is, and says that key's sentence (the English catalog, read here as a file).
        let en: toml::Table =
            toml::from_str(include_str!("../../templates/words/en.toml")).unwrap();
        assert_eq!(en.len(), Msg::ALL.len());
        for (i, m) in Msg::ALL.iter().enumerate() {
            assert_eq!(*m as usize, i, "{m:?}");
            let said = match (&en[m.key()], &catalog(Lang::En)[i]) {
                (toml::Value::String(s), Entry::Plain(e)) => s.trim_end() == *e,
                (toml::Value::Table(t), Entry::Plural { by, other, .. }) => {
                    t["by"].as_str() == Some(*by) && t["other"].as_str() == Some(*other)
                }
                _ => false,
            };
            assert!(said, "{m:?} is not the catalog's `{}`", m.key());
        }
    }

    #[test]
    fn placeholders_fill() {
        let w = Words::new(Msg::PartialProduct).with("i", "2");
        assert_eq!(w.say(Lang::En), "After link 2:");
        // A value is never looked for in the text's own braces.
        let w = Words::new(Msg::FrPointTo1)
            .with("p", "P")
            .with("given", "g");
        let said = w.say(Lang::En);
        assert!(said.contains("{}^{1}P"), "{said}");
        assert!(w.unfilled(Lang::En).is_empty(), "{said}");
        // A placeholder without a value is kept and named.
        assert_eq!(Words::new(Msg::PartialProduct).unfilled(Lang::En), ["i"]);
    }

    #[test]
    fn every_language_has_a_catalog_file() {
        assert_eq!(Lang::ALL.len(), LANGS.len());
        for (l, code) in Lang::ALL.iter().zip(LANGS) {
            assert_eq!(l.code(), *code);
            assert_eq!(Lang::from_code(code), Some(*l));
        }
    }
}
