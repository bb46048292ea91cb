// SPDX-License-Identifier: GPL-3.0-or-later
// Geometric stability of an assembly standing on the ground (thesis Sections 3.1.6 and 5.5.1):
// the sculpture stands if the centre of mass, projected along gravity, lies inside the convex
// hull of the points where it touches the ground.
//
// Ground plane. Horizontal (normal `up`) at `ground_height` along `up`; NaN: the lowest point of
// the assembly, so that it rests on the ground. Sections are clamped not to pass through it: a
// section reaching below the ground is cut at the ground line (its part below the ground does
// not exist: it is the floor) and stands on that line; a section parallel to the ground and
// below it lies on it.
//
// Mass. Uniform density: each section weighs its (clamped) area × its thickness; its centre is
// the area centroid of its outline minus holes. Contacts: the outline vertices within
// `contact_tolerance` of the ground. The convex hull of the contacts (CGAL's convex_hull_2, in
// the ground's 2D frame) is the support polygon; `margin` is the signed distance of the
// projected centre of mass to the hull's boundary (positive inside). Stable iff margin >
// `min_margin` and the hull has an area (a line or a point of contact tips over).
//
// The physics code (physics/equilibrium.hpp) checks the same condition per connected group as a
// precondition of its solve; this check is the fabrication-time verdict with the geometry to
// draw (ground, hull, centre of mass) and the clamping.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planar_sections/sections/section.hpp"

namespace planar_sections {

struct StabilityOptions {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // against gravity (need not be unit)
  double ground_height = std::numeric_limits<double>::quiet_NaN();  // NaN: lowest point
  double contact_tolerance = -1.0;  // model units; < 0: 1e-6 × the assembly's extent
  double min_margin = 0.0;          // the centre of mass must be this far inside the hull
};

struct StabilityReport {
  bool stable = false;
  std::string verdict;              // one line: why it stands or falls
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // unit
  double ground_height = 0.0;       // along up
  Eigen::Vector3d ground_x = Eigen::Vector3d::UnitX(), ground_y = Eigen::Vector3d::UnitY();
  std::vector<double> mass;         // per section: clamped area × thickness
  std::vector<double> clamped;      // per section: area cut away below the ground
  std::vector<int> below_ground;    // sections that reached below the ground (clamped)
  double total_mass = 0.0;
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d center_on_ground = Eigen::Vector3d::Zero(); // projected along up
  std::vector<Eigen::Vector3d> contacts;  // world points on the ground
  std::vector<int> contact_section;       // the section of each contact
  std::vector<Eigen::Vector3d> hull;      // support polygon on the ground, CCW seen from above
  double margin = -std::numeric_limits<double>::infinity();
};

/// Throws Error(InvalidArgument) for a thickness list of the wrong size, a non-positive or
/// non-finite thickness, a zero or non-finite `up`, or no section with area above the ground.
StabilityReport check_stability(const std::vector<Section>& sections,
                                const std::vector<double>& thickness,
                                const StabilityOptions& options = {});

}  // namespace planar_sections
