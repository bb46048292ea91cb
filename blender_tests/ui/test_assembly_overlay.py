# SPDX-License-Identifier: GPL-3.0-or-later
"""UI test in a real Blender window: the assembly overlay (assembly_overlay.py, thesis 3.1.6,
5.5.1) is drawn by the gpu module. Two crossing walls and a plate far from them; Check Assembly
flags the plate unconnected; the 3D view, looking down on the plate, must show its outline in
red with "Show Problems" on and none with it off, and the draw handler must raise nothing.

Run by run_ui_tests.sh (Xvfb):

    blender --factory-startup --enable-event-simulate -p 0 0 1280 1000 \
        --python blender_tests/ui/test_assembly_overlay.py -- --out OUTDIR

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
ARGS = ui_harness.parse_args("test_assembly_overlay.py")


def steps():
    ui_harness.rectangular_plates((
        ("Wall X", (0, 0, 0), (1, 0, 0), (0, 1, 0), (-0.1, 0, 0.1, 0.2)),
        ("Wall Y", (0, 0, 0), (0, 1, 0), (-1, 0, 0), (-0.1, 0, 0.1, 0.2)),
        ("Far Plate", (2, 0, 0.05), (0, 0, 1), (1, 0, 0), (-0.08, -0.08, 0.08, 0.08)),
    ), 0.003)
    from planar_sections import assembly_overlay

    scene = bpy.context.scene
    window, area, region = view()
    with bpy.context.temp_override(window=window, screen=window.screen, area=area, region=region):
        bpy.ops.planar_sections.check_assembly('EXEC_DEFAULT', True)
    kinds = [(p.kind, [r.object.name for r in p.objects]) for p in scene.planar_assembly.problems]
    check("checked: the far plate is unconnected", ('UNCONNECTED', ["Far Plate"]) in kinds, kinds)
    space = area.spaces.active
    space.overlay.show_floor = False
    space.shading.type = 'SOLID'
    r3d = space.region_3d
    r3d.view_perspective = 'ORTHO'
    r3d.view_rotation = Quaternion()  # looking down -Z on the plate
    r3d.view_location = Vector((2.0, 0.0, 0.05))
    r3d.view_distance = 0.5
    errors = []
    original = assembly_overlay._draw

    def guarded():
        try:
            original()
        except Exception as exc:  # noqa: BLE001 - recorded and checked
            errors.append(repr(exc))
            raise
    bpy.types.SpaceView3D.draw_handler_remove(assembly_overlay._handle, 'WINDOW')
    assembly_overlay._handle = bpy.types.SpaceView3D.draw_handler_add(guarded, (), 'WINDOW', 'POST_VIEW')
    area.tag_redraw()
    for _ in range(4):
        yield 0.2
    on = red_pixels("overlay_on.png")
    scene.planar_assembly.show_overlay = False
    area.tag_redraw()
    for _ in range(4):
        yield 0.2
    off = red_pixels("overlay_off.png")
    check("overlay drawn: red outline with Show Problems on", on > 50, f"{on} red pixels")
    check("no overlay with Show Problems off", off < on / 10, f"{off} red pixels")
    check("draw handler raised nothing", not errors, "; ".join(errors))


ui_harness.run(steps, WATCHDOG_S)
