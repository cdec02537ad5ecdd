//! Schema errors (a wrong type, an unknown or a missing key) as diagnostics that name the
//! field, say what it expects and give a hint that fits it: an expression field is told that
//! expressions are strings, a keyword field (`joint`, `convention`) is shown its choices.
//!
//! The field's path comes from `serde_path_to_error`; what a field expects, from the table in
//! [`field_info`], one line a key of the problem files' schemas.

use super::{Diagnostic, Source, nearest};

/// What a key of a problem file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct FieldInfo {
    /// What the field expects, as the `expected:` line says it.
    pub(crate) expected: &'static str,
    /// A value to show in a hint: `"90deg"`, `"standard"`, `2`.
    pub(crate) example: &'static str,
    /// The field holds an expression (or a list of them): the hint may speak of expressions.
    pub(crate) expression: bool,
}

const fn info(expected: &'static str, example: &'static str, expression: bool) -> FieldInfo {
    FieldInfo {
        expected,
        example,
        expression,
    }
}

const LENGTH: FieldInfo = info(
    "an expression as a string, such as \"L1\", \"0.5\" or \"sqrt(3)/2\"",
    "\"0.5\"",
    true,
);
const ANGLE: FieldInfo = info(
    "an angle as a string: \"0\", \"90deg\", \"pi/2\", \"1.2rad\" or a symbol such as \"theta1 - 90deg\"",
    "\"90deg\"",
    true,
);
const COORDS2: FieldInfo = info(
    "2 coordinates, each a string: [\"x\", \"y\"]",
    "[\"1\", \"2\"]",
    true,
);
const COORDS3: FieldInfo = info(
    "3 coordinates, each a string: [\"x\", \"y\", \"z\"]",
    "[\"1\", \"2\", \"3\"]",
    true,
);
const TEXT: FieldInfo = info("a string", "\"…\"", false);
const LABEL: FieldInfo = info(
    "a name as a string: a letter, then letters or digits (at most 8)",
    "\"A\"",
    false,
);

/// What the key at the end of `keys` (the map keys of the path, without the indices) holds,
/// and whether the path ends inside a list (`items` indices after the last key).
pub(crate) fn field_info(keys: &[&str], items: usize) -> Option<FieldInfo> {
    let n = keys.len();
    let last = *keys.last()?;
    let parent = if n >= 2 { keys[n - 2] } else { "" };
    Some(match (parent, last) {
        ("", "title") => TEXT,
        ("", "kind") => info(
            "the problem's kind as a string: \"dh-forward\", \"ik-planar\", …",
            "\"dh-forward\"",
            false,
        ),
        ("", "statement") => info("Markdown text as a string", "\"…\"", false),
        ("", "robot") => info("a [robot] table with [[robot.links]]", "[robot]", false),
        ("robot", "name") => TEXT,
        ("robot", "convention") => info(
            "\"standard\" or \"modified\" (Craig), as a string",
            "\"standard\"",
            false,
        ),
        ("robot", "links") if items == 0 => info(
            "[[robot.links]] tables, one a link",
            "[[robot.links]]",
            false,
        ),
        ("robot", "links") => info(
            "a [[robot.links]] table: joint, a, alpha, d, theta (and mass, com, inertia in a dynamics file)",
            "[[robot.links]]",
            false,
        ),
        ("links", "joint") => info(
            "\"revolute\", \"prismatic\" or \"fixed\", as a string",
            "\"revolute\"",
            false,
        ),
        ("robot", "base" | "tool") => info(
            "a frame: xyz = [\"x\", \"y\", \"z\"] and/or rpy = [\"roll\", \"pitch\", \"yaw\"], or matrix = 4 rows of 4",
            "[robot.tool]",
            false,
        ),
        ("base" | "tool", "xyz") if items == 0 => COORDS3,
        ("base" | "tool", "xyz") => LENGTH,
        ("base" | "tool", "rpy") if items == 0 => info(
            "3 angles, each a string: [\"roll\", \"pitch\", \"yaw\"]",
            "[\"0\", \"0\", \"90deg\"]",
            true,
        ),
        ("base" | "tool", "rpy") => ANGLE,
        ("base" | "tool", "matrix") => match items {
            0 => info(
                "4 rows of 4 entries, each a string: [[\"1\", \"0\", \"0\", \"0\"], …]",
                "[[\"1\", \"0\", \"0\", \"0\"], [\"0\", \"1\", \"0\", \"0\"], [\"0\", \"0\", \"1\", \"0\"], [\"0\", \"0\", \"0\", \"1\"]]",
                true,
            ),
            1 => info(
                "a row of 4 entries, each a string: [\"1\", \"0\", \"0\", \"0\"]",
                "[\"1\", \"0\", \"0\", \"0\"]",
                true,
            ),
            _ => LENGTH,
        },
        ("links", "a" | "d") => LENGTH,
        ("links", "mass") => info(
            "a mass as a string: a number or an expression such as \"m1\" (\"0\" for a link without mass)",
            "\"m1\"",
            true,
        ),
        ("links", "com") if items == 0 => info(
            "the centre of mass in the link's DH frame: 3 coordinates, each a string: [\"x\", \"y\", \"z\"]",
            "[\"0\", \"0\", \"0\"]",
            true,
        ),
        ("links", "com") => LENGTH,
        ("links", "inertia") if items == 0 => info(
            "the inertia about the centre of mass in the link's axes: 3 diagonal entries [\"Ixx\", \"Iyy\", \"Izz\"], or 3 rows of 3, each entry a string",
            "[\"0\", \"0\", \"0\"]",
            true,
        ),
        ("links", "inertia") => info(
            "an expression as a string, or a row of three",
            "\"0\"",
            true,
        ),
        ("", "gravity") => info(
            "a [gravity] table with vector = [\"gx\", \"gy\", \"gz\"]",
            "[gravity]",
            false,
        ),
        ("gravity", "vector") if items == 0 => info(
            "the gravitational acceleration in the base frame: 3 entries, each a string: [\"0\", \"0\", \"-9.81\"]",
            "[\"0\", \"0\", \"-9.81\"]",
            true,
        ),
        ("gravity", "vector") => LENGTH,
        ("links", "alpha") => ANGLE,
        ("links", "theta") => FieldInfo {
            example: "\"theta1\"",
            ..ANGLE
        },
        ("", "arm") => info("an [arm] table of the link lengths", "[arm]", false),
        ("arm", "links") if items == 0 => info(
            "two or three lengths, each a string: [\"L1\", \"L2\"]",
            "[\"L1\", \"L2\"]",
            true,
        ),
        ("arm", "links") => info(
            "a length as a string: a number or a symbol such as \"L1\"",
            "\"L1\"",
            true,
        ),
        ("arm", "L11" | "L12" | "L2" | "L4") => LENGTH,
        ("", "target") => info("a [target] table: x, y (and z, phi)", "[target]", false),
        ("target", "x" | "y" | "z") => LENGTH,
        ("target", "phi") => ANGLE,
        ("", "values") | ("figure", "values") if items == 0 => info(
            "a table of numbers, each a string, keyed by symbol: L1 = \"1\"",
            "{ L1 = \"1\" }",
            true,
        ),
        ("values", _) => info(
            "a number as a string, such as \"0.8\" or \"sqrt(2)/2\"",
            "\"0.8\"",
            true,
        ),
        ("", "matrices") => info("[[matrices]] tables, each with rows", "[[matrices]]", false),
        ("matrices" | "points" | "vectors", "name") => LABEL,
        ("matrices", "rows") => match items {
            0 => info(
                "rows of entries, each entry a string: [[\"a\", \"b\"], [\"c\", \"d\"]]",
                "[[\"a\", \"b\"], [\"c\", \"d\"]]",
                true,
            ),
            1 => info(
                "a row of entries, each a string: [\"a\", \"b\"]",
                "[\"a\", \"b\"]",
                true,
            ),
            _ => LENGTH,
        },
        ("", "frame") => info("a [frame] table with [[frame.motions]]", "[frame]", false),
        ("frame", "axes") | ("", "axes") => {
            info("\"fixed\" or \"moving\", as a string", "\"fixed\"", false)
        }
        ("frame", "derive-rotation") => info("true or false", "true", false),
        ("frame", "motions") => info(
            "[[frame.motions]] tables: translate = [\"dx\", \"dy\", \"dz\"], or rotate = \"x\" with angle",
            "[[frame.motions]]",
            false,
        ),
        ("motions", "translate") if items == 0 => COORDS3,
        ("motions", "translate") => LENGTH,
        ("motions", "rotate") | ("rotations", "axis") => info(
            "a principal axis as a string: \"x\", \"y\" or \"z\"",
            "\"z\"",
            false,
        ),
        ("motions" | "rotations" | "operations", "angle") => ANGLE,
        ("", "points" | "vectors") => info("tables with given-in and coords", "[[points]]", false),
        ("points" | "vectors", "given-in") => info(
            "the frame the coordinates are given in, 1 or 2, as a number",
            "2",
            false,
        ),
        ("points" | "vectors", "coords" | "notes") if items == 0 => COORDS3,
        ("points" | "vectors", "coords" | "notes") => LENGTH,
        ("points" | "vectors", "notes-w") => LENGTH,
        ("", "rotations") => info("[[rotations]] tables: axis, angle", "[[rotations]]", false),
        ("", "inverse") => info("true or false", "true", false),
        ("", "shape") => info("a [shape] table: points or polygon", "[shape]", false),
        ("shape", "points" | "polygon") => match items {
            0 => info(
                "points, each [\"x\", \"y\"]: [[\"1\", \"2\"], [\"3\", \"4\"]]",
                "[[\"1\", \"2\"]]",
                true,
            ),
            1 => COORDS2,
            _ => LENGTH,
        },
        ("shape", "labels") if items == 0 => info(
            "a list of names, each a string: [\"P\", \"Q\"]",
            "[\"P\", \"Q\"]",
            false,
        ),
        ("shape", "labels") => LABEL,
        ("", "operations") => info(
            "[[operations]] tables, each with op",
            "[[operations]]",
            false,
        ),
        ("operations", "op") => info(
            "the operation as a string: translate, rotate, scale, shear or reflect",
            "\"rotate\"",
            false,
        ),
        ("operations", "direction") => info(
            "\"anticlockwise\" or \"clockwise\", as a string",
            "\"clockwise\"",
            false,
        ),
        ("operations", "mirror") => info(
            "a mirror as a string: x-axis, y-axis, origin, y = x or y = -x",
            "\"x-axis\"",
            false,
        ),
        ("operations", "by" | "about" | "factors") if items == 0 => COORDS2,
        ("operations", "line") if items == 0 => COORDS3,
        ("operations", _) => LENGTH,
        ("", "figure") => info("a [figure] table with values", "[figure]", false),
        _ => return None,
    })
}

/// A path through the file as the diagnostics write it: `robot.links[3].alpha`, links counted
/// from 1; the map keys and the number of list indices after the last key.
struct FieldPath {
    text: String,
    keys: Vec<String>,
    items: usize,
}

fn field_path(path: &serde_path_to_error::Path) -> FieldPath {
    use serde_path_to_error::Segment;
    let mut p = FieldPath {
        text: String::new(),
        keys: Vec::new(),
        items: 0,
    };
    for seg in path.iter() {
        match seg {
            // The private keys of toml's `Spanned` are not part of the file.
            Segment::Map { key } if key.starts_with("$__") => {}
            Segment::Map { key } => {
                if !p.text.is_empty() {
                    p.text.push('.');
                }
                p.text.push_str(key);
                p.keys.push(key.clone());
                p.items = 0;
            }
            Segment::Seq { index } => {
                p.text.push_str(&format!("[{}]", index + 1));
                p.items += 1;
            }
            Segment::Enum { .. } | Segment::Unknown => {}
        }
    }
    p
}

/// A schema error with the path of the field it was found at, as a diagnostic.
pub(crate) fn schema_from_path(
    src: &Source,
    e: &serde_path_to_error::Error<toml::de::Error>,
) -> Diagnostic {
    schema_error(src, e.inner(), &field_path(e.path()), &[])
}

/// As [`schema_from_path`], for a kind's input read without the header: an unknown key at the
/// top is told the header's keys (`header`) too.
pub(crate) fn schema_from_path_with_header(
    src: &Source,
    e: &serde_path_to_error::Error<toml::de::Error>,
    header: &[&str],
) -> Diagnostic {
    schema_error(src, e.inner(), &field_path(e.path()), header)
}

/// serde's list of choices: "`a`", "`a` or `b`", "one of `a`, `b`, `c`".
fn choices(names: &[&str]) -> String {
    let q: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    match q.len() {
        0 => "nothing".to_string(),
        1 => q[0].clone(),
        2 => format!("{} or {}", q[0], q[1]),
        _ => format!("one of {}", q.join(", ")),
    }
}

/// A TOML syntax error (or a schema error whose field is not known) as a diagnostic.
pub(crate) fn toml_error(src: &Source, e: &toml::de::Error) -> Diagnostic {
    schema_error(
        src,
        e,
        &FieldPath {
            text: String::new(),
            keys: Vec::new(),
            items: 0,
        },
        &[],
    )
}

/// Splits serde's "…, expected …" into the message and what was expected.
fn split_expected(msg: &str) -> (&str, Option<&str>) {
    match msg.split_once(", expected ") {
        Some((m, e)) => (m, Some(e)),
        None => (msg, None),
    }
}

/// serde's names of types in the words of a TOML file.
fn plain(takes: &str) -> &str {
    match takes {
        "i64" | "u64" | "i32" | "u32" | "u8" | "usize" | "an integer" => "a whole number",
        "a boolean" => "true or false",
        "a sequence" => "a list [ … ]",
        "a map" => "a table",
        t if t.starts_with("struct ") => "a table",
        t => t,
    }
}

/// The name in serde's "unknown field `x`" or "missing field `x`".
fn quoted(msg: &str) -> Option<&str> {
    let start = msg.find('`')? + 1;
    let len = msg[start..].find('`')?;
    Some(&msg[start..start + len])
}

fn schema_error(
    src: &Source,
    e: &toml::de::Error,
    path: &FieldPath,
    header: &[&str],
) -> Diagnostic {
    let mut msg = e.message().trim().to_string();
    // The path of an unknown key may end with the key itself.
    let at_top = match path.keys.as_slice() {
        [] => true,
        [k] => quoted(&msg) == Some(k.as_str()),
        _ => false,
    };
    if msg.starts_with("unknown field")
        && at_top
        && path.items == 0
        && !header.is_empty()
        && let (m, Some(c)) = split_expected(&msg)
    {
        let mut names: Vec<&str> = header.to_vec();
        names.extend(c.split('`').skip(1).step_by(2));
        msg = format!("{m}, expected {}", choices(&names));
    }
    let msg = msg.as_str();
    let span = e.span().unwrap_or(0..0);
    let keys: Vec<&str> = path.keys.iter().map(String::as_str).collect();
    let join = |key: &str| {
        if path.text.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", path.text)
        }
    };
    if msg.starts_with("unknown field") {
        let (message, choices) = split_expected(msg);
        let name = quoted(msg).unwrap_or("");
        // The path may already end with the unknown key.
        let field = if keys.last() == Some(&name) {
            path.text.clone()
        } else {
            join(name)
        };
        let mut d = src.error(span, message).field(field);
        if let Some(c) = choices {
            d = d.expected(c.to_string());
            let names: Vec<&str> = c.split('`').skip(1).step_by(2).collect();
            // One- and two-letter keys (x, y, z) are too short to guess a typo from.
            if let Some(near) = nearest(name, &names).filter(|_| name.chars().count() >= 3) {
                return d.hint(format!("did you mean `{near}`?"));
            }
        }
        return d.hint("check the spelling: problem files accept only the documented keys");
    }
    if msg.starts_with("missing field") {
        let name = quoted(msg).unwrap_or("");
        let mut keys = keys.clone();
        keys.push(name);
        let info = field_info(&keys, 0);
        let mut d = src.error(span, msg).field(join(name));
        if let Some(i) = info {
            d = d.expected(i.expected);
            return d.hint(format!("add {name} = {} to this table", i.example));
        }
        return d.hint(format!("add `{name}` to this table"));
    }
    if path.keys.is_empty() && path.items == 0 {
        // A TOML syntax error, or a file whose structure is wrong at the top.
        return src.error(span, msg);
    }
    let (found, serde_expected) = split_expected(msg);
    let key = keys.last().copied().unwrap_or("");
    // An entry of a list is named by its path (`arm.links[2]`), a key by its name.
    let what = if path.items > 0 {
        path.text.clone()
    } else {
        format!("`{key}`")
    };
    let message = match (found.strip_prefix("invalid type: "), serde_expected) {
        (Some(found), Some(takes)) => format!("{what} takes {}, not {found}", plain(takes)),
        _ => msg.to_string(),
    };
    let mut d = src.error(span, message).field(path.text.clone());
    match field_info(&keys, path.items) {
        Some(i) => {
            d = d.expected(i.expected);
            if msg.starts_with("invalid type") {
                let write = if path.items > 0 {
                    i.example.to_string()
                } else {
                    format!("{key} = {}", i.example)
                };
                // A table's example is its header line: `[robot]`, `[[robot.links]]`.
                let table = i.example.starts_with('[') && !i.example.contains('"');
                d = d.hint(if table {
                    format!(
                        "write it as a table: `{}` on a line of its own, its keys below",
                        i.example
                    )
                } else if i.expression {
                    format!("expressions are strings, in quotes: write {write}")
                } else {
                    format!("write {write}")
                });
            }
        }
        None => {
            if let Some(x) = serde_expected {
                d = d.expected(plain(x).to_string());
            }
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expression_fields_and_keyword_fields() {
        // (keys, indices after the last key, an expression field?)
        let cases: &[(&[&str], usize, bool)] = &[
            (&["robot", "links", "alpha"], 0, true),
            (&["robot", "links", "joint"], 0, false),
            (&["robot", "convention"], 0, false),
            (&["arm", "links"], 1, true),
            (&["matrices", "rows"], 2, true),
            (&["matrices", "name"], 0, false),
            (&["frame", "motions", "rotate"], 0, false),
            (&["points", "given-in"], 0, false),
            (&["operations", "mirror"], 0, false),
            (&["operations", "cos"], 0, true),
            (&["values", "L1"], 0, true),
        ];
        for (keys, items, expression) in cases {
            let i = field_info(keys, *items).unwrap_or_else(|| panic!("{keys:?}"));
            assert_eq!(i.expression, *expression, "{keys:?}");
        }
        assert_eq!(field_info(&["robot", "colour"], 0), None);
    }

    #[test]
    fn splits_serde_messages() {
        assert_eq!(
            split_expected("invalid type: integer `3`, expected a string"),
            ("invalid type: integer `3`", Some("a string"))
        );
        assert_eq!(quoted("missing field `theta`"), Some("theta"));
    }
}
