// SPDX-License-Identifier: GPL-3.0-or-later
// Automatic minimal planar sections (thesis Chapter 4): normalise (4.5), extract features (4.3),
// populate the plane space (4.2.1), select greedily (4.2.2) and refine (4.5.2). The result
// explains itself: every plane carries its bin weight and the features it covers.
#pragma once

#include <memory>
#include <vector>

#include "planar_sections/features/extract_features.hpp"
#include "planar_sections/features/normalization.hpp"
#include "planar_sections/plane_space/greedy_selection.hpp"
#include "planar_sections/plane_space/plane_refinement.hpp"
#include "planar_sections/plane_space/plane_space.hpp"

namespace planar_sections {

struct MpsOptions {
  FeatureOptions features;
  PlaneSpaceOptions plane_space;
  /// Support weights are taken from features.weights (perpendicular_support, symmetric_support).
  SelectionOptions selection;
  RefinementOptions refinement;
  /// Extra planes for segments no chosen plane cuts (4.5.2 (ii)); needs features.segments.
  /// Default false.
  bool cover_segments = false;
  /// Optional: the run reports its stage and fraction here and, once progress->cancel() is
  /// called (from another thread), stops at the next safe point with Error(Cancelled) — between
  /// extractors, every 512 vertices of the ridge fit, per coverage list, per chosen plane.
  std::shared_ptr<Progress> progress;
};

struct MpsPlane {
  Plane plane;                       // model coordinates (Plane::from_normal frame)
  SpacePlane normalized;             // refined plane, normalised coordinates, d ≥ 0
  PlaneSpaceCoordinates bin;         // the chosen bin's centre
  double bin_weight = 0.0;
  std::vector<CoveredFeature> covered;
  double area = 0.0;                 // normalised section area after refinement
  bool refined = false;              // the refinement moved the plane
  int segment = -1;                  // an extra plane for this uncut segment (4.5.2 (ii))
};

struct MpsTimings {
  double features_s = 0.0;  // normalisation excluded
  double select_s = 0.0;    // populating the plane space and the greedy selection
  double refine_s = 0.0;
  double total_s = 0.0;
};

struct MpsResult {
  UnitCubeNormalization normalization;
  std::vector<Feature> features;  // extracted features followed by supports added in selection
  std::vector<SymmetryPlane> symmetries;
  std::vector<SymmetryAxis> symmetry_axes;
  PrincipalAxes axes;
  std::vector<RidgeCurve> ridges;  // empty unless options.features.ridges
  Segmentation segmentation;       // empty unless options.features.segments
  std::string segmentation_error;  // why segmenting failed (the run went on without it)
  std::vector<MpsPlane> planes;   // in order of selection
  MpsTimings timings;
  /// The (θ, φ) weight map at initialisation: for each (φ_i, θ_i) the maximum weight over d,
  /// row-major num_phi × num_theta (the plane-space picture).
  std::vector<float> weight_map;
  int map_theta = 0, map_phi = 0;
};

/// Throws like validate_mesh(), and Error(InvalidArgument) for impossible options.
MpsResult generate_minimal_sections(const Mesh& mesh, const MpsOptions& options = {});

}  // namespace planar_sections
