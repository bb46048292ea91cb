// SPDX-License-Identifier: GPL-3.0-or-later
// Global principal planes and axes (thesis Section 4.3.1): area-weighted PCA over the surface
// (exact second moments of every triangle, Eigen's SelfAdjointEigenSolver) and the eigenvalue
// rule that turns them into features.
#pragma once

#include <vector>

#include "planar_sections/features/feature.hpp"
#include "planar_sections/mesh/mesh.hpp"

namespace planar_sections {

struct PrincipalAxes {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();    // area-weighted surface centroid
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero(); // descending, λ1 ≥ λ2 ≥ λ3
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();    // column i: unit eigenvector of λ(i+1)
  double area = 0.0;
};

struct PcaOptions {
  /// An axis is dominant over the next one when its eigenvalue is at least this many times
  /// larger. Default 2.
  double dominance_ratio = 2.0;
  /// Eigenvalues closer than this fraction of λ1 are equal; their eigenvectors are then not
  /// defined by the surface and are aligned with the world axes instead (a sphere's PCA planes
  /// are X, Y, Z). Default 0.01.
  double degenerate_tolerance = 0.01;
};

/// Throws Error(EmptyMesh) when the surface has zero area.
PrincipalAxes principal_axes(const Mesh& mesh, const PcaOptions& options = {});

/// The rule of 4.3.1: (i) one dominant axis (λ1 ≥ ρ λ2): one spindle along e1 through the
/// centroid, spanning the vertices' extent along e1; (ii) two dominant (λ2 ≥ ρ λ3): one capsule
/// with normal e3; (iii) otherwise three capsules with normals e1, e2, e3. A capsule's d range is
/// the vertices' extent along its normal, so that every such plane intersects the model.
std::vector<Feature> pca_features(const Mesh& mesh, const PrincipalAxes& axes,
                                  const PcaOptions& options, double weight);

/// Global X, Y, Z planes (4.3.2): capsules whose d range is the model's extent on each axis.
std::vector<Feature> global_axis_features(const Mesh& mesh, double weight);

}  // namespace planar_sections
