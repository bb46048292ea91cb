# SPDX-License-Identifier: GPL-3.0-or-later
"""Silhouettes and poly-postor planes through the compiled module (issue 6, thesis 7.6)."""
import math
import pathlib
import sys

import numpy as np
import pytest

from test_mps import box, icosphere

ROOT = pathlib.Path(__file__).resolve().parents[3]
Y_UP = np.array(((1, 0, 0), (0, 0, -1), (0, 1, 0)), dtype=np.float64)


@pytest.fixture(scope="module")
def elephant(core):
    mesh = core.read_mesh(str(ROOT / "data" / "models" / "elephant.off"))
    vertices = np.ascontiguousarray(np.asarray(mesh.vertices) @ Y_UP.T)
    return core.Mesh(vertices, np.ascontiguousarray(mesh.triangles))


def test_sphere_silhouette_area_is_pi_r_squared(core):
    mesh = core.Mesh(*icosphere(4, radius=0.5))
    frame = core.fit_frame(mesh, core.Plane((0, 0, 0), (1, 2, 3)), 200)
    assert (frame.width, frame.height) == (200, 200)
    np.testing.assert_allclose(frame.normal, np.array([1, 2, 3]) / math.sqrt(14), atol=1e-12)
    mask = core.rasterize_silhouette(mesh, frame)
    assert mask.dtype == np.uint8 and mask.shape == (200, 200)
    assert mask.sum() * frame.pixel_size ** 2 == pytest.approx(math.pi * 0.25, rel=0.015)
    # An orthographic camera with this matrix_world and ortho scale sees exactly the frame.
    matrix = frame.matrix()
    np.testing.assert_allclose(matrix[:3, 3], frame.center)
    assert frame.pixel_size * frame.width == pytest.approx(0.5 * 2 * 1.1, rel=1e-3)


def test_box_iou_known_answers(core):
    frame = core.MaskFrame((-2, -2, 0), (1, 0, 0), (0, 1, 0), 0.02, 200, 200)
    wide = core.rasterize_silhouette(core.Mesh(*box(1.0, 0.5, 0.5)), frame)
    square = core.rasterize_silhouette(core.Mesh(*box(0.5, 0.5, 0.5)), frame)
    assert core.mask_iou(wide, square) == pytest.approx(0.5, abs=0.01)
    assert core.mask_iou(square, square.astype(bool)) == 1.0
    assert core.mask_iou(np.zeros((3, 3), bool), np.zeros((3, 3), np.uint8)) == 1.0
    with pytest.raises(core.Error):
        core.mask_iou(np.zeros((3, 3), bool), np.zeros((3, 4), bool))
    with pytest.raises(TypeError):
        core.mask_iou(np.zeros((3, 3)), np.zeros((3, 3)))


def test_layers_seen_from_views(core):
    mesh = core.Mesh(*icosphere(3))
    plane = core.Plane((0, 0, 0), (0, 0, 1))
    frame = core.fit_frame(mesh, plane, 64)
    mask = core.rasterize_silhouette(mesh, frame)
    assert np.array_equal(core.layered_silhouette([(frame, mask)], frame), mask)
    side = core.view_frame(np.ascontiguousarray(mesh.vertices), (1, 0, 0), 64)
    assert core.layered_silhouette([(frame, mask)], side).sum() == 0  # edge-on
    with pytest.raises(core.Error, match="mask"):
        core.layered_silhouette([(frame, mask[:10])], frame)
    with pytest.raises(ValueError):
        core.layered_silhouette([(frame,)], frame)


def test_slab_silhouette(core):
    # A long box along X seen along X: the slab through its middle covers the whole end face;
    # a slab beyond the box covers nothing.
    mesh = core.Mesh(*box(1.0, 0.2, 0.2))
    inside = core.fit_frame(mesh, core.Plane((0, 0, 0), (1, 0, 0)), 50)
    assert core.rasterize_slab_silhouette(mesh, inside, 0.01).sum() == \
        core.rasterize_silhouette(mesh, inside).sum() > 0
    outside = core.fit_frame(mesh, core.Plane((1.5, 0, 0), (1, 0, 0)), 50)
    assert core.rasterize_slab_silhouette(mesh, outside, 0.4).sum() == 0
    assert core.rasterize_slab_silhouette(mesh, outside, 0.6).sum() > 0
    with pytest.raises(core.Error):
        core.rasterize_slab_silhouette(mesh, inside, -1.0)


def test_match_silhouettes_sine_of_elevation(core):
    mesh = core.Mesh(*icosphere(4))
    views = core.orbit_directions(4, 30.0)
    assert views.shape == (4, 3)
    np.testing.assert_allclose(np.degrees(np.arcsin(views[:, 2])), 30.0)
    match = core.match_silhouettes(mesh, [core.Plane((0, 0, 0), (0, 0, 1))], views=views,
                                   view_resolution=160)
    assert len(match.iou) == 4 and len(match.view_frames) == 4 and len(match.layers) == 1
    np.testing.assert_allclose(match.iou, 0.5, atol=0.02)
    assert match.mean_iou == pytest.approx(np.mean(match.iou))


def test_tolerance_adds_planes_until_the_silhouette_matches(core, elephant):
    sys.path.insert(0, str(ROOT / "addon" / "planar_sections"))
    import polypostor_planes

    plain = polypostor_planes.choose_planes(core, elephant, mode="THRESHOLD")
    assert plain["sources"] == ["mps"] * len(plain["planes"])
    grown = polypostor_planes.choose_planes(core, elephant, mode="TOLERANCE", tolerance=0.8,
                                            max_planes=10)
    assert len(grown["planes"]) > len(plain["planes"])
    history = [h["mean_iou"] for h in grown["history"]]
    assert history[-1] >= 0.8 and history[-1] > history[0]
    match = polypostor_planes.evaluate(core, elephant, grown["planes"], grown["depth"])
    assert match.mean_iou >= 0.78
    fixed = polypostor_planes.choose_planes(core, elephant, mode="COUNT", count=2)
    assert len(fixed["planes"]) == 2
    with pytest.raises(ValueError, match="tolerance"):
        polypostor_planes.choose_planes(core, elephant, tolerance=1.5)
