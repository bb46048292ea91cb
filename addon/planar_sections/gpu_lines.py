# SPDX-License-Identifier: GPL-3.0-or-later
"""Line shaders for the viewport overlays (gpu module, no bgl).

Blender 4.x names its built-in shaders without a prefix, Blender 3.x with '3D_'; the wide-line
'POLYLINE_' variants are preferred, and plain lines with gpu.state.line_width_set are the
fallback.
"""

import gpu

_cache = {}  # kind -> (shader or None, is_polyline)


def line_shader(kind):
    """(shader, is_polyline) for kind 'UNIFORM_COLOR' or 'SMOOTH_COLOR'; (None, False) when this
    Blender has none of them."""
    if kind not in _cache:
        found = (None, False)
        for name, polyline in ((f"POLYLINE_{kind}", True), (f"3D_POLYLINE_{kind}", True),
                               (kind, False), (f"3D_{kind}", False)):
            try:
                found = (gpu.shader.from_builtin(name), polyline)
                break
            except (ValueError, SystemError, TypeError):
                continue
        _cache[kind] = found
    return _cache[kind]


def bind(shader, polyline, region, width=3.0):
    """Bind a line shader and give its lines `width` pixels."""
    shader.bind()
    if polyline:
        shader.uniform_float("viewportSize", (region.width, region.height))
        shader.uniform_float("lineWidth", width)
    else:
        gpu.state.line_width_set(width)
