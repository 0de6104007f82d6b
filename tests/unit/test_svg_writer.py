"""The SVG writer, the sheet fragment and the TechDraw templates, read back with ElementTree."""
from __future__ import annotations

import math
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from algorithms.drawing.primitives import (
    CHARACTER_WIDTH_RATIO,
    Arc,
    Dimension,
    DimensionKind,
    Drawing,
    Ellipse,
    Line,
    LineKind,
    LineWeights,
    Polyline,
    Projection,
    Sheet,
    Text,
    TitleBlock,
    View,
    ViewKind,
)
from algorithms.output.line_types import fitted_dash_array
from algorithms.output.sheet_svg import (
    FREECAD_NAMESPACE,
    TitleBlockField,
    sheet_svg_fragment,
    template_file_name,
    template_svg,
)
from algorithms.output.svg_writer import ARROW_LENGTH, write_svg
from algorithms.standards import SHEET_SIZES
from tests.drawn_svg import view_elements

REPO = Path(__file__).resolve().parents[2]
SVG = "{http://www.w3.org/2000/svg}"
FREECAD_EDITABLE = f"{{{FREECAD_NAMESPACE}}}editable"
FIELDS = ["Title", "DrawingNumber", "Scale", "Material", "DrawnBy", "Date", "Sheet",
          "GeneralTolerance", "Units"]


def one_view_drawing(curves, size="A3", scale=1.0, position=(100.0, 100.0), **kwargs):
    view = View("Front", ViewKind.EXTERIOR, (0, 1, 0), (0, 0, 1), scale, position,
                tuple(curves), label=kwargs.pop("label", None))
    return Drawing(Sheet(size), TitleBlock(kwargs.pop("title", "Part")), (view,), **kwargs)


def parse(drawing, weights=LineWeights()):
    return ET.fromstring(write_svg(drawing, weights))


def classes(element) -> list[str]:
    return (element.get("class") or "").split()


def elements_of(root, kind: str):
    """Elements of a class among the views, dimensions and texts (not the title block)."""
    return [e for group in ("views", "dimensions", "texts")
            for e in root.find(f".//{SVG}g[@id='{group}']").iter() if kind in classes(e)]


def path_numbers(d: str) -> list[float]:
    return [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?", d)]


@pytest.mark.parametrize("size", list(SHEET_SIZES))
def test_sheet_size_and_viewbox_in_mm(size: str) -> None:
    w, h = SHEET_SIZES[size]
    root = parse(one_view_drawing([], size=size))
    assert root.tag == f"{SVG}svg"
    assert root.get("width") == f"{w:g}mm" and root.get("height") == f"{h:g}mm"
    assert root.get("viewBox") == f"0 0 {w:g} {h:g}"


def test_y_is_flipped_so_sheet_coordinates_are_y_up() -> None:
    root = parse(one_view_drawing([Line((0, 10), (50, 10), LineKind.VISIBLE, "Edge7")],
                                  position=(20.0, 0.0)))
    (line,) = elements_of(root, "visible")
    assert line.tag == f"{SVG}line"
    assert float(line.get("y1")) == pytest.approx(297 - 10)
    assert float(line.get("y2")) == pytest.approx(297 - 10)
    assert (float(line.get("x1")), float(line.get("x2"))) == (20.0, 70.0)


def test_view_scale_and_position_apply_to_curves() -> None:
    root = parse(one_view_drawing([Line((-10, 0), (10, 20), LineKind.VISIBLE)], scale=0.5,
                                  position=(200.0, 100.0)))
    (line,) = elements_of(root, "visible")
    assert [float(line.get(a)) for a in ("x1", "y1", "x2", "y2")] == [195, 197, 205, 187]


def test_views_are_groups_and_curves_carry_class_and_source() -> None:
    curves = [Line((0, 0), (10, 0), LineKind.VISIBLE, "Edge7"),
              Line((0, 5), (10, 5), LineKind.HIDDEN, "Edge8"),
              Arc((0, 0), 5, 0, 360, LineKind.CENTRE),
              Polyline(((0, 0), (1, 2), (3, 1)), LineKind.HATCH, "Edge9")]
    root = parse(one_view_drawing(curves))
    group = root.find(f".//{SVG}g[@id='view-Front']")
    assert group is not None and group.get("data-kind") == "exterior"
    kinds = [classes(e)[0] for e in group if e.get("class")]
    assert kinds == ["visible", "hidden", "centre", "hatch"]
    assert [e.get("data-source") for e in group] == ["Edge7", "Edge8", None, "Edge9"]
    assert group[3].tag == f"{SVG}polyline"


@pytest.mark.parametrize("weights", [LineWeights(), LineWeights(0.7, 0.35),
                                     LineWeights(0.35, 0.18)])
def test_widths_and_dash_arrays_per_line_kind(weights: LineWeights) -> None:
    curves = [Line((0, y), (100, y), kind) for y, kind in enumerate(LineKind)]
    root = parse(one_view_drawing(curves), weights)
    group = root.find(f".//{SVG}g[@id='view-Front']")
    by_kind = {classes(e)[0]: e for e in group}
    assert float(by_kind["visible"].get("stroke-width")) == weights.thick
    for kind in ("hidden", "centre", "hatch", "thin"):
        assert float(by_kind[kind].get("stroke-width")) == weights.thin
    for kind in ("visible", "hatch", "thin"):
        assert by_kind[kind].get("stroke-dasharray") is None
    d = weights.thin
    hidden = [float(v) for v in by_kind["hidden"].get("stroke-dasharray").split()]
    assert len(hidden) == 2
    assert (hidden[0] + d) / (hidden[1] - d) == pytest.approx(12 / 3, rel=1e-2)  # ISO type 02
    assert hidden[0] + d == pytest.approx(12 * d, rel=0.1)
    centre = [float(v) for v in by_kind["centre"].get("stroke-dasharray").split()]
    assert len(centre) == 4 and centre[0] + d == pytest.approx(24 * d, rel=0.1)  # type 04
    expected = fitted_dash_array(LineKind.CENTRE, weights, 100.0)
    assert centre == pytest.approx(expected, abs=1e-3)
    assert root.find(f".//{SVG}g[@id='views']").get("stroke-linecap") == "round"


def test_cutting_plane_is_thin_chain_with_thick_ends_and_corners() -> None:
    plane = Polyline(((0, 0), (40, 0), (40, 30), (80, 30)), LineKind.CUTTING_PLANE, "Cut1")
    root = parse(one_view_drawing([plane, Line((0, 50), (60, 50), LineKind.CUTTING_PLANE)]))
    groups = [e for e in root.iter(f"{SVG}g") if classes(e) == ["cutting_plane"]]
    assert len(groups) == 2 and groups[0].get("data-source") == "Cut1"
    chain, *ends = list(groups[0])
    assert float(chain.get("stroke-width")) == 0.25 and chain.get("stroke-dasharray")
    assert len(ends) == 4  # two ends and two changes of direction
    assert all(float(e.get("stroke-width")) == 0.5 and "end" in classes(e) for e in ends)
    assert len(list(groups[1])) == 3  # a straight plane: chain and two thick ends


def test_arc_is_an_exact_svg_arc_counter_clockwise_on_the_sheet() -> None:
    root = parse(one_view_drawing([Arc((0, 0), 10, 0, 90, LineKind.VISIBLE, "Edge3")],
                                  position=(100.0, 100.0)))
    (path,) = elements_of(root, "visible")
    d = path.get("d")
    assert re.fullmatch(r"M [^A]+ A [^A]+", d)
    x0, y0, rx, ry, rot, large, sweep, x1, y1 = path_numbers(d)
    assert (x0, y0) == (110, 197) and (x1, y1) == pytest.approx((100, 187))
    assert (rx, ry, rot, large, sweep) == (10, 10, 0, 0, 0)  # sheet CCW = SVG sweep 0


def test_ellipse_is_an_elliptical_arc_path() -> None:
    ellipse = Ellipse((0, 0), 20, 8, 30, 0, 360, LineKind.VISIBLE, "Edge5")
    half = Ellipse((0, 0), 20, 8, 30, 0, 240, LineKind.HIDDEN, "Edge6")
    root = parse(one_view_drawing([ellipse, half], position=(200.0, 150.0)))
    full_path, half_path = elements_of(root, "visible")[0], elements_of(root, "hidden")[0]
    assert full_path.tag == f"{SVG}path" and full_path.get("d").count("A") == 3
    numbers = path_numbers(full_path.get("d"))
    assert numbers[2:5] == [20, 8, -30]  # radii and the major axis rotation, y flipped
    start = ellipse.point_at(0)
    assert numbers[:2] == pytest.approx([200 + start[0], 147 - start[1]], abs=1e-3)
    h = path_numbers(half_path.get("d"))
    # 240 degrees: two pieces of 120, neither a large arc, counter-clockwise on the sheet.
    assert half_path.get("d").count("A") == 2 and h[5:7] == [0, 0] and h[12:14] == [0, 0]
    middle, end = half.point_at(120), half.point_at(240)
    assert h[7:9] == pytest.approx([200 + middle[0], 147 - middle[1]], abs=1e-3)
    assert h[14:16] == pytest.approx([200 + end[0], 147 - end[1]], abs=1e-3)


def arc_pieces(d: str) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """(start, end) of each elliptical arc segment of a path of one M and A segments."""
    numbers = path_numbers(d)
    points = [tuple(numbers[:2])] + [tuple(numbers[k + 5:k + 7])
                                     for k in range(2, len(numbers), 7)]
    return list(zip(points, points[1:]))


@pytest.mark.parametrize("curve", [
    Arc((0, 0), 14, 90.00036, 449.99963, LineKind.HIDDEN, "Face43"),  # ends 0.0002 mm apart
    Arc((0, 0), 14, 30, 30 + 360, LineKind.HIDDEN),
    Ellipse((0, 0), 45, 26, 180, 10, 9.99999, LineKind.VISIBLE, "Edge12"),
])
def test_a_whole_or_almost_whole_arc_is_written_so_that_it_renders(curve) -> None:
    """SVG draws nothing for an arc whose ends coincide (F.6.2), as the ends of a 359.999
    degree arc do once rounded to 0.001 mm: every piece written spans a third of a turn
    at most, so its ends stay apart, and the pieces together are the whole curve."""
    (path,) = elements_of(parse(one_view_drawing([curve])), curve.kind.value)
    pieces = arc_pieces(path.get("d"))
    assert len(pieces) == 3
    assert all(math.dist(a, b) > 1.0 for a, b in pieces)
    start, end = curve.point_at(curve.start_deg), curve.point_at(curve.start_deg + curve.sweep_deg)
    assert pieces[0][0] == pytest.approx((100 + start[0], 197 - start[1]), abs=1e-3)
    assert pieces[-1][1] == pytest.approx((100 + end[0], 197 - end[1]), abs=1e-3)


def test_circles_and_ellipses_read_back_lie_on_themselves() -> None:
    """A renderer finds each arc's centre from its rounded ends; two half turns would put
    it up to about sqrt(r x 0.001) off (0.066 mm on an r 8 circle of the pawl's isometric
    view, 0.25 mm on these ellipses), three thirds keep it within 0.002 mm."""
    rng = np.random.default_rng(15)
    curves = [Ellipse(tuple(rng.uniform(-50, 50, 2)), major, major * rng.uniform(0.3, 1.0),
                      rng.uniform(0, 180), start, start + 360.0, LineKind.VISIBLE, f"Edge{i}")
              for i, (major, start) in enumerate(zip(rng.uniform(2, 30, 60),
                                                     rng.uniform(0, 360, 60)))]
    drawn = {e.source: np.vstack(e.pieces)
             for e in view_elements(write_svg(one_view_drawing(curves)), "Front")}
    worst = 0.0
    for curve in curves:
        # Each point read back in the ellipse's own axes, and its distance from the ellipse
        # to first order: |q - 1| / |grad q| for q = (x/a)^2 + (y/b)^2.
        phi = math.radians(curve.rotation_deg)
        offset = drawn[curve.source] - (100 + curve.centre[0], 100 + curve.centre[1])
        x = offset @ (math.cos(phi), math.sin(phi))
        y = offset @ (-math.sin(phi), math.cos(phi))
        a2, b2 = curve.major_radius ** 2, curve.minor_radius ** 2
        q = x ** 2 / a2 + y ** 2 / b2
        gradient = 2 * np.hypot(x / a2, y / b2)
        worst = max(worst, float(np.max(np.abs(q - 1) / gradient)))
    assert worst < 0.01


def test_curves_too_short_to_render_are_not_written() -> None:
    """A zero-length line or polyline, or an arc of no sweep, renders as nothing (or a
    stray dot): none is written; a short but visible piece still is."""
    empty = [Line((5, 5), (5, 5), LineKind.VISIBLE, "Face102"),
             Polyline(((1, 2), (1, 2)), LineKind.HIDDEN, "Edge153"),
             Polyline(((1, 2), (1.000001, 2), (1, 2.000001)), LineKind.VISIBLE, "Face14"),
             Arc((0, 0), 10, 30, 30, LineKind.VISIBLE),
             Ellipse((0, 0), 0.5, 0.3, 35, 180, 180.00004, LineKind.VISIBLE)]
    short = Line((0, 0), (0.05, 0), LineKind.VISIBLE, "Edge7")
    root = parse(one_view_drawing(empty + [short], scale=0.5))
    view = root.find(f".//{SVG}g[@id='view-Front']")
    assert [e.get("data-source") for e in view] == ["Edge7"]


def test_view_label_is_written_under_the_view() -> None:
    root = parse(one_view_drawing([Line((0, 0), (40, 20), LineKind.VISIBLE)],
                                  position=(100.0, 100.0), label="SECTION A-A"))
    (label,) = elements_of(root, "view-label")
    assert label.text == "SECTION A-A"
    assert float(label.get("x")) == 120.0
    assert 297 - float(label.get("y")) < 100.0  # below the view's bottom edge


def test_title_block_fields_present_with_values() -> None:
    block = TitleBlock("GEAR <HOUSING> & CO", "SM-42", 0.5, Projection.THIRD_ANGLE,
                       "S355", "J. Doe", "2024-05-01", "2/3", "ISO 2768-f", "mm")
    root = ET.fromstring(write_svg(Drawing(Sheet("A2"), block, ())))
    values = {e.get("data-field"): "".join(e.itertext()) for e in root.iter(f"{SVG}text")
              if e.get("data-field")}
    assert values == {"Title": "GEAR <HOUSING> & CO", "DrawingNumber": "SM-42",
                      "Scale": "1:2", "Material": "S355", "DrawnBy": "J. Doe",
                      "Date": "2024-05-01", "Sheet": "2/3", "GeneralTolerance": "ISO 2768-f",
                      "Units": "mm"}
    assert [f.value for f in TitleBlockField] == FIELDS
    symbol = root.find(f".//{SVG}g[@class='projection-symbol']")
    assert symbol.get("data-projection") == "third"


def _symbol_parts(projection: Projection):
    fragment = sheet_svg_fragment(Sheet("A3"), TitleBlock("T", projection=projection))
    root = ET.fromstring(f'<svg xmlns="http://www.w3.org/2000/svg">{fragment}</svg>')
    symbol = root.find(f".//{SVG}g[@class='projection-symbol']")
    circles = symbol.findall(f"{SVG}circle")
    cone = [e for e in symbol.findall(f"{SVG}path") if "visible" in classes(e)][0]
    xs, ys = path_numbers(cone.get("d"))[0::2], path_numbers(cone.get("d"))[1::2]
    return circles, xs, ys


@pytest.mark.parametrize("projection, circles_on_right", [
    (Projection.FIRST_ANGLE, True), (Projection.THIRD_ANGLE, False)])
def test_projection_symbol_per_iso_5456_2(projection, circles_on_right) -> None:
    circles, xs, ys = _symbol_parts(projection)
    radii = sorted(float(c.get("r")) for c in circles)
    assert radii[1] == pytest.approx(2 * radii[0])  # concentric circles h and 2h
    assert len({c.get("cx") for c in circles}) == 1
    cx = float(circles[0].get("cx"))
    assert (cx > max(xs)) is circles_on_right and (cx < min(xs)) is not circles_on_right
    # The cone's small end (height h) is on the left, its large end (2h) on the right.
    left = [y for x, y in zip(xs, ys) if x == min(xs)]
    right = [y for x, y in zip(xs, ys) if x == max(xs)]
    assert max(right) - min(right) == pytest.approx(2 * (max(left) - min(left)))
    assert max(right) - min(right) == pytest.approx(2 * radii[1])


def _title_block_texts(block: TitleBlock) -> dict[str, ET.Element]:
    root = ET.fromstring(write_svg(Drawing(Sheet("A4"), block, ())))
    return {e.get("data-field"): e for e in root.iter(f"{SVG}text") if e.get("data-field")}


def _width_in_cell(text: ET.Element) -> float:
    """The widest line's width (mm) at the text's height, as the boxes measure it."""
    height = float(text.get("font-size")) * 0.73
    return max(len(t.text) for t in text.iter(f"{SVG}tspan")) * CHARACTER_WIDTH_RATIO * height


def test_long_title_is_shrunk_to_its_cell_but_not_below_2_5_mm() -> None:
    title = _title_block_texts(TitleBlock("X" * 30))["Title"]
    size = float(title.get("font-size"))
    assert 2.5 / 0.73 - 1e-3 <= size < 5.0 / 0.73
    assert _width_in_cell(title) <= 110 - 3 + 0.01


def test_title_too_long_for_one_line_breaks_at_the_separator_nearest_its_middle() -> None:
    name = "Flange_or_Mounting_bracket__Flange_or_Mounting_bracket_with_a_long_tail"
    title = _title_block_texts(TitleBlock(name))["Title"]
    lines = [t.text for t in title.iter(f"{SVG}tspan")]
    assert len(lines) == 2 and "".join(lines) == name
    assert lines[0].endswith("_") and abs(len(lines[0]) - len(lines[1])) <= 6
    assert _width_in_cell(title) <= 110 - 3 + 0.01


def test_drawing_number_too_long_for_its_cell_loses_its_middle() -> None:
    number = "Flange_or_Mounting_bracket__Flange_or_Mounting_bracket"
    text = _title_block_texts(TitleBlock("T", number))["DrawingNumber"]
    (shown,) = [t.text for t in text.iter(f"{SVG}tspan")]
    head, tail = shown.split("\u2026")
    assert number.startswith(head) and number.endswith(tail) and len(head) > 10
    assert 2.5 - 1e-3 <= float(text.get("font-size")) * 0.73 < 2.6
    assert _width_in_cell(text) <= 65 - 3 + 0.01


def test_linear_dimension_lines_arrows_and_text() -> None:
    dim = Dimension(DimensionKind.LINEAR, 40.0, "40", "Front", ((100, 150), (140, 150)),
                    (((100, 141), (100, 152)), ((140, 141), (140, 152))), references=("Edge1",))
    root = parse(one_view_drawing([], dimensions=(dim,)))
    group = root.find(f".//{SVG}g[@class='dimension']")
    assert group.get("data-kind") == "linear" and group.get("data-view") == "Front"
    assert group.get("data-references") == "Edge1" and group.get("data-value") == "40"
    lines = [e for e in group if "thin" in classes(e)]
    assert [classes(e)[1] for e in lines] == ["extension-line", "extension-line",
                                              "dimension-line"]
    assert all(float(e.get("stroke-width")) == 0.25 for e in lines)
    arrows = [e for e in group if "arrow" in classes(e)]
    assert len(arrows) == 2 and all(a.get("fill") == "#000" for a in arrows)
    tips = sorted(tuple(path_numbers(a.get("d"))[:2]) for a in arrows)
    assert tips == [(100, 147), (140, 147)]
    for arrow in arrows:
        x, y, lx, ly, rx, ry = path_numbers(arrow.get("d"))
        assert abs(x - (lx + rx) / 2) == pytest.approx(ARROW_LENGTH, abs=1e-3)
        half_angle = math.degrees(math.atan2(abs(ly - ry) / 2, ARROW_LENGTH))
        assert 2 * half_angle == pytest.approx(15.0, abs=0.1)
    (text,) = [e for e in group if "dimension-text" in classes(e)]
    assert text.text == "40" and text.get("text-anchor") == "middle"
    assert (float(text.get("x")), float(text.get("y"))) == (120.0, 297 - 151.0)


def test_diameter_radius_and_rotated_text() -> None:
    dims = (Dimension(DimensionKind.DIAMETER, 20.0, "20", "Front", ((0, 0), (20, 0))),
            Dimension(DimensionKind.RADIUS, 5.0, "5", "Front", ((50, 50), (50, 55)),
                      text_rotation_deg=90.0))
    root = parse(one_view_drawing([], dimensions=dims))
    diameter, radius = [g for g in root.iter(f"{SVG}g") if g.get("class") == "dimension"]
    assert [e.text for e in diameter if "dimension-text" in classes(e)] == ["\u230020"]
    assert len([e for e in radius if "arrow" in classes(e)]) == 1
    (text,) = [e for e in radius if "dimension-text" in classes(e)]
    assert text.text == "R5" and text.get("transform").startswith("rotate(-90 ")


def test_angle_dimension_draws_an_arc() -> None:
    dim = Dimension(DimensionKind.ANGLE, 45.0, "45", "Front", ((120, 100), (100 + 20 / math.sqrt(2),
                    100 + 20 / math.sqrt(2))), arc_centre=(100, 100))
    root = parse(one_view_drawing([], dimensions=(dim,)))
    group = [g for g in root.iter(f"{SVG}g") if g.get("class") == "dimension"][0]
    (arc,) = [e for e in group if "dimension-line" in classes(e)]
    assert " A 20 20 0 0 0 " in arc.get("d")
    assert [e.text for e in group if "dimension-text" in classes(e)] == ["45\u00b0"]


def test_free_texts_are_written() -> None:
    drawing = one_view_drawing([], texts=(Text((30.0, 40.0), "NOTE 1", 5.0, 0.0, "start"),))
    (text,) = elements_of(parse(drawing), "text")
    assert text.text == "NOTE 1" and text.get("text-anchor") == "start"
    assert float(text.get("font-size")) == pytest.approx(5.0 / 0.73, abs=1e-3)
    assert "osifont" in text.get("font-family")


def test_frame_is_written_at_iso_5457_margins() -> None:
    root = parse(one_view_drawing([], size="A4"))
    frame = root.find(f".//{SVG}g[@id='frame']")
    rects = frame.findall(f"{SVG}rect")
    assert [(float(r.get("x")), float(r.get("y")), float(r.get("width")),
             float(r.get("height"))) for r in rects] == [(20, 10, 267, 190), (107, 164, 180, 36)]


@pytest.mark.parametrize("size", list(SHEET_SIZES))
@pytest.mark.parametrize("projection", list(Projection))
def test_committed_templates_parse_and_carry_the_editable_fields(size, projection) -> None:
    path = REPO / "resources" / "templates" / template_file_name(size, projection)
    text = path.read_text(encoding="utf-8")
    assert text == template_svg(size, projection), "run tools/make_templates.py"
    root = ET.fromstring(text.encode("utf-8"))
    w, h = SHEET_SIZES[size]
    assert (root.get("width"), root.get("height")) == (f"{w:g}mm", f"{h:g}mm")
    assert root.get("viewBox") == f"0 0 {w:g} {h:g}"
    assert f'xmlns:freecad="{FREECAD_NAMESPACE}"' in text
    editable = {e.get(FREECAD_EDITABLE): e for e in root.iter(f"{SVG}text")
                if e.get(FREECAD_EDITABLE)}
    assert sorted(editable) == sorted(FIELDS)
    for element in editable.values():  # TechDraw 0.20 form: x, y on <text>, value in <tspan>
        assert element.get("x") and element.get("y")
        assert [child.tag for child in element] == [f"{SVG}tspan"]
    assert editable["Scale"][0].text == "1:1"
    # Templates are y-down: the title block sits at the bottom of the page.
    assert float(editable["Title"].get("y")) > h - 46
    symbol = root.find(f".//{SVG}g[@class='projection-symbol']")
    assert symbol.get("data-projection") == projection.value


def test_make_templates_check_passes() -> None:
    result = subprocess.run([sys.executable, str(REPO / "tools" / "make_templates.py"),
                             "--check"], capture_output=True, text=True, check=False)
    assert result.returncode == 0, result.stdout
