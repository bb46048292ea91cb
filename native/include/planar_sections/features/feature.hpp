// SPDX-License-Identifier: GPL-3.0-or-later
// A geometric shape feature (thesis Section 4.3) in one of the three plane-space forms of
// Section 4.2.1:
//   Point    one plane (a symmetry plane, a support),
//   Capsule  a normal with an acceptable range of d (global and PCA planes),
//   Spindle  an axis: every plane containing a line segment (PCA axis of an elongated shape).
// All coordinates are those of the model normalised to the centred unit cube (Section 4.5).
#pragma once

#include <Eigen/Core>
#include <string>

#include "planar_sections/plane_space/plane_coordinates.hpp"

namespace planar_sections {

enum class FeatureForm { Point, Capsule, Spindle };

enum class FeatureType {
  GlobalAxis,            // global X, Y, Z planes (4.3.2), capsules
  GlobalPca,             // global principal planes or axis (4.3.1), capsules or a spindle
  SymmetryPlane,         // global reflective symmetry planes (4.3.4), points
  PerpendicularSupport,  // added during selection (4.3.5), points
  SymmetricSupport,      // added during selection (4.3.6), points
  SegmentPca,            // per-segment principal planes or axis (3.3, 4.3.1)
  SymmetryAxis,          // global rotational symmetry axes (4.3.4), spindles
  Ridge,                 // ridge and valley line segments (3.2.5, 4.3.3), spindles
};
inline constexpr int kFeatureTypeCount = 8;

/// "global_axis", "global_pca", "symmetry_plane", "perpendicular_support", "symmetric_support",
/// "segment_pca", "symmetry_axis", "ridge".
const char* feature_type_name(FeatureType type);
/// "point", "capsule", "spindle".
const char* feature_form_name(FeatureForm form);

struct Feature {
  FeatureType type = FeatureType::GlobalAxis;
  FeatureForm form = FeatureForm::Point;
  double weight = 1.0;  // w_i of Eq. 4.2's sum
  /// Point and Capsule: unit normal. Point: the plane n·x = d. Capsule: n·x = d_f for any
  /// d_f ∈ [d_min, d_max] (signed, along `normal`).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  double d_min = 0.0;
  double d_max = 0.0;
  /// Spindle: the axis segment; the feature is every plane containing it.
  Eigen::Vector3d axis_start = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_end = Eigen::Vector3d::UnitZ();
  /// Quality in [0, 1] (the symmetry score for symmetry planes; 1 for the others).
  double score = 1.0;
  std::string label;  // "global X", "PCA normal e3", "symmetry (PCA e1)", ...
  int source = -1;    // supports: index of the feature or symmetry plane that caused them

  Eigen::Vector3d axis_direction() const { return (axis_end - axis_start).normalized(); }
  Eigen::Vector3d axis_midpoint() const { return 0.5 * (axis_start + axis_end); }
};

Feature point_feature(FeatureType type, const SpacePlane& plane, double weight, std::string label);
Feature capsule_feature(FeatureType type, const Eigen::Vector3d& normal, double d_min,
                        double d_max, double weight, std::string label);
Feature spindle_feature(FeatureType type, const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                        double weight, std::string label);

/// Distance between a feature and a plane (Eq. 4.1 and its modified forms, Section 4.2.1):
///   Point    plane_distance(feature plane, plane);
///   Capsule  the same with d_f chosen in [d_min, d_max] closest to the plane's d;
///   Spindle  the minimum over the planes containing the axis (a normal orthogonal to the axis,
///            d following so the whole axis lies in the plane), found by a bounded 1D search.
/// Unoriented: (n, d) and (−n, −d) give the same value.
double feature_distance(const Feature& feature, const SpacePlane& plane);

/// Eq. 4.2: c = 1 − dist / r where dist < r, else 0.
double feature_coverage(const Feature& feature, const SpacePlane& plane, double radius);

}  // namespace planar_sections
