"""ISO 128-20 line types: the dash pattern of each :class:`~.drawing.LineKind`.

The thesis's line styles (3.3.1: continuous, dash, chain) become the ISO 128-20 types:
dashed narrow (02) for hidden outlines, long-dash dotted narrow (04) for centre lines and
cutting planes. Element lengths are multiples of d, the width of the line itself (ISO
128-20, 5.1); the widths come from :class:`~.drawing.LineWeights` (thesis 8.3.2).
"""
from __future__ import annotations

import math

from ..drawing.primitives import LineKind, LineWeights
from ..standards import LINE_TYPE_ELEMENTS

__all__ = ["dash_pattern", "fitted_dash_array"]

# The ISO 128-20 line type of each dashed kind; the others are continuous (type 01).
_LINE_TYPES: dict[LineKind, str] = {
    LineKind.HIDDEN: "02",                             # dashed
    LineKind.CENTRE: "04",                             # long-dash dotted
    LineKind.CUTTING_PLANE: "04",                      # long-dash dotted, thick ends added
}
#: A dot is drawn as a dash this long (plus its round caps): renderers drop zero dashes.
_DOT_DRAWN_LENGTH = 0.01


def dash_pattern(kind: LineKind, weights: LineWeights) -> tuple[float, ...]:
    """The visible ISO 128-20 element lengths in mm for ``kind``; () for continuous lines.

    d is the width of the line itself (ISO 128-20, 5.1), so at 0.25 mm a hidden line has
    3 mm dashes and 0.75 mm gaps.
    """
    d = weights.width(kind)
    return tuple(v * d for v in LINE_TYPE_ELEMENTS.get(_LINE_TYPES.get(kind, ""), ()))


def fitted_dash_array(kind: LineKind, weights: LineWeights, length: float,
                      closed: bool = False) -> tuple[float, ...]:
    """The SVG/PDF dash array for a curve ``length`` mm long, compensated for round caps.

    Round caps lengthen each dash by d, so dashes are written d shorter and gaps d longer
    (a dot becomes a round dot of diameter d). Open curves get a whole number of periods
    plus a closing dash, so they start and end with a dash; centre lines get an even
    number of periods, so a symmetric centre line has a long dash at its middle, where it
    crosses its twin. Closed curves get a whole number of periods. The pattern is stretched
    to fit; () (continuous) for continuous kinds and curves too short for that, as ISO
    128-24 allows for short centre lines.
    """
    pattern = dash_pattern(kind, weights)
    if not pattern or length <= 0.0:
        return ()
    d = weights.width(kind)
    period, first = sum(pattern), pattern[0]
    if closed:
        count = round(length / period)
        stretch = length / (count * period) if count else 0.0
    else:
        step = 1 if kind is LineKind.HIDDEN else 2
        candidates = range(0, int(length / period) + step + 1, step)
        count = min(candidates, key=lambda n: abs(math.log(length / (n * period + first))))
        stretch = length / (count * period + first)
    if count == 0:
        return ()
    drawn: list[float] = []
    excess = 0.0  # what a too-short dash borrowed from the gap after it, to keep the period
    for i, value in enumerate(pattern):
        value *= stretch
        if i % 2 == 0:
            drawn.append(max(_DOT_DRAWN_LENGTH, value - d))
            excess = drawn[-1] - (value - d)
        else:
            drawn.append(value + d - excess)
    return tuple(drawn)
