# SPDX-License-Identifier: GPL-3.0-or-later
"""Build Scanimation (issue 6, thesis 7.4): the operator, its panel and menu entry.

From the active object's animation over a frame range (shape keys, armature, modifiers,
simulation: the evaluated mesh of each frame) or from the selected objects in name order (one
per animation frame). Builds the scene "Scanimation: <name>" (scanimation.build) and makes it the
window's scene; undo removes it. The command line (``bin/planar-sections scanimation``) runs
this same operator.
"""

import time

import bpy
from bpy.props import EnumProperty, FloatProperty, IntProperty

from . import scanimation
from .operators import _SectionOperator, poll_core_object_mode

# What the last run did (read by the command line for its report).
last_run = {}


def _surfaces(operator, context):
    """(name, surfaces, labels) of the operator's input."""
    scene = context.scene
    if operator.source == 'OBJECTS':
        objects = sorted((o for o in context.selected_objects if o.type == 'MESH'
                          and not o.planar_section.is_section), key=lambda o: o.name)
        if len(objects) < 2:
            raise scanimation.ScanimationError(
                "select at least two mesh objects: one per animation frame, in name order")
        scanimation.check_count(len(objects), operator.slices)
        return objects[0].name, scanimation.object_surfaces(objects), [o.name for o in objects]
    obj = context.active_object
    if obj is None:
        raise scanimation.ScanimationError("select the animated mesh object")
    frames = scanimation.frame_numbers(operator.frame_start, operator.frame_end,
                                       operator.frames or None)
    scanimation.check_count(len(frames), operator.slices)  # before evaluating every frame
    return obj.name, scanimation.animated_surfaces(scene, obj, frames), frames


class PLANAR_SECTIONS_OT_scanimation(_SectionOperator, bpy.types.Operator):
    """Interleave the sections of an animation's frames into one object, with the slotted viewer that plays it (a scanimation)"""

    bl_idname = "planar_sections.scanimation"
    bl_label = "Build Scanimation"

    source: EnumProperty(
        name="From", default='ANIMATION',
        items=(('ANIMATION', "Animation", "The active object's evaluated mesh over a frame range"),
               ('OBJECTS', "Selected Objects", "One selected mesh per animation frame, in name order")))
    frame_start: IntProperty(name="Start", default=1, description="First scene frame to sample")
    frame_end: IntProperty(name="End", default=24, description="Last scene frame to sample")
    frames: IntProperty(name="Frames (n)", default=6, min=0, soft_max=24, max=256,
                        description="Animation frames taken evenly from the range (0: every frame)")
    slices: IntProperty(name="Slices (m)", default=4, min=1, soft_max=32, max=256,
                        description="Sections per animation frame")
    arrangement: EnumProperty(
        name="Arrangement", default='LINEAR',
        items=(('LINEAR', "Linear", "Parallel sections along the axis, a sliding slotted grille"),
               ('RADIAL', "Radial", "Half-planes around the axis on a turntable under a slotted disc")))
    axis: EnumProperty(name="Axis", default='X',
                       items=[(a, a, f"Slice along (or turn about) {a}") for a in scanimation.AXES])
    radial_thickness: FloatProperty(
        name="Radial Thickness", default=0.0, min=0.0, soft_max=0.1, unit='LENGTH', precision=4,
        description="Thickness of radial sections (0: the spacing at a quarter of the radius); "
                    "linear sections are always 1/(nm) of the extent")
    slit_ratio: FloatProperty(name="Slit Width", default=0.6, min=0.05, max=0.95,
                              subtype='FACTOR', description="Slit width as a fraction of one section")
    resolution: IntProperty(name="Resolution", default=320, min=16, max=4096,
                            description="Longer side of the render, in pixels")

    @classmethod
    def poll(cls, context):
        return poll_core_object_mode(cls, context)

    def invoke(self, context, event):
        self.frame_start, self.frame_end = context.scene.frame_start, context.scene.frame_end
        return self.execute(context)

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.prop(self, "source")
        if self.source == 'ANIMATION':
            row = layout.row(align=True)
            row.prop(self, "frame_start")
            row.prop(self, "frame_end")
            layout.prop(self, "frames")
        layout.prop(self, "slices")
        layout.prop(self, "arrangement")
        layout.prop(self, "axis")
        if self.arrangement == 'RADIAL':
            layout.prop(self, "radial_thickness")
        layout.prop(self, "slit_ratio")
        layout.prop(self, "resolution")

    def run(self, context):
        last_run.clear()
        started = time.perf_counter()
        name, surfaces, labels = _surfaces(self, context)
        gathered = time.perf_counter()
        result = scanimation.build(context, name, surfaces, labels, self.slices,
                                   arrangement=self.arrangement, axis=self.axis,
                                   radial_thickness=self.radial_thickness,
                                   slit_ratio=self.slit_ratio, resolution=self.resolution)
        built = time.perf_counter()
        if context.window is not None:
            context.window.scene = result["scene"]
        last_run.update(result=result, scene=result["scene"].name, frames=labels,
                        gather_s=gathered - started, build_s=built - gathered)
        n, m = len(surfaces), self.slices
        empty = sum(1 for obj in result["sections"] if obj.planar_section.area <= 0.0)
        message = f"Scanimation: {n} frames × {m} slices = {n * m} sections in '{result['scene'].name}'"
        if empty:
            message += f" ({empty} empty: the surface does not reach there)"
        self.report({'INFO'}, message)
        if n > 1 and scanimation.all_alike(surfaces):
            self.report({'WARNING'}, "All frames are the same shape: is the object animated over "
                                     f"frames {self.frame_start}–{self.frame_end}?"
                        if self.source == 'ANIMATION' else "All the objects are the same shape")
        return {'FINISHED'}


class PLANAR_SECTIONS_PT_scanimation(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sections"
    bl_label = "Scanimation"
    bl_parent_id = "PLANAR_SECTIONS_PT_main"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        column = layout.column(align=True)
        op = column.operator(PLANAR_SECTIONS_OT_scanimation.bl_idname, text="From Animation",
                             icon='RENDER_ANIMATION')
        op.source = 'ANIMATION'
        op = column.operator(PLANAR_SECTIONS_OT_scanimation.bl_idname,
                             text="From Selected Objects", icon='OUTLINER_OB_GROUP_INSTANCE')
        op.source = 'OBJECTS'
        scene = context.scene
        if scene.name.startswith("Scanimation: "):
            layout.label(text=f"Play frames {scene.frame_start}–{scene.frame_end} to slide the viewer",
                         icon='INFO')


def _menu_entry(self, context):
    self.layout.operator(PLANAR_SECTIONS_OT_scanimation.bl_idname, icon='RENDER_ANIMATION')


classes = (PLANAR_SECTIONS_OT_scanimation, PLANAR_SECTIONS_PT_scanimation)
_register_classes, _unregister_classes = bpy.utils.register_classes_factory(classes)


def register():
    _register_classes()
    from .menus import PLANAR_SECTIONS_MT_object
    PLANAR_SECTIONS_MT_object.append(_menu_entry)


def unregister():
    from .menus import PLANAR_SECTIONS_MT_object
    PLANAR_SECTIONS_MT_object.remove(_menu_entry)
    _unregister_classes()
