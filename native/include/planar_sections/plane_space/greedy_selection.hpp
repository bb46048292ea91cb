// SPDX-License-Identifier: GPL-3.0-or-later
// Covering the plane space (thesis Section 4.2.2): repeatedly take the heaviest bin while its
// weight w_b = Σ w_i c_i^b is at least the threshold, remove the contributions of the features it
// covers from every bin, and add perpendicular (4.3.5) and symmetric (4.3.6) supports as they
// arise.
#pragma once

#include <vector>

#include "planar_sections/features/feature.hpp"
#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/plane_space/plane_space.hpp"
#include "planar_sections/progress.hpp"

namespace planar_sections {

struct SelectionOptions {
  /// Stop when the heaviest bin weighs less than this (4.2.2). Default 1.
  double threshold = 1.0;
  /// > 0: choose exactly this many planes regardless of the threshold (4.5.2 (iii)), fewer only
  /// when no bin has weight left. Default 0 (use the threshold).
  int target_planes = 0;
  /// Safety bound on the number of planes with the threshold. Default 32.
  int max_planes = 32;
  bool perpendicular_supports = true;  // 4.3.5, for axis spindles (not ridge segments)
  bool symmetric_supports = true;      // 4.3.6
  double perpendicular_support_weight = 1.0;
  double symmetric_support_weight = 1.0;
  /// A chosen plane makes a symmetric support when its angle to a symmetry plane is below this
  /// (it is not almost perpendicular to it). Default 80°.
  double symmetric_support_max_angle_deg = 80.0;
  /// Bins whose weights differ by less than this are tied; ties go to the smaller d (closer to
  /// the model's centre), then to the lower bin index. Default 1e-9.
  double tie_tolerance = 1e-9;
  /// Segment coverage (4.5.2 (ii)): when the threshold stops the selection, go on with the
  /// heaviest bins (any weight left) whose planes cut a segment that no chosen plane cuts yet,
  /// until every segment is cut or no such bin has weight. One vertex set per segment
  /// (normalised coordinates); empty: off. Ignored with target_planes.
  std::vector<Vertices> cover_segments;
};

struct CoveredFeature {
  int feature = -1;       // index into SelectionResult::features
  double coverage = 0.0;  // c of Eq. 4.2 at the chosen bin
};

struct SelectedPlane {
  std::int32_t bin = -1;
  PlaneSpaceCoordinates coordinates;  // the bin's centre
  SpacePlane plane;                   // the bin's plane (normalised coordinates)
  double weight = 0.0;                // w_b when chosen
  std::vector<CoveredFeature> covered;
  std::vector<int> supports_added;    // indices of features this choice added
  int segment = -1;                   // an extra plane for this uncut segment (4.5.2 (ii))
};

struct SelectionResult {
  std::vector<SelectedPlane> planes;
  std::vector<Feature> features;  // the input features followed by the supports added
  std::vector<float> initial_weights;  // w_b of every bin before the first choice
};

/// Throws Error(InvalidArgument) for a negative target or a non-finite threshold. With
/// `progress`: the fraction of coverage lists built (90%) and planes chosen, and Error(Cancelled)
/// soon after it is cancelled.
SelectionResult select_planes(const PlaneSpace& space, std::vector<Feature> features,
                              const SelectionOptions& options = {}, Progress* progress = nullptr);

}  // namespace planar_sections
