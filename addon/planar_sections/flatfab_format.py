# SPDX-License-Identifier: GPL-3.0-or-later
"""FlatFab model files (``*.txt``): parser, Bézier sampling and unit/axis conversion (bpy-free).

FlatFab (McCrae, Umetani and Singh; GPLv3) is the interactive planar-section modeller of the
thesis's Chapter 5. A model is a list of section planes, each with closed piecewise-cubic Bézier
outlines in the plane's 2D frame (see docs/flatfab.md for the grammar)::

    HeaderParameters 1
    PlaneSketch N                 (or "FlatFab N")
    N times:  P x y z / T x y z / N x y z / B x y z     origin, x axis, normal, y axis
              [BoundaryCurves k]                         default 1; curve 0 outer, others holes
              k times:  SketchPoints m + m lines "x y"   (the raw stroke, ignored)
                        BezierPoints q + q lines "x y"   (q = 3s + 1, last point = first)

World (FlatFab) = P + x·T + y·B, in inches, Y up. Blender is Z up, in scene units:
:func:`to_blender` rotates (x, y, z) -> (x, -z, y) and scales inches to metres (0.0254) divided
by the scene's unit scale. The stored ``N`` is not trusted (some published files carry a stale
one): the normal is T × B.

Malformed input raises :class:`FlatFabError` naming the line, e.g. ``line 17: expected 'P x y z'``.
"""

import math
from dataclasses import dataclass, field

import numpy as np

INCH_M = 0.0254                   # metres per inch (FlatFab's model unit)
DEFAULT_THICKNESS_IN = 1.0 / 8.0  # FlatFab's default material thickness, inches
SAMPLES_PER_SEGMENT = 15          # FlatFab samples each cubic segment at t = j/15, j = 0..14

# FlatFab world (Y up) -> Blender world (Z up): a rotation of +90 degrees about X.
AXES_TO_BLENDER = np.array([[1.0, 0.0, 0.0],
                            [0.0, 0.0, -1.0],
                            [0.0, 1.0, 0.0]])

_ORTHO_TOLERANCE = 1e-3


class FlatFabError(ValueError):
    """A malformed FlatFab file; ``line`` is the 1-based line number (0 when not about a line)."""

    def __init__(self, line, message):
        super().__init__(f"line {line}: {message}" if line else message)
        self.line = line


@dataclass
class Curve:
    bezier: np.ndarray                 # (q, 2) control points, q = 3s + 1, in inches
    sketch: np.ndarray                 # (m, 2) the raw stroke (not the shape)
    line: int = 0                      # line of its "BezierPoints"


@dataclass
class Sketch:
    """One section: its plane (FlatFab world, inches) and its outlines (curve 0 outer)."""

    origin: np.ndarray                 # P
    x_axis: np.ndarray                 # T
    y_axis: np.ndarray                 # B
    stored_normal: np.ndarray          # N as written in the file (may be stale)
    curves: list = field(default_factory=list)
    line: int = 0                      # line of its "P"

    @property
    def normal(self):
        n = np.cross(self.x_axis, self.y_axis)
        return n / np.linalg.norm(n)

    def rings(self, per_segment=SAMPLES_PER_SEGMENT):
        """The outlines as polygons (k, 2), in inches in the plane's frame."""
        return [sample_bezier(c.bezier, per_segment) for c in self.curves]


@dataclass
class Model:
    sketches: list
    header: dict


class _Lines:
    def __init__(self, text):
        self.lines = text.splitlines()
        self.index = 0            # next line to read (0-based)

    @property
    def number(self):
        """1-based number of the line last read."""
        return self.index

    def next(self, expected):
        while self.index < len(self.lines):
            line = self.lines[self.index]
            self.index += 1
            if line.strip():
                return line.split()
        raise FlatFabError(self.index + 1, f"expected '{expected}', got the end of the file")

    def at_end(self):
        return all(not line.strip() for line in self.lines[self.index:])

    def peek_keyword(self):
        for line in self.lines[self.index:]:
            if line.strip():
                return line.split()[0]
        return None


def _numbers(lines, tokens, count, expected):
    try:
        values = [float(t) for t in tokens]
    except ValueError:
        raise FlatFabError(lines.number, f"expected '{expected}', got '{' '.join(tokens)}'") from None
    if len(values) != count:
        raise FlatFabError(lines.number, f"expected '{expected}', got '{' '.join(tokens)}'")
    if not all(math.isfinite(v) for v in values):
        raise FlatFabError(lines.number, f"non-finite number in '{' '.join(tokens)}'")
    return values


def _keyword_count(lines, keyword, pattern):
    tokens = lines.next(pattern)
    if not tokens or tokens[0] != keyword or len(tokens) != 2:
        raise FlatFabError(lines.number, f"expected '{pattern}', got '{' '.join(tokens)}'")
    try:
        count = int(tokens[1])
    except ValueError:
        raise FlatFabError(lines.number, f"expected '{pattern}', got '{' '.join(tokens)}'") from None
    if count < 0:
        raise FlatFabError(lines.number, f"negative count in '{' '.join(tokens)}'")
    return count


def _vector(lines, keyword):
    pattern = f"{keyword} x y z"
    tokens = lines.next(pattern)
    if not tokens or tokens[0] != keyword:
        raise FlatFabError(lines.number, f"expected '{pattern}', got '{' '.join(tokens)}'")
    return np.array(_numbers(lines, tokens[1:], 3, pattern))


def _points(lines, count):
    points = np.empty((count, 2))
    for i in range(count):
        points[i] = _numbers(lines, lines.next("x y"), 2, "x y")
    return points


def _curve(lines):
    sketch = _points(lines, _keyword_count(lines, "SketchPoints", "SketchPoints m"))
    q = _keyword_count(lines, "BezierPoints", "BezierPoints q")
    line = lines.number
    if q < 4 or (q - 1) % 3:
        raise FlatFabError(line, f"BezierPoints {q}: a closed cubic Bézier curve needs 3s + 1 "
                                 f"points (4, 7, 10, ...)")
    bezier = _points(lines, q)
    scale = max(1.0, float(np.abs(bezier).max()))
    if np.abs(bezier[0] - bezier[-1]).max() > 1e-6 * scale:
        raise FlatFabError(line, f"BezierPoints {q}: the curve is not closed (its last point "
                                 f"differs from its first)")
    return Curve(bezier=bezier, sketch=sketch, line=line)


def _unit(vector, name, line):
    length = float(np.linalg.norm(vector))
    if abs(length - 1.0) > _ORTHO_TOLERANCE:
        raise FlatFabError(line, f"{name} is not a unit vector (length {length:.6g})")
    return vector / length


def _sketch(lines):
    origin = _vector(lines, "P")
    line = lines.number
    x_axis = _unit(_vector(lines, "T"), "T", lines.number)
    normal = _vector(lines, "N")
    y_axis = _unit(_vector(lines, "B"), "B", lines.number)
    if abs(float(x_axis @ y_axis)) > _ORTHO_TOLERANCE:
        raise FlatFabError(lines.number, "T and B are not perpendicular")
    y_axis = y_axis - (y_axis @ x_axis) * x_axis
    y_axis /= np.linalg.norm(y_axis)
    count = 1
    if lines.peek_keyword() == "BoundaryCurves":
        count = _keyword_count(lines, "BoundaryCurves", "BoundaryCurves k")
        if count < 1:
            raise FlatFabError(lines.number, "BoundaryCurves 0: a section needs an outer curve")
    curves = [_curve(lines) for _ in range(count)]
    return Sketch(origin=origin, x_axis=x_axis, y_axis=y_axis, stored_normal=normal,
                  curves=curves, line=line)


def parse(text):
    """A :class:`Model` from the text of a FlatFab file; raises FlatFabError."""
    lines = _Lines(text)
    header = {}
    tokens = lines.next("HeaderParameters 1")
    if tokens[0] == "HeaderParameters":
        if len(tokens) != 2:
            raise FlatFabError(lines.number, f"expected 'HeaderParameters 1', got '{' '.join(tokens)}'")
        header["HeaderParameters"] = tokens[1]
        tokens = lines.next("PlaneSketch N")
    if tokens[0] not in ("PlaneSketch", "FlatFab") or len(tokens) != 2:
        raise FlatFabError(lines.number, f"expected 'PlaneSketch N', got '{' '.join(tokens)}'")
    try:
        count = int(tokens[1])
    except ValueError:
        raise FlatFabError(lines.number, f"expected 'PlaneSketch N', got '{' '.join(tokens)}'") from None
    if count < 0:
        raise FlatFabError(lines.number, f"negative section count in '{' '.join(tokens)}'")
    header[tokens[0]] = count
    sketches = [_sketch(lines) for _ in range(count)]
    if not lines.at_end():
        tokens = lines.next("")
        raise FlatFabError(lines.number, f"unexpected '{' '.join(tokens)}' after the "
                                         f"{count} sections the header announces")
    return Model(sketches=sketches, header=header)


def read(path):
    """Parse a FlatFab file; raises FlatFabError (malformed) or OSError (unreadable)."""
    with open(path, "r", encoding="utf-8", errors="strict") as handle:
        try:
            text = handle.read()
        except UnicodeDecodeError:
            raise FlatFabError(0, "not a text file (invalid UTF-8)") from None
    return parse(text)


def sample_bezier(points, per_segment=SAMPLES_PER_SEGMENT):
    """A closed piecewise-cubic Bézier curve (q = 3s + 1 control points) as a polygon of
    s × per_segment points: each segment at t = j/per_segment, j = 0 .. per_segment - 1
    (the closing point is not repeated)."""
    points = np.asarray(points, dtype=np.float64)
    segments = (len(points) - 1) // 3
    if segments < 1 or len(points) != 3 * segments + 1:
        raise ValueError(f"a piecewise-cubic Bézier curve needs 3s + 1 points, got {len(points)}")
    t = np.arange(per_segment, dtype=np.float64)[:, None] / per_segment
    basis = np.hstack([(1 - t) ** 3, 3 * (1 - t) ** 2 * t, 3 * (1 - t) * t ** 2, t ** 3])
    out = np.empty((segments * per_segment, 2))
    for s in range(segments):
        out[s * per_segment:(s + 1) * per_segment] = basis @ points[3 * s:3 * s + 4]
    return out


def blender_scale(unit_scale=1.0):
    """Blender units per FlatFab inch for a scene whose unit scale is ``unit_scale`` (metres
    per Blender unit)."""
    if not (unit_scale > 0.0 and math.isfinite(unit_scale)):
        raise ValueError(f"the scene's unit scale must be positive, got {unit_scale}")
    return INCH_M / unit_scale


def to_blender(sketch, unit_scale=1.0):
    """The sketch's plane in Blender world coordinates: (origin, x_axis, normal), origin in
    Blender units; the 2D points scale by :func:`blender_scale` (the rotation keeps them)."""
    s = blender_scale(unit_scale)
    return (AXES_TO_BLENDER @ sketch.origin * s, AXES_TO_BLENDER @ sketch.x_axis,
            AXES_TO_BLENDER @ sketch.normal)
