# SPDX-License-Identifier: GPL-3.0-or-later
"""bin/planar-sections, run as a subprocess: valid reports, one-line errors."""

import json
import os

import bpy
import numpy as np
import pytest

import helpers


def cli(*args):
    return helpers.run([helpers.CLI, *map(str, args)])


def assert_one_line_error(result, *words):
    assert result.returncode != 0
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("planar-sections: error: ")
    for word in words:
        assert word in lines[0], lines[0]
    assert result.stdout == ""


def read_report(out):
    with open(os.path.join(out, "report.json"), encoding="utf-8") as handle:
        return json.load(handle)


def blend_object_names(path):
    with bpy.data.libraries.load(path) as (data_from, _data_to):
        return set(data_from.objects)


def test_slice_writes_a_valid_report(tmp_out):
    out = tmp_out / "cow"
    result = cli("slice", helpers.mesh_path("cow.off"), "--style", "xyz", "--count", 2,
                 "--thickness", 0.01, "--out", out)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert "6 sections of 'cow'" in result.stdout
    report = read_report(out)
    assert report["command"] == "slice"
    assert report["num_sections"] == len(report["sections"]) == 6
    assert report["parameters"]["style"] == "xyz"
    for key in ("load", "slice", "build_scene", "save", "total"):
        assert report["timings_s"][key] >= 0.0
    assert report["timings_s"]["total"] >= report["timings_s"]["slice"]
    names = blend_object_names(str(out / "sections.blend"))
    assert "cow" in names
    normals = []
    for section in report["sections"]:
        assert section["name"] in names
        normal = np.array(section["plane"]["normal"])
        assert np.linalg.norm(normal) == pytest.approx(1.0)
        assert len(section["plane"]["origin"]) == 3
        assert section["area"] > 0
        assert section["num_outer"] >= 1 and section["num_holes"] >= 0
        assert section["has_closed_chains"] is False  # the cow is closed
        normals.append(np.abs(normal))
    np.testing.assert_allclose(np.sum(normals, axis=0), (2, 2, 2), atol=1e-6)


def test_sections_blend_reopens_with_section_data(tmp_out):
    out = tmp_out / "camel"
    result = cli("slice", helpers.mesh_path("camel.off"), "--style", "radial", "--spacing", 60,
                 "--axis", "y", "--thickness", 0.005, "--out", out)
    assert result.returncode == 0, result.stderr
    report = read_report(out)
    assert report["num_sections"] == 3
    # Open the result in another Blender and check what the section objects store.
    script = tmp_out / "check.py"
    script.write_text(
        "import bpy, sys\n"
        "s = [o for o in bpy.data.objects if o.get('ps_contours') is not None]\n"
        "assert len(s) == 3, len(s)\n"
        "assert all(len(o.data.polygons) > 0 for o in s)\n"
        "assert all(o['planar_section']['is_section'] for o in s)\n"
        "print('CHECKED', sorted(o.name for o in s))\n")
    check = helpers.run([bpy.app.binary_path, "-b", str(out / "sections.blend"), "--factory-startup",
                         "--python-exit-code", "1", "--python", str(script)])
    assert check.returncode == 0, check.stdout + check.stderr
    names = sorted(s["name"] for s in report["sections"])
    assert f"CHECKED {names}" in check.stdout


def test_blend_model_with_one_mesh(tmp_out, cow):
    cow.location = (1.0, 2.0, 3.0)
    model = str(tmp_out / "model.blend")
    bpy.ops.wm.save_as_mainfile(filepath=model, copy=True)
    result = cli("slice", model, "--style", "stacked", "--count", 3, "--thickness", 0.01,
                 "--out", tmp_out / "out")
    assert result.returncode == 0, result.stderr
    report = read_report(tmp_out / "out")
    assert report["parameters"]["object"] == "cow"
    assert report["num_sections"] == 3
    vertices, _ = helpers.world_vertices(cow)
    for section in report["sections"]:  # sliced where the object is in that file (world space)
        z = section["plane"]["origin"][2]
        assert vertices[:, 2].min() < z < vertices[:, 2].max()


def test_missing_file(tmp_out):
    result = cli("slice", tmp_out / "nope.off", "--style", "stacked", "--count", 3,
                 "--thickness", 0.01, "--out", tmp_out / "out")
    assert result.returncode == 1
    assert_one_line_error(result, "not found", "nope.off")
    assert not (tmp_out / "out").exists()


def test_empty_mesh(tmp_out):
    model = tmp_out / "empty.obj"
    model.write_text("# nothing here\n")
    result = cli("slice", model, "--style", "stacked", "--count", 3, "--thickness", 0.01,
                 "--out", tmp_out / "out")
    assert result.returncode == 1
    assert_one_line_error(result, "empty.obj")


def test_non_mesh_object(tmp_out, scene):
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    model = str(tmp_out / "camera.blend")
    bpy.ops.wm.save_as_mainfile(filepath=model, copy=True)
    result = cli("slice", model, "--object", "Camera", "--style", "stacked", "--count", 3,
                 "--thickness", 0.01, "--out", tmp_out / "out")
    assert result.returncode == 1
    assert_one_line_error(result, "'Camera'", "camera, not a mesh")
    result = cli("slice", model, "--style", "stacked", "--count", 3, "--thickness", 0.01,
                 "--out", tmp_out / "out")
    assert_one_line_error(result, "0 mesh objects", "--object")


@pytest.mark.parametrize("args, words", [
    (["--style", "spiral", "--count", 3, "--thickness", 0.01], ["--style", "spiral"]),
    (["--style", "stacked", "--count", 0, "--thickness", 0.01], ["--count", "at least 1"]),
    (["--style", "stacked", "--count", 3, "--spacing", 0.1, "--thickness", 0.01], ["not allowed"]),
    (["--style", "stacked", "--count", 3, "--thickness", -1], ["--thickness"]),
    (["--style", "stacked", "--count", 3, "--thickness", "nan"], ["--thickness"]),
    (["--style", "stacked", "--count", 3, "--thickness", 0.01, "--axis", "W"], ["--axis"]),
    (["--style", "stacked", "--count", 3], ["--thickness"]),
])
def test_bad_arguments(tmp_out, args, words):
    result = cli("slice", helpers.mesh_path("cow.off"), *args, "--out", tmp_out / "out")
    assert result.returncode == 2
    assert_one_line_error(result, *words)


def test_help_lists_the_sub_commands():
    result = cli("--help")
    assert result.returncode == 0
    assert "slice" in result.stdout and "usage: planar-sections" in result.stdout
    assert "Blender" not in result.stdout.splitlines()[0]  # Blender's banner stays hidden


ELEPHANT = os.path.join(helpers.ROOT, "data", "models", "elephant.off")


def test_up_axis_turns_a_y_up_file_to_z_up(tmp_out):
    # Stacked planes along Z: their offsets span the model's Z extent, which for --up Y is
    # the file's Y extent (the elephant is 1.0 long along Y and 0.6 along Z in its file).
    core = helpers.core()
    lo, hi = core.read_mesh(ELEPHANT).bounds()
    spans = {}
    for up in ("Z", "Y"):
        out = tmp_out / f"up_{up}"
        result = cli("slice", ELEPHANT, "--up", up, "--style", "stacked",
                     "--count", 2, "--axis", "Z", "--thickness", 0.01, "--out", out)
        assert result.returncode == 0, result.stderr
        report = read_report(out)
        assert report["parameters"]["up"] == up
        z = [s["plane"]["origin"][2] for s in report["sections"]]
        spans[up] = 2 * (max(z) - min(z))  # planes at 1/4 and 3/4 of the extent
    assert spans["Z"] == pytest.approx(hi[2] - lo[2], rel=1e-6)
    assert spans["Y"] == pytest.approx(hi[1] - lo[1], rel=1e-6)
    assert_one_line_error(cli("slice", tmp_out / "up_Y" / "sections.blend", "--up", "Y",
                              "--style", "xyz", "--count", 1, "--thickness", 0.01,
                              "--out", tmp_out / "x"), "--up")
