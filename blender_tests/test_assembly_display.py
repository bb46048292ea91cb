# SPDX-License-Identifier: GPL-3.0-or-later
"""Slits on the section solids (updated as sections move), Check Assembly and its overlay
(issue 4; thesis 3.1.6, 5.5.1)."""

import bmesh
import bpy
import numpy as np
import pytest

import helpers


def solid_volume(vertices, triangles):
    """Volume of a closed triangle mesh (divergence theorem)."""
    v = np.asarray(vertices, dtype=np.float64)
    t = np.asarray(triangles).reshape(-1, 3)
    a, b, c = (v[t[:, k]] for k in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def volume(obj):
    """Volume of a section object's mesh, in its local frame."""
    tris = np.empty(len(obj.data.polygons) * 3, dtype=np.int32)
    obj.data.polygons.foreach_get("vertices", tris)
    return solid_volume(helpers.local_vertices(obj), tris)


def expected_volumes(sections, clearance=0.0):
    """Volumes of the slotted parts, the whole assembly slit from scratch by the core."""
    from planar_sections import section_objects, slit_display

    core = helpers.core()
    ordered = sorted(sections, key=lambda o: o.name_full)
    fresh = []
    for obj in ordered:
        options = core.SliceOptions()
        options.thickness = obj.planar_section.thickness
        options.build_solid = False
        fresh.append(core.build_section(section_objects.plane_of(obj),
                                        slit_display.contour_rings(obj), options))
    o = core.SlitOptions()
    o.clearance = clearance
    result = core.cut_slits(fresh, [s.planar_section.thickness for s in ordered], o)
    return {obj.name: solid_volume(part.solid_vertices, part.solid_triangles)
            for obj, part in zip(ordered, result.parts)}, result


def xyz(count=2, thickness=0.02):
    assert bpy.ops.planar_sections.regular_sections(
        'EXEC_DEFAULT', True, style='XYZ', mode='COUNT', count=count,
        thickness=thickness) == {'FINISHED'}
    bpy.context.view_layer.update()
    return sorted(helpers.sections_in_scene(), key=lambda o: o.name)


def assert_slotted_as_core(sections):
    expected, result = expected_volumes(sections)
    slotted = {result.slits[i].section for i in range(len(result.slits))}
    ordered = sorted(sections, key=lambda o: o.name_full)
    for i, obj in enumerate(ordered):
        if obj.planar_section.area == 0.0:  # misses the model: nothing to slot
            assert len(obj.data.polygons) == 0
            continue
        helpers.assert_closed_solid(obj, obj.planar_section.thickness)
        assert volume(obj) == pytest.approx(expected[obj.name], rel=1e-4), obj.name
        assert bool(obj.get("ps_slotted")) == (i in slotted), obj.name
    return result


def test_sections_show_their_slits(cow):
    sections = xyz()
    result = assert_slotted_as_core(sections)
    assert len(result.slits) >= 2 * 4  # the X, Y and Z pairs meet
    for obj in sections:  # the slits are cut away: less than the plain slab
        if obj.get("ps_slotted"):
            assert volume(obj) < obj.planar_section.area * obj.planar_section.thickness


def test_moving_a_section_updates_its_slits_and_its_partners(cow, monkeypatch):
    from planar_sections import slit_display

    sections = xyz()
    before = {o.name: volume(o) for o in sections}
    calls = []
    original = slit_display._cut_pair
    monkeypatch.setattr(slit_display, "_cut_pair",
                        lambda scene, a, b: (calls.append((a.name, b.name)), original(scene, a, b)))
    moved = next(o for o in sections if abs(o.matrix_world[0][2]) > 0.9)  # an X section
    moved.location.x += 0.05
    bpy.context.view_layer.update()
    # Only the pairs of the moved section were recomputed.
    assert calls and all(moved.name in pair for pair in calls)
    assert len(calls) <= len(sections) - 1
    assert_slotted_as_core(sections)
    changed = {o.name for o in sections if volume(o) != pytest.approx(before[o.name], rel=1e-9)}
    assert moved.name in changed and len(changed) >= 2  # and at least a partner


def test_a_section_moved_away_loses_its_slits_and_so_do_its_partners(cow):
    sections = xyz()
    moved = sections[0]
    moved.location += 100.0 * moved.matrix_world.col[2].xyz  # along its normal: out of the model
    bpy.context.view_layer.update()
    assert moved.planar_section.area == 0.0
    assert not moved.get("ps_slotted")
    assert_slotted_as_core(sections)


def test_slits_switch_and_clearance(cow):
    sections = xyz()
    settings = bpy.context.scene.planar_assembly
    settings.show_slits = False
    for obj in sections:
        assert not obj.get("ps_slotted")
        assert volume(obj) == pytest.approx(obj.planar_section.area * obj.planar_section.thickness,
                                            rel=1e-4)
    settings.show_slits = True
    assert_slotted_as_core(sections)
    tight = {o.name: volume(o) for o in sections}
    settings.slit_clearance = 0.005
    expected, _ = expected_volumes(sections, clearance=0.005)
    for obj in sections:
        assert volume(obj) == pytest.approx(expected[obj.name], rel=1e-4)
        if obj.get("ps_slotted"):
            assert volume(obj) < tight[obj.name]


def test_check_assembly_reports_locked_cycles_and_unconnected(cow):
    from planar_sections import assembly_overlay

    sections = xyz()
    assert bpy.ops.planar_sections.check_assembly('EXEC_DEFAULT', True) == {'FINISHED'}
    settings = bpy.context.scene.planar_assembly
    kinds = [p.kind for p in settings.problems]
    # X, Y and Z sections meet pairwise: triangles with no two parallel slits (3.1.6).
    assert 'LOCKED_CYCLE' in kinds and 'REMOVAL' in kinds
    assert 'UNCONNECTED' not in kinds
    colours = dict(assembly_overlay.overlay_geometry(bpy.context.scene))
    assert colours.get(assembly_overlay.ORANGE) and colours.get(assembly_overlay.MAGENTA)
    # Move one away: flagged unconnected and drawn red.
    away = sections[0]
    away.location += 50.0 * away.matrix_world.col[2].xyz
    bpy.context.view_layer.update()
    assert bpy.ops.planar_sections.check_assembly('EXEC_DEFAULT', True) == {'FINISHED'}
    unconnected = [p for p in settings.problems if p.kind == 'UNCONNECTED']
    assert [[r.object for r in p.objects] for p in unconnected] == [[away]]
    red = dict(assembly_overlay.overlay_geometry(bpy.context.scene))[assembly_overlay.RED]
    assert len(red) >= len(assembly_overlay.outline_segments(away))
    # Clicking the problem in the list selects the section.
    settings.active_problem = list(settings.problems).index(unconnected[0])
    assert away.select_get() and bpy.context.view_layer.objects.active == away


def leaning_box(shear):
    """A 1 x 1 x 3 box standing on z = 0 whose top is shifted by ``shear`` along X."""
    mesh = bpy.data.meshes.new("box")
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=1.0)
    for v in bm.verts:
        v.co.z = (v.co.z + 0.5) * 3.0
        v.co.x += shear * v.co.z / 3.0
    bm.to_mesh(mesh)
    bm.free()
    obj = bpy.data.objects.new("box", mesh)
    bpy.context.scene.collection.objects.link(obj)
    helpers.make_active(obj)
    return obj


@pytest.mark.parametrize("shear, stable", [(0.3, True), (2.0, False)])
def test_a_model_tipped_past_its_base_is_unstable(scene, shear, stable):
    from planar_sections import assembly_overlay

    box = leaning_box(shear)
    for axis in ('X', 'Y'):
        helpers.make_active(box)
        assert bpy.ops.planar_sections.regular_sections(
            'EXEC_DEFAULT', True, style='STACKED', axis=axis, mode='COUNT', count=3,
            thickness=0.02) == {'FINISHED'}
    bpy.context.view_layer.update()
    assert bpy.ops.planar_sections.check_assembly('EXEC_DEFAULT', True) == {'FINISHED'}
    settings = bpy.context.scene.planar_assembly
    (record,) = bpy.context.scene["ps_stability"]
    assert record["stable"] == stable, record["verdict"]
    assert record["ground_height"] == pytest.approx(0.0, abs=1e-6)
    assert ('UNSTABLE' in [p.kind for p in settings.problems]) == (not stable)
    com = np.asarray(record["center_of_mass"])
    assert com[0] == pytest.approx(shear / 2, abs=0.15)
    assert len(record["hull"]) >= 9  # a polygon on the ground
    colour = assembly_overlay.GREEN if stable else assembly_overlay.RED
    assert dict(assembly_overlay.overlay_geometry(bpy.context.scene)).get(colour)


def test_check_assembly_poll_without_sections(scene):
    assert not bpy.ops.planar_sections.check_assembly.poll()


def test_dragging_with_slits_stays_interactive(cow):
    """Median time of one drag step (move + depsgraph update: re-slice, then the slits of the
    moved section's pairs) with slits on and off; written to slit_timing.json."""
    import json
    import os
    import statistics
    import time

    sections = xyz(count=4, thickness=0.01)
    moved = next(o for o in sections if abs(o.matrix_world[0][2]) > 0.9)
    settings = bpy.context.scene.planar_assembly
    timings = {}
    for show in (False, True):
        settings.show_slits = show
        steps = []
        for k in range(12):
            start = time.perf_counter()
            moved.location.x += 0.002 if k % 2 == 0 else -0.002
            bpy.context.view_layer.update()
            steps.append(time.perf_counter() - start)
        timings["slits" if show else "plain"] = statistics.median(steps) * 1000.0
    assert_slotted_as_core(sections)
    os.makedirs(helpers.TEST_OUTPUT, exist_ok=True)
    with open(os.path.join(helpers.TEST_OUTPUT, "slit_timing.json"), "w") as f:
        json.dump({"sections": len(sections), "median_ms": timings}, f, indent=1)
    assert timings["slits"] < 200.0, timings


def test_assembly_panel_draws_the_switches_and_the_problems(cow):
    panel = bpy.types.PLANAR_SECTIONS_PT_assembly
    assert panel.poll(bpy.context)
    layout = helpers.draw_ui(panel)
    assert {"show_slits", "slit_clearance", "ground_at_zero", "contact_tolerance"} <= set(layout.props)
    assert layout.operators == ["planar_sections.check_assembly"] and not layout.lists
    xyz()
    bpy.ops.planar_sections.check_assembly('EXEC_DEFAULT', True)
    layout = helpers.draw_ui(panel)
    ((list_type, items),) = layout.lists
    assert list_type == "PLANAR_SECTIONS_UL_problems" and items
    row = helpers.RecordingLayout()
    bpy.types.PLANAR_SECTIONS_UL_problems.draw_item(None, bpy.context, row, None, items[0], 0, None, "")
    assert row.labels == [items[0].message]
    assert "show_overlay" in layout.props and layout.labels[0].startswith("6 sections")


def test_deleting_a_section_removes_its_slits_from_its_partners(cow):
    sections = xyz()
    victim = sections[0]
    partners = [o for o in sections[1:] if o.get("ps_slotted")]
    before = {o.name: volume(o) for o in partners}
    bpy.data.objects.remove(victim)
    bpy.context.view_layer.update()
    rest = sections[1:]
    assert_slotted_as_core(rest)
    assert any(volume(o) > before[o.name] * (1 + 1e-6) for o in partners)
