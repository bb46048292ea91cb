// SPDX-License-Identifier: GPL-3.0-or-later
// A plane with its own frame (thesis Section 3.1.1, the representation of Chapter 5): a point on
// the plane, the unit normal and two orthonormal in-plane axes, right-handed
// (x_axis × y_axis = normal). Section contours are expressed in (x_axis, y_axis) coordinates.
#pragma once

#include <Eigen/Core>

namespace planar_sections {

struct Plane {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d x_axis = Eigen::Vector3d::UnitX();
  Eigen::Vector3d y_axis = Eigen::Vector3d::UnitY();

  /// In-plane axes chosen deterministically: for a horizontal plane x = world X; otherwise
  /// x = normalize(Z × normal), so that y points "up" on every vertical plane.
  /// Throws Error(InvalidPlane) for a zero or non-finite normal or origin.
  static Plane from_normal(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal);

  /// x_axis is projected into the plane and normalised. Throws Error(InvalidPlane) when it is
  /// (nearly) parallel to the normal.
  static Plane from_axes(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal,
                         const Eigen::Vector3d& x_axis);

  /// From a 4×4 frame matrix whose columns are x, y, normal and origin (a Blender matrix_world
  /// of a section object). Scale and shear are removed (the axes are re-orthonormalised).
  static Plane from_matrix(const Eigen::Matrix4d& matrix);

  /// Columns x_axis, y_axis, normal, origin.
  Eigen::Matrix4d matrix() const;

  double signed_distance(const Eigen::Vector3d& p) const { return normal.dot(p - origin); }
  Eigen::Vector2d to_plane(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = p - origin;
    return {q.dot(x_axis), q.dot(y_axis)};
  }
  Eigen::Vector3d to_world(const Eigen::Vector2d& p) const {
    return origin + p.x() * x_axis + p.y() * y_axis;
  }
};

}  // namespace planar_sections
