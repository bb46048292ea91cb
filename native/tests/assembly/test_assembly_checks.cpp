// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/assembly/assembly_checks.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "planar_sections/errors.hpp"
#include "section_shapes.hpp"

namespace planar_sections {
namespace {

using Eigen::Vector3d;
using test::disc;
using test::plane_of;
using test::rect_ring;

// Sphere-like: three mutually orthogonal discs meeting pairwise (thesis 3.1.7's example).
std::vector<Section> three_discs() {
  return {disc(plane_of({0, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY()), 1.0),
          disc(plane_of({0, 0, 0}, Vector3d::UnitY(), Vector3d::UnitZ()), 1.0),
          disc(plane_of({0, 0, 0}, Vector3d::UnitZ(), Vector3d::UnitX()), 1.0)};
}

// Two walls normal to X and two normal to Y, each crossing both of the others (a # grid).
std::vector<Section> grid() {
  std::vector<Section> s;
  for (double x : {-0.5, 0.5}) {
    s.push_back(test::section_of(plane_of({x, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY()),
                                 {rect_ring(-1, -1, 1, 1)}));
  }
  for (double y : {-0.5, 0.5}) {
    s.push_back(test::section_of(plane_of({0, y, 0}, Vector3d::UnitY(), Vector3d::UnitZ()),
                                 {rect_ring(-1, -1, 1, 1)}));
  }
  return s;
}

TEST(AssemblyChecks, ThreeMutuallyOrthogonalSectionsCannotBeAssembled) {
  const AssemblyReport r = check_assembly(three_discs());
  EXPECT_EQ(r.edges.size(), 3u);
  EXPECT_TRUE(r.connected());
  EXPECT_FALSE(r.feasible());
  ASSERT_EQ(r.locked_cycles.size(), 1u);
  EXPECT_EQ(r.locked_cycles[0].size(), 3u);
  ASSERT_EQ(r.suggested_removals.size(), 1u);  // any one of them breaks the triangle
  EXPECT_GE(r.suggested_removals[0], 0);
  EXPECT_LE(r.suggested_removals[0], 2);
}

TEST(AssemblyChecks, TwoByTwoGridWithTwoParallelPairsCanBeAssembled) {
  const AssemblyReport r = check_assembly(grid());
  EXPECT_EQ(r.edges.size(), 4u);  // a 4-cycle: every X wall meets every Y wall
  EXPECT_EQ(r.num_components, 1);
  EXPECT_TRUE(r.connected());
  EXPECT_TRUE(r.feasible());  // all four slits are vertical, hence parallel
  EXPECT_TRUE(r.suggested_removals.empty());
}

TEST(AssemblyChecks, ASectionMovedAwayIsUnconnected) {
  std::vector<Section> s = grid();
  s.push_back(disc(plane_of({0, 0, 0.9}, Vector3d::UnitZ(), Vector3d::UnitX()), 0.3));
  const AssemblyReport small = check_assembly(s);
  EXPECT_FALSE(small.connected());  // r = 0.3 between the walls at +-0.5: touches none
  EXPECT_EQ(small.unconnected, std::vector<int>{4});
  s.back() = disc(plane_of({0, 0, 0.9}, Vector3d::UnitZ(), Vector3d::UnitX()), 0.8);
  EXPECT_TRUE(check_assembly(s).connected());  // big enough to cross all four walls
  s.back() = disc(plane_of({5, 0, 0.9}, Vector3d::UnitZ(), Vector3d::UnitX()), 0.8);
  const AssemblyReport r = check_assembly(s);
  EXPECT_FALSE(r.connected());
  ASSERT_EQ(r.unconnected.size(), 1u);
  EXPECT_EQ(r.unconnected[0], 4);
  EXPECT_EQ(r.num_components, 2);
}

// The graph of a cycle of planes with the given normals, consecutive ones meeting.
AssemblyReport cycle_of(const std::vector<Vector3d>& normals) {
  std::vector<AssemblyEdge> e;
  const int n = static_cast<int>(normals.size());
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    e.push_back({i, j, normals[i].cross(normals[j])});
  }
  return check_assembly(n, e);
}

bool no_two_parallel(const std::vector<Vector3d>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j)
      if (v[i].normalized().cross(v[j].normalized()).norm() < 1e-3) return false;
  return true;
}

TEST(AssemblyChecks, TheSevenCycleOfFigure34CanBeAssembledWithNoParallelSections) {
  // Seven sections, each orthogonal to its neighbours, no two parallel, yet two of the slits
  // are parallel (sections 1, 2, 4, 5 have normals in one plane): thesis 3.1.6, Figure 3.4.
  const double a = 30 * M_PI / 180, b = 50 * M_PI / 180;
  const Vector3d n1 = Vector3d::UnitX(), n2 = Vector3d::UnitY(), n3 = Vector3d::UnitZ();
  const Vector3d n4(std::cos(a), std::sin(a), 0), n5(-std::sin(a), std::cos(a), 0);
  const Vector3d n6 = std::cos(b) * Vector3d::UnitZ() + std::sin(b) * n4;
  const Vector3d n7 = n1.cross(n6).normalized();
  const std::vector<Vector3d> n = {n1, n2, n3, n4, n5, n6, n7};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(n[i].dot(n[(i + 1) % 7]), 0.0, 1e-12);  // orthogonal
  ASSERT_TRUE(no_two_parallel(n));
  const AssemblyReport r = cycle_of(n);
  EXPECT_TRUE(r.feasible());
  EXPECT_TRUE(r.connected());
}

TEST(AssemblyChecks, ShorterCyclesWithNoParallelSlitsCannotBeAssembled) {
  // Figure 3.4's green cycles of 4, 5 and 6, had they no parallel sections: every slit in a
  // different direction, so the cycle is locked and one removal breaks it.
  for (int n = 4; n <= 6; ++n) {
    std::vector<AssemblyEdge> e;
    for (int i = 0; i < n; ++i) {
      const double t = M_PI * i / n;
      e.push_back({i, (i + 1) % n, Vector3d(std::cos(t), std::sin(t), 0.3 * i)});
    }
    const AssemblyReport r = check_assembly(n, e);
    ASSERT_EQ(r.locked_cycles.size(), 1u) << n;
    EXPECT_EQ(static_cast<int>(r.locked_cycles[0].size()), n);
    EXPECT_EQ(r.suggested_removals.size(), 1u);
    // With two parallel slits the same cycle can be taken apart.
    e[n / 2].direction = e[0].direction;
    EXPECT_TRUE(check_assembly(n, e).feasible()) << n;
  }
}

TEST(AssemblyChecks, OnlyChordlessCyclesAreReportedAndRemovalsBreakThemAll) {
  // XYZ grid of 2 + 2 + 2 orthogonal walls (complete tripartite graph): many locked triangles
  // (one per X, Y, Z triple); the suggested removals must leave no locked cycle.
  std::vector<AssemblyEdge> e;
  const Vector3d axis[3] = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()};
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j)
      if (i / 2 != j / 2) e.push_back({i, j, axis[i / 2].cross(axis[j / 2])});
  const AssemblyReport r = check_assembly(6, e);
  EXPECT_EQ(r.locked_cycles.size(), 8u);  // 2 x 2 x 2 triangles; the 4-cycles have chords or
                                          // parallel slits
  for (const auto& c : r.locked_cycles) EXPECT_EQ(c.size(), 3u);
  std::vector<AssemblyEdge> rest;
  std::vector<int> keep(6, 1);
  for (int v : r.suggested_removals) keep[v] = 0;
  for (const auto& x : e)
    if (keep[x.a] && keep[x.b]) rest.push_back(x);
  EXPECT_TRUE(check_assembly(6, rest).feasible());
  EXPECT_EQ(r.suggested_removals.size(), 2u);  // both walls of one axis
}

TEST(AssemblyChecks, RejectsBadInput) {
  EXPECT_THROW(check_assembly(2, {{0, 2, Vector3d::UnitX()}}), Error);
  EXPECT_THROW(check_assembly(2, {{0, 1, Vector3d::Zero()}}), Error);
  AssemblyOptions o;
  o.root = 5;
  EXPECT_THROW(check_assembly(2, {}, o), Error);
}

}  // namespace
}  // namespace planar_sections
