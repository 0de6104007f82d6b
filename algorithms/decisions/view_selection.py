"""Which views to draw (thesis chapter 6): Algorithms A, B and C, each with its evidence.

- **Algorithm A** (6.2), the exact and costly mode: the view selection matrix S (Table 6.1)
  generated from the axioms, the visibility matrix V (Table 6.2) counted by the hidden-line
  core, the consequence matrix C = S V (Table 6.3), and steps 4-6 with a deterministic
  tie-break (the lowest strategy number) where the thesis chooses at random.
- **Algorithm B** (6.4), the default: sets of parallel surfaces ranked (Table 6.4), the
  orientation counts N and N' and the odds of eqs. 6.1-6.8, one normal surface sampled
  with a seeded generator and checked with the hidden-line core (steps 6.4.1-6.4.6).
- **Algorithm C** (6.6): whether a direction ranked third or lower is drawn (rules
  6.6.1-6.6.5, Q = 0.25).

Candidate directions are the normals of plane faces and the axes of cylinders and cones:
a face of revolution belongs to the set of its axis, as the thesis's conical surfaces 8
and 12 of Fig. 6.2 belong to the set of plane 9 (Table 6.4). A direction points from the
part to the viewer: arrow X is a viewer on the +x side (``ViewSpec.direction``).
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from .. import geometry
from ..drawing.primitives import Projection, ViewKind
from ..drawing.views import ViewSpec, standard_views, view_frame, view_spec
from ..features.parallel_surfaces import (
    ANGLE_TOLERANCE_DEG,
    normal_planes,
    relative_distances,
    whole_surfaces,
)
from ..features.parallel_surfaces import plane_faces as _plane_faces
from ..geometry import any_perpendicular as _any_perpendicular
from ..geometry import canonical_direction as _canonical
from ..geometry import unit as _unit
from ..model.brep import BRepModel, CurveKind, SurfaceKind
from .odds import clear_surface_odds
from .records import A, B, C, Code, DecisionRecord, ViewDecisionRecord, Views

__all__ = [
    "ARROWS", "arrow_name", "select_views", "SelectedView", "ViewSelection", "ParallelSet",
    "DirectionChoice", "AlgorithmA", "AuxiliaryVerdict",
    "parallel_sets", "normal_components",
    "view_selection_matrix",
    "visibility_matrix", "algorithm_a", "choose_direction", "algorithm_c",
    "ODDS_THRESHOLD", "ELLIPSE_QUOTIENT",
]

#: The thesis's six arrows (Fig. 6.1): a viewer on the named side of the part.
ARROWS: dict[str, tuple[float, float, float]] = {
    "X": (1.0, 0.0, 0.0), "X'": (-1.0, 0.0, 0.0),
    "Y": (0.0, 1.0, 0.0), "Y'": (0.0, -1.0, 0.0),
    "Z": (0.0, 0.0, 1.0), "Z'": (0.0, 0.0, -1.0),
}
#: Step 6.4.4: odds below this are not worth a sample ("previously determined by experiment").
ODDS_THRESHOLD = 3.0
#: Rule 6.6.5: a view in which more than this share of arcs project as ellipses is rejected.
ELLIPSE_QUOTIENT = 0.25
#: Where nothing else decides between opposite arrows: the sides CAD systems show in their
#: standard front (-y), right (+x) and top (+z) views.
CONVENTIONAL_SIDES = np.array([1.0, -1.0, 1.0])
#: A part is turned when a whole cylinder about its first-ranked axis spans at least this
#: share of its extent across the axis: the cylinder is its outside.
TURNED_SHARE = 0.98
#: The modelled up stays up when the base below it is at least this share of the largest.
MODELLED_UP_SHARE = 0.5
#: A surface is clear when at least this share of its Nodes is visible (6.4).
CLEAR_SHARE = 0.5

_ANGLE_TOL = math.radians(ANGLE_TOLERANCE_DEG)
_COS_TOL = math.cos(_ANGLE_TOL)
_SIN_TOL = math.sin(_ANGLE_TOL)


def arrow_name(direction) -> str:
    """The thesis's name of an axis direction (X, Y', ...) or its components."""
    d = _unit(direction)
    for name, arrow in ARROWS.items():
        if np.dot(d, arrow) > _COS_TOL:
            return name
    return "(" + ", ".join(f"{c:.3g}" for c in d) + ")"


@dataclass(frozen=True)
class ParallelSet:
    """Surfaces normal to one line of directions (a row of Table 6.4): plane faces whose
    normal lies along it, and whole surfaces of revolution (holes, bosses) whose axis does,
    each a tuple of the faces it is split into."""

    direction: tuple[float, float, float]
    planes: tuple[str, ...]
    revolutions: tuple[tuple[str, ...], ...]
    plane_area: float

    @property
    def count(self) -> int:
        return len(self.planes) + len(self.revolutions)

    @property
    def faces(self) -> tuple[str, ...]:
        return self.planes + tuple(f for surface in self.revolutions for f in surface)

    def as_dict(self, total: int) -> dict:
        return {"direction": [round(c, 6) for c in self.direction], "count": self.count,
                "fraction_percent": round(100.0 * self.count / max(total, 1), 2),
                "faces": list(self.faces)}


def parallel_sets(model: BRepModel) -> list[ParallelSet]:
    """Step 6.4.1 and Table 6.4: the sets of parallel surfaces, most surfaces first; ties
    go to the larger area of plane faces, then to the model axes (y, z, x)."""
    groups: list[dict] = []

    def group_of(d):
        d = _canonical(d)
        group = next((g for g in groups if abs(float(np.dot(g["d"], d))) > _COS_TOL), None)
        if group is None:
            group = {"d": d, "planes": [], "revolutions": [], "area": 0.0}
            groups.append(group)
        return group

    for face in _plane_faces(model):
        group = group_of(_unit(face.normal))
        group["planes"].append(face.id)
        group["area"] += face.area
    for axis, faces in whole_surfaces(model):
        group_of(axis)["revolutions"].append(faces)
    sets = [ParallelSet(tuple(map(float, g["d"])), tuple(g["planes"]), tuple(g["revolutions"]),
                        g["area"]) for g in groups]
    return sorted(sets, key=lambda s: (-s.count, -round(s.plane_area, 6),
                                       _conventional_rank(s.direction)))


def _conventional_rank(direction) -> int:
    """Ties of equal sets go to the CAD system's front (y), top (z) and side (x) axes, in
    that order, before any other direction."""
    for rank, axis in enumerate(((0, 1, 0), (0, 0, 1), (1, 0, 0))):
        if _parallel(direction, axis):
            return rank
    return 3


def normal_components(model: BRepModel, direction) -> dict:
    """Table 6.5: each plane face's normal resolved along the arrow (unit areas: "it is
    simply the number of surfaces orientated towards the viewing position that matters"),
    the positive totals for X and X', and the exposure bias (each total over both)."""
    d = _unit(direction)
    rows, towards, away = [], 0.0, 0.0
    for face in _plane_faces(model):
        c = float(np.dot(face.normal, d))
        towards += max(c, 0.0)
        away += max(-c, 0.0)
        rows.append({"face": face.id, "angle_deg": round(math.degrees(math.acos(
            max(-1.0, min(1.0, c)))), 2), "towards": round(max(c, 0.0), 4),
            "away": round(max(-c, 0.0), 4)})
    total = towards + away
    bias = (towards / total, away / total) if total > 0 else (0.5, 0.5)
    return {"faces": rows, "towards_total": towards, "away_total": away,
            "exposure_bias": bias}


# ---------------------------------------------------------------------------------------
# Algorithm A (6.2)

def view_selection_matrix(arrows: tuple[str, ...] = tuple(ARROWS)) -> np.ndarray:
    """Table 6.1 from the axioms: two or three views (a: at least two; b: no two opposite,
    so at most one per axis), in the thesis's order: two-view strategies by pairs of axes
    (Y-Z, X-Z, X-Y), then the three-view ones; on each axis the primed arrow first."""
    axes = [arrows[i:i + 2] for i in range(0, len(arrows), 2)]
    rows = []
    for views in (2, 3):
        for chosen_axes in reversed(list(itertools.combinations(range(len(axes)), views))):
            for sides in itertools.product((1, 0), repeat=views):
                row = np.zeros(len(arrows), dtype=int)
                for axis, side in zip(chosen_axes, sides):
                    row[2 * axis + side] = 1
                rows.append(row)
    return np.array(rows)


def _visible(core, spec, face_id: str) -> bool:
    seen, nodes = core.visible_nodes(spec, face_id)
    return nodes > 0 and seen >= CLEAR_SHARE * nodes


def visibility_matrix(model: BRepModel, core,
                      arrows: tuple[str, ...] = tuple(ARROWS)) -> np.ndarray:
    """Table 6.2: per arrow, plane faces counted as visible normal, hidden normal,
    visible parallel, hidden parallel and visible inclined. A face is visible when at
    least half its Nodes are (the clear surfaces of 6.4); a normal face turned away from
    the viewer is hidden; a parallel face, seen edge-on, by the Nodes of its line."""
    rows = []
    for name in arrows:
        d, right, up = view_frame(ARROWS[name])
        spec = ViewSpec(name, ViewKind.EXTERIOR, d, right, up)
        counts = [0, 0, 0, 0, 0]
        for face in _plane_faces(model):
            c = abs(float(np.dot(face.normal, d)))
            visible = _visible(core, spec, face.id)
            if c > _COS_TOL:
                counts[0 if visible else 1] += 1
            elif c < _SIN_TOL:
                counts[2 if visible else 3] += 1
            elif visible and np.dot(face.normal, d) > 0:
                counts[4] += 1
        rows.append(counts)
    return np.array(rows)


@dataclass(frozen=True)
class AlgorithmA:
    """Algorithm A's matrices and choice: ``strategy`` is a 0-based row of ``selection``."""

    arrows: tuple[str, ...]
    selection: np.ndarray
    visibility: np.ndarray
    consequence: np.ndarray
    strategy: int
    runner_up: int | None
    steps: tuple[DecisionRecord, ...]

    @property
    def views(self) -> tuple[str, ...]:
        return tuple(a for a, on in zip(self.arrows, self.selection[self.strategy]) if on)


def algorithm_a(model: BRepModel, core) -> AlgorithmA:
    """Algorithm A (6.2), steps 1-6: most visible normal surfaces, then fewest hidden
    ones, then only two views; the lowest strategy number where the thesis picks at random."""
    arrows = tuple(ARROWS)
    selection = view_selection_matrix(arrows)
    visibility = visibility_matrix(model, core, arrows)
    consequence = selection @ visibility
    rows = list(range(len(selection)))
    steps = []
    for code, key in ((A.MOST_VISIBLE_NORMAL, lambda r: -consequence[r, 0]),
                      (A.FEWEST_HIDDEN_NORMAL, lambda r: consequence[r, 1]),
                      (A.ONLY_TWO_VIEWS, lambda r: selection[r].sum())):
        best = min(key(r) for r in rows)
        kept = [r for r in rows if key(r) == best]
        steps.append(DecisionRecord(code, {"strategies": [r + 1 for r in kept]}))
        rows = kept
        if len(rows) == 1:
            break
    runner_up = next((r for r in sorted(range(len(selection)), key=lambda r: (
        -consequence[r, 0], consequence[r, 1], selection[r].sum(), r)) if r != rows[0]), None)
    if len(rows) > 1:
        steps.append(DecisionRecord(A.LOWEST_NUMBER, {"count": len(rows),
                                                      "strategy": rows[0] + 1}))
    return AlgorithmA(arrows, selection, visibility, consequence, rows[0], runner_up,
                      tuple(steps))


# ---------------------------------------------------------------------------------------
# Algorithm B (6.4)

#: The rule each reversal of a direction follows, as the evidence names it.
_REVERSAL_RULES = {B.REVERSED_MORE_NORMAL: "6.4.2",
                   B.REVERSED_EXPOSURE_BIAS: "6.4.2 (exposure bias)",
                   B.REVERSED_CONVENTION: "6.4.2 (convention)",
                   B.REVERSED_SAMPLE_UNCLEAR: "6.4.5 (sample unclear)",
                   B.REVERSED_LOW_POSTERIOR: "6.4.5 (D2 < 3)"}


@dataclass(frozen=True)
class DirectionChoice:
    """Steps 6.4.2-6.4.5 for one set of parallel surfaces: which of its two arrows to
    look along, with the evidence; ``reversal`` records why the set's direction was
    reversed, if it was."""

    direction: tuple[float, float, float]
    towards: int
    away: int
    odds: dict | None
    sampled: str | None
    sample_clear: bool | None
    reversal: DecisionRecord | None
    steps: tuple[DecisionRecord, ...] = field(default_factory=tuple)

    @property
    def reversed_by(self) -> str | None:
        """The rule that reversed the direction (6.4.2, 6.4.5), or None."""
        return None if self.reversal is None else _REVERSAL_RULES[self.reversal.code]

    def as_dict(self) -> dict:
        odds = None if self.odds is None else {k: v for k, v in self.odds.items()
                                                if not k.endswith("_fraction")}
        return {"direction": [round(c, 6) for c in self.direction],
                "arrow": arrow_name(self.direction), "N": self.towards, "N_prime": self.away,
                "odds": odds, "sampled_face": self.sampled, "sample_clear": self.sample_clear,
                "reversed_by": self.reversed_by, "steps": list(self.steps)}


def choose_direction(model: BRepModel, parallel: ParallelSet, core, spec_for,
                     rng: np.random.Generator) -> DirectionChoice:
    """Steps 6.4.2-6.4.5 for one set: count N and N' (6.4.2; when they are equal the
    exposure bias of Table 6.5 decides), the odds D1 (6.4.3), and when D1 reaches the
    threshold one normal surface with r > 0 sampled (6.4.4-6.4.5). ``spec_for(direction)``
    makes the view to sample in.

    The steps are followed as specified: D1 < 3 draws the current direction without a
    sample. (The prose before them suggests the reverse, sampling when the odds are low;
    Fig. 6.6, whose high odds are wrong, is the case the sample is for.)
    """
    d, towards, away, reversal, counted = _side_by_counts(model, parallel.direction)
    steps = [counted]
    if not towards:
        steps.append(DecisionRecord(B.NO_ODDS))
        return DirectionChoice(tuple(map(float, d)), 0, len(away), None, None, None,
                               reversal, tuple(steps))
    odds = clear_surface_odds(len(towards), len(away))
    steps.append(DecisionRecord(B.PRIOR_ODDS, {"C": odds["C"], "Q": odds["Q"],
                                               **_odds_parameters(odds, "prior", "d1")}))
    sampled = clear = None
    if odds["prior_odds"] < ODDS_THRESHOLD:
        steps.append(DecisionRecord(B.LOW_PRIOR_ODDS, {"threshold": ODDS_THRESHOLD}))
    else:
        distance = relative_distances(model, d)
        candidates = sorted(f for f in towards if distance[f] > 1e-9)
        if not candidates:
            steps.append(DecisionRecord(B.NOTHING_TO_SAMPLE))
        else:
            sampled = str(rng.choice(candidates))
            seen, nodes = core.visible_nodes(spec_for(d), sampled)
            clear = nodes > 0 and seen >= CLEAR_SHARE * nodes
            steps.append(DecisionRecord(B.SAMPLE_CLEAR if clear else B.SAMPLE_UNCLEAR, {
                "face": sampled, "r": distance[sampled], "seen": seen, "nodes": nodes}))
            posterior = _odds_parameters(odds, "posterior", "d2")
            if not clear:
                d, towards, away = -d, away, towards
                reversal = DecisionRecord(B.REVERSED_SAMPLE_UNCLEAR, {"sampled": sampled})
                steps.append(DecisionRecord(B.UNCLEAR_REVERSED))
            elif odds["posterior_odds"] < ODDS_THRESHOLD:
                d, towards, away = -d, away, towards
                reversal = DecisionRecord(B.REVERSED_LOW_POSTERIOR)
                steps.append(DecisionRecord(B.LOW_POSTERIOR_REVERSED,
                                            {**posterior, "threshold": ODDS_THRESHOLD}))
            else:
                steps.append(DecisionRecord(B.POSTERIOR_KEPT, posterior))
    return DirectionChoice(tuple(map(float, d)), len(towards), len(away), odds, sampled, clear,
                           reversal, tuple(steps))


def _side_by_counts(model: BRepModel, direction) -> tuple[np.ndarray, list[str], list[str],
                                                          DecisionRecord | None, DecisionRecord]:
    """Step 6.4.2: the direction reversed when more normal faces turn away (N' > N); when
    they are even, the exposure bias of Table 6.5 decides, else the side CAD systems show.
    Returns the direction, the normal faces turned towards and away from it, why it was
    reversed (None if it was not) and the step."""
    d = np.asarray(direction, dtype=float)
    towards, away = normal_planes(model, d)
    if len(away) > len(towards):
        return -d, away, towards, DecisionRecord(B.REVERSED_MORE_NORMAL), DecisionRecord(
            B.N_PRIME_GREATER, {"n_prime": len(away), "n": len(towards)})
    if len(away) < len(towards):
        return d, towards, away, None, DecisionRecord(B.N_NOT_LESS, {
            "n": len(towards), "n_prime": len(away)})
    bias = normal_components(model, d)["exposure_bias"]
    if abs(bias[0] - bias[1]) > 1e-9:
        flip = bias[1] > bias[0]
        reversed_code, kept_code, reason = (B.EVEN_BIAS_REVERSED, B.EVEN_BIAS_KEPT,
                                            B.REVERSED_EXPOSURE_BIAS)
        counted = {"towards": bias[0], "away": bias[1]}
    else:
        flip = float(d @ CONVENTIONAL_SIDES) < -1e-9
        reversed_code, kept_code, reason = (B.EVEN_CONVENTION_REVERSED, B.EVEN_CONVENTION_KEPT,
                                            B.REVERSED_CONVENTION)
        counted = {}
    step = DecisionRecord(reversed_code if flip else kept_code, {"n": len(towards), **counted})
    if flip:
        return -d, away, towards, DecisionRecord(reason), step
    return d, towards, away, None, step


def _odds_parameters(odds: dict, which: str, name: str) -> dict:
    """The prior or posterior odds as a step words them: ``name`` (D1, D2) as a fraction
    and its value."""
    top, bottom = odds[f"{which}_odds_fraction"]
    return {f"{name}_top": top, f"{name}_bottom": bottom, name: odds[f"{which}_odds"]}


# ---------------------------------------------------------------------------------------
# Algorithm C (6.6)

@dataclass(frozen=True)
class AuxiliaryVerdict:
    """Algorithm C on one direction: drawn or not, the deciding rule and the evidence."""

    direction: tuple[float, float, float]
    drawn: bool
    rule: DecisionRecord
    evidence: dict

    def as_dict(self) -> dict:
        return {"direction": [round(c, 6) for c in self.direction],
                "arrow": arrow_name(self.direction), "drawn": self.drawn, "rule": self.rule,
                "evidence": self.evidence}


def _arc_projections(model: BRepModel, direction) -> tuple[int, int]:
    """Rule 6.6.5: circular edges that project as ellipses (N1) and as true arcs or
    straight lines (N2) along the direction."""
    d = _unit(direction)
    ellipses = arcs = 0
    for edge in model.edges:
        if edge.kind is not CurveKind.CIRCLE or edge.degenerate or edge.axis is None:
            continue
        c = abs(float(np.dot(_unit(edge.axis), d)))
        if c > _COS_TOL or c < _SIN_TOL:
            arcs += 1
        else:
            ellipses += 1
    return ellipses, arcs


def algorithm_c(model: BRepModel, parallel: ParallelSet, accepted: list[ParallelSet],
                face_classes: dict[str, str] | None = None,
                orthographic: bool = False) -> AuxiliaryVerdict:
    """Rules 6.6.1-6.6.5 for a direction ranked third or lower, given the sets whose
    views are already accepted; ``orthographic`` when the direction is square to both
    principal ones (the third view of the arrangement) rather than an auxiliary one.

    Without function classes (none set on the part) rules 6.6.1 and 6.6.2 have no
    evidence to go on and are passed over; with them, a face without a class counts as a
    Boundary (4.5). Rule 6.6.3 rejects outright. Rules 6.6.4 (Nodes/Centres at least
    those of the accepted views) and 6.6.5 (Q at most 0.25) are read as the suggesting and
    the confirming indicator of 11.2, which warns that a single inequality makes
    questionable rejections: both for, the view is drawn; both against, it is not; when
    they disagree, evidence (b) of 6.6 decides: a direction square to both principal ones
    is drawn, an auxiliary one is not.
    """
    faces = parallel.faces
    evidence: dict = {"normal_surfaces": len(faces), "orthographic": orthographic}

    def verdict(drawn: bool, rule: C, parameters: dict | None = None) -> AuxiliaryVerdict:
        return AuxiliaryVerdict(parallel.direction, drawn,
                                DecisionRecord(rule, parameters or {}), evidence)

    if face_classes:
        classes = [face_classes.get(f, "Boundary") for f in faces]
        evidence["classes"] = sorted(set(classes))
        if "HardInterface" in classes:
            return verdict(True, C.HARD_INTERFACE)
        if set(classes) == {"Boundary"}:
            return verdict(False, C.ONLY_BOUNDARIES)
    else:
        evidence["classes"] = DecisionRecord(C.CLASSES_NOT_SET)
    if len(faces) < 3:
        return verdict(False, C.FEWER_THAN_THREE, {"count": len(faces)})
    nodes = len(model.nodes_and_centres(faces))
    least_accepted = min((len(model.nodes_and_centres(s.faces)) for s in accepted), default=0)
    ellipses, arcs = _arc_projections(model, parallel.direction)
    quotient = ellipses / arcs if arcs else (math.inf if ellipses else 0.0)
    evidence.update(nodes_and_centres=nodes, least_of_accepted_views=least_accepted,
                    ellipses=ellipses, arcs_or_lines=arcs, Q=quotient)
    suggesting = nodes >= least_accepted
    confirming = quotient <= ELLIPSE_QUOTIENT
    indicators = {
        "nodes": DecisionRecord(C.NODES_NOT_FEWER if suggesting else C.NODES_FEWER,
                                {"nodes": nodes, "least": least_accepted}),
        "quotient": DecisionRecord(C.QUOTIENT_WITHIN if confirming else C.QUOTIENT_EXCEEDS,
                                   {"ellipses": ellipses, "arcs": arcs,
                                    "limit": ELLIPSE_QUOTIENT})}
    if suggesting and confirming:
        return verdict(True, C.BOTH_INDICATORS_FOR, indicators)
    if not suggesting and not confirming:
        return verdict(False, C.BOTH_INDICATORS_AGAINST, indicators)
    mixed = C.MIXED_EVIDENCE_THIRD_VIEW if orthographic else C.MIXED_EVIDENCE_AUXILIARY
    return verdict(orthographic, mixed, indicators)


# ---------------------------------------------------------------------------------------
# The chosen views and their arrangement

#: Where a neighbour of the front view goes, per projection method (ISO 5456-2), by the
#: side of the part its viewer stands on: cell (column, row) and name.
_NEIGHBOURS = {
    "up": ("Top", (0, -1), (0, 1)),
    "down": ("Bottom", (0, 1), (0, -1)),
    "left": ("Left", (1, 0), (-1, 0)),
    "right": ("Right", (-1, 0), (1, 0)),
}
_MAX_AUXILIARY = 2


@dataclass(frozen=True)
class SelectedView:
    """A view chosen to be drawn, why, and (auxiliary views) the view carrying its arrow."""

    spec: ViewSpec
    decision: ViewDecisionRecord
    parent: str | None = None
    letter: str | None = None


@dataclass(frozen=True)
class ViewSelection:
    """The views to draw and the evidence common to them (Table 6.4 and the mode)."""

    views: tuple[SelectedView, ...]
    evidence: dict


def _perpendicular(a, b) -> bool:
    return geometry.perpendicular(a, b, _ANGLE_TOL)


def _parallel(a, b) -> bool:
    return geometry.parallel(a, b, _ANGLE_TOL)


def _extent(model: BRepModel, axis) -> tuple[float, float]:
    depths = np.concatenate([e.points @ _unit(axis) for e in model.edges])
    return float(depths.min()), float(depths.max())


def _base_area(model: BRepModel, down) -> float:
    """Plane area at the part's extreme along ``down`` turned that way: what it stands on."""
    low, high = _extent(model, down)
    slack = model.tolerances.at_scale(high - low)
    return sum(f.area for f in _plane_faces(model)
               if float(np.dot(f.normal, down)) > _COS_TOL
               and float(np.dot(f.normal_point, _unit(down))) > high - slack)


def _turning_axis(model: BRepModel, sets: list[ParallelSet]) -> np.ndarray | None:
    """The axis of a turned part: the first-ranked set's axis when one of its whole
    cylinders is the part's outside (its diameter is the part's extent across the axis)."""
    if not sets or not sets[0].revolutions:
        return None
    axis = np.asarray(sets[0].direction, dtype=float)
    across = max(float(np.subtract(*_extent(model, a)[::-1]))
                 for a in (_any_perpendicular(axis), np.cross(axis, _any_perpendicular(axis))))
    diameters = [2 * model.face(surface[0]).surface.radius for surface in sets[0].revolutions
                 if model.face(surface[0]).kind is SurfaceKind.CYLINDER]
    return axis if diameters and max(diameters) >= TURNED_SHARE * across else None


def _drawing_frame(model: BRepModel, axes: list[np.ndarray],
                   turning: np.ndarray | None = None) -> tuple[int, np.ndarray, dict]:
    """The front view's axis (an index into ``axes``: the two principal directions and
    the axis square to both) and the drawing's up direction, by three stated rules: the
    longest extent, or a turned part's axis, runs horizontally and shows in the front view
    (a shaft is drawn across its axis, as it lies in the lathe); of the other two axes'
    sides, the one with the largest plane base goes down (a part rests on its largest
    base); the model's own up (+z, then +y) is kept when its base is at least half the
    largest (most parts are modelled standing as they are used). The front view looks
    along the axis that is left."""
    spans = [float(np.subtract(*_extent(model, a)[::-1])) for a in axes]
    # Equal extents: the axis no principal view looks along counts as the longest, so
    # that the front view is one of them.
    longest = max(range(3), key=lambda i: (round(spans[i], 6), i == 2))
    if turning is not None:
        longest = next((i for i in range(3) if _parallel(axes[i], turning)), longest)
    sides = [(i, sign * axes[i]) for i in range(3) if i != longest for sign in (1.0, -1.0)]
    bases = [_base_area(model, -side) for _, side in sides]
    largest = max(bases)
    level = [(i, side) for (i, side), base in zip(sides, bases)
             if base >= MODELLED_UP_SHARE * largest]
    up_axis, up = max(level, key=lambda item: (round(float(item[1] @ (0, 0, 1)), 6),
                                               round(float(item[1] @ (0, 1, 0)), 6)))
    base = _base_area(model, -up)
    standing = (Views.STANDS_ON_LARGEST_BASE if base >= largest > 0
                else Views.KEEPS_MODELLED_UP if base > 0 else Views.NO_PLANE_BASE)
    front = 3 - longest - up_axis
    return front, up, {"longest_extent_mm": round(spans[longest], 3),
                       "horizontal_axis": arrow_name(axes[longest]),
                       "turned": turning is not None,
                       "base_area_mm2": round(base, 3), "up": arrow_name(up),
                       "standing": DecisionRecord(standing, {"up": arrow_name(up)})}


def _neighbour_side(direction, up, right) -> str | None:
    for side, axis in (("up", up), ("down", -up), ("right", right), ("left", -right)):
        if np.dot(direction, axis) > _COS_TOL:
            return side
    return None


@dataclass(frozen=True)
class _Principal:
    """A principal direction of the drawing: the side chosen, the set of surfaces normal
    to it (None if none is) and why the direction is drawn (``role``, e.g. 6.4.1's)."""

    choice: DirectionChoice
    parallel: ParallelSet | None
    role: Code


@dataclass(frozen=True)
class _Context:
    """What the steps of the selection share: the model, the hidden-line core, the sets of
    parallel surfaces ranked (Table 6.4) and the seeded generator of the samples (6.4.4)."""

    model: BRepModel
    core: object
    sets: list[ParallelSet]
    rng: np.random.Generator

    def choose(self, parallel: ParallelSet) -> DirectionChoice:
        return choose_direction(self.model, parallel, self.core, _sample_spec, self.rng)

    def set_along(self, direction) -> ParallelSet | None:
        return next((s for s in self.sets if _parallel(s.direction, direction)), None)

    def rank_of(self, parallel: ParallelSet | None) -> int | None:
        return None if parallel is None else self.sets.index(parallel) + 1


@dataclass(frozen=True)
class _Arrangement:
    """The front view's frame and the projection method, which place the other
    orthographic views around it (ISO 5456-2)."""

    front: np.ndarray
    up: np.ndarray
    right: np.ndarray
    first_angle: bool

    def view(self, direction, decision: ViewDecisionRecord) -> SelectedView:
        """The orthographic view along ``direction``, named and placed by its side."""
        side = _neighbour_side(np.asarray(direction), self.up, self.right)
        name, first_cell, third_cell = _NEIGHBOURS[side]
        hint = {"up": -self.front, "down": self.front}.get(side, self.up)
        return SelectedView(view_spec(name, ViewKind.EXTERIOR, direction,
                                      first_cell if self.first_angle else third_cell, hint),
                            decision)


def _sample_spec(direction) -> ViewSpec:
    """The view a surface is sampled in (6.4.4)."""
    return view_spec("sample", ViewKind.EXTERIOR, direction,
                     up_hint=_any_perpendicular(direction))


def select_views(model: BRepModel, core, projection, mode: str = "B",
                 auxiliary: bool = True, pictorial: bool = True,
                 face_classes: dict[str, str] | None = None, seed: int = 0) -> ViewSelection:
    """The views of the drawing (chapter 6): Algorithm B (default) or A for the two
    principal directions, Algorithm C for the third and any auxiliary views, then the
    front view's frame and the ISO 5456-2 arrangement for ``projection``."""
    if mode not in ("A", "B"):
        raise ValueError(f"view selection mode {mode!r} is unknown: use 'B' (default) or 'A'")
    context = _Context(model, core, parallel_sets(model), np.random.default_rng(seed))
    total = sum(s.count for s in context.sets)
    evidence = {"mode": mode, "seed": seed,
                "parallel_sets": [s.as_dict(total) for s in context.sets]}
    if mode == "A":
        principal, evidence["algorithm_a"] = _principal_by_algorithm_a(context)
    elif context.sets:
        principal = _principal_by_algorithm_b(context)
    else:
        return _standard_fallback(projection, pictorial, evidence)
    axes = [_unit(principal[0].choice.direction), _unit(principal[1].choice.direction)]
    axes.append(np.cross(axes[0], axes[1]))
    principal, up, evidence["front_frame"] = _front_first(context, principal, axes)
    front = _unit(principal[0].choice.direction)
    arrangement = _Arrangement(front, up, np.cross(up, front),
                               projection is Projection.FIRST_ANGLE)
    views = [_front_view(context, principal[0], mode, arrangement, evidence["front_frame"])]
    accepted = [p.parallel for p in principal[:1] if p.parallel is not None]
    for p in principal[1:]:
        views.append(arrangement.view(p.choice.direction, _principal_decision(context, p, mode)))
        if p.parallel is not None:
            accepted.append(p.parallel)
    rejected = []
    third_axis = next((a for a in axes if not any(_parallel(a, p.choice.direction)
                                                  for p in principal)), None)
    third_set = None if third_axis is None else context.set_along(third_axis)
    if mode == "B" and third_set is not None:
        third = _third_view(context, third_set, accepted, face_classes, arrangement, rejected)
        if third is not None:
            views.append(third)
            accepted.append(third_set)
    if auxiliary and mode == "B":
        views += _auxiliary_views(context, views, accepted, accepted + [third_set],
                                  face_classes, rejected)
    evidence["rejected"] = rejected
    if pictorial:
        views.append(_pictorial_view(arrangement))
    return ViewSelection(tuple(views), evidence)


def _principal_by_algorithm_a(context: _Context) -> tuple[list[_Principal], dict]:
    """6.2: the directions of Algorithm A's strategy, most visible normal surfaces first,
    and its matrices and steps as evidence."""
    result = algorithm_a(context.model, context.core)
    evidence = {
        "selection": result.selection.tolist(), "visibility": result.visibility.tolist(),
        "consequence": result.consequence.tolist(), "strategy": result.strategy + 1,
        "runner_up": None if result.runner_up is None else result.runner_up + 1,
        "steps": list(result.steps)}
    arrows = sorted(result.views, key=lambda a: -result.visibility[list(ARROWS).index(a), 0])
    step = DecisionRecord(A.DIRECTION_OF_STRATEGY, {"strategy": result.strategy + 1})
    principal = []
    for arrow in arrows:
        d = ARROWS[arrow]
        choice = DirectionChoice(d, *map(len, normal_planes(context.model, d)), None, None, None,
                                 None, (step,))
        principal.append(_Principal(choice, context.set_along(d), A.STRATEGY_VIEW))
    return principal, evidence


def _principal_by_algorithm_b(context: _Context) -> list[_Principal]:
    """6.4.1 and 6.4.6: the set with most normal surfaces and the next one square to it,
    each looked along from the side steps 6.4.2-6.4.5 choose; with no set square to the
    first, a model axis square to it (axiom a of 6.2: at least two views)."""
    first = context.sets[0]
    choice = context.choose(first)
    principal = [_Principal(choice, first, B.FIRST_SET)]
    second = next((s for s in context.sets[1:] if _perpendicular(s.direction, first.direction)),
                  None)
    if second is not None:
        principal.append(_Principal(context.choose(second), second, B.SQUARE_SET))
    else:
        d = _any_perpendicular(choice.direction)
        d = tuple(-d if float(d @ CONVENTIONAL_SIDES) < 0 else d)
        principal.append(_Principal(DirectionChoice(d, 0, 0, None, None, None, None, (
            DecisionRecord(B.NO_SQUARE_SET),)), None, Views.AT_LEAST_TWO_VIEWS))
    return principal


def _front_first(context: _Context, principal: list[_Principal], axes: list[np.ndarray]
                 ) -> tuple[list[_Principal], np.ndarray, dict]:
    """The principal directions with the front view's first, its up direction and the
    frame's evidence (:func:`_drawing_frame`). A principal direction along the up axis is
    drawn as the plan, one along the longest extent as an end view; when both are, the
    front view is the axis square to them, looked along as 6.4.2-6.4.5 choose."""
    front_index, up, frame_evidence = _drawing_frame(context.model, axes,
                                                     _turning_axis(context.model, context.sets))
    principal = list(principal)
    along = [i for i, p in enumerate(principal) if _parallel(p.choice.direction,
                                                             axes[front_index])]
    if along:
        principal.insert(0, principal.pop(along[0]))
        return principal, up, frame_evidence
    front_set = context.set_along(axes[2])
    choice = (context.choose(front_set) if front_set
              else DirectionChoice(tuple(axes[2] * (1 if axes[2] @ CONVENTIONAL_SIDES >= 0
                                                   else -1)), 0, 0, None, None, None,
                                   None, (DecisionRecord(B.NO_SURFACES_NORMAL),)))
    principal.insert(0, _Principal(choice, front_set, Views.ARRANGEMENT_FRONT))
    return principal, up, frame_evidence


def _line_of_sight(context: _Context, principal: _Principal, mode: str) -> dict:
    """What the words of a principal view's decision use: its arrow, the set normal to it
    and its rank, why it looks from its side, why it is drawn."""
    parallel = principal.parallel
    normal_set = DecisionRecord(B.NO_NORMAL_SET) if parallel is None else DecisionRecord(
        B.NORMAL_SET_RANK, {"count": parallel.count, "rank": context.rank_of(parallel)})
    return {"mode": mode, "arrow": arrow_name(principal.choice.direction),
            "normal_set": normal_set, "side": principal.choice.reversal,
            "role": DecisionRecord(principal.role)}


def _front_view(context: _Context, front: _Principal, mode: str, arrangement: _Arrangement,
                frame_evidence: dict) -> SelectedView:
    """The front view, and why it is the front: its frame (:func:`_drawing_frame`)."""
    code = Views.FRONT_TURNED_AXIS if frame_evidence["turned"] else Views.FRONT_LONGEST_EXTENT
    parameters = _line_of_sight(context, front, mode) | {
        "thesis_section": "6.4" if mode == "B" else "6.2",
        "longest_extent_mm": frame_evidence["longest_extent_mm"],
        "standing": frame_evidence["standing"]}
    decision = ViewDecisionRecord(code, parameters, front.choice.as_dict(),
                                  chosen=arrow_name(arrangement.front),
                                  runner_up=arrow_name(-arrangement.front))
    return SelectedView(view_spec("Front", ViewKind.EXTERIOR, arrangement.front, (0, 0),
                                  arrangement.up), decision)


def _principal_decision(context: _Context, principal: _Principal,
                        mode: str) -> ViewDecisionRecord:
    """Why a principal view beside the front view is drawn."""
    direction = np.asarray(principal.choice.direction)
    return ViewDecisionRecord(Views.PRINCIPAL, _line_of_sight(context, principal, mode),
                              principal.choice.as_dict(), chosen=arrow_name(direction),
                              runner_up=arrow_name(-direction))


def _third_view(context: _Context, third_set: ParallelSet, accepted: list[ParallelSet],
                face_classes, arrangement: _Arrangement, rejected: list) -> SelectedView | None:
    """Algorithm C (6.6) on the set along the axis square to both principal directions:
    the third view of the arrangement, or None with its rejection added to ``rejected``."""
    verdict = algorithm_c(context.model, third_set, accepted, face_classes, orthographic=True)
    if not verdict.drawn:
        rejected.append(verdict.as_dict())
        return None
    choice = context.choose(third_set)
    arrow = arrow_name(choice.direction)
    return arrangement.view(choice.direction, ViewDecisionRecord(
        C.THIRD_VIEW, {"arrow": arrow, "rule": verdict.rule},
        {"rules": verdict.as_dict(), "direction": choice.as_dict()}, chosen=arrow))


def _pictorial_view(arrangement: _Arrangement) -> SelectedView:
    """6.1: the isometric view from the front, right and above."""
    iso = arrangement.right + arrangement.front + arrangement.up
    return SelectedView(view_spec("Isometric", ViewKind.PICTORIAL, iso, up_hint=arrangement.up),
                        ViewDecisionRecord(Views.ISOMETRIC, chosen="isometric"))


def _auxiliary_views(context: _Context, views, accepted, judged, face_classes, rejected):
    """Algorithm C on the sets not yet ``judged``, given those ``accepted``: a direction
    square to one drawn view's direction (so that it can be projected from it, the view
    carrying its arrow) and not along any."""
    drawn = list(views)
    accepted = list(accepted)
    chosen = []
    for parallel in context.sets:
        if parallel in judged or len(chosen) >= _MAX_AUXILIARY:
            continue
        if any(_parallel(parallel.direction, v.spec.direction) for v in drawn):
            continue
        parent = next((v for v in drawn if _perpendicular(parallel.direction, v.spec.direction)),
                      None)
        verdict = algorithm_c(context.model, parallel, accepted, face_classes)
        if parent is None or not verdict.drawn:
            entry = verdict.as_dict()
            if parent is None:
                entry["rule"] = DecisionRecord(C.NO_PARENT_VIEW)
                entry["drawn"] = False
            rejected.append(entry)
            continue
        letter = "ABCDEFGH"[len(chosen)]
        towards, away = normal_planes(context.model, parallel.direction)
        direction = np.asarray(parallel.direction) * (1 if len(towards) >= len(away) else -1)
        # Its up is the parent's line of sight, so that the view unfolds from the parent.
        spec = view_spec(f"View {letter}", ViewKind.EXTERIOR, direction,
                         up_hint=parent.spec.direction)
        decision = ViewDecisionRecord(C.AUXILIARY_VIEW, {
            "letter": letter, "arrow": arrow_name(direction), "parent": parent.spec.name,
            "count": parallel.count, "rule": verdict.rule},
            verdict.as_dict() | {"rank": context.rank_of(parallel)}, chosen=arrow_name(direction))
        chosen.append(SelectedView(spec, decision, parent=parent.spec.name, letter=letter))
        accepted.append(parallel)
    return chosen


def _standard_fallback(projection, pictorial: bool, evidence: dict) -> ViewSelection:
    views = tuple(SelectedView(spec, ViewDecisionRecord(Views.STANDARD_ARRANGEMENT,
                                                        chosen=spec.name))
                  for spec in standard_views(projection, pictorial))
    return ViewSelection(views, evidence)
