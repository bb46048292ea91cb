# SPDX-License-Identifier: GPL-3.0-or-later
"""Generate Minimal Sections, the rest of issue 3: the modal path (the core on a worker thread,
progress, Esc), ridge/valley curves and segment colours among the feature helpers, and the
plane-space image of the panel.

Headless Blender has no window, so invoke() falls back to execute(); these tests drive the
modal path's own pieces (MpsJob, modal() on timer and Esc events, finish_job()) with a
stand-in for the operator instance. blender_tests/ui/test_mps_modal.py runs the real modal
operator in a window."""

import time
from types import SimpleNamespace

import bpy
import numpy as np
import pytest

import helpers


def operator_class():
    return bpy.types.PLANAR_SECTIONS_OT_generate_minimal_sections


class StandIn:
    """What the operator's methods read from `self`: its properties (defaults, overridden by
    keywords) and report()."""

    def __init__(self, **settings):
        cls = operator_class()
        for prop in bpy.ops.planar_sections.generate_minimal_sections.get_rna_type().properties:
            if prop.identifier != "rna_type":
                setattr(self, prop.identifier, getattr(prop, "default", None))
        for name, value in settings.items():
            setattr(self, name, value)
        self.reports = []
        for method in ("core_options", "start_job", "build", "finish_job", "guarded", "modal",
                       "_show_progress", "_end_modal"):
            setattr(self, method, getattr(cls, method).__get__(self))

    def report(self, kinds, message):
        self.reports.append((set(kinds), message))


def start_job(source, **settings):
    """What invoke() does, less the window timer and the modal handler."""
    helpers.make_active(source)
    op = StandIn(**settings)
    op.start_job(bpy.context)
    return op


def timer_event():
    return SimpleNamespace(type='TIMER', value='NOTHING')


def drive(op, timeout=60.0):
    """The modal loop: timer events until modal() leaves RUNNING/PASS_THROUGH."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        state = op.modal(bpy.context, timer_event())
        if state != {'PASS_THROUGH'}:
            return state
        time.sleep(0.02)
    raise AssertionError("the modal run did not finish")


def section_planes():
    out = {}
    for obj in helpers.sections_in_scene():
        m = np.array(obj.matrix_world)
        out[obj.name] = (m[:3, 3].copy(), m[:3, 2].copy(), obj.planar_section.area)
    return out


def test_modal_path_builds_the_same_sections_as_execute(cow):
    from planar_sections import mps_operator

    assert bpy.ops.planar_sections.generate_minimal_sections(thickness=0.01) == {'FINISHED'}
    executed = section_planes()
    executed_facts = mps_operator.last_run["mps"]["planes"]
    for obj in helpers.sections_in_scene():
        bpy.data.objects.remove(obj, do_unlink=True)
    bpy.context.view_layer.update()
    helpers.make_active(cow)

    op = start_job(cow, thickness=0.01)
    assert drive(op) == {'FINISHED'}
    assert op.reports and "minimal sections of 'cow'" in op.reports[-1][1]
    modal = section_planes()
    assert sorted(modal) == sorted(executed)
    for name, (origin, normal, area) in executed.items():
        np.testing.assert_allclose(modal[name][0], origin, atol=1e-9)
        np.testing.assert_allclose(modal[name][1], normal, atol=1e-9)
        assert modal[name][2] == pytest.approx(area, rel=1e-12)
    assert [p["bin_weight"] for p in mps_operator.last_run["mps"]["planes"]] == \
        [p["bin_weight"] for p in executed_facts]
    assert op._job.progress.stage == "done" and op._job.progress.fraction == 1.0


def test_esc_cancels_quickly_and_leaves_the_scene_untouched(scene):
    from planar_sections import mps_operator

    # A long run: ridges and segments on the 75k-face bunny (several seconds).
    bunny = helpers.load_mesh_object("bunny00")
    objects = set(bpy.data.objects)
    images, collections = set(bpy.data.images), set(bpy.data.collections)
    op = start_job(bunny, ridges=True, segments=True, show_features=True)
    time.sleep(0.5)
    assert op.modal(bpy.context, timer_event()) == {'PASS_THROUGH'}  # still running
    started = time.monotonic()
    state = op.modal(bpy.context, SimpleNamespace(type='ESC', value='PRESS'))
    stopped = time.monotonic() - started
    assert state == {'CANCELLED'}
    # The operator returns at once (it waits at most CANCEL_WAIT_S for the core) ...
    assert stopped < mps_operator.CANCEL_WAIT_S + 0.5, stopped
    assert any("cancelled" in message for _k, message in op.reports)
    # ... and the core stops at its next safe point (after the SDF, if it was segmenting),
    # with Error(CANCELLED); nothing is built from it.
    assert op._job.wait(60.0) and op._job.cancelled, op._job.error
    assert set(bpy.data.objects) == objects
    assert set(bpy.data.images) == images and set(bpy.data.collections) == collections
    assert helpers.sections_in_scene() == [] and mps_operator.last_run == {}


def test_progress_reports_stages_while_running(scene):
    from planar_sections import mps_operator

    bunny = helpers.load_mesh_object("bunny00")
    op = start_job(bunny, ridges=True)
    seen = []
    while not op._job.done:
        seen.append(op._job.status())
        time.sleep(0.05)
    stages = [stage for stage, _f in seen]
    assert "features" in stages and "plane space" in stages
    fractions = [f for _s, f in seen]
    assert fractions == sorted(fractions) and 0.0 <= fractions[0] and fractions[-1] <= 1.0
    # Past PROGRESS_AFTER_S the timer step shows it (progress bar, status text).
    assert op._job.elapsed > mps_operator.PROGRESS_AFTER_S
    assert drive(op) == {'FINISHED'}
    assert op._showing is False  # progress_end was called


def test_core_error_in_the_job_is_reported_and_builds_nothing(cow):
    op = start_job(cow, threshold=100.0)
    assert drive(op) == {'CANCELLED'}
    assert any("reaches the threshold 100" in message for _k, message in op.reports)
    assert helpers.sections_in_scene() == []


def test_show_features_adds_ridge_curves_and_segment_colours(cow):
    from planar_sections import mps_operator, native_module, slicer_cache

    bpy.ops.planar_sections.generate_minimal_sections(show_features=True, ridges=True,
                                                      segments=True)
    facts = mps_operator.last_run["mps"]
    collection = bpy.data.collections["Features: cow"]
    by_type = {}
    for obj in collection.objects:
        by_type.setdefault(obj[mps_operator.FEATURE_KEY]["type"], []).append(obj)
    # One helper per feature, plus the curves and the segment copy.
    per_feature = [o for o in collection.objects
                   if o[mps_operator.FEATURE_KEY]["form"] in ("point", "capsule", "spindle")]
    assert len(per_feature) == len(facts["features"])
    assert set(by_type) >= {"ridge_curves", "valley_curves", "segments"}

    # Ridge and valley curves: polylines on the model's surface, as many as the core kept.
    _slicer, mesh = slicer_cache.get(cow, bpy.context.evaluated_depsgraph_get())
    core = native_module.core
    result = core.generate_minimal_sections(mesh, ridges=True, segments=True)
    vertices = np.asarray(mesh.vertices)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    total_curves = 0
    for kind in ("ridge_curves", "valley_curves"):
        (obj,) = by_type[kind]
        record = obj[mps_operator.FEATURE_KEY]
        curves = [c for c in result.ridges if bool(c["valley"]) == (kind == "valley_curves")]
        assert record["form"] == "polyline" and record["count"] == len(curves)
        assert len(obj.data.vertices) == sum(len(c["points"]) for c in curves)
        assert len(obj.data.edges) == sum(len(c["points"]) - 1 for c in curves)
        assert len(obj.data.polygons) == 0
        co = np.array([v.co for v in obj.data.vertices])
        assert np.all(co >= low - 1e-4) and np.all(co <= high + 1e-4)
        assert obj.hide_render and obj.display_type == 'WIRE'
        total_curves += record["count"]
    assert total_curves == facts["num_ridges"]

    # Segment colours: a copy of the model, one material (colour) per segment.
    (copy,) = by_type["segments"]
    count = facts["num_segments"]
    assert count >= 2
    assert len(copy.data.polygons) == len(mesh.triangles)
    assert len(copy.data.materials) == count + 1  # the last one: faces in no segment
    ids = np.empty(len(copy.data.polygons), dtype=np.int32)
    copy.data.attributes[mps_operator.SEGMENT_ATTRIBUTE].data.foreach_get("value", ids)
    np.testing.assert_array_equal(ids, np.asarray(result.face_segment))
    material_index = np.empty(len(copy.data.polygons), dtype=np.int32)
    copy.data.polygons.foreach_get("material_index", material_index)
    np.testing.assert_array_equal(material_index, np.where(ids >= 0, ids, count))
    colours = {tuple(np.round(m.diffuse_color[:3], 4)) for m in copy.data.materials[:count]}
    assert len(colours) == count  # distinct colours
    assert f"{mps_operator.SEGMENT_ATTRIBUTE}_color" in copy.data.attributes
    assert copy.hide_render


def test_show_features_without_ridges_or_segments_adds_no_curves(cow):
    from planar_sections import mps_operator

    bpy.ops.planar_sections.generate_minimal_sections(show_features=True)
    types = {o[mps_operator.FEATURE_KEY]["type"]
             for o in bpy.data.collections["Features: cow"].objects}
    assert not types & {"ridge_curves", "valley_curves", "segments"}


def test_plane_space_image_after_a_run(cow):
    from planar_sections import mps_operator

    assert mps_operator.plane_space_image_name(cow) not in bpy.data.images
    bpy.ops.planar_sections.generate_minimal_sections()
    image = bpy.data.images[mps_operator.plane_space_image_name(cow)]
    assert mps_operator.last_run["plane_space_image"] == image.name
    assert tuple(image.size) == (180, 91)
    pixels = np.empty(180 * 91 * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    grey = pixels.reshape(91, 180, 4)[..., 0]
    assert grey.max() == pytest.approx(1.0) and np.count_nonzero(grey) > 100
    weights = np.asarray(mps_operator.last_run["weight_map"])
    np.testing.assert_allclose(grey, weights / weights.max(), atol=1.0 / 255 + 1e-6)
    # A second run replaces it (no 'Plane Space: cow.001').
    bpy.ops.planar_sections.generate_minimal_sections(mode='COUNT', count=2)
    assert [i.name for i in bpy.data.images if i.name.startswith("Plane Space")] == [image.name]


def test_panel_shows_the_plane_space_image(cow):
    from planar_sections import mps_operator

    panel = bpy.types.PLANAR_SECTIONS_PT_minimal_sections
    bpy.ops.planar_sections.generate_minimal_sections()
    image = mps_operator.panel_plane_space_image(bpy.context)
    assert image.name == mps_operator.plane_space_image_name(cow)
    layout = helpers.draw_ui(panel)
    assert any(text.startswith("Plane space") for text in layout.labels)
    image = bpy.data.images[mps_operator.plane_space_image_name(cow)]
    if image.preview.icon_id:  # previews are made where there is a GPU context
        assert layout.icons == [(image.preview.icon_id, 8.0)]


def test_cli_sets_every_feature_weight_and_switch(tmp_out):
    import json

    from planar_sections import cli_mps, mps_operator

    assert cli_mps.FEATURE_TYPES == mps_operator.FEATURE_TYPES
    out = tmp_out / "cow"
    result = helpers.run([helpers.CLI, "generate", helpers.mesh_path("cow.off"), "--out", str(out),
                          "--weight", "symmetry_plane=2.5", "--weight", "global-pca=0.5",
                          "--weight", "ridge=0.25", "--ridges", "--no-symmetry-axes",
                          "--no-symmetry-voting"])
    assert result.returncode == 0, result.stderr
    with open(out / "report.json", encoding="utf-8") as handle:
        report = json.load(handle)
    weights = report["parameters"]["weights"]
    assert weights["symmetry_plane"] == 2.5 and weights["global_pca"] == 0.5
    assert weights["ridge"] == 0.25 and weights["global_axis"] == 1.0
    assert set(weights) == set(mps_operator.FEATURE_TYPES)
    features = report["mps"]["features"]
    assert all(f["weight"] == 2.5 for f in features if f["type"] == "symmetry_plane")
    assert all(f["weight"] == 0.5 for f in features if f["type"] == "global_pca")
    assert not [f for f in features if f["type"] == "symmetry_axis"]
    assert report["parameters"]["symmetry_axes"] is False
    assert report["parameters"]["symmetry_voting"] is False
    assert all(s["source"] != "voting" for s in report["mps"]["symmetries"])
    for bad in ("nope=1", "ridge", "ridge=-1", "ridge=x"):
        failed = helpers.run([helpers.CLI, "generate", helpers.mesh_path("cow.off"),
                              "--out", str(out), "--weight", bad])
        assert failed.returncode == 2 and "--weight" in failed.stderr, (bad, failed.stderr)
