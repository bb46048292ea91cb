# SPDX-License-Identifier: GPL-3.0-or-later
"""The add-on's operators: Add Section, Regular Sections, Re-slice.

All slicing is in WORLD space: the source's evaluated mesh is transformed by its matrix_world
when it is handed to the core (slicer_cache.py), planes are world planes, and a section
object's matrix_world is its plane.
"""

import math
import time
import traceback

import bpy
import numpy as np
from bpy.props import EnumProperty, FloatProperty, FloatVectorProperty, IntProperty
from mathutils import Vector

from . import native_module, section_objects, slicer_cache

# More sections than this in one run is almost surely a unit mistake (spacing in mm, model in m).
MAX_SECTIONS = 1000

_AXES = (
    ('X', "X", "The world X axis", 0),
    ('Y', "Y", "The world Y axis", 1),
    ('Z', "Z", "The world Z axis", 2),
)
_AXIS_INDEX = {'X': 0, 'Y': 1, 'Z': 2}
# In-plane x axis for a plane normal to each world axis, so that x_axis × y_axis = normal and
# the section reads the right way up when seen along its normal.
_AXIS_FRAMES = {
    'X': ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    'Y': ((0.0, 1.0, 0.0), (-1.0, 0.0, 0.0)),
    'Z': ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0)),
}

# What the last Regular Sections run did (read by the command line for its report).
last_run = {}


def _thickness_property():
    return FloatProperty(
        name="Thickness", default=0.01, min=1e-6, soft_min=1e-4, soft_max=0.1,
        unit='LENGTH', subtype='DISTANCE', precision=4,
        description="Material thickness (scene units): the extrusion of each section along its normal")


def source_object(context):
    """The mesh to slice: the active object, or the source of the active section."""
    obj = context.active_object
    if section_objects.is_section(obj):
        return obj.planar_section.source
    return obj


def poll_fail(cls, message):
    """False, with ``message`` as the tooltip of the greyed-out button."""
    if hasattr(cls, "poll_message_set"):
        cls.poll_message_set(message)
    return False


def poll_core_object_mode(cls, context):
    """The compiled module is loaded and Blender is in Object Mode (else say which is not)."""
    if not native_module.available():
        return poll_fail(cls, native_module.error or "The compiled module is not loaded")
    if context.mode != 'OBJECT':
        return poll_fail(cls, "Switch to Object Mode first")
    return True


def _poll_source(cls, context):
    def fail(message):
        return poll_fail(cls, message)

    if not poll_core_object_mode(cls, context):
        return False
    obj = source_object(context)
    if obj is None:
        return fail("Select a mesh object to slice")
    if obj.type != 'MESH':
        return fail(f"'{obj.name}' is not a mesh")
    return True


def view_frame(context):
    """(normal towards the viewer, screen-right axis) of the context's 3D view, or None.
    From the viewport itself region_data is its RegionView3D; from the sidebar or a menu it may
    be None, so fall back to the 3D view's main region."""
    region_3d = getattr(context, "region_data", None)
    space = getattr(context, "space_data", None)
    if region_3d is None and space is not None and space.type == 'VIEW_3D':
        region_3d = space.region_3d
    if region_3d is None or not hasattr(region_3d, "view_rotation"):
        return None
    rotation = region_3d.view_rotation
    return rotation @ Vector((0.0, 0.0, 1.0)), rotation @ Vector((1.0, 0.0, 0.0))


class _SectionOperator:
    """Shared error handling: readable reports, never a traceback in the UI."""

    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        return self.guarded(lambda: self.run(context))

    def guarded(self, work):
        """work()'s result, or {'CANCELLED'} with its error reported (a readable message for
        bad input, the trace in the console for a bug)."""
        try:
            return work()
        except (slicer_cache.SourceError, ValueError, TypeError) as exc:
            self.report({'ERROR'}, str(exc))
        except Exception as exc:  # a bug: keep the trace in the console for the report
            traceback.print_exc()
            self.report({'ERROR'}, f"Planar Sections failed: {exc}")
        return {'CANCELLED'}


def _select_only(context, objects):
    for obj in context.selected_objects:
        obj.select_set(False)
    for obj in objects:
        obj.select_set(True)
    if objects:
        context.view_layer.objects.active = objects[0]


class PLANAR_SECTIONS_OT_add_section(_SectionOperator, bpy.types.Operator):
    """Add one section of the active mesh, through its centre, normal to an axis or the view"""

    bl_idname = "planar_sections.add_section"
    bl_label = "Add Section"

    orientation: EnumProperty(
        name="Orientation",
        items=(*((k, n, f"Plane normal to {d.lower()}") for k, n, d, _ in _AXES),
               ('VIEW', "View", "Plane facing the 3D view (Z when there is no view)")),
        default='Z')
    offset: FloatProperty(
        name="Offset", default=0.0, unit='LENGTH', subtype='DISTANCE',
        description="Distance of the plane from the object's centre, along its normal")
    thickness: _thickness_property()
    view_normal: FloatVectorProperty(size=3, default=(0.0, 0.0, 1.0), options={'HIDDEN', 'SKIP_SAVE'})
    view_x_axis: FloatVectorProperty(size=3, default=(1.0, 0.0, 0.0), options={'HIDDEN', 'SKIP_SAVE'})

    @classmethod
    def poll(cls, context):
        return _poll_source(cls, context)

    def invoke(self, context, event):
        frame = view_frame(context)
        if frame is not None:
            self.view_normal, self.view_x_axis = frame
        return self.execute(context)

    def _frame(self):
        if self.orientation == 'VIEW':
            return tuple(self.view_normal), tuple(self.view_x_axis)
        return _AXIS_FRAMES[self.orientation]

    def run(self, context):
        core = native_module.core
        source = source_object(context)
        slicer, mesh = slicer_cache.get(source, context.evaluated_depsgraph_get())
        low, high = (np.asarray(b, dtype=np.float64) for b in mesh.bounds())
        normal, x_axis = (np.asarray(v, dtype=np.float64) for v in self._frame())
        normal /= np.linalg.norm(normal)
        origin = (low + high) / 2.0 + self.offset * normal
        plane = core.Plane(origin, normal, x_axis)
        section = slicer.slice_one(plane, section_objects.slice_options(self.thickness))
        if section.empty:
            self.report({'ERROR'}, f"The plane does not cut '{source.name}': reduce the offset")
            return {'CANCELLED'}
        obj = section_objects.create(context.scene, source, section, self.thickness)
        _select_only(context, [obj])
        self.report({'INFO'}, f"Added {obj.name}: area {section.area:.6g}, "
                              f"{section.num_outer} outer, {section.num_holes} holes")
        return {'FINISHED'}


class PLANAR_SECTIONS_OT_regular_sections(_SectionOperator, bpy.types.Operator):
    """Slice the active mesh into regular sections: stacked, XYZ or radial"""

    bl_idname = "planar_sections.regular_sections"
    bl_label = "Regular Sections"

    style: EnumProperty(
        name="Style",
        items=(('STACKED', "Stacked", "Parallel sections along one axis", 0),
               ('XYZ', "XYZ", "Parallel sections along X, Y and Z", 1),
               ('RADIAL', "Radial", "Sections rotating around an axis through the centre", 2)),
        default='STACKED')
    axis: EnumProperty(name="Axis", items=_AXES, default='Z',
                       description="Normal of stacked sections; rotation axis of radial ones")
    mode: EnumProperty(
        name="By", items=(('COUNT', "Count", "A number of sections"),
                          ('SPACING', "Spacing", "A distance (an angle for radial) between sections")),
        default='COUNT')
    count: IntProperty(name="Count", default=5, min=1, soft_max=50, max=MAX_SECTIONS,
                       description="Number of sections (per axis for XYZ)")
    spacing: FloatProperty(name="Spacing", default=0.1, min=0.0, unit='LENGTH', subtype='DISTANCE',
                           description="Distance between parallel sections")
    angle: FloatProperty(name="Angle", default=math.radians(30.0), min=0.0, max=math.pi,
                         subtype='ANGLE', description="Angle between radial sections")
    thickness: _thickness_property()

    @classmethod
    def poll(cls, context):
        return _poll_source(cls, context)

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.prop(self, "style")
        if self.style != 'XYZ':
            layout.prop(self, "axis")
        layout.prop(self, "mode")
        if self.mode == 'COUNT':
            layout.prop(self, "count")
        elif self.style == 'RADIAL':
            layout.prop(self, "angle")
        else:
            layout.prop(self, "spacing")
        layout.prop(self, "thickness")

    def _planes(self, core, low, high):
        style = getattr(core.Style, self.style)
        if self.mode == 'COUNT':
            return core.regular_planes(style, low, high, count=self.count, axis=_AXIS_INDEX[self.axis])
        if self.style == 'RADIAL':
            degrees = math.degrees(self.angle)
            if degrees <= 0.0:
                raise ValueError("The angle between radial sections must be more than 0°")
            expected = 180.0 / degrees
        else:
            if self.spacing <= 0.0:
                raise ValueError("The spacing between sections must be more than 0")
            axes = range(3) if self.style == 'XYZ' else [_AXIS_INDEX[self.axis]]
            expected = sum((high[a] - low[a]) / self.spacing for a in axes)
            degrees = self.spacing
        if expected > MAX_SECTIONS:
            raise ValueError(f"That spacing gives about {int(expected)} sections (at most "
                             f"{MAX_SECTIONS}): use a larger spacing")
        return core.regular_planes(style, low, high, spacing=degrees, axis=_AXIS_INDEX[self.axis])

    def run(self, context):
        core = native_module.core
        last_run.clear()
        source = source_object(context)
        slicer, mesh = slicer_cache.get(source, context.evaluated_depsgraph_get())
        low, high = (np.asarray(b, dtype=np.float64) for b in mesh.bounds())
        planes = self._planes(core, low, high)
        if not planes:
            raise ValueError(f"No section planes fit inside '{source.name}'")

        started = time.perf_counter()
        sections = slicer.slice(planes, section_objects.slice_options(self.thickness))
        slice_s = time.perf_counter() - started

        started = time.perf_counter()
        window_manager = context.window_manager
        window_manager.progress_begin(0, len(sections))
        created = []
        facts = []  # what was sliced, in full (float64) precision, for the command line's report
        try:
            collection = section_objects.section_collection(context.scene, source)
            for index, section in enumerate(sections):
                if not section.empty:
                    obj = section_objects.create(
                        context.scene, source, section, self.thickness, collection=collection,
                        name=f"{source.name} {self.style.title()} {index + 1:03d}")
                    created.append(obj)
                    facts.append(dict(
                        name=obj.name, origin=section.plane.origin.tolist(),
                        normal=section.plane.normal.tolist(), area=float(section.area),
                        num_outer=int(section.num_outer), num_holes=int(section.num_holes),
                        has_closed_chains=bool(section.has_closed_chains)))
                window_manager.progress_update(index + 1)
        finally:
            window_manager.progress_end()
        build_s = time.perf_counter() - started
        if not created:
            raise ValueError(f"None of the {len(planes)} planes cuts '{source.name}'")
        _select_only(context, created)
        last_run.update(source=source.name, objects=[obj.name for obj in created], sections=facts,
                        planes=len(planes), slice_s=slice_s, build_scene_s=build_s)
        skipped = len(sections) - len(created)
        self.report({'INFO'}, f"Added {len(created)} sections of '{source.name}'"
                              + (f" ({skipped} planes missed it)" if skipped else ""))
        return {'FINISHED'}


class PLANAR_SECTIONS_OT_reslice(_SectionOperator, bpy.types.Operator):
    """Slice the source again at the selected sections' current planes"""

    bl_idname = "planar_sections.reslice"
    bl_label = "Re-slice"

    @classmethod
    def poll(cls, context):
        if not native_module.available():
            if hasattr(cls, "poll_message_set"):
                cls.poll_message_set(native_module.error or "The compiled module is not loaded")
            return False
        if not any(section_objects.is_section(obj) for obj in context.selected_objects):
            if hasattr(cls, "poll_message_set"):
                cls.poll_message_set("Select one or more section objects")
            return False
        return True

    def run(self, context):
        sections = [obj for obj in context.selected_objects if section_objects.is_section(obj)]
        section_objects.reslice_many(sections, context.evaluated_depsgraph_get())
        self.report({'INFO'}, f"Re-sliced {len(sections)} section(s)")
        return {'FINISHED'}


classes = (
    PLANAR_SECTIONS_OT_add_section,
    PLANAR_SECTIONS_OT_regular_sections,
    PLANAR_SECTIONS_OT_reslice,
)


register, unregister = bpy.utils.register_classes_factory(classes)
