# SPDX-License-Identifier: GPL-3.0-or-later
"""``bin/planar-sections import FILE --out DIR``: a FlatFab model (.txt) as section objects.

Writes DIR/sections.blend (one section object per FlatFab plane, in the collection
"FlatFab: <name>") and DIR/report.json. A malformed file ends in one line naming the line of
the file, e.g. ``planar-sections: error: ant.txt: line 17: expected 'P x y z', got '...'``.
"""

import argparse
import os
import time


def add_parser(commands, positive_float):
    parser = commands.add_parser(
        "import", help="import a FlatFab model (.txt) as section objects",
        description="Import FILE (a FlatFab model, Y-up inches) as section objects in metres; "
                    "writes OUT/sections.blend and OUT/report.json.")
    parser.add_argument("file", metavar="FILE", help="a FlatFab model file (.txt)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument("--thickness", type=positive_float, default=0.125,
                        help="material thickness in inches (default 1/8, FlatFab's)")
    parser.add_argument("--verbose", action="store_true", default=argparse.SUPPRESS,
                        help=argparse.SUPPRESS)
    return parser


def run(args, out):
    import bpy
    from planar_sections import flatfab_format, flatfab_import, report
    from planar_sections.cli import _blender_error, _ensure_addon
    from planar_sections.cli_args import CliError

    started = time.perf_counter()
    path = os.path.abspath(args.file)
    if not os.path.isfile(path):
        raise CliError(f"FlatFab file not found: {args.file}")
    bpy.ops.wm.read_factory_settings(use_empty=True)
    _ensure_addon()
    name = os.path.basename(path)
    try:
        objects = flatfab_import.import_file(bpy.context, path, args.thickness)
    except flatfab_format.FlatFabError as exc:
        raise CliError(f"{name}: {exc}") from None
    except OSError as exc:
        raise CliError(f"cannot read '{args.file}': {exc.strerror or exc}") from None
    except ValueError as exc:
        raise CliError(f"cannot import '{args.file}': {exc}") from None
    run_info = dict(flatfab_import.last_run)

    out_dir = os.path.abspath(args.out)
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as exc:
        raise CliError(f"cannot create the output folder '{args.out}': {exc.strerror}") from None
    blend_path = os.path.join(out_dir, "sections.blend")
    started_save = time.perf_counter()
    try:
        bpy.ops.wm.save_as_mainfile(filepath=blend_path, check_existing=False)
    except RuntimeError as exc:
        raise CliError(f"cannot save '{blend_path}': {_blender_error(exc)}") from None
    save_s = time.perf_counter() - started_save

    sections = []
    for obj in objects:
        props = obj.planar_section
        matrix = obj.matrix_world
        sections.append(report.section_entry(
            obj.name, matrix.translation, matrix.col[2].xyz.normalized(), props.area,
            props.num_outer, props.num_holes, props.has_closed_chains))
    report_path = os.path.join(out_dir, "report.json")
    parameters = {"file": path, "thickness_in": args.thickness,
                  "unit_scale": run_info.get("unit_scale", 1.0)}
    timings = {"parse": run_info.get("parse_s", 0.0), "build": run_info.get("build_s", 0.0),
               "build_scene": run_info.get("build_scene_s", 0.0), "save": save_s}
    timings["total"] = time.perf_counter() - started
    data = report.build("import", parameters, sections, timings,
                        {"blend": blend_path, "report": report_path})
    data["num_planes"] = run_info.get("num_planes", len(sections))
    data["skipped_planes"] = run_info.get("skipped", [])
    report.write(report_path, data)
    out.write(f"planar-sections: {len(sections)} sections from '{name}' -> {blend_path}, "
              f"{report_path}\n")
    return 0
