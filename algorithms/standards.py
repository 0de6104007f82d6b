"""ISO 5455 drawing scales: the recommended series, formatting and choosing one.

The thesis lets the user reset the default scale (3.2); a draughtsman chooses it from the
ISO 5455 series, largest first, so that the views fit the sheet. This module is that
choice: :func:`largest_standard_scale_at_most` turns a computed fit factor into a
standard scale and :func:`format_scale` writes it as the title block shows it.
"""
from __future__ import annotations

import math

__all__ = ["STANDARD_SCALES", "format_scale", "largest_standard_scale_at_most"]

#: ISO 5455 recommended scales, enlargement to reduction, as the factor sheet mm / model mm.
STANDARD_SCALES: tuple[float, ...] = (
    50.0, 20.0, 10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01,
)

# Relative slack so that a fit factor computed as 0.49999999 still picks 1:2.
_TOLERANCE = 1e-9


def _format_ratio_number(value: float) -> str:
    """Write ``value`` without a trailing ``.0`` and with at most three decimals."""
    rounded = round(value, 3)
    if math.isclose(rounded, round(rounded)):
        return str(round(rounded))
    return f"{rounded:.3f}".rstrip("0").rstrip(".")


def format_scale(scale: float) -> str:
    """Write a scale factor the ISO 5455 way: ``2.0 -> "2:1"``, ``0.5 -> "1:2"``, ``1 -> "1:1"``.

    Non-standard factors are written with the same rule, e.g. ``0.4 -> "1:2.5"``.

    >>> format_scale(0.05)
    '1:20'
    """
    if not scale > 0.0 or math.isinf(scale):
        raise ValueError(f"a scale must be a positive finite factor, got {scale!r}")
    if scale >= 1.0 - _TOLERANCE:
        return f"{_format_ratio_number(scale)}:1"
    return f"1:{_format_ratio_number(1.0 / scale)}"


def largest_standard_scale_at_most(factor: float) -> float:
    """The largest ISO 5455 scale not above ``factor`` (a fit factor, sheet mm per model mm).

    Raises ValueError when ``factor`` is below the smallest standard scale (1:100), since
    then no standard scale lets the views fit.

    >>> largest_standard_scale_at_most(0.7)
    0.5
    """
    for scale in STANDARD_SCALES:
        if scale <= factor * (1.0 + _TOLERANCE):
            return scale
    raise ValueError(
        f"no ISO 5455 scale is at most {factor!r}; the smallest is "
        f"{format_scale(STANDARD_SCALES[-1])}"
    )
