# SPDX-License-Identifier: GPL-3.0-or-later
"""The physics bindings (issue 5; thesis 5.4, Appendix A): materials, assembly, equilibrium,
stress. The C++ tests check the mechanics; these check the binding: shapes, types, errors."""
import threading

import numpy as np
import pytest


def rect(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=np.float64)


def plate(core, origin, normal, x_axis, ring, thickness=0.003175):
    opts = core.SectionOptions()
    opts.thickness = thickness
    opts.build_solid = True
    return core.build_section(core.Plane(origin, normal, x_axis), [ring], opts)


def cantilever(core, width=0.03):
    """A stand (x = 0), a base (y = 0) and a cantilever (z = 0.15) along +x (physics_shapes.hpp)."""
    return [
        plate(core, (0, 0, 0), (1, 0, 0), (0, 1, 0), rect(-0.1, 0.0, 0.1, 0.2)),
        plate(core, (0, 0, 0), (0, 1, 0), (-1, 0, 0), rect(-0.25, 0.0, 0.15, 0.1)),
        plate(core, (0, 0, 0.15), (0, 0, 1), (1, 0, 0), rect(-0.02, -width / 2, 0.2, width / 2)),
    ]


def test_material_presets(core):
    names = core.material_preset_names()
    assert {"acrylic", "birch_plywood", "mdf", "cardboard"} <= set(names)
    acrylic = core.material_preset("acrylic")
    assert acrylic.limit_stress == pytest.approx(65e6)
    assert acrylic.thickness == pytest.approx(0.003175)
    with pytest.raises(core.Error) as info:
        core.material_preset("balsa")
    assert info.value.code == core.ErrorCode.INVALID_ARGUMENT and "acrylic" in str(info.value)
    with pytest.raises(core.Error):
        core.Material("bad", -1.0, 1000.0, 0.003)
    custom = core.Material("ply", 40e6, 680.0, 0.004)
    assert (custom.name, custom.density) == ("ply", 680.0)


def test_cantilever_equilibrium_and_stress(core):
    m = core.material_preset("acrylic")
    load = core.PointLoad(2, (0.2, 0.0, 0.15), (0.0, 0.0, -0.2 * 9.81))
    a = core.make_assembly(cantilever(core), m, [load])
    assert a.num_plates == 3 and len(a.joints) >= 2 and len(a.contacts) >= 3
    assert a.gravity.shape == (3,) and a.gravity[2] == pytest.approx(-9.81)
    e = core.solve_equilibrium(a)
    assert e.stable and e.converged and e.problem == "" and e.residual < 1e-6
    weight = sum(p.mass for p in e.plates) * 9.81 + 0.2 * 9.81
    assert sum(c.force[2] for c in e.contacts) == pytest.approx(weight, rel=1e-6)
    assert all(c.normal >= 0.0 for c in e.contacts)
    assert len(e.joints) == len(a.joints) and e.joints[0].force.shape == (3,)
    o = core.StressOptions()
    o.keep_ratio = 0.05
    s = core.analyse_stress(a, e, o)
    assert len(s.plates) == 3 and s.worst_plate == 2 and s.max_ratio > 0.1
    # M/Z at the root (x = 0): tip load 0.2 kg at 0.2 m plus the arm's own weight
    t, b = m.thickness, 0.03
    arm = 0.2 * b * t * m.density
    moment = 0.2 * 9.81 * 0.2 + arm * 9.81 * 0.1
    x = core.evaluate_cross_section(a, e, 2, (0.01, 0.0), (0.0, 1.0))
    expected = (0.2 * 9.81 * 0.19 + arm * 9.81 * 0.19 * 0.19 / 0.2 / 2) / (t * t * b / 6)
    assert x.stress == pytest.approx(expected, rel=0.05)
    assert moment > 0 and x.kind == core.CrossSectionKind.REGULAR and x.p0.shape == (3,)
    segments, ratios, plates = s.segments()
    k = len(s.cross_sections)
    assert segments.shape == (k, 6) and ratios.shape == (k,) and plates.dtype == np.int32
    assert k > 0 and (ratios >= 0.05 - 1e-12).all()
    assert np.allclose(segments[0, :3], s.cross_sections[0].p0)
    o.min_length = 1.0  # longer than every chord: nothing is analysed
    none = core.analyse_stress(a, e, o)
    assert none.max_ratio == 0.0 and all(p.num_cross_sections == 0 for p in none.plates)
    o.min_length = -1.0
    with pytest.raises(core.Error):
        core.analyse_stress(a, e, o)


def test_unstable_model_is_reported_not_solved(core):
    m = core.material_preset("acrylic")
    plates = cantilever(core)[::2]  # stand and cantilever, no base: stands on a line
    e = core.solve_equilibrium(core.make_assembly(plates, m))
    assert not e.stable and e.problem and e.tipping
    with pytest.raises(core.Error):
        core.analyse_stress(core.make_assembly(plates, m), e)
    floating = cantilever(core) + [plate(core, (0, 0, 1.0), (0, 0, 1), (1, 0, 0), rect(0, 0, 0.1, 0.1))]
    e = core.solve_equilibrium(core.make_assembly(floating, m))
    assert not e.stable and 3 in e.floating


def test_argument_validation(core):
    m = core.material_preset("mdf")
    plates = cantilever(core)
    with pytest.raises(ValueError, match="point"):
        core.PointLoad(0, (1.0, 2.0), (0, 0, -1))
    with pytest.raises(core.Error, match="plate 7"):
        core.make_assembly(plates, m, [core.PointLoad(7, (0, 0, 0), (0, 0, -1))])
    with pytest.raises(core.Error):
        core.make_assembly([], m)
    with pytest.raises(core.Error):
        core.make_assembly(plates, m, gravity=(0, 0, 0))
    with pytest.raises(ValueError, match="gravity"):
        core.make_assembly(plates, m, gravity=(0, 0))
    a = core.make_assembly(plates, m)
    e = core.solve_equilibrium(a)
    with pytest.raises(ValueError, match="direction"):
        core.evaluate_cross_section(a, e, 2, (0.01, 0.0), (1.0,))
    with pytest.raises(core.Error):
        core.evaluate_cross_section(a, e, 9, (0.01, 0.0), (0.0, 1.0))
    o = core.PlateAssemblyOptions()
    assert np.isnan(o.ground_height) and o.contact_tolerance == pytest.approx(1e-4)


def test_solve_releases_the_gil(core):
    m = core.material_preset("acrylic")
    a = core.make_assembly(cantilever(core), m)
    results, errors = [], []

    def work():
        try:
            e = core.solve_equilibrium(a)
            results.append(core.analyse_stress(a, e).max_ratio)
        except Exception as exc:  # pragma: no cover - reported below
            errors.append(exc)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors and len(results) == 4 and len(set(results)) == 1
