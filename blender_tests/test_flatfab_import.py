# SPDX-License-Identifier: GPL-3.0-or-later
"""FlatFab import: the parser (flatfab_format.py), File > Import > FlatFab and the resulting
section objects, checked against values this test computes on its own from the file text
(its own Bézier evaluation and shoelace area, its own axis conversion)."""

import glob
import os

import bpy
import numpy as np
import pytest
from mathutils import Vector

import helpers

FLATFAB = os.path.join(helpers.ROOT, "data", "flatfab")
MODELS = sorted(glob.glob(os.path.join(FLATFAB, "*.txt")))
INCH = 0.0254


def model_path(name):
    return os.path.join(FLATFAB, f"{name}.txt")


# --- an independent reading of the format (only what the checks need) ------------------------

def raw_planes(path):
    """[(P, T, B, [bezier control points per curve])] read directly from the text."""
    lines = [line.split() for line in open(path, encoding="utf-8").read().splitlines()]
    planes, i = [], 0
    while i < len(lines):
        tokens = lines[i]
        if tokens and tokens[0] == "P":
            vec = [np.array(list(map(float, lines[i + k][1:]))) for k in range(4)]
            planes.append([vec[0], vec[1], vec[3], []])
        elif tokens and tokens[0] == "BezierPoints":
            q = int(tokens[1])
            planes[-1][3].append(np.array([list(map(float, lines[i + 1 + k])) for k in range(q)]))
            i += q
        i += 1
    return planes


def bezier_polygon(control):
    """De Casteljau at t = j/15 of every cubic segment (closing point not repeated)."""
    points = []
    for s in range(0, len(control) - 1, 3):
        p = control[s:s + 4]
        for j in range(15):
            t = j / 15.0
            a = [p[k] * (1 - t) + p[k + 1] * t for k in range(3)]
            b = [a[k] * (1 - t) + a[k + 1] * t for k in range(2)]
            points.append(b[0] * (1 - t) + b[1] * t)
    return np.array(points)


def shoelace(points):
    x, y = points[:, 0], points[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def y_up_inches_to_blender(v, unit_scale=1.0):
    """FlatFab (Y up, inches) -> Blender (Z up): x stays, FlatFab -z is Blender y, y is z."""
    return np.array([v[0], -v[2], v[1]]) * INCH / unit_scale


def import_model(name, **kwargs):
    result = bpy.ops.planar_sections.import_flatfab(filepath=model_path(name), **kwargs)
    assert result == {'FINISHED'}
    collection = bpy.data.collections[f"FlatFab: {name}"]
    return sorted(collection.objects, key=lambda o: o["ps_flatfab_index"])


# --- the parser --------------------------------------------------------------------------------

def test_all_eighteen_examples_are_present():
    assert len(MODELS) == 18


@pytest.mark.parametrize("path", MODELS, ids=lambda p: os.path.basename(p))
def test_every_example_parses(path):
    from planar_sections import flatfab_format as ff

    model = ff.read(path)
    raw = raw_planes(path)
    header_count = int(open(path).read().split()[3])
    assert len(model.sketches) == len(raw) == header_count
    for sketch, (P, T, B, curves) in zip(model.sketches, raw):
        np.testing.assert_allclose(sketch.origin, P)
        assert len(sketch.curves) == len(curves)
        rings = sketch.rings()
        for ring, control in zip(rings, curves):
            assert ring.shape == ((len(control) - 1) // 3 * 15, 2)
            np.testing.assert_allclose(ring, bezier_polygon(control), atol=1e-12)
        # the normal is T x B, a unit vector perpendicular to both
        assert abs(np.linalg.norm(sketch.normal) - 1) < 1e-12
        assert abs(sketch.normal @ T) < 2e-3 and abs(sketch.normal @ B) < 2e-3


def write_variant(tmp_path, name, edit):
    lines = open(model_path(name), encoding="utf-8").read().splitlines()
    lineno = edit(lines)
    path = tmp_path / f"broken_{name}.txt"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return str(path), lineno


def second_p_line(lines):
    return [i for i, line in enumerate(lines) if line.startswith("P ")][1]


def _replace_p(lines):
    i = second_p_line(lines)
    lines[i] = "Q 0 3 0"
    return i + 1


def _bad_bezier_count(lines):
    i = [k for k, line in enumerate(lines) if line.startswith("BezierPoints")][0]
    q = int(lines[i].split()[1])
    lines[i] = f"BezierPoints {q - 1}"  # 3s: not a closed cubic curve
    return i + 1


def _bad_number(lines):
    i = second_p_line(lines) + 6     # a point inside the second plane's curves
    lines[i] = "0.25 abc"
    return i + 1


def _short_vector(lines):
    i = second_p_line(lines) + 1
    lines[i] = "T 0 -1"
    return i + 1


def _too_many_announced(lines):
    lines[1] = "PlaneSketch 22"
    return len(lines) + 1


def _trailing_garbage(lines):
    lines.append("P 1 2 3")
    return len(lines)


@pytest.mark.parametrize("edit, words", [
    (_replace_p, ["expected 'P x y z'", "Q 0 3 0"]),
    (_bad_bezier_count, ["3s + 1"]),
    (_bad_number, ["expected 'x y'", "abc"]),
    (_short_vector, ["expected 'T x y z'"]),
    (_too_many_announced, ["end of the file"]),
    (_trailing_garbage, ["unexpected 'P 1 2 3'"]),
])
def test_malformed_files_name_the_line(tmp_path, edit, words):
    from planar_sections import flatfab_format as ff

    path, lineno = write_variant(tmp_path, "spider2", edit)
    with pytest.raises(ff.FlatFabError) as info:
        ff.read(path)
    assert info.value.line == lineno
    assert str(info.value).startswith(f"line {lineno}: ")
    for word in words:
        assert word in str(info.value)


def test_malformed_file_is_reported_by_the_operator(scene, tmp_path):
    path, lineno = write_variant(tmp_path, "spider2", _replace_p)
    before = len(bpy.data.objects)
    with pytest.raises(RuntimeError) as info:
        bpy.ops.planar_sections.import_flatfab(filepath=path)
    assert f"line {lineno}: expected 'P x y z'" in str(info.value)
    assert len(bpy.data.objects) == before


def test_missing_and_binary_files_are_reported(scene, tmp_path):
    with pytest.raises(RuntimeError, match="Cannot read"):
        bpy.ops.planar_sections.import_flatfab(filepath=str(tmp_path / "nope.txt"))
    binary = tmp_path / "binary.txt"
    binary.write_bytes(b"\xff\xfe\x00\x01garbage")
    with pytest.raises(RuntimeError, match="not a text file"):
        bpy.ops.planar_sections.import_flatfab(filepath=str(binary))


# --- import into Blender -----------------------------------------------------------------------

@pytest.mark.parametrize("path", MODELS, ids=lambda p: os.path.basename(p))
def test_every_example_imports(scene, path):
    name = os.path.splitext(os.path.basename(path))[0]
    objects = import_model(name)
    raw = raw_planes(path)
    assert len(objects) == len(raw)
    for obj in objects:
        props = obj.planar_section
        assert props.is_section and props.source is None
        assert props.area > 0 and props.num_outer >= 1
        assert len(obj.data.polygons) > 0
        assert props.thickness == pytest.approx(INCH / 8)


@pytest.mark.parametrize("name", ["spider2", "man", "gearspider_holes", "octopus"])
def test_frames_and_areas_match_the_file(scene, name):
    objects = import_model(name)
    raw = raw_planes(model_path(name))
    assert len(objects) == len(raw)
    for obj, (P, T, B, curves) in zip(objects, raw):
        matrix = np.array(obj.matrix_world)
        np.testing.assert_allclose(matrix[:3, 3], y_up_inches_to_blender(P), atol=1e-7)  # float32
        np.testing.assert_allclose(matrix[:3, 0], y_up_inches_to_blender(T) / INCH, atol=2e-4)
        # B is made exactly perpendicular to T: it moves by about the file's T.B; and Blender
        # keeps the rotation as float32 Euler angles, which near gimbal lock (T along the
        # Blender Y axis, octopus 097) cost about 1e-4
        skew = abs(float(T @ B)) + 2e-4
        np.testing.assert_allclose(matrix[:3, 1], y_up_inches_to_blender(B) / INCH, atol=skew)
        # the first control point lands where FlatFab puts it: P + x T + y B
        x, y = curves[0][0]
        world = obj.matrix_world @ Vector((x * INCH, y * INCH, 0.0))
        np.testing.assert_allclose(world, y_up_inches_to_blender(P + x * T + y * B),
                                   atol=(abs(x) + abs(y)) * skew * INCH + 1e-6)
        # outline area: outer minus holes, inches^2 -> m^2
        areas = [abs(shoelace(bezier_polygon(c))) for c in curves]
        expected = (areas[0] - sum(areas[1:])) * INCH ** 2
        assert obj.planar_section.area == pytest.approx(expected, rel=1e-6)
    if name == "gearspider_holes":
        assert sum(o.planar_section.num_holes for o in objects) == \
            sum(len(c) - 1 for *_x, c in raw) == 42


def test_spider2_first_plane_by_hand(scene):
    """P = (0, 3, 0) in, T = (0, 0, 1), N = (0, 1, 0): 3 inches up, normal along Blender Z."""
    obj = import_model("spider2")[0]
    matrix = np.array(obj.matrix_world)
    np.testing.assert_allclose(matrix[:3, 3], (0, 0, 3 * INCH), atol=1e-8)
    np.testing.assert_allclose(matrix[:3, 2], (0, 0, 1), atol=1e-7)
    np.testing.assert_allclose(matrix[:3, 0], (0, -1, 0), atol=1e-7)
    # its Bézier outline is a rounded square, control points spanning 5.12 x 5.12 inches
    vertices = helpers.local_vertices(obj)
    assert np.ptp(vertices[:, 0]) == pytest.approx((2.2236 + 2.89853) * INCH, rel=1e-3)
    assert np.ptp(vertices[:, 2]) == pytest.approx(INCH / 8, rel=1e-6)  # float32 mesh


def test_scene_unit_scale_is_respected(scene):
    scene.unit_settings.system = 'METRIC'
    scene.unit_settings.scale_length = 0.01  # 1 Blender unit = 1 cm
    obj = import_model("spider2")[0]
    np.testing.assert_allclose(np.array(obj.matrix_world)[:3, 3], (0, 0, 7.62), atol=1e-6)
    assert obj.planar_section.thickness == pytest.approx(0.3175)


def test_import_is_undoable(scene):
    helpers.undo_push("before import")
    bpy.ops.planar_sections.import_flatfab('EXEC_DEFAULT', True, filepath=model_path("man"))
    assert len(helpers.sections_in_scene()) == 4
    helpers.undo()
    assert helpers.sections_in_scene() == []
    assert "FlatFab: man" not in bpy.data.collections


def test_moving_an_imported_section_keeps_its_shape(scene):
    obj = import_model("man")[0]
    area = obj.planar_section.area
    contours = [list(c["points"]) for c in obj["ps_contours"]]
    before = helpers.local_vertices(obj).copy()
    obj.location.z += 0.1
    obj.scale = (2, 2, 2)
    bpy.context.view_layer.update()  # the live re-slice handler runs: must not fail
    assert obj.planar_section.area == pytest.approx(area, rel=1e-9)
    for record, points in zip(obj["ps_contours"], contours):
        np.testing.assert_allclose(list(record["points"]), points, atol=1e-12)
    assert tuple(obj.scale) == pytest.approx((1, 1, 1))
    assert not obj.planar_section.source
    np.testing.assert_allclose(helpers.local_vertices(obj)[:, :2].min(0), before[:, :2].min(0))


def test_thickness_change_rebuilds_an_imported_section(scene):
    obj = import_model("man")[0]
    obj.planar_section.thickness = 0.01
    z = helpers.local_vertices(obj)[:, 2]
    assert z.min() == pytest.approx(-0.005) and z.max() == pytest.approx(0.005)
    bpy.ops.planar_sections.reslice()  # selected imported sections: no error


# --- bin/planar-sections import ------------------------------------------------------------------

def test_cli_import_writes_blend_and_report(tmp_path):
    import json

    out = tmp_path / "spider2"
    result = helpers.run([helpers.CLI, "import", model_path("spider2"), "--out", str(out)])
    assert result.returncode == 0, result.stderr
    report = json.loads((out / "report.json").read_text())
    raw = raw_planes(model_path("spider2"))
    assert report["command"] == "import" and report["num_sections"] == len(raw) == 21
    P, T, B, curves = raw[1]
    entry = report["sections"][1]
    np.testing.assert_allclose(entry["plane"]["origin"], y_up_inches_to_blender(P), atol=1e-6)
    expected = abs(shoelace(bezier_polygon(curves[0]))) * INCH ** 2
    assert entry["area"] == pytest.approx(expected, rel=1e-6)
    assert (out / "sections.blend").is_file()


def test_cli_import_malformed_file_is_one_line_with_the_line_number(tmp_path):
    path, lineno = write_variant(tmp_path, "spider2", _replace_p)
    result = helpers.run([helpers.CLI, "import", path, "--out", str(tmp_path / "out")])
    assert result.returncode == 1
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("planar-sections: error: ")
    assert f"line {lineno}: expected 'P x y z'" in lines[0]
    assert not (tmp_path / "out" / "sections.blend").exists()
