// SPDX-License-Identifier: GPL-3.0-or-later
// Global reflective symmetry planes (thesis Section 4.3.4). Candidates come from the principal
// planes and the axis planes through the surface centroid; each is verified by mirroring
// area-weighted surface samples and measuring their mean distance to the surface (CGAL's AABB
// tree closest point), polished by a small bounded search, and scored.
#pragma once

#include <vector>

#include "planar_sections/features/principal_axes.hpp"
#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/plane_space/plane_coordinates.hpp"

namespace planar_sections {

struct SymmetryOptions {
  /// Surface samples (area-weighted, fixed seed: deterministic). Default 1500.
  int samples = 1500;
  /// Mean mirrored distance (normalised units) at which the score reaches 0:
  /// score = max(0, 1 − mean_distance / tolerance). Default 0.02.
  double tolerance = 0.02;
  /// Planes scoring below this are not symmetry planes. Default 0.5.
  double min_score = 0.5;
  /// Polish each candidate by a bounded pattern search (±4°, ±0.04) minimising the mean
  /// mirrored distance (at most 60 evaluations of 300 samples). Default true.
  bool refine = true;
};

struct SymmetryPlane {
  SpacePlane plane;            // normalised coordinates, d ≥ 0
  double mean_distance = 0.0;  // mean distance of the mirrored samples to the surface
  double score = 0.0;          // 1 − mean_distance / tolerance, clamped to [0, 1]
  std::string source;          // the candidate it came from ("PCA e1", "axis X", ...)
};

/// Mean distance from the mirror images of `samples` surface points to the surface.
double mirrored_mean_distance(const Mesh& mesh, const SpacePlane& plane, int samples = 1500);

/// Verified symmetry planes (score ≥ min_score), best first, duplicates (plane distance < 0.05)
/// merged. `mesh` should be normalised (normalize_to_unit_cube).
std::vector<SymmetryPlane> detect_reflective_symmetries(const Mesh& mesh,
                                                        const PrincipalAxes& axes,
                                                        const SymmetryOptions& options = {});

}  // namespace planar_sections
