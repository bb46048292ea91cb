// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/mesh/mesh.hpp"

#include <cmath>
#include <string>

#include "planar_sections/errors.hpp"

namespace planar_sections {

void validate_mesh(const Mesh& mesh) {
  const Eigen::Index n = mesh.vertices.rows();
  if (n == 0 || mesh.triangles.rows() == 0) {
    throw Error(ErrorCode::EmptyMesh, "the mesh is empty (" + std::to_string(n) + " vertices, " +
                                          std::to_string(mesh.triangles.rows()) + " triangles)");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!mesh.vertices.row(i).allFinite()) {
      throw Error(ErrorCode::NonFinite,
                  "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
  }
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto v = mesh.triangles(t, k);
      if (v < 0 || v >= n) {
        throw Error(ErrorCode::IndexOutOfRange,
                    "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
                        " but the mesh has " + std::to_string(n) + " vertices");
      }
    }
  }
}

Mesh make_mesh(Vertices vertices, Triangles triangles) {
  Mesh mesh{std::move(vertices), std::move(triangles)};
  validate_mesh(mesh);
  return mesh;
}

Bounds mesh_bounds(const Mesh& mesh) {
  Bounds b;
  if (mesh.vertices.rows() == 0) return b;
  b.min = Eigen::Vector3d::Constant(INFINITY);
  b.max = Eigen::Vector3d::Constant(-INFINITY);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = mesh.vertices.row(mesh.triangles(t, k)).transpose();
      b.min = b.min.cwiseMin(p);
      b.max = b.max.cwiseMax(p);
    }
  }
  if (mesh.triangles.rows() == 0) {
    b.min = mesh.vertices.colwise().minCoeff().transpose();
    b.max = mesh.vertices.colwise().maxCoeff().transpose();
  }
  return b;
}

}  // namespace planar_sections
