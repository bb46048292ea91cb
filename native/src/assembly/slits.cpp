// SPDX-License-Identifier: GPL-3.0-or-later
// Slits (thesis 3.1.6, 5.5.2): half-length rectangles from opposite ends of every shared
// segment, cut out of the outlines with polygon booleans (polygon_booleans.hpp, Clipper).
#include "planar_sections/assembly/slits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "planar_sections/assembly/polygon_booleans.hpp"
#include "planar_sections/errors.hpp"

namespace planar_sections {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Distance from a mouth at parameter `t` to the next interval of the part's own outline in the
// outward direction `sign` (+1: increasing t), infinity when there is none.
double gap_outward(const std::vector<Interval>& own, double t, int sign) {
  double gap = std::numeric_limits<double>::infinity();
  for (const Interval& iv : own) {
    if (sign > 0 && iv.start > t) gap = std::min(gap, iv.start - t);
    if (sign < 0 && iv.end < t) gap = std::min(gap, t - iv.end);
  }
  return gap;
}

Slit make_slit(const Section& part, double part_thickness, const Line3& line,
               const std::vector<Interval>& own, double t_mouth, double t_end, int sign,
               double width) {
  Slit s;
  s.width = width;
  s.depth = std::abs(t_end - t_mouth);
  const Plane& p = part.plane;
  s.mouth = p.to_plane(line.at(t_mouth));
  s.end = p.to_plane(line.at(t_end));
  Eigen::Vector2d u(line.direction.dot(p.x_axis), line.direction.dot(p.y_axis));
  u.normalize();
  const Eigen::Vector2d out = sign * u;
  const Eigen::Vector2d perp(-u.y(), u.x());
  // Run past the mouth so the cutter leaves no sliver on a slanted boundary, but stop before
  // the next piece of the same part along the line (a U's other arm).
  const double overshoot = std::min(2.0 * width + part_thickness,
                                    0.5 * gap_outward(own, t_mouth, sign));
  const Eigen::Vector2d m = s.mouth + overshoot * out;
  const double h = 0.5 * width;
  s.rectangle.resize(4, 2);
  s.rectangle.row(0) = (m + h * perp).transpose();
  s.rectangle.row(1) = (m - h * perp).transpose();
  s.rectangle.row(2) = (s.end - h * perp).transpose();
  s.rectangle.row(3) = (s.end + h * perp).transpose();
  if (signed_area(s.rectangle) < 0.0) s.rectangle = reversed(s.rectangle);
  return s;
}

}  // namespace

SlitResult cut_slits(const std::vector<Section>& sections, const std::vector<double>& thickness,
                     const SlitOptions& options) {
  if (thickness.size() != sections.size()) {
    throw Error(ErrorCode::InvalidArgument,
                "cut_slits: " + std::to_string(thickness.size()) + " thicknesses for " +
                    std::to_string(sections.size()) + " sections");
  }
  for (std::size_t i = 0; i < thickness.size(); ++i) {
    if (!(thickness[i] > 0.0) || !std::isfinite(thickness[i])) {
      throw Error(ErrorCode::InvalidArgument, "cut_slits: section " + std::to_string(i) +
                                                  " has a non-positive thickness");
    }
  }
  if (!(options.clearance >= 0.0) || !std::isfinite(options.clearance)) {
    throw Error(ErrorCode::InvalidArgument, "cut_slits: the clearance must be >= 0");
  }
  if (!(options.min_angle >= 0.0 && options.min_angle <= 90.0) ||
      !(options.orthogonal_tolerance >= 0.0)) {
    throw Error(ErrorCode::InvalidArgument,
                "cut_slits: min_angle must be in [0, 90] degrees and orthogonal_tolerance >= 0");
  }

  SlitResult result;
  const auto pairs = section_intersections(sections, options.intersection);
  std::vector<Rings> cutters(sections.size());
  for (const SectionIntersection& x : pairs) {
    const std::string names =
        "sections " + std::to_string(x.a) + " and " + std::to_string(x.b);
    const double deg = x.angle / kDeg;
    if (x.angle < options.min_angle * kDeg) {
      result.warnings.push_back(names + " meet at " + fmt("%.1f", deg) +
                                " degrees, shallower than the minimum " +
                                fmt("%.1f", options.min_angle) + ": no slit is cut");
      continue;
    }
    const bool loose = std::abs(90.0 - deg) > options.orthogonal_tolerance;
    const double sn = std::sin(x.angle), ct = std::cos(x.angle) / sn;
    const double ta = thickness[x.a], tb = thickness[x.b];
    const double wa = tb / sn + ta * ct + options.clearance;
    const double wb = ta / sn + tb * ct + options.clearance;
    if (loose) {
      result.warnings.push_back(
          names + " meet at " + fmt("%.1f", deg) + " degrees, not 90: their slits are widened to " +
          fmt("%.4g", wa) + " and " + fmt("%.4g", wb) +
          " and the joint is loose (it can pivot about the slit axis, thesis 5.1.2)");
    }
    const auto own_a = line_section_intervals(sections[x.a], x.line);
    const auto own_b = line_section_intervals(sections[x.b], x.line);
    // One sliding direction per pair: every segment of the pair puts A's slit at the same end
    // (a U crossing a bar twice would otherwise need to slide both ways at once).
    double cost1 = 0.0, cost2 = 0.0, total = 0.0;
    for (const SharedSegment& seg : x.segments) {
      cost1 += (seg.range.start - seg.in_a.start) + (seg.in_b.end - seg.range.end);
      cost2 += (seg.in_a.end - seg.range.end) + (seg.range.start - seg.in_b.start);
      total += seg.range.length();
    }
    const bool a_at_start = cost1 <= cost2 + 1e-12 * std::max(1.0, total);
    for (const SharedSegment& seg : x.segments) {
      const double s = seg.range.start, e = seg.range.end, m = 0.5 * (s + e);
      Slit sa, sb;
      if (a_at_start) {
        sa = make_slit(sections[x.a], ta, x.line, own_a, seg.in_a.start, m, -1, wa);
        sb = make_slit(sections[x.b], tb, x.line, own_b, seg.in_b.end, m, +1, wb);
        sa.extension = s - seg.in_a.start;
        sb.extension = seg.in_b.end - e;
      } else {
        sa = make_slit(sections[x.a], ta, x.line, own_a, seg.in_a.end, m, +1, wa);
        sb = make_slit(sections[x.b], tb, x.line, own_b, seg.in_b.start, m, -1, wb);
        sa.extension = seg.in_a.end - e;
        sb.extension = s - seg.in_b.start;
      }
      Joint j;
      j.a = x.a;
      j.b = x.b;
      j.p0 = seg.p0;
      j.p1 = seg.p1;
      j.direction = x.line.direction;
      j.angle = x.angle;
      j.loose = loose;
      const int id = static_cast<int>(result.joints.size());
      sa.joint = sb.joint = id;
      sa.section = sb.partner = x.a;
      sa.partner = sb.section = x.b;
      for (Slit* sl : {&sa, &sb}) {
        // Round-off (planes stored in single precision, e.g. Blender matrices) is no extension.
        if (sl->extension <= 1e-6 * (e - s)) sl->extension = 0.0;
        if (sl->extension > 0.0) {
          result.warnings.push_back(
              "joint " + std::to_string(id) + ": the slit in section " +
              std::to_string(sl->section) + " runs " + fmt("%.4g", sl->extension) +
              " beyond the shared segment to reach the part's boundary");
        }
      }
      j.slit_a = static_cast<int>(result.slits.size());
      result.slits.push_back(sa);
      j.slit_b = static_cast<int>(result.slits.size());
      result.slits.push_back(sb);
      cutters[x.a].push_back(sa.rectangle);
      cutters[x.b].push_back(sb.rectangle);
      result.joints.push_back(j);
    }
  }

  result.parts.reserve(sections.size());
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const Section& sec = sections[i];
    SectionOptions so;
    so.thickness = thickness[i];
    so.build_solid = options.build_solids;
    Rings rings;
    std::vector<bool> was_open;
    for (const Contour& c : sec.contours) {
      rings.push_back(c.points);
      was_open.push_back(c.was_open);
    }
    if (cutters[i].empty()) {
      result.parts.push_back(build_section(sec.plane, std::move(rings), was_open, so));
    } else {
      Section part = build_section(sec.plane, region_difference(rings, cutters[i]), {}, so);
      part.has_closed_chains = sec.has_closed_chains;
      result.parts.push_back(std::move(part));
    }
  }
  return result;
}

}  // namespace planar_sections
