"""View selection (thesis chapter 6) on matrices and hand-built models: no CAD kernel."""
from __future__ import annotations

import numpy as np
import pytest

from algorithms.decisions.records import C
from algorithms.decisions.view_selection import (
    algorithm_c,
    normal_components,
    parallel_sets,
    view_selection_matrix,
)
from algorithms.features.parallel_surfaces import relative_distances

from .polyhedra import polyhedron

#: Table 6.1 as printed: columns X X' Y Y' Z Z'.
TABLE_6_1 = [
    [0, 0, 0, 1, 0, 1], [0, 0, 0, 1, 1, 0], [0, 0, 1, 0, 0, 1], [0, 0, 1, 0, 1, 0],
    [0, 1, 0, 0, 0, 1], [0, 1, 0, 0, 1, 0], [1, 0, 0, 0, 0, 1], [1, 0, 0, 0, 1, 0],
    [0, 1, 0, 1, 0, 0], [0, 1, 1, 0, 0, 0], [1, 0, 0, 1, 0, 0], [1, 0, 1, 0, 0, 0],
    [0, 1, 0, 1, 0, 1], [0, 1, 0, 1, 1, 0], [0, 1, 1, 0, 0, 1], [0, 1, 1, 0, 1, 0],
    [1, 0, 0, 1, 0, 1], [1, 0, 0, 1, 1, 0], [1, 0, 1, 0, 0, 1], [1, 0, 1, 0, 1, 0],
]
#: Table 6.2 (Fig. 6.1): visible/hidden normal, visible/hidden parallel, visible inclined.
TABLE_6_2 = [[1, 1, 6, 0, 1], [1, 1, 6, 0, 0], [2, 1, 5, 0, 1], [1, 2, 5, 0, 0],
             [2, 1, 6, 0, 0], [1, 2, 5, 1, 0]]
#: Table 6.3 as printed.
TABLE_6_3 = [
    [2, 4, 10, 1, 0], [3, 3, 11, 0, 0], [3, 3, 10, 1, 1], [4, 2, 11, 0, 1],
    [2, 3, 11, 1, 0], [3, 2, 12, 0, 0], [2, 3, 11, 1, 1], [3, 2, 12, 0, 1],
    [2, 3, 11, 0, 0], [3, 2, 11, 0, 1], [2, 3, 11, 0, 1], [3, 2, 11, 0, 2],
    [3, 5, 16, 1, 0], [4, 4, 17, 0, 0], [4, 4, 16, 1, 1], [5, 3, 17, 0, 1],
    [3, 5, 16, 1, 1], [4, 4, 17, 0, 1], [4, 4, 16, 1, 2], [5, 3, 17, 0, 2],
]


def test_view_selection_matrix_is_generated_from_the_axioms_as_table_6_1():
    assert view_selection_matrix().tolist() == TABLE_6_1


def test_consequence_matrix_is_table_6_1_times_table_6_2():
    assert (view_selection_matrix() @ np.array(TABLE_6_2)).tolist() == TABLE_6_3


def l_prism():
    """An L profile (y, z) extruded along x: 8 plane faces."""
    profile = [(0, 0), (60, 0), (60, 10), (10, 10), (10, 60), (0, 60)]
    n = len(profile)
    points = [(0, y, z) for y, z in profile] + [(80, y, z) for y, z in profile]
    faces = [[list(range(n))[::-1]], [list(range(n, 2 * n))]]
    faces += [[[i, (i + 1) % n, n + (i + 1) % n, n + i]] for i in range(n)]
    return polyhedron(points, faces)


def test_parallel_sets_are_ranked_by_count():
    sets = parallel_sets(l_prism())
    counts = [(tuple(np.round(s.direction, 6)), s.count) for s in sets]
    # Two end faces on x; three y-faces (0, 10, 60) and three z-faces (0, 10, 60).
    assert sorted(counts, key=lambda c: c[0]) == [((0, 0, 1), 3), ((0, 1, 0), 3), ((1, 0, 0), 2)]
    assert sets[-1].count == 2
    assert sum(s.count for s in sets) == 8


def test_normal_components_and_relative_distances():
    model = l_prism()
    table = normal_components(model, (0, 1, 0))
    # Faces turned to +y: the outer y = 60 end of the base and the flange's y = 10 face.
    assert table["towards_total"] == pytest.approx(2.0)
    assert table["away_total"] == pytest.approx(1.0)
    assert table["exposure_bias"] == pytest.approx((2 / 3, 1 / 3))
    r = relative_distances(model, (0, 1, 0))
    values = sorted(round(v, 6) for v in r.values())
    assert values[0] == 0.0 and values[-1] == 1.0
    flange = next(f.id for f in model.faces if np.allclose(f.normal, (0, 1, 0))
                  and abs(f.centroid[1] - 10) < 1e-9)
    assert r[flange] == pytest.approx(50 / 60)


def test_algorithm_c_rejects_a_direction_normal_to_fewer_than_three_surfaces():
    model = l_prism()
    sets = parallel_sets(model)
    x_set = next(s for s in sets if abs(s.direction[0]) > 0.9)
    verdict = algorithm_c(model, x_set, [s for s in sets if s is not x_set])
    assert not verdict.drawn and verdict.rule.code is C.FEWER_THAN_THREE


def test_algorithm_c_follows_function_classes_first():
    model = l_prism()
    sets = parallel_sets(model)
    x_set = next(s for s in sets if abs(s.direction[0]) > 0.9)
    hard = {x_set.faces[0]: "HardInterface"}
    verdict = algorithm_c(model, x_set, [], hard)
    assert verdict.drawn and verdict.rule.code is C.HARD_INTERFACE
    boundaries = {f: "Boundary" for f in x_set.faces}
    verdict = algorithm_c(model, x_set, [], boundaries)
    assert not verdict.drawn and verdict.rule.code is C.ONLY_BOUNDARIES


def test_viewing_arrow_stands_outside_the_parent_on_the_viewers_side():
    from algorithms.annotation.viewing_arrows import room_for_arrow, viewing_arrow
    from algorithms.drawing.primitives import Projection
    from algorithms.drawing.views import standard_views

    front = next(s for s in standard_views(Projection.FIRST_ANGLE) if s.name == "Front")
    # An auxiliary viewer on the +x side looks along -x: in the front view (right = +x)
    # the arrow stands right of the view and points left, towards the part.
    bounds = (0.0, 0.0, 100.0, 50.0)
    (shaft, head), letter = viewing_arrow(front, (1.0, 0.0, 0.0), bounds, 2.0, "arrow A")
    assert min(shaft.start[0], shaft.end[0]) > 100.0
    assert shaft.start[0] > shaft.end[0]                  # tail right, head left
    tip = head.points[0]
    assert tip[0] < shaft.end[0] and tip[1] == pytest.approx(25.0)
    assert letter[0] > shaft.start[0]
    widened = room_for_arrow(front, (1.0, 0.0, 0.0), bounds, 2.0)
    assert widened[:2] == bounds[:2] and widened[3] == bounds[3]
    assert widened[2] >= letter[0]


def test_cutting_plane_runs_past_the_outline_with_arrows_towards_the_kept_material():
    from algorithms.annotation.viewing_arrows import CUTTING_PLANE_OVERHANG_MM, cutting_plane
    from algorithms.drawing.primitives import LineKind, Projection
    from algorithms.drawing.views import standard_views

    top = next(s for s in standard_views(Projection.FIRST_ANGLE) if s.name == "Top")
    # A plane y = 0 seen edge-on in the plan (right = +x, up = +y), the section seen from
    # -y (normal (0, -1, 0)): the line runs along x, the arrows point to +y.
    bounds = (-60.0, -40.0, 60.0, 40.0)
    curves, letters = cutting_plane(top, [(-60.0, 0.0, 0.0), (60.0, 0.0, 0.0)],
                                    (0.0, -1.0, 0.0), bounds, 1.0, "section A")
    line = curves[0]
    assert line.kind is LineKind.CUTTING_PLANE
    assert line.points[0] == pytest.approx((-60.0 - CUTTING_PLANE_OVERHANG_MM, 0.0))
    assert line.points[-1] == pytest.approx((60.0 + CUTTING_PLANE_OVERHANG_MM, 0.0))
    heads = [c for c in curves[1:] if c.kind is LineKind.VISIBLE and hasattr(c, "points")]
    assert len(heads) == 2
    for head, end in zip(heads, (line.points[0], line.points[-1])):
        tip = head.points[0]
        assert tip == pytest.approx(end)
        assert all(p[1] <= tip[1] + 1e-9 for p in head.points)     # points up, to +y
    # Beside the arrows, beyond the line's ends, on the viewer's side.
    assert letters[0][0] < line.points[0][0] and letters[1][0] > line.points[-1][0]
    assert all(l[1] < 0 for l in letters)
