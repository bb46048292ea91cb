// SPDX-License-Identifier: GPL-3.0-or-later
// A planar section assembly as the physical simulation sees it (thesis Section 5.4, Appendix A):
// rigid plates (the sections, with their filled outlines and holes) of one sheet material,
// joints where two plates meet, ground contacts, gravity and external point loads. SI units:
// metres, kilograms, newtons (callers convert scene units first).
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "planar_sections/physics/material.hpp"
#include "planar_sections/sections/section.hpp"

namespace planar_sections {

/// A force applied at a point of a plate (e.g. a weight of m kg: force = m * gravity).
struct PointLoad {
  int plate = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

/// Two plates held together where their planes' line runs inside both outlines. The joint
/// point is the middle of the shared segment, where the two slits (each half the segment, cut
/// from opposite ends, thesis 3.1.6) end: Appendix A.1 puts the joint at the slit end.
struct PlateJoint {
  int a = -1, b = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // along the shared segment
  double length = 0.0;                                   // of the shared segment
};

/// A point of a plate's outline resting on the ground (it can push, never pull).
struct GroundContact {
  int plate = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// Area, mass and centre of gravity of a plate (outline minus holes, times thickness × density).
struct PlateMass {
  double area = 0.0;
  double mass = 0.0;
  Eigen::Vector2d centroid_2d = Eigen::Vector2d::Zero();  // in the plate's frame
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();     // world
};

struct PlateAssembly {
  std::vector<Section> plates;  // each needs its fill (build with build_solid = true)
  Material material;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // m/s²; "down" is its direction
  double ground_height = 0.0;   // height (along -gravity) of the ground plane
  std::vector<PointLoad> loads;
  std::vector<PlateJoint> joints;
  std::vector<GroundContact> contacts;
};

struct PlateAssemblyOptions {
  /// Height of the ground along -gravity; NaN: the lowest point of all plates.
  double ground_height = std::numeric_limits<double>::quiet_NaN();
  /// Outline points within this distance (m) of the ground touch it.
  double contact_tolerance = 1e-4;
  /// Shared segments shorter than this (m) make no joint.
  double min_joint_length = 1e-4;
};

PlateMass plate_mass(const Section& plate, const Material& material);

/// Joints of every intersecting pair (uses assembly/section_intersection.hpp), one per shared
/// segment.
std::vector<PlateJoint> find_joints(const std::vector<Section>& plates, double min_joint_length);

/// Ground contacts: every run of consecutive outline vertices within `tolerance` of the ground
/// contributes its two end vertices (one vertex if the run has one): a plate standing on an
/// edge touches along a segment, and its ends are what the support needs.
std::vector<GroundContact> find_ground_contacts(const std::vector<Section>& plates,
                                                const Eigen::Vector3d& up, double ground_height,
                                                double tolerance);

/// The assembly of `plates` with joints and contacts found; loads are validated (plate index,
/// finite values). Throws Error(InvalidArgument) for bad input (no plates, a plate without a
/// fill, a bad material, zero gravity, a load on a missing plate).
PlateAssembly make_assembly(std::vector<Section> plates, const Material& material,
                            std::vector<PointLoad> loads, const PlateAssemblyOptions& options = {},
                            const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81));

}  // namespace planar_sections
