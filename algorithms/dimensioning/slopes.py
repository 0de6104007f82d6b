"""Sloping faces set out by an angle (thesis 9.2, the dominant angle; ISO 129-1).

A plane inclined to the principal directions shows as a line in the view along its
edges; its corners are Nodes to locate (:mod:`.levels`). When the line makes a whole
degree with a principal direction of the view while its run across that direction is no
round length (20.207 = 35 tan 30°), the face was designed by its angle: the angle is
stated, and the corner's Level across that direction follows from the other corner's
(one strut of that direction's chain). Two such faces meeting in a V, mirrored about the
direction, are stated as one included angle between them ("60°").
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..drawing.views import ViewSpec
from ..features.measures import AngleMeasure
from ..geometry import unit
from ..model.brep import BRepModel, SurfaceKind
from .polar import is_round

__all__ = ["Slope", "sloping_faces", "v_pairs", "v_angle"]

_SLACK = 1e-4
_ANGLE_STEP_DEG, _TYPED_STEP_MM = 1.0, 0.05
_SQUARE = 1e-6


@dataclass(frozen=True)
class Slope:
    """A face set out at ``angle_deg`` from the principal direction ``along`` (its line
    running from ``start`` to ``end`` in the view ``view``), the other corner's Level
    across, along ``across``, fixed from the first's."""

    face: str
    view: str
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    along: tuple[float, float, float]
    across: tuple[float, float, float]
    angle_deg: float

    @property
    def measure(self) -> AngleMeasure:
        length = float(np.linalg.norm(np.subtract(self.end, self.start)))
        reference = tuple(map(float, np.add(self.start, length * np.asarray(self.along))))
        return AngleMeasure(((self.start, reference), (self.start, self.end)), self.angle_deg)


def _ends(model: BRepModel, face, spec: ViewSpec):
    """The face's two extreme vertices along its line in the view (it is seen edge on),
    a dormant one too (where it runs into a blend: the line's angle is the same)."""
    edges = [model.edge(e) for e in face.edge_ids()]
    points = np.array([p for e in edges if not e.closed for p in (e.start, e.end)],
                      dtype=float).reshape(-1, 3)
    if len(points) < 2:
        return None
    projected = spec.project(points)
    spread = projected - projected.mean(axis=0)
    direction = np.linalg.svd(spread, full_matrices=False)[2][0]
    order = np.argsort(spread @ direction)
    return points[order[0]], points[order[-1]]


def _slope(model: BRepModel, face, spec: ViewSpec, directions) -> Slope | None:
    ends = _ends(model, face, spec)
    if ends is None:
        return None
    start, end = ends
    in_view = [unit(d) for d in directions
               if abs(float(np.dot(unit(d), spec.direction))) < _SQUARE]
    run = end - start
    for along, across in (in_view, in_view[::-1]) if len(in_view) == 2 else ():
        if float(run @ along) < 0:
            along = -along
        if abs(float(run @ along)) < _SLACK:
            continue
        angle = math.degrees(math.atan2(abs(float(run @ across)), float(run @ along)))
        if 0.5 < angle < 89.5 and is_round(angle, _ANGLE_STEP_DEG) and \
                not is_round(abs(float(run @ across)), _TYPED_STEP_MM):
            return Slope(face.id, spec.name, tuple(map(float, start)), tuple(map(float, end)),
                         tuple(map(float, along)), tuple(map(float, across)),
                         round(angle, 6))
    return None


def sloping_faces(model: BRepModel, views, directions, explained: set[str]) -> list[Slope]:
    """The sloping plane faces set out by an angle, each on the first view that sees it
    edge on; faces a feature sizes (a chamfer) in ``explained`` left out."""
    found = []
    for face in model.faces:
        if face.kind is not SurfaceKind.PLANE or face.id in explained:
            continue
        normal = np.asarray(face.normal, dtype=float)
        if any(abs(float(normal @ unit(d))) > 1 - _SQUARE for d in directions):
            continue
        for spec in views:
            if abs(float(normal @ np.asarray(spec.direction, dtype=float))) < _SQUARE:
                slope = _slope(model, face, spec, directions)
                if slope is not None:
                    found.append(slope)
                break
    return found


def v_angle(a: Slope, b: Slope) -> AngleMeasure | None:
    """The angle of a V between the two slopes' lines as the view shows them: from the
    point where the lines meet (a model point at the first slope's depth) to the ends
    of their legs away from it; None when they are parallel."""
    basis = np.array([a.along, a.across], dtype=float)
    (pa, qa), (pb, qb) = ((basis @ np.asarray(s.start), basis @ np.asarray(s.end))
                          for s in (a, b))
    da, db = qa - pa, qb - pb
    cross = float(da[0] * db[1] - da[1] * db[0])
    if abs(cross) < _SLACK:
        return None
    t = float((pb - pa)[0] * db[1] - (pb - pa)[1] * db[0]) / cross
    apex = np.asarray(a.start) + t * np.subtract(a.end, a.start)
    ends = [max((np.asarray(p) for p in (s.start, s.end)),
                key=lambda p: float(np.linalg.norm(basis @ (p - apex)))) for s in (a, b)]
    legs = [basis @ (e - apex) for e in ends]
    cosine = float(legs[0] @ legs[1]) / float(np.linalg.norm(legs[0]) * np.linalg.norm(legs[1]))
    angle = math.degrees(math.acos(max(-1.0, min(1.0, cosine))))
    start = tuple(map(float, apex))
    return AngleMeasure(((start, tuple(map(float, ends[0]))), (start, tuple(map(float, ends[1])))),
                        round(angle, 6))


def _run(slope: Slope, along) -> np.ndarray:
    """The slope's run, oriented the way of ``along``."""
    run = np.subtract(slope.end, slope.start)
    return run if float(run @ np.asarray(along)) >= 0 else -run


def v_pairs(slopes: list[Slope]) -> list[tuple[Slope, Slope, AngleMeasure]]:
    """Slopes on one view at one angle from one direction, mirrored across it, whose
    lines meet at a whole-degree angle: a V, with its included angle."""
    pairs, used = [], set()
    for i, a in enumerate(slopes):
        for b in slopes[i + 1:]:
            if a.face in used or b.face in used or a.view != b.view or \
                    abs(a.angle_deg - b.angle_deg) > _SLACK or \
                    abs(abs(float(np.dot(a.along, b.along))) - 1) > _SQUARE:
                continue
            across_a, across_b = (float(np.dot(_run(s, a.along), a.across)) for s in (a, b))
            angle = v_angle(a, b)
            if across_a * across_b < 0 and angle is not None and \
                    is_round(angle.value, _ANGLE_STEP_DEG):
                pairs.append((a, b, angle))
                used |= {a.face, b.face}
    return pairs
