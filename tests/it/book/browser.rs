//! Headless Chromium opens the built site: it saves screenshots (for a human to look at), and a
//! probe script injected into a copy of a page measures the layout, which the test checks:
//! matrices laid out as tables between stretched brackets, the math font and the stylesheet
//! loaded, the sidebar beside the text, previous/next present, and no console messages. On a
//! phone (390 px) every figure's label is 11 px or more, every table cell is in view, formulas
//! side by side wrap, and the Hindi is set in the shipped Devanagari font.
//!
//! Each test starts one Chromium and drives it over the DevTools protocol ([`super::devtools`]):
//! the pages, the screenshots (light and dark, as `prefers-color-scheme`) and the print are
//! taken in that one browser, which starts once instead of once a picture.
//!
//! Without Chromium the test says so and is skipped; with the environment variable `CI` set,
//! a missing Chromium fails it (`.ci/run` installs Debian's `chromium`).

use std::path::{Path, PathBuf};

use super::bundled;
use super::devtools::Browser;
use crate::common::require_or_skip;

/// Measures the page after the fonts are in, and appends the verdict as JSON in a `<pre>`.
const PROBE: &str = r#"<script nonce="kx-probe">
(async () => {
  const out = { errors: [], matrices: 0 };
  const fail = (m) => out.errors.push(m);
  try {
    await document.fonts.load('16px "Latin Modern Math"');
    await document.fonts.ready;
    const sheets = [...document.querySelectorAll('link[rel=stylesheet]')];
    if (!sheets.length || !sheets.every((l) => l.sheet)) fail("stylesheet not loaded");
    const faces = [...document.fonts].filter((f) => f.family.replace(/"/g, "") === "Latin Modern Math");
    if (!faces.some((f) => f.status === "loaded")) fail("math font not loaded: " + faces.map((f) => f.status));
    // local() may have found an installed copy; the shipped file must load as well.
    try {
      const url = new URL("fonts/latinmodern-math.otf", sheets[0].href);
      await new FontFace("kx-shipped-font", `url(${url})`).load();
    } catch (e) {
      fail("the shipped math font does not load: " + e);
    }
    const math = document.querySelector("math");
    if (!math || !getComputedStyle(math).fontFamily.includes("Latin Modern Math")) fail("math font not selected");
    [...document.querySelectorAll("math mtable")].forEach((t, k) => {
      const tb = t.getBoundingClientRect();
      const rows = [...t.children].filter((r) => r.localName === "mtr");
      let bottom = -Infinity;
      for (const r of rows) {
        const rb = r.getBoundingClientRect();
        if (rb.top < bottom - 0.5) fail(`table ${k}: rows overlap`);
        bottom = rb.bottom;
        let right = -Infinity;
        for (const c of r.children) {
          const cb = c.getBoundingClientRect();
          if (cb.left < right - 0.5 || Math.abs(cb.top - rb.top) > 1) fail(`table ${k}: cells not in a row`);
          right = cb.right;
        }
      }
      if (rows.length > 1 && tb.height < rows.length * 10) fail(`table ${k}: ${rows.length} rows in ${tb.height}px`);
      const fence = t.parentElement;
      const open = fence.firstElementChild, close = fence.lastElementChild;
      if (open.localName === "mo" && open.textContent === "[" && close.textContent === "]") {
        const lh = open.getBoundingClientRect().height, rh = close.getBoundingClientRect().height;
        if (lh < 0.9 * tb.height || rh < 0.9 * tb.height) fail(`matrix ${k}: brackets ${lh}/${rh}px for ${tb.height}px`);
        out.matrices += 1;
      }
    });
    const side = document.querySelector("nav.sidebar"), main = document.querySelector("main");
    if (!side) fail("no sidebar");
    else {
      const s = side.getBoundingClientRect(), m = main.getBoundingClientRect();
      if (s.width < 150 || s.left !== 0 || m.left < s.right - 1) fail("the sidebar is not beside the text");
      const active = document.querySelector(".sidebar .active a");
      out.active = active && active.getAttribute("href");
    }
    out.prevnext = [...document.querySelectorAll("nav.prevnext a")].map((a) => a.rel);
  } catch (e) {
    fail("probe: " + e);
  }
  const pre = document.createElement("pre");
  pre.id = "kx-probe";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>
"#;

/// The start of the Content-Security-Policy every page carries.
pub(super) const CSP_META: &str = "<meta http-equiv=\"Content-Security-Policy\" content=\"";

/// The smallest a figure's label may be shown on a phone, in CSS pixels.
const MIN_LABEL_PX: f64 = 11.0;

/// The widths the layout is checked at: a phone, a laptop, a wide desktop screen.
const WIDTHS: [u32; 3] = [390, 1280, 1920];

/// A page of the test's own (never shipped) that opens every page of the site in a frame of
/// each width and measures it from outside, so the book's pages stay free of script. Chromium
/// lets a `file:` page read its frames only with `--allow-file-access-from-files`. `PAGES` and
/// `WIDTHS` are filled in by the test.
const LAYOUT_HARNESS: &str = r##"<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>layout</title></head><body style="margin:0">
<script>
(async () => {
  const pages = PAGES, widths = WIDTHS, MIN_LABEL = MIN_LABEL_PX;
  const out = { errors: [], measured: 0, scrolling: [], labels: 0, smallestLabel: Infinity, cells: 0, stacked: 0, sideBySide: 0, hindi: 0 };
  const fail = (m) => out.errors.push(m);
  const describe = (el) => `<${el.localName}${el.id ? "#" + el.id : ""}${el.className && typeof el.className === "string" ? "." + el.className.trim().split(/\s+/).join(".") : ""}>`;
  // Each page is loaded once and measured at every width in turn: the frame's width is its
  // viewport's, and the page is laid out again for each, its media queries with it.
  for (const page of pages) {
    const frame = document.createElement("iframe");
    try {
      // Out of the harness's view: laid out and measured, never painted.
      frame.style.cssText = `width:${widths[0]}px;height:900px;border:0;display:block;position:absolute;left:-30000px;top:0`;
      const loaded = new Promise((r) => (frame.onload = r));
      frame.src = page;
      document.body.appendChild(frame);
      await loaded;
    } catch (e) {
      fail(`${page}: probe: ${e}`);
      frame.remove();
      continue;
    }
    for (const w of widths) {
    const at = `${page} at ${w}px`;
    try {
      frame.style.width = `${w}px`;
      const doc = frame.contentDocument, win = frame.contentWindow;
      // Laid out at the width: a font the layout needs now (and did not before) starts loading.
      void doc.documentElement.offsetWidth;
      if (w === widths[0] || doc.fonts.status !== "loaded") await doc.fonts.ready;
      const root = doc.documentElement;
      // The page itself never scrolls sideways.
      if (root.clientWidth !== w) fail(`${at}: the viewport is ${root.clientWidth}px wide`);
      if (root.scrollWidth > root.clientWidth) fail(`${at}: the page scrolls sideways (${root.scrollWidth}px for ${root.clientWidth}px)`);
      const main = doc.querySelector("main");
      if (!main) { fail(`${at}: no <main>`); continue; }
      // Nothing is wider than its box unless the box scrolls and shows it (the cue), or the
      // element sits inside such a box. What sits inside a box is fine whatever its width, so
      // only the rest is measured: the elements outside every box, and the boxes themselves.
      const measured = [main, ...main.querySelectorAll(":not(.scroll *), .scroll .scroll")];
      for (const el of measured) {
        if (el.clientWidth === 0 || el.scrollWidth <= el.clientWidth + 1) continue;
        const box = el.closest(".scroll");
        if (box === el) {
          const cs = win.getComputedStyle(el);
          if (!["auto", "scroll"].includes(cs.overflowX)) fail(`${at}: ${describe(el)} is cut (overflow-x ${cs.overflowX})`);
          if (!cs.backgroundImage.includes("gradient")) fail(`${at}: ${describe(el)} scrolls without a shadow cue`);
          out.scrolling.push(`${at}: ${describe(el)} ${el.scrollWidth}/${el.clientWidth}px`);
        } else if (!box) {
          fail(`${at}: ${describe(el)} is ${el.scrollWidth}px wide in ${el.clientWidth}px, clipped or spilling without a scroll cue: "${el.textContent.slice(0, 80)}"`);
        }
      }
      // The skip link is the first thing a keyboard reaches, hidden until focused.
      const first = doc.querySelector("a[href], button, input, select, textarea, summary, [tabindex]");
      if (!first || !first.classList.contains("skip-link") || first.getAttribute("href") !== "#page") fail(`${at}: the first focusable element is ${first && describe(first)}, not the skip link`);
      else if (doc.getElementById("page") !== main) fail(`${at}: the skip link's target is not the page`);
      else {
        if (first.getBoundingClientRect().bottom > 0) fail(`${at}: the skip link shows before it is focused`);
        first.focus();
        if (first.getBoundingClientRect().top < 0) fail(`${at}: the focused skip link is not shown`);
        first.blur();
      }
      const nav = doc.querySelector("nav.sidebar"), title = main.querySelector("h1");
      if (!nav || !title) fail(`${at}: no sidebar or no title`);
      else if (w < 800) {
        // A phone: the title first, in the first screen; the contents after the page,
        // linked from the top bar.
        const t = title.getBoundingClientRect(), n = nav.getBoundingClientRect();
        if (t.top > 300 || n.top < t.bottom) fail(`${at}: the title (at ${t.top}px) does not come first (the contents at ${n.top}px)`);
        const to = doc.querySelector(".topbar a[href='#contents']");
        if (!to || to.getBoundingClientRect().height === 0 || nav.id !== "contents") fail(`${at}: no visible link to the contents`);
        // Every label of every figure is readable: its font size times the figure's scale.
        for (const t of main.querySelectorAll("svg text, svg tspan")) {
          if (!t.textContent.trim()) continue;
          const m = t.getScreenCTM();
          const px = parseFloat(win.getComputedStyle(t).fontSize) * (m ? Math.hypot(m.a, m.b) : 1);
          out.labels += 1;
          if (px < out.smallestLabel) out.smallestLabel = px;
          if (px < MIN_LABEL - 0.01) fail(`${at}: a figure's label "${t.textContent.slice(0, 20)}" is ${px.toFixed(1)}px`);
        }
        // Every cell of every table is in view (a wide table's rows are stacked as cards).
        for (const c of main.querySelectorAll("td, th")) {
          const r = c.getBoundingClientRect();
          if (r.width === 0) continue;
          out.cells += 1;
          if (r.right > root.clientWidth + 0.5) fail(`${at}: a table cell ends at ${r.right.toFixed(0)}px: "${c.textContent.slice(0, 40)}"`);
        }
        out.stacked += main.querySelectorAll(".stack").length;
        // Formulas side by side wrap: each that fits the column is in view without scrolling.
        for (const f of main.querySelectorAll(".math-row > math")) {
          const r = f.getBoundingClientRect(), box = f.closest(".scroll").getBoundingClientRect();
          out.sideBySide += 1;
          if (r.width <= box.width && r.right > box.right + 0.5) fail(`${at}: a formula beside another is out of view (${r.left.toFixed(0)}–${r.right.toFixed(0)}px, its box to ${box.right.toFixed(0)}px)`);
        }
        // The Hindi is set in the shipped Devanagari font.
        const hindi = [...doc.querySelectorAll("[lang=hi]")];
        if (hindi.length) {
          const faces = [...doc.fonts].filter((f) => f.family.replace(/"/g, "") === "Kinematex Devanagari");
          const text = hindi.map((h) => h.textContent).join("");
          if (!faces.some((f) => f.status === "loaded")) fail(`${at}: the Devanagari font is not loaded: ${faces.map((f) => f.status)}`);
          else if (!doc.fonts.check('16px "Kinematex Devanagari"', text)) fail(`${at}: the Devanagari font does not cover "${text}"`);
          else if (!win.getComputedStyle(hindi[0]).fontFamily.startsWith('"Kinematex Devanagari"')) fail(`${at}: the Hindi is not set in the Devanagari font`);
          else out.hindi += 1;
        }
      } else {
        const s = nav.getBoundingClientRect(), m = main.getBoundingClientRect();
        if (s.left !== 0 || s.width < 150 || m.left < s.right - 1) fail(`${at}: the sidebar is not beside the text`);
        const bar = doc.querySelector(".topbar");
        if (bar && bar.getBoundingClientRect().height > 0) fail(`${at}: the top bar shows on a wide screen`);
        // Prose keeps its measure; display math and tables may use the whole width.
        const p = main.querySelector(":scope > p"), box = main.querySelector(":scope > .scroll");
        if (p && box && w >= 1920 && box.clientWidth < p.clientWidth + 200) fail(`${at}: wide content is held to the prose width (${box.clientWidth}px, prose ${p.clientWidth}px)`);
        if (p && p.clientWidth > 900) fail(`${at}: prose lines are ${p.clientWidth}px long`);
      }
      out.measured += 1;
    } catch (e) {
      fail(`${at}: probe: ${e}`);
    }
    }
    frame.remove();
  }
  const pre = document.createElement("pre");
  pre.id = "kx-probe";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>
</body></html>
"##;

/// Chromium, if installed.
pub(crate) fn chromium() -> Option<PathBuf> {
    let fixed = PathBuf::from("/usr/bin/chromium");
    if fixed.is_file() {
        return Some(fixed);
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .flat_map(|d| ["chromium", "chromium-browser"].map(|n| d.join(n)))
        .find(|p| p.is_file())
}

/// The probe's verdict on a page of the site, opened in `browser` on a laptop's screen.
fn probe(browser: &mut Browser, site: &Path, page: &str) -> serde_json::Value {
    let html = std::fs::read_to_string(site.join(page)).expect("the page");
    let copy = site.join(page.replace(".html", ".probe.html"));
    // The page runs no script (its Content-Security-Policy says so): the probe's copy lets
    // the probe alone run, by its nonce, and keeps the rest of the policy, so the stylesheet
    // and the font are measured as they load under it.
    assert!(
        html.contains(CSP_META),
        "{page}: no Content-Security-Policy"
    );
    let html = html.replacen(
        CSP_META,
        &format!("{CSP_META}script-src &#39;nonce-kx-probe&#39;; "),
        1,
    );
    std::fs::write(
        &copy,
        html.replacen("</body>", &format!("{PROBE}</body>"), 1),
    )
    .expect("written");
    browser.open(&copy, 1280, 1600, false);
    verdict(page, &browser.wait_for_text("kx-probe"))
}

/// The JSON a probe or the harness wrote into the page.
fn verdict(page: &str, json: &str) -> serde_json::Value {
    serde_json::from_str(json).unwrap_or_else(|e| panic!("{page}: {e}: {json}"))
}

/// Fails the test on console messages, which Chromium logged for any page it opened.
fn assert_quiet(console: &[String]) {
    assert!(
        console.is_empty(),
        "console messages:\n{}",
        console.join("\n")
    );
}

/// The layout of every page of the site at every width in [`WIDTHS`], measured by the harness.
fn layout_report(browser: &mut Browser, site: &Path) -> (usize, serde_json::Value) {
    let mut pages: Vec<String> = super::read_tree(site)
        .into_keys()
        .filter(|p| p.ends_with(".html") && !p.contains(".probe."))
        .collect();
    pages.sort();
    let harness = site.join("layout.probe.html");
    std::fs::write(
        &harness,
        LAYOUT_HARNESS
            .replacen("PAGES", &serde_json::to_string(&pages).unwrap(), 1)
            .replacen("WIDTHS", &serde_json::to_string(&WIDTHS).unwrap(), 1)
            .replacen("MIN_LABEL_PX", &MIN_LABEL_PX.to_string(), 1),
    )
    .expect("written");
    browser.open(&harness, 2000, 1000, false);
    let report = browser.wait_for_text("kx-probe");
    (pages.len(), verdict("the layout harness", &report))
}

/// Screenshots a student would look at: the SCARA, PUMA and 2R inverse kinematics pages, light
/// and dark, on a phone and a laptop (the window's height is the picture's).
const SHOTS: &[(&str, &str)] = &[
    ("dh/scara.html", "scara"),
    ("robots/00-the-robot-library.html", "robot-library"),
    (
        "rotations/00-the-principal-rotations.html",
        "principal-rotations",
    ),
    ("robots/41-puma560-modified.html", "41-puma560-modified"),
    ("kinematics/02-ik-2r-notes.html", "ik-2r"),
];

#[test]
fn chromium_lays_out_every_page_at_every_width() {
    let Some(exe) = chromium() else {
        require_or_skip(
            "Chromium",
            "chromium_lays_out_every_page_at_every_width: no Chromium at /usr/bin/chromium or on \
             PATH",
        );
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    bundled().write_to(&out);
    let site = out.join("html");

    let mut browser = Browser::launch(&exe, &["--allow-file-access-from-files"]);
    let (pages, report) = layout_report(&mut browser, &site);
    assert_eq!(report["errors"], serde_json::json!([]), "{report:#}");
    assert_eq!(
        report["measured"].as_u64(),
        Some((pages * WIDTHS.len()) as u64),
        "{report}"
    );
    // The checks saw wide content: some boxes do scroll on a phone, and the measurement of
    // those boxes is not vacuous.
    let scrolling = report["scrolling"].as_array().expect("a list");
    assert!(
        scrolling
            .iter()
            .any(|s| s.as_str().unwrap_or("").contains("at 390px")),
        "no box scrolls on a phone? {report}"
    );
    eprintln!(
        "{pages} pages at {WIDTHS:?} px: {} boxes scroll sideways, each with its cue",
        scrolling.len()
    );
    // On a phone the checks saw what they check: figures' labels, table cells (stacked
    // tables among them), formulas side by side, and the Hindi pages.
    let count = |k: &str| report[k].as_u64().unwrap_or(0);
    assert!(count("labels") > 1000, "{report}");
    assert!(count("cells") > 1000 && count("stacked") > 100, "{report}");
    assert!(count("sideBySide") > 20, "{report}");
    assert!(count("hindi") >= 8, "{report}");
    eprintln!(
        "at 390 px: {} figure labels, the smallest {:.2} px; {} table cells in view, {} tables stacked; {} formulas side by side; {} pages of Hindi in the shipped font",
        count("labels"),
        report["smallestLabel"].as_f64().unwrap_or(0.0),
        count("cells"),
        count("stacked"),
        count("sideBySide"),
        count("hindi")
    );

    let shots = Path::new(env!("CARGO_TARGET_TMPDIR")).join("book-screenshots");
    std::fs::create_dir_all(&shots).unwrap();
    for &(page, name) in SHOTS {
        // The page is loaded once, then shown at each size and scheme.
        browser.open(&site.join(page), 390, 2400, false);
        for (width, height) in [(390, 2400), (1280, 1600)] {
            for dark in [false, true] {
                let scheme = if dark { "dark" } else { "light" };
                let png = shots.join(format!("{name}-{width}-{scheme}.png"));
                browser.show_as(width, height, dark);
                browser.screenshot(&png);
            }
        }
    }
    assert_quiet(&browser.close());
    eprintln!("screenshots in {}", shots.display());
}

#[test]
fn chromium_typesets_the_book() {
    let Some(exe) = chromium() else {
        require_or_skip(
            "Chromium",
            "chromium_typesets_the_book: no Chromium at /usr/bin/chromium or on PATH",
        );
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    bundled().write_to(&out);
    let site = out.join("html");

    let shots = Path::new(env!("CARGO_TARGET_TMPDIR")).join("book-screenshots");
    std::fs::create_dir_all(&shots).unwrap();
    let mut browser = Browser::launch(&exe, &[]);
    // The front page (the SCARA's pictures, light and dark, are the layout test's).
    let png = shots.join("index.png");
    browser.open(&site.join("index.html"), 1280, 1600, false);
    browser.screenshot(&png);
    eprintln!("screenshots in {}", shots.display());

    let scara = probe(&mut browser, &site, "dh/scara.html");
    assert_eq!(
        scara["errors"],
        serde_json::json!([]),
        "dh/scara.html: {scara}"
    );
    assert!(scara["matrices"].as_u64().unwrap_or(0) >= 6, "{scara}");
    assert_eq!(scara["active"], "../dh/scara.html", "{scara}");
    assert_eq!(
        scara["prevnext"],
        serde_json::json!(["prev", "next"]),
        "{scara}"
    );

    let index = probe(&mut browser, &site, "index.html");
    assert_quiet(&browser.close());
    assert_eq!(
        index["errors"],
        serde_json::json!([]),
        "index.html: {index}"
    );
    assert!(index["matrices"].as_u64().unwrap_or(0) >= 1, "{index}");
    assert_eq!(index["active"], "index.html", "{index}");
    assert_eq!(index["prevnext"], serde_json::json!(["next"]), "{index}");
}

/// The number of pages of a PDF Chromium printed: the `/Count` of its page tree's root (the
/// largest, as a tree's inner nodes count only their own pages).
fn pdf_pages(pdf: &[u8]) -> usize {
    let text = String::from_utf8_lossy(pdf);
    (text.match_indices("/Count ").filter_map(|(at, m)| {
        let digits: String = text[at + m.len()..]
            .chars()
            .take_while(char::is_ascii_digit)
            .collect();
        digits.parse().ok()
    }))
    .max()
    .unwrap_or(0)
}

#[test]
fn the_formula_sheet_prints_on_at_most_six_a4_pages() {
    let Some(exe) = chromium() else {
        require_or_skip(
            "Chromium",
            "the_formula_sheet_prints_on_at_most_six_a4_pages: no Chromium at /usr/bin/chromium \
             or on PATH",
        );
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    bundled().write_to(&out);
    let mut browser = Browser::launch(&exe, &[]);
    browser.open(
        &out.join("html/reference/01-formula-sheet.html"),
        1280,
        1600,
        false,
    );
    let bytes = browser.print_to_pdf();
    assert_quiet(&browser.close());
    // A4 in points, as the print stylesheet asks (210 × 297 mm: 595.3 × 841.9).
    let text = String::from_utf8_lossy(&bytes);
    let a4 = text.match_indices("/MediaBox [0 0 ").all(|(at, m)| {
        let size: Vec<f64> = (text[at + m.len()..].split(']').next().unwrap_or(""))
            .split_whitespace()
            .filter_map(|n| n.parse().ok())
            .collect();
        size.len() == 2 && (size[0] - 595.0).abs() < 1.0 && (size[1] - 842.0).abs() < 1.0
    });
    assert!(a4, "the sheet is not printed on A4");
    let pages = pdf_pages(&bytes);
    assert!(
        (1..=6).contains(&pages),
        "the formula sheet prints on {pages} A4 pages (at most 6)"
    );
}
