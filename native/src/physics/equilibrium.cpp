// SPDX-License-Identifier: GPL-3.0-or-later
// Appendix A.1 (inter-plate analysis); see equilibrium.hpp.
#include "planar_sections/physics/equilibrium.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

using Mat36 = Eigen::Matrix<double, 3, 6>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

/// Displacement of point p of a plate with centre cg under (u, θ): d = u + θ × (p − cg) = J x.
Mat36 point_jacobian(const Eigen::Vector3d& p, const Eigen::Vector3d& cg) {
  Mat36 j;
  j.leftCols<3>().setIdentity();
  j.rightCols<3>() = -skew(p - cg);
  return j;
}

struct Dsu {
  std::vector<int> parent;
  explicit Dsu(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Convex hull, counter-clockwise (Andrew's monotone chain); collinear points dropped.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/// Signed distance of p inside the CCW convex polygon (> 0 inside), −inf for a degenerate one.
double inside_distance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  if (hull.size() < 3) return -std::numeric_limits<double>::infinity();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = b - a;
    const double len = e.norm();
    if (len <= 0.0) continue;
    d = std::min(d, (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x())) / len);
  }
  return d;
}

}  // namespace

EquilibriumResult solve_equilibrium(const PlateAssembly& a, const EquilibriumOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  validate_material(a.material);
  const int n = static_cast<int>(a.plates.size());
  if (n == 0) throw Error(ErrorCode::InvalidArgument, "an assembly needs at least one plate");
  if (!a.gravity.allFinite() || a.gravity.norm() <= 0.0)
    throw Error(ErrorCode::InvalidArgument, "gravity must be a finite, non-zero vector");
  auto check_plate = [n](int p, const std::string& what) {
    if (p < 0 || p >= n)
      throw Error(ErrorCode::InvalidArgument, what + " refers to plate " + std::to_string(p) +
                                                  ", which does not exist");
  };
  for (const PlateJoint& j : a.joints) {
    check_plate(j.a, "a joint");
    check_plate(j.b, "a joint");
    if (j.a == j.b) throw Error(ErrorCode::InvalidArgument, "a joint joins a plate to itself");
    if (!j.point.allFinite()) throw Error(ErrorCode::InvalidArgument, "a joint point is not finite");
  }
  for (const GroundContact& c : a.contacts) check_plate(c.plate, "a contact");
  for (const PointLoad& l : a.loads) {
    check_plate(l.plate, "a load");
    if (!l.point.allFinite() || !l.force.allFinite())
      throw Error(ErrorCode::InvalidArgument, "a load is not finite");
  }

  EquilibriumResult r;
  r.plates.reserve(n);
  for (const Section& s : a.plates) r.plates.push_back(plate_mass(s, a.material));
  const Eigen::Vector3d up = -a.gravity.normalized();
  const double g = a.gravity.norm();
  // A horizontal frame for the stability test.
  Eigen::Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);

  // --- geometric stability per connected group (thesis 5.5.1) -------------------------------
  Dsu dsu(n);
  for (const PlateJoint& j : a.joints) dsu.unite(j.a, j.b);
  std::vector<double> weight(n, 0.0);
  std::vector<Eigen::Vector3d> moment(n, Eigen::Vector3d::Zero());
  std::vector<std::vector<Eigen::Vector2d>> support(n);
  double total_weight = 0.0;
  Eigen::Vector3d total_moment = Eigen::Vector3d::Zero();
  for (int p = 0; p < n; ++p) {
    const double w = r.plates[p].mass * g;
    weight[dsu.find(p)] += w;
    moment[dsu.find(p)] += w * r.plates[p].centroid;
  }
  for (const PointLoad& l : a.loads) {
    const double w = -l.force.dot(up);  // its downward part acts as a weight
    weight[dsu.find(l.plate)] += w;
    moment[dsu.find(l.plate)] += w * l.point;
  }
  for (const GroundContact& c : a.contacts)
    support[dsu.find(c.plate)].push_back({c.point.dot(e1), c.point.dot(e2)});
  for (int p = 0; p < n; ++p) {
    if (dsu.find(p) != p) continue;
    total_weight += weight[p];
    total_moment += moment[p];
  }
  if (total_weight > 0.0) r.center_of_mass = total_moment / total_weight;
  std::vector<char> group_floats(n, 0), group_tips(n, 0);
  for (int p = 0; p < n; ++p) {
    if (dsu.find(p) != p || weight[p] <= 0.0) continue;
    if (support[p].empty()) {
      group_floats[p] = 1;
      continue;
    }
    const Eigen::Vector3d com = moment[p] / weight[p];
    const double inside = inside_distance(convex_hull(support[p]), {com.dot(e1), com.dot(e2)});
    if (!(inside > options.stability_margin)) group_tips[p] = 1;
  }
  for (int p = 0; p < n; ++p) {
    if (group_floats[dsu.find(p)]) r.floating.push_back(p);
    if (group_tips[dsu.find(p)]) r.tipping.push_back(p);
  }
  if (!r.floating.empty() || !r.tipping.empty()) {
    if (!r.floating.empty())
      r.problem = std::to_string(r.floating.size()) +
                  " plate(s) not connected to any plate touching the ground (floating)";
    if (!r.tipping.empty())
      r.problem += std::string(r.problem.empty() ? "" : "; ") +
                   "the centre of mass of " + std::to_string(r.tipping.size()) +
                   " plate(s) lies outside their ground support: the model falls over";
    r.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return r;
  }

  // --- energy: E(x) = ½ xᵀ H x − bᵀ x, x = (u_p, θ_p) per plate -----------------------------
  const double k = 1.0;  // penalty stiffness; the forces do not depend on its scale
  const double kt = k * options.tangential_stiffness;
  const int dofs = 6 * n;
  std::vector<Eigen::Triplet<double>> fixed;
  auto add_block = [](std::vector<Eigen::Triplet<double>>& t, int i, int j, const Mat6& m) {
    for (int r6 = 0; r6 < 6; ++r6)
      for (int c6 = 0; c6 < 6; ++c6)
        if (m(r6, c6) != 0.0) t.emplace_back(6 * i + r6, 6 * j + c6, m(r6, c6));
  };
  Eigen::VectorXd b = Eigen::VectorXd::Zero(dofs);
  for (int p = 0; p < n; ++p) b.segment<3>(6 * p) += r.plates[p].mass * a.gravity;
  for (const PointLoad& l : a.loads)
    b.segment<6>(6 * l.plate) += point_jacobian(l.point, r.plates[l.plate].centroid).transpose() * l.force;
  std::vector<Mat36> ja(a.joints.size()), jb(a.joints.size());
  std::vector<double> kr(a.joints.size());
  double size = 0.0;
  for (const PlateMass& m : r.plates) size = std::max(size, (m.centroid - r.center_of_mass).norm());
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    const PlateJoint& j = a.joints[i];
    ja[i] = point_jacobian(j.point, r.plates[j.a].centroid);
    jb[i] = point_jacobian(j.point, r.plates[j.b].centroid);
    const double len = std::max(j.length, a.material.thickness);
    kr[i] = k * len * len;  // a line joint of this length resists rotation like its end springs
    Mat6 rot = Mat6::Zero();
    rot.bottomRightCorner<3, 3>().setIdentity();
    add_block(fixed, j.a, j.a, k * ja[i].transpose() * ja[i] + kr[i] * rot);
    add_block(fixed, j.b, j.b, k * jb[i].transpose() * jb[i] + kr[i] * rot);
    add_block(fixed, j.a, j.b, -k * ja[i].transpose() * jb[i] - kr[i] * rot);
    add_block(fixed, j.b, j.a, -k * jb[i].transpose() * ja[i] - kr[i] * rot);
  }
  std::vector<Mat36> jc(a.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i)
    jc[i] = point_jacobian(a.contacts[i].point, r.plates[a.contacts[i].plate].centroid);
  const Eigen::Matrix3d nn = up * up.transpose();
  const Eigen::Matrix3d tangential = Eigen::Matrix3d::Identity() - nn;
  const Eigen::Matrix3d contact_k = k * nn + kt * tangential;
  const double regularisation = 1e-12 * k * std::max(1.0, size * size);

  std::vector<char> active(a.contacts.size(), 1);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(dofs);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool pattern_known = false;
  for (r.iterations = 1; r.iterations <= options.max_iterations; ++r.iterations) {
    std::vector<Eigen::Triplet<double>> t = fixed;
    for (std::size_t i = 0; i < a.contacts.size(); ++i)
      if (active[i]) add_block(t, a.contacts[i].plate, a.contacts[i].plate,
                               jc[i].transpose() * contact_k * jc[i]);
    for (int d = 0; d < dofs; ++d) t.emplace_back(d, d, regularisation);
    Eigen::SparseMatrix<double> h(dofs, dofs);
    h.setFromTriplets(t.begin(), t.end());
    if (!pattern_known) {
      solver.analyzePattern(h);
      pattern_known = true;
    }
    solver.factorize(h);
    if (solver.info() != Eigen::Success)
      throw Error(ErrorCode::InvalidArgument, "the equilibrium system could not be factorised");
    // Newton step from x on the current piece of the energy: x ← x − H⁻¹ (H x − b).
    x -= solver.solve(h * x - b);
    double scale = 0.0;
    std::vector<double> gap(a.contacts.size());
    for (std::size_t i = 0; i < a.contacts.size(); ++i) {
      gap[i] = up.dot(jc[i] * x.segment<6>(6 * a.contacts[i].plate));
      scale = std::max(scale, std::abs(gap[i]));
    }
    const double tol = 1e-9 * scale;
    bool changed = false;
    for (std::size_t i = 0; i < a.contacts.size(); ++i) {
      if (active[i] && gap[i] > tol) { active[i] = 0; changed = true; }        // would pull
      else if (!active[i] && gap[i] < -tol) { active[i] = 1; changed = true; }  // penetrates
    }
    if (!changed) {
      r.converged = true;
      break;
    }
    pattern_known = false;  // the sparsity pattern may have changed
  }
  r.iterations = std::min(r.iterations, options.max_iterations);

  // --- constraint forces ----------------------------------------------------------------------
  r.joints.resize(a.joints.size());
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    const PlateJoint& j = a.joints[i];
    const Vec6 xa = x.segment<6>(6 * j.a), xb = x.segment<6>(6 * j.b);
    r.joints[i].force = -k * (ja[i] * xa - jb[i] * xb);
    r.joints[i].torque = -kr[i] * (xa.tail<3>() - xb.tail<3>());
  }
  r.contacts.resize(a.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    if (!active[i]) continue;
    const Eigen::Vector3d d = jc[i] * x.segment<6>(6 * a.contacts[i].plate);
    r.contacts[i].force = -contact_k * d;
    r.contacts[i].normal = r.contacts[i].force.dot(up);
    r.contacts[i].active = true;
  }

  // --- residual: each plate's balance of forces and moments about its centre ----------------
  std::vector<Vec6> wrench(n, Vec6::Zero());
  auto add = [&](int p, const Eigen::Vector3d& at, const Eigen::Vector3d& f, const Eigen::Vector3d& tq) {
    wrench[p].head<3>() += f;
    wrench[p].tail<3>() += (at - r.plates[p].centroid).cross(f) + tq;
  };
  for (int p = 0; p < n; ++p) add(p, r.plates[p].centroid, r.plates[p].mass * a.gravity, Eigen::Vector3d::Zero());
  for (const PointLoad& l : a.loads) add(l.plate, l.point, l.force, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    add(a.joints[i].a, a.joints[i].point, r.joints[i].force, r.joints[i].torque);
    add(a.joints[i].b, a.joints[i].point, -r.joints[i].force, -r.joints[i].torque);
  }
  for (std::size_t i = 0; i < a.contacts.size(); ++i)
    add(a.contacts[i].plate, a.contacts[i].point, r.contacts[i].force, Eigen::Vector3d::Zero());
  const double force_scale = std::max(total_weight, 1e-300);
  const double torque_scale = force_scale * std::max(size, a.material.thickness);
  for (const Vec6& w : wrench)
    r.residual = std::max({r.residual, w.head<3>().norm() / force_scale, w.tail<3>().norm() / torque_scale});
  r.stable = true;
  r.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace planar_sections
