# SPDX-License-Identifier: GPL-3.0-or-later
"""Plain helpers shared by the headless Blender tests."""

import os
import subprocess

import bmesh
import bpy
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
ADDON_DIR = os.path.join(ROOT, "addon")
MESHES = os.path.join(ROOT, "data", "meshes")
CLI = os.path.join(ROOT, "bin", "planar-sections")
TEST_OUTPUT = os.path.join(ROOT, "test-output", "blender")


def mesh_path(name):
    path = os.path.join(MESHES, name)
    assert os.path.isfile(path), f"{path} is missing: run 'make meshes' (scripts/fetch-meshes.sh)"
    return path


def core():
    from planar_sections import native_module

    assert native_module.available(), native_module.error
    return native_module.core


def load_mesh_object(name, path=None):
    """A mesh object built from a file through the core's reader, linked and made active."""
    from planar_sections import mesh_transfer

    mesh = core().read_mesh(path or mesh_path(f"{name}.off"))
    data = mesh_transfer.mesh_from_arrays(name, mesh.vertices, mesh.triangles)
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    make_active(obj)
    return obj


def make_active(obj):
    for other in bpy.context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj


def world_vertices(obj):
    from planar_sections import mesh_transfer

    return mesh_transfer.world_arrays(obj, bpy.context.evaluated_depsgraph_get())


def sections_in_scene():
    return [obj for obj in bpy.context.scene.objects if obj.planar_section.is_section]


def local_vertices(obj):
    co = np.empty(len(obj.data.vertices) * 3, dtype=np.float32)
    obj.data.vertices.foreach_get("co", co)
    return co.reshape(-1, 3).astype(np.float64)


def assert_closed_solid(obj, thickness):
    """Every edge has exactly two faces, and the vertices span exactly ``thickness`` along the
    object's local Z (its plane normal)."""
    assert len(obj.data.polygons) > 0, f"{obj.name} has no faces"
    bm = bmesh.new()
    try:
        bm.from_mesh(obj.data)
        bad = [e.index for e in bm.edges if len(e.link_faces) != 2]
        assert not bad, f"{obj.name}: {len(bad)} of {len(bm.edges)} edges do not have 2 faces"
        assert all(len(f.verts) == 3 for f in bm.faces)
    finally:
        bm.free()
    z = local_vertices(obj)[:, 2]
    assert np.isclose(z.max() - z.min(), thickness, rtol=1e-4, atol=1e-7), (z.min(), z.max())
    assert np.isclose(z.max(), thickness / 2, rtol=1e-4, atol=1e-7)


def fresh_section(source, matrix, thickness):
    """An independent slice of ``source`` (world space) at an object transform ``matrix``."""
    c = core()
    vertices, triangles = world_vertices(source)
    m = np.array(matrix, dtype=np.float64)
    plane = c.Plane(m[:3, 3].copy(), m[:3, 2].copy(), m[:3, 0].copy())
    options = c.SliceOptions()
    options.thickness = thickness
    return c.Slicer(c.Mesh(vertices, triangles)).slice_one(plane, options)


def run(command, env=None, timeout=300):
    """Run a command, returning the CompletedProcess (text output)."""
    full_env = dict(os.environ)
    full_env.update(env or {})
    return subprocess.run(command, capture_output=True, text=True, env=full_env, timeout=timeout)


def run_blender_script(script, args=(), env=None, timeout=300):
    """Run a Python script in a fresh headless Blender (factory settings)."""
    return run([bpy.app.binary_path, "-b", "--factory-startup", "--python-exit-code", "1",
                "--python", script, "--", *args], env=env, timeout=timeout)


def mesh_triangles(obj):
    obj.data.calc_loop_triangles()
    tris = np.empty(len(obj.data.loop_triangles) * 3, dtype=np.int32)
    obj.data.loop_triangles.foreach_get("vertices", tris)
    return tris.reshape(-1, 3)


def _window_override():
    """Undo needs a window in the context; after read_factory_settings a headless Blender's
    context has none, although the window manager still holds one."""
    return bpy.context.temp_override(window=bpy.context.window_manager.windows[0])


def undo():
    with _window_override():
        bpy.ops.ed.undo()


def redo():
    with _window_override():
        bpy.ops.ed.redo()


def undo_push(message):
    with _window_override():
        bpy.ops.ed.undo_push(message=message)


class RecordingLayout:
    """Stands in for a UILayout: records what a panel or menu draws (operators, props, labels,
    icons); sub-layouts are itself."""

    def __init__(self):
        self.operators, self.props, self.labels, self.icons, self.lists = [], [], [], [], []
        self.alert = self.enabled = self.active = self.use_property_split = False
        self.operator_context = 'INVOKE_DEFAULT'  # read by the draw functions appended to menus

    def box(self):
        return self

    def column(self, **_kwargs):
        return self

    def row(self, **_kwargs):
        return self

    def separator(self):
        pass

    def label(self, text="", **_kwargs):
        self.labels.append(text)

    def operator(self, idname, **_kwargs):
        self.operators.append(idname)
        return self

    def prop(self, _data, name, **_kwargs):
        self.props.append(name)

    def menu(self, idname, **_kwargs):
        self.operators.append(idname)

    def template_icon(self, icon_value=0, scale=1.0):
        self.icons.append((icon_value, scale))

    def template_list(self, list_type, _id, data, prop, *_args, **_kwargs):
        self.lists.append((list_type, [item for item in getattr(data, prop)]))


def draw_ui(cls):
    """What the panel or menu class ``cls`` draws in the current context (a RecordingLayout)."""
    from types import SimpleNamespace

    layout = RecordingLayout()
    cls.draw(SimpleNamespace(layout=layout), bpy.context)
    return layout

