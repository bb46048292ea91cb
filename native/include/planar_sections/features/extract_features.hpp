// SPDX-License-Identifier: GPL-3.0-or-later
// All shape features of a normalised model (thesis Section 4.3), with their weights.
#pragma once

#include <vector>

#include "planar_sections/features/feature.hpp"
#include "planar_sections/features/principal_axes.hpp"
#include "planar_sections/features/reflective_symmetry.hpp"

namespace planar_sections {

/// Weight per feature type. Default 1.0 each: the value the thesis's regulariser
/// Σ (w_i − 1)² pulls the learned weights towards (Section 4.4).
struct FeatureWeights {
  double global_axis = 1.0;
  double global_pca = 1.0;
  double symmetry_plane = 1.0;
  double perpendicular_support = 1.0;
  double symmetric_support = 1.0;
  double of(FeatureType type) const;
};

struct FeatureOptions {
  bool global_axes = true;      // 4.3.2
  bool global_pca = true;       // 4.3.1
  bool symmetry_planes = true;  // 4.3.4
  FeatureWeights weights;
  PcaOptions pca;
  SymmetryOptions symmetry;
};

struct FeatureSet {
  std::vector<Feature> features;
  PrincipalAxes axes;
  std::vector<SymmetryPlane> symmetries;  // also present in `features` as point forms
};

/// `mesh` must be normalised (normalize_to_unit_cube).
FeatureSet extract_features(const Mesh& mesh, const FeatureOptions& options = {});

}  // namespace planar_sections
