// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/planes/plane.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {
Eigen::Vector3d unit_normal(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal) {
  if (!origin.allFinite()) throw Error(ErrorCode::InvalidPlane, "the plane origin is not finite");
  const double len = normal.norm();
  if (!std::isfinite(len) || len < 1e-12) {
    throw Error(ErrorCode::InvalidPlane, "the plane normal is zero or not finite");
  }
  return normal / len;
}
}  // namespace

Plane Plane::from_normal(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = unit_normal(origin, normal);
  Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(n);
  if (x.norm() < 1e-9) {
    x = Eigen::Vector3d::UnitX();  // horizontal plane: x along world X
  }
  return from_axes(origin, n, x);
}

Plane Plane::from_axes(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal,
                       const Eigen::Vector3d& x_axis) {
  const Eigen::Vector3d n = unit_normal(origin, normal);
  const Eigen::Vector3d x = x_axis - x_axis.dot(n) * n;
  const double len = x.norm();
  if (!std::isfinite(len) || len < 1e-9 * std::max(1.0, x_axis.norm())) {
    throw Error(ErrorCode::InvalidPlane, "the in-plane x axis is zero or parallel to the normal");
  }
  Plane p;
  p.origin = origin;
  p.normal = n;
  p.x_axis = x / len;
  p.y_axis = n.cross(p.x_axis);
  return p;
}

Plane Plane::from_matrix(const Eigen::Matrix4d& m) {
  const Eigen::Vector3d x = m.block<3, 1>(0, 0);
  const Eigen::Vector3d n = m.block<3, 1>(0, 2);
  const Eigen::Vector3d o = m.block<3, 1>(0, 3);
  return from_axes(o, n, x);
}

Eigen::Matrix4d Plane::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = x_axis;
  m.block<3, 1>(0, 1) = y_axis;
  m.block<3, 1>(0, 2) = normal;
  m.block<3, 1>(0, 3) = origin;
  return m;
}

}  // namespace planar_sections
