// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/features/reflective_symmetry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "planar_sections/errors.hpp"
#include "surface_distance.hpp"

namespace planar_sections {

namespace {

using detail::SurfaceDistance;

// Mean distance of the first `count` samples, mirrored in `plane`, to the surface.
double mirrored_mean(const SurfaceDistance& surface, const SpacePlane& plane, std::size_t count) {
  const Eigen::Vector3d n = plane.normal.normalized();
  const double d = plane.d;
  return surface.mean_distance(
      [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return p - 2.0 * (n.dot(p) - d) * n; },
      count);
}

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
  double best = mirrored_mean(surface, start, count);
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
          const double val = mirrored_mean(surface, tilted(start, y[0], y[1], y[2]), count);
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
  return mirrored_mean(surface, plane, surface.num_samples());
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
    if (mirrored_mean(surface, plane, quick) > 2.0 * options.tolerance) continue;
    double mean = mirrored_mean(surface, plane, surface.num_samples());
    // Only candidates already near a symmetry are worth polishing.
    if (options.refine && mean < 2.0 * options.tolerance) {
      const SpacePlane polished = polish(surface, plane, polish_samples);
      const double polished_mean = mirrored_mean(surface, polished, surface.num_samples());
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
