"""What else a sectional view needs (thesis 7.4: Algorithm E).

Algorithm D cuts the model on one plane. Algorithm E looks at what the cut still hides:
the other hard interfaces this view dimensions, which the thesis sorts into five classes
of model (M1 none, M2 one unclear, M3 one clear, M4 several with at least half their Nodes
visible, M5 several with fewer), and picks from Table 7.1's column for that class the
strategy of highest utility (the class is known with certainty, so no criterion of
chapter 5 is needed). A strategy that cannot be carried out on this model (an offset
section whose step no line of the view can separate, say) is passed over for the next,
and the reason recorded.

The thesis never built Algorithm E, and leaves two things open, read here as follows
(ADR 0006):

- A "hard interface" is a face of class Hard Interface when the part's faces have classes;
  when none has one, the bores seen side-on with a profile (``features.bores``) stand in,
  being where fits and screw seats are.
- One interface is one feature: the faces of a bore, and bores that meet (a cross hole
  into a bore), count once, as a draughtsman sees one passage; and a pattern of like
  features (same shape) counts once, as it is dimensioned once.

S4, the revolved section, is never drawn: it turns the cut of a plane square to the view
through 90 degrees onto the view itself, but every plane Algorithm D and E choose among is
normal to the viewing direction (parallel to the view), which turned would lie on the
view's own lines; and Table 7.1 ranks S4 last or joint last in every column.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..drawing.views import ViewSpec
from ..features.bores import Bore, bores, twins_shown
from ..geometry import Tolerances, perpendicular, same_surface
from ..model.brep import BRepModel, Face, SurfaceKind
from .records import DecisionRecord, E, record_dict

__all__ = ["TABLE_7_1", "MODEL_CLASSES", "Interface", "SectionStrategy",
           "model_class", "algorithm_e", "interfaces", "offset_step", "faces_extent"]

MODEL_CLASSES = ("M1", "M2", "M3", "M4", "M5")
#: Table 7.1: the utility of each strategy of 7.4 (rows S1-S6, whose meanings are the codes
#: ``E.S1``-``E.S6``) for each class of model (columns M1-M5).
TABLE_7_1 = {
    "S1": (1.0, 0.5, 1.0, 0.9, 0.5),
    "S2": (0.0, 0.8, 0.1, 0.6, 0.6),
    "S3": (0.0, 0.7, 0.1, 0.2, 0.5),
    "S4": (0.0, 0.1, 0.1, 0.2, 0.2),
    "S5": (0.0, 0.2, 0.1, 0.2, 0.2),
    "S6": (0.0, 0.6, 0.2, 0.4, 0.7),
}
_NEVER_DRAWN = {"S4": DecisionRecord(E.REVOLVED_ON_VIEW_LINES)}


@dataclass(frozen=True)
class Interface:
    """One hard interface still to be dimensioned in the sectioned view: its faces, its
    Nodes and Centres (P) and how many of them the cut model shows (V), the depth along
    the viewing direction of the plane that would show it, and its extent in the view
    (u0, v0, u1, v1)."""

    name: str
    faces: tuple[str, ...]
    nodes: int
    visible: int
    depth: float
    extent: tuple[float, float, float, float]

    @property
    def clear(self) -> bool:
        """Clear as 6.4 and 7.3.3 judge a surface: at least half its Nodes visible."""
        return 2 * self.visible >= self.nodes

    def as_dict(self) -> dict:
        return {"name": self.name, "faces": list(self.faces), "P": self.nodes,
                "V": self.visible, "clear": self.clear, "depth": round(self.depth, 6),
                "extent": [round(c, 4) for c in self.extent]}


@dataclass(frozen=True)
class SectionStrategy:
    """Algorithm E's decision for one sectional view, with its evidence: the strategies
    passed over and why, and ``failure``, why the strategy could not be carried out on
    the model (the section then stays as Algorithm D cut it)."""

    model_class: str
    strategy: str
    utility: float
    interfaces: tuple[Interface, ...]
    passed_over: tuple[tuple[str, DecisionRecord], ...]
    asked: bool = False
    failure: DecisionRecord | None = None

    @property
    def code(self) -> E:
        return E.AS_ASKED if self.asked else E.HIGHEST_UTILITY

    @property
    def parameters(self) -> dict:
        passed = [DecisionRecord(E.PASSED, {"strategy": s, "why": why})
                  for s, why in self.passed_over]
        return {"model_class": self.model_class, "interfaces": len(self.interfaces),
                "unclear": [i.name for i in self.interfaces if not i.clear],
                "strategy": self.strategy, "meaning": DecisionRecord(E[self.strategy]),
                "utility": self.utility,
                "passed_over": DecisionRecord(E.PASSED_OVER, {"passed": passed}) if passed
                else None, "failure": self.failure}

    def as_dict(self) -> dict:
        """The record for report.json, with records where words go, for the report to
        word; the decision itself stands for its sentence."""
        return {"algorithm": "E", "model_class": self.model_class, "strategy": self.strategy,
                "utility": self.utility, "meaning": DecisionRecord(E[self.strategy]),
                "column": {s: TABLE_7_1[s][MODEL_CLASSES.index(self.model_class)]
                           for s in TABLE_7_1},
                "interfaces": [i.as_dict() for i in self.interfaces],
                "passed_over": [{"strategy": s, "why": why} for s, why in self.passed_over],
                "sentence": self, **record_dict(self)}


def model_class(interfaces: list[Interface]) -> str:
    """7.4's class of model from the interfaces the cut leaves to dimension."""
    if not interfaces:
        return "M1"
    if len(interfaces) == 1:
        return "M3" if interfaces[0].clear else "M2"
    nodes = sum(i.nodes for i in interfaces)
    visible = sum(i.visible for i in interfaces)
    return "M4" if 2 * visible >= nodes else "M5"


def algorithm_e(interfaces: list[Interface], infeasible: dict[str, DecisionRecord],
                asked: str | None = None) -> SectionStrategy:
    """7.4: the strategy of highest utility in Table 7.1's column for the model's class
    that can be carried out; ``infeasible`` names the strategies that cannot, and why
    (ties go to the lower-numbered, simpler strategy). ``asked`` is a strategy the user
    asked for: taken when it can be carried out, else passed over with its reason."""
    cls = model_class(interfaces)
    column = MODEL_CLASSES.index(cls)
    ranked = sorted(TABLE_7_1, key=lambda s: (-TABLE_7_1[s][column], s))
    if asked is not None:
        if asked not in TABLE_7_1:
            raise ValueError(f"section strategy {asked!r} is unknown: use one of "
                             f"{', '.join(sorted(TABLE_7_1))}")
        ranked.insert(0, ranked.pop(ranked.index(asked)))
    passed_over = []
    for strategy in ranked:
        why = infeasible.get(strategy) or _NEVER_DRAWN.get(strategy)
        if why is None:
            break
        passed_over.append((strategy, why))
    return SectionStrategy(cls, strategy, TABLE_7_1[strategy][column], tuple(interfaces),
                           tuple(passed_over), strategy == asked)


def _meeting_groups(model: BRepModel, found: list[Bore]) -> list[list[Bore]]:
    """Bores that share an edge (one runs into the other) as one group each."""
    group = list(range(len(found)))

    def root(i: int) -> int:
        while group[i] != i:
            i = group[i]
        return i

    owner = {f: i for i, b in enumerate(found) for f in b.faces}
    for i, bore in enumerate(found):
        for face in bore.faces:
            for edge in model.face(face).edge_ids():
                for other in model.faces_of_edge(edge):
                    if other in owner:
                        group[root(owner[other])] = root(i)
    groups: dict[int, list[Bore]] = {}
    for i, bore in enumerate(found):
        groups.setdefault(root(i), []).append(bore)
    return list(groups.values())


def faces_extent(model: BRepModel, spec: ViewSpec, faces) -> tuple[float, float, float, float]:
    """The faces' extent in the view, (u0, v0, u1, v1)."""
    seen = spec.project(np.concatenate([model.edge(e).points for f in faces
                                        for e in model.face(f).edge_ids()]))
    return (float(seen[:, 0].min()), float(seen[:, 1].min()),
            float(seen[:, 0].max()), float(seen[:, 1].max()))


def _on_hard_surface(face: Face, hard: list[Face], tolerances: Tolerances) -> bool:
    """Whether a face of the cut lies on the surface of a Hard Interface face of the model
    (``geometry.same_surface``), a plane with its material on the same side: the face a
    cut leaves of a mating plane faces where the plane did."""
    return any(same_surface(h.surface, face.surface, tolerances)
               and (face.kind is not SurfaceKind.PLANE or float(np.dot(h.normal, face.normal)) > 0)
               for h in hard)


def interfaces(model: BRepModel, cut: BRepModel, cut_core, spec: ViewSpec,
               face_classes: dict | None, revealed: tuple[str, ...] = (),
               plane_depth: float | None = None) -> list[Interface]:
    """7.4's "other normal hard interfaces" of the cut model ``cut`` seen along ``spec``:
    with face classes, the features of ``cut`` on a surface of a Hard Interface face of
    ``model`` (normal planes turned to the view, bores seen side-on); without, the bores
    seen side-on with a profile. A bore the plane cut through is no longer whole, so it
    is revealed and not counted, and so is a bore of the same shape as one of those
    (``revealed``: their faces in ``model``), dimensioned through its twin. Bores in front
    of the plane at ``plane_depth`` are gone with the material: hidden in the exterior
    view and cut away in the section, they are shown nowhere, so they count as unclear
    (none of their Nodes visible), one per shape and unless a twin is left behind."""
    d = np.asarray(spec.direction, dtype=float)
    hard = [model.face(f) for f, c in (face_classes or {}).items() if c == "HardInterface"]
    twins = twins_shown(bores(model), revealed)
    tolerances = cut.tolerances
    side_on = [b for b in bores(cut) if perpendicular(b.axis, d, tolerances.angular)
               and b.shape not in twins
               and (not b.plain if not face_classes else
                    _on_hard_surface(cut.face(b.faces[0]), hard, tolerances))]
    span = float(np.ptp(np.concatenate([e.points for e in cut.edges]) @ d))
    # A feature's plane: a bore group's through the axis of its largest bore; a normal
    # plane's just in front of it (7.3.5), as cutting on a face leaves no cut face.
    features = [([f for b in g for f in b.faces],
                 float(np.dot(max(g, key=lambda b: len(b.faces)).point, d)))
                for g in _one_per_shape(_meeting_groups(cut, side_on))]
    if face_classes:
        features += [([f.id], float(np.dot(f.normal_point, d)) + 1e-3 * span)
                     for f in cut.faces if f.kind is SurfaceKind.PLANE
                     and float(np.dot(f.normal, d)) > 1 - 1e-9
                     and _on_hard_surface(f, hard, tolerances)]
    found = []
    for faces, depth in features:
        points = cut.nodes_and_centres(faces)
        visible = int((~cut_core.hidden_points(spec, points, tuple(faces))).sum())
        found.append(Interface("+".join(faces), tuple(faces), len(points), visible, depth,
                               faces_extent(cut, spec, faces)))
    if plane_depth is not None and not face_classes:
        found += _cut_away(model, spec, plane_depth, twins | {b.shape for b in side_on})
    return found


def _one_per_shape(groups: list[list[Bore]]) -> list[list[Bore]]:
    """One group of each shape: a pattern of like bores is one interface (dimensioned
    once, "n x ...")."""
    kept: dict[tuple, list[Bore]] = {}
    for group in groups:
        kept.setdefault(tuple(sorted(b.shape for b in group)), group)
    return list(kept.values())


def _largest_radius(model: BRepModel, bore: Bore) -> float:
    """The bore's largest radius, by its edges' distance from the axis."""
    axis, point = np.asarray(bore.axis), np.asarray(bore.point)
    points = np.concatenate([model.edge(e).points for f in bore.faces
                             for e in model.face(f).edge_ids()]) - point
    return float(np.linalg.norm(points - np.outer(points @ axis, axis), axis=1).max())


def _cut_away(model: BRepModel, spec: ViewSpec, plane_depth: float, shown: set) -> list:
    """The profiled bores seen side-on wholly in front of the plane, as unclear
    interfaces: one group of meeting bores per shape not in ``shown``."""
    d = np.asarray(spec.direction, dtype=float)
    span = float(np.ptp(np.concatenate([e.points for e in model.edges]) @ d))
    tolerances = model.tolerances
    # A bore the plane passes through, off its axis, is cut open: not wholly in front.
    ahead = [b for b in bores(model) if perpendicular(b.axis, d, tolerances.angular)
             and not b.plain and float(np.dot(b.point, d)) > plane_depth
             + _largest_radius(model, b) + tolerances.at_scale(span) and b.shape not in shown]
    found = []
    for group in _one_per_shape(_meeting_groups(model, ahead)):
        faces = [f for b in group for f in b.faces]
        depth = float(np.dot(max(group, key=lambda b: len(b.faces)).point, d))
        found.append(Interface("+".join(faces), tuple(faces),
                               len(model.nodes_and_centres(faces)), 0, depth,
                               faces_extent(model, spec, faces)))
    return found


def offset_step(revealed: list[tuple], hidden: list[tuple]) -> tuple[int, float, bool] | None:
    """Where an offset section (S2) can step from the first plane to the second: a line
    across the view (axis 0: u = constant, 1: v = constant) with every ``revealed``
    extent (u0, v0, u1, v1) on one side and every ``hidden`` one on the other, and
    whether the revealed side is the low one; None when no such line exists (the features
    overlap in the view)."""
    for axis in (0, 1):
        for first, second, revealed_low in ((revealed, hidden, True), (hidden, revealed, False)):
            gap0 = max(e[axis + 2] for e in first)
            gap1 = min(e[axis] for e in second)
            if gap0 < gap1:
                return axis, (gap0 + gap1) / 2, revealed_low
    return None
