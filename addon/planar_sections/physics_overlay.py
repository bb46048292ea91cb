# SPDX-License-Identifier: GPL-3.0-or-later
"""The stress overlay: the stressed cross-sections of the last simulation drawn in the 3D view
as coloured lines, blue at 1/5 of the limit through green, yellow and orange to red at the
limit (thesis 5.4, Figure 5.24). gpu module only (no bgl), with a built-in line shader
(gpu_lines.py)."""

import bpy
import numpy as np

from . import physics_model, physics_run

_handle = None
_batches = {}   # scene name -> (result serial, shader, batch, uses polyline uniforms)


def line_arrays(result, lift=1.05):
    """(positions (4k,3) float32, colours (4k,4) float32) of a result's cross-sections, each
    drawn on both faces of its plate (the chords lie in the mid-plane, inside the solid), the
    weakest first so that the most stressed lie on top."""
    if result is None or result.segments is None or len(result.segments) == 0:
        return np.zeros((0, 3), np.float32), np.zeros((0, 4), np.float32)
    order = np.argsort(result.ratios, kind="stable")
    segments = np.asarray(result.segments)[order].reshape(-1, 2, 3)
    offset = (np.asarray(result.normals)[order] * lift)[:, None, :]
    both = np.concatenate([segments + offset, segments - offset], axis=1)  # (k, 4, 3)
    positions = both.reshape(-1, 3).astype(np.float32)
    colours = np.repeat(physics_model.stress_colors(np.asarray(result.ratios)[order]), 4, axis=0)
    return positions, colours


def _draw():
    context = bpy.context
    scene = context.scene
    settings = getattr(scene, "planar_physics", None)
    if settings is None or not settings.show_overlay:
        return
    result = physics_run.results.get(scene.name_full)
    if result is None or not result.stable or len(result.ratios) == 0:
        return
    import gpu
    from gpu_extras.batch import batch_for_shader

    from . import gpu_lines

    cached = _batches.get(scene.name_full)
    if cached is None or cached[0] != result.serial:
        shader, polyline = gpu_lines.line_shader("SMOOTH_COLOR")
        if shader is None:
            return
        positions, colours = line_arrays(result)
        batch = batch_for_shader(shader, 'LINES', {"pos": positions, "color": colours})
        cached = (result.serial, shader, batch, polyline)
        _batches[scene.name_full] = cached
    _, shader, batch, polyline = cached
    gpu.state.blend_set('ALPHA')
    gpu.state.depth_test_set('LESS_EQUAL')
    gpu_lines.bind(shader, polyline, context.region)
    batch.draw(shader)
    gpu.state.depth_test_set('NONE')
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
    _batches.clear()
