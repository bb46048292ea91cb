// SPDX-License-Identifier: GPL-3.0-or-later
// Closed 2D polygons (rings) in a plane's frame: the closing point is not repeated.
#pragma once

#include <Eigen/Core>

namespace planar_sections {

using Polygon2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// Shoelace area, > 0 for counter-clockwise rings.
double signed_area(const Polygon2& ring);

/// Even-odd ray casting (thesis Section 3.1.3). Points on the boundary may go either way.
bool point_in_polygon(const Polygon2& ring, const Eigen::Vector2d& p);

/// Ring with its order reversed.
Polygon2 reversed(const Polygon2& ring);

/// Removes consecutive points closer than `tolerance` (and a closing point equal to the first).
Polygon2 without_repeated_points(const Polygon2& ring, double tolerance);

}  // namespace planar_sections
