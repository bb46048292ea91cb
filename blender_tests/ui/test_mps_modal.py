# SPDX-License-Identifier: GPL-3.0-or-later
"""UI test in a real Blender window: Generate Minimal Sections invoked as from the panel
(INVOKE_DEFAULT) runs modal, the core on a worker thread. (1) On the cow it builds the same
sections as execute(); (2) on the 75k-face bunny with ridges and segments (several seconds) the
progress shows after a second, and a simulated Esc ends the operator at once and cancels the
core run, leaving the scene untouched.

Run by run_ui_tests.sh (Xvfb):

    blender --factory-startup --enable-event-simulate -p 0 0 1280 1000 \\
        --python blender_tests/ui/test_mps_modal.py -- --out OUTDIR

Writes OUTDIR/ui_test_result.json and mps_progress.png.
"""

import os
import sys
import time

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ui_harness  # noqa: E402
from ui_harness import check, log, view  # noqa: E402

WATCHDOG_S = 240.0
ARGS = ui_harness.parse_args("test_mps_modal.py")
MESHES = os.path.join(ui_harness.REPO, "data", "meshes")


def load(name):
    from planar_sections import mesh_transfer, native_module

    mesh = native_module.core.read_mesh(os.path.join(MESHES, f"{name}.off"))
    data = mesh_transfer.mesh_from_arrays(name, mesh.vertices, mesh.triangles)
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    for other in bpy.context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    return obj


def sections():
    out = {}
    for obj in bpy.context.scene.objects:
        if obj.planar_section.is_section:
            m = np.array(obj.matrix_world)
            out[obj.name] = (m[:3, 3].copy(), m[:3, 2].copy())
    return out


def invoke(**settings):
    window, area, region = view()
    with bpy.context.temp_override(window=window, screen=window.screen, area=area, region=region):
        return bpy.ops.planar_sections.generate_minimal_sections('INVOKE_DEFAULT', True, **settings)


def steps():
    sys.path.insert(0, os.path.join(ui_harness.REPO, "addon"))
    import planar_sections
    planar_sections.register()
    from planar_sections import mps_operator

    for obj in list(bpy.data.objects):  # the factory cube, light and camera
        bpy.data.objects.remove(obj)
    bpy.context.view_layer.update()
    cow = load("cow")
    yield 0.3

    # (1) execute() and the modal path build the same sections.
    bpy.ops.planar_sections.generate_minimal_sections('EXEC_DEFAULT', True, thickness=0.01)
    executed = sections()
    check("execute built sections", len(executed) >= 2, sorted(executed))
    for obj in [o for o in bpy.context.scene.objects if o.planar_section.is_section]:
        bpy.data.objects.remove(obj, do_unlink=True)
    bpy.context.view_layer.update()
    cow.select_set(True)
    bpy.context.view_layer.objects.active = cow
    state = invoke(thickness=0.01)
    check("invoke goes modal", state == {'RUNNING_MODAL'}, state)
    job = mps_operator.modal_state["job"]
    deadline = time.monotonic() + 60.0
    while (not job.done or not sections()) and time.monotonic() < deadline:
        yield 0.1
    yield 0.3  # the timer step that builds
    modal = sections()
    same = sorted(modal) == sorted(executed) and all(
        np.allclose(modal[n][0], executed[n][0], atol=1e-9) and
        np.allclose(modal[n][1], executed[n][1], atol=1e-9) for n in executed)
    check("the modal run built the same sections as execute()", same,
          f"{sorted(modal)} vs {sorted(executed)}")
    last = bpy.context.window_manager.operators[-1] if bpy.context.window_manager.operators else None
    check("the modal run is the last registered operator (redo panel)",
          last is not None and last.bl_idname == "PLANAR_SECTIONS_OT_generate_minimal_sections",
          last and last.bl_idname)

    image = bpy.data.images.get(mps_operator.plane_space_image_name(cow))
    icon = image.preview_ensure().icon_id if image is not None else 0
    check("the plane-space image and its panel icon exist", image is not None and
          tuple(image.size) == (180, 91) and icon != 0, f"{image and tuple(image.size)}, icon {icon}")

    # (2) A long run: progress after a second, Esc cancels, the scene stays as it was.
    bunny = load("bunny00")
    yield 0.3
    before = (set(bpy.data.objects), set(bpy.data.collections), set(bpy.data.images))
    sections_before = sections()
    state = invoke(ridges=True, segments=True, show_features=True)
    check("the long run goes modal", state == {'RUNNING_MODAL'}, state)
    job = mps_operator.modal_state["job"]
    started = time.monotonic()
    while mps_operator.modal_state["text"] is None and not job.done and \
            time.monotonic() - started < 10.0:
        yield 0.1
    text = mps_operator.modal_state["text"]
    log(f"progress text: {text!r}")
    check("progress is shown after a second", text is not None and "%" in text and
          "Esc" in text and not job.done and job.elapsed >= mps_operator.PROGRESS_AFTER_S,
          f"{text!r} after {job.elapsed:.2f} s")
    window, area, region = view()
    with bpy.context.temp_override(window=window, screen=window.screen, area=area, region=region):
        bpy.ops.screen.screenshot(filepath=os.path.join(ARGS.out, "mps_progress.png"))
    x, y = region.x + region.width // 2, region.y + region.height // 2
    window.event_simulate(type='MOUSEMOVE', value='NOTHING', x=x, y=y)
    pressed = time.monotonic()
    window.event_simulate(type='ESC', value='PRESS')
    window.event_simulate(type='ESC', value='RELEASE')
    while mps_operator.modal_state["ended"] is None and time.monotonic() - pressed < 10.0:
        yield 0.05
    ended = time.monotonic() - pressed
    check("Esc ended the operator within 1.5 s", mps_operator.modal_state["ended"] is not None
          and ended < 1.5, f"{ended:.2f} s")
    while not job.done and time.monotonic() - pressed < 60.0:
        yield 0.1
    stopped = time.monotonic() - pressed
    yield 0.3
    check("the core run stopped, cancelled", job.done and job.cancelled,
          f"done={job.done} error={job.error!r} after {stopped:.2f} s")
    after = (set(bpy.data.objects), set(bpy.data.collections), set(bpy.data.images))
    check("the scene is untouched", after == before and sorted(sections()) == sorted(sections_before),
          f"{len(after[0])} objects, {len(before[0])} before")
    check("the source is intact", len(bunny.data.polygons) == 75408 and
          len(cow.data.polygons) == 5804, len(bunny.data.polygons))


ui_harness.run(steps, WATCHDOG_S)
