// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit that includes CGAL's Ridges_3 and jet fitting.
#include "planar_sections/features/ridges.hpp"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Ridges.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>
#include <thread>
#include <string>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {
using K = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
using Vertex = SurfaceMesh::Vertex_index;
namespace PMP = CGAL::Polygon_mesh_processing;
using FTMap = SurfaceMesh::Property_map<Vertex, double>;
using VectorMap = SurfaceMesh::Property_map<Vertex, K::Vector_3>;
using Monge = CGAL::Monge_via_jet_fitting<K>;

Eigen::Vector3d eigen(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

// Greedy split of a polyline into segments whose points stay within `tol` of their chord.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> split(
    const std::vector<Eigen::Vector3d>& pts, double tol) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  std::size_t start = 0;
  while (start + 1 < pts.size()) {
    std::size_t end = start + 1;
    while (end + 1 < pts.size()) {
      const Eigen::Vector3d a = pts[start], b = pts[end + 1];
      const Eigen::Vector3d ab = b - a;
      const double len2 = ab.squaredNorm();
      bool ok = len2 > 0.0;
      for (std::size_t i = start + 1; ok && i <= end; ++i) {
        const double t = std::clamp((pts[i] - a).dot(ab) / len2, 0.0, 1.0);
        ok = (pts[i] - (a + t * ab)).norm() <= tol;
      }
      if (!ok) break;
      ++end;
    }
    out.emplace_back(pts[start], pts[end]);
    start = end;
  }
  return out;
}

}  // namespace

RidgeSet detect_ridges(const Mesh& mesh, const RidgeOptions& options, double weight,
                       const Progress* progress) {
  validate_mesh(mesh);
  if (!(options.min_mean_curvature >= 0.0) || !(options.min_length >= 0.0) ||
      !(options.split_tolerance > 0.0) || options.min_neighbours < 10) {
    throw Error(ErrorCode::InvalidArgument,
                "ridges: thresholds must be non-negative, the split tolerance positive and at "
                "least 10 neighbours used for the jet fit");
  }
  std::vector<K::Point_3> points;
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
    points.emplace_back(mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2));
  }
  std::vector<std::vector<std::size_t>> polygons;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const auto a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
    if (a != b && b != c && a != c) polygons.push_back({std::size_t(a), std::size_t(b), std::size_t(c)});
  }
  PMP::orient_polygon_soup(points, polygons);
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    throw Error(ErrorCode::InvalidArgument,
                "ridges need a polygon mesh: the triangles do not form one");
  }
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  auto normals = sm.add_property_map<Vertex, K::Vector_3>("v:n", K::Vector_3(0, 0, 0)).first;
  PMP::compute_vertex_normals(sm, normals);
  FTMap k1 = sm.add_property_map<Vertex, double>("v:k1", 0.0).first;
  FTMap k2 = sm.add_property_map<Vertex, double>("v:k2", 0.0).first;
  FTMap b0 = sm.add_property_map<Vertex, double>("v:b0", 0.0).first;
  FTMap b3 = sm.add_property_map<Vertex, double>("v:b3", 0.0).first;
  FTMap p1 = sm.add_property_map<Vertex, double>("v:p1", 0.0).first;
  FTMap p2 = sm.add_property_map<Vertex, double>("v:p2", 0.0).first;
  VectorMap d1 = sm.add_property_map<Vertex, K::Vector_3>("v:d1", K::Vector_3(1, 0, 0)).first;
  VectorMap d2 = sm.add_property_map<Vertex, K::Vector_3>("v:d2", K::Vector_3(0, 1, 0)).first;

  // Per-vertex jet fit (degree 3, Monge degree 3) over rings until min_neighbours points, on
  // all cores (one fitter per thread; each vertex writes only its own property values).
  const std::size_t num_vertices = sm.number_of_vertices();
  const auto fit = [&](Monge& fitter, std::vector<K::Point_3>& neighbourhood, Vertex v) {
    if (sm.is_isolated(v)) return;
    std::set<Vertex> seen = {v};
    std::vector<Vertex> ring = {v};
    while (seen.size() < static_cast<std::size_t>(options.min_neighbours) && !ring.empty() &&
           seen.size() < num_vertices) {
      std::vector<Vertex> next;
      for (Vertex u : ring) {
        for (Vertex w : CGAL::vertices_around_target(sm.halfedge(u), sm)) {
          if (seen.insert(w).second) next.push_back(w);
        }
      }
      ring.swap(next);
    }
    if (seen.size() < 10) return;
    neighbourhood.clear();
    neighbourhood.push_back(sm.point(v));
    for (Vertex u : seen) if (u != v) neighbourhood.push_back(sm.point(u));
    Monge::Monge_form form = fitter(neighbourhood.begin(), neighbourhood.end(), 3, 3);
    form.comply_wrt_given_normal(normals[v]);
    k1[v] = form.principal_curvatures(0);
    k2[v] = form.principal_curvatures(1);
    b0[v] = form.third_order_coefficients(0);
    b3[v] = form.third_order_coefficients(3);
    d1[v] = form.maximal_principal_direction();
    d2[v] = form.minimal_principal_direction();
  };
  {
    const std::size_t chunk = 512;
    std::atomic<std::size_t> next{0};
    const unsigned workers = std::max(
        1u, std::min<unsigned>(std::thread::hardware_concurrency(),
                               static_cast<unsigned>((num_vertices + chunk - 1) / chunk)));
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w) {
      pool.emplace_back([&] {  // workers must not throw: they stop when cancelled
        Monge fitter;
        std::vector<K::Point_3> neighbourhood;
        for (std::size_t start = next.fetch_add(chunk); start < num_vertices;
             start = next.fetch_add(chunk)) {
          if (progress && progress->cancelled()) break;
          const std::size_t end = std::min(num_vertices, start + chunk);
          for (std::size_t i = start; i < end; ++i) {
            fit(fitter, neighbourhood, Vertex(static_cast<SurfaceMesh::size_type>(i)));
          }
        }
      });
    }
    for (std::thread& t : pool) t.join();
    progress_check(progress);
  }

  CGAL::Ridge_approximation<SurfaceMesh, FTMap, VectorMap> ridges(sm, k1, k2, b0, b3, d1, d2, p1, p2);
  std::vector<CGAL::Ridge_line<SurfaceMesh>*> lines;
  ridges.compute_crest_ridges(std::back_inserter(lines), CGAL::Ridge_order_3);

  RidgeSet out;
  for (CGAL::Ridge_line<SurfaceMesh>* line : lines) {
    RidgeCurve curve;
    // The fit complies with outward vertex normals, so convex creases have negative curvature:
    // MIN crest lines are the ridges, MAX crest lines the valleys.
    curve.valley = line->line_type() == CGAL::MAX_CREST_RIDGE;
    curve.strength = line->strength();
    for (const auto& [h, t] : *line->line()) {
      const Eigen::Vector3d s = eigen(sm.point(sm.source(h))), e = eigen(sm.point(sm.target(h)));
      curve.points.push_back(t * s + (1.0 - t) * e);
    }
    for (std::size_t i = 1; i < curve.points.size(); ++i) {
      curve.length += (curve.points[i] - curve.points[i - 1]).norm();
    }
    delete line;
    if (curve.length < options.min_length || curve.length <= 0.0) continue;
    if (curve.strength / curve.length < options.min_mean_curvature) continue;
    const int index = static_cast<int>(out.curves.size());
    for (const auto& [a, b] : split(curve.points, options.split_tolerance)) {
      const double length = (b - a).norm();
      if (length < options.min_length) continue;
      Feature f = spindle_feature(FeatureType::Ridge, a, b, weight * length,
                                  std::string(curve.valley ? "valley " : "ridge ") +
                                      std::to_string(index));
      f.source = index;
      out.features.push_back(std::move(f));
    }
    out.curves.push_back(std::move(curve));
  }
  return out;
}

}  // namespace planar_sections
