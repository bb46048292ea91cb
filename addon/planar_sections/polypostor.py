# SPDX-License-Identifier: GPL-3.0-or-later
"""Poly-postor scenes (issue 6, thesis 7.6): textures rendered from both sides of each plane, the
textured impostor object, and a crowd of its instances.

* ``render_textures``: for each plane's frame (``_core.fit_frame``: a square in the plane covering
  the model's orthographic projection along the normal) an orthographic Cycles (CPU) render of
  the model alone from the front (+normal) side and one from the back, RGBA with a transparent
  film, ``resolution`` × ``resolution``. With a finite slab depth the alpha is multiplied by the
  core's slab silhouette (only the solid within the depth of the plane shows).
* ``build_impostor``: ONE mesh object, a quad per plane exactly on its frame; UV map ``UVMap``
  maps the front texture, ``UVBack`` the back texture (mirrored); one material per plane shows
  the front texture on front faces and the back texture on back faces (Geometry › Backfacing),
  emissive (it looks like the render, lit or not) with the texture's alpha as transparency
  (EEVEE: alpha clip, no shadows). The images are packed into the .blend.
* ``build_crowd``: K instances of the impostor on a grid with random yaw, by a geometry-nodes
  modifier (Instance on Points) on one point-cloud mesh object, in the collection
  ``Crowd: <model>``, with a camera framing it when the scene has none.
* ``render_alpha``: an orthographic render of some objects into a frame's pixels, alpha > ½ as a
  mask (the tests' and the benchmark's silhouettes).
"""

import math
import os

import bpy
import numpy as np
from mathutils import Matrix, Vector

from . import camera_rig, cycles_render, section_objects

POLYPOSTOR_KEY = "ps_polypostor"
CROWD_KEY = "ps_crowd"
YAW_ATTRIBUTE = "ps_yaw"
CROWD_GROUP = "Planar Sections Crowd"


def collection_name(source_name):
    return f"Poly-postor: {source_name}"


def crowd_collection_name(source_name):
    return f"Crowd: {source_name}"


class _RenderState:
    """Renders with only some objects visible and its own camera, world and settings, restoring
    the scene afterwards."""

    def __init__(self, scene, visible, size, samples, transparent_bounces=64):
        self.scene, self.visible, self.size, self.samples = scene, set(visible), size, samples
        self.transparent_bounces = transparent_bounces

    def __enter__(self):
        scene = self.scene
        render, cycles = scene.render, scene.cycles
        self.saved = dict(
            camera=scene.camera, world=scene.world, engine=render.engine,
            resolution=(render.resolution_x, render.resolution_y, render.resolution_percentage),
            filepath=render.filepath, film=render.film_transparent,
            file_format=render.image_settings.file_format,
            color_mode=render.image_settings.color_mode,
            view=scene.view_settings.view_transform, look=scene.view_settings.look,
            cycles=(cycles.device, cycles.samples, cycles.use_denoising,
                    cycles.transparent_max_bounces, cycles.filter_width))
        self.hidden = [o for o in scene.objects if o not in self.visible and not o.hide_render]
        for obj in self.hidden:
            obj.hide_render = True
        self.shown = [o for o in self.visible if o.hide_render]
        for obj in self.shown:
            obj.hide_render = False
        camera_data = bpy.data.cameras.new("PS render camera")
        camera_data.type = 'ORTHO'
        self.camera = bpy.data.objects.new("PS render camera", camera_data)
        scene.collection.objects.link(self.camera)
        scene.camera = self.camera
        self.world = bpy.data.worlds.new("PS render world")
        self.world.color = (0.12, 0.12, 0.12)
        scene.world = self.world
        cycles_render.use_cycles_cpu(scene, self.size, self.samples)
        render.film_transparent = True
        render.image_settings.color_mode = 'RGBA'
        scene.view_settings.view_transform = 'Standard'
        scene.view_settings.look = 'None'
        cycles.transparent_max_bounces = self.transparent_bounces
        cycles.filter_width = 1.0
        return self

    def shoot(self, frame, path, away, flip=False):
        """Render the frame (a core MaskFrame) seen from its front (flip: from its back) into
        ``path``; the camera stands ``away`` from the frame's plane."""
        x, y, n = (np.asarray(v, dtype=np.float64) for v in (frame.x_axis, frame.y_axis, frame.normal))
        if flip:
            x, n = -x, -n
        matrix = np.eye(4)
        matrix[:3, 0], matrix[:3, 1], matrix[:3, 2] = x, y, n
        matrix[:3, 3] = np.asarray(frame.center) + away * n
        self.camera.matrix_world = Matrix(matrix.tolist())
        data = self.camera.data
        data.ortho_scale = frame.pixel_size * max(frame.width, frame.height)
        data.clip_start = away * 1e-3
        data.clip_end = away * 2.5
        self.scene.render.filepath = path
        bpy.ops.render.render(write_still=True)

    def __exit__(self, *exc):
        scene, saved = self.scene, self.saved
        render, cycles = scene.render, scene.cycles
        scene.camera, scene.world, render.engine = saved["camera"], saved["world"], saved["engine"]
        render.resolution_x, render.resolution_y, render.resolution_percentage = saved["resolution"]
        render.filepath, render.film_transparent = saved["filepath"], saved["film"]
        render.image_settings.file_format = saved["file_format"]
        render.image_settings.color_mode = saved["color_mode"]
        scene.view_settings.view_transform = saved["view"]
        scene.view_settings.look = saved["look"]
        (cycles.device, cycles.samples, cycles.use_denoising, cycles.transparent_max_bounces,
         cycles.filter_width) = saved["cycles"]
        camera_data = self.camera.data
        bpy.data.objects.remove(self.camera, do_unlink=True)
        bpy.data.cameras.remove(camera_data)
        bpy.data.worlds.remove(self.world)
        for obj in self.hidden:
            obj.hide_render = False
        for obj in self.shown:
            obj.hide_render = True
        return False


def _camera_distance(objects, frame):
    corners = np.array([(o.matrix_world @ Vector(c))[:] for o in objects for c in o.bound_box])
    center = np.asarray(frame.center)
    return 2.0 * float(np.linalg.norm(corners - center, axis=1).max()) + 1e-3


def _sun(scene):
    """A sun from above the front-left, the same for every texture."""
    data = bpy.data.lights.new("PS texture sun", 'SUN')
    data.energy = 4.0
    sun = bpy.data.objects.new("PS texture sun", data)
    sun.rotation_euler = Vector((0.4, -0.6, 1.0)).normalized().to_track_quat('Z', 'Y').to_euler()
    scene.collection.objects.link(sun)
    return sun


def _read_rgba(path):
    image = bpy.data.images.load(path, check_existing=False)
    try:
        width, height = image.size
        pixels = np.empty(width * height * 4, dtype=np.float32)
        image.pixels.foreach_get(pixels)
        return pixels.reshape(height, width, 4)
    finally:
        bpy.data.images.remove(image)


def _write_rgba(path, rgba):
    height, width = rgba.shape[:2]
    image = bpy.data.images.new("PS texture", width, height, alpha=True)
    try:
        image.pixels.foreach_set(np.ascontiguousarray(rgba, dtype=np.float32).ravel())
        image.filepath_raw = path
        image.file_format = 'PNG'
        image.save()
    finally:
        bpy.data.images.remove(image)


def render_alpha(scene, objects, frame, samples=2, path=None):
    """The objects' silhouette in the frame (alpha > 0.5 of an orthographic Cycles render seen
    from the frame's front), a bool (height, width) array, row 0 at the bottom."""
    import tempfile

    own = path is None
    if own:
        handle, path = tempfile.mkstemp(suffix=".png", prefix="ps_alpha_")
        os.close(handle)
    try:
        with _RenderState(scene, objects, (frame.width, frame.height), samples) as state:
            state.shoot(frame, path, _camera_distance(objects, frame))
        return _read_rgba(path)[..., 3] > 0.5
    finally:
        if own and os.path.exists(path):
            os.remove(path)


def render_textures(scene, source, frames, directory, resolution, samples=16, slab_masks=None,
                    name=None, progress=None):
    """Front and back textures of every frame, written as PNG into ``directory``; returns
    [(front_path, back_path)]. ``slab_masks[i]`` (bool/uint8, frame i's pixels) multiplies the
    front alpha (and, mirrored, the back alpha) when given."""
    os.makedirs(directory, exist_ok=True)
    name = name or source.name
    stem = "".join(c if c.isalnum() or c in "-_" else "_" for c in name)
    paths = []
    sun = _sun(scene)
    try:
        with _RenderState(scene, [source, sun], (resolution, resolution), samples) as state:
            for index, frame in enumerate(frames):
                away = _camera_distance([source], frame)
                pair = []
                for side, flip in (("front", False), ("back", True)):
                    if progress:
                        progress(2 * index + (1 if flip else 0))
                    path = os.path.join(directory, f"{stem}_plane{index + 1:02d}_{side}.png")
                    state.shoot(frame, path, away, flip)
                    if slab_masks is not None and slab_masks[index] is not None:
                        mask = np.asarray(slab_masks[index]) != 0
                        rgba = _read_rgba(path)
                        rgba[..., 3] *= (mask[:, ::-1] if flip else mask)
                        _write_rgba(path, rgba)
                    pair.append(path)
                paths.append(tuple(pair))
    finally:
        bpy.data.objects.remove(sun, do_unlink=True)
    return paths


def _image(path, pack=True):
    image = bpy.data.images.load(path, check_existing=False)
    image.alpha_mode = 'STRAIGHT'
    if pack:
        image.pack()
    return image


def _side_shader(nodes, links, image, uv_name, x):
    uv = nodes.new("ShaderNodeUVMap")
    uv.uv_map = uv_name
    uv.location = (x - 600, 0)
    texture = nodes.new("ShaderNodeTexImage")
    texture.image = image
    texture.interpolation = 'Linear'
    texture.extension = 'CLIP'
    texture.location = (x - 400, 0)
    links.new(uv.outputs["UV"], texture.inputs["Vector"])
    emission = nodes.new("ShaderNodeEmission")
    emission.location = (x - 150, -100)
    links.new(texture.outputs["Color"], emission.inputs["Color"])
    transparent = nodes.new("ShaderNodeBsdfTransparent")
    transparent.location = (x - 150, 100)
    mix = nodes.new("ShaderNodeMixShader")
    mix.location = (x, 0)
    links.new(texture.outputs["Alpha"], mix.inputs["Fac"])
    links.new(transparent.outputs["BSDF"], mix.inputs[1])
    links.new(emission.outputs["Emission"], mix.inputs[2])
    return mix, texture


def textured_material(name, front, back):
    """Front texture on front faces, back texture on back faces, emissive, alpha from the
    texture (EEVEE: alpha clip, no shadow; Cycles: transparent BSDF)."""
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    material.use_backface_culling = False
    if hasattr(material, "blend_method"):
        material.blend_method = 'CLIP'
        material.alpha_threshold = 0.5
    if hasattr(material, "shadow_method"):
        material.shadow_method = 'NONE'
    if hasattr(material, "surface_render_method"):  # EEVEE Next (4.2+)
        material.surface_render_method = 'DITHERED'
    tree = material.node_tree
    nodes, links = tree.nodes, tree.links
    nodes.clear()
    front_mix, front_texture = _side_shader(nodes, links, front, "UVMap", 0)
    back_mix, _ = _side_shader(nodes, links, back, "UVBack", 0)
    for node in list(nodes)[len(nodes) // 2:]:
        node.location.y -= 400
    geometry = nodes.new("ShaderNodeNewGeometry")
    geometry.location = (200, 300)
    side = nodes.new("ShaderNodeMixShader")
    side.location = (400, 0)
    links.new(geometry.outputs["Backfacing"], side.inputs["Fac"])
    links.new(front_mix.outputs["Shader"], side.inputs[1])
    links.new(back_mix.outputs["Shader"], side.inputs[2])
    output = nodes.new("ShaderNodeOutputMaterial")
    output.location = (600, 0)
    links.new(side.outputs["Shader"], output.inputs["Surface"])
    nodes.active = front_texture  # Workbench's texture colour and the viewport show the front
    material.diffuse_color = (0.8, 0.8, 0.8, 1.0)
    return material


def base_point(source):
    """The middle of the bottom of the source's world bounding box: the impostor's origin, so
    that its instances stand on their points."""
    corners = np.array([(source.matrix_world @ Vector(c))[:] for c in source.bound_box])
    low, high = corners.min(axis=0), corners.max(axis=0)
    return np.array([(low[0] + high[0]) / 2.0, (low[1] + high[1]) / 2.0, low[2]])


def build_impostor(scene, source, frames, textures, name=None, pack=True, facts=None):
    """The poly-postor: one object, a textured quad per frame, origin at the model's base point,
    placed where the model is. Returns the object (in 'Poly-postor: <model>')."""
    name = name or f"{source.name} Poly-postor"
    origin = base_point(source)
    vertices, faces, front_uv = [], [], []
    for index, frame in enumerate(frames):
        o = np.asarray(frame.origin)
        x = np.asarray(frame.x_axis) * frame.pixel_size * frame.width
        y = np.asarray(frame.y_axis) * frame.pixel_size * frame.height
        base = len(vertices)
        vertices += [o - origin, o + x - origin, o + x + y - origin, o + y - origin]
        faces.append((base, base + 1, base + 2, base + 3))
        front_uv += [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([tuple(map(float, v)) for v in vertices], [], faces)
    front = mesh.uv_layers.new(name="UVMap")
    back = mesh.uv_layers.new(name="UVBack")
    front.data.foreach_set("uv", np.array(front_uv, dtype=np.float32).ravel())
    mirrored = np.array([(1.0 - u, v) for u, v in front_uv], dtype=np.float32)
    back.data.foreach_set("uv", mirrored.ravel())
    for index, (front_path, back_path) in enumerate(textures):
        material = textured_material(f"{name} {index + 1:02d}", _image(front_path, pack),
                                     _image(back_path, pack))
        mesh.materials.append(material)
        mesh.polygons[index].material_index = index
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    obj.location = Vector(origin.tolist())
    if hasattr(obj, "visible_shadow"):
        obj.visible_shadow = False
    section_objects.scene_child_collection(scene, collection_name(source.name)).objects.link(obj)
    obj[POLYPOSTOR_KEY] = dict(facts or {}, source=source.name, planes=len(frames))
    return obj


def _node_group_sockets(group):
    """A Geometry input and output on a geometry node group, in 3.x and 4.x."""
    if hasattr(group, "interface"):  # Blender 4.0+
        group.interface.new_socket(name="Geometry", in_out='INPUT', socket_type='NodeSocketGeometry')
        group.interface.new_socket(name="Geometry", in_out='OUTPUT', socket_type='NodeSocketGeometry')
        if hasattr(group, "is_modifier"):
            group.is_modifier = True
    else:
        group.inputs.new('NodeSocketGeometry', "Geometry")
        group.outputs.new('NodeSocketGeometry', "Geometry")


def crowd_node_group(impostor):
    """Instance on Points of the impostor (its own local space), rotated about Z by the
    points' ``ps_yaw`` attribute."""
    group = bpy.data.node_groups.new(CROWD_GROUP, 'GeometryNodeTree')
    _node_group_sockets(group)
    nodes, links = group.nodes, group.links
    group_in = nodes.new("NodeGroupInput")
    group_in.location = (-600, 0)
    group_out = nodes.new("NodeGroupOutput")
    group_out.location = (400, 0)
    info = nodes.new("GeometryNodeObjectInfo")
    info.transform_space = 'ORIGINAL'
    info.inputs["Object"].default_value = impostor
    info.location = (-400, -200)
    yaw = nodes.new("GeometryNodeInputNamedAttribute")
    yaw.data_type = 'FLOAT'
    yaw.inputs["Name"].default_value = YAW_ATTRIBUTE
    yaw.location = (-600, -400)
    euler = nodes.new("ShaderNodeCombineXYZ")
    euler.location = (-300, -400)
    instance = nodes.new("GeometryNodeInstanceOnPoints")
    instance.location = (100, 0)
    links.new(group_in.outputs[0], instance.inputs["Points"])
    links.new(info.outputs["Geometry"], instance.inputs["Instance"])
    attribute = next(s for s in yaw.outputs if s.enabled and s.name == "Attribute")
    links.new(attribute, euler.inputs["Z"])
    links.new(euler.outputs["Vector"], instance.inputs["Rotation"])
    links.new(instance.outputs["Instances"], group_out.inputs[0])
    return group


def crowd_positions(count, spacing, seed=0):
    """(count, 3) grid points (rows along X, then Y) centred on the origin, and yaws in [0, 2π)."""
    columns = max(1, math.ceil(math.sqrt(count)))
    rows = math.ceil(count / columns)
    index = np.arange(count)
    points = np.zeros((count, 3))
    points[:, 0] = (index % columns - (columns - 1) / 2.0) * spacing
    points[:, 1] = (index // columns - (rows - 1) / 2.0) * spacing
    yaw = np.random.default_rng(seed).uniform(0.0, 2.0 * math.pi, count)
    return points, yaw


def build_crowd(scene, impostor, source_name, count, spacing, seed=0, location=(0.0, 0.0, 0.0),
                camera=True):
    """A crowd of ``count`` instances of the impostor on a grid (``spacing`` apart) with random
    yaw: a point mesh object with a geometry-nodes Instance on Points modifier, in the
    collection 'Crowd: <model>'; a camera framing it when the scene has none. Returns the
    crowd object."""
    points, yaw = crowd_positions(count, spacing, seed)
    name = f"{source_name} Crowd"
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(count)
    mesh.vertices.foreach_set("co", points.astype(np.float32).ravel())
    attribute = mesh.attributes.new(YAW_ATTRIBUTE, 'FLOAT', 'POINT')
    attribute.data.foreach_set("value", yaw.astype(np.float32))
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    obj.location = Vector(location)
    if hasattr(obj, "visible_shadow"):
        obj.visible_shadow = False
    collection = section_objects.scene_child_collection(scene, crowd_collection_name(source_name))
    collection.objects.link(obj)
    modifier = obj.modifiers.new("Crowd", 'NODES')
    modifier.node_group = crowd_node_group(impostor)
    obj[CROWD_KEY] = dict(source=source_name, impostor=impostor.name, count=int(count),
                          spacing=float(spacing), seed=int(seed))
    if camera and scene.camera is None:
        scene.camera = crowd_camera(scene, obj, collection)
    return obj


def crowd_camera(scene, crowd, collection=None):
    """A perspective camera above the front of the crowd, looking at its middle."""
    co = np.empty(len(crowd.data.vertices) * 3, dtype=np.float32)
    crowd.data.vertices.foreach_get("co", co)
    corners = co.reshape(-1, 3).astype(np.float64) if len(co) else np.zeros((1, 3))
    corners = corners + np.asarray(crowd.location)  # matrix_world may not be evaluated yet
    low, high = corners.min(axis=0), corners.max(axis=0)
    center = (low + high) / 2.0
    size = float(max(high[0] - low[0], high[1] - low[1], 1e-3))
    camera = camera_rig.camera_looking_at("Crowd Camera", center.tolist(), (0.15, -1.0, 0.55),
                                          size * 1.2, lens=35.0)
    camera.data.clip_end = max(100.0, size * 10.0)
    (collection or scene.collection).objects.link(camera)
    return camera


def triangle_count(obj):
    """Triangles of a mesh object's own mesh (its loop triangles)."""
    if obj.type != 'MESH':
        return 0
    obj.data.calc_loop_triangles()
    return len(obj.data.loop_triangles)
