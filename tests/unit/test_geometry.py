"""The shared geometry: unit vectors, parallel and square lines, one surface, tolerances."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from algorithms.geometry import (
    ANGULAR_TOLERANCE,
    Tolerances,
    any_perpendicular,
    canonical_direction,
    coaxial,
    distance_to_line,
    parallel,
    perpendicular,
    same_surface,
    unit,
)
from algorithms.model.brep import Surface, SurfaceKind

from .polyhedra import BOX_FACES, box_points, polyhedron

FREECAD = Tolerances.for_model(1e-7, 100.0)
COARSE = Tolerances.for_model(1e-3, 100.0)


def turned(angle: float) -> tuple[float, float, float]:
    """The z axis turned by ``angle`` radians towards x."""
    return (math.sin(angle), 0.0, math.cos(angle))


def test_unit_scales_to_length_one_and_keeps_a_zero_vector_zero():
    assert unit((3.0, 0.0, 4.0)).tolist() == [0.6, 0.0, 0.8]
    assert unit((0.0, 0.0, 0.0)).tolist() == [0.0, 0.0, 0.0]
    rows = unit(np.array([[0.0, 2.0, 0.0], [0.0, 0.0, 0.0]]))
    assert rows.tolist() == [[0.0, 1.0, 0.0], [0.0, 0.0, 0.0]]
    assert not np.isnan(rows).any()


def test_a_zero_vector_is_neither_parallel_nor_perpendicular():
    for test in (parallel, perpendicular):
        assert not test((0, 0, 0), (1, 0, 0))
        assert not test((1, 0, 0), (0, 0, 0))
    assert not coaxial((0, 0, 0), (0, 0, 0), (0, 0, 0), (0, 0, 1))


def test_antiparallel_lines_are_parallel():
    assert parallel((0, 0, 1), (0, 0, -5))
    assert not perpendicular((0, 0, 1), (0, 0, -5))
    assert perpendicular((1, 0, 0), (0, -2, 0))


@pytest.mark.parametrize("tolerance", [ANGULAR_TOLERANCE, math.radians(0.5)])
def test_near_parallel_and_near_square_at_the_tolerance(tolerance):
    assert parallel((0, 0, 1), turned(0.9 * tolerance), tolerance)
    assert not parallel((0, 0, 1), turned(1.1 * tolerance), tolerance)
    assert perpendicular((1, 0, 0), turned(0.9 * tolerance), tolerance)
    assert not perpendicular((1, 0, 0), turned(1.1 * tolerance), tolerance)


def test_canonical_direction_and_a_perpendicular():
    assert canonical_direction((0.0, -1.0, 0.0)).tolist() == [0.0, 1.0, 0.0]
    assert canonical_direction((-1.0, 1.0, 0.0)).tolist() == [1.0, -1.0, 0.0]   # x first on ties
    for d in ((0, 0, 1), (1, 1, 0), (0.3, -0.4, 0.866)):
        p = any_perpendicular(d)
        assert np.linalg.norm(p) == pytest.approx(1.0) and perpendicular(p, d)


def test_distance_to_line_and_coaxial():
    assert distance_to_line((3, 4, 7), (0, 0, 0), (0, 0, 2)) == pytest.approx(5.0)
    assert coaxial((0, 0, 0), (0, 0, 1), (0, 0, 9), (0, 0, -1))
    assert not coaxial((0, 0, 0), (0, 0, 1), (1e-5, 0, 9), (0, 0, 1), FREECAD)
    assert coaxial((0, 0, 0), (0, 0, 1), (1e-5, 0, 9), (0, 0, 1), COARSE)


def plane(origin, normal):
    return Surface(SurfaceKind.PLANE, origin, normal)


def cylinder(origin, axis, radius):
    return Surface(SurfaceKind.CYLINDER, origin, axis, radius)


def cone(apex, axis, semi_angle):
    return Surface(SurfaceKind.CONE, apex, axis, semi_angle=semi_angle)


@pytest.mark.parametrize("a, b, same", [
    # The halves of a split cylinder, whatever point of the axis each keeps.
    (cylinder((0, 0, 0), (0, 0, 1), 5), cylinder((0, 0, 8), (0, 0, -1), 5), True),
    (cylinder((0, 0, 0), (0, 0, 1), 5), cylinder((0, 0, 0), (0, 0, 1), 5.01), False),
    # One plane whichever side its material lies: the section strategies' old copy said
    # no; the faces' sides are their callers' concern.
    (plane((0, 0, 2), (0, 0, 1)), plane((5, 5, 2), (0, 0, -1)), True),
    (plane((0, 0, 2), (0, 0, 1)), plane((0, 0, 2.001), (0, 0, 1)), False),
    # Cones: one apex, axis line and unsigned semi-angle (OCCT's cone is the double cone);
    # the section strategies' old copy took any two cones on one axis line as one.
    (cone((0, 0, 0), (0, 0, 1), 0.5), cone((0, 0, 0), (0, 0, -1), -0.5), True),
    (cone((0, 0, 0), (0, 0, 1), 0.5), cone((0, 0, 3), (0, 0, 1), 0.5), False),
    (cone((0, 0, 0), (0, 0, 1), 0.5), cone((0, 0, 0), (0, 0, 1), 0.6), False),
    # Spheres by their centre (their axis means nothing), tori by both radii: the old
    # strategies' copy compared only axis lines and the major radius.
    (Surface(SurfaceKind.SPHERE, (0, 0, 0), radius=4), Surface(SurfaceKind.SPHERE, (0, 0, 3),
                                                              radius=4), False),
    (Surface(SurfaceKind.TORUS, (0, 0, 0), (0, 0, 1), 10, 2),
     Surface(SurfaceKind.TORUS, (0, 0, 0), (0, 0, -1), 10, 2), True),
    (Surface(SurfaceKind.TORUS, (0, 0, 0), (0, 0, 1), 10, 2),
     Surface(SurfaceKind.TORUS, (0, 0, 0), (0, 0, 1), 10, 3), False),
    # Axes 1e-4 rad apart are not one (the strategies' old test, 1 - |cos| < 1e-6, let
    # 1.4e-3 rad through).
    (cylinder((0, 0, 0), (0, 0, 1), 5), cylinder((0, 0, 0), turned(1e-4), 5), False),
    (Surface(SurfaceKind.OTHER, type_name="BSplineSurface"),
     Surface(SurfaceKind.OTHER, type_name="BSplineSurface"), False),
    (plane((0, 0, 0), (0, 0, 1)), cylinder((0, 0, 0), (0, 0, 1), 5), False),
])
def test_same_surface(a, b, same):
    assert same_surface(a, b, FREECAD) is same
    assert same_surface(b, a, FREECAD) is same


def test_same_surface_follows_the_model_tolerance():
    a, b = cylinder((0, 0, 0), (0, 0, 1), 5), cylinder((5e-5, 0, 0), (0, 0, 1), 5)
    assert not same_surface(a, b, FREECAD)
    assert same_surface(a, b, COARSE)


def test_tolerances_of_a_freecad_model_are_the_values_the_tests_were_written_with():
    assert FREECAD == Tolerances() == Tolerances(1e-6, 1e-6, 1e-6)
    assert Tolerances.for_model(1e-9, 100.0) == FREECAD          # never below the kernel's
    assert Tolerances.for_model(1e-7, 0.0).angular == ANGULAR_TOLERANCE


def test_tolerances_follow_a_coarse_model():
    assert COARSE.linear == pytest.approx(1e-2)
    assert COARSE.angular == pytest.approx(1e-4)                 # 1e-2 mm across 100 mm
    assert COARSE.relative == FREECAD.relative                   # numeric, not the model's
    assert FREECAD.at_scale(500.0) == pytest.approx(5e-4)
    assert FREECAD.at_scale(0.5) == pytest.approx(1e-6)
    assert COARSE.at_scale(500.0) == pytest.approx(1e-2)


@pytest.mark.parametrize("field", ["linear", "angular", "relative"])
def test_tolerances_must_be_positive(field):
    with pytest.raises(ValueError, match=field):
        Tolerances(**{field: 0.0})


def test_a_model_derives_its_tolerances_from_its_kernel_tolerance_and_size():
    box = polyhedron(box_points(0, 0, 0, 36, 48, 80), BOX_FACES)     # a 100 mm diagonal
    assert box.tolerances == FREECAD
    assert replace(box, tolerance=1e-3).tolerances == COARSE
