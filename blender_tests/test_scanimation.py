# SPDX-License-Identifier: GPL-3.0-or-later
"""Scanimations (issue 6, thesis 7.4): the n·m interleaved sections, the viewing apparatus, the
object-index render through the grille, undo, errors and the command line."""

import json
import math
import os

import bmesh
import bpy
import numpy as np
import pytest

import helpers

N, M = 4, 3


def _ball(scene, name="Ball", radius=1.0):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bmesh.ops.create_uvsphere(bm, u_segments=48, v_segments=24, radius=radius)
    bm.to_mesh(mesh)
    bm.free()
    obj = bpy.data.objects.new(name, mesh)
    scene.collection.objects.link(obj)
    helpers.make_active(obj)
    return obj


@pytest.fixture
def rolling_ball(scene):
    """A unit ball moving along +X from x = 0 (frame 1) to x = 1.5 (frame 7), linearly."""
    ball = _ball(scene)
    for frame, x in ((1, 0.0), (7, 1.5)):
        ball.location = (x, 0.0, 0.0)
        ball.keyframe_insert("location", frame=frame)
    for curve in ball.animation_data.action.fcurves:
        for key in curve.keyframe_points:
            key.interpolation = 'LINEAR'
    scene.frame_start, scene.frame_end = 1, 7
    scene.frame_set(1)
    return ball


def _build(**options):
    from planar_sections import scanimation_operator

    settings = dict(source='ANIMATION', frame_start=1, frame_end=7, frames=N, slices=M,
                    resolution=96)
    settings.update(options)
    result = bpy.ops.planar_sections.scanimation('EXEC_DEFAULT', True, **settings)
    assert result == {'FINISHED'}
    return scanimation_operator.last_run["result"]


def _sampled_frames():
    from planar_sections import scanimation

    return scanimation.frame_numbers(1, 7, N)


def test_frames_are_spread_over_the_range():
    from planar_sections import scanimation

    assert scanimation.frame_numbers(1, 7, 4) == [1, 3, 5, 7]
    assert scanimation.frame_numbers(10, 12) == [10, 11, 12]
    with pytest.raises(ValueError, match="do not fit"):
        scanimation.frame_numbers(1, 3, 5)
    with pytest.raises(ValueError, match="empty"):
        scanimation.frame_numbers(5, 1)


def test_linear_sections_count_positions_and_thickness(rolling_ball):
    # the union of the frames' extents along X, measured here from the evaluated ball
    scene = bpy.context.scene
    lows, highs = [], []
    for frame in _sampled_frames():
        scene.frame_set(frame)
        vertices, _ = helpers.world_vertices(rolling_ball)
        lows.append(vertices[:, 0].min())
        highs.append(vertices[:, 0].max())
    lo, hi = min(lows), max(highs)
    scene.frame_set(1)
    result = _build(arrangement='LINEAR', axis='X')
    sections = result["sections"]
    assert len(sections) == N * M
    slab = (hi - lo) / (N * M)
    centers = [1.5 * (f - 1) / 6.0 for f in _sampled_frames()]
    for obj in sections:
        info = obj["ps_scanimation"]
        k, i, j = info["index"], info["frame"], info["slice"]
        assert k == N * j + i and obj.pass_index == k + 1
        assert info["position"] == pytest.approx((N * j + i) / (N * M), abs=1e-12)
        matrix = np.array(obj.matrix_world)
        assert np.allclose(matrix[:3, 2], (1.0, 0.0, 0.0), atol=1e-6)       # normal along X
        assert matrix[0, 3] == pytest.approx(lo + (k + 0.5) * slab, abs=1e-5)  # slab middle
        assert obj.planar_section.thickness == pytest.approx(slab, rel=1e-6)  # 1/(nm)
        z = np.array([v.co.z for v in obj.data.vertices])
        if len(z):
            assert z.max() - z.min() == pytest.approx(slab, rel=1e-5)
        # cut from animation frame i's surface: a disc of the ball centred at centers[i]
        h = matrix[0, 3] - centers[i]
        expected = math.pi * max(0.0, 1.0 - h * h)
        assert obj.planar_section.area == pytest.approx(expected, abs=0.03 * math.pi)
    # the scene plays the animation over frames 1..n and looks through a grille
    assert result["scene"].frame_start == 1 and result["scene"].frame_end == N
    assert result["scene"].camera.data.type == 'ORTHO'
    assert bpy.context.window.scene == result["scene"]
    # the grille: one slit per slice of a frame, a sheet of the sections' material
    grille = result["grille"]
    assert grille.planar_section.is_section and grille.planar_section.num_holes == M
    assert grille.planar_section.thickness == pytest.approx(slab, rel=1e-6)


def test_radial_angles_are_360_nj_plus_i_over_nm(rolling_ball):
    result = _build(arrangement='RADIAL', axis='Z')
    scene = result["scene"]
    scene.frame_set(1)  # turntable at rest
    layout = result["layout"]
    assert len(result["sections"]) == N * M
    for obj in result["sections"]:
        info = obj["ps_scanimation"]
        k = info["index"]
        x_axis = np.array(obj.matrix_world)[:3, 0]
        angle = math.degrees(math.atan2(x_axis[1], x_axis[0])) % 360.0
        difference = (angle - 360.0 * k / (N * M) + 180.0) % 360.0 - 180.0
        assert abs(difference) < 1e-3, (k, angle)
        assert abs(np.array(obj.matrix_world)[2, 2]) < 1e-6  # the plane contains the Z axis
        for record in obj["ps_contours"]:  # half-planes beyond the hub
            points = np.asarray(record["points"]).reshape(-1, 2)
            assert points[:, 0].min() >= layout.hub_radius - 1e-5
    assert not any(o.planar_section.live for o in result["sections"])  # turned, not re-sliced
    # the turntable turns one step back per scene frame
    turntable = result["turntable"]
    scene.frame_set(3)
    assert turntable.matrix_world.to_euler().z == pytest.approx(-2 * 2 * math.pi / (N * M), abs=1e-5)


@pytest.mark.parametrize("arrangement, axis", [('LINEAR', 'X'), ('RADIAL', 'Z')])
def test_through_the_viewer_only_one_animation_frame_is_visible(rolling_ball, tmp_out,
                                                                arrangement, axis):
    """Render the object-index pass at each phase: every section seen through the slits
    belongs to that phase's animation frame, and most of its slices are seen."""
    from planar_sections import scanimation

    result = _build(arrangement=arrangement, axis=axis)
    scene = result["scene"]
    for phase in range(N):
        index = scanimation.render_index_pass(scene, phase + 1, str(tmp_out / f"index_{phase}"))
        seen = {int(v) - 1 for v in np.unique(index) if 0 < v <= N * M}
        assert seen, f"phase {phase}: no section visible through the slits"
        frames = {k % N for k in seen}
        assert frames == {phase}, f"phase {phase}: sections of frames {sorted(frames)} visible"
        slices = {k // N for k in seen}
        nonempty = {o["ps_scanimation"]["slice"] for o in result["sections"]
                    if o["ps_scanimation"]["frame"] == phase and o.planar_section.area > 0}
        assert slices == nonempty, (phase, slices, nonempty)


def test_shape_key_animation_is_sampled_per_frame(scene):
    """The evaluated mesh: a ball whose shape key grows it 1.5× between frames 1 and 5."""
    ball = _ball(scene)
    ball.shape_key_add(name="Basis")
    big = ball.shape_key_add(name="Big")
    for point in big.data:
        point.co = point.co * 1.5
    for frame, value in ((1, 0.0), (5, 1.0)):
        big.value = value
        big.keyframe_insert("value", frame=frame)
    result = _build(frame_start=1, frame_end=5, frames=2, slices=1, axis='Z')
    small_area, big_area = (o.planar_section.area for o in result["sections"])
    # planes at 1/4 and 3/4 of [-1.5, 1.5]: heights ∓0.75 of radii 1 and 1.5
    assert small_area == pytest.approx(math.pi * (1 - 0.75 ** 2), rel=0.03)
    assert big_area == pytest.approx(math.pi * (1.5 ** 2 - 0.75 ** 2), rel=0.03)


def test_selected_objects_are_the_frames_in_name_order(scene):
    balls = []
    for index, x in enumerate((0.0, 0.5, 1.0)):
        ball = _ball(scene, name=f"Pose {index}")
        ball.location = (x, 0.0, 0.0)
        balls.append(ball)
    for ball in balls:
        ball.select_set(True)
    result = _build(source='OBJECTS', slices=2)
    assert len(result["sections"]) == 6
    assert [o["ps_scanimation"]["source_frame"] for o in result["sections"][:3]] == \
        ["Pose 0", "Pose 1", "Pose 2"]


def test_undo_removes_the_scanimation_scene(rolling_ball):
    scenes_before = set(bpy.data.scenes.keys())
    helpers.undo_push("before scanimation")
    _build()
    assert len(bpy.data.scenes) == len(scenes_before) + 1
    helpers.undo()
    assert set(bpy.data.scenes.keys()) == scenes_before
    assert not any("ps_scanimation" in o for o in bpy.data.objects)


def test_bad_input_is_reported_not_raised(scene):
    from planar_sections import scanimation_operator

    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    helpers.make_active(camera)
    scenes = len(bpy.data.scenes)
    with pytest.raises(RuntimeError, match="'Camera' is a camera, not a mesh"):
        bpy.ops.planar_sections.scanimation(frame_start=1, frame_end=4, frames=2)
    empty = bpy.data.objects.new("Empty mesh", bpy.data.meshes.new("Empty mesh"))
    scene.collection.objects.link(empty)
    helpers.make_active(empty)
    with pytest.raises(RuntimeError, match="no faces"):
        bpy.ops.planar_sections.scanimation(frame_start=1, frame_end=4, frames=2)
    with pytest.raises(RuntimeError, match="at least two mesh objects"):
        bpy.ops.planar_sections.scanimation(source='OBJECTS')
    _ball(scene)
    with pytest.raises(RuntimeError, match="too thick"):
        bpy.ops.planar_sections.scanimation(frame_start=1, frame_end=4, frames=2,
                                            arrangement='RADIAL', axis='Z', radial_thickness=10.0)
    with pytest.raises(RuntimeError, match="do not fit"):
        bpy.ops.planar_sections.scanimation(frame_start=1, frame_end=2, frames=5)
    with pytest.raises(RuntimeError, match="more than 4096"):
        bpy.ops.planar_sections.scanimation(frame_start=1, frame_end=100, frames=100, slices=100)
    assert len(bpy.data.scenes) == scenes  # nothing half-built
    assert not scanimation_operator.last_run


def _write_off(path, vertices, triangles):
    with open(path, "w", encoding="ascii") as handle:
        handle.write(f"OFF\n{len(vertices)} {len(triangles)} 0\n")
        np.savetxt(handle, vertices)
        np.savetxt(handle, np.column_stack([np.full(len(triangles), 3), triangles]), fmt="%d")


def test_cli_from_mesh_files_renders_frames_and_exports_cut_sheets(tmp_out):
    core = helpers.core()
    elephant = core.read_mesh(os.path.join(helpers.ROOT, "data", "models", "elephant.off"))
    vertices, triangles = np.asarray(elephant.vertices), np.asarray(elephant.triangles)
    models = []
    for index in range(3):  # the elephant turning about its up axis (Y in the file)
        a = 0.4 * index
        turn = np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])
        models.append(str(tmp_out / f"pose_{index}.off"))
        _write_off(models[-1], vertices @ turn.T, triangles)
    out = tmp_out / "scan"
    result = helpers.run([helpers.CLI, "scanimation", *models, "--up", "Y", "--m", "5",
                          "--resolution", "64", "--samples", "2", "--out", str(out)])
    assert result.returncode == 0, result.stderr
    report = json.loads((out / "report.json").read_text())
    facts = report["scanimation"]
    assert facts["sections_total"] == 15 and report["num_sections"] == 15
    assert sorted(s["index"] for s in facts["sections"]) == list(range(15))
    assert len(report["outputs"]["frames"]) == 3
    for path in report["outputs"]["frames"] + [report["outputs"]["contact_sheet"]]:
        assert os.path.getsize(path) > 0
    sheet = bpy.data.images.load(report["outputs"]["contact_sheet"])
    frame = bpy.data.images.load(report["outputs"]["frames"][0])
    assert sheet.size[0] > 3 * frame.size[0] and sheet.size[1] > frame.size[1]  # side by side
    assert max(frame.size) == 64
    bpy.data.images.remove(frame)
    bpy.data.images.remove(sheet)
    # the sections are ordinary sections: they export to cut sheets
    sheets = helpers.run([helpers.CLI, "sheets", str(out / "scanimation.blend"),
                          "--mm-per-unit", "200", "--out", str(tmp_out / "sheets"),
                          "--format", "svg"])
    assert sheets.returncode == 0, sheets.stderr
    listing = json.loads((tmp_out / "sheets" / "sheets.json").read_text())
    names = [part["name"] for part in listing["parts"]]
    assert sum("Scan" in name for name in names) >= 10  # empty sections have nothing to cut
    assert any(name.endswith("Grille") for name in names)  # the viewer is cut too


@pytest.mark.parametrize("args, words", [
    (["ONE"], ["one mesh file is not an animation"]),
    (["BLEND"], ["--frames"]),
    (["ONE", "ONE", "--slit", "1.5"], ["--slit"]),
    (["ONE", "ONE", "--m", "0"], ["--m", "at least 1"]),
    (["ONE", "ONE", "--arrangement", "spiral"], ["--arrangement"]),
])
def test_cli_bad_arguments(tmp_out, args, words):
    model = helpers.mesh_path("cow.off")
    blend = str(tmp_out / "model.blend")
    args = [model if a == "ONE" else blend if a == "BLEND" else a for a in args]
    open(blend, "wb").close()
    result = helpers.run([helpers.CLI, "scanimation", *args, "--out", str(tmp_out / "out")])
    assert result.returncode == 2, result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("planar-sections: error: "), result.stderr
    for word in words:
        assert word in lines[0], lines[0]
    assert not (tmp_out / "out").exists()


def test_cli_animated_blend(tmp_out, rolling_ball):
    model = str(tmp_out / "ball.blend")
    bpy.ops.wm.save_as_mainfile(filepath=model, copy=True)
    out = tmp_out / "scan"
    result = helpers.run([helpers.CLI, "scanimation", model, "--frames", "1:7", "--n", "4",
                          "--m", "3", "--no-render", "--out", str(out)])
    assert result.returncode == 0, result.stderr
    report = json.loads((out / "report.json").read_text())
    assert report["parameters"]["source_frames"] == ["1", "3", "5", "7"]
    areas = {s["index"]: s["area"] for s in report["scanimation"]["sections"]}
    # the ball moved: frame 0 (x = 0) and frame 3 (x = 1.5) cut the same slab differently
    assert areas[0] != pytest.approx(areas[3], rel=0.05)
    assert "frames" not in report["outputs"]


def test_armature_deformation_is_sampled_per_frame(scene):
    """A column whose upper bone twists 1.2 rad about its length between frames 1 and 9: the
    upper sections of the last frame are the column's square turned by 1.2 rad."""
    mesh = bpy.data.meshes.new("Column")
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=1.0)
    vertical = [e for e in bm.edges if abs(e.verts[0].co.z - e.verts[1].co.z) > 0.5]
    bmesh.ops.subdivide_edges(bm, edges=vertical, cuts=7)  # vertex rings every 0.5 in z
    for vertex in bm.verts:
        vertex.co.z = (vertex.co.z + 0.5) * 4.0  # a 1 x 1 x 4 column standing on z = 0
    bm.to_mesh(mesh)
    bm.free()
    column = bpy.data.objects.new("Column", mesh)
    scene.collection.objects.link(column)
    rig_data = bpy.data.armatures.new("Rig")
    rig = bpy.data.objects.new("Rig", rig_data)
    scene.collection.objects.link(rig)
    helpers.make_active(rig)
    bpy.ops.object.mode_set(mode='EDIT')
    upper = rig_data.edit_bones.new("Upper")
    upper.head, upper.tail = (0.0, 0.0, 2.0), (0.0, 0.0, 4.0)
    bpy.ops.object.mode_set(mode='OBJECT')
    column.modifiers.new("Armature", 'ARMATURE').object = rig
    group = column.vertex_groups.new(name="Upper")
    group.add([v.index for v in mesh.vertices if v.co.z > 2.0], 1.0, 'REPLACE')
    bone = rig.pose.bones["Upper"]
    bone.rotation_mode = 'XYZ'
    for frame, angle in ((1, 0.0), (9, 1.2)):
        bone.rotation_euler = (0.0, angle, 0.0)  # the bone's Y is its length: a twist
        bone.keyframe_insert("rotation_euler", frame=frame)
    scene.frame_set(1)
    helpers.make_active(column)
    result = _build(frame_start=1, frame_end=9, frames=3, slices=2, axis='Z')
    by_index = {o["ps_scanimation"]["index"]: o for o in result["sections"]}

    def half_width(obj):
        points = np.vstack([np.asarray(r["points"]).reshape(-1, 2) for r in obj["ps_contours"]])
        return float(np.abs(points).max())

    # slice 1 of each frame is in the upper half (the planes at (3j+i+0.5)/6 of 0..4)
    assert half_width(by_index[3]) == pytest.approx(0.5, abs=1e-3)          # frame 1: untwisted
    turned = 0.5 * (math.cos(1.2) + math.sin(1.2))
    assert half_width(by_index[5]) == pytest.approx(turned, abs=1e-3)      # frame 9: turned
    assert by_index[5].planar_section.area == pytest.approx(1.0, rel=1e-3)


def test_a_still_object_gets_a_warning(scene):
    from planar_sections import scanimation

    core = helpers.core()
    ball = _ball(scene)  # no animation: every frame is the same surface
    surfaces = scanimation.animated_surfaces(scene, ball, [1, 2, 3])
    assert scanimation.all_alike(surfaces)
    moved = core.Mesh(np.asarray(surfaces[0].vertices) + 0.1, np.asarray(surfaces[0].triangles))
    assert not scanimation.all_alike([surfaces[0], moved])
    assert bpy.ops.planar_sections.scanimation(frame_start=1, frame_end=3, frames=3,
                                               slices=2) == {'FINISHED'}  # built, with a warning

