// SPDX-License-Identifier: GPL-3.0-or-later
// The regular abstraction styles of thesis Chapter 6 (6.2.1): stacked parallel slices, XYZ slices
// and radial slices about an axis.
#pragma once

#include <optional>
#include <vector>

#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/planes/plane.hpp"

namespace planar_sections {

enum class Style { Stacked, XYZ, Radial };

struct RegularPlanesOptions {
  Style style = Style::Stacked;
  /// Planes per axis (stacked, XYZ) or in total (radial). Exactly one of count and spacing is > 0.
  int count = 0;
  /// Distance between parallel planes (stacked, XYZ, model units) or angle between radial planes
  /// in degrees.
  double spacing = 0.0;
  /// 0 = X, 1 = Y, 2 = Z: the normal of stacked planes, the rotation axis of radial planes.
  int axis = 2;
  /// Point the radial axis passes through and around which spaced planes are centred;
  /// default: the centre of the bounds.
  std::optional<Eigen::Vector3d> center;
};

/// Stacked/XYZ with count: offsets min + (i + 0.5)·extent/count along each axis (all strictly
/// inside). With spacing: floor(extent/spacing) planes (at least 1), spacing apart, centred.
/// Radial: count planes containing the axis line, normals at angles i·180°/count; with spacing
/// (degrees), count = max(1, round(180/spacing)).
/// Throws Error(InvalidArgument) for bad counts, spacings, axes or empty bounds.
std::vector<Plane> regular_planes(const RegularPlanesOptions& options, const Bounds& bounds);

}  // namespace planar_sections
