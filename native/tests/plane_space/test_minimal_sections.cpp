// SPDX-License-Identifier: GPL-3.0-or-later
// The whole MPS pipeline (thesis Chapter 4): the sphere of Figure 4.8, symmetry, invariance
// (4.5, Figure 4.12) and persistence (Figure 4.10).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "../features/mps_shapes.hpp"
#include "planar_sections/errors.hpp"
#include "planar_sections/progress.hpp"
#include "planar_sections/plane_space/minimal_sections.hpp"

namespace planar_sections {
namespace {

using namespace test;

std::vector<SpacePlane> normalized_planes(const MpsResult& r) {
  std::vector<SpacePlane> out;
  for (const MpsPlane& p : r.planes) out.push_back(p.normalized);
  return out;
}

double nearest(const SpacePlane& p, const std::vector<SpacePlane>& set) {
  double best = 1e9;
  for (const SpacePlane& q : set) best = std::min(best, plane_distance(p, q));
  return best;
}

TEST(MinimalSections, SphereGivesThreeOrthogonalPlanesThroughItsCentre) {
  const Eigen::Vector3d c(0.3, -1.0, 2.0);
  const MpsResult r = generate_minimal_sections(uv_sphere(1.5, 48, 24, c));
  ASSERT_EQ(r.planes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(r.planes[i].plane.signed_distance(c)), 0.02 * 1.5);
    EXPECT_LT(r.planes[i].normalized.d, 0.01);
    for (std::size_t j = i + 1; j < 3; ++j) {
      EXPECT_NEAR(r.planes[i].plane.normal.dot(r.planes[j].plane.normal), 0.0, 1e-6);
    }
    EXPECT_GE(r.planes[i].bin_weight, 1.0);
  }
}

TEST(MinimalSections, EachPlaneExplainsItsBinWeight) {
  const MpsResult r = generate_minimal_sections(box({1.0, 0.6, 0.3}));
  ASSERT_FALSE(r.planes.empty());
  for (const MpsPlane& p : r.planes) {
    double sum = 0.0;
    for (const CoveredFeature& c : p.covered) {
      ASSERT_GE(c.feature, 0);
      ASSERT_LT(c.feature, static_cast<int>(r.features.size()));
      sum += r.features[c.feature].weight * c.coverage;
      EXPECT_GT(c.coverage, 0.0);
      EXPECT_LE(c.coverage, 1.0);
    }
    EXPECT_NEAR(sum, p.bin_weight, 1e-5);
    EXPECT_GE(p.bin_weight, 1.0);
    EXPECT_GT(p.area, 0.0);
  }
  // Every feature is covered at most once.
  std::vector<int> count(r.features.size(), 0);
  for (const MpsPlane& p : r.planes) for (const CoveredFeature& c : p.covered) ++count[c.feature];
  for (int n : count) EXPECT_LE(n, 1);
  EXPECT_EQ(r.weight_map.size(), static_cast<std::size_t>(r.map_theta * r.map_phi));
}

TEST(MinimalSections, TargetCountAndBadOptions) {
  MpsOptions o;
  o.selection.target_planes = 2;
  EXPECT_EQ(generate_minimal_sections(box({1.0, 0.6, 0.3}), o).planes.size(), 2u);
  o.plane_space.influence_radius = -1.0;
  try {
    generate_minimal_sections(box({1.0, 0.6, 0.3}), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
}

TEST(MinimalSections, MirroredModelHasItsSymmetryPlaneSelected) {
  if (!have_data_mesh("cow")) GTEST_SKIP() << "run scripts/fetch-meshes.sh";
  const Mesh cow = read_mesh(data_mesh("cow"));
  double x = 0.0;
  // Overlapping halves, so the symmetry plane cuts the model.
  const double length = cow.vertices.col(0).maxCoeff() - cow.vertices.col(0).minCoeff();
  const Mesh pair = mirrored_pair(cow, -0.2 * length, &x);
  const MpsResult r = generate_minimal_sections(pair);
  ASSERT_FALSE(r.symmetries.empty());
  const SpacePlane truth = r.normalization.to_normalized(
      Plane::from_normal({x, 0, 0}, Eigen::Vector3d::UnitX()));
  EXPECT_LT(plane_distance(r.symmetries[0].plane, truth), 0.02);
  EXPECT_GT(r.symmetries[0].score, 0.8);
  bool selected = false;
  for (const MpsPlane& p : r.planes) {
    if (plane_distance(p.normalized, truth) < 0.05) {
      selected = true;
      bool covers_symmetry = false;
      for (const CoveredFeature& c : p.covered) {
        covers_symmetry |= r.features[c.feature].type == FeatureType::SymmetryPlane;
      }
      EXPECT_TRUE(covers_symmetry);
    }
  }
  EXPECT_TRUE(selected);
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(MinimalSections, ProgressRisesToOneThroughTheStages) {
  MpsOptions o;
  o.progress = std::make_shared<Progress>();
  std::vector<std::pair<std::string, double>> seen;
  std::atomic<bool> running{true};
  std::thread watcher([&] {
    while (running) {
      seen.emplace_back(o.progress->stage(), o.progress->fraction());
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  const MpsResult r = generate_minimal_sections(box({1.0, 0.6, 0.3}), o);
  running = false;
  watcher.join();
  EXPECT_FALSE(r.planes.empty());
  EXPECT_EQ(o.progress->stage(), "done");
  EXPECT_EQ(o.progress->fraction(), 1.0);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i].second, seen[i - 1].second);
  // The same planes as without progress.
  o.progress.reset();
  const MpsResult plain = generate_minimal_sections(box({1.0, 0.6, 0.3}), o);
  ASSERT_EQ(plain.planes.size(), r.planes.size());
  for (std::size_t i = 0; i < r.planes.size(); ++i) {
    EXPECT_LT(plane_distance(plain.planes[i].normalized, r.planes[i].normalized), 1e-12);
  }
}

TEST(MinimalSections, CancelledRunStopsQuicklyWithCancelled) {
  // Cancelled before it starts: nothing is computed.
  MpsOptions o;
  o.progress = std::make_shared<Progress>();
  o.progress->cancel();
  const Mesh sphere = icosphere(1.0, 6);  // 81,920 faces
  auto t0 = std::chrono::steady_clock::now();
  try {
    generate_minimal_sections(sphere, o);
    FAIL() << "a cancelled run returned";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Cancelled);
  }
  EXPECT_LT(seconds(t0), 0.5);

  // Cancelled from another thread in the middle of the ridge fit (a long stage; the symmetry
  // detectors, which are polled only before and after, are off so that it starts at once).
  o.progress = std::make_shared<Progress>();
  o.features.ridges = true;
  o.features.symmetry_planes = o.features.symmetry_axes = false;
  std::shared_ptr<Progress> progress = o.progress;
  std::chrono::steady_clock::time_point cancelled_at{};
  std::string stage_at_cancel;
  std::thread canceller([&] {
    while (progress->stage() != "features" && progress->stage() != "done") {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    stage_at_cancel = progress->stage();
    cancelled_at = std::chrono::steady_clock::now();
    progress->cancel();
  });
  t0 = std::chrono::steady_clock::now();
  bool threw = false;
  try {
    generate_minimal_sections(sphere, o);
  } catch (const Error& e) {
    threw = e.code() == ErrorCode::Cancelled;
  }
  const auto stopped_at = std::chrono::steady_clock::now();
  canceller.join();
  ASSERT_NE(stage_at_cancel, "done") << "the run ended before the cancel (too fast a machine)";
  EXPECT_TRUE(threw);
  EXPECT_LT(std::chrono::duration<double>(stopped_at - cancelled_at).count(), 0.5);
}

class CgalModel : public ::testing::TestWithParam<const char*> {};

TEST_P(CgalModel, SamePlanesWhenScaledAndTranslated) {
  if (!have_data_mesh(GetParam())) GTEST_SKIP() << "run scripts/fetch-meshes.sh";
  const Mesh m = read_mesh(data_mesh(GetParam()));
  const std::vector<SpacePlane> base = normalized_planes(generate_minimal_sections(m));
  ASSERT_GE(base.size(), 2u);
  for (double s : {0.1, 10.0}) {
    const Mesh t = transformed(m, Eigen::Matrix3d::Identity() * s, {3.0, -7.0, 0.5});
    const std::vector<SpacePlane> got = normalized_planes(generate_minimal_sections(t));
    ASSERT_EQ(got.size(), base.size()) << "scale " << s;
    for (std::size_t i = 0; i < base.size(); ++i) {
      EXPECT_LT(plane_distance(got[i], base[i]), 1e-6) << "scale " << s << " plane " << i;
    }
  }
}

TEST_P(CgalModel, RotatedModelWithoutGlobalAxesGivesRotatedPlanes) {
  if (!have_data_mesh(GetParam())) GTEST_SKIP() << "run scripts/fetch-meshes.sh";
  const Mesh m = read_mesh(data_mesh(GetParam()));
  MpsOptions o;
  o.features.global_axes = false;
  o.selection.threshold = 0.5;  // the global axes' weight is gone
  const std::vector<SpacePlane> base = normalized_planes(generate_minimal_sections(m, o));
  ASSERT_FALSE(base.empty());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::vector<SpacePlane> got = normalized_planes(generate_minimal_sections(transformed(m, R), o));
  ASSERT_EQ(got.size(), base.size());
  for (std::size_t i = 0; i < base.size(); ++i) {
    const SpacePlane rotated{R * base[i].normal, base[i].d};
    EXPECT_LT(nearest(rotated, got), 0.02) << "plane " << i;
  }
}

TEST_P(CgalModel, PersistsUnderVertexNoise) {
  if (!have_data_mesh(GetParam())) GTEST_SKIP() << "run scripts/fetch-meshes.sh";
  const Mesh m = normalize_to_unit_cube(read_mesh(data_mesh(GetParam()))).mesh;
  const std::vector<SpacePlane> base = normalized_planes(generate_minimal_sections(m));
  ASSERT_FALSE(base.empty());
  for (unsigned seed : {1u, 2u}) {
    const std::vector<SpacePlane> noisy =
        normalized_planes(generate_minimal_sections(with_noise(m, 0.005, seed)));
    int kept = 0;
    for (const SpacePlane& p : base) kept += nearest(p, noisy) < 0.1 ? 1 : 0;
    EXPECT_GE(kept, 0.8 * base.size()) << "seed " << seed << ": " << kept << " of " << base.size();
  }
}

INSTANTIATE_TEST_SUITE_P(Meshes, CgalModel, ::testing::Values("cow", "camel", "elephant", "bunny00"));

}  // namespace
}  // namespace planar_sections
