// SPDX-License-Identifier: GPL-3.0-or-later
// All shape features of a normalised model (thesis Section 4.3), with their weights.
#pragma once

#include <vector>

#include "planar_sections/features/feature.hpp"
#include "planar_sections/features/principal_axes.hpp"
#include "planar_sections/features/reflective_symmetry.hpp"
#include "planar_sections/features/ridges.hpp"
#include "planar_sections/features/rotational_symmetry.hpp"
#include "planar_sections/features/segmentation.hpp"
#include "planar_sections/progress.hpp"

namespace planar_sections {

/// Weight per feature type. Default 1.0 each: the value the thesis's regulariser
/// Σ (w_i − 1)² pulls the learned weights towards (Section 4.4).
struct FeatureWeights {
  double global_axis = 1.0;
  double global_pca = 1.0;
  double symmetry_plane = 1.0;
  double perpendicular_support = 1.0;
  double symmetric_support = 1.0;
  double segment_pca = 1.0;
  double symmetry_axis = 1.0;
  double ridge = 1.0;  // per unit of (normalised) segment length (4.3.3)
  double of(FeatureType type) const;
};

struct FeatureOptions {
  bool global_axes = true;      // 4.3.2
  bool global_pca = true;       // 4.3.1
  bool symmetry_planes = true;  // 4.3.4
  bool symmetry_axes = true;    // 4.3.4, rotational
  /// SDF segmentation and per-segment PCA (3.3, 4.3.1). Off by default: it is the expensive
  /// stage (about 1 s per 10k faces on 2 cores) and sensitive to noise.
  bool segments = false;
  /// Ridge and valley segments (3.2.5, 4.3.3). Off by default (jet fitting at every vertex).
  bool ridges = false;
  FeatureWeights weights;
  PcaOptions pca;
  SymmetryOptions symmetry;
  RotationalSymmetryOptions rotational_symmetry;
  SegmentationOptions segmentation;
  RidgeOptions ridge;
};

struct FeatureSet {
  std::vector<Feature> features;
  PrincipalAxes axes;
  std::vector<SymmetryPlane> symmetries;  // also present in `features` as point forms
  std::vector<SymmetryAxis> symmetry_axes;  // also present in `features` as spindles
  std::vector<RidgeCurve> ridges;         // empty unless options.ridges
  Segmentation segmentation;              // empty unless options.segments
  std::string segmentation_error;         // why segmenting failed (the run goes on without)
};

/// `mesh` must be normalised (normalize_to_unit_cube). With `progress`, reports the fraction of
/// the extractors done and stops between (and inside the ridge fit) when it is cancelled
/// (Error(Cancelled)); the SDF segmentation itself cannot be interrupted.
FeatureSet extract_features(const Mesh& mesh, const FeatureOptions& options = {},
                            Progress* progress = nullptr);

}  // namespace planar_sections
