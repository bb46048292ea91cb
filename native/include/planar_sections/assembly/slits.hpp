// SPDX-License-Identifier: GPL-3.0-or-later
// Interlocking slits (thesis Section 3.1.6, Figure 3.3; 5.5.2; 7.3). For every shared segment of
// two intersecting sections, each part gets a rectangular slit of half the segment's length,
// cut from opposite ends, so that the two parts slide into each other along the line.
//
// Width. The thesis cuts slits as wide as the thickness (orthogonal parts). A part A meeting a
// part B of thickness t_B at a dihedral angle θ needs, so that B's slab passes through A's whole
// thickness t_A when both are cut square to their faces (a laser cuts along the normal),
//     w_A = t_B / sin θ + t_A / tan θ + clearance,
// which is t_B + clearance at θ = 90°. Such joints are loose: the parts can pivot about the slit
// axis (thesis 5.1.2), and the result says so.
//
// Which end. Each slit starts on its own part's boundary (the mouth) and ends at the segment's
// midpoint. Normally the shared segment ends on A's boundary at one end and on B's at the other
// (staggered) or both parts' outlines end at both ends (equal chords, Figure 3.3); when one part's
// outline runs on past an end, its slit has to be extended to reach its boundary. All segments
// of one pair share one sliding direction (the parts slide together along the line, so a U
// crossing a bar twice has both its slits open to the same side). Of the two ways to assign the
// halves, the one needing less extension in total is chosen (ties: the lower section index gets
// the half at the start of the line); any extension is reported.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planar_sections/assembly/section_intersection.hpp"
#include "planar_sections/sections/section.hpp"

namespace planar_sections {

struct SlitOptions {
  double clearance = 0.0;            // added to every slit's width (model units), >= 0
  double orthogonal_tolerance = 0.5; // degrees from 90° still treated as orthogonal (no warning)
  double min_angle = 15.0;           // degrees; shallower pairs get no slit, only a warning
  bool build_solids = true;          // triangulate and extrude the slotted parts
  IntersectionOptions intersection;
};

/// One slit cut into one part.
struct Slit {
  int joint = -1;          // index into SlitResult::joints (the number shared by both parts)
  int section = -1;        // the part it is cut into
  int partner = -1;        // the part that slides into it
  Eigen::Vector2d mouth;   // on the part's boundary, in the part's plane frame
  Eigen::Vector2d end;     // closed end, inside the part
  double width = 0.0;
  double depth = 0.0;      // |end - mouth|
  double extension = 0.0;  // how far the slit runs beyond the shared segment to reach the boundary
  Polygon2 rectangle;      // the cutter, CCW, in the part's frame, running past the mouth
};

/// One shared segment of two parts, with a slit in each.
struct Joint {
  int a = -1, b = -1;             // section indices, a < b
  Eigen::Vector3d p0, p1;         // shared segment, world coordinates
  Eigen::Vector3d direction;      // unit, along the intersection line (the sliding direction)
  double angle = 0.0;             // dihedral angle, radians
  bool loose = false;             // not orthogonal: wider slits, the joint can pivot (5.1.2)
  int slit_a = -1, slit_b = -1;   // indices into SlitResult::slits
};

struct SlitResult {
  std::vector<Joint> joints;
  std::vector<Slit> slits;
  std::vector<Section> parts;        // the slotted sections, same order as the input
  std::vector<std::string> warnings; // loose joints, pairs too shallow to slot, extended slits
};

/// Slits for all intersecting pairs and the slotted parts (the part's outline minus its slit
/// rectangles, by polygon booleans; then nesting, triangulation and extrusion as build_section).
/// `thickness[i]` is section i's material thickness. Throws Error(InvalidArgument) for a
/// thickness list of the wrong size, a non-positive thickness, or a negative clearance.
SlitResult cut_slits(const std::vector<Section>& sections, const std::vector<double>& thickness,
                     const SlitOptions& options = {});

}  // namespace planar_sections
