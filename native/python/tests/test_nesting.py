# SPDX-License-Identifier: GPL-3.0-or-later
"""Nesting binding (libnest2d) and its use by the cut sheets (issue 4; thesis 5.5, 7.3)."""
import pathlib
import sys
import math

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[3] / "addon"))


def rect(w, h):
    return np.array([[0, 0], [w, 0], [w, h], [0, h]], dtype=np.float64)


def placed(ring, p):
    c, s = math.cos(p.angle), math.sin(p.angle)
    return ring @ np.array([[c, s], [-s, c]]) + p.translation


def test_nest_parts_inside_and_apart(core):
    o = core.NestOptions()
    o.width, o.height, o.spacing = 200.0, 100.0, 2.0
    parts = [[rect(60, 40)] for _ in range(7)] + [[rect(150, 20)]]
    r = core.nest_parts(parts, o)
    assert r.num_sheets == 2 and len(r.placements) == len(parts)
    for part, p in zip(parts, r.placements):
        q = placed(part[0], p)
        assert q.min() >= -1e-6 and q[:, 0].max() <= 200 + 1e-6 and q[:, 1].max() <= 100 + 1e-6
    for i in range(len(parts)):
        for j in range(i + 1, len(parts)):
            if r.placements[i].sheet != r.placements[j].sheet:
                continue
            a = core.offset_region([placed(parts[i][0], r.placements[i])], 0.99)
            b = core.offset_region([placed(parts[j][0], r.placements[j])], 0.99)
            assert not core.region_intersection(a, b)


def test_nest_parts_errors(core):
    o = core.NestOptions()
    o.width, o.height = 50.0, 50.0
    with pytest.raises(core.Error):
        core.nest_parts([[rect(80, 80)]], o)
    o.rotations = 0
    with pytest.raises(core.Error):
        core.nest_parts([[rect(8, 8)]], o)


def test_cut_sheets_nest_no_worse_than_shelves(core):
    from planar_sections import cut_sheets, sheet_export

    discs = []
    for k in range(10):
        a = np.linspace(0, 2 * np.pi, 48, endpoint=False)
        ring = np.c_[np.cos(a), np.sin(a)] * (0.04 + 0.004 * k)
        opts = core.SectionOptions()
        opts.build_solid = False
        discs.append(core.build_section(core.Plane((0, 0, 0.1 * k), (0, 0, 1), (1, 0, 0)),
                                        [np.ascontiguousarray(ring)], opts))
    records = sheet_export.records_from_sections(discs, [f"d{k}" for k in range(10)])
    sheets = {}
    for nesting in ("shelf", "libnest2d"):
        settings = cut_sheets.SheetSettings(sheet_width=300, sheet_height=200, nesting=nesting)
        lay = cut_sheets.layout(core, records, settings)
        assert not [w for w in lay.warnings if "nesting failed" in w]
        sheets[nesting] = len(lay.sheets)
        for p in lay.parts:
            q = np.vstack([p.to_sheet(r) for r in p.cut_rings])
            assert q.min() >= settings.margin - 1e-6
            assert q[:, 0].max() <= 300 - settings.margin + 1e-6
            assert q[:, 1].max() <= 200 - settings.margin + 1e-6
    assert sheets["libnest2d"] <= sheets["shelf"]
    with pytest.raises(cut_sheets.CutSheetError):
        cut_sheets.SheetSettings(nesting="magic").validate()
