// SPDX-License-Identifier: GPL-3.0-or-later
// Many planes at once (the foundation issue): planes sharing a normal are served by one pass that
// buckets every triangle into the planes its extent along that normal spans; other planes query a
// lazily built AABB tree; a single plane takes one pass. Each plane is then intersected, chained,
// closed and built in parallel.
#include "planar_sections/sections/slicer.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "contour_chaining.hpp"
#include "plane_mesh_intersection.hpp"
#include "planar_sections/errors.hpp"
#include "triangle_tree.hpp"

namespace planar_sections {

using detail::Chain;

struct Slicer::Impl {
  Mesh mesh;
  Bounds bounds;
  detail::EdgeTopology topo;
  mutable std::once_flag tree_once;
  mutable std::unique_ptr<detail::TriangleTree> tree;

  const detail::TriangleTree& triangle_tree() const {
    std::call_once(tree_once, [this] { tree = std::make_unique<detail::TriangleTree>(mesh); });
    return *tree;
  }

  // Triangles bucketed by their height range along one normal, so that a plane dragged along
  // its normal finds its candidates in one bucket instead of a pass over the mesh.
  struct HeightIndex {
    Eigen::Vector3d normal;
    double low = 0.0, inverse_step = 0.0;
    std::vector<std::int32_t> start;  // CSR: bucket b holds faces[start[b] .. start[b+1])
    std::vector<std::int32_t> faces;
    std::int32_t bucket(double h) const {
      const double b = std::floor((h - low) * inverse_step);
      const auto last = static_cast<double>(start.size() - 2);
      return static_cast<std::int32_t>(std::clamp(b, 0.0, last));
    }
  };
  mutable std::mutex index_mutex;
  mutable std::shared_ptr<const HeightIndex> height_index;
  mutable Eigen::Vector3d last_scan_normal = Eigen::Vector3d::Constant(NAN);

  std::shared_ptr<const HeightIndex> build_height_index(const Eigen::Vector3d& n) const {
    auto index = std::make_shared<HeightIndex>();
    index->normal = n;
    const auto nt = static_cast<size_t>(mesh.triangles.rows());
    std::vector<double> h(static_cast<size_t>(mesh.vertices.rows()));
    for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
      h[static_cast<size_t>(v)] = n.dot(mesh.vertices.row(v).transpose());
    }
    const auto [lo_it, hi_it] = std::minmax_element(h.begin(), h.end());
    const size_t buckets = std::max<size_t>(1, static_cast<size_t>(std::sqrt(static_cast<double>(nt))));
    index->low = *lo_it;
    index->inverse_step = *hi_it > *lo_it ? static_cast<double>(buckets) / (*hi_it - *lo_it) : 0.0;
    index->start.assign(buckets + 1, 0);
    std::vector<std::pair<std::int32_t, std::int32_t>> range(nt);
    for (size_t t = 0; t < nt; ++t) {
      double lo = h[static_cast<size_t>(mesh.triangles(t, 0))], hi = lo;
      for (int k = 1; k < 3; ++k) {
        lo = std::min(lo, h[static_cast<size_t>(mesh.triangles(t, k))]);
        hi = std::max(hi, h[static_cast<size_t>(mesh.triangles(t, k))]);
      }
      range[t] = {index->bucket(lo), index->bucket(hi)};
      for (std::int32_t b = range[t].first; b <= range[t].second; ++b) ++index->start[b + 1];
    }
    for (size_t b = 0; b < buckets; ++b) index->start[b + 1] += index->start[b];
    index->faces.resize(static_cast<size_t>(index->start.back()));
    std::vector<std::int32_t> fill(index->start.begin(), index->start.end() - 1);
    for (size_t t = 0; t < nt; ++t) {
      for (std::int32_t b = range[t].first; b <= range[t].second; ++b) {
        index->faces[static_cast<size_t>(fill[static_cast<size_t>(b)]++)] = static_cast<std::int32_t>(t);
      }
    }
    return index;
  }

  // All triangles crossing one plane. The first plane of a normal takes one pass; a second plane
  // of the same normal in a row (dragging along the normal) builds the height index, and later
  // ones only look in their bucket. Both ways apply triangle_crosses(), so results are identical.
  std::vector<std::int32_t> scan(const Plane& plane) const {
    const detail::PlaneFunction s(plane);
    std::shared_ptr<const HeightIndex> index;
    {
      std::lock_guard<std::mutex> lock(index_mutex);
      if (!height_index || height_index->normal != plane.normal) {
        if (last_scan_normal == plane.normal) height_index = build_height_index(plane.normal);
        last_scan_normal = plane.normal;
      }
      if (height_index && height_index->normal == plane.normal) index = height_index;
    }
    std::vector<std::int32_t> out;
    if (index) {
      const std::int32_t b = index->bucket(s.c);
      for (std::int32_t i = index->start[b]; i < index->start[b + 1]; ++i) {
        const std::int32_t t = index->faces[static_cast<size_t>(i)];
        if (detail::triangle_crosses(mesh, t, s)) out.push_back(t);
      }
      return out;
    }
    const auto nt = static_cast<std::int32_t>(mesh.triangles.rows());
    for (std::int32_t t = 0; t < nt; ++t) {
      if (detail::triangle_crosses(mesh, t, s)) out.push_back(t);
    }
    return out;
  }

  // Buckets of crossing triangles for planes that share one normal (indices into `planes`).
  void bucket_parallel(const std::vector<Plane>& planes, const std::vector<size_t>& group,
                       std::vector<std::vector<std::int32_t>>& candidates) const {
    const Eigen::Vector3d n = planes[group.front()].normal;
    std::vector<std::pair<double, size_t>> offsets;  // (c = n·origin, plane index)
    for (size_t i : group) offsets.emplace_back(n.dot(planes[i].origin), i);
    std::sort(offsets.begin(), offsets.end());
    std::vector<double> c(offsets.size());
    for (size_t k = 0; k < offsets.size(); ++k) c[k] = offsets[k].first;
    // Same arithmetic as PlaneFunction: s = n·v − c, crossing when min(s) < 0 <= max(s), i.e.
    // min(n·v) < c <= max(n·v) up to the rounding of the subtraction, re-checked exactly below.
    std::vector<double> h(static_cast<size_t>(mesh.vertices.rows()));
    for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
      h[static_cast<size_t>(v)] = n.dot(mesh.vertices.row(v).transpose());
    }
    const auto nt = static_cast<std::int32_t>(mesh.triangles.rows());
    for (std::int32_t t = 0; t < nt; ++t) {
      double lo = h[static_cast<size_t>(mesh.triangles(t, 0))], hi = lo;
      for (int k = 1; k < 3; ++k) {
        const double x = h[static_cast<size_t>(mesh.triangles(t, k))];
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      if (lo == hi) continue;
      // Planes with lo < c <= hi, widened by one plane each side to absorb rounding.
      auto first = std::upper_bound(c.begin(), c.end(), lo);
      auto last = std::upper_bound(c.begin(), c.end(), hi);
      if (first != c.begin()) --first;
      if (last != c.end()) ++last;
      for (auto it = first; it != last; ++it) {
        const size_t plane = offsets[static_cast<size_t>(it - c.begin())].second;
        if (detail::triangle_crosses(mesh, t, detail::PlaneFunction(planes[plane]))) {
          candidates[plane].push_back(t);
        }
      }
    }
  }

  Section build(const Plane& plane, const std::vector<std::int32_t>& faces,
                const SliceOptions& o) const {
    std::vector<Chain> chains = detail::chain_intersections(mesh, topo, plane, faces);
    detail::link_open_chains(chains, o.link_tolerance * bounds.diagonal());
    std::vector<Polygon2> rings;
    std::vector<bool> was_open;
    detail::rings_from_chains(std::move(chains), o.close_open_chains, rings, was_open);
    return build_section(plane, std::move(rings), was_open, o);
  }
};

Slicer::Slicer(Mesh mesh) : impl_(std::make_unique<Impl>()) {
  validate_mesh(mesh);
  impl_->mesh = std::move(mesh);
  impl_->bounds = mesh_bounds(impl_->mesh);
  impl_->topo = detail::build_edge_topology(impl_->mesh);
}
Slicer::~Slicer() = default;
Slicer::Slicer(Slicer&&) noexcept = default;
Slicer& Slicer::operator=(Slicer&&) noexcept = default;

const Mesh& Slicer::mesh() const { return impl_->mesh; }
const Bounds& Slicer::bounds() const { return impl_->bounds; }

namespace {

void check_options(const SliceOptions& o) {
  if (!std::isfinite(o.thickness) || o.thickness <= 0.0) {
    throw Error(ErrorCode::InvalidArgument, "the thickness must be a positive number");
  }
  if (!std::isfinite(o.link_tolerance) || o.link_tolerance < 0.0) {
    throw Error(ErrorCode::InvalidArgument, "the link tolerance must be zero or positive");
  }
}

void check_plane(const Plane& p) {
  if (!p.origin.allFinite() || !p.normal.allFinite() || !p.x_axis.allFinite() ||
      !p.y_axis.allFinite() || std::abs(p.normal.norm() - 1.0) > 1e-6) {
    throw Error(ErrorCode::InvalidPlane, "a plane has a non-finite origin or a non-unit normal");
  }
}

template <class Fn>
void parallel_for(size_t n, int threads, Fn fn) {
  unsigned workers = threads > 0 ? static_cast<unsigned>(threads) : std::thread::hardware_concurrency();
  workers = std::max(1u, std::min<unsigned>(workers, static_cast<unsigned>(n)));
  if (workers <= 1) {
    for (size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (size_t i; (i = next.fetch_add(1)) < n;) {
        try {
          fn(i);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
          next = n;
        }
      }
    });
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

std::vector<Section> Slicer::slice(const std::vector<Plane>& planes,
                                   const SliceOptions& options) const {
  check_options(options);
  for (const auto& p : planes) check_plane(p);
  std::vector<std::vector<std::int32_t>> candidates(planes.size());

  // Group planes by exactly equal normals.
  std::map<std::array<double, 3>, std::vector<size_t>> groups;
  for (size_t i = 0; i < planes.size(); ++i) {
    const auto& n = planes[i].normal;
    groups[{n.x(), n.y(), n.z()}].push_back(i);
  }
  std::vector<size_t> singles;
  for (const auto& [normal, group] : groups) {
    if (group.size() > 1) {
      impl_->bucket_parallel(planes, group, candidates);
    } else {
      singles.push_back(group.front());
    }
  }
  if (singles.size() == 1) {
    candidates[singles.front()] = impl_->scan(planes[singles.front()]);
  } else if (!singles.empty()) {
    const detail::TriangleTree& tree = impl_->triangle_tree();
    parallel_for(singles.size(), options.threads,
                 [&](size_t k) { candidates[singles[k]] = tree.candidates(planes[singles[k]]); });
  }

  std::vector<Section> sections(planes.size());
  parallel_for(planes.size(), options.threads, [&](size_t i) {
    sections[i] = impl_->build(planes[i], candidates[i], options);
  });
  return sections;
}

Section Slicer::slice(const Plane& plane, const SliceOptions& options) const {
  return std::move(slice(std::vector<Plane>{plane}, options).front());
}

std::vector<Section> slice_mesh(const Mesh& mesh, const std::vector<Plane>& planes,
                                const SliceOptions& options) {
  return Slicer(mesh).slice(planes, options);
}

}  // namespace planar_sections
