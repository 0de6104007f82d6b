"""ISO 129-1 placement of a view's dimensions (algorithms/dimensioning/placement.py), and
the SVG, DXF and report records of what was placed."""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import pytest

from algorithms.annotation.callouts import (HoleNote, Tolerance, chamfer_callout,
                                            dimension_callout, hole_callout)
from algorithms.decisions.records import DecisionRecord, Dimensioned
from algorithms.dimensioning.items import DimensionItem, Source
from algorithms.dimensioning.placement import (EXTENSION_GAP_MM, EXTENSION_OVERRUN_MM,
                                               FIRST_LINE_MM, LINE_SPACING_MM, ROOM_MARGIN_MM,
                                               dimension_room, place_dimensions)
from algorithms.drawing.dimension_strokes import dimension_bounds, dimension_strokes
from algorithms.drawing.primitives import (Arc, Dimension, DimensionKind, Drawing, Line,
                                           LineKind, Sheet, TitleBlock, View, ViewKind,
                                           union_bounds)
from algorithms.drawing.views import view_spec
from algorithms.features.measures import AngleMeasure, CircleMeasure, LinearMeasure
from algorithms.output.dxf_writer import write_dxf
from algorithms.output.legibility import measure_legibility
from algorithms.dimensioning.sliders import strategy_of
from algorithms.dimensioning.items import DimensionScheme
from algorithms.output.dimension_report import dimension_entries
from algorithms.output.svg_writer import write_svg

SVG = "{http://www.w3.org/2000/svg}"
TOP = view_spec("Top", ViewKind.EXTERIOR, (0.0, 0.0, 1.0), (0, -1), up_hint=(0.0, 1.0, 0.0))
FRONT = view_spec("Front", ViewKind.EXTERIOR, (0.0, -1.0, 0.0), (0, 0))
HOLE_XS = (10.0, 30.0, 50.0, 70.0, 90.0)
Z = (0.0, 0.0, 1.0)


def item(name, callout, measure, view="Top", leader=False):
    reason = DecisionRecord(Dimensioned.OVERALL_SIZE, {"direction": "x"})
    return DimensionItem(name, callout, view, (f"Face{name}",), measure,
                         Source("geometry", "overall_size"), reason, leader=leader)


def plate_curves():
    """A plate 100 x 60 seen from above, its top right corner chamfered 10 x 45°, five
    holes Ø6 in a row, a bore Ø30 and a small hole Ø4."""
    corners = [(0, 0), (100, 0), (100, 50), (90, 60), (0, 60), (0, 0)]
    outline = tuple(Line(p, q, LineKind.VISIBLE) for p, q in zip(corners, corners[1:]))
    holes = tuple(Arc((x, 45), 3, 0, 360, LineKind.VISIBLE) for x in HOLE_XS)
    return outline + holes + (Arc((50, 20), 15, 0, 360, LineKind.VISIBLE),
                              Arc((85, 15), 2, 0, 360, LineKind.VISIBLE))


def linear(name, value_axis, a, b, **callout):
    axis = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0)}[value_axis]
    measure = LinearMeasure(axis, (a, b))
    return item(name, dimension_callout("linear", measure.value, **callout), measure)


def plate_items():
    locations = [linear(f"hole{i}_x", "x", (0, 60, 0), (x, 45, 0))
                 for i, x in enumerate(HOLE_XS)]
    return locations + [
        linear("width", "x", (0, 0, 0), (100, 0, 0)),
        linear("height", "y", (100, 0, 0), (0, 60, 0), tolerance=Tolerance.plus_minus(0.1)),
        linear("bore_y", "y", (0, 0, 0), (50, 20, 0), reference=True),
        item("holes", hole_callout(HoleNote(6.0, count=5, through=True)),
             CircleMeasure((10, 45, 0), Z, 3.0), leader=True),
        item("bore", dimension_callout("diameter", 30.0), CircleMeasure((50, 20, 0), Z, 15.0)),
        item("small", dimension_callout("diameter", 4.0), CircleMeasure((85, 15, 0), Z, 2.0)),
        item("chamfer", chamfer_callout(10.0),
             LinearMeasure((1.0, 0.0, 0.0), ((90, 60, 0), (100, 50, 0))), leader=True),
        item("chamfer_angle", dimension_callout("angle", 45.0),
             AngleMeasure((((100, 0, 0), (100, 50, 0)), ((100, 50, 0), (90, 60, 0))), 45.0)),
        item("elsewhere", dimension_callout("linear", 5.0),
             LinearMeasure((1.0, 0.0, 0.0), ((0, 0, 0), (5, 0, 0))), view="Front"),
    ]


def plate_view(scale=1.0, label=None):
    return View("Top", ViewKind.EXTERIOR, (0, 0, -1), (0, 1, 0), scale, (90.0, 110.0),
                plate_curves(), label=label)


def placed(scale=1.0, label=None, items=None):
    view = plate_view(scale, label)
    return view, {d.name: d for d in place_dimensions(items or plate_items(), [(view, TOP)])}


def horizontal_rows(dims):
    return [d for d in dims.values() if d.extension_lines and d.arc_centre is None
            and d.dimension_line[0][1] == pytest.approx(d.dimension_line[1][1])]


def alone(view, dims):
    return measure_legibility(Drawing(Sheet("A3"), TitleBlock("Plate"), (view,), tuple(dims)))


def test_only_the_views_items_are_placed_each_by_its_name_and_text():
    _, dims = placed()
    assert "elsewhere" not in dims and len(dims) == len(plate_items()) - 1
    assert dims["holes"].display_text() == "5\u00d7 \u00d86 THRU"
    assert dims["height"].display_text() == "60 \u00b10.1"
    assert dims["height"].text == "60" and dims["height"].tolerance == "\u00b10.1"
    assert dims["bore_y"].display_text() == "(20)"


def test_the_plate_is_legible_every_dimension_placed_by_a_named_strategy():
    view, dims = placed()
    legibility = alone(view, dims.values())
    assert legibility.legible, legibility.as_report()["details"]
    assert {d.strategy for d in dims.values()} <= {"S1", "S2", "S3", "S4", "S5", "S6", "S7",
                                                   "S8", "diameter inside", "diameter outside",
                                                   "radius inside", "radius outside", "leader",
                                                   "arc", "arc inside"}


def test_sliders_settle_on_the_side_nearer_their_attractors_10_mm_out_then_7_mm_apart():
    view, dims = placed()
    x0, y0, x1, y1 = view.sheet_bounds()
    locations = [dims[f"hole{i}_x"] for i in range(5)]
    # Their attractors are the top edge and the holes near it: above the view (10.3.3).
    levels = [d.dimension_line[0][1] - y1 for d in locations]
    assert levels[0] == pytest.approx(FIRST_LINE_MM)
    assert [b - a for a, b in zip(levels, levels[1:])] == pytest.approx([LINE_SPACING_MM] * 4)
    assert {d.strategy for d in locations} == {"S6"}
    # The overall width's attractors are on the bottom edge: below it, S7.
    assert y0 - dims["width"].dimension_line[0][1] == pytest.approx(FIRST_LINE_MM)
    assert dims["width"].strategy == "S7"


def below_the_view(items) -> dict[str, float]:
    """How far below the plate each of ``items`` settles, by name."""
    view, dims = placed(items=items)
    return {name: view.sheet_bounds()[1] - d.dimension_line[0][1] for name, d in dims.items()}


def test_a_smaller_slider_arriving_later_passes_a_larger_one_fig_10_6():
    """10.3.5: the larger arrived first, but the smaller does not cross its projection
    lines, so it changes places with it and ends nearer the view."""
    depths = below_the_view([linear("large", "x", (0, 0, 0), (100, 0, 0)),
                             linear("small", "x", (20, 0, 0), (50, 0, 0))])
    assert depths == pytest.approx({"small": FIRST_LINE_MM,
                                    "large": FIRST_LINE_MM + LINE_SPACING_MM})


def test_a_slider_that_would_cross_projection_lines_stops_outside_10_4_5_2():
    depths = below_the_view([linear("first", "x", (0, 0, 0), (40, 0, 0)),
                             linear("second", "x", (20, 0, 0), (80, 0, 0))])
    assert depths == pytest.approx({"first": FIRST_LINE_MM,
                                    "second": FIRST_LINE_MM + LINE_SPACING_MM})


def framed_window():
    """A frame 100 x 100 with a window 40 x 60 in it (x 30-70, y 20-80)."""
    def loop(corners):
        return [Line(p, q, LineKind.VISIBLE) for p, q in zip(corners, corners[1:] + corners[:1])]
    return tuple(loop([(0, 0), (100, 0), (100, 100), (0, 100)])
                 + loop([(30, 20), (70, 20), (70, 80), (30, 80)]))


def test_inside_a_window_a_dimension_goes_internal_without_projection_lines_s1():
    view = View("Top", ViewKind.EXTERIOR, (0, 0, -1), (0, 1, 0), 1.0, (90.0, 110.0),
                framed_window())
    window = linear("window", "x", (30, 50, 0), (70, 50, 0))
    (dim,) = place_dimensions([window], [(view, TOP)])
    assert dim.strategy == "S1" and dim.extension_lines == ()
    assert [tuple(p) for p in dim.dimension_line] == [view.to_sheet((30, 50)),
                                                      view.to_sheet((70, 50))]
    # The frame's own width between the same heights stays outside: inside it would
    # cross the window's sides.
    frame = linear("frame", "x", (0, 50, 0), (100, 50, 0))
    (outside,) = place_dimensions([frame], [(view, TOP)])
    assert outside.strategy in ("S6", "S7")


def test_strategy_names_follow_fig_10_4():
    def named(extension, internal):
        dim = Dimension(DimensionKind.LINEAR, 1.0, "1", "V", ((0, 0), (1, 0)), extension)
        return strategy_of(dim, internal)
    up, down = ((0, 0), (0, 5)), ((0, 0), (0, -5))
    assert named((), True) == "S1"
    assert (named((up,), True), named((down,), True)) == ("S2", "S3")
    assert (named((up, up), True), named((down, down), True)) == ("S4", "S5")
    assert (named((up, up), False), named((down, down), False)) == ("S6", "S7")
    assert named((up, down), True) == "S8"


def test_extension_lines_start_1_mm_off_the_feature_and_end_2_mm_past_the_line():
    view, dims = placed()
    dim = dims["width"]
    feature = view.to_sheet((100.0, 0.0))
    (start, end) = dim.extension_lines[1]
    assert start == pytest.approx((feature[0], feature[1] - EXTENSION_GAP_MM))
    assert end[1] == pytest.approx(dim.dimension_line[1][1] - EXTENSION_OVERRUN_MM)


def test_small_spaces_put_the_arrows_or_the_text_outside():
    _, dims = placed()
    # 10 mm cannot hold "10" and two arrows: one or the other goes outside.
    small = dims["hole0_x"]
    (x0, _), (x1, _) = small.dimension_line
    text_x0, _, text_x1, _ = small.text_box()
    assert small.arrows_outside or text_x0 > max(x0, x1) or text_x1 < min(x0, x1)
    assert not dims["width"].arrows_outside


def test_leaders_leave_the_view_to_shoulders_carrying_their_texts():
    view, dims = placed()
    x0, y0, x1, y1 = view.sheet_bounds()
    for name in ("holes", "chamfer"):
        dim = dims[name]
        tip, knee, end = dim.leader
        assert dim.dimension_line == (tip, knee)
        assert knee[1] == end[1] and not (x0 < knee[0] < x1 and y0 < knee[1] < y1)
        text_x0, _, text_x1, _ = dim.text_box()
        assert min(knee[0], end[0]) <= text_x0 and text_x1 <= max(knee[0], end[0])
    tip, knee = dims["holes"].leader[:2]
    centre = view.to_sheet((10.0, 45.0))
    assert math.dist(tip, centre) == pytest.approx(3.0)
    # Radial: the leader's line passes through the hole's centre.
    cross = (tip[0] - centre[0]) * (knee[1] - centre[1]) - (tip[1] - centre[1]) * (knee[0] - centre[0])
    assert cross == pytest.approx(0.0, abs=1e-6)
    (arrow,) = dimension_strokes(dims["holes"]).arrows
    assert arrow.tip == tip  # on the feature, pointing at it from the knee
    assert arrow.direction == pytest.approx(((tip[0] - knee[0]) / math.dist(tip, knee),
                                             (tip[1] - knee[1]) / math.dist(tip, knee)))


def test_a_large_circle_takes_its_diameter_across_it_off_its_centre_lines():
    view, dims = placed()
    bore = dims["bore"]
    (p, q), centre = bore.dimension_line, view.to_sheet((50.0, 20.0))
    assert math.dist(p, q) == pytest.approx(30.0) and bore.strategy == "diameter inside"
    assert ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2) == pytest.approx(centre)
    assert bore.text_rotation_deg % 90.0 != pytest.approx(0.0)
    assert bore.display_text() == "\u00d830" and not bore.leader


def test_a_small_radius_puts_its_text_outside_the_arc():
    view = plate_view()
    large = item("large", dimension_callout("radius", 15.0), CircleMeasure((50, 20, 0), Z, 15.0))
    small = item("small", dimension_callout("radius", 2.0), CircleMeasure((85, 15, 0), Z, 2.0))
    on_arc, outside = place_dimensions([large, small], [(view, TOP)])
    centre = view.to_sheet((50.0, 20.0))
    assert on_arc.dimension_line[0] == pytest.approx(centre) and not on_arc.leader
    assert math.dist(*on_arc.dimension_line) == pytest.approx(15.0)
    assert on_arc.display_text() == "R15" and outside.display_text() == "R2"
    small_centre = view.to_sheet((85.0, 15.0))
    box = outside.text_box()
    nearest = (min(max(small_centre[0], box[0]), box[2]), min(max(small_centre[1], box[1]), box[3]))
    assert math.dist(nearest, small_centre) > 2.0


def test_concentric_circles_dimensions_do_not_share_a_line_nor_touch_texts():
    view = plate_view()
    outer = item("outer", dimension_callout("diameter", 40.0), CircleMeasure((50, 20, 0), Z, 20.0))
    inner = item("inner", dimension_callout("diameter", 30.0), CircleMeasure((50, 20, 0), Z, 15.0))
    first, second = place_dimensions([outer, inner], [(view, TOP)])
    assert first.text_rotation_deg != second.text_rotation_deg
    legibility = alone(view, (first, second))
    assert not (legibility.text_overlaps or legibility.text_struck or legibility.line_crossings)


def test_a_turned_diameter_seen_side_on_is_dimensioned_across_its_silhouette():
    shaft = item("shaft", dimension_callout("diameter", 20.0),
                 CircleMeasure((25, 0, 0), (1.0, 0.0, 0.0), 10.0), view="Front")
    view = View("Front", ViewKind.EXTERIOR, FRONT.direction, FRONT.up, 1.0, (100.0, 100.0),
                (Line((0, -10), (50, -10), LineKind.VISIBLE),
                 Line((0, 10), (50, 10), LineKind.VISIBLE)))
    (dim,) = place_dimensions([shaft], [(view, FRONT)])
    (p, q) = dim.dimension_line
    # Across the shaft where its silhouette is, inside the view: nothing is in the way
    # and no projection line is needed (S1).
    assert p[0] == q[0] == pytest.approx(125.0) and dim.strategy == "S1"
    assert sorted((p[1], q[1])) == pytest.approx([90.0, 110.0])
    assert dim.display_text() == "\u00d820" and dim.kind is DimensionKind.DIAMETER


def test_an_angle_is_an_arc_about_the_lines_intersection():
    view, dims = placed()
    angle = dims["chamfer_angle"]
    assert angle.arc_centre == pytest.approx(view.to_sheet((100.0, 50.0)))
    p, q = angle.dimension_line
    radius = math.dist(angle.arc_centre, p)
    assert math.dist(angle.arc_centre, q) == pytest.approx(radius)
    steps = (radius - 10 * math.sqrt(2) - FIRST_LINE_MM) / LINE_SPACING_MM
    assert steps == pytest.approx(round(steps)) and steps >= -1e-9
    # The 45° is the chamfer's to the right edge carried on upwards, not the one below.
    assert min(p[1], q[1]) > angle.arc_centre[1]
    assert angle.display_text() == "45\u00b0"


def test_an_oblique_distance_is_aligned_on_the_side_its_feature_faces():
    axis = (-math.sqrt(0.5), math.sqrt(0.5), 0.0)
    measure = LinearMeasure(axis, ((100, 50, 0), (90, 60, 0)))
    view = plate_view()
    (dim,) = place_dimensions([item("chamfer_length", dimension_callout(
        "linear", measure.value), measure)], [(view, TOP)])
    (p, q), on_chamfer = dim.dimension_line, view.to_sheet((100.0, 50.0))
    assert math.dist(p, q) == pytest.approx(measure.value)
    assert (q[0] - p[0]) == pytest.approx(-(q[1] - p[1]))  # parallel to the chamfer
    outward = math.sqrt(0.5) * ((p[0] - on_chamfer[0]) + (p[1] - on_chamfer[1]))
    assert outward == pytest.approx(FIRST_LINE_MM)  # 10 mm from the chamfer (10.3.4)
    assert dim.text_rotation_deg == pytest.approx(-45.0)


def test_a_titled_view_takes_no_horizontal_dimension_below_it():
    view, dims = placed(label="SECTION A-A")
    bottom = view.sheet_bounds()[1]
    assert all(d.dimension_line[0][1] > bottom for d in horizontal_rows(dims))


@pytest.mark.parametrize("scale", [1.0, 2.0, 0.5])
def test_room_is_the_box_of_what_is_placed(scale):
    view, dims = placed(scale)
    room = dimension_room(plate_items(), TOP, view.curves, view.bounds(), scale)
    outline = view.sheet_bounds()
    drawn = union_bounds([outline] + [dimension_bounds(d) for d in dims.values()])
    # Half a spacing more on each side the dimensions take, none where they take none.
    kept = [c + sign * ROOM_MARGIN_MM * (abs(c - o) > 1e-9)
            for c, o, sign in zip(drawn, outline, (-1, -1, 1, 1))]
    assert view.to_sheet(room[:2]) == pytest.approx(kept[:2])
    assert view.to_sheet(room[2:]) == pytest.approx(kept[2:])


def test_display_text_adds_a_symbol_only_to_a_bare_number():
    def shown(kind, text):
        return Dimension(kind, 1.0, text, "V", ((0, 0), (1, 0))).display_text()
    assert shown(DimensionKind.DIAMETER, "20") == "\u230020"
    assert shown(DimensionKind.DIAMETER, "20 H7") == "\u230020 H7"
    for text in ("\u00d820", "4\u00d7 \u00d89 THRU \u2334\u00d815 \u21a79", "(\u00d820)",
                 "M10-6H"):
        assert shown(DimensionKind.DIAMETER, text) == text
    assert shown(DimensionKind.RADIUS, "4\u00d7 R3") == "4\u00d7 R3"


def plate_drawing():
    view, dims = placed()
    return Drawing(Sheet("A3"), TitleBlock("Plate"), (view,), tuple(dims.values()))


def test_svg_draws_each_dimension_group_with_its_leader_and_smaller_tolerance():
    root = ET.fromstring(write_svg(plate_drawing()))
    groups = {g.get("data-name"): g for g in root.iter(f"{SVG}g")
              if g.get("class") == "dimension"}
    assert len(groups) == len(plate_items()) - 1
    holes = groups["holes"]
    (leader,) = [e for e in holes if "leader" in (e.get("class") or "")]
    assert len(leader.get("points").split()) == 3
    assert len([e for e in holes if e.get("class") == "arrow"]) == 1
    (text,) = [e for e in groups["height"] if "dimension-text" in (e.get("class") or "")]
    (tolerance,) = list(text)
    assert text.text == "60" and tolerance.text == " \u00b10.1"
    assert float(tolerance.get("font-size")) < float(text.get("font-size"))


def test_dxf_carries_the_dimensions_on_their_layer():
    text = write_dxf(plate_drawing())
    lines = text.splitlines()
    pairs = list(zip(lines[::2], lines[1::2]))
    assert pairs[-1] == ("0", "EOF") and text.isascii()
    layers = [pairs[i + 1][1] for i, pair in enumerate(pairs) if pair == ("0", "LAYER")]
    assert "DIMENSIONS" in layers
    on_dimensions = [pairs[i][1] for i in range(len(pairs) - 1)
                     if pairs[i][0] == "0" and pairs[i + 1] == ("8", "DIMENSIONS")]
    assert {"LINE", "SOLID", "TEXT", "ARC"} <= set(on_dimensions)
    assert on_dimensions.count("TEXT") == len(plate_items()) - 1
    assert ("1", "5\\U+00D7 %%c6 THRU") in pairs and ("1", "60 %%p0.1") in pairs


def test_report_entry_names_the_item_and_its_leader():
    entries = {e["name"]: e for e in dimension_entries(DimensionScheme(tuple(plate_items())),
                                                       plate_drawing())}
    assert len(entries["holes"]["leader"]) == 3 and entries["width"]["leader"] is None


def test_report_md_counts_the_dimensions_each_strategy_placed():
    from algorithms.output.report import ViewDecision, drawing_report, report_markdown
    drawing = plate_drawing()
    entries = dimension_entries(DimensionScheme(tuple(plate_items())), drawing)
    solid = {"faces": 6, "edges": 12, "volume": 1000.0, "bbox": [0, 0, 0, 100, 60, 10]}
    report = drawing_report("plate", solid, drawing,
                            {"Top": ViewDecision("standard arrangement", "Top", "the plan.")},
                            {}, [], entries)
    report["legibility"] = measure_legibility(drawing).as_report()
    text = report_markdown(report)
    placed_lines = text.split("Placed:")[1].strip().splitlines()
    counted = sum(int(line.split(":")[0].lstrip("- ")) for line in placed_lines
                  if line.startswith("- "))
    assert counted == len([e for e in entries if e["placement"]]) == len(plate_items()) - 1
    assert "outside on two positive projection lines (S6)" in text


def test_a_letter_a_projection_line_runs_through_moves_a_little_to_clear_it():
    from algorithms.dimensioning.placement import clear_letters
    from algorithms.drawing.primitives import Text
    view, dims = placed()
    width = dims["width"]
    (start, end) = width.extension_lines[0]
    on_line = Text(((start[0] + end[0]) / 2, (start[1] + end[1]) / 2 - 1.0), "A", 5.0)
    elsewhere = Text((20.0, 20.0), "B", 5.0)
    moved, kept = clear_letters((on_line, elsewhere), tuple(dims.values()), (view,))
    assert kept == elsewhere
    assert 0 < math.dist(moved.position, on_line.position) <= 6.0
    legibility = measure_legibility(Drawing(Sheet("A3"), TitleBlock("Plate"), (view,),
                                            tuple(dims.values()), (moved, kept)))
    assert not [s for s in legibility.text_struck if s[0].startswith("text ")]


def test_a_radius_meets_its_arc_where_the_view_draws_it_and_a_long_one_starts_short():
    """A quarter round R10 (drawn from 180 to 270 degrees) and an arc R100 whose centre
    lies far off: each radius line ends on its arc within the arc's sweep, and the long
    one runs 40 mm, not 100, from short of its centre."""
    corner = Arc((10, 10), 10, 180, 270, LineKind.VISIBLE)
    flank = Arc((50, 150), 100, 250, 290, LineKind.VISIBLE)
    view = View("Top", ViewKind.EXTERIOR, (0, 0, -1), (0, 1, 0), 1.0, (150.0, 150.0),
                (corner, flank, Line((10, 0), (100, 0), LineKind.VISIBLE)))
    fillet = item("fillet", dimension_callout("radius", 10.0), CircleMeasure((10, 10, 0), Z, 10.0))
    large = item("large", dimension_callout("radius", 100.0),
                 CircleMeasure((50, 150, 0), Z, 100.0))
    placed_dims = {d.name: d for d in place_dimensions([fillet, large], [(view, TOP)])}
    for name, arc in (("fillet", corner), ("large", flank)):
        dim = placed_dims[name]
        end = dim.leader[0] if dim.leader else dim.dimension_line[1]
        centre = view.to_sheet(arc.centre)
        assert math.dist(end, centre) == pytest.approx(arc.radius)
        angle = math.degrees(math.atan2(end[1] - centre[1], end[0] - centre[0])) % 360.0
        assert arc.start_deg < angle < arc.end_deg, name
    assert math.dist(*placed_dims["large"].dimension_line) == pytest.approx(40.0)


def test_a_draft_whose_lines_meet_far_off_is_drawn_from_a_parallel_by_the_view():
    # The plate's left and right edges drafted 2° inwards meet 1.4 m above it: the arc
    # goes about the top of one edge, between it and a parallel to the other.
    top = 60.0 + 50.0 / math.tan(math.radians(2.0))
    apex = (50.0, top, 0.0)
    draft = item("draft", dimension_callout("angle", 4.0),
                 AngleMeasure(((apex, (0.0, 60.0, 0.0)), (apex, (100.0, 60.0, 0.0))), 4.0))
    view, dims = placed(items=[draft])
    angle = dims["draft"]
    assert angle.strategy == "arc from a parallel"
    assert angle.arc_centre in (pytest.approx(view.to_sheet((0.0, 60.0))),
                                pytest.approx(view.to_sheet((100.0, 60.0))))
    radius = math.dist(angle.arc_centre, angle.dimension_line[0])
    assert radius == pytest.approx(FIRST_LINE_MM + LINE_SPACING_MM * round(
        (radius - FIRST_LINE_MM) / LINE_SPACING_MM))
    assert radius < 50.0
    x0, y0, x1, y1 = view.sheet_bounds()
    bx0, by0, bx1, by1 = dimension_bounds(angle)
    assert bx0 > x0 - 60 and bx1 < x1 + 60 and by0 > y0 - 60 and by1 < y1 + 60
