// SPDX-License-Identifier: GPL-3.0-or-later
// Region booleans and offsets with Clipper (libpolyclipping 6.4), the only file that sees it.
#include "planar_sections/assembly/polygon_booleans.hpp"

#include <algorithm>
#include <cmath>

#include <polyclipping/clipper.hpp>

#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

namespace cl = ClipperLib;

double max_abs(const Rings& rings) {
  double m = 0.0;
  for (const Polygon2& r : rings) {
    if (r.size() == 0) continue;
    if (!r.allFinite()) {
      throw Error(ErrorCode::NonFinite, "polygon booleans: a ring has a NaN or infinite point");
    }
    m = std::max(m, r.cwiseAbs().maxCoeff());
  }
  return m;
}

// A power of two putting the largest magnitude near 2^30 (inside Clipper's fast 64-bit range).
double scale_for(double extent) {
  if (!(extent > 0.0)) return 1.0;
  return std::ldexp(1.0, 30 - std::ilogb(extent) - 1);
}

cl::Paths to_paths(const Rings& rings, double scale) {
  cl::Paths out;
  out.reserve(rings.size());
  for (const Polygon2& r : rings) {
    if (r.rows() < 3) continue;
    cl::Path p;
    p.reserve(r.rows());
    for (Eigen::Index i = 0; i < r.rows(); ++i) {
      p.emplace_back(static_cast<cl::cInt>(std::llround(r(i, 0) * scale)),
                     static_cast<cl::cInt>(std::llround(r(i, 1) * scale)));
    }
    out.push_back(std::move(p));
  }
  return out;
}

Polygon2 to_ring(const cl::Path& p, double scale, bool want_ccw) {
  Polygon2 r(static_cast<Eigen::Index>(p.size()), 2);
  for (std::size_t i = 0; i < p.size(); ++i) {
    r(static_cast<Eigen::Index>(i), 0) = static_cast<double>(p[i].X) / scale;
    r(static_cast<Eigen::Index>(i), 1) = static_cast<double>(p[i].Y) / scale;
  }
  if ((signed_area(r) > 0.0) != want_ccw) r = reversed(r);
  return r;
}

// Depth-first: each outer contour followed by its holes, then the islands inside them.
void collect(const cl::PolyNode& node, double scale, Rings& out) {
  for (const cl::PolyNode* child : node.Childs) {
    if (child->Contour.size() >= 3) out.push_back(to_ring(child->Contour, scale, !child->IsHole()));
    collect(*child, scale, out);
  }
}

Rings boolean(const Rings& region, const Rings& others, cl::ClipType type) {
  const double scale = scale_for(std::max(max_abs(region), max_abs(others)));
  cl::Clipper c;
  c.StrictlySimple(true);
  c.AddPaths(to_paths(region, scale), cl::ptSubject, true);
  c.AddPaths(to_paths(others, scale), cl::ptClip, true);
  cl::PolyTree tree;
  c.Execute(type, tree, cl::pftEvenOdd, cl::pftNonZero);
  Rings out;
  collect(tree, scale, out);
  return out;
}

}  // namespace

Rings region_difference(const Rings& region, const Rings& cutters) {
  return boolean(region, cutters, cl::ctDifference);
}

Rings region_union(const Rings& region, const Rings& others) {
  return boolean(region, others, cl::ctUnion);
}

Rings region_intersection(const Rings& region, const Rings& others) {
  return boolean(region, others, cl::ctIntersection);
}

Rings offset_region(const Rings& region, double delta, OffsetJoin join, double arc_tolerance) {
  if (!std::isfinite(delta)) {
    throw Error(ErrorCode::InvalidArgument, "offset_region: the offset distance must be finite");
  }
  if (!(arc_tolerance >= 0.0)) {
    throw Error(ErrorCode::InvalidArgument, "offset_region: arc_tolerance must be >= 0");
  }
  const double scale = scale_for(max_abs(region) + std::abs(delta));
  // Normalise first (even-odd union), so outers are positive and holes negative, as the
  // offsetter expects.
  cl::Paths simple;
  cl::SimplifyPolygons(to_paths(region, scale), simple, cl::pftEvenOdd);
  if (delta == 0.0) {
    cl::Clipper c;
    c.AddPaths(simple, cl::ptSubject, true);
    cl::PolyTree tree;
    c.Execute(cl::ctUnion, tree, cl::pftNonZero, cl::pftNonZero);
    Rings out;
    collect(tree, scale, out);
    return out;
  }
  const double tol = arc_tolerance > 0.0 ? arc_tolerance : std::abs(delta) / 1000.0;
  cl::ClipperOffset off(2.0, std::max(tol * scale, 0.25));
  const cl::JoinType jt = join == OffsetJoin::Round ? cl::jtRound
                          : join == OffsetJoin::Miter ? cl::jtMiter : cl::jtSquare;
  off.AddPaths(simple, jt, cl::etClosedPolygon);
  cl::PolyTree tree;
  off.Execute(tree, delta * scale);
  Rings out;
  collect(tree, scale, out);
  return out;
}

double region_area(const Rings& rings) {
  double a = 0.0;
  for (const Polygon2& r : rings) a += signed_area(r);
  return a;
}

}  // namespace planar_sections
