# SPDX-License-Identifier: GPL-3.0-or-later
"""Add Section on a real CGAL mesh: one closed solid at a plane through the object's centre."""

import math

import bpy
import numpy as np
import pytest
from mathutils import Matrix, Vector

import helpers

AXES = {"X": (1, 0, 0), "Y": (0, 1, 0), "Z": (0, 0, 1)}


def world_centre(obj):
    vertices, _ = helpers.world_vertices(obj)
    return (vertices.min(axis=0) + vertices.max(axis=0)) / 2


@pytest.mark.parametrize("orientation", ["X", "Y", "Z"])
def test_add_section_through_the_centre(camel, orientation):
    result = bpy.ops.planar_sections.add_section(orientation=orientation, thickness=0.02)
    assert result == {'FINISHED'}
    sections = helpers.sections_in_scene()
    assert len(sections) == 1
    obj = sections[0]
    props = obj.planar_section
    assert props.source == camel
    assert obj.users_collection[0].name == "Sections: camel"
    assert bpy.context.scene.collection.children.get("Sections: camel") is not None
    matrix = np.array(obj.matrix_world)
    np.testing.assert_allclose(matrix[:3, 3], world_centre(camel), atol=1e-6)
    np.testing.assert_allclose(matrix[:3, 2], AXES[orientation], atol=1e-6)
    np.testing.assert_allclose(np.linalg.det(matrix[:3, :3]), 1.0, atol=1e-6)  # right-handed
    helpers.assert_closed_solid(obj, 0.02)
    assert props.area > 0 and props.num_outer >= 1
    assert props.thickness == pytest.approx(0.02)
    assert obj.active_material is not None

    # The contours stored on the object agree with the counts and with an independent slice.
    contours = [dict(c) for c in obj["ps_contours"]]
    assert sum(not c["is_hole"] for c in contours) == props.num_outer
    assert sum(c["is_hole"] for c in contours) == props.num_holes
    fresh = helpers.fresh_section(camel, obj.matrix_world, 0.02)
    assert props.area == pytest.approx(fresh.area, rel=1e-6)
    for stored, contour in zip(contours, fresh.contours):
        np.testing.assert_allclose(np.reshape(stored["points"], (-1, 2)), contour.points, atol=5e-5)
    # Shoelace area of the stored points (outer minus holes) gives the stored area.
    area = 0.0
    for c in contours:
        p = np.reshape(c["points"], (-1, 2))
        area += 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
    assert area == pytest.approx(props.area, rel=1e-6)


def test_offset_moves_the_plane_along_its_normal(camel):
    bpy.ops.planar_sections.add_section(orientation='X', offset=0.05, thickness=0.01)
    obj = helpers.sections_in_scene()[0]
    expected = world_centre(camel) + np.array([0.05, 0, 0])
    np.testing.assert_allclose(np.array(obj.matrix_world)[:3, 3], expected, atol=1e-6)


def test_view_orientation_without_a_view_falls_back_to_z(camel):
    assert bpy.ops.planar_sections.add_section(orientation='VIEW') == {'FINISHED'}
    obj = helpers.sections_in_scene()[0]
    np.testing.assert_allclose(np.array(obj.matrix_world)[:3, 2], (0, 0, 1), atol=1e-6)


def test_slices_the_object_in_world_space(camel):
    camel.matrix_world = (Matrix.Translation((3.0, -2.0, 1.0)) @ Matrix.Rotation(math.radians(90), 4, 'X')
                        @ Matrix.Scale(2.0, 4))
    bpy.context.view_layer.update()
    bpy.ops.planar_sections.add_section(orientation='Z', thickness=0.01)
    obj = helpers.sections_in_scene()[0]
    np.testing.assert_allclose(np.array(obj.matrix_world)[:3, 3], world_centre(camel), atol=1e-6)
    # The same cut on the unscaled, unrotated camel: world z = 1 + 2 * local y, areas scale by 4.
    c = helpers.core()
    local = c.Mesh(helpers.local_vertices(camel), helpers.mesh_triangles(camel))
    local_y = (obj.matrix_world.translation.z - 1.0) / 2.0
    options = c.SliceOptions()
    options.thickness = 0.01
    unscaled = c.Slicer(local).slice_one(c.Plane(np.array([0.0, local_y, 0.0]), np.array([0.0, 1.0, 0.0])), options)
    assert unscaled.area > 0
    assert obj.planar_section.area == pytest.approx(4.0 * unscaled.area, rel=1e-6)


def test_active_section_slices_its_source_again(camel):
    bpy.ops.planar_sections.add_section(orientation='Z')
    bpy.ops.planar_sections.add_section(orientation='X')
    sections = helpers.sections_in_scene()
    assert len(sections) == 2
    assert all(s.planar_section.source == camel for s in sections)


def _error_of(**kwargs):
    with pytest.raises(RuntimeError) as info:
        bpy.ops.planar_sections.add_section(**kwargs)
    return str(info.value)


def test_plane_outside_the_mesh_is_a_clear_error(camel):
    message = _error_of(orientation='Z', offset=100.0)
    assert "does not cut 'camel'" in message
    assert helpers.sections_in_scene() == []


def test_mesh_without_faces_is_a_clear_error(scene):
    mesh = bpy.data.meshes.new("Points")
    mesh.from_pydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [], [])
    obj = bpy.data.objects.new("Points", mesh)
    scene.collection.objects.link(obj)
    helpers.make_active(obj)
    assert "'Points' has no faces to slice" in _error_of()


def test_nan_coordinates_are_a_clear_error(camel):
    camel.data.vertices[0].co.x = float("nan")
    camel.data.update()
    message = _error_of()
    assert "NaN" in message and "camel" in message
    assert helpers.sections_in_scene() == []


def test_non_mesh_object_cannot_be_sliced(scene):
    empty = bpy.data.objects.new("Empty", None)
    scene.collection.objects.link(empty)
    helpers.make_active(empty)
    assert not bpy.ops.planar_sections.add_section.poll()
    assert not bpy.ops.planar_sections.regular_sections.poll()
    with pytest.raises(RuntimeError):
        bpy.ops.planar_sections.add_section()


def test_no_active_object(scene):
    assert not bpy.ops.planar_sections.add_section.poll()
    assert not bpy.ops.planar_sections.reslice.poll()


def test_view_orientation_follows_the_view(camel):
    """invoke() copies the 3D view's rotation into these two vectors; headless we pass them."""
    normal = np.array([1.0, 1.0, 1.0]) / math.sqrt(3)
    right = np.array([1.0, -1.0, 0.0]) / math.sqrt(2)
    bpy.ops.planar_sections.add_section(orientation='VIEW', view_normal=normal, view_x_axis=right)
    matrix = np.array(helpers.sections_in_scene()[0].matrix_world)
    np.testing.assert_allclose(matrix[:3, 2], normal, atol=1e-6)
    np.testing.assert_allclose(matrix[:3, 0], right, atol=1e-6)


@pytest.mark.parametrize("region_type", ["WINDOW", "UI"])  # the viewport, or its sidebar tab
def test_view_frame_from_a_3d_view(camel, region_type):
    """Headless Blender runs execute() for 'INVOKE_DEFAULT', so test what invoke() reads."""
    from mathutils import Quaternion
    from planar_sections import operators

    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == 'VIEW_3D')
    region = next(r for r in area.regions if r.type == region_type)
    rotation = Quaternion((1.0, 0.0, 0.0), math.radians(70)) @ Quaternion((0.0, 0.0, 1.0), 0.4)
    area.spaces.active.region_3d.view_rotation = rotation
    with bpy.context.temp_override(window=window, area=area, region=region):
        normal, x_axis = operators.view_frame(bpy.context)
    np.testing.assert_allclose(normal, rotation @ Vector((0, 0, 1)), atol=1e-6)
    np.testing.assert_allclose(x_axis, rotation @ Vector((1, 0, 0)), atol=1e-6)
    assert operators.view_frame(bpy.context) is None  # no 3D view in the script's context
