// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/features/extract_features.hpp"

#include "planar_sections/errors.hpp"

namespace planar_sections {

double FeatureWeights::of(FeatureType type) const {
  switch (type) {
    case FeatureType::GlobalAxis: return global_axis;
    case FeatureType::GlobalPca: return global_pca;
    case FeatureType::SymmetryPlane: return symmetry_plane;
    case FeatureType::PerpendicularSupport: return perpendicular_support;
    case FeatureType::SymmetricSupport: return symmetric_support;
    case FeatureType::SegmentPca: return segment_pca;
    case FeatureType::SymmetryAxis: return symmetry_axis;
    case FeatureType::Ridge: return ridge;
  }
  return 1.0;
}

FeatureSet extract_features(const Mesh& mesh, const FeatureOptions& options,
                            Progress* progress) {
  validate_mesh(mesh);
  // Rough relative costs of the extractors switched on, for the progress fraction.
  const double cost_pca = 0.05, cost_planes = options.symmetry_planes ? 0.4 : 0.0,
               cost_axes = options.symmetry_axes ? 0.3 : 0.0, cost_ridges = options.ridges ? 1.0 : 0.0,
               cost_segments = options.segments ? 3.0 : 0.0;
  const double total_cost = cost_pca + cost_planes + cost_axes + cost_ridges + cost_segments;
  double done_cost = 0.0;
  const auto done = [&](double cost) {
    done_cost += cost;
    progress_update(progress, done_cost / total_cost);
  };
  progress_check(progress);
  FeatureSet set;
  set.axes = principal_axes(mesh, options.pca);
  if (options.global_axes) {
    for (Feature& f : global_axis_features(mesh, options.weights.global_axis)) {
      set.features.push_back(std::move(f));
    }
  }
  if (options.global_pca) {
    for (Feature& f : pca_features(mesh, set.axes, options.pca, options.weights.global_pca)) {
      set.features.push_back(std::move(f));
    }
  }
  done(cost_pca);
  if (options.symmetry_planes) {
    set.symmetries = detect_reflective_symmetries(mesh, set.axes, options.symmetry);
    for (std::size_t i = 0; i < set.symmetries.size(); ++i) {
      const SymmetryPlane& s = set.symmetries[i];
      Feature f = point_feature(FeatureType::SymmetryPlane, s.plane,
                                options.weights.symmetry_plane, "symmetry (" + s.source + ")");
      f.score = s.score;
      f.source = static_cast<int>(i);
      set.features.push_back(std::move(f));
    }
  }
  done(cost_planes);
  if (options.symmetry_axes) {
    set.symmetry_axes = detect_rotational_symmetries(mesh, set.axes, options.rotational_symmetry);
    for (std::size_t i = 0; i < set.symmetry_axes.size(); ++i) {
      const SymmetryAxis& a = set.symmetry_axes[i];
      Feature f = spindle_feature(
          FeatureType::SymmetryAxis, a.start, a.end, options.weights.symmetry_axis,
          "rotational symmetry " + (a.order == 0 ? std::string("(continuous") :
                                    "(order " + std::to_string(a.order)) + ", " + a.source + ")");
      f.score = a.score;
      f.source = static_cast<int>(i);
      set.features.push_back(std::move(f));
    }
  }
  done(cost_axes);
  if (options.ridges) {
    RidgeSet r = detect_ridges(mesh, options.ridge, options.weights.ridge, progress);
    set.ridges = std::move(r.curves);
    for (Feature& f : r.features) set.features.push_back(std::move(f));
  }
  done(cost_ridges);
  if (options.segments) {
    try {
      set.segmentation = segment_mesh(mesh, options.segmentation);
      for (Feature& f : segment_features(mesh, set.segmentation, options.pca,
                                         options.segmentation.min_area_fraction,
                                         options.weights.segment_pca)) {
        set.features.push_back(std::move(f));
      }
    } catch (const Error& e) {
      set.segmentation_error = e.what();
    }
  }
  done(cost_segments);
  return set;
}

}  // namespace planar_sections
