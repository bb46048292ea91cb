# SPDX-License-Identifier: GPL-3.0-or-later
"""The add-on's UI entry points are registered: the sidebar tab and the Object menu."""

import bpy

from planar_sections import menus


def test_sidebar_tab():
    panel = bpy.types.PLANAR_SECTIONS_PT_main
    assert (panel.bl_space_type, panel.bl_region_type, panel.bl_category) == ('VIEW_3D', 'UI', "Sections")


def test_object_menu():
    assert menus.draw_object_menu in bpy.types.VIEW3D_MT_object._dyn_ui_initialize()
    assert bpy.types.PLANAR_SECTIONS_MT_object.bl_label == "Planar Sections"


def test_operators_are_undoable():
    for name in ("add_section", "regular_sections", "reslice"):
        operator = getattr(bpy.types, f"PLANAR_SECTIONS_OT_{name}")
        assert {'REGISTER', 'UNDO'} <= operator.bl_options
