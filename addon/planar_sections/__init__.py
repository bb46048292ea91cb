# SPDX-License-Identifier: GPL-3.0-or-later
"""Planar Sections: slice a model into flat, interlocking sections.

This file stays importable without Blender (no ``bpy`` at import time) so that the compiled
module can be imported as ``planar_sections._core`` by plain Python tests; everything that
needs ``bpy`` is imported inside :func:`register`.
"""

bl_info = {
    "name": "Planar Sections",
    "author": "Planar Sections contributors",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > Sections, and Object > Planar Sections",
    "description": "Slice a model into planar sections (flat slices with thickness)",
    "category": "Object",
}

__version__ = "0.1.0"

# Sub-modules with bpy classes, registered in this order and unregistered in reverse.
_MODULE_NAMES = ("properties", "operators", "panels", "menus", "live_update")
# Optional sub-modules written separately: registered when present, never fatal.
_OPTIONAL_MODULE_NAMES = ("gizmos", "flatfab_import", "sheet_objects",
                          # issue 4: slits on the solids, assembly checks (in this order)
                          "assembly_properties", "slit_display", "assembly_check",
                          "assembly_overlay", "assembly_panel")
# issue 5: physics (weights, simulation, stress overlay, Physics panel)
_OPTIONAL_MODULE_NAMES += ("physics_addon",)
# issue 3: Generate Minimal Sections (operator and its panel)
_OPTIONAL_MODULE_NAMES += ("mps_operator",)
_OPTIONAL_MODULE_NAMES += ("scanimation_operator",)  # issue 6: scanimations (thesis 7.4)
_OPTIONAL_MODULE_NAMES += ("polypostor_operator",)  # issue 6: poly-postors (thesis 7.6)

_registered = []


def _optional_module(name):
    import importlib
    import importlib.util
    import traceback

    if importlib.util.find_spec(f"{__name__}.{name}") is None:
        return None
    try:
        return importlib.import_module(f"{__name__}.{name}")
    except Exception:  # an optional part must never stop the add-on from loading
        print(f"Planar Sections: the optional module '{name}' failed to import:")
        traceback.print_exc()
        return None


def register():
    import importlib
    import traceback

    from . import native_module

    native_module.load()
    if native_module.error:
        print(f"Planar Sections: {native_module.error}")

    for name in _MODULE_NAMES:
        module = importlib.import_module(f"{__name__}.{name}")
        module.register()
        _registered.append(module)
    for name in _OPTIONAL_MODULE_NAMES:
        module = _optional_module(name)
        if module is None:
            continue
        try:
            module.register()
        except Exception:
            print(f"Planar Sections: the optional module '{name}' failed to register:")
            traceback.print_exc()
            continue
        _registered.append(module)


def unregister():
    while _registered:
        module = _registered.pop()
        module.unregister()
