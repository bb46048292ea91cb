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
def test_undo_removes_the_sections(camel, name, kwargs):
    helpers.undo_push("before sections")
    getattr(bpy.ops.planar_sections, name)('EXEC_DEFAULT', True, **kwargs)  # undo=True, as from the UI
    assert len(helpers.sections_in_scene()) > 0
    assert "Sections: camel" in bpy.data.collections
    helpers.undo()
    assert helpers.sections_in_scene() == []
    assert "Sections: camel" not in bpy.data.collections
    assert [o.name for o in bpy.context.scene.objects] == ["camel"]
    helpers.redo()
    assert len(helpers.sections_in_scene()) > 0


def test_undo_of_a_reslice_restores_the_old_cut(camel):
    bpy.ops.planar_sections.add_section('EXEC_DEFAULT', True, orientation='Z')
    obj = helpers.sections_in_scene()[0]
    old_area = obj.planar_section.area
    obj.planar_section.live = False
    obj.location.z += 0.1
    helpers.undo_push("moved")
    bpy.ops.planar_sections.reslice('EXEC_DEFAULT', True)
    assert helpers.sections_in_scene()[0].planar_section.area != pytest.approx(old_area)
    helpers.undo()
    assert helpers.sections_in_scene()[0].planar_section.area == pytest.approx(old_area)
