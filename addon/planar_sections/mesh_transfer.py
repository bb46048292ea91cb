# SPDX-License-Identifier: GPL-3.0-or-later
"""Blender mesh <-> numpy arrays, in bulk (foreach_get / foreach_set, no per-vertex loops)."""

import bpy
import numpy as np


def mesh_arrays(mesh):
    """Vertices (n,3) float64 and triangles (m,3) int32 of a Blender mesh in its own space;
    n-gons are triangulated by Blender's loop triangles."""
    vertices = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", vertices)
    mesh.calc_loop_triangles()
    triangles = np.empty(len(mesh.loop_triangles) * 3, dtype=np.int32)
    mesh.loop_triangles.foreach_get("vertices", triangles)
    return vertices.reshape(-1, 3).astype(np.float64), triangles.reshape(-1, 3)


def world_arrays(obj, depsgraph=None):
    """The object's evaluated mesh (modifiers applied) in WORLD space: (vertices, triangles)."""
    if depsgraph is None:
        depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        vertices, triangles = mesh_arrays(mesh)
    finally:
        evaluated.to_mesh_clear()
    matrix = np.array(obj.matrix_world, dtype=np.float64)
    vertices = vertices @ matrix[:3, :3].T + matrix[:3, 3]
    return np.ascontiguousarray(vertices), np.ascontiguousarray(triangles)


_index_cache = {"starts": np.zeros(0, dtype=np.int32), "threes": np.zeros(0, dtype=np.int32)}


def _loop_starts(count):
    """0, 3, 6, ... (count values); cached, since live re-slicing builds meshes per mouse move."""
    if len(_index_cache["starts"]) < count:
        _index_cache["starts"] = np.arange(0, 3 * max(count, 4096), 3, dtype=np.int32)
    return _index_cache["starts"][:count]


def _threes(count):
    if len(_index_cache["threes"]) < count:
        _index_cache["threes"] = np.full(max(count, 4096), 3, dtype=np.int32)
    return _index_cache["threes"][:count]


def set_mesh_arrays(mesh, vertices, triangles):
    """Replace the mesh's geometry with the given triangles (vertices (k,3), triangles (j,3))."""
    vertices = np.asarray(vertices, dtype=np.float32).reshape(-1, 3)
    triangles = np.asarray(triangles, dtype=np.int32).reshape(-1, 3)
    mesh.clear_geometry()
    num_triangles = len(triangles)
    mesh.vertices.add(len(vertices))
    mesh.vertices.foreach_set("co", vertices.ravel())
    mesh.loops.add(num_triangles * 3)
    mesh.loops.foreach_set("vertex_index", triangles.ravel())
    mesh.polygons.add(num_triangles)
    mesh.polygons.foreach_set("loop_start", _loop_starts(num_triangles))
    try:  # read-only (derived from loop_start) in Blender 4.x
        mesh.polygons.foreach_set("loop_total", _threes(num_triangles))
    except (AttributeError, TypeError, RuntimeError):
        pass
    mesh.update(calc_edges=True)
    return mesh


def mesh_from_arrays(name, vertices, triangles):
    """A new Blender mesh datablock from (vertices (n,3), triangles (m,3))."""
    return set_mesh_arrays(bpy.data.meshes.new(name), vertices, triangles)
