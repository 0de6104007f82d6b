"""What a dimension measures, in model terms (mm, model coordinates), for any writer,
and a form feature as the sizes it states.

A feature states its sizes as these measures; the dimensioning scheme states locations
with them; the sheet draws them through a view's projection and TechDraw finds the view's
own vertices and edges for them, so that its ``getRawValue()`` measures the same thing.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["LinearMeasure", "CircleMeasure", "AngleMeasure", "Measure", "SizeParameter",
           "FormFeature"]

Vector3 = tuple[float, float, float]


@dataclass(frozen=True)
class LinearMeasure:
    """The distance of two model points along a unit model ``axis``: ``points[0]`` lies
    at the first end (a datum, a level), ``points[1]`` at the second. The points are
    vertices or circle centres of the model, so a view shows them as its own vertices."""

    axis: Vector3
    points: tuple[Vector3, Vector3]

    @property
    def value(self) -> float:
        a, b = (np.asarray(p, dtype=float) for p in self.points)
        return abs(float((b - a) @ np.asarray(self.axis, dtype=float)))

    def positions(self) -> tuple[float, float]:
        """Where the two ends lie along the axis, model mm."""
        axis = np.asarray(self.axis, dtype=float)
        return tuple(float(np.asarray(p, dtype=float) @ axis) for p in self.points)


@dataclass(frozen=True)
class CircleMeasure:
    """A circle or arc of ``radius`` about ``centre`` in the plane square to ``axis``."""

    centre: Vector3
    axis: Vector3
    radius: float


@dataclass(frozen=True)
class AngleMeasure:
    """The angle between two straight model edges, each by two points on it, seen in a
    view square to both (``value`` in degrees, the one the drawing states)."""

    lines: tuple[tuple[Vector3, Vector3], tuple[Vector3, Vector3]]
    value: float


Measure = LinearMeasure | CircleMeasure | AngleMeasure


@dataclass(frozen=True)
class SizeParameter:
    """One size of a feature: ``name`` ("width", "depth", "length", "diameter",
    "radius", "angle", "chamfer"), ``kind`` the dimension's kind ("linear", "diameter",
    "radius", "angle"), ``value`` (mm or degrees) and what it measures."""

    name: str
    kind: str
    value: float
    measure: Measure


@dataclass(frozen=True)
class FormFeature:
    """A recognised feature: ``kind`` a code ("slot", "pocket", "step", "boss",
    "turned_diameter", "keyway", "chamfer", "fillet", "round"), the faces it was read
    from, its sizes, and ``signature``: features of one signature are the same feature
    repeated (one callout "4× R3")."""

    kind: str
    faces: tuple[str, ...]
    sizes: tuple[SizeParameter, ...]
    signature: tuple
