# SPDX-License-Identifier: GPL-3.0-or-later
"""A tiny single-stroke font for engraving part and slit labels (bpy-free).

Lasers engrave a stroke font with one pass per line, where outline fonts would need filling.
Glyphs are polylines on a 4 x 6 grid (x right, y up, baseline 0); the advance is 5 units.
Covers the characters labels use: digits, upper-case letters P, S, J and '-'.
"""

_GLYPHS = {
    "0": [[(0, 0), (4, 0), (4, 6), (0, 6), (0, 0)], [(0, 0), (4, 6)]],
    "1": [[(1, 5), (2, 6), (2, 0)], [(1, 0), (3, 0)]],
    "2": [[(0, 6), (4, 6), (4, 3), (0, 3), (0, 0), (4, 0)]],
    "3": [[(0, 6), (4, 6), (4, 0), (0, 0)], [(1, 3), (4, 3)]],
    "4": [[(0, 6), (0, 3), (4, 3)], [(3, 6), (3, 0)]],
    "5": [[(4, 6), (0, 6), (0, 3), (4, 3), (4, 0), (0, 0)]],
    "6": [[(4, 6), (0, 6), (0, 0), (4, 0), (4, 3), (0, 3)]],
    "7": [[(0, 6), (4, 6), (1, 0)]],
    "8": [[(0, 0), (4, 0), (4, 6), (0, 6), (0, 0)], [(0, 3), (4, 3)]],
    "9": [[(0, 0), (4, 0), (4, 6), (0, 6), (0, 3), (4, 3)]],
    "P": [[(0, 0), (0, 6), (4, 6), (4, 3), (0, 3)]],
    "S": [[(4, 6), (0, 6), (0, 3), (4, 3), (4, 0), (0, 0)]],
    "J": [[(1, 6), (4, 6), (4, 0), (0, 0), (0, 2)]],
    "-": [[(1, 3), (3, 3)]],
}
ADVANCE = 5.0
HEIGHT = 6.0


def text_width(text, height):
    """Width of `text` at cap height `height` (no trailing gap)."""
    if not text:
        return 0.0
    return (ADVANCE * len(text) - 1.0) * height / HEIGHT


def strokes(text, x, y, height):
    """Polylines [(x, y), ...] of `text` centred on (x, y), cap height `height`.

    Raises ValueError for a character the font does not have.
    """
    s = height / HEIGHT
    x0 = x - text_width(text, height) / 2.0
    y0 = y - height / 2.0
    out = []
    for i, ch in enumerate(text):
        if ch not in _GLYPHS:
            raise ValueError(f"stroke font has no glyph for {ch!r}")
        for line in _GLYPHS[ch]:
            out.append([(x0 + (i * ADVANCE + gx) * s, y0 + gy * s) for gx, gy in line])
    return out
