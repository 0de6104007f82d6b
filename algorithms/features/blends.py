"""Blends and chamfers: the edge treatments a draughtsman sizes by a note ("R3", "2 × 45°").

A **blend** is a part-turn cylinder or torus that meets its neighbours tangentially (C1)
along both of its long edges, its rails: the surface a rolling ball leaves where two faces
met at an edge. Concave it is a **fillet** (material added in a corner), convex a
**round** (an edge rounded off); its size is its radius (a torus's tube radius). A
part-turn cylinder that is not tangent along both rails, or that turns through half a turn
or more (a slot's round end, a lug's half-round end about its hole, which meet parallel
walls), rounds no edge: it is an arc whose Centre is dimensioned (9.2's Dormant Node
axiom: "If one or both of the Edges at a Dormant Node is an arc then the Centre of the arc
must be dimensioned"), not a blend.

A **chamfer** is a narrow plane or cone between two neighbours, at an angle to both, that
cuts off the edge where they would meet. Its sizes are its setback along one neighbour
from that (virtual) edge, the longer of its two legs, and its angle to that neighbour: a
square edge chamfered equally gives "2 × 45°", as ISO 129-1 notes it. A cone at a hole's
mouth is left to the hole: :mod:`.holes` reads it as the hole's countersink, which the
hole's note states.

One feature per face (the pieces a kernel splits a blend into are one): equal treatments
share a signature, and the scheme notes them once ("4× R3"). Blends exported as surfaces
of no analytic kind (B-splines) are not read, nor are the patches where blends meet at a
corner (spheres): their edges' blends are.
"""
from __future__ import annotations

import math

import numpy as np

from ..geometry import coaxial, parallel, perpendicular, same_surface, unit
from ..model.brep import BRepModel, CurveKind, Edge, Face, SurfaceKind
from ..model.surfaces import outward_normals, surface_frame
from .holes import DIAMETER_SLACK, holes
from .measures import AngleMeasure, CircleMeasure, FormFeature, LinearMeasure, SizeParameter
from .parallel_surfaces import ANGLE_TOLERANCE_DEG

__all__ = ["tangent_edge", "TANGENT_ANGLE", "NARROW_RATIO", "CHAMFER_ANGLES_DEG", "blend_features",
           "surface_pieces", "circle_measure"]

#: Two faces whose normals along their common edge are within this angle (radians) meet
#: tangentially; an edge of a blend's cross-section whose turn stays within it of the
#: face's extreme turn is a rail. A draughtsman's angle (:data:`ANGLE_TOLERANCE_DEG`): far
#: coarser than a modelled blend's tangency, far finer than any crease a drawing shows.
TANGENT_ANGLE = math.radians(ANGLE_TOLERANCE_DEG)
#: A chamfer is at most this wide across (between its rails) for its length along them: a
#: bevel, not a face of the part's form (the slope of a wedge is as wide as it is long).
NARROW_RATIO = 1.0 / 3.0
#: A chamfer's angle to each neighbour lies within these (degrees): nearer 0 it is all but
#: tangent to one (a draft), nearer 90 all but square to it (a step, the top of a rib).
CHAMFER_ANGLES_DEG = (10.0, 80.0)

_BLEND_SURFACES = (SurfaceKind.CYLINDER, SurfaceKind.TORUS)


def blend_features(model: BRepModel) -> tuple[FormFeature, ...]:
    """The model's fillets and rounds, then its chamfers, one per face (or per run of
    touching faces of one surface, the pieces a kernel splits a blend into)."""
    curved = [face for face in model.faces if face.kind in _BLEND_SURFACES]
    found = [_blend(model, piece) for piece in surface_pieces(model, curved)]
    found += [_plane_chamfer(model, f) for f in model.faces if f.kind is SurfaceKind.PLANE]
    cones = [_cone_chamfer(model, f) for f in model.faces if f.kind is SurfaceKind.CONE]
    found += _no_countersinks(model, [c for c in cones if c is not None])
    return tuple(feature for feature in found if feature is not None)


def _no_countersinks(model: BRepModel, chamfers: list[FormFeature]) -> list[FormFeature]:
    """The conical chamfers that are no hole's countersink (its note states it). The holes
    are read only when one is concave: a countersink is at a hole's mouth."""
    if all(model.face(chamfer.faces[0]).convex for chamfer in chamfers):
        return chamfers
    countersinks = {face for hole in holes(model)[0] for end in (hole.entry, hole.exit)
                    if end is not None and end.kind == "countersink" for face in end.faces}
    return [chamfer for chamfer in chamfers if chamfer.faces[0] not in countersinks]


def surface_pieces(model: BRepModel, faces) -> list[list[Face]]:
    """``faces`` in runs joined by shared edges to faces of one surface among them
    (:func:`~algorithms.geometry.same_surface`): the pieces a kernel splits one face into
    are one run, two journals of one diameter on one axis line two. In the order of each
    run's first face."""
    left = {face.id: face for face in faces}
    pieces = []
    while left:
        piece, frontier = [], [left.pop(next(iter(left)))]
        while frontier:
            face = frontier.pop()
            piece.append(face)
            across = {n for e in face.edge_ids() for n in model.faces_of_edge(e)}
            for other in sorted(across & left.keys()):
                if same_surface(face.surface, left[other].surface, model.tolerances):
                    frontier.append(left.pop(other))
        pieces.append(piece)
    return pieces


def circle_measure(model: BRepModel, faces, radius: float) -> CircleMeasure:
    """The circle of ``radius`` on which the size of curved ``faces`` (of one cylinder or
    torus) is drawn: the centre of one of their circular edges of that radius about the
    surface's centre of curvature (a model point, which a view shows), else the centre of
    curvature in the cross-section through the first face's reference point. The axis is
    the cylinder's, or the tangent of a torus's tube circle there."""
    slack = max(DIAMETER_SLACK, model.tolerances.linear)
    for face in faces:
        for edge in (model.edge(e) for e in face.edge_ids()):
            if edge.kind is not CurveKind.CIRCLE or abs(edge.radius - radius) > slack:
                continue
            centre, axis = _centre_of_curvature(face, edge.centre)
            if np.linalg.norm(centre - edge.centre) <= slack and parallel(
                    axis, edge.axis, _angle_slack(model)):
                return CircleMeasure(tuple(map(float, edge.centre)), tuple(map(float, axis)),
                                     float(radius))
    centre, axis = _centre_of_curvature(faces[0], faces[0].normal_point)
    return CircleMeasure(tuple(map(float, centre)), tuple(map(float, axis)), float(radius))


def _angle_slack(model: BRepModel) -> float:
    return max(TANGENT_ANGLE, model.tolerances.angular)


def _centre_of_curvature(face: Face, point) -> tuple[np.ndarray, np.ndarray]:
    """(centre, axis) of the cross-section circle of a cylinder or torus through ``point``:
    the foot on the cylinder's axis, or the torus's tube centre in the point's meridian
    with the tube circle's tangent (zero for a point on the torus's axis)."""
    origin, _, _, axis = surface_frame(face)
    offset = np.asarray(point, dtype=float) - origin
    along = float(offset @ axis)
    if face.kind is SurfaceKind.CYLINDER:
        return origin + along * axis, axis
    radial = unit(offset - along * axis)
    return origin + face.surface.radius * radial, unit(np.cross(axis, radial))


def _section_angles(face: Face, points: np.ndarray) -> np.ndarray:
    """How far (radians, in (-pi, pi]) the normal of a cylinder or torus has turned in its
    cross-section, from its reference point (``normal_point``) to each of ``points``:
    about the cylinder's axis, or round the torus's tube. A face's edges span its turn."""
    points = np.vstack([face.normal_point, points])
    normals = outward_normals(face, points)
    origin, e1, e2, axis = surface_frame(face)
    if face.kind is SurfaceKind.CYLINDER:
        turn = np.arctan2(normals @ e2, normals @ e1)
    else:
        offsets = points - origin
        radial = unit(offsets - np.outer(offsets @ axis, axis))
        turn = np.arctan2(normals @ axis, np.einsum("ij,ij->i", normals, radial))
    return (turn[1:] - turn[0] + math.pi) % (2.0 * math.pi) - math.pi


def _across(model: BRepModel, ids, edge_id: str) -> Face | None:
    """The face across an edge of the faces ``ids``, not one of them; None across a seam
    or a split between them, and when its normals are not known (a surface of no analytic
    kind, with no mesh)."""
    other = next((f for f in model.faces_of_edge(edge_id) if f not in ids), None)
    if other is None:
        return None
    neighbour = model.face(other)
    if neighbour.kind is SurfaceKind.OTHER and neighbour.mesh is None:
        return None
    return neighbour


def _tangent_across(model: BRepModel, faces: list[Face], edge: Edge, slack: float) -> bool:
    """Whether the run ``faces`` of one surface meets the face across ``edge``
    tangentially all along it: their outward normals agree at every sample of the edge."""
    neighbour = _across(model, {f.id for f in faces}, edge.id)
    return neighbour is not None and _normals_agree(faces[0], neighbour, edge.points, slack)


def _normals_agree(first: Face, second: Face, points, slack: float) -> bool:
    agreement = np.einsum("ij,ij->i", outward_normals(first, points),
                          outward_normals(second, points))
    return bool(np.all(agreement >= math.cos(slack)))


def tangent_edge(model: BRepModel, edge_id: str) -> bool:
    """Whether the two faces an edge bounds meet tangentially all along it (C1): the
    Nodes at its ends are dormant (the Dormant Node axiom, 9.2)."""
    faces = set(model.faces_of_edge(edge_id))
    if len(faces) != 2:
        return False
    first, second = (model.face(f) for f in sorted(faces))
    return _normals_agree(first, second, model.edge(edge_id).points, _angle_slack(model))


def _blend(model: BRepModel, faces: list[Face]) -> FormFeature | None:
    """A run of part-turn faces of one cylinder or torus as a fillet or round: its turn
    short of half a turn, a rail at each extreme of its turn along which it meets its
    neighbour tangentially."""
    first = faces[0]
    if first.convex is None:
        return None
    slack = _angle_slack(model)
    ids = {f.id for f in faces}
    edges = [model.edge(e) for e in dict.fromkeys(e for f in faces for e in f.edge_ids())
             if not model.edge(e).degenerate and not set(model.faces_of_edge(e)) <= ids]
    if not edges:
        return None
    turns = np.split(_section_angles(first, np.vstack([edge.points for edge in edges])),
                     np.cumsum([len(edge.points) for edge in edges])[:-1])
    low, high = min(t.min() for t in turns), max(t.max() for t in turns)
    if high - low >= math.pi - slack:
        return None
    sides = set()
    for edge, turn in zip(edges, turns):
        if _tangent_across(model, faces, edge, slack):
            sides.update(side for side, extreme in ((0, low), (1, high))
                         if np.all(np.abs(turn - extreme) <= slack))
    if sides != {0, 1}:
        return None
    surface = first.surface
    radius = float(surface.minor_radius if first.kind is SurfaceKind.TORUS else surface.radius)
    kind = "round" if first.convex else "fillet"
    size = SizeParameter("radius", "radius", radius, circle_measure(model, faces, radius))
    return FormFeature(kind, tuple(sorted(ids)), (size,), (kind, round(radius, 3)))


def _plane_chamfer(model: BRepModel, face: Face) -> FormFeature | None:
    """A plane face as a chamfer: one loop whose two longest edges are parallel lines,
    the rails; its cross-section through the first rail's start."""
    if len(face.loops) != 1:
        return None
    lines = sorted((model.edge(use.edge) for use in face.loops[0].uses
                    if model.edge(use.edge).kind is CurveKind.LINE), key=lambda e: -e.length)
    if len(lines) < 2:
        return None
    rails = lines[0], lines[1]
    along = unit(rails[0].end - rails[0].start)
    if not parallel(along, rails[1].end - rails[1].start, _angle_slack(model)):
        return None
    start = np.asarray(rails[0].start, dtype=float)
    opposite = rails[1].start + float((start - rails[1].start) @ along) * along
    return _chamfer(model, face, rails, (start, opposite), along, rails[0].length)


def _cone_chamfer(model: BRepModel, face: Face) -> FormFeature | None:
    """A cone face as a chamfer: two circular edges about its axis, the rails; its
    cross-section the meridian through the first rail's start."""
    origin, _, _, axis = surface_frame(face)
    tolerances = model.tolerances
    rails = tuple(edge for edge in (model.edge(e) for e in face.edge_ids())
                  if edge.kind is CurveKind.CIRCLE and not edge.degenerate
                  and coaxial(edge.centre, edge.axis, origin, axis, tolerances))
    if len(rails) != 2:
        return None
    start = np.asarray(rails[0].start, dtype=float)
    offset = start - origin
    radial = unit(offset - float(offset @ axis) * axis)
    opposite = np.asarray(rails[1].centre) + rails[1].radius * radial
    return _chamfer(model, face, rails, (start, opposite), np.cross(axis, radial),
                    max(rail.length for rail in rails))


def _chamfer(model: BRepModel, face: Face, rails: tuple[Edge, Edge], points, along,
             length: float) -> FormFeature | None:
    """The chamfer whose cross-section square to its rails (running ``along`` there) runs
    from ``points[0]`` on the first rail to ``points[1]`` on the second, if it is one:
    narrow for its ``length``, between two faces whose traces in that section meet at an
    angle to it within :data:`CHAMFER_ANGLES_DEG` at each end."""
    if np.linalg.norm(points[1] - points[0]) > NARROW_RATIO * length:
        return None
    sides = [_across(model, {face.id}, rail.id) for rail in rails]
    if None in sides or sides[0] is sides[1]:
        return None
    traces = [unit(np.cross(outward_normals(side, point)[0], along))
              for side, point in zip(sides, points)]
    corner = _meeting_point(points, traces, _angle_slack(model))
    if corner is None:
        return None
    legs = [float(np.linalg.norm(corner - point)) for point in points]
    angles = [_angle_deg(points[1 - k] - points[k], corner - points[k]) for k in (0, 1)]
    if not all(CHAMFER_ANGLES_DEG[0] <= angle <= CHAMFER_ANGLES_DEG[1] for angle in angles):
        return None
    k = 0 if legs[0] >= legs[1] - max(DIAMETER_SLACK, model.tolerances.linear) else 1
    near, far = (tuple(map(float, p)) for p in (points[k], points[1 - k]))
    # A square edge's setback ends where the far rail's point is seen along the near
    # face: a model point. Off square it ends at the virtual edge, which no view shows.
    square = perpendicular(traces[0], traces[1], _angle_slack(model))
    end = far if square else tuple(map(float, corner))
    setback = SizeParameter("chamfer", "linear", legs[k],
                            LinearMeasure(tuple(map(float, unit(corner - points[k]))), (near, end)))
    angle = SizeParameter("angle", "angle", angles[k], AngleMeasure(
        ((near, tuple(map(float, corner))), (near, far)), angles[k]))
    return FormFeature("chamfer", (face.id,), (setback, angle),
                       ("chamfer", round(legs[k], 3), round(angles[k], 2)))


def _meeting_point(points, traces, slack: float) -> np.ndarray | None:
    """Where the lines through ``points`` along ``traces`` (in one plane) meet; None when
    they are parallel within ``slack``."""
    if parallel(traces[0], traces[1], slack):
        return None
    steps, *_ = np.linalg.lstsq(np.column_stack([traces[0], -traces[1]]),
                                points[1] - points[0], rcond=None)
    return points[0] + steps[0] * traces[0]


def _angle_deg(a, b) -> float:
    """The angle between two vectors, degrees."""
    return math.degrees(math.acos(float(np.clip(unit(a) @ unit(b), -1.0, 1.0))))
