// SPDX-License-Identifier: GPL-3.0-or-later
// Normalisation to the centred unit cube (thesis Section 4.5): the bounding-box centre goes to
// the origin and the largest extent becomes 1, so Eq. 4.1's mixed angular + linear distance and
// every default (bin size 0.02, radius 0.1) mean the same for any scale or position.
#pragma once

#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/plane_space/plane_coordinates.hpp"
#include "planar_sections/planes/plane.hpp"

namespace planar_sections {

struct UnitCubeNormalization {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // model bounding-box centre
  double scale = 1.0;                                 // 1 / largest extent
  Mesh mesh;                                          // (v − center) · scale

  Eigen::Vector3d to_normalized(const Eigen::Vector3d& p) const { return (p - center) * scale; }
  Eigen::Vector3d to_model(const Eigen::Vector3d& p) const { return p / scale + center; }
  /// The normalised plane n·x' = d in model coordinates: origin = centre + (d / scale) n.
  Plane to_model(const SpacePlane& plane) const;
  /// A model-space plane as n·x' = d in normalised coordinates.
  SpacePlane to_normalized(const Plane& plane) const;
};

/// Validates the mesh (validate_mesh). Throws Error(InvalidArgument) for a mesh whose bounding
/// box has zero extent (a single point).
UnitCubeNormalization normalize_to_unit_cube(const Mesh& mesh);

}  // namespace planar_sections
