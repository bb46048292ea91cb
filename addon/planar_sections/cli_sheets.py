# SPDX-License-Identifier: GPL-3.0-or-later
"""``bin/planar-sections sheets``: cut sheets from the section objects of a .blend, or from the
regular sections of a mesh file (sliced on the spot). Arguments are bpy-free; the handler runs
inside Blender (called from cli.py)."""

import argparse
import os
import time

from . import cut_sheets

STYLES = ("stacked", "xyz", "radial")


def add_parser(commands, positive_float, positive_int, non_negative_float):
    p = commands.add_parser(
        "sheets", help="export laser-cutter cut sheets (SVG, DXF) of sections",
        description="Cut sheets of the section objects in a .blend (or of regular sections of a "
                    "mesh file): slits, kerf compensation, nesting; writes DIR/sheet_N.svg, "
                    "DIR/sheet_N.dxf and DIR/sheets.json. Lengths in mm.")
    p.add_argument("model", metavar="BLEND_OR_MODEL",
                   help="a .blend with section objects, or a mesh file (.obj .ply .stl .off)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    p.add_argument("--preset", choices=sorted(cut_sheets.MATERIAL_PRESETS),
                   help="material preset (thickness, kerf, clearance); options below override it")
    d = cut_sheets.SheetSettings()
    p.add_argument("--sheet-width", type=positive_float, help=f"mm (default {d.sheet_width:g})")
    p.add_argument("--sheet-height", type=positive_float, help=f"mm (default {d.sheet_height:g})")
    p.add_argument("--thickness", type=positive_float, help=f"material thickness, mm (default {d.thickness:g})")
    p.add_argument("--kerf", type=non_negative_float, help=f"mm (default {d.kerf:g})")
    p.add_argument("--clearance", type=non_negative_float, help=f"slot clearance, mm (default {d.clearance:g})")
    p.add_argument("--spacing", type=non_negative_float, help=f"between parts, mm (default {d.spacing:g})")
    p.add_argument("--margin", type=non_negative_float, help=f"sheet margin, mm (default {d.margin:g})")
    p.add_argument("--mm-per-unit", type=positive_float,
                   help="mm per model unit (default: from the .blend's unit scale, else 1000)")
    p.add_argument("--format", default="svg,dxf", help="svg, dxf or svg,dxf (default)")
    p.add_argument("--no-labels", action="store_true", help="no engraved labels")
    p.add_argument("--nesting", choices=cut_sheets.NESTING_METHODS, default="libnest2d",
                   help="libnest2d (default) or shelf (bounding boxes)")
    p.add_argument("--paper-mode", action="store_true",
                   help="foldable material (3.1.7): locked cycles get bridges and holes")
    p.add_argument("--style", choices=STYLES, default="xyz", help="mesh files: sections to cut (default xyz)")
    p.add_argument("--count", type=positive_int, default=2, help="mesh files: sections per axis (default 2)")
    p.add_argument("--verbose", action="store_true", default=argparse.SUPPRESS, help=argparse.SUPPRESS)
    return p


def settings_from_args(args, mm_per_unit):
    over = {}
    for name in ("sheet_width", "sheet_height", "thickness", "kerf", "clearance", "spacing", "margin"):
        v = getattr(args, name)
        if v is not None:
            over[name] = v
    over["mm_per_unit"] = args.mm_per_unit or mm_per_unit
    over["labels"] = not args.no_labels
    over["nesting"] = getattr(args, "nesting", "libnest2d")
    over["paper_mode"] = bool(getattr(args, "paper_mode", False))
    if args.preset:
        return cut_sheets.SheetSettings.from_preset(args.preset, **over)
    return cut_sheets.SheetSettings(**over)


def formats_from_args(text):
    formats = tuple(f.strip().lower() for f in text.split(",") if f.strip())
    bad = [f for f in formats if f not in ("svg", "dxf")]
    if bad or not formats:
        raise ValueError(f"--format must list svg and/or dxf, got '{text}'")
    return formats


def run(args, out):
    """The handler (inside Blender)."""
    import bpy  # noqa: F401  (Blender only)
    from . import sheet_export, sheet_objects
    from .cli import _blender_error, _ensure_addon
    from .cli_args import CliError

    started = time.perf_counter()
    model = os.path.abspath(args.model)
    if not os.path.isfile(model):
        raise CliError(f"model file not found: {args.model}")
    try:
        formats = formats_from_args(args.format)
    except ValueError as exc:
        raise CliError(str(exc), status=2) from None
    bpy.ops.wm.read_factory_settings(use_empty=True)
    core = _ensure_addon()
    if model.lower().endswith(".blend"):
        try:
            with bpy.data.libraries.load(model, link=False) as (data_from, data_to):
                data_to.objects = list(data_from.objects)
                data_to.scenes = list(data_from.scenes)[:1]
        except (OSError, RuntimeError) as exc:
            raise CliError(f"cannot read '{model}': {_blender_error(exc)}") from None
        objects = [o for o in data_to.objects if o is not None and o.type == 'MESH'
                   and o.planar_section.is_section]
        if not objects:
            raise CliError(f"'{args.model}' has no section objects (slice it first)")
        scenes = [s for s in data_to.scenes if s is not None]
        mm = 1000.0 * (scenes[0].unit_settings.scale_length if scenes else 1.0)
        records = sheet_objects.records_from_objects(sorted(objects, key=lambda o: o.name))
    else:
        try:
            mesh = core.read_mesh(model)
        except core.Error as exc:
            raise CliError(f"cannot read model '{args.model}': {' '.join(str(exc).split())}") from None
        lo, hi = mesh.bounds()
        style = {"stacked": core.Style.STACKED, "xyz": core.Style.XYZ, "radial": core.Style.RADIAL}[args.style]
        planes = core.regular_planes(style, lo, hi, count=args.count)
        opts = core.SliceOptions()
        opts.build_solid = False
        sections = core.Slicer(mesh).slice(planes, opts)
        base = os.path.splitext(os.path.basename(model))[0]
        keep = [(f"{base} {args.style} {i + 1:03d}", s) for i, s in enumerate(sections) if not s.empty]
        records = sheet_export.records_from_sections([s for _, s in keep], [n for n, _ in keep])
        mm = 1000.0
    try:
        settings = settings_from_args(args, mm)
        manifest = sheet_export.export(core, records, os.path.abspath(args.out), settings, formats)
    except (cut_sheets.CutSheetError, core.Error) as exc:
        raise CliError(str(exc)) from None
    except OSError as exc:
        raise CliError(f"cannot write to '{args.out}': {exc.strerror}") from None
    for w in manifest["warnings"]:
        out.write(f"planar-sections: warning: {w}\n")
    out.write(f"planar-sections: {manifest['num_parts']} parts on {manifest['num_sheets']} sheet(s) "
              f"(utilisation {100 * manifest['utilisation']:.1f} %) -> {args.out} "
              f"in {time.perf_counter() - started:.2f} s\n")
    return 0
