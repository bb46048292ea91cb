# SPDX-License-Identifier: GPL-3.0-or-later
"""The JSON report each command-line run writes (bpy-free)."""

import json
import os

from . import __version__

SCHEMA = "planar-sections-report/1"


def section_entry(name, origin, normal, area, num_outer, num_holes, has_closed_chains):
    """One section of the report; plane = origin on the plane and its unit normal (world)."""
    return {
        "name": str(name),
        "plane": {
            "origin": [float(v) for v in origin],
            "normal": [float(v) for v in normal],
        },
        "area": float(area),
        "num_outer": int(num_outer),
        "num_holes": int(num_holes),
        "has_closed_chains": bool(has_closed_chains),
    }


def build(command, parameters, sections, timings, outputs):
    """The whole report: ``parameters`` and ``outputs`` are plain dicts, ``sections`` a list of
    :func:`section_entry`, ``timings`` a dict of step name -> seconds."""
    return {
        "schema": SCHEMA,
        "tool": "planar-sections",
        "version": __version__,
        "command": command,
        "parameters": dict(parameters),
        "num_sections": len(sections),
        "sections": list(sections),
        "timings_s": {key: round(float(value), 6) for key, value in timings.items()},
        "outputs": dict(outputs),
    }


def write(path, report):
    """Write atomically (temp file + rename), so a crash never leaves half a report."""
    tmp = f"{path}.tmp"
    with open(tmp, "w", encoding="utf-8") as handle:
        json.dump(report, handle, indent=2)
        handle.write("\n")
    os.replace(tmp, path)
