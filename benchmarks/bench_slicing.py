# SPDX-License-Identifier: GPL-3.0-or-later
"""Slicing benchmark, run inside headless Blender (`make bench`):

1. a ~1M-triangle model (the CGAL camel, midpoint-subdivided 3 times: 1.25M triangles) sliced
   with 100 parallel planes: the core versus a loop of bmesh.ops.bisect_plane, in one process;
2. re-slicing one section while dragging it, on a 312k-triangle model (camel subdivided twice):
   the core call alone and the whole Blender update (depsgraph handler + mesh write).

Writes the figures into docs/benchmarks.md between the BEGIN/END markers (a benchmark
measures and records; it never fails a test).
    blender -b --factory-startup --python benchmarks/bench_slicing.py -- --out docs/benchmarks.md
"""
import argparse
import os
import pathlib
import platform
import statistics
import sys
import time

import bmesh
import bpy
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "addon"))

import planar_sections  # noqa: E402
from planar_sections import mesh_transfer, native_module  # noqa: E402



def subdivide(vertices, triangles):
    """1-to-4 midpoint subdivision (flat): 4x the triangles, same surface."""
    t = triangles.astype(np.int64)
    edges = np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1)
    unique, inverse = np.unique(edges, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    mids = 0.5 * (vertices[unique[:, 0]] + vertices[unique[:, 1]])
    n, m = len(vertices), len(t)
    a, b, c = (inverse[i * m:(i + 1) * m] + n for i in range(3))  # mid of (0,1), (1,2), (2,0)
    new = np.concatenate([
        np.stack([t[:, 0], a, c], 1), np.stack([t[:, 1], b, a], 1),
        np.stack([t[:, 2], c, b], 1), np.stack([a, b, c], 1)])
    return np.concatenate([vertices, mids]), new.astype(np.int32)


def model(levels):
    core = native_module.core
    mesh = core.read_mesh(str(ROOT / "data" / "meshes" / "camel.off"))
    v, t = np.array(mesh.vertices), np.array(mesh.triangles)
    for _ in range(levels):
        v, t = subdivide(v, t)
    obj = bpy.data.objects.new(f"camel_x{4 ** levels}", mesh_transfer.mesh_from_arrays("camel", v, t))
    bpy.context.scene.collection.objects.link(obj)
    return obj


def bench_parallel_planes(obj, count=100):
    core = native_module.core
    t0 = time.perf_counter()
    vertices, triangles = mesh_transfer.world_arrays(obj)
    t1 = time.perf_counter()
    slicer = core.Slicer(core.Mesh(vertices, triangles))
    t2 = time.perf_counter()
    lo, hi = vertices.min(0), vertices.max(0)
    planes = core.regular_planes(core.Style.STACKED, lo, hi, count=count, axis=2)
    contours_only = core.SliceOptions()
    contours_only.build_solid = False
    t3 = time.perf_counter()
    sections = slicer.slice(planes, contours_only)
    t4 = time.perf_counter()
    solids = core.SliceOptions()
    solids.thickness = 0.003
    slicer.slice(planes, solids)
    t5 = time.perf_counter()
    ours = {"transfer": t1 - t0, "slicer": t2 - t1, "contours": t4 - t3, "solids": t5 - t4}
    ours["total_contours"] = ours["transfer"] + ours["slicer"] + ours["contours"]
    points = sum(len(c.points) for s in sections for c in s.contours)

    # What existing slicer add-ons do: bmesh.ops.bisect_plane once per plane. The cuts go into
    # one copy of the mesh (a fresh copy per plane costs a further ~7 s each at this size).
    a = time.perf_counter()
    bm = bmesh.new()
    bm.from_mesh(obj.data)
    copy_time = time.perf_counter() - a
    bisect_time = 0.0
    cut_edges = 0
    for plane in planes:
        b = time.perf_counter()
        result = bmesh.ops.bisect_plane(bm, geom=bm.verts[:] + bm.edges[:] + bm.faces[:],
                                        plane_co=tuple(plane.origin), plane_no=tuple(plane.normal))
        bisect_time += time.perf_counter() - b
        cut_edges += sum(1 for g in result["geom_cut"] if isinstance(g, bmesh.types.BMEdge))
    bm.free()
    bisect = {"copy": copy_time, "bisect": bisect_time, "total": copy_time + bisect_time}
    return ours, bisect, points, cut_edges


def bench_drag(obj, steps=40):
    core = native_module.core
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    bpy.ops.planar_sections.add_section(orientation='X', thickness=0.005)
    section = next(o for o in bpy.data.objects if o.planar_section.is_section)
    slicer, _ = planar_sections.slicer_cache.get(obj)
    options = core.SliceOptions()
    options.thickness = 0.005
    core_times, update_times = [], []
    x0 = section.location.x
    positions = [x0 + 0.1 * np.sin(i / steps * 2 * np.pi) for i in range(steps)]
    # The core alone, then the whole Blender path (each in its own loop: the handler's planes
    # come from float32 matrices, so mixing the two would defeat the slicer's per-normal index).
    for x in positions:
        plane = core.Plane((x, 0.0, 0.0), (1.0, 0.0, 0.0))
        a = time.perf_counter()
        slicer.slice_one(plane, options)
        core_times.append(time.perf_counter() - a)
    for x in positions:
        a = time.perf_counter()
        section.location.x = x
        bpy.context.view_layer.update()  # depsgraph -> live re-slice handler -> mesh written
        update_times.append(time.perf_counter() - a)
    assert abs(section.planar_section.sliced_matrix[3] - section.matrix_world[0][3]) < 1e-9
    return core_times, update_times


def ms(x):
    return f"{1000 * x:.1f} ms"


def write_block(path, name, lines):
    """Replace (or append) the block between this part's markers in the benchmarks page."""
    begin, end = f"<!-- BEGIN slicing benchmark: {name} -->", f"<!-- END slicing benchmark: {name} -->"
    out = pathlib.Path(path)
    text = out.read_text() if out.exists() else "# Benchmarks\n"
    block = "\n".join([begin, *lines, end])
    if begin in text and end in text:
        text = text[:text.index(begin)] + block + text[text.index(end) + len(end):]
    else:
        if "## Slicing" not in text:
            text = text.rstrip() + "\n\n## Slicing\n"
        head, _, tail = text.partition("## Slicing\n")
        text = head + "## Slicing\n\n" + block + "\n" + tail
    out.write_text(text)
    print(block)


def measured():
    cpu = platform.processor() or platform.machine()
    return (f"Measured {time.strftime('%Y-%m-%d')} on {os.cpu_count()} cores ({cpu}), "
            f"Blender {bpy.app.version_string}, by `make bench` (benchmarks/bench_slicing.py).")


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", default=str(ROOT / "docs" / "benchmarks.md"))
    parser.add_argument("--parts", default="planes,drag",
                        help="comma-separated: planes (1M triangles, 100 planes vs bisect), drag")
    args = parser.parse_args(argv)
    parts = set(args.parts.split(","))
    planar_sections.register()
    if not native_module.available():
        raise SystemExit(native_module.error)
    bpy.ops.wm.read_factory_settings(use_empty=True)

    if "planes" in parts:
        big = model(3)
        ntri = len(big.data.polygons)
        ours, bisect, points, cut_edges = bench_parallel_planes(big)
        bpy.data.objects.remove(big)
        write_block(args.out, "planes", [
            measured(),
            "",
            f"**100 parallel planes through a {ntri:,}-triangle model** (CGAL camel, midpoint-subdivided 3x):",
            "",
            "| | time |",
            "|---|---|",
            f"| ours: Blender mesh → numpy (foreach_get, world space) | {ms(ours['transfer'])} |",
            f"| ours: core Mesh + Slicer (validation, edge adjacency) | {ms(ours['slicer'])} |",
            f"| ours: 100 sections, contours only ({points:,} contour points) | {ms(ours['contours'])} |",
            f"| **ours, total to contours** | **{ms(ours['total_contours'])}** |",
            f"| ours: 100 sections with triangulated 3 mm solids (same Slicer) | {ms(ours['solids'])} |",
            f"| bisect loop: Blender mesh → bmesh (once) | {ms(bisect['copy'])} |",
            f"| bisect loop: 100 × bmesh.ops.bisect_plane ({cut_edges:,} cut edges) | {ms(bisect['bisect'])} |",
            f"| **bisect loop, total** | **{ms(bisect['total'])}** |",
            "",
            f"Ratio (bisect loop total / ours total to contours): "
            f"**{bisect['total'] / ours['total_contours']:.0f}×**; "
            f"bisect alone against our slicing alone: {bisect['bisect'] / ours['contours']:.0f}×.",
        ])

    if "drag" in parts:
        mid = model(2)
        mtri = len(mid.data.polygons)
        core_times, update_times = bench_drag(mid)
        write_block(args.out, "drag", [
            measured(),
            "",
            f"**Dragging one section on a {mtri:,}-triangle model** (camel subdivided 2x), "
            f"{len(core_times)} positions:",
            "",
            "| | median | max |",
            "|---|---|---|",
            f"| core re-slice (`Slicer.slice_one`, with solid) | {ms(statistics.median(core_times))} "
            f"| {ms(max(core_times))} |",
            f"| whole Blender update (move → depsgraph handler → mesh and data written) | "
            f"{ms(statistics.median(update_times))} | {ms(max(update_times))} |",
        ])


if __name__ == "__main__":
    main()
