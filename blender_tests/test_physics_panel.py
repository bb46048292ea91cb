# SPDX-License-Identifier: GPL-3.0-or-later
"""Physics in Blender (issue 5, thesis 5.4): Simulate on a built assembly and on an imported
FlatFab model, weights (Add Weight) change the result, unstable models are reported, Live re-runs
on edits, the Physics panel draws, and the ``physics`` command writes a report and a picture."""

import json
import os

import bpy
import numpy as np
import pytest
from mathutils import Matrix

import helpers
from planar_sections import physics_overlay, physics_props, physics_run, section_objects

FLATFAB = os.path.join(helpers.ROOT, "data", "flatfab")


def rect(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=np.float64)


def build_cantilever(scene, with_base=True, scale=1.0):
    """The cantilever of the C++ tests as section objects without a source: a stand (x = 0),
    a base (y = 0) and an arm (z = 0.15 m) sticking out along +x; ``scale`` scene units per m."""
    core = helpers.core()
    options = core.SectionOptions()
    options.thickness = 0.003175 * scale
    options.build_solid = True
    specs = [("Stand", (0, 0, 0), (1, 0, 0), (0, 1, 0), rect(-0.1, 0, 0.1, 0.2)),
             ("Base", (0, 0, 0), (0, 1, 0), (-1, 0, 0), rect(-0.25, 0, 0.15, 0.1)),
             ("Arm", (0, 0, 0.15), (0, 0, 1), (1, 0, 0), rect(-0.02, -0.015, 0.2, 0.015))]
    collection = bpy.data.collections.new("Cantilever")
    scene.collection.children.link(collection)
    objects = {}
    for name, origin, normal, x_axis, ring in specs:
        if name == "Base" and not with_base:
            continue
        plane = core.Plane(np.array(origin, float) * scale, np.array(normal, float), np.array(x_axis, float))
        section = core.build_section(plane, [np.ascontiguousarray(ring * scale)], options)
        objects[name] = section_objects.create(scene, None, section, options.thickness,
                                               collection=collection, name=name)
    bpy.context.view_layer.update()
    return objects


def simulate():
    assert bpy.ops.planar_sections.simulate('EXEC_DEFAULT', True) == {'FINISHED'}
    return physics_run.results[bpy.context.scene.name_full]


def add_weight(location, mass):
    bpy.context.scene.cursor.location = location
    assert bpy.ops.planar_sections.add_weight('EXEC_DEFAULT', True, mass=mass) == {'FINISHED'}
    return bpy.context.active_object


def test_material_presets_match_the_core():
    core = helpers.core()
    names = [item[0] for item in physics_props.MATERIALS if item[0] != 'custom']
    assert sorted(names) == sorted(core.material_preset_names())
    from planar_sections import cli_physics
    assert sorted(cli_physics.MATERIAL_CHOICES) == sorted(core.material_preset_names())


def test_simulate_a_built_assembly_and_weights_change_it(scene):
    objects = build_cantilever(scene)
    bare = simulate()
    assert bare.stable and bare.names == ["Stand", "Base", "Arm"] and bare.holds
    assert sum(bare.masses) == pytest.approx(
        1190 * 0.003175 * (0.2 * 0.2 + 0.4 * 0.1 + 0.22 * 0.03), rel=1e-3)
    weight = add_weight((0.21, 0.0, 0.16), 2.0)  # near the arm's tip: snapped onto it
    assert weight.planar_weight.is_weight and weight.planar_weight.section == objects["Arm"]
    assert weight.parent == objects["Arm"]
    assert tuple(weight.matrix_world.translation) == pytest.approx((0.2, 0.0, 0.15), abs=1e-6)
    loaded = simulate()
    assert loaded.max_ratio > 5 * bare.max_ratio and not loaded.holds
    assert loaded.failing and loaded.failing[0]["section"] == "Arm"
    assert loaded.loads[0]["mass_kg"] == 2.0 and loaded.loads[0]["section"] == "Arm"
    contacts_up = sum(c["force_n"][2] for c in loaded.contacts)
    assert contacts_up == pytest.approx((sum(loaded.masses) + 2.0) * 9.81, rel=1e-6)
    # lighter weight: holds again; a safety factor of 2 doubles every ratio
    weight.planar_weight.mass = 0.2
    light = simulate()
    assert light.holds and light.max_ratio < loaded.max_ratio
    scene.planar_physics.safety_factor = 2.0
    assert simulate().max_ratio == pytest.approx(2 * light.max_ratio, rel=1e-9)
    # the overlay's lines: both faces of the plate, coloured by ratio
    positions, colours = physics_overlay.line_arrays(loaded)
    assert positions.shape == (4 * len(loaded.ratios), 3) and colours.shape == (len(positions), 4)
    assert colours[-1, :3] == pytest.approx((1.0, 0.0, 0.0))  # the worst (over the limit) is red


def test_unit_scale_maps_scene_units_to_metres(scene):
    metres = build_cantilever(scene)
    add_weight((0.2, 0.0, 0.15), 0.5)
    reference = simulate().max_ratio
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.unit_settings.system = 'METRIC'
    scene.unit_settings.scale_length = 0.01  # one scene unit is a centimetre
    build_cantilever(scene, scale=100.0)
    add_weight((20.0, 0.0, 15.0), 0.5)
    assert simulate().max_ratio == pytest.approx(reference, rel=1e-6)
    assert metres  # the first scene was built


def test_unstable_model_is_reported_not_simulated(scene):
    build_cantilever(scene, with_base=False)  # stand + arm: stands on a line, falls over
    bpy.ops.planar_sections.simulate('EXEC_DEFAULT', True)
    result = physics_run.results[scene.name_full]
    assert not result.stable and result.problem and "Stand" in result.tipping
    assert len(result.ratios) == 0 and result.max_ratio == 0.0
    assert physics_run.summary(result).startswith("Unstable")
    labels = draw_panel().labels
    assert "Unstable: not simulated" in labels and result.problem in labels


def test_floating_section_is_reported(scene):
    build_cantilever(scene)
    core = helpers.core()
    options = core.SectionOptions()
    options.thickness = 0.003
    lone = core.build_section(core.Plane(np.array([0.0, 0.5, 0.5]), np.array([0.0, 0.0, 1.0]),
                                         np.array([1.0, 0.0, 0.0])), [rect(0, 0, 0.1, 0.1)], options)
    section_objects.create(scene, None, lone, 0.003, collection=scene.collection, name="Lone")
    result = simulate()
    assert not result.stable and result.floating == ["Lone"]


def test_simulate_an_imported_flatfab_model(scene):
    bpy.ops.planar_sections.import_flatfab('EXEC_DEFAULT', True, filepath=os.path.join(FLATFAB, "elephant.txt"))
    sections = helpers.sections_in_scene()
    assert sections and all(obj.planar_section.source is None for obj in sections)
    bare = simulate()
    assert bare.stable and len(bare.names) == len(sections) and bare.holds
    assert len(bare.joints) >= len(sections) - 1  # connected through its slits
    assert bare.timings["total"] < 1.0
    weight = add_weight((0.0, 0.0, 0.1), 6.0)  # on the back, over the legs
    loaded = simulate()
    assert loaded.stable and loaded.max_ratio > 5 * bare.max_ratio
    # half a metre away, horizontally within its section's plane: the model falls over
    frame = weight.planar_weight.section.matrix_world
    away = frame.col[2].xyz.cross((0.0, 0.0, 1.0))
    if away.length < 1e-6:
        away = frame.col[0].xyz
    weight.matrix_world = Matrix.Translation(0.5 * away.normalized()) @ weight.matrix_world
    bpy.context.view_layer.update()
    assert not simulate().stable
    assert sum(c["force_n"][2] for c in loaded.contacts) == pytest.approx(
        (sum(loaded.masses) + 6.0) * 9.81, rel=1e-6)


def test_live_reruns_when_a_weight_moves(scene):
    objects = build_cantilever(scene)
    weight = add_weight((0.05, 0.0, 0.15), 1.0)
    scene.planar_physics.live = True  # runs at once
    near = physics_run.results[scene.name_full].max_ratio
    weight.location.x += 0.14  # towards the tip, in the arm's frame
    bpy.context.view_layer.update()
    far = physics_run.results[scene.name_full].max_ratio
    assert far > 2 * near
    objects["Arm"].planar_section.thickness  # noqa: B018 (still a section)
    scene.planar_physics.live = False


def test_cannot_simulate_without_sections(scene):
    assert not bpy.ops.planar_sections.simulate.poll()
    assert not bpy.ops.planar_sections.add_weight.poll()


def draw_panel():
    return helpers.draw_ui(bpy.types.PLANAR_SECTIONS_PT_physics)


def test_panel_draws_settings_ratios_and_failing_places(scene):
    panel = bpy.types.PLANAR_SECTIONS_PT_physics
    assert (panel.bl_space_type, panel.bl_region_type, panel.bl_category) == ('VIEW_3D', 'UI', "Sections")
    build_cantilever(scene)
    layout = draw_panel()
    assert {"planar_sections.simulate", "planar_sections.add_weight"} <= set(layout.operators)
    assert {"material", "safety_factor", "live", "ground_tolerance_mm"} <= set(layout.props)
    add_weight((0.2, 0.0, 0.15), 2.0)
    simulate()
    layout = draw_panel()
    assert "mass" in layout.props  # the active weight's mass
    assert any(label.startswith("Breaks") for label in layout.labels)
    assert "Arm" in layout.labels and "Breaks at:" in layout.labels
    assert {'REGISTER', 'UNDO'} <= bpy.types.PLANAR_SECTIONS_OT_add_weight.bl_options
    assert 'UNDO' not in bpy.types.PLANAR_SECTIONS_OT_simulate.bl_options  # changes no data


def test_add_weight_is_undoable(scene):
    build_cantilever(scene)
    bpy.ops.ed.undo_push(message="built")
    add_weight((0.1, 0.0, 0.15), 1.0)
    assert len([o for o in scene.objects if o.type == 'EMPTY']) == 1
    simulate()
    bpy.ops.ed.undo()
    assert not [o for o in bpy.context.scene.objects if o.type == 'EMPTY']
    assert bpy.context.scene.name_full not in physics_run.results  # stale: dropped


# --- bin/planar-sections physics ------------------------------------------------------------

def cli(*args):
    return helpers.run([helpers.CLI, *map(str, args)])


def test_cli_on_a_flatfab_model_writes_report_and_picture(tmp_out):
    out = tmp_out / "elephant"
    result = cli("physics", os.path.join(FLATFAB, "elephant.txt"), "--load",
                 "elephant 003:0,0,0.1:6", "--material", "acrylic", "--resolution", "96", "72",
                 "--out", out)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("planar-sections: Holds")
    report = json.loads((out / "report.json").read_text())
    assert report["command"] == "physics" and report["stable"] and report["holds"]
    assert len(report["sections"]) == 21 and report["max_ratio"] > 0.2
    assert report["loads"][0]["section"] == "elephant 003" and report["loads"][0]["mass_kg"] == 6.0
    assert report["joints"] and all("force_n" in j and "torque_nm" in j for j in report["joints"])
    assert all(c["normal_n"] >= 0 for c in report["contacts"])
    assert {"solve", "stress", "render", "wall"} <= set(report["timings"])
    image = bpy.data.images.load(str(out / "stress.png"))
    assert tuple(image.size) == (96, 72)


def test_cli_on_a_blend_breaks_and_is_unstable(tmp_out, scene):
    build_cantilever(scene)
    path = str(tmp_out / "cantilever.blend")
    bpy.ops.wm.save_as_mainfile(filepath=path, check_existing=False)
    result = cli("physics", path, "--load", "Arm:0.2,0,0.15:2", "--resolution", "320", "240",
                 "--out", tmp_out / "a")
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("planar-sections: Breaks")
    report = json.loads((tmp_out / "a" / "report.json").read_text())
    assert report["stable"] and not report["holds"] and report["failing"][0]["section"] == "Arm"
    image = bpy.data.images.load(report["files"]["render"])
    px = np.empty(image.size[0] * image.size[1] * 4, dtype=np.float32)
    image.pixels.foreach_get(px)
    px = px.reshape(-1, 4)
    red = np.count_nonzero((px[:, 0] > 0.7) & (px[:, 1] < 0.3) & (px[:, 2] < 0.3))
    assert red > 10, "the overlay's red (over the limit) is in the picture"
    result = cli("physics", path, "--no-render", "--out", tmp_out / "n")
    assert json.loads((tmp_out / "n" / "report.json").read_text())["files"]["render"] is None
    bpy.ops.wm.read_factory_settings(use_empty=True)
    build_cantilever(bpy.context.scene, with_base=False)
    bpy.ops.wm.save_as_mainfile(filepath=path, check_existing=False)
    result = cli("physics", path, "--no-render", "--out", tmp_out / "b")
    assert result.returncode == 0, result.stderr
    report = json.loads((tmp_out / "b" / "report.json").read_text())
    assert not report["stable"] and report["tipping"] and "Unstable" in report["summary"]


@pytest.mark.parametrize("args, words", [
    (["--load", "Nowhere:0,0,0:1"], ["no section 'Nowhere'"]),
    (["--load", "Arm:0,0:1"], ["three numbers"]),
    (["--load", "Arm:0,0,0:-1"], ["mass"]),
    (["--material", "balsa"], ["invalid choice"]),
    (["--safety-factor", "0.5"], ["at least 1"]),
])
def test_cli_bad_arguments(tmp_out, scene, args, words):
    build_cantilever(scene)
    path = str(tmp_out / "c.blend")
    bpy.ops.wm.save_as_mainfile(filepath=path, check_existing=False)
    result = cli("physics", path, *args, "--no-render", "--out", tmp_out / "x")
    assert result.returncode == 2, result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("planar-sections: error: ")
    for word in words:
        assert word in lines[0], lines[0]


def test_weight_dragged_off_its_section_stays_on_its_edge(scene):
    build_cantilever(scene)
    weight = add_weight((0.2, 0.0, 0.15), 0.5)
    at_tip = simulate().max_ratio
    weight.location.x += 0.3  # beyond the arm's tip (the arm's frame: x along the arm)
    weight.location.z += 0.05  # and off its plane
    bpy.context.view_layer.update()
    result = simulate()
    assert result.loads[0]["point"] == pytest.approx([0.2, 0.0, 0.15], abs=1e-6)
    assert result.max_ratio == pytest.approx(at_tip, rel=1e-9)


def test_separate_parts_are_reported_in_the_panel(scene):
    build_cantilever(scene)
    lone = build_cantilever(scene)  # the same again: names get .001 suffixes
    for obj in lone.values():
        obj.matrix_world.translation.y += 1.0
        section_objects.reslice(obj)
    bpy.context.view_layer.update()
    result = simulate()
    assert result.stable and len(result.parts) == 2
    assert any(label.startswith("Disconnected: 2 separate parts") for label in draw_panel().labels)


def test_simulate_sliced_sections(cow):
    """Sections from slicing (with a source) take part like imported ones."""
    bpy.ops.planar_sections.regular_sections(style='XYZ', mode='COUNT', count=2, thickness=0.02)
    sections = helpers.sections_in_scene()
    assert sections and all(obj.planar_section.source == cow for obj in sections)
    helpers.make_active(sections[0])
    result = simulate()
    visible = [obj.name for obj in sections if obj.planar_section.area > 0]
    assert result.names == visible and len(result.masses) == len(visible)
    assert result.material["thickness_m"] == pytest.approx(0.02)  # the sections' thickness
    if result.stable:
        assert len(result.max_ratios) == len(visible)
    else:
        assert result.problem and (result.floating or result.tipping)
