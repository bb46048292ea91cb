# SPDX-License-Identifier: GPL-3.0-or-later
"""Cut-sheet nesting benchmark (issue 4): sheet count and utilisation (part area / area of the
sheets used) of the XYZ and MPS sections of several CGAL models, libnest2d nesting against the simple
bounding-box shelf packer, and the export time (slits, kerf, nesting, SVG + DXF in memory).

    /usr/bin/python3 benchmarks/bench_sheets.py [--out docs/benchmarks.md]

With --out, replaces the block between the "sheets benchmark" markers in that file (or appends
it). Models are scaled so that their bounding-box diagonal is 300 mm; 3 mm plywood preset on
300 x 200 mm sheets, 3 sections per axis.
"""

import argparse
import os
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "addon"))

from planar_sections import _core as core  # noqa: E402
from planar_sections import cut_sheets, sheet_export  # noqa: E402

MODELS = ("elephant", "cow", "camel", "armadillo", "dino", "bunny00", "pig")
DIAGONAL_MM = 300.0
BEGIN, END = "<!-- BEGIN sheets benchmark -->", "<!-- END sheets benchmark -->"


def records_of(name, style, count=3):
    mesh = core.read_mesh(os.path.join(ROOT, "data", "meshes", f"{name}.off"))
    lo, hi = mesh.bounds()
    if style == "xyz":
        planes = core.regular_planes(core.Style.XYZ, lo, hi, count=count)
    else:  # minimal planar sections (issue 3), default settings
        planes = [p.plane for p in core.generate_minimal_sections(mesh).planes]
    opts = core.SliceOptions()
    opts.build_solid = False
    sections = [s for s in core.Slicer(mesh).slice(planes, opts) if not s.empty]
    names = [f"{name} {style} {i + 1:03d}" for i in range(len(sections))]
    diagonal = float(np.linalg.norm(np.asarray(hi) - np.asarray(lo)))
    return sheet_export.records_from_sections(sections, names), DIAGONAL_MM / diagonal


def run(name, style, nesting):
    records, mm = records_of(name, style)
    settings = cut_sheets.SheetSettings.from_preset(
        "PLYWOOD_3MM", sheet_width=300.0, sheet_height=200.0, mm_per_unit=mm, nesting=nesting)
    start = time.perf_counter()
    lay, files = sheet_export.render(core, records, settings)
    seconds = time.perf_counter() - start
    used = settings.sheet_width * settings.sheet_height * len(lay.sheets)
    fell_back = any("libnest2d nesting failed" in w for w in lay.warnings)
    return {"parts": len(lay.parts), "sheets": len(lay.sheets),
            "utilisation": sum(p.area for p in lay.parts) / used, "seconds": seconds,
            "fell_back": fell_back}


def table():
    lines = [
        BEGIN,
        "## Cut sheets: nesting (issue 4)",
        "",
        "`benchmarks/bench_sheets.py` (bpy-free; 2-core machine shared with other jobs, "
        f"{time.strftime('%Y-%m-%d')}): XYZ sections (3 per axis) and minimal planar sections "
        "(MPS, `generate_minimal_sections` defaults) of CGAL models scaled to a "
        f"{DIAGONAL_MM:g} mm diagonal, 3 mm plywood preset (kerf 0.2, clearance 0.1, spacing 3, "
        "margin 5 mm), 300 × 200 mm sheets, 15° rotation steps. *Shelf*: each part turned to its "
        "smallest bounding box, boxes packed in first-fit decreasing-height shelves. *libnest2d*: "
        "no-fit-polygon placement of the parts' convex hulls (`core.nest_parts`). Utilisation = "
        "part area / area of the sheets used. Time = the whole export in memory (slits, kerf, "
        "nesting, SVG and DXF). Utilisation is low because a few small parts rarely fill "
        "a sheet; what counts is the sheet count.",
        "",
        "| model | sections | parts | shelf sheets | shelf utilisation | shelf time (s) "
        "| libnest2d sheets | libnest2d utilisation | libnest2d time (s) |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    totals = {"shelf": [0, 0.0], "libnest2d": [0, 0.0]}
    for name in MODELS:
        for style in ("xyz", "mps"):
            shelf, nest = run(name, style, "shelf"), run(name, style, "libnest2d")
            for key, r in (("shelf", shelf), ("libnest2d", nest)):
                totals[key][0] += r["sheets"]
                totals[key][1] += r["seconds"]
            mark = " (fell back to shelf)" if nest["fell_back"] else ""
            lines.append(f"| {name} | {style.upper()} | {shelf['parts']} | {shelf['sheets']} | "
                         f"{100 * shelf['utilisation']:.1f} % | {shelf['seconds']:.2f} | "
                         f"{nest['sheets']}{mark} | {100 * nest['utilisation']:.1f} % | "
                         f"{nest['seconds']:.2f} |")
            print(lines[-1], flush=True)
    lines += ["", f"Total sheets: shelf {totals['shelf'][0]}, libnest2d {totals['libnest2d'][0]}; "
              f"total time: shelf {totals['shelf'][1]:.1f} s, libnest2d {totals['libnest2d'][1]:.1f} s.",
              END]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", help="markdown file to update")
    args = parser.parse_args()
    text = table()
    if args.out:
        old = open(args.out).read() if os.path.exists(args.out) else ""
        if BEGIN in old and END in old:
            new = old[:old.index(BEGIN)] + text.rstrip("\n") + old[old.index(END) + len(END):]
        else:
            new = old.rstrip("\n") + "\n\n" + text
        with open(args.out, "w") as f:
            f.write(new)
    else:
        print(text)


if __name__ == "__main__":
    main()
