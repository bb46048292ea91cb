# SPDX-License-Identifier: GPL-3.0-or-later
"""Generate Minimal Sections (issue 3): the operator, its redo settings, undo, and
``bin/planar-sections generate --style mps``."""

import json
import os

import bpy
import numpy as np
import pytest

import helpers


def mps_sections():
    return [o for o in helpers.sections_in_scene() if "ps_mps" in o]


def test_operator_creates_explained_sections(cow):
    assert bpy.ops.planar_sections.generate_minimal_sections(thickness=0.01) == {'FINISHED'}
    sections = mps_sections()
    assert 2 <= len(sections) <= 10
    assert {s.users_collection[0].name for s in sections} == {"Sections: cow"}
    for obj in sections:
        assert obj.planar_section.source == cow
        assert obj["ps_mps"]["bin_weight"] >= 1.0
        assert obj["ps_mps"]["covered"]
        helpers.assert_closed_solid(obj, 0.01)
        fresh = helpers.fresh_section(cow, obj.matrix_world, 0.01)
        assert obj.planar_section.area == pytest.approx(fresh.area, rel=1e-6)
    assert len(cow.data.polygons) == 5804  # the source is untouched
    assert set(bpy.context.selected_objects) == set(sections)


def test_plane_count_and_world_transform(cow):
    cow.scale = (2.0, 2.0, 2.0)
    cow.location = (5.0, 0.0, 1.0)
    bpy.context.view_layer.update()
    bpy.ops.planar_sections.generate_minimal_sections(mode='COUNT', count=4, thickness=0.02)
    sections = mps_sections()
    assert len(sections) == 4
    vertices, _ = helpers.world_vertices(cow)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    for obj in sections:
        origin = np.array(obj.matrix_world)[:3, 3]
        assert np.all(origin >= low - 1e-6) and np.all(origin <= high + 1e-6)


def test_redo_with_another_setting_replaces_the_run_and_undo_restores(cow):
    helpers.undo_push("before")
    bpy.ops.planar_sections.generate_minimal_sections('EXEC_DEFAULT', True, mode='COUNT', count=2)
    assert len(mps_sections()) == 2
    # What the redo panel does: undo the last run, run again with the changed setting.
    helpers.undo()
    assert mps_sections() == []
    bpy.ops.planar_sections.generate_minimal_sections('EXEC_DEFAULT', True, mode='COUNT', count=3)
    assert len(mps_sections()) == 3
    helpers.undo()
    assert helpers.sections_in_scene() == []
    assert [o.name for o in bpy.context.scene.objects] == ["cow"]


def test_impossible_threshold_is_reported(cow):
    with pytest.raises(RuntimeError, match="reaches the threshold 100"):
        bpy.ops.planar_sections.generate_minimal_sections(threshold=100.0)
    assert helpers.sections_in_scene() == []


def test_weights_and_switches_reach_the_core(cow):
    from planar_sections import mps_operator

    bpy.ops.planar_sections.generate_minimal_sections(
        global_axes=False, symmetry_planes=False, weight_global_pca=3.0, threshold=1.0)
    facts = mps_operator.last_run["mps"]
    types = {f["type"] for f in facts["features"]}
    assert "global_axis" not in types and "symmetry_plane" not in types
    assert all(f["weight"] == 3.0 for f in facts["features"] if f["type"] == "global_pca")


def test_ridges_switch(cow):
    from planar_sections import mps_operator

    bpy.ops.planar_sections.generate_minimal_sections(ridges=True, weight_ridge=0.5)
    facts = mps_operator.last_run["mps"]
    assert facts["num_ridges"] >= 10
    ridge = [f for f in facts["features"] if f["type"] == "ridge"]
    assert len(ridge) >= facts["num_ridges"]
    assert all(f["form"] == "spindle" for f in ridge)


def test_segments_switch(cow):
    from planar_sections import mps_operator

    bpy.ops.planar_sections.generate_minimal_sections(segments=True, weight_segment_pca=1.5)
    facts = mps_operator.last_run["mps"]
    assert facts["num_segments"] >= 2, facts["segmentation_error"]
    segment = [f for f in facts["features"] if f["type"] == "segment_pca"]
    assert segment and all(f["weight"] == 1.5 for f in segment)
    # Cover Segments: even above every bin's weight, planes for the uncut segments.
    bpy.ops.planar_sections.generate_minimal_sections(segments=True, cover_segments=True,
                                                      threshold=100.0)
    planes = mps_operator.last_run["mps"]["planes"]
    assert planes and all(p["segment"] >= 0 for p in planes)


def test_symmetry_voting_switch(scene):
    """A square prism turned 20° about Z: its four vertical mirror planes come only from
    point-pair voting (Symmetry Voting, on by default); the settings show the switch."""
    import math

    from planar_sections import mesh_transfer, mps_operator

    a = math.radians(20.0)
    turn = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
    v = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-1, 1)], float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = np.array([t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))], np.int32)
    data = mesh_transfer.mesh_from_arrays("prism", np.ascontiguousarray(v @ turn.T), tris)
    prism = bpy.data.objects.new("prism", data)
    bpy.context.scene.collection.objects.link(prism)
    helpers.make_active(prism)
    bpy.ops.planar_sections.generate_minimal_sections()
    sources = [s["source"] for s in mps_operator.last_run["mps"]["symmetries"]]
    assert sources.count("voting") == 4 and len(sources) == 5
    bpy.ops.planar_sections.generate_minimal_sections(symmetry_voting=False)
    assert [s["source"] for s in mps_operator.last_run["mps"]["symmetries"]] == ["PCA e1"]
    layout = helpers.RecordingLayout()
    mps_operator.draw_settings(layout, bpy.context.window_manager.operator_properties_last(
        "planar_sections.generate_minimal_sections"))
    assert "symmetry_voting" in layout.props


def test_show_features_adds_helper_objects(cow):
    from planar_sections import mps_operator

    helpers.undo_push("before")
    bpy.ops.planar_sections.generate_minimal_sections('EXEC_DEFAULT', True, show_features=True)
    collection = bpy.data.collections["Features: cow"]
    facts = mps_operator.last_run["mps"]
    assert len(collection.objects) == len(facts["features"])
    kinds = {o[mps_operator.FEATURE_KEY]["form"]: o for o in collection.objects}
    assert len(kinds["spindle"].data.edges) == 1 and len(kinds["spindle"].data.polygons) == 0
    assert len(kinds["capsule"].data.polygons) == 1
    assert all(o.hide_render and o.display_type == 'WIRE' for o in collection.objects)
    # The symmetry plane's square lies in the cow's symmetry plane (world coordinates).
    plane = next(o for o in collection.objects if o[mps_operator.FEATURE_KEY]["type"] == "symmetry_plane")
    corners = np.array([v.co for v in plane.data.vertices])
    normal = np.cross(corners[1] - corners[0], corners[2] - corners[0])
    normal /= np.linalg.norm(normal)
    symmetry = facts["symmetries"][0]
    assert abs(abs(np.dot(normal, symmetry["normal"])) - 1.0) < 1e-6
    # Running again replaces them; undo removes them.
    bpy.ops.planar_sections.generate_minimal_sections('EXEC_DEFAULT', True, show_features=True)
    assert len(bpy.data.collections["Features: cow"].objects) == len(facts["features"])
    helpers.undo()
    helpers.undo()
    assert "Features: cow" not in bpy.data.collections


def cli(*args):
    return helpers.run([helpers.CLI, *map(str, args)])


def test_cli_generate_mps_writes_blend_report_and_picture(tmp_out):
    out = tmp_out / "cow"
    result = cli("generate", helpers.mesh_path("cow.off"), "--style", "mps", "--out", out)
    assert result.returncode == 0, result.stderr
    assert "minimal sections of 'cow'" in result.stdout
    with open(os.path.join(out, "report.json"), encoding="utf-8") as handle:
        report = json.load(handle)
    assert report["command"] == "generate"
    assert report["parameters"]["style"] == "mps"
    mps = report["mps"]
    assert report["num_sections"] == len(mps["planes"]) >= 2
    for plane, section in zip(mps["planes"], report["sections"]):
        assert plane["bin_weight"] >= 1.0
        total = sum(mps["features"][c["feature"]]["weight"] * c["coverage"] for c in plane["covered"])
        assert total == pytest.approx(plane["bin_weight"], abs=1e-4)
        np.testing.assert_allclose(plane["normal"], section["plane"]["normal"], atol=1e-9)
    assert mps["feature_counts"]["global_axis"] == 3
    for key in ("features", "select", "refine", "total"):
        assert report["timings_s"][key] >= 0.0
    assert os.path.getsize(out / "sections.blend") > 0
    image = bpy.data.images.load(str(out / "plane_space.png"))
    assert tuple(image.size) == (180, 91)
    bpy.data.images.remove(image)


def test_cli_generate_preview_render(tmp_out):
    out = tmp_out / "elephant"
    result = cli("generate", helpers.ROOT + "/data/models/elephant.off", "--preview", "--out", out)
    assert result.returncode == 0, result.stderr
    image = bpy.data.images.load(str(out / "preview.png"))
    assert tuple(image.size) == (480, 360)
    pixels = np.array(image.pixels[:]).reshape(-1, 4)[:, :3]
    bpy.data.images.remove(image)
    assert pixels.std() > 0.02  # the sections are visible against the background
    with open(os.path.join(out, "report.json"), encoding="utf-8") as handle:
        assert json.load(handle)["outputs"]["preview"].endswith("preview.png")


def test_cli_generate_plane_count_and_errors(tmp_out):
    out = tmp_out / "camel"
    result = cli("generate", helpers.mesh_path("camel.off"), "--planes", 3, "--out", out)
    assert result.returncode == 0, result.stderr
    with open(os.path.join(out, "report.json"), encoding="utf-8") as handle:
        assert json.load(handle)["num_sections"] == 3
    assert not os.path.exists(out / "preview.png")  # only with --preview
    bad = cli("generate", helpers.mesh_path("camel.off"), "--threshold", 1, "--planes", 2,
              "--out", out)
    assert bad.returncode == 2 and "not allowed" in bad.stderr
    bad = cli("generate", helpers.mesh_path("camel.off"), "--count", 3, "--out", out)
    assert bad.returncode == 2 and "--style mps" in bad.stderr
    missing = cli("generate", "nope.off", "--out", out)
    assert missing.returncode == 1 and "not found" in missing.stderr


def test_panel_shows_the_operator_and_the_explanation(cow):
    panel = bpy.types.PLANAR_SECTIONS_PT_minimal_sections
    layout = helpers.draw_ui(panel)
    assert layout.operators == ["planar_sections.generate_minimal_sections"]
    assert layout.labels == []
    bpy.ops.planar_sections.generate_minimal_sections()
    layout = helpers.draw_ui(panel)  # the first section is active
    assert layout.labels[0].startswith("Plane 1: bin weight")
    assert len(layout.labels) >= 2


def _planes(facts):
    return [(np.array(p["normalized"]["normal"]), p["normalized"]["d"]) for p in facts["planes"]]


@pytest.mark.parametrize("model", ["cow", "camel"])
def test_planes_persist_under_20_percent_decimation(scene, model):
    """Figure 4.10: at least 80% of the planes have a counterpart within plane distance 0.1
    (Eq. 4.1) after Blender's Decimate (collapse, ratio 0.8) — the slicer sees the evaluated
    mesh, modifiers applied."""
    from planar_sections import mps_operator, native_module

    obj = helpers.load_mesh_object(model)
    helpers.make_active(obj)
    bpy.ops.planar_sections.generate_minimal_sections()
    original = _planes(mps_operator.last_run["mps"])
    faces = len(obj.data.polygons)
    modifier = obj.modifiers.new("Decimate", 'DECIMATE')
    modifier.ratio = 0.8
    bpy.context.view_layer.update()
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    assert len(evaluated.data.polygons) < 0.85 * faces
    helpers.make_active(obj)
    bpy.ops.planar_sections.generate_minimal_sections()
    decimated = _planes(mps_operator.last_run["mps"])
    core = native_module.core
    kept = sum(1 for n, d in original
               if min(core.plane_distance(n, d, m, e) for m, e in decimated) < 0.1)
    assert kept >= 0.8 * len(original), (kept, len(original))
