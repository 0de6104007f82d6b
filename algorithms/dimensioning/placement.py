"""Where a drawing's dimensions go on the sheet (thesis 10.2-10.4, ISO 129-1).

Every dimension is placed against everything already on the sheet (the views' lines,
their centre and hatch lines, the letters, the dimensions placed before it), held in a
:class:`~.field.Field`, and judged by :mod:`.weights`: what a reader cannot read
through is a fault, the rest a cost in mm of projection line. Per view, in the scheme's
order (class by class, 10.4.1-10.4.9):

- Linear dimensions are the sliders of 10.3 (:mod:`.sliders`): outside the view on the
  side nearer their attractors, 10 mm from its Edges and 7 mm from each other, smaller
  ones nearer the view, inside it when that is clearly better; texts staggered.
- A circle seen along its axis (Fig. 4.10): a diameter across it or a radius from its
  centre at an angle that superposes no centre line, its text inside on the line when it
  fits and is clear, outside beyond the arrows when not, or on a leader.
- A note on a leader (a hole callout, a chamfer): the leader radial to its circle (or
  from its edge) at one of a dozen angles, out of the view to a horizontal shoulder that
  carries the text, as short as keeps it clear.
- An angle: an arc about the lines' intersection between the rays that make it, the
  first radius 10 mm beyond the farther segment's end that keeps it clear.

Items a view cannot show (a distance along the viewing direction, a circle seen
obliquely, parallel lines as an angle) are left out. :func:`dimension_room` runs the same
placement on a view alone, so the layout keeps room for what is drawn (10.2).
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from ..drawing.dimension_strokes import OUTSIDE_ARROW_OVERRUN, dimension_bounds
from ..drawing.primitives import (DIMENSION_TEXT_GAP, Arc, Bounds, Dimension, DimensionKind, Point,
                                  Text, View, aligned_text_rotation, union_bounds)
from ..drawing.views import ViewSpec
from ..features.measures import AngleMeasure, CircleMeasure, LinearMeasure
from ..progress import NO_PROGRESS, Progress, counted
from .field import Field, strokes_of
from .items import DimensionItem
from .sliders import (ARROW_ROOM_MM, EXTENSION_GAP_MM, EXTENSION_OVERRUN_MM, FIRST_LINE_MM,
                      LINE_SPACING_MM, TEXT_CLEARANCE_MM, Slider, settle_sliders, text_up)
from .weights import STAGGER_MM, TEXT_BEYOND_MM, Assessment, assess, clearest

__all__ = ["place_dimensions", "dimension_room", "clear_letters", "ROOM_MARGIN_MM", "FIRST_LINE_MM", "LINE_SPACING_MM",
           "EXTENSION_GAP_MM", "EXTENSION_OVERRUN_MM"]



@dataclass(frozen=True)
class _Search:
    """How widely a dimension's candidates are sought (degrees from the sheet's x axis,
    preferred first): a diameter's lines, a radius's rays, a leader's directions (none
    along a centre line, none square), how many shoulder heights a leader tries beyond
    the outline and how many inside it (a note in a clear space within the view, for a
    feature the dimensions all round the view leave no way out to), how many radii an
    angle's arc, and where along the arc its text may stand (a fraction of its sweep;
    the middle and beyond the ends always)."""

    diameter_angles: tuple[float, ...]
    radius_angles: tuple[float, ...]
    leader_angles: tuple[float, ...]
    leader_reaches: int
    inner_reaches: int
    angle_radii: int
    arc_text_at: tuple[float, ...]


def _every(step: float, start: float, stop: float) -> tuple[float, ...]:
    """Every ``step`` degrees in [start, stop), none square to the sheet's axes."""
    count = int(round((stop - start) / step))
    return tuple(a for a in (start + step * i for i in range(count)) if a % 90.0)


#: The usual few candidates; when none of them is clear, the many of the wide search.
_USUAL = _Search((45.0, 135.0, 30.0, 150.0, 60.0, 120.0, 15.0, 165.0, 75.0, 105.0),
                 (45.0, 135.0, 315.0, 225.0, 30.0, 150.0, 60.0, 120.0, 330.0, 210.0, 300.0,
                  240.0),
                 (45.0, 135.0, 30.0, 150.0, 60.0, 120.0, 315.0, 225.0, 330.0, 210.0, 300.0,
                  240.0), 6, 0, 8, (0.25, 0.75))
_WIDE = _Search(_every(7.5, 7.5, 180.0), _every(7.5, 7.5, 360.0), _every(7.5, 7.5, 360.0),
                14, 4, 16, (0.1, 0.2, 0.3, 0.4, 0.6, 0.7, 0.8, 0.9))
#: What a strategy costs over the plain one (mm of pull): a circle's text outside it, a
#: circle dimensioned on a leader rather than on itself.
_OUTSIDE_TEXT_MM = 4.0
_LEADER_MM = 8.0
#: The room planned on a view alone keeps this much more (sheet mm) on each side its
#: dimensions take: the final placement sees the whole sheet and may need a little more.
ROOM_MARGIN_MM = LINE_SPACING_MM / 2
#: An angle stated by its vertically opposite angle (the same value, across the vertex,
#: on projection lines along the lines carried on through it) costs this much more.
_OPPOSITE_ANGLE_MM = 6.0
#: An angle whose lines meet so far off (the arc's sheet mm from their intersection) is
#: drawn about the nearer end of one of them instead, from a parallel to the other.
_FAR_VERTEX_MM = 80.0
#: How near an arc's end a radius or a leader may meet it (degrees).
_ARC_END_DEG = 5.0
#: A radius line longer than this (sheet mm) starts short of its centre (ISO 129-1: a
#: large radius whose centre need not be shown), as long as its text and arrow need.
_LONGEST_RADIUS_LINE_MM = 40.0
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
    arcs: tuple[Arc, ...] = ()

    def spans(self, centre: Point, radius: float) -> list[tuple[float, float]] | None:
        """Where on a circle about the sheet point ``centre`` the view draws it: the
        (start, sweep) in degrees of each of its arcs there; None when it draws it whole
        or not as arcs (every direction will do)."""
        view_centre = ((centre[0] - self.origin[0]) / self.scale,
                       (centre[1] - self.origin[1]) / self.scale)
        slack = max(1e-3, 1e-6 * radius / self.scale)
        found = [(a.start_deg, a.sweep_deg) for a in self.arcs
                 if math.dist(a.centre, view_centre) < slack
                 and abs(a.radius - radius / self.scale) < slack]
        if not found or any(sweep >= 360.0 - 1e-9 for _, sweep in found):
            return None
        return found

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



def _prototype(item: DimensionItem, kind: DimensionKind, view: str) -> Dimension:
    """The item's Dimension with its texts and no geometry yet: the callout's main text
    and, apart, its deviations as printed (the drawn text is the callout's)."""
    callout = item.callout
    rest = callout.text[len(callout.main):].strip() \
        if callout.text.startswith(callout.main) else ""
    return Dimension(kind, callout.value, callout.main, view, ((0.0, 0.0), (1.0, 0.0)),
                     references=item.references, tolerance=rest or None, name=item.name,
                     text_position=(0.0, 0.0))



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




def _arcs(curves) -> tuple[Arc, ...]:
    return tuple(c for c in curves if isinstance(c, Arc))


def _on_arc(angle_deg: float, spans: list[tuple[float, float]] | None) -> bool:
    """Whether the direction ``angle_deg`` from a circle's centre meets it where it is
    drawn, not within :data:`_ARC_END_DEG` of an arc's end."""
    if spans is None:
        return True
    return any(_ARC_END_DEG <= (angle_deg - start) % 360.0 <= sweep - _ARC_END_DEG
               for start, sweep in spans)


def _directions(preferred: Sequence[float], spans: list[tuple[float, float]] | None
                ) -> list[float]:
    """The preferred directions that meet the circle where it is drawn, then the middle
    of each of its arcs (so that a short arc always has one)."""
    return [a for a in preferred if _on_arc(a, spans)] + \
        [(start + sweep / 2) % 360.0 for start, sweep in spans or ()]


def _dot(p, q) -> float:
    return float(p[0] * q[0] + p[1] * q[1])


def _along(p: Point, u, distance: float) -> Point:
    return (p[0] + distance * u[0], p[1] + distance * u[1])


def _unit(angle_deg: float) -> tuple[float, float]:
    return (math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg)))


def _sides(start: Point, end: Point, along, frame: _Frame) -> tuple[tuple[float, float], ...]:
    """The sides a linear dimension may go to, the usual one first: a horizontal one
    below the view (only above it, titled), a vertical one right of it, an oblique one
    on the side its feature faces (away from the outline's middle)."""
    ux, uy = along
    if abs(uy) <= _SQUARE:
        return ((0.0, 1.0),) if frame.titled else ((0.0, -1.0), (0.0, 1.0))
    if abs(ux) <= _SQUARE:
        return ((1.0, 0.0), (-1.0, 0.0))
    x0, y0, x1, y1 = frame.outline
    outward = ((start[0] + end[0] - x0 - x1) / 2, (start[1] + end[1] - y0 - y1) / 2)
    first = (uy, -ux) if _dot(outward, (uy, -ux)) >= 0 else (-uy, ux)
    return (first, (-first[0], -first[1]))


def _slider(owner: int, proto: Dimension, start: Point, end: Point, along, frame: _Frame,
            datum: str = "") -> Slider | None:
    """A slider between the feature points ``start`` (a location's datum point) and
    ``end`` measuring along the in-view direction ``along`` (turned to point right, or
    up), or None when they do not lie apart along it; ``datum`` a location's."""
    ux, uy = along
    if ux < -_SQUARE or (abs(ux) <= _SQUARE and uy < 0):
        ux, uy = -ux, -uy
    if abs(_dot(end, (ux, uy)) - _dot(start, (ux, uy))) < _SQUARE:
        return None
    return Slider(owner, proto, (start, end), (ux, uy), _sides(start, end, (ux, uy), frame),
                  datum)


def _on_circle(proto: Dimension, centre: Point, radius: float,
               spans: list[tuple[float, float]] | None, search: _Search
               ) -> list[tuple[Dimension, float]]:
    """Fig. 4.10 on a circle seen along its axis: a diameter across it or a radius from
    its centre, on each of the angles that meet it where the view draws it (``spans``,
    :meth:`_Frame.spans`), its text on the line inside the circle when it fits there, or
    beyond the arrows outside it; with what each strategy costs. A long radius line
    starts short of its centre."""
    width, is_radius = proto.text_width(), proto.kind is DimensionKind.RADIUS
    name = "radius" if is_radius else "diameter"
    found = []
    for angle in _directions(search.radius_angles if is_radius else search.diameter_angles,
                             spans):
        if not (is_radius or _on_arc(angle + 180.0, spans)):
            continue
        u = _unit(angle)
        inner = max(0.0, radius - _LONGEST_RADIUS_LINE_MM) if is_radius else -radius
        line = (_along(centre, u, inner), _along(centre, u, radius))
        rotation = aligned_text_rotation(*line)
        up = text_up(rotation)
        if width + 2 * ARROW_ROOM_MM <= radius - max(inner, 0.0):
            middle = (inner + radius) / 2
            for at in (middle,) if is_radius else (radius / 2, -radius / 2):
                text = _along(_along(centre, u, at), up, DIMENSION_TEXT_GAP)
                found.append((replace(proto, dimension_line=line, text_rotation_deg=rotation,
                                      text_position=text, strategy=f"{name} inside"), 0.0))
        beyond = radius + OUTSIDE_ARROW_OVERRUN + TEXT_CLEARANCE_MM + width / 2
        text = _along(_along(centre, u, beyond), up, DIMENSION_TEXT_GAP)
        found.append((replace(proto, dimension_line=line, text_rotation_deg=rotation,
                              arrows_outside=True, text_position=text,
                              strategy=f"{name} outside"), _OUTSIDE_TEXT_MM))
    return found


def _exit(point: Point, u, box: Bounds) -> float:
    """How far from ``point`` along ``u`` the ray leaves ``box`` (0 when outside it)."""
    if not (box[0] <= point[0] <= box[2] and box[1] <= point[1] <= box[3]):
        return 0.0
    reach = [((box[2] if c > 0 else box[0]) - point[0]) / c if abs(c) > _SQUARE else math.inf
             for c in (u[0],)]
    reach += [((box[3] if c > 0 else box[1]) - point[1]) / c if abs(c) > _SQUARE else math.inf
              for c in (u[1],)]
    return min(reach)


def _leaders(proto: Dimension, anchor: Point, radius: float, outline: Bounds,
             spans: list[tuple[float, float]] | None, search: _Search
             ) -> list[tuple[Dimension, float]]:
    """A note on a leader: from an arrow on the feature (on a circle, radial to it, where
    the view draws it) at each of the angles, out of the view's outline to one of
    several reaches, then a horizontal shoulder as long as its text, the text on it."""
    width = proto.text_width()
    found = []
    for angle in _directions(search.leader_angles, spans):
        u = _unit(angle)
        tip = _along(anchor, u, radius)
        out = _exit(tip, u, outline)
        side = 1.0 if u[0] > 0 else -1.0
        lengths = [out + FIRST_LINE_MM / 2 + LINE_SPACING_MM * k
                   for k in range(search.leader_reaches)]
        lengths += [FIRST_LINE_MM / 2 + LINE_SPACING_MM * k
                    for k in range(search.inner_reaches) if LINE_SPACING_MM * k < out]
        for length in lengths:
            knee = _along(tip, u, length)
            shoulder = (knee[0] + side * (width + 2 * TEXT_CLEARANCE_MM), knee[1])
            text = (knee[0] + side * (TEXT_CLEARANCE_MM + width / 2), knee[1] + DIMENSION_TEXT_GAP)
            found.append((replace(proto, dimension_line=(tip, knee),
                                  leader=(tip, knee, shoulder), text_position=text,
                                  text_rotation_deg=0.0, strategy="leader"), 0.0))
    return found


def _angles(proto: Dimension, measure: AngleMeasure, frame: _Frame, search: _Search
            ) -> list[tuple[Dimension, float]]:
    """An arc about the lines' intersection between the rays making the angle: between
    the lines themselves when they are long enough (no projection lines, Fig. 4.4), or
    10 mm beyond the farther segment's end and further, on projection lines along the
    rays; or the same about the vertically opposite angle; none for parallel lines."""
    segments = [tuple(np.asarray(frame.sheet(x)) for x in line) for line in measure.lines]
    (p, q), (r, s) = segments
    d1, d2 = q - p, s - r
    cross = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(cross) < _SQUARE * np.linalg.norm(d1) * np.linalg.norm(d2):
        return []
    vertex = p + d1 * ((r - p)[0] * d2[1] - (r - p)[1] * d2[0]) / cross
    far = [max(segment, key=lambda end: float(np.linalg.norm(end - vertex)))
           for segment in segments]
    if min(float(np.linalg.norm(end - vertex)) for end in far) > _FAR_VERTEX_MM:
        return _from_a_parallel(proto, vertex, far, search)
    rays, reaches = _rays(vertex, segments, measure.value)
    opposite = [-ray for ray in rays]
    return _angle_arcs(proto, vertex, rays, reaches, search, 0.0) + _angle_arcs(
        proto, vertex, opposite,
        [max(float((end - vertex) @ ray) for end in segment)
         for ray, segment in zip(opposite, segments)], search, _OPPOSITE_ANGLE_MM)


def _from_a_parallel(proto: Dimension, vertex: np.ndarray, far: list, search: _Search
                     ) -> list[tuple[Dimension, float]]:
    """A small angle between lines meeting far off the view (a draft, a taper): its arc
    about the end of one line (``far``: each line's end away from their intersection),
    between that line, or its carrying on, and a projection line from there parallel
    to the other, which makes the same angle."""
    units = [(end - vertex) / np.linalg.norm(end - vertex) for end in far]
    found = []
    for one in (0, 1):
        for sign in (1.0, -1.0):
            reaches = [0.0, 0.0]
            if sign < 0:  # back along the line itself, to the intersection
                reaches[one] = float(np.linalg.norm(far[one] - vertex))
            found += [(replace(d, strategy="arc from a parallel"), cost)
                      for d, cost in _angle_arcs(proto, far[one], [sign * u for u in units],
                                                 reaches, search, _OPPOSITE_ANGLE_MM,
                                                 on_its_line=True)]
    return found


def _angle_arcs(proto: Dimension, vertex: np.ndarray, rays: list, reaches: list[float],
                search: _Search, penalty: float, on_its_line: bool = False
                ) -> list[tuple[Dimension, float]]:
    """The arcs about ``vertex`` between ``rays`` (each line's segment reaching so far
    along its ray), their texts on the bisector, staggered along the arc or beyond its
    ends, each with what it costs over ``penalty``; ``on_its_line``, the arcs end on
    the segments themselves, from the first line's spacing out."""
    rays, reaches = list(rays), list(reaches)
    angles = [math.degrees(math.atan2(ray[1], ray[0])) for ray in rays]
    if (angles[1] - angles[0]) % 360.0 > 180.0:
        rays.reverse()
        reaches.reverse()
        angles.reverse()
    middle = math.radians(angles[0] + (angles[1] - angles[0]) % 360.0 / 2)
    rotation = aligned_text_rotation((0.0, 0.0), (-math.sin(middle), math.cos(middle)))
    near = min(reaches) * 0.7
    radii = [(near, "arc inside")] if near > 2 * proto.text_width() and not on_its_line else []
    start = 0.0 if on_its_line else max(max(reaches), 0.0)
    radii += [(start + FIRST_LINE_MM + LINE_SPACING_MM * k, "arc")
              for k in range(search.angle_radii)]
    sweep = (angles[1] - angles[0]) % 360.0
    found = []
    for radius, strategy in radii:
        extension = tuple((tuple(vertex + (max(reach, 0.0) + EXTENSION_GAP_MM) * ray),
                           tuple(vertex + (radius + EXTENSION_OVERRUN_MM) * ray))
                          for ray, reach in zip(rays, reaches) if radius > reach)
        arc = Dimension(proto.kind, proto.value, proto.text, proto.view,
                        tuple(tuple(vertex + radius * ray) for ray in rays), extension,
                        text_rotation_deg=rotation, references=proto.references,
                        tolerance=proto.tolerance, arc_centre=tuple(vertex), name=proto.name,
                        strategy=strategy)
        found.append((arc, penalty))
        beyond = math.degrees((proto.text_width() / 2 + OUTSIDE_ARROW_OVERRUN) / radius)
        found += [(replace(arc, text_position=arc.text_beside_arc(angles[0] + sweep * at)),
                   penalty + STAGGER_MM) for at in search.arc_text_at]
        found += [(replace(arc, text_position=arc.text_beside_arc(at)), penalty + TEXT_BEYOND_MM)
                  for at in (angles[0] - beyond, angles[0] + sweep + beyond)]
    return found


def _note_anchor(item: DimensionItem, frame: _Frame) -> tuple[Point, float]:
    """The feature a leader points at: a circle seen along its axis by its centre and
    sheet radius; a circle seen side-on by its silhouette's upper side; an edge or a
    distance by the middle of its first two points (radius 0)."""
    measure = item.measure
    if isinstance(measure, CircleMeasure):
        if abs(float(np.dot(measure.axis, frame.spec.direction))) > 1 - _SQUARE:
            return frame.sheet(measure.centre), measure.radius * frame.scale
        return max(_silhouette(measure, frame)[:2], key=lambda p: p[1]), 0.0
    a, b = measure.points if isinstance(measure, LinearMeasure) else measure.lines[0]
    a, b = frame.sheet(a), frame.sheet(b)
    return ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2), 0.0


Candidates = Callable[[_Search], list[tuple[Dimension, float]]]


def _classified(items: Sequence[DimensionItem], frame: _Frame, first_owner: int
                ) -> tuple[list[Slider], list[tuple[int, Candidates]], list[tuple[int, Candidates]]]:
    """The items as sliders, as dimensions placed by their candidates (on circles,
    angles) and as notes on leaders, each with its owner number; the items the view
    cannot show left out."""
    sliders: list[Slider] = []
    fixed: list[tuple[int, Candidates]] = []
    notes: list[tuple[int, Candidates]] = []
    outline = frame.outline
    for owner, item in enumerate(items, first_owner):
        measure = item.measure
        proto = _prototype(item, DimensionKind(item.kind), frame.spec.name)
        if item.leader:
            anchor, radius = _note_anchor(item, frame)
            spans = frame.spans(anchor, radius) if radius else None
            notes.append((owner, lambda search, p=proto, a=anchor, r=radius, w=spans:
                          _leaders(p, a, r, outline, w, search)))
        elif isinstance(measure, LinearMeasure):
            along = frame.in_view(measure.axis)
            if np.linalg.norm(along) > 1 - _SQUARE:
                slider = _slider(owner, proto, *(frame.sheet(p) for p in measure.points),
                                 along, frame, item.datum or "")
                sliders += [slider] if slider else []
        elif isinstance(measure, CircleMeasure):
            seen_along = abs(float(np.dot(measure.axis, frame.spec.direction)))
            if seen_along > 1 - _SQUARE:
                centre, radius = frame.sheet(measure.centre), measure.radius * frame.scale
                spans = frame.spans(centre, radius)
                fixed.append((owner, lambda search, p=proto, c=centre, r=radius, w=spans:
                              _on_circle(p, c, r, w, search) + [
                                  (d, cost + _LEADER_MM)
                                  for d, cost in _leaders(p, c, r, outline, w, search)]))
            elif seen_along < _SQUARE:
                start, end, _ = _silhouette(measure, frame)
                slider = _slider(owner, proto, start, end, _silhouette(measure, frame)[2], frame)
                sliders += [slider] if slider else []
        elif isinstance(measure, AngleMeasure):
            fixed.append((owner, lambda search, p=proto, m=measure: _angles(p, m, frame,
                                                                            search)))
    return sliders, fixed, notes


def _chosen(candidates: Candidates, field: Field, thorough: bool
            ) -> tuple[Dimension, Assessment] | None:
    """The clearest of the usual candidates or, when none of those is clear and the
    search is ``thorough``, of the wide search's too."""
    def judged(search: _Search):
        return clearest([(strokes_of(d), penalty, d) for d, penalty in candidates(search)],
                        field)
    chosen = judged(_USUAL)
    if chosen is None or not chosen[1].faults or not thorough:
        return chosen
    wide = judged(_WIDE)
    return wide if wide is not None and wide[1].key() < chosen[1].key() else chosen


def _place_view(items: Sequence[DimensionItem], frame: _Frame, field: Field, edges: np.ndarray,
                first_owner: int, thorough: bool = True) -> tuple[Dimension, ...]:
    """One view's dimensions, in the items' order: its sliders settled first, then the
    dimensions on circles and the angles, then the notes on leaders, each against all
    placed before it. A note the view's sliders leave no clear way out (they fence the
    view on every side) then changes turns with them: it is placed before the sliders,
    which settle round it, and the view is kept so when it has fewer faults. Not
    ``thorough`` (planning the room), no wide search and no second turn."""
    sliders, fixed, notes = _classified(items, frame, first_owner)
    chosen_by = dict(fixed + notes)
    placed = _placed_in_turn(sliders, fixed + notes, [], edges, field, chosen_by, thorough)
    faulted = [(owner, candidates) for owner, candidates in notes
               if owner in placed and _faults(owner, placed[owner], field)] if thorough else []
    if faulted:
        before = dict(placed)
        count = sum(_faults(owner, dim, field) for owner, dim in before.items())
        for owner in before:
            field.remove(owner)
        rest = [entry for entry in fixed + notes if entry not in faulted]
        placed = _placed_in_turn(sliders, rest, faulted, edges, field, chosen_by, thorough)
        if sum(_faults(owner, dim, field) for owner, dim in placed.items()) >= count:
            for owner in placed:
                field.remove(owner)
            for owner, dim in before.items():
                field.add(strokes_of(dim), owner)
            placed = before
    return tuple(placed[owner] for owner in sorted(placed))


def _placed_in_turn(sliders: Sequence[Slider], after: Sequence[tuple[int, Candidates]],
                    before: Sequence[tuple[int, Candidates]], edges: np.ndarray, field: Field,
                    chosen_by: dict[int, Candidates], thorough: bool) -> dict[int, Dimension]:
    """The dimensions chosen ``before`` the sliders settle, the sliders, the dimensions
    chosen ``after`` them, then (``thorough``) the faulted ones' interchange; each added
    to ``field`` as it is placed."""
    placed: dict[int, Dimension] = {}

    def choose(entries: Sequence[tuple[int, Candidates]]) -> None:
        for owner, candidates in entries:
            chosen = _chosen(candidates, field, thorough)
            if chosen is not None:
                placed[owner] = chosen[0]
                field.add(strokes_of(chosen[0]), owner)

    choose(before)
    placed.update({owner: replace(dim, strategy=strategy)
                   for owner, (dim, strategy) in settle_sliders(sliders, edges, field,
                                                                thorough).items()})
    choose(after)
    if thorough:
        _interchange_faulted(placed, chosen_by, field)
    return placed


def _faults(owner: int, dim: Dimension, field: Field) -> int:
    """How many faults ``dim`` (in ``field`` as ``owner``) has against all the rest."""
    field.remove(owner)
    found = len(assess(strokes_of(dim), field).faults)
    field.add(strokes_of(dim), owner)
    return found


def _in_conflict(dim: Dimension, other: Dimension) -> bool:
    alone = Field()
    alone.add(strokes_of(other), 0)
    return bool(assess(strokes_of(dim), alone).faults)


def _interchange_faulted(placed: dict[int, Dimension], chosen_by: dict[int, Candidates],
                         field: Field) -> None:
    """10.3.5 for what is not a slider: a dimension left at fault by one placed before it
    changes turns with it (it is placed first, the other after, each the clearest it can
    then be), kept when the two have fewer faults so."""
    for owner in sorted(chosen_by):
        if owner not in placed or not _faults(owner, placed[owner], field):
            continue
        for other in sorted(o for o in chosen_by if o != owner and o in placed):
            if not _in_conflict(placed[owner], placed[other]):
                continue
            before = {o: placed[o] for o in (owner, other)}
            count = _faults(owner, before[owner], field) + _faults(other, before[other], field)
            for o in before:
                field.remove(o)
            for o in (owner, other):
                chosen = _chosen(chosen_by[o], field, True)
                placed[o] = chosen[0] if chosen else before[o]
                field.add(strokes_of(placed[o]), o)
            if _faults(owner, placed[owner], field) + _faults(other, placed[other], field) \
                    < count:
                break
            for o in before:
                field.remove(o)
                placed[o] = before[o]
                field.add(strokes_of(before[o]), o)


def place_dimensions(scheme_items: Sequence[DimensionItem], views: Sequence[tuple[View, ViewSpec]],
                     texts: Sequence[Bounds] = (), area: Bounds | None = None,
                     keep_out: Sequence[Bounds] = (), progress: Progress = NO_PROGRESS
                     ) -> tuple[Dimension, ...]:
    """Every view's dimensions (the items whose ``view`` is its name) in sheet mm, by the
    rules above, against all the views' lines, the boxes of ``texts`` and of
    ``keep_out`` (the title block) and, given, inside ``area`` (the frame); ``progress``
    hears of each view placed ("placement")."""
    field = Field(area)
    edges = {view.name: field.add_curves(view.curves, view.to_sheet) for view, _ in views}
    for box in list(texts) + list(keep_out):
        field.add_text(box)
    placed: list[Dimension] = []
    for number, (view, spec) in counted(progress, "placement", list(enumerate(views))):
        frame = _Frame(spec, view.position, view.scale, view.sheet_bounds(),
                       view.label is not None, _arcs(view.curves))
        items = [i for i in scheme_items if i.view == view.name]
        placed += _place_view(items, frame, field, edges[view.name], number * len(scheme_items))
    return tuple(placed)


#: How far a letter may move to clear a dimension's line (sheet mm), tried nearest first.
_LETTER_SHIFTS_MM = (2.5, 4.0, 6.0, 9.0, 12.0)


def clear_letters(texts: Sequence[Text], dimensions: Sequence[Dimension],
                  views: Sequence[View]) -> tuple[Text, ...]:
    """The sheet's letters (a cutting plane's, a viewing arrow's), each where it was or,
    when a dimension's line or text is on it, at the nearest clear place about it: a
    letter may move a few mm by its arrow, a dimension's projection line may not."""
    field = Field()
    for view in views:
        field.add_curves(view.curves, view.to_sheet)
    for owner, dim in enumerate(dimensions):
        field.add(strokes_of(dim), owner)
    first = len(dimensions)
    for owner, text in enumerate(texts, first):
        field.add_text(text.text_box(), owner)
    cleared = []
    for owner, text in enumerate(texts, first):
        field.remove(owner)
        moved = next((m for m in _shifted(text) if _clear(m.text_box(), field)), text)
        field.add_text(moved.text_box(), owner)
        cleared.append(moved)
    return tuple(cleared)


def _shifted(text: Text) -> list[Text]:
    """The text where it is, then moved by each shift in eight directions."""
    x, y = text.position
    return [text] + [replace(text, position=_along((x, y), _unit(angle), shift))
                     for shift in _LETTER_SHIFTS_MM for angle in range(0, 360, 45)]


def _clear(box: Bounds, field: Field) -> bool:
    return not len(field.lines_through(box)) and not field.texts_meeting(box)


def dimension_room(items: Sequence[DimensionItem], spec: ViewSpec, curves, bounds_1to1: Bounds,
                   scale: float, titled: bool = False, texts: Sequence[Bounds] = ()) -> Bounds:
    """The view's box (view coordinates, 1:1) widened by what its dimensions cover at
    ``scale``: the same placement as :func:`place_dimensions` on the view alone (its
    ``curves``, view coordinates, and the boxes of the ``texts`` about it, sheet mm from
    its origin), its sheet mm divided by the scale. ``titled`` for a view with a title
    under it. It searches the usual candidates only: a room, not the final sheet."""
    x0, y0, x1, y1 = bounds_1to1
    outline = (x0 * scale, y0 * scale, x1 * scale, y1 * scale)
    frame = _Frame(spec, (0.0, 0.0), scale, outline, titled, _arcs(curves))
    field = Field()
    edges = field.add_curves(curves, lambda p: (scale * p[0], scale * p[1]))
    for box in texts:
        field.add_text(box)
    dims = _place_view([i for i in items if i.view == spec.name], frame, field, edges, 0,
                       thorough=False)
    covered = union_bounds([outline] + [dimension_bounds(d) for d in dims])
    grown = tuple(c + sign * ROOM_MARGIN_MM * (c != o)
                  for c, o, sign in zip(covered, outline, (-1, -1, 1, 1)))
    return tuple(c / scale for c in grown)  # type: ignore[return-value]
