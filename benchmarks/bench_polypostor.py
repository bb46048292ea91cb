# SPDX-License-Identifier: GPL-3.0-or-later
"""Poly-postor benchmark (issue 6, thesis 7.6): render time and triangle count of a crowd of
poly-postors against the same crowd of the full mesh, same settings.

    xvfb-run -a blender -b --factory-startup --python-exit-code 1 \\
        --python benchmarks/bench_polypostor.py -- [--count 1000] [--engine BLENDER_EEVEE] \\
        [--out docs/benchmarks.md] [--picture docs/images/polypostor_crowd.png]

EEVEE and Workbench need a display: run it under Xvfb (Mesa's software OpenGL there). The
crowds are geometry-nodes instances (Instance on Points, random yaw) of the poly-postor built by
the add-on's operator and of the elephant itself, on the same grid, seen by the same camera;
each is rendered once to warm up and then timed (best of --repeats). Writes the table between
the BEGIN/END markers of --out (or prints it).
"""

import argparse
import datetime
import os
import platform
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "addon"))

BEGIN = "<!-- BEGIN polypostor benchmark -->"
END = "<!-- END polypostor benchmark -->"
ELEPHANT = os.path.join(ROOT, "data", "models", "elephant.off")


def _args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="bench_polypostor.py")
    parser.add_argument("--count", type=int, default=1000)
    parser.add_argument("--engines", default="BLENDER_EEVEE,BLENDER_WORKBENCH")
    parser.add_argument("--size", default="640x360")
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--resolution", type=int, default=256, help="texture size")
    parser.add_argument("--out", help="markdown file whose BEGIN/END block is replaced")
    parser.add_argument("--picture", help="also save the poly-postor crowd's EEVEE render here")
    return parser.parse_args(argv)


def _render(scene, engine, size, path):
    scene.render.engine = engine
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = 'PNG'
    scene.render.filepath = path
    if engine == 'BLENDER_EEVEE':
        scene.eevee.taa_render_samples = 16
    if engine == 'BLENDER_WORKBENCH':
        scene.display.shading.color_type = 'TEXTURE'
        scene.display.render_aa = '8'
    import bpy

    started = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    return time.perf_counter() - started


def main():
    args = _args()
    import bpy

    import planar_sections
    from planar_sections import cli, polypostor, polypostor_operator

    planar_sections.register()
    source = cli._load_mesh_file(ELEPHANT, "Y")
    for obj in bpy.context.selected_objects:
        obj.select_set(False)
    source.select_set(True)
    bpy.context.view_layer.objects.active = source
    started = time.perf_counter()
    bpy.ops.planar_sections.build_polypostor(resolution=args.resolution, samples=16,
                                             crowd=args.count, seed=1)
    build_s = time.perf_counter() - started
    run = dict(polypostor_operator.last_run)
    scene = bpy.context.scene
    impostor = bpy.data.objects[run["impostor"]]
    pp_crowd = bpy.data.objects[run["crowd"]]
    spacing = pp_crowd[polypostor.CROWD_KEY]["spacing"]
    model_crowd = polypostor.build_crowd(scene, source, "elephant model", args.count, spacing,
                                         seed=1, location=tuple(pp_crowd.location), camera=False)
    world = scene.world or bpy.data.worlds.new("Bench world")
    world.color = (0.04, 0.05, 0.07)
    scene.world = world
    sun = bpy.data.objects.new("Bench sun", bpy.data.lights.new("Bench sun", 'SUN'))
    sun.rotation_euler = (0.6, 0.2, 0.5)
    scene.collection.objects.link(sun)
    for obj in (source, impostor):
        obj.hide_render = True
    size = tuple(int(v) for v in args.size.lower().split("x"))
    rows = []
    tmp = os.path.join(ROOT, "test-output", "bench_polypostor")
    os.makedirs(tmp, exist_ok=True)
    for engine in [e.strip() for e in args.engines.split(",") if e.strip()]:
        for label, shown, hidden, tris in (
                ("poly-postors", pp_crowd, model_crowd, run["triangles"]["impostor"]),
                ("full mesh", model_crowd, pp_crowd, run["triangles"]["model"])):
            shown.hide_render, hidden.hide_render = False, True
            path = os.path.join(tmp, f"{engine.lower()}_{label.replace(' ', '_')}.png")
            try:
                first = _render(scene, engine, size, path)
                times = [_render(scene, engine, size, path) for _ in range(args.repeats)]
            except RuntimeError as exc:
                print(f"{engine}: cannot render ({exc}); run under xvfb-run -a")
                break
            rows.append((engine, label, tris * args.count, tris, first, min(times)))
            print(rows[-1])
            if args.picture and engine == 'BLENDER_EEVEE' and label == "poly-postors":
                picture = bpy.data.images.load(path)
                picture.scale(size[0] // 2, size[1] // 2)
                picture.filepath_raw = os.path.abspath(args.picture)
                picture.file_format = 'PNG'
                picture.save()
    names = {'BLENDER_EEVEE': "EEVEE", 'BLENDER_WORKBENCH': "Workbench"}
    lines = [
        BEGIN,
        "## Poly-postors (issue 6, docs/scenes.md)",
        "",
        f"`benchmarks/bench_polypostor.py` under `xvfb-run -a` (Blender {bpy.app.version_string}, "
        f"{os.cpu_count()} cores {platform.machine()} shared with other jobs, Mesa software OpenGL, "
        f"{datetime.date.today().isoformat()}): a crowd of {args.count} instances (geometry nodes, "
        f"random yaw, same grid and camera, {size[0]}x{size[1]}) of the elephant's poly-postor "
        f"({len(run['planes'])} planes, {args.resolution}² textures, silhouette IoU "
        f"{run['mean_iou']:.2f} over 8 views) against the same crowd of the full elephant "
        f"({run['triangles']['model']:,} triangles). EEVEE 16 samples, Workbench texture colour "
        f"8× AA; first render (shaders, scene sync) and best of {args.repeats} after it. Building "
        f"the poly-postor (planes, {2 * len(run['planes'])} Cycles texture renders, scene) took "
        f"{build_s:.1f} s.",
        "",
        "| engine | crowd of | triangles | per instance | first render (s) | render (s) |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for engine, label, total, each, first, best in rows:
        lines.append(f"| {names.get(engine, engine)} | {label} | {total:,} | {each:,} | "
                     f"{first:.2f} | {best:.2f} |")
    speedups = {}
    for engine in {r[0] for r in rows}:
        pair = {r[1]: r[5] for r in rows if r[0] == engine}
        if len(pair) == 2 and pair["poly-postors"] > 0:
            speedups[engine] = pair["full mesh"] / pair["poly-postors"]
    if rows:
        ratio = run["triangles"]["model"] / max(1, run["triangles"]["impostor"])
        text = ", ".join(f"{names.get(e, e)} {s:.1f}x" for e, s in sorted(speedups.items()))
        lines += ["", f"The poly-postor crowd has {ratio:.0f}x fewer triangles; rendering it is "
                      f"faster by {text or '–'} (the textures' alpha and overdraw cost part of the gain)."]
    lines.append(END)
    text = "\n".join(lines) + "\n"
    if args.out:
        with open(args.out, encoding="utf-8") as handle:
            doc = handle.read()
        if BEGIN in doc and END in doc:
            doc = doc[:doc.index(BEGIN)] + text.rstrip("\n") + doc[doc.index(END) + len(END):]
        else:
            doc = doc.rstrip("\n") + "\n\n" + text
        with open(args.out, "w", encoding="utf-8") as handle:
            handle.write(doc)
    print(text)


if __name__ == "__main__":
    main()
