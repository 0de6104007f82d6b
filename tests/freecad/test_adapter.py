"""The adapter keeps FreeCAD's names and counts, on our examples and on every corpus part."""
from __future__ import annotations

import math
import os

import FreeCAD
import Part
import pytest

from algorithms.model.brep import CurveKind, SurfaceKind
from algorithms.hidden_lines.core import SMOOTH_ANGLE_DEG
from algorithms.model.validation import validate
from supermodel_wb.adapter import model_from_solid
from supermodel_wb.objects import largest_solid

from .conftest import corpus_ids, corpus_parts, example_files, plate_with_hole

SURFACE_TYPES = {"Plane": SurfaceKind.PLANE, "Cylinder": SurfaceKind.CYLINDER,
                 "Cone": SurfaceKind.CONE, "Sphere": SurfaceKind.SPHERE,
                 "Toroid": SurfaceKind.TORUS}


def edge_names_by_face(solid) -> list[set[str]]:
    """For each face of ``solid``, the FreeCAD names ("Edge7") of the solid's edges that
    bound it: those ``isSame`` as one of the face's edges.

    ``hashCode`` (from the edge's shape and location, as ``isSame`` compares them) only
    narrows the candidates; comparing every face's edges with every edge took seconds on
    the larger corpus parts."""
    by_hash: dict[int, list] = {}
    for index, edge in enumerate(solid.Edges):
        by_hash.setdefault(edge.hashCode(), []).append((index, edge))
    return [{f"Edge{index + 1}" for bound in face.Edges
             for index, edge in by_hash.get(bound.hashCode(), ()) if edge.isSame(bound)}
            for face in solid.Faces]


def assert_matches_part(solid, model):
    assert len(model.faces) == len(solid.Faces)
    assert len(model.edges) == len(solid.Edges)
    assert len(model.vertices) == len(solid.Vertexes)
    assert math.isclose(model.volume, solid.Volume, rel_tol=1e-9)
    face_edge_names = edge_names_by_face(solid)
    for index, face in enumerate(solid.Faces):
        ours = model.face(f"Face{index + 1}")
        assert math.isclose(ours.area, face.Area, rel_tol=1e-9, abs_tol=1e-9)
        expected = SURFACE_TYPES.get(type(face.Surface).__name__, SurfaceKind.OTHER)
        assert ours.kind is expected
        # The outward normal sits on the face and points out of the material.
        point = FreeCAD.Vector(*ours.normal_point)
        assert face.isInside(point, 1e-4, True) or face.distToShape(Part.Vertex(point))[0] < 1e-4
        assert set(ours.edge_ids()) == face_edge_names[index]
    for index, edge in enumerate(solid.Edges):
        ours = model.edge(f"Edge{index + 1}")
        assert ours.degenerate == edge.Degenerated
        if not edge.Degenerated:
            assert math.isclose(ours.length, edge.Length, rel_tol=1e-9, abs_tol=1e-9)


def test_plate_model_names_kinds_and_normals():
    solid = plate_with_hole()
    model = model_from_solid(solid)
    assert_matches_part(solid, model)
    holes = [f for f in model.faces if f.kind is SurfaceKind.CYLINDER]
    assert len(holes) == 1 and holes[0].convex is False and holes[0].surface.radius == 10
    top = [f for f in model.faces if f.kind is SurfaceKind.PLANE and f.normal[2] > 0.99]
    assert len(top) == 1 and math.isclose(top[0].normal_point[2], 20)
    circles = [e for e in model.edges if e.kind is CurveKind.CIRCLE]
    assert len(circles) == 2 and all(e.closed and e.radius == 10 for e in circles)
    report = validate(model)
    assert report.is_valid and report.genus == 1


def test_shaft_is_convex_and_sphere_poles_are_degenerate():
    sphere = model_from_solid(Part.makeSphere(10).Solids[0])
    assert sum(e.degenerate for e in sphere.edges) == 2
    assert sphere.faces[0].convex is True
    assert validate(sphere).is_valid
    shaft = model_from_solid(Part.makeCylinder(5, 30).Solids[0])
    assert [f.convex for f in shaft.faces if f.kind is SurfaceKind.CYLINDER] == [True]
    torus = model_from_solid(Part.makeTorus(20, 5).Solids[0])
    assert validate(torus).genus == 1


@pytest.mark.parametrize("path", example_files(), ids=lambda p: os.path.basename(str(p)))
def test_examples_match_part(path):
    doc = FreeCAD.openDocument(path)
    try:
        objects = [o for o in doc.Objects if largest_solid(getattr(o, "Shape", None))[0]]
        assert objects, "an example holds a solid"
        for obj in objects:
            solid = largest_solid(obj.Shape)[0]
            model = model_from_solid(solid)
            assert_matches_part(solid, model)
            assert validate(model).is_valid
    finally:
        FreeCAD.closeDocument(doc.Name)


@pytest.mark.usefixtures("corpus")  # without the corpus: a failure saying how to get it
@pytest.mark.parametrize("path", corpus_parts(), ids=corpus_ids)
def test_corpus_parts_match_part_and_validate(path):
    shape = Part.Shape()
    shape.read(path)
    solid, _ = largest_solid(shape)
    model = model_from_solid(solid)
    assert_matches_part(solid, model)
    report = validate(model)
    assert report.is_valid, report.problems
    assert report.genus == int(report.genus) >= 0


@pytest.mark.usefixtures("corpus")
def test_a_blend_edge_whose_faces_part_between_its_quarters_is_not_smooth():
    """The bearing housing's small fillets (B-spline faces) meet their neighbours at up to
    0.53 degrees about 40% along, under 0.5 degrees at a quarter, half and three quarters:
    an edge is smooth only where its faces meet within SMOOTH_ANGLE_DEG all along, so it
    is judged at the eighths. Here FreeCAD's exact normals at eleven points decide."""
    path = next(p for p in corpus_parts() if "Bearing_Housing" in os.path.basename(p))
    shape = Part.Shape()
    shape.read(path)
    solid, _ = largest_solid(shape)
    model = model_from_solid(solid)
    faces_of = {}
    for face in solid.Faces:
        for edge in face.Edges:
            faces_of.setdefault(edge.hashCode(), []).append(face)
    parting = []
    for number, edge in enumerate(solid.Edges):
        measured = model.edge(f"Edge{number + 1}").smooth
        if measured is None:
            continue
        first, second = faces_of[edge.hashCode()]
        largest = 0.0
        for k in range(11):
            point = edge.valueAt(edge.FirstParameter
                                 + k / 10 * (edge.LastParameter - edge.FirstParameter))
            a, b = (f.normalAt(*f.Surface.parameter(point)) for f in (first, second))
            largest = max(largest, math.degrees(a.getAngle(b)))
        if largest > SMOOTH_ANGLE_DEG + 0.02:
            parting.append(measured)
    assert len(parting) >= 8 and not any(parting), parting
