# SPDX-License-Identifier: GPL-3.0-or-later
"""addon/planar_sections/physics_model.py (bpy-free) on the compiled core: scene units to
metres, loads in kg, safety factor, unstable models reported, colour ramp (thesis 5.4)."""
import numpy as np
import pytest

import physics_model as pm


def rect(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=np.float64)


def cantilever(unit=1.0, width=0.03):
    """physics_shapes.hpp's cantilever, in scene units of `unit` metres."""
    s = 1.0 / unit
    return [
        pm.PlateInput("stand", (0, 0, 0), (1, 0, 0), (0, 1, 0), [rect(-0.1, 0, 0.1, 0.2) * s], 0.003 * s),
        pm.PlateInput("base", (0, 0, 0), (0, 1, 0), (-1, 0, 0), [rect(-0.25, 0, 0.15, 0.1) * s], 0.003 * s),
        pm.PlateInput("arm", (0, 0, 0.15 * s), (0, 0, 1), (1, 0, 0),
                      [rect(-0.02, -width / 2, 0.2, width / 2) * s], 0.003 * s),
    ]


def test_units_loads_and_safety_factor(core):
    mat = pm.material(core, "acrylic")
    load = [pm.LoadInput(2, (0.2, 0.0, 0.15), 0.5, "tip")]
    metres = pm.simulate(core, cantilever(), load, mat)
    assert metres.stable and metres.converged and metres.names == ["stand", "base", "arm"]
    assert max(metres.max_ratios) == metres.max_ratios[2] == metres.max_ratio
    # the same model in centimetres (unit scale 0.01) gives the same stresses
    cm_load = [pm.LoadInput(2, (20.0, 0.0, 15.0), 0.5, "tip")]
    cm = pm.simulate(core, cantilever(0.01), cm_load, mat, unit_scale=0.01)
    assert cm.max_ratio == pytest.approx(metres.max_ratio, rel=1e-6)
    assert np.abs(cm.segments).max() == pytest.approx(np.abs(metres.segments).max() * 100, rel=1e-6)
    heavier = pm.simulate(core, cantilever(), [pm.LoadInput(2, (0.2, 0.0, 0.15), 2.0)], mat)
    assert heavier.max_ratio > 3 * metres.max_ratio >= 0.6 and heavier.failing
    assert heavier.failing[0]["section"] == "arm" and heavier.failing[0]["ratio"] >= 1.0
    safe = pm.simulate(core, cantilever(), load, mat, safety_factor=2.0)
    assert safe.max_ratio == pytest.approx(2 * metres.max_ratio, rel=1e-9)
    data = heavier.to_json()
    assert data["stable"] and not data["holds"] and len(data["sections"]) == 3
    assert sum(c["force_n"][2] for c in data["contacts"]) == pytest.approx(
        (sum(heavier.masses) + 2.0) * 9.81, rel=1e-6)


def test_unstable_is_a_result_not_an_error(core):
    mat = pm.material(core, "mdf")
    plates = cantilever()
    r = pm.simulate(core, [plates[0], plates[2]], [], mat)
    assert not r.stable and r.problem and set(r.tipping) == {"stand", "arm"}
    assert len(r.ratios) == 0 and not r.to_json()["holds"]
    with pytest.raises(pm.PhysicsError, match="no sections"):
        pm.simulate(core, [], [], mat)
    with pytest.raises(pm.PhysicsError, match="gravity"):
        pm.simulate(core, plates, [], mat, gravity=(0, 0, 0))
    with pytest.raises(pm.PhysicsError, match="safety"):
        pm.simulate(core, plates, [], mat, safety_factor=0.5)
    with pytest.raises(pm.PhysicsError, match="material"):
        pm.material(core, "custom", limit_stress=-1.0)


def test_plate_cache_reuses_unmoved_plates(core):
    cache = pm.PlateCache()
    plates = cantilever()
    first = [cache.plate(core, p, 1.0) for p in plates]
    again = [cache.plate(core, p, 1.0) for p in plates]
    assert all(a is b for a, b in zip(first, again))
    plates[2].origin = (0, 0, 0.14)
    assert cache.plate(core, plates[2], 1.0) is not first[2]


def test_colour_ramp():
    assert pm.stress_color(0.0) == pytest.approx((0.0, 0.25, 1.0))   # below 1/5: blue
    assert pm.stress_color(0.2) == pytest.approx((0.0, 0.25, 1.0))
    assert pm.stress_color(0.6) == pytest.approx((1.0, 0.9, 0.0))    # middle: yellow
    assert pm.stress_color(1.0) == pytest.approx((1.0, 0.0, 0.0))    # limit: red
    assert pm.stress_color(5.0) == pytest.approx((1.0, 0.0, 0.0))
    assert pm.stress_colors([0.2, 1.0]).shape == (2, 4)


def test_separate_parts_are_reported(core):
    mat = pm.material(core, "acrylic")
    one = cantilever()
    other = []
    for p in cantilever():  # a second cantilever 1 m away along y, standing on its own
        p.name += " 2"
        p.origin = (p.origin[0], p.origin[1] + 1.0, p.origin[2])
        other.append(p)
    r = pm.simulate(core, one + other, [], mat)
    assert r.stable and len(r.parts) == 2 and sorted(map(len, r.parts)) == [3, 3]
    assert r.to_json()["num_parts"] == 2
    assert pm.connected_parts(4, [(0, 1), (2, 3), (1, 0)]) == [[0, 1], [2, 3]]
    assert len(pm.simulate(core, one, [], mat).parts) == 1


def test_every_run_has_its_own_serial(core):
    mat = pm.material(core, "acrylic")
    a = pm.simulate(core, cantilever(), [], mat)
    b = pm.simulate(core, cantilever(), [], mat)
    assert b.serial > a.serial > 0
