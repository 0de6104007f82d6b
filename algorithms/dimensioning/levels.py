"""The Nodes of one direction's chain (4.4) with what lies at each, for the scheme.

Along a principal direction a Level is a position where plane faces normal to it lie or
axes of surfaces of revolution square to it run (a hole's, a boss's, a lug's arc): what a
linear dimension along the direction starts or ends at. The tangent Nodes of a blend are
not Levels (the Dormant Node axiom, 9.2): a fillet's axis is left out, its faces are sized
by their radius alone. Each Level also knows the model point that shows it in a view: a
vertex of one of its plane faces, or the centre of one of its circular edges, so that the
drawing and TechDraw both find it as a vertex of the view.
"""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from ..drawing.views import ViewSpec
from ..features.blends import tangent_edge
from ..features.parallel_surfaces import ANGLE_TOLERANCE_DEG
from ..geometry import unit
from ..model.brep import BRepModel, SurfaceKind
from .shown import MATCH_MM, ShownPoints

__all__ = ["Level", "levels_along", "level_point", "corners"]

_COS_TOL = float(np.cos(np.radians(ANGLE_TOLERANCE_DEG)))
_AXIAL = (SurfaceKind.CYLINDER, SurfaceKind.CONE)


@dataclass(frozen=True)
class Level:
    """A position along the direction and what lies there: ``planes`` normal to it,
    ``axial`` faces of revolution whose axis crosses it square, ``sloping`` faces
    inclined to it with a corner (a Node, 9.2) there, and ``nodes`` those corners."""

    position: float
    planes: tuple[str, ...] = ()
    axial: tuple[str, ...] = ()
    sloping: tuple[str, ...] = ()
    nodes: tuple[tuple[float, float, float], ...] = ()

    @property
    def faces(self) -> tuple[str, ...]:
        return self.planes + self.axial + self.sloping


def levels_along(model: BRepModel, direction, dormant: Iterable[str] = (),
                 explained: Iterable[str] = ()) -> tuple[Level, ...]:
    """The distinct Levels along ``direction``, lowest first; positions within the model's
    linear tolerance are one. Faces in ``dormant`` (blends) give no Level; the corners of
    a plane inclined to the direction (a rib's slope, a bevelled end) are Nodes to fix,
    unless a feature in ``explained`` sizes that face (a chamfer by its leg)."""
    d = unit(direction)
    skip, sized = set(dormant), set(explained)
    entries: list[tuple[float, str, object]] = []
    for face in model.faces:
        if face.id in skip:
            continue
        along = abs(float(np.dot(face.normal, d))) if face.kind is SurfaceKind.PLANE else 0.0
        if face.kind is SurfaceKind.PLANE and along > _COS_TOL:
            entries.append((float(np.dot(face.normal_point, d)), "plane", face.id))
        elif face.kind is SurfaceKind.PLANE and along > 1 - _COS_TOL and face.id not in sized:
            entries += [(float(np.dot(p, d)), "sloping", (face.id, tuple(map(float, p))))
                        for p in corners(model, face)]
        elif face.kind in _AXIAL and abs(float(np.dot(unit(face.surface.axis), d))) < 1 - _COS_TOL:
            entries.append((float(np.dot(face.surface.origin, d)), "axial", face.id))
    slack = max(model.tolerances.linear, 1e-6)
    levels: list[dict] = []
    for position, kind, what in sorted(entries, key=lambda e: e[0]):
        if not levels or position - levels[-1]["position"] > slack:
            levels.append({"position": position, "plane": [], "axial": [], "sloping": []})
        levels[-1][kind].append(what)
    return tuple(Level(round(lv["position"], 9), tuple(lv["plane"]), tuple(lv["axial"]),
                       tuple(dict.fromkeys(f for f, _ in lv["sloping"])),
                       tuple(p for _, p in lv["sloping"])) for lv in levels)


def corners(model: BRepModel, face) -> list[np.ndarray]:
    """The ends of a face's open edges, its corners, but for the dormant ones: on an edge
    along which the face meets its neighbour tangentially (a flank running into an arc,
    9.2), where the arc's centre and radius fix them."""
    edges = [model.edge(e) for e in face.edge_ids()]
    dormant = [p for e in edges if not e.closed and tangent_edge(model, e.id)
               for p in (e.start, e.end)]
    slack = max(model.tolerances.linear, 1e-6) * 10
    return [p for e in edges if not e.closed for p in (e.start, e.end)
            if not any(float(np.linalg.norm(p - q)) <= slack for q in dormant)]


def level_point(model: BRepModel, level: Level, spec: ViewSpec, along,
                shown: ShownPoints | None = None) -> tuple[tuple[float, float, float], int]:
    """The model point that shows ``level`` in the view ``spec``, and how (2 a visible
    point of the view, 1 a hidden one, 0 none, :class:`ShownPoints`): of the centres of
    its axial faces' circles seen round there (a hole's centre: one seen side on has
    none in the view) and the vertices of its plane faces, the one the view shows best,
    then nearest the viewer, then on the view's outline (the lowest, then leftmost)."""
    direction = np.asarray(spec.direction, dtype=float)
    seen_round = [f for f in level.axial
                  if abs(float(unit(model.face(f).surface.axis) @ direction)) > _COS_TOL]
    edges = [model.edge(e) for f in level.planes for e in model.face(f).edge_ids()]
    corners = [p for e in edges if not e.closed for p in (e.start, e.end)] or \
        [p for e in edges for p in e.points]
    candidates = np.array((_circle_centres(model, seen_round) if seen_round else []) + corners
                          + list(level.nodes), dtype=float).reshape(-1, 3)
    if not len(candidates):   # an axis seen side on, a pitch circle's bare centre
        centres = _circle_centres(model, level.axial)
        point = centres[0] if centres else tuple(float(level.position * c) for c in unit(along))
        return point, 0
    projected = spec.project(candidates)
    seen = np.array([shown.visibility(p) if shown else 0 for p in projected])
    depth = np.round(spec.depth(candidates), 6)
    best = int(np.lexsort((np.round(projected[:, 0], 6), np.round(projected[:, 1], 6),
                           -depth, -seen))[0])
    if seen[best] < 2 and shown is not None:
        stand_in = _visible_at_level(level, spec, along, shown, projected[best])
        if stand_in is not None:
            return stand_in, 2
    return tuple(float(c) for c in candidates[best]), int(seen[best])


def _visible_at_level(level: Level, spec: ViewSpec, along, shown: ShownPoints,
                      near: np.ndarray) -> tuple[float, float, float] | None:
    """Where the view shows the Level when none of its own vertices is visible there (a
    section, whose cut takes them away): the visible point of the view at the Level's
    position nearest where the feature is, as a model point in the view's plane."""
    if not len(shown.visible):
        return None
    d = unit(along)
    in_view = np.array([d @ np.asarray(spec.right, dtype=float),
                        d @ np.asarray(spec.up, dtype=float)])
    at_level = shown.visible[np.abs(shown.visible @ in_view - level.position) <= MATCH_MM]
    if not len(at_level):
        return None
    u, v = at_level[int(np.argmin(np.linalg.norm(at_level - near, axis=1)))]
    point = u * np.asarray(spec.right, dtype=float) + v * np.asarray(spec.up, dtype=float)
    return tuple(float(c) for c in point)


def _circle_centres(model: BRepModel, faces) -> list[tuple[float, float, float]]:
    return [tuple(map(float, model.edge(e).centre)) for f in faces
            for e in model.face(f).edge_ids()
            if model.edge(e).centre is not None and not model.edge(e).degenerate] or \
        [tuple(map(float, model.face(f).surface.origin)) for f in faces]
