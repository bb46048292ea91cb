// SPDX-License-Identifier: GPL-3.0-or-later
// Procedural test meshes with known cross-sections.
#pragma once

#include "planar_sections/mesh/mesh.hpp"

namespace planar_sections::test {

/// UV sphere of radius r centred at c; `rings` even puts a vertex ring exactly on z = c.z.
/// Outward-oriented; `inward` flips it (a cavity).
Mesh uv_sphere(double r, int segments, int rings, Eigen::Vector3d c = Eigen::Vector3d::Zero(),
               bool inward = false);
/// Icosphere with `level` subdivisions (20·4^level triangles), vertices on the sphere.
Mesh icosphere(double r, int level);
/// Torus around Z: major radius R, minor radius r.
Mesh torus(double R, double r, int major_segments, int minor_segments);
/// Axis-aligned cube [-h, h]^3, 12 triangles.
Mesh cube(double h);
/// Meshes concatenated.
Mesh join(const Mesh& a, const Mesh& b);
/// Upper half of a UV sphere (z >= 0), open along the equator.
Mesh hemisphere(double r, int segments, int rings);

/// Every undirected edge has exactly two faces, used once in each direction.
bool is_closed_manifold(const Vertices& v, const Triangles& t);
/// Signed volume by the divergence theorem (> 0 for outward orientation).
double signed_volume(const Vertices& v, const Triangles& t);

}  // namespace planar_sections::test
