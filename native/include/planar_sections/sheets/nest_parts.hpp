// SPDX-License-Identifier: GPL-3.0-or-later
// True-shape nesting of flat parts onto sheets (thesis 5.5, 7.3: "parts nested onto as few
// sheets as possible"), by libnest2d (Debian's libnest2d-dev: no-fit-polygon placer, first-fit
// selection, Clipper geometry, NLopt optimiser; included only in nest_parts.cpp).
//
// A part is its rings (outer contours and holes, any orientation, read even-odd) in its own
// frame. Its outline for nesting is the convex hull of its outer contours (libnest2d's Clipper
// backend computes no-fit polygons of convex shapes only: concave ones would overlap), grown by
// half the spacing plus the simplification tolerance, so that the simplified outline still
// contains the grown one. Holes and concavities are not filled with other parts.
// Placed outlines never overlap and never leave the usable sheet (sheet minus margins, given
// here as width × height, origin at its lower-left corner), so the parts are at least `spacing`
// apart and inside the sheet. Deterministic for identical input.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "planar_sections/sections/polygon.hpp"

namespace planar_sections {

struct NestOptions {
  double width = 590.0, height = 390.0;  // usable sheet, same units as the parts (> 0)
  double spacing = 3.0;                  // between parts (>= 0)
  int rotations = 4;                     // angles tried: k × 360° / rotations (>= 1)
  double tolerance = -1.0;               // outline simplification; < 0: 1e-4 × the sheet size
  double accuracy = 0.65;                // libnest2d's optimiser accuracy, (0, 1]
};

/// Where a part goes: sheet point = R(angle) · part point + translation.
struct PartPlacement {
  int sheet = -1;
  double angle = 0.0;  // radians, counter-clockwise
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
};

struct NestResult {
  int num_sheets = 0;
  std::vector<PartPlacement> placements;  // one per part, in input order
};

/// Throws Error(InvalidArgument) for bad options, a part without an outline, or a part that
/// fits the sheet at none of the allowed angles.
NestResult nest_parts(const std::vector<std::vector<Polygon2>>& parts,
                      const NestOptions& options = {});

}  // namespace planar_sections
