// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/sections/slicer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../shapes.hpp"
#include "planar_sections/errors.hpp"
#include "planar_sections/planes/regular_planes.hpp"

namespace planar_sections {
namespace {

using test::cube;
using test::icosphere;
using test::torus;
using test::uv_sphere;

SliceOptions options(double thickness = 0.01) {
  SliceOptions o;
  o.thickness = thickness;
  return o;
}

Plane horizontal(double z) { return Plane::from_normal({0, 0, z}, {0, 0, 1}); }

TEST(Slicer, SphereAtHeightGivesOneContourOfAreaPiOneMinusHSquared) {
  const Slicer slicer(icosphere(1.0, 6));
  for (double h : {-0.7, -0.3, 0.0, 0.25, 0.5, 0.9}) {
    const Section s = slicer.slice(horizontal(h), options());
    ASSERT_EQ(s.contours.size(), 1u) << "h = " << h;
    EXPECT_EQ(s.num_outer, 1);
    EXPECT_EQ(s.num_holes, 0);
    EXPECT_FALSE(s.has_closed_chains);
    const double expected = M_PI * (1.0 - h * h);
    EXPECT_NEAR(s.area, expected, 0.005 * expected) << "h = " << h;
    EXPECT_GT(s.contours[0].area, 0.0);  // outer contours counter-clockwise
  }
}

TEST(Slicer, VerticesExactlyOnThePlaneGiveNoGapsOrDuplicates) {
  const int segments = 48;
  const Slicer slicer(uv_sphere(1.0, segments, 24));  // a vertex ring lies exactly on z = 0
  const Section s = slicer.slice(horizontal(0.0), options());
  ASSERT_EQ(s.contours.size(), 1u);
  // Exactly the equator's vertices, each once.
  EXPECT_EQ(s.contours[0].points.rows(), segments);
  const double polygon_area = 0.5 * segments * std::sin(2 * M_PI / segments);
  EXPECT_NEAR(s.area, polygon_area, 1e-12);
}

TEST(Slicer, TorusThroughItsAxisGivesTwoDiscs) {
  const double R = 1.0, r = 0.3;
  const Slicer slicer(torus(R, r, 128, 64));
  const Section s = slicer.slice(Plane::from_normal({0, 0, 0}, {1, 0, 0}), options());
  ASSERT_EQ(s.contours.size(), 2u);
  EXPECT_EQ(s.num_outer, 2);
  EXPECT_EQ(s.num_holes, 0);
  for (const auto& c : s.contours) EXPECT_NEAR(c.area, M_PI * r * r, 0.01 * M_PI * r * r);
}

TEST(Slicer, TorusThroughItsEquatorGivesAnAnnulus) {
  const double R = 1.0, r = 0.3;
  const Slicer slicer(torus(R, r, 128, 64));
  const Section s = slicer.slice(horizontal(0.0), options());
  ASSERT_EQ(s.contours.size(), 2u);
  EXPECT_EQ(s.num_outer, 1);
  EXPECT_EQ(s.num_holes, 1);
  const double expected = M_PI * ((R + r) * (R + r) - (R - r) * (R - r));
  EXPECT_NEAR(s.area, expected, 0.01 * expected);
  const Contour& hole = s.contours[0].is_hole ? s.contours[0] : s.contours[1];
  const Contour& outer = s.contours[0].is_hole ? s.contours[1] : s.contours[0];
  EXPECT_LT(hole.area, 0.0);  // holes clockwise
  EXPECT_EQ(hole.depth, 1);
  EXPECT_EQ(&s.contours[static_cast<size_t>(hole.parent)], &outer);
}

TEST(Slicer, CubeThroughThreeVerticesGivesTheirTriangle) {
  const Slicer slicer(cube(1.0));
  // n·p = -1 with n ∝ (1,1,1) passes through (1,-1,-1), (-1,1,-1) and (-1,-1,1).
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 1).normalized();
  const Section s = slicer.slice(Plane::from_normal(Eigen::Vector3d(1, -1, -1), n), options());
  ASSERT_EQ(s.contours.size(), 1u);
  EXPECT_NEAR(s.area, 2.0 * std::sqrt(3.0), 1e-12);
  // The three vertices, each exactly once (plus collinear points where face diagonals cross).
  const Polygon2& pts = s.contours[0].points;
  for (const Eigen::Vector3d v : {Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(-1, 1, -1),
                                  Eigen::Vector3d(-1, -1, 1)}) {
    const Eigen::Vector2d q = s.plane.to_plane(v);
    int hits = 0;
    for (Eigen::Index i = 0; i < pts.rows(); ++i) hits += (pts.row(i).transpose() - q).norm() < 1e-12;
    EXPECT_EQ(hits, 1);
  }
  EXPECT_LE(pts.rows(), 6);
}

TEST(Slicer, CubeThroughOneVertexOnlyTouchesIt) {
  const Slicer slicer(cube(1.0));
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 1).normalized();
  const Section s = slicer.slice(Plane::from_normal(Eigen::Vector3d(1, 1, 1), n), options());
  EXPECT_TRUE(s.empty());
}

TEST(Slicer, CubeAlongAFaceGivesTheFaceOnce) {
  const Slicer slicer(cube(1.0));
  const Section top = slicer.slice(horizontal(1.0), options());
  ASSERT_EQ(top.contours.size(), 1u);
  EXPECT_EQ(top.contours[0].points.rows(), 4);
  EXPECT_NEAR(top.area, 4.0, 1e-12);
  // Seen from the other side the face is on the positive side of the plane: nothing crosses.
  const Section flipped = slicer.slice(Plane::from_normal({0, 0, 1}, {0, 0, -1}), options());
  EXPECT_TRUE(flipped.empty());
  const Section middle = slicer.slice(horizontal(0.0), options());
  ASSERT_EQ(middle.contours.size(), 1u);
  EXPECT_NEAR(middle.area, 4.0, 1e-12);
}

TEST(Slicer, IslandsInsideHolesNestToAnyDepth) {
  // A hollow ball (outer sphere, inward-facing cavity) with a solid ball floating in the cavity.
  Mesh m = test::join(uv_sphere(1.0, 96, 48), uv_sphere(0.8, 96, 48, {0, 0, 0}, true));
  m = test::join(m, uv_sphere(0.5, 96, 48));
  const Slicer slicer(m);
  const Section s = slicer.slice(horizontal(0.01), options());
  ASSERT_EQ(s.contours.size(), 3u);
  EXPECT_EQ(s.num_outer, 2);
  EXPECT_EQ(s.num_holes, 1);
  int depth_sum = 0;
  for (const auto& c : s.contours) {
    depth_sum += c.depth;
    EXPECT_EQ(c.is_hole, c.depth == 1);
    if (c.depth > 0) {
      ASSERT_GE(c.parent, 0);
      EXPECT_EQ(s.contours[static_cast<size_t>(c.parent)].depth, c.depth - 1);
    }
  }
  EXPECT_EQ(depth_sum, 0 + 1 + 2);
  auto disc = [](double r) { return M_PI * (r * r - 0.01 * 0.01); };
  EXPECT_NEAR(s.area, disc(1.0) - disc(0.8) + disc(0.5), 0.01 * s.area);
  // The island is filled again: the triangulation covers exactly the area.
  double fill_area = 0.0;
  for (Eigen::Index t = 0; t < s.fill.triangles.rows(); ++t) {
    const Eigen::Vector2d a = s.fill.vertices.row(s.fill.triangles(t, 0));
    const Eigen::Vector2d b = s.fill.vertices.row(s.fill.triangles(t, 1));
    const Eigen::Vector2d c = s.fill.vertices.row(s.fill.triangles(t, 2));
    fill_area += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  EXPECT_NEAR(fill_area, s.area, 1e-9);
}

TEST(Slicer, OpenMeshGivesAClosedAndFlaggedContour) {
  const Slicer slicer(test::hemisphere(1.0, 64, 32));
  const Section s = slicer.slice(Plane::from_normal({0, 0, 0}, {1, 0, 0}), options());
  ASSERT_EQ(s.contours.size(), 1u);
  EXPECT_TRUE(s.contours[0].was_open);
  EXPECT_TRUE(s.has_closed_chains);
  // Half a disc, plus the smooth bridge across the open side (it bulges below the rim).
  EXPECT_GT(s.area, 0.99 * M_PI / 2);
  EXPECT_LT(s.area, M_PI / 2 + 0.5);
  EXPECT_TRUE(test::is_closed_manifold(s.solid.vertices, s.solid.triangles));

  SliceOptions drop = options();
  drop.close_open_chains = false;
  EXPECT_TRUE(slicer.slice(Plane::from_normal({0, 0, 0}, {1, 0, 0}), drop).empty());
  // Horizontal cuts above the rim are closed loops: not flagged.
  EXPECT_FALSE(slicer.slice(horizontal(0.5), options()).has_closed_chains);
}

// An open half-cylinder (radius 1 about X, z >= 0, x in [0, 3], no caps: like CGAL's
// cylinder.off), cut through its crest by y = 0: one straight open chain along the top. Closing it
// bridges its end back to its start along the same line, so the ring is degenerate (no area)
// and dropped. The bridge used to read the chain's start through a reference into the vector it
// was appending to: after the reallocation, freed memory gave a random extra point (area 0 in
// one process, 0.76 or 2e8 in another; this test failed in about one run in three).
TEST(Slicer, StraightOpenChainClosesOnItsOwnLine) {
  const int along = 30, around = 41;  // odd: no vertex on the crest y = 0
  Mesh m;
  m.vertices.resize((along + 1) * (around + 1), 3);
  for (int i = 0; i <= along; ++i) {
    for (int j = 0; j <= around; ++j) {
      const double a = M_PI * j / around;
      m.vertices.row(i * (around + 1) + j) << 3.0 * i / along, std::cos(a), std::sin(a);
    }
  }
  m.triangles.resize(2 * along * around, 3);
  int t = 0;
  for (int i = 0; i < along; ++i) {
    for (int j = 0; j < around; ++j) {
      const int v = i * (around + 1) + j, w = v + around + 1;
      m.triangles.row(t++) << v, w, v + 1;
      m.triangles.row(t++) << v + 1, w, w + 1;
    }
  }
  const Slicer slicer(m);
  SliceOptions o = options();
  o.build_solid = false;
  for (int repeat = 0; repeat < 20; ++repeat) {
    // The degenerate ring is dropped: the section is empty (no zero-area sliver object).
    EXPECT_TRUE(slicer.slice(Plane::from_normal({1.5, 0, 0.5}, {0, 1, 0}), o).empty());
    // Off the crest too: every y = c cuts the surface along one straight line.
    EXPECT_TRUE(slicer.slice(Plane::from_normal({1.5, 0.3, 0.5}, {0, 1, 0}), o).empty());
  }
  // The end of a half circle bridged back to its start (the bridge bulges below the rim).
  const Section end = slicer.slice(Plane::from_normal({1.0, 0, 0}, {1, 0, 0}), o);
  ASSERT_EQ(end.contours.size(), 1u);
  EXPECT_GT(end.area, M_PI / 2 * 0.99);
  EXPECT_LT(end.area, M_PI / 2 + 1.0);
  for (Eigen::Index k = 0; k < end.contours[0].points.rows(); ++k) {
    ASSERT_LE(end.contours[0].points.row(k).norm(), 2.0) << "point " << k;
  }
}

TEST(Slicer, UnweldedTrianglesAreChainedByEndpointDistance) {
  // Every triangle with its own three vertices (a "triangle soup", as unwelded STL gives).
  const Mesh welded = icosphere(1.0, 3);
  Mesh soup;
  soup.vertices.resize(3 * welded.triangles.rows(), 3);
  soup.triangles.resize(welded.triangles.rows(), 3);
  for (Eigen::Index t = 0; t < welded.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      soup.vertices.row(3 * t + k) = welded.vertices.row(welded.triangles(t, k));
      soup.triangles(t, k) = static_cast<std::int32_t>(3 * t + k);
    }
  }
  const Section a = Slicer(welded).slice(horizontal(0.3), options());
  const Section b = Slicer(soup).slice(horizontal(0.3), options());
  ASSERT_EQ(b.contours.size(), 1u);
  EXPECT_FALSE(b.has_closed_chains);
  EXPECT_NEAR(b.area, a.area, 1e-9);
}

TEST(Slicer, DegenerateTrianglesDoNotBreakContours) {
  Mesh m = uv_sphere(1.0, 32, 16);
  const auto n = static_cast<std::int32_t>(m.vertices.rows());
  // A triangle with a repeated index, and a zero-area sliver hanging on an edge the plane crosses.
  const std::int32_t a = m.triangles(40, 0), b = m.triangles(40, 1);
  const Eigen::Vector3d mid = 0.5 * (m.vertices.row(a) + m.vertices.row(b)).transpose();
  m.vertices.conservativeResize(n + 1, 3);
  m.vertices.row(n) = mid.transpose();
  m.triangles.conservativeResize(m.triangles.rows() + 2, 3);
  m.triangles.row(m.triangles.rows() - 2) << a, a, b;
  m.triangles.row(m.triangles.rows() - 1) << a, n, b;
  const Slicer slicer(m);
  const Slicer clean(uv_sphere(1.0, 32, 16));
  const Plane through_edge = horizontal(mid.z());
  const Section s = slicer.slice(through_edge, options());
  const Section ref = clean.slice(through_edge, options());
  ASSERT_EQ(s.contours.size(), 1u);
  EXPECT_NEAR(s.area, ref.area, 1e-9);
}

TEST(Slicer, ManyPlanesAtOnceMatchOneByOne) {
  const Mesh m = torus(1.0, 0.35, 96, 48);
  const Slicer slicer(m);
  RegularPlanesOptions stacked;
  stacked.count = 25;
  stacked.style = Style::XYZ;
  RegularPlanesOptions radial;
  radial.count = 12;
  radial.axis = 0;
  radial.style = Style::Radial;
  for (const auto& o : {stacked, radial}) {
    const std::vector<Plane> planes = regular_planes(o, slicer.bounds());
    const std::vector<Section> all = slicer.slice(planes, options());
    ASSERT_EQ(all.size(), planes.size());
    for (size_t i = 0; i < planes.size(); ++i) {
      const Section one = slicer.slice(planes[i], options());
      EXPECT_EQ(all[i].contours.size(), one.contours.size()) << i;
      EXPECT_DOUBLE_EQ(all[i].area, one.area) << i;
      EXPECT_EQ(all[i].solid.triangles.rows(), one.solid.triangles.rows()) << i;
    }
  }
}

TEST(Slicer, DraggingAlongTheNormalMatchesAFreshSlice) {
  // Repeated single planes with one normal use the slicer's height index after the first two;
  // a fresh slicer (one pass) must give the very same sections.
  const Mesh m = torus(1.0, 0.35, 96, 48);
  const Slicer dragged(m);
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, 1.0).normalized();
  for (int i = 0; i < 12; ++i) {
    const Plane p = Plane::from_normal(n * (-0.4 + 0.07 * i), n);
    const Section a = dragged.slice(p, options());
    const Section b = Slicer(m).slice(p, options());
    ASSERT_EQ(a.contours.size(), b.contours.size()) << i;
    EXPECT_EQ(a.area, b.area) << i;
    EXPECT_EQ(a.solid.triangles.rows(), b.solid.triangles.rows()) << i;
  }
  // Back to another normal and again.
  const Plane q = Plane::from_normal({0, 0, 0.1}, {0, 0, 1});
  EXPECT_EQ(dragged.slice(q, options()).area, Slicer(m).slice(q, options()).area);
}

TEST(Slicer, SolidIsClosedManifoldOfTheRequestedThickness) {
  const Slicer slicer(torus(1.0, 0.3, 64, 32));
  const double t = 0.05;
  const Section s = slicer.slice(horizontal(0.1), options(t));
  ASSERT_GT(s.solid.triangles.rows(), 0);
  EXPECT_TRUE(test::is_closed_manifold(s.solid.vertices, s.solid.triangles));
  EXPECT_NEAR(s.solid.vertices.col(2).maxCoeff() - s.solid.vertices.col(2).minCoeff(), t, 1e-15);
  EXPECT_NEAR(test::signed_volume(s.solid.vertices, s.solid.triangles), s.area * t, 1e-9);
}

TEST(Slicer, BigInputsWork) {
  const Mesh m = icosphere(1.0, 8);  // 1,310,720 triangles
  ASSERT_GT(m.triangles.rows(), 1000000);
  const Slicer slicer(m);
  RegularPlanesOptions o;
  o.count = 100;
  const std::vector<Section> s = slicer.slice(regular_planes(o, slicer.bounds()), options());
  ASSERT_EQ(s.size(), 100u);
  for (const auto& sec : s) {
    const double h = sec.plane.origin.z();
    ASSERT_EQ(sec.contours.size(), 1u);
    EXPECT_NEAR(sec.area, M_PI * (1 - h * h), 0.005 * M_PI * (1 - h * h) + 1e-4);
  }
}

TEST(Slicer, RejectsBadInput) {
  Mesh nan = cube(1.0);
  nan.vertices(3, 1) = std::nan("");
  try {
    Slicer s(nan);
    FAIL() << "NaN accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NonFinite);
  }
  Mesh inf = cube(1.0);
  inf.vertices(0, 0) = INFINITY;
  EXPECT_THROW(Slicer{inf}, Error);
  Mesh out_of_range = cube(1.0);
  out_of_range.triangles(2, 1) = 8;
  try {
    Slicer s(out_of_range);
    FAIL() << "index 8 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::IndexOutOfRange);
  }
  try {
    Slicer s(Mesh{});
    FAIL() << "empty mesh accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::EmptyMesh);
  }
  const Slicer slicer(cube(1.0));
  try {
    slicer.slice(horizontal(0.0), options(0.0));
    FAIL() << "zero thickness accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
  Plane bad = horizontal(0.0);
  bad.normal = Eigen::Vector3d::Zero();
  try {
    slicer.slice(bad, options());
    FAIL() << "zero normal accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidPlane);
  }
}

}  // namespace
}  // namespace planar_sections
