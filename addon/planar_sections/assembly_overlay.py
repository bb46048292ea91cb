# SPDX-License-Identifier: GPL-3.0-or-later
"""The last Check Assembly result drawn in the 3D view (gpu module; thesis 3.1.6, 5.5.1).

Unconnected sections: their outlines in red. Locked cycles: the outlines of their sections in
orange and a polyline through their centres; the suggested removal in magenta. Stability: the
hull of the ground contacts on the ground plane (green when it stands, red when it tips), the
centre of mass, a plumb line from it to the ground and a cross where it meets the ground.

``overlay_geometry`` computes the lines without the gpu module (so headless tests can check
it); ``_draw`` batches them with a built-in line shader (gpu_lines.py). No bgl.
"""

import bpy
import numpy as np

from . import section_objects

RED = (0.95, 0.1, 0.1, 1.0)
ORANGE = (1.0, 0.55, 0.0, 1.0)
MAGENTA = (0.95, 0.1, 0.9, 1.0)
GREEN = (0.1, 0.85, 0.2, 1.0)
WHITE = (1.0, 1.0, 1.0, 1.0)

_handle = None


def outline_segments(obj):
    """World-space segments of a section's stored contours."""
    matrix = np.array(obj.matrix_world, dtype=np.float64)
    segments = []
    for record in obj.get(section_objects.CONTOURS_KEY) or []:
        ring = np.asarray(record["points"], dtype=np.float64).reshape(-1, 2)
        if len(ring) < 2:
            continue
        world = ring @ matrix[:3, :2].T + matrix[:3, 3]
        segments.extend(zip(world, np.roll(world, -1, axis=0)))
    return segments


def _centre(obj):
    segments = outline_segments(obj)
    if not segments:
        return np.array(obj.matrix_world.translation)
    return np.mean([p for p, _ in segments], axis=0)


def _loop(points):
    points = [np.asarray(p, dtype=np.float64) for p in points]
    return list(zip(points, points[1:] + points[:1])) if len(points) > 1 else []


def overlay_geometry(scene):
    """[(rgba, [(p, q), ...])] to draw: the segments, world space, grouped by colour."""
    settings = getattr(scene, "planar_assembly", None)
    if settings is None or not settings.checked or not settings.show_overlay:
        return []
    layers = {RED: [], ORANGE: [], MAGENTA: [], GREEN: [], WHITE: []}
    for problem in settings.problems:
        objects = [r.object for r in problem.objects
                   if r.object is not None and section_objects.is_section(r.object)]
        if problem.kind == 'UNCONNECTED':
            for obj in objects:
                layers[RED].extend(outline_segments(obj))
        elif problem.kind == 'LOCKED_CYCLE':
            for obj in objects:
                layers[ORANGE].extend(outline_segments(obj))
            layers[ORANGE].extend(_loop([_centre(o) for o in objects]))
        elif problem.kind == 'REMOVAL':
            for obj in objects:
                layers[MAGENTA].extend(outline_segments(obj))
    for record in scene.get("ps_stability") or []:
        hull = np.asarray(record["hull"], dtype=np.float64).reshape(-1, 3)
        colour = GREEN if record["stable"] else RED
        layers[colour].extend(_loop(list(hull)))
        com = np.asarray(record["center_of_mass"], dtype=np.float64)
        foot = np.asarray(record["center_on_ground"], dtype=np.float64)
        layers[WHITE].append((com, foot))
        size = max(0.02 * (np.ptp(hull, axis=0).max() if len(hull) else 1.0), 1e-4)
        for axis in (np.array([1.0, 0, 0]), np.array([0, 1.0, 0])):
            layers[colour].append((foot - axis * size, foot + axis * size))
    return [(colour, segs) for colour, segs in layers.items() if segs]


def _draw():
    context = bpy.context
    if context.scene is None:
        return
    layers = overlay_geometry(context.scene)
    if not layers:
        return
    import gpu
    from gpu_extras.batch import batch_for_shader

    from . import gpu_lines

    shader, polyline = gpu_lines.line_shader("UNIFORM_COLOR")
    if shader is None:
        return
    gpu.state.blend_set('ALPHA')
    gpu.state.depth_test_set('NONE')
    for colour, segments in layers:
        coords = [tuple(p) for segment in segments for p in segment]
        batch = batch_for_shader(shader, 'LINES', {"pos": coords})
        gpu_lines.bind(shader, polyline, context.region)
        shader.uniform_float("color", colour)
        batch.draw(shader)
    gpu.state.blend_set('NONE')


def register():
    global _handle
    if _handle is None:
        _handle = bpy.types.SpaceView3D.draw_handler_add(_draw, (), 'WINDOW', 'POST_VIEW')


def unregister():
    global _handle
    if _handle is not None:
        bpy.types.SpaceView3D.draw_handler_remove(_handle, 'WINDOW')
        _handle = None
