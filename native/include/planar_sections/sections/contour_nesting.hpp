// SPDX-License-Identifier: GPL-3.0-or-later
// Outer and hole contours by nesting depth, to any depth (thesis Section 3.1.3).
#pragma once

#include <vector>

#include "planar_sections/sections/section.hpp"

namespace planar_sections {

/// Depth of a ring = number of other rings containing it; even depth = outer, odd = hole.
/// The parent is the smallest containing ring. Outer rings are made counter-clockwise and holes
/// clockwise. The output order is the input order.
std::vector<Contour> classify_contours(std::vector<Polygon2> rings,
                                       const std::vector<bool>& was_open);

}  // namespace planar_sections
