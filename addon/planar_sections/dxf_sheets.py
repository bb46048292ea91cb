# SPDX-License-Identifier: GPL-3.0-or-later
"""DXF cut sheets in mm (bpy-free, ezdxf from Debian's python3-ezdxf): one drawing per sheet,
layers CUT_HOLES, CUT_SLITS, CUT_OUTLINE, ENGRAVE, entities in cut order, colours as true
colours. Written with ezdxf's fixed metadata so identical input gives identical bytes."""

import io

from . import cut_sheets


def sheet_dxf(lay, sheet_index):
    """The DXF text of one sheet of a Layout."""
    import ezdxf  # noqa: PLC0415  (only needed for DXF)

    # Fixed dates, GUIDs and ezdxf markers (set at creation and at writing): identical bytes.
    old = ezdxf.options.write_fixed_meta_data_for_testing
    ezdxf.options.write_fixed_meta_data_for_testing = True
    try:
        return _sheet_dxf(ezdxf, lay, sheet_index)
    finally:
        ezdxf.options.write_fixed_meta_data_for_testing = old


def _sheet_dxf(ezdxf, lay, sheet_index):
    from ezdxf import units  # noqa: PLC0415

    doc = ezdxf.new("R2010", setup=False)
    doc.units = units.MM
    doc.header["$INSUNITS"] = units.MM
    doc.header["$MEASUREMENT"] = 1
    for name, colour in ((cut_sheets.HOLE_LAYER, 1), (cut_sheets.SLIT_LAYER, 3),
                         (cut_sheets.OUTLINE_LAYER, 7), (cut_sheets.ENGRAVE_LAYER, 5)):
        doc.layers.add(name, color=colour)
    msp = doc.modelspace()
    s = lay.settings
    msp.add_lwpolyline([(0, 0), (s.sheet_width, 0), (s.sheet_width, s.sheet_height),
                        (0, s.sheet_height)], close=True, dxfattribs={"layer": "SHEET", "color": 8})
    for e in cut_sheets.sheet_entities(lay, sheet_index):
        r, g, b = (int(e.colour[i:i + 2], 16) for i in (1, 3, 5))
        pl = msp.add_lwpolyline([(float(x), float(y)) for x, y in e.points], close=e.closed,
                                dxfattribs={"layer": e.layer})
        pl.rgb = (r, g, b)
    stream = io.StringIO()
    doc.write(stream)
    return stream.getvalue()
