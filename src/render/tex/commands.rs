//! The allowlist of math: the commands and environments that the book's math uses and both
//! pulldown-latex (the site's MathML) and pdflatex with amsmath and amssymb typeset, and what
//! each takes.

/// What a command of [`COMMANDS`] takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A letter, a symbol, an operator, a function name or a space: no argument.
    Symbol,
    /// A delimiter: alone, or after `\left` and `\right`.
    Delimiter,
    /// `n` arguments, each math (`\frac{a}{b}`, `\hat{x}`, `\mathrm{rad}`).
    Args(u8),
    /// One argument in braces that is text, escaped as text (`\text{if }`).
    Text,
    /// `\left`, then a delimiter.
    Left,
    /// `\right`, then a delimiter, closing the last `\left`.
    Right,
    /// `\begin{…}` of an environment of [`ENVIRONMENTS`].
    Begin,
    /// `\end{…}`, closing the last `\begin`.
    End,
}

use Kind::{Args, Delimiter, Symbol};

/// Every command that user math may use, and the program's own: the TeX allowlist. Greek
/// letters, functions, operators and relations, arrows, dots, delimiters, spaces, accents, fonts,
/// fractions and roots, text, `\left`/`\right`, `\begin`/`\end`. Each is typeset by
/// pulldown-latex and by pdflatex with the preamble's packages (tests check both).
pub const COMMANDS: &[(&str, Kind)] = &[
    // Greek letters.
    ("alpha", Symbol),
    ("beta", Symbol),
    ("gamma", Symbol),
    ("delta", Symbol),
    ("epsilon", Symbol),
    ("varepsilon", Symbol),
    ("zeta", Symbol),
    ("eta", Symbol),
    ("theta", Symbol),
    ("vartheta", Symbol),
    ("iota", Symbol),
    ("kappa", Symbol),
    ("lambda", Symbol),
    ("mu", Symbol),
    ("nu", Symbol),
    ("xi", Symbol),
    ("pi", Symbol),
    ("varpi", Symbol),
    ("rho", Symbol),
    ("varrho", Symbol),
    ("sigma", Symbol),
    ("varsigma", Symbol),
    ("tau", Symbol),
    ("upsilon", Symbol),
    ("phi", Symbol),
    ("varphi", Symbol),
    ("chi", Symbol),
    ("psi", Symbol),
    ("omega", Symbol),
    ("Gamma", Symbol),
    ("Delta", Symbol),
    ("Theta", Symbol),
    ("Lambda", Symbol),
    ("Xi", Symbol),
    ("Pi", Symbol),
    ("Sigma", Symbol),
    ("Upsilon", Symbol),
    ("Phi", Symbol),
    ("Psi", Symbol),
    ("Omega", Symbol),
    // Functions.
    ("sin", Symbol),
    ("cos", Symbol),
    ("tan", Symbol),
    ("cot", Symbol),
    ("sec", Symbol),
    ("csc", Symbol),
    ("arcsin", Symbol),
    ("arccos", Symbol),
    ("arctan", Symbol),
    ("sinh", Symbol),
    ("cosh", Symbol),
    ("tanh", Symbol),
    ("exp", Symbol),
    ("ln", Symbol),
    ("log", Symbol),
    ("det", Symbol),
    ("min", Symbol),
    ("max", Symbol),
    ("lim", Symbol),
    ("arg", Symbol),
    // Operators and relations.
    ("times", Symbol),
    ("cdot", Symbol),
    ("pm", Symbol),
    ("mp", Symbol),
    ("div", Symbol),
    ("ast", Symbol),
    ("star", Symbol),
    ("circ", Symbol),
    ("bullet", Symbol),
    ("oplus", Symbol),
    ("otimes", Symbol),
    ("wedge", Symbol),
    ("vee", Symbol),
    ("cap", Symbol),
    ("cup", Symbol),
    ("setminus", Symbol),
    ("nabla", Symbol),
    ("partial", Symbol),
    ("infty", Symbol),
    ("sum", Symbol),
    ("prod", Symbol),
    ("int", Symbol),
    ("le", Symbol),
    ("leq", Symbol),
    ("ge", Symbol),
    ("geq", Symbol),
    ("ne", Symbol),
    ("neq", Symbol),
    ("approx", Symbol),
    ("equiv", Symbol),
    ("sim", Symbol),
    ("simeq", Symbol),
    ("cong", Symbol),
    ("propto", Symbol),
    ("ll", Symbol),
    ("gg", Symbol),
    ("in", Symbol),
    ("notin", Symbol),
    ("subset", Symbol),
    ("subseteq", Symbol),
    ("perp", Symbol),
    ("parallel", Symbol),
    ("mid", Symbol),
    ("angle", Symbol),
    ("surd", Symbol),
    ("checkmark", Symbol),
    ("prime", Symbol),
    ("ell", Symbol),
    ("forall", Symbol),
    ("exists", Symbol),
    ("emptyset", Symbol),
    // Arrows.
    ("to", Symbol),
    ("mapsto", Symbol),
    ("rightarrow", Symbol),
    ("leftarrow", Symbol),
    ("leftrightarrow", Symbol),
    ("Rightarrow", Symbol),
    ("Leftarrow", Symbol),
    ("Leftrightarrow", Symbol),
    ("longrightarrow", Symbol),
    ("implies", Symbol),
    ("iff", Symbol),
    // Dots.
    ("dots", Symbol),
    ("ldots", Symbol),
    ("cdots", Symbol),
    ("vdots", Symbol),
    ("ddots", Symbol),
    // Delimiters.
    ("lbrace", Delimiter),
    ("rbrace", Delimiter),
    ("langle", Delimiter),
    ("rangle", Delimiter),
    ("lvert", Delimiter),
    ("rvert", Delimiter),
    ("lVert", Delimiter),
    ("rVert", Delimiter),
    ("vert", Delimiter),
    ("Vert", Delimiter),
    ("lfloor", Delimiter),
    ("rfloor", Delimiter),
    ("lceil", Delimiter),
    ("rceil", Delimiter),
    // Spaces.
    ("quad", Symbol),
    ("qquad", Symbol),
    ("thinspace", Symbol),
    ("medspace", Symbol),
    ("thickspace", Symbol),
    ("enspace", Symbol),
    ("negthinspace", Symbol),
    // Accents.
    ("hat", Args(1)),
    ("widehat", Args(1)),
    ("bar", Args(1)),
    ("overline", Args(1)),
    ("underline", Args(1)),
    ("vec", Args(1)),
    ("dot", Args(1)),
    ("ddot", Args(1)),
    ("tilde", Args(1)),
    ("widetilde", Args(1)),
    ("overrightarrow", Args(1)),
    // Fonts (the argument is math).
    ("mathrm", Args(1)),
    ("mathit", Args(1)),
    ("mathbf", Args(1)),
    ("mathsf", Args(1)),
    ("mathtt", Args(1)),
    ("mathcal", Args(1)),
    ("mathbb", Args(1)),
    // Fractions and roots.
    ("frac", Args(2)),
    ("dfrac", Args(2)),
    ("tfrac", Args(2)),
    ("binom", Args(2)),
    ("sqrt", Args(1)),
    // Text (the argument is text, escaped).
    ("text", Kind::Text),
    ("textrm", Kind::Text),
    ("textit", Kind::Text),
    ("textbf", Kind::Text),
    ("textsf", Kind::Text),
    ("texttt", Kind::Text),
    ("operatorname", Kind::Text),
    // Structure.
    ("left", Kind::Left),
    ("right", Kind::Right),
    ("begin", Kind::Begin),
    ("end", Kind::End),
];

/// The environments `\begin{…}` may open.
pub const ENVIRONMENTS: &[&str] = &[
    "matrix", "pmatrix", "bmatrix", "Bmatrix", "vmatrix", "Vmatrix", "aligned", "gathered", "cases",
];

/// The control symbols math may use: spaces (`\,` `\:` `\;` `\!` `\ `), braces and bars shown
/// (`\{` `\}` `\|`), the specials shown (`\_` `\&` `\%` `\#` `\$`), and `\\` (a new row, in an
/// environment only).
pub const CONTROL_SYMBOLS: &[char] = &[
    ',', ':', ';', '!', ' ', '{', '}', '|', '_', '&', '%', '#', '$', '\\',
];

/// The longest `{…}` after `\begin` or `\end` read as a name.
pub(super) const MAX_NAME: usize = 64;

/// The characters that may follow `\left` and `\right` (besides `\{`, `\}`, `\|` and the
/// delimiter commands).
pub(super) const DELIMITER_CHARS: &[char] = &['(', ')', '[', ']', '.', '|', '/'];

/// What the refusals expect.
pub const EXPECTED: &str = "math written with the commands of the book: Greek letters, \\frac, \\sqrt, \\cos, \\operatorname{…}, \\left(…\\right), \\begin{bmatrix}…\\end{bmatrix}, \\cdot, \\times, \\quad, \\hat{…}, \\mathrm{…}, \\text{…} (the whole list: the guide, LaTeX, \"TeX in the LaTeX output\")";

/// The kind of an allowed command, if it is one.
pub(super) fn command(name: &str) -> Option<Kind> {
    COMMANDS.iter().find(|(n, _)| *n == name).map(|&(_, k)| k)
}

/// A use of an allowed command, as math (`\frac{x}{y}`, `a \cdot b`), for the tests that
/// typeset every command.
pub fn example(name: &str, kind: Kind) -> String {
    match kind {
        Kind::Symbol | Kind::Delimiter => format!("a \\{name} b"),
        Kind::Args(1) => format!("\\{name}{{x}}"),
        Kind::Args(_) => format!("\\{name}{{x}}{{y}}"),
        Kind::Text => format!("\\{name}{{ab}}"),
        Kind::Left | Kind::Right => "\\left( x \\right)".to_string(),
        Kind::Begin | Kind::End => "\\begin{bmatrix} a & b \\\\ c & d \\end{bmatrix}".to_string(),
    }
}
