# SPDX-License-Identifier: GPL-3.0-or-later
"""Registers the physics parts of the add-on (issue 5, thesis 5.4) in order: properties,
weights, simulation, viewport overlay, panel."""

import importlib

_PARTS = ("physics_props", "physics_weights", "physics_run", "physics_overlay", "physics_panel")
_registered = []


def register():
    for name in _PARTS:
        module = importlib.import_module(f"{__package__}.{name}")
        module.register()
        _registered.append(module)


def unregister():
    while _registered:
        _registered.pop().unregister()
