"""Whether a view is drawn in section, and where (thesis 7.1-7.3: Algorithm D).

7.3 casts the choice as a game against nature: an exterior view of a model of class M1
(comprehensible, dimensionable) has utility 1, of class M2 a small c; a section of M2 has
1 - c, of M1 zero. The two strategies are equally good when the probability of M1 is
P = 1 - 0.5 / U(X22) (:func:`section_break_even`): sections pay when the odds favour M2.
Algorithm D gathers that evidence cheaply (on-line, steps 7.3.2-7.3.5) or from a full
hidden-line run (off-line, 7.3.8-7.3.9), with the thesis's constants Q = 1/2, R = 2/3,
G_max = 100 and the class weights 10, 6, 4, 3, 2, 1 (Boundary when a face has no class).

Nodes and Centres are the points counted (7.3.2). A point "superposed" on surface N and
the surfaces beyond it (7.3.4) is a point nearer than N with material behind it along the
line of sight: seen from the opposite side, something hides it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .brep import BRepModel, SurfaceKind
from .surface_functions import DEFAULT_CLASS, precedence
from .view_selection import normal_planes, relative_distances
from .views import ViewSpec

__all__ = ["SectionCut", "SectionDecision", "SectionPlane", "algorithm_d", "section_break_even",
           "section_planes", "choose_plane", "CLASS_WEIGHTS",
           "VISIBLE_SHARE_Q", "SUPERPOSED_SHARE_R", "G_MAX"]

#: 7.3's constants for the prototype.
VISIBLE_SHARE_Q = 1 / 2
SUPERPOSED_SHARE_R = 2 / 3
G_MAX = 100
CLASS_WEIGHTS = {"HardInterface": 10, "SoftInterface": 6, "Guide": 4, "Dam": 3,
                 "Boundary": 2, "Signal": 1}
#: How far before surface N the section plane lies, as a share of the part's depth.
_BEFORE_SHARE = 1e-3


def section_break_even(u22: float) -> float:
    """7.3: the probability of class M1 at which an exterior view and a section are equally
    good, with U(X11) = 1, U(X21) = 0, U(X22) = 1 - c and U(X12) = c: P = 1 - 0.5/U(X22)."""
    if not 0.5 <= u22 <= 1.0:
        raise ValueError(f"U(X22) must lie in [0.5, 1] (a section of a complex model is the "
                         f"better strategy there), got {u22}")
    return 1.0 - 0.5 / u22


@dataclass(frozen=True)
class SectionPlane:
    """A candidate section plane normal to the view, by its depth along the view
    direction: just before surface N (7.3.5), through hole axes, or a symmetry plane."""

    depth: float
    kinds: tuple[str, ...]
    holes: tuple[str, ...] = ()

    def as_dict(self) -> dict:
        return {"depth": round(self.depth, 6), "kinds": list(self.kinds),
                "holes": list(self.holes)}


@dataclass(frozen=True)
class SectionDecision:
    """Algorithm D on one view: section or not, the plane (a point on it and its normal,
    towards the viewer), the candidate planes and the evidence, step by step."""

    view: str
    section: bool
    mode: str
    surface: str | None
    plane_point: tuple[float, float, float] | None
    plane_normal: tuple[float, float, float] | None
    steps: tuple[str, ...]
    evidence: dict = field(default_factory=dict)
    candidates: tuple[SectionPlane, ...] = ()

    def as_dict(self) -> dict:
        return {"view": self.view, "section": self.section, "mode": self.mode,
                "surface": self.surface,
                "plane_point": None if self.plane_point is None else list(self.plane_point),
                "plane_normal": None if self.plane_normal is None else list(self.plane_normal),
                "steps": list(self.steps), "evidence": self.evidence,
                "candidates": [c.as_dict() for c in self.candidates]}


@dataclass(frozen=True)
class SectionCut:
    """A section as drawn (ISO 128-40/-44): the view drawn in section, the parent view
    that carries the cutting-plane line and its letter, the cutting planes and the
    hatching on the sheet.

    ``planes`` are (point, normal) pairs in model coordinates, the normal towards the
    viewer of the section (the section view's direction). One plane is a single-plane
    section; several, in order along ``profile``, an offset (stepped) section (7.4 S2).
    ``profile`` is the cutting line as seen on the parent view, in model coordinates: its
    ends and its changes of direction.
    """

    view: str
    parent: str
    letter: str
    planes: tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...]
    profile: tuple[tuple[float, float, float], ...]
    hatch_angle_deg: float
    hatch_pitch_mm: float

    @property
    def offset(self) -> bool:
        return len(self.planes) > 1

    def as_dict(self) -> dict:
        return {"view": self.view, "parent": self.parent, "letter": self.letter,
                "planes": [{"point": list(p), "normal": list(n)} for p, n in self.planes],
                "profile": [list(p) for p in self.profile],
                "hatch_angle_deg": self.hatch_angle_deg, "hatch_pitch_mm": self.hatch_pitch_mm}


def _reversed(spec: ViewSpec) -> ViewSpec:
    d = -np.asarray(spec.direction, dtype=float)
    up = np.asarray(spec.up, dtype=float)
    return ViewSpec(spec.name + " reversed", spec.kind, tuple(d), tuple(np.cross(up, d)),
                    tuple(up))


def _choose_surface(towards, classes, distance) -> str:
    """7.3.2: the most highly ranked normal surface; of equals, the lowest relative distance."""
    return min(towards, key=lambda f: (precedence(classes.get(f)), distance[f], f))


def algorithm_d(model: BRepModel, core, spec: ViewSpec, face_classes: dict | None = None,
                online: bool = True) -> SectionDecision:
    """Algorithm D (7.3) for the view ``spec``; ``core`` is the hidden-line core (its
    ``hidden_points`` query). On-line: steps 7.3.2-7.3.5; off-line: 7.3.8, 7.3.9, then
    7.3.4-7.3.5."""
    classes = face_classes or {}
    d = np.asarray(spec.direction, dtype=float)
    towards, _ = normal_planes(model, d)
    steps: list[str] = []
    evidence: dict = {"classes": "set" if classes else f"none set: every face a {DEFAULT_CLASS}"}
    mode = "on-line" if online else "off-line"

    def exterior(reason: str, surface: str | None = None) -> SectionDecision:
        steps.append(f"7.3.7: {reason}: an exterior view")
        return SectionDecision(spec.name, False, mode, surface, None, None, tuple(steps),
                               evidence)

    if not towards:
        return exterior("no normal surface has its open side towards the viewer")
    distance = relative_distances(model, d)
    if not online:
        g = _weighted_hidden_nodes(model, core, spec, towards, classes)
        evidence["G"] = g
        steps.append(f"7.3.8: weighted hidden Nodes G = {g} against G_max = {G_MAX}")
        if g < G_MAX:
            return exterior(f"G = {g} < {G_MAX}")
    surface = _choose_surface(towards, classes, distance)
    points = model.nodes_and_centres([surface])
    if online:
        visible = int((~core.hidden_points(spec, points, (surface,))).sum())
        evidence.update(surface=surface, P=len(points), V=visible)
        steps.append(f"7.3.2-7.3.3: surface N = {surface} ({classes.get(surface, DEFAULT_CLASS)},"
                     f" r = {distance[surface]:.3f}): V = {visible} of P = {len(points)} "
                     "Nodes/Centres visible")
        if visible > VISIBLE_SHARE_Q * len(points):
            return exterior(f"V/P = {visible}/{len(points)} > Q = 1/2", surface)
    depth = float(np.dot(model.face(surface).normal_point, d))
    every = model.nodes_and_centres([f.id for f in model.faces])
    slack = 1e-6 * max(float(np.ptp(every @ d)), 1.0)
    nearer = every[every @ d > depth + slack]
    superposed = int(core.hidden_points(_reversed(spec), nearer).sum()) if len(nearer) else 0
    evidence.update(T=len(nearer), S=superposed)
    steps.append(f"7.3.4: of T = {len(nearer)} Nodes/Centres nearer than {surface}, S = "
                 f"{superposed} lie over it or over surfaces beyond it")
    if len(nearer) == 0 or superposed < SUPERPOSED_SHARE_R * len(nearer):
        return exterior(f"S/T = {superposed}/{len(nearer)} < R = 2/3", surface)
    span = float(np.ptp(every @ d))
    before = SectionPlane(depth + _BEFORE_SHARE * span, ("just before " + surface,))
    candidates = section_planes(model, d) + [before]
    chosen, why = choose_plane(candidates, before, depth)
    steps.append(f"7.3.5: the model is cut by a plane normal to the view {why}")
    point = np.asarray(model.face(surface).normal_point, dtype=float) \
        + d * (chosen.depth - depth)
    return SectionDecision(spec.name, True, mode, surface, tuple(map(float, point)),
                           tuple(map(float, d)), tuple(steps), evidence, tuple(candidates))


def section_planes(model: BRepModel, direction) -> list[SectionPlane]:
    """The planes normal to ``direction`` a draughtsman usually cuts on: through the axes
    of holes square to the view (one plane per depth, naming its holes), and the part's
    plane of symmetry across the view, if it has one."""
    d = np.asarray(direction, dtype=float)
    every = model.nodes_and_centres([f.id for f in model.faces])
    slack = 1e-6 * max(float(np.ptp(every @ d)), 1.0)
    planes: dict[float, list[str]] = {}
    for face in model.faces:
        if face.kind is not SurfaceKind.CYLINDER or face.convex is not False:
            continue
        axis = np.asarray(face.surface.axis, dtype=float)
        if abs(float(np.dot(axis, d))) > 1e-6 * float(np.linalg.norm(axis)):
            continue
        depth = float(np.dot(face.surface.origin, d))
        key = next((k for k in planes if abs(k - depth) <= slack), depth)
        planes.setdefault(key, []).append(face.id)
    result = {k: SectionPlane(k, ("through hole axes",), tuple(v)) for k, v in planes.items()}
    middle = _symmetry_depth(every, d, slack)
    if middle is not None:
        key = next((k for k in result if abs(k - middle) <= slack), None)
        if key is None:
            result[middle] = SectionPlane(middle, ("symmetry plane",))
        else:
            result[key] = SectionPlane(key, result[key].kinds + ("symmetry plane",),
                                       result[key].holes)
    return sorted(result.values(), key=lambda p: -p.depth)


def _symmetry_depth(points: np.ndarray, d: np.ndarray, slack: float) -> float | None:
    """The depth of the part's mirror plane normal to ``d``, when its Nodes and Centres
    mirror onto each other across the middle of its extent."""
    depths = points @ d
    middle = float((depths.max() + depths.min()) / 2)
    mirrored = points - np.outer(2 * (depths - middle), d)
    key = np.round(points / (10 * slack)).astype(np.int64)
    present = {tuple(k) for k in key}
    hits = sum(tuple(k) in present for k in np.round(mirrored / (10 * slack)).astype(np.int64))
    return middle if hits == len(points) else None


def choose_plane(candidates: list[SectionPlane], before: SectionPlane,
                 surface_depth: float) -> tuple[SectionPlane, str]:
    """The plane to cut on: a customary plane (through hole axes, or of symmetry) when one
    lies in front of surface N, so that the section still shows N; of those the nearest
    to N (it removes least); else the thesis's plane just before N."""
    customary = [c for c in candidates if c is not before and c.depth > surface_depth]
    if not customary:
        return before, f"{before.kinds[0]} (no hole axis or symmetry plane lies in front of it)"
    best = min(customary, key=lambda c: c.depth)
    holes = f" ({', '.join(best.holes)})" if best.holes else ""
    return best, f"{' and '.join(best.kinds)}{holes}, the nearest in front of surface N"


def _weighted_hidden_nodes(model, core, spec, towards, classes) -> int:
    """7.3.8: G = sum of W_i H_i over the normal surfaces turned to the viewer, H_i their
    hidden Nodes not superposed with a visible Node."""
    every = model.nodes_and_centres([f.id for f in model.faces])
    seen = every[~core.hidden_points(spec, every)]
    visible_spots = {tuple(np.round(p, 6)) for p in spec.project(seen)} if len(seen) else set()
    total = 0
    for face in towards:
        points = model.nodes_and_centres([face])
        hidden = points[core.hidden_points(spec, points, (face,))]
        alone = [p for p in spec.project(hidden) if tuple(np.round(p, 6)) not in visible_spots] \
            if len(hidden) else []
        total += CLASS_WEIGHTS[classes.get(face, DEFAULT_CLASS)] * len(alone)
    return total
