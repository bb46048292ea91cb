# SPDX-License-Identifier: GPL-3.0-or-later
"""Cut sheets for laser cutters (bpy-free): slotted parts, kerf compensation, nesting, drawing.

The pipeline (thesis Sections 3.1.6, 5.5.2 and 7.3; docs/fabrication.md):

1. ``build_parts``: section records (plane matrix + contours, as section objects store them)
   become core Sections; ``core.cut_slits`` cuts the interlocking slits (width = material
   thickness + clearance, wider for non-orthogonal joints); outlines are converted to mm.
2. Kerf: the cut path is the slotted region grown by half the kerf (``core.offset_region``,
   Clipper): outlines move outward, holes and slits inward, so the part comes out true to size.
3. ``layout``: parts are nested onto as few sheets as possible (``nesting="libnest2d"``, the
   default: ``core.nest_parts``, libnest2d's no-fit-polygon placer on the parts' convex hulls,
   turned in ``rotation_step`` steps), or (``nesting="shelf"``, and as a fallback) every part is
   turned to the angle that gives the smallest bounding box and the boxes are packed by
   first-fit decreasing-height shelves (with a 90 degree turn when that fits). Either way parts
   never overlap and never leave the sheet's margin; see docs/fabrication.md.
4. ``sheet_entities``: what to draw, in laser-safe order: holes, then slits (each in its
   partner's colour, numbered with the joint number on both parts), then the outline that
   contains them; labels last, on an engraving layer, in a single-stroke font.

Writers (svg_sheets.py, dxf_sheets.py) only serialise ``sheet_entities``. Every step is
deterministic; impossible settings raise ``CutSheetError`` before anything is written.
"""

import colorsys
import dataclasses
import math
import re

import numpy as np

from . import stroke_font


class CutSheetError(ValueError):
    """Settings or input that cannot give cut sheets; nothing is written."""


MATERIAL_PRESETS = {
    # name: (label, thickness mm, kerf mm, clearance mm)
    "PLYWOOD_3MM": ("3 mm plywood", 3.0, 0.2, 0.1),
    "ACRYLIC_1_8IN": ('1/8" acrylic', 3.175, 0.15, 0.05),
    "CARDBOARD_4MM": ("4 mm cardboard", 4.0, 0.3, 0.4),
    "PAPER": ("paper (160 g/m2)", 0.2, 0.1, 0.1),
}

NESTING_METHODS = ("libnest2d", "shelf")
ENGRAVE_COLOUR = "#0000ff"
OUTLINE_LAYER, HOLE_LAYER, SLIT_LAYER, ENGRAVE_LAYER = "CUT_OUTLINE", "CUT_HOLES", "CUT_SLITS", "ENGRAVE"


@dataclasses.dataclass
class SheetSettings:
    """Manufacturing settings, in millimetres (as laser software and slicers use)."""
    sheet_width: float = 600.0
    sheet_height: float = 400.0
    thickness: float = 3.0       # material thickness: slit width = thickness + clearance
    kerf: float = 0.2            # tool (beam) diameter; paths offset by kerf / 2
    clearance: float = 0.1       # added to every slit's width
    spacing: float = 3.0         # between parts
    margin: float = 5.0          # kept free along the sheet's edges
    mm_per_unit: float = 1000.0  # model units to mm (1000: the model is in metres)
    labels: bool = True
    label_height: float = 4.0    # cap height of engraved labels
    rotation_step: float = 15.0  # degrees tried when turning parts for nesting (0: no turning)
    nesting: str = "libnest2d"   # "libnest2d" (hull no-fit-polygon nesting) or "shelf" (boxes)
    paper_mode: bool = False     # foldable material (3.1.7): locked cycles get bridges and holes
    bridge_fraction: float = 0.2  # paper mode: bridge length / shared segment length

    @classmethod
    def from_preset(cls, name, **overrides):
        if name not in MATERIAL_PRESETS:
            raise CutSheetError(f"unknown material preset {name!r}; known: {', '.join(MATERIAL_PRESETS)}")
        _, t, k, c = MATERIAL_PRESETS[name]
        values = {"thickness": t, "kerf": k, "clearance": c}
        values.update(overrides)
        return cls(**values)

    def validate(self):
        def positive(name):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise CutSheetError(f"{name.replace('_', ' ')} must be a positive number of mm, got {v!r}")

        def non_negative(name):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                raise CutSheetError(f"{name.replace('_', ' ')} must be >= 0 mm, got {v!r}")

        for n in ("sheet_width", "sheet_height", "thickness", "mm_per_unit", "label_height"):
            positive(n)
        for n in ("kerf", "clearance", "spacing", "margin", "rotation_step"):
            non_negative(n)
        if 2 * self.margin >= min(self.sheet_width, self.sheet_height):
            raise CutSheetError(f"a margin of {self.margin} mm leaves no room on a "
                                f"{self.sheet_width} x {self.sheet_height} mm sheet")
        if not 0.0 < self.bridge_fraction < 1.0:
            raise CutSheetError(f"bridge fraction must be between 0 and 1, got {self.bridge_fraction!r}")
        if self.nesting not in NESTING_METHODS:
            raise CutSheetError(f"nesting must be one of {', '.join(NESTING_METHODS)}, "
                                f"got {self.nesting!r}")
        if self.kerf >= self.thickness + self.clearance:
            raise CutSheetError(f"a kerf of {self.kerf} mm would close slits of "
                                f"{self.thickness + self.clearance} mm")


@dataclasses.dataclass
class SlitMark:
    joint: int          # joint number shown on both parts (1-based)
    partner: int        # part index of the section sliding in
    mouth: np.ndarray   # (2,) mm, part frame
    end: np.ndarray     # (2,) mm
    width: float        # mm, before kerf


@dataclasses.dataclass
class Part:
    index: int
    name: str
    colour: str
    rings: list          # slotted outline (mm, part frame): outer CCW, holes CW
    cut_rings: list      # kerf-compensated cut path, same convention
    slits: list          # [SlitMark]
    area: float          # mm^2, slotted
    label_point: np.ndarray
    angle: float = 0.0   # degrees, chosen by layout
    sheet: int = -1
    offset: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(2))

    @property
    def label(self):
        return f"P{self.index + 1}"

    def to_sheet(self, points):
        """Part-frame points (k,2) mm to sheet coordinates (mm, y up from the bottom edge)."""
        return _rotate(np.asarray(points, dtype=np.float64), self.angle) + self.offset


@dataclasses.dataclass
class Layout:
    settings: SheetSettings
    parts: list
    sheets: list          # [[part index, ...] per sheet]
    joints: list          # [(joint number, part a, part b, loose)]
    warnings: list


def part_colour(i):
    """A distinct, deterministic colour per part (golden-ratio hues)."""
    r, g, b = colorsys.hsv_to_rgb((i * 0.618033988749895) % 1.0, 0.85, 0.8)
    return "#{:02x}{:02x}{:02x}".format(round(r * 255), round(g * 255), round(b * 255))


def _rotate(points, angle_deg):
    a = math.radians(angle_deg)
    c, s = math.cos(a), math.sin(a)
    return points @ np.array([[c, s], [-s, c]])


def section_from_record(core, record):
    """A core Section from a record {"matrix": 4x4, "contours": ps_contours list}."""
    plane = core.Plane.from_matrix(np.asarray(record["matrix"], dtype=np.float64).reshape(4, 4))
    rings = []
    for c in record["contours"]:
        pts = np.ascontiguousarray(np.asarray(c["points"], dtype=np.float64).reshape(-1, 2))
        if len(pts) >= 3:
            rings.append(pts)
    opts = core.SectionOptions()
    opts.build_solid = False
    return core.build_section(plane, rings, opts)


def _label_point(rings):
    """A point well inside the region (the sample farthest from the boundary)."""
    outer = max(rings, key=lambda r: _area(r))
    lo, hi = outer.min(axis=0), outer.max(axis=0)
    n = 24
    xs = np.linspace(lo[0], hi[0], n + 2)[1:-1]
    ys = np.linspace(lo[1], hi[1], n + 2)[1:-1]
    pts = np.array([(x, y) for y in ys for x in xs])
    inside = np.zeros(len(pts), dtype=bool)
    dist = np.full(len(pts), np.inf)
    for r in rings:
        a, b = r, np.roll(r, -1, axis=0)
        # even-odd inside test
        cond = (a[:, 1][None, :] > pts[:, 1][:, None]) != (b[:, 1][None, :] > pts[:, 1][:, None])
        with np.errstate(divide="ignore", invalid="ignore"):
            xcross = a[:, 0][None, :] + (pts[:, 1][:, None] - a[:, 1][None, :]) * \
                (b[:, 0] - a[:, 0])[None, :] / (b[:, 1] - a[:, 1])[None, :]
        inside ^= (np.sum(cond & (pts[:, 0][:, None] < xcross), axis=1) % 2).astype(bool)
        d = b - a
        L2 = np.maximum((d * d).sum(axis=1), 1e-30)
        t = np.clip(((pts[:, None, :] - a[None]) * d[None]).sum(axis=2) / L2[None], 0, 1)
        proj = a[None] + t[..., None] * d[None]
        dist = np.minimum(dist, np.sqrt(((pts[:, None, :] - proj) ** 2).sum(axis=2)).min(axis=1))
    dist[~inside] = -1.0
    return pts[int(np.argmax(dist))]


def _area(ring):
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def build_parts(core, records, settings):
    """Slotted, kerf-compensated parts of the section records; (parts, joints, warnings).

    records: [{"name": str, "matrix": 4x4, "contours": [...]}] as section objects store them.
    """
    settings.validate()
    if not records:
        raise CutSheetError("no sections to cut")
    sections = [section_from_record(core, r) for r in records]
    for rec, sec in zip(records, sections):
        if sec.empty:
            raise CutSheetError(f"section {rec['name']!r} has no closed contour to cut")
    mm = settings.mm_per_unit
    opts = core.SlitOptions()
    opts.clearance = settings.clearance / mm
    opts.build_solids = False
    result = core.cut_slits(sections, [settings.thickness / mm] * len(sections), opts)
    names = [r["name"] for r in records]
    warnings = [_name_sections(w, names) for w in result.warnings]
    paper = paper_joints(core, sections, result, settings) if settings.paper_mode else {}
    for k, folding in sorted(paper.items()):
        j = result.joints[k]
        rigid = j.b if folding == j.a else j.a
        warnings.append(f"joint {k + 1}: {names[folding]} is cut along the line but for a bridge "
                        f"that folds through a hole in {names[rigid]} (paper mode, 3.1.7)")
    parts = []
    for i, (rec, slotted) in enumerate(zip(records, result.parts)):
        if paper:
            slotted = _paper_part(core, sections, result, paper, i, settings)
        rings = [np.asarray(c.points, dtype=np.float64) * mm for c in slotted.contours]
        cut = core.offset_region([np.ascontiguousarray(r) for r in rings], settings.kerf / 2.0)
        cut = [np.asarray(r, dtype=np.float64) for r in cut]
        slits = []
        for s in result.slits:
            if s.section == i and s.joint not in paper:
                slits.append(SlitMark(joint=s.joint + 1, partner=s.partner,
                                      mouth=np.asarray(s.mouth) * mm, end=np.asarray(s.end) * mm,
                                      width=s.width * mm))
        parts.append(Part(index=i, name=rec["name"], colour=part_colour(i), rings=rings,
                          cut_rings=cut, slits=slits, area=slotted.area * mm * mm,
                          label_point=_label_point(rings)))
    joints = [(k + 1, j.a, j.b, bool(j.loose)) for k, j in enumerate(result.joints)]
    return parts, joints, warnings


def paper_joints(core, sections, result, settings):
    """Paper mode (thesis 3.1.7): {joint index: the part that folds} for every joint of the
    sections whose removal the assembly checks suggest (they break every locked cycle). Such a
    part is not slid in: it is cut along each of its shared segments except for a bridge in the
    middle, folded into strips that pass through a hole cut in the partner for the bridge, and
    unfolded on the other side, as the thesis's induction constructs (Figure 3.5)."""
    report = core.check_assembly(sections)
    folding = set(report.suggested_removals)
    out = {}
    for k, j in enumerate(result.joints):
        if j.a in folding or j.b in folding:
            out[k] = j.a if j.a in folding else j.b
    return out


def _frame_point(section, p):
    m = np.asarray(section.plane.matrix(), dtype=np.float64)
    d = np.asarray(p, dtype=np.float64) - m[:3, 3]
    return np.array([d @ m[:3, 0], d @ m[:3, 1]])


def _strip(a, b, width):
    """Rectangle (4,2) along a->b, ``width`` wide, CCW."""
    u = (b - a) / max(np.linalg.norm(b - a), 1e-300)
    n = np.array([-u[1], u[0]]) * width / 2
    return np.ascontiguousarray([a - n, b - n, b + n, a + n])


def _paper_part(core, sections, result, paper, i, settings):
    """Part i's slotted Section in paper mode: its rigid slits, plus for every paper joint either
    the two cuts beside the bridge (the folding part) or the bridge's hole (the partner)."""
    mm = settings.mm_per_unit
    t = settings.thickness / mm
    c = settings.clearance / mm
    cutters = [np.array(s.rectangle) for s in result.slits
               if s.section == i and s.joint not in paper]
    for k, folding in paper.items():
        j = result.joints[k]
        if i not in (j.a, j.b):
            continue
        p0, p1 = _frame_point(sections[i], j.p0), _frame_point(sections[i], j.p1)
        length = float(np.linalg.norm(p1 - p0))
        if length <= 0:
            continue
        u = (p1 - p0) / length
        mid, half = (p0 + p1) / 2, settings.bridge_fraction * length / 2
        reach = t + c  # run the cuts past the segment's ends, off the outline
        if i == folding:
            cutters.append(_strip(p0 - u * reach, mid - u * half, t + c))
            cutters.append(_strip(mid + u * half, p1 + u * reach, t + c))
        else:
            cutters.append(_strip(mid - u * (half + c / 2), mid + u * (half + c / 2), t + c))
    rings = [np.ascontiguousarray(np.asarray(ct.points, dtype=np.float64))
             for ct in sections[i].contours]
    if cutters:
        rings = [np.ascontiguousarray(r) for r in core.region_difference(rings, cutters)]
    options = core.SectionOptions()
    options.build_solid = False
    return core.build_section(sections[i].plane, rings, options)


def _name_sections(message, names):
    # The core says "sections 3 and 5" / "section 3"; add the objects' names.
    return re.sub(r"(?<=section )(\d+)|(?<=sections )(\d+)|(?<= and )(\d+)",
                  lambda m: _sub(m, names), message)


def _sub(m, names):
    i = int(m.group(0))
    return f"{i} ({names[i]})" if 0 <= i < len(names) else m.group(0)


def _bbox(rings):
    pts = np.vstack(rings)
    return pts.min(axis=0), pts.max(axis=0)


def _best_angle(part, step):
    outline = [r for r in part.cut_rings if _area(r) > 0] or part.cut_rings
    best = (math.inf, 0.0)
    angles = [0.0] if step <= 0 else [k * step for k in range(int(math.ceil(180.0 / step)))]
    for a in angles:
        lo, hi = _bbox([_rotate(r, a) for r in outline])
        area = float(np.prod(hi - lo))
        if area < best[0] * (1 - 1e-9):
            best = (area, a)
    return best[1]


def layout(core, records, settings):
    """Parts nested onto as few sheets as this packer manages; a Layout."""
    parts, joints, warnings = build_parts(core, records, settings)
    uw = settings.sheet_width - 2 * settings.margin
    uh = settings.sheet_height - 2 * settings.margin
    boxes = []
    for p in parts:
        a = _best_angle(p, settings.rotation_step)
        lo, hi = _bbox([_rotate(r, a) for r in p.cut_rings])
        w, h = hi - lo
        fits = w <= uw and h <= uh
        fits_turned = h <= uw and w <= uh
        if not fits and fits_turned:
            a += 90.0
            lo, hi = _bbox([_rotate(r, a) for r in p.cut_rings])
            w, h = hi - lo
        elif not fits:
            raise CutSheetError(
                f"part {p.label} ({p.name}) is {w:.1f} x {h:.1f} mm, larger than the usable "
                f"{uw:.1f} x {uh:.1f} mm of a {settings.sheet_width:g} x {settings.sheet_height:g} mm "
                f"sheet with {settings.margin:g} mm margins")
        p.angle = a % 360.0
        boxes.append((p, lo, w, h))
    if settings.nesting == "libnest2d" and hasattr(core, "nest_parts"):
        try:
            members = _nest(core, parts, settings, uw, uh)
            return Layout(settings=settings, parts=parts, sheets=members, joints=joints,
                          warnings=warnings)
        except core.Error as exc:  # fall back to the shelf packer, and say so
            warnings.append(f"libnest2d nesting failed ({exc}); parts packed in shelves")
    # First-fit decreasing height shelves.
    order = sorted(range(len(boxes)), key=lambda k: (-round(boxes[k][3], 6), -round(boxes[k][2], 6), k))
    sheets = []      # per sheet: list of shelves [y, height, x_next]
    members = []
    for k in order:
        p, lo, w, h = boxes[k]
        placed = None
        for si, shelves in enumerate(sheets):
            for shelf in shelves:
                if h <= shelf[1] + 1e-9 and shelf[2] + w <= uw + 1e-9:
                    placed = (si, shelf[2], shelf[0])
                    shelf[2] += w + settings.spacing
                    break
            if placed:
                break
            top = shelves[-1][0] + shelves[-1][1] + settings.spacing if shelves else 0.0
            if top + h <= uh + 1e-9:
                shelves.append([top, h, w + settings.spacing])
                placed = (si, 0.0, top)
                break
        if not placed:
            sheets.append([[0.0, h, w + settings.spacing]])
            members.append([])
            placed = (len(sheets) - 1, 0.0, 0.0)
        si, x, y = placed
        p.sheet = si
        p.offset = np.array([settings.margin + x, settings.margin + y]) - lo
        members[si].append(p.index)
    for m in members:
        m.sort()
    return Layout(settings=settings, parts=parts, sheets=members, joints=joints, warnings=warnings)


def _nest(core, parts, settings, uw, uh):
    """libnest2d nesting of the kerf-compensated parts (core.nest_parts); sets every part's
    sheet, angle and offset; returns the part indices per sheet."""
    options = core.NestOptions()
    options.width, options.height, options.spacing = uw, uh, settings.spacing
    step = settings.rotation_step
    options.rotations = max(1, int(round(360.0 / step))) if step > 0 else 1
    result = core.nest_parts([[np.ascontiguousarray(r) for r in p.cut_rings] for p in parts],
                             options)
    members = [[] for _ in range(result.num_sheets)]
    for p, placement in zip(parts, result.placements):
        p.sheet = int(placement.sheet)
        p.angle = math.degrees(placement.angle) % 360.0
        p.offset = np.asarray(placement.translation, dtype=np.float64) + settings.margin
        members[p.sheet].append(p.index)
    members = [m for m in members if m]
    renumber = {old: new for new, old in enumerate(sorted({p.sheet for p in parts}))}
    for p in parts:
        p.sheet = renumber[p.sheet]
    for m in members:
        m.sort()
    return members


@dataclasses.dataclass
class Entity:
    """One thing to draw: a polyline in sheet mm (y up), in cut order."""
    kind: str        # "hole", "slit", "outline", "label"
    layer: str
    colour: str
    points: np.ndarray
    closed: bool
    part: int


def _split_outline(part, ring):
    """Runs of consecutive edges of an outer cut ring: (slit index or -1, points)."""
    n = len(ring)
    flags = np.full(n, -1, dtype=int)
    mids = 0.5 * (ring + np.roll(ring, -1, axis=0))
    tol = 1e-6
    for si, s in enumerate(part.slits):
        d = s.end - s.mouth
        depth = float(np.linalg.norm(d))
        if depth <= 0:
            continue
        u = d / depth
        v = np.array([-u[1], u[0]])
        rel = mids - s.mouth
        along = rel @ u
        across = np.abs(rel @ v)
        hit = (along >= -tol) & (along <= depth + tol) & (across <= s.width / 2 + tol) & (flags < 0)
        flags[hit] = si
    if np.all(flags < 0):
        return [(-1, ring)]
    # Rotate so that a run starts at index 0.
    start = next(i for i in range(n) if flags[i] != flags[i - 1])
    runs = []
    cur = [start]
    for k in range(1, n + 1):
        i = (start + k) % n
        if k < n and flags[i] == flags[cur[0]]:
            cur.append(i)
        else:
            pts = np.array([ring[j] for j in cur] + [ring[(cur[-1] + 1) % n]])
            runs.append((int(flags[cur[0]]), pts))
            cur = [i]
    return runs


def sheet_entities(lay, sheet_index):
    """The sheet's drawing in laser-safe order: every part's holes and slits before its outline;
    engraved labels last."""
    s = lay.settings
    ents = []
    labels = []
    for pi in lay.sheets[sheet_index]:
        p = lay.parts[pi]
        for ring in p.cut_rings:
            if _area(ring) < 0:
                ents.append(Entity("hole", HOLE_LAYER, p.colour, p.to_sheet(ring), True, pi))
        outline_runs = []
        for ring in p.cut_rings:
            if _area(ring) < 0:
                continue
            for flag, pts in _split_outline(p, ring):
                if flag >= 0:
                    partner = lay.parts[p.slits[flag].partner]
                    ents.append(Entity("slit", SLIT_LAYER, partner.colour, p.to_sheet(pts), False, pi))
                else:
                    outline_runs.append(pts)
        for pts in outline_runs:
            ents.append(Entity("outline", OUTLINE_LAYER, p.colour, p.to_sheet(pts),
                               _is_whole_ring(p, pts), pi))
        if s.labels:
            h = s.label_height
            for line in stroke_font.strokes(p.label, *p.label_point, h):
                labels.append(Entity("label", ENGRAVE_LAYER, ENGRAVE_COLOUR, p.to_sheet(np.array(line)), False, pi))
            for sl in p.slits:
                d = sl.end - sl.mouth
                n = np.linalg.norm(d)
                at = sl.end + (d / n) * (0.8 * h) if n > 0 else sl.end
                for line in stroke_font.strokes(str(sl.joint), *at, 0.6 * h):
                    labels.append(Entity("label", ENGRAVE_LAYER, lay.parts[sl.partner].colour,
                                         p.to_sheet(np.array(line)), False, pi))
    return ents + labels


def _is_whole_ring(part, pts):
    # An outline run is a whole ring when it is one of the cut rings itself (no slit in it).
    return any(len(r) == len(pts) and np.array_equal(r, pts) for r in part.cut_rings)
