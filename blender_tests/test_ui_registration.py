# SPDX-License-Identifier: GPL-3.0-or-later
"""The add-on's UI entry points are registered: the sidebar tab and the Object menu."""

import bpy

import helpers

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


_draw = helpers.draw_ui


def test_panels_draw(camel):
    main = _draw(bpy.types.PLANAR_SECTIONS_PT_main)
    assert main.operators == ["planar_sections.add_section", "planar_sections.regular_sections",
                              "planar_sections.reslice"]
    assert not bpy.types.PLANAR_SECTIONS_PT_section.poll(bpy.context)  # camel is no section
    bpy.ops.planar_sections.add_section()
    assert bpy.types.PLANAR_SECTIONS_PT_section.poll(bpy.context)
    section = _draw(bpy.types.PLANAR_SECTIONS_PT_section)
    assert {"source", "thickness", "area", "num_outer", "num_holes"} <= set(section.props)
    menu = _draw(bpy.types.PLANAR_SECTIONS_MT_object)
    assert "planar_sections.regular_sections" in menu.operators
    assert "planar_sections.scanimation" in menu.operators  # appended by scanimation_operator


def test_minimal_sections_panel_settings_drive_the_next_run(cow):
    """The Minimal Sections panel shows the operator's settings (its last-used properties) and
    the next Generate Minimal Sections starts from them."""
    from planar_sections import mps_operator

    idname = "planar_sections.generate_minimal_sections"
    panel = _draw(bpy.types.PLANAR_SECTIONS_PT_minimal_sections)
    assert idname in panel.operators
    assert {"mode", "threshold", "refine", "thickness", "segments", "cover_segments",
            "weight_global_axis", "weight_symmetry_plane", "weight_ridge"} <= set(panel.props)
    settings = bpy.context.window_manager.operator_properties_last(idname)
    settings.mode, settings.count = 'COUNT', 2
    assert "count" in _draw(bpy.types.PLANAR_SECTIONS_PT_minimal_sections).props
    bpy.ops.planar_sections.generate_minimal_sections('EXEC_DEFAULT', True)
    assert len(mps_operator.last_run["sections"]) == 2
