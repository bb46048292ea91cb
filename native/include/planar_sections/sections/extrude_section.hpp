// SPDX-License-Identifier: GPL-3.0-or-later
// Extrusion of a triangulated section to the material thickness (thesis Section 3.1.5): the fill
// duplicated at ±t/2 (the bottom flipped) and side walls along its boundary edges.
#pragma once

#include "planar_sections/sections/section.hpp"

namespace planar_sections {

/// Closed, manifold, outward-oriented solid in the plane's local frame.
/// Throws Error(InvalidArgument) for a non-positive or non-finite thickness.
Solid extrude_section(const Fill& fill, double thickness);

}  // namespace planar_sections
