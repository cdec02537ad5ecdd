#!/usr/bin/env python3
"""Makes assets/fonts/devanagari-subset.ttf, the site's Devanagari font, from the book.

The subset holds every Devanagari character of the committed book's Markdown (book/**/*.md,
the text every HTML page is made from), the joiners and the dotted circle a shaper may need,
and every glyph the font's shaping tables (GSUB, GPOS, GDEF: conjuncts, matras, reph) reach
from them, with all their features. Its family is renamed "Kinematex Devanagari": a modified
version of the font does not carry the original's name (OFL 1.1, condition 3).

Run it after a change to the book's Hindi, then rebuild the book and commit the font:

    apt-get install fonts-lohit-deva      # Lohit Devanagari 2.95.4 (Debian's package)
    pip install fonttools
    python3 assets/fonts/subset-devanagari.py [SOURCE.ttf]

The book's tests check that the committed font covers every Devanagari character of the
built site and keeps its shaping tables (tests/it/book/site.rs).
"""

import pathlib
import sys

from fontTools import subset

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE = "/usr/share/fonts/truetype/lohit-devanagari/Lohit-Devanagari.ttf"
OUT = ROOT / "assets" / "fonts" / "devanagari-subset.ttf"
FAMILY = "Kinematex Devanagari"

# The blocks the stylesheet's unicode-range gives this font (less the shaping helpers).
BLOCKS = [(0x0900, 0x097F), (0x1CD0, 0x1CFF), (0xA8E0, 0xA8FF)]
# Zero-width non-joiner and joiner, and the dotted circle a shaper shows a lone mark on.
HELPERS = [0x200C, 0x200D, 0x25CC]


def book_characters():
    chars = set()
    for md in sorted((ROOT / "book").rglob("*.md")):
        for c in md.read_text(encoding="utf-8"):
            if any(lo <= ord(c) <= hi for lo, hi in BLOCKS):
                chars.add(ord(c))
    return chars


def main():
    source = sys.argv[1] if len(sys.argv) > 1 else SOURCE
    chars = book_characters()
    if not chars:
        sys.exit("no Devanagari in book/**/*.md: nothing to subset")
    options = subset.Options()
    options.layout_features = ["*"]
    options.name_IDs = ["*"]
    options.name_languages = ["*"]
    options.notdef_outline = True
    options.hinting = False
    options.recalc_timestamp = False
    font = subset.load_font(source, options)
    missing = sorted(c for c in chars if c not in font.getBestCmap())
    if missing:
        sys.exit("the font has no glyph for " + ", ".join(f"U+{c:04X}" for c in missing))
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=sorted(chars) + HELPERS)
    subsetter.subset(font)
    for table in ("GSUB", "GPOS", "GDEF"):
        if table not in font:
            sys.exit(f"the subset lost its {table} table: Devanagari would not shape")
    name = font["name"]
    for record in name.names:
        if record.nameID in (1, 4, 16):
            record.string = FAMILY
        elif record.nameID == 3:
            record.string = FAMILY + " (subset of Lohit Devanagari 2.95.4)"
        elif record.nameID == 6:
            record.string = FAMILY.replace(" ", "")
    subset.save_font(font, str(OUT), options)
    print(f"{OUT.relative_to(ROOT)}: {len(chars)} characters, {len(font.getGlyphOrder())} glyphs, "
          f"{OUT.stat().st_size} bytes")


if __name__ == "__main__":
    main()
