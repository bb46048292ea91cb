// SPDX-License-Identifier: GPL-3.0-or-later
// Appendix A.2 (within-plate analysis); see plate_stress.hpp.
#include "planar_sections/physics/plate_stress.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <utility>

#include <Eigen/Geometry>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d perp(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

struct Chord {
  double t0 = 0.0, t1 = 0.0;
  Eigen::Vector2d n0 = Eigen::Vector2d::Zero(), n1 = Eigen::Vector2d::Zero();  // outward
};

struct LocatedPoint {
  ForcePoint f;
  Eigen::Vector2d p2 = Eigen::Vector2d::Zero();
  int triangle = -1;
};

/// One plate, prepared for many cross-sections.
class PlateCutter {
 public:
  PlateCutter(const Section& s, const Material& m, const Eigen::Vector3d& gravity,
              const std::vector<ForcePoint>& points)
      : s_(s), m_(m), gravity_(gravity), V_(s.fill.vertices), T_(s.fill.triangles) {
    const int nt = static_cast<int>(T_.rows());
    neighbours_.assign(nt, {-1, -1, -1});
    std::map<std::pair<int, int>, std::pair<int, int>> edges;
    for (int t = 0; t < nt; ++t)
      for (int e = 0; e < 3; ++e) {
        int a = T_(t, e), b = T_(t, (e + 1) % 3);
        auto key = std::minmax(a, b);
        auto it = edges.find(key);
        if (it == edges.end()) {
          edges.emplace(key, std::make_pair(t, e));
        } else {
          neighbours_[t][e] = it->second.first;
          neighbours_[it->second.first][it->second.second] = t;
        }
      }
    for (const ForcePoint& f : points) {
      LocatedPoint lp;
      lp.f = f;
      lp.p2 = s.plane.to_plane(f.point);
      lp.triangle = nearest_triangle(lp.p2);
      points_.push_back(lp);
    }
  }

  /// Chords of the filled outline along the line c + t d (sorted by t).
  std::vector<Chord> chords(const Eigen::Vector2d& c, const Eigen::Vector2d& d) const {
    const Eigen::Vector2d m = perp(d);
    std::vector<std::pair<double, Eigen::Vector2d>> hits;
    for (const Contour& contour : s_.contours) {
      const auto& P = contour.points;
      const Eigen::Index n = P.rows();
      for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Vector2d p = P.row(i), q = P.row((i + 1) % n);
        const double sp = (p - c).dot(m), sq = (q - c).dot(m);
        if ((sp >= 0.0) == (sq >= 0.0)) continue;
        const Eigen::Vector2d x = p + (q - p) * (sp / (sp - sq));
        const Eigen::Vector2d e = q - p;
        hits.emplace_back((x - c).dot(d), Eigen::Vector2d(e.y(), -e.x()).normalized());
      }
    }
    std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Chord> out;
    for (std::size_t i = 0; i + 1 < hits.size(); i += 2)
      if (hits[i + 1].first > hits[i].first)
        out.push_back({hits[i].first, hits[i + 1].first, hits[i].second, hits[i + 1].second});
    return out;
  }

  CrossSection evaluate(const Eigen::Vector2d& c, const Eigen::Vector2d& d, const Chord& chord) const {
    const Eigen::Vector2d m = perp(d);
    const Eigen::Vector2d a = c + chord.t0 * d, b = c + chord.t1 * d;
    CrossSection x;
    x.end0 = a;
    x.end1 = b;
    x.p0 = s_.plane.to_world(a);
    x.p1 = s_.plane.to_world(b);
    const Eigen::Vector2d mid = 0.5 * (a + b);
    x.center = s_.plane.to_world(mid);
    // Approximate medial axis: its tangent makes equal angles with the two end normals, so the
    // projected cross-section runs along n0 − n1 (A.2, Figure A.1 right).
    Eigen::Vector2d w = chord.n0 - chord.n1;
    const double chord_length = (b - a).norm();
    if (w.norm() < 1e-9) w = (b - a) / chord_length;
    w.normalize();
    if (w.dot(b - a) < 0.0) w = -w;
    x.length = std::max((b - a).dot(w), 1e-3 * chord_length);
    x.axis = (s_.plane.x_axis * w.x() + s_.plane.y_axis * w.y()).normalized();

    // S+: the part on the positive side of the line that is connected to the chord.
    const int nt = static_cast<int>(T_.rows());
    std::vector<std::array<double, 3>> side(nt);
    std::vector<char> visited(nt, 0);
    std::vector<int> stack;
    const double eps = 1e-12 * std::max(1.0, chord_length);
    for (int t = 0; t < nt; ++t) {
      std::array<double, 3>& sd = side[t];
      bool pos = false, neg = false;
      for (int k = 0; k < 3; ++k) {
        sd[k] = (Eigen::Vector2d(V_.row(T_(t, k))) - c).dot(m);
        pos |= sd[k] > 0.0;
        neg |= sd[k] <= 0.0;
      }
      if (!(pos && neg)) continue;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int k = 0; k < 3; ++k) {
        const double s0 = sd[k], s1 = sd[(k + 1) % 3];
        if ((s0 > 0.0) == (s1 > 0.0)) continue;
        const Eigen::Vector2d p = V_.row(T_(t, k)), q = V_.row(T_(t, (k + 1) % 3));
        const double u = (p + (q - p) * (s0 / (s0 - s1)) - c).dot(d);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
      }
      if (std::min(hi, chord.t1) - std::max(lo, chord.t0) > -eps) {
        visited[t] = 1;
        stack.push_back(t);
      }
    }
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int e = 0; e < 3; ++e) {
        const int u = neighbours_[t][e];
        if (u < 0 || visited[u]) continue;
        if (std::max(side[t][e], side[t][(e + 1) % 3]) <= 0.0) continue;  // edge wholly on −
        visited[u] = 1;
        stack.push_back(u);
      }
    }
    double area = 0.0;
    Eigen::Vector2d first = Eigen::Vector2d::Zero();
    for (int t = 0; t < nt; ++t) {
      if (!visited[t]) continue;
      // the triangle clipped to side > 0 (Sutherland–Hodgman, one plane)
      std::array<Eigen::Vector2d, 4> poly;
      int count = 0;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d p = V_.row(T_(t, k)), q = V_.row(T_(t, (k + 1) % 3));
        const double s0 = side[t][k], s1 = side[t][(k + 1) % 3];
        if (s0 > 0.0) poly[count++] = p;
        if ((s0 > 0.0) != (s1 > 0.0) && count < 4) poly[count++] = p + (q - p) * (s0 / (s0 - s1));
      }
      for (int k = 1; k + 1 < count; ++k) {
        const Eigen::Vector2d e1 = poly[k] - poly[0], e2 = poly[k + 1] - poly[0];
        const double ar = 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
        area += ar;
        first += ar * (poly[0] + poly[k] + poly[k + 1]) / 3.0;
      }
    }
    const Eigen::Vector3d p = x.center;
    x.mass_positive = area * m_.thickness * m_.density;
    Eigen::Vector3d tau = Eigen::Vector3d::Zero();
    // moments as r × f (the thesis writes f × r for the forces; with the couples τ_i added, the
    // consistent form of Eq. A.5 is Σ (q_i − p) × f_i + τ_i)
    if (area > 0.0) tau += (s_.plane.to_world(first / area) - p).cross(x.mass_positive * gravity_);
    for (const LocatedPoint& lp : points_) {
      if ((lp.p2 - c).dot(m) <= 0.0 || lp.triangle < 0 || !visited[lp.triangle]) continue;
      tau += (lp.f.point - p).cross(lp.f.force) + lp.f.torque;
    }
    x.moment = tau;
    const double t = m_.thickness, l = x.length;
    x.stress_v = std::abs(tau.dot(x.axis)) / (t * t * l / 6.0);
    x.stress_n = std::abs(tau.dot(s_.plane.normal)) / (l * l * t / 6.0);
    x.stress = std::max(x.stress_v, x.stress_n);
    x.ratio = x.stress / m_.limit_stress;
    return x;
  }

  const Section& section() const { return s_; }

 private:
  int nearest_triangle(const Eigen::Vector2d& q) const {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (Eigen::Index t = 0; t < T_.rows(); ++t) {
      const Eigen::Vector2d a = V_.row(T_(t, 0)), b = V_.row(T_(t, 1)), c = V_.row(T_(t, 2));
      double d = 0.0;  // distance to the triangle (0 inside)
      const std::array<std::pair<Eigen::Vector2d, Eigen::Vector2d>, 3> e{{{a, b}, {b, c}, {c, a}}};
      bool inside = true;
      double edge_d = std::numeric_limits<double>::infinity();
      for (const auto& [p, r] : e) {
        const Eigen::Vector2d pr = r - p;
        if (pr.x() * (q.y() - p.y()) - pr.y() * (q.x() - p.x()) < 0.0) inside = false;
        const double u = std::clamp((q - p).dot(pr) / std::max(pr.squaredNorm(), 1e-300), 0.0, 1.0);
        edge_d = std::min(edge_d, (p + u * pr - q).norm());
      }
      d = inside ? 0.0 : edge_d;
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(t);
        if (d == 0.0) break;
      }
    }
    return best;
  }

  const Section& s_;
  const Material& m_;
  Eigen::Vector3d gravity_;
  const Polygon2& V_;
  const Triangles& T_;
  std::vector<std::array<int, 3>> neighbours_;
  std::vector<LocatedPoint> points_;
};

const std::array<Eigen::Vector2d, 4>& directions() {
  static const std::array<Eigen::Vector2d, 4> d = {
      Eigen::Vector2d(1, -1).normalized(), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1).normalized(),
      Eigen::Vector2d(0, 1)};
  return d;
}

void require_stable(const EquilibriumResult& e) {
  if (!e.stable)
    throw Error(ErrorCode::InvalidArgument,
                "no stress analysis of an assembly that is not in equilibrium: " +
                    (e.problem.empty() ? std::string("not solved") : e.problem));
}

}  // namespace

std::vector<std::vector<ForcePoint>> plate_force_points(const PlateAssembly& a,
                                                        const EquilibriumResult& e) {
  require_stable(e);
  std::vector<std::vector<ForcePoint>> out(a.plates.size());
  for (std::size_t i = 0; i < a.joints.size() && i < e.joints.size(); ++i) {
    const PlateJoint& j = a.joints[i];
    out[j.a].push_back({j.point, e.joints[i].force, e.joints[i].torque});
    out[j.b].push_back({j.point, -e.joints[i].force, -e.joints[i].torque});
  }
  for (std::size_t i = 0; i < a.contacts.size() && i < e.contacts.size(); ++i)
    if (e.contacts[i].active)
      out[a.contacts[i].plate].push_back({a.contacts[i].point, e.contacts[i].force, Eigen::Vector3d::Zero()});
  for (const PointLoad& l : a.loads) out[l.plate].push_back({l.point, l.force, Eigen::Vector3d::Zero()});
  return out;
}

CrossSection evaluate_cross_section(const PlateAssembly& a, const EquilibriumResult& e, int plate,
                                    const Eigen::Vector2d& point, const Eigen::Vector2d& direction) {
  if (plate < 0 || plate >= static_cast<int>(a.plates.size()))
    throw Error(ErrorCode::InvalidArgument, "no plate " + std::to_string(plate));
  if (!point.allFinite() || !direction.allFinite() || direction.norm() <= 0.0)
    throw Error(ErrorCode::InvalidArgument, "a cross-section needs a finite point and direction");
  const auto points = plate_force_points(a, e);
  PlateCutter cutter(a.plates[plate], a.material, a.gravity, points[plate]);
  const Eigen::Vector2d d = direction.normalized();
  const auto chords = cutter.chords(point, d);
  if (chords.empty()) throw Error(ErrorCode::InvalidArgument, "the cross-section misses the plate");
  const Chord* best = &chords.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (const Chord& c : chords) {
    const double dist = c.t0 > 0.0 ? c.t0 : (c.t1 < 0.0 ? -c.t1 : 0.0);
    if (dist < best_d) { best_d = dist; best = &c; }
  }
  CrossSection x = cutter.evaluate(point, d, *best);
  x.plate = plate;
  return x;
}

StressResult analyse_stress(const PlateAssembly& a, const EquilibriumResult& e,
                            const StressOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  require_stable(e);
  if (!(o.spacing >= 0.0) || o.fan_count < 0 || !(o.fan_offset >= 0.0) || !(o.keep_ratio >= 0.0) ||
      !(o.min_length >= 0.0))
    throw Error(ErrorCode::InvalidArgument, "stress options must be non-negative");
  const auto points = plate_force_points(a, e);
  StressResult result;
  result.plates.resize(a.plates.size());
  for (int p = 0; p < static_cast<int>(a.plates.size()); ++p) {
    const Section& s = a.plates[p];
    if (s.empty() || s.fill.triangles.rows() == 0) continue;
    PlateCutter cutter(s, a.material, a.gravity, points[p]);
    PlateStress& ps = result.plates[p];
    auto consider = [&](CrossSection x, CrossSectionKind kind, int joint) {
      if ((x.p1 - x.p0).norm() < o.min_length) return;
      x.plate = p;
      x.kind = kind;
      x.joint = joint;
      ++ps.num_cross_sections;
      if (x.stress > ps.max_stress || ps.num_cross_sections == 1) {
        ps.max_stress = x.stress;
        ps.max_ratio = x.ratio;
        ps.worst = x;
      }
      if (x.ratio >= o.keep_ratio) result.cross_sections.push_back(x);
    };
    const Eigen::Vector2d lo = s.fill.vertices.colwise().minCoeff(), hi = s.fill.vertices.colwise().maxCoeff();
    const double diag = (hi - lo).norm();
    const double spacing = o.spacing > 0.0 ? o.spacing : diag / 40.0;
    for (const Eigen::Vector2d& d : directions()) {
      const Eigen::Vector2d m = perp(d);
      double mn = std::numeric_limits<double>::infinity(), mx = -mn;
      for (Eigen::Index i = 0; i < s.fill.vertices.rows(); ++i) {
        const double v = Eigen::Vector2d(s.fill.vertices.row(i)).dot(m);
        mn = std::min(mn, v);
        mx = std::max(mx, v);
      }
      const int lines = std::min(2000, static_cast<int>(std::floor((mx - mn) / spacing)) + 1);
      const double step = (mx - mn) / lines;
      for (int k = 0; k < lines; ++k) {
        const Eigen::Vector2d c = (mn + (k + 0.5) * step) * m;
        for (const Chord& chord : cutter.chords(c, d)) consider(cutter.evaluate(c, d, chord), CrossSectionKind::Regular, -1);
      }
    }
    const double offset = o.fan_offset > 0.0 ? o.fan_offset : a.material.thickness;
    for (int j = 0; j < static_cast<int>(a.joints.size()); ++j) {
      if (a.joints[j].a != p && a.joints[j].b != p) continue;
      const Eigen::Vector2d pj = s.plane.to_plane(a.joints[j].point);
      for (int k = 0; k < o.fan_count; ++k) {
        const double angle = kPi * k / o.fan_count;
        const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
        for (double sign : {-1.0, 1.0}) {
          const Eigen::Vector2d c = pj + sign * offset * perp(d);
          const auto chords = cutter.chords(c, d);
          const Chord* best = nullptr;
          double best_d = std::numeric_limits<double>::infinity();
          for (const Chord& ch : chords) {
            const double dist = ch.t0 > 0.0 ? ch.t0 : (ch.t1 < 0.0 ? -ch.t1 : 0.0);
            if (dist < best_d) { best_d = dist; best = &ch; }
          }
          if (best != nullptr && best_d <= 2.0 * offset)
            consider(cutter.evaluate(c, d, *best), CrossSectionKind::Joint, j);
        }
      }
    }
    if (ps.max_ratio > result.max_ratio || result.worst_plate < 0) {
      result.max_ratio = std::max(result.max_ratio, ps.max_ratio);
      if (ps.max_ratio >= result.max_ratio) result.worst_plate = p;
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace planar_sections
