// SPDX-License-Identifier: GPL-3.0-or-later
// Connectedness and locked-cycle feasibility on the intersection graph (thesis 3.1.6, 5.5.1).
#include "planar_sections/assembly/assembly_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

struct Graph {
  int n = 0;
  std::vector<std::vector<int>> adj;       // sorted neighbours
  std::vector<std::vector<int>> edge_of;   // n x n: edge index or -1
  std::vector<char> alive;
};

struct CycleSearch {
  const Graph& g;
  const std::vector<AssemblyEdge>& edges;
  double sin_tol;
  int max_len;
  int max_cycles;
  std::vector<std::vector<int>> found;
  bool truncated = false;
  std::vector<int> path;
  std::vector<char> on_path;

  bool parallel(int e, int f) const {
    return edges[e].direction.cross(edges[f].direction).norm() <= sin_tol;
  }
  // The path's slits must stay pairwise non-parallel for the cycle to be locked.
  bool slit_fits(int e) const {
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      if (parallel(e, g.edge_of[path[i]][path[i + 1]])) return false;
    }
    return true;
  }
  bool adjacent(int u, int v) const { return g.edge_of[u][v] >= 0; }

  void extend(int s) {
    if (static_cast<int>(found.size()) >= max_cycles) {
      truncated = true;
      return;
    }
    const int u = path.back();
    for (int w : g.adj[u]) {
      if (w <= s || on_path[w] || !g.alive[w]) continue;
      // w must not be adjacent to any inner path vertex except u (chordless).
      bool chord = false;
      for (std::size_t i = 1; i + 1 < path.size(); ++i) {
        if (adjacent(path[i], w)) { chord = true; break; }
      }
      if (chord) continue;
      const int e_uw = g.edge_of[u][w];
      if (!slit_fits(e_uw)) continue;
      if (path.size() >= 2 && adjacent(w, s)) {
        // Closes a chordless cycle s, path..., w; count each cycle once (path[1] < w).
        if (path[1] < w) {
          const int e_ws = g.edge_of[w][s];
          path.push_back(w);
          bool ok = slit_fits(e_ws);
          path.pop_back();
          if (ok && parallel(e_ws, e_uw)) ok = false;
          if (ok) {
            std::vector<int> c = path;
            c.push_back(w);
            found.push_back(std::move(c));
            if (static_cast<int>(found.size()) >= max_cycles) {
              truncated = true;
              return;
            }
          }
        }
        continue;  // going on past a neighbour of s would leave a chord to s
      }
      if (static_cast<int>(path.size()) + 1 >= max_len) continue;
      path.push_back(w);
      on_path[w] = 1;
      extend(s);
      on_path[w] = 0;
      path.pop_back();
      if (truncated) return;
    }
  }

  void run() {
    on_path.assign(g.n, 0);
    for (int s = 0; s < g.n && !truncated; ++s) {
      if (!g.alive[s]) continue;
      path = {s};
      on_path[s] = 1;
      extend(s);
      on_path[s] = 0;
    }
  }
};

}  // namespace

AssemblyReport check_assembly(int n, const std::vector<AssemblyEdge>& edges,
                              const AssemblyOptions& options) {
  if (n < 0) throw Error(ErrorCode::InvalidArgument, "check_assembly: negative section count");
  if (options.root < -1 || options.root >= std::max(n, 1)) {
    throw Error(ErrorCode::InvalidArgument, "check_assembly: root section out of range");
  }
  if (options.max_cycle_length < 3 || options.max_cycles < 1 ||
      !(options.parallel_tolerance >= 0.0)) {
    throw Error(ErrorCode::InvalidArgument,
                "check_assembly: max_cycle_length must be >= 3, max_cycles >= 1 and the "
                "parallel tolerance >= 0");
  }
  AssemblyReport r;
  r.num_sections = n;
  Graph g;
  g.n = n;
  g.adj.assign(n, {});
  g.edge_of.assign(n, std::vector<int>(n, -1));
  g.alive.assign(n, 1);
  for (const AssemblyEdge& e0 : edges) {
    AssemblyEdge e = e0;
    if (e.a < 0 || e.b < 0 || e.a >= n || e.b >= n || e.a == e.b) {
      throw Error(ErrorCode::InvalidArgument, "check_assembly: an edge names a section out of range");
    }
    if (e.a > e.b) std::swap(e.a, e.b);
    if (g.edge_of[e.a][e.b] >= 0) continue;  // one edge per pair
    const double len = e.direction.norm();
    if (!(len > 0.0) || !std::isfinite(len)) {
      throw Error(ErrorCode::InvalidArgument, "check_assembly: an edge has no direction");
    }
    e.direction /= len;
    g.edge_of[e.a][e.b] = g.edge_of[e.b][e.a] = static_cast<int>(r.edges.size());
    g.adj[e.a].push_back(e.b);
    g.adj[e.b].push_back(e.a);
    r.edges.push_back(e);
  }
  for (auto& a : g.adj) std::sort(a.begin(), a.end());

  // Components (breadth-first, numbered in order of their lowest section).
  r.component.assign(n, -1);
  std::vector<int> sizes;
  for (int s = 0; s < n; ++s) {
    if (r.component[s] >= 0) continue;
    const int c = r.num_components++;
    sizes.push_back(0);
    std::vector<int> queue = {s};
    r.component[s] = c;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      ++sizes[c];
      for (int w : g.adj[queue[q]]) {
        if (r.component[w] < 0) {
          r.component[w] = c;
          queue.push_back(w);
        }
      }
    }
  }
  if (n > 0) {
    if (options.root >= 0) {
      r.root = options.root;
    } else {
      const int big = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
      r.root = static_cast<int>(std::find(r.component.begin(), r.component.end(), big) -
                                r.component.begin());
    }
    for (int s = 0; s < n; ++s) {
      if (r.component[s] != r.component[r.root]) r.unconnected.push_back(s);
    }
  }

  // Locked chordless cycles, then greedy removals until none is left.
  const double sin_tol = std::sin(options.parallel_tolerance * M_PI / 180.0);
  auto search = [&]() {
    CycleSearch cs{g, r.edges, sin_tol, options.max_cycle_length, options.max_cycles, {}, false, {}, {}};
    cs.run();
    return cs;
  };
  CycleSearch first = search();
  r.locked_cycles = first.found;
  r.cycles_truncated = first.truncated;
  std::vector<std::vector<int>> cycles = first.found;
  while (!cycles.empty()) {
    std::vector<int> count(n, 0);
    for (const auto& c : cycles) for (int v : c) ++count[v];
    const int pick = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
    r.suggested_removals.push_back(pick);
    g.alive[pick] = 0;
    cycles = search().found;
  }
  std::sort(r.suggested_removals.begin(), r.suggested_removals.end());
  return r;
}

AssemblyReport check_assembly(const std::vector<Section>& sections, const AssemblyOptions& options,
                              const IntersectionOptions& intersection) {
  std::vector<AssemblyEdge> edges;
  for (const SectionIntersection& x : section_intersections(sections, intersection)) {
    edges.push_back({x.a, x.b, x.line.direction});
  }
  return check_assembly(static_cast<int>(sections.size()), edges, options);
}

}  // namespace planar_sections
