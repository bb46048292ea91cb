# SPDX-License-Identifier: GPL-3.0-or-later
"""``bin/planar-sections scanimation MODEL_OR_BLEND [MODEL ...] --frames A:B --n N --m M
--arrangement linear|radial --out DIR``: a scanimation (issue 6, thesis 7.4).

Input: a .blend with an animated mesh object (``--object``, ``--frames A:B``; its evaluated mesh
at N frames spread over A..B), or two or more mesh files, one per animation frame in the given
order. Runs the Build Scanimation operator, then writes DIR/scanimation.blend (opens on the
scanimation scene), DIR/frames/frame_0001.png ... (the viewer sliding, one frame per phase; Cycles
on the CPU at a small resolution), DIR/contact_sheet.png (those frames side by side) and
DIR/report.json (layout, sections with their frame, slice and position, timings). ``--no-render``
skips the pictures.
"""

import argparse
import os
import re
import time


def _frame_range(text):
    match = re.fullmatch(r"\s*(-?\d+)\s*:\s*(-?\d+)\s*", text)
    if not match:
        raise argparse.ArgumentTypeError(f"must be START:END (scene frames), got '{text}'")
    start, end = int(match.group(1)), int(match.group(2))
    if end < start:
        raise argparse.ArgumentTypeError(f"the range {start}:{end} is empty (END < START)")
    return start, end


def add_parser(commands, positive_float, positive_int, non_negative_float):
    parser = commands.add_parser(
        "scanimation", help="interleave an animation's sections into a scanimation",
        description="Build a scanimation (thesis 7.4): N animation frames × M slices "
                    "interleaved, with a slotted viewer; writes OUT/scanimation.blend, "
                    "OUT/frames/*.png, OUT/contact_sheet.png and OUT/report.json.")
    parser.add_argument("models", nargs="+", metavar="MODEL_OR_BLEND",
                        help="a .blend with an animated mesh, or 2+ mesh files (one per frame)")
    parser.add_argument("--frames", type=_frame_range, metavar="A:B",
                        help=".blend: the scene frames to sample (required for a .blend)")
    parser.add_argument("--n", type=positive_int,
                        help=".blend: animation frames taken evenly from A:B (default: all)")
    parser.add_argument("--m", type=positive_int, default=4, help="sections per frame (default 4)")
    parser.add_argument("--arrangement", choices=("linear", "radial"), default="linear",
                        help="linear (default): parallel sections and a sliding grille; radial: "
                             "half-planes on a turntable under a slotted disc")
    parser.add_argument("--axis", default="X", choices=("X", "Y", "Z"),
                        help="slicing axis (linear) or rotation axis (radial), default X")
    parser.add_argument("--radial-thickness", type=non_negative_float, default=0.0,
                        help="radial: section thickness in model units (default: automatic)")
    parser.add_argument("--slit", type=positive_float, default=0.6,
                        help="slit width as a fraction of one section (default 0.6)")
    parser.add_argument("--resolution", type=positive_int, default=240,
                        help="longer side of the rendered frames in pixels (default 240)")
    parser.add_argument("--samples", type=positive_int, default=16,
                        help="Cycles samples per pixel (default 16)")
    parser.add_argument("--no-render", action="store_true",
                        help="build and save the scene, render nothing")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument("--object", metavar="NAME",
                        help="the animated mesh object in the .blend (optional if it has one mesh)")
    parser.add_argument("--up", default="Z", choices=("X", "Y", "Z"),
                        help="mesh files' up axis, turned to Blender's Z (default Z)")
    parser.add_argument("--verbose", action="store_true", default=argparse.SUPPRESS,
                        help=argparse.SUPPRESS)
    return parser


def _check(args):
    from planar_sections.cli_args import MODEL_FORMATS, CliError

    extensions = [os.path.splitext(m)[1].lower() for m in args.models]
    for model, extension in zip(args.models, extensions):
        if extension not in MODEL_FORMATS:
            raise CliError(f"unsupported model format '{extension or model}' "
                           f"(use {', '.join(MODEL_FORMATS)})", status=2)
    if ".blend" in extensions:
        if len(args.models) != 1:
            raise CliError("give one .blend (an animated object) or several mesh files, not both",
                           status=2)
        if args.frames is None:
            raise CliError("a .blend needs --frames A:B: the scene frames to sample", status=2)
        if args.up != "Z":
            raise CliError("--up only applies to mesh files", status=2)
    else:
        if len(args.models) < 2:
            raise CliError("one mesh file is not an animation: give two or more mesh files (one "
                           "per frame) or a .blend with an animated object", status=2)
        if args.frames is not None or args.n is not None or args.object is not None:
            raise CliError("--frames, --n and --object apply to a .blend", status=2)
    if not 0.0 < args.slit < 1.0:
        raise CliError(f"--slit must be between 0 and 1, got {args.slit}", status=2)
    for model in args.models:
        if not os.path.isfile(model):
            raise CliError(f"model file not found: {model}")


def _load_frames(args):
    """Make the input ready for the operator: the animated object active, or the frame objects
    selected (renamed so that name order is the given order). Returns operator options."""
    import bpy
    from planar_sections import cli
    from planar_sections.operators import _select_only

    models = [os.path.abspath(m) for m in args.models]
    if models[0].lower().endswith(".blend"):
        source = cli._load_blend(models[0], args.object)
        _select_only(bpy.context, [source])
        start, end = args.frames
        return dict(source='ANIMATION', frame_start=start, frame_end=end, frames=args.n or 0)
    objects = []
    for index, model in enumerate(models):
        obj = cli._load_mesh_file(model, args.up, reset=index == 0)
        obj.name = f"Frame {index + 1:03d} {os.path.splitext(os.path.basename(model))[0]}"
        objects.append(obj)
    _select_only(bpy.context, objects)
    return dict(source='OBJECTS')


def run(args, out):
    import bpy
    from planar_sections import cli, report, scanimation, scanimation_operator
    from planar_sections.cli_args import CliError

    _check(args)
    started = time.perf_counter()
    options = _load_frames(args)
    load_s = time.perf_counter() - started
    options.update(slices=args.m, arrangement=args.arrangement.upper(), axis=args.axis,
                   radial_thickness=args.radial_thickness, slit_ratio=args.slit,
                   resolution=args.resolution)
    try:
        bpy.ops.planar_sections.scanimation(**options)
    except (RuntimeError, TypeError) as exc:
        raise CliError(cli._blender_error(exc)) from None
    run_info = dict(scanimation_operator.last_run)
    if not run_info:
        raise CliError("no scanimation was built")
    result = run_info["result"]
    scene = result["scene"]
    scene.cycles.samples = args.samples

    out_dir = os.path.abspath(args.out)
    try:
        os.makedirs(os.path.join(out_dir, "frames"), exist_ok=True)
    except OSError as exc:
        raise CliError(f"cannot create the output folder '{args.out}': {exc.strerror}") from None
    outputs = {}
    render_s = 0.0
    if not args.no_render:
        started_render = time.perf_counter()
        frames = scanimation.render_frames(scene, os.path.join(out_dir, "frames"))
        sheet = scanimation.contact_sheet(frames, os.path.join(out_dir, "contact_sheet.png"))
        render_s = time.perf_counter() - started_render
        outputs.update(frames=frames, contact_sheet=sheet)
    started_save = time.perf_counter()
    blend_path = os.path.join(out_dir, "scanimation.blend")
    try:
        bpy.ops.wm.save_as_mainfile(filepath=blend_path, check_existing=False)
    except RuntimeError as exc:
        raise CliError(f"cannot save '{blend_path}': {cli._blender_error(exc)}") from None
    save_s = time.perf_counter() - started_save

    facts = scanimation.facts(result)
    sections = [report.section_entry(name=s["name"], origin=s["origin"], normal=s["normal"],
                                     area=s["area"], num_outer=obj.planar_section.num_outer,
                                     num_holes=obj.planar_section.num_holes,
                                     has_closed_chains=obj.planar_section.has_closed_chains)
                for s, obj in zip(facts["sections"], result["sections"])]
    parameters = {"models": [os.path.abspath(m) for m in args.models], "frames": args.frames,
                  "n": facts["frames"], "m": args.m, "arrangement": args.arrangement,
                  "axis": args.axis, "slit": args.slit, "resolution": args.resolution,
                  "samples": args.samples, "source_frames": [str(f) for f in run_info["frames"]]}
    timings = {"load": load_s, "gather_frames": run_info["gather_s"], "build": run_info["build_s"],
               "render": render_s, "save": save_s}
    timings["total"] = time.perf_counter() - started
    report_path = os.path.join(out_dir, "report.json")
    document = report.build("scanimation", parameters, sections, timings,
                            {"blend": blend_path, "report": report_path, **outputs})
    document["scanimation"] = facts
    report.write(report_path, document)
    out.write(f"planar-sections: scanimation of {facts['frames']} frames × {args.m} slices = "
              f"{facts['sections_total']} sections -> {blend_path}, {report_path}\n")
    return 0
