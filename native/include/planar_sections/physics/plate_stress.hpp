// SPDX-License-Identifier: GPL-3.0-or-later
// Within-plate analysis (thesis Appendix A.2, Section 5.4): cross-sectional structural analysis.
// Each plate is cut by straight cross-sections, sampled along the four in-plate directions
// (1,−1), (1,0), (1,1), (0,1) at a regular spacing, and fanned around every joint (slit end),
// where plates break (Figure 5.24). A cross-section is one chord of the plate's filled outline
// (holes count: a line crossing a hole gives two chords). The chord divides the plate; S+ is the
// part of the plate on the chord's positive side that is connected to the chord (found on the
// plate's triangulated fill, each triangle clipped by the line). Its moment about the chord's
// centre p (Eq. A.5)
//     τ+ = (p_cg+ − p) × m+ g + Σ_{i∈K+} (q_i − p) × f_i + τ_i
// (the thesis writes the cross products as f × r; with the joint couples τ_i added, r × f is the
// consistent order: the moments of S+ and S− then cancel, Eq. A.4)
// sums the plate's own weight on that side and every joint, contact and load force there.
// Beam theory: the chord is projected perpendicular to the approximate medial axis (whose
// tangent makes equal angles with the outline normals at the two chord ends), giving length l
// along direction v; Z_v = t² l / 6 and Z_n = l² t / 6, σ_v = |τ+·v| / Z_v, σ_n = |τ+·n| / Z_n,
// and the stress is max(σ_v, σ_n), compared with the material's limit.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "planar_sections/physics/equilibrium.hpp"
#include "planar_sections/physics/plate_assembly.hpp"

namespace planar_sections {

/// A force (and couple) acting on a plate at a point: the joints, contacts and loads of A.2.
struct ForcePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// Every plate's force points from an equilibrium solution (joints: a gets +, b gets −).
std::vector<std::vector<ForcePoint>> plate_force_points(const PlateAssembly& assembly,
                                                        const EquilibriumResult& equilibrium);

enum class CrossSectionKind { Regular, Joint };

struct CrossSection {
  int plate = -1;
  CrossSectionKind kind = CrossSectionKind::Regular;
  int joint = -1;                       // the joint it is fanned around (kind Joint)
  Eigen::Vector2d end0 = Eigen::Vector2d::Zero(), end1 = Eigen::Vector2d::Zero();  // plate frame
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();      // world
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double length = 0.0;                  // l: projected perpendicular to the medial axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // v, in the plate, along the projected chord
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // τ+
  double mass_positive = 0.0;           // m+
  double stress_v = 0.0, stress_n = 0.0, stress = 0.0;  // Pa
  double ratio = 0.0;                   // stress / material limit
};

struct StressOptions {
  double spacing = 0.0;     // m between parallel cross-sections; 0: 1/40 of each plate's size
  int fan_count = 12;       // directions of the fan around each joint (over 180°)
  double fan_offset = 0.0;  // m, the fan lines pass this far from the joint; 0: the thickness
  double keep_ratio = 0.2;  // cross-sections at or above this ratio are returned (1/5: 5.4)
  double min_length = 0.0;  // m: shorter chords are skipped (slivers where outlines nearly touch)
};

struct PlateStress {
  double max_stress = 0.0;  // Pa
  double max_ratio = 0.0;
  int num_cross_sections = 0;
  CrossSection worst;       // the cross-section of the maximum
};

struct StressResult {
  std::vector<PlateStress> plates;
  std::vector<CrossSection> cross_sections;  // ratio ≥ keep_ratio, every plate
  double max_ratio = 0.0;
  int worst_plate = -1;
  double seconds = 0.0;
};

/// Throws Error(InvalidArgument) when the equilibrium is not stable (nothing to analyse) or the
/// options are invalid.
StressResult analyse_stress(const PlateAssembly& assembly, const EquilibriumResult& equilibrium,
                            const StressOptions& options = {});

/// The cross-section of plate `plate` along the chord of the line through `point` (plate frame)
/// with direction `direction` that contains `point` (or is nearest to it). Throws
/// Error(InvalidArgument) when the line misses the plate.
CrossSection evaluate_cross_section(const PlateAssembly& assembly,
                                    const EquilibriumResult& equilibrium, int plate,
                                    const Eigen::Vector2d& point, const Eigen::Vector2d& direction);

}  // namespace planar_sections
