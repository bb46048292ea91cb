# SPDX-License-Identifier: GPL-3.0-or-later
"""Assembly order of cut parts (bpy-free): numbered steps with pictures (thesis 5.5, 7.3).

The order is breadth-first on the intersection graph (the joints of the cut sheets), from the
largest part of the largest connected group, so every part after the first slides onto parts already standing; at each step
the joints to close are listed with the numbers engraved beside the slits on both parts. Parts
of another connected group start a new group (the assembly checks flag them). The picture of
each step is an isometric view of the parts placed so far (grey) and the new one (its part
colour), drawn from the section records (planes and outlines in model space), all in one SVG
grid (``assembly.svg``), so the maker can follow it next to the sheets.
"""

import math
from xml.sax.saxutils import escape

import numpy as np

CELL_W, CELL_H, CAPTION_H, COLUMNS = 240.0, 200.0, 34.0, 3


def steps(lay):
    """[{"step", "part", "name", "joints": [{"joint", "partner"}], "new_group"}] (labels)."""
    parts = lay.parts
    if not parts:
        return []
    neighbours = {p.index: [] for p in parts}
    for number, a, b, _loose in lay.joints:
        neighbours[a].append((number, b))
        neighbours[b].append((number, a))
    # Connected groups, the biggest first; each starts from its largest part.
    group = {}
    for p in parts:
        if p.index in group:
            continue
        group[p.index], stack = p.index, [p.index]
        while stack:
            for _n, j in neighbours[stack.pop()]:
                if j not in group:
                    group[j] = p.index
                    stack.append(j)
    size = {g: sum(1 for v in group.values() if v == g) for g in set(group.values())}
    by_size = sorted(parts, key=lambda p: (-size[group[p.index]], -round(p.area, 6), p.index))
    placed, order = set(), []  # [(part index, starts a new group)]
    while len(placed) < len(parts):
        start = next(p.index for p in by_size if p.index not in placed)
        placed.add(start)
        queue, first = [start], True
        while queue:
            i = queue.pop(0)
            order.append((i, first and bool(order)))
            first = False
            for _number, j in sorted(neighbours[i]):
                if j not in placed:
                    placed.add(j)
                    queue.append(j)
    done, out = set(), []
    for k, (i, new_group) in enumerate(order):
        joints = sorted((n, j) for n, j in neighbours[i] if j in done)
        out.append({"step": k + 1, "part": parts[i].label, "name": parts[i].name,
                    "joints": [{"joint": n, "partner": parts[j].label} for n, j in joints],
                    "new_group": new_group})
        done.add(i)
    return out


def caption(step):
    text = f"{step['step']}. {step['part']}"
    if step["joints"]:
        text += " into " + ", ".join(f"{j['partner']} (slit {j['joint']})" for j in step["joints"])
    elif step["step"] > 1:
        text += " (separate group)" if step["new_group"] else ""
    else:
        text += " (base)"
    return text


def _world_rings(record):
    m = np.asarray(record["matrix"], dtype=np.float64)
    rings = []
    for c in record["contours"]:
        pts = np.asarray(c["points"], dtype=np.float64).reshape(-1, 2)
        if len(pts) >= 2:
            rings.append(pts @ m[:3, :2].T + m[:3, 3])
    return rings


def _isometric(points):
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    return np.c_[(x - y) * c, z + (x + y) * s]


def steps_svg(lay, records, step_list):
    """One SVG with a picture per step (isometric view) and its caption."""
    by_label = {p.label: p for p in lay.parts}
    projected = {p.label: [_isometric(r) for r in _world_rings(records[p.index])]
                 for p in lay.parts}
    all_points = [r for rings in projected.values() for r in rings]
    if all_points:
        pts = np.vstack(all_points)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
    else:
        lo, hi = np.zeros(2), np.ones(2)
    span = max(float((hi - lo).max()), 1e-12)
    scale = min(CELL_W - 20.0, CELL_H - CAPTION_H - 20.0) / span
    rows = max(1, math.ceil(len(step_list) / COLUMNS))
    width, height = COLUMNS * CELL_W, rows * CELL_H
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:g}" height="{height:g}" '
           f'viewBox="0 0 {width:g} {height:g}">',
           '<rect width="100%" height="100%" fill="#ffffff"/>']
    shown = []
    for k, step in enumerate(step_list):
        ox, oy = (k % COLUMNS) * CELL_W, (k // COLUMNS) * CELL_H
        out.append(f'<g id="step_{step["step"]}">')
        out.append(f'<rect x="{ox + 2:g}" y="{oy + 2:g}" width="{CELL_W - 4:g}" '
                   f'height="{CELL_H - 4:g}" fill="none" stroke="#cccccc"/>')
        for label in shown + [step["part"]]:
            new = label == step["part"]
            colour = by_label[label].colour if new else "#9a9a9a"
            for ring in projected[label]:
                x = ox + 10.0 + (ring[:, 0] - lo[0]) * scale
                y = oy + CELL_H - CAPTION_H - 10.0 - (ring[:, 1] - lo[1]) * scale
                d = " ".join(f"{a:.2f},{b:.2f}" for a, b in zip(x, y))
                out.append(f'<polygon points="{d}" fill="{colour if new else "none"}" '
                           f'fill-opacity="0.35" stroke="{colour}" '
                           f'stroke-width="{1.6 if new else 0.6}"/>')
        out.append(f'<text x="{ox + 8:g}" y="{oy + CELL_H - 14:g}" font-family="sans-serif" '
                   f'font-size="11">{escape(caption(step))}</text>')
        out.append("</g>")
        shown.append(step["part"])
    out.append("</svg>")
    return "\n".join(out) + "\n"
