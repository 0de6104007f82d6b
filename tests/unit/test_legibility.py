"""Legibility measured on the finished sheet (issue 14 item 6), on hand-made sheets: each
fault found where it is, and none where the sheet is clean."""
from __future__ import annotations

import math

import pytest

from algorithms.drawing.primitives import (
    Dimension,
    DimensionKind,
    Drawing,
    Line,
    LineKind,
    Sheet,
    Text,
    TitleBlock,
    View,
    ViewKind,
)
from algorithms.output.legibility import CLEARANCE_MM, measure_legibility

V = LineKind.VISIBLE
# A 100 x 40 outline at 1:1, its lower left corner at (100, 150) on an A3 sheet.
BLOCK = View("Front", ViewKind.EXTERIOR, (0, -1, 0), (0, 0, 1), 1.0, (100.0, 150.0), (
    Line((0, 0), (100, 0), V), Line((100, 0), (100, 40), V), Line((100, 40), (0, 40), V),
    Line((0, 40), (0, 0), V)))


def length(name, y, x0=100.0, x1=200.0, text_x=None):
    """A horizontal dimension below the block, its line at height ``y``."""
    return Dimension(DimensionKind.LINEAR, x1 - x0, f"{x1 - x0:g}", "Front", ((x0, y), (x1, y)),
                     (((x0, 149.0), (x0, y - 2)), ((x1, 149.0), (x1, y - 2))),
                     text_position=(text_x if text_x is not None else (x0 + x1) / 2, y + 1),
                     name=name)


def sheet(*dimensions, texts=()):
    return Drawing(Sheet("A3"), TitleBlock("Block"), (BLOCK,), tuple(dimensions), tuple(texts))


def test_a_clean_sheet_has_no_fault_and_its_gap():
    measured = measure_legibility(sheet(length("outer", 133.0), length("inner", 140.0,
                                                                        120.0, 180.0)))
    assert measured.legible and measured.min_gap_mm == pytest.approx(7.0)


def test_texts_on_texts_and_lines_through_texts_are_found():
    measured = measure_legibility(sheet(length("a", 140.0), length("b", 141.5),
                                        texts=[Text((150.0, 144.0), "A", 3.5)]))
    assert ("a", "b") in measured.text_overlaps
    assert ("a", "b", "dimension-line") in measured.text_struck   # b's line runs through a's text
    assert not measured.legible


def test_crossing_dimension_lines_and_outlines_and_texts_off_the_frame():
    through = Dimension(DimensionKind.LINEAR, 60.0, "60", "Front", ((150.0, 130.0), (150.0, 200.0)),
                        text_position=(147.0, 165.0), text_rotation_deg=90.0, name="up")
    measured = measure_legibility(sheet(length("a", 140.0), through,
                                        length("far", 5.0, 100.0, 200.0)))
    assert measured.line_crossings == (("a", "up"),)
    assert measured.crossing_outlines == ("up",)     # it runs through the block's outline
    assert measured.off_frame == ("far",)            # below the frame's 10 mm margin


def test_leaders_on_one_line_do_not_cross():
    # Belt_Tensioner Part_1's hole.2 leader and radius.5 dimension line, as placed: both
    # along 45 degrees through one centre, collinear but for their floating point.
    hole = Dimension(DimensionKind.DIAMETER, 12.0, "M12", "Front",
                     ((288.5576380407001, 127.1062445840514), (320.9513934566487, 159.5)),
                     text_position=(325.3638934566487, 160.5), name="hole.2",
                     leader=((288.5576380407001, 127.1062445840514),
                             (320.9513934566487, 159.5), (329.7763934566487, 159.5)))
    radius = Dimension(DimensionKind.RADIUS, 16.0, "R16", "Front",
                       ((284.9513934566487, 123.5), (296.2651019556335, 134.81370849898477)),
                       text_position=(289.9011409249545, 129.86396103067895),
                       text_rotation_deg=45.0, name="radius.5")
    assert measure_legibility(sheet(hole, radius)).line_crossings == ()


def test_a_line_along_a_texts_clearance_does_not_strike_it():
    # An extension line exactly the clearance inside a text's box (as bracket_assembly's
    # Y.feature.2 and Y.location.7 are placed) touches the shrunk box: it does not strike.
    text = length("a", 140.0)
    x0 = text.text_box()[0] + CLEARANCE_MM
    along = Dimension(DimensionKind.LINEAR, 5.0, "5", "Front", ((x0 - 20.0, 120.0), (x0, 120.0)),
                      ((((x0, 160.0), (x0, 118.0))),), text_position=(x0 - 10.0, 121.0),
                      name="along")
    assert measure_legibility(sheet(text, along)).text_struck == ()


def test_a_leader_crossing_an_arc_near_a_joint_of_its_chords_crosses_it():
    # CTC01's angle.1 and radius.2: the leader crosses the arc at 100.55 degrees, 20 from
    # its end but 0.09 mm from the joint of the 10-degree chords the arc is measured by.
    centre = (269.0, 230.672)
    ends = tuple((centre[0] + 10.0 * math.cos(math.radians(a)),
                  centre[1] + 10.0 * math.sin(math.radians(a))) for a in (60.0, 120.0))
    angle = Dimension(DimensionKind.ANGLE, 60.0, "60", "Front", ends, arc_centre=centre,
                      name="angle")
    leader = ((288.465, 219.207), (116.0, 391.672), (100.35, 391.672))
    radius = Dimension(DimensionKind.RADIUS, 5.0, "R5", "Front", leader[:2],
                       text_position=(108.0, 392.672), name="radius", leader=leader)
    assert measure_legibility(sheet(angle, radius)).line_crossings == (("angle", "radius"),)
