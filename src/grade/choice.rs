//! A multiple-choice answer by its letter: `choice = "b"` picks the answer table of the file's
//! `choices` (in letter order, a, b, c, …, as practice writes them under a question), and that
//! table is graded as if the student had written it out: the same verdict, the same named
//! mistake. Its entries keep their places in the file, so an error in one is located there.

use super::verdict::{AnswerFile, given_keys};
use crate::problem::diag::{Diagnostic, Source};

/// The answer to grade: the chosen table where the file answers by letter, else the file.
pub(super) fn chosen(src: &Source, a: AnswerFile) -> Result<AnswerFile, Diagnostic> {
    let Some(letter) = a.choice.as_ref() else {
        return Ok(a);
    };
    let given = given_keys(&a);
    if let Some((key, span)) = given.first() {
        return Err(src
            .error(
                span.clone(),
                format!("the answer gives both `choice` and `{key}`"),
            )
            .field(*key)
            .expected("the letter of a choice, or the answer written out, not both")
            .hint(format!(
                "remove `{key}` to answer by the letter, or `choice` to grade what you wrote"
            )));
    }
    let Some(choices) = a.choices else {
        return Err(src
            .error(
                letter.span(),
                "`choice` names a choice, but the file lists no `choices`",
            )
            .field("choice")
            .expected("a `choices` list beside `choice`: each choice's answer table, in letter order (a, b, c, …)")
            .hint("copy the question's answer form whole (it lists the choices), or write the answer out in place of `choice`"));
    };
    let n = choices.get_ref().len();
    let text = letter.get_ref();
    let letters: Vec<String> = (0..n.min(26))
        .map(|i| format!("`{}`", (b'a' + i as u8) as char))
        .collect();
    let index = match text.as_bytes() {
        [c @ b'a'..=b'z'] if usize::from(c - b'a') < n => usize::from(c - b'a'),
        _ => {
            let lower = text.to_ascii_lowercase();
            let hint =
                if lower != *text && lower.len() == 1 && letters.contains(&format!("`{lower}`")) {
                    format!("letters are written in lower case: `{lower}`")
                } else {
                    "answer with the letter of one of the question's choices".to_string()
                };
            return Err(src
                .error(
                    letter.span(),
                    format!("there is no choice `{}`", shown(text)),
                )
                .field("choice")
                .expected(if n == 0 {
                    "a `choices` list with at least one choice".to_string()
                } else {
                    format!(
                        "one of {} (the file lists {n} choice{})",
                        letters.join(", "),
                        if n == 1 { "" } else { "s" }
                    )
                })
                .hint(hint));
        }
    };
    let field = format!("choices[{}]", index + 1);
    let table = choices.into_inner().swap_remove(index);
    let span = table.span();
    let table = table.into_inner();
    if table.choice.is_some() || table.choices.is_some() {
        return Err(src
            .error(
                span,
                "a choice's answer table holds a `choice` or `choices` of its own",
            )
            .field(field)
            .expected("the answer written out: `{ matrix = [[…]] }`, `{ point = […] }`, …")
            .hint("copy the question's answer form whole"));
    }
    Ok(table)
}

/// A letter as a message shows it: control characters escaped, at most 20 characters.
fn shown(s: &str) -> String {
    let mut out: String = s.chars().take(20).flat_map(char::escape_debug).collect();
    if s.chars().count() > 20 {
        out.push('…');
    }
    out
}
