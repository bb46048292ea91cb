// SPDX-License-Identifier: GPL-3.0-or-later
// Reflective symmetry candidates by voting over point pairs with similar local geometry
// (Mitra, Guibas, Pauly 2006, reduced to reflections; thesis 4.3.4). Eigen only.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_map>
#include <vector>

#include "planar_sections/errors.hpp"
#include "planar_sections/features/reflective_symmetry.hpp"

namespace planar_sections {

namespace {

struct VoteSample {
  Eigen::Vector3d p;
  Eigen::Vector3d n;  // face normal
  double s1 = 0.0, s2 = 0.0;  // curvature signature, s1 ≥ s2
};

constexpr double kSignatureScale = 0.05;   // curvature radius at which atan(scale·k) = π/4
constexpr double kSignatureTolerance = 0.1;
constexpr double kMinPairDistance = 0.05;
constexpr double kCentroidTolerance = 0.05;
constexpr double kNormalTolerance = 15.0 * M_PI / 180.0;
constexpr double kRadius = 0.1;  // mean-shift kernel, Eq. 4.1 units
constexpr int kMaxVotes = 12000;
constexpr int kSeeds = 16;

Eigen::Vector3d corner(const Mesh& m, Eigen::Index t, int k) {
  return m.vertices.row(m.triangles(t, k)).transpose();
}

// Angle-weighted vertex normals: independent of how flat regions are triangulated.
std::vector<Eigen::Vector3d> vertex_normals(const Mesh& m) {
  std::vector<Eigen::Vector3d> n(static_cast<std::size_t>(m.vertices.rows()),
                                 Eigen::Vector3d::Zero());
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    const Eigen::Vector3d a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
    const Eigen::Vector3d fn = (b - a).cross(c - a);
    const double len = fn.norm();
    if (!(len > 0.0)) continue;
    const Eigen::Vector3d u = fn / len;
    const Eigen::Vector3d p[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      n[static_cast<std::size_t>(m.triangles(t, k))] += angle * u;
    }
  }
  for (Eigen::Vector3d& v : n) {
    const double len = v.norm();
    if (len > 0.0) v /= len;
  }
  return n;
}

// Principal curvatures of a triangle: the symmetric 2×2 shape operator that best maps its edges
// onto the differences of its vertex normals (least squares, Rusinkiewicz 2004).
void face_curvatures(const Eigen::Vector3d p[3], const Eigen::Vector3d vn[3],
                     const Eigen::Vector3d& fn, double& k1, double& k2) {
  const Eigen::Vector3d u = (p[1] - p[0]).normalized();
  const Eigen::Vector3d w = fn.cross(u);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = p[(i + 2) % 3] - p[(i + 1) % 3];
    const Eigen::Vector3d dn = vn[(i + 2) % 3] - vn[(i + 1) % 3];
    const double eu = e.dot(u), ew = e.dot(w);
    const Eigen::Vector3d r1(eu, ew, 0.0), r2(0.0, eu, ew);
    A += r1 * r1.transpose() + r2 * r2.transpose();
    b += r1 * dn.dot(u) + r2 * dn.dot(w);
  }
  const Eigen::Vector3d x = A.ldlt().solve(b);
  const double h = 0.5 * (x(0) + x(2));
  const double disc = std::hypot(0.5 * (x(0) - x(2)), x(1));
  k1 = std::isfinite(h + disc) ? h + disc : 0.0;
  k2 = std::isfinite(h - disc) ? h - disc : 0.0;
}

std::vector<VoteSample> vote_samples(const Mesh& m, int count) {
  std::vector<double> cumulative;
  std::vector<Eigen::Index> faces;
  double total = 0.0;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    const double area =
        0.5 * (corner(m, t, 1) - corner(m, t, 0)).cross(corner(m, t, 2) - corner(m, t, 0)).norm();
    if (!(area > 0.0)) continue;
    total += area;
    cumulative.push_back(total);
    faces.push_back(t);
  }
  std::vector<VoteSample> out;
  if (faces.empty()) return out;
  const std::vector<Eigen::Vector3d> vn = vertex_normals(m);
  std::mt19937 rng(20270105u);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double r = uni(rng) * total;
    const std::size_t k = std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin(),
        faces.size() - 1);
    const Eigen::Index t = faces[k];
    double a = uni(rng), b = uni(rng);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    const Eigen::Vector3d p[3] = {corner(m, t, 0), corner(m, t, 1), corner(m, t, 2)};
    const Eigen::Vector3d n[3] = {vn[static_cast<std::size_t>(m.triangles(t, 0))],
                                  vn[static_cast<std::size_t>(m.triangles(t, 1))],
                                  vn[static_cast<std::size_t>(m.triangles(t, 2))]};
    VoteSample s;
    s.p = p[0] + a * (p[1] - p[0]) + b * (p[2] - p[0]);
    s.n = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    double k1 = 0.0, k2 = 0.0;
    face_curvatures(p, n, s.n, k1, k2);
    s.s1 = std::atan(kSignatureScale * k1);
    s.s2 = std::atan(kSignatureScale * k2);
    out.push_back(s);
  }
  return out;
}

// Eq. 4.1 between a vote and a centre, with the vote oriented towards the centre's normal;
// returns false when beyond the radius. `oriented` receives the oriented vote.
bool within(const SpacePlane& vote, const SpacePlane& centre, double radius, double& dist,
            SpacePlane& oriented) {
  const double cos_radius = std::cos(std::min(radius, M_PI / 2));
  double dot = vote.normal.dot(centre.normal);
  const double sign = dot < 0.0 ? -1.0 : 1.0;
  dot *= sign;
  if (dot < cos_radius) return false;
  dist = std::acos(std::min(1.0, dot)) + std::abs(sign * vote.d - centre.d);
  if (dist >= radius) return false;
  oriented = {sign * vote.normal, sign * vote.d};
  return true;
}

}  // namespace

std::vector<SymmetryVoteCluster> voted_symmetry_candidates(const Mesh& mesh,
                                                           const Eigen::Vector3d& centroid,
                                                           const SymmetryOptions& options) {
  if (options.voting_samples <= 1 || options.voting_candidates < 0) {
    throw Error(ErrorCode::InvalidArgument,
                "voting samples must be at least 2 and voting candidates non-negative");
  }
  std::vector<SymmetryVoteCluster> clusters;
  if (options.voting_candidates == 0) return clusters;
  std::vector<VoteSample> samples = vote_samples(mesh, options.voting_samples);
  // Sorted by the first signature: similar pairs are a window of the order.
  std::sort(samples.begin(), samples.end(),
            [](const VoteSample& a, const VoteSample& b) { return a.s1 < b.s1; });
  const double cos_normal = std::cos(kNormalTolerance);
  std::vector<SpacePlane> votes;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const VoteSample& a = samples[i];
    for (std::size_t j = i + 1; j < samples.size(); ++j) {
      const VoteSample& b = samples[j];
      if (b.s1 - a.s1 > kSignatureTolerance) break;
      if (std::abs(b.s2 - a.s2) > kSignatureTolerance) continue;
      const Eigen::Vector3d diff = a.p - b.p;
      const double len = diff.norm();
      if (len < kMinPairDistance) continue;
      const Eigen::Vector3d n = diff / len;
      const double d = n.dot(0.5 * (a.p + b.p));
      if (std::abs(n.dot(centroid) - d) > kCentroidTolerance) continue;
      const Eigen::Vector3d mirrored = a.n - 2.0 * n.dot(a.n) * n;
      if (mirrored.dot(b.n) < cos_normal) continue;
      votes.push_back(canonical({n, d}));
    }
  }
  if (votes.empty()) return clusters;
  // A fixed thinning keeps the clustering cost bounded.
  if (votes.size() > static_cast<std::size_t>(kMaxVotes)) {
    std::vector<SpacePlane> kept;
    kept.reserve(kMaxVotes);
    const double step = static_cast<double>(votes.size()) / kMaxVotes;
    for (int k = 0; k < kMaxVotes; ++k) kept.push_back(votes[static_cast<std::size_t>(k * step)]);
    votes.swap(kept);
  }
  const int total = static_cast<int>(votes.size());
  // Modes one by one: mean shift over all votes from the densest (θ, φ, d) bin (6° × 6° ×
  // 0.04) of the votes no mode has claimed yet; a mode then claims the votes within its radius
  // (and its seed bin's), so the next seed starts elsewhere.
  const double angle_bin = 6.0 * M_PI / 180.0, d_bin = 0.04;
  std::vector<int> vote_bin(static_cast<std::size_t>(total));
  std::vector<std::vector<int>> bin_votes;
  {
    std::unordered_map<std::int64_t, int> index;
    for (int k = 0; k < total; ++k) {
      const PlaneSpaceCoordinates c = plane_space_coordinates(votes[k]);
      const std::int64_t key = (static_cast<std::int64_t>(c.theta / angle_bin) * 64 +
                                static_cast<std::int64_t>((c.phi + M_PI / 2) / angle_bin)) * 64 +
                               static_cast<std::int64_t>(c.d / d_bin);
      auto [it, inserted] = index.try_emplace(key, static_cast<int>(bin_votes.size()));
      if (inserted) bin_votes.emplace_back();
      bin_votes[it->second].push_back(k);
      vote_bin[k] = it->second;
    }
  }
  std::vector<int> alive_in_bin(bin_votes.size());
  for (std::size_t b = 0; b < bin_votes.size(); ++b) alive_in_bin[b] = static_cast<int>(bin_votes[b].size());
  std::vector<char> alive(static_cast<std::size_t>(total), 1);
  const auto claim = [&](int k) {
    if (!alive[k]) return;
    alive[k] = 0;
    --alive_in_bin[vote_bin[k]];
  };
  struct Mode {
    SpacePlane plane;
    int votes;
  };
  std::vector<Mode> modes;
  const int min_votes = std::max(1, static_cast<int>(std::ceil(options.voting_min_support * total)));
  for (int s = 0; s < kSeeds; ++s) {
    const auto best = std::max_element(alive_in_bin.begin(), alive_in_bin.end());
    if (best == alive_in_bin.end() || *best == 0) break;
    const int seed_bin = static_cast<int>(best - alive_in_bin.begin());
    SpacePlane centre;
    for (int k : bin_votes[seed_bin]) {
      if (alive[k]) {
        centre = votes[k];
        break;
      }
    }
    int support = 0;
    for (int it = 0; it < 8; ++it) {
      Eigen::Vector3d sum_n = Eigen::Vector3d::Zero();
      double sum_d = 0.0;
      int count = 0;
      for (const SpacePlane& v : votes) {
        double dist = 0.0;
        SpacePlane o;
        if (!within(v, centre, kRadius, dist, o)) continue;
        sum_n += o.normal, sum_d += o.d, ++count;
      }
      if (count == 0 || sum_n.norm() == 0.0) break;
      support = count;
      const SpacePlane next{sum_n.normalized(), sum_d / count};
      const double moved = plane_distance(next, centre);
      centre = next;
      if (moved < 1e-4) break;
    }
    for (int k = 0; k < total; ++k) {
      double dist = 0.0;
      SpacePlane o;
      if (alive[k] && within(votes[k], centre, kRadius, dist, o)) claim(k);
    }
    for (int k : bin_votes[seed_bin]) claim(k);
    bool duplicate = false;
    for (const Mode& m : modes) duplicate |= plane_distance(m.plane, centre) < kRadius;
    if (!duplicate && support >= min_votes) modes.push_back({canonical(centre), support});
  }
  std::stable_sort(modes.begin(), modes.end(),
                   [](const Mode& a, const Mode& b) { return a.votes > b.votes; });
  for (const Mode& m : modes) clusters.push_back({m.plane, m.votes, total});
  return clusters;
}

}  // namespace planar_sections
