"""Algorithm G (thesis 8.4): the hidden detail a view keeps.

"The dimensioning algorithm ... is the arbiter for hidden detail": a hidden edge a
dimension of the view ends on (a Node or a Centre that could not be indicated
otherwise) is kept first. Every other hidden edge is "missing" detail, added back unless
hard evidence is against it, because it would crowd the detail already in place:

a) a line close to a parallel hidden line already kept;
b) an arc close to a concentric hidden arc already kept;
c) an edge tangential, or nearly, to a hidden edge already kept.

"Close" is on the sheet: :data:`CLOSE_MM`, under which two dashed lines run together
into one band to the eye (ISO 128-20 asks at least 0.7 mm between parallel lines; a
dashed line's gaps need about twice that to be read apart). The longest missing edges
are offered first, so a short edge crowding a long one is the one left out. Each view
gets a record of what was kept, added and left out.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..drawing.primitives import Arc, Line, LineKind
from .shown import MATCH_MM

__all__ = ["CLOSE_MM", "HiddenDetail", "select_hidden_detail"]

CLOSE_MM = 1.5
#: Two lines within this many degrees are parallel; a line and an arc meet tangentially
#: when the line's distance from the arc's centre is the radius within the close distance.
PARALLEL_DEG = 5.0


@dataclass(frozen=True)
class HiddenDetail:
    """A view's curves after Algorithm G and its record: hidden curves a dimension
    needs, added back, and left out (with the evidence against each, a, b or c)."""

    curves: tuple
    needed: int
    added: int
    left_out: dict

    def as_dict(self) -> dict:
        return {"needed": self.needed, "added": self.added,
                "left_out": dict(self.left_out), "close_mm": CLOSE_MM}


def _ends(curve) -> list[tuple[float, float]]:
    if isinstance(curve, Line):
        return [curve.start, curve.end]
    if isinstance(curve, Arc) and not curve.is_full:
        return [curve.point_at(curve.start_deg), curve.point_at(curve.end_deg)]
    return []


def _at(point, points: np.ndarray) -> bool:
    return bool(len(points)) and float(np.min(np.linalg.norm(points - point, axis=1))) <= MATCH_MM


def _needed(hidden: list, points: np.ndarray, circles) -> list:
    """The hidden curves a dimension needs: one ending where a dimension ends, the
    circle a diameter or radius measures, and of the arcs about a centre a dimension
    ends at the largest (the feature's extent; the others are its steps)."""
    needed = [c for c in hidden if any(_at(p, points) for p in _ends(c))]
    needed += [c for c in hidden if isinstance(c, Arc) and any(
        math.dist(c.centre, centre) <= MATCH_MM and abs(c.radius - radius) <= MATCH_MM
        for centre, radius in circles)]
    arcs_at: dict[tuple, Arc] = {}
    for arc in (c for c in hidden if isinstance(c, Arc) and _at(c.centre, points)):
        key = tuple(np.round(arc.centre, 3))
        if key not in arcs_at or arc.radius > arcs_at[key].radius:
            arcs_at[key] = arc
    chosen = {id(c) for c in needed} | {id(c) for c in arcs_at.values()}
    return [c for c in hidden if id(c) in chosen]


def _line_gap(a: Line, b: Line, close: float) -> bool:
    """Evidence a: ``a`` parallel to ``b`` and closer than ``close`` where they overlap."""
    da, db = np.subtract(a.end, a.start), np.subtract(b.end, b.start)
    la, lb = float(np.linalg.norm(da)), float(np.linalg.norm(db))
    if la == 0.0 or lb == 0.0:
        return False
    cosine = abs(float(da @ db)) / (la * lb)
    if cosine < math.cos(math.radians(PARALLEL_DEG)):
        return False
    u = db / lb
    offsets = [float(np.cross(u, np.subtract(p, b.start))) for p in (a.start, a.end)]
    along = sorted(float(u @ np.subtract(p, b.start)) for p in (a.start, a.end))
    overlaps = along[1] > 0.0 and along[0] < lb
    return overlaps and max(abs(o) for o in offsets) < close


def _arc_gap(a: Arc, b: Arc, close: float) -> bool:
    """Evidence b: concentric and their radii closer than ``close``."""
    return math.dist(a.centre, b.centre) <= MATCH_MM and abs(a.radius - b.radius) < close \
        and a is not b


def _tangent(line: Line, arc: Arc, close: float) -> bool:
    """Evidence c: the line touches the arc's circle, or nearly, within its length."""
    d = np.subtract(line.end, line.start)
    length = float(np.linalg.norm(d))
    if length == 0.0:
        return False
    u = d / length
    to_centre = np.subtract(arc.centre, line.start)
    foot = float(u @ to_centre)
    distance = abs(float(np.cross(u, to_centre)))
    return -close <= foot <= length + close and abs(distance - arc.radius) < close


def _against(curve, kept: list, close: float) -> str | None:
    """The evidence (a, b or c) against adding ``curve`` to the ``kept`` hidden curves."""
    for other in kept:
        if isinstance(curve, Line) and isinstance(other, Line) and _line_gap(curve, other, close):
            return "a"
        if isinstance(curve, Arc) and isinstance(other, Arc) and _arc_gap(curve, other, close):
            return "b"
        line, arc = (curve, other) if isinstance(curve, Line) else (other, curve)
        if isinstance(line, Line) and isinstance(arc, Arc) and _tangent(line, arc, close):
            return "c"
    return None


def select_hidden_detail(curves, dimension_points, scale: float, circles=()) -> HiddenDetail:
    """Algorithm G on a view's ``curves`` (view coordinates) at ``scale``, the
    ``dimension_points`` (view coordinates) being where its dimensions end and
    ``circles`` ((centre, radius), view coordinates) the circles they measure."""
    points = np.array(dimension_points, dtype=float).reshape(-1, 2)
    hidden = [c for c in curves if getattr(c, "kind", None) is LineKind.HIDDEN]
    others = [c for c in curves if getattr(c, "kind", None) is not LineKind.HIDDEN]
    kept = _needed(hidden, points, circles)
    needed = len(kept)
    close = CLOSE_MM / scale
    left_out: dict[str, int] = {}
    for curve in sorted((c for c in hidden if not any(c is k for k in kept)),
                        key=lambda c: -c.length()):
        evidence = _against(curve, kept, close)
        if evidence is None:
            kept.append(curve)
        else:
            left_out[evidence] = left_out.get(evidence, 0) + 1
    drawn = {id(c) for c in kept} | {id(c) for c in others}
    ordered = tuple(c for c in curves if id(c) in drawn)
    return HiddenDetail(ordered, needed, len(kept) - needed, left_out)

