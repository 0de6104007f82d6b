"""report.json's legibility recomputed from the report alone (issue 14: the counts must come
"from report.json's geometry, which a test recomputes independently of the placer").

Nothing here imports the product's measure (:mod:`algorithms.output.legibility`) or the
placement: the geometry is the report's (each dimension's ``text_box``, ``drawn_lines``,
``dimension_arc``, a running dimension's origin circle; the sheet's ``frame`` and ``title_block``) and the tests are written
afresh, by another method: a line or arc is split where it meets a box's sides and each
piece tested by its middle; an arc is an exact circle, never a polyline. What it finds:

- ``text_overlaps``: two dimensions' texts whose boxes, each shrunk by :data:`CLEARANCE_MM`,
  overlap;
- ``text_struck``: a dimension's text (shrunk box) crossed by another dimension's line,
  extension line, leader or arc (the report does not give the views' lines, so a strike
  by a view's line is not seen here);
- ``line_crossings``: two dimensions' dimension lines, arcs or leaders crossing each other
  at least :data:`CLEARANCE_MM` from the ends of both;
- ``off_frame``: a text not inside the frame, or whose shrunk box meets the title block.

:func:`reported_findings` gives the same categories from the report's own ``legibility``
details (limited to what this recheck can see), so a test compares the two;
:func:`assert_clear` and :func:`assert_legible` say a drawing is as it should be.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

__all__ = [
    "CLEARANCE_MM",
    "Findings",
    "assert_agrees",
    "assert_clear",
    "assert_legible",
    "recheck",
    "reported_findings",
]

#: Touching is not crossing: boxes are shrunk by this, and lines' ends are given it.
CLEARANCE_MM = 0.2
_EPS = 1e-9
#: Lines this close to parallel (the sine of their angle) do not cross: the report's
#: coordinates, rounded to 0.001 mm, tilt two collinear leaders 45 mm long by up to 4e-5.
_PARALLEL_SINE = 1e-3

Point = tuple[float, float]
Box = tuple[float, float, float, float]


@dataclass(frozen=True)
class Findings:
    """What is at fault, by the dimensions' names: pairs sorted by name, except that a
    struck text is (the text's dimension, the dimension whose line strikes it)."""

    text_overlaps: frozenset = field(default_factory=frozenset)
    text_struck: frozenset = field(default_factory=frozenset)
    line_crossings: frozenset = field(default_factory=frozenset)
    off_frame: frozenset = field(default_factory=frozenset)

    def counts(self) -> dict[str, int]:
        return {"text_overlaps": len(self.text_overlaps), "text_struck": len(self.text_struck),
                "line_crossings": len(self.line_crossings), "off_frame": len(self.off_frame)}


@dataclass(frozen=True)
class _Circle:
    """An arc: counter-clockwise from ``start`` (radians) through ``sweep``."""

    centre: Point
    radius: float
    start: float
    sweep: float

    def at(self, angle: float) -> Point:
        return (self.centre[0] + self.radius * math.cos(angle),
                self.centre[1] + self.radius * math.sin(angle))

    def along(self, point: Point) -> float | None:
        """How far along the arc ``point`` (on its circle) lies, radians, or None if off it."""
        angle = math.atan2(point[1] - self.centre[1], point[0] - self.centre[0])
        offset = (angle - self.start) % (2 * math.pi)
        return offset if offset <= self.sweep + _EPS else None


def _pair(a: str, b: str) -> tuple[str, str]:
    return (a, b) if a <= b else (b, a)


def _shrunk(box: Box) -> Box:
    return (box[0] + CLEARANCE_MM, box[1] + CLEARANCE_MM,
            box[2] - CLEARANCE_MM, box[3] - CLEARANCE_MM)


def _strictly_inside(p: Point, box: Box) -> bool:
    return box[0] < p[0] < box[2] and box[1] < p[1] < box[3]


def _interiors_meet(a: Box, b: Box) -> bool:
    return max(a[0], b[0]) < min(a[2], b[2]) and max(a[1], b[1]) < min(a[3], b[3])


def _segment_enters(p: Point, q: Point, box: Box) -> bool:
    """Whether segment p-q has a point strictly inside ``box``: split where it meets the
    lines of the box's sides, then test the middle of each piece."""
    cuts = [0.0, 1.0]
    for axis, bounds in ((0, (box[0], box[2])), (1, (box[1], box[3]))):
        run = q[axis] - p[axis]
        if abs(run) > _EPS:
            cuts += [t for t in ((b - p[axis]) / run for b in bounds) if 0.0 < t < 1.0]
    cuts.sort()
    return any(_strictly_inside((p[0] + (q[0] - p[0]) * (s + t) / 2,
                                 p[1] + (q[1] - p[1]) * (s + t) / 2), box)
               for s, t in zip(cuts, cuts[1:]) if t - s > _EPS)


def _arc_enters(arc: _Circle, box: Box) -> bool:
    """Whether ``arc`` has a point strictly inside ``box``: split where its circle meets the
    lines of the box's sides, then test the middle of each piece."""
    cuts = [0.0, arc.sweep]
    for axis, bounds in ((0, (box[0], box[2])), (1, (box[1], box[3]))):
        for b in bounds:
            reach = (b - arc.centre[axis]) / arc.radius
            if abs(reach) >= 1.0:
                continue
            base = math.acos(reach) if axis == 0 else math.asin(reach)
            angles = (base, -base) if axis == 0 else (base, math.pi - base)
            cuts += [(a - arc.start) % (2 * math.pi) for a in angles]
    cuts = sorted(c for c in cuts if c <= arc.sweep)
    return any(_strictly_inside(arc.at(arc.start + (s + t) / 2), box)
               for s, t in zip(cuts, cuts[1:]) if t - s > _EPS)


def _line_meets_line(p: Point, q: Point, r: Point, s: Point) -> bool:
    """Whether segments p-q and r-s cross at least the clearance from all four ends."""
    d1, d2 = (q[0] - p[0], q[1] - p[1]), (s[0] - r[0], s[1] - r[1])
    det = d2[0] * d1[1] - d1[0] * d2[1]
    if abs(det) < _PARALLEL_SINE * math.hypot(*d1) * math.hypot(*d2):
        return False        # parallel: lines on top of each other are not a crossing
    t = (d2[0] * (r[1] - p[1]) - d2[1] * (r[0] - p[0])) / det
    u = (d1[0] * (r[1] - p[1]) - d1[1] * (r[0] - p[0])) / det
    return _clear_of_ends(t, math.hypot(*d1)) and _clear_of_ends(u, math.hypot(*d2))


def _clear_of_ends(fraction: float, length: float) -> bool:
    return CLEARANCE_MM < fraction * length < length - CLEARANCE_MM


def _on_arc_clear_of_ends(arc: _Circle, point: Point) -> bool:
    along = arc.along(point)
    return along is not None and _clear_of_ends(along / arc.sweep, arc.sweep * arc.radius)


def _line_meets_arc(p: Point, q: Point, arc: _Circle) -> bool:
    """Whether segment p-q crosses ``arc`` at least the clearance from all their ends."""
    d = (q[0] - p[0], q[1] - p[1])
    f = (p[0] - arc.centre[0], p[1] - arc.centre[1])
    a, b = d[0] ** 2 + d[1] ** 2, 2 * (f[0] * d[0] + f[1] * d[1])
    disc = b * b - 4 * a * (f[0] ** 2 + f[1] ** 2 - arc.radius ** 2)
    if disc <= 0.0:
        return False        # missing or only touching the circle
    roots = ((-b - math.sqrt(disc)) / (2 * a), (-b + math.sqrt(disc)) / (2 * a))
    return any(_clear_of_ends(t, math.sqrt(a))
               and _on_arc_clear_of_ends(arc, (p[0] + t * d[0], p[1] + t * d[1]))
               for t in roots)


def _arc_meets_arc(one: _Circle, other: _Circle) -> bool:
    """Whether two arcs cross at least the clearance from all their ends."""
    dx, dy = other.centre[0] - one.centre[0], other.centre[1] - one.centre[1]
    distance = math.hypot(dx, dy)
    if distance < _EPS or not abs(one.radius - other.radius) < distance < \
            one.radius + other.radius:
        return False
    along = (one.radius ** 2 - other.radius ** 2 + distance ** 2) / (2 * distance)
    half = math.sqrt(max(one.radius ** 2 - along ** 2, 0.0))
    foot = (one.centre[0] + along * dx / distance, one.centre[1] + along * dy / distance)
    points = ((foot[0] - half * dy / distance, foot[1] + half * dx / distance),
              (foot[0] + half * dy / distance, foot[1] - half * dx / distance))
    return any(_on_arc_clear_of_ends(one, x) and _on_arc_clear_of_ends(other, x)
               for x in points)


@dataclass(frozen=True)
class _Drawn:
    """One dimension as the report gives it: its text's box, its straight strokes as
    (role, start, end), its arcs (an angle's, a running dimension's origin circle)."""

    name: str
    text_box: Box
    segments: tuple[tuple[str, Point, Point], ...]
    arcs: tuple[_Circle, ...]

    def strikes(self, box: Box) -> bool:
        return any(_segment_enters(p, q, box) for _, p, q in self.segments) or \
            any(_arc_enters(arc, box) for arc in self.arcs)

    def crosses(self, other: _Drawn) -> bool:
        mine, theirs = self.dimension_lines(), other.dimension_lines()
        if any(_line_meets_line(p, q, r, s) for p, q in mine for r, s in theirs):
            return True
        if any(_line_meets_arc(r, s, arc) for arc in self.arcs for r, s in theirs) or \
                any(_arc_meets_arc(one, two) for one in self.arcs for two in other.arcs):
            return True
        return any(_line_meets_arc(p, q, arc) for arc in other.arcs for p, q in mine)

    def dimension_lines(self) -> list[tuple[Point, Point]]:
        return [(p, q) for role, p, q in self.segments if role in ("dimension-line", "leader")]


def _drawn(entry: dict) -> _Drawn:
    segments = tuple((line["role"], tuple(p), tuple(q)) for line in entry["drawn_lines"]
                     for p, q in zip(line["points"], line["points"][1:])
                     if math.dist(p, q) > _EPS)
    arcs = []
    arc = entry.get("dimension_arc")
    if arc is not None:
        arcs.append(_Circle(tuple(arc["centre"]), arc["radius"],
                            math.radians(arc["start_deg"]), math.radians(arc["sweep_deg"])))
    origin = (entry.get("run") or {}).get("origin_circle")
    if origin is not None:
        arcs.append(_Circle(tuple(origin["centre"]), origin["radius"], 0.0, 2 * math.pi))
    return _Drawn(entry["name"], tuple(entry["text_box"]), segments, tuple(arcs))


def _off_frame(box: Box, frame: Box, title_block: Box) -> bool:
    inside = frame[0] <= box[0] and frame[1] <= box[1] and box[2] <= frame[2] and \
        box[3] <= frame[3]
    return not inside or _interiors_meet(_shrunk(box), title_block)


def recheck(report: dict) -> Findings:
    """Legibility of the drawn dimensions of ``report`` (a report.json dict), from the
    report's geometry alone (module docstring)."""
    drawn = [_drawn(e) for e in report["dimensions"] if e["text_box"] is not None]
    frame, title_block = report["sheet"]["frame"], report["sheet"]["title_block"]
    overlaps, struck, crossings = set(), set(), set()
    for i, one in enumerate(drawn):
        inside = _shrunk(one.text_box)
        struck |= {(one.name, other.name) for other in drawn
                   if other.name != one.name and other.strikes(inside)}
        for other in drawn[i + 1:]:
            if _interiors_meet(inside, _shrunk(other.text_box)):
                overlaps.add(_pair(one.name, other.name))
            if one.crosses(other):
                crossings.add(_pair(one.name, other.name))
    off = {d.name for d in drawn if _off_frame(d.text_box, frame, title_block)}
    return Findings(frozenset(overlaps), frozenset(struck), frozenset(crossings),
                    frozenset(off))


def reported_findings(report: dict) -> Findings:
    """The report's own ``legibility.details``, of the categories :func:`recheck` covers and
    between dimensions only (a view's line striking a text, or the views' letters, are
    not in the report's geometry)."""
    names = {e["name"] for e in report["dimensions"] if e["text_box"] is not None}
    details = report["legibility"]["details"]
    return Findings(
        frozenset(_pair(a, b) for a, b in details["text_overlaps"] if {a, b} <= names),
        frozenset((text, by) for text, by, _ in details["text_struck"] if {text, by} <= names),
        frozenset(_pair(a, b) for a, b in details["line_crossings"]),
        frozenset(n for n in details["off_frame"] if n in names))


def assert_agrees(report: dict) -> None:
    """The recheck finds what the report says, category by category."""
    found, reported = recheck(report), reported_findings(report)
    for category in found.counts():
        mine, theirs = getattr(found, category), getattr(reported, category)
        assert mine == theirs, (f"{report['input']}: {category}: only the recheck finds "
                                f"{sorted(mine - theirs)}, only the report {sorted(theirs - mine)}")


def assert_clear(report: dict) -> None:
    """No text on a text, no text struck, no crossing dimension lines, no text off the
    frame: the recheck finds none and the report counts none (a dimension line may still
    cross an outline)."""
    found = recheck(report).counts()
    assert all(n == 0 for n in found.values()), f"{report['input']}: {found}"
    counted = {k: report["legibility"][k] for k in found}
    assert all(n == 0 for n in counted.values()), f"{report['input']}: {counted}"


def assert_legible(report: dict) -> None:
    """The drawing is legible: clear, and the report says legible (no dimension line
    through an outline either)."""
    assert_clear(report)
    assert report["legibility"]["legible"], f"{report['input']}: {report['legibility']}"
