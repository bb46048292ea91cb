# SPDX-License-Identifier: GPL-3.0-or-later
"""Paper mode for foldable material (thesis 3.1.7): locked cycles become bridges and holes."""
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[3] / "addon"))


def disc(core, normal, x_axis, r=0.05, n=96, origin=(0, 0, 0)):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    opts = core.SectionOptions()
    opts.build_solid = False
    return core.build_section(core.Plane(origin, normal, x_axis),
                              [np.ascontiguousarray(np.c_[r * np.cos(a), r * np.sin(a)])], opts)


def three_discs(core):
    from planar_sections import sheet_export

    # Off-centre, so that the three lines do not meet in one point (a bridge's hole would
    # then run into the partner's own slit).
    secs = [disc(core, (1, 0, 0), (0, 1, 0)), disc(core, (0, 1, 0), (0, 0, 1), origin=(0, 0.01, 0)),
            disc(core, (0, 0, 1), (1, 0, 0), origin=(0, 0, 0.015))]
    return sheet_export.records_from_sections(secs, ["a", "b", "c"])


def holes(part):
    return sum(1 for r in part.rings if np.cross(r - r.mean(0), np.roll(r, -1, 0) - r.mean(0)).sum() < 0)


def test_three_orthogonal_discs_assemble_in_paper(core, tmp_path):
    from planar_sections import cut_sheets, sheet_export

    records = three_discs(core)
    assert not core.check_assembly([cut_sheets.section_from_record(core, r) for r in records]).feasible
    rigid = cut_sheets.layout(core, records, cut_sheets.SheetSettings.from_preset("PAPER"))
    paper = cut_sheets.layout(core, records, cut_sheets.SheetSettings.from_preset("PAPER", paper_mode=True))
    notes = [w for w in paper.warnings if "paper mode" in w]
    assert len(notes) == 2  # the suggested removal meets both others
    folding = [p for p in paper.parts if len(p.slits) < len(rigid.parts[p.index].slits)]
    # The folding part keeps no slits (it is cut along both lines but for the bridges); each
    # partner keeps its rigid slit with the other partner and gains one hole for a bridge.
    f = min(folding, key=lambda p: len(p.slits))
    assert f.slits == []
    assert f.area < rigid.parts[f.index].area  # two cuts per line instead of one half slit
    for p in paper.parts:
        if p.index != f.index:
            assert len(p.slits) == 1
            assert holes(p) == holes(rigid.parts[p.index]) + 1
    m = sheet_export.export(core, records, str(tmp_path), cut_sheets.SheetSettings.from_preset(
        "PAPER", paper_mode=True))
    assert m["num_parts"] == 3 and any("paper mode" in w for w in m["warnings"])


def test_feasible_assemblies_are_unchanged_and_bad_bridge(core):
    from planar_sections import cut_sheets, sheet_export

    secs = [disc(core, (1, 0, 0), (0, 1, 0)), disc(core, (0, 1, 0), (0, 0, 1))]
    records = sheet_export.records_from_sections(secs, ["a", "b"])
    a = cut_sheets.layout(core, records, cut_sheets.SheetSettings())
    b = cut_sheets.layout(core, records, cut_sheets.SheetSettings(paper_mode=True))
    assert [p.area for p in a.parts] == pytest.approx([p.area for p in b.parts])
    with pytest.raises(cut_sheets.CutSheetError):
        cut_sheets.SheetSettings(paper_mode=True, bridge_fraction=1.5).validate()
