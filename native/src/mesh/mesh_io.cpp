// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh files through CGAL's polygon-soup readers (OFF, OBJ, PLY and STL, ASCII or binary).
#include "planar_sections/mesh/mesh_io.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>
#include <vector>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of("/\\");
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}
}  // namespace

Mesh read_mesh(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != "obj" && ext != "off" && ext != "ply" && ext != "stl") {
    throw Error(ErrorCode::UnsupportedFormat,
                "cannot read '" + path + "': unknown extension '" + ext +
                    "' (supported: .obj, .ply, .stl, .off)");
  }
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Error(ErrorCode::FileNotFound, "cannot open '" + path + "'");
  }
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    if (ext == "obj") ok = CGAL::IO::read_OBJ(path, points, polygons);
    if (ext == "off") ok = CGAL::IO::read_OFF(path, points, polygons);
    if (ext == "ply") ok = CGAL::IO::read_PLY(path, points, polygons);
    if (ext == "stl") ok = CGAL::IO::read_STL(path, points, polygons);
  } catch (const std::exception& e) {
    throw Error(ErrorCode::ParseError, "cannot read '" + path + "': " + e.what());
  }
  if (!ok && ext == "obj" && points.empty()) {
    // Any text is a valid OBJ file; one without vertices is an empty mesh.
    throw Error(ErrorCode::EmptyMesh, "'" + path + "' contains no vertices");
  }
  if (!ok) {
    throw Error(ErrorCode::ParseError,
                "cannot read '" + path + "': not a valid ." + ext + " mesh file");
  }
  // STL stores every triangle's corners separately; welding exact duplicates restores adjacency.
  CGAL::Polygon_mesh_processing::merge_duplicate_points_in_polygon_soup(points, polygons);

  Mesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) {
    mesh.vertices.row(static_cast<Eigen::Index>(i)) << points[i].x(), points[i].y(), points[i].z();
  }
  size_t count = 0;
  for (const auto& poly : polygons) count += poly.size() >= 3 ? poly.size() - 2 : 0;
  mesh.triangles.resize(static_cast<Eigen::Index>(count), 3);
  Eigen::Index t = 0;
  for (const auto& poly : polygons) {
    for (size_t k = 1; k + 1 < poly.size(); ++k) {  // fan triangulation of n-gons
      for (size_t j : {size_t{0}, k, k + 1}) {
        if (poly[j] >= points.size()) {
          throw Error(ErrorCode::ParseError, "cannot read '" + path + "': a face refers to vertex " +
                                                 std::to_string(poly[j]) + " of " +
                                                 std::to_string(points.size()));
        }
      }
      mesh.triangles.row(t++) << static_cast<std::int32_t>(poly[0]),
          static_cast<std::int32_t>(poly[k]), static_cast<std::int32_t>(poly[k + 1]);
    }
  }
  try {
    validate_mesh(mesh);
  } catch (const Error& e) {
    throw Error(e.code(), "'" + path + "': " + e.what());
  }
  return mesh;
}

}  // namespace planar_sections
