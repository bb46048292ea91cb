# SPDX-License-Identifier: GPL-3.0-or-later
"""Cut sheets (addon/planar_sections/cut_sheets.py, svg_sheets.py, dxf_sheets.py,
sheet_export.py): bpy-free, so tested here with the compiled module passed in. Geometry is read
back from the written SVG and DXF files, not from the layout objects."""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[3] / "addon"))
from planar_sections import cut_sheets, sheet_export  # noqa: E402  (bpy-free modules)

SVG = "{http://www.w3.org/2000/svg}"


def ring_disc(r, n=96):
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return np.ascontiguousarray(np.c_[r * np.cos(a), r * np.sin(a)])


def square(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=np.float64)


def make_records(core, specs):
    secs, names = [], []
    opts = core.SectionOptions()
    opts.build_solid = False
    for name, origin, normal, x_axis, rings in specs:
        secs.append(core.build_section(core.Plane(origin, normal, x_axis), rings, opts))
        names.append(name)
    return sheet_export.records_from_sections(secs, names)


@pytest.fixture()
def discs(core):
    # Two orthogonal discs of radius 0.1 m (200 mm across) and a washer (square with a hole).
    return make_records(core, [
        ("A", (0, 0, 0), (0, 0, 1), (1, 0, 0), [ring_disc(0.1)]),
        ("B", (0, 0, 0), (1, 0, 0), (0, 1, 0), [ring_disc(0.1)]),
        ("W", (5, 5, 5), (0, 0, 1), (1, 0, 0), [square(0, 0, 0.05, 0.05), square(0.02, 0.02, 0.03, 0.03)]),
    ])


def parse_svg(path):
    root = ET.parse(path).getroot()
    paths = []
    for g in root.iter(SVG + "g"):
        for p in g.iter(SVG + "path"):
            nums = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?", p.get("d"))]
            pts = np.array(nums).reshape(-1, 2)
            paths.append({"part": g.get("data-part"), "layer": g.get("data-layer"),
                          "kind": p.get("class"), "stroke": p.get("stroke"), "points": pts,
                          "closed": p.get("d").endswith("Z")})
    return root, paths


def segments(paths):
    segs = []
    for p in paths:
        pts = p["points"]
        if p["closed"]:
            pts = np.vstack([pts, pts[:1]])
        segs.extend(zip(pts[:-1], pts[1:]))
    return np.array(segs)


def inside(point, segs):
    a, b = segs[:, 0], segs[:, 1]
    cond = (a[:, 1] > point[1]) != (b[:, 1] > point[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        x = a[:, 0] + (point[1] - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return bool(np.sum(cond & (point[0] < x)) % 2)


def crossings(s1, s2):
    p, r = s1[:, None, 0], (s1[:, 1] - s1[:, 0])[:, None]
    q, s = s2[None, :, 0], (s2[:, 1] - s2[:, 0])[None]
    rxs = r[..., 0] * s[..., 1] - r[..., 1] * s[..., 0]
    qp = q - p
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qp[..., 0] * s[..., 1] - qp[..., 1] * s[..., 0]) / rxs
        u = (qp[..., 0] * r[..., 1] - qp[..., 1] * r[..., 0]) / rxs
    return int(np.sum((np.abs(rxs) > 1e-12) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)))


def export(core, records, out, **kw):
    settings = cut_sheets.SheetSettings(**kw)
    return sheet_export.export(core, records, str(out), settings)


def test_svg_has_mm_size_matching_viewbox_and_renders(core, discs, tmp_path):
    m = export(core, discs, tmp_path, sheet_width=300, sheet_height=250, margin=5, spacing=3)
    assert m["num_parts"] == 3
    for name in [f for f in m["files"] if f.endswith(".svg")]:
        root, paths = parse_svg(tmp_path / name)
        assert root.get("width") == "300mm" and root.get("height") == "250mm"
        assert root.get("viewBox") == "0 0 300 250"
        assert paths
        if shutil.which("rsvg-convert"):
            png = tmp_path / (name + ".png")
            subprocess.run(["rsvg-convert", "-o", str(png), str(tmp_path / name)], check=True)
            assert png.stat().st_size > 0
    assert not [f for f in os.listdir(tmp_path) if f.startswith(".tmp")]


def test_parts_inside_their_sheet_and_never_overlapping(core, tmp_path):
    # Twelve discs of different sizes on small sheets: several sheets, many neighbours.
    specs = [(f"D{i}", (10.0 * i, 0, 0), (0, 0, 1), (1, 0, 0), [ring_disc(0.02 + 0.01 * (i % 4))])
             for i in range(12)]
    m = export(core, make_records(core, specs), tmp_path, sheet_width=200, sheet_height=150,
               margin=4, spacing=2, kerf=0.3)
    assert m["num_sheets"] >= 2
    seen = set()
    for name in [f for f in m["files"] if f.endswith(".svg")]:
        _, paths = parse_svg(tmp_path / name)
        by_part = {}
        for p in paths:
            if p["kind"] != "label":
                by_part.setdefault(p["part"], []).append(p)
            pts = p["points"]
            assert pts[:, 0].min() >= 4 - 1e-6 and pts[:, 0].max() <= 200 - 4 + 1e-6
            assert pts[:, 1].min() >= 4 - 1e-6 and pts[:, 1].max() <= 150 - 4 + 1e-6
        seen |= set(by_part)
        parts = sorted(by_part)
        for i, a in enumerate(parts):
            sa = segments(by_part[a])
            for b in parts[i + 1:]:
                sb = segments(by_part[b])
                assert crossings(sa, sb) == 0, (a, b)
                assert not inside(sa[0, 0], sb) and not inside(sb[0, 0], sa), (a, b)
    assert seen == {f"P{i + 1}" for i in range(12)}


def test_kerf_moves_outlines_out_and_holes_in_by_half_the_kerf(core, tmp_path):
    rec = make_records(core, [("W", (0, 0, 0), (0, 0, 1), (1, 0, 0),
                               [square(0, 0, 0.05, 0.04), square(0.02, 0.01, 0.03, 0.02)])])
    sizes = {}
    for kerf in (0.0, 0.4):
        out = tmp_path / f"k{kerf}"
        export(core, rec, out, kerf=kerf, rotation_step=0, labels=False)
        _, paths = parse_svg(out / "sheet_1.svg")
        outline = [p["points"] for p in paths if p["kind"] == "outline"]
        hole = [p["points"] for p in paths if p["kind"] == "hole"]
        assert len(outline) == 1 and len(hole) == 1
        ext = lambda pts: pts.max(axis=0) - pts.min(axis=0)  # noqa: E731
        sizes[kerf] = (ext(outline[0]), ext(hole[0]))
    np.testing.assert_allclose(sizes[0.0][0], [50, 40], atol=1e-6)
    np.testing.assert_allclose(sizes[0.0][1], [10, 10], atol=1e-6)
    np.testing.assert_allclose(sizes[0.4][0], [50.4, 40.4], atol=1e-4)  # +kerf/2 each side
    np.testing.assert_allclose(sizes[0.4][1], [9.6, 9.6], atol=1e-4)    # -kerf/2 each side


def test_slits_cut_first_in_partner_colour_and_numbered_alike(core, discs, tmp_path):
    m = export(core, discs, tmp_path)
    parts = {p["label"]: p for p in m["parts"]}
    assert [s["partner"] for s in parts["P1"]["slits"]] == ["P2"]
    assert [s["partner"] for s in parts["P2"]["slits"]] == ["P1"]
    assert parts["P1"]["slits"][0]["joint"] == parts["P2"]["slits"][0]["joint"] == 1
    assert parts["P1"]["slits"][0]["width_mm"] == pytest.approx(3.0 + 0.1)
    assert parts["P3"]["slits"] == []
    _, paths = parse_svg(tmp_path / "sheet_1.svg")
    for label, partner in (("P1", "P2"), ("P2", "P1")):
        mine = [p for p in paths if p["part"] == label and p["kind"] != "label"]
        kinds = [p["kind"] for p in mine]
        assert "slit" in kinds and kinds.index("slit") < kinds.index("outline")
        slit = next(p for p in mine if p["kind"] == "slit")
        assert slit["stroke"] == parts[partner]["colour"]
        # The slit run is 100 mm deep (half the 200 mm chord) and its walls 3.1 - kerf apart.
        pts = slit["points"]
        assert np.ptp(pts, axis=0).max() == pytest.approx(100.0 - 0.1, abs=0.5)


def test_dxf_reads_back_with_the_same_outlines_in_mm(core, discs, tmp_path):
    ezdxf = pytest.importorskip("ezdxf")
    export(core, discs, tmp_path)
    doc = ezdxf.readfile(str(tmp_path / "sheet_1.dxf"))
    assert doc.units == ezdxf.units.MM
    _, paths = parse_svg(tmp_path / "sheet_1.svg")
    h = 400.0
    polys = [e for e in doc.modelspace().query("LWPOLYLINE") if e.dxf.layer != "SHEET"]
    assert len(polys) == len(paths)
    for e, p in zip(polys, paths):
        pts = np.array([(x, y) for x, y, *_ in e.get_points()])
        np.testing.assert_allclose(pts[:, 0], p["points"][:, 0], atol=1e-3)
        np.testing.assert_allclose(h - pts[:, 1], p["points"][:, 1], atol=1e-3)
        assert e.dxf.layer == p["layer"]


def test_export_is_deterministic(core, discs, tmp_path):
    export(core, discs, tmp_path / "a")
    export(core, discs, tmp_path / "b")
    names = sorted(os.listdir(tmp_path / "a"))
    assert names == sorted(os.listdir(tmp_path / "b"))
    for n in names:
        assert (tmp_path / "a" / n).read_bytes() == (tmp_path / "b" / n).read_bytes(), n


@pytest.mark.parametrize("kw, message", [
    ({"sheet_width": 100, "sheet_height": 100}, "larger than the usable"),
    ({"thickness": 0}, "thickness must be a positive"),
    ({"kerf": -1}, "kerf must be >= 0"),
    ({"margin": 300}, "leaves no room"),
    ({"kerf": 5}, "would close slits"),
])
def test_impossible_settings_give_a_clear_error_and_write_nothing(core, discs, tmp_path, kw, message):
    out = tmp_path / "out"
    with pytest.raises(cut_sheets.CutSheetError, match=message):
        export(core, discs, out, **kw)
    assert not out.exists()


def test_stale_sheets_of_an_earlier_export_are_removed(core, discs, tmp_path):
    m1 = export(core, discs, tmp_path, sheet_width=230, sheet_height=230)
    assert m1["num_sheets"] >= 2
    m2 = export(core, discs, tmp_path, sheet_width=600, sheet_height=600)
    assert m2["num_sheets"] == 1
    assert sorted(f for f in os.listdir(tmp_path) if f.startswith("sheet_")) == ["sheet_1.dxf", "sheet_1.svg"]
