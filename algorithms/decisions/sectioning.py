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

The thesis's steps look only at normal surfaces, so they never section a plate for its
counterbored bore, which is the commonest reason a draughtsman draws a section. 7.2 names
the evidence that does: P2, the surfaces that must be dimensioned and are hidden, against
P5, those that are visible. :func:`hidden_bores_step` weighs them, by class, over the
surfaces this view would dimension: the normal surfaces turned to it, and the bores seen
side-on whose profile is more than a plain hole (a step, a cone, a bottom, a crossing):
their diameters and depths are dimensioned in this view. The visible share of that weight
estimates the probability that the exterior view is of class M1, and a section is drawn
when it falls below 7.3's break-even ``1 - 0.5/U(X22)`` with the thesis's U(X22) = 0.9:
4/9 (ADR 0006).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..drawing.views import ViewSpec
from ..features.bores import Bore, bores, twins_shown
from ..features.parallel_surfaces import normal_planes, relative_distances
from ..geometry import perpendicular
from ..kernel import Removal
from ..model.brep import BRepModel
from ..model.function_classes import DEFAULT_CLASS, precedence
from .records import D, DecisionRecord, record_dict

__all__ = ["hidden_bores_step", "Removal", "SectionCut", "SectionDecision",
           "SectionPlane", "algorithm_d", "section_parent", "cutting_profile",
           "section_letters", "section_break_even",
           "section_planes", "choose_plane", "CLASS_WEIGHTS",
           "VISIBLE_SHARE_Q", "SUPERPOSED_SHARE_R", "G_MAX"]

#: 7.3's constants for the prototype.
VISIBLE_SHARE_Q = 1 / 2
SUPERPOSED_SHARE_R = 2 / 3
G_MAX = 100
CLASS_WEIGHTS = {"HardInterface": 10, "SoftInterface": 6, "Guide": 4, "Dam": 3,
                 "Boundary": 2, "Signal": 1}
#: U(X22) of 7.3, the utility of a section of a class-M2 model: the thesis's example value.
SECTION_UTILITY = 0.9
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
    towards the viewer), the candidate planes and the evidence, step by step. The last
    step decided: its code and parameters are the decision's."""

    view: str
    section: bool
    mode: str
    surface: str | None
    plane_point: tuple[float, float, float] | None
    plane_normal: tuple[float, float, float] | None
    steps: tuple[DecisionRecord, ...]
    evidence: dict = field(default_factory=dict)
    candidates: tuple[SectionPlane, ...] = ()
    reveals: tuple[str, ...] = ()

    @property
    def code(self) -> D:
        return self.steps[-1].code

    @property
    def parameters(self) -> dict:
        return dict(self.steps[-1].parameters)

    def as_dict(self) -> dict:
        """The record for report.json, its steps as records for the report to word."""
        return {"view": self.view, "section": self.section, "mode": self.mode,
                "surface": self.surface,
                "plane_point": None if self.plane_point is None else list(self.plane_point),
                "plane_normal": None if self.plane_normal is None else list(self.plane_normal),
                "steps": list(self.steps), "evidence": self.evidence,
                "candidates": [c.as_dict() for c in self.candidates],
                "reveals": list(self.reveals), **record_dict(self)}


@dataclass(frozen=True)
class SectionCut:
    """A section as drawn (ISO 128-40/-44): the view drawn in section, the parent view
    that carries the cutting-plane line and its letter, the cutting planes and the
    hatching on the sheet.

    ``planes`` are (point, normal) pairs in model coordinates, the normal towards the
    viewer of the section (the section view's direction). ``kind`` is "section" (one
    plane), "offset" (7.4 S2: several planes in order along ``profile``), "additional"
    (S3), "removed" (S5: the cut faces alone) or "broken-out" (S6). ``ribs`` says that
    ribs cut lengthwise lie in the cut faces, which a hatch of whole faces would cover
    (8.3.3): the hatching must then be the drawing's own.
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
    kind: str = "section"
    ribs: bool = False

    @property
    def offset(self) -> bool:
        return self.kind == "offset"

    def as_dict(self) -> dict:
        return {"view": self.view, "parent": self.parent, "letter": self.letter,
                "planes": [{"point": list(p), "normal": list(n)} for p, n in self.planes],
                "profile": [list(p) for p in self.profile],
                "hatch_angle_deg": self.hatch_angle_deg, "hatch_pitch_mm": self.hatch_pitch_mm,
                "kind": self.kind, "ribs": self.ribs}


def section_parent(spec: ViewSpec, others: list[ViewSpec], along=None,
                   sectioned=frozenset()) -> ViewSpec | None:
    """The view that carries ``spec``'s cutting plane (ISO 128-40): an orthographic view
    that sees the plane edge-on; an exterior one before one drawn in section (names in
    ``sectioned``: two sections must not carry each other's planes), then one beside
    ``spec`` in the arrangement; ``along`` (a model direction) asks for a view on which
    the plane's trace runs that way, as an offset section's step must be seen."""
    n = np.asarray(spec.direction, dtype=float)
    fitting = []
    for other in others:
        q = np.asarray(other.direction, dtype=float)
        if other.cell is None or other.name == spec.name or abs(float(n @ q)) > 1e-6:
            continue
        if along is not None and abs(float(np.cross(n, q) @ np.asarray(along))) < 1 - 1e-6:
            continue
        fitting.append(other)
    if not fitting:
        return None

    def beside(other: ViewSpec) -> bool:
        return spec.cell is not None and (other.cell[0] == spec.cell[0]
                                          or other.cell[1] == spec.cell[1])
    return min(fitting, key=lambda o: (o.name in sectioned, not beside(o), others.index(o)))


def cutting_profile(spec: ViewSpec, parent: ViewSpec, points: np.ndarray,
                    removals: list[Removal], step: tuple[int, float] | None = None
                    ) -> tuple[tuple[float, float, float], ...]:
    """The cutting line in model coordinates, as the parent sees it: for one plane its
    two ends across the part's ``points``; for an offset section (two removals split at
    ``step``, (axis, position) in ``spec``'s coordinates) the first plane up to the step,
    the step, and the second plane on."""
    n = np.asarray(spec.direction, dtype=float)
    trace = np.cross(n, np.asarray(parent.direction, dtype=float))
    if step is None:
        depth = removals[0].depth
        t = points @ trace
        return tuple(tuple(map(float, n * depth + trace * v)) for v in (t.min(), t.max()))
    axis, position = step
    along = np.asarray(spec.right if axis == 0 else spec.up, dtype=float)
    c = points @ along
    low, high = sorted(removals, key=lambda r: r.region[axis])
    corners = [(low.depth, c.min()), (low.depth, position), (high.depth, position),
               (high.depth, c.max())]
    return tuple(tuple(map(float, n * depth + along * v)) for depth, v in corners)


def section_letters(count: int, taken) -> list[str]:
    """Letters for ``count`` sections, skipping those auxiliary views use and I, O, Q
    (which read as figures)."""
    free = [c for c in "ABCDEFGHJKLMNPRSTUVWXYZ" if c not in set(taken)]
    if count > len(free):
        raise ValueError(f"{count} sections need more letters than the {len(free)} free")
    return free[:count]

def _reversed(spec: ViewSpec) -> ViewSpec:
    d = -np.asarray(spec.direction, dtype=float)
    up = np.asarray(spec.up, dtype=float)
    return ViewSpec(spec.name + " reversed", spec.kind, tuple(d), tuple(np.cross(up, d)),
                    tuple(up))


def _choose_surface(towards, classes, distance) -> str:
    """7.3.2: the most highly ranked normal surface; of equals, the lowest relative distance."""
    return min(towards, key=lambda f: (precedence(classes.get(f)), distance[f], f))


def algorithm_d(model: BRepModel, core, spec: ViewSpec, face_classes: dict | None = None,
                online: bool = True, shown: frozenset = frozenset()) -> SectionDecision:
    """Algorithm D (7.3) for the view ``spec``; ``core`` is the hidden-line core (its
    ``hidden_points`` query). On-line: steps 7.3.2-7.3.5; off-line: 7.3.8, 7.3.9, then
    7.3.4-7.3.5. When those steps keep the exterior view, the evidence of 7.2 on the
    bores seen side-on decides (:func:`hidden_bores_step`), leaving out the bores whose
    faces are in ``shown``: another view already shows them in section."""
    decision = _thesis_steps(model, core, spec, face_classes or {}, online)
    if decision.section:
        return decision
    return hidden_bores_step(model, core, spec, face_classes or {}, decision, shown)


def _thesis_steps(model: BRepModel, core, spec: ViewSpec, classes: dict,
                  online: bool) -> SectionDecision:
    """Steps 7.3.1-7.3.9 as the thesis writes them."""
    d = np.asarray(spec.direction, dtype=float)
    towards, _ = normal_planes(model, d)
    steps: list[DecisionRecord] = []
    evidence: dict = {"classes": DecisionRecord(D.CLASSES_SET) if classes
                      else DecisionRecord(D.CLASSES_NOT_SET, {"default": DEFAULT_CLASS})}
    mode = "on-line" if online else "off-line"

    def exterior(reason: D, parameters: dict, surface: str | None = None) -> SectionDecision:
        steps.append(DecisionRecord(reason, parameters))
        return SectionDecision(spec.name, False, mode, surface, None, None, tuple(steps),
                               evidence)

    if not towards:
        return exterior(D.EXTERIOR_NO_NORMAL_SURFACE, {})
    distance = relative_distances(model, d)
    if not online:
        g = _weighted_hidden_nodes(model, core, spec, towards, classes)
        evidence["G"] = g
        steps.append(DecisionRecord(D.WEIGHTED_HIDDEN_NODES, {"g": g, "g_max": G_MAX}))
        if g < G_MAX:
            return exterior(D.EXTERIOR_FEW_HIDDEN_NODES, {"g": g, "g_max": G_MAX})
    surface = _choose_surface(towards, classes, distance)
    points = model.nodes_and_centres([surface])
    if online:
        visible = int((~core.hidden_points(spec, points, (surface,))).sum())
        evidence.update(surface=surface, P=len(points), V=visible)
        steps.append(DecisionRecord(D.SURFACE_N, {
            "surface": surface, "face_class": classes.get(surface, DEFAULT_CLASS),
            "r": distance[surface], "visible": visible, "points": len(points)}))
        if visible > VISIBLE_SHARE_Q * len(points):
            return exterior(D.EXTERIOR_SURFACE_CLEAR, {"visible": visible,
                                                       "points": len(points)}, surface)
    depth = float(np.dot(model.face(surface).normal_point, d))
    every = model.nodes_and_centres([f.id for f in model.faces])
    slack = model.tolerances.at_scale(float(np.ptp(every @ d)))
    nearer = every[every @ d > depth + slack]
    superposed = int(core.hidden_points(_reversed(spec), nearer).sum()) if len(nearer) else 0
    evidence.update(T=len(nearer), S=superposed)
    steps.append(DecisionRecord(D.SUPERPOSED, {"nearer": len(nearer), "surface": surface,
                                               "superposed": superposed}))
    if len(nearer) == 0 or superposed < SUPERPOSED_SHARE_R * len(nearer):
        return exterior(D.EXTERIOR_FEW_SUPERPOSED, {"superposed": superposed,
                                                    "nearer": len(nearer)}, surface)
    span = float(np.ptp(every @ d))
    before = SectionPlane(depth + _BEFORE_SHARE * span, ("just before " + surface,))
    candidates = section_planes(model, d) + [before]
    chosen, why = choose_plane(candidates, before, depth, surface)
    steps.append(why)
    point = np.asarray(model.face(surface).normal_point, dtype=float) \
        + d * (chosen.depth - depth)
    return SectionDecision(spec.name, True, mode, surface, tuple(map(float, point)),
                           tuple(map(float, d)), tuple(steps), evidence, tuple(candidates),
                           chosen.holes)


def _dimensioned_surfaces(model: BRepModel, d: np.ndarray, towards: list[str],
                          shown: frozenset):
    """7.2's P2 and P5 range over the surfaces this view dimensions: the normal surfaces
    turned to it, and the surfaces of the bores it sees side-on that are not plain and
    not already shown in section (``shown``), themselves or by a twin."""
    found = bores(model)
    twins = twins_shown(found, shown)
    side_on = [b for b in found if perpendicular(b.axis, d, model.tolerances.angular)
               and not b.plain and b.shape not in twins]
    return [(f, None) for f in towards] + [(f, b) for b in side_on for f in b.faces], side_on


def hidden_bores_step(model: BRepModel, core, spec: ViewSpec, classes: dict,
                      exterior: SectionDecision, shown: frozenset = frozenset()
                      ) -> SectionDecision:
    """7.2's evidence after the thesis's steps kept ``exterior``: the weight (7.3's class
    weights) of the surfaces this view dimensions that are clear (more than Q of their
    Nodes/Centres visible, as 7.3.3 judges surface N) over the weight of all of them is
    the probability of class M1; below 7.3's break-even the view is drawn in section, on
    the plane through the axes of the hidden bores that carries most of their weight."""
    d = np.asarray(spec.direction, dtype=float)
    towards, _ = normal_planes(model, d)
    surfaces, side_on = _dimensioned_surfaces(model, d, towards, shown)
    steps = list(exterior.steps)
    evidence = dict(exterior.evidence)
    if not side_on:
        steps.append(DecisionRecord(D.NO_PROFILED_BORE_UNSHOWN if shown else D.NO_PROFILED_BORE))
        return _with(exterior, steps, evidence)
    rows, clear_weight, total_weight = [], 0, 0
    for face_id, bore in surfaces:
        points = model.nodes_and_centres([face_id])
        visible = int((~core.hidden_points(spec, points, (face_id,))).sum()) if len(points) else 0
        clear = visible > VISIBLE_SHARE_Q * len(points)
        weight = CLASS_WEIGHTS[classes.get(face_id, DEFAULT_CLASS)]
        total_weight += weight
        clear_weight += weight * clear
        rows.append({"face": face_id, "role": "normal surface" if bore is None else "bore",
                     "weight": weight, "P": len(points), "V": visible, "clear": clear})
    p_m1 = clear_weight / total_weight
    break_even = section_break_even(SECTION_UTILITY)
    evidence.update(dimensioned=rows, bores=[b.as_dict() for b in side_on],
                    P_M1=round(p_m1, 4), break_even=round(break_even, 4))
    odds = {"p_m1": p_m1, "break_even": break_even}
    steps.append(DecisionRecord(D.BREAK_EVEN_EVIDENCE, {
        "total_weight": total_weight, "normal": len(towards),
        "on_bores": len(surfaces) - len(towards), "bores": len(side_on),
        "clear_weight": clear_weight, "section_utility": SECTION_UTILITY, **odds}))
    if p_m1 >= break_even:
        steps.append(DecisionRecord(D.EXTERIOR_ABOVE_BREAK_EVEN, odds))
        return _with(exterior, steps, evidence)
    hidden = {r["face"]: r["weight"] for r in rows if r["role"] == "bore" and not r["clear"]}
    candidates = section_planes(model, d)
    chosen = max(candidates, key=lambda c: (_revealed_weight(c, side_on, hidden),
                                             "symmetry plane" in c.kinds, c.depth))
    steps.append(DecisionRecord(D.SECTION_BELOW_BREAK_EVEN, {
        "holes": list(chosen.holes), "kinds": list(chosen.kinds), **odds}))
    point = tuple(map(float, d * chosen.depth))
    return SectionDecision(spec.name, True, exterior.mode, exterior.surface, point,
                           tuple(map(float, d)), tuple(steps), evidence, tuple(candidates),
                           chosen.holes)


def _revealed_weight(plane: SectionPlane, side_on: list[Bore], hidden: dict) -> int:
    """The class weight of the hidden bores ``plane`` passes through, a shape counted once:
    twins of a pattern are dimensioned through one of them."""
    shapes: dict[tuple, int] = {}
    for bore in side_on:
        weight = sum(hidden.get(f, 0) for f in bore.faces)
        if weight and set(bore.faces) <= set(plane.holes):
            shapes[bore.shape] = max(shapes.get(bore.shape, 0), weight)
    return sum(shapes.values())


def _with(decision: SectionDecision, steps: list[DecisionRecord],
          evidence: dict) -> SectionDecision:
    return SectionDecision(decision.view, decision.section, decision.mode, decision.surface,
                           decision.plane_point, decision.plane_normal, tuple(steps),
                           evidence, decision.candidates)


def section_planes(model: BRepModel, direction) -> list[SectionPlane]:
    """The planes normal to ``direction`` a draughtsman usually cuts on: through the axes
    of bores square to the view (one plane per depth, naming the bores' faces), and the
    part's plane of symmetry across the view, if it has one."""
    d = np.asarray(direction, dtype=float)
    every = model.nodes_and_centres([f.id for f in model.faces])
    slack = model.tolerances.at_scale(float(np.ptp(every @ d)))
    planes: dict[float, list[str]] = {}
    for bore in bores(model):
        if not perpendicular(bore.axis, d, model.tolerances.angular):
            continue
        depth = float(np.dot(bore.point, d))
        key = next((k for k in planes if abs(k - depth) <= slack), depth)
        planes.setdefault(key, []).extend(bore.faces)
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


def choose_plane(candidates: list[SectionPlane], before: SectionPlane, surface_depth: float,
                 surface: str) -> tuple[SectionPlane, DecisionRecord]:
    """The plane to cut on (step 7.3.5), and why: a customary plane (through hole axes, or
    of symmetry) when one lies in front of surface N, so that the section still shows N;
    of those the nearest to N (it removes least); else the thesis's plane just before N."""
    customary = [c for c in candidates if c is not before and c.depth > surface_depth]
    if not customary:
        return before, DecisionRecord(D.CUT_JUST_BEFORE_N, {"surface": surface})
    best = min(customary, key=lambda c: c.depth)
    if not best.holes:
        return best, DecisionRecord(D.CUT_ON_CUSTOMARY_PLANE, {"kinds": list(best.kinds)})
    return best, DecisionRecord(D.CUT_THROUGH_HOLE_AXES, {"kinds": list(best.kinds),
                                                          "holes": list(best.holes)})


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
