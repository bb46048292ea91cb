// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/assembly/slits.hpp"

#include <gtest/gtest.h>

#include "../shapes.hpp"
#include "planar_sections/errors.hpp"
#include "section_shapes.hpp"

namespace planar_sections {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using test::disc;
using test::plane_of;

bool inside(const Section& s, Vector2d p) {
  bool in = false;
  for (const Contour& c : s.contours) in ^= point_in_polygon(c.points, p);
  return in;
}

// Figure 3.3: two equal discs meeting orthogonally along a common diameter.
TEST(Slits, TwoOrthogonalDiscsGetHalfChordSlitsFromOppositeSides) {
  const double ta = 0.05, tb = 0.08, clearance = 0.01;
  std::vector<Section> s = {
      disc(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), 1.0),   // A: z = 0
      disc(plane_of({0, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY()), 1.0)};  // B: x = 0
  SlitOptions o;
  o.clearance = clearance;
  const SlitResult r = cut_slits(s, {ta, tb}, o);
  ASSERT_EQ(r.joints.size(), 1u);
  ASSERT_EQ(r.slits.size(), 2u);
  EXPECT_TRUE(r.warnings.empty());
  const Joint& j = r.joints[0];
  EXPECT_FALSE(j.loose);
  const double chord = (j.p1 - j.p0).norm();
  EXPECT_NEAR(chord, 2.0, 1e-12);  // the 256-gons have vertices on the diameter
  const Slit& sa = r.slits[j.slit_a];
  const Slit& sb = r.slits[j.slit_b];
  EXPECT_EQ(sa.section, 0);
  EXPECT_EQ(sa.partner, 1);
  EXPECT_EQ(sb.section, 1);
  EXPECT_EQ(sb.partner, 0);
  EXPECT_NEAR(sa.depth, chord / 2, 1e-12);
  EXPECT_NEAR(sb.depth, chord / 2, 1e-12);
  EXPECT_NEAR(sa.width, tb + clearance, 1e-12);  // A's slit receives B
  EXPECT_NEAR(sb.width, ta + clearance, 1e-12);
  // From opposite sides: the mouths are the two ends of the chord, both slits end in its middle.
  const Vector3d mouth_a = s[0].plane.to_world(sa.mouth), mouth_b = s[1].plane.to_world(sb.mouth);
  EXPECT_NEAR((mouth_a - mouth_b).norm(), chord, 1e-12);
  EXPECT_NEAR(s[0].plane.to_world(sa.end).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s[1].plane.to_world(sb.end).norm(), 0.0, 1e-12);
  // The slotted outlines: material gone along A's half, kept along the other half, and vice versa.
  const Section& pa = r.parts[0];
  const Section& pb = r.parts[1];
  const Vector2d dir_a = (sa.end - sa.mouth).normalized();
  EXPECT_FALSE(inside(pa, sa.mouth + 0.5 * dir_a));
  EXPECT_TRUE(inside(pa, sa.end + 0.5 * dir_a));
  EXPECT_FALSE(inside(pa, sa.mouth + 0.99 * dir_a + Vector2d(-dir_a.y(), dir_a.x()) * 0.49 * sa.width));
  EXPECT_TRUE(inside(pa, sa.mouth + 0.5 * dir_a + Vector2d(-dir_a.y(), dir_a.x()) * 0.51 * sa.width));
  const Vector2d dir_b = (sb.end - sb.mouth).normalized();
  EXPECT_FALSE(inside(pb, sb.mouth + 0.5 * dir_b));
  EXPECT_TRUE(inside(pb, sb.end + 0.5 * dir_b));
  // Area removed = width x depth (the disc's curvature at the mouth changes it by < width^2).
  EXPECT_NEAR(s[0].area - pa.area, sa.width * sa.depth, sa.width * sa.width);
  EXPECT_NEAR(s[1].area - pb.area, sb.width * sb.depth, sb.width * sb.width);
  EXPECT_EQ(pa.num_outer, 1);
  EXPECT_EQ(pa.num_holes, 0);  // a notch open to the boundary, not a hole
  // The slotted solids are closed and have the right volume.
  EXPECT_TRUE(test::is_closed_manifold(pa.solid.vertices, pa.solid.triangles));
  EXPECT_NEAR(test::signed_volume(pa.solid.vertices, pa.solid.triangles), pa.area * ta, 1e-9);
  EXPECT_NEAR(test::signed_volume(pb.solid.vertices, pb.solid.triangles), pb.area * tb, 1e-9);
}

TEST(Slits, StaggeredDiscsCutEachSlitFromItsOwnBoundary) {
  // A's chord along the line is y in [-1, 1], B's (centred at y = 1) is [0, 2]: shared [0, 1].
  std::vector<Section> s = {
      disc(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), 1.0),
      disc(plane_of({0, 1, 0}, Vector3d::UnitX(), Vector3d::UnitY()), 1.0)};
  const SlitResult r = cut_slits(s, {0.1, 0.1});
  ASSERT_EQ(r.joints.size(), 1u);
  const Slit& sa = r.slits[r.joints[0].slit_a];
  const Slit& sb = r.slits[r.joints[0].slit_b];
  EXPECT_NEAR(s[0].plane.to_world(sa.mouth).y(), 1.0, 1e-12);  // A's boundary
  EXPECT_NEAR(s[1].plane.to_world(sb.mouth).y(), 0.0, 1e-12);  // B's boundary
  EXPECT_NEAR(sa.depth, 0.5, 1e-12);
  EXPECT_NEAR(sb.depth, 0.5, 1e-12);
  EXPECT_EQ(sa.extension, 0.0);
  EXPECT_EQ(sb.extension, 0.0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Slits, APartWhoseOutlineRunsOnGetsAnExtendedSlitAndAWarning) {
  // B (r = 0.5) lies inside A's chord (r = 2): B's slit is half the chord, A's must run on to
  // A's boundary.
  std::vector<Section> s = {
      disc(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), 2.0),
      disc(plane_of({0, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY()), 0.5)};
  const SlitResult r = cut_slits(s, {0.1, 0.1});
  ASSERT_EQ(r.joints.size(), 1u);
  const Slit& sa = r.slits[r.joints[0].slit_a];
  const Slit& sb = r.slits[r.joints[0].slit_b];
  EXPECT_NEAR(sb.depth, 0.5, 1e-12);
  EXPECT_EQ(sb.extension, 0.0);
  EXPECT_NEAR(sa.depth, 2.0, 1e-12);  // from A's rim to the centre
  EXPECT_NEAR(sa.extension, 1.5, 1e-12);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("beyond the shared segment"), std::string::npos);
}

TEST(Slits, NonOrthogonalPairsGetWiderSlitsAndALooseWarning) {
  const double t = 0.1, deg = 60.0, th = deg * M_PI / 180;
  const Vector3d nb(std::cos(th), 0, std::sin(th));  // angle between z = 0 and B is 60 deg... of normals
  std::vector<Section> s = {
      disc(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), 1.0),
      disc(plane_of({0, 0, 0}, nb, Vector3d::UnitY()), 1.0)};
  const double angle = dihedral_angle(s[0].plane, s[1].plane);
  const SlitResult r = cut_slits(s, {t, t});
  ASSERT_EQ(r.joints.size(), 1u);
  EXPECT_TRUE(r.joints[0].loose);
  const double want = t / std::sin(angle) + t / std::tan(angle);
  EXPECT_NEAR(r.slits[0].width, want, 1e-12);
  EXPECT_GT(r.slits[0].width, t / std::sin(angle));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("loose"), std::string::npos);
}

TEST(Slits, TooShallowPairsGetNoSlitButAWarning) {
  const double th = 80.0 * M_PI / 180;  // normals 80 deg apart... planes 10 deg apart
  const Vector3d nb(std::cos(th), 0, std::sin(th));
  std::vector<Section> s = {
      disc(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), 1.0),
      disc(plane_of({0, 0, 0}, nb, Vector3d::UnitY()), 1.0)};
  const SlitResult r = cut_slits(s, {0.1, 0.1});
  EXPECT_TRUE(r.joints.empty());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("no slit"), std::string::npos);
  EXPECT_NEAR(r.parts[0].area, s[0].area, 1e-12);
}

TEST(Slits, AUShapedPartGetsASlitAtEachCrossingAllOpenToOneSide) {
  // U in z = 0 with arms x in [0,1] and [2,3]; bar in y = 2 with x in [-1, 4]. The line (along
  // X) crosses the U twice. The parts slide together along the line, so both of the U's slits
  // open to the same side and the bar's slits run on to the bar's end on the other side.
  Polygon2 u(8, 2);
  u << 0, 0, 3, 0, 3, 3, 2, 3, 2, 1, 1, 1, 1, 3, 0, 3;
  std::vector<Section> s = {
      test::section_of(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), {u}),
      test::section_of(plane_of({0, 2, 0}, Vector3d::UnitY(), Vector3d::UnitX()),
                       {test::rect_ring(-1, -1, 4, 1)})};
  const double t = 0.1;
  const SlitResult r = cut_slits(s, {t, t});
  ASSERT_EQ(r.joints.size(), 2u);
  ASSERT_EQ(r.slits.size(), 4u);
  const Vector3d d = r.joints[0].direction;
  double u_side = 0.0;
  std::vector<double> bar_depths;
  for (const Joint& j : r.joints) {
    const Slit& su = r.slits[j.slit_a];
    const Slit& sb = r.slits[j.slit_b];
    EXPECT_NEAR(su.depth, 0.5, 1e-12);  // half of each arm's chord
    EXPECT_NEAR(su.width, t, 1e-12);
    EXPECT_NEAR(sb.width, t, 1e-12);
    // Which way the U's slit opens, along the line: the same for both joints.
    const double side = (s[0].plane.to_world(su.mouth) - s[0].plane.to_world(su.end)).dot(d);
    if (u_side == 0.0) u_side = side;
    EXPECT_GT(side * u_side, 0.0);
    const double bside = (s[1].plane.to_world(sb.mouth) - s[1].plane.to_world(sb.end)).dot(d);
    EXPECT_LT(bside * u_side, 0.0);  // the bar's opens the other way
    bar_depths.push_back(sb.depth);
    EXPECT_NEAR(sb.depth, 0.5 + sb.extension, 1e-12);
  }
  std::sort(bar_depths.begin(), bar_depths.end());
  EXPECT_NEAR(bar_depths[0], 1.5, 1e-12);
  EXPECT_NEAR(bar_depths[1], 3.5, 1e-12);
  // The U loses two half-arm slits; the bar loses the union of its two slits, 3.5 x t.
  EXPECT_NEAR(s[0].area - r.parts[0].area, 2 * t * 0.5, 1e-7);
  EXPECT_NEAR(s[1].area - r.parts[1].area, 3.5 * t, 1e-7);
  EXPECT_TRUE(test::is_closed_manifold(r.parts[0].solid.vertices, r.parts[0].solid.triangles));
}

TEST(Slits, RejectsImpossibleSettings) {
  std::vector<Section> s = {disc(Plane{}, 1.0)};
  EXPECT_THROW(cut_slits(s, {}), Error);
  EXPECT_THROW(cut_slits(s, {0.0}), Error);
  SlitOptions o;
  o.clearance = -0.1;
  EXPECT_THROW(cut_slits(s, {0.1}, o), Error);
}

}  // namespace
}  // namespace planar_sections
