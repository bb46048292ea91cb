# SPDX-License-Identifier: GPL-3.0-or-later
"""What the physics stores (thesis 5.4): the scene's settings (``Scene.planar_physics``: material,
safety factor, live) and a weight's mass (``Object.planar_weight``, on an empty)."""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, PointerProperty

# The core's presets (docs/physics.md), plus values of one's own.
MATERIALS = (
    ('acrylic', "Acrylic", "Cast PMMA, 1/8 inch: 65 MPa, 1190 kg/m³"),
    ('birch_plywood', "Birch Plywood", "Laser plywood, 1/8 inch: 40 MPa, 680 kg/m³"),
    ('mdf', "MDF", "3 mm MDF: 20 MPa, 750 kg/m³"),
    ('cardboard', "Cardboard", "2 mm greyboard: 5 MPa, 700 kg/m³"),
    ('custom', "Custom", "Limit stress, density and thickness given below"),
)


def _rerun(self, context):
    from . import physics_run
    physics_run.rerun_if_live(context.scene if context else None)


def _is_section(self, obj):
    return obj.type == 'MESH' and obj.planar_section.is_section


class PLANAR_SECTIONS_PG_physics(bpy.types.PropertyGroup):
    material: EnumProperty(name="Material", items=MATERIALS, default='acrylic', update=_rerun,
                           description="Sheet material the sections are cut from")
    limit_stress: FloatProperty(
        name="Limit Stress (MPa)", default=65.0, min=1e-3, soft_max=500.0, update=_rerun,
        description="Custom material: the bending stress at which the sheet breaks")
    density: FloatProperty(name="Density (kg/m³)", default=1190.0, min=1e-3, soft_max=5000.0,
                           update=_rerun, description="Custom material: density")
    thickness_mm: FloatProperty(name="Thickness (mm)", default=3.175, min=1e-3, soft_max=50.0,
                                update=_rerun, description="Custom material: sheet thickness")
    use_section_thickness: BoolProperty(
        name="Thickness from Sections", default=True, update=_rerun,
        description="Use the sections' own thickness (through the unit scale) instead of the "
                    "material's")
    safety_factor: FloatProperty(
        name="Safety Factor", default=1.0, min=1.0, soft_max=10.0, update=_rerun,
        description="The stress limit is divided by this: ratios are against limit / factor")
    ground_tolerance_mm: FloatProperty(
        name="Ground Tolerance (mm)", default=1.0, min=0.0, soft_max=20.0, update=_rerun,
        description="Outline points this close to the lowest point rest on the ground")
    live: BoolProperty(name="Live", default=False, update=_rerun,
                       description="Simulate again whenever a section or weight changes")
    show_overlay: BoolProperty(name="Show Stress", default=True,
                               description="Draw the stressed cross-sections in the viewport")


class PLANAR_SECTIONS_PG_weight(bpy.types.PropertyGroup):
    is_weight: BoolProperty(name="Is Weight", default=False,
                            description="This empty is a load of the physical simulation")
    mass: FloatProperty(name="Mass (kg)", default=0.5, min=0.0, soft_max=100.0, precision=3,
                        update=_rerun, description="The weight's mass; gravity pulls on it")
    section: PointerProperty(name="Section", type=bpy.types.Object, poll=_is_section,
                             update=_rerun, description="The section the weight rests on")


classes = (PLANAR_SECTIONS_PG_physics, PLANAR_SECTIONS_PG_weight)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.planar_physics = PointerProperty(type=PLANAR_SECTIONS_PG_physics)
    bpy.types.Object.planar_weight = PointerProperty(type=PLANAR_SECTIONS_PG_weight)


def unregister():
    del bpy.types.Object.planar_weight
    del bpy.types.Scene.planar_physics
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
