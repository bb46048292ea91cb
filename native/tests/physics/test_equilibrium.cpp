// SPDX-License-Identifier: GPL-3.0-or-later
// Inter-plate analysis (thesis Appendix A.1) and geometric stability (5.5.1).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "physics_shapes.hpp"
#include "planar_sections/errors.hpp"
#include "planar_sections/physics/equilibrium.hpp"

namespace planar_sections {
namespace {

using test::water_glass;

PlateAssembly glass_assembly(int legs, double width, int skip = -1, double glass_kg = 0.625) {
  const Material acrylic = material_preset("acrylic");
  std::vector<PointLoad> loads = {{0, {0, 0, test::WaterGlass::height}, {0, 0, -9.81 * glass_kg}}};
  return make_assembly(water_glass(legs, width, acrylic.thickness, skip), acrylic, loads);
}

double total_weight(const PlateAssembly& a, const EquilibriumResult& r) {
  double w = 0.0;
  for (const PlateMass& m : r.plates) w += m.mass * a.gravity.norm();
  for (const PointLoad& l : a.loads) w += -l.force.z();
  return w;
}

TEST(Material, PresetsAndErrors) {
  const auto names = material_preset_names();
  EXPECT_EQ(names.size(), 4u);
  for (const auto& n : names) EXPECT_NO_THROW(validate_material(material_preset(n)));
  EXPECT_GT(material_preset("acrylic").limit_stress, material_preset("cardboard").limit_stress);
  try {
    material_preset("balsa");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("acrylic"), std::string::npos);
  }
  Material bad = material_preset("mdf");
  bad.density = -1;
  EXPECT_THROW(validate_material(bad), Error);
}

TEST(PlateMass, RectangleWithHole) {
  const Material m = material_preset("birch_plywood");
  Polygon2 outer = test::rectangle(0, 0, 0.2, 0.1), hole = test::rectangle(0.12, 0.02, 0.18, 0.08);
  const Section s = test::plate(Plane::from_axes({0, 0, 0}, {0, 0, 1}, {1, 0, 0}), {outer, hole}, m.thickness);
  const PlateMass pm = plate_mass(s, m);
  const double area = 0.02 - 0.06 * 0.06;
  EXPECT_NEAR(pm.area, area, 1e-12);
  EXPECT_NEAR(pm.mass, area * m.thickness * m.density, 1e-12);
  // centroid: (0.02 * 0.1 - 0.0036 * 0.15) / area
  EXPECT_NEAR(pm.centroid.x(), (0.02 * 0.1 - 0.0036 * 0.15) / area, 1e-12);
  EXPECT_NEAR(pm.centroid.y(), 0.05, 1e-12);
}

TEST(Assembly, JointsAndContactsOfTheWaterGlass) {
  const PlateAssembly a = glass_assembly(3, 0.012);
  ASSERT_EQ(a.plates.size(), 4u);
  ASSERT_EQ(a.joints.size(), 3u);  // each leg meets the disc once; legs meet only at the axis? no
  for (const PlateJoint& j : a.joints) {
    EXPECT_EQ(j.a, 0);
    EXPECT_NEAR(j.point.z(), test::WaterGlass::height, 1e-9);
    EXPECT_NEAR(j.point.head<2>().norm(), 0.035, 1e-6);  // middle of the tab, r in [0.02, 0.05]
    EXPECT_NEAR(j.length, 0.03, 1e-6);
  }
  EXPECT_EQ(a.contacts.size(), 6u);  // two ends of each foot
  for (const GroundContact& c : a.contacts) EXPECT_NEAR(c.point.z(), 0.0, 1e-12);
}

TEST(Equilibrium, BalanceContactsPushAndSumToTheWeight) {
  for (int legs : {3, 4}) {
    const PlateAssembly a = glass_assembly(legs, 0.012);
    const EquilibriumResult r = solve_equilibrium(a);
    ASSERT_TRUE(r.stable) << r.problem;
    EXPECT_TRUE(r.converged);
    double up = 0.0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const ContactForce& c : r.contacts) {
      EXPECT_GE(c.normal, 0.0);  // the ground never pulls
      up += c.normal;
      sum += c.force;
    }
    const double w = total_weight(a, r);
    EXPECT_NEAR(up / w, 1.0, 1e-6) << legs;
    EXPECT_LT(sum.head<2>().norm() / w, 1e-6);
    EXPECT_LT(r.residual, 1e-6);
    // symmetric design: every leg carries the same share
    std::vector<double> per_leg(legs + 1, 0.0);
    for (std::size_t i = 0; i < r.contacts.size(); ++i) per_leg[a.contacts[i].plate] += r.contacts[i].normal;
    for (int k = 1; k <= legs; ++k) EXPECT_NEAR(per_leg[k], per_leg[1], 1e-6 * w);
  }
}

TEST(Equilibrium, OffCentreLoadLiftsTheFarSide) {
  // a plank on two feet, loaded beyond one foot, but inside the support: the other foot's
  // contacts carry less; loaded far enough that a simple lever says which side lifts.
  const Material m = material_preset("mdf");
  std::vector<Section> plates = {test::plate(Plane::from_axes({0, 0, 0}, {0, 1, 0}, {-1, 0, 0}),
                                             {test::rectangle(-0.2, 0.0, 0.2, 0.05)}, m.thickness),
                                 test::plate(Plane::from_axes({0, 0, 0}, {1, 0, 0}, {0, 1, 0}),
                                             {test::rectangle(-0.1, 0.0, 0.1, 0.1)}, m.thickness)};
  const PlateAssembly a = make_assembly(plates, m, {{0, {0.15, 0, 0.05}, {0, 0, -20.0}}});
  const EquilibriumResult r = solve_equilibrium(a);
  ASSERT_TRUE(r.stable) << r.problem;
  double up = 0.0;
  for (const ContactForce& c : r.contacts) {
    EXPECT_GE(c.normal, 0.0);
    up += c.normal;
  }
  EXPECT_NEAR(up / total_weight(a, r), 1.0, 1e-6);
  // moment balance about the origin: Σ N x = 20 × 0.15 (+ the plates' weights at x = 0)
  double moment = 0.0;
  for (std::size_t i = 0; i < r.contacts.size(); ++i) moment += r.contacts[i].normal * a.contacts[i].point.x();
  EXPECT_NEAR(moment, 20.0 * 0.15, 1e-6);
}

TEST(Equilibrium, RemovingALegTipsItOver) {
  const EquilibriumResult ok = solve_equilibrium(glass_assembly(3, 0.012));
  EXPECT_TRUE(ok.stable);
  const PlateAssembly a = glass_assembly(3, 0.012, /*skip=*/1);
  const EquilibriumResult r = solve_equilibrium(a);
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.tipping.size(), a.plates.size());
  EXPECT_NE(r.problem.find("falls over"), std::string::npos) << r.problem;
  EXPECT_TRUE(r.joints.empty());  // not simulated into nonsense
}

TEST(Equilibrium, FloatingPlateIsReported) {
  const Material m = material_preset("acrylic");
  auto plates = water_glass(4, 0.012, m.thickness);
  plates.push_back(test::plate(Plane::from_axes({0, 0, 0.5}, {0, 0, 1}, {1, 0, 0}),
                               {test::rectangle(0.3, 0.3, 0.4, 0.4)}, m.thickness));
  const PlateAssembly a = make_assembly(plates, m, {});
  const EquilibriumResult r = solve_equilibrium(a);
  EXPECT_FALSE(r.stable);
  ASSERT_EQ(r.floating.size(), 1u);
  EXPECT_EQ(r.floating[0], static_cast<int>(plates.size()) - 1);
  EXPECT_TRUE(r.tipping.empty());
  EXPECT_NE(r.problem.find("floating"), std::string::npos);
}

TEST(Equilibrium, BadInputIsATypedError) {
  PlateAssembly a = glass_assembly(3, 0.012);
  a.joints[0].b = 42;
  EXPECT_THROW(solve_equilibrium(a), Error);
  const Material m = material_preset("acrylic");
  EXPECT_THROW(make_assembly({}, m, {}), Error);
  EXPECT_THROW(make_assembly(water_glass(3, 0.01, m.thickness), m, {{9, {0, 0, 0}, {0, 0, -1}}}), Error);
  EXPECT_THROW(make_assembly(water_glass(3, 0.01, m.thickness), m, {}, {}, Eigen::Vector3d::Zero()), Error);
}

}  // namespace
}  // namespace planar_sections
