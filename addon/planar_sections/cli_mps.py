# SPDX-License-Identifier: GPL-3.0-or-later
"""``bin/planar-sections generate MODEL --style mps [--threshold T | --planes K] --out DIR``:
automatic minimal planar sections (issue 3, thesis Chapter 4).

Writes DIR/sections.blend (the model and its section objects), DIR/report.json (the planes with
their bin weights and covered features, the features found per type with their scores, the
symmetry planes, timings per stage) and DIR/plane_space.png (the (θ, φ) weight map at
initialisation: θ left to right 0–360°, φ bottom to top −90–90°, black 0 to white the maximum);
with ``--preview`` also DIR/preview.png, a Cycles (CPU) render of the sections.
``--style stacked|xyz|radial`` runs the regular slicing of ``slice`` instead.
"""

import argparse
import os
import time

STYLES = ("mps", "stacked", "xyz", "radial")
# The operator's feature types (mps_operator.FEATURE_TYPES; repeated here so that building the
# parser needs no bpy).
FEATURE_TYPES = ("global_axis", "global_pca", "symmetry_plane", "perpendicular_support",
                 "symmetric_support", "segment_pca", "symmetry_axis", "ridge")


def _weight(text):
    """--weight TYPE=W: a feature type's weight (W >= 0)."""
    name, sep, value = text.partition("=")
    name = name.strip().replace("-", "_")
    if not sep or name not in FEATURE_TYPES:
        raise argparse.ArgumentTypeError(
            f"must be TYPE=WEIGHT with TYPE one of {', '.join(FEATURE_TYPES)}, got '{text}'")
    try:
        weight = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: '{value}' in '{text}'") from None
    if not (weight >= 0.0 and weight < float("inf")):
        raise argparse.ArgumentTypeError(f"the weight must be >= 0, got '{text}'")
    return name, weight


def add_parser(commands, positive_float, positive_int, non_negative_float):
    from .cli_args import add_model_arguments

    parser = commands.add_parser(
        "generate", help="choose the sections automatically (minimal planar sections)",
        description="Generate sections of MODEL; --style mps chooses the few planes that cover "
                    "its shape features (thesis Chapter 4). Writes OUT/sections.blend, "
                    "OUT/report.json and OUT/plane_space.png.")
    add_model_arguments(parser, "use")
    parser.add_argument("--style", choices=STYLES, default="mps",
                        help="mps (default), or a regular style as in 'slice'")
    amount = parser.add_mutually_exclusive_group()
    amount.add_argument("--threshold", type=non_negative_float,
                        help="mps: minimum bin weight of a chosen plane (default 1)")
    amount.add_argument("--planes", type=positive_int, help="mps: choose exactly K planes")
    amount.add_argument("--count", type=positive_int, help="regular styles: number of sections")
    amount.add_argument("--spacing", type=positive_float, help="regular styles: spacing")
    parser.add_argument("--axis", default="Z", choices=("X", "Y", "Z"),
                        help="regular styles: X, Y or Z (default Z)")
    parser.add_argument("--no-global-axes", action="store_true",
                        help="mps: leave out the global X/Y/Z features (rotation invariance)")
    parser.add_argument("--no-pca", action="store_true",
                        help="mps: leave out the global principal planes/axis")
    parser.add_argument("--no-symmetry-planes", action="store_true",
                        help="mps: leave out the reflective symmetry planes")
    parser.add_argument("--no-symmetry-voting", action="store_true",
                        help="mps: symmetry plane candidates only from the principal and X/Y/Z "
                             "planes (no point-pair voting)")
    parser.add_argument("--no-symmetry-axes", action="store_true",
                        help="mps: leave out the rotational symmetry axes")
    parser.add_argument("--weight", type=_weight, action="append", default=[],
                        metavar="TYPE=W",
                        help="mps: weight of a feature type (default 1; repeatable): "
                             + ", ".join(FEATURE_TYPES))
    parser.add_argument("--segments", action="store_true",
                        help="mps: also segment the model and use each segment's principal "
                             "planes or axis (slower)")
    parser.add_argument("--cover-segments", action="store_true",
                        help="mps with --segments: extra planes for segments no plane cuts")
    parser.add_argument("--ridges", action="store_true",
                        help="mps: also use ridge and valley curves (slower)")
    parser.add_argument("--no-refine", action="store_true",
                        help="mps: keep the plane-space bins (no area refinement)")
    parser.add_argument("--preview", action="store_true",
                        help="mps: also render OUT/preview.png of the sections (Cycles, CPU)")
    parser.add_argument("--thickness", type=positive_float,
                        help="material thickness in model units (default 1%% of the largest "
                             "bounding-box extent)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    return parser


def _check(args):
    from planar_sections.cli_args import CliError, check_model

    check_model(args)
    if args.style == "mps" and (args.count is not None or args.spacing is not None):
        raise CliError("--count and --spacing apply to the regular styles; use --threshold or "
                       "--planes with --style mps", status=2)
    if args.style != "mps" and (args.threshold is not None or args.planes is not None):
        raise CliError(f"--threshold and --planes apply to --style mps, not {args.style}", status=2)
    if args.style != "mps" and args.count is None and args.spacing is None:
        raise CliError(f"--style {args.style} needs --count or --spacing", status=2)


def write_weight_map(path, weight_map):
    """The plane-space picture as a greyscale PNG (Blender's image writer)."""
    import bpy
    from planar_sections.mps_operator import weight_map_rgba

    rgba = weight_map_rgba(weight_map)
    rows, cols = rgba.shape[:2]
    image = bpy.data.images.new("Plane space", cols, rows, alpha=False)
    try:
        image.pixels.foreach_set(rgba.ravel())  # row 0 is the bottom row: φ = −90°
        image.filepath_raw = path
        image.file_format = 'PNG'
        image.save()
    finally:
        bpy.data.images.remove(image)


def render_preview(path, sections, size=(480, 360), samples=16, colours=False):
    """A PNG of the section objects (the source hidden), seen from the front-right above, by
    Cycles on the CPU so it works headless. ``colours``: each section in its own colour
    (temporary materials, removed afterwards)."""
    import bpy
    import numpy as np
    from mathutils import Vector
    from planar_sections import cycles_render
    from planar_sections.camera_rig import camera_looking_at

    scene = bpy.context.scene
    painted = []
    if colours:
        from planar_sections.mps_operator import _palette

        for obj, colour in zip(sections, _palette(len(sections))):
            material = bpy.data.materials.new(f"Preview {obj.name}")
            material.use_nodes = True
            bsdf = material.node_tree.nodes.get("Principled BSDF")
            if bsdf is not None:
                bsdf.inputs["Base Color"].default_value = colour
            material.diffuse_color = colour
            painted.append((obj, list(obj.data.materials), material))
            obj.data.materials.clear()
            obj.data.materials.append(material)
    hidden = [o for o in scene.objects if o not in sections and not o.hide_render]
    for obj in hidden:
        obj.hide_render = True
    corners = np.array([(o.matrix_world @ Vector(c))[:] for o in sections for c in o.bound_box])
    low, high = corners.min(axis=0), corners.max(axis=0)
    center, radius = (low + high) / 2.0, float(np.linalg.norm(high - low)) / 2.0 or 1.0
    direction = Vector((1.0, -1.4, 0.9)).normalized()
    camera = camera_looking_at("Preview camera", center.tolist(), direction, radius * 3.2, lens=50.0)
    sun_data = bpy.data.lights.new("Preview sun", 'SUN')
    sun_data.energy = 3.0
    sun = bpy.data.objects.new("Preview sun", sun_data)
    sun.rotation_euler = direction.to_track_quat('Z', 'Y').to_euler()
    for obj in (camera, sun):
        scene.collection.objects.link(obj)
    previous = (scene.camera, scene.render.engine, scene.render.filepath)
    try:
        scene.camera = camera
        cycles_render.use_cycles_cpu(scene, size, samples)
        scene.render.filepath = path
        if scene.world is None:
            scene.world = bpy.data.worlds.new("Preview world")
        scene.world.color = (0.25, 0.27, 0.3)
        bpy.ops.render.render(write_still=True)
    finally:
        scene.camera, scene.render.engine, scene.render.filepath = previous
        for obj in (camera, sun):
            bpy.data.objects.remove(obj, do_unlink=True)
        for obj in hidden:
            obj.hide_render = False
        for obj, materials, material in painted:
            obj.data.materials.clear()
            for m in materials:
                obj.data.materials.append(m)
            bpy.data.materials.remove(material)


def run(args, out):
    import bpy
    import numpy as np
    from planar_sections import cli, mps_operator, report
    from planar_sections.cli_args import CliError

    _check(args)
    if args.style != "mps":
        if args.thickness is None:
            raise CliError(f"--style {args.style} needs --thickness", status=2)
        return cli._slice(args, out)

    started = time.perf_counter()
    model, source = cli.load_model(args)
    load_s = time.perf_counter() - started

    thickness = args.thickness
    if thickness is None:
        corners = np.array([source.matrix_world @ v.co for v in source.data.vertices])
        extent = float((corners.max(axis=0) - corners.min(axis=0)).max()) if len(corners) else 0.0
        thickness = max(0.01 * extent, 1e-6)
    options = dict(thickness=thickness, refine=not args.no_refine,
                   global_axes=not args.no_global_axes, global_pca=not args.no_pca,
                   symmetry_planes=not args.no_symmetry_planes,
                   symmetry_voting=not args.no_symmetry_voting,
                   symmetry_axes=not args.no_symmetry_axes, segments=args.segments,
                   ridges=args.ridges, cover_segments=args.cover_segments)
    weights = dict(args.weight)
    options.update({f"weight_{name}": value for name, value in weights.items()})
    if args.planes is not None:
        options.update(mode='COUNT', count=args.planes)
    else:
        options.update(mode='THRESHOLD', threshold=1.0 if args.threshold is None else args.threshold)
    try:
        bpy.ops.planar_sections.generate_minimal_sections(**options)
    except (RuntimeError, TypeError) as exc:
        raise CliError(cli._blender_error(exc)) from None
    run_info = dict(mps_operator.last_run)
    if not run_info:
        raise CliError("no sections were made")

    out_dir = os.path.abspath(args.out)
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as exc:
        raise CliError(f"cannot create the output folder '{args.out}': {exc.strerror}") from None
    started_save = time.perf_counter()
    picture = os.path.join(out_dir, "plane_space.png")
    write_weight_map(picture, np.asarray(run_info["weight_map"]))
    outputs = {"plane_space": picture}
    if args.preview:
        preview = os.path.join(out_dir, "preview.png")
        render_preview(preview, [bpy.data.objects[name] for name in run_info["objects"]])
        outputs["preview"] = preview
    blend_path = os.path.join(out_dir, "sections.blend")
    try:
        bpy.ops.wm.save_as_mainfile(filepath=blend_path, check_existing=False)
    except RuntimeError as exc:
        raise CliError(f"cannot save '{blend_path}': {cli._blender_error(exc)}") from None
    save_s = time.perf_counter() - started_save

    sections = [report.section_entry(**facts) for facts in run_info["sections"]]
    facts = run_info["mps"]
    parameters = {"model": model, "object": source.name, "style": "mps",
                  "threshold": options.get("threshold"), "planes": args.planes,
                  "thickness": thickness, "refine": options["refine"],
                  "global_axes": options["global_axes"], "global_pca": options["global_pca"],
                  "symmetry_planes": options["symmetry_planes"],
                  "symmetry_voting": options["symmetry_voting"],
                  "symmetry_axes": options["symmetry_axes"], "segments": args.segments,
                  "ridges": args.ridges, "cover_segments": args.cover_segments,
                  "weights": {name: weights.get(name, 1.0) for name in FEATURE_TYPES}}
    timings = {"load": load_s, "features": facts["timings"]["features"],
               "select": facts["timings"]["select"], "refine": facts["timings"]["refine"],
               "mps": run_info["mps_s"], "slice": run_info["slice_s"],
               "build_scene": run_info["build_scene_s"], "save": save_s}
    timings["total"] = time.perf_counter() - started
    report_path = os.path.join(out_dir, "report.json")
    document = report.build("generate", parameters, sections, timings,
                            {"blend": blend_path, "report": report_path, **outputs})
    document["mps"] = {key: facts[key] for key in
                       ("planes", "features", "feature_counts", "symmetries", "symmetry_axes",
                        "normalization",
                        "num_segments", "num_ridges", "segmentation_error")}
    report.write(report_path, document)
    out.write(f"planar-sections: {len(sections)} minimal sections of '{source.name}' -> "
              f"{blend_path}, {report_path}\n")
    return 0
