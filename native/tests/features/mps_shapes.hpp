// SPDX-License-Identifier: GPL-3.0-or-later
// Shapes and transforms for the feature and plane-space tests (issue 3).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "../shapes.hpp"
#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/mesh/mesh_io.hpp"
#include "planar_sections/plane_space/plane_coordinates.hpp"

namespace planar_sections::test {

/// Closed cylinder along Z, radius r, from z = -h to z = h.
inline Mesh cylinder(double r, double h, int segments) {
  Mesh m;
  m.vertices.resize(2 * segments + 2, 3);
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    m.vertices.row(i) << r * std::cos(a), r * std::sin(a), -h;
    m.vertices.row(segments + i) << r * std::cos(a), r * std::sin(a), h;
  }
  m.vertices.row(2 * segments) << 0, 0, -h;
  m.vertices.row(2 * segments + 1) << 0, 0, h;
  m.triangles.resize(4 * segments, 3);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    m.triangles.row(4 * i + 0) << i, j, segments + j;
    m.triangles.row(4 * i + 1) << i, segments + j, segments + i;
    m.triangles.row(4 * i + 2) << 2 * segments, j, i;
    m.triangles.row(4 * i + 3) << 2 * segments + 1, segments + i, segments + j;
  }
  return m;
}

/// Axis-aligned box with half extents h (a scaled cube).
inline Mesh box(const Eigen::Vector3d& h) {
  Mesh m = cube(1.0);
  for (Eigen::Index i = 0; i < m.vertices.rows(); ++i) {
    m.vertices.row(i) = m.vertices.row(i).cwiseProduct(h.transpose());
  }
  return m;
}

inline Mesh transformed(const Mesh& mesh, const Eigen::Matrix3d& linear,
                        const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  Mesh m = mesh;
  for (Eigen::Index i = 0; i < m.vertices.rows(); ++i) {
    m.vertices.row(i) = (linear * mesh.vertices.row(i).transpose() + offset).transpose();
  }
  // A reflection turns the triangles inside out: keep them outward.
  if (linear.determinant() < 0.0) m.triangles.col(1).swap(m.triangles.col(2));
  return m;
}

/// The mesh and its mirror image in the plane x = max_x + gap/2, joined: reflective symmetry in
/// that plane and (for a generic mesh) no other.
inline Mesh mirrored_pair(const Mesh& mesh, double gap, double* plane_x = nullptr) {
  const double x = mesh.vertices.col(0).maxCoeff() + 0.5 * gap;
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  flip(0, 0) = -1.0;
  if (plane_x) *plane_x = x;
  return join(mesh, transformed(mesh, flip, Eigen::Vector3d(2.0 * x, 0, 0)));
}

/// Gaussian noise of standard deviation sigma on every vertex (fixed seed).
inline Mesh with_noise(const Mesh& mesh, double sigma, unsigned seed = 7) {
  Mesh m = mesh;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  for (Eigen::Index i = 0; i < m.vertices.rows(); ++i) {
    for (int k = 0; k < 3; ++k) m.vertices(i, k) += g(rng);
  }
  return m;
}

inline std::string data_mesh(const std::string& name) {
  return std::string(PS_SOURCE_DIR) + "/data/meshes/" + name + ".off";
}
inline bool have_data_mesh(const std::string& name) {
  return std::filesystem::exists(data_mesh(name));
}

}  // namespace planar_sections::test
