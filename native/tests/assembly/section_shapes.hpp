// SPDX-License-Identifier: GPL-3.0-or-later
// Hand-made sections for the assembly tests: discs, rectangles and a U in any plane.
#pragma once

#include <cmath>
#include <vector>

#include "planar_sections/planes/plane.hpp"
#include "planar_sections/sections/section.hpp"

namespace planar_sections::test {

inline Polygon2 circle_ring(double r, int n = 256, Eigen::Vector2d c = Eigen::Vector2d::Zero()) {
  Polygon2 ring(n, 2);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    ring.row(i) << c.x() + r * std::cos(a), c.y() + r * std::sin(a);
  }
  return ring;
}

inline Polygon2 rect_ring(double x0, double y0, double x1, double y1) {
  Polygon2 ring(4, 2);
  ring << x0, y0, x1, y0, x1, y1, x0, y1;
  return ring;
}

inline Section section_of(const Plane& plane, std::vector<Polygon2> rings, double thickness = 0.1,
                          bool solid = false) {
  SectionOptions o;
  o.thickness = thickness;
  o.build_solid = solid;
  return build_section(plane, std::move(rings), {}, o);
}

inline Section disc(const Plane& plane, double r, double thickness = 0.1, bool solid = false) {
  return section_of(plane, {circle_ring(r)}, thickness, solid);
}

/// A plane through `origin` with normal `normal` and in-plane x axis `x_axis`.
inline Plane plane_of(Eigen::Vector3d origin, Eigen::Vector3d normal, Eigen::Vector3d x_axis) {
  return Plane::from_axes(origin, normal, x_axis);
}

}  // namespace planar_sections::test
