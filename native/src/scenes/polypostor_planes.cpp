// SPDX-License-Identifier: GPL-3.0-or-later
// Poly-postor plane choice (thesis 7.6). See polypostor_planes.hpp.
#include "planar_sections/scenes/polypostor_planes.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "planar_sections/errors.hpp"
#include "planar_sections/scenes/silhouette.hpp"

namespace planar_sections {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw Error(ErrorCode::InvalidArgument, message);
}

bool same_direction(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::abs(a.dot(b)) > 1.0 - 1e-6;
}

double mean_iou(const Mesh& mesh, const std::vector<Plane>& planes, double depth,
                const PolypostorPlaneOptions& options) {
  SilhouetteMatchOptions match;
  match.layer_resolution = options.layer_resolution;
  match.view_resolution = options.view_resolution;
  match.depth = depth;
  match.views = options.views;
  return match_silhouettes(mesh, planes, match).mean_iou;
}

std::vector<Plane> planes_of(const MpsResult& result) {
  std::vector<Plane> out;
  for (const MpsPlane& p : result.planes) out.push_back(p.plane);
  return out;
}

/// Planes parallel to the chosen ones and along the bisectors of their normals, through the
/// bounding box's centre line, skipping planes already chosen.
std::vector<Plane> candidate_planes(const Mesh& mesh, const std::vector<Plane>& planes,
                                    const std::vector<double>& offsets) {
  const Eigen::Vector3d low = mesh.vertices.colwise().minCoeff().transpose();
  const Eigen::Vector3d high = mesh.vertices.colwise().maxCoeff().transpose();
  const Eigen::Vector3d center = 0.5 * (low + high);
  std::vector<Eigen::Vector3d> normals;
  auto add = [&normals](const Eigen::Vector3d& n) {
    for (const auto& m : normals)
      if (same_direction(n, m)) return;
    normals.push_back(n);
  };
  for (const Plane& p : planes) add(p.normal.normalized());
  const std::vector<Eigen::Vector3d> base = normals;
  for (size_t i = 0; i < base.size(); ++i)
    for (size_t j = i + 1; j < base.size(); ++j)
      for (const Eigen::Vector3d& b : {Eigen::Vector3d(base[i] + base[j]),
                                       Eigen::Vector3d(base[i] - base[j])})
        if (b.norm() > 1e-6) add(b.normalized());
  std::vector<Plane> out;
  for (const Eigen::Vector3d& n : normals) {
    const Eigen::VectorXd heights = mesh.vertices * n;
    const double lo = heights.minCoeff(), hi = heights.maxCoeff();
    const double tolerance = 1e-6 * (hi - lo + 1.0);
    for (double f : offsets) {
      const double d = lo + f * (hi - lo);
      bool duplicate = false;
      for (const Plane& p : planes) {
        const Eigen::Vector3d m = p.normal.normalized();
        const double e = m.dot(p.origin);
        if (same_direction(n, m) && std::abs(d - (n.dot(m) > 0 ? e : -e)) < tolerance) {
          duplicate = true;
          break;
        }
      }
      if (!duplicate) out.push_back(Plane::from_normal(center + (d - center.dot(n)) * n, n));
    }
  }
  return out;
}

/// scores[i] = score(i) on worker threads (match_silhouettes is a pure function).
template <class Fn>
std::vector<double> score_all(size_t n, int threads, Fn score) {
  std::vector<double> scores(n, 0.0);
  unsigned workers = threads > 0 ? static_cast<unsigned>(threads) : std::thread::hardware_concurrency();
  workers = std::max(1u, std::min<unsigned>(workers, static_cast<unsigned>(n)));
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  for (unsigned w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (size_t i = next++; i < n && !failed; i = next++) {
        try {
          scores[i] = score(i);
        } catch (...) {
          if (!failed.exchange(true)) failure = std::current_exception();
        }
      }
    });
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return scores;
}

}  // namespace

std::pair<double, double> best_polypostor_depth(const Mesh& mesh, const std::vector<Plane>& planes,
                                                const std::vector<double>& depths,
                                                const PolypostorPlaneOptions& options) {
  require(!depths.empty(), "no texture depth to try");
  std::pair<double, double> best{depths.front(), -1.0};
  for (double depth : depths) {
    const double value = mean_iou(mesh, planes, depth, options);
    if (value > best.second + 1e-12) best = {depth, value};
  }
  return best;
}

PolypostorPlanes choose_polypostor_planes(const Mesh& mesh, const PolypostorPlaneOptions& options) {
  require(options.max_planes >= 1, "the maximum number of planes must be at least 1");
  require(options.tolerance > 0.0 && options.tolerance <= 1.0,
          "the IoU tolerance must be in (0, 1], got " + std::to_string(options.tolerance));
  require(options.mode != PolypostorPlaneMode::Count || options.count >= 1,
          "the plane count must be at least 1");
  validate_mesh(mesh);
  const Bounds bounds = mesh_bounds(mesh);
  const double extent = bounds.extent().maxCoeff();
  std::vector<double> depths;
  if (std::isnan(options.depth)) {
    for (double f : options.depth_fractions) depths.push_back(f * extent);
  } else {
    depths.push_back(options.depth);
  }

  auto mps = [&](double threshold, int target) {
    MpsOptions o = options.mps;
    o.selection.threshold = threshold;
    o.selection.target_planes = target;
    return generate_minimal_sections(mesh, o);
  };
  PolypostorPlanes out;
  if (options.mode == PolypostorPlaneMode::Count) {
    out.mps = mps(options.threshold, options.count);
  } else {
    out.mps = mps(options.threshold, 0);
    if (options.mode == PolypostorPlaneMode::Tolerance && out.mps.planes.empty())
      out.mps = mps(options.threshold, 1);
  }
  require(!out.mps.planes.empty(),
          "no plane reaches the MPS threshold " + std::to_string(options.threshold) +
              ": lower it, or choose a plane count or an IoU tolerance");
  out.planes = planes_of(out.mps);
  if (static_cast<int>(out.planes.size()) > options.max_planes) out.planes.resize(options.max_planes);
  out.sources.assign(out.planes.size(), "mps");
  std::tie(out.depth, out.mean_iou) = best_polypostor_depth(mesh, out.planes, depths, options);
  auto record = [&out](const std::string& step) {
    out.history.push_back({static_cast<int>(out.planes.size()), out.mean_iou, step, out.depth});
  };
  record("mps");
  if (options.mode != PolypostorPlaneMode::Tolerance) return out;

  // 1. Below the threshold: MPS with one plane more, while the plane space has any.
  while (out.mean_iou < options.tolerance && static_cast<int>(out.planes.size()) < options.max_planes) {
    MpsResult more = mps(options.threshold, static_cast<int>(out.planes.size()) + 1);
    if (more.planes.size() <= out.planes.size()) break;
    out.planes = planes_of(more);
    out.mps = std::move(more);
    out.sources.assign(out.planes.size(), "mps");
    std::tie(out.depth, out.mean_iou) = best_polypostor_depth(mesh, out.planes, depths, options);
    record("mps");
  }

  // 2. The plane space is used up: the candidate that raises the mean IoU most.
  while (out.mean_iou < options.tolerance && static_cast<int>(out.planes.size()) < options.max_planes) {
    const std::vector<Plane> candidates = candidate_planes(mesh, out.planes, options.offset_fractions);
    if (candidates.empty()) break;
    const std::vector<double> scores = score_all(candidates.size(), options.threads, [&](size_t i) {
      std::vector<Plane> trial = out.planes;
      trial.push_back(candidates[i]);
      return mean_iou(mesh, trial, out.depth, options);
    });
    size_t best = 0;
    for (size_t i = 1; i < scores.size(); ++i)
      if (scores[i] > scores[best] + 1e-12) best = i;
    if (scores[best] < out.mean_iou + options.min_gain) break;
    const Plane candidate = candidates[best];
    bool parallel = false;
    for (const Plane& p : out.planes)
      parallel = parallel || same_direction(candidate.normal.normalized(), p.normal.normalized());
    out.planes.push_back(candidate);
    out.sources.push_back(parallel ? "parallel" : "bisector");
    // The depth may now be better elsewhere (stacks of parallel planes like thin slabs).
    if (std::isnan(options.depth)) {
      std::tie(out.depth, out.mean_iou) = best_polypostor_depth(mesh, out.planes, depths, options);
    } else {
      out.mean_iou = scores[best];
    }
    record(out.sources.back());
  }
  return out;
}

}  // namespace planar_sections
