# SPDX-License-Identifier: GPL-3.0-or-later
"""UI test in a real Blender window: Build Scanimation invoked as from the panel on an animated
ball. The window switches to the new scene; looking through its camera in the viewport, the
grille slides as the frames play (the picture changes from frame to frame and comes back after
n frames); Ctrl+Z (a simulated key press) brings the artist's scene back and removes the
scanimation scene.

Run by run_ui_tests.sh (Xvfb):

    blender --factory-startup --enable-event-simulate -p 0 0 1280 1000 \\
        --python blender_tests/ui/test_scanimation_view.py -- --out OUTDIR

Writes OUTDIR/ui_test_result.json and scanimation_frame_N.png.
"""

import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ui_harness  # noqa: E402
from ui_harness import check, log, view  # noqa: E402

WATCHDOG_S = 120.0
ARGS = ui_harness.parse_args("test_scanimation_view.py")
N, M = 3, 4


def screenshot(name):
    """The 3D view alone (RGB), as the artist sees it."""
    return ui_harness.screenshot(name, area_only=True)[..., :3]


def steps():
    sys.path.insert(0, os.path.join(ui_harness.REPO, "addon"))
    import planar_sections
    planar_sections.register()

    for obj in list(bpy.data.objects):  # the factory cube, light and camera
        bpy.data.objects.remove(obj)
    window, area, region = view()
    scene = window.scene
    original = scene.name
    bpy.ops.mesh.primitive_uv_sphere_add(radius=1.0, segments=48, ring_count=24)
    ball = bpy.context.active_object
    for frame, z in ((1, 0.0), (7, 2.0)):
        ball.location = (0.0, 0.0, z)
        ball.keyframe_insert("location", frame=frame)
    scene.frame_start, scene.frame_end = 1, 7
    scene.frame_set(1)
    bpy.ops.ed.undo_push(message="ball")
    yield 0.3

    with bpy.context.temp_override(window=window, screen=window.screen, area=area, region=region):
        result = bpy.ops.planar_sections.scanimation('INVOKE_DEFAULT', True, frames=N, slices=M)
    check("operator finished", result == {'FINISHED'}, result)
    built = window.scene
    check("the window shows the scanimation scene", built.name.startswith("Scanimation: "),
          built.name)
    check("its frame range plays the n phases", (built.frame_start, built.frame_end) == (1, N),
          (built.frame_start, built.frame_end))
    sections = [o for o in built.objects if "ps_scanimation" in o]
    check("n·m sections", len(sections) == N * M, len(sections))

    # look through the viewer's camera, solid shading, no overlays: what the artist previews
    window, area, region = view()
    space = area.spaces.active
    space.region_3d.view_perspective = 'CAMERA'
    space.overlay.show_overlays = False
    space.shading.type = 'SOLID'
    yield 0.5
    pictures = []
    for frame in list(range(1, N + 1)) + [1]:
        built.frame_set(frame)
        yield 0.4
        pictures.append(screenshot(f"scanimation_frame_{len(pictures) + 1}.png"))
    changes = [float(np.abs(pictures[k + 1] - pictures[k]).mean()) for k in range(N - 1)]
    check("the picture changes as the grille slides", min(changes) > 1e-3, changes)
    back = float(np.abs(pictures[-1] - pictures[0]).mean())
    check("after n frames the grille is back", back < 0.25 * min(changes), (back, changes))

    # Ctrl+Z in the 3D view, as the artist would
    x, y = region.x + region.width // 2, region.y + region.height // 2
    window.event_simulate(type='MOUSEMOVE', value='NOTHING', x=x, y=y)
    yield 0.2
    window.event_simulate(type='Z', value='PRESS', ctrl=True)
    window.event_simulate(type='Z', value='RELEASE', ctrl=True)
    yield 1.0
    window = bpy.context.window_manager.windows[0]
    check("undo brings the artist's scene back", window.scene.name == original, window.scene.name)
    check("undo removes the scanimation scene",
          not any(s.name.startswith("Scanimation: ") for s in bpy.data.scenes),
          [s.name for s in bpy.data.scenes])
    log("done")


ui_harness.run(steps, WATCHDOG_S)
