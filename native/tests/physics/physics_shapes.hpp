// SPDX-License-Identifier: GPL-3.0-or-later
// Assemblies the physics tests build: rectangles in given planes, the water-glass holder of
// thesis Figure 5.26, a cantilever slotted into a stand.
#pragma once

#include <cmath>
#include <vector>

#include "planar_sections/physics/plate_assembly.hpp"
#include "planar_sections/planes/plane.hpp"
#include "planar_sections/sections/section.hpp"

namespace planar_sections::test {

inline Polygon2 rectangle(double x0, double y0, double x1, double y1) {
  Polygon2 r(4, 2);
  r << x0, y0, x1, y0, x1, y1, x0, y1;
  return r;
}

inline Section plate(const Plane& plane, std::vector<Polygon2> rings, double thickness) {
  SectionOptions o;
  o.thickness = thickness;
  return build_section(plane, std::move(rings), {}, o);
}

/// Vertical plane through the Z axis at angle phi: 2D x = radial distance, 2D y = height.
inline Plane radial_plane(double phi) {
  const Eigen::Vector3d e(std::cos(phi), std::sin(phi), 0.0);
  return Plane::from_axes(Eigen::Vector3d::Zero(), Eigen::Vector3d(std::sin(phi), -std::cos(phi), 0.0), e);
}

struct WaterGlass {
  static constexpr double height = 0.10;      // disc plane
  static constexpr double disc_radius = 0.06;
  static constexpr double foot_radius = 0.15;
  static constexpr double tab_inner = 0.02, tab_outer = 0.05;  // where the leg meets the disc
};

/// A disc holder on `legs` legs of strip width `width` (thesis Figure 5.26); `skip` leaves out
/// that leg (-1: none). Each leg: a tab slotted into the disc, a horizontal arm out to the foot
/// radius and a post down to the ground.
inline std::vector<Section> water_glass(int legs, double width, double thickness, int skip = -1) {
  using W = WaterGlass;
  std::vector<Section> plates;
  Polygon2 disc(96, 2);
  for (int i = 0; i < 96; ++i)
    disc.row(i) << W::disc_radius * std::cos(2 * M_PI * i / 96), W::disc_radius * std::sin(2 * M_PI * i / 96);
  plates.push_back(plate(Plane::from_axes({0, 0, W::height}, {0, 0, 1}, {1, 0, 0}), {disc}, thickness));
  const double arm_top = W::height - 0.01, rf = W::foot_radius;
  for (int k = 0; k < legs; ++k) {
    if (k == skip) continue;
    Polygon2 leg(8, 2);
    leg << W::tab_inner, arm_top - width, rf - width, arm_top - width, rf - width, 0.0, rf, 0.0,
        rf, arm_top, W::tab_outer, arm_top, W::tab_outer, W::height + 0.005, W::tab_inner,
        W::height + 0.005;
    plates.push_back(plate(radial_plane(2 * M_PI * k / legs + 0.3), {leg}, thickness));
  }
  return plates;
}

/// A stand (plane x = 0, 0.2 × 0.2 m) crossed by a low base (plane y = 0) and a horizontal
/// cantilever (z = 0.15, 0.22 m × `width`) slotted into the stand, sticking out along +x.
inline std::vector<Section> cantilever(double width, double thickness) {
  std::vector<Section> plates;
  plates.push_back(plate(Plane::from_axes({0, 0, 0}, {1, 0, 0}, {0, 1, 0}),
                         {rectangle(-0.1, 0.0, 0.1, 0.2)}, thickness));
  plates.push_back(plate(Plane::from_axes({0, 0, 0}, {0, 1, 0}, {-1, 0, 0}),
                         {rectangle(-0.25, 0.0, 0.15, 0.1)}, thickness));
  plates.push_back(plate(Plane::from_axes({0, 0, 0.15}, {0, 0, 1}, {1, 0, 0}),
                         {rectangle(-0.02, -width / 2, 0.2, width / 2)}, thickness));
  return plates;
}

}  // namespace planar_sections::test
