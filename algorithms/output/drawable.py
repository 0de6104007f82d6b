"""What a writer may put on the sheet: only curves that render, arcs in pieces that do.

An SVG renderer draws nothing for an elliptical arc whose end points coincide (SVG 1.1,
F.6.2: the segment is omitted) and nothing, or a stray dot, for a line or path of zero
length. A full circle written as one arc from a point back to itself is such an arc, and
so is an arc of 359.999 degrees once its ends are rounded to the writer's three decimals.
So every writer leaves out curves shorter than :data:`MIN_DRAWN_LENGTH_MM` on the sheet
(less than a twentieth of the thinnest line's width: nothing to see) and writes an arc as
pieces of at most half a turn, whose ends lie apart whatever the rounding.
"""
from __future__ import annotations

import math

from ..drawing.primitives import Curve

__all__ = ["MIN_DRAWN_LENGTH_MM", "is_drawable", "arc_piece_ends"]

#: Shortest curve a writer draws, sheet mm: above the 0.001 mm the SVG is rounded to, so
#: the ends of anything drawn stay apart, and far below the 0.13 mm thinnest ISO 128 line.
MIN_DRAWN_LENGTH_MM = 0.01


def is_drawable(curve: Curve, scale: float = 1.0) -> bool:
    """Whether ``curve`` (drawn at ``scale`` on the sheet) is long enough to render."""
    return curve.length() * scale >= MIN_DRAWN_LENGTH_MM


def arc_piece_ends(start_deg: float, sweep_deg: float) -> list[float]:
    """The end angles of the pieces, each at most 180 degrees, an arc of ``sweep_deg``
    from ``start_deg`` is written as: one piece up to half a turn, two halves beyond."""
    count = max(1, math.ceil(sweep_deg / 180.0 - 1e-9))
    return [start_deg + sweep_deg * (i + 1) / count for i in range(count)]
