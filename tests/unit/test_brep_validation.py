"""The neutral model and its 3.4-style validation on hand-built solids."""
from dataclasses import replace

import numpy as np

from algorithms.model.brep import EdgeUse, Loop
from algorithms.model.validation import validate

from .polyhedra import BOX_FACES, block_with_square_hole, box_points, polyhedron, unit_cube


def test_cube_is_valid_with_genus_zero():
    report = validate(unit_cube())
    assert report.is_valid, report.problems
    assert (report.vertices, report.edges, report.faces, report.loops) == (8, 12, 6, 6)
    assert report.genus == 0


def test_through_hole_gives_genus_one():
    report = validate(block_with_square_hole())
    assert report.is_valid, report.problems
    assert report.genus == 1
    assert report.as_dict()["euler"]["L"] == 12


def test_adjacency_pairs_every_edge_with_two_faces():
    model = unit_cube()
    assert all(len(model.faces_of_edge(e.id)) == 2 for e in model.edges)
    assert set(model.face("Face1").edge_ids()) <= {e.id for e in model.edges}


def test_missing_face_is_reported_as_open_shell():
    model = polyhedron(box_points(0, 0, 0, 1, 1, 1), BOX_FACES[:-1])
    report = validate(model)
    assert not report.is_valid
    assert any("not closed" in p for p in report.problems)


def test_flipped_face_is_reported_as_orientation_error():
    model = unit_cube()
    face = model.faces[0]
    flipped = Loop(tuple(EdgeUse(u.edge, not u.reversed) for u in reversed(face.loops[0].uses)), True)
    faces = (replace(face, loops=(flipped,)),) + model.faces[1:]
    report = validate(type(model)(faces, model.edges, model.vertices, model.volume))
    assert any("same way in both its faces" in p for p in report.problems)


def test_broken_circuit_is_reported():
    model = unit_cube()
    face = model.faces[0]
    uses = face.loops[0].uses
    broken = Loop((uses[0], uses[2], uses[1], uses[3]), True)
    faces = (replace(face, loops=(broken,)),) + model.faces[1:]
    report = validate(type(model)(faces, model.edges, model.vertices, model.volume))
    assert any("not a closed circuit" in p for p in report.problems)


def test_nodes_and_bounding_box():
    model = block_with_square_hole()
    low, high = model.bounding_box()
    assert np.allclose(low, (0, 0, 0)) and np.allclose(high, (30, 30, 10))
    assert model.nodes().shape == (16, 3)
    assert model.kind_counts() == {"plane": 10}
