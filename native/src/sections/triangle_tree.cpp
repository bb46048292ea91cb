// SPDX-License-Identifier: GPL-3.0-or-later
#include "triangle_tree.hpp"

#include "plane_mesh_intersection.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <numeric>

namespace planar_sections::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// A primitive that is just a triangle index; the geometry is read from the shared mesh.
struct FacePrimitive {
  using Id = std::int32_t;
  using Point = K::Point_3;
  using Datum = K::Triangle_3;
  using Shared_data = const Mesh*;

  Id id_ = -1;
  FacePrimitive() = default;
  template <class Iterator>
  FacePrimitive(Iterator it, const Mesh*) : id_(*it) {}

  Id id() const { return id_; }
  static Point point(const Mesh* m, std::int32_t v) {
    return {m->vertices(v, 0), m->vertices(v, 1), m->vertices(v, 2)};
  }
  Datum datum(const Mesh* m) const {
    return {point(m, m->triangles(id_, 0)), point(m, m->triangles(id_, 1)),
            point(m, m->triangles(id_, 2))};
  }
  Point reference_point(const Mesh* m) const { return point(m, m->triangles(id_, 0)); }
  static Shared_data construct_shared_data(const Mesh* m) { return m; }
};

using Traits = CGAL::AABB_traits<K, FacePrimitive>;
using Tree = CGAL::AABB_tree<Traits>;

}  // namespace

struct TriangleTree::Impl {
  const Mesh* mesh = nullptr;
  double slack = 0.0;
  std::vector<std::int32_t> ids;
  Tree tree;
};

TriangleTree::TriangleTree(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->mesh = &mesh;
  impl_->slack = 1e-9 * mesh_bounds(mesh).diagonal();
  impl_->ids.resize(static_cast<size_t>(mesh.triangles.rows()));
  std::iota(impl_->ids.begin(), impl_->ids.end(), 0);
  impl_->tree.insert(impl_->ids.begin(), impl_->ids.end(), &mesh);
  impl_->tree.build();
}

TriangleTree::~TriangleTree() = default;

namespace {

// Traversal with the slicer's own plane function, so that the tree and the per-triangle test
// agree exactly: boxes are kept when they meet a slab of half-width `slack` around the plane,
// triangles when triangle_crosses() says so.
struct CrossingTraversal {
  const Mesh* mesh;
  PlaneFunction s;
  double slack;
  std::vector<std::int32_t>* out;

  bool go_further() const { return true; }
  void intersection(const PlaneFunction&, const FacePrimitive& p) {
    if (triangle_crosses(*mesh, p.id(), s)) out->push_back(p.id());
  }
  template <class Node>
  bool do_intersect(const PlaneFunction&, const Node& node) const {
    const CGAL::Bbox_3& b = node.bbox();
    const Eigen::Vector3d lo(b.xmin(), b.ymin(), b.zmin()), hi(b.xmax(), b.ymax(), b.zmax());
    const double center = s(0.5 * (lo + hi));
    const double radius = 0.5 * s.n.cwiseAbs().dot(hi - lo);
    return center - radius <= slack && center + radius >= -slack;
  }
};

}  // namespace

std::vector<std::int32_t> TriangleTree::candidates(const Plane& plane) const {
  std::vector<std::int32_t> out;
  CrossingTraversal traversal{impl_->mesh, PlaneFunction(plane), impl_->slack, &out};
  impl_->tree.traversal(traversal.s, traversal);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace planar_sections::detail
