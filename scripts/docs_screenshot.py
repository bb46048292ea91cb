# SPDX-License-Identifier: GPL-3.0-or-later
"""Screenshot of the add-on for the docs: the built-in elephant cut into XYZ sections, with the
Sections sidebar tab open. Run in a real window:
    xvfb-run -a -s "-screen 0 1400x900x24" blender --factory-startup --enable-event-simulate --python scripts/docs_screenshot.py -- OUT.png
"""
import math
import pathlib
import sys

import bpy
from mathutils import Euler

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "addon"))
import planar_sections  # noqa: E402

OUT = sys.argv[sys.argv.index("--") + 1] if "--" in sys.argv else str(ROOT / "docs/images/sections_xyz.png")
ROTATION = (90.0, 0.0, 0.0)  # the CGAL elephant is Y-up; Blender is Z-up


def view3d():
    window = bpy.context.window_manager.windows[0]
    area = max((a for a in window.screen.areas if a.type == 'VIEW_3D'), key=lambda a: a.width * a.height)
    region = next(r for r in area.regions if r.type == 'WINDOW')
    return window, area, region


def setup():
    from planar_sections import mesh_transfer, native_module
    planar_sections.register()
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    core = native_module.core
    mesh = core.read_mesh(str(ROOT / "data/models/elephant.off"))
    obj = bpy.data.objects.new("Elephant", mesh_transfer.mesh_from_arrays("Elephant", mesh.vertices, mesh.triangles))
    bpy.context.scene.collection.objects.link(obj)
    obj.rotation_euler = [math.radians(a) for a in ROTATION]
    bpy.context.view_layer.update()
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    bpy.ops.planar_sections.regular_sections(style='XYZ', mode='COUNT', count=3, thickness=0.012)
    window, area, region = view3d()
    space = area.spaces.active
    space.show_region_ui = True
    space.shading.type = 'SOLID'
    space.shading.color_type = 'MATERIAL'
    space.overlay.show_floor = True
    # Looking from the front right, 25 degrees above the horizon.
    space.region_3d.view_rotation = Euler((math.radians(65), 0.0, math.radians(40))).to_quaternion()
    space.region_3d.view_perspective = 'PERSP'
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.view3d.view_all()
    obj.hide_set(True)  # the sections alone read as the elephant
    space.region_3d.view_distance *= 0.8
    for r in area.regions:
        if r.type == 'UI' and hasattr(r, "active_panel_category"):
            r.active_panel_category = "Sections"
    for o in bpy.context.selected_objects:
        o.select_set(False)
    # Close the splash screen with a click far from it.
    window.event_simulate(type='MOUSEMOVE', value='NOTHING', x=40, y=40)
    window.event_simulate(type='LEFTMOUSE', value='PRESS', x=40, y=40)
    window.event_simulate(type='LEFTMOUSE', value='RELEASE', x=40, y=40)
    return 1.0


def open_sections_tab():
    """Blender 3.4 has no API to pick a sidebar tab: click it (its place is measured from the
    sidebar region: tabs run down its right edge, "Sections" is the fourth)."""
    window, area, _region = view3d()
    ui = next(r for r in area.regions if r.type == 'UI')
    if hasattr(ui, "active_panel_category"):
        return 1.0
    x = ui.x + ui.width - 10
    y = ui.y + ui.height - 200
    window.event_simulate(type='MOUSEMOVE', value='NOTHING', x=x, y=y)
    window.event_simulate(type='LEFTMOUSE', value='PRESS', x=x, y=y)
    window.event_simulate(type='LEFTMOUSE', value='RELEASE', x=x, y=y)
    window.event_simulate(type='MOUSEMOVE', value='NOTHING', x=area.x + 20, y=area.y + 20)
    return 1.0


def shoot():
    window, area, region = view3d()
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.screen.screenshot(filepath=OUT)
    print("screenshot", OUT)
    bpy.ops.wm.quit_blender()


steps = iter([setup, open_sections_tab, lambda: 1.0, shoot])
bpy.app.timers.register(lambda: next(steps)(), first_interval=1.0)
