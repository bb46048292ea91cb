// SPDX-License-Identifier: GPL-3.0-or-later
// The thin pybind11 layer of Planar Sections (docs/python-api.md): numpy arrays in and out,
// option structs and enums, shape/dtype validation, the GIL released on long work and core
// errors turned into planar_sections._core.Error. No algorithms here.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "planar_sections/errors.hpp"
#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/mesh/mesh_io.hpp"
#include "planar_sections/planes/plane.hpp"
#include "planar_sections/planes/regular_planes.hpp"
#include "planar_sections/sections/section.hpp"
#include "planar_sections/sections/slicer.hpp"
// assembly (issue 4)
#include "planar_sections/assembly/assembly_checks.hpp"
#include "planar_sections/assembly/polygon_booleans.hpp"
#include "planar_sections/assembly/section_intersection.hpp"
#include "planar_sections/assembly/slits.hpp"
// minimal sections (issue 3)
#include "planar_sections/plane_space/minimal_sections.hpp"
#include "planar_sections/scenes/scanimation.hpp"
#include "planar_sections/scenes/polypostor_planes.hpp"
#include "planar_sections/scenes/silhouette.hpp"  // poly-postors (issue 6)
#include "planar_sections/assembly/stability.hpp"
#include "planar_sections/sheets/nest_parts.hpp"
// physics (issue 5)
#include "planar_sections/physics/equilibrium.hpp"
#include "planar_sections/physics/material.hpp"
#include "planar_sections/physics/plate_assembly.hpp"
#include "planar_sections/physics/plate_stress.hpp"

namespace py = pybind11;
using namespace planar_sections;

namespace {

std::string describe(const py::array& a) {
  std::string shape = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    shape += (i ? ", " : "") + std::to_string(a.shape(i));
  }
  if (a.ndim() == 1) shape += ",";
  return std::string(py::str(a.dtype())) + " array of shape " + shape + ")";
}

// Checks dtype, shape (columns) and C-contiguity of an input array; no conversion, no copy.
template <class T>
py::array_t<T> checked(const py::handle& obj, const char* name, py::ssize_t cols) {
  if (!py::isinstance<py::array>(obj)) {
    throw py::type_error(std::string(name) + " must be a numpy array, got " +
                         std::string(py::str(py::type::of(obj).attr("__name__"))));
  }
  auto a = py::reinterpret_borrow<py::array>(obj);
  const char* want = std::is_same_v<T, double> ? "float64" : "int32";
  if (!a.dtype().is(py::dtype::of<T>())) {
    throw py::type_error(std::string(name) + " must be a " + want + " array, got " + describe(a));
  }
  if (a.ndim() != 2 || a.shape(1) != cols) {
    throw py::value_error(std::string(name) + " must have shape (n, " + std::to_string(cols) +
                          "), got " + describe(a));
  }
  if (!(a.flags() & py::array::c_style)) {
    throw py::value_error(std::string(name) + " must be C-contiguous (use numpy.ascontiguousarray)");
  }
  return py::reinterpret_borrow<py::array_t<T>>(a);
}

Eigen::Vector3d vec3(const py::handle& obj, const char* name) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.size() != 3) throw py::value_error(std::string(name) + " must be 3 numbers");
  return {a.data()[0], a.data()[1], a.data()[2]};
}

// A read-only numpy view of an Eigen row-major matrix owned by `owner` (zero-copy).
template <class Matrix>
py::array view(const Matrix& m, py::handle owner) {
  using T = typename Matrix::Scalar;
  py::array_t<T> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())},
                   {static_cast<py::ssize_t>(sizeof(T) * m.cols()), static_cast<py::ssize_t>(sizeof(T))},
                   m.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(a);
}

py::array vec_array(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  std::copy(v.data(), v.data() + 3, a.mutable_data());
  return std::move(a);
}

}  // namespace

// ---- Assembly and fabrication (issue 4: slits, assembly checks, region offsets) ------------
// docs/python-api.md "Assembly". Kept in one function so other blocks stay untouched.
namespace {

Rings rings_arg(const py::handle& obj, const char* name) {
  Rings out;
  for (const auto& r : py::reinterpret_borrow<py::iterable>(obj)) {
    auto a = checked<double>(r, name, 2);
    out.emplace_back(Eigen::Map<const Polygon2>(a.data(), a.shape(0), 2));
  }
  return out;
}

py::list rings_out(const Rings& rings) {
  py::list out;
  for (const Polygon2& r : rings) out.append(py::array(py::cast(r)));
  return out;
}

void bind_assembly(py::module_& m) {
  py::class_<SharedSegment>(m, "SharedSegment", "A piece of two planes' line inside both outlines.")
      .def_property_readonly("start", [](const SharedSegment& s) { return s.range.start; })
      .def_property_readonly("end", [](const SharedSegment& s) { return s.range.end; })
      .def_property_readonly("length", [](const SharedSegment& s) { return s.range.length(); })
      .def_property_readonly("p0", [](const SharedSegment& s) { return vec_array(s.p0); })
      .def_property_readonly("p1", [](const SharedSegment& s) { return vec_array(s.p1); });
  py::class_<SectionIntersection>(m, "SectionIntersection")
      .def_readonly("a", &SectionIntersection::a)
      .def_readonly("b", &SectionIntersection::b)
      .def_readonly("angle", &SectionIntersection::angle)
      .def_property_readonly("point", [](const SectionIntersection& x) { return vec_array(x.line.point); })
      .def_property_readonly("direction", [](const SectionIntersection& x) { return vec_array(x.line.direction); })
      .def_readonly("segments", &SectionIntersection::segments);
  m.def("section_intersections",
        [](const std::vector<Section>& sections, double parallel_tolerance, double min_length) {
          IntersectionOptions o;
          o.parallel_tolerance = parallel_tolerance;
          o.min_length = min_length;
          py::gil_scoped_release release;
          return section_intersections(sections, o);
        },
        py::arg("sections"), py::kw_only(), py::arg("parallel_tolerance") = 1e-6,
        py::arg("min_length") = 1e-9,
        "Every intersecting pair (a < b): the planes' line clipped to both outlines (3.1.6).");

  py::class_<SlitOptions>(m, "SlitOptions")
      .def(py::init<>())
      .def_readwrite("clearance", &SlitOptions::clearance)
      .def_readwrite("orthogonal_tolerance", &SlitOptions::orthogonal_tolerance)
      .def_readwrite("min_angle", &SlitOptions::min_angle)
      .def_readwrite("build_solids", &SlitOptions::build_solids);
  py::class_<Slit>(m, "Slit")
      .def_readonly("joint", &Slit::joint)
      .def_readonly("section", &Slit::section)
      .def_readonly("partner", &Slit::partner)
      .def_property_readonly("mouth", [](const Slit& s) { return py::array(py::cast(Eigen::Vector2d(s.mouth))); })
      .def_property_readonly("end", [](const Slit& s) { return py::array(py::cast(Eigen::Vector2d(s.end))); })
      .def_readonly("width", &Slit::width)
      .def_readonly("depth", &Slit::depth)
      .def_readonly("extension", &Slit::extension)
      .def_property_readonly("rectangle", [](py::object self) { return view(self.cast<const Slit&>().rectangle, self); });
  py::class_<Joint>(m, "Joint")
      .def_readonly("a", &Joint::a)
      .def_readonly("b", &Joint::b)
      .def_property_readonly("p0", [](const Joint& j) { return vec_array(j.p0); })
      .def_property_readonly("p1", [](const Joint& j) { return vec_array(j.p1); })
      .def_property_readonly("direction", [](const Joint& j) { return vec_array(j.direction); })
      .def_readonly("angle", &Joint::angle)
      .def_readonly("loose", &Joint::loose)
      .def_readonly("slit_a", &Joint::slit_a)
      .def_readonly("slit_b", &Joint::slit_b);
  py::class_<SlitResult>(m, "SlitResult")
      .def_readonly("joints", &SlitResult::joints)
      .def_readonly("slits", &SlitResult::slits)
      .def_readonly("parts", &SlitResult::parts)
      .def_readonly("warnings", &SlitResult::warnings);
  m.def("cut_slits",
        [](const std::vector<Section>& sections, const std::vector<double>& thickness,
           const SlitOptions& o) {
          py::gil_scoped_release release;
          return cut_slits(sections, thickness, o);
        },
        py::arg("sections"), py::arg("thickness"), py::arg("options") = SlitOptions(),
        "Slits of every shared segment and the slotted parts (3.1.6, 5.5.2).");

  py::class_<AssemblyOptions>(m, "AssemblyOptions")
      .def(py::init<>())
      .def_readwrite("parallel_tolerance", &AssemblyOptions::parallel_tolerance)
      .def_readwrite("max_cycle_length", &AssemblyOptions::max_cycle_length)
      .def_readwrite("max_cycles", &AssemblyOptions::max_cycles)
      .def_readwrite("root", &AssemblyOptions::root);
  py::class_<AssemblyReport>(m, "AssemblyReport")
      .def_readonly("num_sections", &AssemblyReport::num_sections)
      .def_property_readonly("edges", [](const AssemblyReport& r) {
        py::list out;
        for (const auto& e : r.edges) out.append(py::make_tuple(e.a, e.b, vec_array(e.direction)));
        return out;
      })
      .def_readonly("component", &AssemblyReport::component)
      .def_readonly("num_components", &AssemblyReport::num_components)
      .def_readonly("root", &AssemblyReport::root)
      .def_readonly("unconnected", &AssemblyReport::unconnected)
      .def_readonly("locked_cycles", &AssemblyReport::locked_cycles)
      .def_readonly("cycles_truncated", &AssemblyReport::cycles_truncated)
      .def_readonly("suggested_removals", &AssemblyReport::suggested_removals)
      .def_property_readonly("connected", &AssemblyReport::connected)
      .def_property_readonly("feasible", &AssemblyReport::feasible);
  m.def("check_assembly",
        [](const std::vector<Section>& sections, const AssemblyOptions& o) {
          py::gil_scoped_release release;
          return check_assembly(sections, o);
        },
        py::arg("sections"), py::arg("options") = AssemblyOptions(),
        "Connectedness and locked cycles of the intersection graph (3.1.6, 5.5.1).");

  py::enum_<OffsetJoin>(m, "OffsetJoin")
      .value("ROUND", OffsetJoin::Round)
      .value("MITER", OffsetJoin::Miter)
      .value("SQUARE", OffsetJoin::Square);
  m.def("offset_region",
        [](py::object rings, double delta, OffsetJoin join, double arc_tolerance) {
          Rings in = rings_arg(rings, "ring");
          Rings out;
          {
            py::gil_scoped_release release;
            out = offset_region(in, delta, join, arc_tolerance);
          }
          return rings_out(out);
        },
        py::arg("rings"), py::arg("delta"), py::arg("join") = OffsetJoin::Round,
        py::arg("arc_tolerance") = 0.0,
        "Region (even-odd rings (k,2)) grown by delta: outlines out, holes and slits in (Clipper).");
  m.def("region_difference",
        [](py::object region, py::object cutters) {
          return rings_out(region_difference(rings_arg(region, "ring"), rings_arg(cutters, "cutter")));
        },
        py::arg("region"), py::arg("cutters"));
  m.def("region_union",
        [](py::object region, py::object others) {
          return rings_out(region_union(rings_arg(region, "ring"), rings_arg(others, "ring")));
        },
        py::arg("region"), py::arg("others"));
  m.def("region_intersection",
        [](py::object region, py::object others) {
          return rings_out(region_intersection(rings_arg(region, "ring"), rings_arg(others, "ring")));
        },
        py::arg("region"), py::arg("others"));

  struct Points {  // (k, 3) array of world points
    static py::array of(const std::vector<Eigen::Vector3d>& points) {
      py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t(3)});
      auto w = out.mutable_unchecked<2>();
      for (size_t i = 0; i < points.size(); ++i)
        for (int k = 0; k < 3; ++k) w(i, k) = points[i][k];
      return out;
    }
  };
  py::class_<StabilityReport>(m, "StabilityReport")
      .def_readonly("stable", &StabilityReport::stable)
      .def_readonly("verdict", &StabilityReport::verdict)
      .def_property_readonly("up", [](const StabilityReport& r) { return vec_array(r.up); })
      .def_readonly("ground_height", &StabilityReport::ground_height)
      .def_readonly("mass", &StabilityReport::mass)
      .def_readonly("clamped", &StabilityReport::clamped)
      .def_readonly("below_ground", &StabilityReport::below_ground)
      .def_readonly("total_mass", &StabilityReport::total_mass)
      .def_property_readonly("center_of_mass", [](const StabilityReport& r) { return vec_array(r.center_of_mass); })
      .def_property_readonly("center_on_ground", [](const StabilityReport& r) { return vec_array(r.center_on_ground); })
      .def_property_readonly("contacts", [](const StabilityReport& r) { return Points::of(r.contacts); })
      .def_readonly("contact_section", &StabilityReport::contact_section)
      .def_property_readonly("hull", [](const StabilityReport& r) { return Points::of(r.hull); })
      .def_readonly("margin", &StabilityReport::margin);
  m.def("check_stability",
        [](const std::vector<Section>& sections, const std::vector<double>& thickness,
           py::object up, py::object ground_height, double contact_tolerance, double min_margin) {
          StabilityOptions o;
          if (!up.is_none()) {
            auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(up);
            if (!a || a.size() != 3) throw py::value_error("up must be 3 numbers");
            o.up = Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]);
          }
          if (!ground_height.is_none()) o.ground_height = ground_height.cast<double>();
          o.contact_tolerance = contact_tolerance;
          o.min_margin = min_margin;
          py::gil_scoped_release release;
          return check_stability(sections, thickness, o);
        },
        py::arg("sections"), py::arg("thickness"), py::kw_only(), py::arg("up") = py::none(),
        py::arg("ground_height") = py::none(), py::arg("contact_tolerance") = -1.0,
        py::arg("min_margin") = 0.0,
        "Centre of mass against the hull of the ground contacts, sections clamped at the ground "
        "(None: the lowest point) (3.1.6, 5.5.1).");

  // Nesting of cut-sheet parts (libnest2d), issue 4.
  py::class_<NestOptions>(m, "NestOptions")
      .def(py::init<>())
      .def_readwrite("width", &NestOptions::width)
      .def_readwrite("height", &NestOptions::height)
      .def_readwrite("spacing", &NestOptions::spacing)
      .def_readwrite("rotations", &NestOptions::rotations)
      .def_readwrite("tolerance", &NestOptions::tolerance)
      .def_readwrite("accuracy", &NestOptions::accuracy);
  py::class_<PartPlacement>(m, "PartPlacement")
      .def_readonly("sheet", &PartPlacement::sheet)
      .def_readonly("angle", &PartPlacement::angle)
      .def_property_readonly("translation", [](const PartPlacement& p) {
        return py::array(py::cast(Eigen::Vector2d(p.translation)));
      });
  py::class_<NestResult>(m, "NestResult")
      .def_readonly("num_sheets", &NestResult::num_sheets)
      .def_readonly("placements", &NestResult::placements);
  m.def("nest_parts",
        [](py::object parts, const NestOptions& o) {
          std::vector<Rings> in;
          for (const auto& part : py::reinterpret_borrow<py::iterable>(parts))
            in.push_back(rings_arg(part, "ring"));
          py::gil_scoped_release release;
          return nest_parts(in, o);
        },
        py::arg("parts"), py::arg("options") = NestOptions(),
        "Parts (lists of rings (k,2)) nested onto sheets by libnest2d: sheet point = "
        "R(angle) part point + translation; never overlapping, never outside (5.5, 7.3).");
}

}  // namespace
// ---- end assembly ---------------------------------------------------------------------------

// ---- Automatic minimal planar sections (issue 3: thesis Chapter 4) -------------------------
// docs/python-api.md "Minimal sections" and docs/mps.md. Kept in one function.
namespace {

void bind_mps(py::module_& m) {
  py::enum_<FeatureType>(m, "FeatureType")
      .value("GLOBAL_AXIS", FeatureType::GlobalAxis)
      .value("GLOBAL_PCA", FeatureType::GlobalPca)
      .value("SYMMETRY_PLANE", FeatureType::SymmetryPlane)
      .value("PERPENDICULAR_SUPPORT", FeatureType::PerpendicularSupport)
      .value("SYMMETRIC_SUPPORT", FeatureType::SymmetricSupport)
      .value("SEGMENT_PCA", FeatureType::SegmentPca)
      .value("SYMMETRY_AXIS", FeatureType::SymmetryAxis)
      .value("RIDGE", FeatureType::Ridge);
  py::enum_<FeatureForm>(m, "FeatureForm")
      .value("POINT", FeatureForm::Point)
      .value("CAPSULE", FeatureForm::Capsule)
      .value("SPINDLE", FeatureForm::Spindle);
  py::class_<Feature>(m, "Feature", "A shape feature in normalised (unit-cube) coordinates (4.3).")
      .def_readonly("type", &Feature::type)
      .def_readonly("form", &Feature::form)
      .def_property_readonly("type_name", [](const Feature& f) { return feature_type_name(f.type); })
      .def_property_readonly("form_name", [](const Feature& f) { return feature_form_name(f.form); })
      .def_readonly("weight", &Feature::weight)
      .def_readonly("score", &Feature::score)
      .def_readonly("label", &Feature::label)
      .def_readonly("source", &Feature::source)
      .def_property_readonly("normal", [](const Feature& f) { return vec_array(f.normal); })
      .def_readonly("d", &Feature::d)
      .def_readonly("d_min", &Feature::d_min)
      .def_readonly("d_max", &Feature::d_max)
      .def_property_readonly("axis_start", [](const Feature& f) { return vec_array(f.axis_start); })
      .def_property_readonly("axis_end", [](const Feature& f) { return vec_array(f.axis_end); });
  py::class_<SymmetryPlane>(m, "SymmetryPlane")
      .def_property_readonly("normal", [](const SymmetryPlane& s) { return vec_array(s.plane.normal); })
      .def_property_readonly("d", [](const SymmetryPlane& s) { return s.plane.d; })
      .def_readonly("mean_distance", &SymmetryPlane::mean_distance)
      .def_readonly("score", &SymmetryPlane::score)
      .def_readonly("source", &SymmetryPlane::source);
  py::class_<SymmetryAxis>(m, "SymmetryAxis")
      .def_property_readonly("point", [](const SymmetryAxis& a) { return vec_array(a.point); })
      .def_property_readonly("direction", [](const SymmetryAxis& a) { return vec_array(a.direction); })
      .def_readonly("order", &SymmetryAxis::order)
      .def_readonly("mean_distance", &SymmetryAxis::mean_distance)
      .def_readonly("score", &SymmetryAxis::score)
      .def_readonly("source", &SymmetryAxis::source);
  py::class_<MpsPlane>(m, "MpsPlane", "A chosen plane and why: its bin weight and covered features.")
      .def_readonly("plane", &MpsPlane::plane)
      .def_property_readonly("normal", [](const MpsPlane& p) { return vec_array(p.normalized.normal); })
      .def_property_readonly("d", [](const MpsPlane& p) { return p.normalized.d; })
      .def_property_readonly("theta", [](const MpsPlane& p) { return p.bin.theta; })
      .def_property_readonly("phi", [](const MpsPlane& p) { return p.bin.phi; })
      .def_property_readonly("bin_d", [](const MpsPlane& p) { return p.bin.d; })
      .def_readonly("bin_weight", &MpsPlane::bin_weight)
      .def_property_readonly("covered", [](const MpsPlane& p) {
        py::list out;
        for (const CoveredFeature& c : p.covered) out.append(py::make_tuple(c.feature, c.coverage));
        return out;
      })
      .def_readonly("area", &MpsPlane::area)
      .def_readonly("refined", &MpsPlane::refined)
      .def_readonly("segment", &MpsPlane::segment, "Uncut segment this extra plane is for (-1: none).");
  py::class_<MpsResult>(m, "MpsResult")
      .def_readonly("planes", &MpsResult::planes)
      .def_readonly("features", &MpsResult::features)
      .def_readonly("symmetries", &MpsResult::symmetries)
      .def_readonly("symmetry_axes", &MpsResult::symmetry_axes)
      .def_property_readonly("center", [](const MpsResult& r) { return vec_array(r.normalization.center); })
      .def_property_readonly("scale", [](const MpsResult& r) { return r.normalization.scale; })
      .def_property_readonly("eigenvalues", [](const MpsResult& r) { return vec_array(r.axes.eigenvalues); })
      .def_property_readonly("num_segments", [](const MpsResult& r) { return r.segmentation.num_segments; })
      .def_property_readonly("face_segment", [](const MpsResult& r) {
        py::array_t<int> a(static_cast<py::ssize_t>(r.segmentation.face_segment.size()));
        std::copy(r.segmentation.face_segment.begin(), r.segmentation.face_segment.end(), a.mutable_data());
        return a;
      }, "Segment of each input triangle (-1: none); empty without segments=True.")
      .def_readonly("segmentation_error", &MpsResult::segmentation_error)
      .def_property_readonly("ridges", [](const MpsResult& r) {
        py::list out;
        for (const RidgeCurve& c : r.ridges) {
          py::array_t<double> pts({static_cast<py::ssize_t>(c.points.size()), py::ssize_t(3)});
          auto w = pts.mutable_unchecked<2>();
          for (std::size_t i = 0; i < c.points.size(); ++i)
            for (int k = 0; k < 3; ++k) w(i, k) = c.points[i][k];
          py::dict d;
          d["points"] = pts;
          d["valley"] = c.valley;
          d["length"] = c.length;
          d["strength"] = c.strength;
          out.append(d);
        }
        return out;
      }, "Ridge/valley curves kept (normalised coordinates): points (k,3), valley, length, strength.")
      .def_property_readonly("timings", [](const MpsResult& r) {
        py::dict d;
        d["features"] = r.timings.features_s;
        d["select"] = r.timings.select_s;
        d["refine"] = r.timings.refine_s;
        d["total"] = r.timings.total_s;
        return d;
      })
      .def_property_readonly("weight_map", [](const MpsResult& r) {
        py::array_t<float> a({static_cast<py::ssize_t>(r.map_phi), static_cast<py::ssize_t>(r.map_theta)});
        std::copy(r.weight_map.begin(), r.weight_map.end(), a.mutable_data());
        return a;
      }, "(num_phi, num_theta) float32: max initial bin weight over d; row 0 is φ = −90°.");
  py::class_<Progress, std::shared_ptr<Progress>>(m, "Progress",
      "Progress of a long call (stage, fraction 0–1) and a request to stop it, for a call run "
      "on another thread: cancel() makes it raise Error with code CANCELLED at its next safe point.")
      .def(py::init<>())
      .def("cancel", &Progress::cancel)
      .def_property_readonly("cancelled", &Progress::cancelled)
      .def_property_readonly("stage", &Progress::stage)
      .def_property_readonly("fraction", &Progress::fraction);
  m.def("generate_minimal_sections",
        [](const Mesh& mesh, double threshold, int target_planes, bool global_axes,
           bool global_pca, bool symmetry_planes, bool perpendicular_supports,
           bool symmetric_supports, bool refine, py::dict weights, double influence_radius,
           int max_planes, bool segments, bool symmetry_axes, bool ridges, bool cover_segments,
           bool symmetry_voting, std::shared_ptr<Progress> progress) {
          MpsOptions o;
          o.progress = std::move(progress);
          o.selection.threshold = threshold;
          o.selection.target_planes = target_planes;
          o.selection.max_planes = max_planes;
          o.selection.perpendicular_supports = perpendicular_supports;
          o.selection.symmetric_supports = symmetric_supports;
          o.features.global_axes = global_axes;
          o.features.global_pca = global_pca;
          o.features.symmetry_planes = symmetry_planes;
          o.features.symmetry.voting = symmetry_voting;
          o.features.segments = segments;
          o.features.symmetry_axes = symmetry_axes;
          o.features.ridges = ridges;
          o.cover_segments = cover_segments;
          o.refinement.enabled = refine;
          o.plane_space.influence_radius = influence_radius;
          for (const auto& [key, value] : weights) {
            const std::string k = py::str(key);
            const double w = value.cast<double>();
            FeatureWeights& fw = o.features.weights;
            if (k == "global_axis") fw.global_axis = w;
            else if (k == "global_pca") fw.global_pca = w;
            else if (k == "symmetry_plane") fw.symmetry_plane = w;
            else if (k == "perpendicular_support") fw.perpendicular_support = w;
            else if (k == "symmetric_support") fw.symmetric_support = w;
            else if (k == "segment_pca") fw.segment_pca = w;
            else if (k == "symmetry_axis") fw.symmetry_axis = w;
            else if (k == "ridge") fw.ridge = w;
            else throw py::value_error("unknown feature type '" + k + "' in weights (global_axis, "
                                       "global_pca, symmetry_plane, perpendicular_support, "
                                       "symmetric_support, segment_pca, symmetry_axis, ridge)");
          }
          py::gil_scoped_release release;
          return generate_minimal_sections(mesh, o);
        },
        py::arg("mesh"), py::kw_only(), py::arg("threshold") = 1.0, py::arg("target_planes") = 0,
        py::arg("global_axes") = true, py::arg("global_pca") = true,
        py::arg("symmetry_planes") = true, py::arg("perpendicular_supports") = true,
        py::arg("symmetric_supports") = true, py::arg("refine") = true,
        py::arg("weights") = py::dict(), py::arg("influence_radius") = 0.1,
        py::arg("max_planes") = 32, py::arg("segments") = false, py::arg("symmetry_axes") = true,
        py::arg("ridges") = false, py::arg("cover_segments") = false,
        py::arg("symmetry_voting") = true, py::arg("progress") = nullptr,
        "Automatic minimal planar sections (thesis Chapter 4): features, plane-space cover, "
        "refinement. target_planes > 0 overrides the threshold; segments=True adds the SDF "
        "segmentation's per-segment PCA features (slower). symmetry_voting=False takes symmetry "
        "plane candidates only from the PCA and X/Y/Z planes (no point-pair voting). progress: "
        "a Progress the run "
        "reports to and that can cancel it from another thread (Error, code CANCELLED).");
  m.def("plane_distance",
        [](py::object n1, double d1, py::object n2, double d2) {
          return plane_distance({vec3(n1, "n1").normalized(), d1}, {vec3(n2, "n2").normalized(), d2});
        },
        py::arg("n1"), py::arg("d1"), py::arg("n2"), py::arg("d2"),
        "Eq. 4.1 between the unoriented planes n1·x = d1 and n2·x = d2.");
}

}  // namespace
// ---- end minimal sections -------------------------------------------------------------------

// ---- Physics (issue 5: thesis 5.4, Appendix A) --------------------------------------------
// docs/python-api.md "Physics". SI units (m, kg, N, Pa). Kept in one function.
namespace {

Eigen::Vector2d vec2(const py::handle& obj, const char* name) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.size() != 2) throw py::value_error(std::string(name) + " must be 2 numbers");
  return {a.data()[0], a.data()[1]};
}

py::array vec2_array(const Eigen::Vector2d& v) {
  py::array_t<double> a(2);
  a.mutable_data()[0] = v.x();
  a.mutable_data()[1] = v.y();
  return std::move(a);
}

void bind_physics(py::module_& m) {
  py::class_<Material>(m, "Material", "Sheet material: limit stress (Pa), density (kg/m3), thickness (m).")
      .def(py::init([](const std::string& name, double limit_stress, double density, double thickness) {
             Material mat{name, limit_stress, density, thickness};
             validate_material(mat);
             return mat;
           }),
           py::arg("name") = "custom", py::arg("limit_stress") = 65e6, py::arg("density") = 1190.0,
           py::arg("thickness") = 0.003175)
      .def_readwrite("name", &Material::name)
      .def_readwrite("limit_stress", &Material::limit_stress)
      .def_readwrite("density", &Material::density)
      .def_readwrite("thickness", &Material::thickness)
      .def("__repr__", [](const Material& mat) {
        return "Material('" + mat.name + "', limit_stress=" + std::to_string(mat.limit_stress) +
               ", density=" + std::to_string(mat.density) + ", thickness=" + std::to_string(mat.thickness) + ")";
      });
  m.def("material_preset", &material_preset, py::arg("name"),
        "A preset material: acrylic, birch_plywood, mdf, cardboard (docs/physics.md).");
  m.def("material_preset_names", &material_preset_names);
  m.def("validate_material", &validate_material, py::arg("material"));

  py::class_<PointLoad>(m, "PointLoad", "A force (N) at a world point (m) of a plate.")
      .def(py::init([](int plate, py::object point, py::object force) {
             return PointLoad{plate, vec3(point, "point"), vec3(force, "force")};
           }),
           py::arg("plate"), py::arg("point"), py::arg("force"))
      .def_readonly("plate", &PointLoad::plate)
      .def_property_readonly("point", [](const PointLoad& l) { return vec_array(l.point); })
      .def_property_readonly("force", [](const PointLoad& l) { return vec_array(l.force); });
  py::class_<PlateJoint>(m, "PlateJoint")
      .def_readonly("a", &PlateJoint::a)
      .def_readonly("b", &PlateJoint::b)
      .def_property_readonly("point", [](const PlateJoint& j) { return vec_array(j.point); })
      .def_property_readonly("direction", [](const PlateJoint& j) { return vec_array(j.direction); })
      .def_readonly("length", &PlateJoint::length);
  py::class_<GroundContact>(m, "GroundContact")
      .def_readonly("plate", &GroundContact::plate)
      .def_property_readonly("point", [](const GroundContact& c) { return vec_array(c.point); });
  py::class_<PlateMass>(m, "PlateMass")
      .def_readonly("area", &PlateMass::area)
      .def_readonly("mass", &PlateMass::mass)
      .def_property_readonly("centroid", [](const PlateMass& p) { return vec_array(p.centroid); })
      .def_property_readonly("centroid_2d", [](const PlateMass& p) { return vec2_array(p.centroid_2d); });
  m.def("plate_mass", &plate_mass, py::arg("plate"), py::arg("material"));

  py::class_<PlateAssemblyOptions>(m, "PlateAssemblyOptions")
      .def(py::init<>())
      .def_readwrite("ground_height", &PlateAssemblyOptions::ground_height)
      .def_readwrite("contact_tolerance", &PlateAssemblyOptions::contact_tolerance)
      .def_readwrite("min_joint_length", &PlateAssemblyOptions::min_joint_length);
  py::class_<PlateAssembly>(m, "PlateAssembly", "Plates, material, gravity, loads, joints, contacts (SI).")
      .def_property_readonly("num_plates", [](const PlateAssembly& a) { return a.plates.size(); })
      .def_readonly("material", &PlateAssembly::material)
      .def_property_readonly("gravity", [](const PlateAssembly& a) { return vec_array(a.gravity); })
      .def_readonly("ground_height", &PlateAssembly::ground_height)
      .def_readonly("loads", &PlateAssembly::loads)
      .def_readonly("joints", &PlateAssembly::joints)
      .def_readonly("contacts", &PlateAssembly::contacts);
  m.def("make_assembly",
        [](std::vector<Section> plates, const Material& material, std::vector<PointLoad> loads,
           const PlateAssemblyOptions& options, py::object gravity) {
          const Eigen::Vector3d g = vec3(gravity, "gravity");
          py::gil_scoped_release release;
          return make_assembly(std::move(plates), material, std::move(loads), options, g);
        },
        py::arg("plates"), py::arg("material"), py::arg("loads") = std::vector<PointLoad>(),
        py::arg("options") = PlateAssemblyOptions(),
        py::arg("gravity") = std::vector<double>{0.0, 0.0, -9.81},
        "The assembly of world-space plates (metres, each with its fill): joints at shared "
        "segments' midpoints, ground contacts at the lowest points (A.1).");

  py::class_<EquilibriumOptions>(m, "EquilibriumOptions")
      .def(py::init<>())
      .def_readwrite("max_iterations", &EquilibriumOptions::max_iterations)
      .def_readwrite("tangential_stiffness", &EquilibriumOptions::tangential_stiffness)
      .def_readwrite("stability_margin", &EquilibriumOptions::stability_margin);
  py::class_<JointForce>(m, "JointForce", "Force and couple on joint's plate a (b gets the opposite).")
      .def_property_readonly("force", [](const JointForce& f) { return vec_array(f.force); })
      .def_property_readonly("torque", [](const JointForce& f) { return vec_array(f.torque); });
  py::class_<ContactForce>(m, "ContactForce")
      .def_property_readonly("force", [](const ContactForce& f) { return vec_array(f.force); })
      .def_readonly("normal", &ContactForce::normal)
      .def_readonly("active", &ContactForce::active);
  py::class_<EquilibriumResult>(m, "EquilibriumResult")
      .def_readonly("stable", &EquilibriumResult::stable)
      .def_readonly("problem", &EquilibriumResult::problem)
      .def_readonly("floating", &EquilibriumResult::floating)
      .def_readonly("tipping", &EquilibriumResult::tipping)
      .def_readonly("plates", &EquilibriumResult::plates)
      .def_property_readonly("center_of_mass", [](const EquilibriumResult& r) { return vec_array(r.center_of_mass); })
      .def_readonly("joints", &EquilibriumResult::joints)
      .def_readonly("contacts", &EquilibriumResult::contacts)
      .def_readonly("iterations", &EquilibriumResult::iterations)
      .def_readonly("converged", &EquilibriumResult::converged)
      .def_readonly("residual", &EquilibriumResult::residual)
      .def_readonly("solve_seconds", &EquilibriumResult::solve_seconds);
  m.def("solve_equilibrium",
        [](const PlateAssembly& a, const EquilibriumOptions& o) {
          py::gil_scoped_release release;
          return solve_equilibrium(a, o);
        },
        py::arg("assembly"), py::arg("options") = EquilibriumOptions(),
        "Stability check, then joint and contact forces by penalty energy + Newton (5.5.1, A.1).");

  py::enum_<CrossSectionKind>(m, "CrossSectionKind")
      .value("REGULAR", CrossSectionKind::Regular)
      .value("JOINT", CrossSectionKind::Joint);
  py::class_<CrossSection>(m, "CrossSection")
      .def_readonly("plate", &CrossSection::plate)
      .def_readonly("kind", &CrossSection::kind)
      .def_readonly("joint", &CrossSection::joint)
      .def_property_readonly("end0", [](const CrossSection& c) { return vec2_array(c.end0); })
      .def_property_readonly("end1", [](const CrossSection& c) { return vec2_array(c.end1); })
      .def_property_readonly("p0", [](const CrossSection& c) { return vec_array(c.p0); })
      .def_property_readonly("p1", [](const CrossSection& c) { return vec_array(c.p1); })
      .def_property_readonly("center", [](const CrossSection& c) { return vec_array(c.center); })
      .def_readonly("length", &CrossSection::length)
      .def_property_readonly("axis", [](const CrossSection& c) { return vec_array(c.axis); })
      .def_property_readonly("moment", [](const CrossSection& c) { return vec_array(c.moment); })
      .def_readonly("mass_positive", &CrossSection::mass_positive)
      .def_readonly("stress_v", &CrossSection::stress_v)
      .def_readonly("stress_n", &CrossSection::stress_n)
      .def_readonly("stress", &CrossSection::stress)
      .def_readonly("ratio", &CrossSection::ratio);
  py::class_<StressOptions>(m, "StressOptions")
      .def(py::init<>())
      .def_readwrite("spacing", &StressOptions::spacing)
      .def_readwrite("fan_count", &StressOptions::fan_count)
      .def_readwrite("fan_offset", &StressOptions::fan_offset)
      .def_readwrite("keep_ratio", &StressOptions::keep_ratio)
      .def_readwrite("min_length", &StressOptions::min_length);
  py::class_<PlateStress>(m, "PlateStress")
      .def_readonly("max_stress", &PlateStress::max_stress)
      .def_readonly("max_ratio", &PlateStress::max_ratio)
      .def_readonly("num_cross_sections", &PlateStress::num_cross_sections)
      .def_readonly("worst", &PlateStress::worst);
  py::class_<StressResult>(m, "StressResult")
      .def_readonly("plates", &StressResult::plates)
      .def_readonly("cross_sections", &StressResult::cross_sections)
      .def_readonly("max_ratio", &StressResult::max_ratio)
      .def_readonly("worst_plate", &StressResult::worst_plate)
      .def_readonly("seconds", &StressResult::seconds)
      .def("segments", [](const StressResult& r) {
        // Bulk arrays for drawing: (k,6) float64 p0|p1, (k,) ratios, (k,) int32 plates.
        const py::ssize_t k = static_cast<py::ssize_t>(r.cross_sections.size());
        py::array_t<double> seg({k, py::ssize_t(6)});
        py::array_t<double> ratio(k);
        py::array_t<std::int32_t> plate(k);
        double* s = seg.mutable_data();
        for (py::ssize_t i = 0; i < k; ++i) {
          const CrossSection& c = r.cross_sections[static_cast<std::size_t>(i)];
          for (int d = 0; d < 3; ++d) {
            s[6 * i + d] = c.p0[d];
            s[6 * i + 3 + d] = c.p1[d];
          }
          ratio.mutable_data()[i] = c.ratio;
          plate.mutable_data()[i] = c.plate;
        }
        return py::make_tuple(seg, ratio, plate);
      }, "(segments (k,6) p0|p1, ratios (k,), plates (k,) int32) of the kept cross-sections.");
  m.def("analyse_stress",
        [](const PlateAssembly& a, const EquilibriumResult& e, const StressOptions& o) {
          py::gil_scoped_release release;
          return analyse_stress(a, e, o);
        },
        py::arg("assembly"), py::arg("equilibrium"), py::arg("options") = StressOptions(),
        "Cross-sectional bending stress of every plate (A.2); Error when not stable.");
  m.def("evaluate_cross_section",
        [](const PlateAssembly& a, const EquilibriumResult& e, int plate, py::object point,
           py::object direction) {
          const Eigen::Vector2d p = vec2(point, "point"), d = vec2(direction, "direction");
          py::gil_scoped_release release;
          return evaluate_cross_section(a, e, plate, p, d);
        },
        py::arg("assembly"), py::arg("equilibrium"), py::arg("plate"), py::arg("point"),
        py::arg("direction"), "One cross-section of a plate (plate-frame point and direction).");
}

}  // namespace
// ---- end physics ----------------------------------------------------------------------------

// ---- Scanimation (issue 6: thesis 7.4) -----------------------------------------------------
// docs/python-api.md "Scenes". Kept in one function.
namespace {

void bind_scanimation(py::module_& m) {
  py::enum_<ScanimationArrangement>(m, "ScanimationArrangement")
      .value("LINEAR", ScanimationArrangement::Linear)
      .value("RADIAL", ScanimationArrangement::Radial);
  py::class_<ScanimationOptions>(m, "ScanimationOptions")
      .def(py::init<>())
      .def_readwrite("frames", &ScanimationOptions::frames)
      .def_readwrite("slices", &ScanimationOptions::slices)
      .def_readwrite("arrangement", &ScanimationOptions::arrangement)
      .def_readwrite("axis", &ScanimationOptions::axis)
      .def_readwrite("radial_thickness", &ScanimationOptions::radial_thickness)
      .def_property("center",
          [](const ScanimationOptions& o) -> py::object {
            return o.center ? py::object(vec_array(*o.center)) : py::object(py::none());
          },
          [](ScanimationOptions& o, py::object c) {
            if (c.is_none()) o.center.reset(); else o.center = vec3(c, "center");
          });
  py::class_<ScanimationSlot>(m, "ScanimationSlot")
      .def_readonly("index", &ScanimationSlot::index)
      .def_readonly("frame", &ScanimationSlot::frame)
      .def_readonly("slice", &ScanimationSlot::slice)
      .def_readonly("position", &ScanimationSlot::position)
      .def_readonly("plane", &ScanimationSlot::plane);
  py::class_<ScanimationLayout>(m, "ScanimationLayout")
      .def_readonly("options", &ScanimationLayout::options)
      .def_readonly("slots", &ScanimationLayout::slots)
      .def_readonly("thickness", &ScanimationLayout::thickness)
      .def_readonly("axis_min", &ScanimationLayout::axis_min)
      .def_readonly("axis_max", &ScanimationLayout::axis_max)
      .def_readonly("slab_width", &ScanimationLayout::slab_width)
      .def_readonly("angle_step", &ScanimationLayout::angle_step)
      .def_readonly("hub_radius", &ScanimationLayout::hub_radius)
      .def_readonly("radius", &ScanimationLayout::radius)
      .def_property_readonly("center", [](const ScanimationLayout& l) { return vec_array(l.center); });
  m.def("scanimation_layout",
        [](const ScanimationOptions& o, py::object bmin, py::object bmax) {
          Bounds b;
          b.min = vec3(bmin, "bounds_min");
          b.max = vec3(bmax, "bounds_max");
          return scanimation_layout(o, b);
        },
        py::arg("options"), py::arg("bounds_min"), py::arg("bounds_max"),
        "The n·m interleaved planes of a scanimation (thesis 7.4) over the frames' union bounds.");
  m.def("scanimation_frame_sections",
        [](const ScanimationLayout& layout, int frame, const Mesh& mesh, const SliceOptions& o) {
          py::gil_scoped_release release;
          return scanimation_frame_sections(layout, frame, mesh, o);
        },
        py::arg("layout"), py::arg("frame"), py::arg("mesh"), py::arg("options") = SliceOptions(),
        "The m sections of one animation frame (its surface as a Mesh, world space), slot order.");
}

}  // namespace
// ---- end scanimation ------------------------------------------------------------------------

// ---- Silhouettes (issue 6: poly-postors, thesis 7.6) ---------------------------------------
// docs/python-api.md "Silhouettes" and docs/scenes.md. Kept in one function.
namespace {

py::array mask_out(const Mask& mask) {
  py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(mask.rows()), static_cast<py::ssize_t>(mask.cols())});
  std::copy(mask.data(), mask.data() + mask.size(), a.mutable_data());
  return std::move(a);
}

Mask mask_in(const py::handle& obj, const char* name) {
  if (!py::isinstance<py::array>(obj)) {
    throw py::type_error(std::string(name) + " must be a numpy array (bool or uint8)");
  }
  auto raw = py::reinterpret_borrow<py::array>(obj);
  const char kind = raw.dtype().kind();
  if (kind != 'b' && kind != 'u' && kind != 'i') {
    throw py::type_error(std::string(name) + " must be a bool or integer array (nonzero = set), got " +
                         describe(raw));
  }
  if (raw.ndim() != 2) throw py::value_error(std::string(name) + " must be 2-D, got " + describe(raw));
  auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(
      py::module_::import("numpy").attr("not_equal")(raw, 0));
  Mask m(a.shape(0), a.shape(1));
  std::copy(a.data(), a.data() + a.size(), m.data());
  return m;
}

std::vector<SilhouetteLayer> layers_in(const py::iterable& layers) {
  std::vector<SilhouetteLayer> out;
  for (const auto& item : layers) {
    auto pair = item.cast<py::tuple>();
    if (pair.size() != 2) throw py::value_error("each layer must be a (MaskFrame, mask) pair");
    out.push_back({pair[0].cast<MaskFrame>(), mask_in(pair[1], "mask")});
  }
  return out;
}

void bind_silhouettes(py::module_& m) {
  py::class_<MaskFrame>(m, "MaskFrame",
      "A rectangle of square pixels in 3D: pixel (row r, col c) is centred at origin + (c+½)s·x_axis "
      "+ (r+½)s·y_axis, row 0 at the bottom; normal = x_axis × y_axis points at the viewer.")
      .def(py::init([](py::object origin, py::object x_axis, py::object y_axis, double pixel_size,
                       int width, int height) {
             MaskFrame f;
             f.origin = vec3(origin, "origin");
             f.x_axis = vec3(x_axis, "x_axis");
             f.y_axis = vec3(y_axis, "y_axis");
             f.pixel_size = pixel_size;
             f.width = width;
             f.height = height;
             validate_frame(f);
             return f;
           }),
           py::arg("origin"), py::arg("x_axis"), py::arg("y_axis"), py::arg("pixel_size"),
           py::arg("width"), py::arg("height"))
      .def_property_readonly("origin", [](const MaskFrame& f) { return vec_array(f.origin); })
      .def_property_readonly("x_axis", [](const MaskFrame& f) { return vec_array(f.x_axis); })
      .def_property_readonly("y_axis", [](const MaskFrame& f) { return vec_array(f.y_axis); })
      .def_property_readonly("normal", [](const MaskFrame& f) { return vec_array(f.normal()); })
      .def_property_readonly("center", [](const MaskFrame& f) { return vec_array(f.center()); })
      .def_readonly("pixel_size", &MaskFrame::pixel_size)
      .def_readonly("width", &MaskFrame::width)
      .def_readonly("height", &MaskFrame::height)
      .def("matrix", [](const MaskFrame& f) {
        Eigen::Matrix4d mat = Eigen::Matrix4d::Identity();
        mat.block<3, 1>(0, 0) = f.x_axis;
        mat.block<3, 1>(0, 1) = f.y_axis;
        mat.block<3, 1>(0, 2) = f.normal();
        mat.block<3, 1>(0, 3) = f.center();
        return mat;
      }, "4x4: columns x_axis, y_axis, normal, centre (an orthographic camera's matrix_world "
         "seeing exactly the frame; its ortho scale is pixel_size * max(width, height)).");

  m.def("fit_frame",
        [](const Mesh& mesh, const Plane& plane, int resolution, double margin) {
          return fit_frame(mesh, plane, resolution, margin);
        },
        py::arg("mesh"), py::arg("plane"), py::arg("resolution"), py::arg("margin") = 0.05,
        "Square resolution x resolution frame in the plane covering the mesh's projection along "
        "its normal, with margin x the larger side on every side.");
  m.def("view_frame",
        [](py::object points, py::object toward_viewer, int resolution, double margin, py::object up) {
          auto a = checked<double>(points, "points", 3);
          Vertices p = Eigen::Map<const Vertices>(a.data(), a.shape(0), 3);
          return view_frame(p, vec3(toward_viewer, "toward_viewer"), resolution, margin, vec3(up, "up"));
        },
        py::arg("points"), py::arg("toward_viewer"), py::arg("resolution"),
        py::arg("margin") = 0.05, py::arg("up") = py::make_tuple(0.0, 0.0, 1.0),
        "Orthographic view frame from toward_viewer (x = up × d, y = d × x) covering the points.");
  m.def("rasterize_silhouette",
        [](const Mesh& mesh, const MaskFrame& frame) {
          Mask mask;
          {
            py::gil_scoped_release release;
            mask = rasterize_silhouette(mesh, frame);
          }
          return mask_out(mask);
        },
        py::arg("mesh"), py::arg("frame"),
        "The mesh's orthographic silhouette along the frame's normal: uint8 (height, width), row 0 at the bottom.");
  m.def("rasterize_slab_silhouette",
        [](const Mesh& mesh, const MaskFrame& frame, double depth) {
          Mask mask;
          {
            py::gil_scoped_release release;
            mask = rasterize_slab_silhouette(mesh, frame, depth);
          }
          return mask_out(mask);
        },
        py::arg("mesh"), py::arg("frame"), py::arg("depth"),
        "The silhouette of the mesh's solid within depth of the frame's plane: uint8 (height, width).");
  m.def("layered_silhouette",
        [](py::iterable layers, const MaskFrame& view) {
          const std::vector<SilhouetteLayer> in = layers_in(layers);
          Mask mask;
          {
            py::gil_scoped_release release;
            mask = layered_silhouette(in, view);
          }
          return mask_out(mask);
        },
        py::arg("layers"), py::arg("view"),
        "What (MaskFrame, mask) layers (textured planes) cover in the orthographic view: uint8 (height, width).");
  m.def("mask_iou",
        [](py::object a, py::object b) { return mask_iou(mask_in(a, "a"), mask_in(b, "b")); },
        py::arg("a"), py::arg("b"), "Intersection over union of two masks (1 for two empty ones).");
  m.def("orbit_directions",
        [](int count, double elevation_deg, py::object up) {
          const auto d = orbit_directions(count, elevation_deg, vec3(up, "up"));
          Vertices out(static_cast<Eigen::Index>(d.size()), 3);
          for (size_t i = 0; i < d.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = d[i].transpose();
          return out;
        },
        py::arg("count") = 8, py::arg("elevation_deg") = 15.0, py::arg("up") = py::make_tuple(0.0, 0.0, 1.0),
        "(count, 3) directions towards the viewer around up, azimuth 360°k/count from X, at the elevation.");

  py::class_<SilhouetteMatch>(m, "SilhouetteMatch",
      "A poly-postor's silhouettes against the model's: per view IoU, layers and frames.")
      .def_property_readonly("layers", [](const SilhouetteMatch& s) {
        py::list out;
        for (const SilhouetteLayer& l : s.layers) out.append(py::make_tuple(l.frame, mask_out(l.mask)));
        return out;
      })
      .def_readonly("view_frames", &SilhouetteMatch::view_frames)
      .def_property_readonly("views", [](const SilhouetteMatch& s) {
        Vertices out(static_cast<Eigen::Index>(s.views.size()), 3);
        for (size_t i = 0; i < s.views.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = s.views[i].transpose();
        return out;
      })
      .def_readonly("iou", &SilhouetteMatch::iou)
      .def_readonly("mean_iou", &SilhouetteMatch::mean_iou)
      .def_readonly("min_iou", &SilhouetteMatch::min_iou);
  m.def("match_silhouettes",
        [](const Mesh& mesh, const std::vector<Plane>& planes, int layer_resolution,
           int view_resolution, double margin, double depth, py::object views) {
          SilhouetteMatchOptions o;
          o.depth = depth;
          o.layer_resolution = layer_resolution;
          o.view_resolution = view_resolution;
          o.margin = margin;
          if (!views.is_none()) {
            auto a = checked<double>(views, "views", 3);
            for (py::ssize_t i = 0; i < a.shape(0); ++i) {
              o.views.emplace_back(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
            }
          }
          py::gil_scoped_release release;
          return match_silhouettes(mesh, planes, o);
        },
        py::arg("mesh"), py::arg("planes"), py::kw_only(), py::arg("layer_resolution") = 256,
        py::arg("view_resolution") = 128, py::arg("margin") = 0.05,
        py::arg("depth") = std::numeric_limits<double>::infinity(), py::arg("views") = py::none(),
        "How well the poly-postor of the planes reproduces the mesh's silhouette (IoU per view; "
        "default views: 8 around Z at 15 degrees).");
}

}  // namespace
// ---- end silhouettes ------------------------------------------------------------------------

// ---- Poly-postor planes (issue 6: thesis 7.6) -----------------------------------------------
// docs/python-api.md "Poly-postors". Kept in one function.
namespace {

void bind_polypostor_planes(py::module_& m) {
  py::class_<PolypostorSearchStep>(m, "PolypostorSearchStep")
      .def_readonly("planes", &PolypostorSearchStep::planes)
      .def_readonly("mean_iou", &PolypostorSearchStep::mean_iou)
      .def_readonly("step", &PolypostorSearchStep::step)
      .def_readonly("depth", &PolypostorSearchStep::depth);
  py::class_<PolypostorPlanes>(m, "PolypostorPlanes")
      .def_readonly("planes", &PolypostorPlanes::planes)
      .def_readonly("sources", &PolypostorPlanes::sources)
      .def_readonly("depth", &PolypostorPlanes::depth)
      .def_readonly("mean_iou", &PolypostorPlanes::mean_iou)
      .def_readonly("history", &PolypostorPlanes::history)
      .def_readonly("mps", &PolypostorPlanes::mps);
  auto options_of = [](const std::string& mode, double threshold, int count, double tolerance,
                       int max_planes, py::object depth, int layer_resolution,
                       int view_resolution, py::object views) {
    PolypostorPlaneOptions o;
    if (mode == "THRESHOLD") o.mode = PolypostorPlaneMode::Threshold;
    else if (mode == "COUNT") o.mode = PolypostorPlaneMode::Count;
    else if (mode == "TOLERANCE") o.mode = PolypostorPlaneMode::Tolerance;
    else throw py::value_error("unknown plane mode '" + mode + "' (THRESHOLD, COUNT or TOLERANCE)");
    o.threshold = threshold;
    o.count = count;
    o.tolerance = tolerance;
    o.max_planes = max_planes;
    if (!depth.is_none()) o.depth = depth.cast<double>();
    o.layer_resolution = layer_resolution;
    o.view_resolution = view_resolution;
    if (!views.is_none()) {
      auto a = checked<double>(views, "views", 3);
      for (py::ssize_t i = 0; i < a.shape(0); ++i)
        o.views.emplace_back(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
    }
    return o;
  };
  m.def("choose_polypostor_planes",
        [options_of](const Mesh& mesh, const std::string& mode, double threshold, int count,
                     double tolerance, int max_planes, py::object depth, int layer_resolution,
                     int view_resolution, py::object views) {
          const PolypostorPlaneOptions o = options_of(mode, threshold, count, tolerance, max_planes,
                                                      depth, layer_resolution, view_resolution, views);
          py::gil_scoped_release release;
          return choose_polypostor_planes(mesh, o);
        },
        py::arg("mesh"), py::kw_only(), py::arg("mode") = "TOLERANCE", py::arg("threshold") = 1.0,
        py::arg("count") = 5, py::arg("tolerance") = 0.85, py::arg("max_planes") = 12,
        py::arg("depth") = py::none(), py::arg("layer_resolution") = 96,
        py::arg("view_resolution") = 80, py::arg("views") = py::none(),
        "A poly-postor's planes (thesis 7.6): MPS by threshold or count, or grown below the "
        "threshold (then parallel and bisector planes) until the mean silhouette IoU reaches the "
        "tolerance. depth: fixed slab half-depth (inf = whole model), None = chosen.");
  m.def("best_polypostor_depth",
        [options_of](const Mesh& mesh, const std::vector<Plane>& planes,
                     const std::vector<double>& depths, int layer_resolution, int view_resolution,
                     py::object views) {
          const PolypostorPlaneOptions o = options_of("TOLERANCE", 1.0, 5, 0.85, 12, py::none(),
                                                      layer_resolution, view_resolution, views);
          py::gil_scoped_release release;
          return best_polypostor_depth(mesh, planes, depths, o);
        },
        py::arg("mesh"), py::arg("planes"), py::arg("depths"), py::kw_only(),
        py::arg("layer_resolution") = 96, py::arg("view_resolution") = 80,
        py::arg("views") = py::none(),
        "(depth, mean IoU) of the depth whose poly-postor of the planes matches best.");
}

}  // namespace
// ---- end poly-postor planes -----------------------------------------------------------------

PYBIND11_MODULE(_core, m) {
  m.doc() = "Planar Sections core: plane-mesh slicing into planar sections (C++).";
  m.attr("__version__") = "0.1.0";

  py::enum_<ErrorCode>(m, "ErrorCode")
      .value("EMPTY_MESH", ErrorCode::EmptyMesh)
      .value("NON_FINITE", ErrorCode::NonFinite)
      .value("INDEX_OUT_OF_RANGE", ErrorCode::IndexOutOfRange)
      .value("INVALID_PLANE", ErrorCode::InvalidPlane)
      .value("INVALID_ARGUMENT", ErrorCode::InvalidArgument)
      .value("FILE_NOT_FOUND", ErrorCode::FileNotFound)
      .value("PARSE_ERROR", ErrorCode::ParseError)
      .value("UNSUPPORTED_FORMAT", ErrorCode::UnsupportedFormat)
      .value("CANCELLED", ErrorCode::Cancelled);

  static py::exception<Error> error_type(m, "Error", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      py::object exc = py::reinterpret_borrow<py::object>(error_type.ptr())(e.what());
      exc.attr("code") = py::cast(e.code());
      PyErr_SetObject(error_type.ptr(), exc.ptr());
    }
  });

  // Mesh ------------------------------------------------------------------------------------
  py::class_<Mesh, std::shared_ptr<Mesh>>(m, "Mesh",
      "Triangle mesh: vertices (n,3) float64 and triangles (m,3) int32, validated and copied once.")
      .def(py::init([](py::object vertices, py::object triangles) {
             auto v = checked<double>(vertices, "vertices", 3);
             auto t = checked<std::int32_t>(triangles, "triangles", 3);
             auto mesh = std::make_shared<Mesh>();
             mesh->vertices = Eigen::Map<const Vertices>(v.data(), v.shape(0), 3);
             mesh->triangles = Eigen::Map<const Triangles>(t.data(), t.shape(0), 3);
             validate_mesh(*mesh);
             return mesh;
           }),
           py::arg("vertices"), py::arg("triangles"))
      .def_property_readonly("vertices", [](py::object self) {
        return view(self.cast<const Mesh&>().vertices, self);
      })
      .def_property_readonly("triangles", [](py::object self) {
        return view(self.cast<const Mesh&>().triangles, self);
      })
      .def_property_readonly("num_vertices", [](const Mesh& m) { return m.vertices.rows(); })
      .def_property_readonly("num_triangles", [](const Mesh& m) { return m.triangles.rows(); })
      .def("bounds", [](const Mesh& m) {
        const Bounds b = mesh_bounds(m);
        return py::make_tuple(vec_array(b.min), vec_array(b.max));
      }, "(min, max) corners of the axis-aligned bounding box.");

  m.def("read_mesh", [](const std::string& path) {
        py::gil_scoped_release release;
        return std::make_shared<Mesh>(read_mesh(path));
      }, py::arg("path"), "Reads an .obj, .ply, .stl or .off file (n-gons fan-triangulated).");

  // Plane -----------------------------------------------------------------------------------
  py::class_<Plane>(m, "Plane", "A plane with its own frame: origin, unit normal, in-plane axes.")
      .def(py::init([](py::object origin, py::object normal, py::object x_axis) {
             if (x_axis.is_none()) return Plane::from_normal(vec3(origin, "origin"), vec3(normal, "normal"));
             return Plane::from_axes(vec3(origin, "origin"), vec3(normal, "normal"), vec3(x_axis, "x_axis"));
           }),
           py::arg("origin"), py::arg("normal"), py::arg("x_axis") = py::none())
      .def_static("from_matrix", [](const Eigen::Matrix4d& mat) { return Plane::from_matrix(mat); },
                  py::arg("matrix"))
      .def_property_readonly("origin", [](const Plane& p) { return vec_array(p.origin); })
      .def_property_readonly("normal", [](const Plane& p) { return vec_array(p.normal); })
      .def_property_readonly("x_axis", [](const Plane& p) { return vec_array(p.x_axis); })
      .def_property_readonly("y_axis", [](const Plane& p) { return vec_array(p.y_axis); })
      .def("matrix", &Plane::matrix, "4x4 frame: columns x_axis, y_axis, normal, origin.")
      .def("signed_distance", [](const Plane& p, py::object q) { return p.signed_distance(vec3(q, "point")); })
      .def("to_local", [](const Plane& p, py::object pts) {
        auto a = checked<double>(pts, "points", 3);
        Eigen::Map<const Vertices> in(a.data(), a.shape(0), 3);
        Vertices out(in.rows(), 3);
        for (Eigen::Index i = 0; i < in.rows(); ++i) {
          const Eigen::Vector3d q = in.row(i).transpose() - p.origin;
          out.row(i) << q.dot(p.x_axis), q.dot(p.y_axis), q.dot(p.normal);
        }
        return out;
      }, py::arg("points"), "World points (k,3) to the plane's local frame (x, y, distance).")
      .def("to_world", [](const Plane& p, py::object pts) {
        auto arr = py::reinterpret_borrow<py::array>(pts);
        const py::ssize_t cols = (py::isinstance<py::array>(pts) && arr.ndim() == 2) ? arr.shape(1) : 0;
        auto a = checked<double>(pts, "points", cols == 2 ? 2 : 3);
        Vertices out(a.shape(0), 3);
        for (py::ssize_t i = 0; i < a.shape(0); ++i) {
          const double* r = a.data() + i * a.shape(1);
          const double z = a.shape(1) == 3 ? r[2] : 0.0;
          out.row(i) = (p.origin + r[0] * p.x_axis + r[1] * p.y_axis + z * p.normal).transpose();
        }
        return out;
      }, py::arg("points"), "Plane-frame points (k,2) or (k,3) to world coordinates.")
      .def("__repr__", [](const Plane& p) {
        return "Plane(origin=(" + std::to_string(p.origin.x()) + ", " + std::to_string(p.origin.y()) +
               ", " + std::to_string(p.origin.z()) + "), normal=(" + std::to_string(p.normal.x()) +
               ", " + std::to_string(p.normal.y()) + ", " + std::to_string(p.normal.z()) + "))";
      });

  // Regular styles --------------------------------------------------------------------------
  py::enum_<Style>(m, "Style")
      .value("STACKED", Style::Stacked)
      .value("XYZ", Style::XYZ)
      .value("RADIAL", Style::Radial);
  m.def("regular_planes",
        [](Style style, py::object bmin, py::object bmax, int count, double spacing, int axis,
           py::object center) {
          RegularPlanesOptions o;
          o.style = style;
          o.count = count;
          o.spacing = spacing;
          o.axis = axis;
          if (!center.is_none()) o.center = vec3(center, "center");
          Bounds b;
          b.min = vec3(bmin, "bounds_min");
          b.max = vec3(bmax, "bounds_max");
          return regular_planes(o, b);
        },
        py::arg("style"), py::arg("bounds_min"), py::arg("bounds_max"), py::kw_only(),
        py::arg("count") = 0, py::arg("spacing") = 0.0, py::arg("axis") = 2,
        py::arg("center") = py::none(),
        "Planes of a regular style (stacked, XYZ, radial) over the given bounds.");

  // Sections --------------------------------------------------------------------------------
  py::class_<SectionOptions>(m, "SectionOptions")
      .def(py::init<>())
      .def_readwrite("thickness", &SectionOptions::thickness)
      .def_readwrite("build_solid", &SectionOptions::build_solid);
  py::class_<SliceOptions, SectionOptions>(m, "SliceOptions")
      .def(py::init<>())
      .def_readwrite("close_open_chains", &SliceOptions::close_open_chains)
      .def_readwrite("link_tolerance", &SliceOptions::link_tolerance)
      .def_readwrite("threads", &SliceOptions::threads);

  py::class_<Contour>(m, "Contour", "A closed contour in its plane's (x_axis, y_axis) frame.")
      .def_property_readonly("points", [](py::object self) { return view(self.cast<const Contour&>().points, self); })
      .def_readonly("is_hole", &Contour::is_hole)
      .def_readonly("depth", &Contour::depth)
      .def_readonly("parent", &Contour::parent)
      .def_readonly("was_open", &Contour::was_open)
      .def_readonly("area", &Contour::area);

  py::class_<Section>(m, "Section")
      .def_readonly("plane", &Section::plane)
      .def_readonly("contours", &Section::contours, py::return_value_policy::reference_internal)
      .def_readonly("area", &Section::area)
      .def_readonly("num_outer", &Section::num_outer)
      .def_readonly("num_holes", &Section::num_holes)
      .def_readonly("has_closed_chains", &Section::has_closed_chains)
      .def_property_readonly("empty", &Section::empty)
      .def_property_readonly("solid_vertices", [](py::object self) { return view(self.cast<const Section&>().solid.vertices, self); })
      .def_property_readonly("solid_triangles", [](py::object self) { return view(self.cast<const Section&>().solid.triangles, self); })
      .def_property_readonly("fill_vertices", [](py::object self) { return view(self.cast<const Section&>().fill.vertices, self); })
      .def_property_readonly("fill_triangles", [](py::object self) { return view(self.cast<const Section&>().fill.triangles, self); });

  m.def("build_section",
        [](const Plane& plane, py::list rings, const SectionOptions& options) {
          std::vector<Polygon2> polys;
          for (const auto& r : rings) {
            auto a = checked<double>(r, "ring", 2);
            polys.emplace_back(Eigen::Map<const Polygon2>(a.data(), a.shape(0), 2));
          }
          py::gil_scoped_release release;
          return build_section(plane, std::move(polys), {}, options);
        },
        py::arg("plane"), py::arg("rings"), py::arg("options") = SectionOptions(),
        "A section from closed rings (k,2) in the plane's frame: nesting, triangulation, solid.");

  py::class_<Slicer, std::shared_ptr<Slicer>>(m, "Slicer",
      "Keeps a mesh and its adjacency for repeated slicing (e.g. while dragging a plane).")
      .def(py::init([](const Mesh& mesh) {
             Mesh copy = mesh;
             py::gil_scoped_release release;
             return std::make_shared<Slicer>(std::move(copy));
           }),
           py::arg("mesh"))
      .def("slice",
           [](const Slicer& s, const std::vector<Plane>& planes, const SliceOptions& o) {
             py::gil_scoped_release release;
             return s.slice(planes, o);
           },
           py::arg("planes"), py::arg("options") = SliceOptions())
      .def("slice_one",
           [](const Slicer& s, const Plane& plane, const SliceOptions& o) {
             py::gil_scoped_release release;
             return s.slice(plane, o);
           },
           py::arg("plane"), py::arg("options") = SliceOptions())
      .def_property_readonly("num_triangles", [](const Slicer& s) { return s.mesh().triangles.rows(); });

  bind_assembly(m);  // issue 4: slits, assembly checks, region offsets
  bind_physics(m);   // issue 5: equilibrium and stress (thesis 5.4, Appendix A)
  bind_mps(m);       // issue 3: automatic minimal planar sections (thesis Chapter 4)
  bind_scanimation(m);  // issue 6: scanimations (thesis 7.4)
  bind_silhouettes(m);  // issue 6: poly-postor silhouettes (thesis 7.6)
  bind_polypostor_planes(m);  // issue 6: poly-postor plane choice (thesis 7.6)
}
