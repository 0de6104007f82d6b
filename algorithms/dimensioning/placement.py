"""Where a view's dimensions go on the sheet: a simple, correct ISO 129-1 placement.

Rules, so a draughtsman can check them (all distances sheet mm):

- A linear dimension's line is parallel to what it measures, outside the view's outline:
  horizontal ones below the view (above it when the view has a title under it, "SECTION
  A-A"), vertical ones right of it, oblique (aligned) ones on the side their feature
  faces. The first
  line is 10 mm from the outline, each further parallel one 7 mm farther (twice the
  3.5 mm text and more); a smaller dimension is nearer the view than a larger one it
  overlaps, and dimensions that do not overlap share a line. Extension lines start 1 mm
  off the feature and end 2 mm past the dimension line.
- Text 3.5 mm high, aligned with its line and above it (ISO 129-1 method 1), centred;
  the arrows go outside when the space cannot hold the text and two arrows, the text
  beyond the end when it cannot hold the text alone.
- A circle seen along its axis: a diameter across it, a radius from its centre, at 45
  degrees, text on the line when it fits, else on a leader. A circle whose axis lies in
  the view (a turned diameter seen side-on) is dimensioned across its silhouette.
- A note on a leader (a hole callout, a chamfer, a circle too small for its text): an
  arrow on the feature, a leader at 45 degrees up and outward past the top of the view
  (to the right only when it leaves the outline through the top, clear of the vertical
  dimensions) and a horizontal shoulder carrying the text; the leaders of one side are
  stacked 7 mm apart in an order in which they do not cross.
- An angle: an arc about the lines' intersection between the rays that make the stated
  angle (the tightest such pair), 10 mm beyond the farther segment's end.
- A text that collides with one placed before it is staggered: a linear dimension's
  moved beyond one end of its line, a circle's dimension turned to another diagonal.

Items a view cannot show (a distance along the viewing direction, a circle seen
obliquely, parallel lines as an angle) are left out. :func:`dimension_room` runs the same
placement on a view at the origin, so the layout keeps room for exactly what is drawn.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from ..drawing.dimension_strokes import OUTSIDE_ARROW_OVERRUN, dimension_bounds
from ..drawing.primitives import (DIMENSION_TEXT_GAP, Bounds, Dimension, DimensionKind, Point,
                                  View, aligned_text_rotation, union_bounds)
from ..drawing.views import ViewSpec
from ..features.measures import AngleMeasure, CircleMeasure, LinearMeasure
from .items import DimensionItem

__all__ = ["place_dimensions", "dimension_room", "FIRST_LINE_MM", "LINE_SPACING_MM",
           "EXTENSION_GAP_MM", "EXTENSION_OVERRUN_MM"]

FIRST_LINE_MM = 10.0
LINE_SPACING_MM = 7.0
EXTENSION_GAP_MM = 1.0
EXTENSION_OVERRUN_MM = 2.0
#: The room one arrowhead takes on a dimension line.
ARROW_ROOM_MM = 3.5
#: Clear space kept around a text: to the extension lines, to another text, at the ends of
#: a leader's shoulder.
TEXT_CLEARANCE_MM = 1.0
_DIAGONAL = math.sqrt(0.5)
#: The directions a circle's dimension may take, preferred first (degrees): a diameter's
#: on distinct lines, a radius's on distinct rays.
_DIAMETER_ANGLES = (45.0, 135.0, 60.0, 120.0, 30.0, 150.0)
_RADIUS_ANGLES = (45.0, 135.0, 225.0, 315.0)
#: Tolerance on unit vectors: what counts as parallel or square.
_SQUARE = 1e-6


@dataclass(frozen=True)
class _Frame:
    """Where one view's dimensions are placed: its projection, its origin and scale on
    the sheet, its outline there, and whether a title sits under it."""

    spec: ViewSpec
    origin: Point
    scale: float
    outline: Bounds
    titled: bool

    def sheet(self, model_point) -> Point:
        x, y = self.spec.project(np.asarray([model_point], dtype=float))[0]
        return (self.origin[0] + self.scale * x, self.origin[1] + self.scale * y)

    def in_view(self, model_vector) -> np.ndarray:
        """A model direction as seen in the view (shorter when it leaves the view plane)."""
        return self.spec.project(np.asarray([model_vector], dtype=float))[0]

    def farthest(self, normal: tuple[float, float]) -> float:
        """How far the outline reaches along ``normal``."""
        x0, y0, x1, y1 = self.outline
        return max(x * normal[0] + y * normal[1] for x in (x0, x1) for y in (y0, y1))


@dataclass(frozen=True)
class _Linear:
    """A linear dimension before its row is known: its feature points on the sheet, the
    direction it measures (pointing right, or up), the side its line goes (away from the
    view), its prototype Dimension (texts, kind) and where its text goes along the line
    (None: centred)."""

    proto: Dimension
    start: Point
    end: Point
    along: tuple[float, float]
    side: tuple[float, float]
    arrows_outside: bool
    text_beyond: float | None

    def extent(self) -> tuple[float, float]:
        """What the dimension covers along its direction, text and outside arrows too."""
        lo, hi = sorted(_dot(p, self.along) for p in (self.start, self.end))
        overrun = OUTSIDE_ARROW_OVERRUN if self.arrows_outside else 0.0
        half = self.proto.text_width() / 2
        middle = (lo + hi) / 2 if self.text_beyond is None else hi + self.text_beyond
        return (min(lo - overrun, middle - half), max(hi + overrun, middle + half))


def _dot(p, q) -> float:
    return float(p[0] * q[0] + p[1] * q[1])


def _along(p: Point, u, distance: float) -> Point:
    return (p[0] + distance * u[0], p[1] + distance * u[1])


def _text_up(rotation_deg: float) -> tuple[float, float]:
    """The direction a text's letters stand up in (where "above its line" is)."""
    r = math.radians(rotation_deg)
    return (-math.sin(r), math.cos(r))


def _prototype(item: DimensionItem, kind: DimensionKind, view: str) -> Dimension:
    """The item's Dimension with its texts and no geometry yet: the callout's main text
    and, apart, its deviations as printed (the drawn text is the callout's)."""
    callout = item.callout
    rest = callout.text[len(callout.main):].strip() \
        if callout.text.startswith(callout.main) else ""
    return Dimension(kind, callout.value, callout.main, view, ((0.0, 0.0), (1.0, 0.0)),
                     references=item.references, tolerance=rest or None, name=item.name,
                     text_position=(0.0, 0.0))


def _line_side(start: Point, end: Point, along, frame: _Frame) -> tuple[float, float]:
    """Where a dimension along ``along`` goes: a horizontal one below the view (above
    it, titled), a vertical one right of it, an oblique one on the side its feature
    faces (away from the outline's middle)."""
    ux, uy = along
    if abs(uy) <= _SQUARE:
        return (0.0, 1.0) if frame.titled else (0.0, -1.0)
    if abs(ux) <= _SQUARE:
        return (1.0, 0.0)
    x0, y0, x1, y1 = frame.outline
    outward = ((start[0] + end[0] - x0 - x1) / 2, (start[1] + end[1] - y0 - y1) / 2)
    return (uy, -ux) if _dot(outward, (uy, -ux)) >= 0 else (-uy, ux)


def _linear(proto: Dimension, start: Point, end: Point, along, frame: _Frame
            ) -> _Linear | None:
    """A linear dimension of the feature points ``start`` and ``end`` along the in-view
    direction ``along``, or None when they do not lie apart along it."""
    ux, uy = along
    if ux < -_SQUARE or (abs(ux) <= _SQUARE and uy < 0):
        ux, uy = -ux, -uy
    space = abs(_dot(end, (ux, uy)) - _dot(start, (ux, uy)))
    if space < _SQUARE:
        return None
    width = proto.text_width()
    arrows_outside = space < width + 2 * ARROW_ROOM_MM
    text_beyond = None if width + 2 * TEXT_CLEARANCE_MM <= space else \
        OUTSIDE_ARROW_OVERRUN + TEXT_CLEARANCE_MM + width / 2
    return _Linear(proto, start, end, (ux, uy), _line_side(start, end, (ux, uy), frame),
                   arrows_outside, text_beyond)


def _placed_linear(plan: _Linear, row: int, frame: _Frame) -> Dimension:
    """The dimension on its ``row`` (0 nearest the view) beside the outline."""
    n = plan.side
    distance = frame.farthest(n) + FIRST_LINE_MM + LINE_SPACING_MM * row
    ends = sorted((plan.start, plan.end), key=lambda p: _dot(p, plan.along))
    line = tuple(_along(p, n, distance - _dot(p, n)) for p in ends)
    extension = tuple((_along(p, n, EXTENSION_GAP_MM), _along(q, n, EXTENSION_OVERRUN_MM))
                      for p, q in zip(ends, line))
    rotation = aligned_text_rotation(line[0], line[1])
    if plan.text_beyond is None:
        middle = ((line[0][0] + line[1][0]) / 2, (line[0][1] + line[1][1]) / 2)
    else:
        middle = _along(line[1], plan.along, plan.text_beyond)
    return replace(plan.proto, dimension_line=line, extension_lines=extension,
                   text_rotation_deg=rotation, arrows_outside=plan.arrows_outside,
                   text_position=_along(middle, _text_up(rotation), DIMENSION_TEXT_GAP))


def _rows(plans: list[_Linear]) -> list[int]:
    """Each plan's row on its side: one past the farthest row of the smaller (earlier)
    ones it overlaps, so that smaller dimensions lie nearer the view."""
    order = sorted(range(len(plans)), key=lambda i: (plans[i].proto.value,
                                                     plans[i].extent()[0]))
    rows = [0] * len(plans)
    for done, i in enumerate(order):
        lo, hi = plans[i].extent()
        below = [rows[j] for j in order[:done]
                 if math.dist(plans[j].side, plans[i].side) < _SQUARE
                 and plans[j].extent()[0] < hi + TEXT_CLEARANCE_MM
                 and lo - TEXT_CLEARANCE_MM < plans[j].extent()[1]]
        rows[i] = max(below) + 1 if below else 0
    return rows


@dataclass(frozen=True)
class _Note:
    """A note on a leader: its prototype, and the feature it points at (a circle's centre
    and sheet radius; a point and 0 for an edge)."""

    proto: Dimension
    anchor: Point
    radius: float

    def tip(self, side: int) -> Point:
        """Where its arrow touches the feature, for a leader going up to ``side`` (+1
        right, -1 left): on a circle, on the line through its centre."""
        return (self.anchor[0] + side * self.radius * _DIAGONAL,
                self.anchor[1] + self.radius * _DIAGONAL)


def _leader(note: _Note, side: int, height: float) -> Dimension:
    """The note on a 45-degree leader from its tip up to ``height``, then a shoulder to
    ``side`` as long as its text, the text on it."""
    tip = note.tip(side)
    knee = (tip[0] + side * (height - tip[1]), height)
    width = note.proto.text_width()
    shoulder = (knee[0] + side * (width + 2 * TEXT_CLEARANCE_MM), height)
    text = (knee[0] + side * (TEXT_CLEARANCE_MM + width / 2), height + DIMENSION_TEXT_GAP)
    return replace(note.proto, dimension_line=(tip, knee), leader=(tip, knee, shoulder),
                   text_position=text, text_rotation_deg=0.0)


def _leader_side(note: _Note, frame: _Frame) -> int:
    """+1 (up to the right) for a note right of the view's middle whose leader leaves the
    outline through its top, not through its right side where the vertical dimensions
    stand; -1 (up to the left) for the others."""
    x0, _, x1, y1 = frame.outline
    tip = note.tip(1)
    return 1 if note.anchor[0] >= (x0 + x1) / 2 and tip[0] + y1 - tip[1] <= x1 else -1


def _leaders(notes: list[_Note], frame: _Frame, first_row: int) -> list[Dimension]:
    """The notes' leaders, each going up to its :func:`_leader_side`, each side's shoulders
    stacked from ``first_row`` above the view. Parallel leaders cannot cross; the one
    whose line lies outermost gets the lowest shoulder, so no leader crosses another's
    shoulder."""
    placed = []
    for side in (1, -1):
        group = [n for n in notes if _leader_side(n, frame) == side]
        group.sort(key=lambda n: n.tip(side)[1] - side * n.tip(side)[0])
        for row, note in enumerate(group, first_row):
            height = frame.outline[3] + FIRST_LINE_MM + LINE_SPACING_MM * row
            placed.append(_leader(note, side, height))
    return placed


def _on_circle(item: DimensionItem, proto: Dimension, frame: _Frame
               ) -> tuple[Dimension, ...] | _Note:
    """A diameter across a circle seen along its axis, or a radius from its centre, at 45
    degrees, the text on the line's outer half; then, as alternatives for a text that
    collides, on other lines (a diameter) or rays (a radius) than the ones before it, so
    that concentric circles' dimensions do not lie on one line. A note on a leader when
    it does not fit."""
    measure = item.measure
    centre, radius = frame.sheet(measure.centre), measure.radius * frame.scale
    if proto.text_width() + 2 * ARROW_ROOM_MM > radius:
        return _Note(proto, centre, radius)
    alternatives = []
    angles = _RADIUS_ANGLES if proto.kind is DimensionKind.RADIUS else _DIAMETER_ANGLES
    for angle in angles:
        u = (math.cos(math.radians(angle)), math.sin(math.radians(angle)))
        start = centre if proto.kind is DimensionKind.RADIUS else _along(centre, u, -radius)
        end = _along(centre, u, radius)
        rotation = aligned_text_rotation(start, end)
        text = _along(_along(centre, u, radius / 2), _text_up(rotation), DIMENSION_TEXT_GAP)
        alternatives.append(replace(proto, dimension_line=(start, end),
                                    text_rotation_deg=rotation, text_position=text))
    return tuple(alternatives)


def _silhouette(measure: CircleMeasure, frame: _Frame) -> tuple[Point, Point, np.ndarray]:
    """A circle seen side-on: its silhouette's two sides and the direction across them."""
    axis = frame.in_view(measure.axis)
    across = np.array([-axis[1], axis[0]]) / np.linalg.norm(axis)
    centre, radius = frame.sheet(measure.centre), measure.radius * frame.scale
    return _along(centre, across, -radius), _along(centre, across, radius), across


def _rays(vertex: np.ndarray, segments, value: float) -> tuple[list, list[float]]:
    """The two rays from ``vertex`` along the lines that make the stated angle (each line
    gives two; of the pairs making ``value``, the one whose segments reach least far, so
    the arc is the tightest) and how far each segment reaches along its ray."""
    directions = [(b - a) / np.linalg.norm(b - a) for a, b in segments]

    def reach(ray, segment) -> float:
        return max(float((end - vertex) @ ray) for end in segment)

    pairs = [(s1 * directions[0], s2 * directions[1]) for s1 in (1, -1) for s2 in (1, -1)]
    error = [abs(math.degrees(math.acos(np.clip(a @ b, -1.0, 1.0))) - value) for a, b in pairs]
    best = min(error)
    rays = min((pair for pair, e in zip(pairs, error) if e < best + 1e-6),
               key=lambda pair: max(reach(r, seg) for r, seg in zip(pair, segments)))
    return list(rays), [reach(r, seg) for r, seg in zip(rays, segments)]


def _angle(proto: Dimension, measure: AngleMeasure, frame: _Frame) -> Dimension | None:
    """An arc about the lines' intersection between the rays making the angle, 10 mm
    beyond the farther segment's end, with extension lines along the rays out to it;
    None for parallel lines."""
    segments = [tuple(np.asarray(frame.sheet(x)) for x in line) for line in measure.lines]
    (p, q), (r, s) = segments
    d1, d2 = q - p, s - r
    cross = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(cross) < _SQUARE * np.linalg.norm(d1) * np.linalg.norm(d2):
        return None
    vertex = p + d1 * ((r - p)[0] * d2[1] - (r - p)[1] * d2[0]) / cross
    rays, reaches = _rays(vertex, segments, measure.value)
    radius = max(max(reaches), 0.0) + FIRST_LINE_MM
    extension = tuple((tuple(vertex + (max(reach, 0.0) + EXTENSION_GAP_MM) * ray),
                       tuple(vertex + (radius + EXTENSION_OVERRUN_MM) * ray))
                      for ray, reach in zip(rays, reaches))
    angles = [math.degrees(math.atan2(ray[1], ray[0])) for ray in rays]
    if (angles[1] - angles[0]) % 360.0 > 180.0:
        rays.reverse()
        angles.reverse()
    middle = math.radians(angles[0] + (angles[1] - angles[0]) % 360.0 / 2)
    rotation = aligned_text_rotation((0.0, 0.0), (-math.sin(middle), math.cos(middle)))
    return Dimension(proto.kind, proto.value, proto.text, proto.view,
                     tuple(tuple(vertex + radius * ray) for ray in rays), extension,
                     text_rotation_deg=rotation, references=proto.references,
                     tolerance=proto.tolerance, arc_centre=tuple(vertex), name=proto.name)


def _note_of(item: DimensionItem, proto: Dimension, frame: _Frame) -> _Note:
    """The feature a leader points at: a circle seen along its axis by its centre and
    radius; a circle seen side-on by its silhouette's upper side; an edge or a distance
    by the middle of its first two points."""
    measure = item.measure
    if isinstance(measure, CircleMeasure):
        if abs(float(np.dot(measure.axis, frame.spec.direction))) > 1 - _SQUARE:
            return _Note(proto, frame.sheet(measure.centre), measure.radius * frame.scale)
        return _Note(proto, max(_silhouette(measure, frame)[:2], key=lambda p: p[1]), 0.0)
    a, b = measure.points if isinstance(measure, LinearMeasure) else measure.lines[0]
    a, b = frame.sheet(a), frame.sheet(b)
    return _Note(proto, ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2), 0.0)


def _classified(items: Sequence[DimensionItem], frame: _Frame, view: str):
    """The items as linear dimensions to stack, notes to lead out, and the others placed
    already, each as its alternatives (on circles, angles); the items the view cannot
    show left out."""
    linear: list[_Linear] = []
    notes: list[_Note] = []
    placed: list[tuple[Dimension, ...]] = []
    for item in items:
        measure = item.measure
        proto = _prototype(item, DimensionKind(item.kind), view)
        if item.leader:
            notes.append(_note_of(item, proto, frame))
        elif isinstance(measure, LinearMeasure):
            along = frame.in_view(measure.axis)
            if np.linalg.norm(along) > 1 - _SQUARE:
                plan = _linear(proto, *(frame.sheet(p) for p in measure.points), along, frame)
                linear += [plan] if plan else []
        elif isinstance(measure, CircleMeasure):
            seen_along = abs(float(np.dot(measure.axis, frame.spec.direction)))
            if seen_along > 1 - _SQUARE:
                on_circle = _on_circle(item, proto, frame)
                if isinstance(on_circle, _Note):
                    notes.append(on_circle)
                else:
                    placed.append(on_circle)
            elif seen_along < _SQUARE:
                plan = _linear(proto, *_silhouette(measure, frame), frame)
                linear += [plan] if plan else []
        elif isinstance(measure, AngleMeasure):
            placed += [(d,) for d in (_angle(proto, measure, frame),) if d]
    return linear, notes, placed


def _overlap(a: Bounds, b: Bounds) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _text_slots(dim: Dimension) -> tuple[Dimension, ...]:
    """A straight dimension with its text where it is, then beyond its second end, then
    beyond its first."""
    (p0, p1), up = dim.dimension_line, _text_up(dim.text_rotation_deg)
    u = ((p1[0] - p0[0]) / math.dist(p0, p1), (p1[1] - p0[1]) / math.dist(p0, p1))
    beyond = OUTSIDE_ARROW_OVERRUN + TEXT_CLEARANCE_MM + dim.text_width() / 2
    return (dim,) + tuple(
        replace(dim, text_position=_along(_along(end, u, sign * beyond), up,
                                          DIMENSION_TEXT_GAP))
        for end, sign in ((p1, 1.0), (p0, -1.0)))


def _staggered(choices: list[tuple[Dimension, ...]]) -> list[Dimension]:
    """Of each dimension's alternatives the first whose text is clear of the texts
    chosen before it (the first when none is)."""
    chosen: list[Dimension] = []
    for alternatives in choices:
        clear = [d for d in alternatives
                 if not any(_overlap(d.text_box(), c.text_box()) for c in chosen)]
        chosen.append((clear or alternatives)[0])
    return chosen


def _placed(items: Sequence[DimensionItem], frame: _Frame, view: str
            ) -> tuple[Dimension, ...]:
    """The items placed, in their order: the notes' leaders first, which do not move,
    then the linear dimensions, then those on circles and the angles, each taking the
    first of its alternatives whose text is clear of those before."""
    linear, notes, others = _classified(items, frame, view)
    rows = _rows(linear)
    top_rows = [row + 1 for plan, row in zip(linear, rows) if plan.side[1] > _SQUARE]
    choices = [(d,) for d in _leaders(notes, frame, max(top_rows, default=0))]
    choices += [_text_slots(_placed_linear(plan, row, frame)) for plan, row in zip(linear, rows)]
    order = {item.name: index for index, item in enumerate(items)}
    return tuple(sorted(_staggered(choices + others), key=lambda d: order[d.name]))


def place_dimensions(items: Sequence[DimensionItem], view: View, spec: ViewSpec
                     ) -> tuple[Dimension, ...]:
    """The dimensions of the items on ``view`` (those whose ``view`` is its name) in
    sheet mm, by the rules above; ``spec`` is the view's projection."""
    frame = _Frame(spec, view.position, view.scale, view.sheet_bounds(), view.label is not None)
    return _placed([i for i in items if i.view == view.name], frame, view.name)


def dimension_room(items: Sequence[DimensionItem], spec: ViewSpec, bounds_1to1: Bounds,
                   scale: float, titled: bool = False) -> Bounds:
    """The view's box (view coordinates, 1:1) widened by what its dimensions cover at
    ``scale``: the same placement as :func:`place_dimensions`, its sheet mm divided by
    the scale. ``titled`` for a view with a title under it."""
    x0, y0, x1, y1 = bounds_1to1
    outline = (x0 * scale, y0 * scale, x1 * scale, y1 * scale)
    frame = _Frame(spec, (0.0, 0.0), scale, outline, titled)
    dims = _placed([i for i in items if i.view == spec.name], frame, spec.name)
    covered = union_bounds([outline] + [dimension_bounds(d) for d in dims])
    return tuple(c / scale for c in covered)  # type: ignore[return-value]
