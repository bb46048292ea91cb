// SPDX-License-Identifier: GPL-3.0-or-later
// MPS benchmark and explainer (issue 3), run by hand:
//   build/native/bench_mps data/meshes/cow.off [more.off ...] [--mirror] [--no-axes] [--no-voting] [--segments] [--ridges]
// Prints, per model: faces, time per stage, features per type, and every chosen plane with its
// bin weight and covered features. See docs/mps.md and docs/benchmarks.md.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "features/mps_shapes.hpp"
#include "planar_sections/plane_space/minimal_sections.hpp"

using namespace planar_sections;

int main(int argc, char** argv) {
  bool mirror = false, no_axes = false, verbose = true;
  MpsOptions o;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--mirror")) mirror = true;
    if (!std::strcmp(argv[i], "--no-axes")) no_axes = true;
    if (!std::strcmp(argv[i], "--quiet")) verbose = false;
    if (!std::strcmp(argv[i], "--segments")) o.features.segments = true;
    if (!std::strcmp(argv[i], "--no-symmetry")) o.features.symmetry_planes = false;
    if (!std::strcmp(argv[i], "--no-voting")) o.features.symmetry.voting = false;
    if (!std::strcmp(argv[i], "--ridges")) o.features.ridges = true;
    if (!std::strcmp(argv[i], "--cover-segments")) o.cover_segments = true;
    if (!std::strcmp(argv[i], "--threshold") && i + 1 < argc) o.selection.threshold = std::atof(argv[++i]);
  }
  o.features.global_axes = !no_axes;
  std::printf("| model | faces | features | symmetries | segments | planes | features s | select s | refine s | total s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '-') {
      if (!std::strcmp(argv[i], "--threshold")) ++i;
      continue;
    }
    Mesh m = read_mesh(argv[i]);
    if (mirror) m = test::mirrored_pair(m, -0.2 * (m.vertices.col(0).maxCoeff() - m.vertices.col(0).minCoeff()));
    const auto t0 = std::chrono::steady_clock::now();
    const MpsResult r = generate_minimal_sections(m, o);
    (void)t0;
    std::string name = argv[i];
    name = name.substr(name.find_last_of('/') + 1);
    int initial = 0;
    for (const Feature& f : r.features) {
      initial += f.type != FeatureType::PerpendicularSupport && f.type != FeatureType::SymmetricSupport;
    }
    std::printf("| %s | %ld | %d | %zu | %d | %zu | %.3f | %.3f | %.3f | %.3f |\n", name.c_str(),
                static_cast<long>(m.triangles.rows()), initial, r.symmetries.size(),
                r.segmentation.num_segments, r.planes.size(),
                r.timings.features_s, r.timings.select_s, r.timings.refine_s, r.timings.total_s);
    if (!verbose) continue;
    for (std::size_t k = 0; k < r.features.size(); ++k) {
      const Feature& f = r.features[k];
      std::printf("    feature %zu %s %s '%s' w=%.2f score=%.3f n=(%.3f %.3f %.3f) d=%.3f [%.3f, %.3f]\n", k,
                  feature_type_name(f.type), feature_form_name(f.form), f.label.c_str(), f.weight,
                  f.score, f.normal.x(), f.normal.y(), f.normal.z(), f.d, f.d_min, f.d_max);
    }
    for (const MpsPlane& p : r.planes) {
      std::printf("    plane n=(%.3f %.3f %.3f) d=%.3f weight=%.3f area=%.4f refined=%d covers", p.normalized.normal.x(),
                  p.normalized.normal.y(), p.normalized.normal.z(), p.normalized.d, p.bin_weight,
                  p.area, p.refined);
      for (const CoveredFeature& c : p.covered) std::printf(" %d:%.2f", c.feature, c.coverage);
      std::printf("\n");
    }
  }
  return 0;
}
