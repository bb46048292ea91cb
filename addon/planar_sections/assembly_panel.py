# SPDX-License-Identifier: GPL-3.0-or-later
"""The "Assembly" panel of the Sections tab: the Slits switch and clearance, Check Assembly and
its problems (a list; clicking one selects its sections), the ground plane (thesis 3.1.6, 5.5.1).
"""

import bpy

from . import native_module

ICONS = {'UNCONNECTED': 'UNLINKED', 'LOCKED_CYCLE': 'LOCKED', 'REMOVAL': 'TRASH',
         'UNSTABLE': 'ERROR', 'FLOATING': 'ERROR', 'WARNING': 'INFO', 'OK': 'CHECKMARK'}


class PLANAR_SECTIONS_UL_problems(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index=0):
        row = layout.row()
        row.alert = item.kind in {'UNCONNECTED', 'LOCKED_CYCLE', 'UNSTABLE', 'FLOATING'}
        row.label(text=item.message, icon=ICONS.get(item.kind, 'DOT'))


class PLANAR_SECTIONS_PT_assembly(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sections"
    bl_label = "Assembly"
    bl_parent_id = "PLANAR_SECTIONS_PT_main"

    @classmethod
    def poll(cls, context):
        return native_module.available() and getattr(context.scene, "planar_assembly", None)

    def draw(self, context):
        layout = self.layout
        settings = context.scene.planar_assembly
        row = layout.row(align=True)
        row.prop(settings, "show_slits")
        sub = row.row(align=True)
        sub.enabled = settings.show_slits
        sub.prop(settings, "slit_clearance")
        row = layout.row(align=True)
        row.prop(settings, "ground_at_zero")
        row.prop(settings, "contact_tolerance", text="Contact")
        layout.operator("planar_sections.check_assembly", icon='CHECKMARK')
        if settings.checked:
            layout.prop(settings, "show_overlay")
            layout.label(text=settings.summary)
            layout.template_list("PLANAR_SECTIONS_UL_problems", "", settings, "problems",
                                 settings, "active_problem", rows=3)


classes = (PLANAR_SECTIONS_UL_problems, PLANAR_SECTIONS_PT_assembly)


register, unregister = bpy.utils.register_classes_factory(classes)
