"""What a writer may put on the sheet: only curves that render, arcs in pieces that do.

An SVG renderer draws nothing for an elliptical arc whose end points coincide (SVG 1.1,
F.6.2: the segment is omitted) and nothing, or a stray dot, for a line or path of zero
length. A full circle written as one arc from a point back to itself is such an arc, and
so is an arc of 359.999 degrees once its ends are rounded to the writer's three decimals.
So every writer leaves out curves shorter than :data:`MIN_DRAWN_LENGTH_MM` on the sheet
(less than a twentieth of the thinnest line's width: nothing to see) and writes an arc as
pieces of at most :data:`MAX_ARC_PIECE_DEG`, whose ends lie apart whatever the rounding.
Not half a turn: the renderer finds an arc's centre from its ends, and for ends half a
turn apart a rounding error e of the chord moves the centre by about sqrt(r e) (0.09 mm
for a radius of 8 mm rounded to 0.001 mm), against about e for a third of a turn.
"""
from __future__ import annotations

import math

from ..drawing.primitives import Curve

__all__ = ["MIN_DRAWN_LENGTH_MM", "MAX_ARC_PIECE_DEG", "is_drawable", "arc_piece_ends"]

#: Shortest curve a writer draws, sheet mm: above the 0.001 mm the SVG is rounded to, so
#: the ends of anything drawn stay apart, and far below the 0.13 mm thinnest ISO 128 line.
MIN_DRAWN_LENGTH_MM = 0.01
#: The largest sweep of one arc segment written: a full circle is three of them.
MAX_ARC_PIECE_DEG = 120.0


def is_drawable(curve: Curve, scale: float = 1.0) -> bool:
    """Whether ``curve`` (drawn at ``scale`` on the sheet) is long enough to render."""
    return curve.length() * scale >= MIN_DRAWN_LENGTH_MM


def arc_piece_ends(start_deg: float, sweep_deg: float) -> list[float]:
    """The end angles of the equal pieces of at most :data:`MAX_ARC_PIECE_DEG` an arc of
    ``sweep_deg`` from ``start_deg`` is written as."""
    count = max(1, math.ceil(sweep_deg / MAX_ARC_PIECE_DEG - 1e-9))
    return [start_deg + sweep_deg * (i + 1) / count for i in range(count)]
