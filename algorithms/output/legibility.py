"""Legibility measured on the finished sheet (issue 14 item 6; REPORT-SCHEMA ``legibility``).

A drawing a reader cannot read at once is no drawing: texts on texts, a line through a
number, dimension lines crossing each other or the part's outline. This is measured on
the sheet's geometry alone (the views' curves and the dimensions' strokes and texts, sheet
mm), independently of how the dimensions were placed, so the placement can be judged by it:

- ``text_overlaps``: two texts whose boxes overlap;
- ``text_struck``: a text crossed by a line it does not belong to (a view's line, a centre
  or hatch line, another dimension's line, extension line or leader);
- ``line_crossings``: two dimensions' dimension lines or leaders crossing;
- ``crossing_outlines``: a dimension line crossing a visible outline between its
  terminators;
- ``off_frame``: a text outside the frame or in the title block;
- ``min_gap_mm``: the smallest distance between two parallel dimension lines side by side.

Touching is not crossing: a box is shrunk by :data:`CLEARANCE_MM` and a line's ends are
given the same slack, so a dimension line ending on an outline, or an extension line
starting at its feature, is not counted; nor is a line along a shrunk box's side, nor two
lines on top of each other. A curve is measured by its chords, whose joints are no ends.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..drawing.dimension_strokes import dimension_strokes
from ..drawing.primitives import Drawing, LineKind, curve_points

__all__ = ["CLEARANCE_MM", "Legibility", "measure_legibility"]

CLEARANCE_MM = 0.2
#: Lines closer to parallel than this (the sine of their angle, 0.06 degrees) lie on top
#: of each other and do not cross: two radii's leaders from one centre, collinear but for
#: rounding, would otherwise "cross" at a point their rounding alone decides.
_PARALLEL_SINE = 1e-3


@dataclass(frozen=True)
class Legibility:
    """What :func:`measure_legibility` found, each by the names of what is at fault (a
    struck text also by the role of the line that crosses it)."""

    text_overlaps: tuple[tuple[str, str], ...] = ()
    text_struck: tuple[tuple[str, str, str], ...] = ()
    line_crossings: tuple[tuple[str, str], ...] = ()
    crossing_outlines: tuple[str, ...] = ()
    off_frame: tuple[str, ...] = ()
    min_gap_mm: float | None = None

    @property
    def legible(self) -> bool:
        return not (self.text_overlaps or self.text_struck or self.line_crossings
                    or self.crossing_outlines or self.off_frame)

    def as_report(self) -> dict:
        """REPORT-SCHEMA's ``legibility``: each count, and what it counts."""
        return {"text_overlaps": len(self.text_overlaps),
                "text_struck": len(self.text_struck),
                "line_crossings": len(self.line_crossings),
                "crossing_outlines": len(self.crossing_outlines),
                "off_frame": len(self.off_frame),
                "min_gap_mm": None if self.min_gap_mm is None else round(self.min_gap_mm, 3),
                "legible": self.legible,
                "details": {"text_overlaps": [list(p) for p in self.text_overlaps],
                            "text_struck": [list(p) for p in self.text_struck],
                            "line_crossings": [list(p) for p in self.line_crossings],
                            "crossing_outlines": list(self.crossing_outlines),
                            "off_frame": list(self.off_frame)}}


@dataclass(frozen=True)
class _Stroke:
    """One straight piece of a drawn line; ``line_starts`` and ``line_ends`` say whether
    its start and end are ends of a line, where touching is allowed: a leader's knee is,
    a joint of the chords that stand for a curve is not."""

    owner: str
    role: str
    start: tuple[float, float]
    end: tuple[float, float]
    line_starts: bool = True
    line_ends: bool = True


def _pieces(owner: str, role: str, points, curve: bool) -> list[_Stroke]:
    """The pieces of the polyline through ``points`` (repeated points dropped); ``curve``:
    the points stand for a curve, so the joints between pieces are no ends."""
    kept = [p for i, p in enumerate(points) if i == 0 or math.dist(points[i - 1], p) > 1e-9]
    last = len(kept) - 2
    return [_Stroke(owner, role, a, b, not curve or i == 0, not curve or i == last)
            for i, (a, b) in enumerate(zip(kept, kept[1:]))]


def _view_strokes(drawing: Drawing) -> list[_Stroke]:
    strokes = []
    for view in drawing.views:
        for curve in view.curves:
            kind = getattr(curve, "kind", None)
            role = kind.value if isinstance(kind, LineKind) else "line"
            points = [view.to_sheet(p) for p in curve_points(curve)]
            strokes += _pieces(f"view {view.name}", role, points, curve=True)
    return strokes


def _dimension_strokes(drawing: Drawing) -> list[_Stroke]:
    strokes = []
    for dim in drawing.dimensions:
        drawn = dimension_strokes(dim)
        strokes += [_Stroke(dim.name, role, a, b) for role, a, b in drawn.lines]
        strokes += _pieces(dim.name, "leader", list(drawn.leader), curve=False)
        for arc in drawn.arcs:
            strokes += _pieces(dim.name, "dimension-line", curve_points(arc), curve=True)
    return strokes


def _texts(drawing: Drawing) -> list[tuple[str, tuple[float, float, float, float]]]:
    texts = [(d.name, d.text_box()) for d in drawing.dimensions]
    texts += [(f"text {t.text}", t.text_box()) for t in drawing.texts]
    return texts


def _shrunk(box):
    x0, y0, x1, y1 = box
    return (x0 + CLEARANCE_MM, y0 + CLEARANCE_MM, x1 - CLEARANCE_MM, y1 - CLEARANCE_MM)


def _boxes_overlap(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _segment_hits_box(a, b, box) -> bool:
    """Liang-Barsky: whether the segment a-b passes through the inside of ``box`` (a
    segment along its side, or touching a corner, does not)."""
    x0, y0, x1, y1 = box
    dx, dy = b[0] - a[0], b[1] - a[1]
    low, high = 0.0, 1.0
    for p, q in ((-dx, a[0] - x0), (dx, x1 - a[0]), (-dy, a[1] - y0), (dy, y1 - a[1])):
        if p == 0.0:
            if q <= 0.0:
                return False
            continue
        t = q / p
        if p < 0.0:
            low = max(low, t)
        else:
            high = min(high, t)
    return low < high


def _between_ends(fraction: float, length: float, stroke: _Stroke) -> bool:
    """Whether ``fraction`` of ``stroke`` lies on it, the clearance away from its line's
    ends (a joint with the next piece is no end)."""
    slack = CLEARANCE_MM / length
    return (fraction > slack if stroke.line_starts else fraction >= 0.0) and \
        (fraction < 1 - slack if stroke.line_ends else fraction <= 1.0)


def _cross(one: _Stroke, other: _Stroke) -> bool:
    """Whether two strokes cross away from their lines' ends (by the clearance)."""
    a, b, c, d = one.start, one.end, other.start, other.end
    r = (b[0] - a[0], b[1] - a[1])
    s = (d[0] - c[0], d[1] - c[1])
    denominator = r[0] * s[1] - r[1] * s[0]
    if abs(denominator) < _PARALLEL_SINE * math.hypot(*r) * math.hypot(*s):
        return False
    t = ((c[0] - a[0]) * s[1] - (c[1] - a[1]) * s[0]) / denominator
    u = ((c[0] - a[0]) * r[1] - (c[1] - a[1]) * r[0]) / denominator
    return _between_ends(t, math.hypot(*r), one) and _between_ends(u, math.hypot(*s), other)


def _candidates(strokes: list[_Stroke], box) -> list[_Stroke]:
    """The strokes whose own box meets ``box`` (a cheap filter before the exact test)."""
    if not strokes:
        return []
    ends = np.array([[s.start[0], s.start[1], s.end[0], s.end[1]] for s in strokes])
    low = np.minimum(ends[:, :2], ends[:, 2:])
    high = np.maximum(ends[:, :2], ends[:, 2:])
    meets = (low[:, 0] <= box[2]) & (high[:, 0] >= box[0]) & (low[:, 1] <= box[3]) & \
        (high[:, 1] >= box[1])
    return [strokes[i] for i in np.flatnonzero(meets)]


def _struck(texts, strokes) -> tuple[tuple[str, str, str], ...]:
    """(text, what crosses it, the role of its line: extension-line, dimension-line,
    leader, visible, hidden, centre, hatch ...), each pair once, by its first role."""
    found = []
    for name, box in texts:
        inside = _shrunk(box)
        hits: dict[str, str] = {}
        for s in _candidates(strokes, inside):
            if s.owner != name and s.owner not in hits and \
                    _segment_hits_box(s.start, s.end, inside):
                hits[s.owner] = s.role
        found += [(name, owner, hits[owner]) for owner in sorted(hits)]
    return tuple(found)


def _crossings(strokes: list[_Stroke]) -> tuple[tuple[str, str], ...]:
    lines = [s for s in strokes if s.role in ("dimension-line", "leader")]
    found = set()
    for i, a in enumerate(lines):
        for b in lines[i + 1:]:
            if a.owner != b.owner and _cross(a, b):
                found.add(tuple(sorted((a.owner, b.owner))))
    return tuple(sorted(found))


def _through_outlines(dimension_lines: list[_Stroke], outlines: list[_Stroke]) -> tuple[str, ...]:
    found = set()
    for line in dimension_lines:
        box = (min(line.start[0], line.end[0]), min(line.start[1], line.end[1]),
               max(line.start[0], line.end[0]), max(line.start[1], line.end[1]))
        if any(_cross(line, o) for o in _candidates(outlines, box)):
            found.add(line.owner)
    return tuple(sorted(found))


def _min_gap(dimension_lines: list[_Stroke]) -> float | None:
    """The smallest distance between parallel dimension lines of two dimensions that lie
    side by side (their lengths overlap)."""
    best = None
    straight = [s for s in dimension_lines if math.dist(s.start, s.end) > 1e-6]
    for i, a in enumerate(straight):
        u = np.subtract(a.end, a.start) / math.dist(a.start, a.end)
        for b in straight[i + 1:]:
            v = np.subtract(b.end, b.start)
            if a.owner == b.owner or abs(float(u[0] * v[1] - u[1] * v[0])) > \
                    1e-6 * float(np.linalg.norm(v)):
                continue
            along = sorted(float(np.dot(np.subtract(p, a.start), u)) for p in (b.start, b.end))
            if along[1] <= 0.0 or along[0] >= math.dist(a.start, a.end):
                continue
            gap = abs(float(np.cross(u, np.subtract(b.start, a.start))))
            if gap > 1e-6 and (best is None or gap < best):
                best = gap
    return best


def measure_legibility(drawing: Drawing) -> Legibility:
    """The legibility of ``drawing`` as it is on the sheet (module docstring)."""
    views, dims = _view_strokes(drawing), _dimension_strokes(drawing)
    texts = _texts(drawing)
    overlaps = tuple((a, b) for i, (a, box_a) in enumerate(texts) for b, box_b in texts[i + 1:]
                     if _boxes_overlap(_shrunk(box_a), _shrunk(box_b)))
    frame, title = drawing.sheet.frame(), drawing.sheet.title_block()
    off = tuple(name for name, box in texts
                if box[0] < frame[0] or box[1] < frame[1] or box[2] > frame[2]
                or box[3] > frame[3] or _boxes_overlap(_shrunk(box), title))
    dimension_lines = [s for s in dims if s.role == "dimension-line"]
    outlines = [s for s in views if s.role == LineKind.VISIBLE.value]
    return Legibility(overlaps, _struck(texts, views + dims), _crossings(dims),
                      _through_outlines(_between_terminators(drawing, dimension_lines),
                                        outlines), off,
                      _min_gap(dimension_lines))


def _between_terminators(drawing: Drawing, dimension_lines: list[_Stroke]) -> list[_Stroke]:
    """The dimension lines between their terminators: a straight one from arrow tip to
    arrow tip (not its overrun past arrows drawn outside, which ISO 129-1 runs through
    the feature's own outline), an angle's arc as drawn."""
    straight = {d.name: d.dimension_line for d in drawing.dimensions
                if not d.leader and d.arc_centre is None}
    arcs = [s for s in dimension_lines if s.owner not in straight]
    return arcs + [_Stroke(name, "dimension-line", start, end)
                   for name, (start, end) in straight.items() if math.dist(start, end) > 1e-9]
