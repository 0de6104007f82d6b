"""ISO 129-1 running dimensions: many locations from one datum drawn as one line from an
origin (algorithms/dimensioning/sliders.py), and what the writers and the report make of
them."""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import pytest

from algorithms.annotation.callouts import dimension_callout
from algorithms.decisions.records import DecisionRecord, Dimensioned
from algorithms.dimensioning.items import DimensionItem, DimensionScheme, Source
from algorithms.dimensioning.placement import (FIRST_LINE_MM, LINE_SPACING_MM, dimension_room,
                                               place_dimensions)
from algorithms.dimensioning.sliders import RUNNING_FROM
from algorithms.drawing.dimension_strokes import ORIGIN_RADIUS, dimension_strokes
from algorithms.drawing.primitives import (Arc, Drawing, Line, LineKind, Sheet, TitleBlock,
                                           View, ViewKind)
from algorithms.drawing.views import view_spec
from algorithms.features.measures import LinearMeasure
from algorithms.output.dimension_report import dimension_entries
from algorithms.output.dxf_writer import write_dxf
from algorithms.output.legibility import measure_legibility
from algorithms.output.svg_writer import write_svg
from tests.legibility_recheck import recheck

TOP = view_spec("Top", ViewKind.EXTERIOR, (0.0, 0.0, 1.0), (0, -1), up_hint=(0.0, 1.0, 0.0))
#: Holes along a bar, two pairs too near for their values to stand side by side.
SPREAD = (10.0, 20.0, 35.0, 40.0, 42.0, 60.0, 80.0, 95.0, 100.0, 130.0, 150.0, 170.0, 190.0,
          210.0)
SVG = "{http://www.w3.org/2000/svg}"


def bar(xs):
    """A bar 40 high seen from above, a hole Ø4 at each of ``xs``, each located from its
    left end (the datum)."""
    length = max(xs) + 10.0
    corners = [(0, 0), (length, 0), (length, 40), (0, 40), (0, 0)]
    curves = tuple(Line(p, q, LineKind.VISIBLE) for p, q in zip(corners, corners[1:]))
    curves += tuple(Arc((x, 20), 2, 0, 360, LineKind.VISIBLE) for x in xs)
    reason = DecisionRecord(Dimensioned.OVERALL_SIZE, {"direction": "x"})
    items = []
    for index, x in enumerate(xs):
        measure = LinearMeasure((1.0, 0.0, 0.0), ((0.0, 0.0, 0.0), (x, 20.0, 0.0)))
        items.append(DimensionItem(
            f"X.location.{index}", dimension_callout("linear", measure.value), "Top",
            (f"Face{index}",), measure, Source("geometry", "location"), reason,
            datum="X: Face1", direction="X"))
    view = View("Top", ViewKind.EXTERIOR, (0, 0, -1), (0, 1, 0), 1.0, (60.0, 120.0), curves)
    return view, items


def placed(xs=SPREAD):
    view, items = bar(xs)
    dims = place_dimensions(items, [(view, TOP)])
    return view, items, {d.name: d for d in dims}


def test_six_or_more_locations_from_one_datum_are_one_running_dimension():
    view, _, dims = placed()
    assert {d.strategy for d in dims.values()} == {"running"}
    assert len({d.run.run for d in dims.values()}) == 1
    origins = {tuple(round(c, 6) for c in d.dimension_line[0]) for d in dims.values()}
    # One origin per line of the run, on the datum's projection line.
    assert [x for x, _ in origins] == pytest.approx([view.to_sheet((0.0, 0.0))[0]] * len(origins))
    for d in dims.values():
        strokes = dimension_strokes(d)
        assert len(strokes.arrows) == 1 and strokes.arrows[0].tip == d.dimension_line[1]
        assert abs(d.text_rotation_deg) == pytest.approx(90.0)  # along its projection line
    assert measure_legibility(Drawing(Sheet("A3"), TitleBlock("Bar"), (view,),
                                      tuple(dims.values()))).legible


def test_each_line_of_the_run_draws_one_origin_and_its_members_take_the_line_over_in_turn():
    _, _, dims = placed()
    by_line: dict[float, list] = {}
    for d in dims.values():
        by_line.setdefault(round(d.dimension_line[0][1], 6), []).append(d)
    assert len(by_line) >= 2  # the pairs too near to read side by side go out a line
    for members in by_line.values():
        assert sum(d.run.origin for d in members) == 1
        members.sort(key=lambda d: d.dimension_line[1][0])
        starts = [d.run.draws_from[0] for d in members]
        assert starts == pytest.approx([members[0].dimension_line[0][0]]
                                       + [d.dimension_line[1][0] for d in members[:-1]])
        origin = next(dimension_strokes(d).origin for d in members if d.run.origin)
        assert origin.radius == ORIGIN_RADIUS and origin.sweep_deg == 360.0


def test_an_outer_line_of_the_run_lies_beyond_the_values_of_the_one_inside_it():
    _, _, dims = placed()
    levels = sorted({round(d.dimension_line[0][1], 6) for d in dims.values()})
    inner = [d for d in dims.values() if round(d.dimension_line[0][1], 6) == levels[0]]
    reach = max(d.text_box()[3] for d in inner)
    assert levels[1] > reach
    # The values of one line stand apart and off each other's projection lines.
    boxes = sorted(d.text_box() for d in inner)
    assert all(a[2] < b[0] for a, b in zip(boxes, boxes[1:]))


def test_fewer_than_six_stay_parallel_dimensions_one_spacing_apart():
    xs = SPREAD[:RUNNING_FROM - 1]
    _, _, dims = placed(xs)
    assert not any(d.run for d in dims.values())
    levels = sorted({round(d.dimension_line[0][1], 3) for d in dims.values()})
    assert len(levels) == len(xs)
    assert min(b - a for a, b in zip(levels, levels[1:])) >= LINE_SPACING_MM - 1e-9


def test_a_run_takes_far_less_room_than_its_parallel_stack_would():
    xs = tuple(10.0 * (i + 1) for i in range(12))
    view, items = bar(xs)
    room = dimension_room(items, TOP, view.curves, view.bounds(), 1.0)
    beyond = max(room[3] - view.bounds()[3], view.bounds()[1] - room[1])
    # Twelve parallel lines would reach 10 + 11 x 7 mm out; the run, less than three.
    assert beyond < FIRST_LINE_MM + 2 * LINE_SPACING_MM


def test_writers_and_report_carry_the_origin_circle_and_the_run():
    view, items, dims = placed()
    drawing = Drawing(Sheet("A3"), TitleBlock("Bar"), (view,), tuple(dims.values()))
    svg = ET.fromstring(write_svg(drawing))
    origins = [p for p in svg.iter(f"{SVG}path") if "origin" in p.get("class", "")]
    lines = {round(d.dimension_line[0][1], 6) for d in dims.values()}
    assert len(origins) == len(lines)
    arcs = write_dxf(drawing).split("\n").count("ARC")
    assert arcs >= len(lines)  # each origin circle written in arcs a reader draws
    entries = dimension_entries(DimensionScheme(tuple(items)), drawing)
    for entry in entries:
        run = entry["run"]
        assert run["name"] == dims[entry["name"]].run.run
        assert entry["placement"] == "running"
        assert (run["origin_circle"] is None) != dims[entry["name"]].run.origin
        assert math.dist(run["origin"], entry["dimension_line"][0]) < 1e-3


def test_a_location_a_value_stands_over_goes_to_a_line_inside_that_values():
    # Values stand on the side away from the origin: 39.5's over 40's projection line,
    # 40's over 42's. Each must end short of the value over it, on a line inside.
    view, _, dims = placed(tuple(sorted(SPREAD + (39.5,))))
    by_value = {d.value: d for d in dims.values()}
    _, low, _, high = view.sheet_bounds()
    level = {v: min(abs(d.dimension_line[0][1] - low), abs(d.dimension_line[0][1] - high))
             for v, d in by_value.items()}  # how far out of the view
    assert level[42.0] < level[40.0] < level[39.5]
    assert measure_legibility(Drawing(Sheet("A3"), TitleBlock("Bar"), (view,),
                                      tuple(dims.values()))).legible


def test_no_value_stands_on_the_origins_projection_line_each_stands_away_from_it():
    view, _, dims = placed((2.0,) + SPREAD)
    assert all(d.run is not None for d in dims.values())
    origin_x = view.to_sheet((0.0, 0.0))[0]
    for d in dims.values():
        end_x = d.dimension_line[1][0]
        assert d.text_box()[0] > end_x > origin_x  # beside its line, away from the origin
    assert measure_legibility(Drawing(Sheet("A3"), TitleBlock("Bar"), (view,),
                                      tuple(dims.values()))).legible


def test_the_independent_recheck_finds_the_run_legible_from_the_report_alone():
    view, items, dims = placed(tuple(sorted(SPREAD + (39.5,))))
    drawing = Drawing(Sheet("A3"), TitleBlock("Bar"), (view,), tuple(dims.values()))
    report = {"dimensions": dimension_entries(DimensionScheme(tuple(items)), drawing),
              "sheet": {"frame": list(drawing.sheet.frame()),
                        "title_block": list(drawing.sheet.title_block())}}
    found = recheck(report)
    assert not (found.text_overlaps or found.text_struck or found.line_crossings
                or found.off_frame)
    # The recheck sees the origin circles: a text put on one is struck.
    entry = next(e for e in report["dimensions"] if e["run"]["origin_circle"])
    (x, y), r = entry["run"]["origin_circle"]["centre"], entry["run"]["origin_circle"]["radius"]
    other = next(e for e in report["dimensions"] if e is not entry)
    other["text_box"] = [x - r, y - r / 2, x + r, y + r / 2]
    assert (other["name"], entry["name"]) in recheck(report).text_struck


def test_locations_too_crowded_for_a_run_to_save_room_stay_parallel():
    # 2 mm apart, each value stands over the next two projection lines: every one would
    # need a tier of its own, deeper than a parallel dimension's spacing.
    xs = tuple(10.0 + 2.0 * i for i in range(RUNNING_FROM + 2))
    _, _, dims = placed(xs)
    assert not any(d.run for d in dims.values())
    assert {d.strategy for d in dims.values()} <= {"S6", "S7"}


def test_a_share_of_the_line_never_starts_inside_the_origin_circle_nor_draws_nothing():
    # 1 and 2 from the origin: 2's share would start at 1, inside the origin's circle;
    # 1's share, from the circle's edge to its arrow, would be no line at all.
    view, _, dims = placed((1.0, 2.0) + SPREAD)
    for d in dims.values():
        origin = d.dimension_line[0]
        for role, start, end in dimension_strokes(d).lines:
            if role == "dimension-line":
                assert math.dist(start, origin) >= ORIGIN_RADIUS - 1e-9
                assert math.dist(start, end) > 0.05
    assert not measure_legibility(Drawing(Sheet("A3"), TitleBlock("Bar"), (view,),
                                          tuple(dims.values()))).line_crossings
