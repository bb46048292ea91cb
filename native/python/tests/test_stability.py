# SPDX-License-Identifier: GPL-3.0-or-later
"""The stability binding: centre of mass against the ground contacts' hull (3.1.6, 5.5.1)."""
import numpy as np
import pytest


def wall(core, normal, x_axis, ring):
    opts = core.SectionOptions()
    opts.build_solid = False
    return core.build_section(core.Plane((0, 0, 0), normal, x_axis),
                              [np.ascontiguousarray(ring, dtype=np.float64)], opts)


def cross(core, lean=0.0):
    ring = np.array([[-1, 0], [1, 0], [1 + 2 * lean, 2], [-1 + 2 * lean, 2]], dtype=np.float64)
    return [wall(core, (0, -1, 0), (1, 0, 0), ring), wall(core, (1, 0, 0), (0, 1, 0), ring)]


def test_upright_cross_stands(core):
    r = core.check_stability(cross(core), [0.1, 0.1])
    assert r.stable, r.verdict
    assert r.ground_height == pytest.approx(0.0)
    np.testing.assert_allclose(r.center_of_mass, (0, 0, 1), atol=1e-9)
    assert r.hull.shape == (4, 3) and r.contacts.shape[1] == 3
    assert r.margin == pytest.approx(np.sqrt(0.5))
    assert list(r.mass) == pytest.approx([0.4, 0.4])


def test_model_tipped_past_its_base_is_unstable(core):
    r = core.check_stability(cross(core, lean=1.5), [0.1, 0.1])
    assert not r.stable and r.margin < 0
    assert r.verdict.startswith("unstable")


def test_ground_plane_clamps_and_options(core):
    r = core.check_stability(cross(core), [0.1, 0.1], ground_height=0.5)
    assert r.stable and list(r.below_ground) == [0, 1]
    assert r.clamped[0] == pytest.approx(1.0, rel=1e-6)
    r = core.check_stability(cross(core), [0.1, 0.1], up=(0, 0, 1), min_margin=1.0)
    assert not r.stable
    with pytest.raises(core.Error):
        core.check_stability(cross(core), [0.1])
    with pytest.raises(ValueError):
        core.check_stability(cross(core), [0.1, 0.1], up=(0, 0))
