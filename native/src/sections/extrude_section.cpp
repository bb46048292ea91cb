// SPDX-License-Identifier: GPL-3.0-or-later
// Thesis Section 3.1.5: (i) duplicate the triangulation, flipping the copy, (ii) translate the two
// by ∓t/2 along the normal, (iii) connect them with a quad along every boundary edge.
#include "planar_sections/sections/extrude_section.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "planar_sections/errors.hpp"

namespace planar_sections {

Solid extrude_section(const Fill& fill, double thickness) {
  if (!std::isfinite(thickness) || thickness <= 0.0) {
    throw Error(ErrorCode::InvalidArgument, "the thickness must be a positive number");
  }
  const Eigen::Index nv = fill.vertices.rows();
  const Eigen::Index nt = fill.triangles.rows();
  const double h = 0.5 * thickness;

  // Boundary edges: directed edges of the (counter-clockwise) fill whose twin is absent.
  std::vector<std::pair<std::int64_t, std::int64_t>> directed;
  directed.reserve(static_cast<size_t>(3 * nt));
  for (Eigen::Index t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      directed.emplace_back(fill.triangles(t, k), fill.triangles(t, (k + 1) % 3));
    }
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> sorted = directed;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::pair<std::int64_t, std::int64_t>> boundary;
  for (const auto& e : directed) {
    if (!std::binary_search(sorted.begin(), sorted.end(), std::make_pair(e.second, e.first))) {
      boundary.push_back(e);
    }
  }

  Solid s;
  s.vertices.resize(2 * nv, 3);
  for (Eigen::Index i = 0; i < nv; ++i) {
    s.vertices.row(i) << fill.vertices(i, 0), fill.vertices(i, 1), h;        // top
    s.vertices.row(nv + i) << fill.vertices(i, 0), fill.vertices(i, 1), -h;  // bottom
  }
  s.triangles.resize(2 * nt + 2 * static_cast<Eigen::Index>(boundary.size()), 3);
  Eigen::Index r = 0;
  for (Eigen::Index t = 0; t < nt; ++t) {
    const auto a = fill.triangles(t, 0), b = fill.triangles(t, 1), c = fill.triangles(t, 2);
    s.triangles.row(r++) << a, b, c;                                  // top faces +z
    s.triangles.row(r++) << static_cast<std::int32_t>(nv + a), static_cast<std::int32_t>(nv + c),
        static_cast<std::int32_t>(nv + b);                            // bottom faces −z
  }
  for (const auto& [a, b] : boundary) {
    // The fill lies left of a→b, so the wall's outward normal (b−a)×z points right: outside.
    const auto at = static_cast<std::int32_t>(a), bt = static_cast<std::int32_t>(b);
    const auto ab = static_cast<std::int32_t>(nv + a), bb = static_cast<std::int32_t>(nv + b);
    s.triangles.row(r++) << ab, bb, bt;
    s.triangles.row(r++) << ab, bt, at;
  }
  return s;
}

}  // namespace planar_sections
