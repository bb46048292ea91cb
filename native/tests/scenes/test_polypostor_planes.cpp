// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/scenes/polypostor_planes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planar_sections/errors.hpp"
#include "../shapes.hpp"

namespace planar_sections {
namespace {

using test::uv_sphere;

PolypostorPlaneOptions fast(PolypostorPlaneMode mode) {
  PolypostorPlaneOptions o;
  o.mode = mode;
  o.layer_resolution = 48;
  o.view_resolution = 40;
  return o;
}

TEST(PolypostorPlanes, ThresholdGivesTheMinimalSections) {
  const Mesh sphere = uv_sphere(1.0, 48, 24);
  const auto chosen = choose_polypostor_planes(sphere, fast(PolypostorPlaneMode::Threshold));
  ASSERT_EQ(chosen.planes.size(), chosen.mps.planes.size());
  EXPECT_EQ(chosen.planes.size(), 3u);  // Figure 4.8: a sphere's three orthogonal planes
  for (const auto& s : chosen.sources) EXPECT_EQ(s, "mps");
  ASSERT_EQ(chosen.history.size(), 1u);
  EXPECT_GT(chosen.mean_iou, 0.5);
  EXPECT_DOUBLE_EQ(chosen.history[0].mean_iou, chosen.mean_iou);
}

TEST(PolypostorPlanes, CountTakesThatManyPlanes) {
  auto o = fast(PolypostorPlaneMode::Count);
  o.count = 2;
  EXPECT_EQ(choose_polypostor_planes(uv_sphere(1.0, 48, 24), o).planes.size(), 2u);
}

TEST(PolypostorPlanes, ToleranceAddsPlanesWhileTheSilhouetteImproves) {
  const Mesh sphere = uv_sphere(1.0, 48, 24);
  auto o = fast(PolypostorPlaneMode::Tolerance);
  o.tolerance = 0.999;  // out of reach: the search runs until max_planes or no gain
  o.max_planes = 5;
  const auto chosen = choose_polypostor_planes(sphere, o);
  EXPECT_GE(chosen.planes.size(), 3u);
  EXPECT_LE(chosen.planes.size(), 5u);
  ASSERT_EQ(chosen.sources.size(), chosen.planes.size());
  for (size_t k = 1; k < chosen.history.size(); ++k) {
    EXPECT_GT(chosen.history[k].mean_iou, chosen.history[k - 1].mean_iou);  // each step gains
    EXPECT_EQ(chosen.history[k].planes, chosen.history[k - 1].planes + 1);
  }
  // the same planes, scored again, give the reported mean IoU
  const auto again = best_polypostor_depth(sphere, chosen.planes, {chosen.depth}, o);
  EXPECT_NEAR(again.second, chosen.mean_iou, 1e-12);
  // a tolerance already met stops at the minimal sections
  o.tolerance = 0.3;
  EXPECT_EQ(choose_polypostor_planes(sphere, o).planes.size(), 3u);
}

TEST(PolypostorPlanes, ImpossibleSettingsAreErrors) {
  const Mesh sphere = uv_sphere(1.0, 16, 8);
  auto o = fast(PolypostorPlaneMode::Tolerance);
  o.tolerance = 1.5;
  EXPECT_THROW(choose_polypostor_planes(sphere, o), Error);
  o = fast(PolypostorPlaneMode::Tolerance);
  o.max_planes = 0;
  EXPECT_THROW(choose_polypostor_planes(sphere, o), Error);
  o = fast(PolypostorPlaneMode::Threshold);
  o.threshold = 1e9;  // no plane weighs that much
  EXPECT_THROW(choose_polypostor_planes(sphere, o), Error);
}

}  // namespace
}  // namespace planar_sections
