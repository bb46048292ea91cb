// SPDX-License-Identifier: GPL-3.0-or-later
// Where two planar sections meet (thesis Sections 3.1.6 and 5.5.2): the line where their planes
// intersect, clipped to the parts of it that lie inside BOTH filled outlines. Every overlap
// interval counts (a U-shaped part may cross another twice). Reused by the slits, the assembly
// graph and the physics joints.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "planar_sections/planes/plane.hpp"
#include "planar_sections/sections/section.hpp"

namespace planar_sections {

/// A line `point + t * direction`, direction of unit length.
struct Line3 {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d at(double t) const { return point + t * direction; }
};

/// A parameter interval [start, end] along a line, start < end.
struct Interval {
  double start = 0.0;
  double end = 0.0;
  double length() const { return end - start; }
};

/// Angle between two planes in [0, pi/2] (0: parallel, pi/2: orthogonal).
double dihedral_angle(const Plane& a, const Plane& b);

/// The line where two planes meet, direction normalize(a.normal × b.normal), point the one
/// closest to the midpoint of the two origins. None when the planes are parallel within
/// `parallel_tolerance` radians.
std::optional<Line3> plane_intersection(const Plane& a, const Plane& b,
                                        double parallel_tolerance = 1e-6);

/// Parameter intervals along `line` (which must lie in the section's plane; it is projected
/// into it) where the line is inside the section's filled outline: even-odd over all contours,
/// which is the nesting of 3.1.3 (outer contours, holes, islands). Sorted and disjoint.
/// Vertices exactly on the line count as on its left (symbolic perturbation), so a line through
/// a vertex neither gains nor loses an interval.
std::vector<Interval> line_section_intervals(const Section& section, const Line3& line);

/// Interval-wise intersection of two sorted, disjoint interval lists; pieces not longer than
/// `min_length` are dropped.
std::vector<Interval> intersect_intervals(const std::vector<Interval>& a,
                                          const std::vector<Interval>& b, double min_length);

/// One piece of the intersection line inside both outlines.
struct SharedSegment {
  Interval range;          // along SectionIntersection::line
  Interval in_a, in_b;     // the interval of each section's own outline that contains it
  Eigen::Vector3d p0, p1;  // world end points, line.at(range.start), line.at(range.end)
};

/// Two sections whose filled outlines share at least one segment of their planes' line.
struct SectionIntersection {
  int a = -1, b = -1;  // section indices, a < b
  Line3 line;
  double angle = 0.0;  // dihedral angle, radians
  std::vector<SharedSegment> segments;  // sorted along the line, at least one
};

struct IntersectionOptions {
  double parallel_tolerance = 1e-6;  // radians; planes closer to parallel never intersect
  double min_length = 1e-9;          // model units; shorter shared segments are ignored
};

/// Every pair (a < b) of intersecting sections, in lexicographic order of (a, b). Empty
/// sections take part in no pair. Throws Error(InvalidArgument) for negative tolerances.
std::vector<SectionIntersection> section_intersections(const std::vector<Section>& sections,
                                                       const IntersectionOptions& options = {});

}  // namespace planar_sections
