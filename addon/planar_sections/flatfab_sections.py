# SPDX-License-Identifier: GPL-3.0-or-later
"""FlatFab model -> core sections (bpy-free; needs the compiled core).

Each FlatFab plane becomes one section built by ``core.build_section``: its Bézier outlines are
sampled as FlatFab does (15 points per cubic segment), scaled from inches to Blender units and
given to the core in the plane's own 2D frame; the core nests them (curve 0 outer, the others
holes), triangulates them and extrudes the solid to the thickness, centred on the plane (as
FlatFab's slab is).
"""

from dataclasses import dataclass

import numpy as np

from . import flatfab_format as ff


@dataclass
class ImportedSection:
    index: int          # position in the file (0-based)
    line: int           # line of its "P" record
    section: object     # core.Section (world plane, Blender units)


def build_sections(core, model, unit_scale=1.0, thickness=None):
    """``(sections, skipped)``: an :class:`ImportedSection` per non-empty plane, and the
    indices of planes whose outlines had no area. ``thickness`` in Blender units (default:
    FlatFab's 1/8 inch). Raises ValueError for a bad unit scale or thickness."""
    scale = ff.blender_scale(unit_scale)
    if thickness is None:
        thickness = ff.DEFAULT_THICKNESS_IN * scale
    options = core.SectionOptions()
    options.thickness = float(thickness)
    options.build_solid = True
    sections, skipped = [], []
    for index, sketch in enumerate(model.sketches):
        origin, x_axis, normal = ff.to_blender(sketch, unit_scale)
        plane = core.Plane(np.ascontiguousarray(origin), np.ascontiguousarray(normal),
                           np.ascontiguousarray(x_axis))
        rings = [np.ascontiguousarray(ring * scale) for ring in sketch.rings()]
        section = core.build_section(plane, rings, options)
        if section.empty:
            skipped.append(index)
        else:
            sections.append(ImportedSection(index=index, line=sketch.line, section=section))
    return sections, skipped
