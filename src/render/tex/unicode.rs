//! The prose's Unicode in TeX: sub- and superscript digits, Greek letters, math symbols,
//! Devanagari, and notation such as ⁰T₄ or θ₁ written as math.

/// Superscript characters and what they stand for.
pub(super) fn superscript(c: char) -> Option<char> {
    Some(match c {
        '⁰' => '0',
        '¹' => '1',
        '²' => '2',
        '³' => '3',
        '⁴' => '4',
        '⁵' => '5',
        '⁶' => '6',
        '⁷' => '7',
        '⁸' => '8',
        '⁹' => '9',
        '⁺' => '+',
        '⁻' => '-',
        'ⁱ' => 'i',
        'ⁿ' => 'n',
        'ᵀ' => 'T',
        _ => return None,
    })
}

/// Subscript characters and what they stand for.
pub(super) fn subscript(c: char) -> Option<char> {
    Some(match c {
        '₀' => '0',
        '₁' => '1',
        '₂' => '2',
        '₃' => '3',
        '₄' => '4',
        '₅' => '5',
        '₆' => '6',
        '₇' => '7',
        '₈' => '8',
        '₉' => '9',
        '₊' => '+',
        '₋' => '-',
        'ᵢ' => 'i',
        'ⱼ' => 'j',
        'ₖ' => 'k',
        'ₙ' => 'n',
        'ₐ' => 'a',
        'ₑ' => 'e',
        'ₒ' => 'o',
        'ₓ' => 'x',
        'ₕ' => 'h',
        'ₗ' => 'l',
        'ₘ' => 'm',
        'ₚ' => 'p',
        'ₛ' => 's',
        'ₜ' => 't',
        'ᵣ' => 'r',
        'ᵤ' => 'u',
        'ᵥ' => 'v',
        _ => return None,
    })
}

/// A Greek letter as its LaTeX command.
pub(super) fn greek(c: char) -> Option<&'static str> {
    Some(match c {
        'α' => "\\alpha",
        'β' => "\\beta",
        'γ' => "\\gamma",
        'δ' => "\\delta",
        'ε' => "\\varepsilon",
        'ζ' => "\\zeta",
        'η' => "\\eta",
        'θ' => "\\theta",
        'κ' => "\\kappa",
        'λ' => "\\lambda",
        'μ' => "\\mu",
        'ν' => "\\nu",
        'ξ' => "\\xi",
        'π' => "\\pi",
        'ρ' => "\\rho",
        'σ' => "\\sigma",
        'τ' => "\\tau",
        'φ' => "\\varphi",
        'ϕ' => "\\phi",
        'χ' => "\\chi",
        'ψ' => "\\psi",
        'ω' => "\\omega",
        'Γ' => "\\Gamma",
        'Δ' => "\\Delta",
        'Θ' => "\\Theta",
        'Λ' => "\\Lambda",
        'Π' => "\\Pi",
        'Σ' => "\\Sigma",
        'Φ' => "\\Phi",
        'Ψ' => "\\Psi",
        'Ω' => "\\Omega",
        _ => return None,
    })
}

/// A symbol as math (`−` is `-`, `≤` is `\le`), the same in prose (inside `$…$`) and in math.
pub(super) fn math_symbol(c: char) -> Option<&'static str> {
    Some(match c {
        '−' => "-",
        '×' => "\\times",
        '·' | '⋅' => "\\cdot",
        '≤' => "\\le",
        '≥' => "\\ge",
        '≠' => "\\ne",
        '≈' => "\\approx",
        '±' => "\\pm",
        '∓' => "\\mp",
        '√' => "\\surd",
        '∞' => "\\infty",
        '→' => "\\to",
        '←' => "\\leftarrow",
        '↦' => "\\mapsto",
        '↔' => "\\leftrightarrow",
        '⇒' => "\\Rightarrow",
        '⇔' => "\\Leftrightarrow",
        '∈' => "\\in",
        '∑' => "\\sum",
        '∏' => "\\prod",
        '∂' => "\\partial",
        '∘' => "\\circ",
        '⊥' => "\\perp",
        '‖' => "\\|",
        '∥' => "\\parallel",
        '★' => "\\star",
        '☆' => "\\star",
        '✓' | '✔' => "\\checkmark",
        '′' => "'",
        '″' => "''",
        '‴' => "'''",
        '⊗' => "\\otimes",
        '⊙' => "\\odot",
        '⊕' => "\\oplus",
        '§' => "\\S",
        '¶' => "\\P",
        '°' => "^{\\circ}",
        '∠' => "\\angle",
        '≡' => "\\equiv",
        '∝' => "\\propto",
        '…' => "\\dots",
        '⋯' => "\\cdots",
        _ => return None,
    })
}

/// Characters outside ASCII that pdflatex (UTF-8 input, the OT1 fonts) typesets as they are.
pub(super) fn text_passthrough(c: char) -> bool {
    // Latin-1 letters (OT1 composes their accents), but the eth and thorn it has no glyph for.
    let latin = matches!(c, 'À'..='ÿ') && !matches!(c, '×' | '÷' | 'Ð' | 'Þ' | 'ð' | 'þ');
    latin || matches!(c, '–' | '—' | '‘' | '’' | '“' | '”')
}

/// A combining accent over the letter before it, as the math accent it stands for (`q̇` is
/// `\dot{q}`).
pub(super) fn accent(c: char) -> Option<&'static str> {
    Some(match c {
        '\u{0307}' => "\\dot",
        '\u{0308}' => "\\ddot",
        '\u{0302}' => "\\hat",
        '\u{0303}' => "\\tilde",
        '\u{0304}' => "\\bar",
        '\u{20D7}' => "\\vec",
        _ => return None,
    })
}

pub(super) fn is_devanagari(c: char) -> bool {
    matches!(c, '\u{0900}'..='\u{097F}' | '\u{A8E0}'..='\u{A8FF}' | '\u{200C}' | '\u{200D}')
}

/// A run of prose notation starting at `i`: superscripts, a letter, subscripts, superscripts
/// (`⁰T₄` is `{}^{0}T_{4}`), or a Greek letter alone; as math text, with where it ends.
pub(super) fn notation(chars: &[char], i: usize) -> Option<(usize, String)> {
    let mut j = i;
    let mut tex = String::new();
    let pre: String = chars[j..].iter().map_while(|&c| superscript(c)).collect();
    j += pre.chars().count();
    if !pre.is_empty() {
        tex.push_str(&format!("{{}}^{{{pre}}}"));
    }
    let base = chars.get(j).copied();
    let greek_base = base.and_then(greek);
    let letter = base.is_some_and(|b| b.is_ascii_alphabetic()) || greek_base.is_some();
    let after = |k: usize| {
        chars.get(k).is_some_and(|&c| {
            subscript(c).is_some() || superscript(c).is_some() || c == '′' || accent(c).is_some()
        })
    };
    // A Latin letter is notation only with an index, a mark or an accent; a Greek letter
    // always is.
    if letter && (greek_base.is_some() || after(j + 1) || !pre.is_empty()) {
        let mut letter = match greek_base {
            Some(g) => g.to_string(),
            None => chars[j].to_string(),
        };
        j += 1;
        // Combining accents over it, innermost first (`q̈` is `\ddot{q}`).
        while let Some(a) = chars.get(j).and_then(|&c| accent(c)) {
            letter = format!("{a}{{{letter}}}");
            j += 1;
        }
        tex.push_str(&letter);
        tex.push(' ');
    } else if pre.is_empty() {
        return None;
    }
    loop {
        let sub: String = chars[j..].iter().map_while(|&c| subscript(c)).collect();
        if !sub.is_empty() {
            j += sub.chars().count();
            tex = format!("{}_{{{sub}}}", tex.trim_end());
            continue;
        }
        let sup: String = chars[j..].iter().map_while(|&c| superscript(c)).collect();
        if !sup.is_empty() {
            j += sup.chars().count();
            tex = format!("{}^{{{sup}}}", tex.trim_end());
            continue;
        }
        if chars.get(j) == Some(&'′') {
            j += 1;
            tex = format!("{}'", tex.trim_end());
            continue;
        }
        break;
    }
    Some((j, tex.trim_end().to_string()))
}
