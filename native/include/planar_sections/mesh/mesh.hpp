// SPDX-License-Identifier: GPL-3.0-or-later
// A triangle mesh as the core receives it: vertex positions and triangle vertex indices.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace planar_sections {

/// Row-major so that a C-contiguous numpy (n, 3) float64 array has the same memory layout.
using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// Row-major (m, 3) int32 vertex indices, counter-clockwise seen from outside.
using Triangles = Eigen::Matrix<std::int32_t, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct Mesh {
  Vertices vertices;
  Triangles triangles;
};

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
  Eigen::Vector3d extent() const { return max - min; }
  double diagonal() const { return (max - min).norm(); }
};

/// Throws Error(EmptyMesh | NonFinite | IndexOutOfRange) when the mesh cannot be sliced.
/// Degenerate triangles (repeated indices, zero area) are allowed: slicing skips or absorbs them.
void validate_mesh(const Mesh& mesh);

/// Builds a mesh and validates it.
Mesh make_mesh(Vertices vertices, Triangles triangles);

/// Axis-aligned bounds of the vertices that triangles use (all vertices if none are unused).
Bounds mesh_bounds(const Mesh& mesh);

}  // namespace planar_sections
