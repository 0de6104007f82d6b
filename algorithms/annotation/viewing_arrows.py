"""Arrows on a parent view: the viewing arrow of an auxiliary view (ISO 128-30, the
reference-arrow method of ISO 5456-2) and the cutting plane of a section (ISO 128-40).

A view that is not in the projection arrangement is drawn where there is room; the view it
is projected from carries an arrow pointing the way the auxiliary view is seen, with a
capital letter, and the auxiliary view is labelled with the same letter (thesis 6.5).
A section's cutting plane is drawn on a view that sees it edge-on, as a chain line with
wide ends (and wide changes of direction), arrows at its ends pointing the way the
section is seen and the section's letter by each arrow (thesis 7.3.5, 7.4).
"""
from __future__ import annotations

import math

import numpy as np

from ..drawing.primitives import Bounds, Line, LineKind, Point, Polyline
from ..drawing.views import ViewSpec

__all__ = ["viewing_arrow", "room_for_arrow", "cutting_plane", "cutting_plane_ends",
           "CUTTING_PLANE_OVERHANG_MM", "CUTTING_PLANE_END_LENGTH", "LETTER_GAP_MM",
           "LETTER_HEIGHT_MM"]

#: Arrow shaft and head, and its gap to the view, in sheet mm (ISO 128-30 leaves the size to
#: legibility: a shaft about three letter heights long, a closed 15 degree head).
SHAFT_MM, HEAD_MM, HEAD_HALF_WIDTH_MM, GAP_MM = 12.0, 3.5, 0.95, 5.0


#: How far a cutting plane runs beyond the view's outline, and its letters beyond its
#: ends, sheet mm; the letters' height (ISO 3098), sheet mm.
CUTTING_PLANE_OVERHANG_MM, LETTER_GAP_MM, LETTER_HEIGHT_MM = 6.0, 4.0, 5.0

#: Length of each thick piece of a cutting plane line, sheet mm (ISO 128-40).
CUTTING_PLANE_END_LENGTH = 6.0

#: How far beyond the view the arrow and its letter reach, sheet mm.
REACH_MM = GAP_MM + SHAFT_MM + 4.0 + 5.0


def _sight(parent: ViewSpec, direction) -> np.ndarray:
    """The auxiliary view's line of sight in the parent's view coordinates (unit)."""
    sight = -parent.project(np.asarray(direction, dtype=float)[None, :])[0]
    return sight / np.linalg.norm(sight)


def room_for_arrow(parent: ViewSpec, direction, bounds: Bounds, scale: float) -> Bounds:
    """``bounds`` widened on the side the arrow goes, so that the layout keeps it clear."""
    # The arrow stands on the viewer's side, against the line of sight.
    out = -_sight(parent, direction) * REACH_MM / scale
    x0, y0, x1, y1 = bounds
    return (x0 + min(out[0], 0.0), y0 + min(out[1], 0.0),
            x1 + max(out[0], 0.0), y1 + max(out[1], 0.0))


def _arrow(tip: np.ndarray, sight: np.ndarray, mm: float, source: str) -> tuple:
    """A closed-head arrow whose tip is at ``tip``, pointing along ``sight``; returns its
    curves and its tail."""
    tail = tip - sight * SHAFT_MM * mm
    across = np.array([-sight[1], sight[0]])
    base = tip - sight * HEAD_MM * mm
    head = [tip, base + across * HEAD_HALF_WIDTH_MM * mm, base - across * HEAD_HALF_WIDTH_MM * mm,
            tip]
    return (Line(tuple(tail), tuple(base), LineKind.VISIBLE, source),
            Polyline(tuple(tuple(p) for p in head), LineKind.VISIBLE, source)), tail


def viewing_arrow(parent: ViewSpec, direction, bounds: Bounds, scale: float, source: str):
    """(curves, letter position) in the parent's view coordinates: an arrow outside the
    parent's ``bounds`` on the side the auxiliary viewer stands, pointing along the
    auxiliary view's line of sight (``-direction``); the letter goes by its tail."""
    sight = _sight(parent, direction)
    x0, y0, x1, y1 = bounds
    centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    reach = abs(sight[0]) * (x1 - x0) / 2 + abs(sight[1]) * (y1 - y0) / 2
    mm = 1.0 / scale
    curves, tail = _arrow(centre - sight * (reach + GAP_MM * mm), sight, mm, source)
    letter = tail - sight * 4.0 * mm
    return curves, (float(letter[0]), float(letter[1]))


def cutting_plane(parent: ViewSpec, profile, normal, bounds: Bounds, scale: float,
                  source: str, letter_gap_mm: float = LETTER_GAP_MM):
    """(curves, letter positions) of a cutting plane on ``parent`` (view coordinates):
    the chain line through ``profile`` (model points along the cut, its ends and changes
    of direction, as seen on the parent), its ends carried beyond ``bounds`` by
    :data:`CUTTING_PLANE_OVERHANG_MM`; at each end an arrow on the side the section's
    viewer stands, pointing along the section's line of sight (``-normal``), touching the
    line's wide end; a letter position beside each arrow, ``letter_gap_mm`` beyond the
    line's end."""
    points = parent.project(np.asarray(profile, dtype=float))
    sight = _sight(parent, normal)
    mm = 1.0 / scale
    ends = [_beyond(points[0], points[0] - points[1], bounds, CUTTING_PLANE_OVERHANG_MM * mm),
            _beyond(points[-1], points[-1] - points[-2], bounds,
                    CUTTING_PLANE_OVERHANG_MM * mm)]
    line = np.vstack([ends[0], points[1:-1], ends[1]])
    curves = [Polyline(tuple(map(tuple, line)), LineKind.CUTTING_PLANE, source)]
    letters = []
    for end, before in ((ends[0], points[1]), (ends[1], points[-2])):
        arrow, _ = _arrow(end, sight, mm, source)
        curves += arrow
        # Centred beside the arrow's shaft, beyond the line's end (parallel planes close
        # together keep their letters apart); returned as the letter's baseline.
        outwards = (end - before) / np.linalg.norm(end - before)
        centre = end + outwards * (letter_gap_mm + LETTER_HEIGHT_MM / 2) * mm \
            - sight * SHAFT_MM / 2 * mm
        letters.append((float(centre[0]), float(centre[1] - LETTER_HEIGHT_MM / 2 * mm)))
    return tuple(curves), letters


def _beyond(point: np.ndarray, outwards: np.ndarray, bounds: Bounds, overhang: float):
    """``point`` moved along ``outwards`` to ``overhang`` past the edge of ``bounds``."""
    unit = outwards / np.linalg.norm(outwards)
    x0, y0, x1, y1 = bounds
    reach = [((x1 if unit[0] > 0 else x0) - point[0]) / unit[0] if abs(unit[0]) > 1e-12
             else np.inf,
             ((y1 if unit[1] > 0 else y0) - point[1]) / unit[1] if abs(unit[1]) > 1e-12
             else np.inf]
    return point + unit * (max(min(reach), 0.0) + overhang)


def cutting_plane_ends(points, half: float = CUTTING_PLANE_END_LENGTH) -> list[list[Point]]:
    """The wide pieces of a cutting plane through ``points`` (ISO 128-40): ``half`` long at
    both ends and on each side of each change of direction."""
    def along(p: Point, q: Point, distance: float) -> Point:
        length = math.dist(p, q)
        t = min(1.0, distance / length) if length else 0.0
        return (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]))

    pieces = [[points[0], along(points[0], points[1], half)],
              [points[-1], along(points[-1], points[-2], half)]]
    for prev, here, nxt in zip(points, points[1:], points[2:]):
        u = (here[0] - prev[0], here[1] - prev[1])
        v = (nxt[0] - here[0], nxt[1] - here[1])
        if abs(u[0] * v[1] - u[1] * v[0]) > 1e-9 * math.hypot(*u) * math.hypot(*v):
            pieces.append([along(here, prev, half), here, along(here, nxt, half)])
    return pieces
