# SPDX-License-Identifier: GPL-3.0-or-later
"""Assembly order export: numbered steps with pictures (issue 4; thesis 5.5, 7.3)."""
import pathlib
import sys
import json
import shutil
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[3] / "addon"))


def wall(core, origin, normal, x_axis, w=0.1, h=0.06):
    ring = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]])
    opts = core.SectionOptions()
    opts.build_solid = False
    return core.build_section(core.Plane(origin, normal, x_axis), [ring], opts)


def grid_records(core, extra_far_part=False):
    from planar_sections import sheet_export

    secs = [wall(core, (x, 0, 0), (1, 0, 0), (0, 1, 0)) for x in (-0.02, 0.02)]
    secs += [wall(core, (0, y, 0), (0, 1, 0), (0, 0, 1)) for y in (-0.02, 0.02)]
    if extra_far_part:
        secs.append(wall(core, (5, 5, 5), (0, 0, 1), (1, 0, 0)))
    return sheet_export.records_from_sections(secs, [f"s{i}" for i in range(len(secs))])


def test_steps_follow_the_joints(core, tmp_path):
    from planar_sections import cut_sheets, sheet_export

    m = sheet_export.export(core, grid_records(core), str(tmp_path), cut_sheets.SheetSettings())
    steps = m["assembly_steps"]
    assert [s["step"] for s in steps] == [1, 2, 3, 4]
    assert sorted(s["part"] for s in steps) == ["P1", "P2", "P3", "P4"]
    assert steps[0]["joints"] == []
    numbers = {j["joint"]: set(j["parts"]) for j in m["joints"]}
    for k, step in enumerate(steps[1:], start=1):
        assert step["joints"], step  # slides onto parts already standing
        earlier = {s["part"] for s in steps[:k]}
        for j in step["joints"]:
            assert j["partner"] in earlier
            assert numbers[j["joint"]] == {step["part"], j["partner"]}
    assert "assembly.svg" not in m["files"]  # not a sheet
    root = ET.parse(tmp_path / "assembly.svg").getroot()
    groups = [g for g in root.iter("{http://www.w3.org/2000/svg}g")]
    assert [g.get("id") for g in groups] == ["step_1", "step_2", "step_3", "step_4"]
    texts = [t.text for t in root.iter("{http://www.w3.org/2000/svg}text")]
    assert texts[0].endswith("(base)") and "slit" in texts[1]
    assert json.loads((tmp_path / "sheets.json").read_text())["assembly_file"] == "assembly.svg"
    if shutil.which("rsvg-convert"):
        subprocess.run(["rsvg-convert", "-o", str(tmp_path / "a.png"), str(tmp_path / "assembly.svg")],
                       check=True)


def test_a_separate_part_starts_a_new_group(core):
    from planar_sections import assembly_order, cut_sheets

    lay = cut_sheets.layout(core, grid_records(core, extra_far_part=True), cut_sheets.SheetSettings())
    steps = assembly_order.steps(lay)
    assert len(steps) == 5
    assert steps[-1]["part"] == "P5" and steps[-1]["new_group"] and steps[-1]["joints"] == []
    assert "separate group" in assembly_order.caption(steps[-1])
    assert not any(s["new_group"] for s in steps[:-1])
