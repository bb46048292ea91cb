// SPDX-License-Identifier: GPL-3.0-or-later
// The discretised plane space (thesis Section 4.2.1): bins every 2° in θ and φ and every 0.02 in
// d, each bin the plane of its centre coordinates. The φ rows include the poles φ = ±90° exactly;
// every θ bin of a pole row is the same plane, so a feature near a pole covers the whole row (the
// larger feature volume near the poles the thesis relies on in 4.5).
#pragma once

#include <cstdint>
#include <vector>

#include "planar_sections/features/feature.hpp"
#include "planar_sections/plane_space/plane_coordinates.hpp"

namespace planar_sections {

struct PlaneSpaceOptions {
  double theta_step_deg = 2.0;   // θ bins: 0, 2, …, 358°
  double phi_step_deg = 2.0;     // φ bins: −90, −88, …, 90°
  double d_step = 0.02;          // d bins: 0, 0.02, …, ≥ d_max
  double d_max = 0.87;           // a centred unit cube lies within √3/2 of the origin
  double influence_radius = 0.1; // r of Eq. 4.2
};

struct BinCoverage {
  std::int32_t bin = 0;
  float coverage = 0.0f;  // c of Eq. 4.2, in (0, 1]
};

class PlaneSpace {
 public:
  /// Throws Error(InvalidArgument) for non-positive or non-finite steps or radius.
  explicit PlaneSpace(const PlaneSpaceOptions& options = {});

  const PlaneSpaceOptions& options() const { return options_; }
  int num_theta() const { return num_theta_; }
  int num_phi() const { return num_phi_; }
  int num_d() const { return num_d_; }
  std::int32_t size() const { return num_theta_ * num_phi_ * num_d_; }

  std::int32_t index(int theta_i, int phi_i, int d_i) const {
    return (phi_i * num_theta_ + theta_i) * num_d_ + d_i;
  }
  /// (theta_i, phi_i, d_i) of a bin.
  void unpack(std::int32_t bin, int& theta_i, int& phi_i, int& d_i) const;
  PlaneSpaceCoordinates coordinates(std::int32_t bin) const;
  SpacePlane plane(std::int32_t bin) const;

  /// Every bin the feature covers (c > 0), in increasing bin order.
  std::vector<BinCoverage> coverage(const Feature& feature) const;

 private:
  PlaneSpaceOptions options_;
  int num_theta_ = 0, num_phi_ = 0, num_d_ = 0;
  std::vector<Eigen::Vector3d> normals_;  // per (phi_i, theta_i)
};

}  // namespace planar_sections
