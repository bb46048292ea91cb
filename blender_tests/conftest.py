# SPDX-License-Identifier: GPL-3.0-or-later
"""Fixtures of the headless Blender tests (run through run_tests.py inside Blender)."""

import bpy
import pytest

import helpers

# The real-window UI tests under ui/ are Blender scripts run by ui/run_ui_tests.sh, not pytest.
collect_ignore = ["ui"]


@pytest.fixture(scope="session", autouse=True)
def addon():
    """The add-on, registered once from the source tree."""
    import planar_sections

    planar_sections.register()
    yield planar_sections
    planar_sections.unregister()


@pytest.fixture
def scene(addon):
    """An empty factory scene (and an empty slicer cache)."""
    from planar_sections import slicer_cache

    bpy.ops.wm.read_factory_settings(use_empty=True)
    slicer_cache.clear()
    yield bpy.context.scene
    slicer_cache.clear()


@pytest.fixture
def cow(scene):
    return helpers.load_mesh_object("cow")


@pytest.fixture
def camel(scene):
    return helpers.load_mesh_object("camel")


@pytest.fixture
def tmp_out(tmp_path):
    return tmp_path
