"""FreeCAD Part.Shape -> the neutral B-rep model of ``algorithms.model.brep``.

World coordinates, millimetres. Ids are FreeCAD's sub-element names of the solid given:
``solid.Faces[i]`` is ``Face{i+1}``, ``solid.Edges[j]`` is ``Edge{j+1}``, so that a face
named in a report is the face the user picks in the 3D view.
"""
from __future__ import annotations

import math
from dataclasses import replace

import FreeCAD
import numpy as np
import Part

from algorithms.model.brep import (
    BRepModel,
    CurveKind,
    Edge,
    EdgeUse,
    Face,
    Loop,
    Surface,
    SurfaceKind,
    Vertex,
)
from algorithms.hidden_lines.core import SMOOTH_ANGLE_DEG

__all__ = ["model_from_solid", "model_for_hidden_lines", "mesh_deflection_for",
           "SAMPLES_PER_CURVE"]

#: Polyline samples per curved edge at least (lines keep their two ends), and at most.
SAMPLES_PER_CURVE = 48
MAX_SAMPLES_PER_CURVE = 4096

_SURFACE_KINDS = {
    "Plane": SurfaceKind.PLANE,
    "Cylinder": SurfaceKind.CYLINDER,
    "Cone": SurfaceKind.CONE,
    "Sphere": SurfaceKind.SPHERE,
    "Toroid": SurfaceKind.TORUS,
}
_CURVE_KINDS = {
    "Line": CurveKind.LINE,
    "LineSegment": CurveKind.LINE,
    "Circle": CurveKind.CIRCLE,
    "Ellipse": CurveKind.ELLIPSE,
}


def _vec(v) -> tuple[float, float, float]:
    return (float(v.x), float(v.y), float(v.z))


def mesh_deflection_for(solid: Part.Shape) -> float:
    """The faces' mesh deflection for the hidden-line core: 1/5000 of the part's size,
    kept between 0.01 and 0.1 mm. The mesh only answers depth queries at the middles of
    spans whose ends are exact, so it may be coarse; finer meshes cost time (a 250-face
    housing meshed at 0.01 mm has 830,000 triangles)."""
    return min(0.1, max(0.01, solid.BoundBox.DiagonalLength * 2e-4))


def model_for_hidden_lines(solid: Part.Shape) -> BRepModel:
    """The neutral model with every face meshed, as ``algorithms.hidden_lines.core`` needs."""
    return model_from_solid(solid, mesh_deflection_for(solid))


def model_from_solid(solid: Part.Shape, mesh_deflection: float | None = None) -> BRepModel:
    """Map one FreeCAD solid onto the neutral model (thesis 3.3: surfaces, Edges, Nodes).

    With ``mesh_deflection`` (mm) every face also gets its triangulation, as the
    hidden-line core needs. Raises ``ValueError`` when ``solid`` is not a single solid.
    """
    if solid.isNull() or solid.ShapeType not in ("Solid", "CompSolid"):
        raise ValueError(f"expected a solid, got a {solid.ShapeType}")
    vertex_index = {v.hashCode(): i for i, v in enumerate(solid.Vertexes)}
    edge_index = {e.hashCode(): i for i, e in enumerate(solid.Edges)}
    vertices = tuple(
        Vertex(id=f"Vertex{i + 1}", point=_vec(v.Point)) for i, v in enumerate(solid.Vertexes)
    )
    curve_deflection = mesh_deflection or mesh_deflection_for(solid)
    edges = tuple(_edge(i, e, vertex_index, curve_deflection) for i, e in enumerate(solid.Edges))
    meshes = _face_meshes(solid, mesh_deflection) if mesh_deflection else [None] * len(solid.Faces)
    faces = tuple(_face(i, f, edge_index, mesh) for i, (f, mesh)
                  in enumerate(zip(solid.Faces, meshes)))
    return BRepModel(
        faces=faces,
        edges=_with_measured_smoothness(edges, faces, solid.Faces),
        vertices=vertices,
        volume=float(solid.Volume),
        shells=len(solid.Shells),
        tolerance=max((float(v.Tolerance) for v in solid.Vertexes), default=1e-7),
        mesh_deflection=mesh_deflection or 0.0,
    )


def _edge(index: int, edge: Part.Edge, vertex_index: dict[int, int], deflection: float) -> Edge:
    vertex_ids = tuple(f"Vertex{vertex_index[v.hashCode()] + 1}" for v in edge.Vertexes)
    edge_id = f"Edge{index + 1}"
    if edge.Degenerated:
        point = np.array([_vec(edge.Vertexes[0].Point)] * 2)
        return Edge(edge_id, CurveKind.OTHER, vertex_ids, point, 0.0, degenerate=True)
    curve = edge.Curve
    kind = _CURVE_KINDS.get(type(curve).__name__, CurveKind.OTHER)
    if kind is CurveKind.LINE:
        points = np.array([_vec(edge.valueAt(edge.FirstParameter)),
                           _vec(edge.valueAt(edge.LastParameter))])
    else:
        points = np.array([_vec(p) for p in edge.discretize(Number=_sample_count(edge, deflection))])
    common = dict(closed=bool(edge.Closed), length=float(edge.Length), points=points)
    if kind is CurveKind.CIRCLE:
        return Edge(edge_id, kind, vertex_ids, centre=_vec(curve.Center), axis=_vec(curve.Axis),
                    radius=float(curve.Radius), **common)
    if kind is CurveKind.ELLIPSE:
        return Edge(edge_id, kind, vertex_ids, centre=_vec(curve.Center), axis=_vec(curve.Axis),
                    radius=float(curve.MajorRadius), minor_radius=float(curve.MinorRadius),
                    major_direction=_vec(curve.XAxis), **common)
    return Edge(edge_id, kind, vertex_ids, **common)


def _with_measured_smoothness(edges: tuple[Edge, ...], faces: tuple[Face, ...],
                              shape_faces: list) -> tuple[Edge, ...]:
    """``edges`` with ``smooth`` measured from OCCT's exact normals where one of the two
    faces is of no analytic kind: the model's normals of such a face come from its mesh,
    whose triangles tilt by up to its angular deflection (0.1 rad), far more than the
    :data:`SMOOTH_ANGLE_DEG` that tells a tangent edge (a B-spline fillet meeting its
    neighbour) from a sharp one. Measured at the samples nearest each eighth along the
    edge (the middle of a straight one): a blend's faces part most between its ends, and
    the quarters alone missed the bearing housing's fillets meeting at 0.53 degrees 40%
    along."""
    around: dict[str, list[int]] = {}
    for index, face in enumerate(faces):
        for edge_id in face.edge_ids():  # each distinct edge once: a seam has one face
            around.setdefault(edge_id, []).append(index)
    limit = math.cos(math.radians(SMOOTH_ANGLE_DEG))
    measured = []
    for edge in edges:
        pair = around.get(edge.id, [])
        if edge.degenerate or len(pair) != 2 \
                or all(faces[i].kind is not SurfaceKind.OTHER for i in pair):
            measured.append(edge)
            continue
        n = len(edge.points) - 1
        samples = edge.points[np.unique(np.clip(np.rint(np.arange(1, 8) / 8 * n), 1, n - 1)
                                          .astype(int))] \
            if n > 1 else edge.points.mean(axis=0)[None]
        first, second = ([_outward_normal(shape_faces[i], p) for p in samples] for i in pair)
        smooth = all(float(np.dot(a, b)) > limit for a, b in zip(first, second))
        measured.append(replace(edge, smooth=smooth))
    return tuple(measured)


def _outward_normal(face: Part.Face, point: np.ndarray) -> np.ndarray:
    """The unit normal of ``face`` out of the material at the surface point nearest
    ``point`` (``normalAt`` follows the face's orientation in the solid)."""
    u, v = face.Surface.parameter(FreeCAD.Vector(*map(float, point)))
    normal = np.array(_vec(face.normalAt(u, v)))
    return normal / np.linalg.norm(normal)


def _sample_count(edge: Part.Edge, deflection: float) -> int:
    """Samples along a curved edge: at least ``SAMPLES_PER_CURVE`` + 1, more where the
    chords would stray further than ``deflection`` (a helix of a modelled thread turns
    a dozen times along one edge)."""
    needed = len(edge.discretize(Deflection=deflection))
    return max(SAMPLES_PER_CURVE + 1, min(needed, MAX_SAMPLES_PER_CURVE))


def _surface(face: Part.Face) -> Surface:
    geometry = face.Surface
    type_name = type(geometry).__name__
    kind = _SURFACE_KINDS.get(type_name, SurfaceKind.OTHER)
    if kind is SurfaceKind.PLANE:
        return Surface(kind, origin=_vec(geometry.Position), axis=_vec(geometry.Axis))
    if kind is SurfaceKind.CYLINDER:
        return Surface(kind, origin=_vec(geometry.Center), axis=_vec(geometry.Axis),
                       radius=float(geometry.Radius))
    if kind is SurfaceKind.CONE:
        return Surface(kind, origin=_vec(geometry.Apex), axis=_vec(geometry.Axis),
                       semi_angle=float(geometry.SemiAngle))
    if kind is SurfaceKind.SPHERE:
        return Surface(kind, origin=_vec(geometry.Center), radius=float(geometry.Radius))
    if kind is SurfaceKind.TORUS:
        return Surface(kind, origin=_vec(geometry.Center), axis=_vec(geometry.Axis),
                       radius=float(geometry.MajorRadius),
                       minor_radius=float(geometry.MinorRadius))
    return Surface(kind, type_name=type_name)


#: Largest angle (rad) between neighbouring mesh normals. On analytic surfaces only the
#: linear deflection matters to the depth queries (their outlines are exact), and
#: ``tessellate``'s 0.1 rad meshes a 1 mm fillet ring in 8,000 triangles instead of 700;
#: other surfaces (B-splines, a modelled thread) are outlined by their mesh's rim.
MESH_ANGULAR_DEFLECTION = 0.5
MESH_ANGULAR_DEFLECTION_OTHER = 0.1


def _face_meshes(solid: Part.Shape, deflection: float) -> list:
    """(points, triangles) of each face, meshed on a copy so the user's shape keeps its own
    triangulation. MeshPart controls the angular deflection; without it, ``tessellate``."""
    faces = solid.copy().Faces
    try:
        import MeshPart
    except ImportError:
        return [_arrays(*face.tessellate(deflection)) for face in faces]
    meshes = []
    for face in faces:
        angular = MESH_ANGULAR_DEFLECTION if type(face.Surface).__name__ in _SURFACE_KINDS \
            else MESH_ANGULAR_DEFLECTION_OTHER
        mesh = MeshPart.meshFromShape(Shape=face, LinearDeflection=deflection,
                                      AngularDeflection=angular, Relative=False)
        meshes.append(_arrays(*mesh.Topology))
    return meshes


def _arrays(points, triangles) -> tuple[np.ndarray, np.ndarray]:
    return (np.array([_vec(p) for p in points], dtype=float).reshape(-1, 3),
            np.array(triangles, dtype=np.int64).reshape(-1, 3))


def _face(index: int, face: Part.Face, edge_index: dict[int, int], mesh) -> Face:
    surface = _surface(face)
    u0, u1, v0, v1 = face.ParameterRange
    u, v = _parameter_inside(face, u0, u1, v0, v1)
    # normalAt follows the face's orientation in the solid: it points out of the material.
    normal = face.normalAt(u, v)
    point = face.valueAt(u, v)
    outer = face.OuterWire
    loops = tuple(
        Loop(
            uses=tuple(
                EdgeUse(f"Edge{edge_index[e.hashCode()] + 1}", e.Orientation == "Reversed")
                for e in wire.OrderedEdges
                if e.hashCode() in edge_index
            ),
            outer=wire.isSame(outer),
        )
        for wire in face.Wires
    )
    return Face(
        id=f"Face{index + 1}",
        surface=surface,
        normal=_vec(normal),
        normal_point=_vec(point),
        area=float(face.Area),
        centroid=_vec(face.CenterOfMass),
        loops=loops,
        convex=_is_convex(surface, np.array(_vec(point)), np.array(_vec(normal))),
        mesh=mesh,
    )


def _parameter_inside(face: Part.Face, u0: float, u1: float, v0: float, v1: float):
    """A (u, v) whose point lies inside the trimmed face (not just in its UV box).

    Grid points of the parameter box are tried first; a face that they all miss (a thin
    ring, a sliver) falls back to the centroid of its largest mesh triangle.
    """
    tolerance = max(face.Tolerance * 10, 1e-6)
    for fu, fv in ((0.5, 0.5), (0.25, 0.5), (0.75, 0.5), (0.5, 0.25), (0.5, 0.75),
                   (0.3, 0.3), (0.7, 0.7), (0.3, 0.7), (0.7, 0.3), (0.1, 0.5), (0.9, 0.5)):
        u, v = u0 + fu * (u1 - u0), v0 + fv * (v1 - v0)
        if face.isInside(face.valueAt(u, v), tolerance, True):
            return u, v
    points, triangles = face.tessellate(max(face.BoundBox.DiagonalLength / 50, 1e-3))
    if not triangles:
        return (u0 + u1) / 2, (v0 + v1) / 2
    mesh = np.array([[_vec(points[i]) for i in t] for t in triangles])
    areas = np.linalg.norm(np.cross(mesh[:, 1] - mesh[:, 0], mesh[:, 2] - mesh[:, 0]), axis=1)
    centroid = mesh[int(np.argmax(areas))].mean(axis=0)
    return face.Surface.parameter(FreeCAD.Vector(*centroid))


def _is_convex(surface: Surface, point: np.ndarray, normal: np.ndarray) -> bool | None:
    """Material inside the curved surface (shaft, boss) rather than outside (hole)."""
    origin, axis = np.array(surface.origin), np.array(surface.axis)
    if surface.kind in (SurfaceKind.CYLINDER, SurfaceKind.CONE):
        offset = point - origin
        radial = offset - np.dot(offset, axis) * axis
    elif surface.kind is SurfaceKind.SPHERE:
        radial = point - origin
    elif surface.kind is SurfaceKind.TORUS:
        offset = point - origin
        in_plane = offset - np.dot(offset, axis) * axis
        norm = np.linalg.norm(in_plane)
        tube_centre = origin + (in_plane / norm * surface.radius if norm > 0 else 0)
        radial = point - tube_centre
    else:
        return None
    if surface.kind is SurfaceKind.CONE:
        # The outward normal of a cone also has an axial part; its radial part decides.
        normal = normal - np.dot(normal, axis) * axis
    return bool(np.dot(radial, normal) > 0)
