// SPDX-License-Identifier: GPL-3.0-or-later
#include "contour_chaining.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace planar_sections::detail {

namespace {

// Chains entered at endpoint 2c (head) run forward, at 2c+1 (tail) reversed.
Eigen::Vector2d endpoint(const std::vector<Chain>& chains, size_t e) {
  const auto& pts = chains[e / 2].points;
  return (e % 2 == 0) ? pts.front() : pts.back();
}

void append_chain(std::vector<Eigen::Vector2d>& out, const std::vector<Eigen::Vector2d>& pts,
                  bool reverse, bool skip_first) {
  if (!reverse) {
    out.insert(out.end(), pts.begin() + (skip_first ? 1 : 0), pts.end());
  } else {
    out.insert(out.end(), pts.rbegin() + (skip_first ? 1 : 0), pts.rend());
  }
}

// Unit direction of a polyline leaving its last point (`at_end`) or entering at its first point.
Eigen::Vector2d end_direction(const std::vector<Eigen::Vector2d>& pts, bool at_end) {
  if (pts.size() < 2) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d d = at_end ? (pts.back() - pts[pts.size() - 2]) : (pts[1] - pts[0]);
  const double n = d.norm();
  return n > 0.0 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::Zero();
}

// Cubic Hermite points strictly between p0 and p1, leaving p0 along t0 and arriving along t1.
void hermite_bridge(std::vector<Eigen::Vector2d>& out, const Eigen::Vector2d& p0,
                    const Eigen::Vector2d& t0, const Eigen::Vector2d& p1,
                    const Eigen::Vector2d& t1, double step) {
  const double len = (p1 - p0).norm();
  if (len == 0.0) return;
  const Eigen::Vector2d m0 = 0.5 * len * t0, m1 = 0.5 * len * t1;
  const int n = std::clamp(static_cast<int>(len / std::max(step, 1e-300)), 1, 32);
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / (n + 1);
    const double t2 = t * t, t3 = t2 * t;
    out.push_back((2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 +
                  (t3 - t2) * m1);
  }
}

double mean_step(const std::vector<Eigen::Vector2d>& pts) {
  if (pts.size() < 2) return 0.0;
  double sum = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) sum += (pts[i] - pts[i - 1]).norm();
  return sum / static_cast<double>(pts.size() - 1);
}

}  // namespace

void link_open_chains(std::vector<Chain>& chains, double tolerance) {
  std::vector<Chain> open;
  std::vector<Chain> result;
  for (auto& c : chains) (c.closed ? result : open).push_back(std::move(c));
  if (open.empty()) {
    chains = std::move(result);
    return;
  }
  const double cell = std::max(tolerance, std::numeric_limits<double>::min());
  const double tol2 = tolerance * tolerance;
  auto key = [&](const Eigen::Vector2d& p, long dx, long dy) {
    const auto x = static_cast<std::int64_t>(std::floor(p.x() / cell)) + dx;
    const auto y = static_cast<std::int64_t>(std::floor(p.y() / cell)) + dy;
    return static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(y);
  };
  const size_t ne = 2 * open.size();
  std::unordered_multimap<std::uint64_t, size_t> grid;
  grid.reserve(ne);
  for (size_t e = 0; e < ne; ++e) grid.emplace(key(endpoint(open, e), 0, 0), e);

  // Greedy matching of every endpoint to its nearest free endpoint within the tolerance.
  std::vector<long> match(ne, -1);
  for (size_t e = 0; e < ne; ++e) {
    if (match[e] >= 0) continue;
    const Eigen::Vector2d p = endpoint(open, e);
    long best = -1;
    double best_d2 = tol2;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        auto [lo, hi] = grid.equal_range(key(p, dx, dy));
        for (auto it = lo; it != hi; ++it) {
          const size_t f = it->second;
          if (f == e || match[f] >= 0) continue;
          if ((f ^ 1) == e && open[e / 2].points.size() < 3) continue;  // a lone segment
          const double d2 = (endpoint(open, f) - p).squaredNorm();
          if (d2 <= best_d2) {
            best_d2 = d2;
            best = static_cast<long>(f);
          }
        }
      }
    }
    if (best >= 0) {
      match[e] = best;
      match[static_cast<size_t>(best)] = static_cast<long>(e);
    }
  }

  // Each chain is an edge between its two endpoints, each match another edge: walk the paths.
  std::vector<char> visited(open.size(), 0);
  for (size_t c = 0; c < open.size(); ++c) {
    if (visited[c]) continue;
    // Go backwards from the head until the path starts or comes round.
    size_t first = c;
    bool first_reversed = false;
    for (size_t e = 2 * c; match[e] >= 0;) {
      const auto m = static_cast<size_t>(match[e]);
      if (m / 2 == c) break;  // a cycle through c
      first = m / 2;
      first_reversed = (m % 2 == 0);  // entered at its head going backwards: runs reversed
      e = m ^ 1;
    }
    Chain out;
    size_t cur = first;
    bool rev = first_reversed;
    for (;;) {
      visited[cur] = 1;
      append_chain(out.points, open[cur].points, rev, !out.points.empty());
      const size_t exit = 2 * cur + (rev ? 0 : 1);
      if (match[exit] < 0) break;
      const auto m = static_cast<size_t>(match[exit]);
      if (m / 2 == first && (m % 2 == 1) == first_reversed) {
        out.closed = true;
        break;
      }
      if (visited[m / 2]) break;
      cur = m / 2;
      rev = (m % 2 == 1);
    }
    if (out.closed && out.points.size() > 1 && (out.points.back() - out.points.front()).squaredNorm() <= tol2) {
      out.points.pop_back();
    }
    result.push_back(std::move(out));
  }
  chains = std::move(result);
}

void rings_from_chains(std::vector<Chain>&& chains, bool close_open, std::vector<Polygon2>& rings,
                       std::vector<bool>& was_open) {
  auto emit = [&](const std::vector<Eigen::Vector2d>& pts, bool open) {
    Polygon2 r(static_cast<Eigen::Index>(pts.size()), 2);
    for (size_t i = 0; i < pts.size(); ++i) r.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
    rings.push_back(std::move(r));
    was_open.push_back(open);
  };
  std::vector<Chain> open;
  for (auto& c : chains) {
    if (c.closed) {
      emit(c.points, false);
    } else if (close_open) {
      open.push_back(std::move(c));
    }
  }
  // Join open chains end to nearest end into loops, bridging the gaps smoothly.
  std::vector<char> taken(open.size(), 0);
  for (size_t a = 0; a < open.size(); ++a) {
    if (taken[a]) continue;
    taken[a] = 1;
    std::vector<Eigen::Vector2d> loop = open[a].points;
    const double step = std::max(mean_step(loop), 0.0);
    for (;;) {
      const Eigen::Vector2d tail = loop.back();
      double best = (tail - loop.front()).norm();
      long pick = -1;
      bool pick_rev = false;
      for (size_t b = 0; b < open.size(); ++b) {
        if (taken[b]) continue;
        const double dh = (open[b].points.front() - tail).norm();
        const double dt = (open[b].points.back() - tail).norm();
        if (dh < best) { best = dh; pick = static_cast<long>(b); pick_rev = false; }
        if (dt < best) { best = dt; pick = static_cast<long>(b); pick_rev = true; }
      }
      const Eigen::Vector2d t0 = end_direction(loop, true);
      if (pick < 0) {
        // Copies: hermite_bridge appends to `loop`, which may move its points.
        const Eigen::Vector2d head = loop.front(), t1 = end_direction(loop, false);
        hermite_bridge(loop, tail, t0, head, t1, step);
        break;
      }
      auto& next = open[static_cast<size_t>(pick)].points;
      if (pick_rev) std::reverse(next.begin(), next.end());
      hermite_bridge(loop, tail, t0, next.front(), end_direction(next, false), step);
      loop.insert(loop.end(), next.begin(), next.end());
      taken[static_cast<size_t>(pick)] = 1;
    }
    emit(loop, true);
  }
}

}  // namespace planar_sections::detail
