"""Ribs cut lengthwise (thesis 8.3.3): the three tests on hand-built cut solids.

Each solid is what is left behind a section plane at x = 40 seen from +x (view u = y,
v = z): a plate 40 x 60 x 10 carrying a fin that runs along y from 20 to 40, whose cross
section in the xz plane is a given profile, cut on the plane.
"""
from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from algorithms.decisions.hatching import hatch_lines
from algorithms.drawing.primitives import Line, LineKind, ViewKind
from algorithms.drawing.views import view_spec
from algorithms.features.ribs import RIB_FACTOR, face_outline, find_ribs
from algorithms.model.brep import Surface, SurfaceKind

from .polyhedra import BOX_FACES, box_points, polyhedron

SPEC = view_spec("Section", ViewKind.SECTION, (1.0, 0.0, 0.0))
PLANE_X = 40.0
#: A fin 8 thick cut on its middle: its far side 4 behind the plane, 20 high.
THIN_FIN = [(36, 10), (40, 10), (40, 30), (36, 30)]


def plate_with_fin(profile):
    """The cut solid: the profile runs counter-clockwise in (x, z) from (x0, 10) to
    (40, 10) and (40, top), the fin's foot on the plate and its cut edge on the plane."""
    n = len(profile)
    points = (box_points(0, 0, 0, PLANE_X, 60, 10) + [(x, 20, z) for x, z in profile]
              + [(x, 40, z) for x, z in profile])
    near, far = list(range(8, 8 + n)), list(range(8 + n, 8 + 2 * n))
    faces = [BOX_FACES[0], BOX_FACES[2], BOX_FACES[4], BOX_FACES[5],  # bottom, y = 0, 60, x = 0
             [[4, 5, near[1], near[0], far[0], far[1], 6, 7]],       # plate top round the fin
             [[1, 2, 6, far[1], far[2], near[2], near[1], 5]],       # the cut face, x = 40
             [near], [far[::-1]]]                                     # the fin's sides
    faces += [[[near[i], far[i], far[(i + 1) % n], near[(i + 1) % n]]] for i in range(2, n)]
    return polyhedron(points, faces)


def face_facing(model, normal, x):
    """The plane face with outward ``normal`` through x."""
    return next(f for f in model.faces if np.allclose(f.normal, normal)
                and abs(f.normal_point[0] - x) < 1e-9)


def cut_loops(model):
    cut = face_facing(model, (1, 0, 0), PLANE_X)
    return [list(loop) for loop in face_outline(model, cut.id, SPEC)]


def ribs_of(model):
    return find_ribs(model, SPEC, PLANE_X, cut_loops(model))


def test_a_thin_fin_cut_on_its_middle_is_a_rib():
    model = plate_with_fin(THIN_FIN)
    finding = ribs_of(model)
    rib_face = face_facing(model, (-1, 0, 0), 36.0)
    assert [rib.face for rib in finding.found] == [rib_face.id]
    tests = finding.found[0].tests
    assert tests["a"]["normal_along_view"] == -1.0
    assert tests["b"]["outline_points_outside"] == tests["b"]["cut_boundary_points_inside"] == 0
    assert tests["c"]["depth_behind_plane"] == 4.0 and tests["c"]["cut_depth"] == 40.0
    assert tests["c"]["relative_distance"] == 0.1 <= RIB_FACTOR
    # The far end of the plate is covered by the cut face but lies at relative distance 1.
    end = face_facing(model, (-1, 0, 0), 0.0)
    assert {c.face: c.failed for c in finding.rejected} == {end.id: ("c",)}


def test_the_rib_outline_bounds_an_island_of_the_hatching():
    model = plate_with_fin(THIN_FIN)
    finding = ribs_of(model)
    rib = finding.found[0]
    assert len(rib.outline) == 1 and len(rib.outline[0]) == 4
    assert all(line.kind is LineKind.VISIBLE for loop in rib.outline for line in loop)
    # Only the foot of the fin, on the plate's top, separates it from hatched material.
    (junction,) = finding.junction_lines()
    assert sorted([junction.start, junction.end]) == [(20.0, 10.0), (40.0, 10.0)]
    pitch = 1.0
    lines = hatch_lines(cut_loops(model), 45.0, pitch, clear=finding.outline_loops())
    for line in lines:
        u, v = np.mean([line.start, line.end], axis=0)
        assert not (20 < u < 40 and 10 < v < 30), (u, v)
    # The plate's cut area, 60 x 10: the fin's 20 x 20 is left out.
    assert sum(l.length() for l in lines) * pitch == pytest.approx(600.0, rel=0.02)


def test_a_fin_rounded_at_the_back_is_not_flat():
    model = plate_with_fin(THIN_FIN)
    far_side = face_facing(model, (-1, 0, 0), 36.0)
    rounded = dataclasses.replace(far_side, surface=Surface(SurfaceKind.CYLINDER, radius=10.0))
    model = dataclasses.replace(model, faces=tuple(rounded if f is far_side else f
                                                   for f in model.faces))
    finding = ribs_of(model)
    assert finding.found == ()
    failed = {c.face: c.failed for c in finding.rejected}
    assert failed[far_side.id] == ("a",)


def test_a_fin_that_rises_above_the_cut_behind_the_plane_is_not_within_the_cut_area():
    # A step at x = 38: the fin is 25 high behind it, 20 high at the plane.
    model = plate_with_fin([(36, 10), (40, 10), (40, 30), (38, 30), (38, 35), (36, 35)])
    finding = ribs_of(model)
    assert finding.found == ()
    failed = {c.face: c for c in finding.rejected}
    far_side = failed[face_facing(model, (-1, 0, 0), 36.0).id]
    assert far_side.failed == ("b",)
    assert far_side.tests["b"]["outline_points_outside"] > 0
    assert far_side.tests["c"]["relative_distance"] == 0.1
    # The step itself faces the viewer and lies outside the cut area.
    assert failed[face_facing(model, (1, 0, 0), 38.0).id].failed == ("a", "b")


def test_a_thick_web_is_too_deep_to_be_a_rib():
    model = plate_with_fin([(20, 10), (40, 10), (40, 30), (20, 30)])
    finding = ribs_of(model)
    assert finding.found == ()
    web = {c.face: c for c in finding.rejected}[face_facing(model, (-1, 0, 0), 20.0).id]
    assert web.failed == ("c",)
    assert web.tests["c"]["relative_distance"] == 0.5 > RIB_FACTOR


def test_a_cut_face_with_a_hole_over_the_face_fails_b():
    # A square hole through the fin's cut face, which the fin's far side does not share.
    hole = [(25.0, 15.0), (25.0, 25.0), (35.0, 25.0), (35.0, 15.0)]
    model = plate_with_fin(THIN_FIN)
    loops = cut_loops(model) + [[Line(a, b, LineKind.VISIBLE)
                                 for a, b in zip(hole, hole[1:] + hole[:1])]]
    finding = find_ribs(model, SPEC, PLANE_X, loops)
    assert finding.found == ()
    far_side = {c.face: c for c in finding.rejected}[face_facing(model, (-1, 0, 0), 36.0).id]
    assert far_side.failed == ("b",)
    assert far_side.tests["b"]["cut_boundary_points_inside"] > 0


def test_the_evidence_is_plain_data():
    rib, end = json.loads(json.dumps(ribs_of(plate_with_fin(THIN_FIN)).records()))
    assert rib["rib"] and rib["failed"] == [] and set(rib["tests"]) == {"a", "b", "c"}
    assert rib["junction_lines"] == 1 and rib["junction_length"] == 20.0
    assert rib["tests"]["c"]["rib_factor"] == RIB_FACTOR
    assert not end["rib"] and end["failed"] == ["c"]
