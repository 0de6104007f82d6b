"""Turned diameters and bosses: the whole convex cylinders a draughtsman sizes by "Ø".

Each convex cylinder that goes all the way round its axis is an outer diameter: of a
shaft's step, a collar, a pin (**turned_diameter**), or of a **boss** when it stands on a
plane face square to its axis that reaches beyond it with an outline of its own, a
prismatic part's face. A turned part's shoulders and end faces are outlined by circles
about the axis, so a shaft's steps stay turned diameters. Concave cylinders are bores
(:mod:`.bores`, :mod:`.holes`).

The faces of one cylinder that touch (the halves a kernel splits it into) are one
diameter; two journals of one diameter on one axis line are two features of one
signature, which the scheme may note once.
"""
from __future__ import annotations

import numpy as np

from ..geometry import coaxial, parallel
from ..model.brep import BRepModel, CurveKind, Face, SurfaceKind
from .blends import TANGENT_ANGLE, circle_measure, surface_pieces
from .holes import DIAMETER_SLACK, neighbouring_faces
from .measures import FormFeature, SizeParameter
from .parallel_surfaces import goes_round, whole_surfaces

__all__ = ["turned_features"]

#: What may stand between a boss and the face it stands on: a fillet or chamfer at its
#: foot, about its axis.
_FOOT_BLENDS = (SurfaceKind.TORUS, SurfaceKind.CONE)


def turned_features(model: BRepModel) -> tuple[FormFeature, ...]:
    """The model's turned diameters and bosses, one per run of touching faces of a whole
    convex cylinder that itself goes all the way round."""
    found = []
    for axis, face_ids in whole_surfaces(model):
        faces = [model.face(f) for f in face_ids]
        if faces[0].kind is not SurfaceKind.CYLINDER or not all(f.convex for f in faces):
            continue
        for piece in surface_pieces(model, faces):
            if goes_round(model, piece, axis):
                found.append(_turned(model, axis, piece))
    return tuple(found)


def _turned(model: BRepModel, axis: np.ndarray, faces: list[Face]) -> FormFeature:
    radius = float(faces[0].surface.radius)
    kind = "boss" if _stands_on_a_plane(model, axis, faces, radius) else "turned_diameter"
    size = SizeParameter("diameter", "diameter", 2.0 * radius,
                         circle_measure(model, faces, radius))
    line = tuple(round(float(c), 6) for c in axis)
    return FormFeature(kind, tuple(sorted(f.id for f in faces)), (size,),
                       (kind, round(2.0 * radius, 3), line))


def _stands_on_a_plane(model: BRepModel, axis: np.ndarray, faces: list[Face],
                       radius: float) -> bool:
    """Whether a plane face square to the cylinder, met at its end directly or across a
    fillet or chamfer about its axis, reaches beyond it with an outline of its own."""
    origin = np.asarray(faces[0].surface.origin, dtype=float)
    tolerances = model.tolerances
    ids = {f.id for f in faces}
    met = neighbouring_faces(model, ids) - ids
    feet = met | neighbouring_faces(model, {
        f for f in met if model.face(f).kind in _FOOT_BLENDS and coaxial(
            model.face(f).surface.origin, model.face(f).surface.axis, origin, axis, tolerances)})
    square = max(TANGENT_ANGLE, tolerances.angular)
    return any(model.face(f).kind is SurfaceKind.PLANE
               and parallel(model.face(f).normal, axis, square)
               and _outline_beyond(model, model.face(f), origin, axis, radius)
               for f in sorted(feet - ids))


def _outline_beyond(model: BRepModel, plane: Face, origin: np.ndarray, axis: np.ndarray,
                    radius: float) -> bool:
    """Whether the plane's outer loop has an edge other than a circle about the axis that
    reaches farther from the axis than ``radius``."""
    tolerances = model.tolerances
    for loop in plane.loops:
        if not loop.outer:
            continue
        for edge in (model.edge(use.edge) for use in loop.uses):
            if edge.kind is CurveKind.CIRCLE and coaxial(edge.centre, edge.axis, origin, axis,
                                                         tolerances):
                continue
            offsets = edge.points - origin
            reach = np.linalg.norm(offsets - np.outer(offsets @ axis, axis), axis=1)
            if float(reach.max()) > radius + max(DIAMETER_SLACK, tolerances.linear):
                return True
    return False
