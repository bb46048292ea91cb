// SPDX-License-Identifier: GPL-3.0-or-later
// Shape features (thesis 4.3), their plane-space forms and distances (4.2.1), normalisation (4.5).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "mps_shapes.hpp"
#include "planar_sections/errors.hpp"
#include "planar_sections/features/extract_features.hpp"
#include "planar_sections/features/normalization.hpp"
#include "planar_sections/features/rotational_symmetry.hpp"
#include "planar_sections/features/segmentation.hpp"

namespace planar_sections {
namespace {

using namespace test;
constexpr double kDeg = M_PI / 180.0;

TEST(Normalization, CentresAndScalesToTheUnitCube) {
  const Mesh m = transformed(box({2.0, 1.0, 0.5}), Eigen::Matrix3d::Identity() * 3.0, {5, -2, 7});
  const UnitCubeNormalization n = normalize_to_unit_cube(m);
  const Bounds b = mesh_bounds(n.mesh);
  EXPECT_NEAR(b.extent().maxCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(b.center().norm(), 0.0, 1e-12);
  EXPECT_NEAR(b.extent().y(), 0.5, 1e-12);
  // Planes go back and forth.
  const SpacePlane p = canonical({Eigen::Vector3d(1, 2, 2).normalized(), 0.3});
  const Plane model = n.to_model(p);
  const SpacePlane back = n.to_normalized(model);
  EXPECT_LT(plane_distance(p, back), 1e-12);
  // A vertex on the normalised plane maps to a model point on the model plane.
  const Eigen::Vector3d x = p.d * p.normal + Eigen::Vector3d(2, -1, 0).normalized().cross(p.normal) * 0.1;
  EXPECT_NEAR(model.signed_distance(n.to_model(x)), 0.0, 1e-12);
}

TEST(Normalization, RejectsAPointModel) {
  Mesh m = cube(1.0);
  m.vertices.setConstant(2.0);
  try {
    normalize_to_unit_cube(m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
}

TEST(PlaneCoordinates, RoundTripPolesAndUnorientedDistance) {
  for (double theta : {0.0, 0.3, 2.0, 4.0, 6.2}) {
    for (double phi : {-1.2, -0.4, 0.0, 0.7, 1.5}) {
      const PlaneSpaceCoordinates c{theta, phi, 0.25};
      const PlaneSpaceCoordinates back = plane_space_coordinates(plane_from_coordinates(c));
      EXPECT_NEAR(back.theta, theta, 1e-12);
      EXPECT_NEAR(back.phi, phi, 1e-12);
      EXPECT_NEAR(back.d, 0.25, 1e-12);
    }
  }
  // Negative d flips the normal.
  const PlaneSpaceCoordinates f = plane_space_coordinates({Eigen::Vector3d::UnitX(), -0.2});
  EXPECT_NEAR(f.theta, M_PI, 1e-12);
  EXPECT_NEAR(f.d, 0.2, 1e-12);
  // Every θ at a pole is the same plane.
  EXPECT_LT(plane_distance(plane_from_coordinates({0.0, M_PI / 2, 0.1}),
                           plane_from_coordinates({2.5, M_PI / 2, 0.1})), 1e-12);
  // Eq. 4.1: angle + |Δd|.
  const SpacePlane a{Eigen::Vector3d::UnitZ(), 0.3};
  const SpacePlane b{Eigen::Vector3d(std::sin(0.05), 0, std::cos(0.05)), 0.33};
  EXPECT_NEAR(plane_distance(a, b), 0.05 + 0.03, 1e-12);
  // (n, d) and (−n, −d) are the same plane; at d = 0, n and −n too.
  EXPECT_NEAR(plane_distance(a, {-a.normal, -a.d}), 0.0, 1e-12);
  EXPECT_NEAR(plane_distance({a.normal, 0.0}, {-a.normal, 0.0}), 0.0, 1e-12);
  // Two parallel planes on either side of the origin: 0.02 apart, not π.
  EXPECT_NEAR(plane_distance({a.normal, 0.01}, {-a.normal, 0.01}), 0.02, 1e-12);
}

TEST(FeatureForms, PointCapsuleAndSpindleDistances) {
  const double r = 0.1;
  const Feature point = point_feature(FeatureType::SymmetryPlane, {Eigen::Vector3d::UnitX(), 0.2},
                                      1.0, "p");
  EXPECT_NEAR(feature_coverage(point, {Eigen::Vector3d::UnitX(), 0.2}, r), 1.0, 1e-12);
  EXPECT_NEAR(feature_coverage(point, {Eigen::Vector3d::UnitX(), 0.25}, r), 0.5, 1e-12);
  EXPECT_EQ(feature_coverage(point, {Eigen::Vector3d::UnitX(), 0.31}, r), 0.0);

  // Capsule: any d in range costs nothing, outside it the excess.
  const Feature capsule = capsule_feature(FeatureType::GlobalAxis, Eigen::Vector3d::UnitZ(), -0.3,
                                          0.4, 1.0, "c");
  for (double d : {0.0, 0.2, 0.4}) {
    EXPECT_NEAR(feature_distance(capsule, {Eigen::Vector3d::UnitZ(), d}), 0.0, 1e-12);
    EXPECT_NEAR(feature_distance(capsule, {-Eigen::Vector3d::UnitZ(), d * 0.75}), 0.0, 1e-12);
  }
  EXPECT_NEAR(feature_distance(capsule, {Eigen::Vector3d::UnitZ(), 0.45}), 0.05, 1e-12);
  EXPECT_NEAR(feature_distance(capsule, {-Eigen::Vector3d::UnitZ(), 0.35}), 0.05, 1e-12);
  const Eigen::Vector3d tilted(std::sin(0.04), 0, std::cos(0.04));
  EXPECT_NEAR(feature_distance(capsule, {tilted, 0.1}), 0.04, 1e-12);

  // Spindle along Z through (0.1, 0, 0): the planes containing it.
  const Feature spindle = spindle_feature(FeatureType::GlobalPca, {0.1, 0, -0.4}, {0.1, 0, 0.4},
                                          1.0, "s");
  EXPECT_NEAR(feature_distance(spindle, {Eigen::Vector3d::UnitX(), 0.1}), 0.0, 1e-9);
  EXPECT_NEAR(feature_distance(spindle, {Eigen::Vector3d::UnitY(), 0.0}), 0.0, 1e-9);
  EXPECT_NEAR(feature_distance(spindle, {-Eigen::Vector3d::UnitX(), 0.1}), 0.2, 1e-9);
  const Eigen::Vector3d diag = Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_NEAR(feature_distance(spindle, {diag, diag.dot(Eigen::Vector3d(0.1, 0, 0))}), 0.0, 1e-9);
  // A plane tilted by a out of the family, through the axis midpoint: distance a.
  const double a = 0.03;
  const Eigen::Vector3d n(0, std::cos(a), std::sin(a));
  EXPECT_NEAR(feature_distance(spindle, {n, 0.0}), a, 1e-6);
  // Perpendicular to the axis: far.
  EXPECT_GT(feature_distance(spindle, {Eigen::Vector3d::UnitZ(), 0.0}), 1.5);
  // The true minimum over the family, not just the angular projection: a brute-force check.
  const SpacePlane probe{Eigen::Vector3d(0.9, 0.3, 0.05).normalized(), 0.2};
  double brute = 1e9;
  for (int i = 0; i < 200000; ++i) {
    const double psi = 2.0 * M_PI * i / 200000;
    const Eigen::Vector3d m(std::cos(psi), std::sin(psi), 0.0);
    brute = std::min(brute, plane_distance({m, m.dot(Eigen::Vector3d(0.1, 0, 0))}, probe));
  }
  EXPECT_NEAR(feature_distance(spindle, probe), brute, 1e-6);
}

TEST(PrincipalAxes, LongCylinderGivesOneSpindleAlongItsAxis) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  const Mesh m = normalize_to_unit_cube(transformed(cylinder(0.1, 1.0, 48), R)).mesh;
  const PrincipalAxes pa = principal_axes(m);
  EXPECT_GT(pa.eigenvalues(0), 5.0 * pa.eigenvalues(1));
  EXPECT_NEAR(std::abs(pa.axes.col(0).dot(R.col(2))), 1.0, 1e-9);
  const auto f = pca_features(m, pa, {}, 1.0);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].form, FeatureForm::Spindle);
  EXPECT_NEAR(std::abs(f[0].axis_direction().dot(R.col(2))), 1.0, 1e-9);
  // The spindle spans the cylinder's length.
  const double length = (f[0].axis_end - f[0].axis_start).norm();
  const double scale = normalize_to_unit_cube(transformed(cylinder(0.1, 1.0, 48), R)).scale;
  EXPECT_NEAR(length, 2.0 * scale, 1e-9);
}

TEST(PrincipalAxes, PlateGivesOneCapsuleNormalToIt) {
  const Mesh m = normalize_to_unit_cube(box({1.0, 0.9, 0.05})).mesh;
  const PrincipalAxes pa = principal_axes(m);
  const auto f = pca_features(m, pa, {}, 1.0);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].form, FeatureForm::Capsule);
  EXPECT_NEAR(std::abs(f[0].normal.z()), 1.0, 1e-9);
  EXPECT_NEAR(f[0].d_min, -0.025, 1e-9);
  EXPECT_NEAR(f[0].d_max, 0.025, 1e-9);
}

TEST(PrincipalAxes, SphereGivesThreeWorldAlignedCapsules) {
  const Mesh m = normalize_to_unit_cube(icosphere(1.0, 4)).mesh;
  const PrincipalAxes pa = principal_axes(m);
  EXPECT_NEAR(pa.eigenvalues(0), pa.eigenvalues(2), 1e-3 * pa.eigenvalues(0));
  const auto f = pca_features(m, pa, {}, 1.0);
  ASSERT_EQ(f.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(f[i].form, FeatureForm::Capsule);
    EXPECT_NEAR(f[i].normal.cwiseAbs().maxCoeff(), 1.0, 1e-12);
  }
  // Surface centroid and variance of a unit-diameter sphere: r²/3 per axis.
  EXPECT_NEAR(pa.centroid.norm(), 0.0, 1e-9);
  EXPECT_NEAR(pa.eigenvalues(1), 0.25 / 3.0, 2e-3);
}

TEST(GlobalAxes, CapsulesSpanTheModelExtent) {
  const Mesh m = normalize_to_unit_cube(box({1.0, 0.5, 0.25})).mesh;
  const auto f = global_axis_features(m, 2.0);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_NEAR(f[1].d_min, -0.25, 1e-12);
  EXPECT_NEAR(f[1].d_max, 0.25, 1e-12);
  EXPECT_NEAR(f[2].normal.z(), 1.0, 1e-12);
  EXPECT_EQ(f[0].weight, 2.0);
}

TEST(ReflectiveSymmetry, MirroredCgalMeshHasItsPlaneFoundWithAGoodScore) {
  if (!have_data_mesh("bunny00")) GTEST_SKIP() << "run scripts/fetch-meshes.sh";
  const Mesh bunny = read_mesh(data_mesh("bunny00"));
  double x = 0.0;
  // Rotate the pair so the plane is no world plane.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  const Mesh pair = transformed(mirrored_pair(bunny, 0.0, &x), R);
  const UnitCubeNormalization n = normalize_to_unit_cube(pair);
  const Plane truth = Plane::from_normal(R * Eigen::Vector3d(x, 0, 0), R.col(0));
  const SpacePlane expected = n.to_normalized(truth);
  const FeatureSet set = extract_features(n.mesh);
  ASSERT_FALSE(set.symmetries.empty());
  EXPECT_LT(plane_distance(set.symmetries[0].plane, expected), 0.02);
  EXPECT_GT(set.symmetries[0].score, 0.8);
  EXPECT_LT(mirrored_mean_distance(n.mesh, expected), 0.002);
  // The bunny alone is not symmetric.
  const UnitCubeNormalization alone = normalize_to_unit_cube(bunny);
  for (const SymmetryPlane& s : extract_features(alone.mesh).symmetries) {
    ADD_FAILURE() << "unexpected symmetry " << s.source << " score " << s.score;
  }
}

TEST(ReflectiveSymmetry, BoxHasItsThreeMidPlanes) {
  const Mesh m = normalize_to_unit_cube(box({1.0, 0.7, 0.4})).mesh;
  const auto s = detect_reflective_symmetries(m, principal_axes(m));
  ASSERT_EQ(s.size(), 3u);
  for (const SymmetryPlane& p : s) {
    EXPECT_NEAR(p.score, 1.0, 1e-6);
    EXPECT_NEAR(p.plane.d, 0.0, 1e-9);
  }
  // A plane off the middle is not a symmetry.
  EXPECT_GT(mirrored_mean_distance(m, {Eigen::Vector3d::UnitX(), 0.1}), 0.04);
}

// The symmetry planes among `found` within 0.05 (Eq. 4.1) of `truth`.
std::vector<SymmetryPlane> near_plane(const std::vector<SymmetryPlane>& found,
                                      const SpacePlane& truth) {
  std::vector<SymmetryPlane> out;
  for (const SymmetryPlane& s : found) {
    if (plane_distance(s.plane, truth) < 0.05) out.push_back(s);
  }
  return out;
}

TEST(ReflectiveSymmetry, VotingFindsTheFourMirrorPlanesOfATurnedSquarePrism) {
  // Equal eigenvalues across the axis: the PCA basis there is the world's (4.3.1), so with the
  // prism turned 20° about Z only its Z mid-plane is a principal or axis plane. Its four
  // vertical mirror planes (two through the faces, two diagonal) come from voting alone.
  const double turn = 20.0 * kDeg;
  const Mesh m = normalize_to_unit_cube(
      transformed(box({0.5, 0.5, 1.0}), Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix())).mesh;
  const PrincipalAxes axes = principal_axes(m);
  SymmetryOptions pca_only;
  pca_only.voting = false;
  const auto without = detect_reflective_symmetries(m, axes, pca_only);
  const auto with = detect_reflective_symmetries(m, axes);
  ASSERT_EQ(without.size(), 1u);
  EXPECT_NEAR(std::abs(without[0].plane.normal.z()), 1.0, 1e-6);
  EXPECT_EQ(with.size(), 5u);
  for (int k = 0; k < 4; ++k) {
    const double a = turn + k * 45.0 * kDeg;
    const SpacePlane truth{Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), 0.0};
    EXPECT_TRUE(near_plane(without, truth).empty()) << "PCA found plane " << k;
    const auto found = near_plane(with, truth);
    ASSERT_EQ(found.size(), 1u) << "plane at " << a / kDeg << "°";
    EXPECT_EQ(found[0].source, "voting");
    EXPECT_GT(found[0].score, 0.9);
    EXPECT_LT(plane_distance(found[0].plane, truth), 0.01);
  }
  // Unturned, PCA gives the face planes and voting adds the diagonals.
  const Mesh upright = normalize_to_unit_cube(box({0.5, 0.5, 1.0})).mesh;
  int voted = 0;
  for (const SymmetryPlane& s : detect_reflective_symmetries(upright, principal_axes(upright))) {
    if (s.source != "voting") continue;
    ++voted;
    EXPECT_NEAR(std::abs(s.plane.normal.x()), std::sqrt(0.5), 0.01);
    EXPECT_NEAR(std::abs(s.plane.normal.y()), std::sqrt(0.5), 0.01);
  }
  EXPECT_EQ(voted, 2);
}

TEST(ReflectiveSymmetry, VotingFindsThePlaneAnAsymmetricAppendageHidesFromThePca) {
  // A slab symmetric about x = 0 with a small block on its +Y face at x = 0.7: the block tilts
  // the principal axes about 8° off the slab's (beyond the ±4° polish), and the model is turned
  // so that no world plane is near it either. The body is still mirror symmetric: score > 0.9.
  const Mesh body = box({1.0, 0.9, 0.5});
  const Mesh block = transformed(box({0.1, 0.1, 0.1}), Eigen::Matrix3d::Identity(), {0.7, 1.0, 0.0});
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  const UnitCubeNormalization n = normalize_to_unit_cube(transformed(join(body, block), R));
  const SpacePlane truth = n.to_normalized(Plane::from_normal(Eigen::Vector3d::Zero(), R.col(0)));
  const PrincipalAxes axes = principal_axes(n.mesh);
  EXPECT_GT(std::acos(std::abs(axes.axes.col(0).dot(truth.normal))), 6.0 * kDeg);  // tilted
  SymmetryOptions pca_only;
  pca_only.voting = false;
  EXPECT_TRUE(near_plane(detect_reflective_symmetries(n.mesh, axes, pca_only), truth).empty());
  const auto found = near_plane(detect_reflective_symmetries(n.mesh, axes), truth);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].source, "voting");
  EXPECT_GT(found[0].score, 0.9);
  // The clusters themselves: the largest is this plane.
  const auto clusters = voted_symmetry_candidates(n.mesh, axes.centroid);
  ASSERT_FALSE(clusters.empty());
  EXPECT_LT(plane_distance(clusters[0].plane, truth), 0.05);
  EXPECT_GT(clusters[0].votes, 0.03 * clusters[0].total_votes);
}

TEST(ReflectiveSymmetry, VotingAddsNoArbitraryPlanesToSpheresOrSurfacesOfRevolution) {
  // Every plane through a sphere's centre, or through a torus's axis, is a symmetry: votes
  // form no cluster (sphere) or a continuum (torus), and no arbitrary member is added.
  for (const Mesh& shape : {uv_sphere(1.5, 48, 24), icosphere(1.0, 3), torus(1.0, 0.3, 64, 24),
                            cylinder(0.3, 0.5, 64)}) {
    const Mesh m = normalize_to_unit_cube(shape).mesh;
    const auto s = detect_reflective_symmetries(m, principal_axes(m));
    EXPECT_EQ(s.size(), 3u);
    for (const SymmetryPlane& p : s) EXPECT_NE(p.source, "voting");
  }
  const Mesh sphere = normalize_to_unit_cube(icosphere(1.0, 3)).mesh;
  EXPECT_TRUE(voted_symmetry_candidates(sphere, principal_axes(sphere).centroid).empty());
  SymmetryOptions bad;
  bad.voting_samples = 1;
  EXPECT_THROW(detect_reflective_symmetries(sphere, principal_axes(sphere), bad), Error);
}

TEST(ExtractFeatures, SwitchesAndWeights) {
  const Mesh m = normalize_to_unit_cube(box({1.0, 0.9, 0.8})).mesh;
  FeatureOptions o;
  o.weights.global_axis = 0.5;
  const FeatureSet all = extract_features(m, o);
  EXPECT_EQ(all.features.size(), 3u + 3u + 3u);  // XYZ, three PCA capsules, three symmetries
  EXPECT_EQ(all.features[0].weight, 0.5);
  o.global_axes = false;
  o.symmetry_planes = false;
  const FeatureSet pca = extract_features(m, o);
  ASSERT_EQ(pca.features.size(), 3u);
  for (const Feature& f : pca.features) EXPECT_EQ(f.type, FeatureType::GlobalPca);
}

}  // namespace
}  // namespace planar_sections

namespace planar_sections {
namespace {

using namespace test;

TEST(Segmentation, BlockAndRodAreTwoSegmentsAndTheRodGivesItsAxis) {
  // A block and a long thin rod beside it (two components): different shape diameters.
  const Mesh block = transformed(icosphere(0.5, 3), Eigen::Matrix3d::Identity(), {-0.8, 0, 0});
  const Mesh rod = transformed(cylinder(0.06, 0.6, 32), Eigen::Matrix3d::Identity(), {0.5, 0, 0});
  const Mesh m = normalize_to_unit_cube(join(block, rod)).mesh;
  const Segmentation s = segment_mesh(m);
  ASSERT_GE(s.num_segments, 2);
  // Each component lies in its own segments.
  const Eigen::Index block_faces = block.triangles.rows();
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    ASSERT_GE(s.face_segment[t], 0);
  }
  const int rod_segment = s.face_segment[block_faces + 0];
  for (Eigen::Index t = 0; t < block_faces; ++t) EXPECT_NE(s.face_segment[t], rod_segment);
  const auto features = segment_features(m, s, {}, 0.03, 1.0);
  bool axis = false;
  for (const Feature& f : features) {
    EXPECT_EQ(f.type, FeatureType::SegmentPca);
    if (f.form == FeatureForm::Spindle && std::abs(f.axis_direction().z()) > 0.999) {
      axis = true;
      // Along the rod's axis (x = 0.5 before normalisation).
      const Eigen::Vector3d mid = f.axis_midpoint();
      EXPECT_NEAR(std::hypot(mid.x() - normalize_to_unit_cube(join(block, rod)).to_normalized({0.5, 0, 0}).x(), mid.y()), 0.0, 0.01);
    }
  }
  EXPECT_TRUE(axis);
}

TEST(Segmentation, OptionsAndFeatureSwitch) {
  const Mesh m = normalize_to_unit_cube(box({1.0, 0.9, 0.8})).mesh;
  SegmentationOptions bad;
  bad.rays = 0;
  EXPECT_THROW(segment_mesh(m, bad), Error);
  FeatureOptions o;
  EXPECT_EQ(extract_features(m, o).segmentation.num_segments, 0);  // off by default
  o.segments = true;
  const FeatureSet set = extract_features(m, o);
  EXPECT_TRUE(set.segmentation_error.empty()) << set.segmentation_error;
  EXPECT_GE(set.segmentation.num_segments, 1);
  int segment_features = 0;
  for (const Feature& f : set.features) segment_features += f.type == FeatureType::SegmentPca;
  EXPECT_GE(segment_features, 1);
}

}  // namespace
}  // namespace planar_sections

namespace planar_sections {
namespace {

using namespace test;

TEST(RotationalSymmetry, CylinderAndTorusAreSurfacesOfRevolution) {
  for (const Mesh& shape : {cylinder(0.3, 0.5, 64), torus(1.0, 0.3, 64, 24)}) {
    const Mesh m = normalize_to_unit_cube(shape).mesh;
    const auto axes = detect_rotational_symmetries(m, principal_axes(m));
    ASSERT_EQ(axes.size(), 1u);
    EXPECT_EQ(axes[0].order, 0);
    EXPECT_NEAR(std::abs(axes[0].direction.z()), 1.0, 1e-9);
    EXPECT_GT(axes[0].score, 0.8);
    EXPECT_NEAR((axes[0].end - axes[0].start).norm(), m.vertices.col(2).maxCoeff() - m.vertices.col(2).minCoeff(), 1e-9);
  }
}

TEST(RotationalSymmetry, SquarePrismHasAFourFoldAxisAndTheCowNone) {
  const Mesh m = normalize_to_unit_cube(box({0.5, 0.5, 1.0})).mesh;
  const auto axes = detect_rotational_symmetries(m, principal_axes(m));
  ASSERT_EQ(axes.size(), 1u);
  EXPECT_EQ(axes[0].order, 4);
  EXPECT_NEAR(std::abs(axes[0].direction.z()), 1.0, 1e-9);
  // Features: the axis is a spindle of its own type.
  const FeatureSet set = extract_features(m);
  int spindles = 0;
  for (const Feature& f : set.features) {
    if (f.type == FeatureType::SymmetryAxis) {
      ++spindles;
      EXPECT_EQ(f.form, FeatureForm::Spindle);
    }
  }
  EXPECT_EQ(spindles, 1);
  if (!have_data_mesh("cow")) GTEST_SKIP() << "run scripts/fetch-meshes.sh";
  const Mesh cow = normalize_to_unit_cube(read_mesh(data_mesh("cow"))).mesh;
  EXPECT_TRUE(detect_rotational_symmetries(cow, principal_axes(cow)).empty());
}

}  // namespace
}  // namespace planar_sections

namespace planar_sections {
namespace {

using namespace test;

// A box with rounded edges: a superellipsoid |x|^p + |y|^p + |z|^p = 1 (p = 8) from an
// icosphere; its ridges run along the box's 12 edges.
Mesh rounded_box(int level, double p) {
  Mesh m = icosphere(1.0, level);
  for (Eigen::Index i = 0; i < m.vertices.rows(); ++i) {
    Eigen::Vector3d v = m.vertices.row(i).transpose();
    const double s = std::pow(std::pow(std::abs(v.x()), p) + std::pow(std::abs(v.y()), p) +
                              std::pow(std::abs(v.z()), p), 1.0 / p);
    m.vertices.row(i) = (v / s).transpose();
  }
  return m;
}

TEST(Ridges, RoundedBoxHasRidgesAlongItsEdges) {
  const Mesh m = normalize_to_unit_cube(rounded_box(5, 8.0)).mesh;
  const RidgeSet r = detect_ridges(m, {}, 1.0);
  ASSERT_FALSE(r.features.empty());
  double along_edges = 0.0, total = 0.0;
  for (const Feature& f : r.features) {
    EXPECT_EQ(f.type, FeatureType::Ridge);
    EXPECT_EQ(f.form, FeatureForm::Spindle);
    const double length = (f.axis_end - f.axis_start).norm();
    EXPECT_NEAR(f.weight, length, 1e-12);  // weight × length
    total += length;
    // Along an axis, with the two other coordinates near the edge (±0.5).
    const Eigen::Vector3d dir = f.axis_direction().cwiseAbs();
    Eigen::Index axis;
    if (dir.maxCoeff(&axis) < 0.98) continue;
    const Eigen::Vector3d mid = f.axis_midpoint().cwiseAbs();
    bool on_edge = true;
    for (int k = 0; k < 3; ++k) on_edge &= k == axis || mid[k] > 0.4;
    if (on_edge) along_edges += length;
  }
  EXPECT_GT(along_edges, 0.8 * total) << along_edges << " of " << total;
  EXPECT_GT(total, 4.0);  // most of the 12 unit edges
  // A sphere has no ridges above the threshold.
  EXPECT_TRUE(detect_ridges(normalize_to_unit_cube(icosphere(1.0, 4)).mesh, {}, 1.0).features.empty());
}

}  // namespace
}  // namespace planar_sections
