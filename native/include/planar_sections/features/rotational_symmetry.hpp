// SPDX-License-Identifier: GPL-3.0-or-later
// Global rotational symmetry axes (thesis Section 4.3.4), spindle form. A rotation of order ≥ 3
// about an axis makes the surface covariance isotropic across it, so the candidates are the
// principal axes whose two other eigenvalues are (nearly) equal, through the surface centroid.
// Each is verified by rotating area-weighted surface samples and measuring their mean distance
// to the surface: by 1 rad (continuous symmetry, a surface of revolution) or by 2π/k.
#pragma once

#include <string>
#include <vector>

#include "planar_sections/features/principal_axes.hpp"
#include "planar_sections/mesh/mesh.hpp"

namespace planar_sections {

struct RotationalSymmetryOptions {
  int samples = 1500;            // surface samples (fixed seed). Default 1500.
  double tolerance = 0.02;       // score = max(0, 1 − mean / tolerance). Default 0.02.
  double min_score = 0.5;        // weaker axes are not symmetry axes. Default 0.5.
  int max_order = 8;             // discrete orders tried: max_order down to 3. Default 8.
  /// The two eigenvalues across a candidate axis must agree within this fraction of the
  /// larger. Default 0.05.
  double isotropy_tolerance = 0.05;
};

struct SymmetryAxis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();      // on the axis (surface centroid)
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit
  Eigen::Vector3d start = Eigen::Vector3d::Zero();       // the vertices' extent along it
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  int order = 0;               // 0: continuous (any angle), else k-fold
  double mean_distance = 0.0;  // at the verifying rotation
  double score = 0.0;
  std::string source;          // "PCA e1", ...
};

/// Verified axes, best first. `mesh` should be normalised (normalize_to_unit_cube).
std::vector<SymmetryAxis> detect_rotational_symmetries(
    const Mesh& mesh, const PrincipalAxes& axes, const RotationalSymmetryOptions& options = {});

}  // namespace planar_sections
