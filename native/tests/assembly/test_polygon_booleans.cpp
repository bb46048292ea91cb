// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/assembly/polygon_booleans.hpp"

#include <gtest/gtest.h>

#include "planar_sections/errors.hpp"
#include "section_shapes.hpp"

namespace planar_sections {
namespace {

using test::rect_ring;

TEST(PolygonBooleans, DifferenceOfASquareAndANotchKeepsOneOuterRing) {
  const Rings r = region_difference({rect_ring(0, 0, 2, 2)}, {rect_ring(0.9, -1, 1.1, 1)});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_GT(signed_area(r[0]), 0.0);
  EXPECT_NEAR(region_area(r), 4.0 - 0.2, 1e-7);  // 2^-28 grid
}

TEST(PolygonBooleans, DifferenceInsideMakesAClockwiseHole) {
  const Rings r = region_difference({rect_ring(0, 0, 2, 2)}, {rect_ring(0.5, 0.5, 1.5, 1.5)});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_GT(signed_area(r[0]), 0.0);
  EXPECT_LT(signed_area(r[1]), 0.0);
  EXPECT_NEAR(region_area(r), 3.0, 1e-9);
}

TEST(PolygonBooleans, OverlappingCuttersAddUp) {
  const Rings r = region_difference({rect_ring(0, 0, 4, 1)},
                                    {rect_ring(1, -1, 3, 2), rect_ring(2, -1, 3.5, 2)});
  EXPECT_NEAR(region_area(r), 4.0 - 2.5, 1e-9);
}

TEST(PolygonBooleans, OffsetMovesOutlinesOutAndHolesIn) {
  const Rings square_with_hole = {rect_ring(0, 0, 10, 10), rect_ring(4, 4, 6, 6)};
  const double d = 0.25;
  const Rings m = offset_region(square_with_hole, d, OffsetJoin::Miter);
  ASSERT_EQ(m.size(), 2u);
  // Miter joins keep square corners: outer 10.5 x 10.5, hole 1.5 x 1.5.
  EXPECT_NEAR(signed_area(m[0]), 10.5 * 10.5, 1e-6);
  EXPECT_NEAR(signed_area(m[1]), -1.5 * 1.5, 1e-6);
  EXPECT_NEAR(m[0].col(0).minCoeff(), -d, 1e-8);
  EXPECT_NEAR(m[1].col(0).minCoeff(), 4 + d, 1e-8);
  // Round joins round the outer corners (area 10x10 + perimeter*d + pi d^2), hole corners stay
  // sharp (a shrinking hole has only concave joins).
  const Rings r = offset_region(square_with_hole, d);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(signed_area(r[0]), 100 + 40 * d + M_PI * d * d, 1e-3);
  EXPECT_NEAR(signed_area(r[1]), -1.5 * 1.5, 1e-6);
  // Shrinking undoes growing with miter joins: 10 x 10 with a 2 x 2 hole again.
  const Rings back = offset_region(m, -d, OffsetJoin::Miter);
  EXPECT_NEAR(region_area(back), 100.0 - 4.0, 1e-6);
}

TEST(PolygonBooleans, OffsetOfAClockwiseOuterRingStillGrows) {
  const Rings r = offset_region({reversed(rect_ring(0, 0, 1, 1))}, 0.1, OffsetJoin::Miter);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(signed_area(r[0]), 1.2 * 1.2, 1e-8);
}

TEST(PolygonBooleans, RejectsNonFiniteInput) {
  EXPECT_THROW(offset_region({rect_ring(0, 0, 1, 1)}, std::nan("")), Error);
  Polygon2 bad = rect_ring(0, 0, 1, 1);
  bad(0, 0) = std::nan("");
  EXPECT_THROW(region_difference({bad}, {}), Error);
}

}  // namespace
}  // namespace planar_sections
