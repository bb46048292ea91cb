// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: triangle–plane intersection segments chained into polylines by face adjacency
// (thesis Section 3.1.2).
#pragma once

#include <cstdint>
#include <vector>

#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/planes/plane.hpp"
#include "planar_sections/sections/polygon.hpp"

namespace planar_sections::detail {

/// Undirected edge ids per triangle (edge k joins corners k and k+1). Triangles with a repeated
/// vertex index have no edges (-1) and are skipped by slicing.
struct EdgeTopology {
  std::vector<std::int32_t> face_edges;  // 3 per triangle
  std::vector<std::int32_t> edge_v0, edge_v1;  // edge_v0 < edge_v1
};
EdgeTopology build_edge_topology(const Mesh& mesh);

/// A chain of intersection points in the plane's 2D frame.
struct Chain {
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
};

/// Signed distance used everywhere for a plane: s(v) = n·v − c with c = n·origin, evaluated with
/// the same arithmetic for every vertex, so shared vertices classify the same way in every face.
/// A vertex with s >= 0 counts as above: vertices and edges on the plane create no gaps and no
/// duplicate segments (symbolic perturbation).
struct PlaneFunction {
  Eigen::Vector3d n;
  double c;
  explicit PlaneFunction(const Plane& p) : n(p.normal), c(p.normal.dot(p.origin)) {}
  double operator()(const Eigen::Vector3d& v) const { return n.dot(v) - c; }
};

/// True when the triangle has vertices strictly below and at-or-above the plane.
bool triangle_crosses(const Mesh& mesh, std::int32_t face, const PlaneFunction& s);

/// Chains the segments of the given (crossing) faces by their shared edges. Closed manifold
/// surfaces give closed chains; boundaries and non-manifold edges may leave open ones.
std::vector<Chain> chain_intersections(const Mesh& mesh, const EdgeTopology& topo,
                                       const Plane& plane,
                                       const std::vector<std::int32_t>& faces);

}  // namespace planar_sections::detail
