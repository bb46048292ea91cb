# SPDX-License-Identifier: GPL-3.0-or-later
"""Headless entry point of ``bin/planar-sections``, run inside Blender:

    blender -b --factory-startup --python addon/planar_sections/cli.py -- slice MODEL ...

It enables the add-on from the source tree (the folder above this file goes on sys.path) and
runs the same operators as the UI. Bad input ends in ONE line on stderr,
``planar-sections: error: ...``, and exit status 1 (2 for bad arguments). bin/planar-sections
hides Blender's own output and hands this script its real stdout/stderr as file descriptors
(PLANAR_SECTIONS_STDOUT_FD / PLANAR_SECTIONS_STDERR_FD).
"""

import math
import os
import sys
import time


def _user_stream(variable, fallback):
    fd = os.environ.get(variable)
    if fd and fd.isdigit():
        try:
            return os.fdopen(int(fd), "w", closefd=False)
        except OSError:
            pass
    return fallback


def _one_line(message):
    return " ".join(str(message).split())


def _blender_error(exc):
    """The message of an operator's RuntimeError ('Error: ...' lines) as one line."""
    text = _one_line(exc)
    return text[len("Error: "):] if text.startswith("Error: ") else text


def _ensure_addon():
    import planar_sections
    from planar_sections import native_module
    import bpy

    if not hasattr(bpy.types.Object, "planar_section"):
        planar_sections.register()
    # Re-running a command into the same folder replaces its .blend without a .blend1 backup.
    bpy.context.preferences.filepaths.save_version = 0
    if not native_module.available():
        from planar_sections.cli_args import CliError
        raise CliError(native_module.error)
    return native_module.core


# Rotations taking a file's up axis to Blender's Z (Y up as Blender's OBJ importer reads it).
_UP_TO_Z = {
    "Z": ((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    "Y": ((1, 0, 0), (0, 0, -1), (0, 1, 0)),
    "X": ((0, 1, 0), (0, 0, 1), (1, 0, 0)),
}


def _load_mesh_file(path, up="Z", reset=True):
    """A mesh object from a mesh file, turned so that the file's `up` axis becomes Z; in an
    empty scene unless ``reset`` is False (then added to the current one)."""
    import numpy as np
    import bpy
    from planar_sections import mesh_transfer
    from planar_sections.cli_args import CliError

    if reset:
        bpy.ops.wm.read_factory_settings(use_empty=True)
    core = _ensure_addon()
    try:
        mesh = core.read_mesh(path)
    except core.Error as exc:
        raise CliError(f"cannot read model '{path}': {_one_line(exc)}") from None
    if mesh.num_triangles == 0:
        raise CliError(f"model '{path}' has no triangles")
    name = os.path.splitext(os.path.basename(path))[0] or "Model"
    vertices = np.asarray(mesh.vertices) @ np.array(_UP_TO_Z[up], dtype=np.float64).T
    data = mesh_transfer.mesh_from_arrays(name, vertices, mesh.triangles)
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def _load_blend(path, object_name):
    """Append the object to slice from a .blend into an empty scene (opening the file from a
    running script is fragile in Blender 3.4; appending keeps this process's state valid)."""
    import bpy
    from planar_sections.cli_args import CliError

    bpy.ops.wm.read_factory_settings(use_empty=True)
    _ensure_addon()
    try:
        with bpy.data.libraries.load(path, link=False) as (data_from, data_to):
            names = list(data_from.objects)
            data_to.objects = names if object_name is None else [n for n in names if n == object_name]
    except (OSError, RuntimeError) as exc:
        raise CliError(f"cannot read '{path}': {_blender_error(exc)}") from None
    appended = [obj for obj in data_to.objects if obj is not None]
    if object_name is None:
        meshes = [obj for obj in appended if obj.type == 'MESH' and not obj.planar_section.is_section]
        if len(meshes) != 1:
            listed = ", ".join(sorted(obj.name for obj in meshes)) or "none"
            raise CliError(f"'{path}' has {len(meshes)} mesh objects ({listed}): "
                           f"name the one to slice with --object")
        obj = meshes[0]
    else:
        if not appended:
            listed = ", ".join(sorted(names)) or "none"
            raise CliError(f"no object '{object_name}' in '{path}' (objects: {listed})")
        obj = appended[0]
        if obj.type != 'MESH':
            raise CliError(f"object '{object_name}' in '{path}' is a {obj.type.lower()}, not a mesh")
    bpy.context.scene.collection.objects.link(obj)
    return obj


def load_model(args):
    """(absolute path, object) of the command's MODEL (a mesh file turned by --up, or the
    --object of a .blend) in a fresh scene, selected and active."""
    import bpy
    from planar_sections.cli_args import CliError
    from planar_sections.operators import _select_only

    model = os.path.abspath(args.model)
    if not os.path.isfile(model):
        raise CliError(f"model file not found: {args.model}")
    if model.lower().endswith(".blend"):
        source = _load_blend(model, args.object)
    else:
        source = _load_mesh_file(model, args.up)
    _select_only(bpy.context, [source])
    return model, source


def _slice(args, out):
    import bpy
    from planar_sections import operators, report
    from planar_sections.cli_args import CliError

    started = time.perf_counter()
    model, source = load_model(args)
    load_s = time.perf_counter() - started

    options = dict(style=args.style.upper(), axis=args.axis, thickness=args.thickness)
    if args.count is not None:
        options.update(mode='COUNT', count=args.count)
    elif args.style == "radial":
        options.update(mode='SPACING', angle=math.radians(args.spacing))
    else:
        options.update(mode='SPACING', spacing=args.spacing)
    try:
        bpy.ops.planar_sections.regular_sections(**options)
    except (RuntimeError, TypeError) as exc:
        raise CliError(_blender_error(exc)) from None
    run = dict(operators.last_run)
    if not run:
        raise CliError("no sections were made")

    out_dir = os.path.abspath(args.out)
    started_save = time.perf_counter()
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as exc:
        raise CliError(f"cannot create the output folder '{args.out}': {exc.strerror}") from None
    blend_path = os.path.join(out_dir, "sections.blend")
    try:
        bpy.ops.wm.save_as_mainfile(filepath=blend_path, check_existing=False)
    except RuntimeError as exc:
        raise CliError(f"cannot save '{blend_path}': {_blender_error(exc)}") from None
    save_s = time.perf_counter() - started_save

    sections = [report.section_entry(**facts) for facts in run["sections"]]
    report_path = os.path.join(out_dir, "report.json")
    parameters = {
        "model": model, "object": source.name, "up": args.up, "style": args.style, "axis": args.axis,
        "count": args.count, "spacing": args.spacing, "thickness": args.thickness,
    }
    timings = {"load": load_s, "slice": run["slice_s"], "build_scene": run["build_scene_s"],
               "save": save_s}
    timings["total"] = time.perf_counter() - started
    report.write(report_path, report.build(
        "slice", parameters, sections, timings, {"blend": blend_path, "report": report_path}))
    out.write(f"planar-sections: {len(sections)} sections of '{source.name}' -> "
              f"{blend_path}, {report_path}\n")
    return 0


def _sheets(args, out):
    from planar_sections import cli_sheets

    return cli_sheets.run(args, out)


def _import(args, out):
    from planar_sections import cli_import

    return cli_import.run(args, out)


def _physics(args, out):
    from planar_sections import cli_physics

    return cli_physics.run(args, out)


COMMANDS = {"slice": _slice, "sheets": _sheets, "import": _import, "physics": _physics}


def _generate(args, out):
    from planar_sections import cli_mps

    return cli_mps.run(args, out)


COMMANDS["generate"] = _generate  # issue 3: automatic minimal sections


def _scanimation(args, out):
    from planar_sections import cli_scanimation

    return cli_scanimation.run(args, out)


COMMANDS["scanimation"] = _scanimation  # issue 6: scanimations (thesis 7.4)


def _polypostor(args, out):
    from planar_sections import cli_polypostor

    return cli_polypostor.run(args, out)


COMMANDS["polypostor"] = _polypostor  # issue 6: poly-postors (thesis 7.6)


def main(argv):
    from planar_sections import cli_args

    out = _user_stream("PLANAR_SECTIONS_STDOUT_FD", sys.stdout)
    err = _user_stream("PLANAR_SECTIONS_STDERR_FD", sys.stderr)
    try:
        saved_stdout, sys.stdout = sys.stdout, out  # argparse's --help goes to the user
        try:
            args = cli_args.parse(argv)
        finally:
            sys.stdout = saved_stdout
        return COMMANDS[args.command](args, out)
    except cli_args.CliError as exc:
        err.write(f"planar-sections: error: {_one_line(exc)}\n")
        return exc.status
    except SystemExit as exc:  # argparse after --help
        return exc.code if isinstance(exc.code, int) else 0
    finally:
        out.flush()
        err.flush()


def blender_argv():
    """The arguments after Blender's ``--``."""
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    from planar_sections import cli as _cli

    sys.exit(_cli.main(_cli.blender_argv()))
