"""Writes assets/fonts/: egui's bundled fonts cut down to the characters the lab can show.

Run through scripts/subset-fonts.sh (it pins fontTools). Inputs: the fonts of the
`epaint_default_fonts` 0.37.0 crate (checked by SHA-256), the lab's sources (every character in
src/, model/src, review/src and tour/*.json: over-inclusive on purpose, comments too), the
characters in egui's, epaint's, eframe's and egui_plot's string and char literals (what egui's
own widgets draw), and fixed ranges for what a person can type (ASCII, Latin-1, Latin
Extended-A, Greek, Cyrillic, punctuation, arrows, mathematical signs). Same inputs, same bytes:
fixed options, no timestamps recomputed, no bounding boxes recomputed.
"""

import glob
import hashlib
import os
import re
import sys

from fontTools import subset

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "assets", "fonts")
SOURCES = sys.argv[1]  # epaint_default_fonts-0.37.0/fonts
CRATES = sys.argv[2:]  # egui's crates' src dirs

INPUTS = {
    "Ubuntu-Light.ttf": "80307b8da7649aa4ee4d484b232140e3ce1ec0ca093073d3c53c8f5a5ced7a70",
    "Hack-Regular.ttf": "15f55cc0c85a2988d2b4b3a8cdb5d77fdfbaf319e1bb5309d725db9818fb7125",
}
# The UFL's 2(c): a modified version that is not substantially changed keeps the original name
# with "derivative X" appended. Hack (MIT; Bitstream Vera terms) only needs a name without
# "Bitstream" or "Vera"; it gets the same suffix so nobody mistakes the subset for the original.
SUFFIX = " derivative Fluxgate Lab"
PS_SUFFIX = "-derivative-FluxgateLab"

RANGES = [
    (0x20, 0x7E),  # ASCII: file names, numbers, signs
    (0xA0, 0xFF),  # Latin-1 supplement
    (0x100, 0x17F),  # Latin Extended-A (accented letters in file names)
    (0x370, 0x3FF),  # Greek
    (0x400, 0x45F),  # Cyrillic (А–я, Ё, ё and the rest of the basic block)
    (0x2010, 0x205E),  # general punctuation
    (0x2070, 0x209F),  # superscripts and subscripts
    (0x2190, 0x21FF),  # arrows
    (0x2200, 0x22FF),  # mathematical operators
    (0xFFFD, 0xFFFD),  # the replacement character
]


def lab_chars():
    chars = set()
    paths = []
    for tree in ["src", "model/src", "review/src"]:
        paths += glob.glob(os.path.join(ROOT, tree, "**", "*.rs"), recursive=True)
    paths += glob.glob(os.path.join(ROOT, "tour", "*.json"))
    for path in sorted(paths):
        with open(path, encoding="utf-8") as f:
            chars.update(f.read())
    return chars


LITERAL = re.compile(r'"(?:[^"\\]|\\.)*"|\'(?:[^\'\\]|\\.)\'')


def egui_chars():
    chars = set()
    for crate in CRATES:
        for path in sorted(glob.glob(os.path.join(crate, "**", "*.rs"), recursive=True)):
            with open(path, encoding="utf-8") as f:
                for line in f:
                    if line.lstrip().startswith("//"):
                        continue
                    for lit in LITERAL.findall(line):
                        chars.update(lit)
    return chars


def wanted():
    chars = lab_chars() | egui_chars()
    codes = {ord(c) for c in chars if ord(c) >= 0x20 and not (0x7F <= ord(c) < 0xA0)}
    for lo, hi in RANGES:
        codes.update(range(lo, hi + 1))
    return sorted(codes)


def options():
    o = subset.Options()
    o.layout_features = ["*"]  # kerning, marks, ligatures: shaping stays as it was
    o.name_IDs = ["*"]
    o.name_languages = ["*"]
    o.name_legacy = True
    o.legacy_kern = True
    o.notdef_glyph = True
    o.notdef_outline = True  # egui draws the primary font's .notdef as tofu
    o.recommended_glyphs = True
    o.hinting = True
    o.glyph_names = False
    o.recalc_timestamp = False
    o.recalc_bounds = False
    return o


def rename(font):
    for record in font["name"].names:
        if record.nameID in (1, 3, 4, 16, 18, 21):
            record.string = record.toUnicode() + SUFFIX
        elif record.nameID in (6, 20):
            record.string = record.toUnicode() + PS_SUFFIX


def main():
    codes = wanted()
    os.makedirs(OUT, exist_ok=True)
    for name, digest in INPUTS.items():
        path = os.path.join(SOURCES, name)
        with open(path, "rb") as f:
            got = hashlib.sha256(f.read()).hexdigest()
        if got != digest:
            sys.exit(f"{path}: SHA-256 {got}, expected {digest}")
        opts = options()
        font = subset.load_font(path, opts)
        sub = subset.Subsetter(opts)
        sub.populate(unicodes=codes)
        sub.subset(font)
        rename(font)
        out = os.path.join(OUT, name.replace(".ttf", "-subset.ttf"))
        subset.save_font(font, out, opts)
        print(f"{out}: {os.path.getsize(out)} bytes, {len(font.getBestCmap())} characters")


if __name__ == "__main__":
    main()
