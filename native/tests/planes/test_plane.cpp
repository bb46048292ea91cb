// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/planes/plane.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

void expect_frame(const Plane& p) {
  EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(p.x_axis.norm(), 1.0, 1e-12);
  EXPECT_NEAR(p.x_axis.dot(p.normal), 0.0, 1e-12);
  EXPECT_NEAR((p.x_axis.cross(p.y_axis) - p.normal).norm(), 0.0, 1e-12);
}

TEST(Plane, AxesAreRightHandedAndNatural) {
  const Plane z = Plane::from_normal({0, 0, 0}, {0, 0, 2});
  expect_frame(z);
  EXPECT_TRUE(z.x_axis.isApprox(Eigen::Vector3d::UnitX()));
  const Plane x = Plane::from_normal({1, 2, 3}, {1, 0, 0});
  expect_frame(x);
  EXPECT_TRUE(x.y_axis.isApprox(Eigen::Vector3d::UnitZ()));  // upright on vertical planes
  const Plane oblique = Plane::from_normal({0, 0, 0}, {1, -2, 0.5});
  expect_frame(oblique);
  EXPECT_NEAR(oblique.x_axis.z(), 0.0, 1e-12);
  expect_frame(Plane::from_normal({0, 0, 0}, {0, 0, -1}));
}

TEST(Plane, MatrixRoundTripAndCoordinates) {
  const Plane p = Plane::from_axes({1, 2, 3}, {0, 1, 1}, {1, 0, 0});
  const Plane q = Plane::from_matrix(p.matrix());
  EXPECT_TRUE(q.origin.isApprox(p.origin));
  EXPECT_TRUE(q.normal.isApprox(p.normal));
  EXPECT_TRUE(q.x_axis.isApprox(p.x_axis));
  const Eigen::Vector3d w = p.to_world({0.5, -2});
  EXPECT_NEAR(p.signed_distance(w), 0.0, 1e-12);
  EXPECT_TRUE(p.to_plane(w).isApprox(Eigen::Vector2d(0.5, -2)));
  // A scaled matrix (a section object someone scaled) still gives a unit frame.
  Eigen::Matrix4d scaled = p.matrix();
  scaled.block<3, 3>(0, 0) *= 3.0;
  expect_frame(Plane::from_matrix(scaled));
}

TEST(Plane, RejectsDegenerateInput) {
  EXPECT_THROW(Plane::from_normal({0, 0, 0}, {0, 0, 0}), Error);
  EXPECT_THROW(Plane::from_normal({0, 0, NAN}, {0, 0, 1}), Error);
  EXPECT_THROW(Plane::from_normal({0, 0, 0}, {NAN, 0, 1}), Error);
  EXPECT_THROW(Plane::from_axes({0, 0, 0}, {0, 0, 1}, {0, 0, 5}), Error);
  try {
    Plane::from_normal({0, 0, 0}, {0, 0, 0});
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidPlane);
  }
}

}  // namespace
}  // namespace planar_sections
