// SPDX-License-Identifier: GPL-3.0-or-later
// Ridge and valley curves (thesis Sections 3.2.5 and 4.3.3): CGAL's Ridges_3 (Cazals and
// Pouget's implementation of the extremality-coefficient ridges) on per-vertex differential
// quantities from Monge jet fitting, kept only above a strict mean-curvature threshold, split
// greedily into line segments, each a spindle weighted by its length.
#pragma once

#include <vector>

#include "planar_sections/features/feature.hpp"
#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/progress.hpp"

namespace planar_sections {

struct RidgeOptions {
  /// A curve is kept when its mean |principal curvature| (CGAL's strength / length) reaches
  /// this, in normalised units (1 / radius; 8 = radius 0.125 of the unit cube). Default 8.
  double min_mean_curvature = 8.0;
  /// Curves and segments shorter than this are dropped. Default 0.05.
  double min_length = 0.05;
  /// Greedy split: a segment grows while every point stays this close to its chord.
  /// Default 0.01.
  double split_tolerance = 0.01;
  /// Points used for each vertex's jet fit: its rings until at least this many. Default 16.
  int min_neighbours = 16;
};

struct RidgeCurve {
  std::vector<Eigen::Vector3d> points;
  bool valley = false;     // concave crease; else a convex ridge
  double length = 0.0;
  double strength = 0.0;   // ∫ |k| along the curve (CGAL)
};

struct RidgeSet {
  std::vector<RidgeCurve> curves;   // the curves kept
  std::vector<Feature> features;    // their segments as spindles (FeatureType::Ridge)
};

/// `mesh` should be normalised. Throws Error(InvalidArgument) when the mesh is no polygon mesh
/// CGAL can work on, or for impossible options.
RidgeSet detect_ridges(const Mesh& mesh, const RidgeOptions& options, double weight,
                       const Progress* progress = nullptr);

}  // namespace planar_sections
