// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/sections/contour_nesting.hpp"

#include <gtest/gtest.h>

#include "planar_sections/sections/triangulate_section.hpp"

namespace planar_sections {
namespace {

Polygon2 square(double h, bool ccw) {
  Polygon2 p(4, 2);
  p << -h, -h, h, -h, h, h, -h, h;
  return ccw ? p : reversed(p);
}

TEST(ContourNesting, FourNestedSquaresAlternateOuterAndHole) {
  // Given in a scrambled order and orientation.
  std::vector<Polygon2> rings = {square(2, false), square(4, false), square(1, true), square(3, true)};
  const auto c = classify_contours(rings, {false, true, false, false});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[1].depth, 0);
  EXPECT_EQ(c[3].depth, 1);
  EXPECT_EQ(c[0].depth, 2);
  EXPECT_EQ(c[2].depth, 3);
  EXPECT_FALSE(c[1].is_hole);
  EXPECT_TRUE(c[3].is_hole);
  EXPECT_FALSE(c[0].is_hole);
  EXPECT_TRUE(c[2].is_hole);
  EXPECT_EQ(c[1].parent, -1);
  EXPECT_EQ(c[3].parent, 1);
  EXPECT_EQ(c[0].parent, 3);
  EXPECT_EQ(c[2].parent, 0);
  for (const auto& k : c) {
    EXPECT_EQ(signed_area(k.points) > 0, !k.is_hole) << "outer CCW, holes CW";
    EXPECT_DOUBLE_EQ(k.area, signed_area(k.points));
  }
  EXPECT_TRUE(c[0].was_open == false && c[1].was_open);

  // The triangulation fills depth 0–1 and 2–3 bands: 64 − 36 + 16 − 4.
  const Fill fill = triangulate_section(c);
  double area = 0.0;
  for (Eigen::Index t = 0; t < fill.triangles.rows(); ++t) {
    Polygon2 tri(3, 2);
    for (int k = 0; k < 3; ++k) tri.row(k) = fill.vertices.row(fill.triangles(t, k));
    const double a = signed_area(tri);
    EXPECT_GT(a, 0.0);
    area += a;
  }
  EXPECT_NEAR(area, 64 - 36 + 16 - 4, 1e-9);
}

TEST(ContourNesting, SideBySideContoursAreBothOuter) {
  Polygon2 a = square(1, true), b = square(1, false);
  b.col(0).array() += 5.0;
  const auto c = classify_contours({a, b}, {});
  EXPECT_FALSE(c[0].is_hole);
  EXPECT_FALSE(c[1].is_hole);
  EXPECT_EQ(c[1].parent, -1);
  EXPECT_GT(c[1].area, 0.0);
}

TEST(ContourNesting, BuildSectionDropsDegenerateRings) {
  Polygon2 line(3, 2);
  line << 0, 0, 1, 1, 2, 2;  // no area
  Polygon2 dup(5, 2);
  dup << 0, 0, 1, 0, 1, 0, 1, 1, 0, 0;  // repeated points, closing point repeated
  SectionOptions o;
  const Section s = build_section(Plane{}, {line, dup}, {}, o);
  ASSERT_EQ(s.contours.size(), 1u);
  EXPECT_EQ(s.contours[0].points.rows(), 3);
  EXPECT_NEAR(s.area, 0.5, 1e-15);
}

}  // namespace
}  // namespace planar_sections
