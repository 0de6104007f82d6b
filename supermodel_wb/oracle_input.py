"""What the hidden-line oracle is fed, built from a FreeCAD solid with exact OCCT geometry.

:mod:`algorithms.hidden_lines.oracle` judges a view from plain arrays; this builds them,
independently of our core and of its neutral model: a mesh of the whole solid with the
oracle's own deflection (:func:`oracle_deflection`, finer than the core's), the exact unit
normals of every curved face at its mesh nodes (``Surface.parameter`` and ``normalAt``),
and every edge discretised by FreeCAD to well inside the tolerance, classed sharp or smooth
from the exact normals of its two faces (seams and degenerate edges left out). Per view
the outlines of the curved faces are found on the mesh
(:func:`~algorithms.hidden_lines.oracle.silhouette_crossings`) and each crossing is put
onto the exact surface (its nearest point there), so an outline's rays start on the true
surface.
"""
from __future__ import annotations

import math
import time

import numpy as np
import Part

from algorithms.drawing.views import ViewSpec
from algorithms.hidden_lines.agreement import DEFAULT_TOLERANCE, true_runs
from algorithms.hidden_lines.oracle import (
    ModelLine,
    RayCaster,
    SourceKind,
    ViewOracle,
    check_time,
    resample_polyline,
    silhouette_crossings,
)

__all__ = ["OracleSolid", "ExactGraze", "oracle_deflection", "SMOOTH_DEGREES"]

#: Two faces whose exact normals along their edge differ by less than this meet smoothly
#: (a tangent edge, which a drawing leaves out).
SMOOTH_DEGREES = 0.5
#: Points along an edge at which its two faces' normals are compared.
_SMOOTH_SAMPLES = 5
#: Points of curved edges and outlines lie on the exact curve or surface this fraction of
#: the tolerance apart: a ray from a chord between them that grazes the surface stays
#: within a quarter of the tolerance of it (half the chord), inside the depth tolerance.
_EXACT_STEP_FRACTION = 0.5
#: A grazing ray is walked along its face in steps of this many deflections ...
GRAZE_STEP_FRACTION = 2.0
#: ... and enters the material where it lies more than this many deflections inside.
GRAZE_DEPTH_FRACTION = 2.0
#: ... each step this much longer than the last (a ray leaving a face tangentially parts
#: from it with the square of the distance) ...
_GRAZE_STEP_GROWTH = 1.5
#: ... and at most this many.
_GRAZE_STEPS = 24
#: A normal within this (its cosine with the view) of the view plane is seen edge on.
_EDGE_ON = 1e-6


def oracle_deflection(solid: Part.Shape) -> float:
    """The oracle's mesh deflection: 1/10000 of the part's size, kept within
    0.005-0.02 mm (at least twice as fine as the core's 1/5000 within 0.01-0.1 mm). It sets
    the depth tolerance; outline and edge positions are exact whatever it is."""
    return min(0.02, max(0.005, solid.BoundBox.DiagonalLength * 1e-4))


def _array(vectors) -> np.ndarray:
    return np.array([(v.x, v.y, v.z) for v in vectors], dtype=float).reshape(-1, 3)


class OracleSolid:
    """One solid, ready for the oracle's views: mesh, face normals, edges (built once)."""

    def __init__(self, solid: Part.Shape, deflection: float | None = None,
                 tolerance: float = DEFAULT_TOLERANCE, deadline: float | None = None) -> None:
        started = time.perf_counter()
        self.shape = solid.copy()       # its mesh must not be the caller's
        self.deflection = deflection or oracle_deflection(solid)
        self.tolerance = tolerance
        self.size = float(solid.BoundBox.DiagonalLength)
        self.shape.tessellate(self.deflection)
        vertices, triangles, owners, self.curved = [], [], [], []
        offset = 0
        for index, face in enumerate(self.shape.Faces):
            check_time(deadline)
            points, facets = face.tessellate(self.deflection)
            verts = _array(points)
            tris = np.array(facets, dtype=np.int64).reshape(-1, 3)
            vertices.append(verts)
            triangles.append(tris + offset)
            owners.append(np.full(len(tris), index))
            offset += len(verts)
            if not isinstance(face.Surface, Part.Plane) and len(tris):
                self.curved.append((index, face, verts, tris, _normals(face, verts, points)))
        self.caster = RayCaster(np.vstack(vertices) if vertices else np.zeros((0, 3)),
                                np.vstack(triangles) if triangles else np.zeros((0, 3)),
                                np.concatenate(owners) if owners else np.zeros(0, np.int64),
                                ExactGraze(self.shape.Faces, self.deflection))
        self.smooth: list[tuple[ModelLine, np.ndarray]] = []
        self.edges = self._edges()
        self.setup_s = time.perf_counter() - started

    def _edges(self) -> list[ModelLine]:
        """Every edge but seams and degenerate ones, as a fine polyline with its kind."""
        lines = []
        step = self.tolerance * _EXACT_STEP_FRACTION
        for index, edge in enumerate(self.shape.Edges):
            if edge.Degenerated:
                continue
            faces = self.shape.ancestorsOfType(edge, Part.Face)
            if len(faces) < 2:
                continue                 # a seam (or a free edge, not of a closed solid)
            if isinstance(edge.Curve, (Part.Line, Part.LineSegment)):
                points = _array([edge.Vertexes[0].Point, edge.Vertexes[-1].Point])
            else:
                points = _array(edge.discretize(Distance=step))
            if len(points) < 2:
                continue
            if _smooth(edge, faces[0], faces[1]):
                normals = _array(faces[0].normalAt(*faces[0].Surface.parameter(p))
                                 for p in _vectors(points))
                self.smooth.append((ModelLine(points, SourceKind.SMOOTH, f"Edge{index + 1}"),
                                    normals))
            else:
                lines.append(ModelLine(points, SourceKind.SHARP, f"Edge{index + 1}"))
        return lines

    def smooth_edges(self, spec: ViewSpec) -> list[ModelLine]:
        """The smooth edges, each part of one where its faces are seen edge on (their common
        normal perpendicular to the view) an outline: a fillet running into a face that
        the view sees edge on has its outline on that edge, and its mesh none."""
        lines = []
        for line, normals in self.smooth:
            outline = np.abs(normals @ np.asarray(spec.direction, dtype=float)) < _EDGE_ON
            for start, stop in true_runs(outline):
                if stop - start >= 2:
                    lines.append(ModelLine(line.points[start:stop], SourceKind.OUTLINE,
                                           line.source + " outline"))
            if not outline.all():
                lines.append(line)
        return lines

    def outlines(self, spec: ViewSpec) -> list[ModelLine]:
        """The outlines of the curved faces seen along ``spec``, on the exact surfaces."""
        lines = []
        for index, face, verts, tris, normals in self.curved:
            points, chains = silhouette_crossings(verts, tris, normals, spec.direction)
            if not chains:
                continue
            surface = face.Surface
            for chain in chains:
                dense = resample_polyline(points[chain], self.tolerance * _EXACT_STEP_FRACTION)
                exact = _array(surface.value(*surface.parameter(p)) for p in _vectors(dense))
                lines.append(ModelLine(exact, SourceKind.OUTLINE, f"Face{index + 1} outline"))
        return lines

    def view(self, spec: ViewSpec, deadline: float | None = None) -> ViewOracle:
        """The oracle of one view (its outlines found and rays cast now), stopped with
        :class:`~algorithms.hidden_lines.oracle.OracleOutOfTime` past ``deadline``."""
        return ViewOracle(spec, self.edges + self.smooth_edges(spec) + self.outlines(spec),
                          self.caster, self.deflection, self.size, self.tolerance,
                          deadline=deadline)


class ExactGraze:
    """Whether a ray whose mesh hit grazes a face truly passes through the material there
    (:data:`~algorithms.hidden_lines.oracle.GrazeCheck`), from the face's exact surface.

    A point's side of the face is its signed distance to it (to the nearest point of the
    surface, along the face's outward normal; points whose nearest point is off the face
    say nothing). The ray is inside where that is more than ``GRAZE_DEPTH_FRACTION``
    deflections below zero (the mesh is no more than a deflection off). It is tried back
    from the hit towards its start at doubling distances (a ray leaving the material at a
    slant was inside before), then on from the hit in steps of ``GRAZE_STEP_FRACTION``
    deflections, growing, until it is as far outside: clear from there. A ray that never
    parts from the face (one running in a plane face seen edge on) is blocked, as the mesh
    says.
    """

    def __init__(self, faces: list[Part.Face], deflection: float) -> None:
        self.faces = faces
        self.step = GRAZE_STEP_FRACTION * deflection
        self.depth = GRAZE_DEPTH_FRACTION * deflection

    def __call__(self, origin: np.ndarray, direction: np.ndarray, start: float,
                 distance: float, owner: int) -> float | None:
        face = self.faces[owner]
        back = distance - self.step * 2.0 ** np.arange(_GRAZE_STEPS)
        for at in np.append(back[back > start], start):
            if self._gap(face, origin + at * direction) < -self.depth:
                return None
        at, step = distance, self.step
        for _ in range(_GRAZE_STEPS):
            at, step = at + step, step * _GRAZE_STEP_GROWTH
            gap = self._gap(face, origin + at * direction)
            if gap < -self.depth:
                return None
            if gap > self.depth:
                return at
        # Never clear of the face (a ray running in a face seen edge on): the hit stands.
        return None

    @staticmethod
    def _gap(face: Part.Face, point: np.ndarray) -> float:
        """Signed distance of ``point`` outside ``face`` (NaN, which decides nothing, where
        its nearest point on the surface is off the face)."""
        import FreeCAD

        surface = face.Surface
        u, v = surface.parameter(FreeCAD.Vector(*point))
        if not face.isPartOfDomain(u, v):
            return math.nan
        return float(np.dot(point - _point(surface.value(u, v)), _point(face.normalAt(u, v))))


def _normals(face: Part.Face, verts: np.ndarray, points) -> np.ndarray:
    """Unit normals of ``face``'s surface at its mesh nodes ``verts``, in either sense
    (only where they turn perpendicular to a view matters): in closed form on cylinders,
    cones, spheres and tori (the mesh of a filleted part has hundreds of thousands of
    nodes), else from OCCT at each node's parameters."""
    surface = face.Surface
    if isinstance(surface, Part.Sphere):
        return _unit(verts - _point(surface.Center))
    if isinstance(surface, (Part.Cylinder, Part.Cone, Part.Toroid)):
        axis = _point(surface.Axis)
        axis = axis / np.linalg.norm(axis)
        base = _point(surface.Apex if isinstance(surface, Part.Cone) else surface.Center)
        offset = verts - base
        along = offset @ axis
        radial = _unit(offset - along[:, None] * axis)
        if isinstance(surface, Part.Cylinder):
            return radial
        if isinstance(surface, Part.Toroid):
            return _unit(offset - surface.MajorRadius * radial)
        # A cone's normal is square to its generator and to the circle round its axis.
        return _unit(np.cross(offset, np.cross(axis, radial)))
    return _array(face.normalAt(*surface.parameter(p)) for p in points)


def _point(vector) -> np.ndarray:
    return np.array([vector.x, vector.y, vector.z], dtype=float)


def _unit(rows: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(rows, axis=1, keepdims=True)
    return rows / np.where(length > 1e-12, length, 1.0)


def _vectors(points: np.ndarray):
    import FreeCAD

    return [FreeCAD.Vector(*p) for p in points.tolist()]


def _smooth(edge: Part.Edge, first: Part.Face, second: Part.Face) -> bool:
    """Whether the two faces' exact normals agree along the edge (within SMOOTH_DEGREES)."""
    limit = np.cos(np.radians(SMOOTH_DEGREES))
    span = edge.LastParameter - edge.FirstParameter
    for k in range(_SMOOTH_SAMPLES):
        point = edge.valueAt(edge.FirstParameter + span * (k + 0.5) / _SMOOTH_SAMPLES)
        a = first.normalAt(*first.Surface.parameter(point))
        b = second.normalAt(*second.Surface.parameter(point))
        if a.dot(b) < limit:
            return False
    return True
