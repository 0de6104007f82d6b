"""Hand-built polyhedral models for the pure tests: no CAD kernel involved.

A face is a list of loops, each a list of vertex indices, counter-clockwise seen from
outside for the outer loop and clockwise for holes, so the material lies on the left
(thesis 3.4.1).
"""
from __future__ import annotations

import numpy as np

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


def polyhedron(points, faces) -> BRepModel:
    points = [tuple(map(float, p)) for p in points]
    edge_ids: dict[frozenset, tuple[str, int, int]] = {}
    built_faces = []
    for f_index, loops in enumerate(faces):
        built_loops = []
        for l_index, loop in enumerate(loops):
            uses = []
            for a, b in zip(loop, loop[1:] + loop[:1]):
                key = frozenset((a, b))
                if key not in edge_ids:
                    edge_ids[key] = (f"Edge{len(edge_ids) + 1}", a, b)
                edge_id, start, _ = edge_ids[key]
                uses.append(EdgeUse(edge_id, reversed=start != a))
            built_loops.append(Loop(tuple(uses), outer=l_index == 0))
        outer = np.array([points[i] for i in loops[0]])
        normal = np.cross(outer[1] - outer[0], outer[2] - outer[0])
        normal = tuple(normal / np.linalg.norm(normal))
        centroid = tuple(outer.mean(axis=0))
        built_faces.append(Face(f"Face{f_index + 1}", Surface(SurfaceKind.PLANE, centroid, normal),
                                normal, centroid, 1.0, centroid, tuple(built_loops)))
    edges = tuple(
        Edge(edge_id, CurveKind.LINE, (f"Vertex{a + 1}", f"Vertex{b + 1}"),
             np.array([points[a], points[b]]), float(np.linalg.norm(np.subtract(points[b], points[a]))))
        for edge_id, a, b in sorted(edge_ids.values(), key=lambda t: int(t[0][4:]))
    )
    vertices = tuple(Vertex(f"Vertex{i + 1}", p) for i, p in enumerate(points))
    return BRepModel(tuple(built_faces), edges, vertices, volume=1.0)


def box_points(x0, y0, z0, x1, y1, z1):
    return [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
            (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]


#: The six faces of a box from ``box_points``, counter-clockwise from outside.
BOX_FACES = [[[0, 3, 2, 1]], [[4, 5, 6, 7]], [[0, 1, 5, 4]], [[1, 2, 6, 5]], [[2, 3, 7, 6]],
             [[3, 0, 4, 7]]]


def unit_cube() -> BRepModel:
    return polyhedron(box_points(0, 0, 0, 1, 1, 1), BOX_FACES)


def block_with_square_hole() -> BRepModel:
    """A 30 x 30 x 10 block with a 10 x 10 square hole through it: genus 1."""
    points = box_points(0, 0, 0, 30, 30, 10) + box_points(10, 10, 0, 20, 20, 10)
    outer = BOX_FACES
    bottom = [[0, 3, 2, 1], [8, 9, 10, 11]]
    top = [[4, 5, 6, 7], [12, 15, 14, 13]]
    walls = [[[8, 12, 13, 9]], [[9, 13, 14, 10]], [[10, 14, 15, 11]], [[11, 15, 12, 8]]]
    return polyhedron(points, [bottom, top] + outer[2:] + walls)


def with_meshes(model: BRepModel) -> BRepModel:
    """Fan-triangulate each planar face's outer loop (convex faces only)."""
    faces = []
    for face in model.faces:
        loop = face.loops[0]
        points = []
        for use in loop.uses:
            edge = model.edge(use.edge)
            points.append(edge.end if use.reversed else edge.start)
        vertices = np.array(points)
        triangles = np.array([[0, k, k + 1] for k in range(1, len(points) - 1)])
        faces.append(type(face)(**{**face.__dict__, "mesh": (vertices, triangles)}))
    return BRepModel(tuple(faces), model.edges, model.vertices, model.volume,
                     mesh_deflection=0.0)
