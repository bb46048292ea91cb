// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/plane_space/plane_refinement.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

SpacePlane moved(const SpacePlane& base, const Eigen::Vector3d& t1, const Eigen::Vector3d& t2,
                 const double x[3]) {
  const Eigen::Vector3d m = (base.normal + std::tan(x[0]) * t1 + std::tan(x[1]) * t2).normalized();
  return {m, m.dot(base.d * base.normal) + x[2]};
}

}  // namespace

double section_area(const Slicer& slicer, const SpacePlane& plane) {
  SliceOptions o;
  o.build_solid = false;
  const Eigen::Vector3d n = plane.normal.normalized();
  return slicer.slice(Plane::from_normal(plane.d * n, n), o).area;
}

RefinedPlane refine_plane(const Slicer& slicer, const SpacePlane& start,
                          const RefinementOptions& options, const PlaneConstraint& acceptable) {
  if (!(options.max_angle_deg >= 0.0) || !(options.max_offset >= 0.0) ||
      options.iterations < 0 || !(options.min_gain >= 0.0)) {
    throw Error(ErrorCode::InvalidArgument,
                "refinement: bounds, iterations and minimum gain must be non-negative");
  }
  RefinedPlane out;
  const SpacePlane base = canonical(start);
  out.plane = base;
  out.initial_area = out.area = section_area(slicer, base);
  out.evaluations = 1;
  if (!options.enabled || options.iterations == 0) return out;
  const Eigen::Vector3d t1 = base.normal.unitOrthogonal();
  const Eigen::Vector3d t2 = base.normal.cross(t1);
  const double max_angle = options.max_angle_deg * M_PI / 180.0;
  const double bound[3] = {max_angle, max_angle, options.max_offset};
  double step[3] = {bound[0] / 2.0, bound[1] / 2.0, bound[2] / 2.0};
  double x[3] = {0.0, 0.0, 0.0};
  double best = out.area;
  for (int it = 0; it < options.iterations; ++it) {
    bool improved = true;
    while (improved) {
      improved = false;
      for (int k = 0; k < 3; ++k) {
        if (bound[k] <= 0.0) continue;
        for (double sign : {-1.0, 1.0}) {
          double y[3] = {x[0], x[1], x[2]};
          y[k] += sign * step[k];
          if (std::abs(y[k]) > bound[k] + 1e-12) continue;
          const SpacePlane candidate = moved(base, t1, t2, y);
          if (acceptable && !acceptable(candidate)) continue;
          const double a = section_area(slicer, candidate);
          ++out.evaluations;
          if (a > best * (1.0 + 1e-9)) {
            best = a, x[0] = y[0], x[1] = y[1], x[2] = y[2], improved = true;
          }
        }
      }
    }
    for (double& s : step) s *= 0.5;
  }
  if (best >= out.initial_area * (1.0 + options.min_gain) && best > out.initial_area) {
    out.plane = canonical(moved(base, t1, t2, x));
    out.area = best;
    out.moved = true;
  }
  return out;
}

}  // namespace planar_sections
