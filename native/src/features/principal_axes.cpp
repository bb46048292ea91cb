// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/features/principal_axes.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

// Orthonormal basis of the plane ⊥ `e` closest to the world axes: the world axis with the
// largest projection first, the second completing a right-handed frame with e.
void world_aligned_pair(const Eigen::Vector3d& e, Eigen::Vector3d& a, Eigen::Vector3d& b) {
  int best = 0;
  double best_norm = -1.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d w = Eigen::Vector3d::Unit(i);
    const double norm = (w - w.dot(e) * e).norm();
    if (norm > best_norm + 1e-12) best_norm = norm, best = i;
  }
  const Eigen::Vector3d w = Eigen::Vector3d::Unit(best);
  a = (w - w.dot(e) * e).normalized();
  b = e.cross(a).normalized();
}

std::pair<double, double> extent_along(const Mesh& mesh, const Eigen::Vector3d& n) {
  const Eigen::VectorXd h = mesh.vertices * n;
  return {h.minCoeff(), h.maxCoeff()};
}

}  // namespace

PrincipalAxes principal_axes(const Mesh& mesh, const PcaOptions& options) {
  double area = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    const double A = 0.5 * (b - a).cross(c - a).norm();
    if (!(A > 0.0)) continue;
    const Eigen::Vector3d s = a + b + c;
    area += A;
    first += A * s / 3.0;
    // Exact ∫ x xᵀ dA over a triangle: A/12 (a aᵀ + b bᵀ + c cᵀ + s sᵀ).
    second += A / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() +
                          s * s.transpose());
  }
  if (!(area > 0.0)) {
    throw Error(ErrorCode::EmptyMesh, "the surface has zero area: no principal axes");
  }
  PrincipalAxes pa;
  pa.area = area;
  pa.centroid = first / area;
  const Eigen::Matrix3d cov = second / area - pa.centroid * pa.centroid.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  // Eigen sorts ascending; we want descending.
  for (int i = 0; i < 3; ++i) {
    pa.eigenvalues(i) = std::max(0.0, solver.eigenvalues()(2 - i));
    pa.axes.col(i) = solver.eigenvectors().col(2 - i).normalized();
  }
  // Degenerate eigenspaces: the surface defines no direction there; align with the world axes.
  const double tol = options.degenerate_tolerance * std::max(pa.eigenvalues(0), 1e-300);
  const bool eq01 = pa.eigenvalues(0) - pa.eigenvalues(1) <= tol;
  const bool eq12 = pa.eigenvalues(1) - pa.eigenvalues(2) <= tol;
  if (eq01 && eq12) {
    pa.axes.setIdentity();
  } else if (eq01) {
    Eigen::Vector3d a, b;
    world_aligned_pair(pa.axes.col(2), a, b);
    pa.axes.col(0) = a, pa.axes.col(1) = b;
  } else if (eq12) {
    Eigen::Vector3d a, b;
    world_aligned_pair(pa.axes.col(0), a, b);
    pa.axes.col(1) = a, pa.axes.col(2) = b;
  }
  // Deterministic signs: the largest component of each axis positive.
  for (int i = 0; i < 3; ++i) {
    Eigen::Index k;
    pa.axes.col(i).cwiseAbs().maxCoeff(&k);
    if (pa.axes(k, i) < 0.0) pa.axes.col(i) = -pa.axes.col(i);
  }
  return pa;
}

std::vector<Feature> pca_features(const Mesh& mesh, const PrincipalAxes& pa,
                                  const PcaOptions& options, double weight) {
  const double rho = options.dominance_ratio;
  const Eigen::Vector3d& l = pa.eigenvalues;
  std::vector<Feature> out;
  if (l(0) >= rho * l(1)) {
    const Eigen::Vector3d e = pa.axes.col(0);
    const auto [lo, hi] = extent_along(mesh, e);
    const double c = e.dot(pa.centroid);
    out.push_back(spindle_feature(FeatureType::GlobalPca, pa.centroid + (lo - c) * e,
                                  pa.centroid + (hi - c) * e, weight, "PCA axis e1"));
  } else if (l(1) >= rho * l(2)) {
    const Eigen::Vector3d e = pa.axes.col(2);
    const auto [lo, hi] = extent_along(mesh, e);
    out.push_back(capsule_feature(FeatureType::GlobalPca, e, lo, hi, weight, "PCA normal e3"));
  } else {
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = pa.axes.col(i);
      const auto [lo, hi] = extent_along(mesh, e);
      out.push_back(capsule_feature(FeatureType::GlobalPca, e, lo, hi, weight,
                                    "PCA normal e" + std::to_string(i + 1)));
    }
  }
  return out;
}

std::vector<Feature> global_axis_features(const Mesh& mesh, double weight) {
  std::vector<Feature> out;
  const char* names[] = {"global X", "global Y", "global Z"};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
    const auto [lo, hi] = extent_along(mesh, e);
    out.push_back(capsule_feature(FeatureType::GlobalAxis, e, lo, hi, weight, names[i]));
  }
  return out;
}

}  // namespace planar_sections
