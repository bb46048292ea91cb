// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit of the features stage that includes CGAL (AABB tree closest point).
#include "planar_sections/features/reflective_symmetry.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = K::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// Distance from points to the surface, and area-weighted surface samples (fixed seed).
class SurfaceDistance {
 public:
  SurfaceDistance(const Mesh& mesh, int num_samples) {
    std::vector<double> cumulative;
    double total = 0.0;
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
      const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
      const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
      const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
      const double area = 0.5 * (b - a).cross(c - a).norm();
      if (!(area > 0.0)) continue;
      triangles_.emplace_back(K::Point_3(a.x(), a.y(), a.z()), K::Point_3(b.x(), b.y(), b.z()),
                              K::Point_3(c.x(), c.y(), c.z()));
      corners_.push_back({a, b, c});
      total += area;
      cumulative.push_back(total);
    }
    if (triangles_.empty()) {
      throw Error(ErrorCode::EmptyMesh, "the surface has zero area: no symmetry to verify");
    }
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.build();
    tree_.accelerate_distance_queries();
    std::mt19937 rng(20261214u);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    samples_.reserve(num_samples);
    for (int i = 0; i < num_samples; ++i) {
      const double r = uni(rng) * total;
      const std::size_t t = std::min<std::size_t>(
          std::upper_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin(),
          cumulative.size() - 1);
      double u = uni(rng), v = uni(rng);
      if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
      const auto& [a, b, c] = corners_[t];
      samples_.push_back(a + u * (b - a) + v * (c - a));
    }
    hints_.assign(samples_.size(), std::nullopt);
  }

  // Mean distance of the first `count` samples, mirrored in `plane`, to the surface.
  double mirrored_mean(const SpacePlane& plane, std::size_t count) const {
    count = std::min(count, samples_.size());
    const Eigen::Vector3d n = plane.normal.normalized();
    double sum = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      const Eigen::Vector3d& p = samples_[i];
      const Eigen::Vector3d q = p - 2.0 * (n.dot(p) - plane.d) * n;
      const K::Point_3 query(q.x(), q.y(), q.z());
      // The last answer for this sample is a good hint: nearby planes mirror it nearby.
      const K::Point_3 closest = hints_[i] ? tree_.closest_point(query, *hints_[i])
                                           : tree_.closest_point(query);
      hints_[i] = closest;
      sum += std::sqrt(CGAL::squared_distance(query, closest));
    }
    return sum / static_cast<double>(count);
  }

  std::size_t num_samples() const { return samples_.size(); }

 private:
  std::vector<Triangle> triangles_;
  std::vector<std::array<Eigen::Vector3d, 3>> corners_;
  Tree tree_;
  std::vector<Eigen::Vector3d> samples_;
  mutable std::vector<std::optional<K::Point_3>> hints_;
};

SpacePlane tilted(const SpacePlane& base, double alpha, double beta, double offset) {
  const Eigen::Vector3d n = base.normal.normalized();
  const Eigen::Vector3d t1 = n.unitOrthogonal();
  const Eigen::Vector3d t2 = n.cross(t1);
  const Eigen::Vector3d m =
      (n + std::tan(alpha) * t1 + std::tan(beta) * t2).normalized();
  // Keep the plane through the same point of the base plane closest to the origin, then offset.
  const Eigen::Vector3d p = base.d * n;
  return {m, m.dot(p) + offset};
}

// Bounded pattern search on (tilt, tilt, offset) minimising the mirrored distance.
SpacePlane polish(const SurfaceDistance& surface, const SpacePlane& start, std::size_t count) {
  const double max_angle = 4.0 * M_PI / 180.0, max_offset = 0.04;
  double x[3] = {0.0, 0.0, 0.0};
  double step[3] = {max_angle / 2.0, max_angle / 2.0, max_offset / 2.0};
  const double bound[3] = {max_angle, max_angle, max_offset};
  double best = surface.mirrored_mean(start, count);
  int evaluations = 0;
  const int max_evaluations = 60;  // bounds the cost per candidate
  for (int it = 0; it < 5 && evaluations < max_evaluations; ++it) {
    bool improved = true;
    while (improved && evaluations < max_evaluations) {
      improved = false;
      for (int k = 0; k < 3; ++k) {
        for (double sign : {-1.0, 1.0}) {
          double y[3] = {x[0], x[1], x[2]};
          y[k] += sign * step[k];
          if (std::abs(y[k]) > bound[k] + 1e-12) continue;
          const double val = surface.mirrored_mean(tilted(start, y[0], y[1], y[2]), count);
          ++evaluations;
          if (val < best - 1e-12) {
            best = val, x[0] = y[0], x[1] = y[1], x[2] = y[2], improved = true;
          }
        }
      }
    }
    for (double& s : step) s *= 0.5;
  }
  return canonical(tilted(start, x[0], x[1], x[2]));
}

}  // namespace

double mirrored_mean_distance(const Mesh& mesh, const SpacePlane& plane, int samples) {
  if (samples <= 0) throw Error(ErrorCode::InvalidArgument, "samples must be positive");
  const SurfaceDistance surface(mesh, samples);
  return surface.mirrored_mean(plane, surface.num_samples());
}

std::vector<SymmetryPlane> detect_reflective_symmetries(const Mesh& mesh,
                                                        const PrincipalAxes& axes,
                                                        const SymmetryOptions& options) {
  if (options.samples <= 0 || !(options.tolerance > 0.0)) {
    throw Error(ErrorCode::InvalidArgument,
                "symmetry samples and tolerance must be positive (got " +
                    std::to_string(options.samples) + ", " + std::to_string(options.tolerance) +
                    ")");
  }
  const SurfaceDistance surface(mesh, options.samples);
  struct Candidate {
    SpacePlane plane;
    std::string source;
  };
  std::vector<Candidate> candidates;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = axes.axes.col(i);
    candidates.push_back({canonical({e, e.dot(axes.centroid)}), "PCA e" + std::to_string(i + 1)});
  }
  const char* names[] = {"axis X", "axis Y", "axis Z"};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
    candidates.push_back({canonical({e, e.dot(axes.centroid)}), names[i]});
    candidates.push_back({canonical({e, 0.0}), std::string(names[i]) + " (box centre)"});
  }
  const std::size_t polish_samples = std::min<std::size_t>(300, surface.num_samples());
  std::vector<SymmetryPlane> found;
  for (const Candidate& c : candidates) {
    bool duplicate = false;
    for (const SymmetryPlane& s : found) duplicate |= plane_distance(s.plane, c.plane) < 0.05;
    if (duplicate) continue;
    SpacePlane plane = c.plane;
    // A quick look with a few samples rejects most candidates (far queries are the slow ones).
    const std::size_t quick = std::min<std::size_t>(100, surface.num_samples());
    if (surface.mirrored_mean(plane, quick) > 2.0 * options.tolerance) continue;
    double mean = surface.mirrored_mean(plane, surface.num_samples());
    // Only candidates already near a symmetry are worth polishing.
    if (options.refine && mean < 2.0 * options.tolerance) {
      const SpacePlane polished = polish(surface, plane, polish_samples);
      const double polished_mean = surface.mirrored_mean(polished, surface.num_samples());
      if (polished_mean < mean) plane = polished, mean = polished_mean;
    }
    const double score = std::clamp(1.0 - mean / options.tolerance, 0.0, 1.0);
    if (score < options.min_score) continue;
    bool merged = false;
    for (SymmetryPlane& s : found) {
      if (plane_distance(s.plane, plane) < 0.05) {
        if (score > s.score) s = {canonical(plane), mean, score, c.source};
        merged = true;
      }
    }
    if (!merged) found.push_back({canonical(plane), mean, score, c.source});
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const SymmetryPlane& a, const SymmetryPlane& b) { return a.score > b.score; });
  return found;
}

}  // namespace planar_sections
