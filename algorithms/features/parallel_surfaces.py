"""Surfaces normal to a direction: the plane faces and whole surfaces of revolution.

The thesis reads a part by its sets of parallel surfaces (6.4.1, Table 6.4): the plane
faces whose normal lies along a line of directions, and the surfaces of revolution whose
axis does, as the conical surfaces 8 and 12 of Fig. 6.2 belong to the set of plane 9. Of
the planes normal to a viewing direction, those turned towards the viewer are the normal
surfaces that Algorithms B and D weigh (6.4.2, 7.3.2), each at its relative distance
r = (x - x_min)/(x_max - x_min) from the viewer (6.4). View selection, sectioning and
dimensioning all ask these questions of the model; this module answers them once.
"""
from __future__ import annotations

import math

import numpy as np

from ..geometry import any_perpendicular, canonical_direction, unit
from ..model.brep import BRepModel, Face, SurfaceKind

__all__ = ["ANGLE_TOLERANCE_DEG", "plane_faces", "whole_surfaces", "goes_round",
           "normal_planes", "relative_distances"]

#: Directions within this angle are one direction; faces within it are normal or parallel.
#: A draughtsman's angle, not the model's: a face 0.5 degrees off square still reads as
#: normal to the view and is drawn in near true shape.
ANGLE_TOLERANCE_DEG = 0.5

_COS_TOL = math.cos(math.radians(ANGLE_TOLERANCE_DEG))
_AXIAL = (SurfaceKind.CYLINDER, SurfaceKind.CONE)
#: Angle bins by which a surface of revolution is found to go all the way round.
_TURN_BINS = 36


def plane_faces(model: BRepModel) -> list[Face]:
    """The model's plane faces, in the model's order."""
    return [f for f in model.faces if f.kind is SurfaceKind.PLANE]


def whole_surfaces(model: BRepModel) -> list[tuple[np.ndarray, tuple[str, ...]]]:
    """Cylinders and cones that go all the way round their axis, as (axis, faces): a
    kernel may split one hole into two half faces. A part-turn face (a fillet, a slot's
    rounded end) is left out: a view along its axis shows no circle in true shape (6.4:
    a surface of revolution joins the set of its axis)."""
    surfaces: dict[tuple, list] = {}
    for face in model.faces:
        if face.kind not in _AXIAL:
            continue
        axis = canonical_direction(unit(face.surface.axis))
        origin = np.asarray(face.surface.origin, dtype=float)
        foot = origin - np.dot(origin, axis) * axis      # the axis line, by its nearest point
        key = (face.kind, tuple(np.round(axis, 6)), tuple(np.round(foot, 4)),
               round(face.surface.radius, 4), round(face.surface.semi_angle, 6))
        surfaces.setdefault(key, []).append(face)
    return [(np.asarray(axis), tuple(f.id for f in faces))
            for (_, axis, _, _, _), faces in surfaces.items()
            if goes_round(model, faces, np.asarray(axis))]


def goes_round(model: BRepModel, faces, axis) -> bool:
    """Whether the faces of one surface of revolution about ``axis`` (a unit vector) go
    all the way round it: their edges reach all but two of the :data:`_TURN_BINS`
    sectors about the axis."""
    e1 = any_perpendicular(axis)
    e2 = np.cross(axis, e1)
    points = np.concatenate([model.edge(e).points for f in faces for e in f.edge_ids()])
    offsets = points - np.asarray(faces[0].surface.origin, dtype=float)
    angles = np.arctan2(offsets @ e2, offsets @ e1)
    turned = np.unique(np.floor((angles + math.pi) / (2 * math.pi) * _TURN_BINS)).size
    return turned >= _TURN_BINS - 2


def relative_distances(model: BRepModel, direction) -> dict[str, float]:
    """6.4: each plane face's relative distance r = (x - x_min)/(x_max - x_min) from the
    viewer along the arrow: 0 for the nearest (wholly visible when turned to the viewer),
    1 for the farthest."""
    d = unit(direction)
    depths = np.concatenate([e.points @ d for e in model.edges])
    near, far = float(depths.max()), float(depths.min())
    span = max(near - far, 1e-12)
    return {f.id: (near - float(np.dot(f.normal_point, d))) / span for f in plane_faces(model)}


def normal_planes(model: BRepModel, direction) -> tuple[list[str], list[str]]:
    """The plane faces normal to the arrow (6.4.2, 7.3.2): (turned towards its viewer,
    turned away), within :data:`ANGLE_TOLERANCE_DEG`."""
    d = unit(direction)
    towards, away = [], []
    for face in plane_faces(model):
        c = float(np.dot(face.normal, d))
        if c > _COS_TOL:
            towards.append(face.id)
        elif c < -_COS_TOL:
            away.append(face.id)
    return towards, away
