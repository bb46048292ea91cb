# SPDX-License-Identifier: GPL-3.0-or-later
"""Cut sheets end to end: `planar-sections sheets` on a mesh file and on a .blend of section
objects (subprocess), and File > Export > Cut Sheets in this Blender."""

import json
import os
import xml.etree.ElementTree as ET

import bpy
import pytest

import helpers

ELEPHANT = os.path.join(helpers.ROOT, "data", "models", "elephant.off")


def cli(*args):
    return helpers.run([helpers.CLI, *map(str, args)])


def check_sheets(out):
    manifest = json.load(open(os.path.join(out, "sheets.json"), encoding="utf-8"))
    assert manifest["num_sheets"] >= 1
    for name in manifest["files"]:
        assert os.path.getsize(os.path.join(out, name)) > 0
        if name.endswith(".svg"):
            root = ET.parse(os.path.join(out, name)).getroot()
            assert root.get("width").endswith("mm")
    return manifest


def test_cli_sheets_of_the_xyz_sections_of_a_cgal_model(tmp_out):
    out = tmp_out / "sheets_model"
    r = cli("sheets", ELEPHANT, "--out", out, "--style", "xyz", "--count", "2", "--mm-per-unit", "300")
    assert r.returncode == 0, r.stderr
    m = check_sheets(out)
    assert m["num_parts"] == 6
    assert m["joints"], "xyz sections of the elephant interlock"
    assert "sheets" in r.stdout and "parts on" in r.stdout


def test_cli_sheets_paper_mode_shelf_nesting_and_assembly_steps(tmp_out):
    out = tmp_out / "sheets_paper"
    r = cli("sheets", ELEPHANT, "--out", out, "--style", "xyz", "--count", "2", "--mm-per-unit", "300",
            "--preset", "PAPER", "--paper-mode", "--nesting", "shelf")
    assert r.returncode == 0, r.stderr
    m = check_sheets(out)
    assert m["settings"]["paper_mode"] and m["settings"]["nesting"] == "shelf"
    # XYZ sections meet pairwise: locked triangles, resolved by bridges in paper mode (3.1.7).
    assert any("paper mode" in w for w in m["warnings"])
    assert [s["step"] for s in m["assembly_steps"]] == list(range(1, 7))
    ET.parse(os.path.join(out, "assembly.svg"))


def test_cli_sheets_of_a_blend_and_impossible_settings(tmp_out):
    sliced = tmp_out / "sliced"
    r = cli("slice", ELEPHANT, "--style", "xyz", "--count", "2", "--thickness", "0.02", "--out", sliced)
    assert r.returncode == 0, r.stderr
    out = tmp_out / "sheets_blend"
    r = cli("sheets", sliced / "sections.blend", "--out", out, "--mm-per-unit", "300",
            "--preset", "ACRYLIC_1_8IN", "--format", "svg")
    assert r.returncode == 0, r.stderr
    m = check_sheets(out)
    assert m["num_parts"] == 6 and all(f.endswith((".svg", ".json")) for f in m["files"])
    assert m["settings"]["thickness"] == pytest.approx(3.175)
    bad = tmp_out / "sheets_bad"
    r = cli("sheets", sliced / "sections.blend", "--out", bad, "--sheet-width", "50")
    assert r.returncode == 1
    assert r.stderr.startswith("planar-sections: error: part P") and "larger than" in r.stderr
    assert not bad.exists()


def test_export_operator(tmp_out):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    import planar_sections
    if not hasattr(bpy.types.Object, "planar_section"):
        planar_sections.register()
    assert hasattr(bpy.ops.planar_sections, "export_cut_sheets")
    assert not bpy.ops.planar_sections.export_cut_sheets.poll()  # no sections yet
    obj = helpers.load_mesh_object("elephant", ELEPHANT)
    helpers.make_active(obj)
    bpy.ops.planar_sections.regular_sections(style='XYZ', mode='COUNT', count=2, thickness=0.02)
    out = tmp_out / "sheets_op"
    bpy.context.scene.unit_settings.scale_length = 0.3
    result = bpy.ops.planar_sections.export_cut_sheets(directory=str(out), dxf=False)
    assert result == {'FINISHED'}
    m = check_sheets(out)
    assert m["num_parts"] == 6
    with pytest.raises(RuntimeError, match="larger than"):
        bpy.ops.planar_sections.export_cut_sheets(directory=str(tmp_out / "op_bad"), sheet_width=40.0)
    assert not (tmp_out / "op_bad").exists()
