# SPDX-License-Identifier: GPL-3.0-or-later
"""Running the physics on a scene (thesis 5.4): the section objects become plates (their
transform is their plane, their stored contours the outline; sliced or imported, with or
without a source), the weight empties become loads, Scene > Gravity pulls, and the scene's unit
scale maps scene units to metres. "Simulate" runs it once; with "Live" on, a depsgraph handler
runs it again whenever a section or a weight changed (after live re-slicing, which runs first).
Results stay in memory, per scene (they are drawn by physics_overlay.py, listed by the panel).
"""

import time

import bpy
import numpy as np
from bpy.app.handlers import persistent

from . import native_module, physics_model, physics_weights, section_objects

results = {}   # scene name -> PhysicsResult
errors = {}    # scene name -> message of the last run that could not simulate
_cache = physics_model.PlateCache()
_busy = False


def unit_scale(scene):
    """Metres per scene unit."""
    settings = scene.unit_settings
    return settings.scale_length if settings.system != 'NONE' and settings.scale_length > 0 else 1.0


def _frame(obj):
    m = obj.matrix_world.normalized()
    return tuple(m.col[3].xyz), tuple(m.col[2].xyz), tuple(m.col[0].xyz)


def scene_plates(scene):
    """(objects, PlateInputs) of the scene's visible section objects that have an outline."""
    objects, plates = [], []
    for obj in physics_weights.scene_sections(scene):
        if obj.hide_get() or obj.planar_section.area <= 0.0:
            continue
        rings = physics_weights.section_rings(obj)
        if not rings:
            continue
        origin, normal, x_axis = _frame(obj)
        objects.append(obj)
        plates.append(physics_model.PlateInput(obj.name, origin, normal, x_axis, rings,
                                               obj.planar_section.thickness))
    return objects, plates


def scene_loads(scene, objects):
    """LoadInputs of the scene's weights: on their section (or the nearest one), at their
    point projected onto that section."""
    index = {obj.name_full: i for i, obj in enumerate(objects)}
    loads = []
    for weight in physics_weights.weights_in(scene):
        point = weight.matrix_world.translation
        target = weight.planar_weight.section
        if target is None or target.name_full not in index:
            target, point, _ = physics_weights.snap_to_sections(objects, point)
            if target is None:
                continue
        else:  # onto its section's filled outline (a weight dragged off it stays on its edge)
            _, point, _ = physics_weights.snap_to_sections([target], point)
        loads.append(physics_model.LoadInput(index[target.name_full], tuple(point),
                                             float(weight.planar_weight.mass), weight.name))
    return loads


def scene_material(settings, plates, scale):
    core = native_module.core
    if settings.material == 'custom':
        mat = physics_model.material(core, 'custom', settings.limit_stress * 1e6, settings.density,
                                     settings.thickness_mm * 1e-3)
    else:
        mat = physics_model.material(core, settings.material)
    if settings.use_section_thickness and plates:
        thickness = float(np.median([p.thickness for p in plates])) * scale
        mat = physics_model.material(core, mat.name, mat.limit_stress, mat.density, thickness)
    return mat


def run(scene):
    """Simulate the scene; stores and returns the PhysicsResult. Raises PhysicsError (stored in
    ``errors`` too) when there is nothing to simulate or the settings are invalid."""
    key = scene.name_full
    try:
        if not native_module.available():
            raise physics_model.PhysicsError(native_module.error or "the compiled module is not loaded")
        started = time.perf_counter()
        settings = scene.planar_physics
        scale = unit_scale(scene)
        objects, plates = scene_plates(scene)
        loads = scene_loads(scene, objects)
        mat = scene_material(settings, plates, scale)
        gather_s = time.perf_counter() - started
        result = physics_model.simulate(
            native_module.core, plates, loads, mat, unit_scale=scale,
            gravity=tuple(scene.gravity), safety_factor=settings.safety_factor, cache=_cache,
            ground_tolerance=settings.ground_tolerance_mm * 1e-3)
    except physics_model.PhysicsError as exc:
        results.pop(key, None)
        errors[key] = str(exc)
        raise
    result.timings["gather"] = gather_s
    result.timings["total"] += gather_s
    results[key] = result
    errors.pop(key, None)
    return result


def summary(result):
    """One line for the artist."""
    if not result.stable:
        return f"Unstable: {result.problem}"
    if len(result.parts) > 1:
        prefix = f"{len(result.parts)} separate parts; "
        return prefix + _stress_summary(result)
    return _stress_summary(result)


def _stress_summary(result):
    if result.max_ratio >= 1.0:
        return (f"Breaks: {len(result.failing)} cross-sections over the limit "
                f"(max {result.max_ratio:.2f}× in '{result.failing[0]['section']}')")
    return f"Holds: the worst cross-section is at {result.max_ratio:.2f} of the limit"


def tag_redraw():
    wm = bpy.context.window_manager
    for window in getattr(wm, "windows", []):
        for area in window.screen.areas:
            if area.type == 'VIEW_3D':
                area.tag_redraw()


def rerun_if_live(scene):
    """Run again when the scene's Live toggle is on (property updates, the handler)."""
    global _busy
    if scene is None or _busy or not scene.planar_physics.live:
        return
    _busy = True
    try:
        run(scene)
    except (physics_model.PhysicsError, ValueError):
        pass  # kept in errors[], shown by the panel
    finally:
        _busy = False
    tag_redraw()


def _relevant(update):
    data = getattr(update.id, "original", update.id) or update.id
    if isinstance(data, bpy.types.Object):
        return section_objects.is_section(data) or physics_weights.is_weight(data)
    return False


@persistent
def on_depsgraph_update(scene, depsgraph):
    settings = getattr(scene, "planar_physics", None)
    if settings is None or not settings.live or _busy:
        return
    if any(_relevant(update) for update in depsgraph.updates):
        rerun_if_live(scene)


@persistent
def on_data_replaced(*_args):
    results.clear()
    errors.clear()
    _cache.clear()


@persistent
def on_undo_redo(scene, *_args):
    """After undo/redo the scene may differ from the last result: run again when Live is on,
    otherwise drop the stale result."""
    scene = scene if isinstance(scene, bpy.types.Scene) else bpy.context.scene
    if scene is None:
        return
    if getattr(scene, "planar_physics", None) is not None and scene.planar_physics.live:
        rerun_if_live(scene)
    else:
        results.pop(scene.name_full, None)
        errors.pop(scene.name_full, None)


class PLANAR_SECTIONS_OT_simulate(bpy.types.Operator):
    """Simulate the sections under gravity and their weights: will it stand, will it hold?"""

    bl_idname = "planar_sections.simulate"
    bl_label = "Simulate"
    bl_options = {'REGISTER'}  # changes no Blender data: an undo step would undo nothing

    @classmethod
    def poll(cls, context):
        if not native_module.available():
            cls.poll_message_set(native_module.error or "The compiled module is not loaded")
            return False
        if not physics_weights.scene_sections(context.scene):
            cls.poll_message_set("There are no sections to simulate")
            return False
        return True

    def execute(self, context):
        try:
            result = run(context.scene)
        except physics_model.PhysicsError as exc:
            self.report({'ERROR'}, f"Cannot simulate: {exc}")
            return {'CANCELLED'}
        tag_redraw()
        self.report({'INFO'} if result.holds else {'WARNING'}, summary(result))
        return {'FINISHED'}


class PLANAR_SECTIONS_OT_clear_physics(bpy.types.Operator):
    """Forget the simulation result (and its viewport overlay)"""

    bl_idname = "planar_sections.clear_physics"
    bl_label = "Clear Result"
    bl_options = {'REGISTER'}

    @classmethod
    def poll(cls, context):
        return context.scene.name_full in results or context.scene.name_full in errors

    def execute(self, context):
        results.pop(context.scene.name_full, None)
        errors.pop(context.scene.name_full, None)
        tag_redraw()
        return {'FINISHED'}


classes = (PLANAR_SECTIONS_OT_simulate, PLANAR_SECTIONS_OT_clear_physics)
_HANDLERS = (
    (bpy.app.handlers.depsgraph_update_post, on_depsgraph_update),
    (bpy.app.handlers.load_post, on_data_replaced),
    (bpy.app.handlers.undo_post, on_undo_redo),
    (bpy.app.handlers.redo_post, on_undo_redo),
)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    for handlers, function in _HANDLERS:
        if function not in handlers:
            handlers.append(function)


def unregister():
    for handlers, function in _HANDLERS:
        if function in handlers:
            handlers.remove(function)
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
    on_data_replaced()
