// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/planes/regular_planes.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

constexpr int kMaxPlanes = 10000;

void parallel_planes(int axis, const RegularPlanesOptions& o, const Bounds& b,
                     std::vector<Plane>& out) {
  const double lo = b.min[axis];
  const double extent = b.max[axis] - lo;
  if (!(extent > 0.0)) {
    throw Error(ErrorCode::InvalidArgument,
                "the model has no extent along axis " + std::string(1, "XYZ"[axis]));
  }
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  normal[axis] = 1.0;
  Eigen::Vector3d origin = o.center.value_or(b.center());
  int n = o.count;
  double step = extent / std::max(n, 1);
  double first = lo + 0.5 * step;
  if (o.count <= 0) {
    const double count = std::floor(extent / o.spacing);
    if (count > kMaxPlanes) {
      throw Error(ErrorCode::InvalidArgument, "the spacing gives more than " +
                                                  std::to_string(kMaxPlanes) + " planes");
    }
    n = std::max(1, static_cast<int>(count));
    step = o.spacing;
    first = origin[axis] - 0.5 * (n - 1) * step;
  }
  for (int i = 0; i < n; ++i) {
    origin[axis] = first + i * step;
    out.push_back(Plane::from_normal(origin, normal));
  }
}

}  // namespace

std::vector<Plane> regular_planes(const RegularPlanesOptions& o, const Bounds& b) {
  if (o.axis < 0 || o.axis > 2) {
    throw Error(ErrorCode::InvalidArgument, "axis must be 0 (X), 1 (Y) or 2 (Z)");
  }
  const bool by_count = o.count > 0;
  const bool by_spacing = std::isfinite(o.spacing) && o.spacing > 0.0;
  if (by_count == by_spacing) {
    throw Error(ErrorCode::InvalidArgument,
                "give exactly one of a positive count or a positive spacing");
  }
  if (o.count > kMaxPlanes) {
    throw Error(ErrorCode::InvalidArgument,
                "at most " + std::to_string(kMaxPlanes) + " planes per axis");
  }
  if (!b.min.allFinite() || !b.max.allFinite() || (b.max - b.min).minCoeff() < 0.0) {
    throw Error(ErrorCode::InvalidArgument, "the bounds are empty or not finite");
  }
  if (o.center && !o.center->allFinite()) {
    throw Error(ErrorCode::InvalidArgument, "the centre is not finite");
  }
  std::vector<Plane> planes;
  switch (o.style) {
    case Style::Stacked:
      parallel_planes(o.axis, o, b, planes);
      break;
    case Style::XYZ:
      for (int axis = 0; axis < 3; ++axis) parallel_planes(axis, o, b, planes);
      break;
    case Style::Radial: {
      int n = o.count;
      if (!by_count) {
        n = std::max(1, static_cast<int>(std::lround(180.0 / o.spacing)));
        if (n > kMaxPlanes) throw Error(ErrorCode::InvalidArgument, "the angle is too small");
      }
      const Eigen::Vector3d center = o.center.value_or(b.center());
      // Two unit vectors spanning the plane perpendicular to the axis, right-handed with it.
      const int u = (o.axis + 1) % 3;
      const int v = (o.axis + 2) % 3;
      for (int i = 0; i < n; ++i) {
        const double a = M_PI * i / n;
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
        normal[u] = std::cos(a);
        normal[v] = std::sin(a);
        Eigen::Vector3d axis_dir = Eigen::Vector3d::Zero();
        axis_dir[o.axis] = 1.0;
        // x along the radial direction in the plane, y along the axis.
        planes.push_back(Plane::from_axes(center, normal, axis_dir.cross(normal)));
      }
      break;
    }
  }
  return planes;
}

}  // namespace planar_sections
