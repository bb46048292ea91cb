# SPDX-License-Identifier: GPL-3.0-or-later
"""``bin/planar-sections polypostor MODEL --out DIR [--crowd K] [--resolution R] [--up Y]
[--planes K | --threshold T | --tolerance IOU]``: a poly-postor (issue 6, thesis 7.6).

Writes DIR/polypostor.blend (the model, the impostor with its textures packed, the crowd and
its camera), DIR/textures/*.png (front and back of every plane), DIR/report.json (planes, texture
files, silhouette IoU per view and mean, timings, triangle counts of the impostor and the model,
and of the crowd as impostors and as models) and DIR/preview.png (a small Cycles render of the
crowd, or of the poly-postor when there is no crowd).
"""

import argparse
import math
import os
import time

PREVIEW_SIZE = (320, 180)


def _depth(text):
    value = text.lower()
    if value in ("auto", "full"):
        return value
    try:
        number = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be auto, full or a fraction in (0, 1], got '{text}'") from None
    if not (math.isfinite(number) and 0.0 < number <= 1.0):
        raise argparse.ArgumentTypeError(f"must be auto, full or a fraction in (0, 1], got '{text}'")
    return number


def add_parser(commands, positive_float, positive_int, non_negative_float):
    from .cli_args import add_model_arguments, number

    parser = commands.add_parser(
        "polypostor", help="build a poly-postor (textured section planes) and a crowd of it",
        description="Render MODEL from both sides of each section plane (its minimal sections, "
                    "or more until the silhouettes match: --tolerance) and build a light-weight "
                    "textured impostor and a crowd of its instances. Writes OUT/polypostor.blend, "
                    "OUT/textures/, OUT/report.json and OUT/preview.png.")
    add_model_arguments(parser, "use")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    amount = parser.add_mutually_exclusive_group()
    amount.add_argument("--planes", type=positive_int, help="exactly K minimal-section planes")
    amount.add_argument("--threshold", type=non_negative_float,
                        help="minimal sections at this bin-weight threshold (default: grow to "
                             "--tolerance)")
    amount.add_argument("--tolerance", type=number(float, lambda v: 0.0 < v <= 1.0, "in (0, 1]"),
                        help="add planes below the MPS threshold until the mean silhouette IoU "
                             "over 8 views reaches this (default 0.82)")
    parser.add_argument("--max-planes", type=positive_int, default=12,
                        help="with --tolerance: at most this many planes (default 12)")
    parser.add_argument("--depth", type=_depth, default="auto",
                        help="texture depth: auto (default), full (the whole model, the thesis's "
                             "textures) or a slab half-depth as a fraction of the model's extent")
    parser.add_argument("--crowd", type=number(int, lambda v: v >= 0, ">= 0"), default=100,
                        help="instances in the crowd (default 100; 0: none)")
    parser.add_argument("--resolution", type=number(int, lambda v: 8 <= v <= 4096, "8 to 4096"),
                        default=256, help="texture size in pixels (default 256)")
    parser.add_argument("--samples", type=positive_int, default=16,
                        help="Cycles samples per texture pixel (default 16)")
    parser.add_argument("--seed", type=number(int, lambda v: v >= 0, ">= 0"), default=0,
                        help="random yaw of the crowd (default 0)")
    parser.add_argument("--no-preview", action="store_true", help="do not render OUT/preview.png")
    return parser


def _check(args):
    from planar_sections.cli_args import check_model

    check_model(args)


def render_crowd_preview(path, scene, camera, hide, size=PREVIEW_SIZE, samples=8):
    """A small Cycles (CPU) render through ``camera`` with the objects in ``hide`` hidden."""
    from planar_sections import cycles_render

    hidden = [o for o in hide if not o.hide_render]
    for obj in hidden:
        obj.hide_render = True
    previous = (scene.camera, scene.render.engine, scene.render.filepath, scene.world)
    world = None
    try:
        scene.camera = camera
        cycles_render.use_cycles_cpu(scene, size, samples)
        scene.cycles.transparent_max_bounces = 64
        scene.render.filepath = path
        if scene.world is None:
            import bpy

            world = scene.world = bpy.data.worlds.new("Preview world")
            world.color = (0.04, 0.05, 0.07)
        import bpy

        bpy.ops.render.render(write_still=True)
    finally:
        scene.camera, scene.render.engine, scene.render.filepath, scene.world = previous
        if world is not None:
            import bpy

            bpy.data.worlds.remove(world)
        for obj in hidden:
            obj.hide_render = False


def run(args, out):
    import bpy
    from planar_sections import cli, polypostor_operator, report
    from planar_sections.cli_args import CliError

    _check(args)
    started = time.perf_counter()
    model, source = cli.load_model(args)
    load_s = time.perf_counter() - started

    out_dir = os.path.abspath(args.out)
    texture_dir = os.path.join(out_dir, "textures")
    try:
        os.makedirs(texture_dir, exist_ok=True)
    except OSError as exc:
        raise CliError(f"cannot create the output folder '{args.out}': {exc.strerror}") from None

    options = dict(planes_from='MPS', resolution=args.resolution, samples=args.samples,
                   crowd=args.crowd, seed=args.seed, texture_dir=texture_dir,
                   max_planes=args.max_planes)
    if args.planes is not None:
        options.update(mode='COUNT', count=args.planes)
    elif args.threshold is not None:
        options.update(mode='THRESHOLD', threshold=args.threshold)
    else:
        options.update(mode='TOLERANCE', tolerance=0.82 if args.tolerance is None else args.tolerance)
    if args.depth == "full":
        options.update(depth_mode='FULL')
    elif args.depth != "auto":
        options.update(depth_mode='SLAB', depth=args.depth)
    try:
        bpy.ops.planar_sections.build_polypostor(**options)
    except (RuntimeError, TypeError) as exc:
        raise CliError(cli._blender_error(exc)) from None
    run_info = dict(polypostor_operator.last_run)
    if not run_info:
        raise CliError("no poly-postor was made")

    outputs = {}
    scene = bpy.context.scene
    impostor = bpy.data.objects[run_info["impostor"]]
    crowd = bpy.data.objects.get(run_info["crowd"]) if run_info["crowd"] else None
    preview_s = 0.0
    if not args.no_preview:
        started_preview = time.perf_counter()
        preview = os.path.join(out_dir, "preview.png")
        if crowd is not None and scene.camera is not None:
            render_crowd_preview(preview, scene, scene.camera, [source, impostor])
        else:  # the poly-postor alone, from the front-right above
            from planar_sections import cli_mps

            cli_mps.render_preview(preview, [impostor], size=PREVIEW_SIZE, samples=8)
        outputs["preview"] = preview
        preview_s = time.perf_counter() - started_preview

    started_save = time.perf_counter()
    blend_path = os.path.join(out_dir, "polypostor.blend")
    try:
        bpy.ops.wm.save_as_mainfile(filepath=blend_path, check_existing=False)
    except RuntimeError as exc:
        raise CliError(f"cannot save '{blend_path}': {cli._blender_error(exc)}") from None
    save_s = time.perf_counter() - started_save

    depth = run_info["depth"]
    parameters = {"model": model, "object": source.name, "up": args.up,
                  "mode": options["mode"].lower(), "planes": args.planes,
                  "threshold": args.threshold, "tolerance": options.get("tolerance"),
                  "max_planes": args.max_planes, "depth": args.depth,
                  "resolution": args.resolution, "samples": args.samples,
                  "crowd": args.crowd, "seed": args.seed}
    timings = dict(load=load_s, **run_info["timings"], preview=preview_s, save=save_s)
    timings["total"] = time.perf_counter() - started
    report_path = os.path.join(out_dir, "report.json")
    document = report.build("polypostor", parameters, [], timings,
                            {"blend": blend_path, "report": report_path, "textures": texture_dir,
                             **outputs})
    document["polypostor"] = {
        "impostor": impostor.name, "crowd": crowd.name if crowd else None,
        "crowd_count": run_info["crowd_count"],
        "num_planes": len(run_info["planes"]), "planes": run_info["planes"],
        "texture_files": [p for plane in run_info["planes"]
                          for p in (plane["textures"]["front"], plane["textures"]["back"])],
        "texture_resolution": args.resolution,
        "depth": depth if math.isfinite(depth) else None,
        "depth_fraction": run_info["depth_fraction"] if math.isfinite(depth) else None,
        "silhouette": {"views": run_info["views"], "iou": run_info["iou"],
                       "mean_iou": run_info["mean_iou"], "min_iou": run_info["min_iou"],
                       "view_resolution": run_info["view_frames"][0].width,
                       "elevation_deg": 15.0},
        "search": [dict(h, depth=h["depth"] if math.isfinite(h["depth"]) else None)
                   for h in run_info["history"]],
        "triangles": run_info["triangles"],
    }
    report.write(report_path, document)
    out.write(f"planar-sections: poly-postor of '{source.name}' with {len(run_info['planes'])} "
              f"planes (silhouette IoU {run_info['mean_iou']:.2f}), crowd of {run_info['crowd_count']} "
              f"-> {blend_path}, {report_path}\n")
    return 0
