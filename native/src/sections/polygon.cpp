// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/sections/polygon.hpp"

#include <vector>

namespace planar_sections {

double signed_area(const Polygon2& r) {
  const Eigen::Index n = r.rows();
  double a = 0.0;
  for (Eigen::Index i = 0, j = n - 1; i < n; j = i++) {
    a += (r(j, 0) - r(i, 0)) * (r(j, 1) + r(i, 1));
  }
  return 0.5 * a;
}

bool point_in_polygon(const Polygon2& r, const Eigen::Vector2d& p) {
  bool inside = false;
  const Eigen::Index n = r.rows();
  for (Eigen::Index i = 0, j = n - 1; i < n; j = i++) {
    const double yi = r(i, 1), yj = r(j, 1);
    if ((yi > p.y()) != (yj > p.y())) {
      const double x = r(i, 0) + (p.y() - yi) * (r(j, 0) - r(i, 0)) / (yj - yi);
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

Polygon2 reversed(const Polygon2& r) { return r.colwise().reverse(); }

Polygon2 without_repeated_points(const Polygon2& r, double tolerance) {
  const double tol2 = tolerance * tolerance;
  std::vector<Eigen::Index> keep;
  keep.reserve(r.rows());
  for (Eigen::Index i = 0; i < r.rows(); ++i) {
    if (keep.empty() || (r.row(i) - r.row(keep.back())).squaredNorm() > tol2) keep.push_back(i);
  }
  while (keep.size() > 1 && (r.row(keep.back()) - r.row(keep.front())).squaredNorm() <= tol2) {
    keep.pop_back();
  }
  Polygon2 out(static_cast<Eigen::Index>(keep.size()), 2);
  for (size_t k = 0; k < keep.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = r.row(keep[k]);
  return out;
}

}  // namespace planar_sections
