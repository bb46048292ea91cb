# SPDX-License-Identifier: GPL-3.0-or-later
"""SVG cut sheets (bpy-free): one document per sheet, width/height in mm with a matching
viewBox, so laser software reads the true size. Layers are groups (Inkscape layers too):
CUT_HOLES, CUT_SLITS, CUT_OUTLINE, ENGRAVE, in cut order. Deterministic text."""

from xml.sax.saxutils import quoteattr

from . import cut_sheets

STROKE_MM = 0.1


def _num(v):
    s = f"{v:.4f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def _path(points, closed, height):
    d = " ".join(("M" if i == 0 else "L") + f"{_num(x)} {_num(height - y)}"
                 for i, (x, y) in enumerate(points))
    return d + (" Z" if closed else "")


def sheet_svg(lay, sheet_index):
    """The SVG text of one sheet of a Layout."""
    s = lay.settings
    w, h = s.sheet_width, s.sheet_height
    ents = cut_sheets.sheet_entities(lay, sheet_index)
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" '
        f'xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" '
        f'width="{_num(w)}mm" height="{_num(h)}mm" viewBox="0 0 {_num(w)} {_num(h)}">',
        f'<title>Planar Sections cut sheet {sheet_index + 1} of {len(lay.sheets)}</title>',
        f'<desc>material {_num(s.thickness)} mm, kerf {_num(s.kerf)} mm (compensated), '
        f'clearance {_num(s.clearance)} mm; cut in document order</desc>',
    ]
    # One group per part and layer, in cut order: the order of entities is kept.
    current = None
    for e in ents:
        key = (e.part, e.layer)
        if key != current:
            if current is not None:
                out.append("</g>")
            part = lay.parts[e.part]
            out.append(f'<g id="{part.label}-{e.layer}" inkscape:groupmode="layer" '
                       f'inkscape:label={quoteattr(part.label + " " + part.name + " " + e.layer)} '
                       f'data-part={quoteattr(part.label)} data-layer="{e.layer}">')
            current = key
        out.append(f'<path class="{e.kind}" fill="none" stroke="{e.colour}" '
                   f'stroke-width="{STROKE_MM}" d="{_path(e.points, e.closed, h)}"/>')
    if current is not None:
        out.append("</g>")
    out.append("</svg>")
    return "\n".join(out) + "\n"
