"""What the placement must keep clear of, as it sees the sheet: every line already drawn
(a view's edges, its centre and hatch lines, the dimensions placed so far) as a segment
with its role and owner, and every text's box, so that one candidate position of a
dimension is judged against all of them in a few vectorised tests.

A :class:`Field` grows while one drawing's dimensions are placed, one dimension at a time
(and forgets one that moves); it is the placement's working state, never returned.
"""
from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from ..drawing.dimension_strokes import dimension_strokes
from ..drawing.primitives import Bounds, Curve, Dimension, LineKind, Point, curve_points

__all__ = ["Role", "Field", "Strokes", "chained", "strokes_of"]

#: How close a line may pass a text's box, sheet mm: more than the 0.2 mm the
#: legibility measure allows, so that near misses are not left to rounding.
TEXT_MARGIN_MM = 0.4
#: How far apart two texts keep (sheet mm): nearer, "Ø20" and "Ø36" read as one word.
TEXT_GAP_MM = 1.5
#: Two parallel lines nearer than this lie on one another (10.3.6's superposition).
SUPERPOSED_MM = 0.5
#: Slack at a segment's ends: lines that meet end to end (an extension line starting at
#: its feature, a dimension line ending on an extension line) do not cross. Less than
#: the legibility measure's, so that what it would count, the placement sees.
END_SLACK_MM = 0.1


class Role(IntEnum):
    """What a segment is, for the weights of 10.3.7 and the rejection of 10.3.6."""

    EDGE = 0         # a view's visible or hidden line (the thesis's Edges)
    CENTRE = 1
    HATCH = 2
    PROJECTION = 3   # an extension line
    SLIDER = 4       # a dimension line (straight or an angle's arc)
    LEADER = 5


_CURVE_ROLE = {LineKind.CENTRE: Role.CENTRE, LineKind.HATCH: Role.HATCH,
               LineKind.CUTTING_PLANE: Role.CENTRE}


@dataclass(frozen=True)
class Strokes:
    """A dimension's segments by role (sheet mm) and its text's box; ``run`` the running
    dimension it is a member of, whose members' lines meet by design (empty: none)."""

    segments: tuple[tuple[Role, Point, Point], ...]
    text_box: Bounds
    run: str = ""


def chained(points) -> list[tuple[Point, Point]]:
    """A polyline's pieces, each but the last carried on past the joint with the next
    by twice the end slack: a line crossing the polyline at a joint crosses one piece
    away from its ends (once), as it crosses the curve the pieces stand for."""
    pieces = [(a, b) for a, b in zip(points, points[1:]) if math.dist(a, b) > 1e-9]
    carried = []
    for index, (a, b) in enumerate(pieces):
        length = math.dist(a, b)
        on = 2 * END_SLACK_MM / length if index < len(pieces) - 1 else 0.0
        carried.append((a, (b[0] + on * (b[0] - a[0]), b[1] + on * (b[1] - a[1]))))
    return carried


def strokes_of(dim: Dimension) -> Strokes:
    """What ``dim`` draws, as the field holds it."""
    drawn = dimension_strokes(dim)
    segments = [(Role.PROJECTION if role == "extension-line" else Role.SLIDER, a, b)
                for role, a, b in drawn.lines]
    segments += [(Role.LEADER, a, b) for a, b in chained(drawn.leader)]
    for arc in drawn.arcs:
        segments += [(Role.SLIDER, a, b) for a, b in chained(curve_points(arc))]
    return Strokes(tuple(s for s in segments if math.dist(s[1], s[2]) > 1e-9),
                   dim.text_box(), dim.run.run if dim.run else "")


def _grown(box: Bounds, margin: float) -> Bounds:
    return (box[0] - margin, box[1] - margin, box[2] + margin, box[3] + margin)


class _Layer:
    """Segments with their boxes, roles, owners and runs (0: none)."""

    def __init__(self) -> None:
        self.segments = np.zeros((0, 4))
        self.low, self.high = np.zeros((0, 2)), np.zeros((0, 2))
        self.roles = np.zeros(0, dtype=int)
        self.owners = np.zeros(0, dtype=int)
        self.runs = np.zeros(0, dtype=int)

    def append(self, rows, roles, owner: int, run: int = 0) -> None:
        if rows:
            added = np.asarray(rows, dtype=float)
            self.segments = np.vstack([self.segments, added])
            self.low = np.vstack([self.low, np.minimum(added[:, :2], added[:, 2:])])
            self.high = np.vstack([self.high, np.maximum(added[:, :2], added[:, 2:])])
            self.roles = np.append(self.roles, roles)
            self.owners = np.append(self.owners, [owner] * len(rows))
            self.runs = np.append(self.runs, [run] * len(rows))

    def remove(self, owner: int) -> None:
        keep = self.owners != owner
        self.segments, self.roles, self.owners, self.runs = (
            self.segments[keep], self.roles[keep], self.owners[keep], self.runs[keep])
        self.low, self.high = self.low[keep], self.high[keep]

    def near(self, box: Bounds) -> np.ndarray:
        """Indices of the segments whose own box meets ``box``."""
        low, high = self.low, self.high
        return np.flatnonzero((low[:, 0] <= box[2]) & (high[:, 0] >= box[0])
                              & (low[:, 1] <= box[3]) & (high[:, 1] >= box[1]))


class Field:
    """Segments (role, owner) and text boxes (owner) on the sheet; owner -1 is the
    drawing's own lines and texts, which never move. ``area``, given, is where texts
    must stay (the frame). The drawing's lines and the dimensions' are kept apart, so
    that a dimension placed, moved or taken away touches only the few of its kind."""

    def __init__(self, area: Bounds | None = None) -> None:
        self.area = area
        self._fixed, self._placed = _Layer(), _Layer()
        self._boxes = np.zeros((0, 4))
        self._box_owners = np.zeros(0, dtype=int)
        self._runs: dict[str, int] = {}

    def run_id(self, run: str) -> int:
        """The number the field knows a running dimension by (0 for none)."""
        return self._runs.setdefault(run, len(self._runs) + 1) if run else 0

    def add_curves(self, curves: Iterable[Curve], to_sheet) -> np.ndarray:
        """A view's curves, ``to_sheet`` mapping its coordinates to the sheet; returns
        their segments (N, 4)."""
        rows, roles = [], []
        for curve in curves:
            role = _CURVE_ROLE.get(getattr(curve, "kind", None), Role.EDGE)
            for a, b in chained([to_sheet(p) for p in curve_points(curve)]):
                rows.append((*a, *b))
                roles.append(role)
        self._fixed.append(rows, roles, -1)
        return np.asarray(rows, dtype=float).reshape(-1, 4)

    def add_text(self, box: Bounds, owner: int = -1) -> None:
        self._boxes = np.vstack([self._boxes, np.asarray(box, dtype=float)[None]])
        self._box_owners = np.append(self._box_owners, owner)

    def add(self, strokes: Strokes, owner: int) -> None:
        self._placed.append([(*a, *b) for _, a, b in strokes.segments],
                            [int(r) for r, _, _ in strokes.segments], owner,
                            self.run_id(strokes.run))
        self.add_text(strokes.text_box, owner)

    def remove(self, owner: int) -> None:
        self._placed.remove(owner)
        keep = self._box_owners != owner
        self._boxes, self._box_owners = self._boxes[keep], self._box_owners[keep]

    def _selected(self, box: Bounds, apart_from: str = "") -> tuple[np.ndarray, np.ndarray]:
        """The segments whose own box meets ``box`` (K, 4) and their roles; none of the
        run ``apart_from``'s, given."""
        run = self.run_id(apart_from)
        picked = []
        for layer in (self._fixed, self._placed):
            index = layer.near(box)
            if run:
                index = index[layer.runs[index] != run]
            picked.append((layer.segments[index], layer.roles[index]))
        return np.vstack([p[0] for p in picked]), np.concatenate([p[1] for p in picked])

    def lines_through(self, box: Bounds) -> np.ndarray:
        """The roles of the segments passing through ``box`` grown by the text margin
        (Liang-Barsky, vectorised)."""
        box = _grown(box, TEXT_MARGIN_MM)
        s, roles = self._selected(box)
        if not len(s):
            return np.zeros(0, dtype=int)
        return roles[_through_boxes(s, np.asarray([box], dtype=float))[:, 0]]

    def outside_area(self, box: Bounds) -> bool:
        a = self.area
        return a is not None and (box[0] < a[0] or box[1] < a[1] or box[2] > a[2]
                                  or box[3] > a[3])

    def texts_meeting(self, box: Bounds) -> int:
        """How many texts lie nearer ``box`` than :data:`TEXT_GAP_MM`."""
        b, grown = self._boxes, _grown(box, TEXT_GAP_MM)
        return int(np.count_nonzero((b[:, 0] < grown[2]) & (grown[0] < b[:, 2])
                                    & (b[:, 1] < grown[3]) & (grown[1] < b[:, 3])))

    def texts_struck_by(self, segments: np.ndarray) -> bool:
        """Whether any of ``segments`` (M, 4) passes through a text's box (grown by the
        margin)."""
        if not len(self._boxes) or not len(segments):
            return False
        boxes = self._boxes[_near_boxes(self._boxes, segments)]
        if not len(boxes):
            return False
        grown = boxes + np.array([-1, -1, 1, 1]) * TEXT_MARGIN_MM
        return bool(np.any(_through_boxes(segments, grown)))

    def _local(self, segments: np.ndarray, margin: float = 0.0, apart_from: str = ""
               ) -> tuple[np.ndarray, np.ndarray]:
        """The field's segments near the box of ``segments`` (none of the run
        ``apart_from``'s), and their roles."""
        box = (float(np.min(segments[:, [0, 2]])) - margin,
               float(np.min(segments[:, [1, 3]])) - margin,
               float(np.max(segments[:, [0, 2]])) + margin,
               float(np.max(segments[:, [1, 3]])) + margin)
        return self._selected(box, apart_from)

    def crossings(self, segments: np.ndarray, apart_from: str = ""
                  ) -> tuple[np.ndarray, np.ndarray]:
        """Which field segments each of ``segments`` (M, 4) crosses away from both's
        ends: a boolean (M, K) matrix and the K segments' roles. A running dimension's
        members (``apart_from``) meet one another by design and are not counted."""
        if not len(segments):
            return np.zeros((0, 0), dtype=bool), np.zeros(0, dtype=int)
        s, roles = self._local(segments, apart_from=apart_from)
        if not len(s):
            return np.zeros((len(segments), 0), dtype=bool), roles
        a, r = segments[:, None, :2], (segments[:, 2:] - segments[:, :2])[:, None, :]
        c, d = s[None, :, :2], (s[:, 2:] - s[:, :2])[None, :, :]
        denominator = r[..., 0] * d[..., 1] - r[..., 1] * d[..., 0]
        ok = np.abs(denominator) > 1e-12
        safe = np.where(ok, denominator, 1.0)
        t = ((c[..., 0] - a[..., 0]) * d[..., 1] - (c[..., 1] - a[..., 1]) * d[..., 0]) / safe
        u = ((c[..., 0] - a[..., 0]) * r[..., 1] - (c[..., 1] - a[..., 1]) * r[..., 0]) / safe
        slack_t = END_SLACK_MM / np.maximum(np.hypot(r[..., 0], r[..., 1]), 1e-9)
        slack_u = END_SLACK_MM / np.maximum(np.hypot(d[..., 0], d[..., 1]), 1e-9)
        hit = ok & (t > slack_t) & (t < 1 - slack_t) & (u > slack_u) & (u < 1 - slack_u)
        return hit, roles

    def superposes(self, segments: np.ndarray, roles: tuple[Role, ...],
                   apart_from: str = "") -> bool:
        """Whether one of ``segments`` (M, 4) lies on a field segment of one of ``roles``
        (parallel, nearer than :data:`SUPERPOSED_MM`, overlapping along it): 10.3.6's
        absolute rejection; the run ``apart_from``'s own segments are not counted."""
        if not len(segments):
            return False
        s, found = self._local(segments, SUPERPOSED_MM, apart_from)
        s = s[np.isin(found, [int(r) for r in roles])]
        if not len(s):
            return False
        a = segments[:, None, :2]
        length = np.maximum(np.hypot(segments[:, 2] - segments[:, 0],
                                     segments[:, 3] - segments[:, 1]), 1e-9)[:, None]
        u = ((segments[:, 2:] - segments[:, :2]) / length)[:, None, :]
        s = s[None]
        rel0, rel1 = s[..., :2] - a, s[..., 2:] - a
        off0 = np.abs(rel0[..., 0] * u[..., 1] - rel0[..., 1] * u[..., 0])
        off1 = np.abs(rel1[..., 0] * u[..., 1] - rel1[..., 1] * u[..., 0])
        along0, along1 = (rel0 * u).sum(-1), (rel1 * u).sum(-1)
        overlap = np.minimum(np.maximum(along0, along1), length) - \
            np.maximum(np.minimum(along0, along1), 0.0)
        return bool(np.any((off0 < SUPERPOSED_MM) & (off1 < SUPERPOSED_MM)
                           & (overlap > SUPERPOSED_MM)))


def _near_boxes(boxes: np.ndarray, segments: np.ndarray) -> np.ndarray:
    m = TEXT_MARGIN_MM
    lo_x, hi_x = np.min(segments[:, [0, 2]]) - m, np.max(segments[:, [0, 2]]) + m
    lo_y, hi_y = np.min(segments[:, [1, 3]]) - m, np.max(segments[:, [1, 3]]) + m
    return (boxes[:, 0] <= hi_x) & (boxes[:, 2] >= lo_x) & (boxes[:, 1] <= hi_y) & \
        (boxes[:, 3] >= lo_y)


def _through_boxes(segments: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Liang-Barsky for every segment (M, 4) against every box (K, 4): (M, K)."""
    ax, ay = segments[:, 0, None], segments[:, 1, None]
    dx, dy = segments[:, 2, None] - ax, segments[:, 3, None] - ay
    low = np.zeros((len(segments), len(boxes)))
    high = np.ones_like(low)
    inside = np.ones_like(low, dtype=bool)
    for p, q in ((-dx, ax - boxes[None, :, 0]), (dx, boxes[None, :, 2] - ax),
                 (-dy, ay - boxes[None, :, 1]), (dy, boxes[None, :, 3] - ay)):
        p = np.broadcast_to(p, low.shape)
        parallel = np.abs(p) < 1e-12
        inside &= ~(parallel & (q < 0))
        t = q / np.where(parallel, 1.0, p)
        low = np.where(~parallel & (p < 0), np.maximum(low, t), low)
        high = np.where(~parallel & (p > 0), np.minimum(high, t), high)
    return inside & (low <= high)
