"""Cross-hatching a section (thesis 8.5): the angle, the pitch, and the scan-line method.

The angle is a decision (8.5, with the utilities of chapter 5). Draughtsmen hatch at 45
degrees unless most straight lines of the view run at 40-50 or 130-140 degrees (class
M2), when hatching at 45 would lie along or across them. For M2 the thesis sets the angle
to zero, which lies along every horizontal line of a drawing; here the angle is instead
the one of a small set of customary angles farthest from every straight line of the view,
weighted by length (:func:`hatch_angle`). The pitch is 5 % of the distance the hatching
covers, rounded to a standard pitch on the sheet. The lines are found by the scan-line
method of steps 1-19: each hatching line is cut by every edge of the section's loops
(lines and circular arcs), the cuts are sorted along it, and it is drawn from the first
to the second, the third to the fourth, ... so that holes (islands) stay clear.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..drawing.primitives import Arc, Line, LineKind
from .records import Hatching

__all__ = ["HatchDecision", "hatch_angle", "hatch_pitch", "hatch_extent", "hatch_lines",
           "STANDARD_PITCHES_MM", "CUSTOMARY_ANGLES"]

#: Class M2 (8.5): a view whose straight lines mostly run within these bands (degrees).
M2_BANDS = ((40.0, 50.0), (130.0, 140.0))
#: The angles a draughtsman hatches at, 45 first.
CUSTOMARY_ANGLES = (45.0, 135.0, 30.0, 60.0, 120.0, 150.0, 15.0, 75.0, 105.0, 165.0)
#: Pitches on the sheet (mm) that hatching is rounded to: ISO 128-50 asks for spacing in
#: keeping with the size of the section; these are the spacings drawing offices use.
STANDARD_PITCHES_MM = (1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0)
#: The pitch is this share of the distance the hatching covers (8.5).
PITCH_SHARE = 0.05


@dataclass(frozen=True)
class HatchDecision:
    """The hatching angle and why: the view's class (M1 or M2) and the evidence."""

    angle_deg: float
    view_class: str
    share_in_bands: float

    @property
    def code(self) -> Hatching:
        return Hatching.M1_AT_45 if self.view_class == "M1" else Hatching.M2_FARTHEST_ANGLE

    @property
    def parameters(self) -> dict:
        return {"share": self.share_in_bands, "angle": self.angle_deg}


def _line_angles(lines: list[Line]) -> tuple[np.ndarray, np.ndarray]:
    """Each straight line's direction in [0, 180) degrees, and its length."""
    if not lines:
        return np.zeros(0), np.zeros(0)
    d = np.array([np.subtract(l.end, l.start) for l in lines], dtype=float)
    return np.degrees(np.arctan2(d[:, 1], d[:, 0])) % 180.0, np.hypot(d[:, 0], d[:, 1])


def _angular_gap(a: np.ndarray, b: float) -> np.ndarray:
    """The angle between line directions a (array) and b, in [0, 90]."""
    gap = np.abs((a - b) % 180.0)
    return np.minimum(gap, 180.0 - gap)


def hatch_angle(lines: list[Line]) -> HatchDecision:
    """8.5: 45 degrees for a view of class M1; for class M2 (most straight lines, by
    count as the thesis counts them, within 40-50 or 130-140 degrees) the customary angle
    whose smallest gap to the view's lines, weighted by their length, is largest."""
    angles, lengths = _line_angles([l for l in lines if l.length() > 0])
    in_bands = np.zeros(len(angles), dtype=bool)
    for low, high in M2_BANDS:
        in_bands |= (angles >= low) & (angles <= high)
    share = float(in_bands.mean()) if len(angles) else 0.0
    if share <= 0.5:
        return HatchDecision(45.0, "M1", share)

    def clearance(candidate: float) -> float:
        # A hatch line should be neither along nor across an outline: distance to the
        # nearer of the two, length-weighted over the lines that come closest.
        gap = np.minimum(_angular_gap(angles, candidate), 90.0 - _angular_gap(angles, candidate))
        return float(np.average(np.minimum(gap, 15.0), weights=lengths))

    best = max(CUSTOMARY_ANGLES[2:], key=clearance)
    return HatchDecision(best, "M2", share)


def hatch_pitch(extent_mm: float, scale: float) -> float:
    """8.5: 5 % of the distance covered (model mm), rounded to the nearest standard pitch
    on the sheet (at ``scale``); returned in model mm."""
    on_sheet = PITCH_SHARE * extent_mm * scale
    nearest = min(STANDARD_PITCHES_MM, key=lambda p: abs(math.log(p / max(on_sheet, 1e-9))))
    return nearest / scale


def _normal(angle_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """The hatching lines' direction and their normal."""
    a = math.radians(angle_deg)
    along = np.array([math.cos(a), math.sin(a)])
    return along, np.array([-along[1], along[0]])


def hatch_extent(loops: list[list], angle_deg: float) -> float:
    """QMAX - QMIN (Fig. 8.3): the distance the hatching at ``angle_deg`` covers."""
    q_min, q_max = _extent_across(loops, _normal(angle_deg)[1])
    return q_max - q_min


def _extent_across(loops: list[list], normal: np.ndarray) -> tuple[float, float]:
    """QMIN and QMAX (Fig. 8.3): the loops' extent along the hatching lines' normal,
    arcs by their points of tangency."""
    values = []
    for edge in (e for loop in loops for e in loop):
        if isinstance(edge, Line):
            values += [float(np.dot(edge.start, normal)), float(np.dot(edge.end, normal))]
        else:
            c = float(np.dot(edge.centre, normal))
            farthest = math.degrees(math.atan2(normal[1], normal[0]))  # point T of Fig. 8.3
            ends = [edge.start_deg, edge.start_deg + edge.sweep_deg]
            values += [float(np.dot(edge.point_at(a), normal)) for a in ends]
            for angle, sign in ((farthest, 1.0), (farthest + 180.0, -1.0)):
                if _on_arc(edge, angle):
                    values.append(c + sign * edge.radius)
    return min(values), max(values)


def _on_arc(arc: Arc, angle_deg: float) -> bool:
    return arc.is_full or ((angle_deg - arc.start_deg) % 360.0) <= arc.sweep_deg + 1e-9


def hatch_lines(loops: list[list], angle_deg: float, pitch: float,
                source: str | None = None, clear: list[list] = ()) -> list[Line]:
    """Steps 1-19 of 8.5: hatching lines at ``angle_deg`` and ``pitch`` inside closed
    ``loops`` of Lines and Arcs (the outer boundary and any holes). Each hatching line,
    from QMIN + pitch/2 on, is cut by every edge; the cuts, sorted along it, are joined in
    pairs, so the hatching stops at the outer boundary and leaves the holes clear.

    ``clear`` are closed loops whose insides stay clear as well (ribs cut lengthwise,
    8.3.3). Each is paired on its own and its spans taken away, so a loop that runs along
    the boundary cannot upset the pairing of the boundary's cuts."""
    along, normal = _normal(angle_deg)
    q_min, q_max = _extent_across(loops, normal)
    lines = []
    for q in np.arange(q_min + pitch / 2, q_max, pitch):          # steps 1, 18, 19
        spans = _spans(loops, q, along, normal)                     # steps 3-17
        for loop in clear:
            spans = _without(spans, _spans([loop], q, along, normal))
        lines += [Line(tuple(q * normal + first * along), tuple(q * normal + second * along),
                       LineKind.HATCH, source) for first, second in spans]
    return lines


def _spans(loops: list[list], q: float, along: np.ndarray, normal: np.ndarray):
    """Steps 3-17 for one hatching line: its cuts with every edge, sorted along it and
    joined in pairs."""
    cuts = sorted(c for loop in loops for edge in loop for c in _cuts(edge, q, along, normal))
    return [(a, b) for a, b in zip(cuts[::2], cuts[1::2]) if b - a > 1e-9]


def _without(spans: list[tuple[float, float]], taken: list[tuple[float, float]]):
    """``spans`` less ``taken`` (both sorted, disjoint intervals along one line)."""
    result = []
    for start, end in spans:
        pieces = [(start, end)]
        for t0, t1 in taken:
            pieces = [p for a, b in pieces
                      for p in ((a, min(b, t0)), (max(a, t1), b)) if p[1] - p[0] > 1e-9]
        result += pieces
    return result


def _cuts(edge, q: float, along: np.ndarray, normal: np.ndarray) -> list[float]:
    """Where the hatching line {p : p.normal = q} crosses ``edge``, as positions along it.
    An edge's end counts only where the edge runs on to larger q from it (the usual
    half-open rule), so a hatching line through a vertex crosses the boundary there once
    when the boundary passes through, and twice or not at all where it only touches."""
    if isinstance(edge, Line):
        s, e = float(np.dot(edge.start, normal)), float(np.dot(edge.end, normal))
        if (s <= q < e) or (e <= q < s):                              # steps 6-8
            t = (q - s) / (e - s)
            point = np.add(edge.start, t * np.subtract(edge.end, edge.start))
            return [float(np.dot(point, along))]
        return []
    c = np.asarray(edge.centre, dtype=float)
    offset = q - float(np.dot(c, normal))
    if abs(offset) >= edge.radius:                                   # step 9: no crossing
        return []
    half = math.sqrt(edge.radius ** 2 - offset ** 2)
    found = []
    for sign in (-1.0, 1.0):                                         # steps 10-13
        point = c + offset * normal + sign * half * along
        angle = math.degrees(math.atan2(point[1] - c[1], point[0] - c[0]))
        if _on_arc(edge, angle) and _counts(edge, angle, normal):
            found.append(float(np.dot(point, along)))
    return found


def _counts(arc: Arc, angle_deg: float, normal: np.ndarray) -> bool:
    """An arc's crossing counts unless it is an end from which the arc runs on to smaller
    q (the half-open rule of :func:`_cuts`)."""
    if arc.is_full:
        return True
    into = (angle_deg - arc.start_deg) % 360.0
    if min(into, 360.0 - into) < 1e-9:
        direction = 1.0                      # the start: the arc runs counter-clockwise on
    elif abs(into - arc.sweep_deg) < 1e-9:
        direction = -1.0                     # the end: the arc runs back clockwise
    else:
        return True
    t = math.radians(angle_deg)
    rise = -math.sin(t) * normal[0] + math.cos(t) * normal[1]   # dq/dtheta / radius
    return direction * rise > 0
