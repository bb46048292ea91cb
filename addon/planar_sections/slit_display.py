# SPDX-License-Identifier: GPL-3.0-or-later
"""Slits on the section solids in the viewport (thesis 3.1.6, Figure 3.3; 5.5.2).

With the scene's *Slits* switch on, every section object's mesh is its **slotted** solid: its
outline minus the slit rectangles of every partner it meets, extruded. The stored contours
(``obj["ps_contours"]``) stay the unslotted outline; cut sheets and the assembly checks read
those.

Sections form one assembly per source object (sourceless, imported sections: per collection).
Slits depend on a pair of sections only, so they are cached per pair. When sections change
(``section_objects.apply`` reports every re-slice here), only the pairs involving them are
recomputed, with the core's ``cut_slits`` on the two sections, and only the sections whose slit
set changed (the moved ones and their old and new partners) are rebuilt; a deleted section's
partners lose its slits; a depsgraph handler
does it after the live re-slice handler, so dragging stays interactive. The first time an
assembly is seen, all of it is slit in one core call.
"""

import bpy
import numpy as np
from bpy.app.handlers import persistent

from . import mesh_transfer, native_module, section_objects

SLOTTED_KEY = "ps_slotted"

_pending = {}      # name_full -> True: re-sliced since the slits were last updated
_sections = {}     # name_full -> core Section (contours, plane) of the object's current state
_rects = {}        # name_full -> {partner name_full: [rectangle (k,2) arrays cut into it]}
_known = set()     # names whose pairs are all current
_busy = False


def settings(scene):
    return getattr(scene, "planar_assembly", None)


def enabled(scene):
    s = settings(scene)
    return s is not None and s.show_slits


def note_applied(obj, section):
    """Called by section_objects.apply(): ``obj`` now holds ``section`` (a fresh slice). The
    slits are cut from what the object stores (its single-precision transform and its
    contours), as the cut sheets are, so the viewport shows exactly what will be cut."""
    _pending[obj.name_full] = True
    _sections.pop(obj.name_full, None)
    if SLOTTED_KEY in obj:  # apply() wrote the plain solid
        del obj[SLOTTED_KEY]


def clear():
    """Forget every cache (file load, undo): names may now mean other objects."""
    _pending.clear()
    _sections.clear()
    _rects.clear()
    _known.clear()


def group_key(obj):
    """Sections of one source form one assembly; sourceless ones, one per collection."""
    source = obj.planar_section.source
    if source is not None:
        return "source:" + source.name_full
    collections = obj.users_collection
    return "collection:" + (collections[0].name_full if collections else "")


def groups(scene):
    """{key: [section objects sorted by name]} of the scene's visible section objects."""
    out = {}
    for obj in scene.objects:
        if section_objects.is_section(obj):  # empty ones too: they are unconnected
            out.setdefault(group_key(obj), []).append(obj)
    for members in out.values():
        members.sort(key=lambda o: o.name_full)
    return out


def contour_rings(obj):
    return [np.ascontiguousarray(np.asarray(r["points"], dtype=np.float64).reshape(-1, 2))
            for r in obj.get(section_objects.CONTOURS_KEY) or []]


def core_section(obj):
    """The object's core Section (plane = its transform, contours = ps_contours), cached."""
    section = _sections.get(obj.name_full)
    if section is None:
        options = section_objects.slice_options(obj.planar_section.thickness)
        options.build_solid = False
        section = native_module.core.build_section(section_objects.plane_of(obj),
                                                   contour_rings(obj), options)
        _sections[obj.name_full] = section
    return section


def slit_options(scene):
    options = native_module.core.SlitOptions()
    options.clearance = float(settings(scene).slit_clearance)
    options.build_solids = False
    return options


def _bounding_sphere(obj):
    rings = [r for r in contour_rings(obj) if len(r)]
    if not rings:
        return None
    points = np.vstack(rings)
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre2 = (lo + hi) / 2
    matrix = np.array(obj.matrix_world, dtype=np.float64)
    centre = matrix[:3, :3] @ np.array([centre2[0], centre2[1], 0.0]) + matrix[:3, 3]
    radius = float(np.linalg.norm(hi - lo) / 2)
    return centre, radius


def _may_touch(a, b):
    sa, sb = _bounding_sphere(a), _bounding_sphere(b)
    if sa is None or sb is None:
        return False
    return np.linalg.norm(sa[0] - sb[0]) <= sa[1] + sb[1] + 1e-9


def _cut_pair(scene, a, b):
    """Slits of the pair (a before b in the group's order) into _rects."""
    core = native_module.core
    thickness = [a.planar_section.thickness, b.planar_section.thickness]
    result = core.cut_slits([core_section(a), core_section(b)], thickness, slit_options(scene))
    names = (a.name_full, b.name_full)
    for slit in result.slits:
        own, partner = names[slit.section], names[slit.partner]
        _rects.setdefault(own, {}).setdefault(partner, []).append(np.array(slit.rectangle))


def _write_solid(obj, vertices, triangles, slotted):
    mesh_transfer.set_mesh_arrays(obj.data, vertices, triangles)
    if slotted:
        obj[SLOTTED_KEY] = True
    elif SLOTTED_KEY in obj:
        del obj[SLOTTED_KEY]


def rebuild(obj):
    """Give ``obj`` the solid of its outline minus the slits of all its partners."""
    core = native_module.core
    cutters = [r for rects in _rects.get(obj.name_full, {}).values() for r in rects]
    rings = contour_rings(obj)
    if cutters:
        rings = [np.ascontiguousarray(r) for r in core.region_difference(rings, cutters)]
    result = core.build_section(section_objects.plane_of(obj), rings,
                                section_objects.slice_options(obj.planar_section.thickness))
    _write_solid(obj, result.solid_vertices, result.solid_triangles, bool(cutters))


def slit_group(scene, members):
    """Slit a whole assembly in one core call (first sight, clearance changed, toggled on)."""
    core = native_module.core
    names = [o.name_full for o in members]
    for name in names:
        _rects.pop(name, None)
    options = slit_options(scene)
    options.build_solids = True
    result = core.cut_slits([core_section(o) for o in members],
                            [o.planar_section.thickness for o in members], options)
    for slit in result.slits:
        own, partner = names[slit.section], names[slit.partner]
        _rects.setdefault(own, {}).setdefault(partner, []).append(np.array(slit.rectangle))
    for obj, part in zip(members, result.parts):
        slotted = bool(_rects.get(obj.name_full))
        if slotted:
            _write_solid(obj, part.solid_vertices, part.solid_triangles, True)
        elif SLOTTED_KEY in obj:
            rebuild(obj)
    _known.update(names)
    return result


def update_changed(scene, members, changed):
    """Recompute only the pairs involving ``changed`` (objects of ``members``) and rebuild the
    sections whose slits changed. Returns the rebuilt objects."""
    order = {o.name_full: i for i, o in enumerate(members)}
    changed_names = {o.name_full for o in changed}
    affected = set(changed_names)
    for name in changed_names:
        _rects.pop(name, None)
    for other in members:  # partners deleted or moved to another assembly
        slits = _rects.get(other.name_full)
        if slits and any(p not in order for p in slits):
            for partner in [p for p in slits if p not in order]:
                del slits[partner]
            affected.add(other.name_full)
    for other in members:
        slits = _rects.get(other.name_full)
        if slits:
            for name in changed_names:
                if slits.pop(name, None):
                    affected.add(other.name_full)
    done = set()
    for obj in changed:
        for other in members:
            if other is obj or (other.name_full, obj.name_full) in done:
                continue
            done.add((obj.name_full, other.name_full))
            if not _may_touch(obj, other):
                continue
            a, b = sorted((obj, other), key=lambda o: order[o.name_full])
            _cut_pair(scene, a, b)
            if _rects.get(other.name_full, {}).get(obj.name_full):
                affected.add(other.name_full)
    # A moved section without slits already has its plain solid (apply() wrote it).
    rebuilt = [o for o in members if o.name_full in affected
               and (o.name_full not in changed_names or _rects.get(o.name_full))]
    for obj in rebuilt:
        rebuild(obj)
    return rebuilt


def process(scene):
    """Bring the slotted solids of the scene up to date with the pending changes."""
    if not _pending:
        return
    pending = dict(_pending)
    _pending.clear()
    if not enabled(scene) or not native_module.available():
        return
    for members in groups(scene).values():
        changed = [o for o in members if o.name_full in pending]
        if not changed:
            continue
        if any(o.name_full not in _known for o in members):
            slit_group(scene, members)
        else:
            update_changed(scene, members, changed)


def refresh_all(scene):
    """Slit every assembly of the scene from scratch, or restore plain solids when off."""
    _known.clear()
    _rects.clear()
    _pending.clear()
    for members in groups(scene).values():
        if enabled(scene):
            slit_group(scene, members)
        else:
            for obj in members:
                if SLOTTED_KEY in obj:
                    rebuild(obj)


def note_removed(scene):
    """Sections deleted from the scene since the slits were cut: their partners are rebuilt
    without their slits (marked pending). Returns whether any was found."""
    gone = [name for name in _known if scene.objects.get(name) is None]
    for name in gone:
        _known.discard(name)
        _rects.pop(name, None)
        _sections.pop(name, None)
        for partner, slits in _rects.items():
            if slits.pop(name, None) is not None and scene.objects.get(partner) is not None:
                _pending[partner] = True
    return bool(gone)


@persistent
def on_depsgraph_update(scene, _depsgraph):
    global _busy
    if _busy or not (_pending or any(scene.objects.get(n) is None for n in _known)):
        return
    _busy = True
    try:
        note_removed(scene)
        process(scene)
    except Exception as exc:  # never raise inside a depsgraph handler
        print(f"Planar Sections: could not update the slits: {exc}")
    finally:
        _busy = False


@persistent
def on_data_replaced(*_args):
    clear()


_HANDLERS = (
    (bpy.app.handlers.depsgraph_update_post, on_depsgraph_update),
    (bpy.app.handlers.load_post, on_data_replaced),
    (bpy.app.handlers.undo_post, on_data_replaced),
    (bpy.app.handlers.redo_post, on_data_replaced),
)


def register():
    for handlers, function in _HANDLERS:
        if function not in handlers:
            handlers.append(function)


def unregister():
    for handlers, function in _HANDLERS:
        if function in handlers:
            handlers.remove(function)
    clear()
