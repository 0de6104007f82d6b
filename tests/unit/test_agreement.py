"""Agreement of two line drawings: shares of length within a tolerance, hand-made curves."""
from __future__ import annotations

import math

import numpy as np
import pytest

from algorithms.drawing.primitives import Arc, Ellipse, Line, LineKind, Polyline
from algorithms.hidden_lines.agreement import agreement, coverage, sample_curve

V, H = LineKind.VISIBLE, LineKind.HIDDEN


def line(x0, y0, x1, y1, kind=V, source=None):
    return Line((x0, y0), (x1, y1), kind, source)


def test_identical_sets_agree_fully():
    curves = [line(0, 0, 10, 0), Arc((5, 5), 3.0, 0.0, 360.0, V)]
    result = agreement(curves, curves, V)
    assert result.a_in_b.share == pytest.approx(1.0)
    assert result.b_in_a.share == pytest.approx(1.0)
    assert result.a_in_b.total_length == pytest.approx(10 + 2 * math.pi * 3, rel=1e-4)
    assert result.a_in_b.disagreements == ()


def test_shift_inside_tolerance_agrees_outside_does_not():
    a = [line(0, 0, 10, 0)]
    assert coverage(a, [line(0, 0.049, 10, 0.049)]).share == pytest.approx(1.0)
    far = coverage(a, [line(0, 0.051, 10, 0.051)])
    assert far.share == pytest.approx(0.0)
    assert far.disagreements[0].length == pytest.approx(10.0, abs=0.05)
    assert far.disagreements[0].gap == pytest.approx(0.051, abs=1e-9)


def test_distance_is_to_segments_not_points():
    # One long chord of B: samples of A far from B's ends are still within tolerance.
    a = [line(0, 0.04, 100, 0.04)]
    b = [Polyline(((0.0, 0.0), (100.0, 0.0)), V)]
    assert coverage(a, b).share == pytest.approx(1.0)


def test_partial_overlap_both_directions_and_runs():
    ours = [line(0, 0, 10, 0, source="Edge1")]
    theirs = [line(4, 0, 20, 0, source="Edge7")]
    result = agreement(ours, theirs, V)
    # Within 0.05 of the end at x=4, so 6.05 of 10 are covered.
    assert result.a_in_b.share == pytest.approx(0.605, abs=0.003)
    assert result.b_in_a.share == pytest.approx(6.05 / 16, abs=0.003)
    worst = result.a_in_b.disagreements[0]
    assert worst.source == "Edge1" and worst.kind is V
    assert worst.length == pytest.approx(3.95, abs=0.03)
    assert worst.start[0] == pytest.approx(0.0) and worst.end[0] == pytest.approx(3.95, abs=0.03)
    assert result.b_in_a.disagreements[0].source == "Edge7"
    assert result.b_in_a.disagreements[0].length == pytest.approx(9.95, abs=0.03)


def test_gap_in_the_middle_is_one_run_and_runs_sort_by_length():
    ours = [line(0, 0, 30, 0, source="Edge1"), line(0, 5, 2, 5, source="Edge2")]
    theirs = [line(0, 0, 10, 0), line(20, 0, 30, 0)]
    cov = coverage(ours, theirs)
    assert [d.source for d in cov.disagreements] == ["Edge1", "Edge2"]
    assert cov.disagreements[0].length == pytest.approx(9.9, abs=0.03)
    assert cov.disagreements[0].middle[0] == pytest.approx(15.0, abs=0.05)
    path = np.array(cov.disagreements[0].path)
    assert 2 <= len(path) <= 48 and np.all((path[:, 0] > 10.0) & (path[:, 0] < 20.0))
    assert cov.disagreements[0].gap == math.inf or cov.disagreements[0].gap > 0.05


def test_arc_agrees_with_its_fine_polyline_not_with_a_coarse_one():
    arc = Arc((0, 0), 20.0, 0.0, 180.0, V)
    fine = Polyline(tuple(arc.point_at(a) for a in np.linspace(0, 180, 181)), V)
    coarse = Polyline(tuple(arc.point_at(a) for a in np.linspace(0, 180, 7)), V)
    assert agreement([arc], [fine], V).a_in_b.share == pytest.approx(1.0)
    assert agreement([arc], [fine], V).b_in_a.share == pytest.approx(1.0)
    # 30 degree chords on r=20 sag by 0.68 mm: only the parts near the vertices agree.
    assert coverage([arc], [coarse]).share < 0.2


def test_full_circle_run_across_the_seam_is_one_disagreement():
    circle = Arc((0, 0), 10.0, 0.0, 360.0, V, source="Edge3")
    theirs = [Arc((0, 0), 10.0, 90.0, 270.0, V)]
    cov = coverage([circle], theirs)
    assert len(cov.disagreements) == 1
    assert cov.disagreements[0].length == pytest.approx(math.pi * 10, abs=0.1)
    assert cov.disagreements[0].middle[0] == pytest.approx(10.0, abs=0.01)


def test_ellipse_against_its_samples():
    ellipse = Ellipse((1, 2), 30.0, 4.0, 25.0, 0.0, 360.0, H, source="Face2")
    pts = sample_curve(ellipse, 0.5, sagitta=0.0005)
    assert np.all(np.diff(np.hypot(*np.diff(pts, axis=0).T)) < 0.5 + 1e-9)
    b = [Polyline(tuple(map(tuple, pts)), H)]
    result = agreement([ellipse], b, H)
    assert result.a_in_b.share == pytest.approx(1.0)
    assert result.b_in_a.share == pytest.approx(1.0)
    assert result.a_in_b.total_length == pytest.approx(ellipse.length(), rel=1e-5)


def test_kinds_are_compared_separately():
    ours = [line(0, 0, 10, 0, V), line(0, 1, 10, 1, H)]
    theirs = [line(0, 0, 10, 0, H), line(0, 1, 10, 1, V)]
    assert agreement(ours, theirs, V).a_in_b.share == pytest.approx(0.0)
    assert agreement(ours, theirs, None).a_in_b.share == pytest.approx(1.0)


def test_empty_sets():
    some = [line(0, 0, 10, 0)]
    assert coverage([], some).share == 1.0 and coverage([], some).total_length == 0.0
    empty_b = coverage(some, [])
    assert empty_b.share == 0.0 and empty_b.disagreements[0].gap == math.inf
    both = agreement([], [], V)
    assert both.a_in_b.share == 1.0 and both.b_in_a.share == 1.0


def circles_and_their_polylines() -> tuple[list, list]:
    """300 circles and each as a 721-point polyline: the workload of this test and of
    tests/bench/merge_and_agreement.py."""
    rng = np.random.default_rng(1)
    centres = rng.uniform(0, 500, size=(300, 2))
    ours = [Arc(tuple(c), 3.0, 0.0, 360.0, V) for c in centres]
    return ours, [Polyline(tuple(a.point_at(t) for t in np.linspace(0, 360, 721)), V)
                  for a in ours]


def test_many_curves_agree_exactly():
    ours, theirs = circles_and_their_polylines()
    result = agreement(ours, theirs, V)
    assert result.a_in_b.share == pytest.approx(1.0)
    assert result.b_in_a.share == pytest.approx(1.0)


def test_bad_tolerance():
    with pytest.raises(ValueError):
        coverage([line(0, 0, 1, 0)], [], tolerance=0.0)
