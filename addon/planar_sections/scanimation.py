# SPDX-License-Identifier: GPL-3.0-or-later
"""Scanimation scenes (issue 6, thesis Section 7.4): n animation frames × m slices interleaved
into one stationary set of sections, with the slotted viewing apparatus that plays them.

The core lays the n·m planes out and cuts each frame's sections (``_core.scanimation_layout``,
``scanimation_frame_sections``); this module gathers the frames' surfaces from Blender and builds
the scene "Scanimation: <name>":

* the sections, ordinary sourceless section objects (``obj.planar_section``, contours stored, so
  they move, re-build and export to cut sheets like imported ones), collection
  "Scanimation Sections: <name>", pass index k + 1 and ``obj["ps_scanimation"]`` = index k,
  frame i, slice j, position (nj+i)/(nm) and the source frame;
* linear: a grille of slits parallel to the sections, width ``slit_ratio`` of a slab, one every m
  slabs, placed between the camera and the model and keyed (constant interpolation) to slide one
  slab per scene frame, so that at scene frame i + 1 it shows exactly the sections of animation
  frame i; an orthographic camera looking through it, perpendicular to the axis;
* radial: the sections on a turntable (an empty at the axis, a hub cylinder of the hub radius
  the sections are glued to) keyed to turn one step 360°/(nm) back per scene frame, under a
  stationary disc with m radial slits; an orthographic camera looking down the axis.

The scene's frame range is 1..n; its render settings are Cycles on the CPU (headless) at a small
resolution. Nothing here calls operators, so it runs the same from the UI and the command line.
"""

import math

import bmesh
import bpy
import numpy as np
from mathutils import Matrix, Vector

from . import cycles_render, mesh_transfer, native_module, section_objects

SCANIMATION_KEY = "ps_scanimation"
APPARATUS_KEY = "ps_scanimation_apparatus"
AXES = ("X", "Y", "Z")
GRILLE_MATERIAL = "Planar Sections Grille"
MAX_SECTIONS = 4096  # each section is a Blender object: beyond this the scene gets sluggish


class ScanimationError(ValueError):
    """Input that cannot become a scanimation: a message for the artist."""


# --- the frames' surfaces ----------------------------------------------------------------------

def frame_numbers(frame_start, frame_end, count=None):
    """``count`` scene frames spread evenly over [frame_start, frame_end] (both ends included),
    or every frame when count is None."""
    if frame_end < frame_start:
        raise ScanimationError(f"the frame range {frame_start}:{frame_end} is empty")
    if count is None:
        return list(range(frame_start, frame_end + 1))
    if count < 1:
        raise ScanimationError("a scanimation needs at least one frame")
    if count == 1:
        return [frame_start]
    span = frame_end - frame_start
    frames = [frame_start + round(i * span / (count - 1)) for i in range(count)]
    if len(set(frames)) != len(frames):
        raise ScanimationError(f"{count} frames do not fit in {frame_start}:{frame_end} "
                               f"({span + 1} frames)")
    return frames


def check_count(frames, slices):
    """Raise ScanimationError when n·m sections would be too many objects for a scene."""
    if frames * int(slices) > MAX_SECTIONS:
        raise ScanimationError(f"{frames} frames × {slices} slices = {frames * int(slices)} "
                               f"sections is more than {MAX_SECTIONS} (one object each): use "
                               f"fewer frames or slices")


def _core_mesh(obj, depsgraph, what):
    core = native_module.core
    if obj is None or obj.type != 'MESH':
        kind = "nothing" if obj is None else f"a {obj.type.lower()}"
        raise ScanimationError(f"{what} is {kind}, not a mesh")
    vertices, triangles = mesh_transfer.world_arrays(obj, depsgraph)
    if len(triangles) == 0:
        raise ScanimationError(f"{what} ('{obj.name}') has no faces")
    if not np.isfinite(vertices).all():
        raise ScanimationError(f"{what} ('{obj.name}') has NaN or infinite coordinates")
    try:
        return core.Mesh(vertices, triangles)
    except core.Error as exc:
        raise ScanimationError(f"{what} ('{obj.name}') cannot be sliced: {exc}") from exc


def animated_surfaces(scene, obj, frames):
    """The evaluated surface of ``obj`` (shape keys, armature, modifiers, its own animation) at
    each scene frame, in world space; the scene's current frame is restored."""
    if obj.type != 'MESH':
        raise ScanimationError(f"'{obj.name}' is a {obj.type.lower()}, not a mesh")
    current = scene.frame_current, scene.frame_subframe
    meshes = []
    try:
        for frame in frames:
            scene.frame_set(frame)
            depsgraph = bpy.context.evaluated_depsgraph_get()
            meshes.append(_core_mesh(obj, depsgraph, f"frame {frame} of '{obj.name}'"))
    finally:
        scene.frame_set(current[0], subframe=current[1])
    return meshes


def object_surfaces(objects):
    """The surfaces of an ordered list of objects (one per animation frame), world space."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    return [_core_mesh(obj, depsgraph, f"object {i + 1}") for i, obj in enumerate(objects)]


def all_alike(meshes):
    """True when every surface is the first one (nothing moves: the object is not animated
    over the range)."""
    first = meshes[0]
    return all(m.num_vertices == first.num_vertices and m.num_triangles == first.num_triangles
               and np.array_equal(np.asarray(m.vertices), np.asarray(first.vertices))
               for m in meshes[1:])


def union_bounds(meshes):
    lows, highs = zip(*(m.bounds() for m in meshes))
    return np.min(lows, axis=0), np.max(highs, axis=0)


# --- the scene ---------------------------------------------------------------------------------

def _grille_material():
    material = bpy.data.materials.get(GRILLE_MATERIAL)
    if material is None:
        material = bpy.data.materials.new(GRILLE_MATERIAL)
        material.diffuse_color = (0.05, 0.05, 0.06, 1.0)
        material.use_nodes = True
        bsdf = material.node_tree.nodes.get("Principled BSDF")
        if bsdf is not None:
            bsdf.inputs["Base Color"].default_value = (0.02, 0.02, 0.025, 1.0)
            bsdf.inputs["Roughness"].default_value = 0.9
    return material


def _plate(core, scene, name, plane, rings, thickness, collection):
    """The grille or disc: a sourceless section object (its outline and slit holes stored as
    contours, so it goes onto the cut sheets with the sections), dark, casting no shadow."""
    options = section_objects.slice_options(thickness)
    section = core.build_section(
        plane, [np.ascontiguousarray(r, dtype=np.float64) for r in rings], options)
    obj = section_objects.create(scene, None, section, thickness, collection=collection, name=name)
    obj.data.materials[0] = _grille_material()
    obj.planar_section.live = False  # it slides (keyframed): nothing to re-slice
    obj[APPARATUS_KEY] = True
    obj.visible_shadow = False  # light reaches the sections as if through a thin sheet
    return obj


def _rectangle(x0, x1, y0, y1):
    return np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], dtype=np.float64)


def _constant_keys(obj, path):
    action = obj.animation_data.action if obj.animation_data else None
    if action is None:
        return
    for curve in action.fcurves:
        if curve.data_path == path:
            for key in curve.keyframe_points:
                key.interpolation = 'CONSTANT'


def _camera(scene, collection, name, location, look, up, ortho_scale):
    data = bpy.data.cameras.new(name)
    data.type = 'ORTHO'
    data.ortho_scale = ortho_scale
    camera = bpy.data.objects.new(name, data)
    camera.location = Vector(location)
    camera.rotation_euler = _look_rotation(look, up).to_euler()
    data.clip_start = 1e-3 * ortho_scale
    data.clip_end = 100.0 * ortho_scale
    collection.objects.link(camera)
    scene.camera = camera
    return camera


def _look_rotation(look, up):
    """Rotation of a camera looking along ``look`` with ``up`` as its screen-up direction."""
    back = -Vector(look).normalized()
    right = Vector(up).cross(back).normalized()
    true_up = back.cross(right)
    return Matrix((right, true_up, back)).transposed().to_quaternion()


def _light(collection, name, direction):
    data = bpy.data.lights.new(name, 'SUN')
    data.energy = 3.0
    light = bpy.data.objects.new(name, data)
    light.rotation_euler = _look_rotation(direction, (0.0, 0.0, 1.0)
                                          if abs(direction[2]) < 0.9 else (0.0, 1.0, 0.0)).to_euler()
    collection.objects.link(light)
    return light


def _render_settings(scene, resolution, samples):
    cycles_render.use_cycles_cpu(scene, resolution, samples)
    scene.render.image_settings.color_mode = 'RGB'
    if scene.world is None:
        scene.world = bpy.data.worlds.new("Scanimation world")
    scene.world.color = (0.8, 0.8, 0.78)
    scene.view_settings.view_transform = 'Standard'


def _resolution(width_over_height, longer_side):
    if width_over_height >= 1.0:
        return longer_side, max(8, int(round(longer_side / width_over_height)))
    return max(8, int(round(longer_side * width_over_height))), longer_side


def build(context, name, meshes, source_frames, slices, arrangement='LINEAR', axis='X',
          radial_thickness=0.0, slit_ratio=0.6, resolution=320, samples=16):
    """Build the scanimation scene of the surfaces ``meshes`` (core Meshes, one per animation
    frame, in order; ``source_frames`` are their labels, e.g. scene frame numbers or object
    names). Returns a dict of facts: the scene, the layout, the section objects, the apparatus.
    Raises ScanimationError (or the core's Error, a ValueError) for impossible parameters."""
    core = native_module.core
    if core is None:
        raise ScanimationError(native_module.error)
    n = len(meshes)
    if n < 1:
        raise ScanimationError("a scanimation needs at least one frame")
    check_count(n, slices)
    if not 0.0 < slit_ratio < 1.0:
        raise ScanimationError(f"the slit width must be between 0 and 1 slab, got {slit_ratio}")
    a = AXES.index(axis)
    options = core.ScanimationOptions()
    options.frames = n
    options.slices = int(slices)
    options.axis = a
    options.arrangement = (core.ScanimationArrangement.RADIAL if arrangement == 'RADIAL'
                           else core.ScanimationArrangement.LINEAR)
    options.radial_thickness = float(radial_thickness)
    low, high = union_bounds(meshes)
    layout = core.scanimation_layout(options, low, high)

    scene = bpy.data.scenes.new(f"Scanimation: {name}")
    scene.frame_start, scene.frame_end = 1, n
    scene.frame_current = 1
    if hasattr(scene, "planar_assembly"):
        scene.planar_assembly.show_slits = False  # a glued stack, not a slotted assembly
    sections_collection = bpy.data.collections.new(f"Scanimation Sections: {name}")
    apparatus_collection = bpy.data.collections.new(f"Scanimation Apparatus: {name}")
    scene.collection.children.link(sections_collection)
    scene.collection.children.link(apparatus_collection)

    slice_options = section_objects.slice_options(layout.thickness)
    objects = [None] * (n * layout.options.slices)
    slots = layout.slots
    for i, mesh in enumerate(meshes):
        frame_sections = core.scanimation_frame_sections(layout, i, mesh, slice_options)
        for j, section in enumerate(frame_sections):
            k = n * j + i
            obj = section_objects.create(scene, None, section, layout.thickness,
                                         collection=sections_collection,
                                         name=f"{name} Scan {k:03d} f{i} s{j}")
            obj.pass_index = k + 1
            obj.planar_section.live = False  # rigid pieces of one frame: turning them (the
            # radial turntable) must not rebuild them on every frame
            obj[SCANIMATION_KEY] = {"index": k, "frame": i, "slice": j,
                                    "position": float(slots[k].position),
                                    "source_frame": str(source_frames[i])}
            objects[k] = obj

    if arrangement == 'RADIAL':
        apparatus = _radial_apparatus(core, scene, apparatus_collection, layout, objects, name,
                                      low, high, slit_ratio, resolution)
    else:
        apparatus = _linear_apparatus(core, scene, apparatus_collection, layout, name, low, high,
                                      slit_ratio, resolution)
    _render_settings(scene, apparatus.pop("resolution"), samples)
    return dict(scene=scene, layout=layout, sections=objects, **apparatus)


def _linear_apparatus(core, scene, collection, layout, name, low, high, slit_ratio, longer_side):
    n, m = layout.options.frames, layout.options.slices
    a = layout.options.axis
    axis = np.eye(3)[a]
    d = 0 if a == 1 else 1              # view along +Y (along +X when slicing along Y)
    view = np.eye(3)[d]
    w = layout.slab_width
    center = (low + high) / 2.0
    # the grille's plane: between the camera and the model, facing the camera
    gap = 0.15 * float(np.max(high - low))
    origin = center.copy()
    origin[d] = low[d] - gap
    plane = core.Plane(origin, -view, axis)
    corners = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                        for z in (low[2], high[2])])
    local = np.asarray(plane.to_local(corners))
    x_lo, x_hi = layout.axis_min - origin[a], layout.axis_max - origin[a]
    y_lo, y_hi = float(local[:, 1].min()), float(local[:, 1].max())
    width, height = (x_hi - x_lo), (y_hi - y_lo)
    ortho_scale = 1.1 * max(width, height)
    # the grille covers the camera's frame (the model's extent + 5 % on each side) wherever it
    # slides (by up to n - 1 slabs): a sheet one can cut and slide by hand
    margin = 0.08 * max(width, height)
    outer = _rectangle(x_lo - margin - n * w, x_hi + margin, y_lo - margin, y_hi + margin)
    half = 0.5 * slit_ratio * w
    slits = [_rectangle(x_lo + (p * n + 0.5) * w - half, x_lo + (p * n + 0.5) * w + half, y_lo, y_hi)
             for p in range(m)]  # slits beyond the model would only ever show background
    grille = _plate(core, scene, f"{name} Grille", plane, [outer] + slits, layout.thickness,
                    collection)
    base = grille.location.copy()
    for i in range(n):
        grille.location = base + Vector((axis * (i * w)).tolist())
        grille.keyframe_insert("location", frame=i + 1)
    _constant_keys(grille, "location")
    grille.location = base
    # centred on the model's extent across the view, looking through the grille
    camera_location = (origin + local_center(plane, x_lo, x_hi, y_lo, y_hi)
                       - view * (gap + float(np.max(high - low))))
    up = np.array([0.0, 0.0, 1.0])  # the view is horizontal: Z stays up on screen
    camera = _camera(scene, collection, f"{name} Viewer", camera_location, view, up, ortho_scale)
    # from the viewer, a little above: no sideways shadows between neighbouring slabs
    light = _light(collection, f"{name} Light", (view + np.array([0.0, 0.0, -0.3])).tolist())
    screen_w = abs(float(np.dot(np.asarray(plane.x_axis), _screen_right(view, up))))
    aspect = (width / height) if screen_w > 0.5 else (height / width)
    return dict(grille=grille, camera=camera, light=light, hub=None, turntable=None,
                resolution=_resolution(aspect, longer_side))


def local_center(plane, x_lo, x_hi, y_lo, y_hi):
    """World offset from the plane's origin to the middle of a plane-frame rectangle."""
    return (0.5 * (x_lo + x_hi) * np.asarray(plane.x_axis)
            + 0.5 * (y_lo + y_hi) * np.asarray(plane.y_axis))


def _screen_right(view, up):
    right = np.cross(view, up)
    return right / np.linalg.norm(right)


def _radial_apparatus(core, scene, collection, layout, objects, name, low, high, slit_ratio,
                      longer_side):
    n, m = layout.options.frames, layout.options.slices
    a = layout.options.axis
    axis = np.eye(3)[a]
    u = np.eye(3)[(a + 1) % 3]
    center = np.asarray(layout.center, dtype=np.float64).copy()
    center[a] = 0.5 * (low[a] + high[a])
    radius, hub_radius, step = layout.radius, layout.hub_radius, layout.angle_step
    extent = float(high[a] - low[a])
    # turntable: the sections and their hub turn about the axis
    turntable = bpy.data.objects.new(f"{name} Turntable", None)
    turntable.empty_display_type = 'CIRCLE'
    turntable.empty_display_size = radius
    turntable.location = Vector(center.tolist())
    turntable.rotation_mode = 'QUATERNION'
    collection.objects.link(turntable)
    turntable[APPARATUS_KEY] = True
    hub = _hub(f"{name} Hub", hub_radius, extent, center, axis, collection)
    for obj in objects + [hub]:  # parent without moving (the turntable sits at the centre)
        world = obj.matrix_world.copy()
        obj.parent = turntable
        obj.matrix_parent_inverse = Matrix.Translation(-Vector(center.tolist()))
        obj.matrix_basis = world
    for i in range(n):
        turntable.rotation_quaternion = Matrix.Rotation(-i * step, 4, Vector(axis.tolist())).to_quaternion()
        turntable.keyframe_insert("rotation_quaternion", frame=i + 1)
    _constant_keys(turntable, "rotation_quaternion")
    turntable.rotation_quaternion = (1.0, 0.0, 0.0, 0.0)
    # the stationary disc above the model, m radial slits at angles 2πj/m
    gap = 0.15 * max(extent, radius)
    origin = center + axis * (0.5 * extent + gap)
    plane = core.Plane(origin, axis, u)
    outer = _circle(1.6 * radius, 96)  # covers the square camera frame, half-side 1.1 R
    half = 0.5 * slit_ratio * step
    slits = []
    for j in range(m):
        angle = 2.0 * math.pi * j / m
        arc = np.linspace(angle - half, angle + half, 9)
        inner = np.column_stack([hub_radius * np.cos(arc), hub_radius * np.sin(arc)])
        outer_arc = np.column_stack([radius * np.cos(arc[::-1]), radius * np.sin(arc[::-1])])
        slits.append(np.vstack([inner, outer_arc]))
    disc = _plate(core, scene, f"{name} Slotted Disc", plane, [outer] + slits, layout.thickness,
                  collection)
    ortho_scale = 2.2 * radius
    camera = _camera(scene, collection, f"{name} Viewer",
                     origin + axis * (gap + extent), -axis, u, ortho_scale)
    light = _light(collection, f"{name} Light", (-axis + 0.3 * u).tolist())
    return dict(grille=disc, camera=camera, light=light, hub=hub, turntable=turntable,
                resolution=(longer_side, longer_side))


def _circle(r, segments):
    t = np.linspace(0.0, 2.0 * math.pi, segments, endpoint=False)
    return np.column_stack([r * np.cos(t), r * np.sin(t)])


def _hub(name, radius, height, center, axis, collection):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    try:
        bmesh.ops.create_cone(bm, cap_ends=True, segments=32, radius1=radius, radius2=radius,
                              depth=height)
        bm.to_mesh(mesh)
    finally:
        bm.free()
    mesh.materials.append(section_objects.section_material())
    obj = bpy.data.objects.new(name, mesh)
    rotation = Vector((0.0, 0.0, 1.0)).rotation_difference(Vector(axis.tolist()))
    obj.matrix_world = Matrix.Translation(Vector(center.tolist())) @ rotation.to_matrix().to_4x4()
    obj[APPARATUS_KEY] = True
    collection.objects.link(obj)
    return obj


# --- rendering ---------------------------------------------------------------------------------

def render_frames(scene, folder, prefix="frame"):
    """Render scene frames 1..n to ``folder/prefix_0001.png``...; returns the paths."""
    import os

    paths = []
    previous = scene.render.filepath, scene.frame_current
    try:
        for frame in range(scene.frame_start, scene.frame_end + 1):
            scene.frame_set(frame)
            path = os.path.join(folder, f"{prefix}_{frame:04d}.png")
            scene.render.filepath = path
            bpy.ops.render.render(write_still=True, scene=scene.name)
            paths.append(path)
    finally:
        scene.render.filepath = previous[0]
        scene.frame_set(previous[1])
    return paths


def contact_sheet(paths, path, columns=None, margin=4):
    """One PNG with the frames side by side (rows of ``columns``), light-grey margins."""
    images = [bpy.data.images.load(p, check_existing=False) for p in paths]
    try:
        w, h = images[0].size
        columns = columns or min(len(images), 6)
        rows = (len(images) + columns - 1) // columns
        width, height = columns * w + (columns + 1) * margin, rows * h + (rows + 1) * margin
        sheet = np.full((height, width, 4), 0.9, dtype=np.float32)
        sheet[..., 3] = 1.0
        for index, image in enumerate(images):
            pixels = np.empty(w * h * 4, dtype=np.float32)
            image.pixels.foreach_get(pixels)
            row, column = divmod(index, columns)
            y0 = height - (row + 1) * (h + margin)   # image rows run bottom to top
            x0 = margin + column * (w + margin)
            sheet[y0:y0 + h, x0:x0 + w] = pixels.reshape(h, w, 4)
        out = bpy.data.images.new("Scanimation contact sheet", width, height, alpha=False)
        try:
            out.pixels.foreach_set(sheet.ravel())
            out.filepath_raw = path
            out.file_format = 'PNG'
            out.save()
        finally:
            bpy.data.images.remove(out)
    finally:
        for image in images:
            bpy.data.images.remove(image)
    return path


def render_index_pass(scene, frame, path):
    """The object-index pass (pass_index of the object seen at each pixel, 0 for none) of one
    scene frame, rendered by Cycles with one sample (ID passes are not anti-aliased) and written
    through the compositor as an OpenEXR; returns an (h, w) int array, row 0 at the bottom."""
    import os

    view_layer = scene.view_layers[0]
    saved = (view_layer.use_pass_object_index, scene.use_nodes, scene.cycles.samples,
             scene.render.filepath, scene.frame_current)
    view_layer.use_pass_object_index = True
    scene.use_nodes = True
    tree = scene.node_tree
    layers = tree.nodes.new("CompositorNodeRLayers")
    layers.scene = scene
    output = tree.nodes.new("CompositorNodeOutputFile")
    folder, name = os.path.split(path)
    output.base_path = folder
    output.format.file_format = 'OPEN_EXR'
    output.format.color_depth = '32'
    output.file_slots[0].path = name + "_"
    tree.links.new(layers.outputs["IndexOB"], output.inputs[0])
    try:
        scene.cycles.samples = 1
        scene.frame_set(frame)
        scene.render.filepath = os.path.join(folder, name + "_beauty.png")
        bpy.ops.render.render(write_still=False, scene=scene.name)
        written = os.path.join(folder, f"{name}_{frame:04d}.exr")
        image = bpy.data.images.load(written, check_existing=False)
        try:
            w, h = image.size
            pixels = np.empty(w * h * image.channels, dtype=np.float32)
            image.pixels.foreach_get(pixels)
            values = pixels.reshape(h, w, image.channels)[..., 0]
        finally:
            bpy.data.images.remove(image)
    finally:
        tree.nodes.remove(layers)
        tree.nodes.remove(output)
        (view_layer.use_pass_object_index, scene.use_nodes, scene.cycles.samples,
         scene.render.filepath) = saved[:4]
        scene.frame_set(saved[4])
    return np.rint(values).astype(np.int64)


def facts(result):
    """Plain data for the report: layout, slots with their objects, apparatus."""
    layout = result["layout"]
    sections = []
    for obj in result["sections"]:
        info = dict(obj[SCANIMATION_KEY])
        plane = section_objects.plane_of(obj)
        info.update(name=obj.name, origin=list(map(float, plane.origin)),
                    normal=list(map(float, plane.normal)), area=float(obj.planar_section.area),
                    thickness=float(obj.planar_section.thickness))
        sections.append(info)
    arrangement = "radial" if layout.options.arrangement.name == "RADIAL" else "linear"
    return dict(arrangement=arrangement, frames=layout.options.frames,
                slices=layout.options.slices, axis=AXES[layout.options.axis],
                sections_total=len(sections), thickness=float(layout.thickness),
                slab_width=float(layout.slab_width), angle_step_deg=math.degrees(layout.angle_step),
                hub_radius=float(layout.hub_radius), axis_range=[float(layout.axis_min),
                                                                 float(layout.axis_max)],
                scene=result["scene"].name, grille=result["grille"].name,
                camera=result["camera"].name, sections=sections)
