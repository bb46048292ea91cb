// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/features/reflective_symmetry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "planar_sections/errors.hpp"
#include "surface_distance.hpp"

namespace planar_sections {

namespace {

using detail::SurfaceDistance;

// Mean distance of the first `count` samples, mirrored in `plane`, to the surface.
double mirrored_mean(const SurfaceDistance& surface, const SpacePlane& plane, std::size_t count) {
  const Eigen::Vector3d n = plane.normal.normalized();
  const double d = plane.d;
  return surface.mean_distance(
      [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return p - 2.0 * (n.dot(p) - d) * n; },
      count);
}

SpacePlane tilted(const SpacePlane& base, double alpha, double beta, double offset) {
  const Eigen::Vector3d n = base.normal.normalized();
  const Eigen::Vector3d t1 = n.unitOrthogonal();
  const Eigen::Vector3d t2 = n.cross(t1);
  const Eigen::Vector3d m =
      (n + std::tan(alpha) * t1 + std::tan(beta) * t2).normalized();
  // Keep the plane through the same point of the base plane closest to the origin, then offset.
  const Eigen::Vector3d p = base.d * n;
  return {m, m.dot(p) + offset};
}

// Bounded pattern search on (tilt, tilt, offset) minimising the mirrored distance.
SpacePlane polish(const SurfaceDistance& surface, const SpacePlane& start, std::size_t count) {
  const double max_angle = 4.0 * M_PI / 180.0, max_offset = 0.04;
  double x[3] = {0.0, 0.0, 0.0};
  double step[3] = {max_angle / 2.0, max_angle / 2.0, max_offset / 2.0};
  const double bound[3] = {max_angle, max_angle, max_offset};
  double best = mirrored_mean(surface, start, count);
  int evaluations = 0;
  const int max_evaluations = 60;  // bounds the cost per candidate
  for (int it = 0; it < 5 && evaluations < max_evaluations; ++it) {
    bool improved = true;
    while (improved && evaluations < max_evaluations) {
      improved = false;
      for (int k = 0; k < 3; ++k) {
        for (double sign : {-1.0, 1.0}) {
          double y[3] = {x[0], x[1], x[2]};
          y[k] += sign * step[k];
          if (std::abs(y[k]) > bound[k] + 1e-12) continue;
          const double val = mirrored_mean(surface, tilted(start, y[0], y[1], y[2]), count);
          ++evaluations;
          if (val < best - 1e-12) {
            best = val, x[0] = y[0], x[1] = y[1], x[2] = y[2], improved = true;
          }
        }
      }
    }
    for (double& s : step) s *= 0.5;
  }
  return canonical(tilted(start, x[0], x[1], x[2]));
}

struct Line {
  Eigen::Vector3d point, direction;
};

// Whether `plane` is one of a continuum of symmetry planes (a surface of revolution, a sphere):
// turned by ±0.3 rad about its line of intersection with a plane already found, its mirrored
// mean distance stays within `limit`. Voting on such a surface finds arbitrary members of the
// family; they are left out, and the line is added to `continua`.
bool in_a_continuum(const SurfaceDistance& surface, const SpacePlane& plane,
                    const std::vector<SymmetryPlane>& found, double limit,
                    std::vector<Line>& continua) {
  const std::size_t count = std::min<std::size_t>(300, surface.num_samples());
  const Eigen::Vector3d n1 = plane.normal.normalized();
  for (const SymmetryPlane& f : found) {
    const Eigen::Vector3d n2 = f.plane.normal.normalized();
    const Eigen::Vector3d a = n1.cross(n2);
    const double a2 = a.squaredNorm();
    if (a2 < 0.01) continue;  // (nearly) parallel: no line
    const Eigen::Vector3d x0 = (plane.d * n2.cross(a) + f.plane.d * a.cross(n1)) / a2;
    bool both = true;
    for (double angle : {0.3, -0.3}) {
      const Eigen::Vector3d m = Eigen::AngleAxisd(angle, a.normalized()) * n1;
      both = both && mirrored_mean(surface, {m, m.dot(x0)}, count) <= limit;
    }
    if (both) {
      continua.push_back({x0, a.normalized()});
      return true;
    }
  }
  return false;
}

}  // namespace

double mirrored_mean_distance(const Mesh& mesh, const SpacePlane& plane, int samples) {
  if (samples <= 0) throw Error(ErrorCode::InvalidArgument, "samples must be positive");
  const SurfaceDistance surface(mesh, samples);
  return mirrored_mean(surface, plane, surface.num_samples());
}

std::vector<SymmetryPlane> detect_reflective_symmetries(const Mesh& mesh,
                                                        const PrincipalAxes& axes,
                                                        const SymmetryOptions& options) {
  if (options.voting && (options.voting_samples < 2 || options.voting_candidates < 0 ||
                         !(options.voting_min_support >= 0.0))) {
    throw Error(ErrorCode::InvalidArgument,
                "voting samples must be at least 2, voting candidates and support non-negative");
  }
  if (options.samples <= 0 || !(options.tolerance > 0.0)) {
    throw Error(ErrorCode::InvalidArgument,
                "symmetry samples and tolerance must be positive (got " +
                    std::to_string(options.samples) + ", " + std::to_string(options.tolerance) +
                    ")");
  }
  const SurfaceDistance surface(mesh, options.samples);
  struct Candidate {
    SpacePlane plane;
    std::string source;
    bool voted = false;
  };
  std::vector<Candidate> candidates;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = axes.axes.col(i);
    candidates.push_back({canonical({e, e.dot(axes.centroid)}), "PCA e" + std::to_string(i + 1)});
  }
  const char* names[] = {"axis X", "axis Y", "axis Z"};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
    candidates.push_back({canonical({e, e.dot(axes.centroid)}), names[i]});
    candidates.push_back({canonical({e, 0.0}), std::string(names[i]) + " (box centre)"});
  }
  const std::size_t polish_samples = std::min<std::size_t>(300, surface.num_samples());
  std::vector<SymmetryPlane> found;
  std::vector<SpacePlane> polished_starts;  // neighbourhoods the polish has already searched
  std::vector<Line> continua;               // axes of continuous families of symmetry planes
  // Returns whether the candidate took a full verification (it passed the quick look).
  const auto consider = [&](const Candidate& c, bool skip_polished) -> bool {
    // Voted planes come from noisy votes: they are kept apart from the planes already found by
    // the plane-space influence radius (0.1), or by 0.15 from those scoring 0.9 or more, and
    // merged with those within 0.15 after the polish (the better one stays).
    const double near = c.voted ? 0.1 : 0.05, merge = c.voted ? 0.15 : 0.05;
    bool duplicate = false;
    for (const SymmetryPlane& s : found) {
      const double dist = plane_distance(s.plane, c.plane);
      duplicate |= dist < near || (c.voted && s.score >= 0.9 && dist < merge);
    }
    if (skip_polished) {
      for (const SpacePlane& p : polished_starts) duplicate |= plane_distance(p, c.plane) < 0.05;
      for (const Line& l : continua) {
        duplicate |= std::abs(c.plane.normal.dot(l.direction)) < 0.1 &&
                     std::abs(c.plane.normal.dot(l.point) - c.plane.d) < 0.05;
      }
    }
    if (duplicate) return false;
    SpacePlane plane = c.plane;
    // A quick look with a few samples rejects most candidates (far queries are the slow ones).
    const std::size_t quick = std::min<std::size_t>(100, surface.num_samples());
    // Voted planes start closer (below): a stricter look.
    const double look = (c.voted ? 1.25 : 2.0) * options.tolerance;
    if (mirrored_mean(surface, plane, quick) > look) return false;
    // and a second one with the polish's samples.
    if (c.voted && mirrored_mean(surface, plane, polish_samples) > options.tolerance) return true;
    double mean = mirrored_mean(surface, plane, surface.num_samples());
    // A voted plane of a continuum (checked before the polish, which it would not survive).
    if (c.voted && mean < 2.0 * options.tolerance &&
        in_a_continuum(surface, plane, found, std::max(2.0 * mean, (1.0 - options.min_score) * options.tolerance), continua)) {
      return true;
    }
    // Only candidates already near a symmetry are worth polishing. A voted plane is the mean of
    // many votes, so it starts closer: below 0.75 times the tolerance (measured: the true
    // symmetries of the tests start below 0.45 times it, near-misses on animals at 0.5–0.9).
    if (c.voted && mean >= 0.75 * options.tolerance) return true;
    if (options.refine && mean < 2.0 * options.tolerance) {
      polished_starts.push_back(plane);
      const SpacePlane polished = polish(surface, plane, polish_samples);
      const double polished_mean = mirrored_mean(surface, polished, surface.num_samples());
      if (polished_mean < mean) plane = polished, mean = polished_mean;
    }
    const double score = std::clamp(1.0 - mean / options.tolerance, 0.0, 1.0);
    if (score < options.min_score) return true;
    bool merged = false;
    for (SymmetryPlane& s : found) {
      if (plane_distance(s.plane, plane) < merge) {
        if (score > s.score) s = {canonical(plane), mean, score, c.source};
        merged = true;
      }
    }
    if (!merged) found.push_back({canonical(plane), mean, score, c.source});
    return true;
  };
  for (const Candidate& c : candidates) consider(c, false);
  // Point-pair voting: planes the principal and axis directions miss. A vote cluster near a
  // plane already found or already polished adds nothing.
  if (options.voting) {
    int verified = 0;
    for (const SymmetryVoteCluster& v : voted_symmetry_candidates(mesh, axes.centroid, options)) {
      if (verified >= options.voting_candidates) break;
      verified += consider({v.plane, "voting", true}, true) ? 1 : 0;
    }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const SymmetryPlane& a, const SymmetryPlane& b) { return a.score > b.score; });
  return found;
}

}  // namespace planar_sections
