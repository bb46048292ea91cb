# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``Object > Planar Sections`` menu."""

import bpy

from . import native_module


class PLANAR_SECTIONS_MT_object(bpy.types.Menu):
    bl_idname = "PLANAR_SECTIONS_MT_object"
    bl_label = "Planar Sections"

    def draw(self, context):
        layout = self.layout
        if not native_module.available():
            layout.label(text="Compiled module not loaded (see the Sections tab)", icon='ERROR')
        layout.operator("planar_sections.add_section", icon='MESH_PLANE')
        layout.operator("planar_sections.regular_sections", icon='MOD_ARRAY')
        layout.separator()
        layout.operator("planar_sections.reslice", icon='FILE_REFRESH')
        layout.operator("planar_sections.check_assembly", icon='CHECKMARK')


def draw_object_menu(self, context):
    self.layout.separator()
    self.layout.menu(PLANAR_SECTIONS_MT_object.bl_idname)


def register():
    bpy.utils.register_class(PLANAR_SECTIONS_MT_object)
    bpy.types.VIEW3D_MT_object.append(draw_object_menu)


def unregister():
    bpy.types.VIEW3D_MT_object.remove(draw_object_menu)
    bpy.utils.unregister_class(PLANAR_SECTIONS_MT_object)
