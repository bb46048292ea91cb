# SPDX-License-Identifier: GPL-3.0-or-later
"""Weights: empties with a mass (``Object.planar_weight``) resting on a section (thesis 5.4:
"loads at points"). "Add Weight" puts one at the 3D cursor, projected onto the nearest
section's filled outline, and parents it to that section so it moves with it."""

import bpy
import numpy as np
from bpy.props import FloatProperty
from mathutils import Vector

from . import section_objects
from .operators import poll_core_object_mode

WEIGHT_COLLECTION = "Physics Weights"


def section_rings(obj):
    """The stored contours of a section object as (k,2) arrays in its plane's frame."""
    return [np.asarray(r["points"], dtype=np.float64).reshape(-1, 2)
            for r in (obj.get(section_objects.CONTOURS_KEY) or [])]


def closest_point_in_rings(rings, point):
    """(q, distance): the point of the filled region (even-odd rings) nearest to ``point``."""
    p = np.asarray(point, dtype=np.float64)
    inside = False
    best, best_d = p, np.inf
    for ring in rings:
        if len(ring) < 2:
            continue
        a, b = ring, np.roll(ring, -1, axis=0)
        crosses = ((a[:, 1] > p[1]) != (b[:, 1] > p[1]))
        with np.errstate(divide='ignore', invalid='ignore'):
            x = a[:, 0] + (p[1] - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        inside ^= bool(np.count_nonzero(crosses & (p[0] < x)) % 2)
        ab = b - a
        length2 = np.maximum((ab * ab).sum(axis=1), 1e-300)
        t = np.clip(((p - a) * ab).sum(axis=1) / length2, 0.0, 1.0)
        q = a + t[:, None] * ab
        d = np.hypot(*(q - p).T)
        i = int(np.argmin(d))
        if d[i] < best_d:
            best, best_d = q[i], float(d[i])
    return (p, 0.0) if inside else (best, best_d)


def snap_to_sections(sections, point):
    """(section, world point, distance): ``point`` projected onto the nearest section's filled
    outline (distance counts the plane offset too); (None, point, inf) without sections."""
    point = Vector(point)
    best = (None, point, float("inf"))
    for obj in sections:
        frame = obj.matrix_world.normalized()
        local = frame.inverted() @ point
        q, d2 = closest_point_in_rings(section_rings(obj), (local.x, local.y))
        distance = float(np.hypot(d2, local.z))
        if distance < best[2]:
            best = (obj, frame @ Vector((float(q[0]), float(q[1]), 0.0)), distance)
    return best


def is_weight(obj):
    return obj is not None and obj.type == 'EMPTY' and obj.planar_weight.is_weight


def weights_in(scene):
    return [obj for obj in scene.objects if is_weight(obj)]


def scene_sections(scene):
    return [obj for obj in scene.objects if section_objects.is_section(obj)]


def add_weight(context, mass, location=None):
    """A new weight empty at ``location`` (default: the 3D cursor) snapped onto the nearest
    section and parented to it. Raises ValueError when the scene has no sections."""
    scene = context.scene
    sections = scene_sections(scene)
    if not sections:
        raise ValueError("there are no sections to put a weight on")
    where = scene.cursor.location if location is None else Vector(location)
    section, point, _ = snap_to_sections(sections, where)
    collection = bpy.data.collections.get(WEIGHT_COLLECTION)
    if collection is None:
        collection = bpy.data.collections.new(WEIGHT_COLLECTION)
    if scene.collection.children.get(collection.name) is None:
        scene.collection.children.link(collection)
    obj = bpy.data.objects.new("Weight", None)
    obj.empty_display_type = 'SPHERE'
    size = max(section.dimensions) if section.dimensions.length > 0 else 1.0
    obj.empty_display_size = 0.04 * size
    collection.objects.link(obj)
    obj.planar_weight.is_weight = True
    obj.planar_weight.mass = mass
    obj.planar_weight.section = section
    obj.parent = section  # identity parent inverse: the location is in the section's frame
    obj.location = section.matrix_world.inverted() @ point
    obj["ps_weight_kg"] = mass  # also readable without the add-on
    context.view_layer.update()  # matrix_world of the new empty
    return obj


class PLANAR_SECTIONS_OT_add_weight(bpy.types.Operator):
    """Add a weight (an empty with a mass) at the 3D cursor, on the nearest section"""

    bl_idname = "planar_sections.add_weight"
    bl_label = "Add Weight"
    bl_options = {'REGISTER', 'UNDO'}

    mass: FloatProperty(name="Mass (kg)", default=0.5, min=0.0, soft_max=100.0, precision=3,
                        description="The weight's mass")

    @classmethod
    def poll(cls, context):
        if not poll_core_object_mode(cls, context):
            return False
        if not scene_sections(context.scene):
            cls.poll_message_set("There are no sections to put a weight on")
            return False
        return True

    def execute(self, context):
        try:
            obj = add_weight(context, self.mass)
        except ValueError as exc:
            self.report({'ERROR'}, str(exc))
            return {'CANCELLED'}
        for other in context.selected_objects:
            other.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj
        self.report({'INFO'}, f"{self.mass:g} kg on '{obj.planar_weight.section.name}'")
        return {'FINISHED'}


classes = (PLANAR_SECTIONS_OT_add_weight,)


register, unregister = bpy.utils.register_classes_factory(classes)
