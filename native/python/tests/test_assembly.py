# SPDX-License-Identifier: GPL-3.0-or-later
"""The assembly bindings: slits, assembly checks, region offsets (issue 4)."""
import numpy as np
import pytest


def disc(core, origin, normal, x_axis, r=1.0, n=128):
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    ring = np.ascontiguousarray(np.c_[r * np.cos(a), r * np.sin(a)])
    opts = core.SectionOptions()
    opts.build_solid = False
    return core.build_section(core.Plane(origin, normal, x_axis), [ring], opts)


def square(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=np.float64)


def test_orthogonal_discs_one_slit_each(core):
    a = disc(core, (0, 0, 0), (0, 0, 1), (1, 0, 0))
    b = disc(core, (0, 0, 0), (1, 0, 0), (0, 1, 0))
    (x,) = core.section_intersections([a, b])
    assert (x.a, x.b) == (0, 1)
    assert x.angle == pytest.approx(np.pi / 2)
    (seg,) = x.segments
    assert seg.length == pytest.approx(2.0)
    o = core.SlitOptions()
    o.clearance = 0.002
    r = core.cut_slits([a, b], [0.01, 0.02], o)
    assert len(r.joints) == 1 and len(r.slits) == 2 and list(r.warnings) == []
    sa, sb = r.slits[r.joints[0].slit_a], r.slits[r.joints[0].slit_b]
    assert sa.width == pytest.approx(0.022) and sb.width == pytest.approx(0.012)
    assert sa.depth == pytest.approx(1.0) and sb.depth == pytest.approx(1.0)
    assert sa.rectangle.shape == (4, 2) and not sa.rectangle.flags.writeable
    part = r.parts[0]
    assert part.area == pytest.approx(a.area - 0.022 * 1.0, abs=0.022 ** 2)
    assert part.solid_triangles.shape[0] > 0


def test_bad_slit_settings_raise_typed_errors(core):
    a = disc(core, (0, 0, 0), (0, 0, 1), (1, 0, 0))
    with pytest.raises(core.Error) as e:
        core.cut_slits([a], [0.0])
    assert e.value.code == core.ErrorCode.INVALID_ARGUMENT
    with pytest.raises(core.Error):
        core.cut_slits([a], [])


def test_check_assembly_triangle_is_locked(core):
    s = [disc(core, (0, 0, 0), (1, 0, 0), (0, 1, 0)),
         disc(core, (0, 0, 0), (0, 1, 0), (0, 0, 1)),
         disc(core, (0, 0, 0), (0, 0, 1), (1, 0, 0)),
         disc(core, (9, 0, 0), (0, 0, 1), (1, 0, 0))]
    r = core.check_assembly(s)
    assert not r.feasible and len(r.locked_cycles) == 1
    assert sorted(r.locked_cycles[0]) == [0, 1, 2]
    assert len(r.suggested_removals) == 1
    assert not r.connected and list(r.unconnected) == [3]
    assert len(r.edges) == 3


def test_offset_region_moves_outline_out_and_hole_in(core):
    rings = [square(0, 0, 10, 10), square(4, 4, 6, 6)]
    out = core.offset_region(rings, 0.5, core.OffsetJoin.MITER)
    assert len(out) == 2
    assert out[0][:, 0].min() == pytest.approx(-0.5)
    assert out[1][:, 0].min() == pytest.approx(4.5)
    with pytest.raises(TypeError):
        core.offset_region([square(0, 0, 1, 1).astype(np.float32)], 0.1)
    diff = core.region_difference([square(0, 0, 2, 2)], [square(0.5, -1, 1.5, 1)])
    assert len(diff) == 1
