//! The LaTeX writer: any text written as a formula, as text and as a page of Markdown. What it
//! writes must hold no forbidden construct, as `kinematex::render::tex::audit` reads it with a
//! tokenizer of its own: no command outside the allowlist, no `^^`, braces paired, no unescaped
//! special in text. A formula the allowlist accepts is written as it is. A panic, a hang or
//! running out of memory is a finding too.
#![no_main]

use kinematex::render::tex::{Context, audit, check_math, math_string, text_string};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(src) = std::str::from_utf8(data) else {
        return;
    };
    let math = math_string(src);
    if let Err(e) = audit(&math, Context::Math) {
        panic!("as math {src:?} → {math:?}: {e}");
    }
    // Accepted ASCII math is written unchanged, but for what the writer tidies (a carriage
    // return is a space, a blank line is left out) and the arguments of text commands
    // (`\text{…}`, `\textrm{…}`, `\operatorname{…}`), which are escaped.
    let lines: Vec<&str> = src.split('\n').collect();
    let blank = lines.len() > 2
        && lines[1..lines.len() - 1]
            .iter()
            .any(|l| l.trim().is_empty());
    let text_command = src.contains("\\text") || src.contains("\\operatorname");
    let tidy = src.is_ascii() && !src.contains('\r') && !blank && !text_command;
    if tidy && check_math(src).is_ok() {
        assert_eq!(math, src, "accepted math written otherwise");
    }
    let text = text_string(src);
    if let Err(e) = audit(&text, Context::Text) {
        panic!("as text {src:?} → {text:?}: {e}");
    }
    if let Ok(page) = kinematex::render::latex::page(src, &|_| None)
        && let Err(e) = audit(&page, Context::Page)
    {
        panic!("as a page {src:?} → {page:?}: {e}");
    }
});
