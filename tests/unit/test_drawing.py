"""The drawing model: curve bounds and lengths, sheets, views, dimensions, line weights."""
from __future__ import annotations

import ast
import math
from dataclasses import FrozenInstanceError
from pathlib import Path

import pytest

from algorithms.drawing.primitives import (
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
    aligned_text_rotation,
)
from algorithms.output.line_types import dash_pattern, fitted_dash_array
from algorithms.standards import SHEET_SIZES

ALGORITHMS = Path(__file__).resolve().parents[2] / "algorithms"
V = LineKind.VISIBLE


def approx_box(box, expected, tol=1e-9):
    assert box == pytest.approx(expected, abs=tol)


def sampled_box(curve, n=20000):
    """Bounds by dense sampling: an oracle independent of the exact formula."""
    sweep = curve.sweep_deg
    pts = [curve.point_at(curve.start_deg + sweep * i / n) for i in range(n + 1)]
    return (min(p[0] for p in pts), min(p[1] for p in pts),
            max(p[0] for p in pts), max(p[1] for p in pts))


def test_enum_values_are_the_agreed_strings() -> None:
    assert [k.value for k in LineKind] == [
        "visible", "hidden", "centre", "cutting_plane", "hatch", "thin"]
    assert [k.value for k in ViewKind] == ["exterior", "section", "auxiliary", "pictorial"]
    assert [k.value for k in DimensionKind] == ["linear", "diameter", "radius", "angle"]
    assert Projection.FIRST_ANGLE.value == "first" and Projection.THIRD_ANGLE.value == "third"


def test_line_bounds_and_length() -> None:
    line = Line((3.0, 4.0), (0.0, 0.0), V, "Edge1")
    assert line.bounds() == (0.0, 0.0, 3.0, 4.0)
    assert line.length() == 5.0
    with pytest.raises(FrozenInstanceError):
        line.kind = LineKind.HIDDEN  # type: ignore[misc]


def test_full_circle_bounds_and_length() -> None:
    arc = Arc((1.0, 2.0), 3.0, 0.0, 360.0, V)
    assert arc.is_full
    approx_box(arc.bounds(), (-2.0, -1.0, 4.0, 5.0))
    assert arc.length() == pytest.approx(6.0 * math.pi)


@pytest.mark.parametrize("start, end, expected", [
    (45.0, 135.0, (-math.sqrt(0.5), math.sqrt(0.5), math.sqrt(0.5), 1.0)),
    (0.0, 90.0, (0.0, 0.0, 1.0, 1.0)),
    (350.0, 10.0, (math.cos(math.radians(10)), -math.sin(math.radians(10)), 1.0,
                   math.sin(math.radians(10)))),
    (90.0, 0.0, (-1.0, -1.0, 1.0, 1.0)),  # counter-clockwise the long way round
    (-90.0, 90.0, (0.0, -1.0, 1.0, 1.0)),
])
def test_arc_bounds_are_exact(start: float, end: float, expected) -> None:
    arc = Arc((0.0, 0.0), 1.0, start, end, V)
    approx_box(arc.bounds(), expected, 1e-12)
    approx_box(arc.bounds(), sampled_box(arc), 1e-6)


def test_arc_length_counts_the_counter_clockwise_sweep() -> None:
    assert Arc((0, 0), 2.0, 90.0, 0.0, V).length() == pytest.approx(3 * math.pi)
    assert Arc((0, 0), 2.0, 350.0, 10.0, V).sweep_deg == pytest.approx(20.0)


@pytest.mark.parametrize("rotation, start, end", [
    (0.0, 0.0, 360.0), (30.0, 0.0, 360.0), (-70.0, 0.0, 360.0), (30.0, 10.0, 200.0),
    (125.0, 300.0, 60.0), (90.0, 180.0, 360.0),
])
def test_ellipse_bounds_are_exact(rotation: float, start: float, end: float) -> None:
    ellipse = Ellipse((5.0, -2.0), 4.0, 1.5, rotation, start, end, V)
    approx_box(ellipse.bounds(), sampled_box(ellipse), 1e-6)


def test_full_ellipse_bounds_closed_form() -> None:
    a, b, phi = 4.0, 1.5, math.radians(30.0)
    half_w = math.sqrt((a * math.cos(phi)) ** 2 + (b * math.sin(phi)) ** 2)
    half_h = math.sqrt((a * math.sin(phi)) ** 2 + (b * math.cos(phi)) ** 2)
    approx_box(Ellipse((0, 0), a, b, 30.0, 0, 360, V).bounds(),
               (-half_w, -half_h, half_w, half_h), 1e-12)


def test_ellipse_length_matches_ramanujan_and_circle() -> None:
    a, b = 5.0, 3.0
    h = ((a - b) / (a + b)) ** 2
    ramanujan = math.pi * (a + b) * (1 + 3 * h / (10 + math.sqrt(4 - 3 * h)))
    assert Ellipse((0, 0), a, b, 10, 0, 360, V).length() == pytest.approx(ramanujan, rel=1e-6)
    assert Ellipse((0, 0), 2, 2, 0, 0, 90, V).length() == pytest.approx(math.pi, rel=1e-9)


def test_curve_validation() -> None:
    with pytest.raises(ValueError):
        Arc((0, 0), 0.0, 0, 90, V)
    with pytest.raises(ValueError):
        Ellipse((0, 0), 1.0, 2.0, 0, 0, 360, V)
    with pytest.raises(ValueError):
        Polyline(((0, 0),), V)


def test_polyline_bounds_and_length() -> None:
    poly = Polyline(((0, 0), (3, 4), (3, -1)), LineKind.HIDDEN, "Edge9")
    assert poly.bounds() == (0, -1, 3, 4)
    assert poly.length() == pytest.approx(10.0)


@pytest.mark.parametrize("size", list(SHEET_SIZES))
def test_sheet_frame_and_title_block(size: str) -> None:
    sheet = Sheet(size)
    w, h = sheet.width, sheet.height
    assert w > h
    assert sheet.frame() == (20.0, 10.0, w - 10.0, h - 10.0)
    x0, y0, x1, y1 = sheet.title_block()
    assert (x1 - x0, x1, y0) == (180.0, w - 10.0, 10.0)
    assert sheet.drawing_area() == sheet.frame()


def test_sheet_sizes_are_iso_5457_in_order() -> None:
    assert SHEET_SIZES == {"A4": (297, 210), "A3": (420, 297), "A2": (594, 420),
                           "A1": (841, 594), "A0": (1189, 841)}
    assert list(SHEET_SIZES) == ["A4", "A3", "A2", "A1", "A0"]
    with pytest.raises(ValueError, match="A4"):
        Sheet("A5")


def test_view_bounds_and_sheet_bounds() -> None:
    view = View("Front", ViewKind.EXTERIOR, (0, 1, 0), (0, 0, 1), 0.5, (100.0, 50.0),
                (Line((-10, 0), (30, 0), V), Arc((0, 0), 10, 0, 180, V)))
    approx_box(view.bounds(), (-10, 0, 30, 10))
    approx_box(view.sheet_bounds(), (95, 50, 115, 55))
    empty = View("E", ViewKind.EXTERIOR, (0, 1, 0), (0, 0, 1), 1.0, (0, 0), ())
    assert empty.bounds() == (0.0, 0.0, 0.0, 0.0)


def test_drawing_rejects_duplicate_view_names_and_finds_views() -> None:
    view = View("Front", ViewKind.EXTERIOR, (0, 1, 0), (0, 0, 1), 1.0, (0, 0), ())
    drawing = Drawing(Sheet("A4"), TitleBlock("T"), (view,))
    assert drawing.view("Front") is view
    with pytest.raises(ValueError):
        Drawing(Sheet("A4"), TitleBlock("T"), (view, view))


def test_title_block_defaults() -> None:
    block = TitleBlock("Bracket")
    assert (block.scale, block.projection, block.drawn_by, block.sheet_number,
            block.general_tolerance, block.units) == (
        1.0, Projection.FIRST_ANGLE, "SuperModel", "1/1", "ISO 2768-m", "mm")


def test_dimension_default_text_position_is_above_the_middle() -> None:
    dim = Dimension(DimensionKind.LINEAR, 40.0, "40", "Front", ((0, 0), (40, 0)))
    assert dim.text_position == pytest.approx((20.0, 1.0))
    vertical = Dimension(DimensionKind.LINEAR, 40.0, "40", "Front", ((0, 0), (0, 40)),
                         text_rotation_deg=90.0)
    assert vertical.text_position == pytest.approx((-1.0, 20.0))  # left of the line


def test_dimension_text_box_uses_character_width() -> None:
    dim = Dimension(DimensionKind.DIAMETER, 20.0, "20", "Top", ((0, 0), (20, 0)),
                    text_position=(10.0, 2.0))
    assert dim.display_text() == "\u230020"
    width = 0.65 * 3.5 * 3
    approx_box(dim.text_box(), (10 - width / 2, 2.0, 10 + width / 2, 5.5))
    rotated = Dimension(DimensionKind.LINEAR, 5.0, "5", "Top", ((0, 0), (0, 5)),
                        text_position=(0.0, 0.0), text_rotation_deg=90.0)
    approx_box(rotated.text_box(), (-3.5, -0.65 * 3.5 / 2, 0.0, 0.65 * 3.5 / 2))


def test_dimension_display_text_prefixes_and_tolerance() -> None:
    def text(kind, given, tolerance=None):
        return Dimension(kind, 1.0, given, "V", ((0, 0), (1, 0)), tolerance=tolerance
                         ).display_text()
    assert text(DimensionKind.RADIUS, "5") == "R5"
    assert text(DimensionKind.RADIUS, "R5") == "R5"
    assert text(DimensionKind.DIAMETER, "\u23008") == "\u23008"
    assert text(DimensionKind.ANGLE, "30") == "30\u00b0"
    assert text(DimensionKind.LINEAR, "12", "\u00b10.1") == "12 \u00b10.1"


def test_angle_dimension_text_clears_its_arc() -> None:
    dim = Dimension(DimensionKind.ANGLE, 90.0, "90", "V", ((10, 0), (0, 10)), arc_centre=(0, 0))
    x0, y0, x1, y1 = dim.text_box()
    corners = [(x0, y0), (x0, y1), (x1, y0), (x1, y1)]
    assert min(math.hypot(x, y) for x, y in corners) >= 10.0


@pytest.mark.parametrize("start, end, angle", [
    ((0, 0), (10, 0), 0.0), ((10, 0), (0, 0), 0.0), ((0, 0), (0, 10), 90.0),
    ((0, 10), (0, 0), 90.0), ((0, 0), (10, 10), 45.0), ((10, 10), (0, 0), 45.0),
    ((0, 10), (10, 0), -45.0),
])
def test_aligned_text_reads_from_bottom_or_right(start, end, angle) -> None:
    assert aligned_text_rotation(start, end) == pytest.approx(angle)


def test_text_box_anchors() -> None:
    assert Text((0, 0), "AB", 5.0, anchor="start").text_box() == pytest.approx((0, 0, 6.5, 5))
    assert Text((0, 0), "AB", 5.0, anchor="end").text_box() == pytest.approx((-6.5, 0, 0, 5))
    with pytest.raises(ValueError):
        Text((0, 0), "A", anchor="left").text_box()


@pytest.mark.parametrize("thick, thin", [
    (0.25, 0.13), (0.35, 0.18), (0.5, 0.25), (0.7, 0.35), (1.0, 0.5)])
def test_line_weights_accept_iso_groups(thick: float, thin: float) -> None:
    weights = LineWeights(thick, thin)
    assert weights.width(LineKind.VISIBLE) == thick
    assert all(weights.width(k) == thin for k in LineKind if k is not LineKind.VISIBLE)


@pytest.mark.parametrize("thick, thin, message", [
    (0.6, 0.3, "not in the ISO 128 series"), (0.5, 0.5, "twice"), (0.7, 0.25, "twice"),
    (0.5, 0.12, "0.13, 0.18"),
])
def test_line_weights_reject_others_saying_what_is_allowed(thick, thin, message) -> None:
    with pytest.raises(ValueError, match=message):
        LineWeights(thick, thin)
    assert LineWeights() == LineWeights(0.5, 0.25)


def test_dash_patterns_follow_iso_128_20() -> None:
    weights = LineWeights()
    d = 0.25
    assert dash_pattern(LineKind.HIDDEN, weights) == pytest.approx((12 * d, 3 * d))
    assert dash_pattern(LineKind.CENTRE, weights) == pytest.approx((24 * d, 3 * d, d / 2, 3 * d))
    assert dash_pattern(LineKind.VISIBLE, weights) == ()
    assert dash_pattern(LineKind.THIN, weights) == ()


def test_fitted_dash_array_starts_and_ends_with_a_dash() -> None:
    weights, d = LineWeights(), 0.25
    length = 100.0
    dashes = fitted_dash_array(LineKind.HIDDEN, weights, length)
    dash, gap = dashes[0] + d, dashes[1] - d  # visible lengths, round caps included
    periods = (length - dash) / (dash + gap)
    assert periods == pytest.approx(round(periods))
    assert dash / gap == pytest.approx(4.0)
    centre = fitted_dash_array(LineKind.CENTRE, weights, length)
    period = sum(centre)
    assert ((length - centre[0] - d) / period) % 2 == pytest.approx(0.0, abs=1e-9)
    assert centre[2] > 0.0  # dots drawn: renderers drop zero-length dashes
    assert fitted_dash_array(LineKind.CENTRE, weights, 3.0) == ()  # short: continuous
    closed = fitted_dash_array(LineKind.HIDDEN, weights, 2 * math.pi * 10, closed=True)
    assert (2 * math.pi * 10 / sum(closed)) == pytest.approx(round(2 * math.pi * 10 / sum(closed)))


def test_no_module_in_algorithms_imports_freecad() -> None:
    banned = {"FreeCAD", "FreeCADGui", "Part", "TechDraw", "TechDrawGui", "Draft", "PySide",
              "PySide2"}
    offenders = []
    for path in sorted(ALGORITHMS.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            else:
                continue
            offenders += [f"{path.name}: {n}" for n in names if n.split(".")[0] in banned]
    assert offenders == []
    assert len(list(ALGORITHMS.glob("*.py"))) > 3  # the scan saw the package
