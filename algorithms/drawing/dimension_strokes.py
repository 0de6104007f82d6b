"""What a :class:`~.primitives.Dimension` draws, as plain sheet geometry: its thin lines,
its arc, its leader and its arrows (ISO 129-1).

Every writer (SVG, DXF) draws these same strokes, and the placement measures the room a
dimension takes from them, so what is drawn is what the layout keeps room for.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .primitives import Arc, Bounds, Dimension, DimensionKind, LineKind, Point, union_bounds

__all__ = ["ARROW_LENGTH", "ARROW_ANGLE_DEG", "OUTSIDE_ARROW_OVERRUN", "ORIGIN_RADIUS", "Arrow",
           "DimensionStrokes", "dimension_strokes", "dimension_bounds"]

#: ISO 129-1 closed filled arrow: 3 mm long, 15 degrees included angle.
ARROW_LENGTH = 3.0
ARROW_ANGLE_DEG = 15.0
#: How far a dimension line runs on past an arrow drawn outside its extension line.
OUTSIDE_ARROW_OVERRUN = 2.0 * ARROW_LENGTH
#: ISO 129-1's origin indicator of a running dimension: a small open circle, drawn in
#: proportion to the arrowheads (its diameter one arrow's length).
ORIGIN_RADIUS = ARROW_LENGTH / 2
#: A share of a running dimension's line shorter than this is not drawn (its arrow is).
_SHORTEST_MM = 0.05


@dataclass(frozen=True)
class Arrow:
    """A closed filled arrowhead with its tip at ``tip`` pointing along ``direction``."""

    tip: Point
    direction: tuple[float, float]

    def outline(self) -> tuple[Point, Point, Point]:
        """The triangle: tip, then the two back corners."""
        norm = math.hypot(*self.direction)
        ux, uy = self.direction[0] / norm, self.direction[1] / norm
        half = ARROW_LENGTH * math.tan(math.radians(ARROW_ANGLE_DEG / 2))
        back = (self.tip[0] - ARROW_LENGTH * ux, self.tip[1] - ARROW_LENGTH * uy)
        return (self.tip, (back[0] - half * uy, back[1] + half * ux),
                (back[0] + half * uy, back[1] - half * ux))


@dataclass(frozen=True)
class DimensionStrokes:
    """A dimension's strokes in sheet mm: ``lines`` as (role, start, end) with role
    "extension-line" or "dimension-line"; ``arc`` an angular dimension's arc; ``leader``
    a note's polyline (empty otherwise); ``arrows`` its arrowheads; ``origin`` a running
    dimension's origin circle, where this member draws it. Lines that end
    at an arrow's tip stop inside the arrow, so that no line cap pokes past the tip."""

    lines: tuple[tuple[str, Point, Point], ...]
    arc: Arc | None
    leader: tuple[Point, ...]
    arrows: tuple[Arrow, ...]
    origin: Arc | None = None

    @property
    def arcs(self) -> tuple[Arc, ...]:
        """The arcs it draws: an angle's, a running dimension's origin circle."""
        return tuple(a for a in (self.arc, self.origin) if a is not None)


def _unit(p: Point, q: Point) -> tuple[float, float]:
    length = math.dist(p, q)
    return ((q[0] - p[0]) / length, (q[1] - p[1]) / length)


def _offset(p: Point, u: tuple[float, float], distance: float) -> Point:
    return (p[0] + distance * u[0], p[1] + distance * u[1])


def _straight_line(dim: Dimension) -> tuple[tuple[tuple[str, Point, Point], ...],
                                            tuple[Arrow, ...]]:
    """The dimension line and its arrows: two (one for a radius, at the second point),
    inside the extension lines or, ``arrows_outside``, outside them on an overrun."""
    p0, p1 = dim.dimension_line
    if math.dist(p0, p1) == 0.0:
        return (), ()
    u = _unit(p0, p1)
    back = (-u[0], -u[1])
    both = dim.kind is not DimensionKind.RADIUS
    if dim.arrows_outside:
        start = _offset(p0, back, OUTSIDE_ARROW_OVERRUN) if both else p0
        line = ("dimension-line", start, _offset(p1, u, OUTSIDE_ARROW_OVERRUN))
        arrows = (Arrow(p1, back),) + ((Arrow(p0, u),) if both else ())
        return (line,), arrows
    start = _offset(p0, u, ARROW_LENGTH / 2) if both else p0
    line = ("dimension-line", start, _offset(p1, back, ARROW_LENGTH / 2))
    return (line,), (Arrow(p1, u),) + ((Arrow(p0, back),) if both else ())


def _running_share(dim: Dimension) -> tuple[tuple[tuple[str, Point, Point], ...],
                                             tuple[Arrow, ...]]:
    """A running dimension member's share of the run's line: from where it takes the line
    over (clear of the origin's circle when that is where) to its one arrow."""
    assert dim.run is not None
    origin, end = dim.dimension_line
    if math.dist(origin, end) == 0.0:
        return (), ()
    u = _unit(origin, end)
    # Every line of a run has the origin's circle: a share starting within it starts at it.
    start = _offset(origin, u, max(_dot(u, origin, dim.run.draws_from), ORIGIN_RADIUS))
    line = ("dimension-line", start, _offset(end, u, -ARROW_LENGTH / 2))
    return ((line,) if _dot(u, line[1], line[2]) > _SHORTEST_MM else ()), (Arrow(end, u),)


def _dot(u: tuple[float, float], p: Point, q: Point) -> float:
    return u[0] * (q[0] - p[0]) + u[1] * (q[1] - p[1])


def _angular_arc(dim: Dimension) -> tuple[Arc, tuple[Arrow, ...]]:
    """The arc about ``arc_centre`` from the first point counter-clockwise to the second,
    with arrows along its tangents pointing away from its inside."""
    centre = dim.arc_centre
    assert centre is not None
    p0, p1 = dim.dimension_line
    a0 = math.degrees(math.atan2(p0[1] - centre[1], p0[0] - centre[0]))
    a1 = math.degrees(math.atan2(p1[1] - centre[1], p1[0] - centre[0]))
    arc = Arc(centre, math.dist(centre, p0), a0, a1, LineKind.THIN)
    r0, r1 = math.radians(a0), math.radians(a0 + arc.sweep_deg)
    return arc, (Arrow(p0, (math.sin(r0), -math.cos(r0))),
                 Arrow(arc.point_at(a0 + arc.sweep_deg), (-math.sin(r1), math.cos(r1))))


def dimension_strokes(dim: Dimension) -> DimensionStrokes:
    """What ``dim`` draws besides its text: a note on a leader draws the leader (its
    first segment is the dimension line) with an arrow on the feature; an angle its arc;
    any other its dimension line; all of them their extension lines."""
    extension = tuple(("extension-line", p, q) for p, q in dim.extension_lines)
    if dim.leader:
        tip, towards = dim.leader[0], dim.leader[1]
        arrow = Arrow(tip, _unit(towards, tip))
        start = _offset(tip, _unit(tip, towards), ARROW_LENGTH / 2)
        return DimensionStrokes(extension, None, (start,) + dim.leader[1:], (arrow,))
    if dim.kind is DimensionKind.ANGLE and dim.arc_centre is not None:
        arc, arrows = _angular_arc(dim)
        return DimensionStrokes(extension, arc, (), arrows)
    if dim.run is not None:
        lines, arrows = _running_share(dim)
        origin = Arc(dim.dimension_line[0], ORIGIN_RADIUS, 0.0, 360.0, LineKind.THIN) \
            if dim.run.origin else None
        return DimensionStrokes(extension + lines, None, (), arrows, origin)
    lines, arrows = _straight_line(dim)
    return DimensionStrokes(extension + lines, None, (), arrows)


def dimension_bounds(dim: Dimension) -> Bounds:
    """The sheet area ``dim`` covers: its strokes, its arrowheads and its text."""
    strokes = dimension_strokes(dim)
    points = [p for _, start, end in strokes.lines for p in (start, end)]
    points += list(strokes.leader) + [p for a in strokes.arrows for p in a.outline()]
    boxes = [(x, y, x, y) for x, y in points] + [dim.text_box()]
    boxes += [arc.bounds() for arc in strokes.arcs]
    return union_bounds(boxes)
