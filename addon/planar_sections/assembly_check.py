# SPDX-License-Identifier: GPL-3.0-or-later
"""Object > Planar Sections > Check Assembly (thesis 3.1.6, 5.5.1).

For every assembly of the scene (the sections of one source; slit_display.groups) — or only
those holding a selected section — the core checks the intersection graph (sections not
connected to the rest, locked cycles with no two parallel slits and the sections whose removal
breaks them), the slits (loose joints, pairs too shallow to slot) and the stability (centre of
mass against the hull of the ground contacts, sections clamped at the ground plane). The result
is kept in ``scene.planar_assembly`` (the panel lists it) and ``scene["ps_stability"]`` (the
ground drawing), drawn by assembly_overlay.py, and reported.
"""

import traceback

import bpy
import numpy as np

from . import assembly_overlay, native_module, section_objects, slit_display

STABILITY_KEY = "ps_stability"


def _add_problem(settings, kind, message, objects=()):
    item = settings.problems.add()
    item.kind = kind
    item.message = message
    for obj in objects:
        item.objects.add().object = obj
    return item


def _extent(members):
    """Diagonal of the world bounding box of the sections' outlines."""
    points = [p for obj in members for segment in assembly_overlay.outline_segments(obj)
              for p in segment[:1]]
    return float(np.linalg.norm(np.ptp(points, axis=0))) if points else 0.0


def check_group(scene, members):
    """Check one assembly; add its problems to the scene's list. Returns (problem count,
    stability record)."""
    core = native_module.core
    settings = scene.planar_assembly
    sections = [slit_display.core_section(o) for o in members]
    thickness = [o.planar_section.thickness for o in members]
    name = lambda i: members[i].name  # noqa: E731
    count = 0
    report = core.check_assembly(sections)
    for i in report.unconnected:
        _add_problem(settings, 'UNCONNECTED',
                     f"{name(i)}: not connected to the rest", [members[i]])
        count += 1
    for cycle in report.locked_cycles:
        _add_problem(settings, 'LOCKED_CYCLE',
                     "Locked cycle: " + " - ".join(name(i) for i in cycle),
                     [members[i] for i in cycle])
        count += 1
    for i in report.suggested_removals:
        _add_problem(settings, 'REMOVAL', f"Remove {name(i)} to break the locked cycles",
                     [members[i]])
    if report.cycles_truncated:
        _add_problem(settings, 'WARNING', "Too many cycles: only the first ones were checked")
    options = slit_display.slit_options(scene) if settings else core.SlitOptions()
    for warning in core.cut_slits(sections, thickness, options).warnings:
        _add_problem(settings, 'WARNING', warning)
    stability = None
    try:
        result = core.check_stability(
            sections, thickness, ground_height=0.0 if settings.ground_at_zero else None,
            contact_tolerance=settings.contact_tolerance * _extent(members))
    except core.Error as exc:  # nothing above the ground
        _add_problem(settings, 'FLOATING', str(exc).replace("check_stability: ", ""), members)
        return count + 1, None
    stability = {
        "stable": bool(result.stable),
        "verdict": result.verdict,
        "ground_height": float(result.ground_height),
        "hull": [float(v) for v in result.hull.ravel()],
        "contacts": [float(v) for v in result.contacts.ravel()],
        "center_of_mass": [float(v) for v in result.center_of_mass],
        "center_on_ground": [float(v) for v in result.center_on_ground],
        "margin": float(result.margin),
        "sections": [o.name for o in members],
    }
    if not result.stable:
        kind = 'FLOATING' if result.verdict.startswith("floating") else 'UNSTABLE'
        _add_problem(settings, kind, result.verdict.capitalize(), members)
        count += 1
    below = [members[i] for i in result.below_ground]
    if below:
        _add_problem(settings, 'WARNING',
                     f"{len(below)} section(s) reach below the ground: cut at the ground plane",
                     below)
    return count, stability


def check_scene(scene, only=None):
    """Check the scene's assemblies (those holding an object of ``only``, when given). Returns
    (number of sections, number of problems, [stability records])."""
    settings = scene.planar_assembly
    settings.problems.clear()
    settings.active_problem = -1
    groups = list(slit_display.groups(scene).values())
    if only:
        wanted = {o.name_full for o in only}
        groups = [g for g in groups if any(o.name_full in wanted for o in g)] or groups
    num_sections = sum(len(g) for g in groups)
    problems, records = 0, []
    for members in groups:
        count, stability = check_group(scene, members)
        problems += count
        if stability is not None:
            records.append(stability)
    stable = all(r["stable"] for r in records) and len(records) == len(groups)
    verdicts = "; ".join(r["verdict"] for r in records)
    if problems == 0:
        _add_problem(settings, 'OK', f"{num_sections} sections: connected, assemblable, stable")
    settings.summary = (f"{num_sections} sections, {problems} problem(s)"
                        + ("" if stable else " (unstable)"))
    settings.checked = True
    scene[STABILITY_KEY] = records
    return num_sections, problems, records, verdicts


class PLANAR_SECTIONS_OT_check_assembly(bpy.types.Operator):
    """Check that the sections can be assembled and stand: connectedness, locked cycles (with
    a section to remove), loose joints, centre of mass against the ground contacts"""
    bl_idname = "planar_sections.check_assembly"
    bl_label = "Check Assembly"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        if not native_module.available():
            cls.poll_message_set(native_module.error or "The compiled module is not loaded")
            return False
        if context.scene is None or not any(section_objects.is_section(o)
                                            for o in context.scene.objects):
            cls.poll_message_set("The scene has no section objects")
            return False
        return True

    def execute(self, context):
        try:
            selected = [o for o in context.selected_objects if section_objects.is_section(o)]
            num, problems, records, verdicts = check_scene(context.scene, selected)
        except (ValueError, TypeError) as exc:
            self.report({'ERROR'}, str(exc))
            return {'CANCELLED'}
        except Exception as exc:  # a bug: keep the trace in the console
            traceback.print_exc()
            self.report({'ERROR'}, f"Planar Sections failed: {exc}")
            return {'CANCELLED'}
        settings = context.scene.planar_assembly
        if problems:
            details = "; ".join(p.message for p in settings.problems if p.kind != 'REMOVAL')
            self.report({'WARNING'}, f"{settings.summary}: {details}")
        else:
            self.report({'INFO'}, f"{settings.summary}: {verdicts}")
        for area in getattr(context.screen, "areas", ()):
            if area.type == 'VIEW_3D':
                area.tag_redraw()
        return {'FINISHED'}


classes = (PLANAR_SECTIONS_OT_check_assembly,)


register, unregister = bpy.utils.register_classes_factory(classes)
