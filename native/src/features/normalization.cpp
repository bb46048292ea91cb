// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/features/normalization.hpp"

#include <cmath>

#include "planar_sections/errors.hpp"

namespace planar_sections {

Plane UnitCubeNormalization::to_model(const SpacePlane& plane) const {
  const SpacePlane p = canonical(plane);
  return Plane::from_normal(center + (p.d / scale) * p.normal, p.normal);
}

SpacePlane UnitCubeNormalization::to_normalized(const Plane& plane) const {
  const Eigen::Vector3d n = plane.normal.normalized();
  return canonical({n, n.dot(to_normalized(plane.origin))});
}

UnitCubeNormalization normalize_to_unit_cube(const Mesh& mesh) {
  validate_mesh(mesh);
  const Bounds b = mesh_bounds(mesh);
  const double extent = b.extent().maxCoeff();
  if (!(extent > 0.0) || !std::isfinite(extent)) {
    throw Error(ErrorCode::InvalidArgument,
                "the model has no extent (all vertices at one point): it cannot be normalised "
                "to the unit cube");
  }
  UnitCubeNormalization n;
  n.center = b.center();
  n.scale = 1.0 / extent;
  n.mesh.triangles = mesh.triangles;
  n.mesh.vertices = (mesh.vertices.rowwise() - n.center.transpose()) * n.scale;
  return n;
}

}  // namespace planar_sections
