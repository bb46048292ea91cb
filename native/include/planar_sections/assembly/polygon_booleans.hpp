// SPDX-License-Identifier: GPL-3.0-or-later
// Boolean operations and offsets of filled 2D regions, done by Angus Johnson's Clipper library
// (Debian's libpolyclipping; it stays inside polygon_booleans.cpp). A region is a list of
// closed rings read with the even-odd rule (outer contours, holes, islands, as
// Section::contours); results come back as rings with outer contours counter-clockwise and holes
// clockwise, outers before their holes, in a deterministic order.
//
// Clipper works on integers: coordinates are scaled by a power of two chosen from the inputs'
// extent so that the largest coordinate is about 2^30, i.e. a resolution of ~1e-9 of the extent.
#pragma once

#include <vector>

#include "planar_sections/sections/polygon.hpp"

namespace planar_sections {

using Rings = std::vector<Polygon2>;

/// The region minus the union of the cutters (cutters read with the non-zero rule, so
/// overlapping cutters simply add up).
Rings region_difference(const Rings& region, const Rings& cutters);

/// The region's union with the cutters (non-zero for the cutters, even-odd for the region).
Rings region_union(const Rings& region, const Rings& others);

/// The region intersected with the others.
Rings region_intersection(const Rings& region, const Rings& others);

enum class OffsetJoin { Round, Miter, Square };

/// The region grown by `delta` (outer contours move outward, holes and notches inward by
/// `delta`); a negative delta shrinks it. Round joins follow a circle of radius |delta| within
/// `arc_tolerance` (0: |delta| / 1000), miter joins are limited to 2 |delta|.
/// Throws Error(InvalidArgument) for a non-finite delta or negative tolerance.
Rings offset_region(const Rings& region, double delta, OffsetJoin join = OffsetJoin::Round,
                    double arc_tolerance = 0.0);

/// Signed area of a region (sum over its rings, holes negative when oriented clockwise).
double region_area(const Rings& rings);

}  // namespace planar_sections
