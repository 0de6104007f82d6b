"""Hole patterns: holes of one signature with parallel axes, as draughtsmen group them.

A repeated feature is noted once (thesis 11.4-11.5: "4x dia 6 EQ SP"), and where the
repetition has an order its layout is dimensioned instead of each hole: a rectangular
grid by its rows, columns and two pitches, a pitch circle by its count, diameter (PCD)
and start angle (ISO 129-1's equally spaced features, "EQS"), a pair by the plane of the
part it is mirrored about. Holes of one signature with no such order are "n x the same".

The holes are read by their signature, axis and entry point only (any record with
``signature``, ``axis``, ``entry_point`` and ``faces``); their entry points are taken in
the plane square to their axis, so holes entered at different heights still line up.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..geometry import canonical_direction, distance_to_line, parallel, unit
from ..model.brep import BRepModel
from .parallel_surfaces import whole_surfaces

__all__ = [
    "POSITION_SLACK",
    "SPACING_SLACK_DEG",
    "Grid",
    "HolePattern",
    "MirrorPlane",
    "PitchCircle",
    "hole_patterns",
]

#: Two hole positions, pitches or radii within this many mm are one: below the 0.01 mm
#: the finest drawing states, above any rounding of a modelled position.
POSITION_SLACK = 0.005
#: Angles between the holes of a pitch circle within this many degrees are equal (the
#: "EQ SP" of 11.5): a hundredth of a degree is 0.005 mm at a PCD of 60.
SPACING_SLACK_DEG = 0.01


@dataclass(frozen=True)
class Grid:
    """Rows x columns; ``column_direction`` runs along a row (the columns' pitch), the
    rows' pitch is square to it in the holes' plane (0 for a single row)."""

    rows: int
    columns: int
    column_pitch: float
    row_pitch: float
    column_direction: tuple[float, float, float]


@dataclass(frozen=True)
class PitchCircle:
    """Holes on a circle: its centre and diameter (PCD), whether equally spaced, and the
    first hole's angle from ``reference`` about the axis, right-handed."""

    centre: tuple[float, float, float]
    diameter: float
    equally_spaced: bool
    start_angle_deg: float
    reference: tuple[float, float, float]


@dataclass(frozen=True)
class MirrorPlane:
    """The plane of the part (a mid-plane of its box) the pair is mirrored about."""

    point: tuple[float, float, float]
    normal: tuple[float, float, float]


@dataclass(frozen=True)
class HolePattern:
    """Holes of one signature: ``kind`` "grid", "pitch_circle", "mirrored_pair" or
    "same" (n x the same, no order), with its ``layout`` (None for "same")."""

    kind: str
    holes: tuple[Any, ...]
    axis: tuple[float, float, float]
    layout: Grid | PitchCircle | MirrorPlane | None

    @property
    def count(self) -> int:
        return len(self.holes)

    @property
    def faces(self) -> tuple[str, ...]:
        return tuple(sorted({f for hole in self.holes for f in hole.faces}))


def hole_patterns(model: BRepModel, holes) -> tuple[HolePattern, ...]:
    """The patterns of ``holes``: those of one signature (which includes their axis
    line's direction, so their axes are parallel), two or more, each read as a pitch
    circle about a surface of revolution's axis when equally spaced (a flange's bolt
    circle), else a rectangular grid, else a pitch circle, else a pair mirrored about a
    mid-plane of the part, else "same"."""
    groups: dict[tuple, list] = {}
    for hole in holes:
        groups.setdefault(hole.signature, []).append(hole)
    return tuple(_pattern(model, members) for members in groups.values() if len(members) > 1)


def _pattern(model: BRepModel, members: list) -> HolePattern:
    axis = canonical_direction(unit(members[0].axis))
    reference = _reference(axis)
    points = np.array([m.entry_point for m in members], dtype=float)
    points = points - np.outer(points @ axis, axis)     # into the plane through the origin
    circle = _pitch_circle(points, axis, reference) if len(members) > 2 else None
    if circle and circle.equally_spaced and _on_an_axis(model, circle.centre, axis):
        return HolePattern("pitch_circle", tuple(members), tuple(axis), circle)
    grid = _grid(points, axis, reference) if len(members) > 2 else None
    if grid:
        return HolePattern("grid", tuple(members), tuple(axis), grid)
    if circle:
        return HolePattern("pitch_circle", tuple(members), tuple(axis), circle)
    mirror = _mirror_plane(model, points) if len(members) == 2 else None
    if mirror:
        return HolePattern("mirrored_pair", tuple(members), tuple(axis), mirror)
    return HolePattern("same", tuple(members), tuple(axis), None)


def _reference(axis: np.ndarray) -> np.ndarray:
    """The model axis most square to ``axis``, made square: angles and rows are read
    from it, so a plate's grid runs along X and its circles start from X."""
    candidates = np.eye(3)
    best = candidates[int(np.argmin(np.abs(candidates @ axis)))]
    return unit(best - np.dot(best, axis) * axis)


def _clusters(values: np.ndarray) -> np.ndarray:
    """The distinct values, ascending, values within :data:`POSITION_SLACK` one."""
    distinct: list[float] = []
    for value in np.sort(values):
        if not distinct or value - distinct[-1] > POSITION_SLACK:
            distinct.append(float(value))
    return np.array(distinct)


def _even_pitch(levels: np.ndarray) -> float | None:
    """The pitch of equally spaced levels (0 for one level), None when uneven."""
    if len(levels) == 1:
        return 0.0
    gaps = np.diff(levels)
    return float(gaps.mean()) if np.ptp(gaps) <= POSITION_SLACK else None


def _grid(points: np.ndarray, axis: np.ndarray, reference: np.ndarray) -> Grid | None:
    """A full rectangular grid with even pitches, tried along the reference direction
    first and then along each direction from the first hole to another."""
    directions = [reference] + [unit(p - points[0]) for p in points[1:]]
    for along in directions:
        across = np.cross(axis, along)
        columns, rows = _clusters(points @ along), _clusters(points @ across)
        cells = {(int(np.argmin(np.abs(columns - p @ along))),
                  int(np.argmin(np.abs(rows - p @ across)))) for p in points}
        if len(columns) * len(rows) != len(points) or len(cells) != len(points):
            continue
        column_pitch, row_pitch = _even_pitch(columns), _even_pitch(rows)
        if column_pitch is not None and row_pitch is not None:
            return Grid(len(rows), len(columns), column_pitch, row_pitch,
                        tuple(map(float, along)))
    return None


def _pitch_circle(points: np.ndarray, axis: np.ndarray,
                  reference: np.ndarray) -> PitchCircle | None:
    """The circle through all the points (least squares, then every point within
    :data:`POSITION_SLACK` of it), or None."""
    across = np.cross(axis, reference)
    xy = np.column_stack([points @ reference, points @ across])
    system = np.column_stack([2.0 * xy, np.ones(len(xy))])
    (cx, cy, c), *_ = np.linalg.lstsq(system, (xy ** 2).sum(axis=1), rcond=None)
    radius = math.sqrt(max(c + cx * cx + cy * cy, 0.0))
    offsets = xy - (cx, cy)
    if radius <= POSITION_SLACK or np.ptp(np.hypot(*offsets.T)) > POSITION_SLACK:
        return None
    # Rounded first, so that a hole a rounding error below the reference starts at 0, not 360.
    angles = np.sort(np.round(np.degrees(np.arctan2(offsets[:, 1], offsets[:, 0])), 9) % 360.0)
    gaps = np.diff(np.append(angles, angles[0] + 360.0))
    centre = cx * reference + cy * across
    return PitchCircle(tuple(map(float, centre)), 2.0 * radius,
                       bool(np.ptp(gaps) <= SPACING_SLACK_DEG), float(angles[0]),
                       tuple(map(float, reference)))


def _on_an_axis(model: BRepModel, centre: tuple, axis: np.ndarray) -> bool:
    """Whether a surface of revolution of the part (a bore, a boss) has its axis
    through ``centre`` along ``axis``."""
    for line, face_ids in whole_surfaces(model):
        origin = model.face(face_ids[0]).surface.origin
        if parallel(line, axis, model.tolerances.angular) and distance_to_line(
                centre, origin, line) <= max(POSITION_SLACK, model.tolerances.linear):
            return True
    return False


def _mirror_plane(model: BRepModel, points: np.ndarray) -> MirrorPlane | None:
    """The mid-plane of the part's box the two holes are mirrored about, if any: its
    normal along a model axis, joining the holes, and through their midpoint."""
    normal = unit(points[1] - points[0])
    low, high = (np.asarray(c) for c in model.bounding_box())
    for k, model_axis in enumerate(np.eye(3)):
        if not parallel(normal, model_axis, model.tolerances.angular):
            continue
        middle = (points[0][k] + points[1][k]) / 2.0
        if abs(middle - (low[k] + high[k]) / 2.0) <= POSITION_SLACK:
            point = (low + high) / 2.0
            return MirrorPlane(tuple(map(float, point)), tuple(map(float, model_axis)))
    return None
