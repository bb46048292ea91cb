# SPDX-License-Identifier: GPL-3.0-or-later
"""The scene's assembly settings and the last Check Assembly result (``scene.planar_assembly``):
the Slits switch and clearance (slit_display.py), the ground plane of the stability check, and
the problems found, listed in the panel and drawn by assembly_overlay.py (thesis 3.1.6, 5.5.1).
"""

import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty,
                       IntProperty, PointerProperty, StringProperty)


def _slits_changed(self, context):
    from . import slit_display
    try:
        slit_display.refresh_all(context.scene)
    except Exception as exc:  # a property update must never raise into the UI
        print(f"Planar Sections: could not update the slits: {exc}")


def _select_problem(self, context):
    """Clicking a problem in the panel's list selects its sections."""
    if not 0 <= self.active_problem < len(self.problems):
        return
    objects = [ref.object for ref in self.problems[self.active_problem].objects
               if ref.object is not None and ref.object.name in context.view_layer.objects]
    if not objects:
        return
    for obj in context.view_layer.objects:
        if obj.select_get():
            obj.select_set(False)
    for obj in objects:
        obj.select_set(True)
    context.view_layer.objects.active = objects[0]


PROBLEM_KINDS = [
    ('UNCONNECTED', "Unconnected", "Not connected to the rest through the intersection graph"),
    ('LOCKED_CYCLE', "Locked Cycle", "A cycle without two parallel slits: cannot be assembled"),
    ('REMOVAL', "Suggested Removal", "Removing this section breaks locked cycles"),
    ('UNSTABLE', "Unstable", "The centre of mass lies outside the ground contacts' hull"),
    ('FLOATING', "Floating", "Does not touch the ground"),
    ('WARNING', "Warning", "A loose joint or a pair too shallow to slot"),
    ('OK', "OK", "No problem found"),
]


class PLANAR_SECTIONS_PG_object_ref(bpy.types.PropertyGroup):
    object: PointerProperty(type=bpy.types.Object)


class PLANAR_SECTIONS_PG_assembly_problem(bpy.types.PropertyGroup):
    kind: EnumProperty(items=PROBLEM_KINDS, name="Kind")
    message: StringProperty(name="Message")
    objects: CollectionProperty(type=PLANAR_SECTIONS_PG_object_ref)


class PLANAR_SECTIONS_PG_assembly(bpy.types.PropertyGroup):
    show_slits: BoolProperty(
        name="Slits", default=True, update=_slits_changed,
        description="Cut the slits of every intersecting pair into the section solids "
                    "(thesis 3.1.6); they follow the sections as they move")
    slit_clearance: FloatProperty(
        name="Clearance", default=0.0, min=0.0, soft_max=0.005, unit='LENGTH', precision=4,
        update=_slits_changed,
        description="Added to every slit's width (the partner's thickness)")
    show_overlay: BoolProperty(
        name="Show Problems", default=True,
        description="Draw the last Check Assembly result in the 3D view")
    ground_at_zero: BoolProperty(
        name="Ground at Z = 0", default=False,
        description="The ground plane is Z = 0 (otherwise the lowest point of the assembly)")
    contact_tolerance: FloatProperty(
        name="Contact Tolerance", default=0.01, min=0.0, max=0.5, subtype='FACTOR',
        description="Points this close to the ground (a fraction of the assembly's size) touch "
                    "it: the feet of a sliced model are rarely at exactly the same height")
    checked: BoolProperty(default=False, options={'HIDDEN'})
    summary: StringProperty(name="Summary")
    problems: CollectionProperty(type=PLANAR_SECTIONS_PG_assembly_problem)
    active_problem: IntProperty(default=0, update=_select_problem)


classes = (PLANAR_SECTIONS_PG_object_ref, PLANAR_SECTIONS_PG_assembly_problem,
           PLANAR_SECTIONS_PG_assembly)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.planar_assembly = PointerProperty(type=PLANAR_SECTIONS_PG_assembly)


def unregister():
    del bpy.types.Scene.planar_assembly
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
