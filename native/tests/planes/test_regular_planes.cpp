// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/planes/regular_planes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

Bounds box() {
  Bounds b;
  b.min = {-1, -2, 0};
  b.max = {1, 2, 4};
  return b;
}

TEST(RegularPlanes, StackedByCountIsEvenAndInside) {
  RegularPlanesOptions o;
  o.count = 4;
  o.axis = 2;
  const auto p = regular_planes(o, box());
  ASSERT_EQ(p.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(p[i].origin.z(), 0.5 + i);
    EXPECT_TRUE(p[i].normal.isApprox(Eigen::Vector3d::UnitZ()));
  }
}

TEST(RegularPlanes, StackedBySpacingIsCentred) {
  RegularPlanesOptions o;
  o.spacing = 1.5;
  o.axis = 1;
  const auto p = regular_planes(o, box());
  ASSERT_EQ(p.size(), 2u);  // floor(4 / 1.5)
  EXPECT_DOUBLE_EQ(p[0].origin.y(), -0.75);
  EXPECT_DOUBLE_EQ(p[1].origin.y(), 0.75);
}

TEST(RegularPlanes, XYZHasCountPerAxis) {
  RegularPlanesOptions o;
  o.style = Style::XYZ;
  o.count = 3;
  const auto p = regular_planes(o, box());
  ASSERT_EQ(p.size(), 9u);
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(p[3 * axis + i].normal[axis], 1.0);
  }
}

TEST(RegularPlanes, RadialPlanesContainTheAxisAtEvenAngles) {
  RegularPlanesOptions o;
  o.style = Style::Radial;
  o.spacing = 30.0;  // degrees
  o.axis = 2;
  const auto p = regular_planes(o, box());
  ASSERT_EQ(p.size(), 6u);
  const Eigen::Vector3d c = box().center();
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p[i].normal.z(), 0.0, 1e-15);
    EXPECT_NEAR(p[i].signed_distance(c), 0.0, 1e-12);
    EXPECT_NEAR(p[i].signed_distance(c + Eigen::Vector3d(0, 0, 7)), 0.0, 1e-12);
    EXPECT_TRUE(p[i].y_axis.isApprox(Eigen::Vector3d::UnitZ()));
    if (i > 0) EXPECT_NEAR(std::acos(p[i].normal.dot(p[i - 1].normal)), M_PI / 6, 1e-12);
  }
}

TEST(RegularPlanes, RejectsImpossibleParameters) {
  RegularPlanesOptions o;
  EXPECT_THROW(regular_planes(o, box()), Error);  // neither count nor spacing
  o.count = 2;
  o.spacing = 1;
  EXPECT_THROW(regular_planes(o, box()), Error);  // both
  o.spacing = 0;
  o.axis = 3;
  EXPECT_THROW(regular_planes(o, box()), Error);
  o.axis = 0;
  Bounds flat = box();
  flat.max.x() = flat.min.x();
  EXPECT_THROW(regular_planes(o, flat), Error);  // no extent along X
  o.count = 0;
  o.spacing = 1e-9;
  EXPECT_THROW(regular_planes(o, box()), Error);  // millions of planes
}

}  // namespace
}  // namespace planar_sections
