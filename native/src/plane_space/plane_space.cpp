// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/plane_space/plane_space.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "planar_sections/errors.hpp"
#include "scan_golden_minimum.hpp"

namespace planar_sections {

namespace {
constexpr double kDeg = M_PI / 180.0;

// Minimum of g over [−h, h]: a 9-sample scan, then a golden-section search around the best
// sample (g is unimodal there; see SpindleDirection).
template <typename G>
std::pair<double, double> minimise(const G& g, double h) {
  return scan_golden_minimum(g, -h, h, 8, 32, -h, g(-h));
}

// Eq. 4.1 between a spindle and every d of one bin direction n_b, in O(1) per d after two 1D
// searches per direction (instead of one search per bin). The spindle's planes are
// n(ψ) = cos ψ u + sin ψ v (⊥ axis), d(ψ) = n(ψ)·p. With δ = ψ − ψ0 (ψ0: n_b's projection),
// the angle is A(δ) = acos(ρ cos δ) ≥ |δ| and the offset B(δ) = n(ψ)·p = q cos(δ + ψ0 − ψp),
// so dist(d_b) = min_δ A(δ) + |B(δ) − d_b|, and only |δ| < r matters for a coverage. On the side
// B ≥ d_b the function is A + B − d_b, whose minimiser δ+ does not depend on d_b; likewise
// A − B on the other side (δ−). The minimum is therefore at δ+ (if B(δ+) ≥ d_b), at δ− (if
// B(δ−) ≤ d_b) or where B = d_b (two closed-form kinks): A is a spherical distance (convex)
// and |B'| ≤ q < 1 in the unit cube, so A ± B is unimodal on the window.
struct SpindleDirection {
  double psi0 = 0.0, rho = 0.0, q = 0.0, psi_p = 0.0, r = 0.0;
  double b_plus = 0.0, f_plus = 0.0, b_minus = 0.0, f_minus = 0.0;

  double angle(double delta) const { return std::acos(std::clamp(rho * std::cos(delta), -1.0, 1.0)); }
  double offset(double delta) const { return q * std::cos(delta + psi0 - psi_p); }

  void prepare() {
    const auto [dp, fp] = minimise([&](double x) { return angle(x) + offset(x); }, r);
    const auto [dm, fm] = minimise([&](double x) { return angle(x) - offset(x); }, r);
    b_plus = offset(dp), f_plus = fp, b_minus = offset(dm), f_minus = fm;
  }
  /// min(dist, r).
  double distance(double db) const {
    double best = r;
    if (b_plus >= db) best = std::min(best, f_plus - db);
    if (b_minus <= db) best = std::min(best, f_minus + db);
    if (q > 0.0 && std::abs(db) <= q) {
      const double c = std::acos(std::clamp(db / q, -1.0, 1.0));
      for (const double sign : {1.0, -1.0}) {
        const double delta = std::remainder(psi_p + sign * c - psi0, 2.0 * M_PI);
        if (std::abs(delta) < r) best = std::min(best, angle(delta));
      }
    }
    return best;
  }
};
}  // namespace

PlaneSpace::PlaneSpace(const PlaneSpaceOptions& options) : options_(options) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(options.theta_step_deg) || !positive(options.phi_step_deg) ||
      !positive(options.d_step) || !positive(options.d_max) ||
      !positive(options.influence_radius) || options.theta_step_deg > 180.0 ||
      options.phi_step_deg > 90.0) {
    throw Error(ErrorCode::InvalidArgument,
                "plane space: steps, d_max and influence radius must be positive and finite "
                "(θ step ≤ 180°, φ step ≤ 90°)");
  }
  num_theta_ = std::max(1, static_cast<int>(std::lround(360.0 / options.theta_step_deg)));
  num_phi_ = static_cast<int>(std::lround(180.0 / options.phi_step_deg)) + 1;
  num_d_ = static_cast<int>(std::ceil(options.d_max / options.d_step - 1e-9)) + 1;
  normals_.resize(static_cast<std::size_t>(num_theta_) * num_phi_);
  for (int p = 0; p < num_phi_; ++p) {
    for (int t = 0; t < num_theta_; ++t) {
      const PlaneSpaceCoordinates c = coordinates(index(t, p, 0));
      Eigen::Vector3d n = normal_from_angles(c.theta, c.phi);
      // The poles exactly: every θ of a pole row is the same plane.
      if (p == 0) n = -Eigen::Vector3d::UnitZ();
      if (p == num_phi_ - 1 && std::abs(c.phi - 0.5 * M_PI) < 1e-9) n = Eigen::Vector3d::UnitZ();
      normals_[static_cast<std::size_t>(p) * num_theta_ + t] = n;
    }
  }
}

void PlaneSpace::unpack(std::int32_t bin, int& theta_i, int& phi_i, int& d_i) const {
  d_i = bin % num_d_;
  const int dir = bin / num_d_;
  theta_i = dir % num_theta_;
  phi_i = dir / num_theta_;
}

PlaneSpaceCoordinates PlaneSpace::coordinates(std::int32_t bin) const {
  int t, p, d;
  unpack(bin, t, p, d);
  PlaneSpaceCoordinates c;
  c.theta = t * options_.theta_step_deg * kDeg;
  c.phi = std::min(-0.5 * M_PI + p * options_.phi_step_deg * kDeg, 0.5 * M_PI);
  c.d = d * options_.d_step;
  return c;
}

SpacePlane PlaneSpace::plane(std::int32_t bin) const {
  int t, p, d;
  unpack(bin, t, p, d);
  return {normals_[static_cast<std::size_t>(p) * num_theta_ + t], d * options_.d_step};
}

std::vector<BinCoverage> PlaneSpace::coverage(const Feature& f) const {
  const double r = options_.influence_radius;
  std::vector<BinCoverage> out;
  const Eigen::Vector3d axis = f.form == FeatureForm::Spindle ? f.axis_direction()
                                                              : Eigen::Vector3d::Zero();
  const Eigen::Vector3d mid = f.axis_midpoint();
  const double p_perp = (mid - mid.dot(axis) * axis).norm();
  // The spindle's frame, as in feature_distance (u, v ⊥ axis).
  const Eigen::Vector3d su = f.form == FeatureForm::Spindle ? axis.unitOrthogonal()
                                                            : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d sv = axis.cross(su);
  SpindleDirection sd;
  sd.r = r;
  sd.q = std::hypot(mid.dot(su), mid.dot(sv));
  sd.psi_p = std::atan2(mid.dot(sv), mid.dot(su));
  for (int p = 0; p < num_phi_; ++p) {
    for (int t = 0; t < num_theta_; ++t) {
      const Eigen::Vector3d& n = normals_[static_cast<std::size_t>(p) * num_theta_ + t];
      // Lower bound of the angular term, independent of d.
      double lb;
      if (f.form == FeatureForm::Spindle) {
        lb = std::asin(std::min(1.0, std::abs(axis.dot(n))));
      } else {
        lb = std::acos(std::min(1.0, std::abs(f.normal.dot(n))));
      }
      if (lb >= r) continue;
      Eigen::Vector3d n0 = Eigen::Vector3d::Zero();
      bool prepared = false;
      if (f.form == FeatureForm::Spindle) {
        n0 = n - n.dot(axis) * axis;
        n0 = n0.norm() > 1e-12 ? n0.normalized() : n0;
        sd.rho = std::hypot(n.dot(su), n.dot(sv));
        sd.psi0 = std::atan2(n.dot(sv), n.dot(su));
      }
      for (int k = 0; k < num_d_; ++k) {
        const double db = k * options_.d_step;
        // Cheap lower bounds of the linear term.
        if (f.form == FeatureForm::Point &&
            std::min(std::abs(f.d - db), std::abs(f.d + db)) >= r) {
          continue;
        }
        // Spindle: the angle is at least lb and moving the normal by at most r shifts the
        // plane through the axis midpoint by at most p_perp · r.
        if (f.form == FeatureForm::Spindle &&
            lb + std::max(0.0, std::abs(n0.dot(mid) - db) - p_perp * r) >= r) {
          continue;
        }
        double dist;
        if (f.form == FeatureForm::Spindle) {
          if (!prepared) sd.prepare(), prepared = true;
          dist = sd.distance(db);
        } else {
          dist = feature_distance(f, {n, db});
        }
        if (dist < r) {
          out.push_back({index(t, p, k), static_cast<float>(1.0 - dist / r)});
        }
      }
    }
  }
  return out;
}

}  // namespace planar_sections
