# SPDX-License-Identifier: GPL-3.0-or-later
"""Build Poly-postor (issue 6, thesis 7.6): the operator, its panel and menu entry.

The planes are the selected section objects of the model, or its automatic minimal sections
(MPS, by threshold, count, or grown until the silhouette matches within an IoU tolerance:
polypostor_planes.py). For every plane the model is rendered orthographically from both sides
(Cycles, CPU) into textures, and ONE impostor object of textured quads is built
(polypostor.py), optionally with a crowd of its instances. The silhouette match (IoU per view
of 8 around the model) is stored on the object (``object["ps_polypostor"]``) and, with timings
and triangle counts, in :data:`last_run` for the command line's report.
"""

import math
import tempfile
import time

import bpy
import numpy as np
from bpy.props import EnumProperty, FloatProperty, IntProperty, StringProperty

from . import native_module, polypostor, polypostor_planes, section_objects, slicer_cache
from .operators import _SectionOperator, _select_only, poll_core_object_mode, poll_fail, source_object

# What the last run did (read by the command line for its report).
last_run = {}


def _selected_sections(context, source):
    return [o for o in context.selected_objects
            if section_objects.is_section(o) and o.planar_section.source == source]


class PLANAR_SECTIONS_OT_build_polypostor(_SectionOperator, bpy.types.Operator):
    """Render the model from both sides of each section plane and build a light-weight textured impostor (and a crowd of it)"""

    bl_idname = "planar_sections.build_polypostor"
    bl_label = "Build Poly-postor"

    planes_from: EnumProperty(
        name="Planes", default='AUTO',
        items=(('AUTO', "Auto", "The selected sections of the model, or else its minimal sections"),
               ('MPS', "Minimal Sections", "The model's automatic minimal sections (MPS)"),
               ('SELECTED', "Selected Sections", "The planes of the selected section objects")))
    mode: EnumProperty(
        name="By", default='TOLERANCE',
        items=(('THRESHOLD', "Threshold", "MPS planes while the best bin weighs at least the threshold"),
               ('COUNT', "Count", "A fixed number of MPS planes"),
               ('TOLERANCE', "Silhouette", "MPS planes, then more below the threshold, until the "
                                           "poly-postor's silhouette matches the model's (thesis 7.6)")))
    threshold: FloatProperty(name="Threshold", default=1.0, min=0.0, soft_max=5.0, precision=2,
                             description="Minimum bin weight of a chosen MPS plane")
    count: IntProperty(name="Planes", default=5, min=1, max=64, description="Number of MPS planes")
    tolerance: FloatProperty(name="IoU Tolerance", default=0.82, min=0.05, max=1.0, precision=2,
                             description="Mean intersection over union of the poly-postor's and "
                                         "the model's silhouettes (8 views) to reach")
    max_planes: IntProperty(name="Max Planes", default=12, min=1, max=64,
                            description="At most this many planes when growing to the tolerance")
    depth_mode: EnumProperty(
        name="Texture Depth", default='AUTO',
        items=(('AUTO', "Auto", "The depth that matches the silhouettes best (whole model or a slab)"),
               ('FULL', "Whole Model", "Each texture shows the whole model (the thesis's textures)"),
               ('SLAB', "Slab", "Each texture shows only the solid within Depth of its plane")))
    depth: FloatProperty(name="Depth", default=0.05, min=0.001, max=1.0, precision=3,
                         description="Slab half-depth, as a fraction of the model's largest extent")
    resolution: IntProperty(name="Resolution", default=256, min=8, max=4096,
                            description="Texture size in pixels (square)")
    samples: IntProperty(name="Samples", default=16, min=1, max=4096,
                         description="Cycles samples per texture pixel")
    crowd: IntProperty(name="Crowd", default=0, min=0, max=100000,
                       description="Instances of the poly-postor in a crowd (0: none)")
    spacing: FloatProperty(name="Spacing", default=1.3, min=0.1, soft_max=5.0,
                           description="Crowd grid spacing, in model footprints")
    seed: IntProperty(name="Seed", default=0, min=0, description="Random yaw of the crowd")
    texture_dir: StringProperty(name="Texture Folder", default="", subtype='DIR_PATH',
                                options={'SKIP_SAVE'},
                                description="Where the textures are written (a temporary folder "
                                            "when empty); they are packed into the .blend")

    @classmethod
    def poll(cls, context):
        if not poll_core_object_mode(cls, context):
            return False
        if source_object(context) is None:
            return poll_fail(cls, "Select a mesh object (or its sections)")
        return True

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.prop(self, "planes_from")
        if self.planes_from != 'SELECTED':
            layout.prop(self, "mode")
            if self.mode == 'THRESHOLD':
                layout.prop(self, "threshold")
            elif self.mode == 'COUNT':
                layout.prop(self, "count")
            else:
                layout.prop(self, "tolerance")
                layout.prop(self, "max_planes")
        layout.prop(self, "depth_mode")
        if self.depth_mode == 'SLAB':
            layout.prop(self, "depth")
        layout.prop(self, "resolution")
        layout.prop(self, "samples")
        layout.prop(self, "crowd")
        if self.crowd:
            layout.prop(self, "spacing")
            layout.prop(self, "seed")

    def _planes(self, context, core, source, mesh, extent):
        fixed = {'AUTO': None, 'FULL': math.inf, 'SLAB': self.depth * extent}[self.depth_mode]
        sections = _selected_sections(context, source)
        if self.planes_from == 'SELECTED' and not sections:
            raise ValueError(f"Select one or more sections of '{source.name}' (or use Minimal Sections)")
        if sections and self.planes_from != 'MPS':
            planes = [section_objects.plane_of(o) for o in sections]
            views = polypostor_planes.views(core)
            depths = [fixed] if fixed is not None else [
                f * extent for f in polypostor_planes.DEPTH_FRACTIONS]
            depth, _ = polypostor_planes.best_depth(core, mesh, planes, depths, views)
            return dict(planes=planes, sources=["section"] * len(planes), depth=depth,
                        history=[], sections=[o.name for o in sections])
        chosen = polypostor_planes.choose_planes(
            core, mesh, mode=self.mode, threshold=self.threshold, count=self.count,
            tolerance=self.tolerance, max_planes=self.max_planes, depth=fixed)
        chosen["sections"] = []
        return chosen

    def run(self, context):
        core = native_module.core
        last_run.clear()
        source = source_object(context)
        started = time.perf_counter()
        _slicer, mesh = slicer_cache.get(source, context.evaluated_depsgraph_get())
        extent = polypostor_planes.mesh_extent(mesh)
        if not extent > 0.0:
            raise ValueError(f"'{source.name}' has no extent to render")
        chosen = self._planes(context, core, source, mesh, extent)
        planes, depth = chosen["planes"], chosen["depth"]
        planes_s = time.perf_counter() - started

        started = time.perf_counter()
        frames = [core.fit_frame(mesh, plane, self.resolution) for plane in planes]
        slabs = None
        if math.isfinite(depth):
            slabs = [core.rasterize_slab_silhouette(mesh, frame, depth) for frame in frames]
        directory = bpy.path.abspath(self.texture_dir) if self.texture_dir else \
            tempfile.mkdtemp(prefix="planar_sections_polypostor_")
        window_manager = context.window_manager
        window_manager.progress_begin(0, 2 * len(frames))
        try:
            textures = polypostor.render_textures(
                context.scene, source, frames, directory, self.resolution, self.samples,
                slab_masks=slabs, progress=window_manager.progress_update)
        finally:
            window_manager.progress_end()
        render_s = time.perf_counter() - started

        started = time.perf_counter()
        match = polypostor_planes.evaluate(core, mesh, planes, depth, self.resolution,
                                           polypostor_planes.VIEW_RESOLUTION)
        match_s = time.perf_counter() - started
        iou = [float(v) for v in match.iou]
        facts = dict(mean_iou=float(match.mean_iou), min_iou=float(match.min_iou), iou=iou,
                     depth=float(depth) if math.isfinite(depth) else -1.0,
                     resolution=int(self.resolution))
        started = time.perf_counter()
        impostor = polypostor.build_impostor(context.scene, source, frames, textures, facts=facts)
        crowd = None
        if self.crowd > 0:
            footprint = max(float(v) for v in (np.asarray(mesh.bounds()[1]) - np.asarray(mesh.bounds()[0]))[:2])
            spacing = self.spacing * max(footprint, 1e-6)
            corners = np.asarray(mesh.bounds())
            location = (float(corners[1][0]) + spacing * (math.ceil(math.sqrt(self.crowd)) / 2.0 + 1.0),
                        float((corners[0][1] + corners[1][1]) / 2.0), float(corners[0][2]))
            crowd = polypostor.build_crowd(context.scene, impostor, source.name, self.crowd,
                                           spacing, self.seed, location)
        build_s = time.perf_counter() - started
        _select_only(context, [impostor])

        impostor_tris = polypostor.triangle_count(impostor)
        model_tris = int(mesh.num_triangles)
        last_run.update(
            source=source.name, impostor=impostor.name, crowd=crowd.name if crowd else None,
            crowd_count=int(self.crowd), planes=[dict(
                origin=np.asarray(p.origin).tolist(), normal=np.asarray(p.normal).tolist(),
                source=s, frame=dict(origin=np.asarray(f.origin).tolist(),
                                     x_axis=np.asarray(f.x_axis).tolist(),
                                     y_axis=np.asarray(f.y_axis).tolist(),
                                     size=float(f.pixel_size * f.width)),
                textures=dict(front=t[0], back=t[1]))
                for p, s, f, t in zip(planes, chosen["sources"], frames, textures)],
            sections=chosen["sections"], depth=depth, depth_fraction=depth / extent,
            history=chosen["history"], views=np.asarray(match.views).tolist(), iou=iou,
            mean_iou=float(match.mean_iou), min_iou=float(match.min_iou),
            view_frames=list(match.view_frames), texture_dir=directory,
            triangles=dict(model=model_tris, impostor=impostor_tris,
                           crowd_impostors=impostor_tris * int(self.crowd),
                           crowd_models=model_tris * int(self.crowd)),
            timings=dict(planes=planes_s, textures=render_s, match=match_s, build_scene=build_s))
        self.report({'INFO'}, f"Poly-postor of '{source.name}': {len(planes)} planes, "
                              f"{impostor_tris} triangles (model {model_tris}), silhouette IoU "
                              f"{match.mean_iou:.2f}" + (f", crowd of {self.crowd}" if crowd else ""))
        return {'FINISHED'}


class PLANAR_SECTIONS_PT_polypostor(bpy.types.Panel):
    """Sidebar > Sections > Poly-postor."""

    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sections"
    bl_label = "Poly-postor"
    bl_parent_id = "PLANAR_SECTIONS_PT_main"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        layout.operator(PLANAR_SECTIONS_OT_build_polypostor.bl_idname)
        obj = context.active_object
        record = obj.get(polypostor.POLYPOSTOR_KEY) if obj is not None else None
        if record is not None:
            layout.label(text=f"{record['planes']} planes, silhouette IoU {record['mean_iou']:.2f}")


def _menu_entry(self, context):
    self.layout.operator(PLANAR_SECTIONS_OT_build_polypostor.bl_idname, icon='IMAGE_PLANE')


classes = (PLANAR_SECTIONS_OT_build_polypostor, PLANAR_SECTIONS_PT_polypostor)
_register_classes, _unregister_classes = bpy.utils.register_classes_factory(classes)


def register():
    _register_classes()
    menu = getattr(bpy.types, "PLANAR_SECTIONS_MT_object", None)
    if menu is not None:
        menu.append(_menu_entry)


def unregister():
    menu = getattr(bpy.types, "PLANAR_SECTIONS_MT_object", None)
    if menu is not None:
        menu.remove(_menu_entry)
    _unregister_classes()
