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

Polygon2 quad(double x0, double y0, double x1, double y1) {
  Polygon2 p(4, 2);
  p << x0, y0, x1, y0, x1, y1, x0, y1;
  return p;
}

double fill_area(const Fill& f) {
  double a = 0.0;
  for (Eigen::Index t = 0; t < f.triangles.rows(); ++t) {
    Polygon2 tri(3, 2);
    for (int k = 0; k < 3; ++k) tri.row(k) = f.vertices.row(f.triangles(t, k));
    a += signed_area(tri);
  }
  return a;
}

TEST(ExtrudeSection, TouchingAndCrossingContoursStillGiveAManifoldSolid) {
  // Contours meeting at a point (a bow-tie) and contours crossing each other, as
  // self-intersecting models give: every fan around a shared vertex gets its own walls.
  Polygon2 diamond(4, 2);
  diamond << 1.5, 0.5, 2.5, 1.5, 1.5, 2.5, 0.5, 1.5;
  const std::vector<std::vector<Polygon2>> cases = {
      {quad(0, 0, 1, 1), quad(1, 1, 2, 2)},  // bow-tie
      {quad(0, 0, 2, 2), diamond},           // crossing
  };
  for (const auto& rings : cases) {
    SectionOptions o;
    o.thickness = 0.1;
    const Section s = build_section(Plane{}, rings, {}, o);
    EXPECT_TRUE(test::is_closed_manifold(s.solid.vertices, s.solid.triangles));
    EXPECT_NEAR(test::signed_volume(s.solid.vertices, s.solid.triangles), fill_area(s.fill) * 0.1, 1e-12);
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
