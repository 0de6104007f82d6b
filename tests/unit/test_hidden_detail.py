"""Algorithm G (8.4): hidden detail a dimension needs is kept; the rest is added back
unless it would crowd what is kept (a parallel, b concentric, c tangent)."""
from __future__ import annotations

from algorithms.annotation.centre_lines import with_centre_marks, with_symmetry_lines
from algorithms.dimensioning.hidden_detail import select_hidden_detail
from algorithms.dimensioning.shown import shown_points
from algorithms.drawing.primitives import Arc, Line, LineKind, ViewKind
from algorithms.drawing.views import ViewSpec

HIDDEN, VISIBLE, CENTRE = LineKind.HIDDEN, LineKind.VISIBLE, LineKind.CENTRE
FRONT = ViewSpec("Front", ViewKind.EXTERIOR, (0, -1, 0), (1, 0, 0), (0, 0, 1), (0, 0))


def hidden_line(y, x0=0.0, x1=50.0):
    return Line((x0, y), (x1, y), HIDDEN)


def test_a_hidden_edge_a_dimension_ends_on_is_kept_and_a_crowding_one_left_out():
    needed = hidden_line(10.0)
    crowding = hidden_line(10.5)                  # 0.5 mm away at 1:1: runs into it
    apart = hidden_line(20.0)
    outline = Line((0, 0), (50, 0), VISIBLE)
    detail = select_hidden_detail((outline, crowding, needed, apart), [(0.0, 10.0)], 1.0)
    assert detail.curves == (outline, needed, apart)
    assert (detail.needed, detail.added, detail.left_out) == (1, 1, {"a": 1})
    # At 4:1 the two lines are 2 mm apart on the sheet: both are read, both drawn.
    assert len(select_hidden_detail((crowding, needed), [(0.0, 10.0)], 4.0).curves) == 2


def test_concentric_and_tangent_hidden_detail_is_evidence_against_adding():
    bore = Arc((0, 0), 10.0, 0, 360, HIDDEN)
    counterbore = Arc((0, 0), 10.8, 0, 360, HIDDEN)
    tangent = Line((-20, 10.5), (20, 10.5), HIDDEN)
    detail = select_hidden_detail((bore, counterbore, tangent), [], 1.0,
                                  circles=[((0.0, 0.0), 10.0)])      # the bore's Ø20
    assert detail.curves == (bore,) and detail.left_out == {"b": 1, "c": 1}
    # A location ending at their centre needs the larger circle, the feature's extent.
    located = select_hidden_detail((bore, counterbore), [(0.0, 0.0)], 1.0)
    assert located.curves == (counterbore,) and located.left_out == {"b": 1}


def test_a_views_points_tell_visible_from_hidden():
    shown = shown_points((Line((0, 0), (10, 0), VISIBLE), Arc((5, 5), 2, 0, 360, HIDDEN)))
    assert shown.visibility((10.0, 0.0)) == 2 and shown.visibility((5.0, 5.0)) == 1
    assert shown.visibility((3.0, 3.0)) == 0


def test_a_plane_of_symmetry_is_drawn_across_the_view_in_place_of_a_shorter_centre_line():
    hole_axis = Line((50, -3), (50, 23), CENTRE)
    other = Line((20, -3), (20, 23), CENTRE)
    lines = with_symmetry_lines((hole_axis, other), [((1.0, 0.0, 0.0), 50.0)], FRONT,
                                (0.0, 0.0, 100.0, 20.0), 1.0)
    assert other in lines and hole_axis not in lines
    symmetry = [c for c in lines if c.source == "symmetry"]
    assert [(c.start, c.end) for c in symmetry] == [((50.0, -3.0), (50.0, 23.0))]


def test_an_arc_centre_a_dimension_ends_on_gets_a_centre_mark_once():
    crossed = (Line((-5, 0), (5, 0), CENTRE), Line((0, -5), (0, 5), CENTRE))
    marked = with_centre_marks(crossed, [(0.0, 0.0), (30.0, 0.0), (30.0, 0.0)], 1.0)
    marks = [c for c in marked if c.source == "centre mark"]
    assert len(marks) == 2 and all(abs(c.length() - 6.0) < 1e-9 for c in marks)
