"""Tolerances by function class (thesis 4.5; issue 13 item 6).

A Hard Interface mates accurately: a bore or a shaft there gets an ISO 286 fit, a bore
the basic-hole H7 and a shaft h6 (the hole-basis system ISO 286-1 recommends; a
clearance fit H7/h6 locates without force), and a length between hard-interface
surfaces half the IT7 band either side. A Soft Interface touches without locating: half
the IT11 band either side. Everything else takes the title block's ISO 2768-1 general
tolerance, which the drawing states once, not on each dimension.
"""
from __future__ import annotations

from ..annotation.callouts import Tolerance
from ..model.function_classes import FUNCTION_CLASSES
from ..standards import standard_tolerance

__all__ = ["HOLE_FIT", "SHAFT_FIT", "tolerance_for"]

HARD_INTERFACE, SOFT_INTERFACE = FUNCTION_CLASSES[:2]
HOLE_FIT = "H7"
SHAFT_FIT = "h6"
_HARD_GRADE = "IT7"
_SOFT_GRADE = "IT11"
#: ISO 286 tabulates sizes up to 3150 mm; a length outside (0, 3150] keeps the general one.
_ISO_286_RANGE = (0.0, 3150.0)


def tolerance_for(kind: str, value: float, function_class: str | None,
                  internal: bool | None = None) -> Tolerance | None:
    """The individual tolerance of a size of ``kind`` and ``value`` (mm) serving a surface
    of ``function_class``, or None for the general tolerance. ``internal`` tells a bore
    (True) from a shaft (False) for a diameter."""
    if not _ISO_286_RANGE[0] < value <= _ISO_286_RANGE[1] or kind == "angle":
        return None
    if function_class == HARD_INTERFACE:
        if kind == "diameter" and internal is not None:
            return Tolerance.of_fit(HOLE_FIT if internal else SHAFT_FIT, value)
        return Tolerance.plus_minus(round(standard_tolerance(_HARD_GRADE, value) / 2, 4))
    if function_class == SOFT_INTERFACE:
        return Tolerance.plus_minus(round(standard_tolerance(_SOFT_GRADE, value) / 2, 3))
    return None
