# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes cut sheets to a folder (bpy-free): sheet_N.svg / sheet_N.dxf and sheets.json.

Everything is computed in memory first; then each file is written to a temporary file in the
same folder and renamed into place, so an error never leaves a half-written file, and a
failure before writing (impossible settings, a part larger than the sheet) writes nothing.
Sheet files of an earlier, larger export in the folder are removed after a successful write.
"""

import json
import os
import re
import tempfile

import numpy as np

from . import assembly_order, cut_sheets, dxf_sheets, svg_sheets

FORMATS = ("svg", "dxf")


def section_records_summary(lay):
    parts = []
    for p in lay.parts:
        parts.append({
            "label": p.label, "name": p.name, "sheet": p.sheet + 1, "colour": p.colour,
            "angle_deg": round(p.angle, 6), "area_mm2": round(p.area, 4),
            "slits": [{"joint": s.joint, "partner": lay.parts[s.partner].label,
                       "width_mm": round(s.width, 4)} for s in p.slits],
        })
    return parts


def render(core, records, settings, formats=FORMATS):
    """(Layout, {file name: text}) for the records; raises CutSheetError on bad input."""
    for f in formats:
        if f not in FORMATS:
            raise cut_sheets.CutSheetError(f"unknown sheet format {f!r} (svg, dxf)")
    lay = cut_sheets.layout(core, records, settings)
    files = {}
    for i in range(len(lay.sheets)):
        if "svg" in formats:
            files[f"sheet_{i + 1}.svg"] = svg_sheets.sheet_svg(lay, i)
        if "dxf" in formats:
            files[f"sheet_{i + 1}.dxf"] = dxf_sheets.sheet_dxf(lay, i)
    sheet_area = settings.sheet_width * settings.sheet_height * len(lay.sheets)
    manifest = {
        "settings": {k: v for k, v in vars(settings).items()},
        "num_sheets": len(lay.sheets),
        "num_parts": len(lay.parts),
        "utilisation": round(sum(p.area for p in lay.parts) / sheet_area, 6),
        "files": sorted(files),
        "parts": section_records_summary(lay),
        "joints": [{"joint": j, "parts": [lay.parts[a].label, lay.parts[b].label], "loose": loose}
                   for j, a, b, loose in lay.joints],
        "warnings": list(lay.warnings),
    }
    # Assembly order (numbered steps, pictures in assembly.svg): not a sheet, so not in "files".
    order = assembly_order.steps(lay)
    manifest["assembly_steps"] = order
    manifest["assembly_file"] = "assembly.svg"
    files["assembly.svg"] = assembly_order.steps_svg(lay, records, order)
    files["sheets.json"] = json.dumps(manifest, indent=2, sort_keys=True) + "\n"
    return lay, files


def _atomic_write(path, text):
    folder = os.path.dirname(path)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def export(core, records, out_dir, settings, formats=FORMATS):
    """Renders and writes the sheets into out_dir; returns the manifest dict."""
    lay, files = render(core, records, settings, formats)
    os.makedirs(out_dir, exist_ok=True)
    for name in sorted(files):
        _atomic_write(os.path.join(out_dir, name), files[name])
    stale = re.compile(r"sheet_(\d+)\.(svg|dxf)$")
    for name in os.listdir(out_dir):
        if stale.match(name) and name not in files:
            os.unlink(os.path.join(out_dir, name))
    return json.loads(files["sheets.json"])


def records_from_sections(sections, names, thickness=None):
    """Records from core Sections (for tests and the CLI on a model file)."""
    out = []
    for name, s in zip(names, sections):
        out.append({"name": name, "matrix": np.asarray(s.plane.matrix()).tolist(),
                    "contours": [{"points": np.asarray(c.points).ravel().tolist(),
                                  "is_hole": bool(c.is_hole)} for c in s.contours]})
    return out
