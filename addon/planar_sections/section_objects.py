# SPDX-License-Identifier: GPL-3.0-or-later
"""Section objects: mesh objects whose transform IS their plane.

Origin on the plane, local Z = the plane's normal, local X/Y = its in-plane axes; the mesh is
the extruded section (the core's solid, already in the plane's frame). Each is gathered in the
collection "Sections: <source name>" and stores its source, thickness, area, contour counts
(``obj.planar_section``) and its contours (``obj["ps_contours"]``, see section_data.py).
"""

import bpy
import numpy as np
from mathutils import Matrix

from . import mesh_transfer, native_module, section_data, slicer_cache

CONTOURS_KEY = "ps_contours"
MATERIAL_NAME = "Planar Sections Plywood"
PLYWOOD_COLOR = (0.78, 0.62, 0.42, 1.0)


def collection_name(source):
    return f"Sections: {source.name}"


def scene_child_collection(scene, name):
    """The collection ``name`` (made if missing), linked as a child of the scene collection."""
    collection = bpy.data.collections.get(name)
    if collection is None:
        collection = bpy.data.collections.new(name)
    if scene.collection.children.get(collection.name) is None:
        scene.collection.children.link(collection)
    return collection


def section_collection(scene, source):
    """The collection gathering the sections of ``source``, a child of the scene collection."""
    return scene_child_collection(scene, collection_name(source))


def section_material():
    """A plywood-coloured material shared by all sections (viewport colour and Principled)."""
    material = bpy.data.materials.get(MATERIAL_NAME)
    if material is not None:
        return material
    material = bpy.data.materials.new(MATERIAL_NAME)
    material.diffuse_color = PLYWOOD_COLOR
    material.roughness = 0.8
    material.use_nodes = True
    bsdf = material.node_tree.nodes.get("Principled BSDF")
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = PLYWOOD_COLOR
        bsdf.inputs["Roughness"].default_value = 0.8
    return material


def is_section(obj):
    return obj is not None and obj.type == 'MESH' and obj.planar_section.is_section


def slice_options(thickness):
    core = native_module.core
    options = core.SliceOptions()
    options.thickness = float(thickness)
    options.build_solid = True
    options.close_open_chains = True
    return options


def plane_of(obj):
    """The object's plane from its transform, ignoring scale (a plane has none)."""
    core = native_module.core
    matrix = np.array(obj.matrix_world, dtype=np.float64)
    normal = matrix[:3, 2]
    x_axis = matrix[:3, 0]
    if not (np.isfinite(matrix).all() and np.linalg.norm(normal) > 1e-12
            and np.linalg.norm(np.cross(normal, x_axis)) > 1e-12):
        raise ValueError(f"'{obj.name}' has a degenerate transform (zero scale?); it has no plane")
    return core.Plane(np.ascontiguousarray(matrix[:3, 3]), np.ascontiguousarray(normal),
                      np.ascontiguousarray(x_axis))


def _flat(matrix):
    return [v for row in matrix for v in row]


def matrix_changed(obj, tolerance=1e-7):
    """True when the object moved, rotated or was scaled since it was last sliced."""
    stored = obj.planar_section.sliced_matrix
    current = _flat(obj.matrix_world)
    return any(abs(a - b) > tolerance for a, b in zip(stored, current))


def apply(obj, section, thickness):
    """Give a section object the result of a slice: transform, solid mesh and stored data."""
    props = obj.planar_section
    mesh_transfer.set_mesh_arrays(obj.data, section.solid_vertices, section.solid_triangles)
    if obj.data.materials.get(MATERIAL_NAME) is None:
        obj.data.materials.append(section_material())
    obj.matrix_world = Matrix(np.asarray(section.plane.matrix()).tolist())
    summary = section_data.summary(section, thickness)
    props.is_section = True
    if abs(props.thickness - summary["thickness"]) > 1e-12:
        props.thickness = summary["thickness"]  # re-enters reslice via update: guarded there
    props.area = summary["area"]
    props.num_outer = summary["num_outer"]
    props.num_holes = summary["num_holes"]
    props.has_closed_chains = summary["has_closed_chains"]
    obj[CONTOURS_KEY] = section_data.contour_records(section)
    props.sliced_matrix = _flat(obj.matrix_world)
    from . import slit_display  # its depsgraph handler cuts the slits (issue 4)
    slit_display.note_applied(obj, section)


def create(scene, source, section, thickness, collection=None, name=None):
    """A new section object for ``section`` (sliced from ``source``), linked into the source's
    section collection."""
    if collection is None:
        collection = section_collection(scene, source)
    name = name or f"{source.name} Section"
    mesh = bpy.data.meshes.new(name)
    obj = bpy.data.objects.new(name, mesh)
    collection.objects.link(obj)
    props = obj.planar_section
    props.is_section = True
    props.source = source
    _applying.add(obj.name_full)
    try:
        apply(obj, section, thickness)
    finally:
        _applying.discard(obj.name_full)
    return obj


# Names of objects being written by apply(), so the thickness update callback does not
# re-slice in the middle of it.
_applying = set()


def reslice(obj, depsgraph=None):
    """Slice the source again at the object's current plane (also resets any scale)."""
    reslice_many([obj], depsgraph)


def reslice_many(objects, depsgraph=None):
    """Re-slice section objects, one batched core call per source. Raises ValueError
    (slicer_cache.SourceError) with a readable message when a source cannot be sliced."""
    by_source = {}
    for obj in objects:
        if not is_section(obj) or obj.name_full in _applying:
            continue
        source = obj.planar_section.source
        if source is None:  # imported (e.g. FlatFab): no mesh to slice, rebuild its contours
            rebuild_from_contours(obj)
            continue
        by_source.setdefault(source.name_full, (source, []))[1].append(obj)
    for source, sections in by_source.values():
        slicer, _mesh = slicer_cache.get(source, depsgraph)
        for obj in sections:
            thickness = obj.planar_section.thickness
            result = slicer.slice_one(plane_of(obj), slice_options(thickness))
            _applying.add(obj.name_full)
            try:
                apply(obj, result, thickness)
            finally:
                _applying.discard(obj.name_full)


def rebuild_from_contours(obj):
    """A section without a source (imported): rebuild its solid from its stored contours at its
    current plane and thickness (resets any scale). Raises ValueError when it has no contours."""
    core = native_module.core
    records = obj.get(CONTOURS_KEY) or []
    rings = [np.ascontiguousarray(np.asarray(record["points"], dtype=np.float64).reshape(-1, 2))
             for record in records]
    if not rings:
        raise slicer_cache.SourceError(f"Section '{obj.name}' has no source object and no contours")
    thickness = obj.planar_section.thickness
    result = core.build_section(plane_of(obj), rings, slice_options(thickness))
    _applying.add(obj.name_full)
    try:
        apply(obj, result, thickness)
    finally:
        _applying.discard(obj.name_full)


def sections_of(source):
    """All section objects whose source is ``source``."""
    return [obj for obj in bpy.data.objects if is_section(obj) and obj.planar_section.source == source]
