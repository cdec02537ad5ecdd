//! A question set written out: Markdown (the questions, then the answer key with the worked
//! solution of each question, the kind's page as `solve` writes it), one standalone HTML page
//! of the same, or JSON.

use serde_json::Value;

use crate::algebra::budget::Budget;
use crate::render::templates::Templates;
use crate::solution::{Block, Lang, Msg, Words};

use super::set::{PracticeError, PracticeSet, Question};
use super::topic::Topic;
use crate::kinds::common::practice::{matrix_tex_by, tex};
use crate::kinds::kind::Shown;

/// The letter of choice `i`: a, b, c, …
pub(crate) fn letter(i: usize) -> char {
    (b'a' + (i % 26) as u8) as char
}

/// A matrix of SymPy strings, if the value is one.
fn rows(v: &Value) -> Option<Vec<Vec<String>>> {
    v.as_array()?
        .iter()
        .map(|r| {
            r.as_array()?
                .iter()
                .map(|e| e.as_str().map(str::to_string))
                .collect()
        })
        .collect()
}

/// A label's value: on the same line when it is inline, after a blank line when it starts
/// with display math (`$$` stands on its own line).
fn after_label(value: &str) -> String {
    if value.starts_with("$$") {
        format!("\n\n{value}")
    } else {
        format!(" {value}")
    }
}

/// LaTeX for inline math as a code host keeps it: no backslash before ASCII punctuation (a
/// thin space `\,` is `\thinspace`).
fn inline_safe(tex: &str) -> String {
    tex.replace("\\,", "\\thinspace ")
        .replace("\\;", "\\enspace ")
        .replace("\\!", "")
}

/// A point `(x, y)` in inline math.
fn point_tex(v: &Value, entry: fn(&str) -> String) -> String {
    let parts: Vec<String> = v
        .as_array()
        .into_iter()
        .flatten()
        .map(|e| inline_safe(&entry(e.as_str().unwrap_or(""))))
        .collect();
    format!("$({})$", parts.join(", "))
}

/// An entry of a choice in LaTeX: a decimal as it is written (`0.5`, `-1.637`: the choices of a
/// question in decimals keep one form), any other value as the pages print it.
fn choice_tex(value: &str) -> String {
    if value.contains('.') && value.parse::<f64>().is_ok() {
        value.to_string()
    } else {
        tex(value)
    }
}

/// A key value of a topic as Markdown: points inline, matrices as display math, each entry
/// written by `entry` ([`tex`], or [`choice_tex`] for a choice).
pub(crate) fn value_markdown(t: Topic, v: &Value, entry: fn(&str) -> String) -> String {
    match t.shown() {
        Shown::Points => {
            let pts: Vec<String> = v
                .as_array()
                .into_iter()
                .flatten()
                .map(|p| point_tex(p, entry))
                .collect();
            pts.join(", ")
        }
        Shown::Point => point_tex(v, entry),
        Shown::Value => format!("${}$", inline_safe(&entry(v.as_str().unwrap_or("")))),
        Shown::Joints => {
            let mut out = Vec::new();
            for s in v.as_array().into_iter().flatten() {
                let branch = s["branch"].as_str().unwrap_or("");
                let joints: Vec<String> = s["joints"]
                    .as_object()
                    .into_iter()
                    .flatten()
                    .map(|(k, x)| {
                        let name = k.strip_prefix("theta").unwrap_or(k);
                        match x.as_f64() {
                            Some(f) => format!(
                                "$\\theta_{{{name}}} = {}$ rad ($\\approx {}^{{\\circ}}$)",
                                crate::print::numbers::trimmed(f, 4),
                                crate::print::numbers::trimmed(f.to_degrees(), 2)
                            ),
                            None => format!("$\\theta_{{{name}}}$ {}", x.as_str().unwrap_or("")),
                        }
                    })
                    .collect();
                out.push(format!("{branch}: {}", joints.join(", ")));
            }
            out.join("; ")
        }
        Shown::WithDeterminant { matrix, symbol } => {
            let j = rows(&v[matrix]).map(|r| matrix_tex_by(Some(symbol), &r, entry));
            let det = v["determinant"]
                .as_str()
                .map(|d| inline_safe(&entry(d)))
                .unwrap_or_default();
            format!("{}\n\n$\\det {symbol} = {det}$", j.unwrap_or_default())
        }
        Shown::Matrix => rows(v)
            .map(|r| matrix_tex_by(None, &r, entry))
            .unwrap_or_else(|| super::value::value_text(v)),
    }
}

/// The question's statement and its choices, under a heading of `level` (`##`).
pub(crate) fn question_markdown(
    q: &Question,
    n: usize,
    level: &str,
    file: &str,
    lang: Lang,
) -> String {
    format!(
        "{level} {}\n\n{}\n{}{}",
        Words::new(Msg::PracticeQuestion)
            .with("n", n.to_string())
            .with_words("topic", Words::new(q.topic.msg()))
            .say(lang),
        q.statement.trim(),
        choices_markdown(q, lang),
        grade_markdown(q, file, lang)
    )
}

/// How a student checks an answer with `kinematex grade`: the question's problem file (to save
/// as `file`), the form of the answer file, and the command line.
pub(crate) fn grade_markdown(q: &Question, file: &str, lang: Lang) -> String {
    let answer = format!("{}-answer.toml", file.strip_suffix(".toml").unwrap_or(file));
    let (msg, form) = match &q.choices {
        Some((cs, _)) => (Msg::PracticeCheckItChoice, choice_form(cs)),
        None => (
            Msg::PracticeCheckIt,
            answer_form(q.topic.shown(), q.topic.answer_key(), &q.key),
        ),
    };
    format!(
        "\n{}\n\n```toml\n{}\n```\n\n```toml\n{}\n```\n\n```console\n$ kinematex grade {file} {answer}\n```\n",
        Words::new(msg)
            .with("file", file)
            .with("answer", answer.as_str())
            .say(lang),
        q.problem.trim_end(),
        form,
    )
}

/// The answer file of a multiple-choice question: the choices' answer tables in letter order
/// (`choices`, each line marked with its letter), then the letter to fill in.
fn choice_form(cs: &[super::choices::Choice]) -> String {
    let lines: Vec<String> = cs
        .iter()
        .enumerate()
        .map(|(i, c)| {
            format!(
                "  {},  # ({})",
                super::answer::inline_toml(&c.answer),
                letter(i)
            )
        })
        .collect();
    format!("choices = [\n{}\n]\nchoice = \"…\"", lines.join("\n"))
}

/// The answer file a student fills in for a key value of the given form: each entry `…`.
fn answer_form(shown: Shown, answer: &str, key: &Value) -> String {
    let list = |n: usize| vec!["\"…\""; n].join(", ");
    let entries = |v: &Value| v.as_array().map_or(0, Vec::len);
    let matrix = |v: &Value| {
        let r = rows(v).unwrap_or_default();
        let cols = r.first().map_or(0, Vec::len);
        let lines: Vec<String> = (0..r.len()).map(|_| format!("[{}]", list(cols))).collect();
        format!("matrix = [{}]", lines.join(",\n          "))
    };
    match shown {
        // A vector under its own key (the joint torques), written as a column on the page.
        Shown::Matrix if !matches!(answer, "matrix" | "inverse") => {
            format!("{answer} = [{}]", list(entries(key)))
        }
        Shown::Point => format!("{answer} = [{}]", list(entries(key))),
        Shown::Value => format!("{answer} = \"…\""),
        Shown::Points => match key.as_array().map(Vec::as_slice) {
            Some([one]) => format!("point = [{}]", list(entries(one))),
            _ => format!(
                "matrix = [[{0}],\n          [{0}],\n          [{0}]]",
                list(3)
            ),
        },
        Shown::Matrix => matrix(key),
        Shown::WithDeterminant { matrix: m, .. } => matrix(&key[m]),
        Shown::Joints => {
            let first = key.as_array().and_then(|s| s.first());
            let names: Vec<String> = (first.and_then(|s| s["joints"].as_object()))
                .map(|j| j.keys().map(|k| format!("{k} = \"…\"")).collect())
                .unwrap_or_default();
            let branch = first
                .and_then(|s| s["branch"].as_str())
                .unwrap_or("elbow-up");
            format!("angles = {{ {} }}\nbranch = \"{branch}\"", names.join(", "))
        }
    }
}

/// The choices of a multiple-choice question, lettered; empty for a numerical-answer one.
pub(crate) fn choices_markdown(q: &Question, lang: Lang) -> String {
    let mut out = String::new();
    if let Some((cs, _)) = &q.choices {
        out.push_str(&format!(
            "\n{}\n",
            Words::new(Msg::PracticeWhich)
                .with_words("subject", Words::new(q.topic.subject()))
                .say(lang)
        ));
        for (i, c) in cs.iter().enumerate() {
            out.push_str(&format!(
                "\n**({})**{}\n",
                letter(i),
                after_label(&value_markdown(q.topic, &c.value, choice_tex))
            ));
        }
    }
    out
}

/// The short answer of a question: the right choice and why the others are wrong, or the
/// value asked for.
pub(crate) fn answer_markdown(q: &Question, lang: Lang) -> String {
    let mut out = String::new();
    match &q.choices {
        Some((cs, right)) => {
            out.push_str(&format!(
                "{}{}\n",
                Words::new(Msg::PracticeRightChoice)
                    .with("letter", letter(*right).to_string())
                    .say(lang),
                after_label(&value_markdown(q.topic, &cs[*right].value, choice_tex))
            ));
            if let Some(exact) = &cs[*right].exact {
                out.push_str(&format!(
                    "\n{}{}\n",
                    Words::new(Msg::PracticeExactly).say(lang),
                    after_label(&value_markdown(q.topic, exact, tex))
                ));
            }
            for (i, c) in cs.iter().enumerate() {
                if let Some(name) = c.mistake {
                    let explanation = crate::grade::mistake::Mistake::from_name(name)
                        .map_or("", |m| m.explanation());
                    out.push_str(&format!(
                        "\n- {}\n",
                        Words::new(Msg::PracticeDistractor)
                            .with("letter", letter(i).to_string())
                            .with("mistake", name)
                            .with("explanation", plain(explanation))
                            .say(lang)
                    ));
                }
            }
        }
        None => {
            out.push_str(&format!(
                "{}{}\n",
                Words::new(Msg::PracticeRightValue).say(lang),
                after_label(&value_markdown(q.topic, &q.key, tex))
            ));
        }
    }
    out
}

/// A mistake's explanation as Markdown text: its characters that Markdown reads (`*`, `_`)
/// kept as text.
fn plain(s: &str) -> String {
    crate::render::markdown::md_text(s)
}

/// A worked solution's page with its headings moved down by `by` levels and its figures
/// renamed `<prefix>-<name>`, so that several pages sit in one.
pub(crate) fn worked_markdown(
    q: &Question,
    prefix: &str,
    by: usize,
    templates: &Templates,
    lang: Lang,
) -> Result<(String, Vec<(String, String)>), PracticeError> {
    let mut s = q.worked()?;
    for block in s.steps.iter_mut().flat_map(|st| &mut st.blocks) {
        if let Block::Figure { name, .. } = block {
            *name = format!("{prefix}-{name}");
        }
    }
    let figures = crate::render::site::figures(&s, lang);
    let page = templates.markdown(&s, lang);
    Ok((demote(&page, by), figures))
}

/// Markdown with every ATX heading moved down `by` levels (outside fenced code and display
/// math).
pub(crate) fn demote(md: &str, by: usize) -> String {
    let mut out = String::with_capacity(md.len() + 64);
    let mut in_math = false;
    let mut in_code = false;
    for line in md.lines() {
        let t = line.trim_start();
        if t.starts_with("```") {
            in_code = !in_code;
        } else if t == "$$" {
            in_math = !in_math;
        } else if !in_math && !in_code && line.starts_with('#') {
            out.push_str(&"#".repeat(by));
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// The Markdown of a set, and the figures of its worked solutions.
fn document(
    set: &PracticeSet,
    lang: Lang,
) -> Result<(String, Vec<(String, String)>), PracticeError> {
    let templates = Templates::builtin();
    let mut used: Vec<Topic> = Vec::new();
    for q in &set.questions {
        if !used.contains(&q.topic) {
            used.push(q.topic);
        }
    }
    let names: Vec<String> = used.iter().map(|t| Words::new(t.msg()).say(lang)).collect();
    let mut out = format!(
        "# {}\n\n{}\n",
        Words::new(Msg::PracticeTitle).say(lang),
        Words::new(Msg::PracticeIntro)
            .count("n", set.questions.len())
            .with("topics", names.join(", "))
            .with("seed", set.seed.to_string())
            .say(lang)
    );
    for (i, q) in set.questions.iter().enumerate() {
        out.push('\n');
        out.push_str(&question_markdown(
            q,
            i + 1,
            "##",
            &format!("{}.toml", q.id),
            lang,
        ));
    }
    out.push_str(&format!(
        "\n---\n\n# {}\n",
        Words::new(Msg::PracticeAnswerKey).say(lang)
    ));
    let mut figures = Vec::new();
    for (i, q) in set.questions.iter().enumerate() {
        out.push_str(&format!(
            "\n## {}\n\n{}",
            Words::new(Msg::PracticeAnswerOf)
                .with("n", (i + 1).to_string())
                .say(lang),
            answer_markdown(q, lang)
        ));
        let (page, figs) = worked_markdown(q, &q.id, 2, &templates, lang)?;
        out.push('\n');
        out.push_str(&page);
        figures.extend(figs);
    }
    Ok((out, figures))
}

/// The set as Markdown: the questions, then the answer key.
pub fn markdown(set: &PracticeSet, lang: Lang) -> Result<String, PracticeError> {
    Ok(document(set, lang)?.0)
}

/// The most bytes the HTML page of a set takes without its questions (the layout, the
/// stylesheet with its phone layout, the headings): about 11,200, measured.
pub const HTML_PAGE_BYTES: usize = 13_000;

/// The most bytes one question of a topic adds to the HTML page of a set (its statement,
/// choices, answer and worked solution as MathML, its figures inline): the largest of 1,200
/// questions of six seeds, measured, and some 15% more (a test holds every question of another
/// seed to it). A page of a set is bounded by these before anything is made.
pub fn html_question_bytes(t: Topic) -> usize {
    t.html_bytes()
}

/// Whether `count` questions on `topics` (in turn; none: every topic) fit in one HTML page
/// ([`MAX_PAGE_BYTES`]), from the bound of each question's topic: checked before a question
/// is made, so that a set too large for one page is refused at once, with the largest count
/// that fits.
///
/// [`MAX_PAGE_BYTES`]: crate::render::site::MAX_PAGE_BYTES
pub fn html_fits(topics: &[Topic], count: usize) -> Result<(), PracticeError> {
    let every = Topic::all();
    let topics = if topics.is_empty() { &every } else { topics };
    let limit = crate::render::site::MAX_PAGE_BYTES;
    let mut page = Budget::new(limit as u64);
    let fits = page.charge(HTML_PAGE_BYTES as u64).is_ok();
    let fitting = (0..count)
        .take_while(|i| {
            fits && page
                .charge(html_question_bytes(topics[i % topics.len()]) as u64)
                .is_ok()
        })
        .count();
    if fitting == count {
        return Ok(());
    }
    // The topics in the order they take turns.
    let mut used: Vec<Topic> = Vec::new();
    for t in topics {
        if !used.contains(t) {
            used.push(*t);
        }
    }
    let names: Vec<&str> = used.iter().map(|t| t.name()).collect();
    let bytes: Vec<usize> = used.iter().map(|&t| html_question_bytes(t)).collect();
    let (least, most) = (
        bytes.iter().min().copied().unwrap_or(0),
        bytes.iter().max().copied().unwrap_or(0),
    );
    Err(PracticeError {
        id: String::new(),
        problem: String::new(),
        error: format!(
            "--count {count}: the HTML page of {count} questions could pass the page limit of {limit} bytes"
        ),
        exit_code: 2,
        expected: Some(format!(
            "at most {fitting} questions with --format html ({} in turn; a question adds at most {least} to {most} bytes to the page, by its topic)",
            if used.len() == every.len() {
                "every topic".to_string()
            } else {
                names.join(", ")
            },
        )),
        hint: Some(format!(
            "ask for --count {fitting} or fewer, or write the set with --format markdown or --format json"
        )),
    })
}

/// The set as one standalone HTML page (the layout of `solve --format html`), the figures
/// inline; refused before it is written when its questions could pass the page limit
/// ([`html_fits`]).
pub fn html(set: &PracticeSet, lang: Lang) -> Result<String, PracticeError> {
    let topics: Vec<Topic> = set.questions.iter().map(|q| q.topic).collect();
    html_fits(&topics, topics.len())?;
    let (markdown, figures) = document(set, lang)?;
    crate::render::site::markdown_page(
        &Words::new(Msg::PracticeTitle).say(lang),
        markdown,
        figures,
        &Templates::builtin(),
        lang,
    )
    .map_err(|e| PracticeError {
        id: String::new(),
        problem: String::new(),
        error: e.message,
        exit_code: 2,
        expected: None,
        hint: None,
    })
}

/// The set as JSON, with the schema of the guide (Practice).
pub fn json(set: &PracticeSet) -> String {
    let mut out =
        serde_json::to_string_pretty(&super::set::set_json(set)).expect("a set serialises");
    out.push('\n');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_move_down_outside_math_and_code() {
        let md = "# T\n\n$$\n# not\n$$\n\n```\n# code\n```\n## S\n";
        assert_eq!(
            demote(md, 2),
            "### T\n\n$$\n# not\n$$\n\n```\n# code\n```\n#### S\n"
        );
    }

    #[test]
    fn letters() {
        assert_eq!((0..4).map(letter).collect::<String>(), "abcd");
    }
}
