# SPDX-License-Identifier: GPL-3.0-or-later
"""The "Sections" tab of the 3D view's sidebar (N panel)."""

import textwrap

import bpy

from . import native_module, section_objects


def draw_module_error(layout, width=48):
    """The load error of the compiled module, wrapped into lines, in a red box."""
    box = layout.box()
    box.alert = True
    box.label(text="Compiled module not loaded", icon='ERROR')
    for line in textwrap.wrap(native_module.error, width):
        box.label(text=line)


class PLANAR_SECTIONS_PT_main(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sections"
    bl_label = "Planar Sections"

    def draw(self, context):
        layout = self.layout
        if not native_module.available():
            draw_module_error(layout)
            return
        obj = context.active_object
        column = layout.column(align=True)
        column.operator("planar_sections.add_section", icon='MESH_PLANE')
        column.operator("planar_sections.regular_sections", icon='MOD_ARRAY')
        column.operator("planar_sections.reslice", icon='FILE_REFRESH')
        layout.prop(context.scene.planar_sections, "live_update")
        if obj is None:
            layout.label(text="Select a mesh to slice", icon='INFO')
        elif obj.type != 'MESH':
            layout.label(text=f"'{obj.name}' is not a mesh", icon='INFO')


class PLANAR_SECTIONS_PT_section(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sections"
    bl_label = "Section"
    bl_parent_id = "PLANAR_SECTIONS_PT_main"

    @classmethod
    def poll(cls, context):
        return section_objects.is_section(context.active_object)

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.active_object.planar_section
        layout.prop(props, "source")
        layout.prop(props, "thickness")
        layout.prop(props, "live")
        column = layout.column()
        column.enabled = False
        column.prop(props, "area")
        column.prop(props, "num_outer")
        column.prop(props, "num_holes")
        if props.has_closed_chains:
            layout.label(text="Open mesh: some contours were closed", icon='ERROR')
        if props.area == 0.0:
            layout.label(text="The plane misses the source", icon='INFO')


classes = (PLANAR_SECTIONS_PT_main, PLANAR_SECTIONS_PT_section)


register, unregister = bpy.utils.register_classes_factory(classes)
