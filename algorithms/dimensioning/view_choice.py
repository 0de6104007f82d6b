"""The view a dimension is drawn on (10.2-10.4, 9.3): the one where what it measures is
seen in its true shape, never foreshortened nor on an ellipse, and visible there rather
than hidden where another view shows it.

- a linear measure along a model direction: a view square to the direction (it is seen
  true length there); of those, the one that shows its ends best: a hole's centre as the
  centre of its circle (the view along the hole's axis) counts most, a view looking
  into the hole's entry more than one seeing it from behind;
- a circle's diameter or radius: the view along its axis (a circle in true shape), or for
  a turned diameter the view across its axis (ISO 129-1 dimensions a shaft's diameters
  on its length, with the symbol Ø), whichever the item asks for first;
- an angle: a view square to both its lines.

An exterior view goes before a section, whose cut may take away what is measured; ties
go to the earlier view in drawing order (the front view first).
"""
from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from ..drawing.primitives import ViewKind
from ..drawing.views import ViewSpec
from ..geometry import unit

__all__ = ["ALONG", "ACROSS", "view_square_to", "view_along", "view_square_to_lines"]

#: Cosine beyond which two directions are one, and below which (absolute) they are square.
_PARALLEL = 1.0 - 1e-6
_SQUARE = 1e-6
ALONG, ACROSS = "along", "across"


def _score_ends(spec: ViewSpec, axes: Sequence[tuple]) -> float:
    """How well ``spec`` shows the axes at a measure's ends: 2 for each it looks into
    (the axis points from the viewer into the part; a view's direction points towards
    the viewer), 1 for each it sees from behind."""
    direction = np.asarray(spec.direction, dtype=float)
    score = 0.0
    for axis in axes:
        cosine = float(direction @ unit(axis))
        if cosine < -_PARALLEL:
            score += 2.0
        elif cosine > _PARALLEL:
            score += 1.0
    return score


def view_square_to(specs: Sequence[ViewSpec], direction, end_axes: Sequence[tuple] = ()
                   ) -> ViewSpec | None:
    """The view showing a length along ``direction`` true, best showing the axes of the
    holes at its ends (``end_axes``), or None when no view is square to it."""
    d = unit(direction)
    candidates = [(i, s) for i, s in enumerate(specs)
                  if abs(float(np.asarray(s.direction, dtype=float) @ d)) < _SQUARE]
    if not candidates:
        return None
    return max(candidates, key=lambda c: (_score_ends(c[1], end_axes), -c[0]))[1]


def view_along(specs: Sequence[ViewSpec], axis, prefer: Sequence[str] = (ALONG, ACROSS),
               entry_axis=None, shows: Callable[[ViewSpec], int] | None = None
               ) -> tuple[ViewSpec | None, str | None]:
    """The view for a circle about ``axis``: in the order of ``prefer``, a view looking
    along it (the one that ``shows`` its centre best, 2 visible, 1 hidden: a section may
    have cut the circle away; then the one looking into ``entry_axis``, a hole's entry)
    or across it; (None, None) when neither exists."""
    a = unit(axis)
    looks_in = unit(entry_axis) if entry_axis is not None else a
    for how in prefer:
        if how == ALONG:
            along = [(i, s) for i, s in enumerate(specs)
                     if abs(float(np.asarray(s.direction, dtype=float) @ a)) > _PARALLEL]
            if along:
                return max(along, key=lambda c: (shows(c[1]) if shows else 0,
                                                 c[1].kind is not ViewKind.SECTION,
                                                 -float(np.asarray(c[1].direction) @ looks_in),
                                                 -c[0]))[1], ALONG
        else:
            across = view_square_to(specs, a)
            if across is not None:
                return across, ACROSS
    return None, None


def view_square_to_lines(specs: Sequence[ViewSpec], lines) -> ViewSpec | None:
    """The first view square to both lines (each two model points) of an angle, an
    exterior one before a section (whose cut may leave the lines out)."""
    directions = [unit(np.subtract(b, a)) for a, b in lines]
    square = [spec for spec in specs
              if all(abs(float(np.asarray(spec.direction, dtype=float) @ v)) < _SQUARE
                     for v in directions)]
    return min(square, key=lambda s: s.kind is ViewKind.SECTION, default=None)
