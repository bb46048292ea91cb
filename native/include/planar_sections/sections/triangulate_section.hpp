// SPDX-License-Identifier: GPL-3.0-or-later
// Triangulation of a section's filled area with its holes (thesis Section 3.1.4), by CGAL's
// constrained Delaunay triangulation; the inside is the faces of odd nesting level, so islands
// inside holes are filled again.
#pragma once

#include <vector>

#include "planar_sections/sections/section.hpp"

namespace planar_sections {

Fill triangulate_section(const std::vector<Contour>& contours);

}  // namespace planar_sections
