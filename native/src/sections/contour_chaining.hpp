// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: turning chains into closed rings — the endpoint-distance fallback of Section 3.1.2
// and the closing of open chains by smooth interpolation (3.2.4, last paragraph).
#pragma once

#include <vector>

#include "plane_mesh_intersection.hpp"

namespace planar_sections::detail {

/// Joins open chains whose ends are within `tolerance` (absolute). Closes a chain whose own ends
/// meet within it.
void link_open_chains(std::vector<Chain>& chains, double tolerance);

/// Closed rings from chains. Open chains are joined end to nearest end into loops with cubic
/// Hermite segments (tangents continuing the chains) when `close_open` is set, flagged in
/// `was_open`; otherwise they are dropped.
void rings_from_chains(std::vector<Chain>&& chains, bool close_open, std::vector<Polygon2>& rings,
                       std::vector<bool>& was_open);

}  // namespace planar_sections::detail
