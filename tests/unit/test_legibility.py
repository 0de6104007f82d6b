"""Legibility measured on the finished sheet (issue 14 item 6), on hand-made sheets: each
fault found where it is, and none where the sheet is clean."""
from __future__ import annotations

import pytest

from algorithms.drawing.primitives import (Dimension, DimensionKind, Drawing, Line, LineKind,
                                           Sheet, Text, TitleBlock, View, ViewKind)
from algorithms.output.legibility import measure_legibility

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
