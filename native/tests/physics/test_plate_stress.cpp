// SPDX-License-Identifier: GPL-3.0-or-later
// Within-plate analysis (thesis Appendix A.2) checked against beam theory, and the water-glass
// experiment of Figure 5.26.
#include <gtest/gtest.h>

#include <cstdio>

#include "physics_shapes.hpp"
#include "planar_sections/errors.hpp"
#include "planar_sections/physics/equilibrium.hpp"
#include "planar_sections/physics/plate_stress.hpp"

namespace planar_sections {
namespace {

TEST(PlateStress, CantileverRootStressMatchesBeamTheory) {
  const Material m = material_preset("acrylic");
  const double b = 0.03, t = m.thickness, tip_kg = 0.2, tip_x = 0.19, end_x = 0.2;
  const PlateAssembly a = make_assembly(test::cantilever(b, t), m,
                                        {{2, {tip_x, 0, 0.15}, {0, 0, -9.81 * tip_kg}}});
  ASSERT_EQ(a.joints.size(), 2u);  // stand–base, stand–cantilever
  const EquilibriumResult r = solve_equilibrium(a);
  ASSERT_TRUE(r.stable) << r.problem;
  for (double x : {0.01, 0.05, 0.1}) {
    const CrossSection cs = evaluate_cross_section(a, r, 2, {x, 0.0}, {0.0, 1.0});
    EXPECT_NEAR(cs.length, b, 1e-9);
    // beam theory: M = F (x_tip − x) + w (end − x)² / 2, w = ρ t b g; Z = t² b / 6
    const double w = m.density * t * b * 9.81;
    const double moment = 9.81 * tip_kg * (tip_x - x) + w * (end_x - x) * (end_x - x) / 2.0;
    const double sigma = moment / (t * t * b / 6.0);
    EXPECT_NEAR(cs.stress / sigma, 1.0, 0.05) << "x = " << x;
    EXPECT_NEAR(cs.stress_v, cs.stress, 1e-9 * sigma);  // out-of-plane bending governs
    // the root side (joint force and couple from the solve) gives the same moment as the tip
    const CrossSection other = evaluate_cross_section(a, r, 2, {x, 0.0}, {0.0, -1.0});
    EXPECT_NEAR(other.stress / cs.stress, 1.0, 1e-6);
    EXPECT_LT((other.moment + cs.moment).norm(), 1e-6 * cs.moment.norm());
  }
  // sampled cross-sections: the beam's worst lies at its root (next to the stand)
  const StressResult s = analyse_stress(a, r);
  const CrossSection& worst = s.plates[2].worst;
  EXPECT_LT(worst.center.x(), 0.03);
  EXPECT_GT(s.plates[2].max_ratio, s.plates[0].max_ratio);
}

struct GlassOutcome {
  double max_leg_ratio = 0.0;
  double worst_distance_to_joint = 1e9;
  double max_ratio = 0.0;
};

GlassOutcome glass(int legs, double width) {
  const Material m = material_preset("acrylic");
  const PlateAssembly a = make_assembly(test::water_glass(legs, width, m.thickness), m,
                                        {{0, {0, 0, test::WaterGlass::height}, {0, 0, -9.81 * 0.625}}});
  const EquilibriumResult r = solve_equilibrium(a);
  EXPECT_TRUE(r.stable) << r.problem;
  const StressResult s = analyse_stress(a, r);
  GlassOutcome out;
  out.max_ratio = s.max_ratio;
  for (std::size_t p = 1; p < a.plates.size(); ++p) {
    const PlateStress& ps = s.plates[p];
    if (ps.max_ratio < out.max_leg_ratio) continue;
    out.max_leg_ratio = ps.max_ratio;
    for (const PlateJoint& j : a.joints)
      if (j.b == static_cast<int>(p) || j.a == static_cast<int>(p))
        out.worst_distance_to_joint = (ps.worst.center - j.point).norm();
  }
  return out;
}

TEST(PlateStress, WaterGlassThinThreeLegsBreakAtTheDiscWideFourLegsHold) {
  const GlassOutcome thin = glass(3, 0.002);
  const GlassOutcome wide = glass(4, 0.012);
  EXPECT_GT(thin.max_leg_ratio, 1.0);               // fails ...
  EXPECT_LT(thin.worst_distance_to_joint, 0.03);    // ... where leg and disc meet
  EXPECT_LT(wide.max_ratio, 1.0);                   // holds everywhere
  EXPECT_LT(wide.max_ratio, 0.2 * thin.max_ratio);  // and by a wide margin
  std::printf("water glass: 3 thin legs max ratio %.3f (worst %.4f m from a joint), 4 wide legs %.3f\n",
              thin.max_leg_ratio, thin.worst_distance_to_joint, wide.max_ratio);
}

TEST(PlateStress, HolesWeakenAPlate) {
  // the same cantilever with a hole across most of the root: the chords beside it are short
  const Material m = material_preset("birch_plywood");
  auto plates = test::cantilever(0.03, m.thickness);
  SectionOptions o;
  o.thickness = m.thickness;
  plates[2] = build_section(plates[2].plane,
                            {test::rectangle(-0.02, -0.015, 0.2, 0.015), test::rectangle(0.03, -0.012, 0.06, 0.012)},
                            {}, o);
  const PlateAssembly a = make_assembly(plates, m, {{2, {0.19, 0, 0.15}, {0, 0, -2.0}}});
  const EquilibriumResult r = solve_equilibrium(a);
  ASSERT_TRUE(r.stable);
  const CrossSection solid = evaluate_cross_section(a, r, 2, {0.045, -0.0135}, {0, 1});
  EXPECT_NEAR(solid.length, 0.003, 1e-9);  // one of the two 3 mm ligaments beside the hole
}

TEST(PlateStress, ChordsShorterThanMinLengthAreSkipped) {
  const Material m = material_preset("acrylic");
  const PlateAssembly a = make_assembly(test::cantilever(0.03, m.thickness), m,
                                        {{2, {0.2, 0, 0.15}, {0, 0, -2.0}}});
  const EquilibriumResult e = solve_equilibrium(a);
  ASSERT_TRUE(e.stable);
  StressOptions o;
  const StressResult all = analyse_stress(a, e, o);
  o.min_length = 0.031;  // wider than the arm: every chord across it goes
  const StressResult long_only = analyse_stress(a, e, o);
  EXPECT_LT(long_only.plates[2].num_cross_sections, all.plates[2].num_cross_sections);
  EXPECT_GT(long_only.plates[2].num_cross_sections, 0);  // chords along the arm remain
  EXPECT_GE((long_only.plates[2].worst.p1 - long_only.plates[2].worst.p0).norm(), 0.031);
  o.min_length = -1.0;
  EXPECT_THROW(analyse_stress(a, e, o), Error);
}

TEST(PlateStress, UnstableModelsAreNotAnalysed) {
  const Material m = material_preset("acrylic");
  const PlateAssembly a = make_assembly(test::water_glass(3, 0.01, m.thickness, 0), m, {});
  const EquilibriumResult r = solve_equilibrium(a);
  ASSERT_FALSE(r.stable);
  EXPECT_THROW(analyse_stress(a, r), Error);
}

}  // namespace
}  // namespace planar_sections
