// SPDX-License-Identifier: GPL-3.0-or-later
// Scanimation layout and sections (thesis Section 7.4). See scanimation.hpp.
#include "planar_sections/scenes/scanimation.hpp"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "planar_sections/assembly/polygon_booleans.hpp"
#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const std::string& message) {
  if (!ok) throw Error(ErrorCode::InvalidArgument, message);
}

Eigen::Vector3d unit_axis(int axis) {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  a[axis] = 1.0;
  return a;
}

/// Slots k = n·j + i in order of k, without planes: frame i, slice j, position (nj+i)/(nm).
std::vector<ScanimationSlot> interleaved_slots(int n, int m) {
  std::vector<ScanimationSlot> slots(static_cast<size_t>(n) * m);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      ScanimationSlot& slot = slots[static_cast<size_t>(n) * j + i];
      slot.index = n * j + i;
      slot.frame = i;
      slot.slice = j;
      slot.position = static_cast<double>(n * j + i) / (n * m);
    }
  }
  return slots;
}

}  // namespace

ScanimationLayout scanimation_layout(const ScanimationOptions& options, const Bounds& bounds) {
  require(options.frames >= 1, "a scanimation needs at least 1 frame (n), got " +
                                   std::to_string(options.frames));
  require(options.slices >= 1, "a scanimation needs at least 1 slice per frame (m), got " +
                                   std::to_string(options.slices));
  require(options.axis >= 0 && options.axis <= 2, "the axis must be X, Y or Z (0, 1 or 2)");
  require(std::isfinite(options.radial_thickness) && options.radial_thickness >= 0.0,
          "the radial thickness must be zero (automatic) or positive");
  require(bounds.min.allFinite() && bounds.max.allFinite() &&
              (bounds.max - bounds.min).minCoeff() >= 0.0,
          "the model's bounds are not finite");

  ScanimationLayout layout;
  layout.options = options;
  const int n = options.frames, m = options.slices, total = n * m;
  const int a = options.axis;
  const Eigen::Vector3d axis = unit_axis(a);
  layout.axis_min = bounds.min[a];
  layout.axis_max = bounds.max[a];
  layout.slots = interleaved_slots(n, m);

  if (options.arrangement == ScanimationArrangement::Linear) {
    const double extent = layout.axis_max - layout.axis_min;
    require(extent > 0.0, "the model has no extent along the slicing axis");
    layout.slab_width = extent / total;
    layout.thickness = layout.slab_width;
    const Eigen::Vector3d middle = bounds.center();
    for (ScanimationSlot& slot : layout.slots) {
      Eigen::Vector3d origin = middle;
      origin[a] = layout.axis_min + (slot.position + 0.5 / total) * extent;
      slot.plane = Plane::from_normal(origin, axis);
    }
  } else {
    const Eigen::Vector3d center = options.center ? *options.center : bounds.center();
    require(center.allFinite(), "the radial axis point is not finite");
    const int u = (a + 1) % 3, v = (a + 2) % 3;  // right-handed: e_u × e_v = axis
    double radius = 0.0;
    for (int corner = 0; corner < 4; ++corner) {
      const double du = ((corner & 1) ? bounds.max[u] : bounds.min[u]) - center[u];
      const double dv = ((corner & 2) ? bounds.max[v] : bounds.min[v]) - center[v];
      radius = std::max(radius, std::hypot(du, dv));
    }
    require(radius > 0.0, "the model has no extent around the rotation axis");
    layout.center = center;
    layout.radius = radius;
    layout.angle_step = 2.0 * kPi / total;
    layout.thickness = options.radial_thickness > 0.0 ? options.radial_thickness
                                                      : layout.angle_step * radius / 4.0;
    layout.hub_radius = layout.thickness / layout.angle_step;
    require(layout.hub_radius < radius,
            "the radial sections are too thick: neighbours overlap everywhere inside the model "
            "(use a thinner section or fewer frames or slices)");
    Eigen::Vector3d on_axis = center;
    on_axis[a] = bounds.center()[a];
    for (ScanimationSlot& slot : layout.slots) {
      const double angle = 2.0 * kPi * slot.position;
      const Eigen::Vector3d outward =
          std::cos(angle) * unit_axis(u) + std::sin(angle) * unit_axis(v);
      // normal = outward × axis, so that x_axis × y_axis = normal with x outward, y = axis.
      slot.plane = Plane::from_axes(on_axis, outward.cross(axis), outward);
    }
  }
  return layout;
}

std::vector<Section> scanimation_frame_sections(const ScanimationLayout& layout, int frame,
                                                const Mesh& mesh, SliceOptions options) {
  const int n = layout.options.frames, m = layout.options.slices;
  require(frame >= 0 && frame < n, "frame " + std::to_string(frame) + " is not in 0.." +
                                       std::to_string(n - 1));
  require(static_cast<int>(layout.slots.size()) == n * m, "the layout has no slots");
  options.thickness = layout.thickness;
  std::vector<Plane> planes;
  planes.reserve(m);
  for (int j = 0; j < m; ++j) planes.push_back(layout.slots[n * j + frame].plane);
  std::vector<Section> sections = slice_mesh(mesh, planes, options);
  if (layout.options.arrangement == ScanimationArrangement::Linear) return sections;

  // Radial: keep the half beyond the hub (local x ≥ hub_radius).
  const Bounds b = mesh_bounds(mesh);
  const double far = 4.0 * (b.diagonal() + layout.radius + (b.center() - layout.center).norm()) + 1.0;
  Polygon2 half(4, 2);
  half << layout.hub_radius, -far, far, -far, far, far, layout.hub_radius, far;
  for (Section& section : sections) {
    Rings rings;
    for (const Contour& c : section.contours) rings.push_back(c.points);
    Rings kept = rings.empty() ? Rings{} : region_intersection(rings, Rings{half});
    section = build_section(section.plane, std::move(kept), {}, options);
  }
  return sections;
}

}  // namespace planar_sections
