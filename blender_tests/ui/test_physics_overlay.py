# SPDX-License-Identifier: GPL-3.0-or-later
"""UI test in a real Blender window: the stress overlay (physics_overlay.py, thesis 5.4) is
drawn by the gpu module. A cantilever (stand, base, arm) with a 2 kg weight at the arm's tip is
simulated; the 3D view, looking down on the arm, must show red (over the limit) overlay pixels
with "Show Stress" on and none with it off, and the draw handler must raise nothing.

Run by run_ui_tests.sh (Xvfb):

    blender --factory-startup --enable-event-simulate -p 0 0 1280 1000 \
        --python blender_tests/ui/test_physics_overlay.py -- --out OUTDIR

Writes OUTDIR/ui_test_result.json and overlay_on.png / overlay_off.png.
"""

import os
import sys

import bpy
from mathutils import Quaternion, Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ui_harness  # noqa: E402
from ui_harness import check, red_pixels, view  # noqa: E402

WATCHDOG_S = 200.0
ARGS = ui_harness.parse_args("test_physics_overlay.py")


def steps():
    ui_harness.rectangular_plates((
        ("Stand", (0, 0, 0), (1, 0, 0), (0, 1, 0), (-0.1, 0, 0.1, 0.2)),
        ("Base", (0, 0, 0), (0, 1, 0), (-1, 0, 0), (-0.25, 0, 0.15, 0.1)),
        ("Arm", (0, 0, 0.15), (0, 0, 1), (1, 0, 0), (-0.02, -0.015, 0.2, 0.015)),
    ), 0.003175)
    from planar_sections import physics_overlay, physics_run

    scene = bpy.context.scene
    from planar_sections import physics_weights
    physics_weights.add_weight(bpy.context, 2.0, (0.2, 0.0, 0.15))
    result = physics_run.run(scene)
    check("simulated: the arm breaks", result.stable and result.max_ratio > 1.0,
          f"max ratio {result.max_ratio:.2f}, {len(result.ratios)} cross-sections")
    window, area, region = view()
    space = area.spaces.active
    space.overlay.show_floor = False
    space.shading.type = 'SOLID'
    r3d = space.region_3d
    r3d.view_perspective = 'ORTHO'
    r3d.view_rotation = Quaternion()  # looking down -Z on the arm
    r3d.view_location = Vector((0.05, 0.0, 0.15))
    r3d.view_distance = 0.5
    errors = []
    original = physics_overlay._draw

    def guarded():
        try:
            original()
        except Exception as exc:  # noqa: BLE001 - recorded and checked
            errors.append(repr(exc))
            raise
    bpy.types.SpaceView3D.draw_handler_remove(physics_overlay._handle, 'WINDOW')
    physics_overlay._handle = bpy.types.SpaceView3D.draw_handler_add(guarded, (), 'WINDOW', 'POST_VIEW')
    area.tag_redraw()
    for _ in range(4):
        yield 0.2
    on = red_pixels("overlay_on.png")
    scene.planar_physics.show_overlay = False
    area.tag_redraw()
    for _ in range(4):
        yield 0.2
    off = red_pixels("overlay_off.png")
    check("overlay drawn: red pixels with Show Stress on", on > 50, f"{on} red pixels")
    check("no overlay with Show Stress off", off < on / 10, f"{off} red pixels")
    check("draw handler raised nothing", not errors, "; ".join(errors))


ui_harness.run(steps, WATCHDOG_S)
