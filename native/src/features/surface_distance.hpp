// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: distances from points to a mesh's surface (CGAL's AABB tree closest point) and
// area-weighted surface samples with a fixed seed, for verifying symmetries (thesis 4.3.4).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "planar_sections/mesh/mesh.hpp"

namespace planar_sections::detail {

class SurfaceDistance {
 public:
  /// Throws Error(EmptyMesh) when the surface has zero area.
  SurfaceDistance(const Mesh& mesh, int num_samples);
  ~SurfaceDistance();

  /// Mean distance from the images of the first `count` samples under `map` to the surface.
  /// Each sample's last closest point is the hint of its next query (exact, faster).
  double mean_distance(const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& map,
                       std::size_t count) const;
  std::size_t num_samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planar_sections::detail
