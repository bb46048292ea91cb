# SPDX-License-Identifier: GPL-3.0-or-later
"""Generate Minimal Sections (issue 3, thesis Chapter 4): the core picks the few planes a person
would choose (features, plane-space cover, refinement) and this operator builds them as ordinary
section objects (section_objects.create), in the source's section collection.

Each created object keeps its explanation in ``object["ps_mps"]``: the bin weight and the
features the plane covers (type, label, coverage, weight, score). The last run's facts are in
:data:`last_run` for the command line's report.
"""

import time

import bpy
import numpy as np
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty

from . import native_module, section_objects, slicer_cache
from .operators import (_SectionOperator, _poll_source, _select_only, _thickness_property,
                        source_object)

MPS_KEY = "ps_mps"
FEATURE_TYPES = ("global_axis", "global_pca", "symmetry_plane", "perpendicular_support",
                 "symmetric_support", "segment_pca", "symmetry_axis", "ridge")

# What the last run did (read by the command line for its report).
last_run = {}


def _weight(name, description):
    return FloatProperty(name=name, default=1.0, min=0.0, soft_max=5.0, precision=2,
                         description=description + " (thesis 4.4: default 1)")


def result_facts(result):
    """The core's MpsResult as plain data: planes with weights and covered features, features
    per type with scores, symmetry planes, timings (for the report and ps_mps)."""
    features = []
    for index, f in enumerate(result.features):
        entry = dict(index=index, type=f.type_name, form=f.form_name, label=f.label,
                     weight=float(f.weight), score=float(f.score))
        if f.form_name == "spindle":
            entry.update(axis_start=f.axis_start.tolist(), axis_end=f.axis_end.tolist())
        elif f.form_name == "capsule":
            entry.update(normal=f.normal.tolist(), d_range=[float(f.d_min), float(f.d_max)])
        else:
            entry.update(normal=f.normal.tolist(), d=float(f.d))
        features.append(entry)
    planes = []
    for p in result.planes:
        planes.append(dict(
            origin=p.plane.origin.tolist(), normal=p.plane.normal.tolist(),
            normalized={"normal": p.normal.tolist(), "d": float(p.d)},
            bin={"theta_deg": float(p.theta) * 180.0 / 3.141592653589793,
                 "phi_deg": float(p.phi) * 180.0 / 3.141592653589793, "d": float(p.bin_d)},
            bin_weight=float(p.bin_weight), refined=bool(p.refined), segment=int(p.segment),
            covered=[dict(feature=int(i), type=features[i]["type"], label=features[i]["label"],
                          coverage=float(c)) for i, c in p.covered]))
    counts = {}
    for f in features:
        counts[f["type"]] = counts.get(f["type"], 0) + 1
    symmetries = [dict(normal=s.normal.tolist(), d=float(s.d), score=float(s.score),
                       mean_distance=float(s.mean_distance), source=s.source)
                  for s in result.symmetries]
    axes = [dict(point=a.point.tolist(), direction=a.direction.tolist(), order=int(a.order),
                 score=float(a.score), mean_distance=float(a.mean_distance), source=a.source)
            for a in result.symmetry_axes]
    return dict(planes=planes, features=features, feature_counts=counts, symmetries=symmetries,
                symmetry_axes=axes,
                normalization={"center": result.center.tolist(), "scale": float(result.scale)},
                num_segments=int(result.num_segments), num_ridges=len(result.ridges),
                segmentation_error=result.segmentation_error,
                timings=dict(result.timings))


FEATURE_KEY = "ps_feature"


def features_collection_name(source):
    return f"Features: {source.name}"


def show_features(scene, source, result):
    """The features as wire helper objects in the collection 'Features: <model>' (replaced on
    each run): planes (symmetry planes, capsules at the middle of their d range) as squares, axes
    (spindles) as lines, in the model's world coordinates. Not rendered."""
    name = features_collection_name(source)
    old = bpy.data.collections.get(name)
    if old is not None:
        for obj in list(old.objects):
            bpy.data.objects.remove(obj, do_unlink=True)
        bpy.data.collections.remove(old)
    collection = bpy.data.collections.new(name)
    scene.collection.children.link(collection)
    center, scale = np.asarray(result.center), float(result.scale)
    half = 0.6 / scale  # squares a little larger than the normalised unit cube
    created = []
    for index, f in enumerate(result.features):
        if f.form_name == "spindle":
            vertices = [center + np.asarray(p) / scale for p in (f.axis_start, f.axis_end)]
            edges, faces = [(0, 1)], []
        else:
            n = np.asarray(f.normal, dtype=float)
            d = float(f.d if f.form_name == "point" else 0.5 * (f.d_min + f.d_max))
            origin = center + (d / scale) * n
            u = np.cross(n, [0.0, 0.0, 1.0] if abs(n[2]) < 0.9 else [1.0, 0.0, 0.0])
            u /= np.linalg.norm(u)
            v = np.cross(n, u)
            vertices = [origin + half * (a * u + b * v) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
            edges, faces = [], [(0, 1, 2, 3)]
        mesh = bpy.data.meshes.new(f"Feature {index}: {f.label}")
        mesh.from_pydata([tuple(map(float, p)) for p in vertices], edges, faces)
        obj = bpy.data.objects.new(mesh.name, mesh)
        obj.display_type = 'WIRE'
        obj.hide_render = True
        obj[FEATURE_KEY] = {"type": f.type_name, "form": f.form_name, "label": f.label,
                            "weight": float(f.weight), "score": float(f.score)}
        collection.objects.link(obj)
        created.append(obj)
    return created


class PLANAR_SECTIONS_OT_generate_minimal_sections(_SectionOperator, bpy.types.Operator):
    """Choose a minimal set of planes that covers the model's shape features and add them as sections"""

    bl_idname = "planar_sections.generate_minimal_sections"
    bl_label = "Generate Minimal Sections"

    mode: EnumProperty(
        name="By", default='THRESHOLD',
        items=(('THRESHOLD', "Threshold", "Planes while the best bin weighs at least the threshold"),
               ('COUNT', "Count", "A fixed number of planes")))
    threshold: FloatProperty(name="Threshold", default=1.0, min=0.0, soft_max=5.0, precision=2,
                             description="Minimum bin weight of a chosen plane (thesis 4.2.2)")
    count: IntProperty(name="Planes", default=5, min=1, soft_max=20, max=64,
                       description="Number of planes to choose")
    global_axes: BoolProperty(name="Global X/Y/Z", default=True,
                              description="Global axis planes as features (4.3.2)")
    global_pca: BoolProperty(name="Principal Planes", default=True,
                             description="Global PCA planes or axis as features (4.3.1)")
    symmetry_planes: BoolProperty(name="Symmetry Planes", default=True,
                                  description="Detected reflective symmetry planes (4.3.4)")
    weight_global_axis: _weight("Global Axis Weight", "Weight of the global X/Y/Z features")
    weight_global_pca: _weight("PCA Weight", "Weight of the principal plane/axis features")
    weight_symmetry_plane: _weight("Symmetry Weight", "Weight of symmetry planes")
    weight_perpendicular_support: _weight("Perpendicular Support Weight",
                                          "Weight of perpendicular supports (4.3.5)")
    weight_symmetric_support: _weight("Symmetric Support Weight",
                                      "Weight of symmetric supports (4.3.6)")
    symmetry_axes: BoolProperty(name="Symmetry Axes", default=True,
                                description="Detected rotational symmetry axes (4.3.4)")
    weight_symmetry_axis: _weight("Symmetry Axis Weight", "Weight of rotational symmetry axes")
    ridges: BoolProperty(name="Ridges", default=False,
                         description="Ridge and valley curves split into segments, each weighted "
                                     "by its length (3.2.5, 4.3.3); slower")
    weight_ridge: _weight("Ridge Weight", "Weight of ridge/valley segments, per unit of length")
    segments: BoolProperty(name="Segments", default=False,
                           description="Segment the model (shape diameter function) and add each "
                                       "segment's principal planes or axis (3.3, 4.3.1); slower")
    weight_segment_pca: _weight("Segment Weight", "Weight of per-segment principal features")
    cover_segments: BoolProperty(name="Cover Segments", default=False,
                                 description="With Segments: extra planes for segments no chosen "
                                             "plane cuts (4.5.2)")
    refine: BoolProperty(name="Refine", default=True,
                         description="Local search maximising each section's area (4.5.2)")
    show_features: BoolProperty(
        name="Show Features", default=False,
        description="Add the features (planes and axes) as wire helper objects in the "
                    "collection 'Features: <model>'")
    thickness: _thickness_property()

    @classmethod
    def poll(cls, context):
        return _poll_source(cls, context)

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.prop(self, "mode")
        layout.prop(self, "threshold" if self.mode == 'THRESHOLD' else "count")
        col = layout.column(heading="Features")
        col.prop(self, "global_axes")
        col.prop(self, "global_pca")
        col.prop(self, "symmetry_planes")
        col.prop(self, "symmetry_axes")
        col.prop(self, "ridges")
        col.prop(self, "segments")
        sub = col.column()
        sub.active = self.segments
        sub.prop(self, "cover_segments")
        col = layout.column()
        for name in FEATURE_TYPES:
            col.prop(self, f"weight_{name}")
        layout.prop(self, "refine")
        layout.prop(self, "show_features")
        layout.prop(self, "thickness")

    def run(self, context):
        core = native_module.core
        last_run.clear()
        source = source_object(context)
        slicer, mesh = slicer_cache.get(source, context.evaluated_depsgraph_get())
        started = time.perf_counter()
        try:
            result = core.generate_minimal_sections(
                mesh, threshold=self.threshold,
                target_planes=self.count if self.mode == 'COUNT' else 0,
                global_axes=self.global_axes, global_pca=self.global_pca,
                symmetry_planes=self.symmetry_planes, refine=self.refine,
                segments=self.segments, symmetry_axes=self.symmetry_axes, ridges=self.ridges,
                cover_segments=self.cover_segments,
                weights={name: getattr(self, f"weight_{name}") for name in FEATURE_TYPES})
        except core.Error as exc:
            raise ValueError(f"Cannot choose sections for '{source.name}': {exc}") from None
        mps_s = time.perf_counter() - started
        if not result.planes:
            raise ValueError(f"No plane of '{source.name}' reaches the threshold "
                             f"{self.threshold:g}: lower it or choose a plane count")
        facts = result_facts(result)

        started = time.perf_counter()
        sections = slicer.slice([p.plane for p in result.planes],
                                section_objects.slice_options(self.thickness))
        slice_s = time.perf_counter() - started
        started = time.perf_counter()
        created, records = [], []
        window_manager = context.window_manager
        window_manager.progress_begin(0, len(sections))
        try:
            collection = section_objects.section_collection(context.scene, source)
            for index, (section, plane) in enumerate(zip(sections, facts["planes"])):
                window_manager.progress_update(index)
                if section.empty:
                    continue
                obj = section_objects.create(context.scene, source, section, self.thickness,
                                             collection=collection,
                                             name=f"{source.name} MPS {index + 1:03d}")
                obj[MPS_KEY] = {
                    "rank": index + 1, "bin_weight": plane["bin_weight"],
                    "covered": ", ".join(f"{c['label']} ({c['coverage']:.2f})"
                                         for c in plane["covered"]),
                }
                created.append(obj)
                records.append(dict(
                    name=obj.name, origin=section.plane.origin.tolist(),
                    normal=section.plane.normal.tolist(), area=float(section.area),
                    num_outer=int(section.num_outer), num_holes=int(section.num_holes),
                    has_closed_chains=bool(section.has_closed_chains)))
        finally:
            window_manager.progress_end()
        if not created:
            raise ValueError(f"None of the {len(sections)} chosen planes cuts '{source.name}'")
        helpers = show_features(context.scene, source, result) if self.show_features else []
        _select_only(context, created)
        last_run.update(helpers=[o.name for o in helpers], source=source.name, objects=[o.name for o in created], sections=records,
                        mps=facts, weight_map=result.weight_map, mps_s=mps_s, slice_s=slice_s,
                        build_scene_s=time.perf_counter() - started)
        self.report({'INFO'}, f"Added {len(created)} minimal sections of '{source.name}' "
                              f"({len(result.features)} features, {mps_s:.2f} s)")
        return {'FINISHED'}


class PLANAR_SECTIONS_PT_minimal_sections(bpy.types.Panel):
    """Sidebar > Sections > Minimal Sections: the operator with its main settings (the rest in
    the redo panel)."""

    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sections"
    bl_label = "Minimal Sections"
    bl_parent_id = "PLANAR_SECTIONS_PT_main"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        layout.operator(PLANAR_SECTIONS_OT_generate_minimal_sections.bl_idname)
        obj = context.active_object
        record = obj.get(MPS_KEY) if obj is not None else None
        if record is not None:
            layout.label(text=f"Plane {record['rank']}: bin weight {record['bin_weight']:.2f}")
            for part in str(record["covered"]).split(", "):
                layout.label(text=part)


classes = (PLANAR_SECTIONS_OT_generate_minimal_sections, PLANAR_SECTIONS_PT_minimal_sections)


register, unregister = bpy.utils.register_classes_factory(classes)
