"""What a view shows as points a dimension can end at: the ends of its visible lines and
arcs and its arcs' centres (its vertices, as TechDraw has them), and the same of its
hidden lines. A dimension is drawn to visible points where a view has them, to hidden
detail only where no view shows the point visible (9.3; Algorithm G, 8.4, keeps the
hidden detail a dimension needs)."""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from ..drawing.primitives import Arc, Ellipse, Line, LineKind, Polyline

__all__ = ["ShownPoints", "shown_points", "MATCH_MM"]

#: How near (view mm at 1:1) a projected model point must fall to a view's point to be it.
MATCH_MM = 1e-3


@dataclass(frozen=True)
class ShownPoints:
    """A view's visible and hidden points, n x 2 in view coordinates."""

    visible: np.ndarray
    hidden: np.ndarray

    def visibility(self, point: np.ndarray) -> int:
        """2 when ``point`` (view coordinates) is a visible point, 1 a hidden one, else 0."""
        for score, points in ((2, self.visible), (1, self.hidden)):
            if len(points) and float(np.min(np.linalg.norm(points - point, axis=1))) <= MATCH_MM:
                return score
        return 0


def _points_of(curve) -> list[tuple[float, float]]:
    if isinstance(curve, Line):
        return [curve.start, curve.end]
    if isinstance(curve, Arc):
        ends = [] if curve.is_full else [curve.point_at(curve.start_deg),
                                         curve.point_at(curve.end_deg)]
        return [curve.centre] + ends
    if isinstance(curve, Ellipse):
        return [curve.centre]
    if isinstance(curve, Polyline):
        return [curve.points[0], curve.points[-1]]
    return []


def shown_points(curves: Iterable) -> ShownPoints:
    """The points of a view's curves, visible ones apart from hidden ones."""
    visible, hidden = [], []
    for curve in curves:
        kind = getattr(curve, "kind", None)
        if kind is LineKind.VISIBLE:
            visible += _points_of(curve)
        elif kind is LineKind.HIDDEN:
            hidden += _points_of(curve)
    return ShownPoints(np.array(visible, dtype=float).reshape(-1, 2),
                       np.array(hidden, dtype=float).reshape(-1, 2))
