// SPDX-License-Identifier: GPL-3.0-or-later
// Which planes a poly-postor gets (thesis 7.6): the automatic minimal sections, or — the 7.6
// option — more planes below the MPS threshold until the poly-postor's silhouette matches the
// model's within a tolerance (mean IoU over views around the model, match_silhouettes).
//
// Tolerance mode: start from the MPS planes (threshold; one plane when none reaches it) and add
// planes below the threshold (MPS with one plane more each time) while the plane space has any;
// then try planes parallel to the chosen ones (at OFFSET fractions of the model's extent along
// their normal) and along the bisectors of pairs of chosen normals, all through the bounding
// box's centre line, and add the one raising the mean IoU most — until the tolerance, the
// maximum plane count, or no candidate gains at least `min_gain`. The texture depth (slab
// half-depth, infinity = the whole model) is chosen among `depths` with the planes, unless
// fixed.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/plane_space/minimal_sections.hpp"
#include "planar_sections/planes/plane.hpp"

namespace planar_sections {

enum class PolypostorPlaneMode { Threshold, Count, Tolerance };

struct PolypostorPlaneOptions {
  PolypostorPlaneMode mode = PolypostorPlaneMode::Tolerance;
  double threshold = 1.0;  ///< MPS threshold (Threshold and Tolerance modes)
  int count = 5;           ///< MPS plane count (Count mode)
  double tolerance = 0.85; ///< mean IoU to reach, in (0, 1] (Tolerance mode)
  int max_planes = 12;     ///< at most this many planes, ≥ 1
  /// Fixed slab half-depth in model units (infinity = whole model); NaN (default) = choose
  /// among depth_fractions × the model's largest extent.
  double depth = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> depth_fractions = {std::numeric_limits<double>::infinity(), 0.15, 0.1, 0.05};
  std::vector<double> offset_fractions = {0.2, 0.35, 0.5, 0.65, 0.8};
  double min_gain = 0.002;   ///< a candidate must raise the mean IoU by this much
  int layer_resolution = 96; ///< search resolutions (the caller evaluates its result again)
  int view_resolution = 80;
  std::vector<Eigen::Vector3d> views;  ///< towards the viewer; empty = orbit_directions(8, 15°)
  MpsOptions mps;  ///< features, weights, refinement (its selection threshold/count are set here)
  int threads = 0; ///< for scoring candidates; 0 = hardware concurrency
};

struct PolypostorSearchStep {
  int planes = 0;
  double mean_iou = 0.0;
  std::string step;  ///< "mps", "parallel" or "bisector"
  double depth = 0.0;
};

struct PolypostorPlanes {
  std::vector<Plane> planes;
  std::vector<std::string> sources;  ///< per plane: "mps", "parallel" or "bisector"
  double depth = 0.0;                ///< the chosen slab half-depth (infinity = whole model)
  double mean_iou = 0.0;             ///< at the search resolutions
  std::vector<PolypostorSearchStep> history;
  MpsResult mps;                     ///< the MPS run whose planes were taken
};

/// (depth, mean IoU) of the depth among `depths` whose poly-postor of `planes` matches best
/// (the first of equals).
std::pair<double, double> best_polypostor_depth(const Mesh& mesh, const std::vector<Plane>& planes,
                                                const std::vector<double>& depths,
                                                const PolypostorPlaneOptions& options);

/// The poly-postor's planes. Throws Error(InvalidArgument) for a tolerance outside (0, 1],
/// max_planes < 1, count < 1, or when no plane can be chosen (none reaches the threshold).
PolypostorPlanes choose_polypostor_planes(const Mesh& mesh, const PolypostorPlaneOptions& options);

}  // namespace planar_sections
