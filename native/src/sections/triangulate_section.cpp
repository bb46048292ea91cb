// SPDX-License-Identifier: GPL-3.0-or-later
// Thesis Section 3.1.4: the contours form a planar straight-line graph; CGAL's constrained
// Delaunay triangulation replaces the Triangle library the thesis used. Faces are marked by their
// nesting level from the infinite face (CGAL's "polygon triangulation" domain marking): odd levels
// are inside, so any depth of holes and islands is handled, and crossing contours do not crash.
#include "planar_sections/sections/triangulate_section.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>
#include <utility>
#include <vector>

namespace planar_sections {

namespace {

struct FaceInfo {
  int nesting_level = -1;
  bool in_domain() const { return nesting_level % 2 == 1; }
};

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using FaceHandle = Cdt::Face_handle;

void flood(Cdt& cdt, FaceHandle start, int level, std::deque<Cdt::Edge>& border) {
  if (start->info().nesting_level != -1) return;
  std::deque<FaceHandle> queue{start};
  while (!queue.empty()) {
    FaceHandle f = queue.front();
    queue.pop_front();
    if (f->info().nesting_level != -1) continue;
    f->info().nesting_level = level;
    for (int i = 0; i < 3; ++i) {
      FaceHandle n = f->neighbor(i);
      if (n->info().nesting_level != -1) continue;
      if (cdt.is_constrained(Cdt::Edge(f, i))) {
        border.emplace_back(f, i);
      } else {
        queue.push_back(n);
      }
    }
  }
}

void mark_domains(Cdt& cdt) {
  std::deque<Cdt::Edge> border;
  flood(cdt, cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    FaceHandle n = e.first->neighbor(e.second);
    if (n->info().nesting_level == -1) flood(cdt, n, e.first->info().nesting_level + 1, border);
  }
}

}  // namespace

Fill triangulate_section(const std::vector<Contour>& contours) {
  // All points first, in one spatially sorted batch (much faster than one by one), then the
  // contour edges as constraints between their vertices.
  std::vector<std::pair<K::Point_2, int>> pts;
  for (const auto& c : contours) {
    if (c.points.rows() < 3) continue;
    for (Eigen::Index i = 0; i < c.points.rows(); ++i) {
      pts.emplace_back(K::Point_2(c.points(i, 0), c.points(i, 1)), static_cast<int>(pts.size()));
    }
  }
  Cdt cdt;
  cdt.insert(pts.begin(), pts.end());
  std::vector<Cdt::Vertex_handle> handle(pts.size());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    handle[static_cast<size_t>(v->info())] = v;
  }
  for (size_t i = 0; i < pts.size(); ++i) {  // duplicates of a point share its vertex
    if (handle[i] == Cdt::Vertex_handle()) handle[i] = cdt.insert(pts[i].first);
  }
  size_t first = 0;
  for (const auto& c : contours) {
    if (c.points.rows() < 3) continue;
    const auto n = static_cast<size_t>(c.points.rows());
    for (size_t i = 0; i < n; ++i) {
      const auto a = handle[first + i], b = handle[first + (i + 1) % n];
      if (a != b) cdt.insert_constraint(a, b);
    }
    first += n;
  }
  Fill fill;
  if (cdt.dimension() < 2) return fill;
  mark_domains(cdt);

  int n = 0;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) v->info() = -1;
  int faces = 0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->info().in_domain()) continue;
    ++faces;
    for (int k = 0; k < 3; ++k) {
      if (f->vertex(k)->info() < 0) f->vertex(k)->info() = n++;
    }
  }
  fill.vertices.resize(n, 2);
  fill.triangles.resize(faces, 3);
  int t = 0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->info().in_domain()) continue;
    for (int k = 0; k < 3; ++k) {
      const auto v = f->vertex(k);
      fill.vertices.row(v->info()) << v->point().x(), v->point().y();
      fill.triangles(t, k) = v->info();  // CGAL faces are counter-clockwise
    }
    ++t;
  }
  return fill;
}

}  // namespace planar_sections
