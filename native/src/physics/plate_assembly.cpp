// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/physics/plate_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "planar_sections/assembly/section_intersection.hpp"
#include "planar_sections/errors.hpp"

namespace planar_sections {

PlateMass plate_mass(const Section& plate, const Material& material) {
  PlateMass m;
  const auto& V = plate.fill.vertices;
  const auto& T = plate.fill.triangles;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < T.rows(); ++i) {
    const Eigen::Vector2d a = V.row(T(i, 0)), b = V.row(T(i, 1)), c = V.row(T(i, 2));
    const Eigen::Vector2d ab = b - a, ac = c - a;
    const double area = 0.5 * std::abs(ab.x() * ac.y() - ab.y() * ac.x());
    m.area += area;
    moment += area * (a + b + c) / 3.0;
  }
  if (m.area > 0.0) m.centroid_2d = moment / m.area;
  m.mass = m.area * material.thickness * material.density;
  m.centroid = plate.plane.to_world(m.centroid_2d);
  return m;
}

std::vector<PlateJoint> find_joints(const std::vector<Section>& plates, double min_joint_length) {
  IntersectionOptions options;
  options.min_length = std::max(min_joint_length, 0.0);
  std::vector<PlateJoint> joints;
  for (const SectionIntersection& x : section_intersections(plates, options)) {
    for (const SharedSegment& s : x.segments) {
      PlateJoint j;
      j.a = x.a;
      j.b = x.b;
      j.point = 0.5 * (s.p0 + s.p1);
      j.length = (s.p1 - s.p0).norm();
      j.direction = j.length > 0.0 ? Eigen::Vector3d((s.p1 - s.p0) / j.length) : x.line.direction;
      joints.push_back(j);
    }
  }
  return joints;
}

std::vector<GroundContact> find_ground_contacts(const std::vector<Section>& plates,
                                                const Eigen::Vector3d& up, double ground_height,
                                                double tolerance) {
  std::vector<GroundContact> contacts;
  for (int p = 0; p < static_cast<int>(plates.size()); ++p) {
    const Section& s = plates[p];
    for (const Contour& c : s.contours) {
      const Eigen::Index n = c.points.rows();
      if (n == 0) continue;
      std::vector<char> on(n);
      for (Eigen::Index i = 0; i < n; ++i)
        on[i] = s.plane.to_world(c.points.row(i).transpose()).dot(up) - ground_height <= tolerance;
      const bool all = std::all_of(on.begin(), on.end(), [](char v) { return v != 0; });
      auto world = [&](Eigen::Index i) { return s.plane.to_world(c.points.row(i % n).transpose()); };
      if (all) {  // a plate lying flat on the ground: every vertex supports it
        for (Eigen::Index i = 0; i < n; ++i) contacts.push_back({p, world(i)});
        continue;
      }
      for (Eigen::Index i = 0; i < n; ++i) {
        if (!on[i] || on[(i + n - 1) % n]) continue;  // i starts a run
        Eigen::Index j = i;
        while (on[(j + 1) % n]) ++j;
        contacts.push_back({p, world(i)});
        if (j != i) contacts.push_back({p, world(j)});
      }
    }
  }
  return contacts;
}

PlateAssembly make_assembly(std::vector<Section> plates, const Material& material,
                            std::vector<PointLoad> loads, const PlateAssemblyOptions& options,
                            const Eigen::Vector3d& gravity) {
  validate_material(material);
  if (plates.empty()) throw Error(ErrorCode::InvalidArgument, "an assembly needs at least one plate");
  if (!gravity.allFinite() || gravity.norm() <= 0.0)
    throw Error(ErrorCode::InvalidArgument, "gravity must be a finite, non-zero vector");
  for (std::size_t i = 0; i < plates.size(); ++i)
    if (!plates[i].empty() && plates[i].fill.triangles.rows() == 0)
      throw Error(ErrorCode::InvalidArgument,
                  "plate " + std::to_string(i) + " has no triangulated fill (build it with a solid)");
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const PointLoad& l = loads[i];
    if (l.plate < 0 || l.plate >= static_cast<int>(plates.size()))
      throw Error(ErrorCode::InvalidArgument, "load " + std::to_string(i) + " is on plate " +
                                                  std::to_string(l.plate) + ", which does not exist");
    if (!l.point.allFinite() || !l.force.allFinite())
      throw Error(ErrorCode::InvalidArgument, "load " + std::to_string(i) + " is not finite");
  }
  if (!(options.contact_tolerance >= 0.0))
    throw Error(ErrorCode::InvalidArgument, "contact tolerance must be >= 0");
  const Eigen::Vector3d up = -gravity.normalized();
  double ground = options.ground_height;
  if (std::isnan(ground)) {
    ground = std::numeric_limits<double>::infinity();
    for (const Section& s : plates)
      for (const Contour& c : s.contours)
        for (Eigen::Index i = 0; i < c.points.rows(); ++i)
          ground = std::min(ground, s.plane.to_world(c.points.row(i).transpose()).dot(up));
    if (!std::isfinite(ground)) ground = 0.0;
  }
  PlateAssembly a;
  a.material = material;
  a.gravity = gravity;
  a.ground_height = ground;
  a.joints = find_joints(plates, options.min_joint_length);
  a.contacts = find_ground_contacts(plates, up, ground, options.contact_tolerance);
  a.plates = std::move(plates);
  a.loads = std::move(loads);
  return a;
}

}  // namespace planar_sections
