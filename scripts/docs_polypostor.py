# SPDX-License-Identifier: GPL-3.0-or-later
"""The picture of docs/scenes.md "Poly-postors": the model, its poly-postor seen from the same
oblique view (both Cycles, CPU), and the front textures of the first planes.

    bin/planar-sections polypostor data/models/elephant.off --up Y --crowd 0 --out out/pp
    blender -b --factory-startup --python scripts/docs_polypostor.py -- out/pp docs/images/polypostor_model_vs_impostor.png
"""

import glob
import os
import sys

import bpy
import numpy as np
from mathutils import Vector

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "addon"))

SIZE = 240


def render(scene, show, path, camera):
    for obj in scene.objects:
        if obj.type == 'MESH':
            obj.hide_render = obj not in show
    scene.camera = camera
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


def pixels(path, size=None):
    image = bpy.data.images.load(path, check_existing=False)
    if size is not None and tuple(image.size) != (size, size):
        image.scale(size, size)
    w, h = image.size
    rgba = np.empty(w * h * 4, dtype=np.float32)
    image.pixels.foreach_get(rgba)
    bpy.data.images.remove(image)
    rgba = rgba.reshape(h, w, 4)
    background = np.array([0.92, 0.92, 0.9], dtype=np.float32)
    rgb = rgba[..., :3] * rgba[..., 3:] + background * (1.0 - rgba[..., 3:])  # over light grey
    return np.dstack([rgb, np.ones((h, w, 1), dtype=np.float32)])


def main():
    from planar_sections import cycles_render, polypostor
    from planar_sections.camera_rig import camera_looking_at

    folder, out = sys.argv[sys.argv.index("--") + 1:][:2]
    bpy.ops.wm.open_mainfile(filepath=os.path.join(folder, "polypostor.blend"))
    scene = bpy.context.scene
    impostor = next(o for o in scene.objects if "ps_polypostor" in o)
    model = next(o for o in scene.objects if o.type == 'MESH' and o is not impostor
                 and not o.name.endswith("Crowd"))
    cycles_render.use_cycles_cpu(scene, (SIZE, SIZE), 32)
    polypostor._sun(scene)  # the light the textures were rendered with (the model needs it)
    scene.render.film_transparent = True
    corners = [model.matrix_world @ Vector(c) for c in model.bound_box]
    center = sum(corners, Vector()) / 8
    radius = max((c - center).length for c in corners)
    camera = camera_looking_at("Docs camera", center, (0.8, -1.0, 0.45), radius * 3.2)
    scene.collection.objects.link(camera)
    temporary = os.path.join(folder, "docs")
    os.makedirs(temporary, exist_ok=True)
    render(scene, [model], os.path.join(temporary, "model.png"), camera)
    render(scene, [impostor], os.path.join(temporary, "impostor.png"), camera)
    tiles = [pixels(os.path.join(temporary, "model.png")), pixels(os.path.join(temporary, "impostor.png"))]
    fronts = sorted(glob.glob(os.path.join(folder, "textures", "*_front.png")))[:4]
    half = SIZE // 2
    grid = np.full((SIZE, SIZE, 4), 1.0, dtype=np.float32)
    for index, path in enumerate(fronts):
        row, column = divmod(index, 2)
        grid[(1 - row) * half:(2 - row) * half, column * half:(column + 1) * half] = pixels(path, half)
    tiles.append(grid)
    sheet = np.concatenate(tiles, axis=1)
    image = bpy.data.images.new("docs", sheet.shape[1], sheet.shape[0], alpha=False)
    image.pixels.foreach_set(sheet.ravel())
    image.filepath_raw = out
    image.file_format = 'PNG'
    image.save()
    print("wrote", out)


main()
