# SPDX-License-Identifier: GPL-3.0-or-later
"""Command-line arguments of ``bin/planar-sections`` (bpy-free).

One sub-command per job; ``slice`` today, later ``generate``, ``sheets``, ``physics``, ``import``,
``scanimation``, ``polypostor``: each adds a sub-parser in :func:`build_parser` and a handler in
cli.py's ``COMMANDS``.
"""

import argparse
import math
import os

MESH_FORMATS = (".obj", ".ply", ".stl", ".off")
MODEL_FORMATS = MESH_FORMATS + (".blend",)
STYLES = ("stacked", "xyz", "radial")


class CliError(Exception):
    """Bad input: printed as one line ``planar-sections: error: <message>``; exit status 2 for
    bad arguments, 1 for anything else."""

    def __init__(self, message, status=1):
        super().__init__(message)
        self.status = status


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise CliError(f"{message} (see '{self.prog} --help')", status=2)


def number(convert, accept, requirement):
    """An argparse type: `convert` the text (float or int), then check it with `accept`;
    `requirement` completes the message "must be ..., got '<text>'"."""
    kind = "a whole number" if convert is int else "a number"

    def parse(text):
        try:
            value = convert(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not {kind}: '{text}'") from None
        if not (math.isfinite(value) and accept(value)):
            raise argparse.ArgumentTypeError(f"must be {requirement}, got '{text}'")
        return value

    return parse


_positive_float = number(float, lambda v: v > 0.0, "a positive number")
_positive_int = number(int, lambda v: v > 0, "at least 1")
_non_negative_float = number(float, lambda v: v >= 0.0, ">= 0")


def _axis(text):
    value = text.upper()
    if value not in ("X", "Y", "Z"):
        raise argparse.ArgumentTypeError(f"must be X, Y or Z, got '{text}'")
    return value


def add_model_arguments(parser, what="slice"):
    """MODEL, --object and --up (and the hidden per-command --verbose) of the commands that
    read one model: a mesh file or a .blend. Check them with check_model()."""
    parser.add_argument("model", metavar="MODEL",
                        help="a mesh file (.obj .ply .stl .off) or a .blend (see --object)")
    parser.add_argument("--object", metavar="NAME",
                        help=f"the mesh object to {what} in a .blend (optional if it has one mesh)")
    parser.add_argument("--up", type=_axis, default="Z",
                        help="the mesh file's up axis, turned to Blender's Z (default Z; "
                             "Y for Y-up files such as the CGAL meshes)")
    parser.add_argument("--verbose", action="store_true", default=argparse.SUPPRESS,
                        help=argparse.SUPPRESS)


def check_model(args):
    """CliError (status 2) for a model format the readers do not know, or --object / --up
    given to the wrong kind of model."""
    extension = os.path.splitext(args.model)[1].lower()
    if extension not in MODEL_FORMATS:
        raise CliError(f"unsupported model format '{extension or args.model}' "
                       f"(use {', '.join(MODEL_FORMATS)})", status=2)
    if args.object is not None and extension != ".blend":
        raise CliError("--object only applies to a .blend model", status=2)
    if args.up != "Z" and extension == ".blend":
        raise CliError("--up only applies to a mesh file", status=2)


def build_parser():
    parser = _Parser(
        prog="planar-sections",
        description="Planar Sections from the command line: each command runs the Blender "
                    "add-on's own code in headless Blender and writes a JSON report.")
    parser.add_argument("--verbose", action="store_true",
                        help="show Blender's own output (hidden by default)")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    slice_ = commands.add_parser(
        "slice", help="slice a model into regular sections",
        description="Slice MODEL into regular sections; writes OUT/sections.blend and OUT/report.json.")
    add_model_arguments(slice_)
    slice_.add_argument("--style", choices=STYLES, required=True,
                        help="stacked: parallel along --axis; xyz: parallel along X, Y and Z; "
                             "radial: rotating around --axis")
    amount = slice_.add_mutually_exclusive_group(required=True)
    amount.add_argument("--count", type=_positive_int, help="number of sections (per axis for xyz)")
    amount.add_argument("--spacing", type=_positive_float,
                        help="distance between sections in model units (degrees for radial)")
    slice_.add_argument("--axis", type=_axis, default="Z", help="X, Y or Z (default Z)")
    slice_.add_argument("--thickness", type=_positive_float, required=True,
                        help="material thickness in model units")
    slice_.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")

    from . import cli_sheets  # sheets (issue 4): its arguments live beside its handler
    cli_sheets.add_parser(commands, _positive_float, _positive_int, _non_negative_float)
    from . import cli_import  # import (issue 5): FlatFab models
    cli_import.add_parser(commands, _positive_float)
    from . import cli_physics  # physics (issue 5): stress and stability, report + picture
    cli_physics.add_parser(commands, _positive_float, _non_negative_float)
    from . import cli_mps  # generate (issue 3): automatic minimal sections
    cli_mps.add_parser(commands, _positive_float, _positive_int, _non_negative_float)
    from . import cli_scanimation  # scanimation (issue 6): interleaved animation sections
    cli_scanimation.add_parser(commands, _positive_float, _positive_int, _non_negative_float)
    from . import cli_polypostor  # polypostor (issue 6): textured section planes and a crowd
    cli_polypostor.add_parser(commands, _positive_float, _positive_int, _non_negative_float)
    return parser


def parse(argv):
    """Parsed arguments; raises CliError for anything invalid (argparse's own --help exits 0)."""
    args = build_parser().parse_args(argv)
    if args.command == "slice":
        check_model(args)
    return args
