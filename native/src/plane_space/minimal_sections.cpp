// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/plane_space/minimal_sections.hpp"

#include <algorithm>
#include <chrono>

namespace planar_sections {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

MpsResult generate_minimal_sections(const Mesh& mesh, const MpsOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  Progress* progress = options.progress.get();
  // Stage spans of the whole run: ridge spindles make populating the plane space the long part.
  const double features_end = options.features.ridges ? 0.3 : 0.6;
  if (progress) progress->begin_stage("normalise", 0.0, 0.02);
  MpsResult result;
  result.normalization = normalize_to_unit_cube(mesh);
  const Mesh& unit = result.normalization.mesh;
  const PlaneSpace space(options.plane_space);  // validates before the expensive stages

  if (progress) progress->begin_stage("features", 0.02, features_end);
  auto t0 = std::chrono::steady_clock::now();
  FeatureSet set = extract_features(unit, options.features, progress);
  result.timings.features_s = seconds_since(t0);
  result.axes = set.axes;
  result.symmetries = set.symmetries;
  result.symmetry_axes = set.symmetry_axes;
  result.segmentation = std::move(set.segmentation);
  result.ridges = std::move(set.ridges);
  result.segmentation_error = set.segmentation_error;

  SelectionOptions sel = options.selection;
  sel.perpendicular_support_weight = options.features.weights.perpendicular_support;
  sel.symmetric_support_weight = options.features.weights.symmetric_support;
  if (options.cover_segments && options.features.segments) {
    double total = 0.0;
    for (double a : result.segmentation.segment_area) total += a;
    for (int s = 0; s < result.segmentation.num_segments; ++s) {
      if (!(result.segmentation.segment_area[s] >
            options.features.segmentation.min_area_fraction * total)) {
        continue;
      }
      std::vector<std::int32_t> ids;
      for (std::size_t t = 0; t < result.segmentation.face_segment.size(); ++t) {
        if (result.segmentation.face_segment[t] != s) continue;
        for (int k = 0; k < 3; ++k) ids.push_back(unit.triangles(static_cast<Eigen::Index>(t), k));
      }
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      Vertices v(static_cast<Eigen::Index>(ids.size()), 3);
      for (std::size_t i = 0; i < ids.size(); ++i) v.row(i) = unit.vertices.row(ids[i]);
      sel.cover_segments.push_back(std::move(v));
    }
  }
  if (progress) progress->begin_stage("plane space", features_end, 0.95);
  t0 = std::chrono::steady_clock::now();
  SelectionResult selection = select_planes(space, std::move(set.features), sel, progress);
  result.timings.select_s = seconds_since(t0);  // includes populating the bins

  // The (θ, φ) picture: maximum initial weight over d.
  result.map_theta = space.num_theta();
  result.map_phi = space.num_phi();
  result.weight_map.assign(static_cast<std::size_t>(space.num_theta()) * space.num_phi(), 0.0f);
  for (std::int32_t b = 0; b < space.size(); ++b) {
    float& cell = result.weight_map[b / space.num_d()];
    cell = std::max(cell, selection.initial_weights[b]);
  }

  if (progress) progress->begin_stage("refine", 0.95, 1.0);
  t0 = std::chrono::steady_clock::now();
  const Slicer slicer(unit);
  for (SelectedPlane& s : selection.planes) {
    progress_update(progress, double(result.planes.size()) / double(selection.planes.size()));
    MpsPlane p;
    p.bin = s.coordinates;
    p.bin_weight = s.weight;
    p.covered = std::move(s.covered);
    p.segment = s.segment;
    // Stay at least as good an explanation as the bin: Σ w c over the covered features.
    const auto explained = [&](const SpacePlane& plane) {
      double sum = 0.0;
      for (const CoveredFeature& c : p.covered) {
        const Feature& f = selection.features[c.feature];
        sum += f.weight * feature_coverage(f, plane, space.options().influence_radius);
      }
      return sum;
    };
    const double at_bin = explained(s.plane);
    const RefinedPlane refined =
        refine_plane(slicer, s.plane, options.refinement,
                     [&](const SpacePlane& q) { return explained(q) >= at_bin - 1e-9; });
    p.normalized = canonical(refined.plane);
    p.area = refined.area;
    p.refined = refined.moved;
    p.plane = result.normalization.to_model(p.normalized);
    result.planes.push_back(std::move(p));
  }
  result.timings.refine_s = seconds_since(t0);
  result.features = std::move(selection.features);
  result.timings.total_s = seconds_since(t_start);
  if (progress) progress->finish();
  return result;
}

}  // namespace planar_sections
