# SPDX-License-Identifier: GPL-3.0-or-later
"""File > Import > FlatFab (.txt): FlatFab models as section objects.

Every FlatFab plane becomes a section object of the same kind the slicing operators make
(section_objects.py: transform = plane, ``obj.planar_section``, ``obj["ps_contours"]``), but
with no source mesh (``source`` = None): re-slicing rebuilds such a section from its stored
contours instead of slicing a mesh. They are gathered in the collection "FlatFab: <file>".
"""

import os
import time

import bpy
from bpy.props import FloatProperty, StringProperty
from bpy_extras.io_utils import ImportHelper

from . import flatfab_format, flatfab_sections, native_module, section_objects

COLLECTION_PREFIX = "FlatFab: "

# What the last import did (read by the command line for its report).
last_run = {}


def unit_scale(scene):
    settings = scene.unit_settings
    return settings.scale_length if settings.system != 'NONE' and settings.scale_length > 0 else 1.0


def import_file(context, filepath, thickness_in=flatfab_format.DEFAULT_THICKNESS_IN):
    """Import a FlatFab file into the scene; returns the new section objects.
    Raises flatfab_format.FlatFabError (malformed), OSError (unreadable) or ValueError."""
    started = time.perf_counter()
    model = flatfab_format.read(filepath)
    parse_s = time.perf_counter() - started
    scene = context.scene
    scale = unit_scale(scene)
    thickness = thickness_in * flatfab_format.blender_scale(scale)
    started_build = time.perf_counter()
    built, skipped = flatfab_sections.build_sections(native_module.core, model, scale, thickness)
    build_s = time.perf_counter() - started_build

    stem = os.path.splitext(os.path.basename(filepath))[0] or "FlatFab"
    collection = bpy.data.collections.new(f"{COLLECTION_PREFIX}{stem}")
    scene.collection.children.link(collection)
    started_scene = time.perf_counter()
    objects = []
    for item in built:
        obj = section_objects.create(scene, None, item.section, thickness, collection=collection,
                                     name=f"{stem} {item.index + 1:03d}")
        obj["ps_flatfab_index"] = item.index
        objects.append(obj)
    last_run.clear()
    last_run.update(
        file=os.path.abspath(filepath), collection=collection.name,
        objects=[obj.name for obj in objects], skipped=list(skipped),
        num_planes=len(model.sketches), unit_scale=scale, thickness=thickness,
        parse_s=parse_s, build_s=build_s, build_scene_s=time.perf_counter() - started_scene)
    return objects


class PLANAR_SECTIONS_OT_import_flatfab(bpy.types.Operator, ImportHelper):
    """Import a FlatFab model (.txt): one section object per plane"""

    bl_idname = "planar_sections.import_flatfab"
    bl_label = "Import FlatFab"
    bl_options = {'REGISTER', 'UNDO'}

    filename_ext = ".txt"
    filter_glob: StringProperty(default="*.txt", options={'HIDDEN'})
    thickness_in: FloatProperty(
        name="Thickness (inches)", default=flatfab_format.DEFAULT_THICKNESS_IN,
        min=1e-4, soft_max=1.0, precision=4,
        description="Material thickness in inches (FlatFab's unit; its default is 1/8 inch)")

    @classmethod
    def poll(cls, context):
        if not native_module.available():
            if hasattr(cls, "poll_message_set"):
                cls.poll_message_set(native_module.error or "The compiled module is not loaded")
            return False
        return context.mode == 'OBJECT'

    def execute(self, context):
        name = os.path.basename(self.filepath) or self.filepath
        try:
            objects = import_file(context, self.filepath, self.thickness_in)
        except flatfab_format.FlatFabError as exc:
            self.report({'ERROR'}, f"FlatFab file '{name}': {exc}")
            return {'CANCELLED'}
        except OSError as exc:
            self.report({'ERROR'}, f"Cannot read '{name}': {exc.strerror or exc}")
            return {'CANCELLED'}
        except ValueError as exc:  # core.Error is a ValueError too
            self.report({'ERROR'}, f"Cannot import '{name}': {exc}")
            return {'CANCELLED'}
        for obj in context.selected_objects:
            obj.select_set(False)
        for obj in objects:
            obj.select_set(True)
        if objects:
            context.view_layer.objects.active = objects[0]
        skipped = last_run.get("skipped", [])
        message = f"Imported {len(objects)} sections from '{name}'"
        if skipped:
            message += f" ({len(skipped)} planes without area skipped)"
            self.report({'WARNING'}, message)
        else:
            self.report({'INFO'}, message)
        return {'FINISHED'}


def draw_import_menu(self, context):
    self.layout.operator(PLANAR_SECTIONS_OT_import_flatfab.bl_idname, text="FlatFab (.txt)")


def register():
    bpy.utils.register_class(PLANAR_SECTIONS_OT_import_flatfab)
    bpy.types.TOPBAR_MT_file_import.append(draw_import_menu)


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(draw_import_menu)
    bpy.utils.unregister_class(PLANAR_SECTIONS_OT_import_flatfab)
