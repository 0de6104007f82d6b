"""Slots, keyways and pockets, recognised on a part with no draughting history
(issue 13 item 2).

A draughtsman sizes a slot by its width, its length and its depth, a keyway as the
shaft standards state it, and a pocket by its length, width, depth and corner radius.
Each is read here from the faces that bound the space cut away:

- a **slot** is two opposed parallel plane walls whose outward normals point towards
  each other (the material lies outside both: the space between them was cut), a width
  w apart, joined by what closes the space: a floor plane square to the walls between
  them (a groove, a rectangular notch whose end is its floor), or concave half-cylinders
  of radius w/2 tangent to both walls (a round end: a milled slot, a U notch, a
  round-bottomed groove), or both. Its sizes: the width; the depth from the floor to the
  opening plane (the face the walls meet on the floor's open side); the length, centre
  to centre of two round ends, or from one closed end (an end arc's centre, an end
  plane) to the face the slot runs out of.
- a **keyway** is a slot cut into a convex cylinder along its axis (a shaft's key seat)
  or into a concave one (a hub's keyway), its walls and floor parallel to the axis. Its
  depth is stated as ISO and DIN draughtsmen state it on a shaft: from the floor to the
  far side of the shaft (d - t1), or of the bore for a hub (d + t2); its length centre
  to centre of round ends, else the length of its walls.
- a **pocket** is a closed depression: a floor plane whose outer boundary is walls all
  round, each rising on the floor's open side: plane walls square to the floor and
  facing inwards, meeting at concave corners, possibly concave corner cylinders. Its
  sizes: length and width (wall to opposite wall, the longer first), depth (floor to the
  opening plane), and the corner radius.

A slot closed at both ends by planes, with a floor, is a pocket; without a floor (a
rectangular window through a plate) it is left unrecognised, as is a step (one wall
only, no opposite). Every measure's points are model vertices or circle centres, so a
view shows them as its own vertices; the one exception is the far side of a shaft with
no vertex on it (see :func:`_far_generatrix_point`). Records only, no words.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry import (canonical_direction, distance_to_line, parallel, perpendicular,
                        same_surface, unit)
from ..model.brep import BRepModel, CurveKind, Face, SurfaceKind
from .measures import CircleMeasure, FormFeature, LinearMeasure, SizeParameter
from .parallel_surfaces import ANGLE_TOLERANCE_DEG, plane_faces

__all__ = ["slot_features"]

#: Directions within this angle are one: the draughtsman's angle of the parallel-surface
#: sets, by which a face is parallel or square to another.
_ANGLE = math.radians(ANGLE_TOLERANCE_DEG)
_COS_ANGLE = math.cos(_ANGLE)
#: Sizes and directions are compared to this many decimals in a signature: 1e-3 mm,
#: finer than a drawing states a size.
_SIZE_DIGITS = 3
_DIRECTION_DIGITS = 6


@dataclass(frozen=True)
class _Part:
    """What the recognisers ask of the model, computed once: each face's neighbours
    (the faces across its edges), its vertices' points, its edges' samples, and the
    slack within which two lengths are one."""

    model: BRepModel
    neighbours: dict[str, frozenset[str]]
    vertices: dict[str, np.ndarray]
    samples: dict[str, np.ndarray]
    slack: float

    def face(self, face_id: str) -> Face:
        return self.model.face(face_id)


@dataclass(frozen=True)
class _Channel:
    """Two facing walls (``normal`` points from ``walls[0]`` to ``walls[1]``, ``width``
    apart) with what closes the space between them: a ``floor`` plane, ``ends`` (planes
    square to the walls and the floor) and ``arcs`` (concave half-cylinders of radius
    ``width / 2``, each as the faces of its cylinder)."""

    walls: tuple[Face, Face]
    normal: np.ndarray
    width: float
    floor: Face | None
    ends: tuple[Face, ...]
    arcs: tuple[tuple[Face, ...], ...]

    @property
    def faces(self) -> tuple[str, ...]:
        closing = ((self.floor,) if self.floor else ()) + self.ends + sum(self.arcs, ())
        return tuple(sorted(f.id for f in self.walls + closing))


def slot_features(model: BRepModel) -> tuple[FormFeature, ...]:
    """The slots, keyways and pockets of ``model`` (see the module docstring), pockets
    and closed key seats first; a face read as part of one is in no other."""
    part = _part(model)
    found: list[FormFeature] = []
    used: set[str] = set()
    for floor in plane_faces(model):
        feature = _pocket(part, floor)
        if feature is not None and not used.intersection(feature.faces):
            found.append(feature)
            used.update(feature.faces)
    for channel in _channels(part):
        if used.intersection(channel.faces):
            continue
        feature = _slot(part, channel)
        if feature is not None:
            found.append(feature)
            used.update(feature.faces)
    return tuple(found)


def _part(model: BRepModel) -> _Part:
    """The model's faces' neighbours, vertices and samples, and its slack (:class:`_Part`)."""
    neighbours = {}
    for face in model.faces:
        across = {other for e in face.edge_ids() for other in model.faces_of_edge(e)}
        neighbours[face.id] = frozenset(across - {face.id})
    points = {v.id: np.asarray(v.point, dtype=float) for v in model.vertices}
    vertices, samples = {}, {}
    for face in model.faces:
        edges = [model.edge(e) for e in face.edge_ids()]
        ids = sorted({v for e in edges for v in e.vertices})
        vertices[face.id] = np.array([points[v] for v in ids], dtype=float).reshape(-1, 3)
        samples[face.id] = np.concatenate([e.points for e in edges]) if edges else np.zeros((0, 3))
    low, high = model.bounding_box() if model.edges else ((0.0,) * 3, (0.0,) * 3)
    slack = model.tolerances.at_scale(float(np.linalg.norm(np.subtract(high, low))))
    return _Part(model, neighbours, vertices, samples, slack)


def _levels(part: _Part, face: Face, plane: Face) -> np.ndarray:
    """How far the points of ``face``'s edges lie on ``plane``'s open side."""
    return (part.samples[face.id] - np.asarray(plane.normal_point)) @ np.asarray(plane.normal)


def _rises_from(part: _Part, face: Face, plane: Face) -> bool:
    """Whether ``face`` stands on ``plane``'s open side: none of it behind the plane,
    some of it off it (the two meet at a concave edge, as a wall meets its floor)."""
    levels = _levels(part, face, plane)
    return levels.size > 0 and levels.min() >= -part.slack and levels.max() > part.slack


def _facing_width(part: _Part, a: Face, b: Face) -> float | None:
    """The gap between plane faces ``a`` and ``b`` whose outward normals point at each
    other, each lying on the other's open side; None if they do not face each other."""
    if b.kind is not SurfaceKind.PLANE or np.dot(a.normal, b.normal) > -_COS_ANGLE:
        return None
    gap = float(np.dot(np.subtract(b.normal_point, a.normal_point), a.normal))
    if gap <= part.slack or not (_rises_from(part, b, a) and _rises_from(part, a, b)):
        return None
    return gap


def _channels(part: _Part) -> list[_Channel]:
    """Every pair of facing plane walls joined by a face they both bound, with what
    closes the space between them (:func:`_channel`)."""
    channels, seen = [], set()
    for a in plane_faces(part.model):
        for joining in sorted(part.neighbours[a.id]):
            for b_id in sorted(part.neighbours[joining]):
                pair = frozenset((a.id, b_id))
                if b_id == a.id or pair in seen:
                    continue
                seen.add(pair)
                b = part.face(b_id)
                width = _facing_width(part, a, b)
                channel = _channel(part, a, b, width) if width is not None else None
                if channel is not None:
                    channels.append(channel)
    return channels


def _channel(part: _Part, a: Face, b: Face, width: float) -> _Channel | None:
    """The walls ``a`` and ``b`` with what closes the space between them: the planes both
    bound, square to the walls and within the gap (the largest the floor, the others its
    ends), and the concave half-cylinders of radius ``width / 2`` tangent to both
    (:func:`_end_arcs`). None when nothing closes it, when two of the planes face each
    other (a window, not a slot), or when the arcs are not parallel to one another and
    to the floor's normal."""
    normal = unit(a.normal)
    planes = [part.face(f) for f in sorted(part.neighbours[a.id] & part.neighbours[b.id])]
    planes = [f for f in planes if f.kind is SurfaceKind.PLANE
              and _closes_between(part, f, a, b, width)]
    arcs = _end_arcs(part, a, b, normal, width)
    if not planes and not arcs:
        return None
    floor = max(planes, key=lambda f: f.area) if planes else None
    ends = tuple(f for f in planes if f is not floor)
    if floor is not None and not all(perpendicular(f.normal, floor.normal, _ANGLE) for f in ends):
        return None
    # Round ends are of one cutter, along the floor's normal: arcs across one another
    # (a round bottom meeting a round end) make a shape no slot's sizes state.
    axes = [pieces[0].surface.axis for pieces in arcs] + ([floor.normal] if floor and arcs else [])
    if not all(parallel(axis, axes[0], _ANGLE) for axis in axes):
        return None
    return _Channel((a, b), normal, width, floor, ends, arcs)


def _end_arcs(part: _Part, a: Face, b: Face, normal: np.ndarray,
              width: float) -> tuple[tuple[Face, ...], ...]:
    """The round ends of the space between walls ``a`` and ``b``, each the faces of one
    concave cylinder (a kernel splits one at its seam, a quarter touching each wall)
    that between them touch both walls."""
    candidates = [part.face(f) for f in sorted(part.neighbours[a.id] | part.neighbours[b.id])]
    candidates = [f for f in candidates if _is_end_arc(part, f, a, normal, width)]
    arcs = []
    while candidates:
        first = candidates[0]
        pieces = tuple(f for f in candidates
                       if same_surface(f.surface, first.surface, part.model.tolerances))
        candidates = [f for f in candidates if f not in pieces]
        touched = {f.id for f in pieces}
        if touched & part.neighbours[a.id] and touched & part.neighbours[b.id]:
            arcs.append(pieces)
    return tuple(arcs)


def _closes_between(part: _Part, face: Face, a: Face, b: Face, width: float) -> bool:
    """Whether plane ``face`` is square to the walls, lies between them and has both
    walls rising from it: a floor or an end of the space between them."""
    if not perpendicular(face.normal, a.normal, _ANGLE):
        return False
    across = _levels(part, face, a)
    return bool(across.min() >= -part.slack and across.max() <= width + part.slack) \
        and _rises_from(part, a, face) and _rises_from(part, b, face)


def _is_end_arc(part: _Part, face: Face, a: Face, normal: np.ndarray, width: float) -> bool:
    """Whether ``face`` is a concave cylinder of radius ``width / 2`` whose axis is square
    to the walls on their middle plane: tangent to both, a round end."""
    surface = face.surface
    if face.kind is not SurfaceKind.CYLINDER or face.convex is not False:
        return False
    middle = float(np.dot(np.subtract(surface.origin, a.normal_point), normal))
    return perpendicular(surface.axis, normal, _ANGLE) \
        and abs(surface.radius - width / 2) <= part.slack and abs(middle - width / 2) <= part.slack


def _slot(part: _Part, channel: _Channel) -> FormFeature | None:
    """The channel read as a slot or a keyway; None when both ends are closed by planes
    or its floor has walls all round other than the channel's own (a pocket, found by
    :func:`_pocket`, or a depression no size here states: a hexagon socket)."""
    if len(channel.ends) + len(channel.arcs) > 2 or len(channel.ends) == 2:
        return None
    if channel.floor is not None:
        round_about = _walls_all_round(part, channel.floor)
        if round_about is not None and not {w.id for w in round_about} <= set(channel.faces):
            return None     # a closed depression with more walls: a pocket, or no feature
        shaft = _shaft(part, channel.walls, channel.normal, channel.width, channel.floor)
        if shaft is not None:
            return _keyway(part, channel.walls, channel.normal, channel.floor, shaft,
                           channel.arcs, channel.faces)
    up = unit(channel.floor.normal) if channel.floor is not None else \
        canonical_direction(unit(channel.arcs[0][0].surface.axis))
    sizes = [_wall_to_wall("width", part, *channel.walls, channel.normal, up)]
    if len(channel.arcs) == 2:
        sizes.append(_centre_to_centre(part, channel.arcs, up))
    elif channel.ends or channel.arcs:
        length = _length_to_opening(part, channel, up)
        if length is not None:
            sizes.append(length)
    if channel.floor is not None:
        depth = _depth(part, channel.walls, channel.floor)
        if depth is not None:
            sizes.append(depth)
    return _feature("slot", channel.faces, sizes, (channel.normal, up))


def _shaft(part: _Part, walls, normal: np.ndarray, width: float, floor: Face) -> Face | None:
    """The cylinder a keyway is cut in, if the walls open into one: its axis runs along
    the channel (square to the walls and the floor) on the walls' middle plane (a key
    seat is cut symmetric about the shaft's axial plane), wider than the keyway; a
    shaft's axis lies behind the floor, within reach of it, a bore's beyond its roof."""
    for wall in walls:
        for face_id in sorted(part.neighbours[wall.id] - {w.id for w in walls}):
            face = part.face(face_id)
            if face.kind is SurfaceKind.CYLINDER and _keyway_cut_in(
                    part, face, walls[0], normal, width, floor):
                return face
    return None


def _keyway_cut_in(part: _Part, cylinder: Face, wall: Face, normal: np.ndarray, width: float,
                   floor: Face) -> bool:
    """Whether a keyway of walls ``wall`` (and its opposite, ``width`` along ``normal``)
    and floor ``floor`` is cut in ``cylinder`` (see :func:`_shaft`)."""
    surface = cylinder.surface
    if not (perpendicular(surface.axis, normal, _ANGLE)
            and perpendicular(surface.axis, floor.normal, _ANGLE)
            and surface.radius > width / 2 + part.slack):
        return False
    middle = float(np.dot(np.subtract(surface.origin, wall.normal_point), normal))
    floor_height = float(np.dot(np.subtract(floor.normal_point, surface.origin), floor.normal))
    if cylinder.convex:
        within = -part.slack <= floor_height < surface.radius
    else:
        within = floor_height < -surface.radius
    return within and abs(middle - width / 2) <= part.slack


def _keyway(part: _Part, walls, normal: np.ndarray, floor: Face, shaft: Face, arcs,
            faces: tuple[str, ...]) -> FormFeature:
    """A keyway: width, length (centre to centre of round ends, else the walls' length
    along the axis) and depth from the floor to the far side of the shaft or bore."""
    axis = canonical_direction(unit(shaft.surface.axis))
    up = unit(floor.normal)
    sizes = [_wall_to_wall("width", part, *walls, normal, up)]
    if len(arcs) == 2:
        sizes.append(_centre_to_centre(part, arcs, up))
    else:
        along = part.vertices[walls[0].id] @ axis
        ends = part.vertices[walls[0].id][[int(np.argmin(along)), int(np.argmax(along))]]
        sizes.append(_size("length", LinearMeasure(_vector(axis), tuple(map(_vector, ends)))))
    far = _far_generatrix_point(part, shaft, floor)
    if far is not None:
        on_floor = part.vertices[floor.id]
        nearest = on_floor[int(np.argmin(np.linalg.norm(on_floor - far, axis=1)))]
        sizes.append(_size("depth", LinearMeasure(_vector(up), (_vector(nearest), _vector(far)))))
    return _feature("keyway", faces, sizes, (axis, up))


def _far_generatrix_point(part: _Part, shaft: Face, floor: Face) -> np.ndarray | None:
    """A point on the shaft's (or bore's) generatrix farthest from the floor: a model
    vertex on it if there is one, else the point of one of its circular edges there
    (the end circle of a shaft carries no vertex on the far side when its seam is
    elsewhere; a view shows that point on the circle's outline, and a dimension to it is
    what ISO and DIN keyway tables state)."""
    surface = shaft.surface
    axis, origin = unit(surface.axis), np.asarray(surface.origin, dtype=float)
    across = unit(np.subtract(floor.normal, np.dot(floor.normal, axis) * axis))
    floor_level = float(np.dot(floor.normal_point, floor.normal))
    far = max((origin + surface.radius * across, origin - surface.radius * across),
              key=lambda p: abs(float(np.dot(p, floor.normal)) - floor_level))
    faces = [f for f in part.model.faces if same_surface(f.surface, surface, part.model.tolerances)]
    points = np.concatenate([part.vertices[f.id] for f in faces])
    on_line = [p for p in points if distance_to_line(p, far, axis) <= part.slack]
    if on_line:
        return min(on_line, key=lambda p: abs(float(np.dot(p - far, axis))))
    offset = far - origin
    for edge in (part.model.edge(e) for f in faces for e in f.edge_ids()):
        if edge.kind is not CurveKind.CIRCLE or edge.centre is None:
            continue
        point = np.asarray(edge.centre, dtype=float) + offset
        spacing = np.linalg.norm(np.diff(edge.points, axis=0), axis=1).max(initial=0.0)
        if abs(edge.radius - surface.radius) <= part.slack and \
                np.linalg.norm(edge.points - point, axis=1).min() <= spacing + part.slack:
            return point
    return None


def _pocket(part: _Part, floor: Face) -> FormFeature | None:
    """A pocket (or a key seat closed at both ends by planes) with ``floor`` at its
    bottom; None when the floor's outer boundary is not walls all round."""
    walls = _walls_all_round(part, floor)
    if walls is None:
        return None
    planes = [w for w in walls if w.kind is SurfaceKind.PLANE]
    pairs = _widest_pairs(part, planes)
    # Length and width are wall to opposite wall two ways square to each other (other
    # walls, slanted, are placed by the dimensioning); a hexagon socket has no such two.
    across = [pair for pair in pairs[1:] if perpendicular(pair[2], pairs[0][2], _ANGLE)]
    if not across:
        return None
    faces = tuple(sorted([floor.id] + [w.id for w in walls]))
    up = unit(floor.normal)
    for a, b, normal, gap in (pairs[0], across[0]):
        shaft = _shaft(part, (a, b), normal, gap, floor)
        if shaft is not None:
            return _keyway(part, (a, b), normal, floor, shaft, (), faces)
    (a, b, normal, _), (c, d, square, _) = pairs[0], across[0]
    sizes = [_wall_to_wall("length", part, a, b, normal, up),
             _wall_to_wall("width", part, c, d, square, up)]
    depth = _depth(part, planes, floor)
    if depth is not None:
        sizes.append(depth)
    sizes += _corner_radii(part, [w for w in walls if w.kind is SurfaceKind.CYLINDER], up)
    return _feature("pocket", faces, sizes, (up, normal))


def _walls_all_round(part: _Part, floor: Face) -> list[Face] | None:
    """The faces across the floor's outer boundary, if every one is a wall rising from
    it: a plane square to it facing inwards, or a concave cylinder along its normal."""
    outer = [loop for loop in floor.loops if loop.outer]
    if len(outer) != 1:
        return None
    ids = {f for use in outer[0].uses for f in part.model.faces_of_edge(use.edge)} - {floor.id}
    walls = [part.face(f) for f in sorted(ids)]
    for wall in walls:
        if wall.kind is SurfaceKind.PLANE:
            upright = perpendicular(wall.normal, floor.normal, _ANGLE) and _rises_from(
                part, floor, wall)
        elif wall.kind is SurfaceKind.CYLINDER:
            upright = wall.convex is False and parallel(wall.surface.axis, floor.normal, _ANGLE)
        else:
            upright = False
        if not (upright and _rises_from(part, wall, floor)):
            return None
    return walls if walls else None


def _widest_pairs(part: _Part, planes: list[Face]) -> list[tuple]:
    """Per direction of the walls, the pair facing each other farthest apart, as
    (wall, opposite wall, unit normal from the first to the second, gap), the widest
    first."""
    widest: dict[tuple, tuple] = {}
    for i, a in enumerate(planes):
        for b in planes[i + 1:]:
            gap = _facing_width(part, a, b)
            if gap is None:
                continue
            key = _vector(canonical_direction(unit(a.normal)))
            if key not in widest or gap > widest[key][3]:
                widest[key] = (a, b, unit(a.normal), gap)
    return sorted(widest.values(), key=lambda pair: -pair[3])


def _corner_radii(part: _Part, corners: list[Face], up: np.ndarray) -> list[SizeParameter]:
    """One radius per distinct corner radius, measured on the corner's circular edge
    nearest the opening (the one a view onto the pocket shows in front)."""
    sizes, seen = [], set()
    for corner in corners:
        radius = round(corner.surface.radius, _SIZE_DIGITS)
        circles = [part.model.edge(e) for e in corner.edge_ids()
                   if part.model.edge(e).kind is CurveKind.CIRCLE]
        if radius in seen or not circles:
            continue
        seen.add(radius)
        top = max(circles, key=lambda e: float(np.dot(e.centre, up)))
        measure = CircleMeasure(_vector(top.centre), _vector(canonical_direction(up)),
                                float(corner.surface.radius))
        sizes.append(SizeParameter("radius", "radius", measure.radius, measure))
    return sizes


def _wall_to_wall(name: str, part: _Part, a: Face, b: Face, normal: np.ndarray,
                  up: np.ndarray) -> SizeParameter:
    """The gap of facing walls ``a`` and ``b`` along ``normal``, between a vertex of each
    nearest the opening (``up``), the two as nearly opposite as the walls allow."""
    on_a, on_b = _highest(part.vertices[a.id], up, part.slack), _highest(
        part.vertices[b.id], up, part.slack)
    offsets = on_b[None, :, :] - on_a[:, None, :]
    sideways = np.linalg.norm(offsets - (offsets @ normal)[..., None] * normal, axis=-1)
    i, j = np.unravel_index(int(np.argmin(sideways)), sideways.shape)
    return _size(name, LinearMeasure(_vector(normal), (_vector(on_a[i]), _vector(on_b[j]))))


def _highest(points: np.ndarray, up: np.ndarray, slack: float) -> np.ndarray:
    """The points farthest along ``up`` (within ``slack`` of the farthest)."""
    levels = points @ up
    return points[levels >= levels.max() - slack]


def _depth(part: _Part, walls, floor: Face) -> SizeParameter | None:
    """From the opening plane (where a wall meets a plane facing the floor's way) down
    to the floor, along the floor's normal; None when no wall meets such a plane."""
    up = unit(floor.normal)
    opening = _opening_vertex(part, walls, up)
    if opening is None:
        return None
    on_floor = part.vertices[floor.id]
    nearest = on_floor[int(np.argmin(np.linalg.norm(on_floor - opening, axis=1)))]
    return _size("depth", LinearMeasure(_vector(up), (_vector(opening), _vector(nearest))))


def _opening_vertex(part: _Part, walls, direction: np.ndarray) -> np.ndarray | None:
    """A vertex where one of ``walls`` meets a plane whose open side faces ``direction``
    with the wall wholly behind it (the face the feature opens into); the highest such
    meeting if the walls meet several."""
    found = []
    for wall in walls:
        top = float((part.samples[wall.id] @ direction).max())
        for face_id in part.neighbours[wall.id]:
            face = part.face(face_id)
            level = float(np.dot(face.normal_point, direction))
            if face.kind is SurfaceKind.PLANE and np.dot(face.normal, direction) > _COS_ANGLE \
                    and abs(level - top) <= part.slack:
                found.append(_highest(part.vertices[wall.id], direction, part.slack)[0])
    return max(found, key=lambda p: float(p @ direction)) if found else None


def _centre_to_centre(part: _Part, arcs, up: np.ndarray) -> SizeParameter:
    """The length of a slot with two round ends: between the centres of their circular
    edges at one level along the arcs' axes (the nearest the opening, ``up``, when there
    are several)."""
    first, second = (_circle_centres(part, pieces) for pieces in arcs)
    axis = unit(arcs[0][0].surface.axis)
    pairs = [(p, q) for p in first for q in second]
    p, q = min(pairs, key=lambda pq: (round(abs(float((pq[1] - pq[0]) @ axis)), 6),
                                      -float((pq[0] + pq[1]) @ up)))
    along = canonical_direction(unit(q - p))
    return _size("length", LinearMeasure(_vector(along), (_vector(p), _vector(q))))


def _circle_centres(part: _Part, pieces: tuple[Face, ...]) -> list[np.ndarray]:
    edges = [part.model.edge(e) for face in pieces for e in face.edge_ids()]
    return [np.asarray(e.centre, dtype=float) for e in edges
            if e.kind is CurveKind.CIRCLE and e.centre is not None]


def _length_to_opening(part: _Part, channel: _Channel, up: np.ndarray) -> SizeParameter | None:
    """The length of a slot closed at one end: from the face it runs out of to the
    closed end (its arc's centre, or its end plane), along the slot."""
    if channel.arcs:
        arc = channel.arcs[0][0].surface
        axis = unit(arc.axis)
        offset = np.subtract(channel.walls[0].centroid, arc.origin)
        along = unit(offset - (offset @ channel.normal) * channel.normal - (offset @ axis) * axis)
        centres = _circle_centres(part, channel.arcs[0])
        closed = max(centres, key=lambda c: float(c @ up)) if centres else None
    else:
        along = unit(channel.ends[0].normal)
        closed = _highest(part.vertices[channel.ends[0].id], up, part.slack)[0]
    opening = _opening_vertex(part, channel.walls, along) if along.any() else None
    if closed is None or opening is None:
        return None
    return _size("length", LinearMeasure(_vector(along), (_vector(closed), _vector(opening))))


def _size(name: str, measure: LinearMeasure) -> SizeParameter:
    return SizeParameter(name, "linear", measure.value, measure)


def _feature(kind: str, faces: tuple[str, ...], sizes: list[SizeParameter],
             directions) -> FormFeature:
    """The record, its signature (kind, sizes to 1e-3 mm, the lines of its directions):
    features of one signature are one feature repeated."""
    rounded = tuple((s.name, round(s.value, _SIZE_DIGITS)) for s in sizes)
    lines = tuple(_vector(canonical_direction(unit(d)), _DIRECTION_DIGITS) for d in directions)
    return FormFeature(kind, faces, tuple(sizes), (kind, rounded, lines))


def _vector(v, digits: int | None = None) -> tuple[float, float, float]:
    """A plain tuple of floats (rounded to ``digits`` if given, -0.0 made 0.0)."""
    values = (float(c) for c in v)
    if digits is None:
        return tuple(values)  # type: ignore[return-value]
    return tuple(round(c, digits) + 0.0 for c in values)  # type: ignore[return-value]
