// SPDX-License-Identifier: GPL-3.0-or-later
// Thesis Section 3.1.5: (i) duplicate the triangulation, flipping the copy, (ii) translate the two
// by ∓t/2 along the normal, (iii) connect them with a quad along every boundary edge.
#include "planar_sections/sections/extrude_section.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

// Where contours touch or cross (self-intersecting models), one fill vertex can join separate
// fans of triangles; the side walls of both fans would then share its vertical edge (4 faces).
// Giving every fan its own copy of the vertex keeps the solid edge-manifold.
Fill split_pinched_vertices(const Fill& fill) {
  const Eigen::Index nt = fill.triangles.rows();
  std::vector<std::int64_t> parent(static_cast<size_t>(3 * nt));
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<std::int64_t>(i);
  auto find = [&](std::int64_t x) {
    while (parent[static_cast<size_t>(x)] != x) {
      x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    }
    return x;
  };
  // Corners of the same vertex whose triangles share an edge at that vertex are one fan.
  std::vector<std::tuple<std::int64_t, std::int64_t, std::int64_t>> spokes;  // (v, w, corner)
  spokes.reserve(static_cast<size_t>(6 * nt));
  for (Eigen::Index t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t corner = 3 * t + k;
      const std::int64_t v = fill.triangles(t, k);
      spokes.emplace_back(v, fill.triangles(t, (k + 1) % 3), corner);
      spokes.emplace_back(v, fill.triangles(t, (k + 2) % 3), corner);
    }
  }
  std::sort(spokes.begin(), spokes.end());
  for (size_t i = 1; i < spokes.size(); ++i) {
    const auto& [v0, w0, c0] = spokes[i - 1];
    const auto& [v1, w1, c1] = spokes[i];
    if (v0 == v1 && w0 == w1) parent[static_cast<size_t>(find(c0))] = find(c1);
  }
  Fill out;
  out.triangles.resize(nt, 3);
  std::vector<std::int64_t> new_index(static_cast<size_t>(3 * nt), -1);  // by fan root corner
  std::vector<Eigen::Index> source;
  for (Eigen::Index t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto root = static_cast<size_t>(find(3 * t + k));
      if (new_index[root] < 0) {
        new_index[root] = static_cast<std::int64_t>(source.size());
        source.push_back(fill.triangles(t, k));
      }
      out.triangles(t, k) = static_cast<std::int32_t>(new_index[root]);
    }
  }
  out.vertices.resize(static_cast<Eigen::Index>(source.size()), 2);
  for (size_t i = 0; i < source.size(); ++i) {
    out.vertices.row(static_cast<Eigen::Index>(i)) = fill.vertices.row(source[i]);
  }
  return out;
}

// Directed boundary edges of a counter-clockwise fill: undirected edges used by one triangle.
std::vector<std::pair<std::int32_t, std::int32_t>> boundary_edges(const Fill& fill) {
  const Eigen::Index nt = fill.triangles.rows();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys;  // (min << 32 | max, 3·t + k)
  keys.reserve(static_cast<size_t>(3 * nt));
  for (Eigen::Index t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      auto a = static_cast<std::uint32_t>(fill.triangles(t, k));
      auto b = static_cast<std::uint32_t>(fill.triangles(t, (k + 1) % 3));
      if (a > b) std::swap(a, b);
      keys.emplace_back((std::uint64_t{a} << 32) | b, static_cast<std::uint32_t>(3 * t + k));
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<std::int32_t, std::int32_t>> boundary;
  for (size_t i = 0; i < keys.size(); ++i) {
    const bool repeated = (i > 0 && keys[i - 1].first == keys[i].first) ||
                          (i + 1 < keys.size() && keys[i + 1].first == keys[i].first);
    if (repeated) continue;
    const auto t = static_cast<Eigen::Index>(keys[i].second / 3);
    const int k = static_cast<int>(keys[i].second % 3);
    boundary.emplace_back(fill.triangles(t, k), fill.triangles(t, (k + 1) % 3));
  }
  return boundary;
}

bool has_pinched_vertex(const Fill& fill,
                        const std::vector<std::pair<std::int32_t, std::int32_t>>& boundary) {
  std::vector<std::uint8_t> outgoing(static_cast<size_t>(fill.vertices.rows()), 0);
  for (const auto& e : boundary) {
    if (++outgoing[static_cast<size_t>(e.first)] > 1) return true;
  }
  return false;
}

}  // namespace

Solid extrude_section(const Fill& input, double thickness) {
  if (!std::isfinite(thickness) || thickness <= 0.0) {
    throw Error(ErrorCode::InvalidArgument, "the thickness must be a positive number");
  }
  auto boundary = boundary_edges(input);
  const bool pinched = has_pinched_vertex(input, boundary);
  const Fill split = pinched ? split_pinched_vertices(input) : Fill{};
  const Fill& fill = pinched ? split : input;
  if (pinched) boundary = boundary_edges(fill);
  const Eigen::Index nv = fill.vertices.rows();
  const Eigen::Index nt = fill.triangles.rows();
  const double h = 0.5 * thickness;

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
