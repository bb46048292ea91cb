// SPDX-License-Identifier: GPL-3.0-or-later
// Inter-plate analysis (thesis Appendix A.1): every plate a rigid body moved by a translation u
// and a (small) rotation θ about its centre of gravity; the energy
//     E = − Σ m g·u − Σ f_ex·(q̂_ex − q_ex) + penalties
// is minimised, where the penalties are the joint constraints C1 (relative displacement of the
// joint point, Eq. A.2) and C2 (relative rotation, Eq. A.3) and the ground contacts (no
// penetration; a contact only pushes: one-sided, with a weak tangential spring standing in for
// friction so that the problem is well posed). The energy is piecewise quadratic in (u, θ):
// Newton's method (Eigen sparse LDLᵀ) on it, with the active contact set updated after every
// step, iterates until no contact pulls, no inactive contact penetrates and the gradient
// vanishes. The constraint forces are the penalty forces at the solution.
//
// Before solving, geometric stability is checked (thesis 5.5.1): per connected group of plates,
// the centre of mass (plates and loads) projected on the ground must lie inside the convex hull
// of its ground contacts; a group without contacts floats. Unstable or floating models are
// reported, not solved.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planar_sections/physics/plate_assembly.hpp"

namespace planar_sections {

struct JointForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // on plate a, at the joint point (b: −)
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // couple on plate a (b: −)
};

struct ContactForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // on the plate, from the ground
  double normal = 0.0;                              // ≥ 0: the push along "up"
  bool active = false;                              // touching (pushing) at equilibrium
};

struct EquilibriumOptions {
  int max_iterations = 50;
  double tangential_stiffness = 1e-3;  // relative to the normal contact stiffness
  double stability_margin = 0.0;       // m: the centre of mass must be this far inside
};

struct EquilibriumResult {
  bool stable = false;          // solved: connected, supported, centre of mass inside
  std::string problem;          // why not (empty when stable)
  std::vector<int> floating;    // plates of groups with no ground contact
  std::vector<int> tipping;     // plates of groups whose centre of mass leaves the support
  std::vector<PlateMass> plates;
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // plates and loads (as weights)
  std::vector<JointForce> joints;      // one per assembly joint
  std::vector<ContactForce> contacts;  // one per assembly contact
  int iterations = 0;
  bool converged = false;
  double residual = 0.0;        // max force/torque imbalance of a plate, relative to the weight
  double solve_seconds = 0.0;
};

/// Throws Error(InvalidArgument) for a bad assembly (indices out of range, non-finite values).
EquilibriumResult solve_equilibrium(const PlateAssembly& assembly,
                                    const EquilibriumOptions& options = {});

}  // namespace planar_sections
