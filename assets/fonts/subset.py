#!/usr/bin/env python3
"""Makes the app's two fonts: subsets of egui's default fonts (epaint_default_fonts 0.37).

The web build is held to 2 MB gzipped; the full fonts are 0.32 MB of it. The subsets keep
every character the app's text uses (tests/fonts.rs checks that) and those a user may type
into a number field. Not run by CI: the outputs are committed. To remake them:

    pip install fonttools
    python3 assets/fonts/subset.py ~/.cargo/registry/src/*/epaint_default_fonts-0.37.0/fonts

Ubuntu Font Licence 2(c): a modified version keeps the name and adds "derivative X"; the
Hack licence (MIT, Bitstream Vera reserved names) asks only for the notice (kept beside).
"""

import sys
from pathlib import Path

from fontTools import subset
from fontTools.ttLib import TTFont

HERE = Path(__file__).resolve().parent

# Proportional text: Latin, Latin-1, Latin Extended-A, combining marks, Greek, phonetic
# superscripts, punctuation, super/subscripts, letterlike symbols, arrows, maths, shapes.
PROPORTIONAL = (
    "U+0020-007E,U+00A0-017F,U+0300-036F,U+0370-03FF,U+1D00-1DBF,U+2000-206F,"
    "U+2070-209F,U+2100-214F,U+2190-21FF,U+2200-22FF,U+25A0-25FF,U+FFFD"
)
# Monospace (egui_plot's coordinate read-outs): Latin-1, Greek letters, punctuation, minus.
MONOSPACE = "U+0020-007E,U+00A0-00FF,U+0391-03C9,U+2010-2027,U+2212,U+FFFD"

FONTS = [
    ("Ubuntu-Light.ttf", "Ubuntu-Light-gyrorotor.ttf", PROPORTIONAL, " derivative gyrorotor"),
    ("Hack-Regular.ttf", "Hack-Regular-gyrorotor.ttf", MONOSPACE, " gyrorotor subset"),
]


def main(source_dir: Path) -> None:
    for source, target, unicodes, suffix in FONTS:
        options = subset.Options()
        options.layout_features = ["*"]
        options.name_IDs = ["*"]
        options.notdef_outline = True
        font = TTFont(source_dir / source)
        subsetter = subset.Subsetter(options)
        subsetter.populate(unicodes=subset.parse_unicodes(unicodes))
        subsetter.subset(font)
        names = font["name"]
        for record in names.names:
            if record.nameID in (1, 3, 4, 16):
                record.string = record.toUnicode() + suffix
            elif record.nameID == 6:
                record.string = record.toUnicode() + suffix.replace(" ", "-")
        font.save(HERE / target)
        print(f"{target}: {(HERE / target).stat().st_size} bytes")


if __name__ == "__main__":
    main(Path(sys.argv[1]))
