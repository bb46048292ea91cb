# SPDX-License-Identifier: GPL-3.0-or-later
"""Section objects to cut-sheet records, and File > Export > Cut Sheets (bpy)."""

import os

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, StringProperty

from . import cut_sheets, native_module


def records_from_objects(objects):
    """[{"name", "matrix", "contours"}] of section objects (their plane = matrix_world)."""
    records = []
    for obj in objects:
        contours = obj.get("ps_contours")
        if not contours:
            continue
        records.append({
            "name": obj.name,
            "matrix": [list(row) for row in obj.matrix_world],
            "contours": [{"points": list(c["points"]), "is_hole": bool(c.get("is_hole", False))}
                         for c in contours],
        })
    return records


_PRESETS = [("CUSTOM", "Custom", "Use the values below")] + [
    (k, v[0], f"{v[1]} mm thick, kerf {v[2]} mm, clearance {v[3]} mm")
    for k, v in cut_sheets.MATERIAL_PRESETS.items()]


def _apply_preset(self, context):
    if self.preset in cut_sheets.MATERIAL_PRESETS:
        _, self.thickness, self.kerf, self.clearance = cut_sheets.MATERIAL_PRESETS[self.preset]


class PLANAR_SECTIONS_OT_export_cut_sheets(bpy.types.Operator):
    """Export laser-cutter cut sheets (SVG and DXF in mm) of the selected section objects
    (all section objects when none is selected)"""
    bl_idname = "planar_sections.export_cut_sheets"
    bl_label = "Export Cut Sheets"
    bl_options = {'REGISTER', 'UNDO'}

    directory: StringProperty(subtype='DIR_PATH')
    preset: EnumProperty(name="Material", items=_PRESETS, default='PLYWOOD_3MM', update=_apply_preset)
    sheet_width: FloatProperty(name="Sheet Width (mm)", default=600.0, min=1.0)
    sheet_height: FloatProperty(name="Sheet Height (mm)", default=400.0, min=1.0)
    thickness: FloatProperty(name="Material Thickness (mm)", default=3.0, min=0.01)
    kerf: FloatProperty(name="Kerf (mm)", default=0.2, min=0.0)
    clearance: FloatProperty(name="Slot Clearance (mm)", default=0.1, min=0.0)
    spacing: FloatProperty(name="Part Spacing (mm)", default=3.0, min=0.0)
    margin: FloatProperty(name="Sheet Margin (mm)", default=5.0, min=0.0)
    svg: BoolProperty(name="SVG", default=True)
    dxf: BoolProperty(name="DXF", default=True)
    labels: BoolProperty(name="Labels", default=True)
    paper_mode: BoolProperty(
        name="Paper Mode", default=False,
        description="Foldable material (thesis 3.1.7): sections breaking locked cycles are cut "
                    "along their lines but for bridges that fold through holes in the partners")

    @classmethod
    def poll(cls, context):
        if not native_module.available():
            cls.poll_message_set("The compiled module is not loaded (see the Sections tab)")
            return False
        if not any(o.planar_section.is_section for o in context.scene.objects):
            cls.poll_message_set("The scene has no section objects")
            return False
        return True

    def invoke(self, context, event):
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def execute(self, context):
        from . import sheet_export

        objects = [o for o in context.selected_objects if o.planar_section.is_section] or \
            [o for o in context.scene.objects if o.planar_section.is_section]
        records = records_from_objects(sorted(objects, key=lambda o: o.name))
        if not records:
            self.report({'ERROR'}, "No section objects with contours to export")
            return {'CANCELLED'}
        formats = tuple(f for f, on in (("svg", self.svg), ("dxf", self.dxf)) if on)
        if not formats:
            self.report({'ERROR'}, "Choose SVG, DXF or both")
            return {'CANCELLED'}
        settings = cut_sheets.SheetSettings(
            sheet_width=self.sheet_width, sheet_height=self.sheet_height, thickness=self.thickness,
            kerf=self.kerf, clearance=self.clearance, spacing=self.spacing, margin=self.margin,
            mm_per_unit=1000.0 * context.scene.unit_settings.scale_length, labels=self.labels,
            paper_mode=self.paper_mode)
        out = bpy.path.abspath(self.directory) or os.getcwd()
        core = native_module.core
        try:
            manifest = sheet_export.export(core, records, out, settings, formats)
        except (cut_sheets.CutSheetError, core.Error) as exc:
            self.report({'ERROR'}, str(exc))
            return {'CANCELLED'}
        except OSError as exc:
            self.report({'ERROR'}, f"Cannot write to {out}: {exc.strerror}")
            return {'CANCELLED'}
        for w in manifest["warnings"]:
            self.report({'WARNING'}, w)
        self.report({'INFO'}, f"{manifest['num_parts']} parts on {manifest['num_sheets']} sheet(s) in {out}")
        return {'FINISHED'}


def _menu(self, context):
    self.layout.operator(PLANAR_SECTIONS_OT_export_cut_sheets.bl_idname, text="Cut Sheets (.svg, .dxf)")


def register():
    bpy.utils.register_class(PLANAR_SECTIONS_OT_export_cut_sheets)
    bpy.types.TOPBAR_MT_file_export.append(_menu)


def unregister():
    bpy.types.TOPBAR_MT_file_export.remove(_menu)
    bpy.utils.unregister_class(PLANAR_SECTIONS_OT_export_cut_sheets)
