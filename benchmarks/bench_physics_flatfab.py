# SPDX-License-Identifier: GPL-3.0-or-later
"""Physics on the imported FlatFab models (issue 5, thesis 5.4): every data/flatfab model is
imported (as File > Import > FlatFab does) and simulated under its own weight, as the Physics
panel's Simulate does (physics_run.run: sections -> plates in metres, stability, A.1, A.2).
"Cold" includes building the plates (triangulating every outline), "warm" is a repeated run with
the plates cached, what Live pays when a weight moves. Best of 5.

    blender -b --factory-startup --python benchmarks/bench_physics_flatfab.py -- --out docs/benchmarks.md

Writes the table into docs/benchmarks.md between its BEGIN/END markers (or prints it).
"""

import argparse
import datetime
import glob
import os
import platform
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "addon"))

import bpy  # noqa: E402

BEGIN = "<!-- BEGIN physics benchmark: flatfab -->"
END = "<!-- END physics benchmark: flatfab -->"
REPEATS = 5


def bench(path):
    from planar_sections import flatfab_import, physics_run

    bpy.ops.wm.read_factory_settings(use_empty=True)
    objects = flatfab_import.import_file(bpy.context, path)
    scene = bpy.context.scene
    cold, warm, result = [], [], None
    for _ in range(REPEATS):
        physics_run._cache.clear()
        t = time.perf_counter()
        result = physics_run.run(scene)
        cold.append(time.perf_counter() - t)
        t = time.perf_counter()
        result = physics_run.run(scene)
        warm.append(time.perf_counter() - t)
    runs = [physics_run.run(scene) for _ in range(REPEATS)]
    return {
        "name": os.path.splitext(os.path.basename(path))[0], "sections": len(objects),
        "joints": len(result.joints), "stable": result.stable, "floating": len(result.floating),
        "max_ratio": result.max_ratio, "problem": result.problem,
        "solve": min(r.timings["solve"] for r in runs),
        "stress": min(r.timings["stress"] for r in runs),
        "cold": min(cold), "warm": min(warm),
    }


def table(rows):
    lines = [
        BEGIN,
        f"`benchmarks/bench_physics_flatfab.py` (Blender {bpy.app.version_string}, "
        f"{os.cpu_count()} cores {platform.machine()}, shared with other jobs, best of {REPEATS}, "
        f"{datetime.date.today().isoformat()}): every FlatFab example under its own weight, "
        "acrylic, sections' own thickness (1/8\"), ground tolerance 1 mm. Equilibrium = stability "
        "check + A.1 solve; stress = A.2 over all cross-sections; cold = the whole Simulate with "
        "the plates built (outlines triangulated), warm = again with them cached (what Live pays "
        "per edit). Unstable models are reported and not solved (no stress time).",
        "",
        "| model | sections | joints | stable | max stress / limit | equilibrium (ms) | stress (ms) | Simulate cold (ms) | warm (ms) |",
        "|---|---:|---:|---|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        stable = "yes" if r["stable"] else "no: floating" if r["floating"] else "no: falls over"
        ratio = f"{r['max_ratio']:.2f}" if r["stable"] else "–"
        stress = f"{1e3 * r['stress']:.1f}" if r["stable"] else "–"
        lines.append(f"| {r['name']} | {r['sections']} | {r['joints'] if r['stable'] else '–'} | {stable} | "
                     f"{ratio} | {1e3 * r['solve']:.2f} | {stress} | {1e3 * r['cold']:.1f} | "
                     f"{1e3 * r['warm']:.1f} |")
    stable = [r for r in rows if r["stable"]]
    if stable:
        worst = max(stable, key=lambda r: r["solve"])
        lines += ["", f"Equilibrium stays at or under {1e3 * worst['solve']:.1f} ms ({worst['name']}, "
                      f"{worst['sections']} sections); the stress analysis dominates a run."]
    lines += ["", "Models reported as falling over rest on feet that are not level to the ground tolerance "
                  "(or on a stand FlatFab does not model): with the panel's Ground Tolerance (CLI "
                  "`--ground-tolerance`) at 10 mm, ant and plane stand too."]
    lines.append(END)
    return "\n".join(lines)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="bench_physics_flatfab.py")
    parser.add_argument("--out", help="markdown file whose BEGIN/END block is replaced")
    args = parser.parse_args(argv)
    import planar_sections

    planar_sections.register()
    rows = [bench(path) for path in sorted(glob.glob(os.path.join(ROOT, "data", "flatfab", "*.txt")))]
    text = table(rows)
    print(text)
    if args.out:
        with open(args.out, encoding="utf-8") as f:
            doc = f.read()
        if BEGIN in doc and END in doc:
            doc = doc[:doc.index(BEGIN)] + text + doc[doc.index(END) + len(END):]
        else:
            raise SystemExit(f"{args.out} has no {BEGIN} ... {END} block")
        with open(args.out, "w", encoding="utf-8") as f:
            f.write(doc)


main()
