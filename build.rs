//! Generates the message keys (`Msg`) from the English catalog, `templates/words/en.toml`, and
//! checks every catalog: the same keys in every language, well-formed placeholders (`{$name}`)
//! and plural tables (`by` and at least an `other` form). A key used in the code that is not
//! in the catalog, or a catalog that lacks a key, fails the build.

use std::collections::BTreeSet;
use std::fmt::Write;
use std::path::Path;

const WORDS: &str = "templates/words";
const FORMS: &[&str] = &["zero", "one", "two", "few", "many", "other"];

fn main() {
    println!("cargo::rerun-if-changed={WORDS}");
    let en_entries = keys_of("en");
    let en: Vec<String> = en_entries.iter().map(|(k, _, _)| k.clone()).collect();
    let mut langs: Vec<String> = std::fs::read_dir(WORDS)
        .expect("templates/words is there")
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            name.strip_suffix(".toml").map(str::to_string)
        })
        .collect();
    langs.sort();
    // Each language's entries in the order of `Msg::ALL` (the English keys).
    let mut tables = Vec::new();
    for lang in &langs {
        println!("cargo::rerun-if-changed={WORDS}/{lang}.toml");
        let entries = keys_of(lang);
        let keys: Vec<String> = entries.iter().map(|(k, _, _)| k.clone()).collect();
        let names = |k: &[String]| k.iter().cloned().collect::<BTreeSet<_>>();
        let (a, b) = (names(&en), names(&keys));
        let missing: Vec<_> = a.difference(&b).collect();
        let extra: Vec<_> = b.difference(&a).collect();
        if !missing.is_empty() || !extra.is_empty() {
            panic!(
                "the catalog {lang}.toml lacks {missing:?} and has keys not in en.toml: {extra:?}"
            );
        }
        let by_key: std::collections::BTreeMap<&str, &str> = entries
            .iter()
            .map(|(k, _, e)| (k.as_str(), e.as_str()))
            .collect();
        let ordered: Vec<String> = en.iter().map(|k| by_key[k.as_str()].to_string()).collect();
        tables.push((lang.clone(), ordered));
    }
    let mut out = String::new();
    out.push_str("/// A message key: one entry of the catalog (`templates/words/<lang>.toml`), generated\n/// from the English catalog at build time.\n");
    out.push_str(
        "#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]\npub enum Msg {\n",
    );
    for (k, text, _) in &en_entries {
        writeln!(out, "    /// `{k}`: {}", doc_text(text)).unwrap();
        writeln!(out, "    {},", camel(k)).unwrap();
    }
    out.push_str("}\n\nimpl Msg {\n    /// Every key, in the catalog's order.\n    pub const ALL: &'static [Msg] = &[\n");
    for k in &en {
        writeln!(out, "        Msg::{},", camel(k)).unwrap();
    }
    out.push_str("    ];\n\n    /// The key as the catalog writes it.\n    pub fn key(self) -> &'static str {\n        match self {\n");
    for k in &en {
        writeln!(out, "            Msg::{} => {k:?},", camel(k)).unwrap();
    }
    out.push_str("        }\n    }\n}\n\n/// The languages of the catalog, by file name.\npub(crate) const LANGS: &[&str] = &[");
    for l in &langs {
        write!(out, "{l:?}, ").unwrap();
    }
    out.push_str("];\n");
    // The catalogs themselves, parsed here once instead of at every start of the program.
    for (lang, entries) in &tables {
        writeln!(
            out,
            "\n/// The catalog `{lang}.toml`, an entry for each key in the order of `Msg::ALL`.\nstatic CATALOG_{}: [Entry; {}] = [",
            lang.to_uppercase(),
            entries.len()
        )
        .unwrap();
        for e in entries {
            writeln!(out, "    {e},").unwrap();
        }
        out.push_str("];\n");
    }
    let dest = Path::new(&std::env::var("OUT_DIR").expect("cargo sets OUT_DIR")).join("msg.rs");
    std::fs::write(dest, out).expect("OUT_DIR is writable");
}

/// The keys of a catalog, in order, after checking each entry, each with its text (the
/// `other` form of a plural table) and the entry as a Rust expression of `words::Entry`.
fn keys_of(lang: &str) -> Vec<(String, String, String)> {
    let path = format!("{WORDS}/{lang}.toml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let table: toml::Table = toml::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut keys = Vec::new();
    for (key, value) in &table {
        let at = format!("{path}: `{key}`");
        let (text, entry) = match value {
            toml::Value::String(s) => {
                placeholders(s, &at);
                // A sentence keeps no trailing white space (a multi-line string's last newline).
                (s.clone(), format!("Entry::Plain({:?})", s.trim_end()))
            }
            toml::Value::Table(t) => {
                if t.get("by").and_then(toml::Value::as_str).is_none() {
                    panic!("{at}: a plural table needs `by`, the name of its count");
                }
                if !t.contains_key("other") {
                    panic!("{at}: a plural table needs an `other` form");
                }
                for (form, s) in t {
                    if form == "by" {
                        continue;
                    }
                    if !FORMS.contains(&form.as_str()) {
                        panic!("{at}: `{form}` is not a plural form (one of {FORMS:?})");
                    }
                    let s = s
                        .as_str()
                        .unwrap_or_else(|| panic!("{at}.{form}: a string"));
                    placeholders(s, &at);
                }
                let form = |f: &str| match t.get(f).and_then(toml::Value::as_str) {
                    Some(s) => format!("Some({s:?})"),
                    None => "None".to_string(),
                };
                let entry = format!(
                    "Entry::Plural {{ by: {:?}, zero: {}, one: {}, two: {}, few: {}, many: {}, other: {:?} }}",
                    t["by"].as_str().unwrap_or_default(),
                    form("zero"),
                    form("one"),
                    form("two"),
                    form("few"),
                    form("many"),
                    t["other"].as_str().unwrap_or_default(),
                );
                (t["other"].as_str().unwrap_or_default().to_string(), entry)
            }
            _ => panic!("{at}: a string or a plural table"),
        };
        keys.push((key.clone(), text, entry));
    }
    keys
}

/// Every `{$` opens a placeholder `{$name}` with a name of lower-case letters, digits and `_`.
fn placeholders(s: &str, at: &str) {
    let mut rest = s;
    while let Some(i) = rest.find("{$") {
        rest = &rest[i + 2..];
        let end = rest
            .find('}')
            .unwrap_or_else(|| panic!("{at}: an unclosed placeholder"));
        let name = &rest[..end];
        let ok = !name.is_empty()
            && name
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
        if !ok {
            panic!("{at}: `{{${name}}}` is not a placeholder name");
        }
    }
}

/// What Markdown reads inside a line: escapes, code spans, emphasis, links, HTML, entities,
/// strikethrough.
const INLINE_MARKS: &str = "\\`*_[]<>&~";

/// A catalog text as one line of a doc comment that rustdoc reads as plain text: every run of
/// white space or control characters becomes one space, and each of [`INLINE_MARKS`] is escaped
/// with a backslash, so that the LaTeX and Markdown of the catalog stay literal.
fn doc_text(text: &str) -> String {
    let mut out = String::new();
    let mut space = false;
    for c in text.trim().chars() {
        if c.is_whitespace() || c.is_control() {
            space = true;
            continue;
        }
        if space {
            out.push(' ');
            space = false;
        }
        if INLINE_MARKS.contains(c) {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

fn camel(key: &str) -> String {
    key.split('-')
        .map(|w| {
            let mut c = w.chars();
            match c.next() {
                Some(f) => f.to_ascii_uppercase().to_string() + c.as_str(),
                None => String::new(),
            }
        })
        .collect()
}
