# SPDX-License-Identifier: GPL-3.0-or-later
"""The pybind11 layer: shapes and dtypes, exceptions, zero-copy views, GIL release."""
import math
import threading
import time

import numpy as np
import pytest


def cube_arrays():
    v = np.array([[x, y, z] for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)], dtype=np.float64)
    t = np.array([[0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6], [0, 1, 5], [0, 5, 4],
                  [2, 6, 7], [2, 7, 3], [0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5]], dtype=np.int32)
    return v, t


def test_mesh_accepts_float64_and_int32(core):
    v, t = cube_arrays()
    m = core.Mesh(v, t)
    assert m.num_vertices == 8 and m.num_triangles == 12
    lo, hi = m.bounds()
    np.testing.assert_array_equal(lo, [-1, -1, -1])
    np.testing.assert_array_equal(hi, [1, 1, 1])


@pytest.mark.parametrize("vertices, triangles, error, words", [
    (np.zeros((8, 3), np.float32), None, TypeError, "float64"),
    (np.zeros((8, 2)), None, ValueError, "(n, 3)"),
    (np.zeros(24), None, ValueError, "(n, 3)"),
    (None, np.zeros((12, 3), np.int64), TypeError, "int32"),
    (None, np.zeros((12, 4), np.int32), ValueError, "(n, 3)"),
    ([[0.0, 0, 0]], None, TypeError, "numpy array"),
])
def test_mesh_validates_shapes_and_dtypes(core, vertices, triangles, error, words):
    v, t = cube_arrays()
    with pytest.raises(error) as info:
        core.Mesh(v if vertices is None else vertices, t if triangles is None else triangles)
    assert words in str(info.value)


def test_non_contiguous_input_is_refused(core):
    v, t = cube_arrays()
    with pytest.raises(ValueError, match="C-contiguous"):
        core.Mesh(np.asfortranarray(v), t)


@pytest.mark.parametrize("mutate, code", [
    (lambda v, t: v.__setitem__((2, 1), np.nan), "NON_FINITE"),
    (lambda v, t: v.__setitem__((0, 0), np.inf), "NON_FINITE"),
    (lambda v, t: t.__setitem__((3, 2), 8), "INDEX_OUT_OF_RANGE"),
    (lambda v, t: t.__setitem__((3, 2), -1), "INDEX_OUT_OF_RANGE"),
])
def test_core_errors_are_typed(core, mutate, code):
    v, t = cube_arrays()
    mutate(v, t)
    with pytest.raises(core.Error) as info:
        core.Mesh(v, t)
    assert info.value.code == getattr(core.ErrorCode, code)
    assert isinstance(info.value, ValueError)


def test_empty_mesh_and_bad_plane(core):
    with pytest.raises(core.Error) as info:
        core.Mesh(np.zeros((0, 3)), np.zeros((0, 3), np.int32))
    assert info.value.code == core.ErrorCode.EMPTY_MESH
    with pytest.raises(core.Error) as info:
        core.Plane((0, 0, 0), (0, 0, 0))
    assert info.value.code == core.ErrorCode.INVALID_PLANE
    with pytest.raises(core.Error, match="thickness"):
        o = core.SliceOptions()
        o.thickness = -1
        core.Slicer(core.Mesh(*cube_arrays())).slice_one(core.Plane((0, 0, 0), (0, 0, 1)), o)


def test_read_mesh_errors(core, tmp_path):
    with pytest.raises(core.Error) as info:
        core.read_mesh(str(tmp_path / "nope.off"))
    assert info.value.code == core.ErrorCode.FILE_NOT_FOUND
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\nbroken\n")
    with pytest.raises(core.Error) as info:
        core.read_mesh(str(bad))
    assert info.value.code == core.ErrorCode.PARSE_ERROR


def test_outputs_are_read_only_zero_copy_views(core):
    v, t = cube_arrays()
    s = core.Slicer(core.Mesh(v, t)).slice_one(core.Plane((0, 0, 0.5), (0, 0, 1)))
    sv = s.solid_vertices
    assert sv.dtype == np.float64 and sv.flags.c_contiguous and not sv.flags.writeable
    assert s.solid_triangles.dtype == np.int32
    # Two reads share the C++ buffer: no copy is made.
    assert np.shares_memory(sv, s.solid_vertices)
    pts = s.contours[0].points
    assert np.shares_memory(pts, s.contours[0].points)
    with pytest.raises(ValueError):
        pts[0, 0] = 5.0
    # A view keeps its owner alive.
    del s
    assert sv.shape[1] == 3 and np.isfinite(sv).all()


def test_plane_frame_and_matrix(core):
    p = core.Plane((1, 2, 3), (0, 0, 5))
    np.testing.assert_allclose(p.normal, [0, 0, 1])
    np.testing.assert_allclose(p.x_axis, [1, 0, 0])
    m = p.matrix()
    assert m.shape == (4, 4)
    np.testing.assert_allclose(m[:3, 3], [1, 2, 3])
    q = core.Plane.from_matrix(m)
    np.testing.assert_allclose(q.origin, p.origin)
    world = p.to_world(np.array([[1.0, 2.0]]))
    np.testing.assert_allclose(world, [[2, 4, 3]])
    np.testing.assert_allclose(p.to_local(world), [[1, 2, 0]])


def test_regular_planes(core):
    planes = core.regular_planes(core.Style.XYZ, (-1, -1, -1), (1, 1, 1), count=2)
    assert len(planes) == 6
    radial = core.regular_planes(core.Style.RADIAL, (-1, -1, -1), (1, 1, 1), count=4, axis=2)
    angles = [math.degrees(math.atan2(p.normal[1], p.normal[0])) for p in radial]
    np.testing.assert_allclose(angles, [0, 45, 90, 135], atol=1e-9)
    with pytest.raises(core.Error) as info:
        core.regular_planes(core.Style.STACKED, (-1, -1, -1), (1, 1, 1))
    assert info.value.code == core.ErrorCode.INVALID_ARGUMENT


def test_build_section_from_rings(core):
    square = np.array([[0, 0], [2, 0], [2, 2], [0, 2]], dtype=np.float64)
    hole = np.array([[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]], dtype=np.float64)
    s = core.build_section(core.Plane((0, 0, 0), (0, 0, 1)), [square, hole])
    assert (s.num_outer, s.num_holes) == (1, 1)
    assert s.area == pytest.approx(3.0)
    assert s.contours[1].is_hole and s.contours[1].parent == 0


def test_camel_slices_and_releases_the_gil(core, camel_path):
    mesh = core.read_mesh(camel_path)
    slicer = core.Slicer(mesh)
    lo, hi = mesh.bounds()
    planes = core.regular_planes(core.Style.STACKED, lo, hi, count=3000, axis=2)
    o = core.SliceOptions()
    o.thickness = 0.005
    o.threads = 1
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=ticker)
    thread.start()
    t0 = time.perf_counter()
    sections = slicer.slice(planes, o)  # one long call
    elapsed = time.perf_counter() - t0
    stop.set()
    thread.join()
    assert len(sections) == 3000
    assert all(not s.has_closed_chains for s in sections)
    assert sum(s.area for s in sections) > 0
    during = [t for t in ticks if t0 < t < t0 + elapsed]
    assert elapsed > 0.05, "too quick to observe the GIL"
    # While the core worked, the other Python thread kept running (a held GIL would stall it).
    assert len(during) >= 10
