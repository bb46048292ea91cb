// SPDX-License-Identifier: GPL-3.0-or-later
// Geometric stability (thesis 3.1.6, 5.5.1): clamped masses, ground contacts, CGAL convex hull.
#include "planar_sections/assembly/stability.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <Eigen/Geometry>

#include "planar_sections/assembly/polygon_booleans.hpp"
#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

struct Moments {
  double area = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();  // ∫ p dA
};

Moments ring_moments(const Rings& rings) {
  Moments m;
  for (const Polygon2& r : rings) {
    const Eigen::Index n = r.rows();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector2d p = r.row(i), q = r.row((i + 1) % n);
      const double c = p.x() * q.y() - q.x() * p.y();
      m.area += c / 2.0;
      m.first += (p + q) * c / 6.0;
    }
  }
  return m;
}

/// The half-plane of the section's frame where the height along `up` is at least `ground`.
Polygon2 above_ground(const Plane& plane, const Eigen::Vector3d& up, double ground,
                      double extent) {
  const Eigen::Vector2d g(up.dot(plane.x_axis), up.dot(plane.y_axis));
  const double s = g.norm();
  const Eigen::Vector2d d = g / s, e(-d.y(), d.x());
  const Eigen::Vector2d q0 = d * ((ground - up.dot(plane.origin)) / s);
  const double L = 4.0 * extent + q0.norm() + 1.0;
  Polygon2 rect(4, 2);
  rect.row(0) = q0 + e * L;
  rect.row(1) = q0 - e * L;
  rect.row(2) = q0 - e * L + d * L;
  rect.row(3) = q0 + e * L + d * L;
  return rect;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

StabilityReport check_stability(const std::vector<Section>& sections,
                                const std::vector<double>& thickness,
                                const StabilityOptions& options) {
  if (thickness.size() != sections.size())
    throw Error(ErrorCode::InvalidArgument, "check_stability: one thickness per section needed");
  for (double t : thickness)
    if (!(t > 0.0) || !std::isfinite(t))
      throw Error(ErrorCode::InvalidArgument, "check_stability: thickness must be positive");
  if (!options.up.allFinite() || options.up.norm() < 1e-12)
    throw Error(ErrorCode::InvalidArgument, "check_stability: 'up' must be a non-zero vector");

  StabilityReport r;
  r.up = options.up.normalized();
  const Eigen::Vector3d& up = r.up;
  r.ground_x = up.unitOrthogonal();
  if (std::abs(up.z()) > 0.9) {  // keep the world's X as the ground's x where it can be
    r.ground_x = (Eigen::Vector3d::UnitX() - up * up.x()).normalized();
  }
  r.ground_y = up.cross(r.ground_x);

  // Lowest point and extent of the assembly (mid-plane outlines).
  double lowest = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(lowest), hi = -lo;
  for (const Section& s : sections)
    for (const Contour& c : s.contours)
      for (Eigen::Index i = 0; i < c.points.rows(); ++i) {
        const Eigen::Vector3d p = s.plane.to_world(c.points.row(i).transpose());
        lowest = std::min(lowest, up.dot(p));
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
  if (!std::isfinite(lowest))
    throw Error(ErrorCode::InvalidArgument, "check_stability: no section has an outline");
  const double extent = (hi - lo).norm();
  const double tol = options.contact_tolerance >= 0.0 ? options.contact_tolerance
                                                      : 1e-6 * std::max(extent, 1e-12);
  r.ground_height = std::isnan(options.ground_height) ? lowest : options.ground_height;
  const double H = r.ground_height;

  r.mass.assign(sections.size(), 0.0);
  r.clamped.assign(sections.size(), 0.0);
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < sections.size(); ++i) {
    const Section& s = sections[i];
    Rings rings;
    double min_h = std::numeric_limits<double>::infinity();
    for (const Contour& c : s.contours) {
      rings.push_back(c.points);
      for (Eigen::Index k = 0; k < c.points.rows(); ++k)
        min_h = std::min(min_h, up.dot(s.plane.to_world(c.points.row(k).transpose())));
    }
    if (rings.empty()) continue;
    const double slope = Eigen::Vector2d(up.dot(s.plane.x_axis), up.dot(s.plane.y_axis)).norm();
    const Moments whole = ring_moments(rings);
    bool lying = false;  // parallel to the ground and on or below it
    if (min_h < H - tol) {
      r.below_ground.push_back(static_cast<int>(i));
      if (slope < 1e-9) {
        lying = true;  // clamped up onto the ground: it lies flat on it
      } else {
        rings = region_intersection(rings, {above_ground(s.plane, up, H, extent)});
      }
    } else if (slope < 1e-9 && min_h <= H + tol) {
      lying = true;
    }
    const Moments m = ring_moments(rings);
    r.clamped[i] = std::max(0.0, whole.area - m.area);
    if (m.area <= 0.0) continue;
    r.mass[i] = m.area * thickness[i];
    Eigen::Vector3d centroid = s.plane.to_world(m.first / m.area);
    if (lying) centroid -= up * (up.dot(centroid) - H);
    weighted += r.mass[i] * centroid;
    r.total_mass += r.mass[i];
    for (const Polygon2& ring : rings)
      for (Eigen::Index k = 0; k < ring.rows(); ++k) {
        Eigen::Vector3d p = s.plane.to_world(ring.row(k).transpose());
        const double h = up.dot(p);
        if (lying || std::abs(h - H) <= tol) {
          p -= up * (h - H);
          r.contacts.push_back(p);
          r.contact_section.push_back(static_cast<int>(i));
        }
      }
  }
  if (!(r.total_mass > 0.0))
    throw Error(ErrorCode::InvalidArgument, "check_stability: nothing stands above the ground");
  r.center_of_mass = weighted / r.total_mass;
  r.center_on_ground = r.center_of_mass - up * (up.dot(r.center_of_mass) - H);

  // Support polygon: the convex hull of the contacts in the ground's frame.
  std::vector<Kernel::Point_2> points, hull;
  for (const Eigen::Vector3d& p : r.contacts)
    points.emplace_back(r.ground_x.dot(p), r.ground_y.dot(p));
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  const Eigen::Vector2d c(r.ground_x.dot(r.center_on_ground), r.ground_y.dot(r.center_on_ground));
  std::vector<Eigen::Vector2d> h2;
  for (const auto& p : hull) {
    h2.emplace_back(p.x(), p.y());
    r.hull.push_back(r.ground_x * p.x() + r.ground_y * p.y() + up * H);
  }
  double hull_area = 0.0;
  for (size_t k = 0; k < h2.size(); ++k) {
    const Eigen::Vector2d& a = h2[k];
    const Eigen::Vector2d& b = h2[(k + 1) % h2.size()];
    hull_area += (a.x() * b.y() - b.x() * a.y()) / 2.0;
  }
  const double area_tol = tol * std::max(extent, 1e-12);
  if (h2.empty()) {
    r.verdict = "floating: nothing touches the ground";
    return r;
  }
  if (h2.size() < 3 || hull_area <= area_tol) {
    double dist = std::numeric_limits<double>::infinity();  // to the point or segment
    for (size_t k = 0; k < h2.size(); ++k) {
      const Eigen::Vector2d a = h2[k], b = h2[(k + 1) % h2.size()];
      const Eigen::Vector2d ab = b - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      dist = std::min(dist, (a + t * ab - c).norm());
    }
    r.margin = -dist;
    r.verdict = std::string("unstable: it touches the ground ") +
                (h2.size() == 1 ? "at one point" : "along a line") + " only and tips over";
    return r;
  }
  double margin = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < h2.size(); ++k) {
    const Eigen::Vector2d a = h2[k], b = h2[(k + 1) % h2.size()];
    const Eigen::Vector2d ab = b - a;
    const double side = (ab.x() * (c - a).y() - ab.y() * (c - a).x()) / ab.norm();
    margin = std::min(margin, side);
  }
  if (margin < 0.0) {  // outside: the true distance to the polygon
    double dist = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < h2.size(); ++k) {
      const Eigen::Vector2d a = h2[k], b = h2[(k + 1) % h2.size()];
      const Eigen::Vector2d ab = b - a;
      const double t = std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      dist = std::min(dist, (a + t * ab - c).norm());
    }
    margin = -dist;
  }
  r.margin = margin;
  r.stable = margin > options.min_margin;
  r.verdict = r.stable
      ? "stable: the centre of mass is " + fmt(margin) + " inside the ground contacts' hull"
      : margin < 0.0
          ? "unstable: the centre of mass is " + fmt(-margin) +
                " outside the ground contacts' hull; it tips over"
          : "unstable: the centre of mass is only " + fmt(margin) +
                " inside the ground contacts' hull (margin " + fmt(options.min_margin) + ")";
  return r;
}

}  // namespace planar_sections
