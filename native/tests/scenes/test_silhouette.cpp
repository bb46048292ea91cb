// SPDX-License-Identifier: GPL-3.0-or-later
// Orthographic silhouettes and poly-postor silhouettes (thesis 7.6): known areas and IoUs.
#include "planar_sections/scenes/silhouette.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "planar_sections/errors.hpp"
#include "../shapes.hpp"

namespace planar_sections {
namespace {

constexpr double kPi = 3.14159265358979323846;

Mesh box(double hx, double hy, double hz, Eigen::Vector3d shift = Eigen::Vector3d::Zero()) {
  Mesh m = test::cube(1.0);
  for (Eigen::Index i = 0; i < m.vertices.rows(); ++i) {
    m.vertices.row(i) = (m.vertices.row(i).array() * Eigen::RowVector3d(hx, hy, hz).array()).matrix() +
                        shift.transpose();
  }
  return m;
}

double covered_area(const Mask& mask, const MaskFrame& f) {
  return mask_area(mask) * f.pixel_size * f.pixel_size;
}

// A frame of res × res pixels spanning [-half, half]² of the plane through the origin.
MaskFrame centred_frame(const Eigen::Vector3d& normal, double half, int res) {
  const Plane p = Plane::from_normal(Eigen::Vector3d::Zero(), normal);
  MaskFrame f;
  f.x_axis = p.x_axis;
  f.y_axis = p.y_axis;
  f.pixel_size = 2.0 * half / res;
  f.width = f.height = res;
  f.origin = -half * (p.x_axis + p.y_axis);
  return f;
}

TEST(Silhouette, SphereCoversPiRSquaredFromEveryDirection) {
  const double r = 0.7;
  const Mesh sphere = test::icosphere(r, 4);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0),
                                   Eigen::Vector3d(1, 2, 3).normalized(), Eigen::Vector3d(-1, 1, -0.2)}) {
    const MaskFrame f = fit_frame(sphere, Plane::from_normal(Eigen::Vector3d(0.1, 0, 0), d), 256);
    EXPECT_EQ(f.width, 256);
    EXPECT_EQ(f.height, 256);
    EXPECT_NEAR(f.normal().dot(d.normalized()), 1.0, 1e-12);
    const Mask m = rasterize_silhouette(sphere, f);
    EXPECT_NEAR(covered_area(m, f), kPi * r * r, 0.015 * kPi * r * r) << d.transpose();
    // The square covers the projection with the 5% margin on every side: no pixel on the border.
    EXPECT_EQ(m.row(0).cast<int>().sum() + m.row(255).cast<int>().sum() +
                  m.col(0).cast<int>().sum() + m.col(255).cast<int>().sum(), 0);
  }
}

TEST(Silhouette, BoxAreasAlongTheAxes) {
  const Mesh b = box(1.0, 0.5, 0.25);
  const Mask z = rasterize_silhouette(b, centred_frame(Eigen::Vector3d::UnitZ(), 1.25, 200));
  EXPECT_NEAR(covered_area(z, centred_frame(Eigen::Vector3d::UnitZ(), 1.25, 200)), 2.0, 0.03);
  const MaskFrame fx = centred_frame(Eigen::Vector3d::UnitX(), 1.25, 200);
  EXPECT_NEAR(covered_area(rasterize_silhouette(b, fx), fx), 0.5, 0.015);
  // fit_frame without margin: the square's side is the larger extent, 2.
  const MaskFrame fit = fit_frame(b, Plane::from_normal(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), 100, 0.0);
  EXPECT_NEAR(fit.pixel_size * fit.width, 2.0, 1e-12);
  EXPECT_NEAR((fit.center() - Eigen::Vector3d::Zero()).norm(), 0.0, 1e-12);
  EXPECT_EQ(mask_area(rasterize_silhouette(b, fit)), 100 * 50);
}

TEST(Silhouette, BoxIouKnownAnswers) {
  const MaskFrame f = centred_frame(Eigen::Vector3d::UnitZ(), 2.0, 200);
  const Mask wide = rasterize_silhouette(box(1.0, 0.5, 0.5), f);
  const Mask square = rasterize_silhouette(box(0.5, 0.5, 0.5), f);
  EXPECT_NEAR(mask_iou(wide, square), 0.5, 0.01);
  const Mask shifted = rasterize_silhouette(box(0.5, 0.5, 0.5, {0.5, 0, 0}), f);
  EXPECT_NEAR(mask_iou(square, shifted), 1.0 / 3.0, 0.01);
  EXPECT_DOUBLE_EQ(mask_iou(square, square), 1.0);
  const Mask far = rasterize_silhouette(box(0.2, 0.2, 0.2, {1.5, 1.5, 0}), f);
  EXPECT_DOUBLE_EQ(mask_iou(square, far), 0.0);
  EXPECT_DOUBLE_EQ(mask_iou(Mask::Zero(4, 4), Mask::Zero(4, 4)), 1.0);
  EXPECT_THROW(mask_iou(Mask::Zero(4, 4), Mask::Zero(4, 5)), Error);
}

TEST(Silhouette, OrientationAndEdgeOnTrianglesDoNotMatter) {
  Mesh b = box(0.5, 0.5, 0.5);
  const MaskFrame f = centred_frame(Eigen::Vector3d(1, 1, 1), 1.0, 64);
  const Mask a = rasterize_silhouette(b, f);
  b.triangles.col(1).swap(b.triangles.col(2));  // every triangle flipped
  EXPECT_DOUBLE_EQ(mask_iou(a, rasterize_silhouette(b, f)), 1.0);
  // A flat square seen edge-on covers nothing.
  Mesh flat = box(0.5, 0.5, 0.0);
  EXPECT_EQ(mask_area(rasterize_silhouette(flat, centred_frame(Eigen::Vector3d::UnitX(), 1.0, 64))), 0);
}

TEST(Silhouette, LayerSeenAlongItsNormalIsItsMask) {
  const Mesh sphere = test::icosphere(1.0, 3);
  const Plane p = Plane::from_normal(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0.2, 1, 0.4));
  SilhouetteLayer layer;
  layer.frame = fit_frame(sphere, p, 128);
  layer.mask = rasterize_silhouette(sphere, layer.frame);
  // The same frame as the view: identical.
  EXPECT_DOUBLE_EQ(mask_iou(layered_silhouette({layer}, layer.frame), layer.mask), 1.0);
  // The view moved along the normal and seen from the back (mirrored frame): same area.
  MaskFrame back = layer.frame;
  back.x_axis = -layer.frame.x_axis;
  back.origin = layer.frame.origin + layer.frame.pixel_size * layer.frame.width * layer.frame.x_axis +
                2.0 * p.normal;
  const Mask seen = layered_silhouette({layer}, back);
  EXPECT_EQ(mask_area(seen), mask_area(layer.mask));
  EXPECT_GT(mask_iou(seen, rasterize_silhouette(sphere, back)), 0.999);
}

TEST(Silhouette, EdgeOnLayerCoversNothing) {
  const Mesh sphere = test::icosphere(1.0, 2);
  SilhouetteLayer layer;
  layer.frame = fit_frame(sphere, Plane::from_normal(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), 32);
  layer.mask = rasterize_silhouette(sphere, layer.frame);
  EXPECT_EQ(mask_area(layered_silhouette({layer}, centred_frame(Eigen::Vector3d::UnitX(), 1.5, 32))), 0);
}

TEST(Silhouette, OneHorizontalPlaneOfASphereMatchesBySineOfElevation) {
  // The disk's texture seen from elevation e is an ellipse r × r·sin(e) inside the sphere's
  // circle: IoU = sin(e).
  const Mesh sphere = test::icosphere(1.0, 4);
  const std::vector<Plane> planes{Plane::from_normal(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ())};
  for (const double e : {30.0, 60.0, 90.0}) {
    SilhouetteMatchOptions o;
    o.views = orbit_directions(3, e);
    o.layer_resolution = 256;
    o.view_resolution = 200;
    const SilhouetteMatch m = match_silhouettes(sphere, planes, o);
    ASSERT_EQ(m.iou.size(), 3u);
    for (const double iou : m.iou) EXPECT_NEAR(iou, std::sin(e * kPi / 180.0), 0.02) << e;
  }
}

TEST(Silhouette, BoxMidPlanesMatchAlongTheAxes) {
  const Mesh b = box(0.6, 0.4, 0.3, {1, 2, 3});
  const Eigen::Vector3d c(1, 2, 3);
  std::vector<Plane> planes;
  for (const Eigen::Vector3d& n : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()}) {
    planes.push_back(Plane::from_normal(c, n));
  }
  SilhouetteMatchOptions o;
  o.views = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const SilhouetteMatch axes = match_silhouettes(b, planes, o);
  for (const double iou : axes.iou) EXPECT_GT(iou, 0.97);
  EXPECT_EQ(axes.layers.size(), 3u);
  EXPECT_EQ(axes.view_frames.size(), 3u);
  EXPECT_GT(axes.mean_iou, 0.97);
  EXPECT_LE(axes.min_iou, axes.mean_iou);
  // Around the box (default 8 views at 15°) the three planes still cover most of it.
  const SilhouetteMatch orbit = match_silhouettes(b, planes);
  EXPECT_EQ(orbit.iou.size(), 8u);
  EXPECT_GT(orbit.mean_iou, 0.6);
  EXPECT_LT(orbit.mean_iou, 1.0);
  // One plane only is worse than three.
  EXPECT_LT(match_silhouettes(b, {planes[0]}).mean_iou, orbit.mean_iou);
  // No planes: nothing matches.
  EXPECT_DOUBLE_EQ(match_silhouettes(b, {}).mean_iou, 0.0);
}

TEST(Silhouette, SlabSilhouetteKeepsTheSolidNearThePlane) {
  // A long box along X seen along X: a thin slab through it covers its whole end face (inside the
  // solid, no surface nearby); slabs beyond its end cover nothing until they reach it.
  const Mesh b = box(1.0, 0.2, 0.2);
  const MaskFrame middle = fit_frame(b, Plane::from_normal(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), 40);
  EXPECT_EQ(mask_area(rasterize_slab_silhouette(b, middle, 0.01)), mask_area(rasterize_silhouette(b, middle)));
  EXPECT_GT(mask_area(rasterize_silhouette(b, middle)), 0);
  const MaskFrame beyond = fit_frame(b, Plane::from_normal(Eigen::Vector3d(1.5, 0, 0), Eigen::Vector3d::UnitX()), 40);
  EXPECT_EQ(mask_area(rasterize_slab_silhouette(b, beyond, 0.4)), 0);
  EXPECT_EQ(mask_area(rasterize_slab_silhouette(b, beyond, 0.6)), mask_area(rasterize_silhouette(b, beyond)));
  // A sphere's slab through its centre seen along the normal: the whole disk.
  const Mesh sphere = test::icosphere(1.0, 3);
  const MaskFrame f = fit_frame(sphere, Plane::from_normal(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), 64);
  EXPECT_EQ(mask_area(rasterize_slab_silhouette(sphere, f, 0.0)), mask_area(rasterize_silhouette(sphere, f)));
  // Infinite depth is the plain silhouette; negative depth is an error.
  EXPECT_DOUBLE_EQ(mask_iou(rasterize_slab_silhouette(sphere, f, std::numeric_limits<double>::infinity()),
                            rasterize_silhouette(sphere, f)), 1.0);
  EXPECT_THROW(rasterize_slab_silhouette(sphere, f, -0.1), Error);
}

TEST(Silhouette, OrbitDirections) {
  const auto d = orbit_directions(8, 15.0);
  ASSERT_EQ(d.size(), 8u);
  for (size_t k = 0; k < d.size(); ++k) {
    EXPECT_NEAR(d[k].norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::asin(d[k].z()) * 180.0 / kPi, 15.0, 1e-9);
    EXPECT_NEAR(std::atan2(d[k].y(), d[k].x()) * 180.0 / kPi,
                std::remainder(45.0 * static_cast<double>(k), 360.0), 1e-9);
  }
  EXPECT_THROW(orbit_directions(0), Error);
  EXPECT_THROW(orbit_directions(8, 95.0), Error);
}

TEST(Silhouette, ViewFrameLooksFromTheViewer) {
  Vertices pts(2, 3);
  pts << -1, -1, -1, 1, 1, 1;
  // From +Y the screen's right is −X and its up is +Z, as a camera at +Y looking at the origin.
  const MaskFrame f = view_frame(pts, Eigen::Vector3d(0, 2, 0), 10);
  EXPECT_TRUE(f.x_axis.isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(f.y_axis.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(f.normal().isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_NEAR(f.pixel_size * 10, 2.0 * 1.1, 1e-12);
  // Looking straight down: world X is the right.
  const MaskFrame top = view_frame(pts, Eigen::Vector3d(0, 0, 1), 10);
  EXPECT_TRUE(top.x_axis.isApprox(Eigen::Vector3d(1, 0, 0)));
}

TEST(Silhouette, BadInputIsAnError) {
  const Mesh b = box(0.5, 0.5, 0.5);
  const Plane p;
  EXPECT_THROW(fit_frame(b, p, 0), Error);
  EXPECT_THROW(fit_frame(b, p, 16, -0.1), Error);
  EXPECT_THROW(fit_frame(Mesh{}, p, 16), Error);
  EXPECT_THROW(view_frame(Vertices(0, 3), Eigen::Vector3d::UnitZ(), 16), Error);
  EXPECT_THROW(view_frame(b.vertices, Eigen::Vector3d::Zero(), 16), Error);
  MaskFrame bad = fit_frame(b, p, 16);
  bad.pixel_size = 0.0;
  EXPECT_THROW(rasterize_silhouette(b, bad), Error);
  SilhouetteLayer layer{fit_frame(b, p, 16), Mask::Zero(8, 16)};
  try {
    layered_silhouette({layer}, layer.frame);
    FAIL() << "a mask of the wrong size was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
}

}  // namespace
}  // namespace planar_sections
