// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: an AABB tree of a mesh's triangles (CGAL's AABB_tree), to find the triangles a plane
// may cross without a pass over the whole mesh.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/planes/plane.hpp"

namespace planar_sections::detail {

class TriangleTree {
 public:
  explicit TriangleTree(const Mesh& mesh);
  ~TriangleTree();
  /// The triangles the plane crosses (triangle_crosses()), sorted.
  std::vector<std::int32_t> candidates(const Plane& plane) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planar_sections::detail
