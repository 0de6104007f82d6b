"""Model geometry where report.json's placement puts it on the sheet, and which of it a
drawing shows, found by FreeCAD itself (not by our core): the judges of the written drawing
in ``tests/freecad/test_written_drawing.py`` and ``tests/bench/written_drawing.py``.

A model point P lies on the sheet at ``origin_on_sheet + scale * (P·x, P·up)``, x = up ×
direction (REPORT-SCHEMA.md; sheet mm, y up); ``direction`` points towards the viewer.
"""
from __future__ import annotations

import math

import FreeCAD
import numpy as np
import Part

from tests.drawn_svg import DrawnElement, densified, distance_to_drawn, length_in_runs

__all__ = ["on_sheet", "is_in_sight", "vertices_in_sight", "cut_face_vertices",
           "tangent_and_sharp_edges", "is_on_an_outline", "drawn_lines", "mapped_edges",
           "drawn_on_tangent_edges_mm"]


def on_sheet(view: dict, points) -> np.ndarray:
    """Model points (n x 3) where report.json's placement puts them on the sheet."""
    direction, up = np.array(view["direction"]), np.array(view["up"])
    x_axis = np.cross(up, direction)
    p = np.asarray(points, float).reshape(-1, 3)
    return np.array(view["origin_on_sheet"]) + view["scale"] * np.c_[p @ x_axis, p @ up]


def is_in_sight(solid: Part.Shape, point: FreeCAD.Vector, towards_viewer) -> bool:
    """Whether nothing of ``solid`` lies between ``point`` (on its surface) and the viewer:
    a ray from just off the point towards the viewer runs through no material."""
    towards = FreeCAD.Vector(*towards_viewer)
    reach = solid.BoundBox.DiagonalLength
    ray = Part.LineSegment(point + towards * 1e-3, point + towards * reach).toShape()
    return solid.common(ray).Length < 1e-6


def vertices_in_sight(solid: Part.Shape, view: dict) -> np.ndarray:
    """The vertices of sharp edges (a vertex only on tangent edges is on no drawn line:
    they are left out) that the viewer sees."""
    _, sharp = tangent_and_sharp_edges(solid)
    vertices = {tuple(v.Point): v.Point for edge in sharp for v in edge.Vertexes}
    return np.array([key for key, point in vertices.items()
                     if is_in_sight(solid, point, view["direction"])]).reshape(-1, 3)


def cut_face_vertices(solid: Part.Shape, view: dict) -> np.ndarray:
    """The vertices of a section's cut faces, cut here by FreeCAD itself: the solid sliced
    at each removal's depth, inside the removal's region of the view where it has one (an
    offset section's planes each cut within their own region)."""
    direction, up = np.array(view["direction"]), np.array(view["up"])
    in_view = np.array([np.cross(up, direction), up]).T
    found = []
    for removal in view["sectional_view"]["removals"]:
        wires = solid.slice(FreeCAD.Vector(*direction), removal["depth"])
        points = np.array([tuple(v.Point) for wire in wires for v in wire.Vertexes])
        if removal["region"] is not None and len(points):
            u0, v0, u1, v1 = removal["region"]
            uv = points @ in_view
            points = points[(uv[:, 0] > u0 + 1e-6) & (uv[:, 0] < u1 - 1e-6)
                            & (uv[:, 1] > v0 + 1e-6) & (uv[:, 1] < v1 - 1e-6)]
        found += list(points)
    return np.array(found).reshape(-1, 3)


def tangent_and_sharp_edges(solid: Part.Shape) -> tuple[list, list]:
    """The solid's edges whose two faces meet within 0.5 degrees, by OCCT's exact normals
    at the middle of the edge, and the others."""
    tangent, sharp = [], []
    for edge in solid.Edges:
        faces = solid.ancestorsOfType(edge, Part.Face)
        if edge.Degenerated or len(faces) != 2:
            continue
        normals = face_normals_along(edge, faces, 1)[0]
        (tangent if normals[0].getAngle(normals[1]) < math.radians(0.5) else sharp).append(edge)
    return tangent, sharp


def face_normals_along(edge: Part.Edge, faces: list, count: int) -> list[list]:
    """The normals of ``faces`` at ``count`` points spread along ``edge`` (inside it)."""
    first, last = edge.FirstParameter, edge.LastParameter
    points = [edge.valueAt(first + (last - first) * (i + 0.5) / count) for i in range(count)]
    return [[face.normalAt(*face.Surface.parameter(p)) for face in faces] for p in points]


def is_on_an_outline(solid: Part.Shape, edge: Part.Edge, direction) -> bool:
    """Whether a tangent edge lies where one of its faces is seen edge-on, all along it:
    there the face's outline is drawn, on the edge (a fillet's edge on a wall seen end on)."""
    view = FreeCAD.Vector(*direction)
    faces = solid.ancestorsOfType(edge, Part.Face)
    return all(any(abs(n.dot(view)) < 0.02 for n in normals)
               for normals in face_normals_along(edge, faces, 7))


def drawn_lines(elements: list[DrawnElement]) -> list[DrawnElement]:
    return [e for e in elements if e.kind in ("visible", "hidden")]


def mapped_edges(edges, view: dict) -> list[DrawnElement]:
    """Model edges where origin_on_sheet puts them on the sheet, sampled finely."""
    return [DrawnElement("model", None, (densified(on_sheet(view, [
        tuple(p) for p in edge.discretize(Deflection=1e-4)])),)) for edge in edges]


def drawn_on_tangent_edges_mm(solid: Part.Shape, view: dict, elements: list[DrawnElement],
                              tolerance: float, min_run: float) -> float:
    """Sheet length of ``elements`` lying within ``tolerance`` of the view's tangent edges
    and farther from every line a drawing keeps (sharp edges, tangent edges on an outline)
    in runs at least ``min_run`` long: lines drawn on tangent edges (8.3 leaves them out)."""
    tangent, sharp = tangent_and_sharp_edges(solid)
    outline = [e for e in tangent if is_on_an_outline(solid, e, view["direction"])]
    left_out = mapped_edges([e for e in tangent if not any(e.isSame(o) for o in outline)],
                            view)
    kept = mapped_edges(sharp + outline, view)
    return sum(length_in_runs(element, lambda points: (
        distance_to_drawn(points, left_out) <= tolerance)
        & (distance_to_drawn(points, kept) > tolerance), min_run) for element in elements)
