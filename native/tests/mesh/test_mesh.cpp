// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/mesh/mesh.hpp"

#include <gtest/gtest.h>

#include "../shapes.hpp"
#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

TEST(Mesh, BoundsOfACube) {
  const Bounds b = mesh_bounds(test::cube(2.0));
  EXPECT_TRUE(b.min.isApprox(Eigen::Vector3d(-2, -2, -2)));
  EXPECT_TRUE(b.max.isApprox(Eigen::Vector3d(2, 2, 2)));
  EXPECT_NEAR(b.diagonal(), 4 * std::sqrt(3.0), 1e-12);
}

TEST(Mesh, ValidationNamesTheProblem) {
  Mesh m = test::cube(1.0);
  m.triangles(5, 2) = -1;
  try {
    validate_mesh(m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::IndexOutOfRange);
    EXPECT_NE(std::string(e.what()).find("triangle 5"), std::string::npos);
  }
  Mesh no_triangles = test::cube(1.0);
  no_triangles.triangles.resize(0, 3);
  EXPECT_THROW(validate_mesh(no_triangles), Error);
  EXPECT_NO_THROW(validate_mesh(test::cube(1.0)));
  EXPECT_STREQ(error_code_name(ErrorCode::NonFinite), "NON_FINITE");
}

}  // namespace
}  // namespace planar_sections
