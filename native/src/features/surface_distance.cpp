// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit of the symmetry features that includes CGAL (AABB tree).
#include "surface_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>

#include "planar_sections/errors.hpp"

namespace planar_sections::detail {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = K::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
}  // namespace

struct SurfaceDistance::Impl {
  std::vector<Triangle> triangles;
  Tree tree;
  std::vector<Eigen::Vector3d> samples;
  mutable std::vector<std::optional<K::Point_3>> hints;
};

SurfaceDistance::SurfaceDistance(const Mesh& mesh, int num_samples) : impl_(new Impl) {
  std::vector<double> cumulative;
  std::vector<std::array<Eigen::Vector3d, 3>> corners;
  double total = 0.0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (!(area > 0.0)) continue;
    impl_->triangles.emplace_back(K::Point_3(a.x(), a.y(), a.z()), K::Point_3(b.x(), b.y(), b.z()),
                                  K::Point_3(c.x(), c.y(), c.z()));
    corners.push_back({a, b, c});
    total += area;
    cumulative.push_back(total);
  }
  if (impl_->triangles.empty()) {
    throw Error(ErrorCode::EmptyMesh, "the surface has zero area: no symmetry to verify");
  }
  impl_->tree.insert(impl_->triangles.begin(), impl_->triangles.end());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
  std::mt19937 rng(20261214u);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  impl_->samples.reserve(std::max(0, num_samples));
  for (int i = 0; i < num_samples; ++i) {
    const double r = uni(rng) * total;
    const std::size_t t = std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin(),
        cumulative.size() - 1);
    double u = uni(rng), v = uni(rng);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const auto& [a, b, c] = corners[t];
    impl_->samples.push_back(a + u * (b - a) + v * (c - a));
  }
  impl_->hints.assign(impl_->samples.size(), std::nullopt);
}

SurfaceDistance::~SurfaceDistance() = default;

std::size_t SurfaceDistance::num_samples() const { return impl_->samples.size(); }

double SurfaceDistance::mean_distance(
    const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& map, std::size_t count) const {
  count = std::min(count, impl_->samples.size());
  if (count == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d q = map(impl_->samples[i]);
    const K::Point_3 query(q.x(), q.y(), q.z());
    auto& hint = impl_->hints[i];
    const K::Point_3 closest = hint ? impl_->tree.closest_point(query, *hint)
                                    : impl_->tree.closest_point(query);
    hint = closest;
    sum += std::sqrt(CGAL::squared_distance(query, closest));
  }
  return sum / static_cast<double>(count);
}

}  // namespace planar_sections::detail
