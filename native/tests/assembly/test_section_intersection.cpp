// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/assembly/section_intersection.hpp"

#include <gtest/gtest.h>

#include "planar_sections/errors.hpp"
#include "section_shapes.hpp"

namespace planar_sections {
namespace {

using Eigen::Vector3d;
using test::disc;
using test::plane_of;

TEST(SectionIntersection, PlaneLineOfOrthogonalPlanesLiesInBoth) {
  const Plane a = plane_of({0, 0, 0.3}, Vector3d::UnitZ(), Vector3d::UnitX());
  const Plane b = plane_of({0.7, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY());
  const auto line = plane_intersection(a, b);
  ASSERT_TRUE(line);
  EXPECT_NEAR(std::abs(line->direction.dot(Vector3d::UnitY())), 1.0, 1e-12);
  for (double t : {-2.0, 0.0, 5.0}) {
    EXPECT_NEAR(a.signed_distance(line->at(t)), 0.0, 1e-12);
    EXPECT_NEAR(b.signed_distance(line->at(t)), 0.0, 1e-12);
  }
  EXPECT_NEAR(dihedral_angle(a, b), M_PI / 2, 1e-12);
}

TEST(SectionIntersection, ParallelPlanesHaveNoLine) {
  const Plane a = Plane::from_normal({0, 0, 0}, Vector3d::UnitZ());
  const Plane b = Plane::from_normal({0, 0, 1}, -Vector3d::UnitZ());
  EXPECT_FALSE(plane_intersection(a, b));
  EXPECT_NEAR(dihedral_angle(a, b), 0.0, 1e-12);
}

TEST(SectionIntersection, OrthogonalDiscsShareTheirCommonChord) {
  // Disc A (r = 1) in z = 0; disc B (r = 1) in x = 0.5: the line x = 0.5, z = 0 crosses A in a
  // chord of half-length sqrt(1 - 0.25) and B in its diameter (length 2): shared = A's chord.
  std::vector<Section> s = {
      disc(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), 1.0),
      disc(plane_of({0.5, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY()), 1.0)};
  const auto x = section_intersections(s);
  ASSERT_EQ(x.size(), 1u);
  EXPECT_EQ(x[0].a, 0);
  EXPECT_EQ(x[0].b, 1);
  ASSERT_EQ(x[0].segments.size(), 1u);
  const double half = std::sqrt(0.75);
  const auto& seg = x[0].segments[0];
  EXPECT_NEAR(seg.range.length(), 2 * half, 5e-4);  // 256-gon chord
  EXPECT_NEAR(std::abs(seg.p0.y()), half, 5e-4);
  EXPECT_NEAR(seg.p0.x(), 0.5, 1e-12);
  EXPECT_NEAR(seg.p0.z(), 0.0, 1e-12);
  EXPECT_NEAR(seg.in_b.length(), 2.0, 1e-3);       // B's own chord is its diameter
  EXPECT_NEAR(seg.in_a.length(), 2 * half, 5e-4);
}

TEST(SectionIntersection, DiscsThatDoNotReachEachOtherDoNotIntersect) {
  std::vector<Section> s = {
      disc(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), 1.0),
      disc(plane_of({3, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY()), 1.0)};
  EXPECT_TRUE(section_intersections(s).empty());
  // Same planes, B lifted above A: the line is inside A but outside B.
  s[1] = disc(plane_of({0.2, 0, 2.5}, Vector3d::UnitX(), Vector3d::UnitY()), 1.0);
  EXPECT_TRUE(section_intersections(s).empty());
}

TEST(SectionIntersection, AUShapedPartCrossesABarTwice) {
  // U in z = 0: two arms x in [0,1] and [2,3], joined below y < 1; bar in y = 2, x in [-1, 4],
  // z in [-1, 1]. The line y = 2, z = 0 meets the U's arms twice.
  Polygon2 u(8, 2);
  u << 0, 0, 3, 0, 3, 3, 2, 3, 2, 1, 1, 1, 1, 3, 0, 3;
  std::vector<Section> s = {
      test::section_of(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), {u}),
      test::section_of(plane_of({0, 2, 0}, Vector3d::UnitY(), Vector3d::UnitX()),
                       {test::rect_ring(-1, -1, 4, 1)})};
  const auto x = section_intersections(s);
  ASSERT_EQ(x.size(), 1u);
  ASSERT_EQ(x[0].segments.size(), 2u);
  std::vector<double> xs;
  for (const auto& seg : x[0].segments) {
    EXPECT_NEAR(seg.range.length(), 1.0, 1e-12);
    xs.push_back(std::min(seg.p0.x(), seg.p1.x()));
  }
  std::sort(xs.begin(), xs.end());
  EXPECT_NEAR(xs[0], 0.0, 1e-12);
  EXPECT_NEAR(xs[1], 2.0, 1e-12);
}

TEST(SectionIntersection, HolesInterruptTheSharedSegment) {
  // Annulus (r 1 and 0.5) in z = 0 against a big square in x = 0: two pieces of length 0.5.
  std::vector<Section> s = {
      test::section_of(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()),
                       {test::rect_ring(-1, -1, 1, 1), test::rect_ring(-0.5, -0.5, 0.5, 0.5)}),
      test::section_of(plane_of({0, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY()),
                       {test::rect_ring(-2, -2, 2, 2)})};
  const auto x = section_intersections(s);
  ASSERT_EQ(x.size(), 1u);
  ASSERT_EQ(x[0].segments.size(), 2u);
  EXPECT_NEAR(x[0].segments[0].range.length(), 0.5, 1e-12);
  EXPECT_NEAR(x[0].segments[1].range.length(), 0.5, 1e-12);
}

TEST(SectionIntersection, LineThroughAVertexGivesOneInterval) {
  // A diamond whose corners lie exactly on the line.
  Polygon2 d(4, 2);
  d << 1, 0, 0, 1, -1, 0, 0, -1;
  Section a = test::section_of(Plane{}, {d});
  Line3 line;
  line.point = Vector3d::Zero();
  line.direction = Vector3d::UnitX();
  const auto iv = line_section_intervals(a, line);
  ASSERT_EQ(iv.size(), 1u);
  EXPECT_NEAR(iv[0].start, -1.0, 1e-12);
  EXPECT_NEAR(iv[0].end, 1.0, 1e-12);
}

TEST(SectionIntersection, RejectsNegativeTolerance) {
  IntersectionOptions o;
  o.min_length = -1;
  EXPECT_THROW(section_intersections({}, o), Error);
}

}  // namespace
}  // namespace planar_sections
