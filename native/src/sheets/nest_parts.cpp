// SPDX-License-Identifier: GPL-3.0-or-later
// Nesting with libnest2d (thesis 5.5, 7.3); see nest_parts.hpp.
#include "planar_sections/sheets/nest_parts.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <libnest2d/libnest2d.hpp>

#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

namespace cl = ClipperLib;

double ring_area(const Polygon2& r) {
  double a = 0.0;
  for (Eigen::Index i = 0, n = r.rows(); i < n; ++i)
    a += r(i, 0) * r((i + 1) % n, 1) - r((i + 1) % n, 0) * r(i, 1);
  return a / 2.0;
}

/// Clipper integer path of a ring, scaled.
cl::Path to_path(const Polygon2& r, double scale) {
  cl::Path p;
  p.reserve(r.rows());
  for (Eigen::Index i = 0; i < r.rows(); ++i)
    p.emplace_back(static_cast<cl::cInt>(std::llround(r(i, 0) * scale)),
                   static_cast<cl::cInt>(std::llround(r(i, 1) * scale)));
  return p;
}

/// Andrew's monotone chain on integer points (CCW, no repeated end point).
cl::Path convex_hull(cl::Path pts) {
  std::sort(pts.begin(), pts.end(), [](const cl::IntPoint& a, const cl::IntPoint& b) {
    return a.X < b.X || (a.X == b.X && a.Y < b.Y);
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const cl::IntPoint& o, const cl::IntPoint& a, const cl::IntPoint& b) {
    return static_cast<long double>(a.X - o.X) * (b.Y - o.Y) -
           static_cast<long double>(a.Y - o.Y) * (b.X - o.X);
  };
  cl::Path h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

NestResult nest_parts(const std::vector<std::vector<Polygon2>>& parts,
                      const NestOptions& options) {
  const auto bad = [](const std::string& m) { return Error(ErrorCode::InvalidArgument, "nest_parts: " + m); };
  if (!(options.width > 0) || !(options.height > 0) || !std::isfinite(options.width) ||
      !std::isfinite(options.height))
    throw bad("the sheet must have a positive width and height");
  if (!(options.spacing >= 0) || !std::isfinite(options.spacing)) throw bad("spacing must be >= 0");
  if (options.rotations < 1) throw bad("rotations must be >= 1");
  if (!(options.accuracy > 0 && options.accuracy <= 1)) throw bad("accuracy must be in (0, 1]");
  NestResult result;
  result.placements.resize(parts.size());
  if (parts.empty()) return result;

  // Integer units: the sheet's larger side maps to ~2^30.
  const double size = std::max(options.width, options.height);
  const double scale = std::ldexp(1.0, 30) / size;
  const double tol = options.tolerance >= 0 ? options.tolerance : 1e-4 * size;
  const double grow = options.spacing / 2.0 + tol;

  std::vector<double> rotations;
  for (int k = 0; k < options.rotations; ++k) rotations.push_back(2.0 * M_PI * k / options.rotations);

  std::vector<libnest2d::Item> items;
  std::vector<double> base(parts.size(), 0.0);  // pre-turn of parts that fit only turned
  items.reserve(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    std::vector<const Polygon2*> outer_rings;
    for (const Polygon2& r : parts[i]) {
      if (r.rows() < 3 || !r.allFinite()) continue;
      // Outer contours are the rings not inside another ring (depth 0, even-odd).
      const Eigen::Vector2d p = r.row(0);
      int depth = 0;
      for (const Polygon2& o : parts[i])
        if (&o != &r && o.rows() >= 3 && point_in_polygon(o, p)) ++depth;
      if (depth % 2 == 0 && std::abs(ring_area(r)) > 0) outer_rings.push_back(&r);
    }
    if (outer_rings.empty()) throw bad("part " + std::to_string(i) + " has no outline");
    // libnest2d leaves out a part that does not fit unturned: turn it first to an angle where
    // its grown bounding box fits.
    bool fits = false;
    for (double a : rotations) {
      const Eigen::Rotation2Dd rot(a);
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(HUGE_VAL), hi = -lo;
      for (const Polygon2* r : outer_rings)
        for (Eigen::Index k = 0; k < r->rows(); ++k) {
          const Eigen::Vector2d q = rot * Eigen::Vector2d(r->row(k).transpose());
          lo = lo.cwiseMin(q);
          hi = hi.cwiseMax(q);
        }
      const Eigen::Vector2d extent = hi - lo + Eigen::Vector2d::Constant(2.0 * grow);
      if (extent.x() <= options.width + options.spacing && extent.y() <= options.height + options.spacing) {
        base[i] = a;
        fits = true;
        break;
      }
    }
    if (!fits) throw bad("part " + std::to_string(i) + " is larger than the sheet at every angle");
    const Eigen::Rotation2Dd turn(base[i]);
    cl::Paths outers;
    for (const Polygon2* r : outer_rings) {
      Polygon2 turned(r->rows(), 2);
      for (Eigen::Index k = 0; k < r->rows(); ++k)
        turned.row(k) = (turn * Eigen::Vector2d(r->row(k).transpose())).transpose();
      outers.push_back(to_path(turned, scale));
    }
    // libnest2d's Clipper backend computes no-fit polygons of convex shapes only (its
    // CONVEX_ONLY level; non-convex input gives overlaps), so every part nests as its convex
    // hull, as Cura and PrusaSlicer nest with it.
    cl::Path all;
    for (const auto& o : outers) all.insert(all.end(), o.begin(), o.end());
    cl::Path outline = convex_hull(all);
    if (!cl::Orientation(outline)) cl::ReversePath(outline);  // CCW before offsetting
    cl::ClipperOffset offset(2.0);  // miter (squared past 2 × delta) contains the round offset
    offset.AddPath(outline, cl::jtMiter, cl::etClosedPolygon);
    cl::Paths grown;
    offset.Execute(grown, grow * scale);
    if (grown.empty()) throw bad("part " + std::to_string(i) + " has no outline");
    // The largest ring (an outline offset outward is one ring; be safe).
    cl::Path shape = *std::max_element(grown.begin(), grown.end(), [](const cl::Path& a, const cl::Path& b) {
      return std::abs(cl::Area(a)) < std::abs(cl::Area(b));
    });
    cl::CleanPolygon(shape, tol * scale);
    if (cl::Orientation(shape)) cl::ReversePath(shape);  // libnest2d's clipper backend: clockwise
    shape.push_back(shape.front());                      // and closed
    libnest2d::PolygonImpl poly;
    poly.Contour = shape;
    items.emplace_back(poly);
  }

  // The bin: the usable sheet grown by half the spacing. The items contain their parts grown
  // by at least that much (grown by spacing / 2 + tol, simplified by at most tol), so the parts
  // themselves stay inside the usable sheet.
  const cl::cInt g = static_cast<cl::cInt>(std::floor(options.spacing / 2.0 * scale));
  const libnest2d::Box bin({-g, -g}, {static_cast<cl::cInt>(std::floor(options.width * scale)) + g,
                                      static_cast<cl::cInt>(std::floor(options.height * scale)) + g});
  libnest2d::NestConfig<libnest2d::NfpPlacer, libnest2d::FirstFitSelection> config;
  config.placer_config.rotations.clear();
  for (double a : rotations) config.placer_config.rotations.emplace_back(a);
  using Alignment = decltype(config.placer_config)::Alignment;
  config.placer_config.alignment = Alignment::BOTTOM_LEFT;  // DONT_ALIGN may leave the bin
  config.placer_config.starting_point = Alignment::BOTTOM_LEFT;
  config.placer_config.accuracy = static_cast<float>(options.accuracy);
  config.placer_config.parallel = false;  // deterministic

  result.num_sheets = static_cast<int>(libnest2d::nest(items, bin, 0, config));
  for (size_t i = 0; i < items.size(); ++i) {
    const auto& it = items[i];
    if (it.binId() < 0) throw bad("part " + std::to_string(i) + " could not be placed");
    const auto bb = it.boundingBox();  // never outside the sheet, whatever the placer did
    if (libnest2d::getX(bb.minCorner()) < libnest2d::getX(bin.minCorner()) ||
        libnest2d::getY(bb.minCorner()) < libnest2d::getY(bin.minCorner()) ||
        libnest2d::getX(bb.maxCorner()) > libnest2d::getX(bin.maxCorner()) ||
        libnest2d::getY(bb.maxCorner()) > libnest2d::getY(bin.maxCorner()))
      throw bad("part " + std::to_string(i) + " was placed outside the sheet");
    PartPlacement& p = result.placements[i];
    p.sheet = it.binId();
    p.angle = std::remainder(base[i] + static_cast<double>(it.rotation()), 2.0 * M_PI);
    p.translation = Eigen::Vector2d(static_cast<double>(libnest2d::getX(it.translation())),
                                    static_cast<double>(libnest2d::getY(it.translation()))) / scale;
  }
  return result;
}

}  // namespace planar_sections
