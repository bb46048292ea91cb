// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/assembly/stability.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "planar_sections/errors.hpp"
#include "section_shapes.hpp"

namespace planar_sections {
namespace {

using Eigen::Vector3d;
using test::plane_of;
using test::rect_ring;

// Two upright walls crossing like an X (normals X and Y), standing on z = 0: the in-plane x
// axis is horizontal, y is up (x_axis given, y = normal × x).
Section wall(const Vector3d& normal, const Vector3d& x_axis, Polygon2 ring) {
  Plane p = plane_of({0, 0, 0}, normal, x_axis);
  return test::section_of(p, {std::move(ring)});
}

std::vector<Section> cross_walls(double tilt_x = 0.0) {
  // y axis of the wall normal to -Y with x_axis X is Z (up).
  Polygon2 a = rect_ring(-1, 0, 1, 2), b = rect_ring(-1, 0, 1, 2);
  for (Eigen::Index i = 0; i < a.rows(); ++i) a(i, 0) += tilt_x * a(i, 1);  // lean (shear)
  for (Eigen::Index i = 0; i < b.rows(); ++i) b(i, 0) += tilt_x * b(i, 1);
  return {wall(-Vector3d::UnitY(), Vector3d::UnitX(), a), wall(Vector3d::UnitX(), Vector3d::UnitY(), b)};
}

TEST(Stability, UprightCrossStands) {
  auto s = cross_walls();
  ASSERT_NEAR((s[0].plane.y_axis - Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  StabilityReport r = check_stability(s, {0.1, 0.1});
  EXPECT_TRUE(r.stable) << r.verdict;
  EXPECT_NEAR(r.ground_height, 0.0, 1e-12);
  EXPECT_NEAR(r.center_of_mass.z(), 1.0, 1e-9);
  EXPECT_NEAR(r.center_on_ground.norm(), 0.0, 1e-9);
  EXPECT_EQ(r.hull.size(), 4u);  // the four wall feet
  EXPECT_NEAR(r.margin, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(r.total_mass, 2 * 4.0 * 0.1, 1e-9);
  EXPECT_TRUE(r.below_ground.empty());
}

TEST(Stability, ModelTippedPastItsBaseIsUnstable) {
  // Each wall leans (sheared) by 1.5 per unit height along its own x: the centre of mass moves
  // to (0.75, 0.75), outside the feet's hull |x| + |y| <= 1.
  auto s = cross_walls(1.5);
  StabilityReport r = check_stability(s, {0.1, 0.1});
  EXPECT_FALSE(r.stable) << r.verdict;
  EXPECT_LT(r.margin, 0.0);
  EXPECT_NE(r.verdict.find("unstable"), std::string::npos);
  // Leaning a little keeps it standing.
  EXPECT_TRUE(check_stability(cross_walls(0.3), {0.1, 0.1}).stable);
}

TEST(Stability, RotatedSquareOnACornerTipsOver) {
  Polygon2 diamond(4, 2);
  diamond << 0, 0, 1, 1, 0, 2, -1, 1;  // a square standing on a corner, in an upright plane
  auto r = check_stability({wall(-Vector3d::UnitY(), Vector3d::UnitX(), diamond)}, {0.1});
  EXPECT_FALSE(r.stable);
  EXPECT_NE(r.verdict.find("one point"), std::string::npos) << r.verdict;
}

TEST(Stability, SectionsAreClampedAtTheGround) {
  // The ground at z = 0.5 cuts the walls: what is below is floor, they stand on the cut line.
  StabilityOptions o;
  o.ground_height = 0.5;
  auto r = check_stability(cross_walls(), {0.1, 0.1}, o);
  EXPECT_TRUE(r.stable) << r.verdict;
  EXPECT_EQ(r.below_ground, (std::vector<int>{0, 1}));
  EXPECT_NEAR(r.clamped[0], 1.0, 1e-6);                 // 2 wide × 0.5 deep
  EXPECT_NEAR(r.center_of_mass.z(), 1.25, 1e-6);        // centre of [0.5, 2]
  for (const Vector3d& c : r.contacts) EXPECT_NEAR(c.z(), 0.5, 1e-6);
  // A ground above everything leaves nothing standing.
  o.ground_height = 3.0;
  EXPECT_THROW(check_stability(cross_walls(), {0.1, 0.1}, o), Error);
}

TEST(Stability, FloatingAndBadInput) {
  StabilityOptions o;
  o.ground_height = -1.0;
  auto r = check_stability(cross_walls(), {0.1, 0.1}, o);
  EXPECT_FALSE(r.stable);
  EXPECT_NE(r.verdict.find("floating"), std::string::npos);
  EXPECT_THROW(check_stability(cross_walls(), {0.1}), Error);
  EXPECT_THROW(check_stability(cross_walls(), {0.1, 0.0}), Error);
  o = {};
  o.up = Vector3d::Zero();
  EXPECT_THROW(check_stability(cross_walls(), {0.1, 0.1}, o), Error);
}

TEST(Stability, LyingSectionRestsOnTheGround) {
  Section floor = test::section_of(plane_of({0, 0, -0.2}, Vector3d::UnitZ(), Vector3d::UnitX()),
                                   {rect_ring(-1, -1, 1, 1)});
  StabilityOptions o;
  o.ground_height = 0.0;
  auto r = check_stability({floor}, {0.1}, o);
  EXPECT_TRUE(r.stable) << r.verdict;
  EXPECT_EQ(r.below_ground, (std::vector<int>{0}));
  EXPECT_NEAR(r.margin, 1.0, 1e-9);
}

}  // namespace
}  // namespace planar_sections
