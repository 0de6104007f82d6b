"""Bores: the holes of a part, each the concave surfaces of revolution about one axis line.

The thesis's interior surfaces (7.1) are what a section is drawn for, and its future work
asks for hole notes and repeated features as one callout (11.4-11.5: "4x dia 6 EQ SP").
A bore is recognised here once, for all that read it: Algorithm D weighs the bores seen
side-on whose profile is more than a plain hole (7.2's P2 and P5, ADR 0006), Algorithm E
counts them as the hard interfaces a cut leaves (7.4), and dimensioning will note them.
Bores of one pattern share a :attr:`Bore.shape`, so a pattern is shown and dimensioned
through one of its twins (:func:`twins_shown`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry import parallel
from ..model.brep import BRepModel, SurfaceKind
from .parallel_surfaces import whole_surfaces

__all__ = ["AXIS_LINE_SLACK", "SQUARE_END_ANGLE", "Bore", "bores", "twins_shown"]

#: How far apart the feet of two axis lines may lie and the lines still be one, mm, at the
#: least: :func:`whole_surfaces` keys the surfaces' axis lines to four decimals.
AXIS_LINE_SLACK = 1e-4
#: A plane meeting a bore within this angle of square to its axis (1 - cos = 1e-6, about
#: 0.08 degrees), at the least, is square to it: the slack the test has always had, well
#: above the 1e-6 rad to which the axes of :func:`whole_surfaces` (six decimals) are good.
SQUARE_END_ANGLE = math.acos(1.0 - 1e-6)


@dataclass(frozen=True)
class Bore:
    """A bore: the whole concave cylinders and cones about one axis line (7.1's interior
    surfaces). ``plain`` when it is one cylinder from one outside plane face to another,
    square to it: a plain hole, which its circle and "THRU" dimension in the view along
    its axis; anything else has a profile (steps, cones, a bottom, a crossing) that only a
    view across the axis can dimension."""

    axis: tuple[float, float, float]
    point: tuple[float, float, float]
    faces: tuple[str, ...]
    plain: bool
    profile: str
    #: The bore's shape whatever its place: its surfaces' kinds, radii and lengths along
    #: the axis, in order along it. Bores of one pattern (4 x the same counterbore) share it.
    shape: tuple = ()

    def as_dict(self) -> dict:
        return {"axis": [round(c, 6) for c in self.axis],
                "point": [round(c, 6) for c in self.point], "faces": list(self.faces),
                "plain": self.plain, "profile": self.profile}


def twins_shown(found: list[Bore], shown) -> set[tuple]:
    """The shapes of the bores whose faces are all in ``shown``: a bore of one of these
    shapes is dimensioned through its twin (a pattern is dimensioned once, "4 x ...")."""
    return {b.shape for b in found if set(b.faces) <= set(shown)}


def bores(model: BRepModel) -> list[Bore]:
    """The model's bores, grouping its whole concave surfaces of revolution by axis line:
    one axis line when the (canonical, rounded) axes of :func:`whole_surfaces` agree
    within the model's angular tolerance, component by component, and the lines' feet
    within :data:`AXIS_LINE_SLACK` or the model's linear tolerance if that is coarser."""
    tolerances = model.tolerances
    slack = max(AXIS_LINE_SLACK, tolerances.linear)
    groups: dict[tuple, list] = {}
    for axis, face_ids in whole_surfaces(model):
        faces = [model.face(f) for f in face_ids]
        if any(f.convex is not False for f in faces):
            continue
        origin = np.asarray(faces[0].surface.origin, dtype=float)
        foot = origin - np.dot(origin, axis) * axis
        key = next((k for k in groups if np.allclose(k[0], axis, atol=tolerances.angular)
                    and np.allclose(k[1], foot, atol=slack)), (tuple(axis), tuple(foot)))
        groups.setdefault(key, []).extend(faces)
    return [_bore(model, np.asarray(axis), np.asarray(foot), faces)
            for (axis, foot), faces in groups.items()]


def _bore(model: BRepModel, axis: np.ndarray, foot: np.ndarray, faces: list) -> Bore:
    ids = {f.id for f in faces}
    surfaces = {(f.kind, round(f.surface.radius, 4), round(f.surface.semi_angle, 6))
                for f in faces}
    neighbours = {n for f in faces for e in f.edge_ids() for n in model.faces_of_edge(e)} - ids
    if len(surfaces) > 1:
        profile = f"{len(surfaces)} surfaces (steps or cones)"
    elif next(iter(surfaces))[0] is not SurfaceKind.CYLINDER:
        profile = "a cone"
    else:
        profile = _plain_ends(model, axis, ids, neighbours)
    return Bore(tuple(map(float, axis)), tuple(map(float, foot)), tuple(sorted(ids)),
                profile == "plain", profile, _bore_shape(model, axis, faces))


def _bore_shape(model: BRepModel, axis: np.ndarray, faces: list) -> tuple:
    """:attr:`Bore.shape`: per surface (kind, radius, semi-angle, length along the axis),
    in order along the axis, to 1e-3 mm."""
    rows = []
    for face in faces:
        along = np.concatenate([model.edge(e).points for e in face.edge_ids()]) @ axis
        rows.append((float(along.min()), face.kind.value, round(face.surface.radius, 3),
                     round(face.surface.semi_angle, 4), round(float(np.ptp(along)), 3)))
    rows.sort()
    return tuple(row[1:] for row in rows)


def _plain_ends(model: BRepModel, axis: np.ndarray, ids: set, neighbours: set) -> str:
    """"plain" when every face the cylinder meets is an outside plane square to it (within
    :data:`SQUARE_END_ANGLE`, or the model's angular tolerance if coarser; one with edges
    of its own, not the disc at the bottom of a blind hole), else why not."""
    square = max(SQUARE_END_ANGLE, model.tolerances.angular)
    for face_id in sorted(neighbours):
        face = model.face(face_id)
        if face.kind is not SurfaceKind.PLANE or not parallel(face.normal, axis, square):
            return f"meets {face_id}, a {face.kind.value} (a crossing or a fillet)"
        if all(set(model.faces_of_edge(e)) & ids for e in face.edge_ids()):
            return f"blind: {face_id} is its bottom"
    return "plain"
