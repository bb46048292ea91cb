# SPDX-License-Identifier: GPL-3.0-or-later
"""What a section object stores (``Object.planar_section``) and the scene's settings.

The contours themselves live in the ID property ``obj["ps_contours"]`` (see section_data.py);
the plane is the object's own transform.
"""

import bpy
from bpy.props import BoolProperty, FloatProperty, FloatVectorProperty, IntProperty, PointerProperty


def _thickness_changed(self, context):
    obj = self.id_data
    if not self.is_section:  # sections without a source rebuild from their contours
        return
    from . import section_objects
    try:
        section_objects.reslice(obj, context.evaluated_depsgraph_get() if context else None)
    except Exception as exc:  # a property update must never raise into the UI
        print(f"Planar Sections: could not re-slice '{obj.name}': {exc}")


def _is_mesh(self, obj):
    return obj.type == 'MESH' and not obj.planar_section.is_section


class PLANAR_SECTIONS_PG_section(bpy.types.PropertyGroup):
    is_section: BoolProperty(
        name="Is Section", default=False,
        description="This object is a planar section; its transform is its plane")
    source: PointerProperty(
        name="Source", type=bpy.types.Object, poll=_is_mesh,
        description="The mesh object this section is sliced from")
    thickness: FloatProperty(
        name="Thickness", default=0.01, min=1e-6, soft_min=1e-4, soft_max=0.1,
        unit='LENGTH', subtype='DISTANCE', precision=4, update=_thickness_changed,
        description="Material thickness, the section solid's extent along its normal")
    area: FloatProperty(
        name="Area", default=0.0, unit='AREA', precision=6,
        description="Filled area of the section (outer contours minus holes)")
    num_outer: IntProperty(name="Outer Contours", default=0)
    num_holes: IntProperty(name="Holes", default=0)
    has_closed_chains: BoolProperty(
        name="Closed Open Chains", default=False,
        description="The source is open here: some contours were open chains and were closed")
    live: BoolProperty(
        name="Live", default=True,
        description="Re-slice the source while this section is moved or rotated")
    sliced_matrix: FloatVectorProperty(
        name="Sliced Matrix", size=16, default=[0.0] * 16,
        description="The transform (row-major) this section was last sliced at", options={'HIDDEN'})


class PLANAR_SECTIONS_PG_scene(bpy.types.PropertyGroup):
    live_update: BoolProperty(
        name="Live Re-slice", default=True,
        description="Re-slice sections while they are moved or rotated")


classes = (PLANAR_SECTIONS_PG_section, PLANAR_SECTIONS_PG_scene)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Object.planar_section = PointerProperty(type=PLANAR_SECTIONS_PG_section)
    bpy.types.Scene.planar_sections = PointerProperty(type=PLANAR_SECTIONS_PG_scene)


def unregister():
    del bpy.types.Scene.planar_sections
    del bpy.types.Object.planar_section
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
