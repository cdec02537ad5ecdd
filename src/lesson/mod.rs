//! Lessons: Markdown pages of a chapter whose formulas are fenced blocks of kinematex input
//! (```` ```kinematex ````). Each block is read (`syntax`), derived and proven exactly and
//! numerically ([`derive`]), and replaced on the page by its display math (`render`); the page
//! ends with the legend of its abbreviations and a line saying what was proven. A lesson's title
//! is its first `# ` heading; its images are SVG files of its chapter folder, checked and
//! inlined like the book's generated figures.

pub(crate) mod derive;
pub(crate) mod render;
pub(crate) mod syntax;

use std::collections::BTreeSet;
use std::ops::Range;
use std::path::Path;

use pulldown_cmark::{CodeBlockKind, Event, HeadingLevel, Options, Parser, Tag, TagEnd};

use crate::algebra::budget::{self, Budget};
use crate::lesson::derive::{Derived, Deriver, Failure};
use crate::print::latex::Legend;
use crate::problem::diag::{Diagnostic, Source};
use crate::render::svg::sanitise::sanitise;
use crate::solution::{Block, Lang, Msg, Words};

/// The info string of a block of kinematex input.
pub const INFO: &str = "kinematex";

/// The largest image a lesson may embed, in bytes.
pub(crate) const MAX_IMAGE_BYTES: usize = 1 << 20;

/// The most bytes a lesson's images may come to, as written for the book (each page inlines
/// its images: the page stays well within the size of a page).
pub(crate) const MAX_FIGURES_BYTES: usize = 2 << 20;

/// A lesson read, derived, proven and written.
#[derive(Clone, Debug)]
pub struct Lesson {
    /// The lesson's title.
    pub title: String,
    /// The page: the lesson's Markdown with each block replaced by its formulas.
    pub markdown: String,
    /// `(name, svg)`: the images of the page (`name.svg`), read from its folder.
    pub figures: Vec<(String, String)>,
    /// Statements proven (a `with` is not one).
    pub statements: usize,
    /// The most samples one statement's numeric check took.
    pub samples: usize,
    /// Printed forms read back and proven.
    pub printed: usize,
}

/// Why a lesson is refused.
#[derive(Debug, thiserror::Error)]
pub enum LessonError {
    /// It cannot be read: a bad block, a missing title or image (exit 2).
    #[error("{0}")]
    Input(Diagnostic),
    /// A block does not hold (exit 1).
    #[error("{0}")]
    False(Diagnostic),
}

impl From<Diagnostic> for LessonError {
    fn from(d: Diagnostic) -> Self {
        LessonError::Input(d)
    }
}

impl From<Failure> for LessonError {
    fn from(f: Failure) -> Self {
        match f {
            Failure::Input(d) => LessonError::Input(d),
            Failure::False(d) => LessonError::False(d),
        }
    }
}

fn options() -> Options {
    Options::ENABLE_MATH | Options::ENABLE_TABLES
}

fn is_kinematex(kind: &CodeBlockKind) -> bool {
    matches!(kind, CodeBlockKind::Fenced(info) if info.split_whitespace().next() == Some(INFO))
}

/// Whether a Markdown text has at least one block of kinematex input.
pub fn has_blocks(text: &str) -> bool {
    Parser::new_ext(text, options())
        .any(|e| matches!(e, Event::Start(Tag::CodeBlock(k)) if is_kinematex(&k)))
}

/// What the page parse finds.
struct Outline {
    title: Option<String>,
    /// Each block: its whole range (fences included) and its content's ranges.
    blocks: Vec<(Range<usize>, Vec<Range<usize>>)>,
    /// Each image: its address and the range of its markup.
    images: Vec<(String, Range<usize>)>,
}

fn outline(text: &str) -> Outline {
    let mut out = Outline {
        title: None,
        blocks: Vec::new(),
        images: Vec::new(),
    };
    let mut heading: Option<String> = None;
    let mut block: Option<(Range<usize>, Vec<Range<usize>>)> = None;
    for (event, range) in Parser::new_ext(text, options()).into_offset_iter() {
        match event {
            Event::Start(Tag::Heading {
                level: HeadingLevel::H1,
                ..
            }) if out.title.is_none() => heading = Some(String::new()),
            Event::End(TagEnd::Heading(HeadingLevel::H1)) if heading.is_some() => {
                out.title = heading.take().map(|h| h.trim().to_string());
            }
            Event::Start(Tag::CodeBlock(kind)) if is_kinematex(&kind) => {
                block = Some((range, Vec::new()));
            }
            Event::End(TagEnd::CodeBlock) => {
                if let Some(b) = block.take() {
                    out.blocks.push(b);
                }
            }
            Event::Text(t) | Event::Code(t) | Event::InlineMath(t) => {
                if let Some((_, content)) = &mut block {
                    // The content as the file writes it; a block inside a list or a quote has
                    // its indentation or `>` outside the range.
                    let r = match text[range.clone()].find(t.as_ref()) {
                        Some(at) => range.start + at..range.start + at + t.len(),
                        None => range.clone(),
                    };
                    content.push(r);
                } else if let Some(h) = &mut heading {
                    h.push_str(&t);
                }
            }
            Event::Start(Tag::Image { dest_url, .. }) => {
                out.images.push((dest_url.to_string(), range));
            }
            _ => {}
        }
    }
    out
}

fn safe_name(s: &str) -> bool {
    !s.is_empty()
        && !s.starts_with('.')
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
}

/// Makes the page of a lesson: every block derived, proven and typeset. `file` names it in
/// errors; its images are read from `dir`.
pub fn lesson(file: &str, text: &str, dir: &Path, lang: Lang) -> Result<Lesson, LessonError> {
    let src = Source { file, text };
    let found = outline(text);
    let Some(title) = found.title.clone().filter(|t| !t.is_empty()) else {
        return Err(src
            .error(0..0, "a lesson needs a title: its first `# ` heading")
            .expected("a first line such as `# Rotations about the axes`")
            .into());
    };
    let figures = images(&src, &found.images, dir)?;
    // The statements' text: the file with everything outside the blocks blanked, so that
    // offsets are the file's.
    let mut masked: Vec<u8> = text
        .bytes()
        .map(|b| if b == b'\n' { b'\n' } else { b' ' })
        .collect();
    for (_, content) in &found.blocks {
        for r in content {
            masked[r.clone()].copy_from_slice(&text.as_bytes()[r.clone()]);
        }
    }
    let mut ranges = Vec::new();
    for (_, content) in &found.blocks {
        let mut block = Vec::new();
        for r in content {
            block.extend(syntax::lines(&mut masked, r.clone()));
        }
        ranges.push(block);
    }
    let masked = String::from_utf8(masked)
        .map_err(|_| Diagnostic::file(file, "the blocks are not valid UTF-8"))?;

    // One budget for the whole page: its statements, each within the limits of one formula,
    // are refused where their total runs out (the guide, Budgets and limits).
    let ((derived, audit), _) = budget::with(Budget::new(budget::LESSON_WORK), || {
        crate::print::audit::scope(|| -> Result<_, LessonError> {
            let mut deriver = Deriver::new(&src, &masked);
            let mut blocks: Vec<Vec<Derived>> = Vec::new();
            let mut lets = BTreeSet::new();
            for block in &ranges {
                deriver.end_block();
                let mut out = Vec::new();
                for range in block {
                    let st = syntax::statement(&src, &masked, range.clone())?;
                    if let syntax::Statement::Let { name, .. } = &st.statement {
                        lets.insert(name.clone());
                    }
                    out.push(deriver.statement(&st)?);
                }
                blocks.push(out);
            }
            // The page's legend, then each block in its notation.
            let mut exprs = Vec::new();
            for b in &blocks {
                render::printed(b, &mut exprs);
            }
            let legend = Legend::for_exprs(exprs);
            let rendered: Vec<String> = blocks
                .iter()
                .map(|b| render::block(b, &masked, &lets, &legend, lang))
                .collect();
            let entries = legend.entries();
            Ok((blocks, rendered, entries))
        })
    });
    let (blocks, rendered, entries) = derived?;
    if let Some(m) = audit.mismatches.first() {
        return Err(LessonError::False(Diagnostic::file(
            file,
            format!(
                "a printed formula does not read back to its value ({}): `{}`: {}",
                m.printer,
                crate::print::audit::shorten(&m.text),
                m.reason
            ),
        )));
    }

    let mut page = String::new();
    let mut at = 0;
    for ((whole, _), md) in found.blocks.iter().zip(&rendered) {
        page.push_str(&text[at..whole.start]);
        page.push_str(md);
        if !text[whole.end..].starts_with('\n') {
            page.push('\n');
        }
        at = whole.end;
    }
    page.push_str(&text[at..]);
    let mut page = page.trim_end().to_string();
    let statements = blocks
        .iter()
        .flatten()
        .filter(|d| matches!(d, Derived::Formula(_)))
        .count();
    let samples = blocks
        .iter()
        .flatten()
        .filter_map(|d| match d {
            Derived::Formula(f) => Some(f.samples),
            Derived::With(_) => None,
        })
        .max()
        .unwrap_or(0);
    if !entries.is_empty() {
        page.push_str(&format!(
            "\n\n## {}\n\n{}\n\n{}",
            Words::new(Msg::Legend).say(lang),
            Words::new(Msg::LegendIntro).say(lang),
            crate::render::markdown::block(&Block::Legend(entries), lang)
        ));
    }
    if statements > 0 {
        page.push_str("\n\n");
        page.push_str(
            &Words::new(Msg::LessonProven)
                .count("n", statements)
                .with_words("samples", Words::counted(Msg::CountSampledValues, samples))
                .say(lang),
        );
    }
    page.push('\n');
    Ok(Lesson {
        title,
        markdown: page,
        figures,
        statements,
        samples,
        printed: audit.proven,
    })
}

/// The images of a lesson: each relative `name.svg` read from `dir` (the real file inside the
/// real folder: a symbolic link out of it is refused), checked by the allowlist of
/// [`sanitise`] and written again in the figures' shared style. A drawing that is refused is
/// located in its own file.
fn images(
    src: &Source,
    list: &[(String, Range<usize>)],
    dir: &Path,
) -> Result<Vec<(String, String)>, Diagnostic> {
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let mut out: Vec<(String, String)> = Vec::new();
    let mut total = 0;
    for (url, range) in list {
        // Links out of the book are refused by the page checks, with their own message.
        if url.contains(':') || url.starts_with('/') || url.starts_with("//") {
            continue;
        }
        let expected =
            "an SVG file in the chapter folder, as ![the common normal](common-normal.svg)";
        let Some(stem) = url.strip_suffix(".svg").filter(|s| safe_name(s)) else {
            return Err(src
                .error(range.clone(), format!("the image `{url}` cannot be part of the book"))
                .expected(expected)
                .hint("a lesson's images are SVG files beside it, named with letters, digits, `-`, `_` and `.`"));
        };
        if out.iter().any(|(n, _)| n == stem) {
            continue;
        }
        let path = dir.join(url);
        if std::fs::symlink_metadata(&path).is_ok() {
            let real_dir = dir.canonicalize().map_err(|e| {
                src.error(
                    range.clone(),
                    format!("the folder of the image `{url}` cannot be read: {e}"),
                )
            })?;
            crate::render::templates::inside(&path, &real_dir).map_err(|d| {
                src.error(
                    range.clone(),
                    format!(
                        "the image `{url}` cannot be part of the book: {}",
                        d.message
                    ),
                )
                .expected(expected)
                .hint("copy the drawing into the chapter folder instead of linking to it")
            })?;
        }
        let bytes =
            crate::problem::read_bounded(&path, MAX_IMAGE_BYTES, "images").map_err(|d| {
                src.error(
                    range.clone(),
                    format!("the image `{url}` cannot be read: {}", d.message),
                )
                .expected(expected)
                .hint("put the SVG file in the chapter folder, beside the lesson")
            })?;
        let Ok(svg) = String::from_utf8(bytes) else {
            return Err(src
                .error(
                    range.clone(),
                    format!("the image `{url}` is not UTF-8 text"),
                )
                .expected(expected));
        };
        let styled = sanitise(&svg).map_err(|e| {
            let used = src.locate(range.clone());
            Source {
                file: &path.display().to_string(),
                text: &svg,
            }
            .error(
                e.range,
                format!(
                    "{} (the image at {}:{}:{})",
                    e.message, src.file, used.line, used.column
                ),
            )
            .expected(e.expected)
            .hint(e.hint)
        })?;
        total += styled.len();
        if total > MAX_FIGURES_BYTES {
            return Err(src
                .error(
                    range.clone(),
                    format!(
                        "the lesson's images come to more than {MAX_FIGURES_BYTES} bytes with `{url}`: a page inlines them all"
                    ),
                )
                .expected(format!("images of at most {MAX_FIGURES_BYTES} bytes in all, as written for the book"))
                .hint("simplify the drawings, or split the lesson"));
        }
        out.push((stem.to_string(), styled));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn page(block: &str) -> Result<Lesson, LessonError> {
        let text = format!("# T\n\n```kinematex\n{block}\n```\n");
        lesson("t.md", &text, Path::new("."), Lang::En)
    }

    #[test]
    fn the_constructors_mean_what_the_contract_says() {
        // Each a claim that must hold.
        let cases = [
            "dh(a, alpha, d, t) = Rz(t) * Tz(d) * Tx(a) * Rx(alpha)",
            "mdh(a, alpha, d, t) = Rx(alpha) * Tx(a) * Rz(t) * Tz(d)",
            "dh(a = L1, alpha = 0, d = 0, theta = q) = dh(L1, 0, 0, q)",
            "Trans(x, y, z) = Tx(x) * Ty(y) * Tz(z)",
            "H(Rz(t), [x; y; z]) = Trans(x, y, z) * Rz(t)",
            "H(Rx(t)) = Rx(t) * I4",
            "Rx(90deg) * [0; 1; 0] = [0; 0; 1]",
            "Ry(90deg) * [0; 0; 1] = [1; 0; 0]",
            "Rz(90deg) * [1; 0; 0] = [0; 1; 0]",
            "Rot2(90deg) * [1; 0; 1] = [0; 1; 1]",
            "Trans2(2, 3) * [x; y; 1] = [x + 2; y + 3; 1]",
            "Scale2(2, 3) * [x; y; 1] = [2*x; 3*y; 1]",
            "ShearX2(k) * [x; y; 1] = [x + k*y; y; 1]",
            "ShearY2(k) * [x; y; 1] = [x; y + k*x; 1]",
            "Reflect2(x) * [x; y; 1] = [x; -y; 1]",
            "Reflect2(y) * [x; y; 1] = [-x; y; 1]",
            "Reflect2(origin) * [x; y; 1] = [-x; -y; 1]",
            "Reflect2(y = x) * [x; y; 1] = [y; x; 1]",
            "Reflect2(y = -x) * [x; y; 1] = [-y; -x; 1]",
            "inv(Trans(x, y, z) * Rz(t)) = Rz(-t) * Trans(-x, -y, -z)",
            "inv(Rot2(t)) = Rot2(-t)",
            "inv(Scale2(2, k)) = Scale2(1/2, 1/k)",
            "Rx(t)^T = inv(Rx(t)) = Rx(-t)",
            "Rz(t)^2 = Rz(2*t)",
            "Rz(t)^-1 = Rz(-t)",
            "det(Rz(t)) = 1",
            "det([a, b; c, d]) = a*d - b*c",
            "2 * Rz(t) - Rz(t) = Rz(t)",
            "Rz(t) / 2 * 2 = Rz(t)",
            "I3 * Rz(t) = Rz(t) * I3",
            "cos(a)^2 + sin(a)^2 = 1",
            "sin(a + b) = sin(a)*cos(b) + cos(a)*sin(b)",
            "cos(30deg) = sqrt(3)/2",
            "3*0.8 + 2*0.6 = 3.6",
            "cos(pi/3) = 0.5",
            // Fractions are printed so that they read back as written.
            "(a + b)/2 = a/2 + b/2",
            "x/L1/L2/3 * 3 = x/L1/L2",
            "x/2/L1 * L1 = x/2",
        ];
        for case in cases {
            let l = page(case).unwrap_or_else(|e| panic!("{case}: {e}"));
            assert_eq!(l.statements, 1, "{case}");
        }
    }

    #[test]
    fn a_rotation_multiplied_with_a_transform_is_shown_lifted() {
        let l = page("Rz(t) * Tz(d)").unwrap_or_else(|e| panic!("{e}"));
        assert!(
            l.markdown.contains("c_{t} & -s_{t} & 0 & 0 \\\\\n"),
            "{}",
            l.markdown
        );
        // Without a 4×4 factor nothing is lifted.
        let l = page("Rz(t) * Rz(u) * [1, 0, 0, 0; 0, 1, 0, 0; 0, 0, 1, 0]")
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(
            l.markdown.contains("c_{t} & -s_{t} & 0 \\\\\n"),
            "{}",
            l.markdown
        );
    }

    #[test]
    fn false_claims_are_failed_checks() {
        let cases = [
            "Rz(a) * Rz(b) = Rz(a - b)",
            "Rx(a) * Ry(b) = Ry(b) * Rx(a)",
            "dh(a, alpha, d, t) = mdh(a, alpha, d, t)",
            "Rot2(90deg) * [1; 0; 1] = [0; -1; 1]",
            "cos(30deg) = 0.866",
            "3*0.8 + 2*0.6 = 3.5",
            "Rz(t) = Rz(t) = Rz(-t)",
        ];
        for case in cases {
            match page(case) {
                Err(LessonError::False(d)) => {
                    assert!(d.message.contains("the claim is false"), "{case}: {d}");
                    assert_eq!(
                        d.at.as_ref().map(|a| (a.line, a.column)),
                        Some((4, 1)),
                        "{case}"
                    );
                }
                other => panic!("{case}: {other:?}"),
            }
        }
    }

    #[test]
    fn with_substitutes_until_the_next_with_or_the_block_end() {
        let l = page("with a = 90deg\nRz(a) * [1; 0; 0] = [0; 1; 0]\nwith a = 0deg\nRz(a) = I3")
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(l.statements, 2);
        // The next block has no `with`: `a` is a symbol again.
        let text = "# T\n\n```kinematex\nwith a = 0deg\nRz(a) = I3\n```\n\n```kinematex\nRz(a) = I3\n```\n";
        assert!(matches!(
            lesson("t.md", text, Path::new("."), Lang::En),
            Err(LessonError::False(_))
        ));
        // `θ1` is the symbol `theta1`.
        assert!(page("with θ1 = 90deg\nRz(theta1) = Rz(90deg)").is_ok());
        // A value with a symbol in it is refused.
        assert!(matches!(
            page("with a = b\nRz(a)"),
            Err(LessonError::Input(_))
        ));
    }

    /// The display math of a one-statement block, squeezed of spacing.
    fn shown(block: &str) -> String {
        let l = page(block).unwrap_or_else(|e| panic!("{block}: {e}"));
        let start = l.markdown.find("$$").expect("display math");
        let end = l.markdown.rfind("$$").expect("display math");
        l.markdown[start + 2..end]
            .replace("\\,", "")
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// How many sides a display formula has (`=` and `\approx` outside braces).
    fn sides(tex: &str) -> Vec<String> {
        let mut parts = vec![String::new()];
        let mut depth = 0i32;
        let body = tex.replace("\\approx", "=").replace('&', "");
        for c in body.chars() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                _ => {}
            }
            if c == '=' && depth == 0 {
                parts.push(String::new());
            } else {
                parts.last_mut().unwrap().push(c);
            }
        }
        parts
            .iter()
            .map(|p| {
                p.replace("\\begin{aligned}", "")
                    .replace("\\end{aligned}", "")
                    .trim()
                    .trim_end_matches("\\\\")
                    .trim()
                    .chars()
                    .filter(|c| !c.is_whitespace())
                    .collect()
            })
            .collect()
    }

    #[test]
    fn a_true_zero_computed_as_rounding_noise_holds() {
        // det(J) of the 2R arm at θ2 = 0 is exactly 0; in floating point it is about 1e-16.
        let jacobian = "let J = [-L1*sin(theta1) - L2*sin(theta1 + theta2), -L2*sin(theta1 + theta2); \\\n  L1*cos(theta1) + L2*cos(theta1 + theta2), L2*cos(theta1 + theta2)]";
        for claim in ["det(J) = 0", "det(J) = L1*L2*sin(theta2)"] {
            let block = format!("{jacobian}\nwith theta2 = 0\n{claim}");
            page(&block).unwrap_or_else(|e| panic!("{claim}: {e}"));
        }
        for claim in [
            "Rz(90deg) * [1; 0; 0] - [0; 1; 0] = [0; 0; 0]",
            "cos(90deg) = 0",
        ] {
            page(claim).unwrap_or_else(|e| panic!("{claim}: {e}"));
        }
        // Still false when it is not 0.
        let block = format!("{jacobian}\nwith theta2 = 1deg\ndet(J) = 0");
        assert!(matches!(page(&block), Err(LessonError::False(_))));
        assert!(matches!(
            page("cos(89.9999deg) = 0"),
            Err(LessonError::False(_))
        ));
    }

    #[test]
    fn no_side_repeats_its_neighbour_or_a_written_side() {
        // The engine's closed form is left out where a written side says it.
        let worked = shown(
            "with L1 = 2, L2 = 1, theta1 = 30deg\nL1*cos(theta1) + L2*cos(90deg) = 2*(sqrt(3)/2) + 1*0 = sqrt(3)",
        );
        let s = sides(&worked);
        assert_eq!(
            s.iter().filter(|x| *x == "\\sqrt{3}").count(),
            1,
            "{worked}"
        );
        for pair in s.windows(2) {
            assert_ne!(pair[0], pair[1], "{worked}");
        }
        // A literal's written-out factors are the literal: not written twice.
        let literal = shown("[1, a; 0, 1] * [x; y]");
        assert_eq!(sides(&literal).len(), 2, "{literal}");
        let literal = shown("[1, a; 0, 1] * [x; y] = [x + a*y; y]");
        assert_eq!(sides(&literal).len(), 3, "{literal}");
        // A constructor's are not: they are written out, then the result.
        let product = shown("Rot2(t) * [x; y; 1]");
        assert_eq!(sides(&product).len(), 3, "{product}");
    }

    #[test]
    fn a_rotation_next_to_a_4x4_is_written_out_lifted() {
        let tex = shown("Rz(t) * Tz(d)");
        let s = sides(&tex);
        assert_eq!(s.len(), 3, "{tex}");
        // Two 4×4 matrices written out: each has 4 rows, so 3 row breaks inside it.
        let factors = &s[1];
        let matrices: Vec<&str> = factors
            .split("\\end{bmatrix}")
            .filter(|m| m.contains("bmatrix"))
            .collect();
        assert_eq!(matrices.len(), 2, "{tex}");
        for m in matrices {
            assert_eq!(m.matches("\\\\").count(), 3, "{m}");
        }
        // A 2D product stays 3×3.
        let tex = shown("Rot2(t) * Trans2(a, b)");
        let s = sides(&tex);
        assert_eq!(s[1].matches("\\\\").count(), 4, "{tex}");
    }
}
