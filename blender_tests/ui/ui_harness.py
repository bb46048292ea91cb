# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared machinery of the real-window UI tests that run_ui_tests.sh runs under Xvfb.

A test is a Blender script: it calls parse_args(), defines a generator of steps (each yields
the seconds to wait before the next, so that Blender draws and handles simulated events in
between) and hands it to run(). check() records results; finish() writes
OUTDIR/ui_test_result.json and leaves Blender with 0 (every check passed) or 1.
"""

import argparse
import json
import os
import sys
import time
import traceback

import bpy
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))

ARGS = None
RESULT_PATH = None
checks = []  # (name, passed, detail)
_start = time.monotonic()


def parse_args(prog, add_arguments=None):
    """--out OUTDIR (and the test's own arguments); removes a stale result file."""
    global ARGS, RESULT_PATH
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog=prog)
    parser.add_argument("--out", default=os.path.join(REPO, "test-output"))
    if add_arguments is not None:
        add_arguments(parser)
    ARGS = parser.parse_args(argv)
    os.makedirs(ARGS.out, exist_ok=True)
    RESULT_PATH = os.path.join(ARGS.out, "ui_test_result.json")
    if os.path.exists(RESULT_PATH):
        os.remove(RESULT_PATH)
    return ARGS


def log(message):
    print(f"[ui-test {time.monotonic() - _start:6.2f}s] {message}", flush=True)


def check(name, passed, detail=""):
    checks.append((name, bool(passed), str(detail)))
    log(f"{'PASS' if passed else 'FAIL'} {name}: {detail}")
    return bool(passed)


def finish(error=None):
    passed = error is None and bool(checks) and all(ok for _n, ok, _d in checks)
    result = {
        "passed": passed,
        "error": error,
        "checks": [{"name": n, "passed": ok, "detail": d} for n, ok, d in checks],
        "blender": bpy.app.version_string,
        "seconds": round(time.monotonic() - _start, 2),
    }
    with open(RESULT_PATH, "w") as f:
        json.dump(result, f, indent=2)
    log(f"result: {'PASSED' if passed else 'FAILED'}" + (f" ({error})" if error else ""))
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0 if passed else 1)  # sys.exit() does not leave Blender from a timer


def view():
    """(window, area, region) of the largest 3D view."""
    window = bpy.context.window_manager.windows[0]
    area = max((a for a in window.screen.areas if a.type == 'VIEW_3D'),
               key=lambda a: a.width * a.height)
    region = next(r for r in area.regions if r.type == 'WINDOW')
    return window, area, region


def screenshot(name, area_only=False):
    """Screenshot OUTDIR/name of the window (or only the largest 3D view): its RGBA pixels,
    (height, width, 4) float, row 0 at the bottom."""
    window, area, region = view()
    path = os.path.join(ARGS.out, name)
    with bpy.context.temp_override(window=window, screen=window.screen, area=area, region=region):
        if area_only:
            bpy.ops.screen.screenshot_area(filepath=path)
        else:
            bpy.ops.screen.screenshot(filepath=path)
    image = bpy.data.images.load(path)
    width, height = image.size
    px = np.empty(width * height * 4, dtype=np.float32)
    image.pixels.foreach_get(px)
    bpy.data.images.remove(image)
    return px.reshape(height, width, 4)


def red_pixels(name):
    """Screenshot OUTDIR/name of the window and count its clearly red pixels."""
    px = screenshot(name).reshape(-1, 4)
    return int(np.count_nonzero((px[:, 0] > 0.8) & (px[:, 1] < 0.25) & (px[:, 2] < 0.25)))


def run(steps, watchdog_s):
    """Drive the generator `steps()` from a timer; a step that raises, or a test running past
    `watchdog_s`, fails it."""
    gen = steps()

    def tick():
        if time.monotonic() - _start > watchdog_s:
            finish(f"watchdog: the test took more than {watchdog_s:.0f} s")
        try:
            delay = next(gen)
        except StopIteration:
            finish()
            return None
        except Exception:
            traceback.print_exc()
            finish(traceback.format_exc().strip().splitlines()[-1])
            return None
        return max(0.01, float(delay))

    bpy.context.preferences.view.show_splash = False
    bpy.app.timers.register(tick, first_interval=0.5)


def rectangle(x0, y0, x1, y1):
    """A counter-clockwise rectangle (4, 2) in a plane's frame."""
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)


def rectangular_plates(plates, thickness):
    """Registers the add-on from the source tree, empties the factory scene and adds one
    rectangular section object per (name, origin, normal, x_axis, (x0, y0, x1, y1))."""
    sys.path.insert(0, os.path.join(REPO, "addon"))
    import planar_sections
    planar_sections.register()
    from planar_sections import native_module, section_objects

    core = native_module.core
    for obj in list(bpy.data.objects):  # the factory cube, light and camera
        bpy.data.objects.remove(obj)
    scene = bpy.context.scene
    options = core.SectionOptions()
    options.thickness = thickness
    for name, origin, normal, x_axis, rect in plates:
        plane = core.Plane(np.array(origin, float), np.array(normal, float), np.array(x_axis, float))
        section = core.build_section(plane, [rectangle(*rect)], options)
        section_objects.create(scene, None, section, thickness, collection=scene.collection, name=name)
    bpy.context.view_layer.update()
