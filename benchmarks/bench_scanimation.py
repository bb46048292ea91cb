# SPDX-License-Identifier: GPL-3.0-or-later
"""Scanimation benchmark (issue 6, thesis 7.4): build and render times of scanimations of the
built-in elephant turning a quarter turn about its up axis (an object animation, sampled through
the evaluated mesh of each frame), for several n × m, linear and radial; and the pictures of
docs/scenes.md (an overview of the apparatus, the frames seen through the grille).

    blender -b --factory-startup --python-exit-code 1 --python benchmarks/bench_scanimation.py \
        -- [--out docs/benchmarks.md] [--images docs/images]

Replaces the block between the "scanimation benchmark" markers in --out (or appends it).
"""

import argparse
import math
import os
import pathlib
import platform
import sys
import tempfile
import time

import bpy

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "addon"))

BEGIN, END = "<!-- BEGIN scanimation benchmark -->", "<!-- END scanimation benchmark -->"
CASES = (("LINEAR", 4, 8), ("LINEAR", 8, 8), ("LINEAR", 8, 16), ("RADIAL", 8, 8))
RESOLUTION, SAMPLES = 240, 16


def turning_elephant(frames):
    from planar_sections import cli

    obj = cli._load_mesh_file(str(ROOT / "data" / "models" / "elephant.off"), "Y")
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, frames
    for frame, angle in ((1, 0.0), (frames, math.pi / 2)):
        obj.rotation_euler = (0.0, 0.0, angle)
        obj.keyframe_insert("rotation_euler", frame=frame)
    for curve in obj.animation_data.action.fcurves:
        for key in curve.keyframe_points:
            key.interpolation = 'LINEAR'
    scene.frame_set(1)
    return obj


def run_case(arrangement, n, m, folder):
    from planar_sections import scanimation, scanimation_operator

    obj = turning_elephant(n)
    for other in bpy.context.selected_objects:
        other.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    started = time.perf_counter()
    bpy.ops.planar_sections.scanimation(source='ANIMATION', frame_start=1, frame_end=n, frames=n,
                                        slices=m, arrangement=arrangement,
                                        axis='X' if arrangement == 'LINEAR' else 'Z',
                                        resolution=RESOLUTION)
    total_build = time.perf_counter() - started
    run = dict(scanimation_operator.last_run)
    scene = run["result"]["scene"]
    scene.cycles.samples = SAMPLES
    started = time.perf_counter()
    paths = scanimation.render_frames(scene, folder, prefix=f"{arrangement.lower()}_{n}x{m}")
    render_s = time.perf_counter() - started
    triangles = sum(len(o.data.polygons) for o in run["result"]["sections"])
    return dict(arrangement=arrangement.lower(), n=n, m=m, model_triangles=len(obj.data.polygons), gather=run["gather_s"],
                build=run["build_s"], total_build=total_build, render=render_s,
                per_frame=render_s / n, triangles=triangles,
                size=(scene.render.resolution_x, scene.render.resolution_y),
                result=run["result"], paths=paths)


def overview(result, path, size=(480, 300), samples=32):
    """A perspective picture of the whole apparatus: grille, sections, viewer's side."""
    from mathutils import Vector

    scene = result["scene"]
    sections = result["sections"]
    corners = [o.matrix_world @ Vector(c) for o in sections for c in o.bound_box]
    low = Vector([min(c[i] for c in corners) for i in range(3)])
    high = Vector([max(c[i] for c in corners) for i in range(3)])
    center, radius = (low + high) / 2, (high - low).length / 2
    from planar_sections.camera_rig import camera_looking_at

    camera = camera_looking_at("Overview camera", center, (-1.2, 1.4, 1.0), radius * 3.6)
    scene.collection.objects.link(camera)
    previous = scene.camera, scene.render.resolution_x, scene.render.resolution_y, scene.cycles.samples
    try:
        scene.camera = camera
        scene.render.resolution_x, scene.render.resolution_y = size
        scene.cycles.samples = samples
        scene.frame_set(1)
        scene.render.filepath = str(path)
        bpy.ops.render.render(write_still=True, scene=scene.name)
    finally:
        scene.camera, scene.render.resolution_x, scene.render.resolution_y, scene.cycles.samples = previous
        bpy.data.objects.remove(camera, do_unlink=True)


def write_block(path, lines):
    out = pathlib.Path(path)
    text = out.read_text() if out.exists() else "# Benchmarks\n"
    block = "\n".join([BEGIN, *lines, END])
    if BEGIN in text and END in text:
        text = text[:text.index(BEGIN)] + block + text[text.index(END) + len(END):]
    else:
        text = text.rstrip() + "\n\n" + block + "\n"
    out.write_text(text)
    print(block)


def main():
    from planar_sections import scanimation

    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", default=str(ROOT / "docs" / "benchmarks.md"))
    parser.add_argument("--images", default=str(ROOT / "docs" / "images"))
    args = parser.parse_args(argv)
    import planar_sections

    planar_sections.register()
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for arrangement, n, m in CASES:
            facts = run_case(arrangement, n, m, folder)
            rows.append(facts)
            if (arrangement, n, m) == ("LINEAR", 8, 16) and args.images:
                images = pathlib.Path(args.images)
                images.mkdir(parents=True, exist_ok=True)
                scanimation.contact_sheet(facts["paths"], str(images / "scanimation_frames.png"),
                                          columns=4)
                overview(facts["result"], images / "scanimation_overview.png")
    cpu = platform.processor() or platform.machine()
    lines = [
        "## Scanimation (issue 6, docs/scenes.md)",
        "",
        f"Measured {time.strftime('%Y-%m-%d')} on {os.cpu_count()} cores ({cpu}), Blender "
        f"{bpy.app.version_string}, by benchmarks/bench_scanimation.py. The built-in elephant "
        f"({rows[0]['model_triangles']} triangles) turning a quarter turn, n frames sampled from its animation (evaluated "
        "mesh per frame); *gather* = evaluating the n frames and copying them to the core, "
        "*build* = core layout and sections + the Blender scene (sections, apparatus, camera); "
        f"render = Cycles on the CPU, {SAMPLES} samples, the n frames of the viewer sliding.",
        "",
        "| arrangement | n × m | sections | section triangles | gather | build | render (n frames) | per frame | frame size |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['arrangement']} | {r['n']} × {r['m']} | {r['n'] * r['m']} | "
                     f"{r['triangles']} | {1000 * r['gather']:.0f} ms | {1000 * r['build']:.0f} ms | "
                     f"{r['render']:.1f} s | {r['per_frame']:.2f} s | {r['size'][0]}×{r['size'][1]} |")
    write_block(args.out, lines)


if __name__ == "__main__":
    main()
