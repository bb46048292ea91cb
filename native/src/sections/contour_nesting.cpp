// SPDX-License-Identifier: GPL-3.0-or-later
// Thesis Section 3.1.3: hole contours found without normal information, by containment.
#include "planar_sections/sections/contour_nesting.hpp"

#include <cmath>

namespace planar_sections {

namespace {

struct Box {
  Eigen::Vector2d lo, hi;
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
  }
};

// A point safely inside the ring's boundary band is not needed: any point of the ring that is not
// on another ring classifies it. Rings of a proper section do not cross, so the midpoint of the
// first edge is enough.
Eigen::Vector2d probe_point(const Polygon2& r) {
  return 0.5 * (r.row(0) + r.row(1 % r.rows())).transpose();
}

}  // namespace

std::vector<Contour> classify_contours(std::vector<Polygon2> rings,
                                       const std::vector<bool>& was_open) {
  const size_t n = rings.size();
  std::vector<Contour> out(n);
  std::vector<Box> boxes(n);
  std::vector<double> abs_area(n);
  for (size_t i = 0; i < n; ++i) {
    boxes[i] = {rings[i].colwise().minCoeff().transpose(), rings[i].colwise().maxCoeff().transpose()};
    abs_area[i] = std::abs(signed_area(rings[i]));
  }
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d p = probe_point(rings[i]);
    int depth = 0;
    int parent = -1;
    for (size_t j = 0; j < n; ++j) {
      if (j == i || !boxes[j].contains(p) || abs_area[j] < abs_area[i]) continue;
      if (point_in_polygon(rings[j], p)) {
        ++depth;
        if (parent < 0 || abs_area[j] < abs_area[static_cast<size_t>(parent)]) {
          parent = static_cast<int>(j);
        }
      }
    }
    Contour& c = out[i];
    c.depth = depth;
    c.parent = parent;
    c.is_hole = depth % 2 == 1;
    c.was_open = i < was_open.size() && was_open[i];
    c.area = c.is_hole ? -abs_area[i] : abs_area[i];
  }
  // Rings are moved out only after every containment test has used them.
  for (size_t i = 0; i < n; ++i) {
    const bool ccw = signed_area(rings[i]) > 0.0;
    out[i].points = (ccw == !out[i].is_hole) ? std::move(rings[i]) : reversed(rings[i]);
  }
  return out;
}

}  // namespace planar_sections
