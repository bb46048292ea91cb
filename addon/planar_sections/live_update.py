# SPDX-License-Identifier: GPL-3.0-or-later
"""Live re-slicing: a depsgraph handler that re-slices section objects when they move.

A section whose transform differs from the one it was last sliced at (stored on it) is sliced
again from its source's cached Slicer (slicer_cache.py). Writing the new mesh triggers another
depsgraph update; the stored matrix makes that one a no-op, and a re-entrancy guard covers
updates raised while the handler itself runs. Geometry changes of a source mark its Slicer
dirty; loading a file, undo and redo drop the cache (names may now mean other data).
"""

import bpy
from bpy.app.handlers import persistent

from . import native_module, section_objects, slicer_cache

_busy = False
_last_error = {}


def _original(id_data):
    return getattr(id_data, "original", id_data) or id_data


@persistent
def on_depsgraph_update(scene, depsgraph):
    global _busy
    if _busy or not native_module.available():
        return
    _busy = True
    try:
        moved = []
        for update in depsgraph.updates:
            data = _original(update.id)
            if isinstance(data, bpy.types.Mesh):
                if update.is_updated_geometry:
                    slicer_cache.mark_mesh_dirty(data.name_full)
            elif isinstance(data, bpy.types.Object) and data.type == 'MESH':
                if data.planar_section.is_section:
                    if update.is_updated_transform:
                        moved.append(data)
                elif update.is_updated_geometry:
                    slicer_cache.mark_dirty(data.name_full)
        settings = getattr(scene, "planar_sections", None)
        if not moved or (settings is not None and not settings.live_update):
            return
        to_slice = [obj for obj in moved
                    if obj.planar_section.live and section_objects.matrix_changed(obj)]
        for obj in to_slice:
            try:
                section_objects.reslice(obj, depsgraph)
                _last_error.pop(obj.name_full, None)
            except Exception as exc:  # never raise inside a depsgraph handler
                message = str(exc)
                if _last_error.get(obj.name_full) != message:  # say it once, not per frame
                    print(f"Planar Sections: could not re-slice '{obj.name}': {message}")
                    _last_error[obj.name_full] = message
    finally:
        _busy = False


@persistent
def on_data_replaced(*_args):
    slicer_cache.clear()
    _last_error.clear()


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
    slicer_cache.clear()
