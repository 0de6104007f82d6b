"""Centres set out by a radius and an angle from another (thesis 10.1, Fig. 10.1: "the
centre of A2 is set out as a radius and angle from the centre of A1").

Two centres of arcs or holes about parallel axes whose offset is oblique are located
polar when that is how the part was designed: the distance between them is a round
value (to 0.01 mm) and its angle from a principal direction a whole degree, while in
the principal directions the offset is not round (25.981 = 30 cos 30°). The draughtsman
then states the distance along the line of centres and the angle, and the second
centre's Levels follow from the first's (one strut of each direction's chain).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..features.measures import AngleMeasure, LinearMeasure
from ..geometry import canonical_direction, unit
from ..model.brep import BRepModel, SurfaceKind

__all__ = ["PolarOffset", "polar_offsets", "is_round"]

#: A designed distance is a whole hundredth of a mm, a designed angle a whole degree,
#: each within a rounding of the model's coordinates; an offset that is no whole
#: twentieth of a mm was computed, not typed.
_DISTANCE_STEP_MM, _ANGLE_STEP_DEG, _TYPED_STEP_MM = 0.01, 1.0, 0.05
_SLACK = 1e-4


@dataclass(frozen=True)
class PolarOffset:
    """The second centre set out from the first: along ``line`` (distance) at ``angle``
    from the principal direction ``reference``, both about the axis direction ``axis``;
    the faces of each centre's surfaces."""

    first: tuple[float, float, float]
    second: tuple[float, float, float]
    axis: tuple[float, float, float]
    reference: tuple[float, float, float]
    distance: float
    angle_deg: float
    first_faces: tuple[str, ...]
    second_faces: tuple[str, ...]

    @property
    def line(self) -> LinearMeasure:
        return LinearMeasure(tuple(unit(np.subtract(self.second, self.first))),
                             (self.first, self.second))

    @property
    def angle(self) -> AngleMeasure:
        start = np.asarray(self.first, dtype=float)
        along = start + self.distance * np.asarray(self.reference, dtype=float)
        return AngleMeasure(((self.first, tuple(map(float, along))), (self.first, self.second)),
                            self.angle_deg)


def is_round(value: float, step: float) -> bool:
    """Whether ``value`` is a whole multiple of ``step``, within a rounding of the
    model's coordinates: what a designer types, not what a construction gives."""
    return abs(value - round(value / step) * step) <= _SLACK


def _centres(model: BRepModel, excluded: set[str]) -> list[tuple[np.ndarray, np.ndarray, tuple]]:
    """(centre, axis, faces) of each surface of revolution about its own axis line, the
    centre at a circular edge of it; faces in ``excluded`` (blends, pattern members)
    left out."""
    found: dict[tuple, list] = {}
    for face in model.faces:
        if face.kind is not SurfaceKind.CYLINDER or face.id in excluded:
            continue
        axis = canonical_direction(unit(face.surface.axis))
        origin = np.asarray(face.surface.origin, dtype=float)
        foot = origin - float(origin @ axis) * axis
        found.setdefault((tuple(np.round(axis, 6)), tuple(np.round(foot, 4))), []).append(face)
    centres = []
    for (axis, _), faces in found.items():
        points = [model.edge(e).centre for f in faces for e in f.edge_ids()
                  if model.edge(e).centre is not None and not model.edge(e).degenerate]
        if points:
            centres.append((np.unique(np.round(np.asarray(points, dtype=float), 9), axis=0),
                            np.asarray(axis), tuple(sorted(f.id for f in faces))))
    return centres


def _in_one_plane(first: np.ndarray, second: np.ndarray, axis: np.ndarray):
    """A centre of each at one height along the axis (on one face of the part), so the
    distance between them is seen true in the view along it; None when there is none."""
    for p in first[np.argsort(-(first @ axis))]:
        level = np.abs(second @ axis - float(p @ axis)) <= _SLACK
        if level.any():
            return p, second[np.argmax(level)]
    return None


def polar_offsets(model: BRepModel, directions, excluded: set[str]) -> list[PolarOffset]:
    """The pairs of centres set out polar (module docstring), from a centre with a hole
    on it, else the larger surface's; each centre second in one pair at most."""
    centres = _centres(model, excluded)
    area = {faces: sum(model.face(f).area for f in faces) for _, _, faces in centres}
    holed = {faces for _, _, faces in centres if any(model.face(f).convex is False
                                                    for f in faces)}
    # A centre with a hole on it is where the others are set out from (Fig. 10.1's A1).
    centres.sort(key=lambda c: (c[2] not in holed, -area[c[2]]))
    taken: set[tuple] = set()
    found = []
    for i, (first_points, axis, first_faces) in enumerate(centres):
        in_plane = [d for d in directions if abs(float(np.dot(d, axis))) < 1e-6]
        for second_points, other_axis, second_faces in centres[i + 1:]:
            if second_faces in taken or abs(float(np.dot(axis, other_axis))) < 1 - 1e-9:
                continue
            pair = _in_one_plane(first_points, second_points, axis)
            if pair is None:
                continue
            first, second = pair
            offset = second - first
            distance = float(np.linalg.norm(offset))
            parts = [float(offset @ d) for d in in_plane]
            if distance < 1e-6 or len(parts) != 2 or not is_round(distance, _DISTANCE_STEP_MM) \
                    or all(is_round(abs(p), _TYPED_STEP_MM) for p in parts):
                continue
            reference = in_plane[0] if abs(parts[0]) >= abs(parts[1]) else in_plane[1]
            reference = reference * math.copysign(1.0, float(offset @ reference))
            angle = math.degrees(math.acos(max(-1.0, min(1.0, float(offset @ reference)
                                                         / distance))))
            if not is_round(angle, _ANGLE_STEP_DEG):
                continue
            taken.add(second_faces)
            found.append(PolarOffset(tuple(map(float, first)), tuple(map(float, second)),
                                     tuple(map(float, axis)), tuple(map(float, reference)),
                                     round(distance, 6), round(angle, 6), first_faces,
                                     second_faces))
    return found
