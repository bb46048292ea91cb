// SPDX-License-Identifier: GPL-3.0-or-later
// Scanimations, or "space-multiplexed surfaces" (thesis Section 7.4): n surfaces of an animation
// interleaved as n·m planar sections in one stationary object, which a slotted viewing apparatus
// makes appear to move.
//
// Section k = n·j + i shows animation frame i (0 ≤ i < n), slice j (0 ≤ j < m).
//  * Linear: along the slicing axis the model is scaled to [0, 1] and cut into n·m slabs of
//    thickness 1/(nm); slab k starts at (nj+i)/(nm) (the thesis's plane position) and the
//    section is cut through its middle, so the sections of one frame are 1/m apart centre to
//    centre and neighbouring sections touch.
//  * Radial: section k is the half-plane at angle 360°·(nj+i)/(nm) about the axis. Neighbours
//    would overlap near the axis, so each half-plane starts at the hub radius t·nm/(2π), where
//    sections of thickness t stop overlapping (they are glued around a hub of that radius).
#pragma once

#include <optional>
#include <vector>

#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/planes/plane.hpp"
#include "planar_sections/sections/section.hpp"
#include "planar_sections/sections/slicer.hpp"

namespace planar_sections {

enum class ScanimationArrangement { Linear, Radial };

struct ScanimationOptions {
  int frames = 0;  ///< n ≥ 1: surfaces (animation frames) in the sequence
  int slices = 0;  ///< m ≥ 1: sections per frame
  ScanimationArrangement arrangement = ScanimationArrangement::Linear;
  int axis = 0;    ///< 0 = X, 1 = Y, 2 = Z: slicing axis (linear) or rotation axis (radial)
  /// Radial: point the axis passes through (default: centre of the bounds).
  std::optional<Eigen::Vector3d> center;
  /// Radial: section thickness in model units; 0 = the spacing between neighbours at a quarter
  /// of the largest radius, 2π(R/4)/(nm), so the hub radius is R/4. Linear sections are always
  /// 1/(nm) of the extent thick.
  double radial_thickness = 0.0;
};

struct ScanimationSlot {
  int index = 0;    ///< k = n·j + i
  int frame = 0;    ///< i
  int slice = 0;    ///< j
  /// (nj+i)/(nm): the slab's start along the axis in [0, 1] (linear) or the fraction of a full
  /// turn (radial).
  double position = 0.0;
  /// Linear: the normal is the axis, the origin at the slab's middle. Radial: the plane contains
  /// the axis; x_axis points outward along the kept half, y_axis along the axis.
  Plane plane;
};

struct ScanimationLayout {
  ScanimationOptions options;
  std::vector<ScanimationSlot> slots;  ///< n·m, by index k
  double thickness = 0.0;   ///< every section's thickness (model units)
  double axis_min = 0.0;    ///< linear: the model's extent along the axis; radial: along it too
  double axis_max = 0.0;
  double slab_width = 0.0;  ///< linear: (axis_max − axis_min)/(nm)
  double angle_step = 0.0;  ///< radial: 2π/(nm) radians
  double hub_radius = 0.0;  ///< radial: sections keep local x ≥ hub_radius
  double radius = 0.0;      ///< radial: largest distance of the bounds from the axis
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< radial: point on the axis
};

/// The n·m planes for a model whose (union over frames) bounding box is `bounds`.
/// Throws Error(InvalidArgument) for n or m < 1, an axis outside 0–2, a negative or non-finite
/// thickness, or bounds with no extent along (linear) or around (radial) the axis.
ScanimationLayout scanimation_layout(const ScanimationOptions& options, const Bounds& bounds);

/// The sections of frame `frame` of the layout cut from `mesh` (that frame's surface, world
/// space), in slot order j = 0..m−1; radial sections are clipped to their half-plane beyond
/// the hub. `options.thickness` is replaced by the layout's. Empty sections are kept (they show
/// where the surface does not reach).
std::vector<Section> scanimation_frame_sections(const ScanimationLayout& layout, int frame,
                                                const Mesh& mesh, SliceOptions options);

}  // namespace planar_sections
