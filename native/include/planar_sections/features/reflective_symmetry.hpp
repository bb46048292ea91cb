// SPDX-License-Identifier: GPL-3.0-or-later
// Global reflective symmetry planes (thesis Section 4.3.4). Candidates come from the principal
// planes and the axis planes through the surface centroid, and from voting over point pairs
// with similar local geometry (Mitra et al. 2006): each pair of surface samples whose principal
// curvatures agree and whose normals are each other's mirror images votes for the plane that
// swaps them, and the densest clusters of votes are candidates too. Each candidate is verified
// by mirroring area-weighted surface samples and measuring their mean distance to the surface
// (CGAL's AABB tree closest point), polished by a small bounded search, and scored.
#pragma once

#include <string>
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
  /// Also take candidates from point-pair voting (`voted_symmetry_candidates`). Default true.
  bool voting = true;
  /// Surface samples that vote (area-weighted, fixed seed), paired with each other. Default 1000.
  int voting_samples = 1000;
  /// Vote clusters are tried largest first (a 100-sample look each, then 300 samples) until
  /// this many have passed the looks and been verified in full. Default 4.
  int voting_candidates = 4;
  /// A cluster must hold at least this fraction of all votes (at most 12,000 kept). Default
  /// 0.02: a sphere's directionless votes form no cluster (a surface of revolution's continuum
  /// of planes does; its voted planes are rejected by the continuum check, see below).
  double voting_min_support = 0.02;
};

/// A cluster of point-pair votes: its mean plane and the votes within its radius.
struct SymmetryVoteCluster {
  SpacePlane plane;     // normalised coordinates, d ≥ 0
  int votes = 0;        // votes within the clustering radius (0.1, Eq. 4.1)
  int total_votes = 0;  // all votes cast
};

struct SymmetryPlane {
  SpacePlane plane;            // normalised coordinates, d ≥ 0
  double mean_distance = 0.0;  // mean distance of the mirrored samples to the surface
  double score = 0.0;          // 1 − mean_distance / tolerance, clamped to [0, 1]
  std::string source;          // the candidate it came from ("PCA e1", "axis X", "voting", ...)
};

/// Point-pair voting (Mitra et al. 2006, reduced to reflections). `options.voting_samples`
/// area-weighted samples carry their face normal and principal curvatures (a per-face shape
/// operator fitted to angle-weighted vertex normals, Rusinkiewicz 2004). Pairs whose curvature
/// signatures (atan(0.05 k1), atan(0.05 k2)) differ by at most 0.1, that are at least 0.05
/// apart, whose bisecting plane passes within 0.05 of `centroid` (a global symmetry fixes the
/// centroid) and mirrors one normal onto the other within 15° vote for that plane. Votes are
/// clustered by mean shift (flat kernel, radius 0.1 in Eq. 4.1) from the densest (θ, φ, d)
/// bins; the clusters holding at least `voting_min_support` of the votes, largest first.
/// Unverified. `mesh` should be normalised.
std::vector<SymmetryVoteCluster> voted_symmetry_candidates(const Mesh& mesh,
                                                           const Eigen::Vector3d& centroid,
                                                           const SymmetryOptions& options = {});

/// Mean distance from the mirror images of `samples` surface points to the surface.
double mirrored_mean_distance(const Mesh& mesh, const SpacePlane& plane, int samples = 1500);

/// Verified symmetry planes (score ≥ min_score), best first, duplicates (plane distance < 0.05)
/// merged. With `options.voting`, after the principal and axis candidates the vote clusters are
/// tried (source "voting"): skipped within 0.1 of a plane found (0.15 of one scoring ≥ 0.9) or
/// 0.05 of a start already polished; looks of 100 samples (≤ 1.25 tolerance) and 300 samples
/// (≤ tolerance); polished only when the full mean is below 0.75 tolerance; left out when the
/// plane turned ±0.3 rad about its line with a plane found is still a symmetry (a continuum:
/// a surface of revolution, a sphere); merged with a plane found within 0.15 (the better
/// score stays). `mesh` should be normalised (normalize_to_unit_cube).
std::vector<SymmetryPlane> detect_reflective_symmetries(const Mesh& mesh,
                                                        const PrincipalAxes& axes,
                                                        const SymmetryOptions& options = {});

}  // namespace planar_sections
