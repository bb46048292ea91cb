# SPDX-License-Identifier: GPL-3.0-or-later
"""Every operator's scene change is one undo step (undo works headless with --factory-startup)."""

import bpy
import pytest

import helpers

OPERATORS = [
    ("add_section", {"orientation": 'X'}),
    ("regular_sections", {"style": 'STACKED', "count": 4}),
    ("regular_sections", {"style": 'XYZ', "count": 2}),
    ("regular_sections", {"style": 'RADIAL', "count": 3}),
]


@pytest.mark.parametrize("name, kwargs", OPERATORS)
def test_undo_removes_the_sections(cow, name, kwargs):
    bpy.ops.ed.undo_push(message="before sections")
    getattr(bpy.ops.planar_sections, name)(**kwargs)
    assert len(helpers.sections_in_scene()) > 0
    assert "Sections: cow" in bpy.data.collections
    bpy.ops.ed.undo()
    assert helpers.sections_in_scene() == []
    assert "Sections: cow" not in bpy.data.collections
    assert [o.name for o in bpy.context.scene.objects] == ["cow"]
    bpy.ops.ed.redo()
    assert len(helpers.sections_in_scene()) > 0


def test_undo_of_a_reslice_restores_the_old_cut(cow):
    bpy.ops.planar_sections.add_section(orientation='Z')
    obj = helpers.sections_in_scene()[0]
    old_area = obj.planar_section.area
    obj.planar_section.live = False
    obj.location.z += 0.1
    bpy.ops.ed.undo_push(message="moved")
    bpy.ops.planar_sections.reslice()
    assert helpers.sections_in_scene()[0].planar_section.area != pytest.approx(old_area)
    bpy.ops.ed.undo()
    assert helpers.sections_in_scene()[0].planar_section.area == pytest.approx(old_area)
