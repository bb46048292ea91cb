// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/features/feature.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "../plane_space/scan_golden_minimum.hpp"

namespace planar_sections {

const char* feature_type_name(FeatureType type) {
  switch (type) {
    case FeatureType::GlobalAxis: return "global_axis";
    case FeatureType::GlobalPca: return "global_pca";
    case FeatureType::SymmetryPlane: return "symmetry_plane";
    case FeatureType::PerpendicularSupport: return "perpendicular_support";
    case FeatureType::SymmetricSupport: return "symmetric_support";
    case FeatureType::SegmentPca: return "segment_pca";
    case FeatureType::SymmetryAxis: return "symmetry_axis";
    case FeatureType::Ridge: return "ridge";
  }
  return "unknown";
}

const char* feature_form_name(FeatureForm form) {
  switch (form) {
    case FeatureForm::Point: return "point";
    case FeatureForm::Capsule: return "capsule";
    case FeatureForm::Spindle: return "spindle";
  }
  return "unknown";
}

Feature point_feature(FeatureType type, const SpacePlane& plane, double weight, std::string label) {
  Feature f;
  f.type = type;
  f.form = FeatureForm::Point;
  f.weight = weight;
  const SpacePlane p = canonical(plane);
  f.normal = p.normal;
  f.d = f.d_min = f.d_max = p.d;
  f.label = std::move(label);
  return f;
}

Feature capsule_feature(FeatureType type, const Eigen::Vector3d& normal, double d_min,
                        double d_max, double weight, std::string label) {
  Feature f;
  f.type = type;
  f.form = FeatureForm::Capsule;
  f.weight = weight;
  f.normal = normal.normalized();
  f.d_min = std::min(d_min, d_max);
  f.d_max = std::max(d_min, d_max);
  f.d = 0.5 * (f.d_min + f.d_max);
  f.label = std::move(label);
  return f;
}

Feature spindle_feature(FeatureType type, const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                        double weight, std::string label) {
  Feature f;
  f.type = type;
  f.form = FeatureForm::Spindle;
  f.weight = weight;
  f.axis_start = start;
  f.axis_end = end;
  f.label = std::move(label);
  return f;
}

namespace {

double range_distance(double d, double lo, double hi) {
  if (d < lo) return lo - d;
  if (d > hi) return d - hi;
  return 0.0;
}

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

// Spindle: min over ψ of arccos(n(ψ)·n_b) + |n(ψ)·p − d_b|, n(ψ) = cos ψ u + sin ψ v ⊥ axis.
// The family is closed under (n, d) → (−n, −d), so one branch is exact. The angular term is at
// least |ψ − ψ0| (ψ0: the direction of n_b's projection), so no ψ farther than the value at ψ0
// from ψ0 can be better: the scan covers [ψ0 − h, ψ0 + h], h = min(π/2, value at ψ0), and a
// golden-section search polishes the best sample.
double spindle_distance(const Feature& f, const SpacePlane& bin) {
  const Eigen::Vector3d a = f.axis_direction();
  const Eigen::Vector3d p = f.axis_midpoint();
  const Eigen::Vector3d u = a.unitOrthogonal();
  const Eigen::Vector3d v = a.cross(u);
  auto eval = [&](double psi) {
    const Eigen::Vector3d n = std::cos(psi) * u + std::sin(psi) * v;
    return angle(n, bin.normal) + std::abs(n.dot(p) - bin.d);
  };
  const double psi0 = std::atan2(bin.normal.dot(v), bin.normal.dot(u));
  const double at_psi0 = eval(psi0);
  const double half = std::min(0.5 * M_PI, at_psi0);
  if (half <= 0.0) return at_psi0;
  return scan_golden_minimum(eval, psi0 - half, psi0 + half, 16, 30, psi0, at_psi0).second;
}

}  // namespace

double feature_distance(const Feature& f, const SpacePlane& b) {
  switch (f.form) {
    case FeatureForm::Point:
      return plane_distance({f.normal, f.d}, b);
    case FeatureForm::Capsule: {
      const double c = std::clamp(f.normal.dot(b.normal), -1.0, 1.0);
      const double same = std::acos(c) + range_distance(b.d, f.d_min, f.d_max);
      const double flipped = std::acos(-c) + range_distance(-b.d, f.d_min, f.d_max);
      return std::min(same, flipped);
    }
    case FeatureForm::Spindle:
      return spindle_distance(f, b);
  }
  return 1e300;
}

double feature_coverage(const Feature& feature, const SpacePlane& plane, double radius) {
  const double dist = feature_distance(feature, plane);
  return dist < radius ? 1.0 - dist / radius : 0.0;
}

}  // namespace planar_sections
