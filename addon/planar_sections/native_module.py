# SPDX-License-Identifier: GPL-3.0-or-later
"""Loads the compiled core (``_core``) and remembers why, if it could not.

bpy-free. The add-on registers even when the module is missing or built for another Python;
the panel and the operators' poll messages then show :data:`error`.
"""

import os
import re
import sys

core = None   # the ``planar_sections._core`` module once loaded
error = ""    # why it could not be loaded, one readable sentence ("" when loaded)

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
_SO_PATTERN = re.compile(r"^_core\.cpython-(\d)(\d+)-([A-Za-z0-9_]+)-([a-z]+)-([a-z]+)\.so$")


def running_python():
    """The Python running now, e.g. 'CPython 3.11 (x86_64 linux)'."""
    import platform

    v = sys.version_info
    return f"{platform.python_implementation()} {v.major}.{v.minor} ({platform.machine()} {sys.platform})"


def built_for():
    """The Python the compiled module(s) next to this file were built for, from their file names
    (``_core.cpython-311-x86_64-linux-gnu.so`` -> 'CPython 3.11 (x86_64 linux)'); '' if none."""
    names = []
    for entry in sorted(os.listdir(_PACKAGE_DIR)):
        match = _SO_PATTERN.match(entry)
        if match:
            major, minor, machine, system, _abi = match.groups()
            names.append(f"CPython {major}.{minor} ({machine} {system})")
    return ", ".join(names)


def load():
    """Import ``_core`` once; returns it, or None with :data:`error` set."""
    global core, error
    if core is not None:
        return core
    try:
        from . import _core
    except Exception as exc:  # ImportError, or an OSError-like failure inside the loader
        error = _explain(exc)
        return None
    core = _core
    error = ""
    return core


def available():
    return core is not None


def _explain(exc):
    wanted = built_for()
    running = running_python()
    if not wanted:
        return (f"The compiled module planar_sections._core is missing ({exc}). "
                f"Build it with 'make build', or install the add-on zip from 'make addon'. "
                f"It needs CPython 3.11 (x86_64 Linux); this Blender runs {running}.")
    message = (f"The compiled module planar_sections._core could not be loaded ({exc}). "
               f"It was built for {wanted}; this Blender runs {running}. ")
    if running in wanted.split(", "):
        return message + "Rebuild it with 'make build'."
    return message + (f"Use a Blender whose Python is {wanted.split(' (')[0]}, "
                      f"or rebuild the module for this one.")
