# SPDX-License-Identifier: GPL-3.0-or-later
"""Build Poly-postor (issue 6, thesis 7.6): textures, the impostor, its silhouettes rendered by
Cycles from 8 views against the model's, the crowd, undo, errors and the CLI."""

import json
import os

import bpy
import numpy as np
import pytest

import helpers

ELEPHANT = os.path.join(helpers.ROOT, "data", "models", "elephant.off")
Y_UP = np.array(((1, 0, 0), (0, 0, -1), (0, 1, 0)), dtype=np.float64)


def load_elephant():
    """The default model as `--up Y` loads it (cli._load_mesh_file): Y-up turned to Z-up."""
    from planar_sections import mesh_transfer

    mesh = helpers.core().read_mesh(ELEPHANT)
    vertices = np.asarray(mesh.vertices) @ Y_UP.T
    obj = bpy.data.objects.new("elephant", mesh_transfer.mesh_from_arrays(
        "elephant", vertices, mesh.triangles))
    bpy.context.scene.collection.objects.link(obj)
    helpers.make_active(obj)
    return obj


@pytest.fixture(scope="module")
def built(addon, tmp_path_factory):
    """One poly-postor of the elephant (grown to the IoU tolerance) with a crowd of 12, shared by
    the read-only tests below (the build renders 2 textures per plane)."""
    from planar_sections import polypostor_operator

    bpy.ops.wm.read_factory_settings(use_empty=True)
    source = load_elephant()
    textures = str(tmp_path_factory.mktemp("polypostor_textures"))
    result = bpy.ops.planar_sections.build_polypostor(
        resolution=96, samples=4, crowd=12, seed=3, texture_dir=textures)
    assert result == {'FINISHED'}
    return source, dict(polypostor_operator.last_run)


def test_each_plane_has_a_front_and_a_back_texture_of_the_resolution(built):
    source, run = built
    impostor = bpy.data.objects[run["impostor"]]
    assert len(run["planes"]) >= 3
    assert len(impostor.data.polygons) == len(run["planes"])
    assert len(impostor.data.materials) == len(run["planes"])
    for index, plane in enumerate(run["planes"]):
        for side in ("front", "back"):
            path = plane["textures"][side]
            assert os.path.isfile(path)
        material = impostor.data.materials[index]
        images = [n.image for n in material.node_tree.nodes if n.type == 'TEX_IMAGE']
        assert len(images) == 2
        for image in images:
            assert tuple(image.size) == (96, 96)
            assert image.packed_file is not None
        assert impostor.data.polygons[index].material_index == index
    assert {uv.name for uv in impostor.data.uv_layers} == {"UVMap", "UVBack"}
    assert run["triangles"]["impostor"] == 2 * len(run["planes"])
    assert run["triangles"]["model"] == len(helpers.mesh_triangles(source))


def test_textures_show_the_model_from_both_sides(built):
    """The front texture and the mirrored back texture have the same alpha (the same
    silhouette seen from either side), which is the core's mask of the plane."""
    from planar_sections import polypostor

    _, run = built
    for plane in run["planes"][:3]:
        front = polypostor._read_rgba(plane["textures"]["front"])[..., 3] > 0.5
        back = polypostor._read_rgba(plane["textures"]["back"])[..., 3] > 0.5
        assert front.sum() > 0.05 * front.size
        assert helpers.core().mask_iou(front, back[:, ::-1]) > 0.97


def test_rendered_silhouettes_match_from_8_views(built):
    """Cycles renders (alpha, 96 px, 2 samples) of the model and of the poly-postor from the 8
    views of the report agree with the reported IoU, which is at least 0.8 for the elephant."""
    from planar_sections import polypostor

    source, run = built
    impostor = bpy.data.objects[run["impostor"]]
    core = helpers.core()
    frames = run["view_frames"]
    assert len(frames) == 8 and len(run["iou"]) == 8
    views = np.array(run["views"])
    azimuths = np.degrees(np.arctan2(views[:, 1], views[:, 0])) % 360.0
    np.testing.assert_allclose(azimuths, np.arange(8) * 45.0, atol=1e-6)
    assert np.all(np.degrees(np.arcsin(views[:, 2])) > 5.0)  # slight elevation
    rendered = []  # render_alpha shows only the given objects (not the crowd)
    for frame in frames:
        small = core.MaskFrame(frame.origin, frame.x_axis, frame.y_axis,
                               frame.pixel_size * frame.width / 96, 96, 96)
        model = polypostor.render_alpha(bpy.context.scene, [source], small, samples=2)
        impostor_alpha = polypostor.render_alpha(bpy.context.scene, [impostor], small, samples=2)
        rendered.append(core.mask_iou(model, impostor_alpha))
    print("rendered IoU per view", np.round(rendered, 3), "reported", np.round(run["iou"], 3))
    np.testing.assert_allclose(rendered, run["iou"], atol=0.05)
    assert np.mean(rendered) >= 0.8
    assert run["mean_iou"] >= 0.8
    assert min(rendered) >= 0.7


def test_crowd_has_k_instances_with_random_yaw(built):
    from planar_sections import polypostor

    _, run = built
    crowd = bpy.data.objects[run["crowd"]]
    assert crowd.users_collection[0].name == "Crowd: elephant"
    assert len(crowd.data.vertices) == 12
    depsgraph = bpy.context.evaluated_depsgraph_get()
    # Instance structs live only while iterating: read their names there.
    # (Geometry-nodes instances are the impostor's geometry, each under the crowd object.)
    instanced = [len(i.object.data.polygons) for i in depsgraph.object_instances
                 if i.is_instance and i.parent and i.parent.original == crowd]
    assert instanced == [len(run["planes"])] * 12
    yaw = np.empty(12, dtype=np.float32)
    crowd.data.attributes[polypostor.YAW_ATTRIBUTE].data.foreach_get("value", yaw)
    assert np.ptp(yaw) > 1.0  # random, not all the same
    assert bpy.context.scene.camera is not None  # ready to render
    assert run["triangles"]["crowd_impostors"] == 12 * run["triangles"]["impostor"]


def test_undo_restores_the_scene(scene):
    source_name = load_elephant().name
    helpers.undo_push("before")
    names = {o.name for o in bpy.data.objects}
    assert bpy.ops.planar_sections.build_polypostor(
        'EXEC_DEFAULT', True, mode='THRESHOLD', resolution=16, samples=1, crowd=4) == {'FINISHED'}
    assert len(bpy.data.objects) > len(names)
    helpers.undo()
    assert {o.name for o in bpy.data.objects} == names
    assert not [i for i in bpy.data.images if i.name.startswith("elephant_plane")]
    assert source_name in bpy.data.objects  # Python references do not survive undo


def test_selected_sections_give_the_planes(scene):
    source = load_elephant()
    bpy.ops.planar_sections.regular_sections(style='XYZ', count=1, thickness=0.01)
    sections = helpers.sections_in_scene()
    assert len(sections) == 3
    from planar_sections import polypostor_operator

    assert bpy.ops.planar_sections.build_polypostor(resolution=16, samples=1) == {'FINISHED'}
    run = polypostor_operator.last_run
    assert sorted(run["sections"]) == sorted(o.name for o in sections)
    normals = {o.name: np.array(o.matrix_world)[:3, 2] for o in sections}
    for plane, name in zip(run["planes"], run["sections"]):
        np.testing.assert_allclose(plane["normal"], normals[name], atol=1e-9)
    assert source.name == run["source"]


def test_errors_for_non_mesh_and_empty_objects(scene):
    empty = bpy.data.objects.new("Empty", None)
    scene.collection.objects.link(empty)
    helpers.make_active(empty)
    with pytest.raises(RuntimeError, match="not a mesh"):
        bpy.ops.planar_sections.build_polypostor(resolution=16, samples=1)
    mesh_obj = bpy.data.objects.new("Nothing", bpy.data.meshes.new("Nothing"))
    scene.collection.objects.link(mesh_obj)
    helpers.make_active(mesh_obj)
    with pytest.raises(RuntimeError, match="no faces"):
        bpy.ops.planar_sections.build_polypostor(resolution=16, samples=1)
    load_elephant()
    with pytest.raises(RuntimeError, match="Select one or more sections"):
        bpy.ops.planar_sections.build_polypostor(planes_from='SELECTED', resolution=16, samples=1)
    assert not [o for o in bpy.data.objects if "Poly-postor" in o.name]


def test_cli_writes_blend_textures_report_and_preview(tmp_out):
    out = tmp_out / "pp"
    result = helpers.run([helpers.CLI, "polypostor", ELEPHANT, "--up", "Y", "--out", str(out),
                          "--crowd", "9", "--resolution", "32", "--samples", "2", "--planes", "3"])
    assert result.returncode == 0, result.stderr
    assert "poly-postor of 'elephant' with 3 planes" in result.stdout
    with open(out / "report.json", encoding="utf-8") as handle:
        report = json.load(handle)
    assert report["command"] == "polypostor"
    facts = report["polypostor"]
    assert facts["num_planes"] == 3 and facts["crowd_count"] == 9
    assert len(facts["texture_files"]) == 6
    for path in facts["texture_files"]:
        assert os.path.dirname(path) == str(out / "textures") and os.path.isfile(path)
    assert len(facts["silhouette"]["iou"]) == 8
    assert facts["silhouette"]["mean_iou"] == pytest.approx(np.mean(facts["silhouette"]["iou"]))
    assert facts["triangles"]["impostor"] == 6
    assert facts["triangles"]["model"] > 1000
    for key in ("load", "planes", "textures", "preview", "save", "total"):
        assert report["timings_s"][key] >= 0.0
    assert os.path.isfile(out / "preview.png") and os.path.isfile(out / "polypostor.blend")
    with bpy.data.libraries.load(str(out / "polypostor.blend")) as (data_from, _):
        assert "elephant Poly-postor" in data_from.objects
        assert "elephant Crowd" in data_from.objects
    bad = helpers.run([helpers.CLI, "polypostor", ELEPHANT, "--out", str(out), "--tolerance", "2"])
    assert bad.returncode == 2 and "--tolerance" in bad.stderr
    bad = helpers.run([helpers.CLI, "polypostor", ELEPHANT + ".txt", "--out", str(out)])
    assert bad.returncode == 2 and "unsupported model format" in bad.stderr
