"""The neutral boundary-representation model the thesis's algorithms read.

The thesis's SUPERMODEL stores a solid as surfaces bounded by Edges between Nodes, arcs
carrying their Centres, each surface directed so that the material lies on one side and
the other side is "open" (3.3, 3.4.1, 8.2). This module is that model for any solid a CAD
system gives: faces carry a surface kind from the taxonomy (plane, cylinder, cone, sphere,
torus, other) with its parameters and an outward normal; edges carry their curve kind,
Nodes and Centres; faces list their loops with the direction in which each edge is used.

Ids are the CAD system's own sub-element names (``Face3``, ``Edge7``, ``Vertex2``) so
that every decision can be traced back to the part the user sees.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from functools import cached_property

import numpy as np

from ..geometry import Tolerances

__all__ = [
    "SurfaceKind",
    "CurveKind",
    "Surface",
    "Vertex",
    "Edge",
    "EdgeUse",
    "Loop",
    "Face",
    "BRepModel",
]

Vector3 = tuple[float, float, float]


class SurfaceKind(Enum):
    """The surface taxonomy: the thesis's planes and cones (3.4), extended to what CAD has."""

    PLANE = "plane"
    CYLINDER = "cylinder"
    CONE = "cone"
    SPHERE = "sphere"
    TORUS = "torus"
    OTHER = "other"


class CurveKind(Enum):
    """Edge curve kinds; the thesis's Edges are lines and circular arcs (3.3.1)."""

    LINE = "line"
    CIRCLE = "circle"
    ELLIPSE = "ellipse"
    OTHER = "other"


@dataclass(frozen=True)
class Surface:
    """The underlying surface of a face and its parameters.

    ``origin`` is a point on a plane, the axis point of a cylinder, the apex of a cone or
    the centre of a sphere or torus; ``axis`` is a plane's geometric normal or the axis of
    revolution. ``radius`` is the cylinder, sphere or torus major radius (a cone's radius
    at ``origin`` is 0, so it keeps ``semi_angle`` in radians); ``minor_radius`` is the
    torus tube radius. ``type_name`` names the CAD surface class for ``OTHER``.
    """

    kind: SurfaceKind
    origin: Vector3 = (0.0, 0.0, 0.0)
    axis: Vector3 = (0.0, 0.0, 1.0)
    radius: float = 0.0
    minor_radius: float = 0.0
    semi_angle: float = 0.0
    type_name: str = ""


@dataclass(frozen=True)
class Vertex:
    """A Node of the thesis: a point where edges meet."""

    id: str
    point: Vector3


@dataclass(frozen=True, eq=False)
class Edge:
    """An Edge: its curve kind, end Nodes and, for circles and ellipses, the Centre.

    ``vertices`` holds one id for a closed curve (a full circle) and two otherwise.
    ``points`` is a polyline sample of the curve (n x 3), exact at the ends, used by
    the hidden-line core and for curves of kind ``OTHER``. Degenerate edges (the poles
    of a sphere) keep their id so that numbering stays the CAD system's, but are not
    counted as edges by the Euler check. ``smooth`` is whether its two faces meet
    tangentially, as the CAD kernel's exact normals tell, where the model's own normals
    cannot (a B-spline face's come from its coarse mesh); None where not measured.
    """

    id: str
    kind: CurveKind
    vertices: tuple[str, ...]
    points: np.ndarray
    length: float
    centre: Vector3 | None = None
    axis: Vector3 | None = None
    radius: float = 0.0
    minor_radius: float = 0.0
    major_direction: Vector3 | None = None
    closed: bool = False
    degenerate: bool = False
    smooth: bool | None = None

    @property
    def start(self) -> np.ndarray:
        return self.points[0]

    @property
    def end(self) -> np.ndarray:
        return self.points[-1]


@dataclass(frozen=True)
class EdgeUse:
    """One use of an edge in a loop: ``reversed`` when the loop runs against the curve."""

    edge: str
    reversed: bool


@dataclass(frozen=True)
class Loop:
    """A Circuit of the thesis (3.4.1): a closed sequence of edge uses bounding a face."""

    uses: tuple[EdgeUse, ...]
    outer: bool


@dataclass(frozen=True, eq=False)
class Face:
    """A surface of the solid with its open side.

    ``normal`` is the outward unit normal (pointing away from the material: the open
    side of 8.2) at ``normal_point``, a point on the face; for planes it holds on the
    whole face. ``convex`` tells, for cylinders, cones, spheres and tori, whether the
    material lies inside the surface (a boss or shaft) or outside it (a hole).
    ``mesh`` is a triangulation of the face, (points n x 3, triangles m x 3), when the
    model was built with one; the hidden-line core uses it for its depth queries.
    """

    id: str
    surface: Surface
    normal: Vector3
    normal_point: Vector3
    area: float
    centroid: Vector3
    loops: tuple[Loop, ...]
    convex: bool | None = None
    mesh: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def kind(self) -> SurfaceKind:
        return self.surface.kind

    def edge_ids(self) -> tuple[str, ...]:
        """The distinct edges bounding this face, in loop order."""
        seen: dict[str, None] = {}
        for loop in self.loops:
            for use in loop.uses:
                seen.setdefault(use.edge, None)
        return tuple(seen)


@dataclass(frozen=True, eq=False)
class BRepModel:
    """A solid: faces, edges and vertices keyed by id, with face-edge adjacency.

    ``shells`` is the number of closed shells (more than one when the solid has voids);
    ``tolerance`` is the kernel's largest vertex tolerance: how far apart two ends that
    are meant to meet may lie (:attr:`tolerances` derives from it what counts as equal);
    ``mesh_deflection`` how far the faces' meshes (if any) may stray from their surfaces.
    """

    faces: tuple[Face, ...]
    edges: tuple[Edge, ...]
    vertices: tuple[Vertex, ...]
    volume: float
    shells: int = 1
    tolerance: float = 1e-7
    mesh_deflection: float = 0.0
    _face_index: dict[str, Face] = field(init=False, repr=False)
    _edge_index: dict[str, Edge] = field(init=False, repr=False)
    _edge_faces: dict[str, tuple[str, ...]] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        edge_faces: dict[str, list[str]] = {edge.id: [] for edge in self.edges}
        for face in self.faces:
            for edge_id in face.edge_ids():
                edge_faces.setdefault(edge_id, []).append(face.id)
        object.__setattr__(self, "_face_index", {f.id: f for f in self.faces})
        object.__setattr__(self, "_edge_index", {e.id: e for e in self.edges})
        object.__setattr__(
            self, "_edge_faces", {k: tuple(v) for k, v in edge_faces.items()}
        )

    @cached_property
    def tolerances(self) -> Tolerances:
        """The lengths and angles below which this model's geometry is equal, from its
        kernel tolerance and its size (:meth:`~algorithms.geometry.Tolerances.for_model`)."""
        low, high = self.bounding_box() if self.edges else ((0.0,) * 3, (0.0,) * 3)
        return Tolerances.for_model(self.tolerance, float(np.linalg.norm(np.subtract(high, low))))

    def face(self, face_id: str) -> Face:
        return self._face_index[face_id]

    def edge(self, edge_id: str) -> Edge:
        return self._edge_index[edge_id]

    def faces_of_edge(self, edge_id: str) -> tuple[str, ...]:
        """The faces an edge bounds: two on a closed solid, one for a seam."""
        return self._edge_faces.get(edge_id, ())

    def bounding_box(self) -> tuple[Vector3, Vector3]:
        """Axis-aligned box of all edge samples: ((xmin, ymin, zmin), (xmax, ymax, zmax))."""
        points = np.vstack([edge.points for edge in self.edges])
        low, high = points.min(axis=0), points.max(axis=0)
        return tuple(map(float, low)), tuple(map(float, high))  # type: ignore[return-value]

    def nodes(self) -> np.ndarray:
        """All Nodes (vertex points), n x 3."""
        return np.array([v.point for v in self.vertices], dtype=float).reshape(-1, 3)

    def centres(self) -> np.ndarray:
        """All distinct Centres of circular and elliptic edges, n x 3 (thesis 3.3)."""
        centres = [e.centre for e in self.edges if e.centre is not None and not e.degenerate]
        if not centres:
            return np.zeros((0, 3))
        return np.unique(np.round(np.array(centres, dtype=float), 9), axis=0)

    def nodes_and_centres(self, face_ids) -> np.ndarray:
        """The distinct Nodes and Centres on the given faces (n x 3): the points the
        thesis counts on a surface (6.6.4, 7.3)."""
        points: dict[tuple, tuple] = {}
        vertices = {v.id: v.point for v in self.vertices}
        for face_id in face_ids:
            for edge_id in self.face(face_id).edge_ids():
                edge = self.edge(edge_id)
                for v in edge.vertices:
                    points[("v", v)] = vertices[v]
                if edge.centre is not None and not edge.degenerate:
                    points[("c",) + tuple(round(c, 6) for c in edge.centre)] = edge.centre
        return np.array(list(points.values()), dtype=float).reshape(-1, 3)

    def kind_counts(self) -> dict[str, int]:
        """How many faces of each surface kind: a summary for reports."""
        counts: dict[str, int] = {}
        for face in self.faces:
            counts[face.kind.value] = counts.get(face.kind.value, 0) + 1
        return counts
