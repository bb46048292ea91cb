// SPDX-License-Identifier: GPL-3.0-or-later
// Thesis Section 3.1.2: each triangle crossing the plane gives one segment between two of its
// edges; segments are linked through the edges they share (face adjacency). The crossing point of
// an edge is computed once, from the edge's canonical direction, so both faces agree on it.
#include "plane_mesh_intersection.hpp"

#include <algorithm>
#include <utility>

namespace planar_sections::detail {

EdgeTopology build_edge_topology(const Mesh& mesh) {
  const auto nt = static_cast<std::int64_t>(mesh.triangles.rows());
  std::vector<std::pair<std::uint64_t, std::int64_t>> keys;  // (v0 << 32 | v1, 3·face + k)
  keys.reserve(static_cast<size_t>(3 * nt));
  EdgeTopology topo;
  topo.face_edges.assign(static_cast<size_t>(3 * nt), -1);
  for (std::int64_t t = 0; t < nt; ++t) {
    const auto a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
    if (a == b || b == c || a == c) continue;
    for (int k = 0; k < 3; ++k) {
      auto u = static_cast<std::uint32_t>(mesh.triangles(t, k));
      auto v = static_cast<std::uint32_t>(mesh.triangles(t, (k + 1) % 3));
      if (u > v) std::swap(u, v);
      keys.emplace_back((static_cast<std::uint64_t>(u) << 32) | v, 3 * t + k);
    }
  }
  std::sort(keys.begin(), keys.end());
  std::int32_t edge = -1;
  std::uint64_t last = ~std::uint64_t{0};
  for (const auto& [key, slot] : keys) {
    if (key != last) {
      ++edge;
      last = key;
      topo.edge_v0.push_back(static_cast<std::int32_t>(key >> 32));
      topo.edge_v1.push_back(static_cast<std::int32_t>(key & 0xffffffffu));
    }
    topo.face_edges[static_cast<size_t>(slot)] = edge;
  }
  return topo;
}

bool triangle_crosses(const Mesh& mesh, std::int32_t face, const PlaneFunction& s) {
  bool below = false, above = false;
  for (int k = 0; k < 3; ++k) {
    const double d = s(mesh.vertices.row(mesh.triangles(face, k)).transpose());
    (d < 0.0 ? below : above) = true;
  }
  return below && above;
}

std::vector<Chain> chain_intersections(const Mesh& mesh, const EdgeTopology& topo,
                                       const Plane& plane,
                                       const std::vector<std::int32_t>& faces) {
  const PlaneFunction s(plane);
  // Each crossing face contributes its two crossing edges: (edge, arc) records.
  std::vector<std::pair<std::int32_t, std::int32_t>> ends;  // (edge id, arc index)
  ends.reserve(2 * faces.size());
  std::int32_t arcs = 0;
  for (const std::int32_t f : faces) {
    int found = 0;
    std::int32_t e[2] = {-1, -1};
    for (int k = 0; k < 3; ++k) {
      const std::int32_t edge = topo.face_edges[3 * static_cast<size_t>(f) + k];
      if (edge < 0) break;
      const bool a = s(mesh.vertices.row(topo.edge_v0[edge]).transpose()) < 0.0;
      const bool b = s(mesh.vertices.row(topo.edge_v1[edge]).transpose()) < 0.0;
      if (a != b && found < 2) e[found++] = edge;
    }
    if (found != 2) continue;
    ends.emplace_back(e[0], arcs);
    ends.emplace_back(e[1], arcs);
    ++arcs;
  }
  std::sort(ends.begin(), ends.end());

  // Nodes = distinct crossed edges; arc_node[2·arc + j] = node of the arc's j-th end.
  std::vector<std::int32_t> node_edge;
  std::vector<std::int32_t> node_first;  // CSR into `ends`
  std::vector<std::int32_t> arc_node(2 * static_cast<size_t>(arcs), -1);
  for (size_t i = 0; i < ends.size(); ++i) {
    if (i == 0 || ends[i].first != ends[i - 1].first) {
      node_edge.push_back(ends[i].first);
      node_first.push_back(static_cast<std::int32_t>(i));
    }
    const auto node = static_cast<std::int32_t>(node_edge.size() - 1);
    const size_t slot = 2 * static_cast<size_t>(ends[i].second);
    arc_node[arc_node[slot] < 0 ? slot : slot + 1] = node;
  }
  node_first.push_back(static_cast<std::int32_t>(ends.size()));

  // Crossing points, in the plane frame.
  std::vector<Eigen::Vector2d> point(node_edge.size());
  for (size_t i = 0; i < node_edge.size(); ++i) {
    const std::int32_t e = node_edge[i];
    const Eigen::Vector3d va = mesh.vertices.row(topo.edge_v0[e]).transpose();
    const Eigen::Vector3d vb = mesh.vertices.row(topo.edge_v1[e]).transpose();
    const double sa = s(va), sb = s(vb);
    Eigen::Vector3d p;
    if (sa == 0.0) {
      p = va;
    } else if (sb == 0.0) {
      p = vb;
    } else {
      p = va + (sa / (sa - sb)) * (vb - va);
    }
    point[i] = plane.to_plane(p);
  }

  std::vector<char> used(static_cast<size_t>(arcs), 0);
  auto next_arc = [&](std::int32_t node) -> std::int32_t {
    for (std::int32_t i = node_first[node]; i < node_first[node + 1]; ++i) {
      const std::int32_t arc = ends[static_cast<size_t>(i)].second;
      if (!used[static_cast<size_t>(arc)]) return arc;
    }
    return -1;
  };
  auto other_end = [&](std::int32_t arc, std::int32_t node) {
    const std::int32_t a = arc_node[2 * static_cast<size_t>(arc)];
    return a == node ? arc_node[2 * static_cast<size_t>(arc) + 1] : a;
  };
  // Walks from `node` along unused arcs; returns the nodes visited after `node`, and whether the
  // walk came back to `stop`.
  auto walk = [&](std::int32_t node, std::int32_t stop, std::vector<std::int32_t>& out) {
    for (;;) {
      const std::int32_t arc = next_arc(node);
      if (arc < 0) return false;
      used[static_cast<size_t>(arc)] = 1;
      node = other_end(arc, node);
      if (node == stop) return true;
      out.push_back(node);
    }
  };

  std::vector<Chain> chains;
  std::vector<std::int32_t> fwd, bwd;
  for (std::int32_t a = 0; a < arcs; ++a) {
    if (used[static_cast<size_t>(a)]) continue;
    used[static_cast<size_t>(a)] = 1;
    const std::int32_t start = arc_node[2 * static_cast<size_t>(a)];
    fwd.assign(1, arc_node[2 * static_cast<size_t>(a) + 1]);
    bwd.clear();
    Chain chain;
    chain.closed = fwd[0] == start || walk(fwd[0], start, fwd);
    if (!chain.closed) walk(start, -1, bwd);
    chain.points.reserve(bwd.size() + fwd.size() + 1);
    for (auto it = bwd.rbegin(); it != bwd.rend(); ++it) chain.points.push_back(point[*it]);
    chain.points.push_back(point[start]);
    for (const auto n : fwd) chain.points.push_back(point[n]);
    chains.push_back(std::move(chain));
  }
  return chains;
}

}  // namespace planar_sections::detail
