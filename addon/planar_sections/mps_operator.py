# SPDX-License-Identifier: GPL-3.0-or-later
"""Generate Minimal Sections (issue 3, thesis Chapter 4): the core picks the few planes a person
would choose (features, plane-space cover, refinement) and this operator builds them as ordinary
section objects (section_objects.create), in the source's section collection.

Each created object keeps its explanation in ``object["ps_mps"]``: the bin weight and the
features the plane covers (type, label, coverage, weight, score). The last run's facts are in
:data:`last_run` for the command line's report.

Two ways to run: ``execute()`` (scripts, the command line, the redo panel) calls the core and
builds the sections at once; ``invoke()`` (a click, F3) runs the core on a worker thread
(:class:`MpsJob`, the GIL released by the binding) and goes modal: after a second the progress
(stage and percentage) shows in the status bar and the cursor, Esc cancels the core run
(``core.Progress.cancel``) and leaves the scene untouched. Both build with the same function.
"""

import threading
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
# The modal path's latest job and the progress text it last showed (for the UI tests).
modal_state = {"job": None, "text": None, "ended": None}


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
PLANE_SPACE_PREFIX = "Plane Space: "
# A run shows its progress once it has taken this long (seconds).
PROGRESS_AFTER_S = 1.0
# Esc waits this long for the core to stop before the operator returns anyway (seconds).
CANCEL_WAIT_S = 0.5


def plane_space_image_name(source):
    return f"{PLANE_SPACE_PREFIX}{source.name}"


def weight_map_rgba(weight_map):
    """(rows, cols, 4) float32 greyscale of the (θ, φ) weight map: black 0, white the maximum."""
    weight_map = np.asarray(weight_map, dtype=np.float32)
    rows, cols = weight_map.shape
    peak = float(weight_map.max()) if weight_map.size else 0.0
    grey = np.clip(weight_map / (peak or 1.0), 0.0, 1.0)
    rgba = np.empty((rows, cols, 4), dtype=np.float32)
    rgba[..., 0] = rgba[..., 1] = rgba[..., 2] = grey
    rgba[..., 3] = 1.0
    return rgba


def plane_space_image(source, weight_map):
    """The image 'Plane Space: <model>' (θ 0–360° left to right, φ −90–90° bottom to top, one
    pixel per (θ, φ) bin), made or replaced; packed so it is saved with the .blend."""
    rgba = weight_map_rgba(weight_map)
    rows, cols = rgba.shape[:2]
    name = plane_space_image_name(source)
    image = bpy.data.images.get(name)
    if image is not None and tuple(image.size) != (cols, rows):
        bpy.data.images.remove(image)
        image = None
    if image is None:
        image = bpy.data.images.new(name, cols, rows, alpha=False)
    image.pixels.foreach_set(rgba.ravel())  # row 0 is the bottom row: φ = −90°
    image.update()
    try:
        image.pack()
    except RuntimeError:  # packing needs pixels in memory; without it the image still shows
        pass
    image.preview_ensure()
    return image


def _palette(count):
    """`count` distinct, saturated colours (golden-ratio hues)."""
    import colorsys

    return [(*colorsys.hsv_to_rgb((0.13 + 0.618034 * k) % 1.0, 0.65, 0.95), 1.0)
            for k in range(count)]


def features_collection_name(source):
    return f"Features: {source.name}"


def show_features(scene, source, result, core_mesh=None):
    """The features as wire helper objects in the collection 'Features: <model>' (replaced on
    each run): planes (symmetry planes, capsules at the middle of their d range) as squares, axes
    (spindles) as lines, in the model's world coordinates; with ridges, the ridge and valley
    curves as polylines (one object each); with segments and the core mesh `core_mesh` (world
    space), a copy of the model coloured by segment. Not rendered."""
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
    created += _ridge_objects(collection, result, center, scale)
    if core_mesh is not None and int(result.num_segments) > 0:
        created.append(_segment_object(collection, source, result, core_mesh))
    return created


def _ridge_objects(collection, result, center, scale):
    """The kept ridge curves, and the valley curves, each as one wire mesh of edge chains."""
    created = []
    curves = result.ridges
    for valley, kind in ((False, "ridge"), (True, "valley")):
        chosen = [c for c in curves if bool(c["valley"]) == valley]
        if not chosen:
            continue
        vertices, edges = [], []
        for curve in chosen:
            points = center + np.asarray(curve["points"], dtype=float) / scale
            first = len(vertices)
            vertices.extend(tuple(map(float, p)) for p in points)
            edges.extend((first + k, first + k + 1) for k in range(len(points) - 1))
        mesh = bpy.data.meshes.new(f"{kind.capitalize()} curves")
        mesh.from_pydata(vertices, edges, [])
        obj = bpy.data.objects.new(mesh.name, mesh)
        obj.display_type = 'WIRE'
        obj.hide_render = True
        obj.show_in_front = True
        obj.color = (0.9, 0.2, 0.1, 1.0) if not valley else (0.1, 0.4, 0.95, 1.0)
        obj[FEATURE_KEY] = {"type": f"{kind}_curves", "form": "polyline",
                            "label": f"{len(chosen)} {kind} curves",
                            "count": len(chosen),
                            "length": float(sum(c["length"] for c in chosen)),
                            "weight": 0.0, "score": 0.0}
        collection.objects.link(obj)
        created.append(obj)
    return created


SEGMENT_ATTRIBUTE = "ps_segment"


def _segment_object(collection, source, result, core_mesh):
    """A copy of the model (the triangles the core segmented, world space) with one material per
    segment (viewport colour and render), the face attribute 'ps_segment' (−1: none) and the
    colour attribute 'ps_segment_color' (Solid shading > Attribute)."""
    from . import mesh_transfer

    face_segment = np.asarray(result.face_segment, dtype=np.int32)
    mesh = mesh_transfer.mesh_from_arrays(f"Segments: {source.name}",
                                          np.asarray(core_mesh.vertices),
                                          np.asarray(core_mesh.triangles))
    count = int(result.num_segments)
    colours = _palette(count)
    grey = (0.5, 0.5, 0.5, 1.0)
    for k in range(count):
        name = f"PS Segment {k}"
        material = bpy.data.materials.get(name) or bpy.data.materials.new(name)
        material.diffuse_color = colours[k]
        mesh.materials.append(material)
    none_name = "PS Segment none"
    material = bpy.data.materials.get(none_name) or bpy.data.materials.new(none_name)
    material.diffuse_color = grey
    mesh.materials.append(material)
    indices = np.where(face_segment >= 0, face_segment, count).astype(np.int32)
    mesh.polygons.foreach_set("material_index", indices)
    attribute = mesh.attributes.new(SEGMENT_ATTRIBUTE, 'INT', 'FACE')
    attribute.data.foreach_set("value", face_segment)
    table = np.array(colours + [grey], dtype=np.float32)
    corner = np.repeat(table[indices], 3, axis=0)  # triangles: three corners per face
    colour = mesh.attributes.new(f"{SEGMENT_ATTRIBUTE}_color", 'BYTE_COLOR', 'CORNER')
    colour.data.foreach_set("color", corner.ravel())
    mesh.update()
    obj = bpy.data.objects.new(mesh.name, mesh)
    obj.hide_render = True
    obj[FEATURE_KEY] = {"type": "segments", "form": "mesh",
                        "label": f"{count} segments", "count": count, "weight": 0.0, "score": 0.0}
    collection.objects.link(obj)
    return obj


class MpsJob:
    """One core run on a worker thread: the modal operator starts it, polls `done` and
    `status()` from its timer, and `cancel()`s it on Esc. The binding releases the GIL, so
    Blender stays responsive while the core works."""

    def __init__(self, core, mesh, options):
        self.core = core
        self.progress = core.Progress()
        self.result = None
        self.error = None
        self.seconds = 0.0
        self._started = time.perf_counter()
        self._thread = threading.Thread(target=self._work, args=(mesh, options), daemon=True,
                                        name="planar-sections-mps")

    def start(self):
        self._started = time.perf_counter()
        self._thread.start()
        return self

    def _work(self, mesh, options):
        try:
            self.result = self.core.generate_minimal_sections(mesh, progress=self.progress,
                                                              **options)
        except BaseException as exc:  # handed to the main thread
            self.error = exc
        self.seconds = time.perf_counter() - self._started

    @property
    def done(self):
        return not self._thread.is_alive()

    @property
    def elapsed(self):
        return time.perf_counter() - self._started

    @property
    def cancelled(self):
        error = self.error
        return error is not None and getattr(error, "code", None) == self.core.ErrorCode.CANCELLED

    def status(self):
        """(stage, fraction 0–1) of the core run."""
        return self.progress.stage, float(self.progress.fraction)

    def wait(self, timeout=None):
        self._thread.join(timeout)
        return self.done

    def cancel(self, timeout=CANCEL_WAIT_S):
        """Ask the core to stop and wait up to `timeout` for it; True when it has stopped. It
        stops at its next safe point, within a fraction of a second, except inside CGAL's SDF
        segmentation, which cannot be interrupted: then the run ends (and is discarded) in the
        background — nothing reads its result once the operator has returned."""
        self.progress.cancel()
        return self.wait(timeout)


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
    symmetry_voting: BoolProperty(name="Symmetry Voting", default=True,
                                  description="With Symmetry Planes: also look for planes by "
                                              "voting over point pairs with similar curvature, "
                                              "not only the principal and X/Y/Z planes")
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
        description="Add the features (planes and axes, ridge and valley curves, a copy of "
                    "the model coloured by segment) as helper objects in the collection "
                    "'Features: <model>'")
    thickness: _thickness_property()

    @classmethod
    def poll(cls, context):
        return _poll_source(cls, context)

    def draw(self, context):
        draw_settings(self.layout, self)

    def core_options(self):
        """The keyword arguments of core.generate_minimal_sections for these settings."""
        return dict(
            threshold=self.threshold, target_planes=self.count if self.mode == 'COUNT' else 0,
            global_axes=self.global_axes, global_pca=self.global_pca,
            symmetry_planes=self.symmetry_planes, symmetry_voting=self.symmetry_voting,
            refine=self.refine,
            segments=self.segments, symmetry_axes=self.symmetry_axes, ridges=self.ridges,
            cover_segments=self.cover_segments,
            weights={name: getattr(self, f"weight_{name}") for name in FEATURE_TYPES})

    def run(self, context):
        core = native_module.core
        last_run.clear()
        source = source_object(context)
        slicer, mesh = slicer_cache.get(source, context.evaluated_depsgraph_get())
        started = time.perf_counter()
        try:
            result = core.generate_minimal_sections(mesh, **self.core_options())
        except core.Error as exc:
            raise ValueError(f"Cannot choose sections for '{source.name}': {exc}") from None
        return self.build(context, source, slicer, mesh, result, time.perf_counter() - started)

    # The modal path (a click in the panel, F3): the core on a worker thread.
    def invoke(self, context, event):
        if bpy.app.background or context.window is None:
            return self.execute(context)
        try:
            self.start_job(context)
        except (slicer_cache.SourceError, ValueError) as exc:
            self.report({'ERROR'}, str(exc))
            return {'CANCELLED'}
        window_manager = context.window_manager
        self._timer = window_manager.event_timer_add(0.1, window=context.window)
        window_manager.modal_handler_add(self)
        return {'RUNNING_MODAL'}

    def start_job(self, context):
        """Starts the core run of these settings on a worker thread (self._job)."""
        source = source_object(context)
        _slicer, mesh = slicer_cache.get(source, context.evaluated_depsgraph_get())
        last_run.clear()
        self._source_name = source.name
        self._timer = None
        self._showing = False
        self._job = MpsJob(native_module.core, mesh, self.core_options()).start()
        modal_state.update(job=self._job, text=None, ended=None)
        return self._job

    def modal(self, context, event):
        job = self._job
        if event.type == 'ESC' and event.value == 'PRESS':
            stopped = job.cancel()
            self._end_modal(context)
            self.report({'WARNING'}, "Generate Minimal Sections cancelled" + (
                "" if stopped else " (the segmentation finishes in the background)"))
            return {'CANCELLED'}
        if event.type != 'TIMER':
            return {'PASS_THROUGH'}  # navigate the view while the core works
        if not job.done:
            self._show_progress(context, job)
            return {'PASS_THROUGH'}
        self._end_modal(context)
        return self.finish_job(context, job)

    def finish_job(self, context, job):
        """Builds the sections of a finished MpsJob (the modal path's end), with execute()'s
        error handling: readable reports, {'CANCELLED'} and the scene untouched on failure."""
        core = native_module.core

        def build():
            if job.error is not None:
                if job.cancelled:
                    self.report({'WARNING'}, "Generate Minimal Sections cancelled")
                    return {'CANCELLED'}
                if isinstance(job.error, core.Error):
                    raise ValueError(f"Cannot choose sections for '{self._source_name}': "
                                     f"{job.error}")
                raise job.error
            source = bpy.data.objects.get(self._source_name)
            if source is None:
                raise ValueError(f"'{self._source_name}' was removed during the run")
            slicer, mesh = slicer_cache.get(source, context.evaluated_depsgraph_get())
            return self.build(context, source, slicer, mesh, job.result, job.seconds)

        return self.guarded(build)

    def _show_progress(self, context, job):
        if job.elapsed < PROGRESS_AFTER_S:
            return
        stage, fraction = job.status()
        window_manager = context.window_manager
        if not self._showing:
            window_manager.progress_begin(0, 100)
            self._showing = True
        window_manager.progress_update(int(round(100 * fraction)))
        text = (f"Minimal sections: {stage} {100 * fraction:.0f}% "
                f"({job.elapsed:.1f} s) \u2014 Esc to cancel")
        modal_state["text"] = text
        if context.workspace is not None:
            context.workspace.status_text_set(text)
        if context.area is not None:
            context.area.header_text_set(text)

    def _end_modal(self, context):
        modal_state["ended"] = time.perf_counter()
        window_manager = context.window_manager
        if getattr(self, "_timer", None) is not None:
            window_manager.event_timer_remove(self._timer)
            self._timer = None
        if self._showing:
            window_manager.progress_end()
            self._showing = False
        if context.workspace is not None:
            context.workspace.status_text_set(None)
        if context.area is not None:
            context.area.header_text_set(None)

    def build(self, context, source, slicer, mesh, result, mps_s):
        """The chosen planes as section objects (and the helpers, the plane-space image)."""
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
        helpers = show_features(context.scene, source, result, mesh) if self.show_features else []
        image = plane_space_image(source, result.weight_map)
        _select_only(context, created)
        last_run.update(helpers=[o.name for o in helpers], source=source.name, objects=[o.name for o in created], sections=records,
                        mps=facts, weight_map=result.weight_map, mps_s=mps_s, slice_s=slice_s,
                        plane_space_image=image.name,
                        build_scene_s=time.perf_counter() - started)
        self.report({'INFO'}, f"Added {len(created)} minimal sections of '{source.name}' "
                              f"({len(result.features)} features, {mps_s:.2f} s)")
        return {'FINISHED'}


def draw_settings(layout, settings):
    """The operator's settings: in its redo panel (``settings`` = the operator) and in the
    sidebar panel (the operator's last-used properties, which the next run starts from)."""
    layout.use_property_split = True
    layout.prop(settings, "mode")
    layout.prop(settings, "threshold" if settings.mode == 'THRESHOLD' else "count")
    col = layout.column(heading="Features")
    col.prop(settings, "global_axes")
    col.prop(settings, "global_pca")
    col.prop(settings, "symmetry_planes")
    sub = col.column()
    sub.active = settings.symmetry_planes
    sub.prop(settings, "symmetry_voting")
    col.prop(settings, "symmetry_axes")
    col.prop(settings, "ridges")
    col.prop(settings, "segments")
    sub = col.column()
    sub.active = settings.segments
    sub.prop(settings, "cover_segments")
    col = layout.column(heading="Weights")
    for name in FEATURE_TYPES:
        col.prop(settings, f"weight_{name}")
    layout.prop(settings, "refine")
    layout.prop(settings, "show_features")
    layout.prop(settings, "thickness")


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
        settings = context.window_manager.operator_properties_last(
            PLANAR_SECTIONS_OT_generate_minimal_sections.bl_idname)
        if settings is not None:
            draw_settings(layout.column(), settings)
        obj = context.active_object
        record = obj.get(MPS_KEY) if obj is not None else None
        if record is not None:
            layout.label(text=f"Plane {record['rank']}: bin weight {record['bin_weight']:.2f}")
            for part in str(record["covered"]).split(", "):
                layout.label(text=part)
        image = panel_plane_space_image(context)
        if image is not None:
            layout.label(text="Plane space (\u03b8 0\u2013360\u00b0, \u03c6 \u221290\u201390\u00b0):")
            preview = image.preview_ensure() if hasattr(image, "preview_ensure") else image.preview
            if preview is not None and preview.icon_id:
                layout.template_icon(icon_value=preview.icon_id, scale=8.0)


def panel_plane_space_image(context):
    """The last run's plane-space image of the active object's source, if any."""
    source = source_object(context)
    if source is None:
        return None
    return bpy.data.images.get(plane_space_image_name(source))


classes = (PLANAR_SECTIONS_OT_generate_minimal_sections, PLANAR_SECTIONS_PT_minimal_sections)


register, unregister = bpy.utils.register_classes_factory(classes)
