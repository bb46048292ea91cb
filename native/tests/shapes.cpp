// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapes.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace planar_sections::test {

namespace {
Mesh from_lists(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& t) {
  Mesh m;
  m.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.vertices.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  m.triangles.resize(static_cast<Eigen::Index>(t.size()), 3);
  for (size_t i = 0; i < t.size(); ++i) m.triangles.row(static_cast<Eigen::Index>(i)) = t[i].transpose();
  return m;
}
}  // namespace

Mesh uv_sphere(double r, int segments, int rings, Eigen::Vector3d c, bool inward) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  v.push_back(c + Eigen::Vector3d(0, 0, r));  // north pole 0
  for (int i = 1; i < rings; ++i) {
    const double phi = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double th = 2 * M_PI * j / segments;
      // Exact zero on the equator ring so that vertices lie exactly on z = c.z.
      const double z = (2 * i == rings) ? 0.0 : r * std::cos(phi);
      v.push_back(c + Eigen::Vector3d(r * std::sin(phi) * std::cos(th), r * std::sin(phi) * std::sin(th), z));
    }
  }
  const int south = static_cast<int>(v.size());
  v.push_back(c + Eigen::Vector3d(0, 0, -r));
  auto id = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) t.emplace_back(0, id(1, j), id(1, j + 1));
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      t.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      t.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  for (int j = 0; j < segments; ++j) t.emplace_back(south, id(rings - 1, j + 1), id(rings - 1, j));
  if (inward) {
    for (auto& f : t) std::swap(f[1], f[2]);
  }
  return from_lists(v, t);
}

Mesh hemisphere(double r, int segments, int rings) {
  const Mesh s = uv_sphere(r, segments, rings);
  Mesh h = s;
  std::vector<Eigen::Vector3i> keep;
  for (Eigen::Index f = 0; f < s.triangles.rows(); ++f) {
    bool up = true;
    for (int k = 0; k < 3; ++k) up = up && s.vertices(s.triangles(f, k), 2) >= 0.0;
    if (up) keep.emplace_back(s.triangles(f, 0), s.triangles(f, 1), s.triangles(f, 2));
  }
  h.triangles.resize(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i) h.triangles.row(static_cast<Eigen::Index>(i)) = keep[i].transpose();
  return h;
}

Mesh icosphere(double r, int level) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                                    {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                                    {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (auto& x : v) x.normalize();
  std::vector<Eigen::Vector3i> t = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size() - 1);
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& f : t) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.emplace_back(f[0], a, c);
      next.emplace_back(f[1], b, a);
      next.emplace_back(f[2], c, b);
      next.emplace_back(a, b, c);
    }
    t = std::move(next);
  }
  for (auto& x : v) x *= r;
  return from_lists(v, t);
}

Mesh torus(double R, double r, int nu, int nv) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  for (int i = 0; i < nu; ++i) {
    const double u = 2 * M_PI * (i + 0.5) / nu;  // no vertex exactly on the x = 0 plane
    for (int j = 0; j < nv; ++j) {
      const double w = 2 * M_PI * (j + 0.5) / nv;
      v.emplace_back((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w));
    }
  }
  auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      t.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      t.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  return from_lists(v, t);
}

Mesh cube(double h) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  std::vector<Eigen::Vector3i> t = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},   // z-, z+
                                    {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},   // y-, y+
                                    {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};  // x-, x+
  return from_lists(v, t);
}

Mesh join(const Mesh& a, const Mesh& b) {
  Mesh m;
  m.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
  m.vertices << a.vertices, b.vertices;
  m.triangles.resize(a.triangles.rows() + b.triangles.rows(), 3);
  m.triangles << a.triangles, (b.triangles.array() + static_cast<std::int32_t>(a.vertices.rows())).matrix();
  return m;
}

bool is_closed_manifold(const Vertices&, const Triangles& t) {
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < t.rows(); ++f) {
    for (int k = 0; k < 3; ++k) ++directed[{t(f, k), t(f, (k + 1) % 3)}];
  }
  for (const auto& [e, n] : directed) {
    if (n != 1) return false;
    auto twin = directed.find({e.second, e.first});
    if (twin == directed.end() || twin->second != 1) return false;
  }
  return !directed.empty();
}

double signed_volume(const Vertices& v, const Triangles& t) {
  double vol = 0.0;
  for (Eigen::Index f = 0; f < t.rows(); ++f) {
    const Eigen::Vector3d a = v.row(t(f, 0)), b = v.row(t(f, 1)), c = v.row(t(f, 2));
    vol += a.dot(b.cross(c)) / 6.0;
  }
  return vol;
}

}  // namespace planar_sections::test
