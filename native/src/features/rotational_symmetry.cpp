// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/features/rotational_symmetry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "planar_sections/errors.hpp"
#include "surface_distance.hpp"

namespace planar_sections {

namespace {

double rotated_mean(const detail::SurfaceDistance& surface, const Eigen::Vector3d& point,
                    const Eigen::Vector3d& direction, double angle, std::size_t count) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, direction).toRotationMatrix();
  return surface.mean_distance(
      [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return point + R * (p - point); },
      count);
}

}  // namespace

std::vector<SymmetryAxis> detect_rotational_symmetries(const Mesh& mesh,
                                                       const PrincipalAxes& axes,
                                                       const RotationalSymmetryOptions& options) {
  if (options.samples <= 0 || !(options.tolerance > 0.0) || options.max_order < 3) {
    throw Error(ErrorCode::InvalidArgument,
                "rotational symmetry: samples and tolerance must be positive and max_order >= 3");
  }
  std::vector<int> candidates;
  for (int i = 0; i < 3; ++i) {
    const double a = axes.eigenvalues((i + 1) % 3), b = axes.eigenvalues((i + 2) % 3);
    if (std::abs(a - b) <= options.isotropy_tolerance * std::max({a, b, 1e-300})) {
      candidates.push_back(i);
    }
  }
  std::vector<SymmetryAxis> found;
  if (candidates.empty()) return found;
  const detail::SurfaceDistance surface(mesh, options.samples);
  const std::size_t quick = std::min<std::size_t>(100, surface.num_samples());
  auto score_of = [&](double mean) { return std::clamp(1.0 - mean / options.tolerance, 0.0, 1.0); };
  for (int i : candidates) {
    const Eigen::Vector3d dir = axes.axes.col(i).normalized();
    const Eigen::Vector3d c = axes.centroid;
    SymmetryAxis axis;
    axis.point = c;
    axis.direction = dir;
    axis.source = "PCA e" + std::to_string(i + 1);
    // Continuous first (1 rad is no multiple of 2π/k for small k), then orders max..3.
    std::vector<std::pair<int, double>> tries = {{0, 1.0}};
    for (int k = options.max_order; k >= 3; --k) tries.push_back({k, 2.0 * M_PI / k});
    bool ok = false;
    for (const auto& [order, angle] : tries) {
      if (rotated_mean(surface, c, dir, angle, quick) > 2.0 * options.tolerance) continue;
      const double mean = rotated_mean(surface, c, dir, angle, surface.num_samples());
      if (score_of(mean) >= options.min_score) {
        axis.order = order;
        axis.mean_distance = mean;
        axis.score = score_of(mean);
        ok = true;
        break;
      }
    }
    if (!ok) continue;
    const Eigen::VectorXd h = (mesh.vertices.rowwise() - c.transpose()) * dir;
    axis.start = c + h.minCoeff() * dir;
    axis.end = c + h.maxCoeff() * dir;
    found.push_back(axis);
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const SymmetryAxis& a, const SymmetryAxis& b) { return a.score > b.score; });
  return found;
}

}  // namespace planar_sections
