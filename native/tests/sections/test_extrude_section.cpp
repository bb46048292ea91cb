// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/sections/extrude_section.hpp"

#include <gtest/gtest.h>

#include "../shapes.hpp"
#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

Section annulus(double thickness) {
  const int n = 40;
  Polygon2 outer(n, 2), inner(n, 2);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    outer.row(i) << 2 * std::cos(a), 2 * std::sin(a);
    inner.row(i) << std::cos(a), std::sin(a);
  }
  SectionOptions o;
  o.thickness = thickness;
  return build_section(Plane{}, {inner, outer}, {}, o);
}

TEST(ExtrudeSection, AnnulusBecomesAClosedManifoldSolidOfVolumeAreaTimesThickness) {
  for (double t : {0.003, 0.5}) {
    const Section s = annulus(t);
    EXPECT_EQ(s.num_holes, 1);
    EXPECT_TRUE(test::is_closed_manifold(s.solid.vertices, s.solid.triangles));
    EXPECT_NEAR(test::signed_volume(s.solid.vertices, s.solid.triangles), s.area * t, 1e-12);
    EXPECT_DOUBLE_EQ(s.solid.vertices.col(2).maxCoeff(), t / 2);
    EXPECT_DOUBLE_EQ(s.solid.vertices.col(2).minCoeff(), -t / 2);
    // Top and bottom plus one quad per contour edge.
    EXPECT_EQ(s.solid.triangles.rows(), 2 * s.fill.triangles.rows() + 2 * (40 + 40));
  }
}

TEST(ExtrudeSection, RejectsNonPositiveThickness) {
  const Section s = annulus(0.1);
  EXPECT_THROW(extrude_section(s.fill, 0.0), Error);
  EXPECT_THROW(extrude_section(s.fill, -1.0), Error);
  EXPECT_THROW(extrude_section(s.fill, std::nan("")), Error);
}

}  // namespace
}  // namespace planar_sections
