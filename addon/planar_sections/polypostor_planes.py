# SPDX-License-Identifier: GPL-3.0-or-later
"""Which planes a poly-postor gets, and how well its silhouette matches the model (thesis 7.6):
the add-on's bpy-free view of the core's ``choose_polypostor_planes`` and ``match_silhouettes``
(the search itself is in native/src/scenes/polypostor_planes.cpp).

A poly-postor is a set of textured planes; plane i shows, as its alpha, the model's orthographic
silhouette along its normal — the whole model (the thesis's texture), or only the solid within a
*depth* of the plane (a slab), which keeps cards seen at an angle from overshooting the model's
silhouette. ``choose_planes`` picks the planes:

* ``THRESHOLD`` / ``COUNT``: the automatic minimal sections (thesis Ch. 4) as they are;
* ``TOLERANCE`` (7.6): start from the minimal sections and keep adding planes below the MPS
  threshold until the mean IoU of the poly-postor's and the model's silhouettes over 8 views
  reaches the tolerance; then parallel and bisector planes (see polypostor_planes.hpp).

The depth is chosen with the planes (``depth=None``) among DEPTH_FRACTIONS × the model's
largest extent (``inf`` = the whole model).
"""

import math

import numpy as np

# Slab half-depths tried, as fractions of the model's largest bounding-box extent.
DEPTH_FRACTIONS = (math.inf, 0.15, 0.1, 0.05)
VIEW_COUNT = 8
VIEW_ELEVATION_DEG = 15.0
# The search evaluates candidates at these (layer, view) resolutions; the result is evaluated
# again at the caller's.
SEARCH_RESOLUTION = (96, 80)
# The reported match: each comparison view's size in pixels (the layers get the texture's).
VIEW_RESOLUTION = 128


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


def best_depth(core, mesh, planes, depths, view_directions=None, resolution=SEARCH_RESOLUTION):
    """(depth, mean IoU) of the depth in ``depths`` whose poly-postor matches best."""
    if view_directions is None:
        view_directions = views(core)
    layer, view = resolution
    return tuple(core.best_polypostor_depth(
        mesh, list(planes), [float(d) for d in depths], layer_resolution=layer,
        view_resolution=view, views=np.ascontiguousarray(view_directions, dtype=np.float64)))


def choose_planes(core, mesh, mode="TOLERANCE", threshold=1.0, count=5, tolerance=0.85,
                  max_planes=12, depth=None, view_directions=None,
                  search_resolution=SEARCH_RESOLUTION):
    """The poly-postor's planes: dict(planes=[core.Plane], sources=['mps'|'parallel'|'bisector'
    per plane], depth=absolute slab half-depth (inf = whole model), history=[{planes, mean_iou,
    step, depth}] of the search (at search resolution), mps=the MPS result of the planes taken).
    ``depth=None`` chooses it; a number fixes it (model units, inf = the thesis's full texture).
    Raises ValueError with a readable message when nothing can be chosen."""
    if view_directions is None:
        view_directions = views(core)
    layer, view = search_resolution
    try:
        chosen = core.choose_polypostor_planes(
            mesh, mode=str(mode).upper(), threshold=float(threshold), count=int(count),
            tolerance=float(tolerance), max_planes=int(max_planes),
            depth=None if depth is None else float(depth), layer_resolution=layer,
            view_resolution=view, views=np.ascontiguousarray(view_directions, dtype=np.float64))
    except core.Error as exc:
        raise ValueError(f"cannot choose planes: {exc}") from None
    history = [dict(planes=h.planes, mean_iou=h.mean_iou, step=h.step, depth=h.depth)
               for h in chosen.history]
    return dict(planes=list(chosen.planes), sources=list(chosen.sources), depth=chosen.depth,
                history=history, mps=chosen.mps)
