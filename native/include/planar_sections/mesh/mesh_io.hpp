// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh file readers: OBJ, PLY (ASCII and binary), STL (ASCII and binary) and OFF, so that the
// command line and tests load the CGAL data meshes. Polygons are fan-triangulated; STL's
// per-triangle vertices are welded. Reading is done by CGAL's polygon-soup readers.
#pragma once

#include <string>

#include "planar_sections/mesh/mesh.hpp"

namespace planar_sections {

/// Reads and validates a mesh. Throws Error(FileNotFound | UnsupportedFormat | ParseError) and the
/// codes of validate_mesh().
Mesh read_mesh(const std::string& path);

}  // namespace planar_sections
