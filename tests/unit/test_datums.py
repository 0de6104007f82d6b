"""Datums per direction and baseline or chain (thesis 4.4, 4.5, 9.2) on hand-built
polyhedra; the bores' rules are tested on real solids in tests/freecad/test_datums.py."""
from __future__ import annotations

import math

import numpy as np
import pytest

from algorithms.decisions.datums import datum_along, datums, levels_along, principal_directions
from algorithms.decisions.records import Datum, record_dict
from algorithms.model.brep import BRepModel
from algorithms.output.wording import sentence

from .polyhedra import polyhedron

#: A stair of three steps in (x, z), 60 long and 30 high, its tall back at x = 0.
STEPS = [(0, 0), (60, 0), (60, 10), (40, 10), (40, 20), (20, 20), (20, 30), (0, 30)]


def with_areas(model: BRepModel) -> BRepModel:
    """The polyhedron with each face's true area (polyhedra.py gives every face 1)."""
    faces = []
    for face in model.faces:
        outline = [model.edge(u.edge).end if u.reversed else model.edge(u.edge).start
                   for u in face.loops[0].uses]
        p = np.array(outline)
        area = 0.5 * float(np.linalg.norm(np.cross(p, np.roll(p, -1, axis=0)).sum(axis=0)))
        faces.append(type(face)(**{**face.__dict__, "area": area}))
    return BRepModel(tuple(faces), model.edges, model.vertices, model.volume)


def prism(profile, depth: float) -> BRepModel:
    """``profile`` in (x, z), counter-clockwise seen from -y, extruded along y."""
    n = len(profile)
    points = [(x, 0, z) for x, z in profile] + [(x, depth, z) for x, z in profile]
    faces = [[list(range(n))], [list(range(n, 2 * n))[::-1]]]
    faces += [[[i, n + i, n + (i + 1) % n, (i + 1) % n]] for i in range(n)]
    return with_areas(polyhedron(points, faces))


def face_at(model: BRepModel, normal, position: float) -> str:
    return next(f.id for f in model.faces if np.allclose(f.normal, normal)
                and math.isclose(float(np.dot(f.normal_point, normal)), position * sum(normal)))


def test_principal_directions_are_the_three_axes():
    directions = {tuple(np.round(d, 6)) for d in principal_directions(prism(STEPS, 40))}
    assert directions == {(1, 0, 0), (0, 1, 0), (0, 0, 1)}


def test_the_stepped_block_is_dimensioned_from_its_base_and_its_back():
    model = prism(STEPS, 40)
    by_axis = {r.evidence["facing"]: r for r in datums(model)}
    base, back, side = by_axis["Z'"], by_axis["X'"], by_axis["Y'"]
    assert base.code is back.code is side.code is Datum.BASE_FACE
    assert base.parameters["faces"] == [face_at(model, (0, 0, -1), 0)]
    assert back.parameters["faces"] == [face_at(model, (-1, 0, 0), 0)]
    # Four levels each way: the baseline holds every one within t, a chain within 3 t.
    for record in (base, back):
        assert [lv.position for lv in record.levels] == ([0, 10, 20, 30] if record is base
                                                          else [0, 20, 40, 60])
        scheme = record.parameters["scheme"]
        assert scheme.code is Datum.BASELINE_SMALLER_W
        assert scheme.parameters["w_datum"] == 1 and scheme.parameters["w_chain"] == 3
        assert record.struts == ((0, 1), (0, 2), (0, 3))
    # Across the depth the block is symmetric, but stands on its face at y = 0.
    assert side.symmetric and side.parameters["symmetry"].parameters["position"] == 20
    assert side.parameters["scheme"].code is Datum.BASELINE_EQUAL_W
    assert not base.symmetric and not back.symmetric


def test_a_hard_interface_plane_is_the_datum_and_the_scheme_runs_from_it():
    model = prism(STEPS, 40)
    riser = face_at(model, (1, 0, 0), 40)
    record = datum_along(model, (1, 0, 0), {riser: "HardInterface"})
    assert record.code is Datum.HARD_INTERFACE_PLANE and record.parameters["faces"] == [riser]
    assert record.datum_index == 2 and record.parameters["position"] == 40
    assert record.struts == ((2, 0), (2, 1), (2, 3))
    scheme = record.parameters["scheme"]
    assert scheme.parameters["w_datum"] == 1 and scheme.parameters["w_chain"] == 2
    assert sentence(record) == (
        f"datum along X: {riser}, a hard interface, at 40 (4.5.1); datum dimensioning: "
        "W = 1 t against 2 t for a chain of the 4 levels (4.4)")


def test_without_a_plane_facing_the_negative_side_the_plane_of_symmetry_is_the_datum():
    # A hexagonal prism with corners on x: no face is normal to x.
    hexagon = [(10 * math.cos(math.radians(a)), 10 * math.sin(math.radians(a)))
               for a in range(0, 360, 60)]
    model = prism(hexagon, 30)
    assert levels_along(model, (1, 0, 0)) == ()
    record = datum_along(model, (1, 0, 0), {})
    assert record.code is Datum.SYMMETRY_PLANE and record.parameters["position"] == pytest.approx(0)
    assert record.symmetric and len(record.levels) == 1
    assert sentence(record).startswith("datum along X: the plane of symmetry at 0")


def test_the_record_words_and_stores_as_report_json_does():
    record = datums(prism(STEPS, 40))[0]
    stored = record_dict(record)
    assert stored["code"] == "Datum.BASE_FACE"
    assert stored["parameters"]["scheme"]["code"].startswith("Datum.BASELINE")
    assert sentence(stored) == sentence(record)
