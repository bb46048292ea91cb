# SPDX-License-Identifier: GPL-3.0-or-later
"""Will it stand, will it hold? The physics run on plain data (bpy-free; thesis 5.4, App. A).

The Blender side (physics_run.py) and the command line hand this module the sections as they
are stored on section objects -- a plane frame and contour rings in scene units -- plus point
loads in kg and a material; it converts scene units to metres (the scene's unit scale),
builds the core's plates, checks stability, solves the equilibrium (A.1) and the plate stresses
(A.2), and gives back a :class:`PhysicsResult` in scene units again, ready to be drawn and to be
written as JSON. An unstable or floating model is reported as such and not simulated.
"""

import math
import time
from dataclasses import dataclass, field

import numpy as np

# Section 5.4: cross-sections are shown from 1/5 of the limit (blue) to the limit (red).
DISPLAY_FROM = 0.2
# Chords shorter than this (m) are not analysed: where two outline parts nearly touch (hand-drawn
# FlatFab outlines, Bezier sampling) sliver chords of microns would read as huge stresses; a
# laser's kerf alone is ~0.2 mm, so narrower necks are not real parts anyway.
MIN_CROSS_SECTION = 5e-4
RAMP = ((0.0, 0.25, 1.0), (0.0, 0.8, 0.2), (1.0, 0.9, 0.0), (1.0, 0.5, 0.0), (1.0, 0.0, 0.0))


_serial = 0


class PhysicsError(ValueError):
    """The model cannot be simulated (no sections, bad material, zero gravity...): a message."""


@dataclass
class PlateInput:
    name: str
    origin: tuple        # plane origin, scene units
    normal: tuple
    x_axis: tuple
    rings: list          # (k,2) float64 arrays in the plane's frame, scene units
    thickness: float     # scene units (used when the material takes the sections' thickness)


@dataclass
class LoadInput:
    plate: int           # index into the plates
    point: tuple         # scene units
    mass: float          # kg
    name: str = ""


@dataclass
class PhysicsResult:
    stable: bool
    problem: str
    material: dict
    safety_factor: float
    unit_scale: float
    names: list
    floating: list = field(default_factory=list)       # names
    tipping: list = field(default_factory=list)        # names
    parts: list = field(default_factory=list)          # names per connected part, largest first
    masses: list = field(default_factory=list)         # kg per plate
    max_ratios: list = field(default_factory=list)     # per plate (0 when not stable)
    max_ratio: float = 0.0
    failing: list = field(default_factory=list)        # dicts, worst first
    joints: list = field(default_factory=list)         # dicts
    contacts: list = field(default_factory=list)       # dicts
    loads: list = field(default_factory=list)          # dicts
    segments: np.ndarray = None                        # (k,6) scene units, p0|p1
    ratios: np.ndarray = None                          # (k,)
    segment_plates: np.ndarray = None                  # (k,) int
    normals: np.ndarray = None                         # (k,3) plate normal × half thickness
    iterations: int = 0
    converged: bool = False
    residual: float = 0.0
    timings: dict = field(default_factory=dict)        # seconds
    serial: int = 0                                    # distinct per run (drawing caches)

    @property
    def holds(self):
        return self.stable and self.max_ratio < 1.0

    def to_json(self):
        """A JSON-able dict (report.json): stability, per-section maxima, failing cross-sections,
        joint and contact forces (N, N·m), loads, timings."""
        return {
            "stable": self.stable, "problem": self.problem, "holds": self.holds,
            "floating": list(self.floating), "tipping": list(self.tipping),
            "num_parts": len(self.parts), "parts": [list(p) for p in self.parts],
            "material": dict(self.material), "safety_factor": self.safety_factor,
            "unit_scale": self.unit_scale, "max_ratio": self.max_ratio,
            "sections": [{"name": n, "mass_kg": m, "max_ratio": r}
                         for n, m, r in zip(self.names, self.masses, self.max_ratios)],
            "failing": list(self.failing), "joints": list(self.joints),
            "contacts": list(self.contacts), "loads": list(self.loads),
            "num_cross_sections_shown": 0 if self.ratios is None else int(len(self.ratios)),
            "iterations": self.iterations, "converged": self.converged,
            "residual": self.residual, "timings": dict(self.timings),
        }


def stress_color(ratio):
    """RGB of a stress ratio: blue at 1/5 of the limit, green, yellow, orange, red at the limit
    (thesis 5.4); values are clamped to that range."""
    t = (float(ratio) - DISPLAY_FROM) / (1.0 - DISPLAY_FROM)
    t = min(max(t, 0.0), 1.0) * (len(RAMP) - 1)
    i = min(int(t), len(RAMP) - 2)
    f = t - i
    a, b = RAMP[i], RAMP[i + 1]
    return tuple(a[k] + (b[k] - a[k]) * f for k in range(3))


def stress_colors(ratios):
    """(k,4) float32 RGBA of many ratios (for the viewport batch)."""
    out = np.ones((len(ratios), 4), dtype=np.float32)
    for i, r in enumerate(ratios):
        out[i, :3] = stress_color(r)
    return out


def material(core, preset, limit_stress=None, density=None, thickness=None):
    """The core Material: a preset (or 'custom') with any given value overriding it (SI)."""
    base = core.material_preset("acrylic" if preset == "custom" else preset)
    try:
        return core.Material(preset, limit_stress if limit_stress is not None else base.limit_stress,
                             density if density is not None else base.density,
                             thickness if thickness is not None else base.thickness)
    except core.Error as exc:
        raise PhysicsError(f"bad material: {exc}") from None


def connected_parts(num_plates, joints):
    """Plate indices grouped by joints (union-find), largest group first, then by first index."""
    parent = list(range(num_plates))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a, b in joints:
        parent[root(a)] = root(b)
    groups = {}
    for i in range(num_plates):
        groups.setdefault(root(i), []).append(i)
    return sorted(groups.values(), key=lambda g: (-len(g), g[0]))


def _vec(v, scale=1.0):
    return np.ascontiguousarray(np.asarray(v, dtype=np.float64).reshape(3) * scale)


class PlateCache:
    """Core plates (metres) by name, rebuilt only when a section's frame, rings or the unit
    scale changed: live runs pay for triangulating a plate only when it moved."""

    def __init__(self):
        self._entries = {}

    def clear(self):
        self._entries.clear()

    def plate(self, core, item, scale):
        rings = [np.ascontiguousarray(np.asarray(r, dtype=np.float64) * scale) for r in item.rings]
        key = (tuple(round(float(v), 10) for v in (*item.origin, *item.normal, *item.x_axis)),
               scale, tuple(hash(r.tobytes()) for r in rings))
        entry = self._entries.get(item.name)
        if entry is not None and entry[0] == key:
            return entry[1]
        options = core.SectionOptions()
        options.thickness = max(float(item.thickness) * scale, 1e-9)
        options.build_solid = True
        plane = core.Plane(_vec(item.origin, scale), _vec(item.normal), _vec(item.x_axis))
        section = core.build_section(plane, rings, options)
        self._entries[item.name] = (key, section)
        return section


def simulate(core, plates, loads, mat, *, unit_scale=1.0, gravity=(0.0, 0.0, -9.81),
             safety_factor=1.0, cache=None, stress_options=None, ground_tolerance=1e-3):
    """Run the whole analysis; returns a PhysicsResult (scene units). Raises PhysicsError for
    input that cannot be simulated at all (no sections, bad values); an unstable model is a
    result with ``stable`` False, not an error. ``ground_tolerance`` (m): outline points this
    close to the lowest point touch the ground (hand-made models' feet are rarely level to
    0.1 mm)."""
    started = time.perf_counter()
    global _serial
    _serial += 1
    if not plates:
        raise PhysicsError("there are no sections to simulate")
    if not (math.isfinite(unit_scale) and unit_scale > 0):
        raise PhysicsError(f"bad unit scale {unit_scale}")
    if not (math.isfinite(ground_tolerance) and ground_tolerance >= 0.0):
        raise PhysicsError(f"the ground tolerance must be >= 0, got {ground_tolerance}")
    if not (math.isfinite(safety_factor) and safety_factor >= 1.0):
        raise PhysicsError(f"the safety factor must be at least 1, got {safety_factor}")
    g = np.asarray(gravity, dtype=np.float64).reshape(3)
    if not np.isfinite(g).all() or np.linalg.norm(g) <= 0:
        raise PhysicsError("gravity is zero: nothing to simulate (Scene > Gravity)")
    allowed = core.Material(mat.name, mat.limit_stress / safety_factor, mat.density, mat.thickness)
    cache = cache if cache is not None else PlateCache()
    names = [p.name for p in plates]
    try:
        sections = [cache.plate(core, p, unit_scale) for p in plates]
    except core.Error as exc:
        raise PhysicsError(f"cannot build the plates: {exc}") from None
    empty = [p.name for p, s in zip(plates, sections) if s.empty or s.area <= 0.0]
    if empty:
        raise PhysicsError(f"sections without area: {', '.join(empty)}")
    core_loads = []
    load_records = []
    for load in loads:
        if not (0 <= load.plate < len(plates)):
            raise PhysicsError(f"load '{load.name}' is on no section")
        if not (math.isfinite(load.mass) and load.mass >= 0):
            raise PhysicsError(f"load '{load.name}' has a bad mass {load.mass}")
        point = _vec(load.point, unit_scale)
        core_loads.append(core.PointLoad(load.plate, point, np.ascontiguousarray(g * load.mass)))
        load_records.append({"name": load.name, "section": names[load.plate],
                             "point": [float(v) for v in load.point], "mass_kg": load.mass})
    build_s = time.perf_counter() - started

    t0 = time.perf_counter()
    try:
        assembly_options = core.PlateAssemblyOptions()
        assembly_options.contact_tolerance = float(ground_tolerance)
        assembly = core.make_assembly(sections, allowed, core_loads, assembly_options,
                                      gravity=np.ascontiguousarray(g))
        eq = core.solve_equilibrium(assembly)
    except core.Error as exc:
        raise PhysicsError(str(exc)) from None
    solve_s = time.perf_counter() - t0
    mat_record = {"name": mat.name, "limit_stress_pa": mat.limit_stress,
                  "density_kg_m3": mat.density, "thickness_m": mat.thickness}
    result = PhysicsResult(
        stable=bool(eq.stable), problem=eq.problem, material=mat_record,
        safety_factor=float(safety_factor), unit_scale=float(unit_scale), names=names,
        floating=sorted({names[i] for i in eq.floating}),
        tipping=sorted({names[i] for i in eq.tipping}),
        masses=[float(p.mass) for p in eq.plates], max_ratios=[0.0] * len(names),
        loads=load_records, iterations=int(eq.iterations), converged=bool(eq.converged),
        residual=float(eq.residual), serial=_serial)
    result.parts = [[names[i] for i in part] for part in
                    connected_parts(len(names), [(j.a, j.b) for j in assembly.joints])]
    result.segments = np.zeros((0, 6))
    result.ratios = np.zeros(0)
    result.segment_plates = np.zeros(0, dtype=np.int32)
    result.normals = np.zeros((0, 3))
    if not eq.stable:
        result.timings = {"build": build_s, "solve": solve_s, "stress": 0.0,
                          "total": time.perf_counter() - started}
        return result

    inv = 1.0 / unit_scale
    for joint, force in zip(assembly.joints, eq.joints):
        result.joints.append({
            "a": names[joint.a], "b": names[joint.b],
            "point": (joint.point * inv).tolist(), "force_n": force.force.tolist(),
            "torque_nm": force.torque.tolist()})
    for contact, force in zip(assembly.contacts, eq.contacts):
        result.contacts.append({
            "section": names[contact.plate], "point": (contact.point * inv).tolist(),
            "force_n": force.force.tolist(), "normal_n": float(force.normal),
            "active": bool(force.active)})
    t0 = time.perf_counter()
    options = stress_options if stress_options is not None else core.StressOptions()
    options.keep_ratio = DISPLAY_FROM
    if stress_options is None:
        options.min_length = MIN_CROSS_SECTION
    try:
        stress = core.analyse_stress(assembly, eq, options)
    except core.Error as exc:
        raise PhysicsError(str(exc)) from None
    stress_s = time.perf_counter() - t0
    result.max_ratios = [float(p.max_ratio) for p in stress.plates]
    result.max_ratio = float(stress.max_ratio)
    segments, ratios, seg_plates = stress.segments()
    result.segments = np.asarray(segments) * inv
    result.ratios = np.array(ratios)
    result.segment_plates = np.array(seg_plates)
    normals = np.array([np.asarray(p.normal, dtype=np.float64) for p in plates]).reshape(-1, 3)
    normals /= np.maximum(np.linalg.norm(normals, axis=1), 1e-300)[:, None]
    half = 0.5 * mat.thickness * inv
    result.normals = normals[result.segment_plates] * half if len(result.ratios) else np.zeros((0, 3))
    failing = [c for c in stress.cross_sections if c.ratio >= 1.0]
    failing.sort(key=lambda c: -c.ratio)
    result.failing = [{
        "section": names[c.plate], "ratio": float(c.ratio), "stress_pa": float(c.stress),
        "at": (c.center * inv).tolist(), "p0": (c.p0 * inv).tolist(), "p1": (c.p1 * inv).tolist(),
        "near_joint": c.kind == core.CrossSectionKind.JOINT,
        "joint_with": (None if c.joint < 0 else
                       names[assembly.joints[c.joint].b if assembly.joints[c.joint].a == c.plate
                             else assembly.joints[c.joint].a])}
        for c in failing]
    result.timings = {"build": build_s, "solve": solve_s, "stress": stress_s,
                      "total": time.perf_counter() - started}
    return result
