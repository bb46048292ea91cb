# SPDX-License-Identifier: GPL-3.0-or-later
"""Plain-data views of a sliced section (bpy-free).

What a section object stores about itself, in types a .blend can hold as ID properties, so
that later tools (fabrication, cut sheets, import/export) can read a section without the core.
"""

import numpy as np


def contour_records(section):
    """The section's contours as a list of dicts (the ``ps_contours`` ID property):

    ``points``  flat list of floats x0, y0, x1, y1, ... in the plane's (x_axis, y_axis) frame,
                closing point not repeated; outer contours counter-clockwise, holes clockwise
    ``is_hole`` bool, ``depth`` int (0 outer, 1 hole, 2 island in a hole, ...),
    ``parent`` int (index of the enclosing contour, -1 for none), ``was_open`` bool
    """
    records = []
    for contour in section.contours:
        points = np.asarray(contour.points, dtype=np.float64)
        records.append({
            "points": points.ravel().tolist(),
            "is_hole": bool(contour.is_hole),
            "depth": int(contour.depth),
            "parent": int(contour.parent),
            "was_open": bool(contour.was_open),
        })
    return records


def summary(section, thickness):
    """Scalar facts about a section, as stored on the section object's properties."""
    return {
        "thickness": float(thickness),
        "area": float(section.area),
        "num_outer": int(section.num_outer),
        "num_holes": int(section.num_holes),
        "has_closed_chains": bool(section.has_closed_chains),
    }
