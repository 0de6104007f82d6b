"""Hole patterns and thread inference without FreeCAD: holes stood in by records with a
signature, an axis and an entry point, on a polyhedral 100 x 80 x 20 plate."""
from __future__ import annotations

import math
from dataclasses import dataclass

import pytest

from algorithms.features.hole_patterns import hole_patterns
from algorithms.features.holes import thread_for_diameter
from tests.unit.polyhedra import BOX_FACES, box_points, polyhedron

PLATE = polyhedron(box_points(0, 0, 0, 100, 80, 20), BOX_FACES)


@dataclass(frozen=True)
class _Hole:
    entry_point: tuple[float, float, float]
    signature: tuple = ("through", 6.0)
    axis: tuple[float, float, float] = (0.0, 0.0, -1.0)

    @property
    def faces(self) -> tuple[str, ...]:
        return (f"hole at {self.entry_point}",)


def _holes(points, **kwargs) -> list[_Hole]:
    return [_Hole((x, y, 20.0), **kwargs) for x, y in points]


def _only_pattern(holes):
    (pattern,) = hole_patterns(PLATE, holes)
    return pattern


@pytest.mark.parametrize("diameter, designation, source", [
    (6.8, "M8", "tapping_drill"), (10.2, "M12", "tapping_drill"), (3.3, "M4", "tapping_drill"),
    (6.647, "M8", "minor_diameter"), (8.376, "M10", "minor_diameter"),
])
def test_a_tapping_size_is_a_candidate_coarse_thread(diameter, designation, source):
    thread = thread_for_diameter(diameter)
    assert (thread.designation, thread.source) == (designation, source)


@pytest.mark.parametrize("diameter", [17.5, 6.6, 9.0, 5.0, 14.0, 6.0, 6.85])
def test_clearance_round_and_other_sizes_claim_no_thread(diameter):
    # 17.5 is M20's drill and M16's clearance; 5.0 and 14.0 are round (M6, M16 drills).
    assert thread_for_diameter(diameter) is None


def test_a_2_by_3_grid_runs_along_x():
    grid = _only_pattern(_holes([(20 + 25 * i, 20 + 30 * j) for i in range(3) for j in range(2)]))
    assert grid.kind == "grid" and grid.count == 6
    assert (grid.layout.rows, grid.layout.columns) == (2, 3)
    assert (grid.layout.column_pitch, grid.layout.row_pitch) == pytest.approx((25.0, 30.0))


def test_a_turned_grid_is_found_along_its_own_rows():
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    points = [(30 + 20 * i * c - 15 * j * s, 20 + 20 * i * s + 15 * j * c)
              for i in range(3) for j in range(2)]
    pattern = _only_pattern(_holes(points))
    assert pattern.kind == "grid" and {pattern.layout.rows, pattern.layout.columns} == {2, 3}
    assert sorted((pattern.layout.column_pitch, pattern.layout.row_pitch)) == pytest.approx([15, 20])


def test_a_row_of_three_is_a_one_row_grid():
    pattern = _only_pattern(_holes([(10, 40), (30, 40), (50, 40)]))
    assert (pattern.kind, pattern.layout.rows, pattern.layout.columns) == ("grid", 1, 3)
    assert pattern.layout.row_pitch == 0.0


def test_a_grid_with_a_hole_missing_or_uneven_is_only_the_same():
    points = [(20 + 25 * i, 20 + 30 * j) for i in range(3) for j in range(2)][:-1]
    assert _only_pattern(_holes(points)).kind == "same"
    assert _only_pattern(_holes([(10, 40), (30, 40), (60, 40), (20, 70)])).kind == "same"


def test_six_on_a_circle_with_no_bore_are_a_pitch_circle():
    points = [(50 + 30 * math.cos(math.radians(60 * k)), 40 + 30 * math.sin(math.radians(60 * k)))
              for k in range(6)]
    circle = _only_pattern(_holes(points)).layout
    assert circle.diameter == pytest.approx(60.0) and circle.equally_spaced
    assert circle.start_angle_deg == pytest.approx(0.0)
    assert circle.centre[:2] == pytest.approx((50, 40))


def test_a_square_with_no_bore_at_its_centre_is_a_grid():
    assert _only_pattern(_holes([(30, 20), (70, 20), (30, 60), (70, 60)])).kind == "grid"


def test_pairs_mirrored_about_a_mid_plane_of_the_part_or_not():
    pair = _only_pattern(_holes([(50, 10), (50, 70)]))
    assert pair.kind == "mirrored_pair" and pair.layout.normal == (0.0, 1.0, 0.0)
    assert _only_pattern(_holes([(10, 10), (50, 70)])).kind == "same"


def test_holes_of_other_signatures_or_alone_make_no_pattern_together():
    holes = _holes([(20, 40), (80, 40)]) + _holes([(50, 20)], signature=("through", 8.0))
    (pattern,) = hole_patterns(PLATE, holes)
    assert pattern.count == 2 and pattern.faces == tuple(sorted(h.faces[0] for h in holes[:2]))
