# SPDX-License-Identifier: GPL-3.0-or-later
"""The MPS benchmark block of docs/benchmarks.md (issue 3), regenerated: core timings per stage
from build/native/bench_mps (default features, with ridges, with segmentation) and a small
Cycles picture of each model's default minimal sections (docs/images/mps/<model>.png, made by
the add-on's operator and cli_mps.render_preview, as `generate --up Y --preview` does).

    blender -b --factory-startup --python benchmarks/bench_mps_doc.py -- \\
        [--out docs/benchmarks.md] [--images docs/images/mps] [--no-pictures] [--no-tables]

With --out, replaces the block between the "mps benchmark" markers (or appends it).
"""

import argparse
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "addon"))

MODELS = ("cow", "camel", "elephant", "bunny00", "armadillo", "bull", "cactus", "dino",
          "diplodocus", "eight", "anchor", "blade", "bones", "bear", "couplingdown")
# The SDF segmentation is slow on the largest models; its table leaves three of them out.
SEGMENT_MODELS = tuple(m for m in MODELS if m not in ("armadillo", "diplodocus", "bear"))
BENCH = os.path.join(ROOT, "build", "native", "bench_mps")
BEGIN, END = "<!-- BEGIN mps benchmark -->", "<!-- END mps benchmark -->"
PICTURE_SIZE = (240, 180)


def mesh_path(name):
    return os.path.join(ROOT, "data", "meshes", f"{name}.off")


def bench_rows(models, flags=()):
    """{model: [columns]} from bench_mps --quiet (one run per model, so a slow one is timed
    alone)."""
    rows = {}
    for name in models:
        out = subprocess.run([BENCH, "--quiet", *flags, mesh_path(name)], check=True,
                             capture_output=True, text=True).stdout
        line = next(l for l in out.splitlines() if l.startswith(f"| {name}.off"))
        rows[name] = [c.strip() for c in line.strip().strip("|").split("|")]
    return rows


def render_pictures(models, folder):
    """Default minimal sections of each model (Y-up file turned to Z), rendered small."""
    import bpy

    from planar_sections import cli, cli_mps, mps_operator

    os.makedirs(folder, exist_ok=True)
    planes = {}
    for name in models:
        source = cli._load_mesh_file(mesh_path(name), "Y")
        for obj in bpy.context.selected_objects:
            obj.select_set(False)
        source.select_set(True)
        bpy.context.view_layer.objects.active = source
        corners = [source.matrix_world @ v.co for v in source.data.vertices]
        extent = max(max(c[k] for c in corners) - min(c[k] for c in corners) for k in range(3))
        bpy.ops.planar_sections.generate_minimal_sections(thickness=0.01 * extent)
        objects = [bpy.data.objects[n] for n in mps_operator.last_run["objects"]]
        planes[name] = len(mps_operator.last_run["mps"]["planes"])
        path = os.path.join(folder, f"{name}.png")
        started = time.perf_counter()
        cli_mps.render_preview(path, objects, size=PICTURE_SIZE, samples=64, colours=True)
        _recompress(path)
        print(f"bench_mps_doc: {name}: {planes[name]} planes, picture in "
              f"{time.perf_counter() - started:.1f} s", flush=True)
    return planes


def _recompress(path):
    """Re-save a PNG as 8-bit RGB at the highest compression (the repository stays light)."""
    import bpy

    image = bpy.data.images.load(path)
    settings = bpy.context.scene.render.image_settings
    previous = (settings.file_format, settings.color_mode, settings.compression)
    try:
        settings.file_format, settings.color_mode, settings.compression = 'PNG', 'RGB', 100
        image.save_render(path, scene=bpy.context.scene)
    finally:
        settings.file_format, settings.color_mode, settings.compression = previous
        bpy.data.images.remove(image)


def table(rows, pictures=None, picture_planes=None):
    head = ["model", "faces", "features", "symmetries", "segments", "planes", "features s",
            "select s", "refine s", "total s"]
    if pictures is not None:
        head.append("sections (default, `generate --up Y`)")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, cols in rows.items():
        cols = list(cols)
        if pictures is not None:
            alt = f"{name}: {picture_planes.get(name, '?')} minimal sections"
            cols.append(f'<img src="{pictures}/{name}.png" width="160" alt="{alt}">')
        lines.append("| " + " | ".join(cols) + " |")
    return "\n".join(lines)


def mean_planes(rows):
    counts = [int(cols[5]) for cols in rows.values()]
    return sum(counts) / len(counts), sum(counts), len(counts)


def block(default, ridges, segments, picture_planes, load):
    mean, total, count = mean_planes(default)
    r_mean, r_total, r_count = mean_planes(ridges)
    s_mean, s_total, s_count = mean_planes(segments)
    faces50 = [n for n, cols in default.items() if int(cols[1]) >= 45000]
    slowest = max(default.items(), key=lambda kv: float(kv[1][9]))
    ridge50 = {n: ridges[n][9] for n in faces50}
    differ = [n for n, k in picture_planes.items() if str(k) != default[n][5]]
    note = ""
    if differ:
        note = (" The pictures come from the add-on on the model turned Y-up to Z, where the "
                "plane-space poles fall on another axis; the plane count differs from the "
                "table for " + ", ".join(differ) + " (alt text: the picture's count).")
    return f"""{BEGIN}
## Automatic minimal sections (issue 3, docs/mps.md)

Measured {time.strftime('%Y-%m-%d')} on 2 cores (x86_64) shared with other jobs (load average
{load}), by `build/native/bench_mps --quiet MODEL.off …` (benchmarks/bench_mps.cpp, Release
build), core only (normalisation, features, plane space + greedy selection, refinement; no
Blender). "features" counts the extracted features (supports added during selection excluded).
Regenerated with `blender -b --python benchmarks/bench_mps_doc.py -- --out docs/benchmarks.md`.

**Default features** (global X/Y/Z, global PCA, reflective symmetry planes with point-pair
voting, rotational symmetry axes). Pictures: the default minimal sections (Cycles, {PICTURE_SIZE[0]}×{PICTURE_SIZE[1]},
`docs/images/mps/`).{note}

{table(default, "images/mps", picture_planes)}

Mean planes chosen: **{mean:.2f}** ({total} over {count} models; the thesis's MPS used 5.0 on its
study models, with learned weights, ridges and segments). Slowest: {slowest[0]} {slowest[1][9]} s;
the models of 45k faces or more: {", ".join(f"{n} {default[n][9]} s" for n in faces50)} (target
< 2 s end to end for 50k faces).

**With ridges** (`--ridges`: Ridges_3 on jet fitting, mean |k| ≥ 8, segments ≥ 0.05 weighted by
length):

{table(ridges)}

Mean planes chosen: **{r_mean:.2f}** ({r_total} over {r_count} models). The cost is the jet fit
at every vertex (features, on all cores) and populating the plane space with the ridge spindles
(select); with 45k faces or more: {", ".join(f"{n} {s} s" for n, s in ridge50.items())}. Ridges
stay opt-in: close to the 2 s target, and their planes do not persist under vertex noise
(docs/mps.md, "Ridges by default?").

**With segmentation** (`--segments`; three of the largest models left out):

{table(segments)}

Mean planes chosen: **{s_mean:.2f}** ({s_total} over {s_count} models). The SDF is the cost, which
is why segmentation is off by default.
{END}"""


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="bench_mps_doc.py")
    parser.add_argument("--out")
    parser.add_argument("--images", default=os.path.join(ROOT, "docs", "images", "mps"))
    parser.add_argument("--no-pictures", action="store_true")
    parser.add_argument("--pictures-only", metavar="MODEL,...",
                        help="only render these pictures (a quick look; writes no tables)")
    args = parser.parse_args(argv)
    if not os.path.isfile(BENCH):
        sys.exit(f"bench_mps_doc: {BENCH} is missing: run 'make build'")
    import planar_sections

    planar_sections.register()
    if args.pictures_only:
        render_pictures(args.pictures_only.split(","), args.images)
        return
    picture_planes = {} if args.no_pictures else render_pictures(MODELS, args.images)
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    default = bench_rows(MODELS)
    ridges = bench_rows(MODELS, ("--ridges",))
    segments = bench_rows(SEGMENT_MODELS, ("--segments",))
    load = f"{load} before, {', '.join(f'{x:.1f}' for x in os.getloadavg())} after"
    text = block(default, ridges, segments, picture_planes, load)
    print(text)
    if args.out:
        with open(args.out, encoding="utf-8") as handle:
            doc = handle.read()
        pattern = re.compile(re.escape(BEGIN) + ".*?" + re.escape(END), re.S)
        doc = pattern.sub(lambda _m: text, doc) if pattern.search(doc) else doc.rstrip() + "\n\n" + text + "\n"
        with open(args.out, "w", encoding="utf-8") as handle:
            handle.write(doc)


main()
