"""How the placement judges one candidate (algorithms/dimensioning/field.py, weights.py):
faults forbidden, the rest weighed in mm of projection line (ADR 0012)."""
from __future__ import annotations

import pytest

from algorithms.dimensioning.field import Field, Role, strokes_of
from algorithms.dimensioning.weights import (AVERSION, INTERSECTION_LIMIT, PULL, assess,
                                             pulled_length)
from algorithms.drawing.primitives import Arc, Dimension, DimensionKind, Line, LineKind


def horizontal(y: float, x0: float = 0.0, x1: float = 40.0, extension=()) -> Dimension:
    return Dimension(DimensionKind.LINEAR, x1 - x0, f"{x1 - x0:g}", "V",
                     ((x0, y), (x1, y)), extension, name="candidate")


def field_of(*curves) -> Field:
    field = Field((0.0, -100.0, 200.0, 100.0))
    field.add_curves(curves, lambda p: p)
    return field


def verticals(n: int, kind=LineKind.VISIBLE):
    """n short lines across the candidate's line, below its text."""
    return [Line((5.0 + 5 * i, -5.0), (5.0 + 5 * i, 0.5), kind) for i in range(n)]


def test_a_clear_candidate_costs_its_projection_lines_only():
    dim = horizontal(0.0, extension=(((0.0, 10.0), (0.0, -2.0)), ((40.0, 10.0), (40.0, -2.0))))
    verdict = assess(strokes_of(dim), field_of())
    assert verdict.faults == () and verdict.intersections == 0
    assert verdict.cost == pytest.approx(PULL * 24.0) == pytest.approx(
        PULL * pulled_length(strokes_of(dim)))


def test_each_edge_crossed_costs_its_aversion_up_to_the_intersection_limit():
    at_limit = assess(strokes_of(horizontal(0.0)), field_of(*verticals(INTERSECTION_LIMIT)))
    assert at_limit.faults == () and at_limit.intersections == INTERSECTION_LIMIT
    assert at_limit.cost == pytest.approx(INTERSECTION_LIMIT * AVERSION[Role.EDGE])
    over = assess(strokes_of(horizontal(0.0)), field_of(*verticals(INTERSECTION_LIMIT + 1)))
    assert over.faults == ("over the intersection limit",)


def test_hatching_is_avoided_more_than_an_edge_and_a_centre_line_less():
    cost = {kind: assess(strokes_of(horizontal(0.0)), field_of(*verticals(1, kind))).cost
            for kind in (LineKind.VISIBLE, LineKind.HATCH, LineKind.CENTRE)}
    assert cost[LineKind.HATCH] > cost[LineKind.VISIBLE] > cost[LineKind.CENTRE] > 0


def test_a_line_on_a_centre_line_is_rejected_absolutely_10_3_6():
    field = field_of(Line((-10.0, 0.2), (60.0, 0.2), LineKind.CENTRE))
    assert "superposed on a line" in assess(strokes_of(horizontal(0.0)), field).faults
    assert assess(strokes_of(horizontal(3.0)), field).faults == ()


def test_a_text_struck_by_a_line_or_on_another_text_or_off_the_frame_is_a_fault():
    dim = horizontal(0.0)
    box = dim.text_box()
    middle = (box[0] + box[2]) / 2
    through_text = field_of(Line((middle, box[1] - 5), (middle, box[3] + 5), LineKind.VISIBLE))
    assert "text struck" in assess(strokes_of(dim), through_text).faults
    beside = field_of(Line((box[2] + 2, box[1] - 5), (box[2] + 2, box[3] + 5), LineKind.VISIBLE))
    assert "text struck" not in assess(strokes_of(dim), beside).faults
    texts = field_of()
    texts.add_text(box)
    assert "text on text" in assess(strokes_of(dim), texts).faults
    assert "text off the frame" in assess(strokes_of(horizontal(99.0)), field_of()).faults


def test_a_dimension_line_crossing_another_is_a_fault_touching_is_not():
    field = field_of()
    field.add(strokes_of(Dimension(DimensionKind.LINEAR, 20, "20", "V", ((20.0, -10.0),
                                                                         (20.0, 10.0)))), 7)
    assert "crosses a dimension line" in assess(strokes_of(horizontal(0.0)), field).faults
    field.remove(7)
    field.add(strokes_of(Dimension(DimensionKind.LINEAR, 20, "20", "V", ((40.0, 0.0),
                                                                         (60.0, 0.0)))), 8)
    assert "crosses a dimension line" not in assess(strokes_of(horizontal(0.0)), field).faults


def test_a_line_through_a_joint_of_an_arcs_chords_still_crosses_the_arc():
    """The arc is held as 10-degree chords; the line crosses it exactly where two meet
    (at 90 degrees), which the ends' slack must not hide."""
    arc = Arc((20.0, -30.0), 30.0, 0.0, 180.0, LineKind.VISIBLE)
    upright = Dimension(DimensionKind.LINEAR, 20, "20", "V", ((20.0, -10.0), (20.0, 10.0)),
                        name="candidate", text_rotation_deg=90.0, text_position=(20.0, 20.0))
    verdict = assess(strokes_of(upright), field_of(arc))
    assert verdict.intersections == 1
    assert verdict.cost == pytest.approx(AVERSION[Role.EDGE])
