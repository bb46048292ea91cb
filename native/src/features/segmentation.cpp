// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit that includes CGAL's mesh segmentation (it compiles slowly).
#include "planar_sections/features/segmentation.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <unordered_map>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
}  // namespace

Segmentation segment_mesh(const Mesh& mesh, const SegmentationOptions& options) {
  validate_mesh(mesh);
  if (options.clusters < 1 || options.rays < 1 || !(options.smoothing_lambda >= 0.0) ||
      !(options.smoothing_lambda <= 1.0)) {
    throw Error(ErrorCode::InvalidArgument,
                "segmentation: clusters and rays must be at least 1 and the smoothing in [0, 1]");
  }
  std::vector<K::Point_3> points;
  points.reserve(mesh.vertices.rows());
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
    points.emplace_back(mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2));
  }
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<int> original;  // soup polygon -> input triangle
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const auto a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
    if (a == b || b == c || a == c) continue;
    polygons.push_back({std::size_t(a), std::size_t(b), std::size_t(c)});
    original.push_back(static_cast<int>(t));
  }
  PMP::orient_polygon_soup(points, polygons);
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    throw Error(ErrorCode::InvalidArgument,
                "the model cannot be segmented: its triangles do not form a polygon mesh");
  }
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  if (sm.number_of_faces() != polygons.size()) {
    throw Error(ErrorCode::InvalidArgument,
                "the model cannot be segmented: " + std::to_string(polygons.size()) +
                    " triangles became " + std::to_string(sm.number_of_faces()) + " faces");
  }
  auto sdf = sm.add_property_map<SurfaceMesh::Face_index, double>("f:sdf", 0.0).first;
  auto seg = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:seg", 0).first;
  CGAL::sdf_values(sm, sdf, 2.0 / 3.0 * CGAL_PI, static_cast<std::size_t>(options.rays), true);
  const std::size_t n = CGAL::segmentation_from_sdf_values(
      sm, sdf, seg, static_cast<std::size_t>(options.clusters), options.smoothing_lambda);

  Segmentation out;
  out.num_segments = static_cast<int>(n);
  out.face_segment.assign(static_cast<std::size_t>(mesh.triangles.rows()), -1);
  out.segment_area.assign(n, 0.0);
  std::size_t i = 0;
  for (SurfaceMesh::Face_index f : sm.faces()) {
    const int t = original[i++];
    const int s = static_cast<int>(seg[f]);
    out.face_segment[t] = s;
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    out.segment_area[s] += 0.5 * (b - a).cross(c - a).norm();
  }
  return out;
}

std::vector<Feature> segment_features(const Mesh& mesh, const Segmentation& segmentation,
                                      const PcaOptions& pca, double min_area_fraction,
                                      double weight) {
  double total = 0.0;
  for (double a : segmentation.segment_area) total += a;
  std::vector<Feature> out;
  for (int s = 0; s < segmentation.num_segments; ++s) {
    if (!(segmentation.segment_area[s] > min_area_fraction * total)) continue;
    // The segment as a compact mesh (only its own vertices, so extents are the segment's).
    std::unordered_map<int, int> index;
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Eigen::Vector3i> triangles;
    for (std::size_t t = 0; t < segmentation.face_segment.size(); ++t) {
      if (segmentation.face_segment[t] != s) continue;
      Eigen::Vector3i tri;
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.triangles(static_cast<Eigen::Index>(t), k);
        auto [it, inserted] = index.emplace(v, static_cast<int>(vertices.size()));
        if (inserted) vertices.push_back(mesh.vertices.row(v).transpose());
        tri[k] = it->second;
      }
      triangles.push_back(tri);
    }
    Mesh part;
    part.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    for (std::size_t v = 0; v < vertices.size(); ++v) part.vertices.row(v) = vertices[v].transpose();
    part.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (std::size_t t = 0; t < triangles.size(); ++t) part.triangles.row(t) = triangles[t].transpose();
    const PrincipalAxes axes = principal_axes(part, pca);
    for (Feature& f : pca_features(part, axes, pca, weight)) {
      f.type = FeatureType::SegmentPca;
      f.label = "segment " + std::to_string(s) + " " + f.label;
      f.source = s;
      out.push_back(std::move(f));
    }
  }
  return out;
}

}  // namespace planar_sections
