// SPDX-License-Identifier: GPL-3.0-or-later
// A planar section (thesis Section 3.1.2): a plane and the closed contours lying in it, with the
// filled area triangulated (3.1.4) and extruded to the material thickness (3.1.5).
// A section does not have to come from a mesh: build_section() makes one from any closed rings
// (drawn, imported or sliced).
#pragma once

#include <vector>

#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/planes/plane.hpp"
#include "planar_sections/sections/polygon.hpp"

namespace planar_sections {

struct Contour {
  Polygon2 points;     // in the plane's (x_axis, y_axis) frame; outer CCW, holes CW
  bool is_hole = false;
  int depth = 0;       // 0 outer, 1 hole, 2 island inside a hole, ...
  int parent = -1;     // index of the innermost enclosing contour, -1 for none
  bool was_open = false;  // the mesh was open here: the core closed the chain (3.2.4)
  double area = 0.0;   // signed: > 0 outer, < 0 hole
};

/// Triangulated filled area, 2D, in the plane's frame; triangles counter-clockwise.
struct Fill {
  Polygon2 vertices;
  Triangles triangles;
};

/// Closed, manifold, outward-oriented solid in the plane's LOCAL frame (x, y in the plane,
/// z along the normal), z = ±thickness/2.
struct Solid {
  Vertices vertices;
  Triangles triangles;
};

struct Section {
  Plane plane;
  std::vector<Contour> contours;
  double area = 0.0;  // outer minus holes
  int num_outer = 0;
  int num_holes = 0;
  bool has_closed_chains = false;
  Fill fill;
  Solid solid;
  bool empty() const { return contours.empty(); }
};

struct SectionOptions {
  double thickness = 0.003;  // > 0, model units
  bool build_solid = true;   // triangulate and extrude; false: contours only
};

/// Classifies the rings by nesting, orients them, triangulates and extrudes.
/// `was_open[i]` flags rings the caller had to close (may be empty: none).
/// Rings with fewer than 3 distinct points or no area are dropped.
/// Throws Error(InvalidArgument) for a non-positive or non-finite thickness.
Section build_section(const Plane& plane, std::vector<Polygon2> rings,
                      const std::vector<bool>& was_open, const SectionOptions& options);

}  // namespace planar_sections
