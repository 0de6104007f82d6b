"""The CAD-free rules of the draughting history (thesis 10.1, Table 10.2)."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from algorithms.model.brep import Face, Surface, SurfaceKind
from algorithms.model.history_records import (
    CENTRE,
    END,
    NO_GEOMETRY,
    START,
    WHOLE_CURVE,
    HistoryRecord,
    SketchCurve,
    coaxial_faces,
    compose_transformations,
    constraint_value,
    end_faces,
    hole_faces,
    linear_pattern_matrices,
    mirror_matrices,
    planes_in,
    planes_square_to,
    planes_through,
    polar_pattern_matrices,
    primitive_faces,
    share_an_axis,
    sketch_element_name,
    sketch_reach,
    surfaces_coincide,
)

TOL = 1e-6
#: A 80 x 60 rectangle centred on the origin, bottom line first, anticlockwise, and a
#: circle of radius 5 at (20, 10).
RECTANGLE = [SketchCurve("line", (-40, -30), (40, -30)), SketchCurve("line", (40, -30), (40, 30)),
             SketchCurve("line", (40, 30), (-40, 30)), SketchCurve("line", (-40, 30), (-40, -30)),
             SketchCurve("circle", (20, 10), (20, 10), (20, 10))]


def refs(*pairs):
    return list(pairs) + [(NO_GEOMETRY, 0)] * (3 - len(pairs))


def test_record_is_frozen_and_its_dict_has_the_report_keys():
    record = HistoryRecord("Pad", "Length", "Sketch", 20, 0, "Pad", "Length", ("Face6",),
                           ("Edge1", "Edge2"), ("parallel",))
    with pytest.raises(dataclasses.FrozenInstanceError):
        record.value1 = 5  # type: ignore[misc]
    assert record.as_dict() == {
        "operation": "Pad", "option": "Length", "reference": "Sketch", "value1": 20,
        "value2": 0, "source_object": "Pad", "source_property": "Length",
        "faces": ["Face6"], "edges": ["Edge1", "Edge2"], "implied": ["parallel"]}


@pytest.mark.parametrize("geometry, position, name", [
    (0, WHOLE_CURVE, "Edge1"), (2, START, "Edge3.start"), (2, END, "Edge3.end"),
    (4, CENTRE, "Edge5.centre"), (-1, START, "RootPoint"), (-1, WHOLE_CURVE, "H_Axis"),
    (-2, WHOLE_CURVE, "V_Axis"), (-3, WHOLE_CURVE, "ExternalEdge1"),
])
def test_sketch_element_names_are_the_sketchers(geometry, position, name):
    assert sketch_element_name(geometry, position) == name


def test_a_width_between_corners_governs_the_sides_square_to_it():
    reach = sketch_reach("DistanceX", refs((0, START), (0, END)), RECTANGLE)
    assert set(reach.curves) == {1, 3} and reach.centres == () and not reach.corner


def test_a_line_length_governs_its_square_neighbours():
    assert set(sketch_reach("Distance", refs((1, WHOLE_CURVE)), RECTANGLE).curves) == {0, 2}


def test_a_distance_from_a_point_to_a_line_governs_the_line_and_the_square_sides():
    reach = sketch_reach("Distance", refs((1, START), (3, WHOLE_CURVE)), RECTANGLE)
    assert set(reach.curves) == {3, 1}


def test_a_distance_to_a_centre_governs_what_is_turned_about_it():
    reach = sketch_reach("DistanceX", refs((-1, START), (4, CENTRE)), RECTANGLE)
    assert reach.curves == () and reach.centres == ((20, 10),)


def test_a_slanted_line_length_falls_back_to_every_curve_at_its_ends():
    triangle = [SketchCurve("line", (0, 0), (10, 0)), SketchCurve("line", (10, 0), (0, 10)),
                SketchCurve("line", (0, 10), (0, 0))]
    assert set(sketch_reach("Distance", refs((1, WHOLE_CURVE)), triangle).curves) == {0, 1, 2}


@pytest.mark.parametrize("kind, implied", [
    ("Radius", ()), ("Diameter", ()), ("Angle", ()), ("Equal", ("equal size",)),
    ("Parallel", ("parallel",)), ("Perpendicular", ("square",)), ("Tangent", ("tangency",)),
])
def test_constraints_on_curves_govern_the_curves_they_name(kind, implied):
    reach = sketch_reach(kind, refs((0, WHOLE_CURVE), (1, WHOLE_CURVE)), RECTANGLE)
    assert reach.curves == (0, 1) and reach.implied == implied


def test_the_sketch_axes_and_origin_are_datums_governing_nothing():
    reach = sketch_reach("Perpendicular", refs((0, WHOLE_CURVE), (-2, WHOLE_CURVE)), RECTANGLE)
    assert reach.curves == (0,)


def test_a_coincident_corner_governs_the_edge_where_its_curves_meet():
    reach = sketch_reach("Coincident", refs((0, END), (1, START)), RECTANGLE)
    assert set(reach.curves) == {0, 1} and reach.corner and reach.implied == ()


def test_coincident_centres_imply_concentricity():
    circles = RECTANGLE + [SketchCurve("circle", (20, 10), (20, 10), (20, 10))]
    reach = sketch_reach("Coincident", refs((4, CENTRE), (5, CENTRE)), circles)
    assert reach.centres == ((20, 10),) and reach.implied == ("concentric",)


def test_symmetric_corners_govern_every_side_and_imply_symmetry():
    reach = sketch_reach("Symmetric", refs((0, START), (1, END), (-1, START)), RECTANGLE)
    assert set(reach.curves) == {0, 1, 2, 3} and reach.implied == ("symmetry",)


def test_unread_constraints_reach_nothing():
    assert sketch_reach("Horizontal", refs((0, WHOLE_CURVE)), RECTANGLE).curves == ()


@pytest.mark.parametrize("kind, value, recorded", [
    ("Angle", math.pi / 4, 45.0), ("Distance", 12.5, 12.5), ("Radius", 3, 3),
    ("Coincident", 0, 0), ("Parallel", 0, 0),
])
def test_constraint_values_are_recorded_in_mm_and_degrees(kind, value, recorded):
    assert constraint_value(kind, value) == pytest.approx(recorded)


def surface(kind, origin=(0, 0, 0), axis=(0, 0, 1), radius=0.0, minor=0.0, angle=0.0):
    return Surface(kind, origin, axis, radius, minor, angle)


@pytest.mark.parametrize("a, b, same", [
    (surface(SurfaceKind.PLANE), surface(SurfaceKind.PLANE, (5, 7, 0), (0, 0, -1)), True),
    (surface(SurfaceKind.PLANE), surface(SurfaceKind.PLANE, (0, 0, 1)), False),
    (surface(SurfaceKind.PLANE), surface(SurfaceKind.PLANE, axis=(0, 1, 0)), False),
    (surface(SurfaceKind.CYLINDER, radius=4),
     surface(SurfaceKind.CYLINDER, (0, 0, 9), (0, 0, -1), radius=4), True),
    (surface(SurfaceKind.CYLINDER, radius=4), surface(SurfaceKind.CYLINDER, radius=5), False),
    (surface(SurfaceKind.CYLINDER, radius=4),
     surface(SurfaceKind.CYLINDER, (1, 0, 0), radius=4), False),
    (surface(SurfaceKind.CONE, angle=0.5), surface(SurfaceKind.CONE, angle=-0.5), True),
    (surface(SurfaceKind.CONE, angle=0.5), surface(SurfaceKind.CONE, (0, 0, 1), angle=0.5),
     False),
    (surface(SurfaceKind.SPHERE, radius=6), surface(SurfaceKind.SPHERE, radius=6), True),
    (surface(SurfaceKind.TORUS, radius=9, minor=2),
     surface(SurfaceKind.TORUS, radius=9, minor=3), False),
    (surface(SurfaceKind.PLANE), surface(SurfaceKind.CYLINDER, radius=1), False),
])
def test_surfaces_coincide(a, b, same):
    assert surfaces_coincide(a, b, TOL) is same


def test_turned_operands_on_one_axis_share_it():
    bore = surface(SurfaceKind.CYLINDER, (0, 0, -1), radius=15)
    flange = surface(SurfaceKind.CYLINDER, (0, 0, 5), radius=50)
    bolt = surface(SurfaceKind.CYLINDER, (37.5, 0, 0), radius=4.5)
    assert share_an_axis([flange], [bolt, bore], TOL)
    assert not share_an_axis([bolt], [flange, bore], TOL)
    assert not share_an_axis([surface(SurfaceKind.PLANE)], [surface(SurfaceKind.PLANE)], TOL)


def moved(matrix, point):
    return tuple(np.round((matrix @ np.append(point, 1.0))[:3], 9))


def test_a_full_turn_spreads_over_every_occurrence_about_its_axis():
    matrices = polar_pattern_matrices((10, 0, 0), (0, 0, 1), 360, 4)
    assert [moved(m, (20, 0, 5)) for m in matrices] == \
        [(20, 0, 5), (10, 10, 5), (0, 0, 5), (10, -10, 5)]


def test_a_part_turn_runs_from_the_first_to_the_last_occurrence():
    matrices = polar_pattern_matrices((0, 0, 0), (0, 0, 1), 180, 3, reversed_=True)
    assert [moved(m, (1, 0, 0)) for m in matrices] == [(1, 0, 0), (0, -1, 0), (-1, 0, 0)]


def test_a_linear_pattern_spreads_its_length_over_the_gaps():
    matrices = linear_pattern_matrices((2, 0, 0), 40, 3)
    assert [moved(m, (0, 0, 0)) for m in matrices] == [(0, 0, 0), (20, 0, 0), (40, 0, 0)]
    assert len(linear_pattern_matrices((1, 0, 0), 40, 1)) == 1


def test_a_mirror_reflects_in_its_plane():
    original, mirror = mirror_matrices((0, 5, 0), (0, 1, 0))
    assert np.allclose(original, np.eye(4))
    assert moved(mirror, (3, 7, 1)) == (3, 3, 1)
    assert np.linalg.det(mirror[:3, :3]) == pytest.approx(-1)


def test_a_multitransform_applies_each_step_to_the_copies_before_it():
    combined = compose_transformations([
        linear_pattern_matrices((1, 0, 0), 5, 2),
        polar_pattern_matrices((0, 0, 0), (0, 0, 1), 360, 2)])
    assert [moved(m, (10, 0, 0)) for m in combined] == \
        [(10, 0, 0), (15, 0, 0), (-10, 0, 0), (-15, 0, 0)]


def face(kind, point, axis=(0, 0, 1), radius=0.0, origin=None):
    return Face(id="Face", surface=Surface(kind, origin or point, axis, radius),
                normal=axis, normal_point=point, area=1.0, centroid=point, loops=())


#: The solid a Pad of 20 from z = 0 made: bottom, top, four sides.
PAD = [face(SurfaceKind.PLANE, (0, 0, 0), (0, 0, -1)), face(SurfaceKind.PLANE, (0, 0, 20)),
       face(SurfaceKind.PLANE, (40, 0, 10), (1, 0, 0)),
       face(SurfaceKind.PLANE, (-40, 0, 10), (-1, 0, 0)),
       face(SurfaceKind.PLANE, (0, 30, 10), (0, 1, 0)),
       face(SurfaceKind.PLANE, (0, -30, 10), (0, -1, 0))]


def test_plane_selections():
    assert planes_square_to(PAD, (0, 0, 1)) == [0, 1]
    assert planes_in(PAD, (5, 5, 20), (0, 0, 1), TOL) == [1]
    assert planes_through(PAD, (40, 0, 0), (0, 0, 1), TOL) == [2]


def test_end_faces_lie_the_length_away_from_the_sketch():
    assert end_faces(PAD, (0, 0, 0), (0, 0, 1), 20, TOL) == [1]
    assert end_faces(PAD, (0, 0, 0), (0, 0, 1), 7, TOL) == [1]  # none there: every end
    midplane = [face(SurfaceKind.PLANE, (0, 0, -10), (0, 0, -1)), PAD[1]]
    assert end_faces(midplane, (0, 0, 5), (0, 0, 1), 15, TOL) == [0, 1]


def test_primitive_dimensions_choose_their_faces():
    axes = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}
    assert primitive_faces(PAD, "x", (0, 0, 0), axes, TOL) == [2, 3]
    assert primitive_faces(PAD, "z", (0, 0, 0), axes, TOL) == [0, 1]
    wedge = [face(SurfaceKind.CYLINDER, (5, 0, 0), radius=5, origin=(0, 0, 0)),
             face(SurfaceKind.PLANE, (2, 0, 3), (0, 1, 0)),
             face(SurfaceKind.PLANE, (0, 0, 10))]
    assert primitive_faces(wedge, "around", (0, 0, 0), axes, TOL) == [1]
    assert primitive_faces(wedge, "cylinder", (0, 0, 0), axes, TOL) == [0]


def test_faces_turned_about_a_centre():
    bore = face(SurfaceKind.CYLINDER, (29, 0, 10), radius=4, origin=(25, 0, 0))
    boss = face(SurfaceKind.CYLINDER, (10, 0, 10), radius=4, origin=(6, 0, 0))
    assert coaxial_faces([bore, boss, PAD[1]], (25, 0, 20), (0, 0, 1), TOL) == [0]


def test_a_counterbored_hole_splits_into_bore_bottom_and_cut():
    faces = [face(SurfaceKind.CYLINDER, (4, 0, 10), radius=4, origin=(0, 0, 0)),
             face(SurfaceKind.CONE, (2, 0, 1), origin=(0, 0, -1)),
             face(SurfaceKind.CYLINDER, (6, 0, 19), radius=6, origin=(0, 0, 0)),
             face(SurfaceKind.PLANE, (5, 0, 18)),
             face(SurfaceKind.PLANE, (0, 0, 20))]
    depths = [(2, 18), (18, 21.4), (0, 2), (2, 2), (0, 0)]
    parts = hole_faces(faces, depths, 4, TOL)
    assert (parts.bore, parts.bottom, parts.cut) == ((0,), (1,), (2, 3))
    threaded = hole_faces(faces, depths, 3, TOL)  # drilled smaller than the nominal size
    assert threaded.bore == (0,)
