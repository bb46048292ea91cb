# SPDX-License-Identifier: GPL-3.0-or-later
"""Which planes a poly-postor gets, and how well its silhouette matches the model (thesis 7.6).

bpy-free: it only needs the compiled module (passed in as ``core``) and numpy, so plain pytest
runs it (native/python/tests/test_polypostor_planes.py).

A poly-postor is a set of textured planes; plane i shows, as its alpha, the model's orthographic
silhouette along its normal — the whole model (the thesis's texture), or only the solid within a
*depth* of the plane (a slab), which keeps cards seen at an angle from overshooting the model's
silhouette. ``choose_planes`` picks the planes:

* ``THRESHOLD`` / ``COUNT``: the automatic minimal sections (thesis Ch. 4) as they are;
* ``TOLERANCE`` (7.6): start from the minimal sections and keep adding planes below the MPS
  threshold (MPS with one plane more each time) until the mean IoU of the poly-postor's and the
  model's silhouettes over 8 views around the model reaches the tolerance. When the plane space
  has nothing left (MPS returns no further plane), planes parallel to the chosen ones (at 20–80 %
  of the model's extent along their normal) and along the bisectors of pairs of chosen normals
  are tried, and the one raising the mean IoU most is added, until the tolerance, the maximum
  plane count, or no candidate helps.

The depth is chosen with the planes (``depth=None``): the candidate of DEPTH_FRACTIONS (times the
model's largest extent; ``inf`` = the whole model) with the best mean IoU.
"""

import concurrent.futures
import math

import numpy as np

# Slab half-depths tried, as fractions of the model's largest bounding-box extent.
DEPTH_FRACTIONS = (math.inf, 0.15, 0.1, 0.05)
# Offsets of parallel candidate planes, as fractions of the model's extent along the normal.
OFFSET_FRACTIONS = (0.2, 0.35, 0.5, 0.65, 0.8)
VIEW_COUNT = 8
VIEW_ELEVATION_DEG = 15.0
# The search evaluates candidates at these (layer, view) resolutions; the result is evaluated
# again at the caller's.
SEARCH_RESOLUTION = (96, 80)
# The reported match: each comparison view's size in pixels (the layers get the texture's).
VIEW_RESOLUTION = 128
MIN_GAIN = 0.002


def mesh_extent(mesh):
    low, high = (np.asarray(b, dtype=np.float64) for b in mesh.bounds())
    return float((high - low).max())


def views(core, count=VIEW_COUNT, elevation_deg=VIEW_ELEVATION_DEG):
    """Directions towards the viewer: azimuth every 360°/count around Z, at the elevation."""
    return np.ascontiguousarray(core.orbit_directions(count, elevation_deg))


def evaluate(core, mesh, planes, depth=math.inf, layer_resolution=256, view_resolution=128,
             view_directions=None):
    """The core's SilhouetteMatch of the poly-postor of ``planes`` (8 views by default)."""
    if view_directions is None:
        view_directions = views(core)
    return core.match_silhouettes(mesh, list(planes), layer_resolution=layer_resolution,
                                  view_resolution=view_resolution, depth=float(depth),
                                  views=np.ascontiguousarray(view_directions, dtype=np.float64))


def _best_depth(core, mesh, planes, depths, resolution, view_directions):
    best = None
    for depth in depths:
        match = evaluate(core, mesh, planes, depth, *resolution, view_directions)
        if best is None or match.mean_iou > best[1] + 1e-12:
            best = (depth, match.mean_iou)
    return best


def best_depth(core, mesh, planes, depths, view_directions=None, resolution=SEARCH_RESOLUTION):
    """(depth, mean IoU) of the depth in ``depths`` whose poly-postor matches best."""
    if view_directions is None:
        view_directions = views(core)
    return _best_depth(core, mesh, planes, depths, resolution, view_directions)


def _unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


def _same_direction(a, b):
    return abs(float(np.dot(a, b))) > 1.0 - 1e-6


def _candidate_planes(core, mesh, planes):
    """Parallel planes to the chosen ones and planes along bisectors of their normals, all
    through the model's bounding-box centre line."""
    vertices = np.asarray(mesh.vertices)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    center = (low + high) / 2.0
    normals = []
    for plane in planes:
        n = _unit(plane.normal)
        if not any(_same_direction(n, m) for m in normals):
            normals.append(n)
    base = list(normals)
    for i in range(len(base)):
        for j in range(i + 1, len(base)):
            for b in (base[i] + base[j], base[i] - base[j]):
                if np.linalg.norm(b) > 1e-6:
                    b = _unit(b)
                    if not any(_same_direction(b, m) for m in normals):
                        normals.append(b)
    existing = [(_unit(p.normal), float(np.dot(_unit(p.normal), p.origin))) for p in planes]
    out = []
    for n in normals:
        heights = vertices @ n
        lo, hi = float(heights.min()), float(heights.max())
        for f in OFFSET_FRACTIONS:
            d = lo + f * (hi - lo)
            tol = 1e-6 * (hi - lo + 1.0)
            duplicate = any(_same_direction(n, m) and abs(d - (e if np.dot(n, m) > 0 else -e)) < tol
                            for m, e in existing)
            if not duplicate:
                out.append(core.Plane(center + (d - float(np.dot(center, n))) * n, n))
    return out


def choose_planes(core, mesh, mode="TOLERANCE", threshold=1.0, count=5, tolerance=0.85,
                  max_planes=12, depth=None, mps_options=None, view_directions=None,
                  search_resolution=SEARCH_RESOLUTION, log=None):
    """The poly-postor's planes: dict(planes=[core.Plane], sources=['mps'|'parallel'|'bisector'
    per plane], depth=absolute slab half-depth (inf = whole model), history=[{planes, mean_iou,
    step}] of the search (at search resolution), mps=the MPS result of the planes taken).
    ``depth=None`` chooses it; a number fixes it (model units, inf = the thesis's full texture).
    Raises ValueError with a readable message when nothing can be chosen."""
    mode = mode.upper()
    if mode not in ("THRESHOLD", "COUNT", "TOLERANCE"):
        raise ValueError(f"unknown plane mode '{mode}' (THRESHOLD, COUNT or TOLERANCE)")
    if max_planes < 1:
        raise ValueError("the maximum number of planes must be at least 1")
    if not 0.0 < tolerance <= 1.0:
        raise ValueError(f"the IoU tolerance must be in (0, 1], got {tolerance:g}")
    options = dict(mps_options or {})
    if view_directions is None:
        view_directions = views(core)
    extent = mesh_extent(mesh)
    depths = [depth] if depth is not None else [f * extent for f in DEPTH_FRACTIONS]

    def mps(**kwargs):
        try:
            return core.generate_minimal_sections(mesh, **options, **kwargs)
        except core.Error as exc:
            raise ValueError(f"cannot choose planes: {exc}") from None

    if mode == "COUNT":
        result = mps(target_planes=int(count))
    else:
        result = mps(threshold=float(threshold))
        if mode == "TOLERANCE" and not result.planes:
            result = mps(target_planes=1)
    if not result.planes:
        raise ValueError(f"no plane reaches the MPS threshold {threshold:g}: lower it, or "
                         f"choose a plane count or an IoU tolerance")
    planes = [p.plane for p in result.planes][:max(1, int(max_planes))]
    sources = ["mps"] * len(planes)
    chosen_depth, mean = _best_depth(core, mesh, planes, depths, search_resolution, view_directions)
    history = [dict(planes=len(planes), mean_iou=mean, step="mps", depth=chosen_depth)]
    if log:
        log(f"{len(planes)} MPS planes: mean IoU {mean:.3f}")
    if mode != "TOLERANCE":
        return dict(planes=planes, sources=sources, depth=chosen_depth, history=history, mps=result)

    # 1. Below the threshold: MPS with one plane more, while the plane space has any.
    while mean < tolerance and len(planes) < max_planes:
        more = mps(target_planes=len(planes) + 1)
        if len(more.planes) <= len(planes):
            break
        trial = [p.plane for p in more.planes]
        trial_depth, trial_mean = _best_depth(core, mesh, trial, depths, search_resolution,
                                              view_directions)
        result, planes, chosen_depth, mean = more, trial, trial_depth, trial_mean
        sources = ["mps"] * len(planes)
        history.append(dict(planes=len(planes), mean_iou=mean, step="mps", depth=chosen_depth))
        if log:
            log(f"{len(planes)} MPS planes: mean IoU {mean:.3f}")

    # 2. The plane space is used up: the candidate that raises the mean IoU most.
    while mean < tolerance and len(planes) < max_planes:
        best = None
        candidates = _candidate_planes(core, mesh, planes)

        def score(candidate, planes=planes, depth_now=chosen_depth):
            return evaluate(core, mesh, planes + [candidate], depth_now, *search_resolution,
                            view_directions).mean_iou

        # The core releases the GIL: candidates are scored on two threads.
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            scores = list(pool.map(score, candidates))
        for candidate, value in zip(candidates, scores):
            if best is None or value > best[1] + 1e-12:
                best = (candidate, value)
        if best is None or best[1] < mean + MIN_GAIN:
            break
        candidate = best[0]
        parallel = any(_same_direction(_unit(candidate.normal), _unit(p.normal)) for p in planes)
        planes = planes + [candidate]
        sources = sources + ["parallel" if parallel else "bisector"]
        # The depth may now be better elsewhere (stacks of parallel planes like thin slabs).
        if depth is None:
            chosen_depth, mean = _best_depth(core, mesh, planes, depths, search_resolution,
                                             view_directions)
        else:
            mean = best[1]
        history.append(dict(planes=len(planes), mean_iou=mean, step=sources[-1],
                            depth=chosen_depth))
        if log:
            log(f"{len(planes)} planes (+{sources[-1]}): mean IoU {mean:.3f}")
    return dict(planes=planes, sources=sources, depth=chosen_depth, history=history, mps=result)
