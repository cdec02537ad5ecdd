//! What a phone needs of a page: wide tables stacked as cards, and the Hindi marked as such
//! for its font.

use pulldown_cmark::{CowStr, Event, Tag, TagEnd, html};

/// A table is stacked on a phone when it has at least this many columns …
const STACK_COLUMNS: usize = 3;
/// … and the widest text of each column, plus [`CELL_PADDING`] a column, adds up to more
/// characters than this. Measured on the book at 390 px: every table under it is narrower
/// than 300 px, where the column is 349 px; the tables over it are wider, or nearly.
const STACK_WIDTH: usize = 32;
/// A cell's padding and borders, in characters.
const CELL_PADDING: usize = 3;

/// Whether a table is stacked on narrow screens (each row a card, each cell under its column's
/// header), and the table's events with the labels that stacking shows: a stacked table's
/// body cells start with their header's contents (`<span class="cell-label">`, shown only on
/// a narrow screen) and hold their own in `<span class="cell-value">`. `table`: the events
/// from the table's start to its end.
pub(super) fn stacked(table: Vec<Event<'_>>) -> (bool, Vec<Event<'_>>) {
    // The HTML of every cell's contents, by row (the head first).
    let mut rows: Vec<Vec<String>> = Vec::new();
    let mut cell: Option<Vec<Event<'_>>> = None;
    for e in &table {
        match e {
            Event::Start(Tag::TableHead | Tag::TableRow) => rows.push(Vec::new()),
            Event::Start(Tag::TableCell) => cell = Some(Vec::new()),
            Event::End(TagEnd::TableCell) => {
                let mut html_out = String::new();
                html::push_html(&mut html_out, cell.take().unwrap_or_default().into_iter());
                if let Some(row) = rows.last_mut() {
                    row.push(html_out);
                }
            }
            e => {
                if let Some(c) = cell.as_mut() {
                    c.push(e.clone());
                }
            }
        }
    }
    let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
    let width: usize = (0..columns)
        .map(|k| {
            let widest = rows
                .iter()
                .filter_map(|r| r.get(k))
                .map(|c| visible_length(c))
                .max()
                .unwrap_or(0);
            widest + CELL_PADDING
        })
        .sum();
    if columns < STACK_COLUMNS || width <= STACK_WIDTH {
        return (false, table);
    }
    let head = rows.first().cloned().unwrap_or_default();
    let mut out = Vec::with_capacity(table.len() + 4 * rows.len() * columns);
    let (mut in_head, mut k) = (false, 0);
    for e in table {
        match &e {
            Event::Start(Tag::TableHead) => in_head = true,
            Event::End(TagEnd::TableHead) => in_head = false,
            Event::Start(Tag::TableRow) => k = 0,
            Event::Start(Tag::TableCell) if !in_head => {
                let label = head.get(k).map_or("", String::as_str);
                k += 1;
                out.push(e);
                out.push(Event::InlineHtml(CowStr::from(format!(
                    "<span class=\"cell-label\">{label}</span><span class=\"cell-value\">"
                ))));
                continue;
            }
            Event::End(TagEnd::TableCell) if !in_head => {
                out.push(Event::InlineHtml(CowStr::from("</span>")));
            }
            _ => {}
        }
        out.push(e);
    }
    (true, out)
}

/// A character of Devanagari (its block, Devanagari Extended, the Vedic Extensions): the
/// site's Devanagari font covers these (`unicode-range` of its `@font-face`).
fn is_devanagari(c: char) -> bool {
    matches!(c, '\u{0900}'..='\u{097F}' | '\u{A8E0}'..='\u{A8FF}' | '\u{1CD0}'..='\u{1CFF}')
}

/// Runs of Devanagari in the text (words, and the spaces and joiners between them) marked as
/// Hindi, `<span lang="hi">`: the language for the reader's tools (speech, hyphenation), the
/// stylesheet's Devanagari font by `:lang(hi)`. Image descriptions and code are left as
/// written.
pub(super) fn hindi_spans(events: Vec<Event<'_>>) -> Vec<Event<'_>> {
    let mut out = Vec::with_capacity(events.len());
    let (mut in_image, mut in_code) = (0usize, false);
    for e in events {
        match &e {
            Event::Start(Tag::Image { .. }) => in_image += 1,
            Event::End(TagEnd::Image) => in_image -= 1,
            Event::Start(Tag::CodeBlock(_)) => in_code = true,
            Event::End(TagEnd::CodeBlock) => in_code = false,
            _ => {}
        }
        let text = match &e {
            Event::Text(t) if in_image == 0 && !in_code && t.chars().any(is_devanagari) => t,
            _ => {
                out.push(e);
                continue;
            }
        };
        let chars: Vec<(usize, char)> = text.char_indices().collect();
        let (mut i, mut plain_from) = (0, 0);
        while i < chars.len() {
            if !is_devanagari(chars[i].1) {
                i += 1;
                continue;
            }
            // The run goes on over spaces and joiners that a Devanagari letter follows.
            let mut j = i + 1;
            let mut last = i;
            while j < chars.len() {
                let c = chars[j].1;
                if is_devanagari(c) {
                    last = j;
                } else if !matches!(c, ' ' | '\u{200C}' | '\u{200D}') {
                    break;
                }
                j += 1;
            }
            let (from, to) = (chars[i].0, chars[last].0 + chars[last].1.len_utf8());
            if from > plain_from {
                out.push(Event::Text(CowStr::from(
                    text[plain_from..from].to_string(),
                )));
            }
            out.push(Event::InlineHtml(CowStr::from(format!(
                "<span lang=\"hi\">{}</span>",
                escape_text(&text[from..to])
            ))));
            plain_from = to;
            i = last + 1;
        }
        if plain_from < text.len() {
            out.push(Event::Text(CowStr::from(text[plain_from..].to_string())));
        }
    }
    out
}

/// The characters of `MathML` that are shown (its text, without the markup).
pub(super) fn visible_length(mathml: &str) -> usize {
    let mut in_tag = false;
    mathml
        .chars()
        .filter(|&c| {
            match c {
                '<' => in_tag = true,
                '>' => {
                    in_tag = false;
                    return false;
                }
                _ => {}
            }
            !in_tag
        })
        .count()
}

/// Text for HTML: `&`, `<`, `>` and `"` escaped.
pub(super) fn escape_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}
