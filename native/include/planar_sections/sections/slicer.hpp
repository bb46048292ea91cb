// SPDX-License-Identifier: GPL-3.0-or-later
// Plane–mesh slicing into planar sections (thesis Sections 3.1.2–3.1.5), many planes at once.
//
// The Slicer keeps the mesh and its edge adjacency, so re-slicing one plane while the artist drags
// it costs one pass over the triangles. Parallel planes share one sort of the triangles by their
// extent along the common normal; other plane sets use an AABB tree of the triangles.
#pragma once

#include <memory>
#include <vector>

#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/planes/plane.hpp"
#include "planar_sections/sections/section.hpp"

namespace planar_sections {

struct SliceOptions : SectionOptions {
  /// Close chains left open by open meshes with cubic Hermite curves and flag them (3.2.4).
  /// When false, open chains are dropped.
  bool close_open_chains = true;
  /// Endpoint-distance fallback for chaining (3.1.2), relative to the mesh's bounding-box
  /// diagonal: open chain ends closer than this are joined.
  double link_tolerance = 1e-6;
  /// Worker threads for many planes; 0 = hardware concurrency.
  int threads = 0;
};

class Slicer {
 public:
  /// Validates the mesh (throws like validate_mesh()) and builds its edge adjacency.
  explicit Slicer(Mesh mesh);
  ~Slicer();
  Slicer(Slicer&&) noexcept;
  Slicer& operator=(Slicer&&) noexcept;

  const Mesh& mesh() const;
  const Bounds& bounds() const;

  /// One section per plane, in the order of `planes`.
  std::vector<Section> slice(const std::vector<Plane>& planes, const SliceOptions& options) const;
  Section slice(const Plane& plane, const SliceOptions& options) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience: one-shot slicing.
std::vector<Section> slice_mesh(const Mesh& mesh, const std::vector<Plane>& planes,
                                const SliceOptions& options);

}  // namespace planar_sections
