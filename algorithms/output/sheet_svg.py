"""The sheet as SVG: ISO 5457 frame and centring marks, ISO 7200 title block, projection symbol.

One function, :func:`sheet_svg_fragment`, draws all of it; the SVG writer puts it under
the views and :func:`template_svg` wraps it as a TechDraw page template, so a drawing we
write and a TechDraw page made from our template look the same.

The fragment is in SVG page coordinates (mm, origin top-left, y down), as TechDraw
templates are; sheet coordinates (y up) are turned with ``svg_y = sheet.height - y``.
Styles are written as presentation attributes, not CSS classes, because TechDraw draws
templates with Qt's SVG Tiny renderer.
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from xml.sax.saxutils import escape, quoteattr

from ..drawing.primitives import (
    CHARACTER_WIDTH_RATIO,
    LineKind,
    LineWeights,
    Projection,
    Sheet,
    TitleBlock,
)
from ..standards import format_scale
from .line_types import fitted_dash_array

__all__ = [
    "FONT_FAMILY", "TEMPLATE_FONT_FAMILY", "FONT_SIZE_PER_HEIGHT", "FRAME_WIDTH",
    "TITLE_BLOCK_LINE_WIDTH", "FREECAD_NAMESPACE",
    "TitleBlockField", "TITLE_BLOCK_CELLS", "svg_number", "sheet_svg_fragment",
    "projection_symbol_svg", "template_svg", "template_file_name", "TEMPLATE_PLACEHOLDERS",
]

#: ISO 3098 look: osifont where installed (FreeCAD ships it), else a plain sans.
FONT_FAMILY = "osifont, DejaVu Sans, sans-serif"
#: Templates name one family: Qt's SVG renderer, which TechDraw uses, takes the whole
#: attribute as a single family name and would fall back to its default font.
TEMPLATE_FONT_FAMILY = "osifont"
#: ISO 5457: frame and title block border at least 0.7 mm.
FRAME_WIDTH = 0.7
#: ISO 7200: inner title block lines narrow.
TITLE_BLOCK_LINE_WIDTH = 0.35
#: ISO 5457: centring marks run from the trimmed edge this far past the frame, mm.
CENTRING_MARK_OVERRUN = 5.0
#: SVG font-size per ISO 3098 nominal height h (the capital height): the capitals of
#: osifont and DejaVu Sans are 0.73 em high (measured).
FONT_SIZE_PER_HEIGHT = 1.0 / 0.73
FREECAD_NAMESPACE = "http://www.freecadweb.org/wiki/index.php?title=Svg_Namespace"

_LABEL_HEIGHT = 1.8
_LABEL_DROP = 2.4  # label baseline below the cell top
_VALUE_RISE = 1.5  # value baseline above the cell bottom
_VALUE_HEIGHT = 3.5
_LARGE_VALUE_HEIGHT = 5.0
_MIN_VALUE_HEIGHT = 2.5
_SYMBOL_H = 5.0  # ISO 5456-2 symbol: lettering height h; cone diameters h and 2h


def svg_number(value: float) -> str:
    """A coordinate for SVG: at most three decimals, no trailing zeros, no ``-0``."""
    text = f"{value:.3f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


class TitleBlockField(Enum):
    """The title block fields; values are the TechDraw ``freecad:editable`` names."""

    TITLE = "Title"
    DRAWING_NUMBER = "DrawingNumber"
    SCALE = "Scale"
    MATERIAL = "Material"
    DRAWN_BY = "DrawnBy"
    DATE = "Date"
    SHEET = "Sheet"
    GENERAL_TOLERANCE = "GeneralTolerance"
    UNITS = "Units"


@dataclass(frozen=True)
class _Cell:
    """A title block cell: box relative to the block's bottom-left corner, y up."""

    label: str
    box: tuple[float, float, float, float]
    field: TitleBlockField | None = None
    value_height: float = _VALUE_HEIGHT


#: Our ISO 7200 layout (180 x 36 mm): identification zone on the right (title, drawing
#: number, sheet), additional information on the left; the projection symbol by the scale.
TITLE_BLOCK_CELLS: tuple[_Cell, ...] = (
    _Cell("Drawn by", (0.0, 0.0, 35.0, 9.0), TitleBlockField.DRAWN_BY),
    _Cell("Date", (35.0, 0.0, 70.0, 9.0), TitleBlockField.DATE),
    _Cell("General tolerances", (0.0, 9.0, 45.0, 18.0), TitleBlockField.GENERAL_TOLERANCE),
    _Cell("Units", (45.0, 9.0, 70.0, 18.0), TitleBlockField.UNITS),
    _Cell("Projection", (0.0, 18.0, 35.0, 36.0)),
    _Cell("Scale", (35.0, 18.0, 70.0, 36.0), TitleBlockField.SCALE, _LARGE_VALUE_HEIGHT),
    _Cell("Drawing number", (70.0, 0.0, 135.0, 9.0), TitleBlockField.DRAWING_NUMBER),
    _Cell("Size", (135.0, 0.0, 150.0, 9.0)),
    _Cell("Sheet", (150.0, 0.0, 180.0, 9.0), TitleBlockField.SHEET),
    _Cell("Title", (70.0, 9.0, 180.0, 27.0), TitleBlockField.TITLE, _LARGE_VALUE_HEIGHT),
    _Cell("Material", (70.0, 27.0, 180.0, 36.0), TitleBlockField.MATERIAL),
)

#: What a fresh template shows in each field until TechDraw's user or adapter fills it.
TEMPLATE_PLACEHOLDERS = TitleBlock(
    title="TITLE", drawing_number="DRAWING NUMBER", material="MATERIAL", date="YYYY-MM-DD",
)


def _field_value(title_block: TitleBlock, field: TitleBlockField) -> str:
    values = {
        TitleBlockField.TITLE: title_block.title,
        TitleBlockField.DRAWING_NUMBER: title_block.drawing_number,
        TitleBlockField.SCALE: format_scale(title_block.scale),
        TitleBlockField.MATERIAL: title_block.material,
        TitleBlockField.DRAWN_BY: title_block.drawn_by,
        TitleBlockField.DATE: title_block.date,
        TitleBlockField.SHEET: title_block.sheet_number,
        TitleBlockField.GENERAL_TOLERANCE: title_block.general_tolerance,
        TitleBlockField.UNITS: title_block.units,
    }
    return values[field]


def _text(x: float, y: float, value: str | list[str], height: float, *, anchor: str = "start",
          extra: str = "") -> str:
    """One SVG text in page coordinates with its value in a tspan (TechDraw's form), or
    its lines in one tspan each, 1.5 heights apart."""
    size = svg_number(height * FONT_SIZE_PER_HEIGHT)
    lines = [value] if isinstance(value, str) else value
    spans = "".join(f"<tspan>{escape(line)}</tspan>" if row == 0 else
                    f'<tspan x="{svg_number(x)}" dy="{svg_number(1.5 * height)}">'
                    f"{escape(line)}</tspan>" for row, line in enumerate(lines))
    return (f'<text x="{svg_number(x)}" y="{svg_number(y)}" font-size="{size}" '
            f'text-anchor="{anchor}"{extra}>{spans}</text>')


def _line(x0: float, y0: float, x1: float, y1: float, width: float) -> str:
    return (f'<path d="M {svg_number(x0)},{svg_number(y0)} L {svg_number(x1)},'
            f'{svg_number(y1)}" stroke-width="{svg_number(width)}"/>')


def _rect(x0: float, y0: float, x1: float, y1: float, width: float) -> str:
    """A rectangle from page-coordinate corners."""
    return (f'<rect x="{svg_number(min(x0, x1))}" y="{svg_number(min(y0, y1))}" '
            f'width="{svg_number(abs(x1 - x0))}" height="{svg_number(abs(y1 - y0))}" '
            f'stroke-width="{svg_number(width)}"/>')


def projection_symbol_svg(projection: Projection, centre: tuple[float, float],
                          weights: LineWeights = LineWeights(), h: float = _SYMBOL_H) -> str:
    """The ISO 5456-2 symbol centred at ``centre`` (page coordinates, y down).

    A truncated cone, axis horizontal, small end (diameter h) on the left and large end
    (2h) on the right, length 2h; beside it its end view seen from the left: two
    concentric circles (h, 2h), both visible because that end view looks at the small end.
    First angle puts the view from the left on the RIGHT of the cone; third angle puts it
    on the LEFT. Outlines thick (ISO: h/10), axes long-dash dotted thin.
    """
    cx, cy = centre
    left = cx - 2.5 * h  # the symbol spans 5h: 2h cone, h gap, 2h circles
    if projection is Projection.FIRST_ANGLE:
        cone_x0, circle_x = left, left + 4.0 * h
    else:
        cone_x0, circle_x = left + 3.0 * h, left + h
    cone_x1 = cone_x0 + 2.0 * h
    cone = (f"M {svg_number(cone_x0)},{svg_number(cy - h / 2)} "
            f"L {svg_number(cone_x1)},{svg_number(cy - h)} "
            f"L {svg_number(cone_x1)},{svg_number(cy + h)} "
            f"L {svg_number(cone_x0)},{svg_number(cy + h / 2)} Z")
    thin = weights.thin
    overrun = 1.5

    def dashes(length: float) -> str:
        return " ".join(svg_number(v) for v in fitted_dash_array(LineKind.CENTRE, weights, length))

    axis = (f"M {svg_number(left - overrun)},{svg_number(cy)} "
            f"L {svg_number(left + 5.0 * h + overrun)},{svg_number(cy)}")
    end_axis = (f"M {svg_number(circle_x)},{svg_number(cy - h - overrun)} "
                f"L {svg_number(circle_x)},{svg_number(cy + h + overrun)}")
    return "".join([
        f'<g class="projection-symbol" data-projection="{projection.value}" fill="none" '
        f'stroke="#000" stroke-linecap="round" stroke-linejoin="round">',
        f'<path class="centre" d="{axis}" stroke-width="{svg_number(thin)}" '
        f'stroke-dasharray="{dashes(5.0 * h + 2 * overrun)}"/>',
        f'<path class="centre" d="{end_axis}" stroke-width="{svg_number(thin)}" '
        f'stroke-dasharray="{dashes(2.0 * h + 2 * overrun)}"/>',
        f'<path class="visible" d="{cone}" stroke-width="{svg_number(weights.thick)}"/>',
        f'<circle class="visible" cx="{svg_number(circle_x)}" cy="{svg_number(cy)}" '
        f'r="{svg_number(h)}" stroke-width="{svg_number(weights.thick)}"/>',
        f'<circle class="visible" cx="{svg_number(circle_x)}" cy="{svg_number(cy)}" '
        f'r="{svg_number(h / 2)}" stroke-width="{svg_number(weights.thick)}"/>',
        "</g>",
    ])


def _centring_marks(sheet: Sheet) -> list[str]:
    """ISO 5457 centring marks at the middle of each edge, clear of the title block."""
    w, h = sheet.width, sheet.height
    fx0, fy0, fx1, fy1 = sheet.frame()
    tx0, _, tx1, _ = sheet.title_block()
    # The bottom mark stops at the frame where the title block would take it over.
    bottom_end = fy0 if tx0 <= w / 2 <= tx1 else fy0 + CENTRING_MARK_OVERRUN
    return [  # page coordinates: y = h - sheet y
        _line(0.0, h / 2, fx0 + CENTRING_MARK_OVERRUN, h / 2, FRAME_WIDTH),
        _line(w, h / 2, fx1 - CENTRING_MARK_OVERRUN, h / 2, FRAME_WIDTH),
        _line(w / 2, 0.0, w / 2, h - (fy1 - CENTRING_MARK_OVERRUN), FRAME_WIDTH),
        _line(w / 2, h, w / 2, h - bottom_end, FRAME_WIDTH),
    ]


def _fitted_height(value: str, cell_width: float, wanted: float) -> float:
    """Shrink a value's text height so it fits its cell, down to ISO 3098's 2.5 mm."""
    if not value:
        return wanted
    return max(_MIN_VALUE_HEIGHT, min(wanted, _fitting_height(value, cell_width)))


def _fitting_height(value: str, cell_width: float) -> float:
    return (cell_width - 3.0) / (CHARACTER_WIDTH_RATIO * len(value))


def _fitted_lines(value: str, cell_width: float, lines_room: int) -> list[str]:
    """``value`` as the lines it takes in its cell at no less than 2.5 mm: one if it
    fits; else broken at the separator (space, underscore, hyphen) nearest its middle
    when the cell has room for two lines; what is still too long loses its middle to an
    ellipsis, never running out of the cell over its neighbours."""
    if not value or _fitting_height(value, cell_width) >= _MIN_VALUE_HEIGHT:
        return [value]
    breaks = [i + 1 for i, c in enumerate(value[:-1]) if c in " _-"]
    if lines_room >= 2 and breaks:
        cut = min(breaks, key=lambda i: abs(2 * i - len(value)))
        return [_elided(value[:cut], cell_width), _elided(value[cut:], cell_width)]
    return [_elided(value, cell_width)]


def _elided(value: str, cell_width: float) -> str:
    fitting = int((cell_width - 3.0) / (CHARACTER_WIDTH_RATIO * _MIN_VALUE_HEIGHT))
    if len(value) <= fitting:
        return value
    head = fitting // 2
    return value[:head] + "\u2026" + value[len(value) - (fitting - 1 - head):]


def _merge_collinear(edges: list[tuple[float, float, float, float]]
                     ) -> list[tuple[float, float, float, float]]:
    """Merge overlapping horizontal or vertical segments so no line is drawn twice."""
    groups: dict[tuple[bool, float], list[tuple[float, float]]] = {}
    for x0, y0, x1, y1 in edges:
        vertical = x0 == x1
        key, lo, hi = (x0, y0, y1) if vertical else (y0, x0, x1)
        groups.setdefault((vertical, key), []).append((min(lo, hi), max(lo, hi)))
    merged = []
    for (vertical, key), spans in sorted(groups.items()):
        spans.sort()
        current = list(spans[0])
        for lo, hi in spans[1:] + [(float("inf"), float("inf"))]:
            if lo <= current[1]:
                current[1] = max(current[1], hi)
                continue
            a, b = current
            merged.append((key, a, key, b) if vertical else (a, key, b, key))
            current = [lo, hi]
    return merged


def sheet_svg_fragment(sheet: Sheet, title_block: TitleBlock,
                       weights: LineWeights = LineWeights(), *, editable: bool = False) -> str:
    """Frame, centring marks and title block of ``sheet`` as one SVG ``<g>`` (page coords).

    With ``editable`` the field values carry TechDraw's ``freecad:editable`` attribute
    (the caller declares the ``freecad`` namespace) and keep a fixed height; otherwise
    they carry ``data-field`` and long values are shrunk to fit their cell.
    """
    font = TEMPLATE_FONT_FAMILY if editable else FONT_FAMILY
    h = sheet.height
    fx0, fy0, fx1, fy1 = sheet.frame()
    bx0, by0, bx1, by1 = sheet.title_block()
    lines = [_rect(fx0, h - fy0, fx1, h - fy1, FRAME_WIDTH)]
    lines += _centring_marks(sheet)
    lines.append(_rect(bx0, h - by0, bx1, h - by1, FRAME_WIDTH))
    labels: list[str] = []
    values: list[str] = []
    edges: list[tuple[float, float, float, float]] = []
    symbol = ""
    for cell in TITLE_BLOCK_CELLS:
        x0, y0, x1, y1 = (bx0 + cell.box[0], by0 + cell.box[1],
                          bx0 + cell.box[2], by0 + cell.box[3])
        for edge in ((x0, y0, x1, y0), (x0, y1, x1, y1), (x0, y0, x0, y1), (x1, y0, x1, y1)):
            on_border = (edge[0] == edge[2] in (bx0, bx1)) or (edge[1] == edge[3] in (by0, by1))
            if not on_border:
                edges.append(edge)
        labels.append(_text(x0 + 1.0, h - (y1 - _LABEL_DROP), cell.label, _LABEL_HEIGHT))
        if cell.field is None:
            if cell.label == "Size":
                values.append(_text(x0 + 1.5, h - (y0 + _VALUE_RISE), sheet.size, _VALUE_HEIGHT))
            else:
                centre = ((x0 + x1) / 2, h - (y0 + y1 - _LABEL_DROP) / 2)
                symbol = projection_symbol_svg(title_block.projection, centre, weights)
            continue
        value = _field_value(title_block, cell.field)
        if editable:
            height = cell.value_height
            extra = f" freecad:editable={quoteattr(cell.field.value)}"
            shown = [value]
        else:
            shown = _fitted_lines(value, x1 - x0, int((y1 - y0 - _LABEL_DROP - 1.0)
                                                      // (1.5 * _MIN_VALUE_HEIGHT)))
            height = min(_fitted_height(line, x1 - x0, cell.value_height) for line in shown)
            extra = f" data-field={quoteattr(cell.field.value)}"
        if cell.value_height <= _VALUE_HEIGHT:
            baseline = y0 + _VALUE_RISE
        else:  # centred in the space under the label
            baseline = y0 + (y1 - y0 - _LABEL_DROP - cell.value_height) / 2
        if len(shown) == 2:  # the two lines about where the one would be
            baseline += 0.75 * height
        values.append(_text(x0 + 1.5, h - baseline, shown, height, extra=extra))
    lines += [_line(e[0], h - e[1], e[2], h - e[3], TITLE_BLOCK_LINE_WIDTH)
              for e in _merge_collinear(edges)]
    return "".join([
        '<g id="sheet" data-size="', sheet.size, '">',
        '<g id="frame" fill="none" stroke="#000" stroke-linecap="square">', *lines, "</g>",
        f'<g id="title-block-labels" font-family="{font}" fill="#000">', *labels, "</g>",
        f'<g id="title-block-values" font-family="{font}" fill="#000">', *values, "</g>",
        symbol,
        "</g>",
    ])


def template_file_name(size: str, projection: Projection) -> str:
    """E.g. ``A4_Landscape_SuperModel_first.svg``."""
    return f"{size}_Landscape_SuperModel_{projection.value}.svg"


def template_svg(size: str, projection: Projection, weights: LineWeights = LineWeights()) -> str:
    """A TechDraw 0.20 page template: the sheet fragment with editable title block fields."""
    sheet = Sheet(size)
    placeholders = TitleBlock(**{**TEMPLATE_PLACEHOLDERS.__dict__, "projection": projection})
    w, h = svg_number(sheet.width), svg_number(sheet.height)
    return "\n".join([
        '<?xml version="1.0" encoding="UTF-8" standalone="no"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" version="1.1" '
        f'xmlns:freecad="{FREECAD_NAMESPACE}" width="{w}mm" height="{h}mm" '
        f'viewBox="0 0 {w} {h}">',
        f"<!-- SuperModel {size} landscape, {projection.value} angle projection; "
        "generated by tools/make_templates.py from algorithms/sheet_svg.py -->",
        sheet_svg_fragment(sheet, placeholders, weights, editable=True),
        "<!-- DrawingContent -->",
        "</svg>",
        "",
    ])
