# SPDX-License-Identifier: GPL-3.0-or-later
"""``bin/planar-sections physics MODEL --load "SECTION:x,y,z:KG" ... --material NAME --out DIR``:
will the sections stand and hold (thesis 5.4)?

MODEL is a .blend with section objects (sliced or imported; its weights, unit scale and gravity
come along) or a FlatFab model (.txt, imported as ``import`` does). Every ``--load`` puts a
weight of KG kilograms on the named section, at the point x,y,z (scene units) projected onto
it. Writes DIR/report.json (stability, per-section maximum stress ratio, failing
cross-sections, joint and contact forces, timings) and DIR/stress.png (a small Cycles CPU render
of the sections with the stressed cross-sections as emissive tubes, blue at 1/5 of the limit to
red at the limit; ``--no-render`` skips it).
"""

import argparse
import math
import os
import time

from .cli_args import number

MATERIAL_CHOICES = ("acrylic", "birch_plywood", "mdf", "cardboard")
RENDER_NAME = "stress.png"
COLOR_BINS = 16


def _load(text):
    """'SECTION:x,y,z:KG' -> (name, (x, y, z), kg)."""
    parts = text.rsplit(":", 2)
    if len(parts) != 3 or not parts[0]:
        raise argparse.ArgumentTypeError(f"expected SECTION:x,y,z:KG, got '{text}'")
    try:
        point = tuple(float(v) for v in parts[1].split(","))
        mass = float(parts[2])
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected SECTION:x,y,z:KG with numbers, got '{text}'") from None
    if len(point) != 3 or not all(math.isfinite(v) for v in point):
        raise argparse.ArgumentTypeError(f"the point must be three numbers x,y,z, got '{parts[1]}'")
    if not math.isfinite(mass) or mass < 0:
        raise argparse.ArgumentTypeError(f"the mass must be >= 0 kg, got '{parts[2]}'")
    return parts[0], point, mass


def add_parser(commands, positive_float, non_negative_float):
    parser = commands.add_parser(
        "physics", help="simulate a section model under gravity and loads (stress, stability)",
        description="Simulate MODEL (a .blend with sections, or a FlatFab .txt) under gravity "
                    "and the given loads; writes OUT/report.json and OUT/stress.png.")
    parser.add_argument("model", metavar="MODEL", help="a .blend with section objects or a FlatFab .txt")
    parser.add_argument("--load", type=_load, action="append", default=[], metavar="SECTION:x,y,z:KG",
                        help="a weight of KG kg on section SECTION at x,y,z (scene units); repeatable")
    parser.add_argument("--material", choices=MATERIAL_CHOICES, default="acrylic",
                        help="sheet material preset (default acrylic)")
    parser.add_argument("--safety-factor", type=number(float, lambda v: v >= 1.0, "at least 1"), default=1.0, metavar="F",
                        help="the limit stress is divided by this (default 1)")
    parser.add_argument("--ground-tolerance", type=non_negative_float, default=1.0, metavar="MM",
                        help="outline points this close to the lowest point touch the ground (mm, default 1)")
    parser.add_argument("--material-thickness", action="store_true",
                        help="use the preset's thickness instead of the sections' own")
    parser.add_argument("--thickness", type=positive_float, default=0.125,
                        help="FlatFab import: material thickness in inches (default 1/8)")
    parser.add_argument("--resolution", type=int, nargs=2, default=(480, 360), metavar=("W", "H"),
                        help="size of stress.png (default 480 360)")
    parser.add_argument("--no-render", action="store_true", help="do not render stress.png")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument("--verbose", action="store_true", default=argparse.SUPPRESS,
                        help=argparse.SUPPRESS)
    return parser


def _load_blend(path):
    """Append every object of a .blend (sections, weights) and take its first scene's unit
    scale, gravity and physics settings."""
    import bpy
    from planar_sections.cli import _blender_error
    from planar_sections.cli_args import CliError

    try:
        with bpy.data.libraries.load(path, link=False) as (data_from, data_to):
            data_to.objects = list(data_from.objects)
            data_to.scenes = list(data_from.scenes[:1])
    except (OSError, RuntimeError) as exc:
        raise CliError(f"cannot read '{path}': {_blender_error(exc)}") from None
    scene = bpy.context.scene
    for obj in data_to.objects:
        if obj is not None:
            scene.collection.objects.link(obj)
    for other in data_to.scenes:
        if other is None:
            continue
        scene.unit_settings.system = other.unit_settings.system
        scene.unit_settings.scale_length = other.unit_settings.scale_length
        scene.gravity = other.gravity
        for key in ("ground_tolerance_mm", "safety_factor"):
            setattr(scene.planar_physics, key, getattr(other.planar_physics, key))
        bpy.data.scenes.remove(other)
    bpy.context.view_layer.update()


def _place_loads(context, loads):
    from planar_sections import physics_weights
    from planar_sections.cli_args import CliError

    sections = {obj.name: obj for obj in physics_weights.scene_sections(context.scene)}
    for name, point, mass in loads:
        section = sections.get(name)
        if section is None:
            listed = ", ".join(sorted(sections)[:12]) + (" ..." if len(sections) > 12 else "")
            raise CliError(f"--load: no section '{name}' (sections: {listed or 'none'})", status=2)
        weight = physics_weights.add_weight(context, mass, point)
        if weight.planar_weight.section != section:  # snapped to a nearer one: put it on `name`
            _, snapped, _ = physics_weights.snap_to_sections([section], point)
            weight.planar_weight.section = section
            weight.parent = section
            weight.location = section.matrix_world.inverted() @ snapped
            context.view_layer.update()


def run(args, out):
    import bpy
    from planar_sections import flatfab_format, flatfab_import, physics_model, physics_run
    from planar_sections.cli import _ensure_addon
    from planar_sections.cli_args import CliError

    started = time.perf_counter()
    path = os.path.abspath(args.model)
    if not os.path.isfile(path):
        raise CliError(f"model file not found: {args.model}")
    extension = os.path.splitext(path)[1].lower()
    if extension not in (".blend", ".txt"):
        raise CliError(f"unsupported model format '{extension or args.model}' (use .blend or a "
                       f"FlatFab .txt)", status=2)
    w, h = args.resolution
    if not (16 <= w <= 4096 and 16 <= h <= 4096):
        raise CliError(f"--resolution must be 16 to 4096 pixels, got {w} {h}", status=2)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    _ensure_addon()
    context = bpy.context
    if extension == ".blend":
        _load_blend(path)
    else:
        try:
            flatfab_import.import_file(context, path, args.thickness)
        except flatfab_format.FlatFabError as exc:
            raise CliError(f"{os.path.basename(path)}: {exc}") from None
        except (OSError, ValueError) as exc:
            raise CliError(f"cannot import '{args.model}': {exc}") from None
    settings = context.scene.planar_physics
    settings.material = args.material
    settings.safety_factor = args.safety_factor
    settings.ground_tolerance_mm = args.ground_tolerance
    settings.use_section_thickness = not args.material_thickness
    _place_loads(context, args.load)
    load_s = time.perf_counter() - started
    try:
        result = physics_run.run(context.scene)
    except physics_model.PhysicsError as exc:
        raise CliError(f"cannot simulate '{args.model}': {exc}") from None

    out_dir = os.path.abspath(args.out)
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as exc:
        raise CliError(f"cannot create the output folder '{args.out}': {exc.strerror}") from None
    render_path = None
    render_s = 0.0
    if not args.no_render:
        started_render = time.perf_counter()
        render_path = os.path.join(out_dir, RENDER_NAME)
        try:
            render_overlay(context.scene, result, render_path, w, h)
        except RuntimeError as exc:
            raise CliError(f"cannot render '{render_path}': {exc}") from None
        render_s = time.perf_counter() - started_render
    report_path = os.path.join(out_dir, "report.json")
    data = {"command": "physics", "model": path,
            "parameters": {"material": args.material, "safety_factor": args.safety_factor,
                           "ground_tolerance_mm": args.ground_tolerance,
                           "material_thickness": bool(args.material_thickness),
                           "loads": [{"section": n, "point": list(p), "mass_kg": m}
                                     for n, p, m in args.load]},
            "summary": physics_run.summary(result)}
    data.update(result.to_json())
    data["timings"].update(load=load_s, render=render_s,
                           wall=time.perf_counter() - started)
    data["files"] = {"report": report_path, "render": render_path}
    from planar_sections import report

    report.write(report_path, data)
    out.write(f"planar-sections: {physics_run.summary(result)} -> {report_path}"
              + (f", {render_path}" if render_path else "") + "\n")
    return 0


# --- the picture -----------------------------------------------------------------------------

def _emission(name, rgb, strength=2.0):
    import bpy

    material = bpy.data.materials.new(name)
    material.use_nodes = True
    nodes = material.node_tree.nodes
    nodes.clear()
    emit = nodes.new("ShaderNodeEmission")
    emit.inputs["Color"].default_value = (*rgb, 1.0)
    emit.inputs["Strength"].default_value = strength
    output = nodes.new("ShaderNodeOutputMaterial")
    material.node_tree.links.new(emit.outputs["Emission"], output.inputs["Surface"])
    material.diffuse_color = (*rgb, 1.0)
    return material


def stress_curve(scene, result, radius):
    """A curve object of the result's cross-sections (one poly spline each) with emission
    materials binned along the 5.4 colour ramp; None when nothing is stressed."""
    import bpy
    from planar_sections import physics_model

    if result.segments is None or len(result.segments) == 0:
        return None
    curve = bpy.data.curves.new("Stress", 'CURVE')
    curve.dimensions = '3D'
    curve.bevel_depth = radius
    curve.bevel_resolution = 2
    for b in range(COLOR_BINS):
        ratio = physics_model.DISPLAY_FROM + (1 - physics_model.DISPLAY_FROM) * b / (COLOR_BINS - 1)
        curve.materials.append(_emission(f"Stress {b:02d}", physics_model.stress_color(ratio)))
    for segment, ratio in zip(result.segments, result.ratios):
        spline = curve.splines.new('POLY')
        spline.points.add(1)
        spline.points.foreach_set("co", [*segment[:3], 1.0, *segment[3:], 1.0])
        t = (min(max(ratio, 0.2), 1.0) - physics_model.DISPLAY_FROM) / (1 - physics_model.DISPLAY_FROM)
        spline.material_index = int(round(t * (COLOR_BINS - 1)))
    obj = bpy.data.objects.new("Stress", curve)
    scene.collection.objects.link(obj)
    return obj


def failing_markers(scene, result, size, limit=50):
    """Small red emissive spheres where the model breaks (the worst ``limit`` places), so that
    short failing cross-sections stay visible in a small picture."""
    import bmesh
    import bpy
    from mathutils import Matrix

    if not result.failing:
        return None
    bm = bmesh.new()
    for place in result.failing[:limit]:
        matrix = Matrix.Translation(place["at"])
        bmesh.ops.create_uvsphere(bm, u_segments=12, v_segments=6, radius=size, matrix=matrix)
    mesh = bpy.data.meshes.new("Failing")
    bm.to_mesh(mesh)
    bm.free()
    mesh.materials.append(_emission("Failing", (1.0, 0.0, 0.0), strength=4.0))
    obj = bpy.data.objects.new("Failing", mesh)
    scene.collection.objects.link(obj)
    return obj


def render_overlay(scene, result, path, width, height):
    """Cycles CPU render (no denoising) of the sections and the stress tubes to ``path``."""
    import bpy
    from mathutils import Vector

    from planar_sections import physics_weights

    sections = [obj for obj in physics_weights.scene_sections(scene) if not obj.hide_get()]
    corners = [obj.matrix_world @ Vector(c) for obj in sections for c in obj.bound_box]
    if not corners:
        raise RuntimeError("nothing to render")
    lo = Vector((min(c.x for c in corners), min(c.y for c in corners), min(c.z for c in corners)))
    hi = Vector((max(c.x for c in corners), max(c.y for c in corners), max(c.z for c in corners)))
    centre, radius = (lo + hi) / 2, max((hi - lo).length / 2, 1e-6)
    thickness = result.material["thickness_m"] / result.unit_scale
    stress_curve(scene, result, max(0.6 * thickness, radius * 0.004))
    failing_markers(scene, result, radius * 0.025)

    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    fov = camera.data.angle  # along the wider side (sensor fit AUTO)
    fov = min(fov, 2 * math.atan(math.tan(fov / 2) * min(width, height) / max(width, height)))
    direction = Vector((1.0, -1.3, 0.8)).normalized()
    camera.location = centre + direction * (radius / math.sin(fov / 2) * 1.02)
    camera.rotation_euler = (-direction).to_track_quat('-Z', 'Y').to_euler()
    camera.data.clip_end = radius * 20
    camera.data.clip_start = radius * 0.01
    scene.camera = camera
    sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", 'SUN'))
    sun.data.energy = 3.0
    sun.rotation_euler = (math.radians(40), math.radians(20), math.radians(30))
    scene.collection.objects.link(sun)
    if scene.world is None:
        scene.world = bpy.data.worlds.new("World")
    scene.world.color = (0.6, 0.6, 0.6)
    scene.world.use_nodes = False
    render = scene.render
    render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False
    scene.cycles.max_bounces = 2
    render.resolution_x, render.resolution_y = width, height
    render.resolution_percentage = 100
    render.image_settings.file_format = 'PNG'
    render.filepath = path
    bpy.ops.render.render(write_still=True)
    if not os.path.isfile(path):
        raise RuntimeError("Cycles wrote no image")
