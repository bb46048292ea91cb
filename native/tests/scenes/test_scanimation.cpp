// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/scenes/scanimation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planar_sections/errors.hpp"
#include "../shapes.hpp"

namespace planar_sections {
namespace {

constexpr double kPi = 3.14159265358979323846;
using test::cube;
using test::uv_sphere;

Bounds box(Eigen::Vector3d lo, Eigen::Vector3d hi) {
  Bounds b;
  b.min = lo;
  b.max = hi;
  return b;
}

ScanimationOptions options(int n, int m, ScanimationArrangement arrangement, int axis) {
  ScanimationOptions o;
  o.frames = n;
  o.slices = m;
  o.arrangement = arrangement;
  o.axis = axis;
  return o;
}

TEST(Scanimation, LinearPositionsAndThicknessAreThoseOfSection74) {
  const int n = 3, m = 4;
  const auto layout = scanimation_layout(options(n, m, ScanimationArrangement::Linear, 0),
                                         box({-1, 0, 0}, {5, 1, 2}));
  ASSERT_EQ(layout.slots.size(), static_cast<size_t>(n * m));
  EXPECT_DOUBLE_EQ(layout.thickness, 6.0 / (n * m));  // 1/(nm) of the extent
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      const auto& s = layout.slots[n * j + i];
      EXPECT_EQ(s.index, n * j + i);
      EXPECT_EQ(s.frame, i);
      EXPECT_EQ(s.slice, j);
      EXPECT_DOUBLE_EQ(s.position, double(n * j + i) / (n * m));
      // cut through the middle of slab [(nj+i)/(nm), (nj+i+1)/(nm)] of the scaled extent
      EXPECT_NEAR(s.plane.origin.x(), -1.0 + 6.0 * (n * j + i + 0.5) / (n * m), 1e-12);
      EXPECT_TRUE(s.plane.normal.isApprox(Eigen::Vector3d::UnitX()));
    }
  }
  // neighbouring sections touch; one frame's sections are 1/m apart centre to centre
  for (int k = 1; k < n * m; ++k)
    EXPECT_NEAR(layout.slots[k].plane.origin.x() - layout.slots[k - 1].plane.origin.x(),
                layout.thickness, 1e-12);
  EXPECT_NEAR(layout.slots[n].plane.origin.x() - layout.slots[0].plane.origin.x(), 6.0 / m, 1e-12);
}

TEST(Scanimation, RadialAnglesAreThoseOfSection74AndPlanesContainTheAxis) {
  const int n = 4, m = 3;
  const auto layout = scanimation_layout(options(n, m, ScanimationArrangement::Radial, 2),
                                         box({-2, -2, 0}, {2, 2, 3}));
  ASSERT_EQ(layout.slots.size(), static_cast<size_t>(n * m));
  EXPECT_NEAR(layout.radius, std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(layout.angle_step, 2 * kPi / (n * m), 1e-12);
  EXPECT_NEAR(layout.thickness, layout.angle_step * layout.radius / 4, 1e-12);
  EXPECT_NEAR(layout.hub_radius, layout.radius / 4, 1e-12);
  for (const auto& s : layout.slots) {
    const double expected = 2 * kPi * (n * s.slice + s.frame) / (n * m);
    double angle = std::atan2(s.plane.x_axis.y(), s.plane.x_axis.x());
    if (angle < -1e-12) angle += 2 * kPi;
    EXPECT_NEAR(angle, expected, 1e-12) << s.index;
    EXPECT_NEAR(s.plane.normal.z(), 0.0, 1e-12);       // the plane contains the Z axis
    EXPECT_NEAR(s.plane.signed_distance({0, 0, 7}), 0.0, 1e-12);
    EXPECT_TRUE(s.plane.y_axis.isApprox(Eigen::Vector3d::UnitZ()));
  }
}

TEST(Scanimation, LinearFrameSectionsAreSlicesOfThatFrame) {
  const Mesh sphere = uv_sphere(1.0, 64, 48);
  const auto layout = scanimation_layout(options(2, 3, ScanimationArrangement::Linear, 2),
                                         mesh_bounds(sphere));
  const auto sections = scanimation_frame_sections(layout, 1, sphere, SliceOptions());
  ASSERT_EQ(sections.size(), 3u);
  for (int j = 0; j < 3; ++j) {
    const double h = layout.slots[2 * j + 1].plane.origin.z();
    EXPECT_NEAR(sections[j].plane.origin.z(), h, 1e-12);
    EXPECT_NEAR(sections[j].area, kPi * (1 - h * h), 0.02 * kPi * (1 - h * h));
    // the solid is exactly one slab thick
    const auto z = sections[j].solid.vertices.col(2);
    EXPECT_NEAR(z.maxCoeff() - z.minCoeff(), layout.thickness, 1e-9);
  }
}

TEST(Scanimation, RadialSectionsAreHalfPlanesBeyondTheHub) {
  const Mesh sphere = uv_sphere(1.0, 64, 48);
  const auto layout = scanimation_layout(options(3, 2, ScanimationArrangement::Radial, 2),
                                         mesh_bounds(sphere));
  const auto sections = scanimation_frame_sections(layout, 2, sphere, SliceOptions());
  ASSERT_EQ(sections.size(), 2u);
  const double r0 = layout.hub_radius;
  ASSERT_GT(r0, 0.0);
  ASSERT_LT(r0, 1.0);
  // half-disc minus the strip 0 ≤ x < r0: ∫_{r0}^{1} 2√(1−x²) dx
  const double expected = (kPi / 2) - (r0 * std::sqrt(1 - r0 * r0) + std::asin(r0));
  for (const auto& s : sections) {
    ASSERT_FALSE(s.empty());
    EXPECT_NEAR(s.area, expected, 0.02 * expected);
    for (const auto& c : s.contours)
      for (Eigen::Index p = 0; p < c.points.rows(); ++p) EXPECT_GE(c.points(p, 0), r0 - 1e-6);  // Clipper works on a 2^-30 grid
  }
  // neighbouring half-planes beyond the hub do not overlap: their gap at the hub is ≥ thickness
  EXPECT_GE(r0 * layout.angle_step, layout.thickness - 1e-12);
}

TEST(Scanimation, ImpossibleParametersAreErrors) {
  const Bounds b = box({0, 0, 0}, {1, 1, 1});
  EXPECT_THROW(scanimation_layout(options(0, 3, ScanimationArrangement::Linear, 0), b), Error);
  EXPECT_THROW(scanimation_layout(options(3, 0, ScanimationArrangement::Linear, 0), b), Error);
  EXPECT_THROW(scanimation_layout(options(3, 3, ScanimationArrangement::Linear, 3), b), Error);
  EXPECT_THROW(scanimation_layout(options(3, 3, ScanimationArrangement::Linear, 0),
                                  box({0, 0, 0}, {0, 1, 1})), Error);
  auto thick = options(3, 3, ScanimationArrangement::Radial, 2);
  thick.radial_thickness = 10.0;
  EXPECT_THROW(scanimation_layout(thick, b), Error);
  const auto layout = scanimation_layout(options(2, 2, ScanimationArrangement::Linear, 0), b);
  const Mesh cube_mesh = cube(0.5);
  EXPECT_THROW(scanimation_frame_sections(layout, 2, cube_mesh, SliceOptions()), Error);
}

}  // namespace
}  // namespace planar_sections
