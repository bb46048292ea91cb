# SPDX-License-Identifier: GPL-3.0-or-later
"""Regular Sections (stacked, XYZ, radial) on a real CGAL mesh."""

import math

import bpy
import numpy as np
import pytest

import helpers


def bounds(obj):
    vertices, _ = helpers.world_vertices(obj)
    return vertices.min(axis=0), vertices.max(axis=0)


def normals_and_origins(sections):
    matrices = [np.array(s.matrix_world) for s in sections]
    return np.array([m[:3, 2] for m in matrices]), np.array([m[:3, 3] for m in matrices])


def test_stacked_by_count(camel):
    assert bpy.ops.planar_sections.regular_sections(
        style='STACKED', axis='Z', mode='COUNT', count=5, thickness=0.01) == {'FINISHED'}
    sections = helpers.sections_in_scene()
    assert len(sections) == 5
    assert {s.users_collection[0].name for s in sections} == {"Sections: camel"}
    normals, origins = normals_and_origins(sections)
    np.testing.assert_allclose(normals, np.tile([0, 0, 1], (5, 1)), atol=1e-6)
    low, high = bounds(camel)
    expected_z = low[2] + (np.arange(5) + 0.5) * (high[2] - low[2]) / 5
    np.testing.assert_allclose(np.sort(origins[:, 2]), expected_z, atol=1e-6)
    for obj in sections:
        helpers.assert_closed_solid(obj, 0.01)
        assert obj.planar_section.source == camel
        fresh = helpers.fresh_section(camel, obj.matrix_world, 0.01)
        assert obj.planar_section.area == pytest.approx(fresh.area, rel=1e-6)
        assert obj.planar_section.num_outer == fresh.num_outer
    assert set(bpy.context.selected_objects) == set(sections)


def test_xyz_by_count(camel):
    bpy.ops.planar_sections.regular_sections(style='XYZ', mode='COUNT', count=3, thickness=0.02)
    sections = helpers.sections_in_scene()
    assert len(sections) == 9
    normals, _ = normals_and_origins(sections)
    for axis in range(3):
        assert np.sum(np.isclose(np.abs(normals[:, axis]), 1.0)) == 3
    for obj in sections:
        helpers.assert_closed_solid(obj, 0.02)


def test_radial_by_count(camel):
    bpy.ops.planar_sections.regular_sections(style='RADIAL', axis='Y', mode='COUNT', count=6,
                                             thickness=0.01)
    sections = helpers.sections_in_scene()
    assert len(sections) == 6
    normals, origins = normals_and_origins(sections)
    np.testing.assert_allclose(normals[:, 1], 0.0, atol=1e-6)  # planes contain the Y axis
    angles = np.sort(np.degrees(np.arctan2(normals[:, 2], normals[:, 0])) % 180.0)
    np.testing.assert_allclose(np.diff(angles), 30.0, atol=1e-4)
    low, high = bounds(camel)
    centre = (low + high) / 2
    for normal, origin in zip(normals, origins):  # the axis line through the centre lies in each
        assert abs(np.dot(centre - origin, normal)) < 1e-6
    for obj in sections:
        helpers.assert_closed_solid(obj, 0.01)


def test_radial_by_angle(camel):
    bpy.ops.planar_sections.regular_sections(style='RADIAL', axis='Z', mode='SPACING',
                                             angle=math.radians(45), thickness=0.01)
    assert len(helpers.sections_in_scene()) == 4


def test_stacked_by_spacing(camel):
    low, high = bounds(camel)
    spacing = (high[0] - low[0]) / 7.5
    bpy.ops.planar_sections.regular_sections(style='STACKED', axis='X', mode='SPACING',
                                             spacing=spacing, thickness=0.01)
    sections = helpers.sections_in_scene()
    assert 6 <= len(sections) <= 8
    _, origins = normals_and_origins(sections)
    xs = np.sort(origins[:, 0])
    np.testing.assert_allclose(np.diff(xs), spacing, rtol=1e-6)
    assert low[0] < xs[0] and xs[-1] < high[0]


def test_each_run_adds_a_new_set(camel):
    bpy.ops.planar_sections.regular_sections(style='STACKED', count=2)
    bpy.ops.planar_sections.regular_sections(style='STACKED', count=3)
    assert len(helpers.sections_in_scene()) == 5
    assert len(bpy.data.collections["Sections: camel"].objects) == 5


def test_too_small_a_spacing_is_refused(camel):
    with pytest.raises(RuntimeError) as info:
        bpy.ops.planar_sections.regular_sections(style='XYZ', mode='SPACING', spacing=1e-5)
    assert "use a larger spacing" in str(info.value)
    assert helpers.sections_in_scene() == []


def test_zero_spacing_is_refused(camel):
    with pytest.raises(RuntimeError) as info:
        bpy.ops.planar_sections.regular_sections(style='STACKED', mode='SPACING', spacing=0.0)
    assert "spacing" in str(info.value)


def test_self_intersecting_source_still_gives_closed_solids(cow):
    # cow.off intersects itself: its contours cross, and the solids must still be closed.
    bpy.ops.planar_sections.regular_sections(style='XYZ', mode='COUNT', count=7, thickness=0.01)
    for obj in helpers.sections_in_scene():
        helpers.assert_closed_solid(obj, 0.01)
