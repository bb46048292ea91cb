// SPDX-License-Identifier: GPL-3.0-or-later
// Plane-space binning and coverage (thesis 4.2.1) and the greedy cover with supports (4.2.2,
// 4.3.5, 4.3.6).
#include <gtest/gtest.h>

#include <random>

#include <cmath>

#include "planar_sections/errors.hpp"
#include "planar_sections/plane_space/greedy_selection.hpp"
#include "planar_sections/plane_space/plane_space.hpp"

namespace planar_sections {
namespace {

constexpr double kDeg = M_PI / 180.0;

SpacePlane at(double theta_deg, double phi_deg, double d) {
  return plane_from_coordinates({theta_deg * kDeg, phi_deg * kDeg, d});
}

TEST(PlaneSpace, BinsEveryTwoDegreesAndTwoHundredthsWithExactPoles) {
  const PlaneSpace s;
  EXPECT_EQ(s.num_theta(), 180);
  EXPECT_EQ(s.num_phi(), 91);
  EXPECT_EQ(s.num_d(), 45);
  const std::int32_t b = s.index(10, 50, 7);
  const PlaneSpaceCoordinates c = s.coordinates(b);
  EXPECT_NEAR(c.theta, 20 * kDeg, 1e-12);
  EXPECT_NEAR(c.phi, 10 * kDeg, 1e-12);
  EXPECT_NEAR(c.d, 0.14, 1e-12);
  int t, p, d;
  s.unpack(b, t, p, d);
  EXPECT_EQ(t, 10);
  EXPECT_EQ(p, 50);
  EXPECT_EQ(d, 7);
  for (int ti = 0; ti < s.num_theta(); ++ti) {
    EXPECT_EQ(s.plane(s.index(ti, 90, 3)).normal, Eigen::Vector3d::UnitZ());
    EXPECT_EQ(s.plane(s.index(ti, 0, 3)).normal, -Eigen::Vector3d::UnitZ());
  }
  PlaneSpaceOptions bad;
  bad.d_step = 0.0;
  EXPECT_THROW(PlaneSpace{bad}, Error);
}

// The sparse coverage lists equal a brute-force evaluation over every bin.
void expect_matches_brute_force(const PlaneSpace& s, const Feature& f) {
  const auto list = s.coverage(f);
  std::size_t k = 0;
  const double r = s.options().influence_radius;
  for (std::int32_t b = 0; b < s.size(); ++b) {
    const double c = feature_coverage(f, s.plane(b), r);
    if (k < list.size() && list[k].bin == b) {
      EXPECT_NEAR(list[k].coverage, c, 1e-6) << f.label << " bin " << b;
      ++k;
    } else {
      EXPECT_EQ(c, 0.0) << f.label << " bin " << b << " missing";
    }
  }
  EXPECT_EQ(k, list.size());
}

TEST(PlaneSpace, CoverageOfEachFormMatchesBruteForce) {
  PlaneSpaceOptions o;
  o.theta_step_deg = o.phi_step_deg = 4.0;
  o.d_step = 0.04;
  const PlaneSpace s(o);
  expect_matches_brute_force(s, point_feature(FeatureType::SymmetryPlane, at(33, 21, 0.05), 1, "point"));
  expect_matches_brute_force(s, point_feature(FeatureType::SymmetryPlane, at(0, 89, 0.3), 1, "polar point"));
  expect_matches_brute_force(
      s, capsule_feature(FeatureType::GlobalPca, at(100, -30, 0).normal, -0.2, 0.3, 1, "capsule"));
  expect_matches_brute_force(s, spindle_feature(FeatureType::GlobalPca, {0.1, -0.2, 0.0},
                                                {0.3, 0.2, 0.1}, 1, "spindle"));
}

// Spindle coverage is computed per bin direction (two 1D searches, then O(1) per d); it must
// equal Eq. 4.1's exact spindle distance (feature_distance) on many axes: through the origin,
// far from it, along Z (the pole rows), along X, short and long.
TEST(PlaneSpace, SpindleCoverageMatchesTheExactDistanceOnManyAxes) {
  PlaneSpaceOptions o;
  o.theta_step_deg = o.phi_step_deg = 4.0;
  o.d_step = 0.04;
  const PlaneSpace s(o);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> axes = {
      {{0, 0, -0.4}, {0, 0, 0.4}},         {{0.3, 0.2, -0.1}, {0.3, 0.2, 0.3}},
      {{-0.5, 0.1, 0.05}, {0.5, 0.1, 0.05}}, {{0.0, 0.0, 0.0}, {0.01, 0.02, 0.0}},
      {{0.45, 0.45, 0.45}, {0.5, 0.5, 0.4}}};
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    axes.emplace_back(a, b);
  }
  for (std::size_t i = 0; i < axes.size(); ++i) {
    expect_matches_brute_force(s, spindle_feature(FeatureType::Ridge, axes[i].first,
                                                  axes[i].second, 1,
                                                  "spindle " + std::to_string(i)));
  }
}

TEST(PlaneSpace, PointFeatureOnABinCentreCoversItFullyAndNearPolesCoversTheRow) {
  const PlaneSpace s;
  const Feature f = point_feature(FeatureType::SymmetryPlane, at(40, 20, 0.3), 1.0, "p");
  const auto list = s.coverage(f);
  const std::int32_t centre = s.index(20, 55, 15);
  bool found = false;
  for (const BinCoverage& c : list) {
    if (c.bin == centre) {
      found = true;
      EXPECT_NEAR(c.coverage, 1.0, 1e-6);
    }
    EXPECT_LE(c.coverage, 1.0f);
  }
  EXPECT_TRUE(found);
  // A horizontal plane lies on the pole: every θ of the pole row, same coverage.
  const auto pole = s.coverage(point_feature(FeatureType::SymmetryPlane, at(0, 90, 0.2), 1, "z"));
  int row = 0;
  for (const BinCoverage& c : pole) {
    int t, p, d;
    s.unpack(c.bin, t, p, d);
    if (p == 90 && d == 10) {
      ++row;
      EXPECT_NEAR(c.coverage, 1.0, 1e-6);
    }
  }
  EXPECT_EQ(row, 180);
  // The feature volume is larger near the pole than at the equator (4.5).
  EXPECT_GT(pole.size(), list.size());
}

TEST(GreedySelection, CoversFeaturesOnceAndRespectsTheThreshold) {
  const PlaneSpace s;
  std::vector<Feature> f;
  f.push_back(capsule_feature(FeatureType::GlobalAxis, Eigen::Vector3d::UnitX(), -0.5, 0.5, 1, "X"));
  f.push_back(point_feature(FeatureType::SymmetryPlane, at(0, 0, 0.2), 1, "sym"));
  f.push_back(point_feature(FeatureType::SymmetryPlane, at(90, 0, 0.1), 0.5, "weak"));
  const SelectionResult r = select_planes(s, f);
  ASSERT_EQ(r.planes.size(), 1u);  // X at d = 0.2 weighs 2; "weak" 0.5 stays below 1
  EXPECT_NEAR(r.planes[0].weight, 2.0, 1e-6);
  EXPECT_NEAR(r.planes[0].coordinates.d, 0.2, 1e-12);
  ASSERT_EQ(r.planes[0].covered.size(), 2u);
  EXPECT_EQ(r.planes[0].covered[0].feature, 0);
  EXPECT_EQ(r.planes[0].covered[1].feature, 1);
  // A lower threshold takes "weak" too; a target count ignores the threshold.
  SelectionOptions o;
  o.threshold = 0.4;
  EXPECT_EQ(select_planes(s, f, o).planes.size(), 2u);
  o.threshold = 100.0;
  o.target_planes = 2;
  EXPECT_EQ(select_planes(s, f, o).planes.size(), 2u);
  o.target_planes = 5;  // only three features: no weight left after the second plane
  EXPECT_EQ(select_planes(s, f, o).planes.size(), 2u);
  o.target_planes = -1;
  EXPECT_THROW(select_planes(s, f, o), Error);
}

TEST(GreedySelection, CapsuleTiesGoToTheModelCentre) {
  const PlaneSpace s;
  const Feature f = capsule_feature(FeatureType::GlobalAxis, Eigen::Vector3d::UnitY(), -0.5, 0.5, 1, "Y");
  const SelectionResult r = select_planes(s, {f});
  ASSERT_EQ(r.planes.size(), 1u);
  EXPECT_EQ(r.planes[0].coordinates.d, 0.0);
  EXPECT_NEAR(std::abs(r.planes[0].plane.normal.y()), 1.0, 1e-12);
}

TEST(GreedySelection, SpindleGetsAPerpendicularSupport) {
  const PlaneSpace s;
  std::vector<Feature> f;
  f.push_back(spindle_feature(FeatureType::GlobalPca, {0, 0, -0.4}, {0, 0, 0.4}, 1, "axis Z"));
  f.push_back(capsule_feature(FeatureType::GlobalAxis, Eigen::Vector3d::UnitX(), -0.5, 0.5, 1, "X"));
  const SelectionResult r = select_planes(s, f);
  ASSERT_EQ(r.planes.size(), 2u);
  EXPECT_NEAR(std::abs(r.planes[0].plane.normal.x()), 1.0, 1e-12);
  ASSERT_EQ(r.planes[0].supports_added.size(), 1u);
  const Feature& support = r.features[r.planes[0].supports_added[0]];
  EXPECT_EQ(support.type, FeatureType::PerpendicularSupport);
  EXPECT_EQ(support.source, 0);
  EXPECT_NEAR(std::abs(support.normal.y()), 1.0, 1e-12);
  // The second plane is the support: perpendicular to the first and containing the axis.
  EXPECT_NEAR(r.planes[0].plane.normal.dot(r.planes[1].plane.normal), 0.0, 1e-12);
  EXPECT_NEAR(r.planes[1].plane.d, 0.0, 1e-12);
  EXPECT_EQ(r.planes[1].covered[0].feature, r.planes[0].supports_added[0]);
  // Switched off, the spindle is covered by the first plane and nothing else is chosen.
  SelectionOptions o;
  o.perpendicular_supports = false;
  EXPECT_EQ(select_planes(s, f, o).planes.size(), 1u);
}

TEST(GreedySelection, PlaneAtAnAngleToASymmetryPlaneGetsItsMirror) {
  const PlaneSpace s;
  std::vector<Feature> f;
  f.push_back(point_feature(FeatureType::SymmetryPlane, at(0, 0, 0.0), 1, "symmetry X"));
  f.push_back(point_feature(FeatureType::GlobalPca, at(30, 0, 0.2), 2, "strong"));
  const SelectionResult r = select_planes(s, f);
  ASSERT_EQ(r.planes.size(), 3u);
  EXPECT_NEAR(r.planes[0].weight, 2.0, 1e-6);
  ASSERT_EQ(r.planes[0].supports_added.size(), 1u);
  const Feature& mirror = r.features[r.planes[0].supports_added[0]];
  EXPECT_EQ(mirror.type, FeatureType::SymmetricSupport);
  EXPECT_LT(plane_distance({mirror.normal, mirror.d}, at(150, 0, 0.2)), 1e-9);
  bool chosen = false;
  for (const SelectedPlane& p : r.planes) chosen |= plane_distance(p.plane, at(150, 0, 0.2)) < 1e-9;
  EXPECT_TRUE(chosen);
  // A plane perpendicular to the symmetry plane makes no support.
  std::vector<Feature> g = {f[0], point_feature(FeatureType::GlobalPca, at(90, 0, 0.2), 2, "perp")};
  const SelectionResult q = select_planes(s, g);
  for (const SelectedPlane& p : q.planes) EXPECT_TRUE(p.supports_added.empty());
}

TEST(GreedySelection, SegmentCoverageAddsAPlaneForAnUncutSegment) {
  const PlaneSpace s;
  std::vector<Feature> f;
  f.push_back(capsule_feature(FeatureType::GlobalAxis, Eigen::Vector3d::UnitX(), -0.5, 0.5, 1, "X"));
  f.push_back(point_feature(FeatureType::SegmentPca, at(90, 0, 0.3), 0.5, "weak plane y = 0.3"));
  Vertices a(2, 3), b(2, 3);
  a << -0.1, 0, 0, 0.1, 0, 0;        // cut by x = 0
  b << 0.3, 0.25, 0, 0.4, 0.35, 0;   // not cut by x = 0, cut by y = 0.3
  SelectionOptions o;
  ASSERT_EQ(select_planes(s, f, o).planes.size(), 1u);
  o.cover_segments = {a, b};
  const SelectionResult r = select_planes(s, f, o);
  ASSERT_EQ(r.planes.size(), 2u);
  EXPECT_EQ(r.planes[0].segment, -1);
  EXPECT_EQ(r.planes[1].segment, 1);
  EXPECT_NEAR(r.planes[0].plane.d, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(r.planes[1].plane.normal.y()), 1.0, 1e-12);
  EXPECT_NEAR(r.planes[1].plane.d, 0.3, 1e-12);
  EXPECT_NEAR(r.planes[1].weight, 0.5, 1e-6);
  // Nothing left to cut: no extra plane.
  o.cover_segments = {a};
  EXPECT_EQ(select_planes(s, f, o).planes.size(), 1u);
}

}  // namespace
}  // namespace planar_sections
