// SPDX-License-Identifier: GPL-3.0-or-later
// Plane-plane lines clipped to both outlines (thesis 3.1.6, 5.5.2). The thesis sorts the contour
// points met along the axis and pairs them; here each outline gives its own sorted crossing list
// (paired even-odd into inside intervals) and the two lists are intersected, which finds every
// overlap, not only the first.
#include "planar_sections/assembly/section_intersection.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "planar_sections/errors.hpp"

namespace planar_sections {

double dihedral_angle(const Plane& a, const Plane& b) {
  const double s = a.normal.cross(b.normal).norm();
  const double c = std::abs(a.normal.dot(b.normal));
  return std::atan2(s, c);
}

std::optional<Line3> plane_intersection(const Plane& a, const Plane& b, double parallel_tolerance) {
  const Eigen::Vector3d cross = a.normal.cross(b.normal);
  const double s = cross.norm();
  if (!(s > std::sin(parallel_tolerance)) || s == 0.0) return std::nullopt;
  Line3 line;
  line.direction = cross / s;
  const Eigen::Vector3d mid = 0.5 * (a.origin + b.origin);
  Eigen::Matrix3d m;
  m.row(0) = a.normal.transpose();
  m.row(1) = b.normal.transpose();
  m.row(2) = line.direction.transpose();
  const Eigen::Vector3d rhs(a.normal.dot(a.origin), b.normal.dot(b.origin),
                            line.direction.dot(mid));
  line.point = m.colPivHouseholderQr().solve(rhs);
  return line;
}

std::vector<Interval> line_section_intervals(const Section& section, const Line3& line) {
  const Plane& p = section.plane;
  const Eigen::Vector2d q0 = p.to_plane(line.point);
  Eigen::Vector2d u(line.direction.dot(p.x_axis), line.direction.dot(p.y_axis));
  const double uu = u.squaredNorm();
  if (uu < 1e-24) return {};  // the line is (nearly) along the normal: a point, no interval
  const Eigen::Vector2d nrm(-u.y(), u.x());
  std::vector<double> ts;
  for (const Contour& c : section.contours) {
    const Polygon2& r = c.points;
    const Eigen::Index n = r.rows();
    for (Eigen::Index i = 0, j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d vj = r.row(j).transpose() - q0;
      const Eigen::Vector2d vi = r.row(i).transpose() - q0;
      const double sj = nrm.dot(vj), si = nrm.dot(vi);
      if ((sj >= 0.0) == (si >= 0.0)) continue;
      const double tj = u.dot(vj) / uu, ti = u.dot(vi) / uu;
      ts.push_back(tj + (ti - tj) * (sj / (sj - si)));
    }
  }
  std::sort(ts.begin(), ts.end());
  std::vector<Interval> out;
  for (std::size_t k = 0; k + 1 < ts.size(); k += 2) {
    if (ts[k + 1] > ts[k]) out.push_back({ts[k], ts[k + 1]});
  }
  return out;
}

std::vector<Interval> intersect_intervals(const std::vector<Interval>& a,
                                          const std::vector<Interval>& b, double min_length) {
  std::vector<Interval> out;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double s = std::max(a[i].start, b[j].start);
    const double e = std::min(a[i].end, b[j].end);
    if (e - s > min_length) out.push_back({s, e});
    if (a[i].end < b[j].end) ++i; else ++j;
  }
  return out;
}

namespace {

const Interval& containing(const std::vector<Interval>& list, const Interval& piece) {
  for (const Interval& iv : list) {
    if (iv.start <= piece.start && piece.end <= iv.end) return iv;
  }
  return list.front();  // unreachable: every piece comes from one interval of each list
}

}  // namespace

std::vector<SectionIntersection> section_intersections(const std::vector<Section>& sections,
                                                       const IntersectionOptions& options) {
  if (!(options.parallel_tolerance >= 0.0) || !(options.min_length >= 0.0)) {
    throw Error(ErrorCode::InvalidArgument,
                "section_intersections: tolerances must be non-negative");
  }
  std::vector<SectionIntersection> out;
  const int n = static_cast<int>(sections.size());
  for (int a = 0; a < n; ++a) {
    if (sections[a].empty()) continue;
    for (int b = a + 1; b < n; ++b) {
      if (sections[b].empty()) continue;
      const auto line = plane_intersection(sections[a].plane, sections[b].plane,
                                           options.parallel_tolerance);
      if (!line) continue;
      const auto ia = line_section_intervals(sections[a], *line);
      if (ia.empty()) continue;
      const auto ib = line_section_intervals(sections[b], *line);
      const auto shared = intersect_intervals(ia, ib, options.min_length);
      if (shared.empty()) continue;
      SectionIntersection x;
      x.a = a;
      x.b = b;
      x.line = *line;
      x.angle = dihedral_angle(sections[a].plane, sections[b].plane);
      for (const Interval& piece : shared) {
        SharedSegment seg;
        seg.range = piece;
        seg.in_a = containing(ia, piece);
        seg.in_b = containing(ib, piece);
        seg.p0 = line->at(piece.start);
        seg.p1 = line->at(piece.end);
        x.segments.push_back(seg);
      }
      out.push_back(std::move(x));
    }
  }
  return out;
}

}  // namespace planar_sections
