// SPDX-License-Identifier: GPL-3.0-or-later
// Physics benchmark (issue 5): equilibrium solve (Appendix A.1) and stress analysis (A.2) time
// against the number of sections, on a "fence": two long rails (planes y = ±0.03) slotted
// through N − 2 cross plates (planes x = i · 0.05), all standing on the ground, a weight on the
// middle cross plate. Prints a Markdown table. Run: build/native/bench_physics
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "physics/physics_shapes.hpp"
#include "planar_sections/physics/equilibrium.hpp"
#include "planar_sections/physics/plate_stress.hpp"

using namespace planar_sections;

static std::vector<Section> fence(int n, double t) {
  const int cross = n - 2;
  const double length = 0.05 * (cross + 1);
  std::vector<Section> plates;
  for (double y : {-0.03, 0.03})
    plates.push_back(test::plate(Plane::from_axes({0, y, 0}, {0, 1, 0}, {-1, 0, 0}),
                                 {test::rectangle(-length, 0.0, 0.0, 0.08)}, t));
  for (int i = 1; i <= cross; ++i)
    plates.push_back(test::plate(Plane::from_axes({0.05 * i, 0, 0}, {1, 0, 0}, {0, 1, 0}),
                                 {test::rectangle(-0.05, 0.02, 0.05, 0.1)}, t));
  return plates;
}

int main() {
  const Material m = material_preset("birch_plywood");
  std::printf("| sections | joints | contacts | equilibrium (ms) | Newton iterations | stress (ms) | cross-sections |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int n : {5, 10, 20, 50, 100, 200}) {
    auto plates = fence(n, m.thickness);
    const int middle = 2 + (n - 2) / 2;
    const PlateAssembly a = make_assembly(plates, m, {{middle, {0.05 * (middle - 1), 0, 0.1}, {0, 0, -9.81}}});
    double best_eq = 1e9, best_st = 1e9;
    EquilibriumResult r;
    StressResult s;
    for (int rep = 0; rep < 5; ++rep) {
      auto t0 = std::chrono::steady_clock::now();
      r = solve_equilibrium(a);
      auto t1 = std::chrono::steady_clock::now();
      if (!r.stable) { std::printf("unstable: %s\n", r.problem.c_str()); return 1; }
      if (rep < 2) {
        s = analyse_stress(a, r);
        best_st = std::min(best_st, std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
      }
      best_eq = std::min(best_eq, std::chrono::duration<double>(t1 - t0).count());
    }
    int count = 0;
    for (const PlateStress& p : s.plates) count += p.num_cross_sections;
    std::printf("| %d | %zu | %zu | %.3f | %d | %.1f | %d |\n", n, a.joints.size(), a.contacts.size(),
                best_eq * 1e3, r.iterations, best_st * 1e3, count);
  }
  return 0;
}
