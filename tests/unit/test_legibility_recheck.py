"""The independent legibility recheck (tests/legibility_recheck.py) on hand-made report
dicts, and its agreement with the product's measure on a placed plate."""
from __future__ import annotations

import math
from dataclasses import replace

import pytest

from algorithms.dimensioning.items import DimensionScheme
from algorithms.drawing.primitives import Drawing, Sheet, TitleBlock
from algorithms.output.dimension_report import dimension_entries
from algorithms.output.legibility import measure_legibility
from algorithms.output.report import drawing_report
from tests.legibility_recheck import Findings, assert_agrees, assert_legible, recheck
from tests.unit.test_dimension_placement import placed, plate_items

FRAME = [20.0, 10.0, 410.0, 287.0]
TITLE_BLOCK = [230.0, 10.0, 410.0, 50.0]


def entry(name, text_box, *lines, arc=None):
    """A report.json dimension entry: ``lines`` as (role, [points])."""
    return {"name": name, "text_box": list(text_box), "dimension_arc": arc,
            "drawn_lines": [{"role": role, "points": [list(p) for p in points]}
                            for role, points in lines]}


def horizontal(name, y, x0=100.0, x1=200.0):
    """A horizontal dimension at height ``y``, its text on the middle of its line, its
    extension lines running down 10 mm from 2 mm above it."""
    middle = (x0 + x1) / 2
    return entry(name, (middle - 3.0, y + 1.0, middle + 3.0, y + 4.5),
                 ("dimension-line", [(x0, y), (x1, y)]),
                 ("extension-line", [(x0, y + 2.0), (x0, y - 8.0)]),
                 ("extension-line", [(x1, y + 2.0), (x1, y - 8.0)]))


def report(*entries, legible=True, **details):
    """A report as the measure writes it: each category's details and their count."""
    empty = {"text_overlaps": [], "text_struck": [], "line_crossings": [], "off_frame": []}
    found = {**empty, **details}
    return {"input": "hand-made", "sheet": {"frame": FRAME, "title_block": TITLE_BLOCK},
            "dimensions": list(entries),
            "legibility": {"legible": legible, "details": found,
                           **{key: len(pairs) for key, pairs in found.items()}}}


def test_a_clean_sheet_has_nothing_and_is_legible():
    clean = report(horizontal("inner", 140.0, 120.0, 180.0), horizontal("outer", 133.0),
                   entry("unplaced", (0, 0, 1, 1)) | {"text_box": None})
    assert recheck(clean) == Findings()
    assert_legible(clean)
    assert_agrees(clean)


def test_another_dimensions_line_through_a_text_strikes_it_but_its_own_does_not():
    # b's extension line at x = 150 runs down through a's text (147..153); a's own line
    # runs through a's extension lines' ends and is a's.
    a, b = horizontal("a", 140.0), horizontal("b", 160.0, 150.0, 250.0)
    b["drawn_lines"][1]["points"] = [[150.0, 162.0], [150.0, 130.0]]
    found = recheck(report(a, b))
    assert found.text_struck == {("a", "b")}
    with pytest.raises(AssertionError, match="text_struck"):
        assert_legible(report(a, b))


def test_a_line_only_grazing_a_text_does_not_strike_it():
    # An extension line 0.1 mm inside a's box, less than the clearance.
    grazing = entry("g", (300, 200, 301, 201), ("extension-line", [(147.1, 150.0), (147.1, 130.0)]))
    ending = entry("e", (300, 210, 301, 211), ("extension-line", [(140.0, 142.0), (147.15, 142.0)]))
    assert recheck(report(horizontal("a", 140.0), grazing, ending)).text_struck == set()


def test_an_angles_arc_through_a_text_strikes_it_and_one_around_it_does_not():
    a = horizontal("a", 140.0)         # text 147..153 x 141..144.5
    through = {"centre": [150.0, 130.0], "radius": 12.0, "start_deg": 45.0, "sweep_deg": 90.0}
    around = {"centre": [150.0, 142.0], "radius": 6.0, "start_deg": 0.0, "sweep_deg": 180.0}
    beside = {"centre": [150.0, 130.0], "radius": 12.0, "start_deg": 120.0, "sweep_deg": 60.0}
    for arc, struck in ((through, True), (around, False), (beside, False)):
        found = recheck(report(a, entry("angle", (300, 200, 301, 201), arc=arc)))
        assert found.text_struck == ({("a", "angle")} if struck else set()), arc


def test_dimension_lines_crossing_away_from_their_ends_cross():
    up = entry("up", (300, 200, 301, 201), ("dimension-line", [(150.0, 120.0), (150.0, 200.0)]))
    near_end = entry("near_end", (300, 210, 301, 211),
                     ("dimension-line", [(199.9, 120.0), (199.9, 200.0)]))
    found = recheck(report(horizontal("a", 140.0), up, near_end))
    assert found.line_crossings == {("a", "up")}     # near_end meets a 0.1 mm from its end
    assert ("a", "up") in found.text_struck          # and up runs through a's text


def test_a_leader_crossing_an_arc_and_an_extension_line_not_crossing():
    arc = {"centre": [150.0, 100.0], "radius": 20.0, "start_deg": 0.0, "sweep_deg": 180.0}
    leader = entry("note", (300, 200, 301, 201), ("leader", [(100.0, 110.0), (200.0, 110.0),
                                                              (200.0, 150.0)]))
    only_extension = entry("x", (300, 210, 301, 211),
                           ("extension-line", [(150.0, 90.0), (150.0, 130.0)]))
    found = recheck(report(entry("angle", (300, 220, 301, 221), arc=arc), leader,
                           only_extension))
    assert found.line_crossings == {("angle", "note")}


def test_leaders_on_one_line_do_not_cross_though_rounding_tilts_them():
    # Two radii's leaders from one centre at 45 degrees, as the pear plate's report gives
    # them, rounded to 0.001 mm: on top of each other, not crossing.
    one = entry("r1", (300, 200, 301, 201), ("leader", [(177.741, 120.7), (145.873, 152.569)]))
    two = entry("r3", (300, 210, 301, 211), ("leader", [(179.862, 118.579), (138.873, 159.569)]))
    assert recheck(report(one, two)).line_crossings == set()


def test_two_arcs_crossing():
    one = {"centre": [100.0, 100.0], "radius": 10.0, "start_deg": 0.0, "sweep_deg": 90.0}
    other = {"centre": [110.0, 100.0], "radius": 10.0, "start_deg": 90.0, "sweep_deg": 90.0}
    apart = {"centre": [110.0, 100.0], "radius": 10.0, "start_deg": 180.0, "sweep_deg": 90.0}
    assert recheck(report(entry("one", (300, 200, 301, 201), arc=one),
                          entry("other", (300, 210, 301, 211), arc=other))).line_crossings \
        == {("one", "other")}
    assert recheck(report(entry("one", (300, 200, 301, 201), arc=one),
                          entry("apart", (300, 210, 301, 211), arc=apart))).line_crossings \
        == set()


def test_texts_overlapping_by_more_than_the_clearance_overlap():
    a = entry("a", (100.0, 100.0, 110.0, 104.0))
    b = entry("b", (109.0, 100.0, 119.0, 104.0))       # 1 mm into a
    c = entry("c", (109.7, 110.0, 119.0, 114.0))
    d = entry("d", (100.0, 110.0, 110.0, 114.0))       # 0.3 mm into c: they touch
    assert recheck(report(a, b, c, d)).text_overlaps == {("a", "b")}


def test_texts_off_the_frame_or_in_the_title_block_are_off_the_frame():
    below = entry("below", (100.0, 8.0, 110.0, 12.0))
    titled = entry("titled", (300.0, 30.0, 310.0, 34.0))
    on_edge = entry("on_edge", (200.0, 46.0, 226.0, 49.9))    # beside the block, by 4 mm
    assert recheck(report(below, titled, on_edge)).off_frame == {"below", "titled"}


def test_a_disagreement_with_the_reports_details_is_named():
    a, b = horizontal("a", 140.0), horizontal("b", 140.0, 147.0, 153.0)
    with pytest.raises(AssertionError, match=r"text_overlaps: only the recheck finds \[\('a', 'b'\)\]"):
        assert_agrees(report(a, b))
    # What the recheck cannot see (a view's line, a letter) is left out of the comparison.
    assert_agrees(report(a, b, legible=False, text_overlaps=[["a", "b"], ["a", "text A"]],
                         text_struck=[["a", "view Top", "visible"]]))


def plate_report() -> dict:
    view, dims = placed()
    drawing = Drawing(Sheet("A3"), TitleBlock("Plate"), (view,), tuple(dims.values()))
    # The report's views need their decisions; the dimensions' entries do not.
    made = drawing_report("plate", {}, replace(drawing, views=()), {}, {}, [],
                          dimension_entries(DimensionScheme(tuple(plate_items())), drawing))
    made["legibility"] = measure_legibility(drawing).as_report()
    return made


def test_the_report_gives_the_strokes_as_drawn():
    entries = {e["name"]: e for e in plate_report()["dimensions"]}
    small = next(e for e in entries.values() if e["arrows_outside"])
    # Arrows outside: the line runs on past them.
    (line,) = [x["points"] for x in small["drawn_lines"] if x["role"] == "dimension-line"]
    assert math.dist(*line) > math.dist(*small["dimension_line"]) + 10.0
    width = entries["width"]             # arrows inside: the line stops inside them
    (line,) = [x["points"] for x in width["drawn_lines"] if x["role"] == "dimension-line"]
    assert math.dist(*line) < math.dist(*width["dimension_line"])
    arc = entries["chamfer_angle"]["dimension_arc"]
    ends = [[arc["centre"][0] + arc["radius"] * math.cos(math.radians(a)),
             arc["centre"][1] + arc["radius"] * math.sin(math.radians(a))]
            for a in (arc["start_deg"], arc["start_deg"] + arc["sweep_deg"])]
    for end, given in zip(ends, entries["chamfer_angle"]["dimension_line"]):
        assert end == pytest.approx(given, abs=2e-3)
    assert [x["role"] for x in entries["holes"]["drawn_lines"]] == ["leader"]
    assert entries["elsewhere"]["drawn_lines"] == [] and entries["width"]["dimension_arc"] is None


def test_the_recheck_agrees_with_the_products_measure_on_a_placed_plate():
    made = plate_report()
    assert_agrees(made)
    # The placement left nothing for either to find.
    found = recheck(made)
    assert not (found.text_struck or found.text_overlaps or found.line_crossings)
