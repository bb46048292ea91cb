// SPDX-License-Identifier: GPL-3.0-or-later
// Segmentation into parts (thesis Section 3.3) by the shape diameter function the thesis cites
// as [133] (CGAL's sdf_values + segmentation_from_sdf_values), and the per-segment principal
// features of Section 4.3.1: capsules whose d range keeps the segment intersected, or spindles
// along a segment's dominant axis.
#pragma once

#include <vector>

#include "planar_sections/features/feature.hpp"
#include "planar_sections/features/principal_axes.hpp"
#include "planar_sections/mesh/mesh.hpp"

namespace planar_sections {

struct SegmentationOptions {
  /// SDF clusters (CGAL's number_of_clusters). Default 5.
  int clusters = 5;
  /// Graph-cut smoothing (CGAL's smoothing_lambda). Default 0.26.
  double smoothing_lambda = 0.26;
  /// Rays per face for the SDF (CGAL default 25; fewer is faster). Default 12.
  int rays = 12;
  /// Segments with less than this fraction of the surface area make no features. Default 0.03.
  double min_area_fraction = 0.03;
};

struct Segmentation {
  int num_segments = 0;
  /// Per triangle of the input mesh: its segment, or −1 (degenerate or not segmented).
  std::vector<int> face_segment;
  std::vector<double> segment_area;
};

/// Throws Error(InvalidArgument) when the mesh is not a polygon mesh CGAL can segment (after
/// orienting the soup), or for impossible options.
Segmentation segment_mesh(const Mesh& mesh, const SegmentationOptions& options = {});

/// The PCA rule of 4.3.1 per segment (segments below min_area_fraction skipped), labelled
/// "segment k ...". Type FeatureType::SegmentPca.
std::vector<Feature> segment_features(const Mesh& mesh, const Segmentation& segmentation,
                                      const PcaOptions& pca, double min_area_fraction,
                                      double weight);

}  // namespace planar_sections
