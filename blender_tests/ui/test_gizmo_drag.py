# SPDX-License-Identifier: GPL-3.0-or-later
"""UI test in a real Blender window: drag a section's arrow gizmo and check the section moved
along its normal and was re-sliced; then Ctrl+Z and check the drag was one undo step.

Run (run_ui_tests.sh does this, under Xvfb and a timeout):

    blender --factory-startup --enable-event-simulate -p 0 0 1280 1000 \
        --python blender_tests/ui/test_gizmo_drag.py -- --out OUTDIR [--mesh data/meshes/cow.off]

Everything happens in ``bpy.app.timers`` steps so that Blender draws and handles the simulated
events between them. Mouse positions are computed from the gizmo's own matrix projected into the
3D view's region, never guessed. Writes OUTDIR/ui_test_result.json and screenshots
(gizmo_before.png, gizmo_drag.png, gizmo_after.png, gizmo_undo.png), then exits with 0 when every
check passed and 1 otherwise.
"""

import math
import os
import sys

import bpy
from bpy_extras import view3d_utils
from mathutils import Quaternion, Vector
from mathutils.geometry import intersect_line_line

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ui_harness  # noqa: E402
from ui_harness import REPO, check, log  # noqa: E402

WATCHDOG_S = 270.0
DRAG_PIXELS = 110.0
DRAG_STEPS = 8

ARGS = ui_harness.parse_args(
    "test_gizmo_drag.py",
    lambda parser: parser.add_argument(
        "--mesh", default=os.path.join(REPO, "data", "meshes", "cow.off")))


# ------------------------------------------------------------------------------------------
# Set-up helpers


def window_and_view():
    window = bpy.context.window_manager.windows[0]
    areas = [a for a in window.screen.areas if a.type == 'VIEW_3D']
    area = max(areas, key=lambda a: a.width * a.height)
    region = next(r for r in area.regions if r.type == 'WINDOW')
    return window, area, region, area.spaces.active


def override(window, area=None, region=None):
    kwargs = {"window": window, "screen": window.screen}
    if area is not None:
        kwargs["area"] = area
    if region is not None:
        kwargs["region"] = region
    return bpy.context.temp_override(**kwargs)


def screenshot(name):
    window, area, region, _space = window_and_view()
    path = os.path.join(ARGS.out, name)
    with override(window, area, region):
        bpy.ops.screen.screenshot(filepath=path)
    log(f"screenshot {path}")
    return path


def load_source(core, path):
    """A Blender mesh object from a mesh file, read by the compiled core."""
    from planar_sections import mesh_transfer

    mesh = core.read_mesh(path)
    name = os.path.splitext(os.path.basename(path))[0].capitalize()
    me = mesh_transfer.mesh_from_arrays(name, mesh.vertices, mesh.triangles)
    obj = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def to_window(region, co2d):
    return int(round(region.x + co2d.x)), int(round(region.y + co2d.y))


def move(window, x, y):
    window.event_simulate(type='MOUSEMOVE', value='NOTHING', x=x, y=y)


def closest_on_line_to_mouse(region, rv3d, co2d, line_point, line_dir):
    """Where the mouse ray at region coordinate ``co2d`` passes closest to the line."""
    ray_origin = view3d_utils.region_2d_to_origin_3d(region, rv3d, co2d)
    ray_dir = view3d_utils.region_2d_to_vector_3d(region, rv3d, co2d)
    hit = intersect_line_line(line_point, line_point + line_dir, ray_origin, ray_origin + ray_dir)
    return hit[0] if hit else None


# ------------------------------------------------------------------------------------------
# The test, as a generator of waits (seconds) run by a timer


def wait_frames(seconds=0.25):
    # Timers run between event handling and redraws: a few short waits let both happen.
    for _ in range(3):
        yield seconds / 3.0


def test_steps():
    bpy.context.preferences.view.show_splash = False
    sys.path.insert(0, os.path.join(REPO, "addon"))
    import planar_sections
    planar_sections.register()
    from planar_sections import gizmos, native_module

    core = native_module.core
    if not check("compiled module loaded", core is not None, native_module.error or "ok"):
        return
    if not check("mesh file present", os.path.isfile(ARGS.mesh), ARGS.mesh):
        return
    yield 0.5

    window, area, region, space = window_and_view()
    rv3d = space.region_3d
    scene = bpy.context.scene
    for obj in list(scene.objects):  # the factory cube, camera and light
        bpy.data.objects.remove(obj)
    source = load_source(core, ARGS.mesh)
    for obj in scene.objects:
        obj.select_set(False)
    source.select_set(True)
    bpy.context.view_layer.objects.active = source

    with override(window, area, region):
        # ('EXEC_DEFAULT', True): push an undo step, as the UI does (scripts' calls do not).
        result = bpy.ops.planar_sections.add_section('EXEC_DEFAULT', True, orientation='X',
                                                     thickness=0.01)
    if not check("add_section finished", result == {'FINISHED'}, result):
        return
    section = bpy.context.view_layer.objects.active
    if not check("the active object is a section", gizmos.is_section(section),
                 section.name if section else None):
        return
    section_name = section.name
    source_name_for_dials = source.name
    section.select_set(True)
    start_matrix = section.matrix_world.copy()
    start_area = section.planar_section.area
    start_vertices = len(section.data.vertices)
    normal = start_matrix.col[2].xyz.normalized()
    log(f"section {section_name}: origin {tuple(start_matrix.translation)}, area {start_area:.6g}")

    # Frame the view: perspective, looking at the section's origin from the front-right, above.
    rv3d.view_perspective = 'PERSP'
    rv3d.view_location = start_matrix.translation
    rv3d.view_rotation = Quaternion((0.78, 0.42, 0.22, 0.41)).normalized()
    rv3d.view_distance = 1.7
    space.overlay.show_floor = True
    space.shading.show_xray = True  # see the section inside the model
    space.shading.xray_alpha = 0.35
    yield from wait_frames(0.6)

    groups = gizmos.gizmo_group_instances()
    if not check("gizmo group instantiated", len(groups) == 1, f"{len(groups)} group(s)"):
        return
    group = groups[0]
    arrow = group.arrow
    if not check("gizmo group targets the section", group.target_name == section_name,
                 group.target_name):
        return

    # The arrow's shaft, 55% of its length from its base (the dials' rings cross it at 1/1.4).
    def arrow_point():
        return arrow.matrix_world @ Vector((0.0, 0.0, gizmos.ARROW_LENGTH * 0.55))

    shaft = arrow_point()
    base2d = view3d_utils.location_3d_to_region_2d(region, rv3d, start_matrix.translation)
    shaft2d = view3d_utils.location_3d_to_region_2d(region, rv3d, shaft)
    tip2d = view3d_utils.location_3d_to_region_2d(
        region, rv3d, start_matrix.translation + normal * 1e-3)
    if not check("arrow projects into the region",
                 shaft2d is not None and 0 < shaft2d.x < region.width
                 and 0 < shaft2d.y < region.height, shaft2d):
        return
    screen_dir = (tip2d - base2d).normalized()
    check("arrow is long enough on screen to grab", (shaft2d - base2d).length > 20.0,
          f"{(shaft2d - base2d).length:.1f} px")

    x, y = to_window(region, shaft2d)
    move(window, x - 30, y - 30)
    yield from wait_frames()
    move(window, x, y)
    yield from wait_frames(0.5)
    if not check("hovering highlights the arrow", arrow.is_highlight,
                 f"mouse at window ({x}, {y})"):
        screenshot("gizmo_hover_failed.png")
        return
    screenshot("gizmo_before.png")

    # Drag along the projected normal.
    press2d = Vector((x - region.x, y - region.y))
    window.event_simulate(type='LEFTMOUSE', value='PRESS', x=x, y=y)
    yield from wait_frames()
    check("pressing starts the arrow drag", arrow.is_modal, "")
    end = (x, y)
    for i in range(1, DRAG_STEPS + 1):
        step = press2d + screen_dir * (DRAG_PIXELS * i / DRAG_STEPS)
        end = (int(round(region.x + step.x)), int(round(region.y + step.y)))
        move(window, *end)
        yield 0.05
    yield from wait_frames(0.5)
    screenshot("gizmo_drag.png")
    window.event_simulate(type='LEFTMOUSE', value='RELEASE', x=end[0], y=end[1])
    yield from wait_frames(0.6)
    move(window, end[0] + 200, end[1] - 150)  # away from the gizmo, for the screenshot
    yield from wait_frames(0.6)
    check("releasing ends the drag", not arrow.is_modal, "")

    section = bpy.data.objects[section_name]
    moved = section.matrix_world.copy()
    delta = moved.translation - start_matrix.translation
    along = delta.dot(normal)
    in_plane = (delta - normal * along).length
    # Where the arrow's own projection puts the origin: the point of the normal line under the
    # mouse, minus the point under the press.
    release2d = Vector((end[0] - region.x, end[1] - region.y))
    p0 = closest_on_line_to_mouse(region, rv3d, press2d, start_matrix.translation, normal)
    p1 = closest_on_line_to_mouse(region, rv3d, release2d, start_matrix.translation, normal)
    expected = (p1 - p0).dot(normal)
    check("section moved along its normal", along > 0.02,
          f"moved {along:.5f} along the normal")
    check("move matches the mouse drag", abs(along - expected) <= 0.03 * abs(expected) + 1e-4,
          f"moved {along:.5f}, mouse ray says {expected:.5f}")
    check("in-plane position unchanged", in_plane < 1e-5, f"{in_plane:.2e}")
    rot_err = max(abs(moved.col[i][j] - start_matrix.col[i][j]) for i in range(3) for j in range(3))
    check("orientation unchanged", rot_err < 1e-5, f"{rot_err:.2e}")

    # Re-sliced: what the section stores is the core's section at the new plane.
    from planar_sections import mesh_transfer, section_objects
    vertices, triangles = mesh_transfer.world_arrays(source)
    expected_section = core.Slicer(core.Mesh(vertices, triangles)).slice_one(
        section_objects.plane_of(section), section_objects.slice_options(section.planar_section.thickness))
    area = section.planar_section.area
    check("section still cuts the model", area > 0.0 and not expected_section.empty,
          f"area {area:.6g}")
    check("area changed by the move", abs(area - start_area) > 1e-3 * max(start_area, 1e-12),
          f"{start_area:.6g} -> {area:.6g}")
    check("stored area is the core's at the new plane",
          math.isclose(area, expected_section.area, rel_tol=1e-6, abs_tol=1e-12),
          f"stored {area:.8g}, core {expected_section.area:.8g}")
    check("mesh is the core's solid at the new plane",
          len(section.data.vertices) == len(expected_section.solid_vertices)
          and len(section.data.polygons) == len(expected_section.solid_triangles),
          f"{start_vertices} -> {len(section.data.vertices)} vertices "
          f"(core {len(expected_section.solid_vertices)})")
    check("sliced transform is the moved transform", not section_objects.matrix_changed(section),
          "")
    screenshot("gizmo_after.png")
    log(f"undo pending before Ctrl+Z: {dict(gizmos._pending_undo)}")

    # Undo (Ctrl+Z in the window): the drag is one undo step.
    yield from wait_frames(0.5)
    window.event_simulate(type='Z', value='PRESS', x=end[0] + 200, y=end[1] - 150, ctrl=True)
    window.event_simulate(type='Z', value='RELEASE', x=end[0] + 200, y=end[1] - 150, ctrl=True)
    yield from wait_frames(1.0)
    section = bpy.data.objects.get(section_name)
    if check("section still exists after undo", section is not None, section_name):
        back = (section.matrix_world.translation - start_matrix.translation).length
        check("Ctrl+Z puts the section back", back < 1e-5, f"{back:.2e} from the start")
        check("Ctrl+Z restores the section's area",
              math.isclose(section.planar_section.area, start_area, rel_tol=1e-6),
              f"{section.planar_section.area:.6g} (start {start_area:.6g})")
    screenshot("gizmo_undo.png")

    # Rotate with the dials (they turn the section about its in-plane axes, through its origin):
    # the Y dial with Ctrl held snaps to 15 degree steps; the X dial turned close to 90 degrees
    # snaps the normal exactly onto a world axis.
    source_name = source_name_for_dials
    yield from dial_drag(core, gizmos, section_name, source_name, index=1, turn_deg=37.0, ctrl=True,
                         expect_deg=30.0, shot="gizmo_dial_ctrl.png")
    yield from dial_drag(core, gizmos, section_name, source_name, index=0, turn_deg=88.0, ctrl=False,
                         expect_deg=90.0, shot="gizmo_dial_axis_snap.png")


def check_resliced(core, section, source, label):
    from planar_sections import mesh_transfer, section_objects

    vertices, triangles = mesh_transfer.world_arrays(source)
    expected = core.Slicer(core.Mesh(vertices, triangles)).slice_one(
        section_objects.plane_of(section),
        section_objects.slice_options(section.planar_section.thickness))
    area = section.planar_section.area
    # Area, not vertex counts: a plane through mesh vertices (the cow's mirror plane) may change
    # topology with the float32 rounding of the object's matrix.
    unchanged = not section_objects.matrix_changed(section)
    check(f"{label}: re-sliced at the new plane",
          unchanged and len(section.data.vertices) > 0
          and math.isclose(area, expected.area, rel_tol=1e-5, abs_tol=1e-12),
          f"sliced at current transform: {unchanged}; stored area {area:.8g}, core "
          f"{expected.area:.8g}; {len(section.data.vertices)} vertices "
          f"(core {len(expected.solid_vertices)})")


def dial_drag(core, gizmos, section_name, source_name, index, turn_deg, ctrl, expect_deg, shot):
    """Hover the dial ``index`` (0: about local X, 1: about local Y) on its ring, press, move the
    mouse along the ring by ``turn_deg`` (the ring's own points, projected) and release."""
    label = f"dial {'XY'[index]}"
    window, area, region, space = window_and_view()
    rv3d = space.region_3d
    group = gizmos.gizmo_group_instances()[0]
    dial = group.dials[index]
    section = bpy.data.objects[section_name]
    start = section.matrix_world.copy()
    axis = start.col[index].xyz.normalized()
    normal = start.col[2].xyz.normalized()
    yield from wait_frames(0.3)
    matrix = dial.matrix_world
    centre = matrix.translation
    view_dir = rv3d.view_rotation @ Vector((0.0, 0.0, 1.0))  # towards the viewer

    def ring(deg):
        a = math.radians(deg)
        return matrix @ Vector((math.cos(a), math.sin(a), 0.0))

    def ring2d(deg):
        return view3d_utils.location_3d_to_region_2d(region, rv3d, ring(deg))

    # A start on the front half of the ring (the back half is clipped), away from the arrow
    # (at 90 degrees, where the normal is) and from the other ring.
    other = group.dials[1 - index].matrix_world
    def score(deg):
        p = ring(deg)
        if (p - centre).dot(view_dir) <= 0.0:
            return -1.0
        p2 = ring2d(deg)
        others = [view3d_utils.location_3d_to_region_2d(
            region, rv3d, other @ Vector((math.cos(math.radians(t)), math.sin(math.radians(t)), 0)))
            for t in range(0, 360, 5)]
        arrow2d = [view3d_utils.location_3d_to_region_2d(
            region, rv3d, centre + normal * (matrix.col[0].xyz.length * gizmos.ARROW_LENGTH * f))
            for f in (0.0, 0.25, 0.5, 0.75, 1.0)]
        return min((p2 - q).length for q in others + arrow2d)
    start_deg = max(range(-180, 180, 5), key=score)
    if not check(f"{label}: a free point on the ring's front half", score(start_deg) > 12.0,
                 f"{start_deg} deg, {score(start_deg):.1f} px from other handles"):
        return
    p = ring2d(start_deg)
    x, y = to_window(region, p)
    move(window, x + 25, y + 25)
    yield from wait_frames()
    move(window, x, y)
    yield from wait_frames(0.5)
    if not check(f"{label}: hovering the ring highlights the dial", dial.is_highlight,
                 f"window ({x}, {y})"):
        screenshot(f"gizmo_{label.replace(' ', '_')}_hover_failed.png")
        return
    window.event_simulate(type='LEFTMOUSE', value='PRESS', x=x, y=y)
    yield from wait_frames()
    if ctrl:
        window.event_simulate(type='LEFT_CTRL', value='PRESS', x=x, y=y)
        yield from wait_frames()
    check(f"{label}: pressing starts the rotation", dial.is_modal, "")
    steps = 8
    for i in range(1, steps + 1):
        x, y = to_window(region, ring2d(start_deg + turn_deg * i / steps))
        move(window, x, y)
        yield 0.05
    yield from wait_frames(0.5)
    screenshot(shot)
    window.event_simulate(type='LEFTMOUSE', value='RELEASE', x=x, y=y)
    yield from wait_frames()
    if ctrl:
        window.event_simulate(type='LEFT_CTRL', value='RELEASE', x=x, y=y)
    move(window, x + 150, y - 150)
    yield from wait_frames(0.6)
    check(f"{label}: releasing ends the rotation", not dial.is_modal, "")

    section = bpy.data.objects[section_name]
    source = bpy.data.objects[source_name]
    after = section.matrix_world.copy()
    new_normal = after.col[2].xyz.normalized()
    # Turned about `axis` by +turn (counter-clockwise about the dial's Z, like the mouse).
    signed = math.degrees(math.atan2(normal.cross(new_normal).dot(axis), normal.dot(new_normal)))
    check(f"{label}: origin unchanged", (after.translation - start.translation).length < 1e-6,
          f"{(after.translation - start.translation).length:.2e}")
    check(f"{label}: rotated about its in-plane axis",
          (after.col[index].xyz.normalized() - axis).length < 1e-5 and abs(new_normal.dot(axis)) < 1e-5,
          f"axis moved {(after.col[index].xyz.normalized() - axis).length:.2e}")
    check(f"{label}: turned the way the mouse went, snapped to {expect_deg:g} deg",
          abs(signed - expect_deg) < 1e-3, f"turned {signed:.5f} deg (mouse {turn_deg:g})")
    if expect_deg % 90 == 0:
        on_axis = max(abs(c) for c in new_normal)
        check(f"{label}: normal snapped exactly onto a world axis", abs(on_axis - 1.0) < 1e-6,
              f"normal {tuple(round(c, 7) for c in new_normal)}")
    check_resliced(core, section, source, label)


ui_harness.run(test_steps, WATCHDOG_S)
