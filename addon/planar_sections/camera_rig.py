# SPDX-License-Identifier: GPL-3.0-or-later
"""Cameras for previews and pictures: a perspective camera placed along a direction from a
point and looking back at it (the add-on's previews, the crowd, the docs pictures)."""

import bpy
from mathutils import Vector


def camera_looking_at(name, center, direction, distance, lens=None):
    """A new (unlinked) camera object at ``center + direction * distance`` (direction
    normalised) looking at ``center``, Y up on screen; ``lens`` in mm (Blender's default when
    None)."""
    data = bpy.data.cameras.new(name)
    if lens is not None:
        data.lens = lens
    camera = bpy.data.objects.new(name, data)
    direction = Vector(direction).normalized()
    camera.location = Vector(center) + direction * distance
    camera.rotation_euler = (-direction).to_track_quat('-Z', 'Y').to_euler()
    return camera
