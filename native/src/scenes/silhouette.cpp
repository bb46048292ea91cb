// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/scenes/silhouette.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

constexpr double kPi = 3.14159265358979323846;

void check_resolution(int resolution) {
  if (resolution < 1 || resolution > 16384) {
    throw Error(ErrorCode::InvalidArgument,
                "the resolution must be between 1 and 16384 pixels, got " + std::to_string(resolution));
  }
}

void check_margin(double margin) {
  if (!std::isfinite(margin) || margin < 0.0) {
    throw Error(ErrorCode::InvalidArgument, "the frame margin must be a number >= 0");
  }
}

// Vertices used by triangles (all of them when every vertex is used).
std::vector<Eigen::Index> used_vertices(const Mesh& mesh) {
  std::vector<char> used(static_cast<size_t>(mesh.vertices.rows()), 0);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) used[static_cast<size_t>(mesh.triangles(t, k))] = 1;
  }
  std::vector<Eigen::Index> out;
  out.reserve(used.size());
  for (size_t i = 0; i < used.size(); ++i) {
    if (used[i]) out.push_back(static_cast<Eigen::Index>(i));
  }
  return out;
}

// The square frame in the plane (point, x, y) around the projection of `points` (rows).
template <class Rows>
MaskFrame square_frame(const Vertices& points, const Rows& rows, const Eigen::Vector3d& point,
                       const Eigen::Vector3d& x, const Eigen::Vector3d& y, int resolution,
                       double margin) {
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
  for (const Eigen::Index i : rows) {
    const Eigen::Vector3d q = points.row(i).transpose() - point;
    const double u = q.dot(x), v = q.dot(y);
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  double side = std::max(u1 - u0, v1 - v0);
  if (!(side > 0.0)) {
    // A single point (or all points on one line along the view): any small square will do.
    side = std::max(1e-9, 1e-6 * std::max({std::abs(u0), std::abs(v0), 1.0}));
  }
  const double total = side * (1.0 + 2.0 * margin);
  MaskFrame f;
  f.x_axis = x;
  f.y_axis = y;
  f.pixel_size = total / resolution;
  f.width = f.height = resolution;
  f.origin = point + (0.5 * (u0 + u1) - 0.5 * total) * x + (0.5 * (v0 + v1) - 0.5 * total) * y;
  return f;
}

struct AllRows {
  Eigen::Index n;
  struct It {
    Eigen::Index i;
    Eigen::Index operator*() const { return i; }
    It& operator++() { ++i; return *this; }
    bool operator!=(const It& o) const { return i != o.i; }
  };
  It begin() const { return {0}; }
  It end() const { return {n}; }
};

}  // namespace

void validate_frame(const MaskFrame& f) {
  if (f.width < 1 || f.height < 1) {
    throw Error(ErrorCode::InvalidArgument, "a mask frame needs at least one pixel");
  }
  if (!std::isfinite(f.pixel_size) || f.pixel_size <= 0.0) {
    throw Error(ErrorCode::InvalidArgument, "a mask frame's pixel size must be positive");
  }
  if (!f.origin.allFinite() || !f.x_axis.allFinite() || !f.y_axis.allFinite() ||
      std::abs(f.x_axis.norm() - 1.0) > 1e-6 || std::abs(f.y_axis.norm() - 1.0) > 1e-6 ||
      std::abs(f.x_axis.dot(f.y_axis)) > 1e-6) {
    throw Error(ErrorCode::InvalidArgument,
                "a mask frame's axes must be finite, of unit length and perpendicular");
  }
}

MaskFrame fit_frame(const Mesh& mesh, const Plane& plane, int resolution, double margin) {
  validate_mesh(mesh);
  check_resolution(resolution);
  check_margin(margin);
  if (!plane.normal.allFinite() || !plane.origin.allFinite()) {
    throw Error(ErrorCode::InvalidPlane, "the plane is not finite");
  }
  return square_frame(mesh.vertices, used_vertices(mesh), plane.origin, plane.x_axis,
                      plane.y_axis, resolution, margin);
}

MaskFrame view_frame(const Vertices& points, const Eigen::Vector3d& toward_viewer, int resolution,
                     double margin, const Eigen::Vector3d& up) {
  check_resolution(resolution);
  check_margin(margin);
  if (points.rows() == 0) throw Error(ErrorCode::InvalidArgument, "no points to frame");
  if (!points.allFinite()) throw Error(ErrorCode::NonFinite, "a point to frame is not finite");
  const double length = toward_viewer.norm();
  if (!std::isfinite(length) || length < 1e-12) {
    throw Error(ErrorCode::InvalidArgument, "the view direction is zero or not finite");
  }
  if (!up.allFinite()) throw Error(ErrorCode::InvalidArgument, "the up direction is not finite");
  const Eigen::Vector3d d = toward_viewer / length;
  Eigen::Vector3d x = up.cross(d);
  if (x.norm() < 1e-9) {  // looking along up: world X is the screen's right
    x = Eigen::Vector3d::UnitX() - d.x() * d;
    if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitY() - d.y() * d;
  }
  x.normalize();
  const Eigen::Vector3d y = d.cross(x).normalized();
  const Eigen::Vector3d center = 0.5 * (points.colwise().minCoeff() + points.colwise().maxCoeff()).transpose();
  return square_frame(points, AllRows{points.rows()}, center, x, y, resolution, margin);
}

namespace {

/// Vertex positions in pixel index space (pixel (r, c) has its centre at (c, r)) and their
/// depth along the frame's normal: columns u, v, z.
Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> pixel_space(const Mesh& mesh,
                                                                       const MaskFrame& frame) {
  const Eigen::Vector3d n = frame.normal();
  const double inv = 1.0 / frame.pixel_size;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> uvz(mesh.vertices.rows(), 3);
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
    const Eigen::Vector3d q = mesh.vertices.row(i).transpose() - frame.origin;
    uvz(i, 0) = q.dot(frame.x_axis) * inv - 0.5;
    uvz(i, 1) = q.dot(frame.y_axis) * inv - 0.5;
    uvz(i, 2) = q.dot(n);
  }
  return uvz;
}

}  // namespace

Mask rasterize_silhouette(const Mesh& mesh, const MaskFrame& frame) {
  validate_mesh(mesh);
  validate_frame(frame);
  Mask mask = Mask::Zero(frame.height, frame.width);
  const auto uvz = pixel_space(mesh, frame);
  const int w = frame.width, h = frame.height;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    Eigen::Vector2d a = uvz.row(mesh.triangles(t, 0)).head<2>().transpose();
    Eigen::Vector2d b = uvz.row(mesh.triangles(t, 1)).head<2>().transpose();
    Eigen::Vector2d c = uvz.row(mesh.triangles(t, 2)).head<2>().transpose();
    double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (!(std::abs(area) > 1e-14)) continue;  // edge-on or degenerate
    if (area < 0.0) {
      std::swap(b, c);
      area = -area;
    }
    const double min_x = std::min({a.x(), b.x(), c.x()}), max_x = std::max({a.x(), b.x(), c.x()});
    const double min_y = std::min({a.y(), b.y(), c.y()}), max_y = std::max({a.y(), b.y(), c.y()});
    const int c0 = std::max(0, static_cast<int>(std::ceil(min_x)));
    const int c1 = std::min(w - 1, static_cast<int>(std::floor(max_x)));
    const int r0 = std::max(0, static_cast<int>(std::ceil(min_y)));
    const int r1 = std::min(h - 1, static_cast<int>(std::floor(max_y)));
    if (c0 > c1 || r0 > r1) continue;
    // Edge functions e(p) = cross(q - p0, p1 - p0) ≥ 0 inside a counter-clockwise triangle.
    auto edge = [](const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, double x, double y) {
      return (p1.x() - p0.x()) * (y - p0.y()) - (p1.y() - p0.y()) * (x - p0.x());
    };
    for (int r = r0; r <= r1; ++r) {
      for (int col = c0; col <= c1; ++col) {
        if (mask(r, col)) continue;
        if (edge(a, b, col, r) >= 0.0 && edge(b, c, col, r) >= 0.0 && edge(c, a, col, r) >= 0.0) {
          mask(r, col) = 1;
        }
      }
    }
  }
  return mask;
}

Mask rasterize_slab_silhouette(const Mesh& mesh, const MaskFrame& frame, double depth) {
  if (std::isnan(depth) || depth < 0.0) {
    throw Error(ErrorCode::InvalidArgument, "the slab depth must be >= 0");
  }
  if (std::isinf(depth)) return rasterize_silhouette(mesh, frame);
  validate_mesh(mesh);
  validate_frame(frame);
  const int w = frame.width, h = frame.height;
  const auto uvz = pixel_space(mesh, frame);
  // Surface crossings (depths along the normal) of every pixel centre's line.
  std::vector<std::vector<float>> crossings(static_cast<size_t>(w) * static_cast<size_t>(h));
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    Eigen::Vector3d a = uvz.row(mesh.triangles(t, 0)).transpose();
    Eigen::Vector3d b = uvz.row(mesh.triangles(t, 1)).transpose();
    Eigen::Vector3d c = uvz.row(mesh.triangles(t, 2)).transpose();
    double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (!(std::abs(area) > 1e-14)) continue;
    if (area < 0.0) {
      std::swap(b, c);
      area = -area;
    }
    const int c0 = std::max(0, static_cast<int>(std::ceil(std::min({a.x(), b.x(), c.x()}))));
    const int c1 = std::min(w - 1, static_cast<int>(std::floor(std::max({a.x(), b.x(), c.x()}))));
    const int r0 = std::max(0, static_cast<int>(std::ceil(std::min({a.y(), b.y(), c.y()}))));
    const int r1 = std::min(h - 1, static_cast<int>(std::floor(std::max({a.y(), b.y(), c.y()}))));
    auto edge = [](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double x, double y) {
      return (p1.x() - p0.x()) * (y - p0.y()) - (p1.y() - p0.y()) * (x - p0.x());
    };
    for (int r = r0; r <= r1; ++r) {
      for (int col = c0; col <= c1; ++col) {
        // Half-open edge test so that a line through a shared edge crosses the surface once.
        const double ea = edge(b, c, col, r), eb = edge(c, a, col, r), ec = edge(a, b, col, r);
        if (ea < 0.0 || eb < 0.0 || ec < 0.0) continue;
        if ((ea == 0.0 || eb == 0.0 || ec == 0.0) && !(ea > 0.0 && eb > 0.0 && ec > 0.0)) {
          // On an edge or vertex: count it for the triangle whose edge is "top-left" only.
          auto owns = [&](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double e) {
            if (e != 0.0) return true;
            const double dx = p1.x() - p0.x(), dy = p1.y() - p0.y();
            return dy < 0.0 || (dy == 0.0 && dx > 0.0);
          };
          if (!(owns(b, c, ea) && owns(c, a, eb) && owns(a, b, ec))) continue;
        }
        const double z = (ea * a.z() + eb * b.z() + ec * c.z()) / area;
        crossings[static_cast<size_t>(r) * static_cast<size_t>(w) + static_cast<size_t>(col)]
            .push_back(static_cast<float>(z));
      }
    }
  }
  Mask mask = Mask::Zero(h, w);
  for (int r = 0; r < h; ++r) {
    for (int col = 0; col < w; ++col) {
      auto& z = crossings[static_cast<size_t>(r) * static_cast<size_t>(w) + static_cast<size_t>(col)];
      if (z.empty()) continue;
      std::sort(z.begin(), z.end());
      bool hit = false;
      for (const float d : z) hit = hit || std::abs(d) <= depth;
      for (size_t k = 0; !hit && k + 1 < z.size(); k += 2) {
        hit = z[k] <= depth && z[k + 1] >= -depth;  // inside interval meets the slab
      }
      if (hit) mask(r, col) = 1;
    }
  }
  return mask;
}

Mask layered_silhouette(const std::vector<SilhouetteLayer>& layers, const MaskFrame& view) {
  validate_frame(view);
  for (const SilhouetteLayer& layer : layers) {
    validate_frame(layer.frame);
    if (layer.mask.rows() != layer.frame.height || layer.mask.cols() != layer.frame.width) {
      throw Error(ErrorCode::InvalidArgument,
                  "a layer's mask is " + std::to_string(layer.mask.rows()) + " x " +
                      std::to_string(layer.mask.cols()) + " but its frame is " +
                      std::to_string(layer.frame.height) + " x " + std::to_string(layer.frame.width));
    }
  }
  Mask out = Mask::Zero(view.height, view.width);
  const Eigen::Vector3d w = view.normal();
  for (const SilhouetteLayer& layer : layers) {
    const MaskFrame& f = layer.frame;
    const Eigen::Vector3d n = f.normal();
    const double denom = n.dot(w);
    if (std::abs(denom) < 1e-9) continue;  // seen edge-on
    // A view pixel centre p moves along the layer plane to q = p + t w, t = n·(o − p)/(n·w);
    // its layer coordinates are affine in (row, col): start + col·step_c + row·step_r.
    auto layer_coords = [&](const Eigen::Vector3d& p) {
      const double t = n.dot(f.origin - p) / denom;
      const Eigen::Vector3d q = p + t * w - f.origin;
      return Eigen::Vector2d(q.dot(f.x_axis) / f.pixel_size, q.dot(f.y_axis) / f.pixel_size);
    };
    const Eigen::Vector2d start = layer_coords(view.pixel_center(0, 0));
    const Eigen::Vector2d step_c = layer_coords(view.pixel_center(0, 1)) - start;
    const Eigen::Vector2d step_r = layer_coords(view.pixel_center(1, 0)) - start;
    for (int r = 0; r < view.height; ++r) {
      for (int c = 0; c < view.width; ++c) {
        if (out(r, c)) continue;
        const Eigen::Vector2d s = start + c * step_c + r * step_r;
        const double lc = std::floor(s.x()), lr = std::floor(s.y());
        if (lc < 0.0 || lr < 0.0 || lc >= f.width || lr >= f.height) continue;
        if (layer.mask(static_cast<Eigen::Index>(lr), static_cast<Eigen::Index>(lc))) out(r, c) = 1;
      }
    }
  }
  return out;
}

long mask_area(const Mask& mask) { return static_cast<long>((mask != 0).count()); }

double mask_iou(const Mask& a, const Mask& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    throw Error(ErrorCode::InvalidArgument, "masks of different sizes cannot be compared");
  }
  const long both = static_cast<long>(((a != 0) && (b != 0)).count());
  const long either = static_cast<long>(((a != 0) || (b != 0)).count());
  return either == 0 ? 1.0 : static_cast<double>(both) / static_cast<double>(either);
}

std::vector<Eigen::Vector3d> orbit_directions(int count, double elevation_deg, const Eigen::Vector3d& up) {
  if (count < 1) throw Error(ErrorCode::InvalidArgument, "at least one view direction is needed");
  if (!std::isfinite(elevation_deg) || std::abs(elevation_deg) > 90.0) {
    throw Error(ErrorCode::InvalidArgument, "the elevation must be between -90 and 90 degrees");
  }
  if (!up.allFinite() || up.norm() < 1e-12) {
    throw Error(ErrorCode::InvalidArgument, "the up direction is zero or not finite");
  }
  const Eigen::Vector3d z = up.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitY() - z.y() * z;
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  const double e = elevation_deg * kPi / 180.0;
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * kPi * k / count;
    out.push_back((std::cos(e) * (std::cos(a) * x + std::sin(a) * y) + std::sin(e) * z).normalized());
  }
  return out;
}

SilhouetteMatch match_silhouettes(const Mesh& mesh, const std::vector<Plane>& planes,
                                  const SilhouetteMatchOptions& options) {
  validate_mesh(mesh);
  check_resolution(options.layer_resolution);
  check_resolution(options.view_resolution);
  check_margin(options.margin);
  SilhouetteMatch match;
  match.views = options.views.empty() ? orbit_directions() : options.views;
  const std::vector<Eigen::Index> used = used_vertices(mesh);
  std::vector<Eigen::Vector3d> corners;
  for (const Plane& plane : planes) {
    SilhouetteLayer layer;
    layer.frame = fit_frame(mesh, plane, options.layer_resolution, options.margin);
    layer.mask = rasterize_slab_silhouette(mesh, layer.frame, options.depth);
    // The layer's set pixels' bounding rectangle joins the points every view frame covers.
    int r0 = layer.frame.height, r1 = -1, c0 = layer.frame.width, c1 = -1;
    for (int r = 0; r < layer.frame.height; ++r) {
      for (int c = 0; c < layer.frame.width; ++c) {
        if (!layer.mask(r, c)) continue;
        r0 = std::min(r0, r);
        r1 = std::max(r1, r);
        c0 = std::min(c0, c);
        c1 = std::max(c1, c);
      }
    }
    if (r1 >= 0) {
      const MaskFrame& f = layer.frame;
      for (const int r : {r0, r1 + 1}) {
        for (const int c : {c0, c1 + 1}) {
          corners.push_back(f.origin + f.pixel_size * (c * f.x_axis + r * f.y_axis));
        }
      }
    }
    match.layers.push_back(std::move(layer));
  }
  Vertices points(static_cast<Eigen::Index>(used.size() + corners.size()), 3);
  Eigen::Index row = 0;
  for (const Eigen::Index i : used) points.row(row++) = mesh.vertices.row(i);
  for (const Eigen::Vector3d& c : corners) points.row(row++) = c.transpose();
  double sum = 0.0;
  match.min_iou = 1.0;
  for (const Eigen::Vector3d& d : match.views) {
    const MaskFrame frame = view_frame(points, d, options.view_resolution, options.margin);
    const Mask model = rasterize_silhouette(mesh, frame);
    const double iou = planes.empty() ? 0.0 : mask_iou(layered_silhouette(match.layers, frame), model);
    match.view_frames.push_back(frame);
    match.iou.push_back(iou);
    sum += iou;
    match.min_iou = std::min(match.min_iou, iou);
  }
  match.mean_iou = match.views.empty() ? 0.0 : sum / static_cast<double>(match.views.size());
  if (match.views.empty()) match.min_iou = 0.0;
  return match;
}

}  // namespace planar_sections
