// SPDX-License-Identifier: GPL-3.0-or-later
// Plane refinement (thesis Section 4.5.2 (i)): a bounded local search around a chosen plane that
// maximises its section's area, undoing the discretisation of the plane space.
#pragma once

#include <functional>

#include "planar_sections/plane_space/plane_coordinates.hpp"
#include "planar_sections/sections/slicer.hpp"

namespace planar_sections {

struct RefinementOptions {
  bool enabled = true;
  /// The search stays within this tilt of the chosen normal (about two in-plane axes). Default
  /// 2° (one bin).
  double max_angle_deg = 2.0;
  /// ... and within this offset along the normal. Default 0.02 (one bin).
  double max_offset = 0.02;
  /// Step halvings of the pattern search. Default 4.
  int iterations = 4;
  /// The refined plane is kept only when it enlarges the area by at least this fraction, so a
  /// box's mid-planes are not tilted for a 0.06% gain. Default 0.01.
  double min_gain = 0.01;
};

struct RefinedPlane {
  SpacePlane plane;
  double area = 0.0;          // section area of `plane`
  double initial_area = 0.0;  // section area of the starting plane
  bool moved = false;
  int evaluations = 0;
};

/// Planes the search may visit (besides the bounds); empty: all. The pipeline only accepts
/// planes that cover the chosen plane's features at least as well as its bin did, so refining
/// never trades a feature for area.
using PlaneConstraint = std::function<bool(const SpacePlane&)>;

/// `slicer` holds the normalised mesh. Throws Error(InvalidArgument) for negative bounds.
RefinedPlane refine_plane(const Slicer& slicer, const SpacePlane& start,
                          const RefinementOptions& options = {},
                          const PlaneConstraint& acceptable = {});

/// Filled section area of a plane (contours only, no triangulation).
double section_area(const Slicer& slicer, const SpacePlane& plane);

}  // namespace planar_sections
