// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the 1D minimiser of the spindle coverage (feature.cpp, plane_space.cpp).
#pragma once

#include <cmath>
#include <utility>

namespace planar_sections {

/// Minimum of g over [lo, hi]: `samples` + 1 evenly spaced samples (against the seed
/// (seed_x, seed_value), kept on ties), then `iterations` golden-section steps in the bracket of
/// two sample spacings around the best one. Returns (x, g(x)) of the best point seen. Meant for
/// g unimodal near its minimum; elsewhere it is as good as the scan.
template <typename G>
std::pair<double, double> scan_golden_minimum(const G& g, double lo, double hi, int samples,
                                              int iterations, double seed_x, double seed_value) {
  double best_x = seed_x, best = seed_value;
  const double step = (hi - lo) / samples;
  for (int i = 0; i <= samples; ++i) {
    const double x = lo + (hi - lo) * i / samples;
    const double v = g(x);
    if (v < best) best = v, best_x = x;
  }
  double a = best_x - step, b = best_x + step;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
  double f1 = g(x1), f2 = g(x2);
  for (int it = 0; it < iterations; ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - ratio * (b - a), f1 = g(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + ratio * (b - a), f2 = g(x2);
    }
  }
  if (f1 < best) best = f1, best_x = x1;
  if (f2 < best) best = f2, best_x = x2;
  return {best_x, best};
}

}  // namespace planar_sections
