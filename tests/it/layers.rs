//! Layers: every import of the library goes down the layers, and no module imports one that
//! imports it back.
//!
//! Every `.rs` file under `src/` is one module (`src/a/b.rs` and `src/a/b/mod.rs` are `a::b`,
//! `src/lib.rs` is the crate root; `src/main.rs`, the modules it declares (`src/cmd/`) and
//! `src/bin/` are the binary, which sees the library only as `kinematex::`). A module depends on
//! another when its code names it: a `use` (groups `{a, b::c}` too, nested), or a path in code,
//! starting with `crate::`, `super::`, `self::`, a child module's name or a name brought in by a
//! `use`. A path stands for the longest prefix of it that is a module, so `crate::solve` is the
//! crate root. Comments, string and character literals and `#[cfg(test)]` items (unit tests may
//! use anything) are not read; `mod` declarations and `pub(in …)` visibilities are not
//! dependencies.
//!
//! Two rules are checked. The top-level modules stand in [`LAYERS`], lowest first: a module may
//! use modules of the layers below its own only, never one of its own layer or above, and the
//! crate root (which re-exports the public face) is above them all. Inside a top-level module
//! the files may use each other, but without cycles: the strongly connected components of the
//! graph (Tarjan) are listed with their edges and one place for each edge.
//!
//! And a file is one job: no source file has more than [`MAX_LINES`] lines before its
//! `#[cfg(test)]` module (the unit tests beside the code do not count).

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::Path;

use crate::common::root;

/// The top-level modules of the library, one layer a line, lowest first (ARCHITECTURE.md says
/// what each is and why it stands where it does). A module may use the layers below its own;
/// the modules of one layer are independent of each other.
const LAYERS: &[&[&str]] = &[
    &["algebra"],
    &["print", "kinematics"],
    &["verify"],
    &["problem", "solution"],
    &["output", "render", "kinds"],
    &["lesson", "grade", "codegen", "convert"],
    &["practice"],
    &["book"],
];

/// Cycles that still exist, each as the list of its modules. The test fails on a cycle not
/// listed here and on a listed cycle that is gone, so the list only shrinks.
const ALLOWED_CYCLES: &[&[&str]] = &[];

/// A module, as its path below the crate root (the root is the empty path).
type Module = Vec<String>;

/// One reference: the file and line where a module names another.
#[derive(Clone, Debug, PartialEq)]
struct Place {
    file: String,
    line: usize,
}

/// The dependency graph: for every module (every file), the modules it names and the first place
/// it names each.
#[derive(Debug, Default)]
struct Graph {
    edges: BTreeMap<Module, BTreeMap<Module, Place>>,
}

/// A module's name as printed: `crate` for the root, else `a::b`.
fn name(m: &[String]) -> String {
    if m.is_empty() {
        "crate".to_string()
    } else {
        m.join("::")
    }
}

// ---- Tokens -------------------------------------------------------------------------------

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    /// An identifier or keyword (`$crate` is read as `crate`, a raw `r#x` as `x`).
    Ident(String),
    /// Punctuation: `::`, `..`, or one character.
    Punct(String),
    /// A literal or lifetime: only breaks paths.
    Other,
}

#[derive(Clone, Debug)]
struct Token {
    tok: Tok,
    line: usize,
}

fn is_ident_start(c: char) -> bool {
    c == '_' || c.is_alphabetic()
}

fn is_ident_char(c: char) -> bool {
    c == '_' || c.is_alphanumeric()
}

/// The tokens of a Rust source, without comments (doc comments too) and with every literal one
/// `Tok::Other`.
fn tokens(src: &str) -> Vec<Token> {
    let s: Vec<char> = src.chars().collect();
    let at = |i: usize| s.get(i).copied().unwrap_or('\0');
    let mut out = Vec::new();
    let mut line = 1;
    let mut i = 0;
    // Skips a quoted literal whose opening quote is at `i`; returns the index after it.
    let skip_quoted = |mut i: usize, quote: char, line: &mut usize| {
        i += 1;
        while i < s.len() && s[i] != quote {
            if s[i] == '\\' {
                i += 1;
            }
            if at(i) == '\n' {
                *line += 1;
            }
            i += 1;
        }
        i + 1
    };
    while i < s.len() {
        let c = s[i];
        let start_line = line;
        if c == '\n' {
            line += 1;
            i += 1;
        } else if c.is_whitespace() {
            i += 1;
        } else if c == '/' && at(i + 1) == '/' {
            while i < s.len() && s[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            while i < s.len() {
                if s[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if s[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if s[i] == '\n' {
                        line += 1;
                    }
                    i += 1;
                }
            }
        } else if let Some(end) = raw_string_end(&s, i, &mut line) {
            out.push(Token {
                tok: Tok::Other,
                line: start_line,
            });
            i = end;
        } else if c == '"' || ((c == 'b' || c == 'c') && at(i + 1) == '"') {
            let q = if c == '"' { i } else { i + 1 };
            i = skip_quoted(q, '"', &mut line);
            out.push(Token {
                tok: Tok::Other,
                line: start_line,
            });
        } else if c == '\'' || (c == 'b' && at(i + 1) == '\'') {
            let q = if c == '\'' { i } else { i + 1 };
            if at(q + 1) == '\\' || at(q + 2) == '\'' {
                // A character literal: `'a'`, `'"'`, `'\n'`, `'\u{1F600}'`.
                i = skip_quoted(q, '\'', &mut line);
            } else {
                // A lifetime or label: `'a`, `'static`.
                i = q + 1;
                while i < s.len() && is_ident_char(s[i]) {
                    i += 1;
                }
            }
            out.push(Token {
                tok: Tok::Other,
                line: start_line,
            });
        } else if c.is_ascii_digit() {
            while i < s.len() && is_ident_char(s[i]) {
                i += 1;
            }
            out.push(Token {
                tok: Tok::Other,
                line: start_line,
            });
        } else if is_ident_start(c) || (c == '$' && is_ident_start(at(i + 1))) {
            if c == '$' {
                i += 1;
            }
            if s[i] == 'r' && at(i + 1) == '#' && is_ident_start(at(i + 2)) {
                i += 2;
            }
            let begin = i;
            while i < s.len() && is_ident_char(s[i]) {
                i += 1;
            }
            let word: String = s[begin..i].iter().collect();
            let word = if c == '$' && word != "crate" {
                format!("${word}")
            } else {
                word
            };
            out.push(Token {
                tok: Tok::Ident(word),
                line: start_line,
            });
        } else {
            let p = if c == ':' && at(i + 1) == ':' {
                i += 2;
                "::".to_string()
            } else if c == '.' && at(i + 1) == '.' {
                i += 2;
                while matches!(at(i), '.' | '=') {
                    i += 1;
                }
                "..".to_string()
            } else {
                i += 1;
                c.to_string()
            };
            out.push(Token {
                tok: Tok::Punct(p),
                line: start_line,
            });
        }
    }
    out
}

/// If a raw string (`r"…"`, `r#"…"#`, `br"…"`, `cr#"…"#`) starts at `i`, the index after it.
fn raw_string_end(s: &[char], i: usize, line: &mut usize) -> Option<usize> {
    let at = |i: usize| s.get(i).copied().unwrap_or('\0');
    let mut j = i;
    if (at(j) == 'b' || at(j) == 'c') && at(j + 1) == 'r' {
        j += 1;
    }
    if at(j) != 'r' || (i > 0 && is_ident_char(s[i - 1])) {
        return None;
    }
    j += 1;
    let mut hashes = 0;
    while at(j) == '#' {
        hashes += 1;
        j += 1;
    }
    if at(j) != '"' {
        return None;
    }
    j += 1;
    while j < s.len() {
        if s[j] == '"' && (1..=hashes).all(|k| at(j + k) == '#') {
            return Some(j + 1 + hashes);
        }
        if s[j] == '\n' {
            *line += 1;
        }
        j += 1;
    }
    Some(s.len())
}

fn is_punct(t: Option<&Token>, p: &str) -> bool {
    matches!(t, Some(Token { tok: Tok::Punct(q), .. }) if q == p)
}

fn ident(t: Option<&Token>) -> Option<&str> {
    match t {
        Some(Token {
            tok: Tok::Ident(w), ..
        }) => Some(w),
        _ => None,
    }
}

/// Whether `#[cfg(test)]` (or `#![cfg(test)]` when `inner`) starts at `i`; the index after it.
fn cfg_test_at(t: &[Token], i: usize) -> Option<(usize, bool)> {
    if !is_punct(t.get(i), "#") {
        return None;
    }
    let inner = is_punct(t.get(i + 1), "!");
    let j = i + 1 + usize::from(inner);
    let words = ["[", "cfg", "(", "test", ")", "]"];
    let matches = words.iter().enumerate().all(|(k, w)| match t.get(j + k) {
        Some(Token {
            tok: Tok::Punct(p) | Tok::Ident(p),
            ..
        }) => p == w,
        _ => false,
    });
    matches.then_some((j + words.len(), inner))
}

/// The tokens without `#[cfg(test)]` items, and the names of the test modules declared as files
/// (`#[cfg(test)] mod tests;`). A file under `#![cfg(test)]` has no tokens left.
fn without_tests(t: Vec<Token>) -> (Vec<Token>, Vec<String>) {
    let mut out = Vec::new();
    let mut test_files = Vec::new();
    let mut i = 0;
    while i < t.len() {
        let Some((mut j, inner)) = cfg_test_at(&t, i) else {
            out.push(t[i].clone());
            i += 1;
            continue;
        };
        if inner {
            return (Vec::new(), test_files);
        }
        let item_start = j;
        let mut depth = 0usize;
        while j < t.len() {
            match &t[j].tok {
                Tok::Punct(p) if matches!(p.as_str(), "(" | "[" | "{") => depth += 1,
                Tok::Punct(p) if matches!(p.as_str(), ")" | "]" | "}") => {
                    if depth == 0 {
                        break;
                    }
                    depth -= 1;
                    if depth == 0 && p == "}" {
                        j += 1;
                        break;
                    }
                }
                Tok::Punct(p) if p == ";" && depth == 0 => {
                    j += 1;
                    break;
                }
                _ => {}
            }
            j += 1;
        }
        let item = &t[item_start..j];
        if let Some(m) = item.iter().position(|k| ident(Some(k)) == Some("mod"))
            && is_punct(item.get(m + 2), ";")
            && let Some(n) = ident(item.get(m + 1))
        {
            test_files.push(n.to_string());
        }
        i = j;
    }
    (out, test_files)
}

// ---- Paths --------------------------------------------------------------------------------

/// One path a `use` brings in: its segments, the name it binds (none for a glob), its line.
#[derive(Debug)]
struct UsePath {
    segments: Vec<String>,
    binds: Option<String>,
    line: usize,
}

/// Reads the use tree at `t[*i]` below `prefix`, pushing every leaf path to `out`.
fn use_tree(t: &[Token], i: &mut usize, prefix: Vec<String>, out: &mut Vec<UsePath>) {
    let mut path = prefix;
    loop {
        let line = t.get(*i).map_or(0, |k| k.line);
        if is_punct(t.get(*i), "::") {
            // A leading `::`: an external crate.
            path.push("::".to_string());
            *i += 1;
        } else if is_punct(t.get(*i), "*") {
            *i += 1;
            out.push(UsePath {
                segments: path,
                binds: None,
                line,
            });
            return;
        } else if is_punct(t.get(*i), "{") {
            *i += 1;
            while *i < t.len() && !is_punct(t.get(*i), "}") {
                let before = *i;
                use_tree(t, i, path.clone(), out);
                // Past the comma, or past a token that is not a tree.
                if is_punct(t.get(*i), ",") || *i == before {
                    *i += 1;
                }
            }
            *i += 1;
            return;
        } else if let Some(w) = ident(t.get(*i)) {
            path.push(w.to_string());
            *i += 1;
            if is_punct(t.get(*i), "::") {
                *i += 1;
                continue;
            }
            if path.len() > 1 && path.last().is_some_and(|s| s == "self") {
                path.pop();
            }
            let mut binds = path.last().cloned();
            if ident(t.get(*i)) == Some("as") {
                binds = ident(t.get(*i + 1)).map(str::to_string);
                *i += 2;
            }
            out.push(UsePath {
                segments: path,
                binds,
                line,
            });
            return;
        } else {
            return;
        }
    }
}

/// What a module sees while its file is read: the modules of the crate, the names its `use`s
/// bind (for each module of the file, inline ones too).
struct Scope<'a> {
    modules: &'a BTreeSet<Module>,
    binds: HashMap<Module, HashMap<String, Module>>,
}

impl Scope<'_> {
    /// The absolute path a path in module `here` names, or `None` for another crate, a local
    /// name or a type parameter.
    fn resolve(&self, here: &[String], segments: &[String]) -> Option<Module> {
        let (first, rest) = segments.split_first()?;
        let mut base: Module = match first.as_str() {
            "crate" => Vec::new(),
            "self" => here.to_vec(),
            "super" => {
                let mut m = here.to_vec();
                m.pop();
                let mut rest = rest;
                while rest.first().is_some_and(|s| s == "super") {
                    m.pop();
                    rest = &rest[1..];
                }
                m.extend(rest.iter().cloned());
                return Some(m);
            }
            _ => {
                if let Some(b) = self.binds.get(here).and_then(|b| b.get(first)) {
                    b.clone()
                } else {
                    let mut child = here.to_vec();
                    child.push(first.clone());
                    if !self.modules.contains(&child) {
                        return None;
                    }
                    child
                }
            }
        };
        base.extend(rest.iter().cloned());
        Some(base)
    }
}

/// The longest prefix of `path` that is a module of `files`.
fn module_of(files: &BTreeSet<Module>, path: &[String]) -> Module {
    (0..=path.len())
        .rev()
        .map(|n| path[..n].to_vec())
        .find(|m| files.contains(m))
        .unwrap_or_default()
}

/// The modules `src/main.rs` declares (`mod cmd;`): files of the binary, not of the library.
fn binary_modules(files: &[(String, String)]) -> Vec<String> {
    let Some((_, main)) = files.iter().find(|f| f.0 == "src/main.rs") else {
        return Vec::new();
    };
    let (t, _) = without_tests(tokens(main));
    (0..t.len())
        .filter(|&i| ident(t.get(i)) == Some("mod") && is_punct(t.get(i + 2), ";"))
        .filter_map(|i| ident(t.get(i + 1)).map(str::to_string))
        .collect()
}

/// A file's module (`None` for the binary's files: `main.rs`, `bin/` and the modules of
/// `binary`).
fn module_path(rel: &str, binary: &[String]) -> Option<Module> {
    let rel = rel.strip_prefix("src/")?.strip_suffix(".rs")?;
    let mut parts: Vec<String> = rel.split('/').map(str::to_string).collect();
    if parts == ["main"] || parts[0] == "bin" || binary.contains(&parts[0]) {
        return None;
    }
    if parts == ["lib"] || parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    Some(parts)
}

/// What a file says, module by module: its inline modules, the leaves of its `use`s and the
/// paths (of two segments or more) in its code, each with the module it is written in.
#[derive(Default)]
struct Said {
    inline_modules: Vec<Module>,
    uses: Vec<(Module, UsePath)>,
    paths: Vec<(Module, Vec<String>, usize)>,
}

/// Reads a file's tokens, following inline `mod name { … }` blocks.
fn said(file_module: &Module, t: &[Token]) -> Said {
    let mut said = Said::default();
    // The modules open at this point, with the brace depth each was opened at.
    let mut open: Vec<(Module, usize)> = vec![(file_module.clone(), 0)];
    let mut depth = 0;
    let mut i = 0;
    while i < t.len() {
        let here = open.last().map(|o| o.0.clone()).unwrap_or_default();
        let before = |k: usize| t.get(i.wrapping_sub(k));
        match &t[i].tok {
            Tok::Punct(p) if p == "{" => depth += 1,
            Tok::Punct(p) if p == "}" => {
                if open.len() > 1 && open.last().is_some_and(|o| o.1 == depth) {
                    open.pop();
                }
                depth = depth.saturating_sub(1);
            }
            Tok::Ident(w) if w == "mod" && is_punct(t.get(i + 2), "{") => {
                if let Some(n) = ident(t.get(i + 1)) {
                    let mut inner = here;
                    inner.push(n.to_string());
                    said.inline_modules.push(inner.clone());
                    depth += 1;
                    open.push((inner, depth));
                    i += 3;
                    continue;
                }
            }
            Tok::Ident(w) if w == "use" => {
                let mut leaves = Vec::new();
                i += 1;
                use_tree(t, &mut i, Vec::new(), &mut leaves);
                said.uses
                    .extend(leaves.into_iter().map(|u| (here.clone(), u)));
                continue;
            }
            Tok::Ident(first) => {
                let mut segments = vec![first.clone()];
                let mut j = i + 1;
                while is_punct(t.get(j), "::") {
                    let Some(w) = ident(t.get(j + 1)) else { break };
                    segments.push(w.to_string());
                    j += 2;
                }
                // `pub(in crate::a)` is a visibility, not a dependency.
                let visibility =
                    first == "in" && is_punct(before(1), "(") && ident(before(2)) == Some("pub");
                // The middle of a path (`<T as X>::a::b`) or a field or method (`x.a::<T>`).
                let inside = is_punct(before(1), "::") || is_punct(before(1), ".");
                if visibility {
                    while j < t.len() && !is_punct(t.get(j), ")") {
                        j += 1;
                    }
                } else if !inside && segments.len() > 1 {
                    said.paths.push((here, segments, t[i].line));
                }
                i = j;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    said
}

/// The dependency graph of a set of files: (path from the crate's folder, text).
fn graph(files: &[(String, String)]) -> Graph {
    let mut read: Vec<(String, Module, Vec<Token>)> = Vec::new();
    let mut test_modules: Vec<Module> = Vec::new();
    let binary = binary_modules(files);
    for (rel, text) in files {
        let Some(m) = module_path(rel, &binary) else {
            continue;
        };
        let (toks, tests) = without_tests(tokens(text));
        test_modules.extend(tests.into_iter().map(|t| {
            let mut tm = m.clone();
            tm.push(t);
            tm
        }));
        read.push((rel.clone(), m, toks));
    }
    read.retain(|(_, m, _)| !test_modules.iter().any(|t| m.starts_with(t)));
    let file_modules: BTreeSet<Module> = read.iter().map(|(_, m, _)| m.clone()).collect();
    let saids: Vec<Said> = read.iter().map(|(_, m, t)| said(m, t)).collect();
    let mut modules = file_modules.clone();
    for s in &saids {
        modules.extend(s.inline_modules.iter().cloned());
    }
    let mut g = Graph::default();
    for ((rel, from, _), s) in read.iter().zip(saids) {
        let mut scope = Scope {
            modules: &modules,
            binds: HashMap::new(),
        };
        let mut named: Vec<(Module, usize)> = Vec::new();
        for (here, u) in s.uses {
            let Some(abs) = scope.resolve(&here, &u.segments) else {
                continue;
            };
            if let Some(b) = u.binds {
                scope.binds.entry(here).or_default().insert(b, abs.clone());
            }
            named.push((abs, u.line));
        }
        for (here, segments, line) in s.paths {
            if let Some(abs) = scope.resolve(&here, &segments) {
                named.push((abs, line));
            }
        }
        named.sort_by_key(|n| n.1);
        let edges = g.edges.entry(from.clone()).or_default();
        for (abs, line) in named {
            let to = module_of(&file_modules, &abs);
            if &to != from {
                edges.entry(to).or_insert(Place {
                    file: rel.clone(),
                    line,
                });
            }
        }
    }
    g
}

// ---- Cycles -------------------------------------------------------------------------------

/// The strongly connected components of more than one module (Tarjan), each sorted, in order.
fn cycles(g: &Graph) -> Vec<Vec<Module>> {
    struct Tarjan<'a> {
        g: &'a Graph,
        index: HashMap<&'a Module, usize>,
        low: HashMap<&'a Module, usize>,
        stack: Vec<&'a Module>,
        on_stack: BTreeSet<&'a Module>,
        found: Vec<Vec<Module>>,
    }
    impl<'a> Tarjan<'a> {
        fn visit(&mut self, v: &'a Module) {
            let n = self.index.len();
            self.index.insert(v, n);
            self.low.insert(v, n);
            self.stack.push(v);
            self.on_stack.insert(v);
            for w in self.g.edges.get(v).into_iter().flat_map(|e| e.keys()) {
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let lw = self.low[w];
                    let lv = self.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(lw);
                } else if self.on_stack.contains(w) {
                    let iw = self.index[w];
                    let lv = self.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(iw);
                }
            }
            if self.low[v] == self.index[v] {
                let mut component = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on_stack.remove(w);
                    component.push(w.clone());
                    if w == v {
                        break;
                    }
                }
                if component.len() > 1 {
                    component.sort();
                    self.found.push(component);
                }
            }
        }
    }
    let mut t = Tarjan {
        g,
        index: HashMap::new(),
        low: HashMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        found: Vec::new(),
    };
    for v in g.edges.keys() {
        if !t.index.contains_key(v) {
            t.visit(v);
        }
    }
    t.found.sort();
    t.found
}

/// A cycle as text: its modules, then each edge between them with one place it is written.
fn describe(g: &Graph, cycle: &[Module]) -> String {
    let names: Vec<String> = cycle.iter().map(|m| name(m)).collect();
    let mut text = format!("cycle: {}\n", names.join(", "));
    for from in cycle {
        for (to, place) in &g.edges[from] {
            if cycle.contains(to) {
                text += &format!(
                    "    {} -> {}  ({}:{})\n",
                    name(from),
                    name(to),
                    place.file,
                    place.line
                );
            }
        }
    }
    text
}

// ---- Layers -------------------------------------------------------------------------------

/// The layer of a top-level module (its index in `layers`), or `None` if it is in none; the
/// crate root is above every layer.
fn layer_of(layers: &[&[&str]], top: &str) -> Option<usize> {
    if top == "crate" {
        return Some(layers.len());
    }
    layers.iter().position(|l| l.contains(&top))
}

/// Every import that does not go down the layers, one line each: the two modules, the place,
/// and the layers they stand in; then every top-level module of the graph that no layer lists,
/// and every listed module that does not exist.
fn layer_violations(g: &Graph, layers: &[&[&str]]) -> Vec<String> {
    let top = |m: &Module| m.first().cloned().unwrap_or_else(|| "crate".to_string());
    let mut out = Vec::new();
    let mut tops: BTreeSet<String> = BTreeSet::new();
    for (from, tos) in &g.edges {
        tops.insert(top(from));
        for (to, place) in tos {
            let (a, b) = (top(from), top(to));
            if a == b {
                continue;
            }
            let (Some(la), Some(lb)) = (layer_of(layers, &a), layer_of(layers, &b)) else {
                continue;
            };
            if la > lb {
                continue;
            }
            let why = if la == lb {
                format!("`{a}` and `{b}` are both in layer {}", la + 1)
            } else {
                format!(
                    "`{a}` is in layer {}, `{b}` above it in layer {}",
                    la + 1,
                    lb + 1
                )
            };
            out.push(format!(
                "{} -> {}  ({}:{}): {why}",
                name(from),
                name(to),
                place.file,
                place.line
            ));
        }
    }
    for t in &tops {
        if layer_of(layers, t).is_none() {
            out.push(format!("`{t}` is in no layer: add it to LAYERS"));
        }
    }
    for l in layers.iter().flat_map(|l| l.iter()) {
        if !tops.contains(*l) {
            out.push(format!(
                "`{l}` is listed in LAYERS but is no module of src/"
            ));
        }
    }
    out
}

/// Every `.rs` file under `dir`, as (path from the crate's folder, text), sorted.
fn rust_files(crate_dir: &Path, dir: &Path, out: &mut Vec<(String, String)>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("a folder")
        .map(|e| e.expect("an entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(crate_dir, &p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            let rel = p.strip_prefix(crate_dir).expect("inside the crate");
            let rel: Vec<String> = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            let text = std::fs::read_to_string(&p).expect("a UTF-8 source");
            out.push((rel.join("/"), text));
        }
    }
}

#[test]
fn every_import_goes_down_the_layers() {
    let dir = root();
    let mut files = Vec::new();
    rust_files(&dir, &dir.join("src"), &mut files);
    let g = graph(&files);
    assert!(
        g.edges
            .keys()
            .any(|m| m.first().is_some_and(|t| t == "book")),
        "the library's files are read"
    );
    let found = layer_violations(&g, LAYERS);
    assert!(
        found.is_empty(),
        "imports that do not go down the layers (a module may use only the layers below its \
         own; see LAYERS and ARCHITECTURE.md):\n    {}",
        found.join("\n    ")
    );
}

#[test]
fn no_module_imports_one_that_imports_it_back() {
    let dir = root();
    let mut files = Vec::new();
    rust_files(&dir, &dir.join("src"), &mut files);
    assert!(
        files.iter().any(|f| f.0 == "src/lib.rs"),
        "the library's files are read"
    );
    let g = graph(&files);
    let found = cycles(&g);
    let allowed: Vec<BTreeSet<String>> = ALLOWED_CYCLES
        .iter()
        .map(|c| c.iter().map(|s| s.to_string()).collect())
        .collect();
    let found_names: Vec<BTreeSet<String>> = found
        .iter()
        .map(|c| c.iter().map(|m| name(m)).collect())
        .collect();
    let mut failures = String::new();
    for (c, n) in found.iter().zip(&found_names) {
        if !allowed.contains(n) {
            failures += &describe(&g, c);
        }
    }
    if !failures.is_empty() {
        failures.insert_str(0, "modules that import one that imports them back:\n");
    }
    for a in allowed.iter().filter(|a| !found_names.contains(a)) {
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        failures += &format!(
            "listed in ALLOWED_CYCLES but no longer a cycle (remove it): {}\n",
            a.join(", ")
        );
    }
    assert!(failures.is_empty(), "{failures}");
}

// ---- The checker's own cases --------------------------------------------------------------

/// The edges of a fake file set, as `a -> b` lines, sorted.
fn edges_of(files: &[(&str, &str)]) -> Vec<String> {
    let files: Vec<(String, String)> = files
        .iter()
        .map(|(p, t)| (p.to_string(), t.to_string()))
        .collect();
    let g = graph(&files);
    let mut out = Vec::new();
    for (from, tos) in &g.edges {
        for to in tos.keys() {
            out.push(format!("{} -> {}", name(from), name(to)));
        }
    }
    out.sort();
    out
}

#[test]
fn the_checker_reads_paths_and_nothing_else() {
    // (name, files, the edges expected)
    type Case<'a> = (&'a str, &'a [(&'a str, &'a str)], &'a [&'a str]);
    let cases: &[Case] = &[
        (
            "a use, a path in code, the crate root's item",
            &[
                ("src/lib.rs", "pub mod a;\npub mod b;\npub fn solve() {}\n"),
                (
                    "src/a.rs",
                    "use crate::b::Thing;\nfn f() { crate::solve(); }\n",
                ),
                ("src/b.rs", "pub struct Thing;\n"),
            ],
            &["a -> b", "a -> crate"],
        ),
        (
            "the longest prefix that is a module; mod.rs and a child's file",
            &[
                ("src/lib.rs", "pub mod p;\n"),
                ("src/p/mod.rs", "pub mod q;\npub mod r;\n"),
                (
                    "src/p/q.rs",
                    "fn f() -> crate::p::r::Item { crate::p::Other::new() }\n",
                ),
                ("src/p/r.rs", ""),
            ],
            &["p::q -> p", "p::q -> p::r"],
        ),
        (
            "comments, doc comments, strings, characters, lifetimes and cfg(test) are not read",
            &[
                ("src/lib.rs", "pub mod a;\npub mod b;\n"),
                (
                    "src/a.rs",
                    concat!(
                        "//! crate::b::Doc\n",
                        "/// use crate::b::Doc;\n",
                        "// use crate::b::Line;\n",
                        "/* crate::b::Block /* nested crate::b::Nested */ crate::b::After */\n",
                        "fn f<'a>(x: &'a str) -> char {\n",
                        "    let _ = \"crate::b::Str \\\" crate::b::Escaped\";\n",
                        "    let _ = r#\"crate::b::Raw \" crate::b::Inside\"#;\n",
                        "    let _ = b\"crate::b::Bytes\";\n",
                        "    '\"'\n",
                        "}\n",
                        "pub(super) fn g() {}\n",
                        "pub(in crate::b) fn h() {}\n",
                        "#[cfg(test)]\nmod tests {\n    use crate::b::Test;\n}\n",
                        "#[cfg(test)]\nuse crate::b::TestOnly;\n",
                        "#[cfg(test)]\nmod more;\n",
                    ),
                ),
                ("src/a/more.rs", "use crate::b::FromATestFile;\n"),
                ("src/b.rs", "#![cfg(test)]\nuse crate::a::Anything;\n"),
            ],
            &[],
        ),
        (
            "groups, nested groups, self in a group, a glob, an alias and a child's name",
            &[
                (
                    "src/lib.rs",
                    "pub mod a;\npub mod b;\npub mod c;\npub use c::Item;\n",
                ),
                (
                    "src/a.rs",
                    "use crate::{b::{self, x::Y}, c::*};\nfn f() { b::x::z(); }\n",
                ),
                ("src/b/mod.rs", "pub mod x;\n"),
                ("src/b/x.rs", "use crate::b as m;\nfn f() { m::w::k(); }\n"),
                ("src/b/w.rs", "use std::fmt;\nuse ::serde::Serialize;\n"),
                ("src/c.rs", "use super::{\n    a,\n};\n"),
            ],
            &[
                "a -> b",
                "a -> b::x",
                "a -> c",
                "b::x -> b",
                "b::x -> b::w",
                "c -> a",
                "crate -> c",
            ],
        ),
        (
            "inline modules: super is the file's module, a child is a module",
            &[
                ("src/lib.rs", "pub mod a;\npub mod b;\n"),
                (
                    "src/a.rs",
                    "mod inner {\n    use super::super::b::X;\n}\nfn f() { inner::g(); }\n",
                ),
                (
                    "src/b.rs",
                    "mod inner { fn f() { super::helper(); } }\nfn helper() {}\n",
                ),
            ],
            &["a -> b"],
        ),
    ];
    for (name, files, expected) in cases {
        assert_eq!(edges_of(files), *expected, "{name}");
    }
}

#[test]
fn the_checker_finds_cycles_and_names_their_places() {
    // A child of a mod.rs reaching back to it (`super::Thing`) while the mod.rs re-exports it;
    // and a cycle of three across folders.
    let files: Vec<(String, String)> = [
        (
            "src/lib.rs",
            "pub mod p;\npub mod x;\npub mod y;\npub mod z;\n",
        ),
        (
            "src/p/mod.rs",
            "mod c;\npub use c::Item;\npub struct Thing;\n",
        ),
        ("src/p/c.rs", "use super::Thing;\npub struct Item;\n"),
        ("src/x.rs", "use crate::y::Y;\n"),
        ("src/y.rs", "\n\nfn f() { crate::z::go(); }\n"),
        ("src/z.rs", "use crate::{p::Thing, x::{self}};\n"),
    ]
    .iter()
    .map(|(p, t)| (p.to_string(), t.to_string()))
    .collect();
    let g = graph(&files);
    let found = cycles(&g);
    let names: Vec<Vec<String>> = found
        .iter()
        .map(|c| c.iter().map(|m| name(m)).collect())
        .collect();
    assert_eq!(names, [vec!["p", "p::c"], vec!["x", "y", "z"]]);
    assert_eq!(
        describe(&g, &found[1]),
        "cycle: x, y, z\n    x -> y  (src/x.rs:1)\n    y -> z  (src/y.rs:3)\n    z -> x  (src/z.rs:1)\n"
    );
    // No cycle: the same files with z no longer naming x.
    let mut acyclic = files.clone();
    acyclic[5].1 = "use crate::p::Thing;\n".to_string();
    let g = graph(&acyclic);
    assert_eq!(cycles(&g).len(), 1, "only p <-> p::c is left");
}

#[test]
fn the_checker_fails_an_import_that_goes_up_and_names_its_place() {
    // (name, files, the layers, the violations expected)
    type Case<'a> = (
        &'a str,
        &'a [(&'a str, &'a str)],
        &'a [&'a [&'a str]],
        &'a [&'a str],
    );
    let lib = "pub mod low;\npub mod mid;\npub mod side;\npub mod high;\n";
    let cases: &[Case] = &[
        (
            "every import goes down: no violation (the root above all, the binary unread)",
            &[
                ("src/lib.rs", lib),
                ("src/low.rs", "pub struct L;\n"),
                ("src/mid.rs", "use crate::low::L;\n"),
                ("src/side.rs", "fn f() { crate::low::g(); }\n"),
                ("src/high.rs", "use crate::{mid, side::S};\n"),
                ("src/main.rs", "mod cmd;\nfn main() { cmd::run(); }\n"),
                (
                    "src/cmd/mod.rs",
                    "use kinematex::high;\nuse crate::nothing::X;\n",
                ),
            ],
            &[&["low"], &["mid", "side"], &["high"]],
            &[],
        ),
        (
            "an import up, one between two modules of a layer, one to the crate root",
            &[
                ("src/lib.rs", lib),
                ("src/low.rs", "\n\nfn f() -> crate::high::H { todo!() }\n"),
                ("src/mid.rs", "use crate::side::S;\n"),
                ("src/side.rs", "\nuse crate::Re;\n"),
                ("src/high.rs", "use crate::low;\n"),
            ],
            &[&["low"], &["mid", "side"], &["high"]],
            &[
                "low -> high  (src/low.rs:3): `low` is in layer 1, `high` above it in layer 3",
                "mid -> side  (src/mid.rs:1): `mid` and `side` are both in layer 2",
                "side -> crate  (src/side.rs:2): `side` is in layer 2, `crate` above it in \
                 layer 4",
            ],
        ),
        (
            "a module in no layer, a layer's module that does not exist",
            &[
                ("src/lib.rs", "pub mod low;\npub mod new;\n"),
                ("src/low.rs", ""),
                ("src/new.rs", "use crate::low;\n"),
            ],
            &[&["low"], &["gone"]],
            &[
                "`new` is in no layer: add it to LAYERS",
                "`gone` is listed in LAYERS but is no module of src/",
            ],
        ),
    ];
    for (name, files, layers, expected) in cases {
        let files: Vec<(String, String)> = files
            .iter()
            .map(|(p, t)| (p.to_string(), t.to_string()))
            .collect();
        assert_eq!(
            layer_violations(&graph(&files), layers),
            *expected,
            "{name}"
        );
    }
}

// ---- Files by job -------------------------------------------------------------------------

/// The most lines a source file may have before its `#[cfg(test)]` module.
const MAX_LINES: usize = 800;

/// Files over [`MAX_LINES`] that wait for a change under way, each with the reason. The test
/// fails on a file over the limit not listed here and on a listed file that is within it, so
/// the list only shrinks.
const WAITING: &[(&str, &str)] = &[];

/// The lines of a file before its test module: before the first `#[cfg(test)]` line that a
/// `mod` line follows, or all of them.
fn lines_before_tests(text: &str) -> usize {
    let lines: Vec<&str> = text.lines().collect();
    (0..lines.len())
        .find(|&i| {
            lines[i].trim() == "#[cfg(test)]"
                && lines
                    .get(i + 1)
                    .is_some_and(|l| l.trim_start().starts_with("mod "))
        })
        .unwrap_or(lines.len())
}

/// Every file over the limit that is not waiting, and every waiting file that is not over it,
/// one line each.
fn size_violations(
    files: &[(String, String)],
    max: usize,
    waiting: &[(&str, &str)],
) -> Vec<String> {
    let mut out = Vec::new();
    for (rel, text) in files {
        let n = lines_before_tests(text);
        let waits = waiting.iter().any(|w| w.0 == rel);
        if n > max && !waits {
            out.push(format!(
                "{rel}: {n} lines before its tests, more than {max}: split it along its jobs"
            ));
        } else if n <= max && waits {
            out.push(format!(
                "{rel}: {n} lines before its tests, within {max}: remove it from WAITING"
            ));
        }
    }
    for (w, _) in waiting {
        if !files.iter().any(|f| f.0 == *w) {
            out.push(format!("{w}: listed in WAITING but no file of src/"));
        }
    }
    out
}

#[test]
fn no_source_file_is_longer_than_800_lines_before_its_tests() {
    let dir = root();
    let mut files = Vec::new();
    rust_files(&dir, &dir.join("src"), &mut files);
    assert!(
        files.iter().any(|f| f.0 == "src/main.rs"),
        "the crate's files are read"
    );
    let found = size_violations(&files, MAX_LINES, WAITING);
    assert!(
        found.is_empty(),
        "files too long (see MAX_LINES and WAITING):\n    {}",
        found.join("\n    ")
    );
}

#[test]
fn the_size_rule_counts_the_lines_before_the_test_module() {
    let lines = |n: usize| "x\n".repeat(n);
    // (name, files, the violations expected), with a limit of 3 lines.
    type Case<'a> = (
        &'a str,
        Vec<(&'a str, String)>,
        &'a [(&'a str, &'a str)],
        Vec<&'a str>,
    );
    let cases: Vec<Case> = vec![
        ("at the limit", vec![("src/a.rs", lines(3))], &[], vec![]),
        (
            "over it",
            vec![("src/a.rs", lines(4))],
            &[],
            vec!["src/a.rs: 4 lines before its tests, more than 3: split it along its jobs"],
        ),
        (
            "the test module does not count, a cfg(test) item before it does",
            vec![
                (
                    "src/a.rs",
                    lines(3) + "#[cfg(test)]\nmod tests {\n" + &lines(9) + "}\n",
                ),
                ("src/b.rs", "#[cfg(test)]\nuse x;\n".to_string() + &lines(2)),
            ],
            &[],
            vec!["src/b.rs: 4 lines before its tests, more than 3: split it along its jobs"],
        ),
        (
            "a waiting file over the limit; one within it, one that is gone",
            vec![("src/a.rs", lines(5)), ("src/b.rs", lines(2))],
            &[
                ("src/a.rs", "why"),
                ("src/b.rs", "why"),
                ("src/c.rs", "why"),
            ],
            vec![
                "src/b.rs: 2 lines before its tests, within 3: remove it from WAITING",
                "src/c.rs: listed in WAITING but no file of src/",
            ],
        ),
    ];
    for (name, files, waiting, expected) in cases {
        let files: Vec<(String, String)> =
            files.into_iter().map(|(p, t)| (p.to_string(), t)).collect();
        assert_eq!(size_violations(&files, 3, waiting), expected, "{name}");
    }
}

// ---- One diagnostic renderer --------------------------------------------------------------

/// What an error written by hand looks like: the renderer's own marks, spelt out in a string.
const HAND_WRITTEN: &[&str] = &[
    "\"error: ",
    "\\n  --> ",
    "= hint: ",
    "= expected: ",
    "= field: ",
];

/// Every line of a source (before its tests, outside comments) that writes an error by hand
/// instead of through `problem::diag::Diagnostic`, as `file:line: text`.
fn hand_written_errors(files: &[(String, String)]) -> Vec<String> {
    let mut out = Vec::new();
    for (rel, text) in files {
        if rel.starts_with("src/problem/diag/") {
            continue;
        }
        for (i, line) in text.lines().take(lines_before_tests(text)).enumerate() {
            let code = line.trim_start();
            if code.starts_with("//") {
                continue;
            }
            if HAND_WRITTEN.iter().any(|m| code.contains(m)) {
                out.push(format!("{rel}:{}: {}", i + 1, code));
            }
        }
    }
    out
}

#[test]
fn every_error_is_printed_through_the_one_diagnostic_renderer() {
    let dir = root();
    let mut files = Vec::new();
    rust_files(&dir, &dir.join("src"), &mut files);
    let found = hand_written_errors(&files);
    assert!(
        found.is_empty(),
        "errors written by hand (build a Diagnostic: Diagnostic::file, Diagnostic::general):\n    {}",
        found.join("\n    ")
    );
}

#[test]
fn the_renderer_rule_finds_errors_written_by_hand() {
    // (name, file, text, how many lines it finds)
    let cases: &[(&str, &str, &str, usize)] = &[
        (
            "a message by format",
            "src/a.rs",
            "err(&format!(\"error: {e}\\n\"));\n",
            1,
        ),
        (
            "a location by hand",
            "src/a.rs",
            "#[error(\"{m}\\n  --> {file}\")]\n",
            1,
        ),
        (
            "a hint by hand",
            "src/a.rs",
            "writeln!(f, \"  = hint: {h}\")?;\n",
            1,
        ),
        (
            "a comment may show one",
            "src/a.rs",
            "/// error: x\n// \"error: x\"\n",
            0,
        ),
        (
            "the renderer itself",
            "src/problem/diag/mod.rs",
            "\"error: \"\n",
            0,
        ),
        (
            "in the tests",
            "src/a.rs",
            "fn f() {}\n#[cfg(test)]\nmod tests {\n\"error: x\"\n}\n",
            0,
        ),
        (
            "a Diagnostic",
            "src/a.rs",
            "Diagnostic::file(f, \"the file is empty\")\n",
            0,
        ),
    ];
    for (name, file, text, n) in cases {
        let files = vec![(file.to_string(), text.to_string())];
        assert_eq!(hand_written_errors(&files).len(), *n, "{name}");
    }
}

// ---- One lexer of the expression syntax ---------------------------------------------------

/// The one lexer of the expression syntax (numbers, units, names, operators).
const LEXER: &str = "algebra::lex";

/// The modules that read the expression syntax, each through [`LEXER`] with its own `Syntax`.
const EXPRESSION_READERS: &[&str] = &["algebra::parse", "lesson::syntax", "grade::angles"];

/// Lexers of other languages, each with what it reads.
const OTHER_LEXERS: &[(&str, &str)] = &[
    (
        "src/print/readback.rs",
        "printed LaTeX: commands, braces, one letter a symbol, spaces between factors",
    ),
    (
        "src/render/picture.rs",
        "an SVG path's `d`: commands and numbers",
    ),
];

/// The names a lexer goes by: its function and its token type.
const LEXER_FNS: &[&str] = &["lex", "lexer", "tokens", "tokenize", "tokenise"];
const TOKEN_TYPES: &[&str] = &["Tok", "Token", "Lexeme", "Lexer"];

/// Every lexer outside the one (a `fn lex`, a token type), as `file:line: what`, unless it
/// reads another language ([`OTHER_LEXERS`]); and every listed file that has no lexer left.
fn second_lexers(
    files: &[(String, String)],
    lexer_file: &str,
    others: &[(&str, &str)],
) -> Vec<String> {
    let mut out = Vec::new();
    let mut seen: BTreeSet<&str> = BTreeSet::new();
    for (rel, text) in files {
        if rel == lexer_file || !rel.starts_with("src/") {
            continue;
        }
        let (toks, _) = without_tests(tokens(text));
        for w in toks.windows(2) {
            let (Some(kw), Some(name)) = (ident(Some(&w[0])), ident(Some(&w[1]))) else {
                continue;
            };
            let is_lexer = (kw == "fn" && LEXER_FNS.contains(&name))
                || (matches!(kw, "enum" | "struct" | "type") && TOKEN_TYPES.contains(&name));
            if !is_lexer {
                continue;
            }
            if others.iter().any(|o| o.0 == rel) {
                seen.insert(rel.as_str());
            } else {
                out.push(format!(
                    "{rel}:{}: `{kw} {name}`: a second lexer; read the expression syntax with \
                     `{LEXER}::tokens` and a `Syntax`",
                    w[0].line
                ));
            }
        }
    }
    for (o, _) in others {
        if !seen.contains(o) {
            out.push(format!("{o}: listed in OTHER_LEXERS but has no lexer"));
        }
    }
    out
}

/// Every reader of the expression syntax that does not use the one lexer.
fn readers_without_the_lexer(g: &Graph, readers: &[&str], lexer: &str) -> Vec<String> {
    let lexer: Module = lexer.split("::").map(String::from).collect();
    readers
        .iter()
        .filter(|r| {
            let m: Module = r.split("::").map(String::from).collect();
            !g.edges.get(&m).is_some_and(|e| e.contains_key(&lexer))
        })
        .map(|r| {
            format!(
                "`{r}` reads the expression syntax without `{}`",
                name(&lexer)
            )
        })
        .collect()
}

#[test]
fn the_expression_syntax_has_one_lexer() {
    let dir = root();
    let mut files = Vec::new();
    rust_files(&dir, &dir.join("src"), &mut files);
    let lexer_file = format!("src/{}.rs", LEXER.replace("::", "/"));
    assert!(
        files.iter().any(|f| f.0 == lexer_file),
        "{lexer_file} exists"
    );
    let mut found = readers_without_the_lexer(&graph(&files), EXPRESSION_READERS, LEXER);
    found.extend(second_lexers(&files, &lexer_file, OTHER_LEXERS));
    assert!(
        found.is_empty(),
        "the expression syntax is read by one lexer (see ARCHITECTURE.md):\n    {}",
        found.join("\n    ")
    );
}

#[test]
fn the_one_lexer_rule_finds_a_second_lexer() {
    // (name, files, the violations expected), with `a::lex` the lexer, `b` and `c` its
    // readers and `src/o.rs` a lexer of another language.
    type Case<'a> = (&'a str, &'a [(&'a str, &'a str)], &'a [&'a str]);
    let lib = "pub mod a;\npub mod b;\npub mod c;\npub mod o;\n";
    let cases: &[Case] = &[
        (
            "the readers use the lexer; another language's lexer; tests may lex",
            &[
                ("src/lib.rs", lib),
                ("src/a/mod.rs", "pub mod lex;\n"),
                ("src/a/lex.rs", "pub enum Token {}\npub fn tokens() {}\n"),
                ("src/b.rs", "use crate::a::lex::{self, Token};\n"),
                (
                    "src/c.rs",
                    "fn f() { crate::a::lex::tokens(); }\n// fn lex\n",
                ),
                ("src/o.rs", "enum Tok {}\n"),
                (
                    "src/d.rs",
                    "#[cfg(test)]\nmod tests {\n    fn lex() {}\n}\n",
                ),
            ],
            &[],
        ),
        (
            "a reader with a lexer of its own; a lexer elsewhere; the other language's gone",
            &[
                ("src/lib.rs", lib),
                ("src/a/mod.rs", "pub mod lex;\n"),
                ("src/a/lex.rs", "pub fn tokens() {}\n"),
                ("src/b.rs", "use crate::a::lex;\n"),
                ("src/c.rs", "\nenum Tok { Num }\nfn lex() {}\n"),
                ("src/d.rs", "pub(crate) fn tokenize() {}\n"),
                ("src/o.rs", ""),
            ],
            &[
                "`c` reads the expression syntax without `a::lex`",
                "src/c.rs:2: `enum Tok`: a second lexer; read the expression syntax with \
                 `algebra::lex::tokens` and a `Syntax`",
                "src/c.rs:3: `fn lex`: a second lexer; read the expression syntax with \
                 `algebra::lex::tokens` and a `Syntax`",
                "src/d.rs:1: `fn tokenize`: a second lexer; read the expression syntax with \
                 `algebra::lex::tokens` and a `Syntax`",
                "src/o.rs: listed in OTHER_LEXERS but has no lexer",
            ],
        ),
    ];
    for (name, files, expected) in cases {
        let files: Vec<(String, String)> = files
            .iter()
            .map(|(p, t)| (p.to_string(), t.to_string()))
            .collect();
        let mut found = readers_without_the_lexer(&graph(&files), &["b", "c"], "a::lex");
        found.extend(second_lexers(
            &files,
            "src/a/lex.rs",
            &[("src/o.rs", "why")],
        ));
        assert_eq!(found, *expected, "{name}");
    }
}
