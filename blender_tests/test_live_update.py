# SPDX-License-Identifier: GPL-3.0-or-later
"""Moving or rotating a section object re-slices its source (depsgraph handler)."""

import json
import math
import os
import statistics
import time

import bpy
import numpy as np
import pytest
from mathutils import Matrix, Vector

import helpers


def add_z_section(thickness=0.01):
    bpy.ops.planar_sections.add_section(orientation='Z', thickness=thickness)
    return helpers.sections_in_scene()[0]


def assert_matches_fresh_slice(obj, source):
    fresh = helpers.fresh_section(source, obj.matrix_world, obj.planar_section.thickness)
    assert obj.planar_section.area == pytest.approx(fresh.area, rel=1e-6)
    assert obj.planar_section.num_outer == fresh.num_outer
    assert obj.planar_section.num_holes == fresh.num_holes
    assert len(obj["ps_contours"]) == len(fresh.contours)
    np.testing.assert_allclose(helpers.local_vertices(obj), fresh.solid_vertices, atol=1e-5)
    assert len(obj.data.polygons) == len(fresh.solid_triangles)


def test_moving_a_section_reslices_it(camel):
    obj = add_z_section()
    before_area = obj.planar_section.area
    before_contours = [list(c["points"]) for c in obj["ps_contours"]]
    obj.location.z += 0.15
    bpy.context.view_layer.update()
    assert obj.planar_section.area != pytest.approx(before_area, rel=1e-3)
    assert [list(c["points"]) for c in obj["ps_contours"]] != before_contours
    assert_matches_fresh_slice(obj, camel)
    helpers.assert_closed_solid(obj, 0.01)


def test_rotating_a_section_reslices_it(camel):
    obj = add_z_section()
    before_area = obj.planar_section.area
    obj.rotation_euler.rotate_axis('X', math.radians(60))
    bpy.context.view_layer.update()
    np.testing.assert_allclose(np.array(obj.matrix_world)[:3, 2],
                               (0, -math.sin(math.radians(60)), math.cos(math.radians(60))), atol=1e-6)
    assert obj.planar_section.area != pytest.approx(before_area, rel=1e-3)
    assert_matches_fresh_slice(obj, camel)


def test_setting_matrix_world_reslices(camel):
    obj = add_z_section()
    obj.matrix_world = Matrix.Translation(obj.matrix_world.translation + Vector((0.05, 0, 0))) \
        @ Matrix.Rotation(math.radians(90), 4, 'Y')
    bpy.context.view_layer.update()
    np.testing.assert_allclose(np.array(obj.matrix_world)[:3, 2], (1, 0, 0), atol=1e-6)
    assert_matches_fresh_slice(obj, camel)


def test_scale_is_reset(camel):
    obj = add_z_section(thickness=0.02)
    obj.scale = (2.0, 3.0, 4.0)
    bpy.context.view_layer.update()
    np.testing.assert_allclose(obj.matrix_world.to_scale(), (1, 1, 1), atol=1e-6)
    helpers.assert_closed_solid(obj, 0.02)
    assert_matches_fresh_slice(obj, camel)


def test_moving_out_of_the_mesh_keeps_the_object(camel):
    obj = add_z_section()
    obj.location.z += 100.0
    bpy.context.view_layer.update()
    assert obj.planar_section.area == 0.0
    assert len(obj.data.polygons) == 0
    obj.location.z -= 100.0
    bpy.context.view_layer.update()
    assert obj.planar_section.area > 0
    assert_matches_fresh_slice(obj, camel)


def test_changing_the_thickness_rebuilds_the_solid(camel):
    obj = add_z_section(thickness=0.01)
    obj.planar_section.thickness = 0.04
    helpers.assert_closed_solid(obj, 0.04)


def test_live_off_then_reslice_operator(camel):
    obj = add_z_section()
    before_area = obj.planar_section.area
    obj.planar_section.live = False
    obj.location.z += 0.15
    bpy.context.view_layer.update()
    assert obj.planar_section.area == pytest.approx(before_area)  # not re-sliced
    helpers.make_active(obj)
    assert bpy.ops.planar_sections.reslice() == {'FINISHED'}
    assert obj.planar_section.area != pytest.approx(before_area, rel=1e-3)
    assert_matches_fresh_slice(obj, camel)


def test_editing_the_source_invalidates_its_slicer(camel):
    obj = add_z_section()
    before_area = obj.planar_section.area
    camel.data.transform(Matrix.Scale(2.0, 4))  # geometry change of the source
    camel.data.update()
    bpy.context.view_layer.update()
    obj.location.z += 1e-4  # a tiny move re-slices against the changed source
    bpy.context.view_layer.update()
    assert obj.planar_section.area != pytest.approx(before_area, rel=1e-2)
    assert_matches_fresh_slice(obj, camel)


def test_moving_the_source_invalidates_its_slicer(camel):
    obj = add_z_section()
    camel.location.x += 0.05
    camel.rotation_euler.z = 0.3
    bpy.context.view_layer.update()
    obj.location.z += 1e-4
    bpy.context.view_layer.update()
    assert_matches_fresh_slice(obj, camel)


def test_reslice_time_on_a_large_source(scene):
    """Live drag budget: one re-slice (a move + the depsgraph update that re-slices) on a
    327,680-triangle source (icosphere, subdivisions=8) stays under 16 ms (median). The machine
    may be busy: up to five rounds are measured and the best round's median counts."""
    budget_ms = float(os.environ.get("PLANAR_SECTIONS_RESLICE_BUDGET_MS", "16"))
    bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=8, radius=1.0)
    sphere = bpy.context.active_object
    sphere.data.calc_loop_triangles()
    num_triangles = len(sphere.data.loop_triangles)
    assert num_triangles >= 200_000
    obj = add_z_section(thickness=0.01)  # builds and caches the Slicer
    rounds = []
    for _round in range(5):
        times = []
        for step in range(25):
            obj.location.z = -0.9 + step * 0.07
            started = time.perf_counter()
            bpy.context.view_layer.update()
            times.append(time.perf_counter() - started)
            h = obj.location.z
            assert obj.planar_section.area == pytest.approx(math.pi * (1 - h * h), rel=0.01)
        rounds.append(times)
        if statistics.median(times) * 1000 < budget_ms:
            break
    best = min(rounds, key=statistics.median)
    median_ms = statistics.median(best) * 1000
    os.makedirs(helpers.TEST_OUTPUT, exist_ok=True)
    with open(os.path.join(helpers.TEST_OUTPUT, "reslice_timing.json"), "w") as handle:
        json.dump({"triangles": num_triangles, "median_ms": median_ms, "max_ms": max(best) * 1000,
                   "min_ms": min(best) * 1000, "samples": len(best), "rounds": len(rounds),
                   "budget_ms": budget_ms}, handle, indent=2)
    print(f"\nre-slice on {num_triangles} triangles: median {median_ms:.2f} ms, "
          f"min {min(best) * 1000:.2f} ms, max {max(best) * 1000:.2f} ms ({len(rounds)} round(s))")
    assert median_ms < budget_ms
