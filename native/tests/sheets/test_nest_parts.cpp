// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/sheets/nest_parts.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "planar_sections/assembly/polygon_booleans.hpp"
#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

Polygon2 rect(double w, double h) {
  Polygon2 r(4, 2);
  r << 0, 0, w, 0, w, h, 0, h;
  return r;
}

Polygon2 ell(double s) {  // an L: true-shape nesting can tuck parts into its corner
  Polygon2 r(6, 2);
  r << 0, 0, s, 0, s, s / 4, s / 4, s / 4, s / 4, s, 0, s;
  return r;
}

Polygon2 placed(const Polygon2& r, const PartPlacement& p) {
  const Eigen::Rotation2Dd rot(p.angle);
  Polygon2 out(r.rows(), 2);
  for (Eigen::Index i = 0; i < r.rows(); ++i)
    out.row(i) = (rot * Eigen::Vector2d(r.row(i).transpose()) + p.translation).transpose();
  return out;
}

void expect_valid(const std::vector<std::vector<Polygon2>>& parts, const NestResult& r,
                  const NestOptions& o) {
  ASSERT_EQ(r.placements.size(), parts.size());
  std::vector<Rings> on_sheet(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    const PartPlacement& p = r.placements[i];
    ASSERT_GE(p.sheet, 0);
    ASSERT_LT(p.sheet, r.num_sheets);
    for (const Polygon2& ring : parts[i]) {
      const Polygon2 q = placed(ring, p);
      EXPECT_GE(q.col(0).minCoeff(), -1e-6) << i;
      EXPECT_GE(q.col(1).minCoeff(), -1e-6) << i;
      EXPECT_LE(q.col(0).maxCoeff(), o.width + 1e-6) << i;
      EXPECT_LE(q.col(1).maxCoeff(), o.height + 1e-6) << i;
      on_sheet[i].push_back(q);
    }
  }
  for (size_t i = 0; i < parts.size(); ++i)
    for (size_t j = i + 1; j < parts.size(); ++j) {
      if (r.placements[i].sheet != r.placements[j].sheet) continue;
      // Grown by just under half the spacing, they still do not overlap.
      const Rings a = offset_region(on_sheet[i], o.spacing / 2 * 0.99);
      const Rings b = offset_region(on_sheet[j], o.spacing / 2 * 0.99);
      EXPECT_NEAR(region_area(region_intersection(a, b)), 0.0, 1e-6) << i << " " << j;
    }
}

TEST(NestParts, RectanglesFillFewSheetsWithoutOverlap) {
  std::vector<std::vector<Polygon2>> parts;
  for (int i = 0; i < 12; ++i) parts.push_back({rect(90, 60)});
  NestOptions o;
  o.width = 300;
  o.height = 200;
  o.spacing = 2;
  NestResult r = nest_parts(parts, o);
  expect_valid(parts, r, o);
  EXPECT_LE(r.num_sheets, 2);  // 9 per sheet at most by area
}

TEST(NestParts, LShapesNestAsHulls) {
  std::vector<std::vector<Polygon2>> parts;
  for (int i = 0; i < 8; ++i) parts.push_back({ell(100)});
  NestOptions o;
  o.width = 300;
  o.height = 210;
  o.spacing = 1;
  NestResult r = nest_parts(parts, o);
  expect_valid(parts, r, o);
  // Their hulls (pentagons) pack at least as well as their 100 x 100 bounding boxes.
  EXPECT_LE(r.num_sheets, 2);
}

TEST(NestParts, HolesAndIslandsAndErrors) {
  Polygon2 hole = rect(20, 20);
  hole.col(0).array() += 10;
  hole.col(1).array() += 10;
  Polygon2 island = rect(10, 10);
  island.col(0).array() += 60;
  std::vector<std::vector<Polygon2>> parts = {{rect(40, 40), hole}, {rect(40, 40), island}};
  NestOptions o;
  o.width = 100;
  o.height = 100;
  NestResult r = nest_parts(parts, o);
  expect_valid(parts, r, o);
  EXPECT_EQ(r.num_sheets, 1);
  EXPECT_THROW(nest_parts({{rect(200, 10)}}, o), Error);  // larger than the sheet
  EXPECT_THROW(nest_parts({{}}, o), Error);               // no outline
  o.width = 0;
  EXPECT_THROW(nest_parts({{rect(1, 1)}}, o), Error);
  o.width = 100;
  o.rotations = 0;
  EXPECT_THROW(nest_parts({{rect(1, 1)}}, o), Error);
}

TEST(NestParts, TurnsAPartToFit) {
  NestOptions o;
  o.width = 50;
  o.height = 120;
  NestResult r = nest_parts({{rect(100, 20)}}, o);
  expect_valid({{rect(100, 20)}}, r, o);
  EXPECT_NEAR(std::abs(std::sin(r.placements[0].angle)), 1.0, 1e-9);
}

TEST(NestParts, Deterministic) {
  std::vector<std::vector<Polygon2>> parts;
  for (int i = 0; i < 6; ++i) parts.push_back({ell(40 + 10 * i)});
  NestOptions o;
  o.width = 200;
  o.height = 150;
  NestResult a = nest_parts(parts, o), b = nest_parts(parts, o);
  ASSERT_EQ(a.num_sheets, b.num_sheets);
  for (size_t i = 0; i < parts.size(); ++i) {
    EXPECT_EQ(a.placements[i].sheet, b.placements[i].sheet);
    EXPECT_EQ(a.placements[i].angle, b.placements[i].angle);
    EXPECT_EQ(a.placements[i].translation, b.placements[i].translation);
  }
}

}  // namespace
}  // namespace planar_sections
