//! Wide LaTeX made to fit the page: display math set smaller where it does not fit, a
//! narrower form of a long formula (a matrix by its columns, a long sum broken at its
//! top-level signs), and tables as wide as the line, their cells' formulas breakable.

use pulldown_cmark::Alignment;

use crate::render::tex;

/// Display math (written by the escaping writer) in the preamble's `\kxdisplay`: set as it is
/// where it fits the line, else smaller (see [`preamble`]). Where the formula has a narrower
/// form (see [`narrower`]), both are written, in `\kxwide`: the narrower is set where the
/// formula would not fit the line in the footnote size.
pub(crate) fn display(math: &str) -> String {
    match narrower(math) {
        Some(alt) => format!("\\kxwide{{\n{math}\n}}{{\n{alt}\n}}"),
        None => format!("\\kxdisplay{{\n{math}\n}}"),
    }
}

/// The length of a display line (in characters printed, see [`line_len`]) that a long
/// formula is broken into.
pub(super) const DISPLAY_CHARS: usize = 70;

/// A narrower form of a long display formula, as LaTeX for `\kxwide`'s second argument:
/// a matrix `X = \begin{bmatrix}…\end{bmatrix}` of several columns as its columns, each a
/// display; the rows of `aligned`, and a chain `a = b = c`, broken (a long left side on a line
/// of its own, a long sum after its `=` at its top-level signs, a line of about
/// [`DISPLAY_CHARS`] each). None where the formula is short or has no such form. Every piece
/// is cut at the formula's top level, so it stays what the escaping writer wrote.
pub(super) fn narrower(math: &str) -> Option<String> {
    let m = math.trim();
    if line_len(m) <= DISPLAY_CHARS {
        return None;
    }
    if let Some(columns) = matrix_columns(m) {
        return Some(columns);
    }
    let (rows, was_aligned) = match m
        .strip_prefix("\\begin{aligned}")
        .and_then(|r| r.strip_suffix("\\end{aligned}"))
    {
        Some(inner) if top_level(inner, &["\\end{aligned}"]).len() == 1 => {
            (top_level(inner, &["\\\\"]), true)
        }
        // A list of formulas (`a = b, \qquad c = d`) is no chain.
        _ if top_level(m, &["\\qquad", ", "]).len() > 1 => return None,
        _ => (vec![(String::new(), m.to_string())], false),
    };
    let mut lines: Vec<String> = Vec::new();
    for (_, row) in rows {
        let row = row.trim();
        let (left, right) = if was_aligned {
            match top_level(row, &["&"]).as_slice() {
                [(_, l), (_, r)] => (l.trim().to_string(), r.trim().to_string()),
                _ => return None,
            }
        } else {
            // A chain: the first side, then each `= …`.
            let sides = top_level(row, &["="]);
            if sides.len() < 2 {
                return None;
            }
            let left = sides[0].1.trim().to_string();
            let right: Vec<String> = (sides[1..].iter())
                .map(|(_, r)| format!("= {}", r.trim()))
                .collect();
            (left, right.join(" \\\\ &"))
        };
        if line_len(row) <= DISPLAY_CHARS {
            lines.push(format!("{left} &{right}"));
            continue;
        }
        // A long left side on a line of its own; then each `= …` of the right side, a long
        // one broken at its top-level signs.
        let mut first = if line_len(&left) > DISPLAY_CHARS / 3 {
            fill(&mut lines, &mut String::new(), &pieces(&left));
            String::new()
        } else {
            format!("{left} ")
        };
        for part in right.split(" \\\\ &") {
            fill(&mut lines, &mut first, &pieces(part));
        }
    }
    let alt = format!(
        "\\begin{{aligned}}\n{}\n\\end{{aligned}}",
        lines.join(" \\\\\n")
    );
    // Only what the allowlist takes as it is (the writer wrote every piece so).
    tex::check_math(&alt).ok()?;
    Some(format!("\\kxdisplay{{\n{alt}\n}}"))
}

/// Lines of about [`DISPLAY_CHARS`] filled with pieces, each line after an `&` (the first
/// after `first`, the left side, if any), a line after the first indented by a `\quad`.
pub(super) fn fill(lines: &mut Vec<String>, first: &mut String, pieces: &[String]) {
    let mut line = String::new();
    for piece in pieces {
        if !line.is_empty() && line_len(&line) + line_len(piece) > DISPLAY_CHARS {
            lines.push(format!("{}&{line}", std::mem::take(first)));
            line = format!("\\quad {}", piece.trim_start());
        } else {
            line.push_str(piece);
        }
    }
    lines.push(format!("{}&{line}", std::mem::take(first)));
}

/// A side of a formula as the pieces a line may end after: its terms (cut before a top-level
/// `+` or `-`) and factors (after a `\,`), and a term too long for a line that ends in a
/// `\left(`…`\right)` cut inside its parentheses too (then plain ones, which may span lines).
pub(super) fn pieces(side: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (sign, term) in top_level(side, &[" + ", " - ", "\\,"]) {
        let piece = format!("{sign}{}", term.trim_end());
        match (line_len(&piece) > DISPLAY_CHARS).then(|| inside_parentheses(&piece)) {
            Some(Some(inner)) => out.extend(inner),
            _ => out.push(piece),
        }
    }
    out
}

/// `a \left( b + c \right)` (the parentheses at the top level, closing at the end) as the
/// pieces `a (b`, ` + c)`; None for any other term.
pub(super) fn inside_parentheses(term: &str) -> Option<Vec<String>> {
    let parts = top_level(term, &["\\left("]);
    let [(_, prefix), (_, rest)] = parts.as_slice() else {
        return None;
    };
    let inner = rest.strip_suffix("\\right)")?;
    // The parenthesis closed at the end is the one opened: nothing between at the top level.
    if !balanced(inner) {
        return None;
    }
    let mut inner = pieces(inner);
    let first = inner.first_mut()?;
    *first = format!("{prefix}({first}");
    inner.last_mut()?.push(')');
    Some(inner)
}

/// The command at byte `i` of `m` (a `\`): the byte after it (a control word's letters, or
/// one character after the backslash), and how it changes the nesting of `\left`…`\right`
/// and `\begin`…`\end` (+1, −1 or 0).
fn command_at(m: &str, i: usize) -> (usize, i32) {
    let b = m.as_bytes();
    let end = (i + 1..b.len())
        .find(|&k| !b[k].is_ascii_alphabetic())
        .unwrap_or(b.len());
    let opens = match &m[i + 1..end] {
        "left" | "begin" => 1,
        "right" | "end" => -1,
        _ => 0,
    };
    let next = if end == i + 1 {
        (i + 2).min(b.len())
    } else {
        end
    };
    (next, opens)
}

/// Whether braces, `\left`…`\right` and environments pair in a formula, never closing more
/// than it opened.
pub(super) fn balanced(m: &str) -> bool {
    let mut depth = 0i32;
    let b = m.as_bytes();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'\\' => {
                let (next, opens) = command_at(m, i);
                depth += opens;
                i = next;
            }
            c => {
                match c {
                    b'{' => depth += 1,
                    b'}' => depth -= 1,
                    _ => {}
                }
                i += 1;
            }
        }
        if depth < 0 {
            return false;
        }
    }
    depth == 0
}

/// A matrix `X = \begin{bmatrix}…\end{bmatrix}` (the formula ends with it, and it is at the
/// top level) of two columns or more, as its columns, each a display `\text{column }j\text{ of
/// }X = …`.
pub(super) fn matrix_columns(m: &str) -> Option<String> {
    let sides = top_level(m, &[" = "]);
    let [(_, lhs), (_, rhs)] = sides.as_slice() else {
        return None;
    };
    let inner = rhs
        .trim()
        .strip_prefix("\\begin{bmatrix}")?
        .strip_suffix("\\end{bmatrix}")?;
    if top_level(inner, &["\\end{bmatrix}"]).len() != 1 {
        return None;
    }
    let rows: Vec<Vec<String>> = (top_level(inner, &["\\\\"]).into_iter())
        .map(|(_, r)| {
            (top_level(&r, &["&"]).into_iter())
                .map(|(_, c)| c.trim().to_string())
                .collect()
        })
        .collect();
    let n = rows.first()?.len();
    if n < 2 || rows.iter().any(|r| r.len() != n) {
        return None;
    }
    let lhs = lhs.trim();
    let mut out = Vec::new();
    for j in 0..n {
        let column: Vec<&str> = rows.iter().map(|r| r[j].as_str()).collect();
        let math = format!(
            "\\text{{column {} of }}{lhs} = \\begin{{bmatrix}}\n{}\n\\end{{bmatrix}}",
            j + 1,
            column.join(" \\\\\n")
        );
        tex::check_math(&math).ok()?;
        out.push(format!("\\kxdisplay{{\n{math}\n}}"));
    }
    Some(out.join("\n"))
}

/// A formula cut at its top level (outside braces, `\left`…`\right` and environments) at
/// each of `seps`: the pieces, each with the separator before it (none before the first).
pub(super) fn top_level(m: &str, seps: &[&str]) -> Vec<(String, String)> {
    let b = m.as_bytes();
    let mut depth = 0i32;
    let mut out = Vec::new();
    let mut sep = String::new();
    let mut start = 0;
    let mut i = 0;
    while i < b.len() {
        if depth == 0
            && m.is_char_boundary(i)
            && let Some(s) = seps.iter().find(|s| m[i..].starts_with(**s))
        {
            out.push((std::mem::take(&mut sep), m[start..i].to_string()));
            sep = (*s).to_string();
            i += s.len();
            start = i;
            continue;
        }
        match b[i] {
            b'\\' => {
                let (next, opens) = command_at(m, i);
                depth += opens;
                i = next;
                continue;
            }
            b'{' => depth += 1,
            b'}' => depth -= 1,
            _ => {}
        }
        i += 1;
    }
    out.push((sep, m[start..].to_string()));
    out
}

/// A formula cut where it may break in a table's cell: after a comma or at a spacing command
/// (`\enspace`, `\quad`, `\qquad`) at its top level (outside braces, `\left`…`\right` and
/// environments), the pieces trimmed. Each piece is balanced, so each is written by the
/// escaping writer alone as the whole would be.
pub(super) fn breakable_pieces(m: &str) -> Vec<String> {
    let mut pieces = Vec::new();
    let mut depth = 0i32;
    let mut start = 0;
    let b = m.as_bytes();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'\\' => {
                let name_end = (i + 1..b.len())
                    .find(|&k| !b[k].is_ascii_alphabetic())
                    .unwrap_or(b.len());
                let name = &m[i + 1..name_end];
                match name {
                    "left" | "begin" => depth += 1,
                    "right" | "end" => depth -= 1,
                    "enspace" | "quad" | "qquad" if depth == 0 => {
                        pieces.push(m[start..i].trim().to_string());
                        start = name_end;
                    }
                    _ => {}
                }
                // A control symbol (`\{`, `\,`) is two bytes.
                i = if name.is_empty() {
                    (i + 2).min(b.len())
                } else {
                    name_end
                };
                continue;
            }
            b'{' => depth += 1,
            b'}' => depth -= 1,
            b',' if depth == 0 => {
                pieces.push(m[start..=i].trim().to_string());
                start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    pieces.push(m[start..].trim().to_string());
    pieces.retain(|p| !p.is_empty());
    // Unbalanced (a brace or group left open), or a piece the allowlist refuses alone (a `^`
    // before the cut): the formula whole, as it is.
    if depth != 0 || pieces.iter().any(|p| tex::check_math(p).is_err()) {
        return vec![m.to_string()];
    }
    pieces
}

/// A row vector transposed, `\begin{bmatrix} a & b \end{bmatrix}^{T}`, as the column vector
/// it is (narrow enough for a table's column); any other formula as it is.
pub(super) fn column_vector(m: &str) -> String {
    let t = m.trim();
    let inner = t.strip_prefix("\\begin{bmatrix}").and_then(|r| {
        (r.strip_suffix("\\end{bmatrix}^{T}")).or_else(|| r.strip_suffix("\\end{bmatrix}^T"))
    });
    match inner {
        Some(inner) if !inner.contains("\\begin") && !inner.contains("\\\\") => {
            let entries: Vec<&str> = inner.split('&').map(str::trim).collect();
            format!(
                "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
                entries.join(" \\\\ ")
            )
        }
        _ => m.to_string(),
    }
}

/// A Markdown table as a `longtable` in the small type, as wide as the line: each column as
/// wide as its longest cell asks (by its length in characters), a short column no wider than
/// it needs, the head repeated on every page the table runs over.
pub(super) fn table(align: &[Alignment], rows: &[(Vec<String>, bool)]) -> String {
    let n = align.len().max(1);
    let want: Vec<f64> = (0..n)
        .map(|c| {
            (rows.iter())
                .map(|(r, _)| r.get(c).map_or(0, |cell| visible_len(cell)))
                .max()
                .unwrap_or(0)
                .max(3) as f64
        })
        .collect();
    let share = column_shares(&want);
    let spec: String = (align.iter().zip(&share))
        .map(|(a, f)| {
            let ragged = match a {
                Alignment::Right => "\\raggedleft",
                Alignment::Center => "\\centering",
                _ => "\\raggedright",
            };
            format!(
                ">{{{ragged}\\arraybackslash}}p{{\\dimexpr {f:.3}\\linewidth-2\\tabcolsep\\relax}}"
            )
        })
        .collect();
    let mut out = format!("\n\n{{\\small\n\\begin{{longtable}}{{@{{}}{spec}@{{}}}}\n");
    for (row, head) in rows {
        out.push_str(&format!("{} \\\\\n", row.join(" & ")));
        if *head {
            // The head is repeated on each page the table runs over.
            out.push_str("\\hline\n\\endhead\n");
        }
    }
    out.push_str("\\end{longtable}\n}\n\n");
    out
}

/// The share of the line each column gets (adding up to 1, but for the rounding), from the
/// characters each asks: where all fit in a line of [`LINE_CHARS`] each gets what it asks and
/// the rest is shared out alike; else a column that asks less than an equal share of what is
/// left gets what it asks, and the others share the rest by what they ask.
pub(super) fn column_shares(want: &[f64]) -> Vec<f64> {
    let total: f64 = want.iter().sum();
    if total <= LINE_CHARS {
        let spare = (LINE_CHARS - total) / want.len() as f64;
        return want.iter().map(|w| (w + spare) / LINE_CHARS).collect();
    }
    let mut narrow = vec![false; want.len()];
    loop {
        let left: f64 = (want.iter().zip(&narrow))
            .filter(|(_, n)| **n)
            .map(|(w, _)| *w)
            .sum();
        let wide = narrow.iter().filter(|n| !**n).count();
        let fair = (LINE_CHARS - left) / wide.max(1) as f64;
        let mut changed = false;
        for (w, n) in want.iter().zip(narrow.iter_mut()) {
            if !*n && *w <= fair {
                *n = true;
                changed = true;
            }
        }
        if !changed || wide == 0 {
            let wide_total: f64 = (want.iter().zip(&narrow))
                .filter(|(_, n)| !**n)
                .map(|(w, _)| *w)
                .sum();
            let room = LINE_CHARS - left;
            return (want.iter().zip(&narrow))
                .map(|(w, n)| {
                    if *n {
                        w / LINE_CHARS
                    } else {
                        w / wide_total * room / LINE_CHARS
                    }
                })
                .collect();
        }
    }
}

/// A formula of prose longer than this (in characters printed) may break at its commas.
pub(super) const LONG_INLINE: usize = 40;

/// A word of prose longer than this (an address, a path) is hard to break: its paragraph is
/// set ragged right.
pub(super) const LONG_WORD: usize = 24;

/// About how many characters of a table's small type a line holds.
pub(super) const LINE_CHARS: f64 = 95.0;

/// About how many characters wide a cell of LaTeX prints: its widest line (a matrix's rows
/// are lines), a command one character (its name is not printed), and braces, `$`, `^`, `_`,
/// `\left` and `\right` none.
pub(super) fn visible_len(cell: &str) -> usize {
    (cell.split("\\\\").map(line_len)).max().unwrap_or(0)
}

pub(super) fn line_len(cell: &str) -> usize {
    let b = cell.as_bytes();
    let mut n = 0;
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'\\' => {
                let end = (i + 1..b.len())
                    .find(|&k| !b[k].is_ascii_alphabetic())
                    .unwrap_or(b.len());
                let name = &cell[i + 1..end];
                if !matches!(
                    name,
                    "left" | "right" | "mathrm" | "text" | "textbf" | "emph"
                ) {
                    n += 1;
                }
                i = end.max(i + 2);
                continue;
            }
            b'{' | b'}' | b'$' | b'^' | b'_' => {}
            c if (0x80..0xC0).contains(&c) => {}
            _ => n += 1,
        }
        i += 1;
    }
    n
}
