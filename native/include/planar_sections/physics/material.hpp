// SPDX-License-Identifier: GPL-3.0-or-later
// Sheet materials for the physical simulation (thesis Section 5.4: "the maximum stress of the
// material (MPa), the density (kg/m³), and the material thickness (m)"). SI units throughout.
#pragma once

#include <string>
#include <vector>

namespace planar_sections {

struct Material {
  std::string name;
  double limit_stress = 65e6;   // Pa: the bending stress at which the sheet breaks
  double density = 1190.0;      // kg/m³
  double thickness = 0.003175;  // m
};

/// Presets (typical values; sources in docs/physics.md): "acrylic" (cast PMMA, 1/8"),
/// "birch_plywood" (1/8" laser ply), "mdf" (3 mm), "cardboard" (2 mm greyboard).
/// Throws Error(InvalidArgument) naming the known presets for an unknown name.
Material material_preset(const std::string& name);

std::vector<std::string> material_preset_names();

/// Throws Error(InvalidArgument) unless limit_stress, density and thickness are finite and > 0.
void validate_material(const Material& material);

}  // namespace planar_sections
