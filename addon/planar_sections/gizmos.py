# SPDX-License-Identifier: GPL-3.0-or-later
"""The viewport gizmo of section objects: move along the normal, rotate about the in-plane axes.

A section object's transform IS its plane (origin on the plane, local Z = normal, local X/Y =
in-plane axes), so the gizmo only edits ``matrix_world``; the add-on's depsgraph handler
re-slices the source when the transform changes.

* An arrow (``GIZMO_GT_arrow_3d``) along the local Z axis moves the section along its normal.
  Its value is the plane's signed distance from the source's bounding-box centre (shown while
  dragging); with *Snap* on it snaps to *Snap Distance* increments of that distance.
* Two dials (``GIZMO_GT_dial_3d``) rotate the section about its local X and local Y axes through
  its origin. Holding Ctrl while dragging snaps the rotation to *Snap Angle* increments (Blender's
  own dial snapping, which reads the modifier key); the *Snap* toggle does the same without Ctrl.
  With *Snap to Axes* on, a normal that comes within *Axis Snap Angle* of a world axis is snapped
  exactly onto that axis.

Gizmo callbacks (``target_set_handler``) see no event, so the Ctrl state is only available to the
dials (Blender applies it before calling us); everything else is in the scene-level settings
``Scene.planar_sections_gizmo``. Gizmo tweaks push no undo step of their own in Blender (the
tweak operator is not undoable), so the group pushes one when a drag ends.

Blender 3.4 API, nothing removed in 4.x: no ``bgl``, no custom drawing.
"""

import math

import bpy
from bpy.props import BoolProperty, FloatProperty, PointerProperty
from mathutils import Matrix, Vector

# Blender's default theme axis colours (used when the theme cannot be read).
_AXIS_COLORS = ((1.0, 0.2, 0.322), (0.545, 0.863, 0.0), (0.157, 0.565, 1.0))
_WORLD_AXES = tuple(Vector(v) for v in ((1, 0, 0), (0, 1, 0), (0, 0, 1),
                                        (-1, 0, 0), (0, -1, 0), (0, 0, -1)))

ARROW_LENGTH = 1.4  # in gizmo units (the dials have radius 1)


# --------------------------------------------------------------------------------------------
# Settings


class PLANAR_SECTIONS_PG_gizmo_settings(bpy.types.PropertyGroup):
    use_axis_snap: BoolProperty(
        name="Snap to Axes", default=True,
        description="While rotating a section with its gizmo, snap its normal exactly onto a "
                    "world axis when it comes within the axis snap angle of it")
    axis_snap_angle: FloatProperty(
        name="Axis Snap Angle", default=math.radians(3.0), min=0.0, max=math.radians(20.0),
        subtype='ANGLE',
        description="How close (in angle) the normal must come to a world axis to snap onto it")
    use_snap: BoolProperty(
        name="Snap", default=False,
        description="Snap gizmo rotations to snap angle increments and moves to snap distance "
                    "increments (Ctrl while rotating snaps too)")
    snap_angle: FloatProperty(
        name="Snap Angle", default=math.radians(15.0), min=math.radians(0.1),
        max=math.radians(90.0), subtype='ANGLE',
        description="Rotation increment when snapping (Snap on, or Ctrl held while rotating)")
    snap_distance: FloatProperty(
        name="Snap Distance", default=0.05, min=1e-6, soft_max=1.0, precision=4,
        subtype='DISTANCE', unit='LENGTH',
        description="Increment of the plane's distance from the source's centre when Snap is on")


def settings(context=None):
    scene = (context or bpy.context).scene
    return getattr(scene, "planar_sections_gizmo", None) if scene is not None else None


# --------------------------------------------------------------------------------------------
# Pure helpers (no gizmo state; also used by tests)


def is_section(obj):
    ps = getattr(obj, "planar_section", None) if obj is not None else None
    return bool(ps is not None and ps.is_section)


def _decompose(matrix):
    """(origin, 3x3 orthonormal rotation, scale) of an object matrix."""
    loc, rot, scale = matrix.decompose()
    return loc, rot.to_matrix(), scale


def _compose(origin, rotation3, scale):
    m = rotation3.to_4x4()
    for i in range(3):
        m.col[i] *= scale[i]
    m.translation = origin
    return m


def reference_point(obj):
    """The point the arrow's value is measured from: the source's world bounding-box centre, or
    the world origin when the section has no source."""
    source = getattr(getattr(obj, "planar_section", None), "source", None)
    if source is None:
        return Vector((0.0, 0.0, 0.0))
    corners = [source.matrix_world @ Vector(c) for c in source.bound_box]
    return sum(corners, Vector()) / 8.0


def plane_offset(obj):
    """Signed distance of the section's plane from :func:`reference_point`, along its normal."""
    origin, rot, _scale = _decompose(obj.matrix_world)
    normal = rot.col[2]
    return (origin - reference_point(obj)).dot(normal)


def snap_value(value, increment):
    if increment <= 0.0:
        return value
    return round(value / increment) * increment


def moved_matrix(matrix, offset, reference):
    """``matrix`` moved along its own Z so that its origin lies at signed distance ``offset`` from
    ``reference`` (in-plane position unchanged)."""
    origin, rot, scale = _decompose(matrix)
    normal = rot.col[2]
    foot = origin - normal * (origin - reference).dot(normal)  # fixed while moving along normal
    return _compose(foot + normal * offset, rot, scale)


def snap_normal_to_axis(rotation3, max_angle):
    """``rotation3`` turned by the smallest rotation that puts its Z column exactly on the world
    axis within ``max_angle`` of it; unchanged if there is none. Returns (rotation3, axis|None)."""
    if max_angle <= 0.0:
        return rotation3, None
    normal = rotation3.col[2].normalized()
    best = None
    for axis in _WORLD_AXES:
        angle = normal.angle(axis, math.pi)
        if angle <= max_angle and (best is None or angle < best[0]):
            best = (angle, axis)
    if best is None:
        return rotation3, None
    turn = normal.rotation_difference(best[1]).to_matrix()
    snapped = turn @ rotation3
    # Make the snapped normal exact (rounding of the turn), keeping the frame orthonormal.
    z = best[1].copy()
    x = snapped.col[0] - z * snapped.col[0].dot(z)
    x.normalize()
    y = z.cross(x)
    out = Matrix.Identity(3)
    out.col[0], out.col[1], out.col[2] = x, y, z
    return out, best[1]


def rotated_matrix(matrix, local_axis, angle, axis_snap_angle=0.0):
    """``matrix`` rotated by ``angle`` about its own local axis ``local_axis`` (0 = X, 1 = Y)
    through its origin, then axis-snapped."""
    origin, rot, scale = _decompose(matrix)
    axis = rot.col[local_axis].normalized()
    new_rot = Matrix.Rotation(angle, 3, axis) @ rot
    new_rot, _axis = snap_normal_to_axis(new_rot, axis_snap_angle)
    return _compose(origin, new_rot, scale)


def _theme_axis_colors(context):
    try:
        ui = context.preferences.themes[0].user_interface
        return tuple(tuple(c)[:3] for c in (ui.axis_x, ui.axis_y, ui.axis_z))
    except (AttributeError, IndexError):
        return _AXIS_COLORS


# --------------------------------------------------------------------------------------------
# Undo: a gizmo tweak is not an undoable operator, so push a step when a drag has ended.
# The set callbacks note what they changed and start a watch timer; the timer keeps the 3D views
# redrawing, the dragged group's draw_prepare sees its gizmo is no longer modal and says so, and
# the timer then pushes the undo step (outside of any drawing code).

_pending_undo = {}   # object name -> undo message
_drag_start = {}     # object name -> its matrix_world before the drag
_drag_over = False
_last_set = 0.0
_GIVE_UP_S = 60.0    # a drag whose end was never seen (its view closed): push anyway


def _note_change(obj_name, message, before):
    global _last_set
    import time

    if obj_name not in _pending_undo:
        _drag_start[obj_name] = before
    _pending_undo[obj_name] = message
    _last_set = time.monotonic()
    if not bpy.app.timers.is_registered(_watch_drag):
        bpy.app.timers.register(_watch_drag, first_interval=0.1)


def _tag_3d_views():
    wm = bpy.context.window_manager
    for window in (wm.windows if wm is not None else ()):
        for area in window.screen.areas:
            if area.type == 'VIEW_3D':
                area.tag_redraw()


def _watch_drag():
    global _drag_over
    import time

    if not _pending_undo:
        _drag_over = False
        return None
    if not _drag_over and time.monotonic() - _last_set < _GIVE_UP_S:
        _tag_3d_views()
        return 0.1
    _drag_over = False
    changed = []
    for name, message in _pending_undo.items():
        obj = bpy.data.objects.get(name)
        start = _drag_start.get(name)
        if obj is None or start is None or not _same_matrix(obj.matrix_world, start):
            changed.append(message)
    _pending_undo.clear()
    _drag_start.clear()
    if changed:  # nothing to push after a cancelled drag (Esc / right-click restored it)
        _push_undo(", ".join(sorted(set(changed))))
    return None


def _same_matrix(a, b, tolerance=1e-6):
    return all(abs(a[i][j] - b[i][j]) <= tolerance for i in range(4) for j in range(4))


def _push_undo(message):
    wm = bpy.context.window_manager
    window = wm.windows[0] if wm is not None and len(wm.windows) else None
    try:
        if window is not None and hasattr(bpy.context, "temp_override"):
            with bpy.context.temp_override(window=window):
                bpy.ops.ed.undo_push(message=message)
        else:
            bpy.ops.ed.undo_push(message=message)
    except Exception as exc:  # never raise out of a timer
        print(f"Planar Sections: could not push an undo step: {exc}")


# --------------------------------------------------------------------------------------------
# The gizmo group

# The live group instances (weakly), for tests that need the gizmos' screen positions.
try:
    import weakref
    _groups = weakref.WeakSet()
except Exception:  # pragma: no cover
    _groups = None


class PLANAR_SECTIONS_GGT_section(bpy.types.GizmoGroup):
    bl_idname = "PLANAR_SECTIONS_GGT_section"
    bl_label = "Planar Section"
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'WINDOW'
    bl_options = {'3D', 'PERSISTENT'}

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return (obj is not None and obj.type == 'MESH' and context.mode == 'OBJECT'
                and is_section(obj) and obj.select_get() and obj.visible_get()
                and obj.library is None)

    # -- target -------------------------------------------------------------------------------

    def _target(self):
        name = getattr(self, "target_name", "")
        obj = bpy.data.objects.get(name) if name else None
        return obj if is_section(obj) else None

    def _write(self, obj, matrix, message):
        if obj.matrix_world != matrix:
            before = obj.matrix_world.copy()
            obj.matrix_world = matrix
            self.was_modal = True
            _note_change(obj.name, message, before)

    # -- arrow: move along the normal ---------------------------------------------------------

    def _arrow_get(self):
        obj = self._target()
        return plane_offset(obj) if obj is not None else 0.0

    def _arrow_set(self, value):
        obj = self._target()
        if obj is None:
            return
        st = settings()
        if st is not None and st.use_snap:
            value = snap_value(value, st.snap_distance)
        self._write(obj, moved_matrix(obj.matrix_world, value, reference_point(obj)),
                    "Move Section")

    # -- dials: rotate about local X / Y ------------------------------------------------------
    # The dial value is the angle turned since the drag started: when a dial is not being
    # dragged, reading it captures the current transform as the reference and returns 0 (Blender
    # reads the value once when the drag starts, before the gizmo becomes modal).

    def _dial_get(self, index):
        gz = self.dials[index]
        if not gz.is_modal or self.dial_reference[index] is None:
            obj = self._target()
            self.dial_reference[index] = obj.matrix_world.copy() if obj is not None else None
            self.dial_angle[index] = 0.0
        return self.dial_angle[index]

    def _dial_set(self, index, value):
        obj = self._target()
        if obj is None:
            return
        ref = self.dial_reference[index]
        if ref is None:
            ref = self.dial_reference[index] = obj.matrix_world.copy()
        st = settings()
        if st is not None and st.use_snap:
            value = snap_value(value, st.snap_angle)
        self.dial_angle[index] = value
        if value == 0.0:
            matrix = ref.copy()  # cancelled, or back at the start: restore exactly
        else:
            axis_snap = st.axis_snap_angle if (st is not None and st.use_axis_snap) else 0.0
            # A dial's value turns clockwise about its Z (the object's local axis), as Blender's
            # own gizmo template reads it: rotate by -value.
            matrix = rotated_matrix(ref, index, -value, axis_snap)
        self._write(obj, matrix, "Rotate Section")

    # -- GizmoGroup API -----------------------------------------------------------------------

    def setup(self, context):
        self.target_name = ""
        self.was_modal = False
        self.dial_reference = [None, None]
        self.dial_angle = [0.0, 0.0]
        colors = _theme_axis_colors(context)

        arrow = self.gizmos.new("GIZMO_GT_arrow_3d")
        arrow.target_set_handler("offset", get=self._arrow_get, set=self._arrow_set)
        arrow.draw_style = 'NORMAL'
        arrow.length = ARROW_LENGTH
        arrow.line_width = 3.0
        arrow.use_draw_value = True
        self._style(arrow, colors[2])
        self.arrow = arrow

        self.dials = []
        for index in (0, 1):
            dial = self.gizmos.new("GIZMO_GT_dial_3d")
            dial.target_set_handler(
                "offset",
                get=(lambda i=index: self._dial_get(i)),
                set=(lambda value, i=index: self._dial_set(i, value)))
            dial.draw_options = {'CLIP', 'ANGLE_VALUE', 'ANGLE_START_Y'}
            dial.line_width = 3.0
            dial.use_draw_value = True
            self._style(dial, colors[index])
            self.dials.append(dial)
        self._apply_snap_angle(context)
        if _groups is not None:
            _groups.add(self)

    @staticmethod
    def _style(gz, color):
        gz.color = color
        gz.alpha = 0.7
        gz.color_highlight = tuple(min(1.0, c * 0.5 + 0.5) for c in color)
        gz.alpha_highlight = 1.0

    def _apply_snap_angle(self, context):
        st = settings(context)
        for dial in self.dials:
            if st is not None and hasattr(dial, "incremental_angle"):
                dial.incremental_angle = st.snap_angle

    def refresh(self, context):
        obj = context.active_object
        self.target_name = obj.name if obj is not None else ""

    def draw_prepare(self, context):
        global _drag_over
        obj = context.active_object
        self.target_name = obj.name if obj is not None else ""
        if obj is None:
            return
        modal = self.arrow.is_modal or any(d.is_modal for d in self.dials)
        if modal:
            self.was_modal = True
        elif self.was_modal:
            # This group's drag is over: the watch timer pushes its undo step.
            self.was_modal = False
            _drag_over = True
        self._apply_snap_angle(context)

        origin, rot, _scale = _decompose(obj.matrix_world)
        x, y, z = rot.col[0], rot.col[1], rot.col[2]

        # Arrow: based on the normal line's point nearest the reference, so that base + value *
        # normal is the origin; that base does not move while the section moves along its normal.
        reference = reference_point(obj)
        foot = origin - z * (origin - reference).dot(z)
        m = Matrix.Identity(4)
        m.col[0].xyz, m.col[1].xyz, m.col[2].xyz = x, y, z
        m.translation = foot
        self.arrow.matrix_basis = m

        # Dials: their Z is the rotation axis, their Y the normal at the start of the drag. A dial
        # being dragged stays where the drag started.
        for index, dial in enumerate(self.dials):
            if dial.is_modal and self.dial_reference[index] is not None:
                _o, r, _s = _decompose(self.dial_reference[index])
                axis, normal = r.col[index], r.col[2]
            else:
                axis, normal = rot.col[index], z
            m = Matrix.Identity(4)
            m.col[2].xyz = axis
            m.col[1].xyz = normal
            m.col[0].xyz = normal.cross(axis)
            m.translation = origin
            dial.matrix_basis = m


def gizmo_group_instances():
    """The live gizmo group instances (for tests: their ``arrow`` / ``dials`` gizmos)."""
    return list(_groups) if _groups is not None else []


# --------------------------------------------------------------------------------------------
# Settings panel (a collapsed sub-panel of the add-on's sidebar tab)


class PLANAR_SECTIONS_PT_gizmo(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sections"
    bl_label = "Gizmo"
    bl_options = {'DEFAULT_CLOSED'}

    @classmethod
    def poll(cls, context):
        return settings(context) is not None

    def draw(self, context):
        st = settings(context)
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        col = layout.column()
        col.prop(st, "use_axis_snap")
        sub = col.column()
        sub.active = st.use_axis_snap
        sub.prop(st, "axis_snap_angle")
        col.separator()
        col.prop(st, "use_snap")
        col.prop(st, "snap_angle")
        sub = col.column()
        sub.active = st.use_snap
        sub.prop(st, "snap_distance")
        layout.label(text="Ctrl while rotating: snap to Snap Angle", icon='INFO')


# --------------------------------------------------------------------------------------------

classes = (PLANAR_SECTIONS_PG_gizmo_settings, PLANAR_SECTIONS_GGT_section,
           PLANAR_SECTIONS_PT_gizmo)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.planar_sections_gizmo = PointerProperty(type=PLANAR_SECTIONS_PG_gizmo_settings)


def unregister():
    if bpy.app.timers.is_registered(_watch_drag):
        bpy.app.timers.unregister(_watch_drag)
    _pending_undo.clear()
    _drag_start.clear()
    del bpy.types.Scene.planar_sections_gizmo
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
