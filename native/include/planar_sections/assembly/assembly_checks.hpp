// SPDX-License-Identifier: GPL-3.0-or-later
// Assembly checks of a set of sections (thesis Sections 3.1.6 and 5.5.1) on the intersection
// graph: sections are vertices, the lines where they intersect are edges (3.1.6).
//
// Connectedness (5.5.1): sections with no path to the root section ("floating") are flagged.
//
// Feasibility (3.1.6, 5.5.1; Schwartzburg and Pauly): a cycle of the graph in which no two
// slits (intersection lines) are parallel cannot be assembled from rigid material: no subset
// of its sections can slide out. We call such a cycle *locked*. It suffices to look at chordless
// cycles: if a cycle with a chord is locked, the chord splits it into two shorter cycles, and
// at most one of them can contain a slit parallel to the chord (else two of the long cycle's
// slits would be parallel), so the other is locked too; by induction every locked cycle
// contains a locked chordless cycle on a subset of its sections. Hence the structure passes iff
// no chordless cycle is locked, and removing sections that break every locked chordless cycle
// breaks every locked cycle. Removals are suggested greedily: the section on the most locked
// cycles, repeated until none is left.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "planar_sections/assembly/section_intersection.hpp"
#include "planar_sections/sections/section.hpp"

namespace planar_sections {

/// An edge of the intersection graph: sections a < b and the direction of their line.
struct AssemblyEdge {
  int a = -1, b = -1;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

struct AssemblyOptions {
  double parallel_tolerance = 1.0;  // degrees: slits closer to parallel than this are parallel
  int max_cycle_length = 16;        // longer chordless cycles are not searched
  int max_cycles = 5000;            // stop collecting locked cycles after this many
  int root = -1;  // the section connectedness is measured from; -1: the largest component's
                  // lowest index (the thesis uses the oldest section)
};

struct AssemblyReport {
  int num_sections = 0;
  std::vector<AssemblyEdge> edges;
  std::vector<int> component;       // per section, components numbered by lowest member
  int num_components = 0;
  int root = -1;
  std::vector<int> unconnected;     // sections with no path to the root (5.5.1), ascending
  std::vector<std::vector<int>> locked_cycles;  // chordless, no two parallel slits; cycle order
  bool cycles_truncated = false;    // max_cycles was reached
  std::vector<int> suggested_removals;  // removing these breaks every locked cycle
  bool connected() const { return unconnected.empty(); }
  bool feasible() const { return locked_cycles.empty(); }
};

/// Checks on a graph given by its edges (sections without edges are isolated vertices).
/// Throws Error(InvalidArgument) for an edge naming a section out of range, a root out of range
/// or non-positive limits.
AssemblyReport check_assembly(int num_sections, const std::vector<AssemblyEdge>& edges,
                              const AssemblyOptions& options = {});

/// Checks on the intersection graph of the sections (section_intersections()).
AssemblyReport check_assembly(const std::vector<Section>& sections,
                              const AssemblyOptions& options = {},
                              const IntersectionOptions& intersection = {});

}  // namespace planar_sections
