//! Figures as SVG documents: the writers of the page model's [`Figure`]s. Deterministic text
//! (fixed precision, fixed order), so the book's figures stay byte-identical.
//!
//! Every writer draws with the same small style ([`STYLE`]), opened by [`open`]: colours only
//! through the classes `kx-ink`, `kx-faint`, `kx-grid`, `kx-accent`, `kx-accent2`,
//! `kx-accent3` (each sets `color` and `stroke`), `kx-fill` and `kx-paper` (fills), and
//! `currentColor` in the marks. The classes read CSS variables of the figure's root
//! (`--kx-ink` …) that follow the reader's colour scheme:
//! - in the HTML book (the SVG inlined) ink and paper are the page's own `--fg` and `--bg`, so
//!   a figure turns dark with the page;
//! - as a file beside a Markdown page (shown by a code host in an `<img>`, where nothing of the
//!   page applies) the fallbacks and the `prefers-color-scheme: dark` block choose them, and a
//!   paper rectangle behind the figure keeps it readable on a white or a dark page alike;
//! - in print, black on white;
//! - a renderer without CSS still draws everything in black (`currentColor`).

pub(crate) mod arm;
pub(crate) mod chart;
pub(crate) mod label;
pub mod number;
pub(crate) mod plane;
pub mod sanitise;
pub(crate) mod space;
pub mod style;
pub mod text;

pub use style::{MIN_FONT, STYLE, lint, open};

use crate::solution::figure::Figure;
use crate::solution::words::Lang;

/// A figure as an SVG document, its words in `lang`.
pub fn svg(figure: &Figure, lang: Lang) -> String {
    match figure {
        Figure::Arm(f) => arm::arm_svg(f, lang),
        Figure::Plane(f) => plane::plane_svg(f),
        Figure::Space(f) => space::space_svg(f, lang),
        Figure::Chart(f) => chart::chart_svg(f),
    }
}
