// SPDX-License-Identifier: GPL-3.0-or-later
// Plane-space coordinates (thesis Sections 3.1 and 4.2.1): a plane n·x = d is given by the
// azimuth θ ∈ [0, 2π) and polar angle φ ∈ [−π/2, π/2] of its unit normal and d ≥ 0, its distance
// to the origin. The map is many-to-one at the poles (φ = ±π/2: every θ is the same plane) and,
// at d = 0, (n, 0) and (−n, 0) are the same plane.
#pragma once

#include <Eigen/Core>

namespace planar_sections {

/// The plane n·x = d (n unit length). Not canonical: (n, d) and (−n, −d) are the same plane.
struct SpacePlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
};

struct PlaneSpaceCoordinates {
  double theta = 0.0;  // azimuth, radians, [0, 2π)
  double phi = 0.0;    // polar angle from the equator, radians, [−π/2, π/2]
  double d = 0.0;      // ≥ 0
};

/// n = (cos φ cos θ, cos φ sin θ, sin φ).
Eigen::Vector3d normal_from_angles(double theta, double phi);
SpacePlane plane_from_coordinates(const PlaneSpaceCoordinates& c);
/// Canonical coordinates: the sign is chosen so that d ≥ 0 (θ = 0 at the poles).
PlaneSpaceCoordinates plane_space_coordinates(const SpacePlane& plane);

/// Eq. 4.1, dist = arccos(n_a·n_b) + |d_a − d_b|, taken as a distance between unoriented planes:
/// the smaller of the values for (n_b, d_b) and its equal (−n_b, −d_b). For d ≥ 0 planes away
/// from the origin this is Eq. 4.1 itself. Radians plus model units (normalised models, 4.5).
double plane_distance(const SpacePlane& a, const SpacePlane& b);

/// Unit normal, finite d; (n, d) flipped so that d ≥ 0.
SpacePlane canonical(const SpacePlane& plane);

}  // namespace planar_sections
