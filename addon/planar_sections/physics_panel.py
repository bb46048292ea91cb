# SPDX-License-Identifier: GPL-3.0-or-later
"""The Physics panel of the "Sections" sidebar tab (thesis 5.4): material, safety factor,
weights, Simulate and Live, and the result: stable or not, per-section maximum stress ratios
and the places that break."""

import bpy

from . import native_module, physics_run, physics_weights

MAX_LISTED = 8


class PLANAR_SECTIONS_PT_physics(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sections"
    bl_label = "Physics"

    def draw(self, context):
        layout = self.layout
        if not native_module.available():
            layout.label(text="Compiled module not loaded", icon='ERROR')
            return
        scene = context.scene
        settings = scene.planar_physics
        column = layout.column()
        column.use_property_split = True
        column.prop(settings, "material")
        if settings.material == 'custom':
            column.prop(settings, "limit_stress")
            column.prop(settings, "density")
        if settings.material == 'custom' or not settings.use_section_thickness:
            column.prop(settings, "thickness_mm")
        column.prop(settings, "use_section_thickness")
        column.prop(settings, "safety_factor")
        column.prop(settings, "ground_tolerance_mm")
        row = layout.row(align=True)
        row.operator("planar_sections.simulate", icon='PHYSICS')
        row.prop(settings, "live", toggle=True, icon='REC')
        row = layout.row(align=True)
        row.operator("planar_sections.add_weight", icon='EMPTY_SINGLE_ARROW')
        row.prop(settings, "show_overlay", toggle=True, icon='OVERLAY')
        active = context.active_object
        if physics_weights.is_weight(active):
            box = layout.box()
            box.use_property_split = True
            box.prop(active.planar_weight, "mass")
            box.prop(active.planar_weight, "section")
        weights = physics_weights.weights_in(scene)
        if weights:
            total = sum(w.planar_weight.mass for w in weights)
            layout.label(text=f"{len(weights)} weights, {total:g} kg", icon='EMPTY_SINGLE_ARROW')
        draw_result(layout, scene)


def draw_result(layout, scene):
    """The last result of the scene: unstable, or ratios and the places that break."""
    error = physics_run.errors.get(scene.name_full)
    if error:
        box = layout.box()
        box.alert = True
        box.label(text=f"Cannot simulate: {error}", icon='ERROR')
        return
    result = physics_run.results.get(scene.name_full)
    if result is None:
        return
    box = layout.box()
    if len(result.parts) > 1:
        sizes = ", ".join(str(len(part)) for part in result.parts[:MAX_LISTED])
        box.label(text=f"Disconnected: {len(result.parts)} separate parts ({sizes} sections)",
                  icon='ERROR')
    if not result.stable:
        box.alert = True
        box.label(text="Unstable: not simulated", icon='ERROR')
        box.label(text=result.problem)
        for title, names in (("Floating", result.floating), ("Falls over", result.tipping)):
            if names:
                box.label(text=f"{title}: {', '.join(names[:MAX_LISTED])}"
                               + (" …" if len(names) > MAX_LISTED else ""))
        return
    holds = result.max_ratio < 1.0
    box.alert = not holds
    box.label(text=physics_run.summary(result), icon='CHECKMARK' if holds else 'ERROR')
    box.label(text=f"{1000 * result.timings.get('total', 0.0):.1f} ms, "
                   f"{len(result.names)} sections, {len(result.joints)} joints")
    ranked = sorted(zip(result.names, result.max_ratios), key=lambda item: -item[1])
    column = box.column(align=True)
    column.label(text="Maximum stress / limit:")
    for name, ratio in ranked[:MAX_LISTED]:
        row = column.row()
        row.alert = ratio >= 1.0
        row.label(text=name)
        row.label(text=f"{ratio:.2f}")
    if len(ranked) > MAX_LISTED:
        column.label(text=f"… {len(ranked) - MAX_LISTED} more")
    if result.failing:
        column = box.column(align=True)
        column.alert = True
        column.label(text="Breaks at:", icon='ERROR')
        for place in result.failing[:MAX_LISTED]:
            where = f" near '{place['joint_with']}'" if place["joint_with"] else ""
            column.label(text=f"{place['section']}{where}: {place['ratio']:.2f}×")
        if len(result.failing) > MAX_LISTED:
            column.label(text=f"… {len(result.failing) - MAX_LISTED} more cross-sections")


classes = (PLANAR_SECTIONS_PT_physics,)


register, unregister = bpy.utils.register_classes_factory(classes)
