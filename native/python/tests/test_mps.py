# SPDX-License-Identifier: GPL-3.0-or-later
"""Automatic minimal planar sections through the compiled module (issue 3, thesis Chapter 4)."""
import math

import numpy as np
import pytest


def icosphere(level=3, radius=1.0, center=(0.0, 0.0, 0.0)):
    t = (1.0 + 5 ** 0.5) / 2.0
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
         (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    verts = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(level):
        cache, faces = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                p = verts[a] + verts[b]
                verts.append(p / np.linalg.norm(p))
                cache[key] = len(verts) - 1
            return cache[key]

        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = faces
    vertices = np.ascontiguousarray(np.array(verts) * radius + np.array(center), dtype=np.float64)
    return vertices, np.ascontiguousarray(np.array(f), dtype=np.int32)


def box(hx, hy, hz):
    v = np.array([[x, y, z] for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)], float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    return np.ascontiguousarray(v), np.ascontiguousarray(np.array(tris), dtype=np.int32)


def test_sphere_gives_three_orthogonal_planes_through_its_centre(core):
    center = np.array([1.0, 2.0, -3.0])
    v, t = icosphere(3, 2.0, center)
    r = core.generate_minimal_sections(core.Mesh(v, t))
    assert len(r.planes) == 3
    normals = np.array([p.plane.normal for p in r.planes])
    assert np.allclose(normals @ normals.T, np.eye(3), atol=1e-6)
    for p in r.planes:
        assert abs(np.dot(p.plane.normal, center - p.plane.origin)) < 0.04
        assert p.bin_weight >= 1.0
    assert np.allclose(r.center, center, atol=1e-9)
    assert r.scale == pytest.approx(1.0 / 4.0, rel=1e-3)


def test_planes_explain_themselves(core):
    v, t = box(1.0, 0.6, 0.3)
    r = core.generate_minimal_sections(core.Mesh(v, t))
    assert r.planes
    for p in r.planes:
        total = sum(r.features[i].weight * c for i, c in p.covered)
        assert total == pytest.approx(p.bin_weight, abs=1e-5)
        assert all(0.0 < c <= 1.0 for _, c in p.covered)
    names = {f.type_name for f in r.features}
    assert {"global_axis", "global_pca", "symmetry_plane"} <= names
    sym = [s for s in r.symmetries]
    assert len(sym) == 3 and all(s.score > 0.99 for s in sym)
    assert r.weight_map.shape == (91, 180)
    assert r.weight_map.max() >= p.bin_weight - 1e-5
    assert set(r.timings) == {"features", "select", "refine", "total"}


def test_target_count_threshold_and_weights(core):
    v, t = box(1.0, 0.6, 0.3)
    mesh = core.Mesh(v, t)
    assert len(core.generate_minimal_sections(mesh, target_planes=2).planes) == 2
    assert len(core.generate_minimal_sections(mesh, threshold=100.0).planes) == 0
    heavy = core.generate_minimal_sections(mesh, weights={"global_axis": 3.0})
    assert heavy.features[0].weight == 3.0
    with pytest.raises(ValueError, match="unknown feature type 'ridges'"):
        core.generate_minimal_sections(mesh, weights={"ridges": 1.0})
    with pytest.raises(core.Error) as e:
        core.generate_minimal_sections(mesh, influence_radius=0.0)
    assert "plane space" in str(e.value)


def test_quarter_turn_about_z_rotates_the_planes_without_global_axes(core):
    """Figure 4.12: with the global XYZ features off, the features turn with the model."""
    v, t = box(1.0, 0.6, 0.3)
    rot = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    a = core.generate_minimal_sections(core.Mesh(v, t), global_axes=False, threshold=0.5)
    b = core.generate_minimal_sections(core.Mesh(np.ascontiguousarray(v @ rot.T), t),
                                       global_axes=False, threshold=0.5)
    assert len(a.planes) == len(b.planes) > 0
    for p in a.planes:
        n = rot @ p.normal
        assert min(core.plane_distance(n, p.d, q.normal, q.d) for q in b.planes) < 1e-6


def test_plane_distance_is_eq_4_1_unoriented(core):
    assert core.plane_distance([0, 0, 1], 0.3, [0, 0, 1], 0.25) == pytest.approx(0.05)
    assert core.plane_distance([0, 0, 1], 0.3, [0, 0, -1], -0.3) == pytest.approx(0.0)
    assert core.plane_distance([1, 0, 0], 0.0, [0, 1, 0], 0.0) == pytest.approx(math.pi / 2)


def test_camel(core, camel_path):
    mesh = core.read_mesh(camel_path)
    r = core.generate_minimal_sections(mesh)
    assert 2 <= len(r.planes) <= 10
    assert r.timings["total"] < 10.0
    for p in r.planes:
        assert p.area > 0.0


def test_segments_add_per_segment_features(core):
    v, t = icosphere(2, 0.5, (-0.8, 0.0, 0.0))
    rod_v, rod_t = box(0.6, 0.05, 0.05)
    vertices = np.ascontiguousarray(np.vstack([v, rod_v + [0.5, 0.0, 0.0]]))
    triangles = np.ascontiguousarray(np.vstack([t, rod_t + len(v)]), dtype=np.int32)
    mesh = core.Mesh(vertices, triangles)
    off = core.generate_minimal_sections(mesh)
    assert off.num_segments == 0 and len(off.face_segment) == 0
    on = core.generate_minimal_sections(mesh, segments=True, weights={"segment_pca": 2.0})
    assert on.segmentation_error == ""
    assert on.num_segments >= 2
    assert on.face_segment.shape == (len(triangles),)
    assert set(np.unique(on.face_segment[len(t):])).isdisjoint(np.unique(on.face_segment[:len(t)]))
    seg = [f for f in on.features if f.type == core.FeatureType.SEGMENT_PCA]
    assert seg and all(f.weight == 2.0 and f.type_name == "segment_pca" for f in seg)


def test_square_prism_has_a_four_fold_symmetry_axis(core):
    v, t = box(0.5, 0.5, 1.0)
    r = core.generate_minimal_sections(core.Mesh(v, t), weights={"symmetry_axis": 2.0})
    assert len(r.symmetry_axes) == 1
    axis = r.symmetry_axes[0]
    assert axis.order == 4 and abs(axis.direction[2]) == pytest.approx(1.0)
    spindles = [f for f in r.features if f.type == core.FeatureType.SYMMETRY_AXIS]
    assert len(spindles) == 1 and spindles[0].form_name == "spindle" and spindles[0].weight == 2.0
    off = core.generate_minimal_sections(core.Mesh(v, t), symmetry_axes=False)
    assert off.symmetry_axes == [] and all(f.type_name != "symmetry_axis" for f in off.features)


def test_symmetry_voting_finds_the_mirror_planes_pca_cannot(core):
    # A square prism turned 20° about Z: its vertical mirror planes are no principal or world
    # planes (equal eigenvalues across the axis), so only point-pair voting finds them.
    v, t = box(0.5, 0.5, 1.0)
    a = math.radians(20.0)
    rz = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
    mesh = core.Mesh(np.ascontiguousarray(v @ rz.T), t)
    voted = core.generate_minimal_sections(mesh)
    plain = core.generate_minimal_sections(mesh, symmetry_voting=False)
    assert [s.source for s in plain.symmetries] == ["PCA e1"]
    sources = [s.source for s in voted.symmetries]
    assert sources.count("voting") == 4 and len(sources) == 5
    for k in range(4):
        n = (math.cos(a + k * math.pi / 4), math.sin(a + k * math.pi / 4), 0.0)
        best = min(core.plane_distance(n, 0.0, s.normal, s.d) for s in voted.symmetries)
        assert best < 0.01
    assert all(s.score > 0.9 for s in voted.symmetries)


def rounded_box(level=4, p=8.0):
    v, t = icosphere(level)
    s = (np.abs(v) ** p).sum(axis=1) ** (1.0 / p)
    return np.ascontiguousarray(v / s[:, None]), t


def test_ridges_of_a_rounded_box(core):
    v, t = rounded_box()
    mesh = core.Mesh(v, t)
    assert core.generate_minimal_sections(mesh).ridges == []
    r = core.generate_minimal_sections(mesh, ridges=True, weights={"ridge": 2.0})
    assert len(r.ridges) >= 8
    for curve in r.ridges:
        assert curve["points"].shape[1] == 3 and curve["length"] > 0.05 and not curve["valley"]
    segments = [f for f in r.features if f.type == core.FeatureType.RIDGE]
    assert segments and all(f.form_name == "spindle" for f in segments)
    for f in segments:
        assert f.weight == pytest.approx(2.0 * np.linalg.norm(f.axis_end - f.axis_start))


def test_cover_segments_only_adds_planes_for_uncut_segments(core):
    v, t = icosphere(2, 0.5, (-0.8, 0.0, 0.0))
    rod_v, rod_t = box(0.6, 0.05, 0.05)
    vertices = np.ascontiguousarray(np.vstack([v, rod_v + [0.5, 0.0, 0.0]]))
    triangles = np.ascontiguousarray(np.vstack([t, rod_t + len(v)]), dtype=np.int32)
    mesh = core.Mesh(vertices, triangles)
    base = core.generate_minimal_sections(mesh, segments=True, threshold=100.0)
    more = core.generate_minimal_sections(mesh, segments=True, threshold=100.0, cover_segments=True)
    assert base.planes == []  # nothing reaches the threshold
    assert 1 <= len(more.planes) <= more.num_segments  # at most one extra plane per segment
    assert all(p.segment >= 0 for p in more.planes)
    assert len({p.segment for p in more.planes}) == len(more.planes)
    # Each extra plane cuts the segment it was chosen for.
    for p in more.planes:
        faces = triangles[more.face_segment == p.segment]
        h = (vertices[faces.ravel()] - more.center) * more.scale @ p.normal
        assert h.min() - 0.03 <= p.d <= h.max() + 0.03  # refinement may move it by 0.02
    # Off without segments.
    plain = core.generate_minimal_sections(mesh, threshold=100.0, cover_segments=True)
    assert plain.planes == []


def test_progress_and_cancel_from_another_thread(core):
    import threading
    import time

    vertices, triangles = icosphere(level=6)  # 81,920 faces: the ridge fit takes a while
    mesh = core.Mesh(vertices, triangles)
    progress = core.Progress()
    assert (progress.stage, progress.fraction, progress.cancelled) == ("starting", 0.0, False)
    done = core.generate_minimal_sections(core.Mesh(*box(1.0, 0.6, 0.3)), progress=progress)
    assert done.planes and progress.stage == "done" and progress.fraction == 1.0

    progress = core.Progress()
    outcome = {}

    def work():
        try:
            outcome["result"] = core.generate_minimal_sections(
                mesh, ridges=True, symmetry_planes=False, symmetry_axes=False, progress=progress)
        except core.Error as exc:
            outcome["error"] = exc

    thread = threading.Thread(target=work)
    thread.start()  # the binding releases the GIL: this thread keeps running
    while progress.stage in ("starting", "normalise"):
        time.sleep(0.005)
    time.sleep(0.1)
    assert thread.is_alive() and progress.stage == "features"
    progress.cancel()
    cancelled_at = time.monotonic()
    thread.join(10.0)
    assert not thread.is_alive() and time.monotonic() - cancelled_at < 1.0
    assert progress.cancelled and "result" not in outcome
    assert outcome["error"].code == core.ErrorCode.CANCELLED
