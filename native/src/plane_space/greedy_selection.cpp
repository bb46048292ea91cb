// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/plane_space/greedy_selection.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

double coverage_at(const std::vector<BinCoverage>& list, std::int32_t bin) {
  const auto it = std::lower_bound(list.begin(), list.end(), bin,
                                   [](const BinCoverage& c, std::int32_t b) { return c.bin < b; });
  return it != list.end() && it->bin == bin ? it->coverage : 0.0;
}

SpacePlane reflect(const SpacePlane& plane, const SpacePlane& mirror) {
  const Eigen::Vector3d m = mirror.normal.normalized();
  const Eigen::Vector3d n = plane.normal - 2.0 * plane.normal.dot(m) * m;
  const Eigen::Vector3d x0 = plane.d * plane.normal;
  const Eigen::Vector3d x1 = x0 - 2.0 * (m.dot(x0) - mirror.d) * m;
  return canonical({n.normalized(), n.normalized().dot(x1)});
}

}  // namespace

SelectionResult select_planes(const PlaneSpace& space, std::vector<Feature> features,
                              const SelectionOptions& options, Progress* progress) {
  if (!std::isfinite(options.threshold) || options.target_planes < 0 || options.max_planes < 0) {
    throw Error(ErrorCode::InvalidArgument,
                "selection: the threshold must be finite and the plane counts non-negative");
  }
  const double r = space.options().influence_radius;
  std::vector<double> weights(static_cast<std::size_t>(space.size()), 0.0);
  std::vector<std::vector<BinCoverage>> cover;
  std::vector<bool> active;
  std::vector<bool> spawned;  // a spindle may generate one perpendicular support (4.3.5)
  auto add_feature = [&](Feature f) {
    cover.push_back(space.coverage(f));
    for (const BinCoverage& c : cover.back()) weights[c.bin] += f.weight * c.coverage;
    features.push_back(std::move(f));
    active.push_back(true);
    spawned.push_back(false);
    return static_cast<int>(features.size()) - 1;
  };
  std::vector<Feature> input = std::move(features);
  features.clear();
  // The initial features' coverage lists on all cores (spindles cost a 1D search per bin).
  std::vector<std::vector<BinCoverage>> lists(input.size());
  {
    const unsigned workers = std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(),
                                                             static_cast<unsigned>(input.size())));
    std::atomic<std::size_t> next{0}, built{0};
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w) {
      pool.emplace_back([&] {  // workers must not throw: they stop when cancelled
        for (std::size_t i = next++; i < input.size(); i = next++) {
          if (progress && progress->cancelled()) break;
          lists[i] = space.coverage(input[i]);
          if (progress) progress->set_fraction(0.9 * double(++built) / double(input.size()));
        }
      });
    }
    for (std::thread& t : pool) t.join();
    progress_update(progress, 0.9);
  }
  for (std::size_t i = 0; i < input.size(); ++i) {
    for (const BinCoverage& c : lists[i]) weights[c.bin] += input[i].weight * c.coverage;
    cover.push_back(std::move(lists[i]));
    features.push_back(std::move(input[i]));
    active.push_back(true);
    spawned.push_back(false);
  }

  SelectionResult result;
  result.initial_weights.assign(weights.begin(), weights.end());
  const int limit = options.target_planes > 0 ? options.target_planes : options.max_planes;
  const double cos_max = std::cos(options.symmetric_support_max_angle_deg * M_PI / 180.0);

  // Segment coverage (4.5.2 (ii)): per segment and bin direction, the range of n·v.
  const int num_dirs = space.num_theta() * space.num_phi();
  std::vector<std::vector<std::pair<float, float>>> extent;
  auto plane_cuts = [&](std::size_t s, std::int32_t bin) {
    const auto [lo, hi] = extent[s][bin / space.num_d()];
    const double d = space.plane(bin).d;
    return lo <= d && d <= hi;
  };
  auto cut_by_chosen = [&](std::size_t s) {
    for (const SelectedPlane& p : result.planes) {
      if (plane_cuts(s, p.bin)) return true;
    }
    return false;
  };
  const bool cover_segments = !options.cover_segments.empty() && options.target_planes == 0;
  if (cover_segments) {
    extent.resize(options.cover_segments.size());
    for (std::size_t s = 0; s < options.cover_segments.size(); ++s) {
      const Vertices& v = options.cover_segments[s];
      extent[s].assign(num_dirs, {1.0f, -1.0f});  // empty range: never cut
      if (v.rows() == 0) continue;
      for (int k = 0; k < num_dirs; ++k) {
        const Eigen::Vector3d n = space.plane(k * space.num_d()).normal;
        const Eigen::VectorXd h = v * n;
        extent[s][k] = {static_cast<float>(h.minCoeff()), static_cast<float>(h.maxCoeff())};
      }
    }
  }

  for (int phase = 0; phase < (cover_segments ? 2 : 1); ++phase) {
  while (static_cast<int>(result.planes.size()) < limit) {
    progress_update(progress, 0.9 + 0.1 * double(result.planes.size()) / double(std::max(limit, 1)));
    // Phase 1: only bins cutting a segment not cut yet.
    std::vector<std::size_t> uncut;
    if (phase == 1) {
      for (std::size_t s = 0; s < options.cover_segments.size(); ++s) {
        if (!cut_by_chosen(s)) uncut.push_back(s);
      }
      if (uncut.empty()) break;
    }
    // The heaviest bin; ties to the smaller d, then the lower index.
    std::int32_t best = -1;
    double best_w = -1e300;
    int best_d = 0;
    for (std::int32_t b = 0; b < space.size(); ++b) {
      const double w = weights[b];
      if (w < best_w - options.tie_tolerance) continue;
      const int d = b % space.num_d();
      if (!(w > best_w + options.tie_tolerance || d < best_d)) continue;
      if (phase == 1) {
        bool eligible = false;
        for (std::size_t s : uncut) eligible |= plane_cuts(s, b);
        if (!eligible) continue;
      }
      best = b, best_w = w, best_d = d;
    }
    if (best < 0) break;
    if (phase == 1 ? best_w <= options.tie_tolerance
                   : (options.target_planes > 0 ? best_w <= options.tie_tolerance
                                                : best_w < options.threshold)) {
      break;
    }
    SelectedPlane chosen;
    if (phase == 1) {
      for (std::size_t s : uncut) {
        if (plane_cuts(s, best)) {
          chosen.segment = static_cast<int>(s);
          break;
        }
      }
    }
    chosen.bin = best;
    chosen.coordinates = space.coordinates(best);
    chosen.plane = space.plane(best);
    chosen.weight = best_w;
    const std::size_t existing = features.size();
    for (std::size_t i = 0; i < existing; ++i) {
      if (!active[i]) continue;
      const double c = coverage_at(cover[i], best);
      if (c <= 0.0) continue;
      chosen.covered.push_back({static_cast<int>(i), c});
      for (const BinCoverage& bc : cover[i]) weights[bc.bin] -= features[i].weight * bc.coverage;
      active[i] = false;
    }
    // Perpendicular supports (4.3.5): n_perp = n_b* × a through the axis point.
    if (options.perpendicular_supports) {
      for (const CoveredFeature& cf : chosen.covered) {
        const Feature& f = features[cf.feature];
        // Axes only: a ridge segment is a short local feature (weighted by its length); a unit
        // support per segment would outweigh the ridges themselves.
        if (f.form != FeatureForm::Spindle || f.type == FeatureType::Ridge || spawned[cf.feature]) {
          continue;
        }
        spawned[cf.feature] = true;
        const Eigen::Vector3d n = chosen.plane.normal.cross(f.axis_direction());
        if (n.norm() < 1e-9) continue;
        const Eigen::Vector3d np = n.normalized();
        Feature s = point_feature(FeatureType::PerpendicularSupport,
                                  {np, np.dot(f.axis_midpoint())},
                                  options.perpendicular_support_weight,
                                  "perpendicular support of " + f.label);
        s.source = cf.feature;
        chosen.supports_added.push_back(add_feature(std::move(s)));
      }
    }
    // Symmetric supports (4.3.6): the chosen plane mirrored in each symmetry plane it is not
    // almost perpendicular to, unless that plane is already chosen or supported.
    if (options.symmetric_supports) {
      for (std::size_t i = 0; i < existing; ++i) {
        const Feature& sym = features[i];
        if (sym.type != FeatureType::SymmetryPlane) continue;
        const SpacePlane mirror{sym.normal, sym.d};
        if (std::abs(mirror.normal.dot(chosen.plane.normal)) <= cos_max) continue;
        if (plane_distance(mirror, chosen.plane) < r) continue;
        const SpacePlane reflected = reflect(chosen.plane, mirror);
        bool present = plane_distance(reflected, chosen.plane) < r;
        for (const SelectedPlane& p : result.planes) {
          present |= plane_distance(reflected, p.plane) < r;
        }
        for (std::size_t j = existing; j < features.size(); ++j) {
          present |= features[j].type == FeatureType::SymmetricSupport &&
                     plane_distance(reflected, {features[j].normal, features[j].d}) < r;
        }
        for (std::size_t j = 0; j < existing; ++j) {
          present |= features[j].type == FeatureType::SymmetricSupport && active[j] &&
                     plane_distance(reflected, {features[j].normal, features[j].d}) < r;
        }
        if (present) continue;
        Feature s = point_feature(FeatureType::SymmetricSupport, reflected,
                                  options.symmetric_support_weight,
                                  "mirror of plane " + std::to_string(result.planes.size() + 1) +
                                      " in " + sym.label);
        s.source = static_cast<int>(i);
        chosen.supports_added.push_back(add_feature(std::move(s)));
      }
    }
    result.planes.push_back(std::move(chosen));
  }
  }
  result.features = std::move(features);
  return result;
}

}  // namespace planar_sections
