// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/plane_space/plane_coordinates.hpp"

#include <algorithm>
#include <cmath>

namespace planar_sections {

Eigen::Vector3d normal_from_angles(double theta, double phi) {
  return {std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi)};
}

SpacePlane plane_from_coordinates(const PlaneSpaceCoordinates& c) {
  return {normal_from_angles(c.theta, c.phi), c.d};
}

SpacePlane canonical(const SpacePlane& plane) {
  SpacePlane p{plane.normal.normalized(), plane.d / plane.normal.norm()};
  if (p.d < 0.0) {
    p.normal = -p.normal;
    p.d = -p.d;
  }
  return p;
}

PlaneSpaceCoordinates plane_space_coordinates(const SpacePlane& plane) {
  const SpacePlane p = canonical(plane);
  PlaneSpaceCoordinates c;
  c.d = p.d;
  c.phi = std::asin(std::clamp(p.normal.z(), -1.0, 1.0));
  const double rxy = std::hypot(p.normal.x(), p.normal.y());
  if (rxy > 1e-12) {
    c.theta = std::atan2(p.normal.y(), p.normal.x());
    if (c.theta < 0.0) c.theta += 2.0 * M_PI;
    if (c.theta >= 2.0 * M_PI) c.theta = 0.0;
  }
  return c;
}

double plane_distance(const SpacePlane& a, const SpacePlane& b) {
  const double c = std::clamp(a.normal.dot(b.normal), -1.0, 1.0);
  const double same = std::acos(c) + std::abs(a.d - b.d);
  const double flipped = std::acos(-c) + std::abs(a.d + b.d);
  return std::min(same, flipped);
}

}  // namespace planar_sections
