# SPDX-License-Identifier: GPL-3.0-or-later
"""One ``_core.Slicer`` per source object, reused while the source is unchanged.

Building a Slicer (world-space arrays + edge adjacency) costs far more than one slice, so live
re-slicing only pays for it when the source's mesh or transform changed. Entries are keyed by
the object's name (Python references to IDs do not survive undo) and checked against the
source's current transform and mesh on every use; live_update.py marks them dirty when the
depsgraph reports a geometry change.
"""

from dataclasses import dataclass

import numpy as np

from . import mesh_transfer, native_module


class SourceError(ValueError):
    """The source object cannot be sliced (not a mesh, no faces, ...): a message for the artist."""


@dataclass
class _Entry:
    slicer: object
    mesh: object          # the core Mesh, in world space
    matrix: tuple
    mesh_name: str
    num_vertices: int
    dirty: bool = False


_entries = {}


def _matrix_key(obj):
    return tuple(round(v, 9) for row in obj.matrix_world for v in row)


def _valid(entry, obj):
    return (not entry.dirty and entry.matrix == _matrix_key(obj)
            and entry.mesh_name == obj.data.name_full
            and entry.num_vertices == len(obj.data.vertices))


def get(obj, depsgraph=None):
    """(slicer, core_mesh) for a source object, in world space; builds it when needed.
    Raises SourceError with a readable message for objects that cannot be sliced."""
    core = native_module.core
    if core is None:
        raise SourceError(native_module.error)
    if obj is None:
        raise SourceError("No source object")
    if obj.type != 'MESH':
        raise SourceError(f"'{obj.name}' is a {obj.type.lower()}, not a mesh")
    entry = _entries.get(obj.name_full)
    if entry is not None and _valid(entry, obj):
        return entry.slicer, entry.mesh
    vertices, triangles = mesh_transfer.world_arrays(obj, depsgraph)
    if len(triangles) == 0:
        raise SourceError(f"'{obj.name}' has no faces to slice")
    if not np.isfinite(vertices).all():
        raise SourceError(f"'{obj.name}' has vertices with NaN or infinite coordinates")
    try:
        mesh = core.Mesh(vertices, triangles)
    except core.Error as exc:
        raise SourceError(f"'{obj.name}' cannot be sliced: {exc}") from exc
    slicer = core.Slicer(mesh)
    _entries[obj.name_full] = _Entry(slicer, mesh, _matrix_key(obj), obj.data.name_full,
                                     len(obj.data.vertices))
    return slicer, mesh


def mark_dirty(name):
    entry = _entries.get(name)
    if entry is not None:
        entry.dirty = True


def mark_mesh_dirty(mesh_name):
    for entry in _entries.values():
        if entry.mesh_name == mesh_name:
            entry.dirty = True


def is_cached(name):
    return name in _entries


def clear():
    _entries.clear()
