// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include "planar_sections/errors.hpp"
#include "planar_sections/sections/contour_nesting.hpp"
#include "planar_sections/sections/extrude_section.hpp"
#include "planar_sections/sections/section.hpp"
#include "planar_sections/sections/triangulate_section.hpp"

namespace planar_sections {

Section build_section(const Plane& plane, std::vector<Polygon2> rings,
                      const std::vector<bool>& was_open, const SectionOptions& options) {
  if (!std::isfinite(options.thickness) || options.thickness <= 0.0) {
    throw Error(ErrorCode::InvalidArgument, "the thickness must be a positive number");
  }
  // Scale of the rings, for a tolerance that does not depend on units.
  double scale = 0.0;
  for (const auto& r : rings) {
    if (r.rows() > 0) scale = std::max(scale, r.cwiseAbs().maxCoeff());
  }
  const double tol = 1e-12 * std::max(scale, 1e-300);
  std::vector<Polygon2> kept;
  std::vector<bool> kept_open;
  for (size_t i = 0; i < rings.size(); ++i) {
    if (!rings[i].allFinite()) {
      throw Error(ErrorCode::NonFinite, "a contour has a NaN or infinite point");
    }
    Polygon2 r = without_repeated_points(rings[i], tol);
    if (r.rows() < 3) continue;
    // A ring with no area is a line (e.g. an open mesh cut along a crest, its chain closed back
    // onto itself): below 1e-12 of its extent squared, rounding alone made the area.
    const double extent2 = (r.colwise().maxCoeff() - r.colwise().minCoeff()).squaredNorm();
    if (std::abs(signed_area(r)) <= std::max(tol * tol, 1e-12 * extent2)) continue;
    kept.push_back(std::move(r));
    kept_open.push_back(i < was_open.size() && was_open[i]);
  }

  Section s;
  s.plane = plane;
  s.contours = classify_contours(std::move(kept), kept_open);
  for (const auto& c : s.contours) {
    s.area += c.area;
    (c.is_hole ? s.num_holes : s.num_outer) += 1;
    s.has_closed_chains = s.has_closed_chains || c.was_open;
  }
  if (options.build_solid && !s.contours.empty()) {
    s.fill = triangulate_section(s.contours);
    s.solid = extrude_section(s.fill, options.thickness);
  }
  return s;
}

}  // namespace planar_sections
