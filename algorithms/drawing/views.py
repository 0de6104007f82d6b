"""View specifications: a viewing direction with its frame, and the standard set.

A view looks along ``-direction``: ``direction`` points from the object towards the
viewer, as TechDraw's ``Direction`` does. ``right`` and ``up`` complete a right-handed
frame (``right x up = direction``), so a model point ``p`` lands at ``(p.right, p.up)``
in view coordinates.

Until view selection (thesis chapter 6, Algorithms A-C) chooses the views, the drawing
uses the fixed standard arrangement of ISO 5456-2: front view, plan, and the end view
placed to the right of the front view (seen from the left in first-angle projection, from
the right in third-angle), plus an isometric pictorial view.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import unit
from ..standards import format_scale
from .primitives import Projection, ViewKind

__all__ = ["ViewSpec", "view_frame", "view_spec", "standard_views", "ISOMETRIC_DIRECTION",
           "section_title", "view_title"]

Vector3 = tuple[float, float, float]

#: The isometric pictorial looks from front-right-top.
ISOMETRIC_DIRECTION: Vector3 = (1.0, -1.0, 1.0)


@dataclass(frozen=True)
class ViewSpec:
    """A view to draw: name, kind, unit ``direction``, ``right``, ``up``.

    ``cell`` is the view's place in the orthographic arrangement, (column, row) with the
    front view at (0, 0), columns to the right and rows upwards; ``None`` for views placed
    freely (pictorial views).
    """

    name: str
    kind: ViewKind
    direction: Vector3
    right: Vector3
    up: Vector3
    cell: tuple[int, int] | None = None

    def project(self, points: np.ndarray) -> np.ndarray:
        """Model points (n x 3) to view coordinates (n x 2)."""
        basis = np.array([self.right, self.up], dtype=float).T
        return np.asarray(points, dtype=float) @ basis

    def depth(self, points: np.ndarray) -> np.ndarray:
        """Distance towards the viewer of model points (n,): larger is nearer."""
        return np.asarray(points, dtype=float) @ np.asarray(self.direction, dtype=float)


def view_frame(direction, up_hint=(0.0, 0.0, 1.0)) -> tuple[Vector3, Vector3, Vector3]:
    """Unit (direction, right, up) for looking along ``-direction`` with ``up_hint`` up.

    The up vector is ``up_hint`` made perpendicular to the direction; when they are
    parallel (a plan view with Z up), +Y of the model is taken as up instead, the
    usual convention for plans.
    """
    d = unit(direction)
    if not d.any():
        raise ValueError("a view direction must not be the zero vector")
    hint = np.asarray(up_hint, dtype=float)
    if np.linalg.norm(np.cross(d, hint)) < 1e-9:
        hint = np.array([0.0, 1.0, 0.0]) if abs(d[1]) < 0.9 else np.array([0.0, 0.0, 1.0])
    up = unit(hint - np.dot(hint, d) * d)
    right = np.cross(up, d)
    return tuple(map(float, d)), tuple(map(float, right)), tuple(map(float, up))


def view_spec(name: str, kind: ViewKind, direction, cell=None,
              up_hint=(0.0, 0.0, 1.0)) -> ViewSpec:
    """A view looking along ``-direction`` with ``up_hint`` up (see :func:`view_frame`)."""
    d, right, up = view_frame(direction, up_hint)
    return ViewSpec(name, kind, d, right, up, cell)


def standard_views(projection: Projection, pictorial: bool = True) -> list[ViewSpec]:
    """The fixed standard set: front, plan, end view and optionally an isometric.

    First angle (ISO 5456-2 method E): plan below the front view, view from the left on
    its right. Third angle (method A): plan above, view from the right on the right.
    """
    plan_row = -1 if projection is Projection.FIRST_ANGLE else 1
    side = (-1.0, 0.0, 0.0) if projection is Projection.FIRST_ANGLE else (1.0, 0.0, 0.0)
    side_name = "Left" if projection is Projection.FIRST_ANGLE else "Right"
    specs = [
        view_spec("Front", ViewKind.EXTERIOR, (0.0, -1.0, 0.0), (0, 0)),
        view_spec("Top", ViewKind.EXTERIOR, (0.0, 0.0, 1.0), (0, plan_row), up_hint=(0.0, 1.0, 0.0)),
        view_spec(side_name, ViewKind.EXTERIOR, side, (1, 0)),
    ]
    if pictorial:
        specs.append(view_spec("Isometric", ViewKind.PICTORIAL, ISOMETRIC_DIRECTION))
    return specs


def section_title(letter: str) -> str:
    """A sectional view's title (ISO 128-44): "SECTION A-A"."""
    return f"SECTION {letter}-{letter}"


def view_title(title: str, scale: float, sheet_scale: float) -> str:
    """``title`` with the view's scale after it when that is not the sheet's (ISO 5455):
    "SECTION A-A (1:2)"."""
    return title if scale == sheet_scale else f"{title} ({format_scale(scale)})"
