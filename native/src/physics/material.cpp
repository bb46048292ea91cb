// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/physics/material.hpp"

#include <cmath>

#include "planar_sections/errors.hpp"

namespace planar_sections {

namespace {

// Typical values, deliberately at the low (safe) end of the published ranges; see docs/physics.md.
const std::vector<Material>& presets() {
  static const std::vector<Material> list = {
      {"acrylic", 65e6, 1190.0, 0.003175},        // cast PMMA: tensile strength 55–75 MPa
      {"birch_plywood", 40e6, 680.0, 0.003175},   // thin birch ply: bending strength 40–60 MPa
      {"mdf", 20e6, 750.0, 0.003},                // EN 622-5 MDF: bending strength >= 20 MPa
      {"cardboard", 5e6, 700.0, 0.002},           // greyboard / chipboard: 4–8 MPa
  };
  return list;
}

}  // namespace

Material material_preset(const std::string& name) {
  for (const Material& m : presets())
    if (m.name == name) return m;
  std::string known;
  for (const Material& m : presets()) known += (known.empty() ? "" : ", ") + m.name;
  throw Error(ErrorCode::InvalidArgument, "unknown material '" + name + "' (known: " + known + ")");
}

std::vector<std::string> material_preset_names() {
  std::vector<std::string> names;
  for (const Material& m : presets()) names.push_back(m.name);
  return names;
}

void validate_material(const Material& m) {
  auto check = [&](double v, const char* what) {
    if (!std::isfinite(v) || v <= 0.0)
      throw Error(ErrorCode::InvalidArgument,
                  std::string("material ") + what + " must be a positive number");
  };
  check(m.limit_stress, "limit stress");
  check(m.density, "density");
  check(m.thickness, "thickness");
}

}  // namespace planar_sections
